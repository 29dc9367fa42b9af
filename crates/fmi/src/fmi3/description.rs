//! modelDescription.xml for FMI 3.0 (standard 3.0, §2.4 and §4.4), written from the same
//! [`VariableTable`] as the FMI 2.0 one, and the value references it gives.
//!
//! FMI 3.0 value references are unique across types, and exactly one variable is the
//! independent one (§2.4.7.4). gridfmu numbers them so: 0 is `time` (Float64, independent);
//! variable k of the table (its 1-based index in the FMI 2.0 description) has value reference
//! k. An array of the table ([`crate::variables::ArrayVar`], §2.4.7.5: `Ac` with
//! `<Dimension start="7"/>` twice) is one variable, with the value reference of its first
//! element; its other elements have none. Types map Real → Float64, Integer → Int32,
//! Boolean → Boolean, String → String; an output's `dependencies` list value references (not
//! indices, as in FMI 2.0).

use crate::variables::{Causality, Initial, ModelInfo, Start, VarType, VariableTable, format_real};

use crate::model_description::LOG_CATEGORIES;

/// The value reference of the independent variable `time`.
pub const TIME_VR: u32 = 0;

/// What an FMI 3.0 value reference names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi3Ref {
    /// The independent variable.
    Time,
    /// A scalar variable of the table: its type and FMI 2.0 value reference.
    Table(VarType, u32),
    /// An array of the table: its type, the FMI 2.0 value reference of its first element (the
    /// others follow it) and its number of elements.
    Array(VarType, u32, usize),
}

/// Resolve an FMI 3.0 value reference of `table`.
pub fn resolve(table: &VariableTable, vr: u32) -> Option<Fmi3Ref> {
    if vr == TIME_VR {
        return Some(Fmi3Ref::Time);
    }
    let k = vr as usize - 1;
    let v = table.variables().get(k)?;
    match table.array_of(k) {
        None => Some(Fmi3Ref::Table(v.ty, v.vr)),
        Some(a) if a.first == k => Some(Fmi3Ref::Array(v.ty, v.vr, a.len())),
        Some(_) => None,
    }
}

/// The FMI 3.0 value reference of a variable by its FMI 3.0 name: a scalar of the table, or
/// an array (`Ac`); an array's element (`Ac[1,2]`) has none.
pub fn value_reference(table: &VariableTable, name: &str) -> Option<u32> {
    if let Some(a) = table.array_by_name(name) {
        return Some(a.first as u32 + 1);
    }
    let i = table.index_of(name)?;
    table.array_of(i - 1).is_none().then_some(i as u32)
}

/// The FMI 3.0 value reference that stands for variable `index` (0-based) of the table: its
/// own, or its array's.
fn vr_of_index(table: &VariableTable, index: usize) -> u32 {
    table.array_of(index).map_or(index, |a| a.first) as u32 + 1
}

/// The FMI 3.0 name of a type.
pub fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn attr(out: &mut String, name: &str, value: &str) {
    out.push_str(&format!(" {name}=\"{}\"", esc(value)));
}

