//! modelDescription.xml: the serde form of the FMI 2.0 schema subset gridfmu writes and reads
//! (quick-xml). Writing goes from a [`VariableTable`]; reading is what the importer uses on any
//! FMU, ours or not.

use serde::{Deserialize, Serialize};

use super::variables::{Causality, Initial, ModelInfo, VarType, VariableTable, format_real};

/// The log categories every gridfmu FMU declares (in this order).
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    (
        "logEvents",
        "Events: discrete changes, disturbances, state restores",
    ),
    (
        "logStatusWarning",
        "Messages of calls that return fmi2Warning",
    ),
    (
        "logStatusError",
        "Messages of calls that return fmi2Error or fmi2Discard",
    ),
    ("logStatusFatal", "Messages of calls that return fmi2Fatal"),
    ("logAll", "Everything, including call traces"),
];

/// Root element.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    /// Always "2.0".
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// Model name.
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// GUID.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// Description.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// Generating tool.
    #[serde(
        rename = "@generationTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_tool: Option<String>,
    /// flat or structured.
    #[serde(
        rename = "@variableNamingConvention",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<String>,
    /// Co-simulation capabilities.
    #[serde(
        rename = "CoSimulation",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub co_simulation: Option<CoSimulation>,
    /// Model-exchange element (only read, to tell the user an ME-only FMU is not supported).
    #[serde(
        rename = "ModelExchange",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub model_exchange: Option<ModelExchange>,
    /// Units.
    #[serde(
        rename = "UnitDefinitions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub unit_definitions: Option<UnitDefinitions>,
    /// Log categories.
    #[serde(
        rename = "LogCategories",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub log_categories: Option<LogCategories>,
    /// Default experiment.
    #[serde(
        rename = "DefaultExperiment",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub default_experiment: Option<DefaultExperiment>,
    /// Variables.
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    /// Structure.
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct CoSimulation {
    /// Binary name.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// Whether the step may vary.
    #[serde(
        rename = "@canHandleVariableCommunicationStepSize",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_handle_variable_communication_step_size: Option<bool>,
    /// Whether several instances may live in one process (false means they may).
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    /// Whether the FMU needs no file system (false: it reads resources/).
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_not_use_memory_management_functions: Option<bool>,
    /// FMU state get/set.
    #[serde(
        rename = "@canGetAndSetFMUstate",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_get_and_set_fmu_state: Option<bool>,
    /// FMU state serialisation.
    #[serde(
        rename = "@canSerializeFMUstate",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_serialize_fmu_state: Option<bool>,
}

/// `<ModelExchange>` (read only).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct ModelExchange {
    /// Binary name.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
}

/// `<UnitDefinitions>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct UnitDefinitions {
    /// Units.
    #[serde(rename = "Unit", default)]
    pub units: Vec<UnitXml>,
}

/// `<Unit>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct UnitXml {
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// SI exponents.
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    pub base_unit: Option<BaseUnit>,
    /// Display units.
    #[serde(rename = "DisplayUnit", default, skip_serializing_if = "Vec::is_empty")]
    pub display_units: Vec<DisplayUnitXml>,
}

/// `<DisplayUnit>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct DisplayUnitXml {
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Factor.
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<String>,
    /// Offset.
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<String>,
}

/// `<BaseUnit>`: exponents of the SI base units, and a factor.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct BaseUnit {
    /// kg
    #[serde(rename = "@kg", default, skip_serializing_if = "Option::is_none")]
    pub kg: Option<i32>,
    /// m
    #[serde(rename = "@m", default, skip_serializing_if = "Option::is_none")]
    pub m: Option<i32>,
    /// s
    #[serde(rename = "@s", default, skip_serializing_if = "Option::is_none")]
    pub s: Option<i32>,
    /// A
    #[serde(rename = "@A", default, skip_serializing_if = "Option::is_none")]
    pub a: Option<i32>,
    /// rad
    #[serde(rename = "@rad", default, skip_serializing_if = "Option::is_none")]
    pub rad: Option<i32>,
    /// factor
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<String>,
}

/// `<LogCategories>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct LogCategories {
    /// Categories.
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

