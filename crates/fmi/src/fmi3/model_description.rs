//! Reading an FMI 3.0 modelDescription.xml (standard 3.0, §2.4 and §4.4): the serde form
//! (quick-xml) of the schema subset a co-simulation importer needs, from gridfmu's writer
//! ([`super::description`]) or any other FMI 3.0 exporter. Elements and attributes it does not
//! name (type definitions, annotations, terminals, Clock attributes, …) are ignored.
//!
//! Variables are typed elements (`<Float64>`, `<Int32>`, …, `<Clock>`) in document order; an
//! array variable has `<Dimension start="N"/>` or `<Dimension valueReference="…"/>` children
//! (the latter names a structural parameter whose start value is the extent), and its start
//! values are one space-separated list (String and Binary: `<Start value="…"/>` children).
//! Value references are unique across types.

use serde::Deserialize;

use crate::model_description::{
    DefaultExperiment, LogCategories, MAX_XML_DEPTH, UnitDefinitions, root_fmi_version, too_deep,
};

/// The most values one array variable may hold (16 Mi): a larger one is refused at parsing,
/// before an importer allocates buffers for it.
pub const MAX_ARRAY_VALUES: u64 = 1 << 24;

/// Root element.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    /// "3.0" (or a later 3.x).
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// Model name.
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// The token the instantiate functions check (FMI 2.0's guid).
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    /// Description.
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
    /// Generating tool.
    #[serde(rename = "@generationTool", default)]
    pub generation_tool: Option<String>,
    /// flat or structured.
    #[serde(rename = "@variableNamingConvention", default)]
    pub variable_naming_convention: Option<String>,
    /// Co-simulation capabilities.
    #[serde(rename = "CoSimulation", default)]
    pub co_simulation: Option<CoSimulation>,
    /// Model exchange (only read, to tell the user a model-exchange-only FMU is not supported).
    #[serde(rename = "ModelExchange", default)]
    pub model_exchange: Option<Interface>,
    /// Scheduled execution (only read, as model exchange).
    #[serde(rename = "ScheduledExecution", default)]
    pub scheduled_execution: Option<Interface>,
    /// Units (FMI 2.0's form; FMI 3.0's extra base units and display units are ignored).
    #[serde(rename = "UnitDefinitions", default)]
    pub unit_definitions: Option<UnitDefinitions>,
    /// Log categories.
    #[serde(rename = "LogCategories", default)]
    pub log_categories: Option<LogCategories>,
    /// Default experiment.
    #[serde(rename = "DefaultExperiment", default)]
    pub default_experiment: Option<DefaultExperiment>,
    /// Variables.
    #[serde(rename = "ModelVariables", default)]
    pub model_variables: ModelVariables,
    /// Structure.
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>`.
#[derive(Debug, Clone, Deserialize, PartialEq, Default)]
pub struct CoSimulation {
    /// Binary name.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// Whether the FMU needs an external tool.
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: Option<bool>,
    /// Whether only one instance may live in a process.
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    /// FMU state get/set.
    #[serde(rename = "@canGetAndSetFMUState", default)]
    pub can_get_and_set_fmu_state: Option<bool>,
    /// FMU state serialisation.
    #[serde(rename = "@canSerializeFMUState", default)]
    pub can_serialize_fmu_state: Option<bool>,
    /// Whether the step may vary.
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: Option<bool>,
    /// The FMU's own fixed step, if it has one (s).
    #[serde(rename = "@fixedInternalStepSize", default)]
    pub fixed_internal_step_size: Option<f64>,
    /// Whether the FMU supports event mode in co-simulation.
    #[serde(rename = "@hasEventMode", default)]
    pub has_event_mode: Option<bool>,
    /// Whether it calls the intermediate-update callback.
    #[serde(rename = "@providesIntermediateUpdate", default)]
    pub provides_intermediate_update: Option<bool>,
    /// Whether fmi3DoStep may return early on its own.
    #[serde(rename = "@mightReturnEarlyFromDoStep", default)]
    pub might_return_early_from_do_step: Option<bool>,
    /// Whether it can return early when the importer asks in the intermediate update.
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate", default)]
    pub can_return_early_after_intermediate_update: Option<bool>,
}

/// `<ModelExchange>` or `<ScheduledExecution>` (read only).
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub struct Interface {
    /// Binary name.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
}

/// The type of a variable: the name of its element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[allow(missing_docs)]
pub enum Fmi3Type {
    Float32,
    #[default]
    Float64,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
    Enumeration,
    Clock,
}

impl Fmi3Type {
    /// The element name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Float32 => "Float32",
            Self::Float64 => "Float64",
            Self::Int8 => "Int8",
            Self::UInt8 => "UInt8",
            Self::Int16 => "Int16",
            Self::UInt16 => "UInt16",
            Self::Int32 => "Int32",
            Self::UInt32 => "UInt32",
            Self::Int64 => "Int64",
            Self::UInt64 => "UInt64",
            Self::Boolean => "Boolean",
            Self::String => "String",
            Self::Binary => "Binary",
            Self::Enumeration => "Enumeration",
            Self::Clock => "Clock",
        }
    }

    /// Whether its start values are children (`<Start value=…/>`) rather than an attribute.
    fn start_in_children(self) -> bool {
        matches!(self, Self::String | Self::Binary)
    }
}

/// One variable (any type; an array if it has dimensions).
#[derive(Debug, Clone, Deserialize, PartialEq, Default)]
pub struct Variable {
    /// Its type (the element's name; set after parsing).
    #[serde(skip)]
    pub ty: Fmi3Type,
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Value reference (unique across types).
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Description.
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
    /// Causality (default local).
    #[serde(rename = "@causality", default)]
    pub causality: Option<String>,
    /// Variability (default continuous for floats, discrete for the others).
    #[serde(rename = "@variability", default)]
    pub variability: Option<String>,
    /// Initial.
    #[serde(rename = "@initial", default)]
    pub initial: Option<String>,
    /// Declared type.
    #[serde(rename = "@declaredType", default)]
    pub declared_type: Option<String>,
    /// Unit.
    #[serde(rename = "@unit", default)]
    pub unit: Option<String>,
    /// Minimum.
    #[serde(rename = "@min", default)]
    pub min: Option<String>,
    /// Maximum.
    #[serde(rename = "@max", default)]
    pub max: Option<String>,
    /// Start value(s) of a numeric, Boolean or Enumeration variable: one value, or an array's
    /// space-separated list.
    #[serde(rename = "@start", default)]
    pub start: Option<String>,
    /// Start values of a String or Binary variable.
    #[serde(rename = "Start", default)]
    pub start_elements: Vec<StartValue>,
    /// Dimensions of an array variable (none for a scalar).
    #[serde(rename = "Dimension", default)]
    pub dimensions: Vec<Dimension>,
}

/// `<Start value="…"/>` of a String or Binary variable.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub struct StartValue {
    /// The value.
    #[serde(rename = "@value")]
    pub value: String,
}

/// `<Dimension>`: a fixed extent, or the value reference of the structural parameter holding it.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub struct Dimension {
    /// Fixed extent.
    #[serde(rename = "@start", default)]
    pub start: Option<u64>,
    /// Structural parameter giving the extent.
    #[serde(rename = "@valueReference", default)]
    pub value_reference: Option<u32>,
}

impl Variable {
    /// The causality (default `local`).
    pub fn causality(&self) -> &str {
        self.causality.as_deref().unwrap_or("local")
    }

    /// Whether it is an array variable.
    pub fn is_array(&self) -> bool {
        !self.dimensions.is_empty()
    }

    /// Its start values, in order (empty if it has none).
    pub fn start_values(&self) -> Vec<String> {
        if self.ty.start_in_children() {
            self.start_elements
                .iter()
                .map(|s| s.value.clone())
                .collect()
        } else {
            self.start
                .as_deref()
                .map(|s| s.split_ascii_whitespace().map(str::to_string).collect())
                .unwrap_or_default()
        }
    }
}

/// `<ModelVariables>`: the variables in document order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelVariables {
    /// Variables.
    pub variables: Vec<Variable>,
}

/// A child of `<ModelVariables>`.
#[derive(Deserialize)]
enum Element {
    Float32(Variable),
    Float64(Variable),
    Int8(Variable),
    UInt8(Variable),
    Int16(Variable),
    UInt16(Variable),
    Int32(Variable),
    UInt32(Variable),
    Int64(Variable),
    UInt64(Variable),
    Boolean(Variable),
    String(Variable),
    Binary(Variable),
    Enumeration(Variable),
    Clock(Variable),
    /// Anything else (an element of a later version, a vendor's): ignored.
    #[serde(other)]
    Other,
}

#[derive(Deserialize, Default)]
struct RawModelVariables {
    #[serde(rename = "$value", default)]
    elements: Vec<Element>,
}

impl<'de> Deserialize<'de> for ModelVariables {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use Fmi3Type as T;
        let raw = RawModelVariables::deserialize(d)?;
        let variables = raw
            .elements
            .into_iter()
            .filter_map(|e| {
                let (ty, mut v) = match e {
                    Element::Float32(v) => (T::Float32, v),
                    Element::Float64(v) => (T::Float64, v),
                    Element::Int8(v) => (T::Int8, v),
                    Element::UInt8(v) => (T::UInt8, v),
                    Element::Int16(v) => (T::Int16, v),
                    Element::UInt16(v) => (T::UInt16, v),
                    Element::Int32(v) => (T::Int32, v),
                    Element::UInt32(v) => (T::UInt32, v),
                    Element::Int64(v) => (T::Int64, v),
                    Element::UInt64(v) => (T::UInt64, v),
                    Element::Boolean(v) => (T::Boolean, v),
                    Element::String(v) => (T::String, v),
                    Element::Binary(v) => (T::Binary, v),
                    Element::Enumeration(v) => (T::Enumeration, v),
                    Element::Clock(v) => (T::Clock, v),
                    Element::Other => return None,
                };
                v.ty = ty;
                Some(v)
            })
            .collect();
        Ok(Self { variables })
    }
}

/// `<ModelStructure>`.
#[derive(Debug, Clone, Deserialize, PartialEq, Default)]
pub struct ModelStructure {
    /// Outputs.
    #[serde(rename = "Output", default)]
    pub outputs: Vec<Unknown>,
    /// Derivatives of continuous states (model exchange).
    #[serde(rename = "ContinuousStateDerivative", default)]
    pub continuous_state_derivatives: Vec<Unknown>,
    /// Clocked states.
    #[serde(rename = "ClockedState", default)]
    pub clocked_states: Vec<Unknown>,
    /// Initial unknowns.
    #[serde(rename = "InitialUnknown", default)]
    pub initial_unknowns: Vec<Unknown>,
    /// Event indicators.
    #[serde(rename = "EventIndicator", default)]
    pub event_indicators: Vec<Unknown>,
}

/// `<Output>`, `<InitialUnknown>`, …: a value reference and what it depends on.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub struct Unknown {
    /// Value reference of the unknown.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Space-separated value references it depends on; `""` for none, absent for all.
    #[serde(rename = "@dependencies", default)]
    pub dependencies: Option<String>,
    /// How it depends on each.
    #[serde(rename = "@dependenciesKind", default)]
    pub dependencies_kind: Option<String>,
}

impl Unknown {
    /// The value references it depends on (`None`: the description does not say, so it may
    /// depend on every input).
    pub fn dependencies(&self) -> Option<Result<Vec<u32>, std::num::ParseIntError>> {
        self.dependencies
            .as_deref()
            .map(|d| d.split_ascii_whitespace().map(str::parse).collect())
    }
}

/// Errors reading an FMI 3.0 modelDescription.xml.
#[derive(Debug, thiserror::Error)]
pub enum ModelDescriptionError {
    /// Not parseable as FMI 3.0 XML.
    #[error("modelDescription.xml is not valid FMI 3.0: {0}")]
    Parse(String),
    /// Wrong version.
    #[error("fmiVersion is `{0}`: not an FMI 3.0 description")]
    Version(String),
    /// Elements nested deeper than [`MAX_XML_DEPTH`].
    #[error("modelDescription.xml has elements nested deeper than {MAX_XML_DEPTH}")]
    TooDeep,
    /// Two variables of one name.
    #[error("modelDescription.xml: the variable `{0}` is declared twice")]
    DuplicateName(String),
    /// Two variables of one value reference (FMI 3.0's are unique across types, §2.4.7).
    #[error("modelDescription.xml: `{first}` and `{second}` share the value reference {vr}")]
    DuplicateValueReference {
        /// The value reference.
        vr: u32,
        /// The first variable.
        first: String,
        /// The second.
        second: String,
    },
    /// More than one independent variable (§2.4.7.4).
    #[error("modelDescription.xml: `{0}` and `{1}` are both causality=\"independent\"")]
    TwoIndependent(String, String),
    /// A value reference that names no variable.
    #[error("modelDescription.xml: {what} refers to value reference {vr}, which no variable has")]
    UnknownReference {
        /// Where it appears.
        what: String,
        /// The value reference.
        vr: u32,
    },
    /// A dimension that gives no extent, or too large an array.
    #[error("modelDescription.xml: array variable `{name}`: {why}")]
    Dimension {
        /// The variable.
        name: String,
        /// What is wrong.
        why: String,
    },
}

impl ModelDescription {
    /// Parse an XML text (at most [`MAX_XML_DEPTH`] deep; names and value references unique;
    /// every value reference of a dimension or the model structure a variable's; every array
    /// within [`MAX_ARRAY_VALUES`]).
    pub fn from_xml(xml: &str) -> Result<Self, ModelDescriptionError> {
        if too_deep(xml) {
            return Err(ModelDescriptionError::TooDeep);
        }
        let is3 = |v: &str| v == "3.0" || v.starts_with("3.");
        if let Some(v) = root_fmi_version(xml)
            && !is3(v)
        {
            return Err(ModelDescriptionError::Version(v.to_string()));
        }
        let md: ModelDescription = quick_xml::de::from_str(xml)
            .map_err(|e| ModelDescriptionError::Parse(e.to_string()))?;
        if !is3(&md.fmi_version) {
            return Err(ModelDescriptionError::Version(md.fmi_version));
        }
        md.check()?;
        Ok(md)
    }

    fn check(&self) -> Result<(), ModelDescriptionError> {
        use std::collections::HashMap;
        let vars = &self.model_variables.variables;
        let mut names = std::collections::HashSet::new();
        let mut vrs: HashMap<u32, &str> = HashMap::new();
        let mut independent: Option<&str> = None;
        for v in vars {
            if !names.insert(v.name.as_str()) {
                return Err(ModelDescriptionError::DuplicateName(v.name.clone()));
            }
            if let Some(first) = vrs.insert(v.value_reference, &v.name) {
                return Err(ModelDescriptionError::DuplicateValueReference {
                    vr: v.value_reference,
                    first: first.to_string(),
                    second: v.name.clone(),
                });
            }
            if v.causality() == "independent" {
                if let Some(first) = independent {
                    return Err(ModelDescriptionError::TwoIndependent(
                        first.to_string(),
                        v.name.clone(),
                    ));
                }
                independent = Some(&v.name);
            }
        }
        for v in vars.iter().filter(|v| v.is_array()) {
            self.value_count(v)?;
        }
        let s = &self.model_structure;
        for (what, list) in [
            ("<Output>", &s.outputs),
            (
                "<ContinuousStateDerivative>",
                &s.continuous_state_derivatives,
            ),
            ("<ClockedState>", &s.clocked_states),
            ("<InitialUnknown>", &s.initial_unknowns),
            ("<EventIndicator>", &s.event_indicators),
        ] {
            for u in list {
                let unknown = |vr| ModelDescriptionError::UnknownReference {
                    what: what.to_string(),
                    vr,
                };
                if !vrs.contains_key(&u.value_reference) {
                    return Err(unknown(u.value_reference));
                }
                match u.dependencies() {
                    None => {}
                    Some(Err(e)) => {
                        return Err(ModelDescriptionError::Parse(format!(
                            "{what} of value reference {}: dependencies: {e}",
                            u.value_reference
                        )));
                    }
                    Some(Ok(deps)) => {
                        if let Some(&d) = deps.iter().find(|d| !vrs.contains_key(d)) {
                            return Err(ModelDescriptionError::UnknownReference {
                                what: format!("the dependencies of {what} {}", u.value_reference),
                                vr: d,
                            });
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// A variable by name.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
    }

    /// A variable by value reference.
    pub fn by_value_reference(&self, vr: u32) -> Option<&Variable> {
        self.model_variables
            .variables
            .iter()
            .find(|v| v.value_reference == vr)
    }

    /// The independent variable (`time`), if declared.
    pub fn independent(&self) -> Option<&Variable> {
        self.model_variables
            .variables
            .iter()
            .find(|v| v.causality() == "independent")
    }

    /// How many values `v` holds: 1 for a scalar, the product of the extents for an array (an
    /// extent given by value reference is the start value of that structural parameter).
    pub fn value_count(&self, v: &Variable) -> Result<usize, ModelDescriptionError> {
        let bad = |why: String| ModelDescriptionError::Dimension {
            name: v.name.clone(),
            why,
        };
        let mut n: u64 = 1;
        for (k, d) in v.dimensions.iter().enumerate() {
            let extent = match (d.start, d.value_reference) {
                (Some(s), None) => s,
                (None, Some(vr)) => {
                    let p = self.by_value_reference(vr).ok_or_else(|| {
                        ModelDescriptionError::UnknownReference {
                            what: format!("dimension {} of `{}`", k + 1, v.name),
                            vr,
                        }
                    })?;
                    let starts = p.start_values();
                    match starts.as_slice() {
                        [s] => s.parse::<u64>().map_err(|_| {
                            bad(format!(
                                "dimension {} is `{}`, whose start `{s}` is not an extent",
                                k + 1,
                                p.name
                            ))
                        })?,
                        _ => {
                            return Err(bad(format!(
                                "dimension {} is `{}`, which has no single start value",
                                k + 1,
                                p.name
                            )));
                        }
                    }
                }
                _ => {
                    return Err(bad(format!(
                        "dimension {} must have exactly one of start and valueReference",
                        k + 1
                    )));
                }
            };
            n = n
                .checked_mul(extent)
                .filter(|&n| n <= MAX_ARRAY_VALUES)
                .ok_or_else(|| {
                    bad(format!(
                        "more than {MAX_ARRAY_VALUES} values, beyond what the importer reads"
                    ))
                })?;
        }
        Ok(n as usize)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checked_in(model: &str) -> String {
        let p = format!(
            "{}/../../modelDescription/fmi3/{model}.xml",
            env!("CARGO_MANIFEST_DIR")
        );
        std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"))
    }

    #[test]
    fn reads_the_checked_in_descriptions_of_our_writer() {
        for model in ["NewEngland39", "RobustExcitation", "Ieee421Baseline"] {
            let xml = checked_in(model);
            let md = ModelDescription::from_xml(&xml).unwrap_or_else(|e| panic!("{model}: {e}"));
            assert_eq!(md.fmi_version, "3.0");
            assert_eq!(md.model_name, model);
            assert!(md.instantiation_token.starts_with('{'), "{model}");
            let cs = md.co_simulation.as_ref().unwrap();
            assert_eq!(cs.model_identifier, model);
            assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
            assert_eq!(cs.can_serialize_fmu_state, Some(true));
            assert_eq!(cs.has_event_mode, Some(false));
            assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
            assert_eq!(md.log_categories.as_ref().unwrap().categories.len(), 5);
            assert!(md.default_experiment.is_some());
            assert!(!md.unit_definitions.as_ref().unwrap().units.is_empty());
            let time = md.independent().unwrap();
            assert_eq!((time.name.as_str(), time.value_reference), ("time", 0));
            assert_eq!(time.ty, Fmi3Type::Float64);
            // Every variable counted in the text is read, in order.
            let n = xml.matches(" valueReference=\"").count()
                - md.model_structure.outputs.len()
                - md.model_structure.initial_unknowns.len();
            assert_eq!(md.model_variables.variables.len(), n, "{model}");
            assert!(!md.model_structure.outputs.is_empty());
            // Each variable counts as many values as its dimensions say (1 for the scalars).
            for v in &md.model_variables.variables {
                let n = md.value_count(v).unwrap();
                let starts = v.start_values().len();
                assert!(
                    starts == 0 || starts == n,
                    "{}: {starts} starts of {n}",
                    v.name
                );
            }
        }
        let ctrl = ModelDescription::from_xml(&checked_in("RobustExcitation")).unwrap();
        let order = ctrl.variable("order").unwrap();
        assert_eq!(order.ty, Fmi3Type::Int32);
        // The default export's controller: the enhanced one, order 9 (the integral and the
        // observer of the augmented 8-state design model), whose Vc depends on dVtr.
        assert_eq!(order.start_values(), ["9"]);
        let vc = ctrl.variable("G4.Vc").unwrap();
        let dvtr = ctrl.variable("G4.dVtr").unwrap().value_reference;
        let out_vc = ctrl
            .model_structure
            .outputs
            .iter()
            .find(|o| o.value_reference == vc.value_reference)
            .unwrap();
        assert_eq!(out_vc.dependencies().unwrap().unwrap(), [dvtr]);
        let vs = ctrl.variable("G2.Vs").unwrap();
        let out = ctrl
            .model_structure
            .outputs
            .iter()
            .find(|o| o.value_reference == vs.value_reference)
            .unwrap();
        let dom = ctrl.variable("G2.dOmega").unwrap().value_reference;
        assert_eq!(out.dependencies().unwrap().unwrap(), [dom]);
        let plant = ModelDescription::from_xml(&checked_in("NewEngland39")).unwrap();
        let los = plant.variable("lossOfSynchronism").unwrap();
        assert_eq!((los.ty, los.causality()), (Fmi3Type::Boolean, "output"));
    }

    const HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="A" instantiationToken="{t}">
  <CoSimulation modelIdentifier="A" canGetAndSetFMUState="true" hasEventMode="false"/>
"#;

    fn doc(vars: &str, structure: &str) -> String {
        format!(
            "{HEAD}  <ModelVariables>\n{vars}\n  </ModelVariables>\n  <ModelStructure>{structure}</ModelStructure>\n</fmiModelDescription>\n"
        )
    }

    #[test]
    fn reads_arrays_every_type_and_ignores_unknown_elements() {
        let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="A" instantiationToken="{t}" vendorAttribute="x">
  <CoSimulation modelIdentifier="A" canGetAndSetFMUState="true" canSerializeFMUState="false" hasEventMode="true" fixedInternalStepSize="0.001"/>
  <UnitDefinitions><Unit name="K"><BaseUnit K="1"/><DisplayUnit name="degC" offset="-273.15"/></Unit></UnitDefinitions>
  <TypeDefinitions><Float64Type name="T" unit="K"/></TypeDefinitions>
  <LogCategories><Category name="logAll"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <VendorThing><Deep><Deeper/></Deep></VendorThing>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="3"/>
    <Float64 name="Ac" valueReference="6" causality="parameter" variability="fixed" start="1 2 3 4 5 6">
      <Dimension start="2"/>
      <Dimension valueReference="1"/>
    </Float64>
    <Float32 name="f" valueReference="7" causality="output"><Annotations><Annotation type="x"/></Annotations></Float32>
    <Int8 name="i8" valueReference="8"/>
    <UInt8 name="u8" valueReference="9"/>
    <Int16 name="i16" valueReference="10"/>
    <UInt16 name="u16" valueReference="11"/>
    <Int32 name="i32" valueReference="12" start="-4"/>
    <UInt32 name="u32" valueReference="13"/>
    <Int64 name="i64" valueReference="14"/>
    <Boolean name="b" valueReference="15" causality="parameter" variability="fixed" start="true false"><Dimension start="2"/></Boolean>
    <String name="s" valueReference="16" causality="parameter" variability="fixed"><Start value="a b"/></String>
    <Binary name="bin" valueReference="17"><Start value="0a0b"/></Binary>
    <Enumeration name="e" valueReference="18" declaredType="E" start="1"/>
    <Clock name="c" valueReference="19" causality="input" intervalVariability="constant" intervalDecimal="0.1"/>
    <Float64 name="y" valueReference="20" causality="output" unit="K" description="out"/>
    <FutureType name="z" valueReference="21"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="20" dependencies="6 15" dependenciesKind="fixed fixed"/>
    <InitialUnknown valueReference="20"/>
  </ModelStructure>
</fmiModelDescription>
"#;
        let md = ModelDescription::from_xml(xml).unwrap();
        let types: Vec<&str> = md
            .model_variables
            .variables
            .iter()
            .map(|v| v.ty.name())
            .collect();
        assert_eq!(
            types,
            [
                "Float64",
                "UInt64",
                "Float64",
                "Float32",
                "Int8",
                "UInt8",
                "Int16",
                "UInt16",
                "Int32",
                "UInt32",
                "Int64",
                "Boolean",
                "String",
                "Binary",
                "Enumeration",
                "Clock",
                "Float64"
            ],
            "document order, the unknown element left out"
        );
        let ac = md.variable("Ac").unwrap();
        assert!(ac.is_array());
        assert_eq!(md.value_count(ac).unwrap(), 6, "2 × n (n = 3)");
        assert_eq!(ac.start_values(), ["1", "2", "3", "4", "5", "6"]);
        let b = md.variable("b").unwrap();
        assert_eq!(md.value_count(b).unwrap(), 2);
        assert_eq!(b.start_values(), ["true", "false"]);
        assert_eq!(md.variable("s").unwrap().start_values(), ["a b"]);
        assert_eq!(md.value_count(md.variable("y").unwrap()).unwrap(), 1);
        let y = md.variable("y").unwrap();
        assert_eq!(
            (y.unit.as_deref(), y.description.as_deref()),
            (Some("K"), Some("out"))
        );
        assert_eq!(md.variable("f").unwrap().causality(), "output");
        assert_eq!(md.variable("i8").unwrap().causality(), "local");
        let cs = md.co_simulation.as_ref().unwrap();
        assert_eq!(cs.fixed_internal_step_size, Some(0.001));
        assert_eq!(cs.has_event_mode, Some(true));
        assert_eq!(cs.can_serialize_fmu_state, Some(false));
        let outs = &md.model_structure.outputs;
        assert_eq!(outs[1].dependencies().unwrap().unwrap(), [6, 15]);
        assert_eq!(outs[0].dependencies().unwrap().unwrap(), Vec::<u32>::new());
        assert_eq!(md.model_structure.initial_unknowns[0].dependencies(), None);
        assert_eq!(md.by_value_reference(20).unwrap().name, "y");
    }

    #[test]
    fn refuses_malformed_input_with_a_clear_error() {
        let e = |xml: &str| ModelDescription::from_xml(xml).unwrap_err().to_string();
        // Not XML of a model description at all, or cut short.
        assert!(
            e("<nope/>").contains("not valid FMI 3.0"),
            "{}",
            e("<nope/>")
        );
        let cut = &doc("", "")[..120];
        assert!(e(cut).contains("not valid FMI 3.0"), "{}", e(cut));
        // Other versions, by the root's attribute before anything else.
        let v2 = doc("", "").replace("fmiVersion=\"3.0\"", "fmiVersion=\"2.0\"");
        assert_eq!(e(&v2), "fmiVersion is `2.0`: not an FMI 3.0 description");
        let v1 = doc("", "").replace("fmiVersion=\"3.0\"", "fmiVersion=\"1.0\"");
        assert!(e(&v1).starts_with("fmiVersion is `1.0`"));
        // No instantiation token.
        let no_token = doc("", "").replace(" instantiationToken=\"{t}\"", "");
        assert!(
            e(&no_token).contains("instantiationToken"),
            "{}",
            e(&no_token)
        );
        // A value reference that is not a number.
        let x = doc(r#"<Float64 name="a" valueReference="x"/>"#, "");
        assert!(e(&x).contains("not valid FMI 3.0"), "{}", e(&x));
        // Names and value references unique.
        let x = doc(
            r#"<Float64 name="a" valueReference="1"/><Int32 name="a" valueReference="2"/>"#,
            "",
        );
        assert_eq!(
            e(&x),
            "modelDescription.xml: the variable `a` is declared twice"
        );
        let x = doc(
            r#"<Float64 name="a" valueReference="1"/><Int32 name="b" valueReference="1"/>"#,
            "",
        );
        assert_eq!(
            e(&x),
            "modelDescription.xml: `a` and `b` share the value reference 1"
        );
        let x = doc(
            r#"<Float64 name="t" valueReference="0" causality="independent"/><Float64 name="u" valueReference="1" causality="independent"/>"#,
            "",
        );
        assert!(
            e(&x).contains("both causality=\"independent\""),
            "{}",
            e(&x)
        );
        // Dimensions: no extent, an unknown parameter, too many values.
        let arr = |dims: &str| {
            doc(
                &format!(r#"<Float64 name="a" valueReference="1">{dims}</Float64>"#),
                "",
            )
        };
        assert!(
            e(&arr("<Dimension/>")).contains("exactly one of start and valueReference"),
            "{}",
            e(&arr("<Dimension/>"))
        );
        assert!(
            e(&arr(r#"<Dimension valueReference="9"/>"#))
                .contains("dimension 1 of `a` refers to value reference 9"),
            "{}",
            e(&arr(r#"<Dimension valueReference="9"/>"#))
        );
        let huge = arr(r#"<Dimension start="65536"/><Dimension start="65536"/>"#);
        assert!(
            e(&huge).contains("more than 16777216 values"),
            "{}",
            e(&huge)
        );
        let overflow = arr(r#"<Dimension start="18446744073709551615"/><Dimension start="2"/>"#);
        assert!(e(&overflow).contains("more than"), "{}", e(&overflow));
        // The model structure names variables that exist.
        let x = doc(
            r#"<Float64 name="a" valueReference="1" causality="output"/>"#,
            r#"<Output valueReference="2"/>"#,
        );
        assert_eq!(
            e(&x),
            "modelDescription.xml: <Output> refers to value reference 2, which no variable has"
        );
        let x = doc(
            r#"<Float64 name="a" valueReference="1" causality="output"/>"#,
            r#"<Output valueReference="1" dependencies="1 x"/>"#,
        );
        assert!(e(&x).contains("dependencies"), "{}", e(&x));
        let x = doc(
            r#"<Float64 name="a" valueReference="1" causality="output"/>"#,
            r#"<Output valueReference="1" dependencies="5"/>"#,
        );
        assert!(e(&x).contains("refers to value reference 5"), "{}", e(&x));
    }

    #[test]
    fn refuses_too_deep_xml_before_parsing() {
        let open = "<a>".repeat(MAX_XML_DEPTH + 1);
        let close = "</a>".repeat(MAX_XML_DEPTH + 1);
        let xml = doc("", &format!("{open}{close}"));
        assert!(matches!(
            ModelDescription::from_xml(&xml),
            Err(ModelDescriptionError::TooDeep)
        ));
        // At the limit it parses (the unknown element ignored).
        let n = MAX_XML_DEPTH - 2;
        let xml = doc("", &format!("{}{}", "<a>".repeat(n), "</a>".repeat(n)));
        ModelDescription::from_xml(&xml).unwrap();
    }
}
