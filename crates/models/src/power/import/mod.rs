//! Readers of the grids users have: PSS/E `.raw` (v32–v34) and `.dyr`, MATPOWER `.m`.
//!
//! - [`raw`]: PSS/E power-flow data into an [`ImportedCase`];
//! - [`matpower`]: MATPOWER case files into an [`ImportedCase`];
//! - [`dyr`]: PSS/E dynamic data into [`DyrRecord`]s, which `power::grid` turns into devices.
//!
//! Every error names the file, the line and the record ([`ImportError`]); no input, however
//! hostile or truncated, panics or hangs (the fuzz targets `psse_raw`, `psse_dyr`, `matpower_m`).

use serde::Serialize;
use thiserror::Error;

use super::case::Case;

pub mod dyr;
pub mod matpower;
pub mod raw;

/// Why a file could not be read: always with the file, the line (1-based) and the record.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ImportError {
    /// The file could not be opened or is not text.
    #[error("{file}: {message}")]
    Io {
        /// The file as the user named it.
        file: String,
        /// What the operating system said.
        message: String,
    },
    /// A record is malformed.
    #[error("{file}:{line}: {record}: {message}")]
    Syntax {
        /// The file as the user named it.
        file: String,
        /// Line of the record's start (1-based).
        line: usize,
        /// The record, as the format names it (`bus 14`, `GENROU at bus 1 id '1'`, `branch data`).
        record: String,
        /// What is wrong with it.
        message: String,
    },
}

impl ImportError {
    /// A syntax error at `file:line` in `record`.
    pub fn syntax(
        file: &str,
        line: usize,
        record: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        Self::Syntax {
            file: file.to_string(),
            line,
            record: record.into(),
            message: message.into(),
        }
    }
}

/// Where a record came from (for the messages of later stages: validation, initialisation).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Location {
    /// The file as the user named it.
    pub file: String,
    /// Line of the record's start (1-based).
    pub line: usize,
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}", self.file, self.line)
    }
}

/// One dynamic record of a `.dyr` file: `BUS 'MODEL' ID p1 p2 … /`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DyrRecord {
    /// Bus number of the machine the record belongs to.
    pub bus: u32,
    /// Model name, upper case, without quotes or padding (`GENROU`, `EXDC2`).
    pub model: String,
    /// Machine identifier, as in the `.raw` generator record (quotes and padding removed).
    pub id: String,
    /// The numeric parameters in the order of the model's PSS/E definition.
    pub params: Vec<f64>,
    /// The first parameter that is not a number (1-based position, text), if any: an error only
    /// for a model gridfmu runs (user-written models such as `USRMDL` carry strings).
    pub not_a_number: Option<(usize, String)>,
    /// Where the record starts.
    pub at: Location,
}

/// A generator of an imported case beside its power-flow row: what the dynamic models need.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImportedGenerator {
    /// Bus number.
    pub bus: u32,
    /// Machine identifier (`'1'` in PSS/E; the 1-based row at its bus for MATPOWER).
    pub id: String,
    /// Machine MVA base (PSS/E MBASE; MATPOWER's `mBase`).
    pub mbase_mva: f64,
    /// Source resistance on the machine base (PSS/E ZSORCE R; 0 for MATPOWER).
    pub r_source: f64,
    /// Source reactance on the machine base (PSS/E ZSORCE X; 0 for MATPOWER).
    pub x_source: f64,
    /// Where its record is.
    pub at: Location,
}

/// A load of an imported case (PSS/E's three parts; MATPOWER's loads are constant power).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImportedLoad {
    /// Bus number.
    pub bus: u32,
    /// Load identifier.
    pub id: String,
    /// Whether it is in service.
    pub in_service: bool,
    /// Constant-power part P (MW) and Q (Mvar).
    pub pq: (f64, f64),
    /// Constant-current part at 1 pu voltage, P (MW) and Q (Mvar).
    pub current: (f64, f64),
    /// Constant-admittance part at 1 pu voltage, P (MW) and Q (Mvar; positive: a demand).
    pub admittance: (f64, f64),
    /// Where its record is.
    pub at: Location,
}

/// A case read from a user's files: the network in MATPOWER's conventions (so the power flow and
/// everything built on a [`Case`] take it), and what the tables of [`Case`] do not hold.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportedCase {
    /// The network tables (buses, generators, branches, shunts); no machines, motors or motor loads.
    pub case: Case,
    /// One entry per row of `case.generators`, in the same order.
    pub generators: Vec<ImportedGenerator>,
    /// The loads, one per record.
    pub loads: Vec<ImportedLoad>,
    /// Bus names by bus number (PSS/E's `NAME`; empty where the format has none).
    pub bus_names: Vec<(u32, String)>,
    /// Area names by area number (PSS/E's area data; empty for MATPOWER).
    pub area_names: Vec<(u32, String)>,
    /// Zone names by zone number (PSS/E's zone data; empty for MATPOWER).
    pub zone_names: Vec<(u32, String)>,
    /// Owner names by owner number (PSS/E's owner data; empty for MATPOWER).
    pub owner_names: Vec<(u32, String)>,
    /// What the reader converted or left out, one sentence each (three-winding transformers
    /// replaced by their star point, switched shunts fixed at their initial value, …).
    pub notes: Vec<String>,
}