/// `<Category>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Category {
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Description.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct DefaultExperiment {
    /// Start time (s).
    #[serde(
        rename = "@startTime",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_time: Option<String>,
    /// Stop time (s).
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<String>,
    /// Tolerance.
    #[serde(
        rename = "@tolerance",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub tolerance: Option<String>,
    /// Step size (s).
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    pub step_size: Option<String>,
}

/// `<ModelVariables>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct ModelVariables {
    /// Variables.
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// `<ScalarVariable>` with exactly one of its type elements present.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct ScalarVariable {
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Value reference.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Description.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// Causality (default local).
    #[serde(
        rename = "@causality",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub causality: Option<String>,
    /// Variability (default continuous).
    #[serde(
        rename = "@variability",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variability: Option<String>,
    /// Initial.
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<String>,
    /// Real.
    #[serde(rename = "Real", default, skip_serializing_if = "Option::is_none")]
    pub real: Option<TypeAttrs>,
    /// Integer.
    #[serde(rename = "Integer", default, skip_serializing_if = "Option::is_none")]
    pub integer: Option<TypeAttrs>,
    /// Boolean.
    #[serde(rename = "Boolean", default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<TypeAttrs>,
    /// String.
    #[serde(rename = "String", default, skip_serializing_if = "Option::is_none")]
    pub string: Option<TypeAttrs>,
    /// Enumeration (read only; treated as Integer by the importer).
    #[serde(
        rename = "Enumeration",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub enumeration: Option<TypeAttrs>,
}

impl ScalarVariable {
    /// The base type and its attributes.
    pub fn type_and_attrs(&self) -> Option<(VarType, &TypeAttrs)> {
        if let Some(a) = &self.real {
            Some((VarType::Real, a))
        } else if let Some(a) = &self.integer {
            Some((VarType::Integer, a))
        } else if let Some(a) = &self.enumeration {
            Some((VarType::Integer, a))
        } else if let Some(a) = &self.boolean {
            Some((VarType::Boolean, a))
        } else {
            self.string.as_ref().map(|a| (VarType::String, a))
        }
    }
}

/// The attributes of a type element.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct TypeAttrs {
    /// Declared type (Enumeration).
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// Unit.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// Default display unit.
    #[serde(
        rename = "@displayUnit",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub display_unit: Option<String>,
    /// Minimum.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<String>,
    /// Maximum.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<String>,
    /// Start value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

/// `<ModelStructure>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct ModelStructure {
    /// Outputs.
    #[serde(rename = "Outputs", default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Unknowns>,
    /// Initial unknowns.
    #[serde(
        rename = "InitialUnknowns",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub initial_unknowns: Option<Unknowns>,
}

/// A list of `<Unknown>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct Unknowns {
    /// Unknowns.
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// `<Unknown>`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Unknown {
    /// 1-based index into ModelVariables.
    #[serde(rename = "@index")]
    pub index: usize,
    /// Space-separated indices of the variables it depends on; `""` for none.
    #[serde(
        rename = "@dependencies",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies: Option<String>,
}

/// Errors reading a modelDescription.xml.
#[derive(Debug, thiserror::Error)]
pub enum ModelDescriptionError {
    /// Not parseable as FMI 2.0 XML.
    #[error("modelDescription.xml is not valid FMI 2.0: {0}")]
    Parse(String),
    /// Wrong version.
    #[error(
        "fmiVersion is `{0}`: not an FMI 2.0 description (read FMI 3.0 with gridfmu_fmi::fmi3::model_description)"
    )]
    Version(String),
    /// Elements nested deeper than [`MAX_XML_DEPTH`] (a model description needs 5 or so; a
    /// recursive parser can overflow its stack on more).
    #[error("modelDescription.xml has elements nested deeper than {MAX_XML_DEPTH}")]
    TooDeep,
    /// Two variables of one name (names are unique in FMI 2.0, §2.2.7).
    #[error("modelDescription.xml: the variable `{0}` is declared twice")]
    DuplicateName(String),
}

