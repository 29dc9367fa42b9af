//! SSP 1.0 system structure packages (`.ssp`): a zip with `SystemStructure.ssd` and the FMUs
//! under `resources/`, so that any SSP tool (e.g. `fmpy.ssp.simulation.simulate_ssp`) can load a
//! wired set of FMUs in one file. Physics-free: components, connectors, connections, parameters.
//!
//! Format: Modelica Association, "System Structure and Parameterization" 1.0 (2019), namespaces
//! `http://ssp-standard.org/SSP1/...`; every connector is checked against the FMU's own
//! modelDescription.xml (exists, causality = connector kind, a Real, Integer or Boolean type), as the standard requires.

use std::fmt::Write as _;
use std::io::Read as _;
use std::path::{Path, PathBuf};

use quick_xml::escape::escape;

use gridfmu_fmi::model_description::ModelDescription;
use gridfmu_fmi::package::{PackageError, write_zip};
use gridfmu_fmi::variables::VarType;

/// A connector's kind (SSP 1.0 `Connector/@kind`; for FMI 2.0 it equals the causality).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConnectorKind {
    /// An input of the FMU.
    Input,
    /// An output of the FMU.
    Output,
    /// A parameter of the FMU.
    Parameter,
}

impl ConnectorKind {
    fn as_str(self) -> &'static str {
        match self {
            Self::Input => "input",
            Self::Output => "output",
            Self::Parameter => "parameter",
        }
    }
}

/// One FMU of the system.
#[derive(Debug, Clone)]
pub struct SspComponent {
    /// Instance name (the prefix of its signals, e.g. `plant`).
    pub name: String,
    /// The `.fmu` file to bundle.
    pub fmu: PathBuf,
    /// Its connectors: variable name and kind.
    pub connectors: Vec<(String, ConnectorKind)>,
}

/// A wired system of FMUs with an optional default experiment.
#[derive(Debug, Clone, Default)]
pub struct SspSystem {
    /// Name of the SSD and of its system.
    pub name: String,
    /// Components, in the order a Gauss–Seidel master would step them.
    pub components: Vec<SspComponent>,
    /// Connections `(from_component, from_variable, to_component, to_variable)`.
    pub connections: Vec<(String, String, String, String)>,
    /// Parameter values `(component, variable, value)` bound inline in the SSD (a Boolean is
    /// `value != 0`, an Integer the rounded value).
    pub parameters: Vec<(String, String, f64)>,
    /// Default experiment `(start, stop)` (s).
    pub default_experiment: Option<(f64, f64)>,
    /// The communication step the package is meant for (s), written into the default experiment
    /// as the Open Simulation Platform's fixed-step annotation: libcosim takes its algorithm from
    /// it (and crashes without one); tools that take the step elsewhere ignore it.
    pub communication_step: Option<f64>,
    /// Free text for the SSD's `description` attribute.
    pub description: String,
}

/// SSP writing failures.
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    /// Packaging / file-system error.
    #[error(transparent)]
    Package(#[from] PackageError),
    /// An FMU that cannot be read.
    #[error("{fmu}: {msg}")]
    Fmu {
        /// The FMU file.
        fmu: String,
        /// What is wrong.
        msg: String,
    },
    /// A connector that does not match its FMU.
    #[error("component `{component}` ({fmu}): {msg}")]
    Connector {
        /// Component name.
        component: String,
        /// The FMU file.
        fmu: String,
        /// What is wrong.
        msg: String,
    },
    /// A connection or parameter naming something that is not there.
    #[error("{0}")]
    Wiring(String),
}

/// Read `modelDescription.xml` out of an `.fmu` archive (without unpacking or loading it).
pub fn read_model_description(fmu: &Path) -> Result<ModelDescription, SspError> {
    let err = |msg: String| SspError::Fmu {
        fmu: fmu.display().to_string(),
        msg,
    };
    let f = std::fs::File::open(fmu).map_err(|e| err(format!("cannot open: {e}")))?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| err(format!("not a zip archive: {e}")))?;
    let mut entry = z
        .by_name("modelDescription.xml")
        .map_err(|e| err(format!("no modelDescription.xml: {e}")))?;
    let mut xml = String::new();
    let limit = crate::import::MAX_DESCRIPTION_BYTES;
    (&mut entry)
        .take(limit + 1)
        .read_to_string(&mut xml)
        .map_err(|e| err(format!("unreadable modelDescription.xml: {e}")))?;
    if xml.len() as u64 > limit {
        return Err(err(format!(
            "modelDescription.xml inflates beyond the limit of {limit} bytes"
        )));
    }
    ModelDescription::from_xml(&xml).map_err(|e| err(e.to_string()))
}

