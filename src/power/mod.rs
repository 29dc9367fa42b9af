//! Power-system models, FMI-free: case data, power flow, devices, plant.
//!
//! - [`case`]: the case file format, built-in cases and validation;
//! - [`powerflow`]: Newton–Raphson power flow, bus admittance matrix, report;
//! - [`devices`]: generator, exciter, motor and load models, one per file.

pub mod case;
pub mod devices;
pub mod powerflow;

pub use case::{Case, CaseError, load_case};
pub use powerflow::{
    BusDemand, PowerFlowError, PowerFlowOptions, PowerFlowReport, PowerFlowSolution, solve,
    solve_case, ybus,
};