/// The `fmiVersion` attribute of the root element, if it has one (a text scan: which parser to
/// use is decided before any of them runs).
pub fn root_fmi_version(xml: &str) -> Option<&str> {
    let root = &xml[xml.find("<fmiModelDescription")?..];
    let root = &root[..root.find('>')?];
    let v = root.split("fmiVersion=").nth(1)?;
    let quote = v.chars().next().filter(|c| *c == '"' || *c == '\'')?;
    v[1..].split(quote).next()
}

/// How deep a model description's elements may nest.
pub const MAX_XML_DEPTH: usize = 64;

/// Whether the elements of `xml` nest deeper than [`MAX_XML_DEPTH`] (an iterative scan, before
/// any parser that could recurse sees the text; malformed XML is left to the parser's message).
pub(crate) fn too_deep(xml: &str) -> bool {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut depth = 0usize;
    loop {
        match reader.read_event() {
            Ok(Event::Start(_)) => {
                depth += 1;
                if depth > MAX_XML_DEPTH {
                    return true;
                }
            }
            Ok(Event::End(_)) => depth = depth.saturating_sub(1),
            Ok(Event::Eof) | Err(_) => return false,
            Ok(_) => {}
        }
    }
}

impl ModelDescription {
    /// Generate the description of a table.
    pub fn from_table(info: &ModelInfo, table: &VariableTable) -> Self {
        let vars = table.variables();
        let model_variables = ModelVariables {
            variables: vars
                .iter()
                .map(|v| {
                    let attrs = TypeAttrs {
                        declared_type: None,
                        unit: v.unit.clone(),
                        display_unit: v.display_unit.clone(),
                        min: v.min.map(format_real),
                        max: v.max.map(format_real),
                        start: v.start.as_ref().map(|s| s.xml_value()),
                    };
                    let mut sv = ScalarVariable {
                        name: v.name.clone(),
                        value_reference: v.vr,
                        description: (!v.description.is_empty()).then(|| v.description.clone()),
                        causality: Some(v.causality.xml_name().into()),
                        variability: Some(v.variability.xml_name().into()),
                        initial: v.initial.map(|i| i.xml_name().into()),
                        ..Default::default()
                    };
                    match v.ty {
                        VarType::Real => sv.real = Some(attrs),
                        VarType::Integer => {
                            sv.integer = Some(TypeAttrs {
                                min: v.min.map(|m| (m as i64).to_string()),
                                max: v.max.map(|m| (m as i64).to_string()),
                                ..attrs
                            })
                        }
                        VarType::Boolean => sv.boolean = Some(attrs),
                        VarType::String => sv.string = Some(attrs),
                    }
                    sv
                })
                .collect(),
        };
        let outputs: Vec<Unknown> = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, v)| Unknown {
                index: i + 1,
                dependencies: Some(
                    v.depends_on
                        .iter()
                        .filter_map(|d| table.index_of(d))
                        .map(|k| k.to_string())
                        .collect::<Vec<_>>()
                        .join(" "),
                ),
            })
            .collect();
        // InitialUnknowns: outputs with initial approx/calculated, and calculated parameters.
        let initial: Vec<Unknown> = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                (v.causality == Causality::Output
                    && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                    || v.causality == Causality::CalculatedParameter
            })
            .map(|(i, _)| Unknown {
                index: i + 1,
                dependencies: None,
            })
            .collect();
        let (start, stop, step) = info.default_experiment.unwrap_or((0.0, 1.0, 1e-3));
        ModelDescription {
            fmi_version: "2.0".into(),
            model_name: info.model_name.clone(),
            guid: table.guid(&info.model_identifier),
            description: Some(info.description.clone()),
            generation_tool: Some(format!("gridfmu {}", env!("CARGO_PKG_VERSION"))),
            variable_naming_convention: Some("structured".into()),
            co_simulation: Some(CoSimulation {
                model_identifier: info.model_identifier.clone(),
                can_handle_variable_communication_step_size: Some(true),
                can_be_instantiated_only_once_per_process: Some(false),
                can_not_use_memory_management_functions: Some(true),
                can_get_and_set_fmu_state: Some(info.can_get_set_state),
                can_serialize_fmu_state: Some(info.can_get_set_state),
            }),
            model_exchange: None,
            unit_definitions: Some(UnitDefinitions {
                units: info
                    .units
                    .iter()
                    .map(|u| {
                        let mut b = BaseUnit::default();
                        for (k, e) in &u.base {
                            match *k {
                                "kg" => b.kg = Some(*e),
                                "m" => b.m = Some(*e),
                                "s" => b.s = Some(*e),
                                "A" => b.a = Some(*e),
                                "rad" => b.rad = Some(*e),
                                _ => {}
                            }
                        }
                        if u.factor != 1.0 {
                            b.factor = Some(format_real(u.factor));
                        }
                        UnitXml {
                            name: u.name.clone(),
                            base_unit: Some(b),
                            display_units: u
                                .display
                                .iter()
                                .map(|d| DisplayUnitXml {
                                    name: d.name.clone(),
                                    factor: Some(format_real(d.factor)),
                                    offset: (d.offset != 0.0).then(|| format_real(d.offset)),
                                })
                                .collect(),
                        }
                    })
                    .collect(),
            }),
            log_categories: Some(LogCategories {
                categories: LOG_CATEGORIES
                    .iter()
                    .map(|(n, d)| Category {
                        name: (*n).into(),
                        description: Some((*d).into()),
                    })
                    .collect(),
            }),
            default_experiment: Some(DefaultExperiment {
                start_time: Some(format_real(start)),
                stop_time: Some(format_real(stop)),
                tolerance: None,
                step_size: Some(format_real(step)),
            }),
            model_variables,
            model_structure: ModelStructure {
                outputs: (!outputs.is_empty()).then_some(Unknowns { unknowns: outputs }),
                initial_unknowns: (!initial.is_empty()).then_some(Unknowns { unknowns: initial }),
            },
        }
    }

    /// The XML text (UTF-8, with declaration, two-space indentation).
    pub fn to_xml(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))
            .expect("static root name is valid");
        ser.indent(' ', 2);
        // Serialising plain structs of strings and numbers cannot fail.
        self.serialize(ser)
            .expect("model description serialises to XML");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }

    /// Parse an XML text.
    pub fn from_xml(xml: &str) -> Result<Self, ModelDescriptionError> {
        if too_deep(xml) {
            return Err(ModelDescriptionError::TooDeep);
        }
        // The version first: another version's description (FMI 3.0 has no `guid`) would
        // otherwise fail on a missing field, which says nothing of the reason.
        if let Some(v) = root_fmi_version(xml)
            && v != "2.0"
        {
            return Err(ModelDescriptionError::Version(v.to_string()));
        }
        let md: ModelDescription = quick_xml::de::from_str(xml)
            .map_err(|e| ModelDescriptionError::Parse(e.to_string()))?;
        if md.fmi_version != "2.0" {
            return Err(ModelDescriptionError::Version(md.fmi_version));
        }
        let mut names = std::collections::HashSet::new();
        for v in &md.model_variables.variables {
            if !names.insert(v.name.as_str()) {
                return Err(ModelDescriptionError::DuplicateName(v.name.clone()));
            }
        }
        Ok(md)
    }

    /// A variable by name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
    }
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
        b.real_parameter("Ac[1,1]", -1.5, false);
        b.boolean_parameter("enableVc", true, true);
        let t = b.build(&units).unwrap();
        let info = ModelInfo {
            model_name: "M".into(),
            model_identifier: "M".into(),
            description: "test".into(),
            default_experiment: Some((0.0, 2.0, 0.01)),
            units,
            can_get_set_state: true,
        };
        (info, t)
    }

    #[test]
    fn writes_structure_and_reads_back() {
        let (info, t) = sample();
        let md = ModelDescription::from_table(&info, &t);
        let xml = md.to_xml();
        assert!(xml.starts_with("<?xml"));
        assert!(xml.contains("canHandleVariableCommunicationStepSize=\"true\""));
        assert!(!xml.contains(" = "));
        let back = ModelDescription::from_xml(&xml).unwrap();
        assert_eq!(back, md);
        let outs = &back.model_structure.outputs.as_ref().unwrap().unknowns;
        assert_eq!(outs.len(), 2);
        assert_eq!(outs[0].index, 2);
        assert_eq!(outs[0].dependencies.as_deref(), Some(""));
        assert_eq!(outs[1].dependencies.as_deref(), Some("1"));
        assert_eq!(
            back.variable("Ac[1,1]")
                .unwrap()
                .real
                .as_ref()
                .unwrap()
                .start
                .as_deref(),
            Some("-1.5")
        );
        // CoSimulation precedes UnitDefinitions, which precedes ModelVariables.
        let p = |s: &str| xml.find(s).unwrap();
        assert!(p("<CoSimulation") < p("<UnitDefinitions"));
        assert!(p("<LogCategories") < p("<DefaultExperiment"));
        assert!(p("<DefaultExperiment") < p("<ModelVariables"));
        assert!(p("<ModelVariables") < p("<ModelStructure"));
    }

    #[test]
    fn display_units_are_written_and_read_back() {
        let units = vec![UnitDef::dimensionless("rad").with_display(
            "deg",
            180.0 / std::f64::consts::PI,
            0.0,
        )];
        let mut b = TableBuilder::new();
        b.real_output("delta").unit("rad").display_unit("deg");
        let t = b.build(&units).unwrap();
        let info = ModelInfo {
            model_name: "M".into(),
            model_identifier: "M".into(),
            description: "test".into(),
            default_experiment: None,
            units,
            can_get_set_state: false,
        };
        let xml = ModelDescription::from_table(&info, &t).to_xml();
        assert!(
            xml.contains("<DisplayUnit name=\"deg\" factor=\"57.29577951308232\"/>"),
            "{xml}"
        );
        assert!(xml.contains("displayUnit=\"deg\""), "{xml}");
        let back = ModelDescription::from_xml(&xml).unwrap();
        assert_eq!(back, ModelDescription::from_table(&info, &t));
    }

    #[test]
    fn rejects_other_versions_and_garbage() {
        assert!(ModelDescription::from_xml("<nope/>").is_err());
        let (info, t) = sample();
        let xml = ModelDescription::from_table(&info, &t)
            .to_xml()
            .replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
        assert!(matches!(
            ModelDescription::from_xml(&xml),
            Err(ModelDescriptionError::Version(_))
        ));
        // An FMI 3.0 description (no guid) is refused for its version, not a missing field
        // (the importer reads it with the FMI 3.0 parser, fmi3::model_description).
        let xml3 = crate::fmi3::description::to_xml(&info, &t);
        assert_eq!(root_fmi_version(&xml3), Some("3.0"));
        let e = ModelDescription::from_xml(&xml3).unwrap_err().to_string();
        assert!(
            e.starts_with("fmiVersion is `3.0`: not an FMI 2.0 description"),
            "{e}"
        );
    }

    #[test]
    fn variables_carry_causality_variability_initial_and_base_units() {
        let units = vec![UnitDef {
            name: "rad/s".into(),
            base: vec![("rad", 1), ("s", -1)],
            factor: 1.0,
            display: vec![],
        }];
        let mut b = TableBuilder::new();
        b.real_parameter("K", 2.0, false).unit("rad/s");
        b.boolean_parameter("on", true, true);
        b.integer_parameter("n", 3, true)
            .range(Some(1.0), Some(9.0))
            .describe("order");
        b.real_output("w").unit("rad/s");
        let info = ModelInfo {
            model_name: "M".into(),
            model_identifier: "M".into(),
            description: String::new(),
            default_experiment: None,
            units: units.clone(),
            can_get_set_state: false,
        };
        let xml = ModelDescription::from_table(&info, &b.build(&units).unwrap()).to_xml();
        // FMI 2.0 §2.2.7 attributes, and §2.2.2 <BaseUnit> exponents.
        for want in [
            r#"name="K" valueReference="0" causality="parameter" variability="fixed" initial="exact""#,
            r#"name="on" valueReference="0" causality="parameter" variability="tunable" initial="exact""#,
            r#"name="w" valueReference="1" causality="output" variability="continuous" initial="calculated""#,
            r#"<BaseUnit s="-1" rad="1"/>"#,
            r#"name="n" valueReference="0" description="order" causality="parameter""#,
            r#"<Integer min="1" max="9" start="3"/>"#,
        ] {
            assert!(xml.contains(want), "{want} not in\n{xml}");
        }
    }
}
