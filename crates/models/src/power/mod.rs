//! Power-system models, FMI-free: case data, power flow, devices, plant.
//!
//! - [`case`]: the case file format, built-in cases and validation;
//! - [`powerflow`]: Newton–Raphson power flow, bus admittance matrix, report;
//! - [`devices`]: generator, exciter, motor and load models, one per file;
//! - [`network`]: the algebraic network of the dynamic plant (Y-bus with device Norton equivalents);
//! - [`disturbance`]: faults, line trips, load steps and the named scenarios;
//! - [`grid`]: the dynamic simulation of an imported grid, its generators built from role slots;
//! - [`import`]: readers of PSS/E `.raw`/`.dyr` and MATPOWER files;
//! - [`plant`]: assembly, initialisation, integration, loss of synchronism;
//! - [`modal`]: eigenvalues, eigenvectors and participation factors of the linearised plant.

pub mod case;
mod dense;
pub mod devices;
pub mod disturbance;
pub mod grid;
pub mod import;
#[cfg(feature = "design")]
pub mod modal;
pub mod network;
pub mod plant;
pub mod powerflow;

pub use case::{Case, CaseError, load_case};
pub use powerflow::{
    BusDemand, PowerFlowError, PowerFlowOptions, PowerFlowReport, PowerFlowSolution, solve,
    solve_case, ybus,
};
