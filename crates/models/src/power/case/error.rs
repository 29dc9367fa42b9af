//! What can be wrong with a case file.

use thiserror::Error;

use super::*;

/// Errors of reading or validating a case; each names the offending field.
#[derive(Debug, Error)]

pub enum CaseError {
    /// Neither a built-in name nor a readable file.
    #[error("case '{name}' is neither a built-in case ({builtins}) nor a readable file: {error}")]
    NotFound {
        /// What was asked for.
        name: String,
        /// The built-in names.
        builtins: String,
        /// The I/O error of opening it as a file (shown in the message, so not a `source`).
        error: std::io::Error,
    },
    /// The TOML is malformed or does not match the schema.
    #[error("case '{origin}': {error}")]
    Parse {
        /// File path or built-in name.
        origin: String,
        /// Parser error (line, column and field; shown in the message, so not a `source`).
        error: Box<toml::de::Error>,
    },
    /// Two buses with the same number.
    #[error("buses[{index}].bus: duplicate bus number {bus}")]
    DuplicateBus {
        /// Position in `buses`.
        index: usize,
        /// The repeated number.
        bus: u32,
    },
    /// A reference to a bus that is not in the bus table.
    #[error("{field}: unknown bus {bus}")]
    UnknownBus {
        /// The field holding the number.
        field: String,
        /// The number.
        bus: u32,
    },
    /// A branch reactance that is zero or negative.
    #[error("branches[{index}].x ({from}-{to}): reactance must be positive, got {x}")]
    NonPositiveReactance {
        /// Position in `branches`.
        index: usize,
        /// From bus.
        from: u32,
        /// To bus.
        to: u32,
        /// The value.
        x: f64,
    },
    /// A generator without an entry in `machines`.
    #[error(
        "generators[{index}] (bus {bus}): no machine data (no entry of `machines` at bus {bus})"
    )]
    MissingMachine {
        /// Position in `generators`.
        index: usize,
        /// Its bus.
        bus: u32,
    },
    /// Two machines at one bus, or two with the same generator number.
    #[error("machines[{index}].{field}: duplicate value {value}")]
    DuplicateMachine {
        /// Position in `machines`.
        index: usize,
        /// `bus` or `gen`.
        field: &'static str,
        /// The repeated value.
        value: u32,
    },
    /// Buses not connected to the swing bus through in-service branches.
    #[error(
        "branches: the network is islanded, buses {buses:?} are not connected to bus {reference}"
    )]
    Islanded {
        /// The bus the search started from.
        reference: u32,
        /// The unreached buses.
        buses: Vec<u32>,
    },
    /// A NaN or infinite number.
    #[error("{field}: number must be finite")]
    NonFinite {
        /// Path of the field, e.g. `branches(3).x`.
        field: String,
    },
    /// No swing bus, or more than one.
    #[error("buses: exactly one bus of type REF is needed, found {count}")]
    SwingBusCount {
        /// Number of REF buses.
        count: usize,
    },
    /// A PV or REF bus without an in-service generator.
    #[error("buses[{index}].type: bus {bus} is {bus_type:?} but has no in-service generator")]
    VoltageControlWithoutGenerator {
        /// Position in `buses`.
        index: usize,
        /// The bus.
        bus: u32,
        /// Its type.
        bus_type: BusType,
    },
    /// Any other value outside its admissible range.
    #[error("{field}: {reason}, got {value}")]
    InvalidValue {
        /// Path of the field.
        field: String,
        /// The value.
        value: f64,
        /// What is required.
        reason: &'static str,
    },
    /// A device's own check (ESAC1A, IEEEST) rejected a parameter.
    #[error("{field}: {reason}")]
    InvalidDevice {
        /// Path of the field, e.g. `machines[3].esac1a.te`.
        field: String,
        /// The device's explanation.
        reason: String,
    },
    /// `motors.parameter_set` names no entry of `motors.parameter_sets`.
    #[error("motors.parameter_set: unknown set '{name}' (available: {available})")]
    UnknownMotorParameterSet {
        /// The name asked for.
        name: String,
        /// The names present.
        available: String,
    },
    /// `extends` names neither a built-in case nor a readable file.
    #[error("{0}")]
    UnknownBase(Box<UnknownBase>),
    /// A chain of `extends` that comes back to a case already in it.
    #[error("extends: the cases form a cycle: {}", chain.join(" -> "))]
    ExtendsCycle {
        /// The cases of the chain, the repeated one last.
        chain: Vec<String>,
    },
    /// `extends` is not a string.
    #[error(
        "case '{origin}': `extends` must be a string (a built-in name or a path), got a {found}"
    )]
    ExtendsNotAString {
        /// The case that extends.
        origin: String,
        /// The TOML type found.
        found: &'static str,
    },
    /// A key of an extending case whose value has another type than in its base.
    #[error("{0}")]
    WrongType(Box<WrongType>),
    /// A terminal motor at a bus whose listed load already holds its motor share.
    #[error(
        "motors.terminal[{index}].bus: bus {bus} has a listed load; its motor share is the terminal motor"
    )]
    TerminalMotorAtLoadBus {
        /// Position in `motors.terminal`.
        index: usize,
        /// The bus.
        bus: u32,
    },
}

/// The details of [`CaseError::UnknownBase`] (boxed: they would make every `CaseError` large).
#[derive(Debug, Error)]
#[error(
    "case '{origin}': extends = \"{base}\" is neither a built-in case ({builtins}) nor a readable file ({tried}: {error})"
)]
pub struct UnknownBase {
    /// The case that extends.
    pub origin: String,
    /// The value of its `extends`.
    pub base: String,
    /// The built-in names.
    pub builtins: String,
    /// The file that was tried, or why none was.
    pub tried: String,
    /// The I/O error of reading it (shown in the message, so not a `source`).
    pub error: std::io::Error,
}

/// The details of [`CaseError::WrongType`] (boxed: they would make every `CaseError` large).
#[derive(Debug, Error, PartialEq, Eq)]
#[error("case '{origin}': key `{key}` is a {found} here but a {expected} in its base '{base}'")]
pub struct WrongType {
    /// The extending case.
    pub origin: String,
    /// Dotted path of the key.
    pub key: String,
    /// TOML type in the extending case.
    pub found: &'static str,
    /// TOML type in the base.
    pub expected: &'static str,
    /// The base case.
    pub base: String,
}