/// Whether `name` is a network file this module reads: a `.raw` or `.m` extension, any case.
pub fn is_network_file(name: &str) -> bool {
    network_kind(std::path::Path::new(name)).is_some()
}

/// The two network formats, by extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum NetworkKind {
    Raw,
    Matpower,
}

fn network_kind(path: &std::path::Path) -> Option<NetworkKind> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    match ext.as_str() {
        "raw" => Some(NetworkKind::Raw),
        "m" => Some(NetworkKind::Matpower),
        _ => None,
    }
}

/// Reads a network file by its extension (case-insensitive): `.raw` with [`raw::read`], `.m` with
/// [`matpower::read`]; any other extension is an [`ImportError::Io`].
pub fn read_network(path: &std::path::Path) -> Result<ImportedCase, ImportError> {
    match network_kind(path) {
        Some(NetworkKind::Raw) => raw::read(path),
        Some(NetworkKind::Matpower) => matpower::read(path),
        None => Err(ImportError::Io {
            file: path.display().to_string(),
            message: "not a network file (expected the extension .raw or .m)".to_string(),
        }),
    }
}

/// Parses the text of a network file named `file` by its extension, as [`read_network`] reads
/// it from disk (the plant FMU of an imported case carries the text, not the file).
pub fn parse_network(text: &str, file: &str) -> Result<ImportedCase, ImportError> {
    match network_kind(std::path::Path::new(file)) {
        Some(NetworkKind::Raw) => raw::parse(text, file),
        Some(NetworkKind::Matpower) => matpower::parse(text, file),
        None => Err(ImportError::Io {
            file: file.to_string(),
            message: "not a network file (expected the extension .raw or .m)".to_string(),
        }),
    }
}

/// Reads a file as text (invalid UTF-8 replaced), for the readers: the text and the file as named.
pub fn read_text(path: &std::path::Path) -> Result<(String, String), ImportError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ImportError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    Ok((String::from_utf8_lossy(&bytes).into_owned(), file))
}

/// A [`Case`] holding only a network: the given tables, no machines, motors or terminal motors;
/// the other sections at neutral values (every load constant power, the sequence and fault
/// defaults of the built-in cases) so that the case serialises and the power flow
/// ([`crate::power::powerflow::solve_network`]) takes it.
pub fn network_case(
    name: &str,
    description: &str,
    source: &str,
    base_mva: f64,
    frequency_hz: f64,
) -> Case {
    use super::case::{
        ExponentialLoad, FaultDefaults, Impedance, LoadComposition, LoadTorque, Motors,
        NegativeSequenceGenerator, NegativeSequenceMotor, SequenceAssumptions, Stability,
    };
    Case {
        name: name.to_string(),
        description: description.to_string(),
        source: source.to_string(),
        base_mva,
        frequency_hz,
        buses: Vec::new(),
        generators: Vec::new(),
        branches: Vec::new(),
        machines: Vec::new(),
        motors: Motors {
            parameter_set: String::new(),
            parameter_sets: Default::default(),
            loading_factor: 0.7,
            torque: LoadTorque { a: 1.0, b: 0.0 },
            terminal: Vec::new(),
        },
        loads: LoadComposition {
            constant_impedance: 0.0,
            constant_power: 1.0,
            constant_power_to_z_below_pu: 0.0,
            exciting_current: 0.0,
            exciting_current_model: ExponentialLoad {
                p_exponent: 2.0,
                q_exponent: 2.0,
            },
            motor: 0.0,
            motor_at: Vec::new(),
        },
        sequence: SequenceAssumptions {
            negative_generator: NegativeSequenceGenerator::XdPrime,
            negative_motor: NegativeSequenceMotor::RsPlusJxPrime,
            zero_line_r_factor: 3.0,
            zero_line_x_factor: 3.0,
            zero_line_b_factor: 0.6,
            transformers: Vec::new(),
            grounded_generator_buses: Vec::new(),
            loads_grounded: false,
        },
        faults: FaultDefaults {
            three_phase_impedance: Impedance { r: 0.0, x: 1e-4 },
            unbalanced_zf: Impedance { r: 0.0, x: 0.0 },
        },
        stability: Stability {
            loss_of_synchronism_deg: 180.0,
        },
    }
}

/// A number as PSS/E and MATPOWER write them: Fortran `1.D0` too; finite only.
fn parse_number(t: &str) -> Option<f64> {
    let v: f64 = if t.contains(['D', 'd']) {
        t.replace(['D', 'd'], "E").parse().ok()?
    } else {
        t.parse().ok()?
    };
    v.is_finite().then_some(v)
}
