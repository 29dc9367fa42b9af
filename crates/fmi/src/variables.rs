//! The variable table: the one declaration of an FMU's interface. The get/set dispatch
//! ([`Values`] and the checks in the instance), the modelDescription.xml and the GUID are all
//! generated from it, so they cannot drift apart.

use std::collections::HashMap;

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum VarType {
    /// fmi2Real
    Real,
    /// fmi2Integer
    Integer,
    /// fmi2Boolean
    Boolean,
    /// fmi2String
    String,
}

impl VarType {
    /// The element name in modelDescription.xml.
    pub fn xml_name(self) -> &'static str {
        match self {
            Self::Real => "Real",
            Self::Integer => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
        }
    }
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    /// Set by the user before initialisation (tunable ones also later).
    Parameter,
    /// Computed from parameters during initialisation.
    CalculatedParameter,
    /// Set by the master at every communication point.
    Input,
    /// Read by the master.
    Output,
    /// Internal, exposed for inspection.
    Local,
}

impl Causality {
    /// The attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// May change at communication points.
    Tunable,
    /// Piecewise constant.
    Discrete,
    /// Continuous in time (Real only).
    Continuous,
}

impl Variability {
    /// The attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed during initialisation; no start value.
    Calculated,
}

impl Initial {
    /// The attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Approx => "approx",
            Self::Calculated => "calculated",
        }
    }
}

/// A start value, typed.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    /// Real start.
    Real(f64),
    /// Integer start.
    Integer(i32),
    /// Boolean start.
    Boolean(bool),
    /// String start.
    String(String),
}

impl Start {
    /// The value as written in the XML.
    pub fn xml_value(&self) -> String {
        match self {
            Self::Real(v) => format_real(*v),
            Self::Integer(v) => v.to_string(),
            Self::Boolean(v) => v.to_string(),
            Self::String(s) => s.clone(),
        }
    }
}

