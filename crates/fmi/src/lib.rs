//! FMI 2.0 co-simulation, the slave side, physics-free: the C types, the exported functions, the
//! generic instance and its state machine, logging, FMU-state serialisation, modelDescription.xml
//! and `.fmu` packaging. A model implements [`model::Model`]; the host side (importer, master,
//! SSP) is the sibling crate `gridfmu-host`.

pub mod export;
pub mod fmi3;
pub mod instance;
pub mod logging;
pub mod model;
pub mod model_description;
pub mod package;
pub mod platform;
pub mod state;
pub mod types;
pub mod uri;
pub mod variables;