/// The modelDescription.xml text of an FMI 3.0 co-simulation FMU.
pub fn to_xml(info: &ModelInfo, table: &VariableTable) -> String {
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription");
    attr(&mut x, "fmiVersion", "3.0");
    attr(&mut x, "modelName", &info.model_name);
    attr(&mut x, "description", &info.description);
    attr(
        &mut x,
        "generationTool",
        &format!("gridfmu {}", env!("CARGO_PKG_VERSION")),
    );
    attr(
        &mut x,
        "instantiationToken",
        &table.guid(&info.model_identifier),
    );
    attr(&mut x, "variableNamingConvention", "structured");
    x.push_str(">\n  <CoSimulation");
    attr(&mut x, "modelIdentifier", &info.model_identifier);
    attr(&mut x, "canHandleVariableCommunicationStepSize", "true");
    attr(&mut x, "canBeInstantiatedOnlyOncePerProcess", "false");
    let state = if info.can_get_set_state {
        "true"
    } else {
        "false"
    };
    attr(&mut x, "canGetAndSetFMUState", state);
    attr(&mut x, "canSerializeFMUState", state);
    attr(&mut x, "hasEventMode", "false");
    attr(&mut x, "providesIntermediateUpdate", "false");
    attr(&mut x, "canReturnEarlyAfterIntermediateUpdate", "false");
    x.push_str("/>\n");
    if !info.units.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in &info.units {
            x.push_str("    <Unit");
            attr(&mut x, "name", &u.name);
            x.push_str(">\n      <BaseUnit");
            for (k, e) in &u.base {
                attr(&mut x, k, &e.to_string());
            }
            if u.factor != 1.0 {
                attr(&mut x, "factor", &format_real(u.factor));
            }
            x.push_str("/>\n");
            for d in &u.display {
                x.push_str("      <DisplayUnit");
                attr(&mut x, "name", &d.name);
                attr(&mut x, "factor", &format_real(d.factor));
                if d.offset != 0.0 {
                    attr(&mut x, "offset", &format_real(d.offset));
                }
                x.push_str("/>\n");
            }
            x.push_str("    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n");
    }
    x.push_str("  <LogCategories>\n");
    for (n, d) in LOG_CATEGORIES {
        x.push_str("    <Category");
        attr(&mut x, "name", n);
        attr(&mut x, "description", &d.replace("fmi2", "fmi3"));
        x.push_str("/>\n");
    }
    x.push_str("  </LogCategories>\n");
    let (start, stop, step) = info.default_experiment.unwrap_or((0.0, 1.0, 1e-3));
    x.push_str("  <DefaultExperiment");
    attr(&mut x, "startTime", &format_real(start));
    attr(&mut x, "stopTime", &format_real(stop));
    attr(&mut x, "stepSize", &format_real(step));
    x.push_str("/>\n  <ModelVariables>\n");
    x.push_str("    <Float64");
    attr(&mut x, "name", "time");
    attr(&mut x, "valueReference", &TIME_VR.to_string());
    attr(&mut x, "causality", "independent");
    attr(&mut x, "variability", "continuous");
    attr(&mut x, "description", "Simulation time");
    x.push_str("/>\n");
    for (i, v) in table.variables().iter().enumerate() {
        let array = table.array_of(i);
        if array.is_some_and(|a| a.first != i) {
            continue; // written with the array's first element
        }
        let ty = type_name(v.ty);
        x.push_str(&format!("    <{ty}"));
        attr(&mut x, "name", array.map_or(&v.name, |a| &a.name));
        attr(&mut x, "valueReference", &(i + 1).to_string());
        if !v.description.is_empty() {
            attr(&mut x, "description", &v.description);
        }
        attr(&mut x, "causality", v.causality.xml_name());
        attr(&mut x, "variability", v.variability.xml_name());
        if let Some(init) = v.initial {
            attr(&mut x, "initial", init.xml_name());
        }
        if let Some(u) = &v.unit {
            attr(&mut x, "unit", u);
        }
        if let Some(d) = &v.display_unit {
            attr(&mut x, "displayUnit", d);
        }
        let int = |m: f64| (m as i64).to_string();
        if let Some(m) = v.min {
            attr(
                &mut x,
                "min",
                &if v.ty == VarType::Integer {
                    int(m)
                } else {
                    format_real(m)
                },
            );
        }
        if let Some(m) = v.max {
            attr(
                &mut x,
                "max",
                &if v.ty == VarType::Integer {
                    int(m)
                } else {
                    format_real(m)
                },
            );
        }
        match &v.start {
            // A String's start is a child element in FMI 3.0.
            Some(Start::String(s)) => {
                x.push_str(">\n      <Start");
                attr(&mut x, "value", s);
                x.push_str(&format!("/>\n    </{ty}>\n"));
                continue;
            }
            Some(s) => match array {
                None => attr(&mut x, "start", &s.xml_value()),
                Some(a) => {
                    let starts: Vec<String> = table.variables()[i..i + a.len()]
                        .iter()
                        .filter_map(|e| e.start.as_ref().map(Start::xml_value))
                        .collect();
                    attr(&mut x, "start", &starts.join(" "));
                }
            },
            None => {}
        }
        match array {
            None => x.push_str("/>\n"),
            Some(a) => {
                x.push_str(">\n");
                for d in &a.dims {
                    x.push_str("      <Dimension");
                    attr(&mut x, "start", &d.to_string());
                    x.push_str("/>\n");
                }
                x.push_str(&format!("    </{ty}>\n"));
            }
        }
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let first_of_its_array = |i: usize| table.array_of(i).is_none_or(|a| a.first == i);
    for (i, v) in table.variables().iter().enumerate() {
        if v.causality != Causality::Output || !first_of_its_array(i) {
            continue;
        }
        x.push_str("    <Output");
        attr(&mut x, "valueReference", &vr_of_index(table, i).to_string());
        let mut deps: Vec<u32> = Vec::new();
        for d in &v.depends_on {
            // Inputs that are elements of one array are one dependency.
            if let Some(r) = table.index_of(d).map(|k| vr_of_index(table, k - 1))
                && !deps.contains(&r)
            {
                deps.push(r);
            }
        }
        let deps: Vec<String> = deps.iter().map(|r| r.to_string()).collect();
        attr(&mut x, "dependencies", &deps.join(" "));
        x.push_str("/>\n");
    }
    for (i, v) in table.variables().iter().enumerate() {
        let initial_unknown = (v.causality == Causality::Output
            && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
            || v.causality == Causality::CalculatedParameter;
        if initial_unknown && first_of_its_array(i) {
            x.push_str("    <InitialUnknown");
            attr(&mut x, "valueReference", &vr_of_index(table, i).to_string());
            x.push_str("/>\n");
        }
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::{TableBuilder, UnitDef};

    fn sample() -> (ModelInfo, VariableTable) {
        let units = vec![UnitDef::dimensionless("pu")];
        let mut b = TableBuilder::new();
        b.real_input("G4.dVtr", 0.0).unit("pu");
        b.real_output("G4.Vc").unit("pu");
        b.real_output("G2.Vs").unit("pu").depends_on(&["G4.dVtr"]);
        b.boolean_parameter("enableVc", true, true);
        b.integer_parameter("order", 7, false);
        let t = b.build(&units).unwrap();
        let info = ModelInfo {
            model_name: "M".into(),
            model_identifier: "M".into(),
            description: "a <test> & \"quotes\"".into(),
            default_experiment: Some((0.0, 2.0, 0.01)),
            units,
            can_get_set_state: true,
        };
        (info, t)
    }

    #[test]
    fn value_references_are_unique_across_types_with_time_first() {
        let (_, t) = sample();
        assert_eq!(resolve(&t, 0), Some(Fmi3Ref::Time));
        let refs: Vec<_> = (1..=5).map(|vr| resolve(&t, vr).unwrap()).collect();
        // Each FMI 2.0 (type, vr) once, although the types restart at 0 in FMI 2.0.
        assert_eq!(refs[0], Fmi3Ref::Table(VarType::Real, 0));
        assert_eq!(refs[3], Fmi3Ref::Table(VarType::Boolean, 0));
        assert_eq!(refs[4], Fmi3Ref::Table(VarType::Integer, 0));
        assert_eq!(resolve(&t, 6), None);
        assert_eq!(value_reference(&t, "G2.Vs"), Some(3));
    }

    fn with_arrays() -> (ModelInfo, VariableTable) {
        let (info, _) = sample();
        let mut b = TableBuilder::new();
        b.real_input("u[1]", 0.0);
        b.real_input("u[2]", 0.5);
        b.array("u", &[2]);
        for (k, name) in ["A[1,1]", "A[1,2]", "A[2,1]", "A[2,2]"].iter().enumerate() {
            b.real_parameter(name, k as f64, false).unit("pu");
        }
        b.array("A", &[2, 2]);
        b.real_output("y").depends_on(&["u[1]", "u[2]"]);
        (info, b.build(&[UnitDef::dimensionless("pu")]).unwrap())
    }

    #[test]
    fn an_array_is_one_variable_with_the_value_reference_of_its_first_element() {
        let (info, t) = with_arrays();
        assert_eq!(resolve(&t, 1), Some(Fmi3Ref::Array(VarType::Real, 0, 2)));
        assert_eq!(resolve(&t, 2), None, "u[2] has no FMI 3.0 value reference");
        assert_eq!(resolve(&t, 3), Some(Fmi3Ref::Array(VarType::Real, 2, 4)));
        assert_eq!(resolve(&t, 4), None);
        assert_eq!(resolve(&t, 7), Some(Fmi3Ref::Table(VarType::Real, 6)));
        assert_eq!(value_reference(&t, "A"), Some(3));
        assert_eq!(value_reference(&t, "A[1,2]"), None);
        assert_eq!(value_reference(&t, "y"), Some(7));
        let xml = to_xml(&info, &t);
        assert!(
            xml.contains(
                "<Float64 name=\"A\" valueReference=\"3\" causality=\"parameter\" \
             variability=\"fixed\" initial=\"exact\" unit=\"pu\" start=\"0.0 1.0 2.0 3.0\">\n      \
             <Dimension start=\"2\"/>\n      <Dimension start=\"2\"/>\n    </Float64>"
            ),
            "{xml}"
        );
        assert!(!xml.contains("A[1,2]"));
        assert!(
            xml.contains("<Output valueReference=\"7\" dependencies=\"1\"/>"),
            "two elements of one array are one dependency: {xml}"
        );
    }

    /// A scalar just before an array keeps its value reference; an output array is one
    /// `<Output>` and one `<InitialUnknown>` (FMI 3.0 §2.4.8: one per variable).
    #[test]
    fn scalars_next_to_arrays_and_output_arrays() {
        let mut b = TableBuilder::new();
        b.real_input("s", 0.0);
        b.real_input("t", 0.0);
        b.real_input("u[1]", 0.0);
        b.real_input("u[2]", 0.0);
        b.array("u", &[2]);
        // Three elements: with two, the second alone would give the same single entry.
        for name in ["Y[1]", "Y[2]", "Y[3]"] {
            b.real_output(name).depends_on(&["t"]);
        }
        b.array("Y", &[3]);
        let t = b.build(&[]).unwrap();
        assert_eq!(value_reference(&t, "s"), Some(1));
        assert_eq!(value_reference(&t, "t"), Some(2));
        assert_eq!(value_reference(&t, "u"), Some(3));
        assert_eq!(value_reference(&t, "Y"), Some(5));
        let xml = to_xml(&sample().0, &t);
        assert_eq!(xml.matches("<Output ").count(), 1, "{xml}");
        assert!(
            xml.contains("<Output valueReference=\"5\" dependencies=\"2\"/>"),
            "{xml}"
        );
        assert_eq!(xml.matches("<InitialUnknown ").count(), 1, "{xml}");
        assert!(
            xml.contains("<InitialUnknown valueReference=\"5\"/>"),
            "{xml}"
        );
    }

    #[test]
    fn arrays_that_do_not_fit_their_elements_are_refused() {
        let build = |f: &dyn Fn(&mut TableBuilder)| {
            let mut b = TableBuilder::new();
            f(&mut b);
            b.build(&[]).unwrap_err().to_string()
        };
        let e = build(&|b| {
            b.real_input("u[1]", 0.0);
            b.array("u", &[2]);
        });
        assert!(e.contains("more than were declared"), "{e}");
        let e = build(&|b| {
            b.real_input("u[1]", 0.0);
            b.real_input("u[3]", 0.0);
            b.array("u", &[2]);
        });
        assert!(e.contains("element 2 is `u[3]`, expected `u[2]`"), "{e}");
        let e = build(&|b| {
            b.real_input("u[1]", 0.0);
            b.real_parameter("u[2]", 0.0, true);
            b.array("u", &[2]);
        });
        assert!(e.contains("differs from `u[1]`"), "{e}");
        let e = build(&|b| {
            b.real_input("u[1]", 0.0);
            b.array("u", &[1]);
            b.array("u", &[1]);
        });
        assert!(e.contains("already an element"), "{e}");
    }

    #[test]
    fn the_xml_is_well_formed_fmi3_with_escaped_text() {
        let (info, t) = sample();
        let xml = to_xml(&info, &t);
        let mut r = quick_xml::Reader::from_str(&xml);
        let mut elements = Vec::new();
        loop {
            match r.read_event().expect("well-formed XML") {
                quick_xml::events::Event::Eof => break,
                quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e) => {
                    elements.push(e.name().as_ref().to_string())
                }
                _ => {}
            }
        }
        for e in [
            "CoSimulation",
            "ModelVariables",
            "Float64",
            "Boolean",
            "Int32",
            "Output",
        ] {
            assert!(elements.iter().any(|x| x == e), "{e} in {elements:?}");
        }
        assert!(xml.contains("fmiVersion=\"3.0\""));
        assert!(xml.contains("a &lt;test&gt; &amp; &quot;quotes&quot;"));
        assert!(
            xml.contains("<Float64 name=\"time\" valueReference=\"0\" causality=\"independent\"")
        );
        // G2.Vs (vr 3) depends on G4.dVtr (vr 1); G4.Vc on nothing.
        assert!(xml.contains("<Output valueReference=\"3\" dependencies=\"1\"/>"));
        assert!(xml.contains("<Output valueReference=\"2\" dependencies=\"\"/>"));
        assert!(xml.contains("instantiationToken=\"{"));
    }
}