/// Shortest decimal form that reads back to the same f64 (Rust's `Display` guarantees it).
pub fn format_real(v: f64) -> String {
    // XML Schema's xs:double (FMI's type for reals) spells the non-finite values INF, -INF, NaN.
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "INF" } else { "-INF" }.into();
    }
    let s = format!("{v}");
    if s.contains('.') || s.contains('e') {
        s
    } else {
        format!("{s}.0")
    }
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Structured FMI name (`G4.Vc`, `Ac[1,2]`).
    pub name: String,
    /// Value reference, unique within its type.
    pub vr: u32,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`, where the standard allows one (never on inputs).
    pub initial: Option<Initial>,
    /// Unit name (must be declared in the model's unit definitions).
    pub unit: Option<String>,
    /// Default display unit (one of its unit's display units).
    pub display_unit: Option<String>,
    /// Start value (required for inputs and exact/approx variables).
    pub start: Option<Start>,
    /// Lower bound (Real/Integer); values below it are refused by `fmi2Set*`.
    pub min: Option<f64>,
    /// Upper bound.
    pub max: Option<f64>,
    /// Human description.
    pub description: String,
    /// For outputs: names of the inputs they depend on directly (same instant).
    pub depends_on: Vec<String>,
}

/// An array variable of FMI 3.0 (standard 3.0, §2.4.7.5): consecutive scalars of the table,
/// `name[i]` or `name[i,j]` (1-based, the last index varying fastest), seen by an FMI 3.0 host
/// as one variable with dimensions. FMI 2.0 hosts see the scalars.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrayVar {
    /// The array's name (`Ac`).
    pub name: String,
    /// Its dimensions (`[7, 7]`).
    pub dims: Vec<usize>,
    /// 0-based position of its first element in [`VariableTable::variables`].
    pub first: usize,
}

impl ArrayVar {
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.dims.iter().product()
    }

    /// Whether it has no elements (never, in a built table).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The scalar name of element `k` (0-based, row-major): `Ac[1,2]`.
    pub fn element_name(&self, k: usize) -> String {
        let mut idx = vec![0; self.dims.len()];
        let mut rest = k;
        for (i, d) in self.dims.iter().enumerate().rev() {
            idx[i] = rest % d + 1;
            rest /= d;
        }
        let idx: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
        format!("{}[{}]", self.name, idx.join(","))
    }
}

/// A unit with its SI base-unit exponents (`UnitDefinitions`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct UnitDef {
    /// Name, e.g. `pu`, `rad`, `s`, `Hz`, `MW`.
    pub name: String,
    /// (exponent name `kg`/`m`/`s`/`A`/`K`/`mol`/`cd`/`rad`, exponent) pairs; empty = dimensionless.
    pub base: Vec<(&'static str, i32)>,
    /// Factor to SI (e.g. MW: 1e6).
    pub factor: f64,
    /// Display units a tool may show values of this unit in.
    pub display: Vec<DisplayUnit>,
}

/// A display unit (`<DisplayUnit>`, FMI 2.0 §2.2.2 and FMI 3.0 §2.4.3): a value `x` of the unit
/// shows as `factor · x + offset` of it.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayUnit {
    /// Name, e.g. `deg`.
    pub name: String,
    /// Factor (rad → deg: 180/π).
    pub factor: f64,
    /// Offset.
    pub offset: f64,
}

impl UnitDef {
    /// A dimensionless unit (`pu`).
    pub fn dimensionless(name: &str) -> Self {
        Self {
            name: name.into(),
            base: vec![],
            factor: 1.0,
            display: vec![],
        }
    }

    /// The same unit, with a display unit `name` showing `factor · x + offset`.
    pub fn with_display(mut self, name: &str, factor: f64, offset: f64) -> Self {
        self.display.push(DisplayUnit {
            name: name.into(),
            factor,
            offset,
        });
        self
    }
}

/// Static facts about an FMU besides its variables.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: String,
    /// `modelIdentifier` (a C identifier: the binary's file name).
    pub model_identifier: String,
    /// `description`.
    pub description: String,
    /// Default experiment: start, stop, step (s).
    pub default_experiment: Option<(f64, f64, f64)>,
    /// Units used by the variables.
    pub units: Vec<UnitDef>,
    /// `canGetAndSetFMUstate` and `canSerializeFMUstate`.
    pub can_get_set_state: bool,
}

/// Problems found in a table while building it.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TableError {
    /// Two variables with one name.
    #[error("duplicate variable name `{0}`")]
    DuplicateName(String),
    /// An illegal causality/variability/initial combination.
    #[error("variable `{name}`: illegal combination {detail}")]
    IllegalCombination {
        /// Variable.
        name: String,
        /// What is wrong.
        detail: String,
    },
    /// A unit not in the unit definitions.
    #[error("variable `{name}`: unit `{unit}` is not declared")]
    UndeclaredUnit {
        /// Variable.
        name: String,
        /// Unit.
        unit: String,
    },
    /// An array whose elements are not what [`TableBuilder::array`] requires.
    #[error("array `{name}`: {detail}")]
    BadArray {
        /// Array.
        name: String,
        /// What is wrong.
        detail: String,
    },
    /// A dependency naming something that is not an input.
    #[error("output `{name}` depends on `{dep}`, which is not an input")]
    BadDependency {
        /// Output.
        name: String,
        /// Dependency.
        dep: String,
    },
}

/// The table of an FMU's variables, with lookups.
#[derive(Debug, Clone)]
pub struct VariableTable {
    vars: Vec<Variable>,
    by_key: HashMap<(VarType, u32), usize>,
    by_name: HashMap<String, usize>,
    counts: [usize; 4],
    arrays: Vec<ArrayVar>,
    /// For each variable, the array it belongs to (index into `arrays`).
    array_of: Vec<Option<usize>>,
}

fn type_slot(t: VarType) -> usize {
    match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

impl VariableTable {
    /// All variables, in declaration (= XML index) order.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// The variable of a type and value reference.
    pub fn get(&self, ty: VarType, vr: u32) -> Option<&Variable> {
        self.by_key.get(&(ty, vr)).map(|&i| &self.vars[i])
    }

    /// The variable of a name.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.by_name.get(name).map(|&i| &self.vars[i])
    }

    /// The value reference of a name (for model code that knows its own table).
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.by_name(name).map(|v| v.vr)
    }

    /// The 1-based XML index of a variable.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).map(|i| i + 1)
    }

    /// The FMI 3.0 array variables, in declaration order.
    pub fn arrays(&self) -> &[ArrayVar] {
        &self.arrays
    }

    /// The array that variable `index` (0-based, as in [`Self::variables`]) is an element of.
    pub fn array_of(&self, index: usize) -> Option<&ArrayVar> {
        self.array_of
            .get(index)
            .copied()
            .flatten()
            .map(|a| &self.arrays[a])
    }

    /// The array of a name.
    pub fn array_by_name(&self, name: &str) -> Option<&ArrayVar> {
        self.arrays.iter().find(|a| a.name == name)
    }

    /// Number of variables of a type (value references are 0..count).
    pub fn count(&self, ty: VarType) -> usize {
        self.counts[type_slot(ty)]
    }

    /// Fresh storage holding every start value (calculated variables start at zero).
    pub fn initial_values(&self) -> Values {
        let mut v = Values {
            reals: vec![0.0; self.count(VarType::Real)],
            integers: vec![0; self.count(VarType::Integer)],
            booleans: vec![false; self.count(VarType::Boolean)],
            strings: vec![String::new(); self.count(VarType::String)],
        };
        for var in &self.vars {
            let i = var.vr as usize;
            match &var.start {
                Some(Start::Real(x)) => v.reals[i] = *x,
                Some(Start::Integer(x)) => v.integers[i] = *x,
                Some(Start::Boolean(x)) => v.booleans[i] = *x,
                Some(Start::String(x)) => v.strings[i] = x.clone(),
                None => {}
            }
        }
        v
    }

    /// The interface fingerprint the GUID is made from: model identifier, and per variable
    /// its name, type, value reference, causality and variability (not start values).
    pub fn interface_fingerprint(&self, model_identifier: &str) -> String {
        let mut s = format!("gridfmu-fmi2-cs;{model_identifier};");
        for v in &self.vars {
            s.push_str(&format!(
                "{}|{}|{}|{}|{};",
                v.name,
                v.ty.xml_name(),
                v.vr,
                v.causality.xml_name(),
                v.variability.xml_name()
            ));
        }
        // Arrays shape the FMI 3.0 interface only; tables without any keep their fingerprint.
        for a in &self.arrays {
            let dims: Vec<String> = a.dims.iter().map(|d| d.to_string()).collect();
            s.push_str(&format!(
                "array {}[{}]@{};",
                a.name,
                dims.join(","),
                a.first
            ));
        }
        s
    }

    /// The GUID: a name-based (v5) UUID of the interface fingerprint, in braces.
    pub fn guid(&self, model_identifier: &str) -> String {
        let id = uuid::Uuid::new_v5(
            &uuid::Uuid::NAMESPACE_OID,
            self.interface_fingerprint(model_identifier).as_bytes(),
        );
        format!("{{{id}}}")
    }
}

/// The current values of all variables, indexed by value reference within each type.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Values {
    /// Reals.
    pub reals: Vec<f64>,
    /// Integers.
    pub integers: Vec<i32>,
    /// Booleans.
    pub booleans: Vec<bool>,
    /// Strings.
    pub strings: Vec<String>,
}

/// Builds a [`VariableTable`], assigning value references densely per type in declaration
/// order and checking the combinations the standard allows.
#[derive(Debug, Default)]
pub struct TableBuilder {
    vars: Vec<Variable>,
    counts: [u32; 4],
    arrays: Vec<ArrayVar>,
}

/// A handle to the variable just added, to refine it.
pub struct VarBuilder<'a> {
    var: &'a mut Variable,
}

impl VarBuilder<'_> {
    /// Set the unit.
    pub fn unit(self, u: &str) -> Self {
        self.var.unit = Some(u.into());
        self
    }
    /// Set the default display unit (declared with the variable's unit).
    pub fn display_unit(self, u: &str) -> Self {
        self.var.display_unit = Some(u.into());
        self
    }
    /// Set the description.
    pub fn describe(self, d: &str) -> Self {
        self.var.description = d.into();
        self
    }
    /// Set bounds (checked on every set).
    pub fn range(self, min: Option<f64>, max: Option<f64>) -> Self {
        self.var.min = min;
        self.var.max = max;
        self
    }
    /// Declare the inputs an output depends on at the same instant.
    pub fn depends_on(self, inputs: &[&str]) -> Self {
        self.var.depends_on = inputs.iter().map(|s| s.to_string()).collect();
        self
    }
    /// The value reference given to it.
    pub fn vr(&self) -> u32 {
        self.var.vr
    }
}

impl TableBuilder {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    fn push(
        &mut self,
        name: &str,
        ty: VarType,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        start: Option<Start>,
    ) -> VarBuilder<'_> {
        let slot = type_slot(ty);
        let vr = self.counts[slot];
        self.counts[slot] += 1;
        self.vars.push(Variable {
            name: name.into(),
            vr,
            ty,
            causality,
            variability,
            initial,
            unit: None,
            display_unit: None,
            start,
            min: None,
            max: None,
            description: String::new(),
            depends_on: vec![],
        });
        let var = self.vars.last_mut().expect("just pushed");
        VarBuilder { var }
    }

    /// A Real input (continuous, with a start value).
    pub fn real_input(&mut self, name: &str, start: f64) -> VarBuilder<'_> {
        self.push(
            name,
            VarType::Real,
            Causality::Input,
            Variability::Continuous,
            None,
            Some(Start::Real(start)),
        )
    }
    /// A Real output computed by the model (initial calculated: no start).
    pub fn real_output(&mut self, name: &str) -> VarBuilder<'_> {
        self.push(
            name,
            VarType::Real,
            Causality::Output,
            Variability::Continuous,
            Some(Initial::Calculated),
            None,
        )
    }
    /// A Real parameter; `tunable` ones may change after initialisation.
    pub fn real_parameter(&mut self, name: &str, start: f64, tunable: bool) -> VarBuilder<'_> {
        let var = if tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        self.push(
            name,
            VarType::Real,
            Causality::Parameter,
            var,
            Some(Initial::Exact),
            Some(Start::Real(start)),
        )
    }
    /// A Boolean parameter.
    pub fn boolean_parameter(&mut self, name: &str, start: bool, tunable: bool) -> VarBuilder<'_> {
        let var = if tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        self.push(
            name,
            VarType::Boolean,
            Causality::Parameter,
            var,
            Some(Initial::Exact),
            Some(Start::Boolean(start)),
        )
    }
    /// An Integer parameter.
    pub fn integer_parameter(&mut self, name: &str, start: i32, tunable: bool) -> VarBuilder<'_> {
        let var = if tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        self.push(
            name,
            VarType::Integer,
            Causality::Parameter,
            var,
            Some(Initial::Exact),
            Some(Start::Integer(start)),
        )
    }
    /// A Boolean output (discrete, calculated).
    pub fn boolean_output(&mut self, name: &str) -> VarBuilder<'_> {
        self.push(
            name,
            VarType::Boolean,
            Causality::Output,
            Variability::Discrete,
            Some(Initial::Calculated),
            None,
        )
    }
    /// An Integer constant, readable but never settable (structural facts such as an order).
    pub fn integer_constant(&mut self, name: &str, value: i32) -> VarBuilder<'_> {
        self.push(
            name,
            VarType::Integer,
            Causality::Local,
            Variability::Constant,
            Some(Initial::Exact),
            Some(Start::Integer(value)),
        )
    }

    /// Declare the last `dims.iter().product()` variables added an FMI 3.0 array `name` of
    /// these dimensions. They must be named `name[i,…]` in row-major order and share type,
    /// causality, variability, initial and unit ([`Self::build`] checks).
    pub fn array(&mut self, name: &str, dims: &[usize]) -> &mut Self {
        let len: usize = dims.iter().product();
        self.arrays.push(ArrayVar {
            name: name.into(),
            dims: dims.to_vec(),
            // An impossible position if too few variables precede: `build` refuses it.
            first: self.vars.len().checked_sub(len).unwrap_or(usize::MAX),
        });
        self
    }

    fn check_array(&self, a: &ArrayVar, taken: &mut [bool]) -> Result<(), TableError> {
        let bad = |detail: String| {
            Err(TableError::BadArray {
                name: a.name.clone(),
                detail,
            })
        };
        if a.dims.is_empty() || a.is_empty() {
            return bad("needs at least one dimension, none of size 0".into());
        }
        if a.first == usize::MAX {
            return bad(format!("has {} elements, more than were declared", a.len()));
        }
        let elems = &self.vars[a.first..a.first + a.len()];
        let head = &elems[0];
        if head.ty == VarType::String {
            return bad("String arrays are not offered".into());
        }
        for (k, v) in elems.iter().enumerate() {
            if v.name != a.element_name(k) {
                return bad(format!(
                    "element {} is `{}`, expected `{}`",
                    k + 1,
                    v.name,
                    a.element_name(k)
                ));
            }
            if (v.ty, v.causality, v.variability, v.initial, &v.unit)
                != (
                    head.ty,
                    head.causality,
                    head.variability,
                    head.initial,
                    &head.unit,
                )
            {
                return bad(format!(
                    "`{}` differs from `{}` in type, causality, variability, initial or unit",
                    v.name, head.name
                ));
            }
            if std::mem::replace(&mut taken[a.first + k], true) {
                return bad(format!(
                    "`{}` is already an element of another array",
                    v.name
                ));
            }
        }
        if self.vars.iter().any(|v| v.name == a.name) {
            return bad("a scalar variable has the same name".into());
        }
        Ok(())
    }

    /// Check the table against the standard's rules and the declared units.
    pub fn build(self, units: &[UnitDef]) -> Result<VariableTable, TableError> {
        let mut taken = vec![false; self.vars.len()];
        let mut array_of = vec![None; self.vars.len()];
        for (n, a) in self.arrays.iter().enumerate() {
            self.check_array(a, &mut taken)?;
            for slot in &mut array_of[a.first..a.first + a.len()] {
                *slot = Some(n);
            }
        }
        let mut by_name = HashMap::new();
        let mut by_key = HashMap::new();
        for (i, v) in self.vars.iter().enumerate() {
            if by_name.insert(v.name.clone(), i).is_some() {
                return Err(TableError::DuplicateName(v.name.clone()));
            }
            by_key.insert((v.ty, v.vr), i);
            check_combination(v)?;
            if let Some(u) = &v.unit
                && !units.iter().any(|d| &d.name == u)
            {
                return Err(TableError::UndeclaredUnit {
                    name: v.name.clone(),
                    unit: u.clone(),
                });
            }
            if let Some(d) = &v.display_unit {
                let declared = units
                    .iter()
                    .filter(|u| Some(&u.name) == v.unit.as_ref())
                    .any(|u| u.display.iter().any(|x| &x.name == d));
                if !declared {
                    return Err(TableError::UndeclaredUnit {
                        name: v.name.clone(),
                        unit: format!("{d} (a display unit of {:?})", v.unit),
                    });
                }
            }
        }
        for v in &self.vars {
            for d in &v.depends_on {
                let ok = by_name
                    .get(d)
                    .map(|&i| self.vars[i].causality == Causality::Input)
                    .unwrap_or(false);
                if !ok {
                    return Err(TableError::BadDependency {
                        name: v.name.clone(),
                        dep: d.clone(),
                    });
                }
            }
        }
        Ok(VariableTable {
            counts: self.counts.map(|c| c as usize),
            vars: self.vars,
            by_key,
            by_name,
            arrays: self.arrays,
            array_of,
        })
    }
}

/// The legal causality/variability/initial triples of FMI 2.0 (standard, section 2.2.7),
/// restricted to those this builder produces.
fn check_combination(v: &Variable) -> Result<(), TableError> {
    use Causality as C;
    use Variability as V;
    let bad = |detail: &str| {
        Err(TableError::IllegalCombination {
            name: v.name.clone(),
            detail: detail.into(),
        })
    };
    match (v.causality, v.variability, v.initial) {
        (C::Parameter, V::Fixed | V::Tunable, Some(Initial::Exact)) => {}
        (C::Input, V::Continuous | V::Discrete, None) => {}
        (C::Output, V::Continuous | V::Discrete, Some(_)) => {}
        (C::Local | C::Output, V::Constant, Some(Initial::Exact)) => {}
        (
            C::CalculatedParameter,
            V::Fixed | V::Tunable,
            Some(Initial::Calculated | Initial::Approx),
        ) => {}
        (C::Local, V::Fixed | V::Tunable | V::Continuous | V::Discrete, Some(_)) => {}
        _ => return bad("of causality, variability and initial"),
    }
    if v.variability == V::Continuous && v.ty != VarType::Real {
        return bad("continuous variability on a non-Real variable");
    }
    let needs_start = v.causality == C::Input
        || matches!(v.initial, Some(Initial::Exact) | Some(Initial::Approx));
    if needs_start != v.start.is_some() {
        return bad(if needs_start {
            "missing start value"
        } else {
            "start value on a calculated variable"
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn units() -> Vec<UnitDef> {
        vec![UnitDef::dimensionless("pu")]
    }

    #[test]
    fn value_references_are_dense_per_type() {
        let mut b = TableBuilder::new();
        b.real_input("u", 0.0);
        b.boolean_parameter("on", true, true);
        b.real_output("y");
        let t = b.build(&units()).unwrap();
        assert_eq!(t.vr("u"), Some(0));
        assert_eq!(t.vr("y"), Some(1));
        assert_eq!(t.vr("on"), Some(0));
        assert_eq!(t.count(VarType::Real), 2);
        assert_eq!(t.index_of("y"), Some(3));
    }

    #[test]
    fn a_display_unit_must_belong_to_the_unit() {
        let units = vec![
            UnitDef::dimensionless("rad").with_display("deg", 57.3, 0.0),
            UnitDef::dimensionless("pu"),
        ];
        let mut b = TableBuilder::new();
        b.real_output("x").unit("pu").display_unit("deg");
        let err = b.build(&units).unwrap_err();
        assert!(matches!(err, TableError::UndeclaredUnit { .. }), "{err}");
        let mut b = TableBuilder::new();
        b.real_output("x").unit("rad").display_unit("deg");
        assert!(b.build(&units).is_ok());
    }

    #[test]
    fn guid_changes_with_interface_not_with_start_values() {
        let make = |start: f64, extra: bool| {
            let mut b = TableBuilder::new();
            b.real_parameter("k", start, false);
            if extra {
                b.real_output("y");
            }
            b.build(&units()).unwrap().guid("M")
        };
        assert_eq!(make(1.0, false), make(2.0, false));
        assert_ne!(make(1.0, false), make(1.0, true));
        assert!(make(1.0, false).starts_with('{'));
    }

    #[test]
    fn rejects_duplicates_units_and_dependencies() {
        let mut b = TableBuilder::new();
        b.real_input("u", 0.0);
        b.real_output("u");
        assert_eq!(
            b.build(&units()).unwrap_err(),
            TableError::DuplicateName("u".into())
        );
        let mut b = TableBuilder::new();
        b.real_input("u", 0.0).unit("MW");
        assert!(matches!(
            b.build(&units()),
            Err(TableError::UndeclaredUnit { .. })
        ));
        let mut b = TableBuilder::new();
        b.real_parameter("k", 1.0, false);
        b.real_output("y").depends_on(&["k"]);
        assert!(matches!(
            b.build(&units()),
            Err(TableError::BadDependency { .. })
        ));
    }

    #[test]
    fn format_real_round_trips() {
        for x in [0.0, 1.0, -0.5, 1e-300, 123456.789, std::f64::consts::PI] {
            assert_eq!(format_real(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(format_real(2.0), "2.0");
    }

    #[test]
    fn non_finite_reals_are_written_without_a_fraction() {
        // A ".0" appended to "inf" or "NaN" would not read back.
        for x in [f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(format_real(x).parse::<f64>().unwrap(), x);
        }
        // As XML Schema's xs:double spells them.
        assert_eq!(
            [f64::INFINITY, f64::NEG_INFINITY, f64::NAN].map(format_real),
            ["INF", "-INF", "NaN"]
        );
        assert!(format_real(f64::NAN).parse::<f64>().unwrap().is_nan());
        assert_eq!(format_real(-3.0), "-3.0");
        assert_eq!(format_real(1e300).parse::<f64>().unwrap(), 1e300);
    }

    #[test]
    fn type_names_are_the_xml_elements_of_fmi2() {
        // FMI 2.0 §2.2.7: <Real>, <Integer>, <Boolean>, <String> (and <Enumeration>, unused).
        let names = [
            (VarType::Real, "Real"),
            (VarType::Integer, "Integer"),
            (VarType::Boolean, "Boolean"),
            (VarType::String, "String"),
        ];
        for (t, n) in names {
            assert_eq!(t.xml_name(), n);
        }
    }

    #[test]
    fn a_builder_knows_its_value_reference_and_arrays_their_size() {
        let mut b = TableBuilder::new();
        assert_eq!(b.real_input("u", 0.0).vr(), 0);
        assert_eq!(b.real_output("y").vr(), 1);
        assert_eq!(b.integer_parameter("n", 1, false).vr(), 0);
        assert_eq!(b.real_output("z").vr(), 2);
        let a = |dims: Vec<usize>| ArrayVar {
            name: "A".into(),
            dims,
            first: 0,
        };
        assert_eq!((a(vec![2, 3]).len(), a(vec![2, 3]).is_empty()), (6, false));
        assert!(a(vec![3, 0]).is_empty());
        // Row-major, 1-based, the last index fastest (FMI 3.0 §2.4.7.5).
        assert_eq!(a(vec![2, 3]).element_name(4), "A[2,2]");
    }
}