/// Check every connector against its FMU's model description and every connection and
/// parameter against the connectors; the SSD text.
pub fn system_structure(sys: &SspSystem) -> Result<String, SspError> {
    let mut kinds = std::collections::HashMap::new();
    for c in &sys.components {
        let md = read_model_description(&c.fmu)?;
        for (var, kind) in &c.connectors {
            let cerr = |msg: String| SspError::Connector {
                component: c.name.clone(),
                fmu: c.fmu.display().to_string(),
                msg,
            };
            let v = md
                .model_variables
                .variables
                .iter()
                .find(|v| &v.name == var)
                .ok_or_else(|| cerr(format!("the FMU has no variable `{var}`")))?;
            let causality = v.causality.as_deref().unwrap_or("local");
            if causality != kind.as_str() {
                return Err(cerr(format!(
                    "`{var}` has causality `{causality}`, the connector is `{}`",
                    kind.as_str()
                )));
            }
            let ty = match v.type_and_attrs() {
                Some((t @ (VarType::Real | VarType::Integer | VarType::Boolean), _)) => t,
                _ => {
                    return Err(cerr(format!(
                        "`{var}` is not a Real, Integer or Boolean variable"
                    )));
                }
            };
            kinds.insert((c.name.as_str(), var.as_str()), (*kind, ty));
        }
    }
    for (fc, fv, tc, tv) in &sys.connections {
        match kinds.get(&(fc.as_str(), fv.as_str())) {
            Some((ConnectorKind::Output, _)) => {}
            _ => {
                return Err(SspError::Wiring(format!(
                    "connection {fc}.{fv} -> {tc}.{tv}: {fc}.{fv} is not an output connector"
                )));
            }
        }
        match kinds.get(&(tc.as_str(), tv.as_str())) {
            Some((ConnectorKind::Input, _)) => {}
            _ => {
                return Err(SspError::Wiring(format!(
                    "connection {fc}.{fv} -> {tc}.{tv}: {tc}.{tv} is not an input connector"
                )));
            }
        }
    }
    for (c, v, _) in &sys.parameters {
        if !matches!(
            kinds.get(&(c.as_str(), v.as_str())),
            Some((ConnectorKind::Parameter, _))
        ) {
            return Err(SspError::Wiring(format!(
                "parameter {c}.{v} has no parameter connector"
            )));
        }
    }

    let mut s = String::new();
    let name = escape(sys.name.as_str());
    // `write!` into a String cannot fail.
    let _ = writeln!(s, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        s,
        r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="{name}" description="{}" generationTool="gridfmu {}">"#,
        escape(sys.description.as_str()),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(s, r#"  <ssd:System name="{name}">"#);
    let _ = writeln!(s, "    <ssd:Elements>");
    for c in &sys.components {
        let _ = writeln!(
            s,
            r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="resources/{}">"#,
            escape(c.name.as_str()),
            escape(bundled_name(c).as_str())
        );
        let _ = writeln!(s, "        <ssd:Connectors>");
        for (var, kind) in &c.connectors {
            let ty = kinds[&(c.name.as_str(), var.as_str())].1;
            let _ = writeln!(
                s,
                r#"          <ssd:Connector name="{}" kind="{}"><ssc:{}/></ssd:Connector>"#,
                escape(var.as_str()),
                kind.as_str(),
                type_name(ty)
            );
        }
        let _ = writeln!(s, "        </ssd:Connectors>");
        let params: Vec<_> = sys
            .parameters
            .iter()
            .filter(|(pc, _, _)| pc == &c.name)
            .collect();
        if !params.is_empty() {
            // Inline values; names relative to the component (no prefix).
            let _ = writeln!(s, "        <ssd:ParameterBindings>");
            let _ = writeln!(s, "          <ssd:ParameterBinding>");
            let _ = writeln!(s, "            <ssd:ParameterValues>");
            let _ = writeln!(
                s,
                r#"              <ssv:ParameterSet version="1.0" name="{}">"#,
                escape(c.name.as_str())
            );
            let _ = writeln!(s, "                <ssv:Parameters>");
            for (_, v, x) in params {
                let ty = kinds[&(c.name.as_str(), v.as_str())].1;
                let value = match ty {
                    VarType::Boolean => (*x != 0.0).to_string(),
                    VarType::Integer => format!("{}", x.round() as i64),
                    _ => format!("{x:?}"),
                };
                let _ = writeln!(
                    s,
                    r#"                  <ssv:Parameter name="{}"><ssv:{} value="{value}"/></ssv:Parameter>"#,
                    escape(v.as_str()),
                    type_name(ty)
                );
            }
            let _ = writeln!(s, "                </ssv:Parameters>");
            let _ = writeln!(s, "              </ssv:ParameterSet>");
            let _ = writeln!(s, "            </ssd:ParameterValues>");
            let _ = writeln!(s, "          </ssd:ParameterBinding>");
            let _ = writeln!(s, "        </ssd:ParameterBindings>");
        }
        let _ = writeln!(s, "      </ssd:Component>");
    }
    let _ = writeln!(s, "    </ssd:Elements>");
    if !sys.connections.is_empty() {
        let _ = writeln!(s, "    <ssd:Connections>");
        for (fc, fv, tc, tv) in &sys.connections {
            let _ = writeln!(
                s,
                r#"      <ssd:Connection startElement="{}" startConnector="{}" endElement="{}" endConnector="{}"/>"#,
                escape(fc.as_str()),
                escape(fv.as_str()),
                escape(tc.as_str()),
                escape(tv.as_str())
            );
        }
        let _ = writeln!(s, "    </ssd:Connections>");
    }
    let _ = writeln!(s, "  </ssd:System>");
    if let Some((start, stop)) = sys.default_experiment {
        let open = format!(r#"  <ssd:DefaultExperiment startTime="{start:?}" stopTime="{stop:?}""#);
        match sys.communication_step {
            None => {
                let _ = writeln!(s, "{open}/>");
            }
            Some(h) => {
                let _ = writeln!(s, "{open}>");
                let _ = writeln!(s, "    <ssd:Annotations>");
                let _ = writeln!(
                    s,
                    r#"      <ssc:Annotation type="com.opensimulationplatform">"#
                );
                let _ = writeln!(
                    s,
                    r#"        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{h:?}"/></osp:Algorithm>"#
                );
                let _ = writeln!(s, "      </ssc:Annotation>");
                let _ = writeln!(s, "    </ssd:Annotations>");
                let _ = writeln!(s, "  </ssd:DefaultExperiment>");
            }
        }
    }
    let _ = writeln!(s, "</ssd:SystemStructureDescription>");
    Ok(s)
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        _ => "Real",
    }
}

/// The file name a component's FMU gets inside the package: `<component>_<file name>` so that two
/// components may come from FMU files of the same name.
fn bundled_name(c: &SspComponent) -> String {
    let file = c
        .fmu
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_else(|| "model.fmu".into());
    format!("{}_{file}", c.name)
}

/// Write the system as an `.ssp` archive at `path` (checked first, see [`system_structure`]).
pub fn write_ssp(sys: &SspSystem, path: &Path) -> Result<PathBuf, SspError> {
    let ssd = system_structure(sys)?;
    let mut files = vec![("SystemStructure.ssd".to_string(), ssd.into_bytes())];
    for c in &sys.components {
        let bytes =
            std::fs::read(&c.fmu).map_err(|e| PackageError::Io(c.fmu.display().to_string(), e))?;
        files.push((format!("resources/{}", bundled_name(c)), bytes));
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| PackageError::Io(dir.display().to_string(), e))?;
    }
    write_zip(path, &files)?;
    Ok(path.to_path_buf())
}
