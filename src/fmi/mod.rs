//! FMI 2.0 co-simulation machinery, physics-free: the C types, the generic instance and its
//! state machine, logging, FMU-state serialisation, modelDescription.xml, `.fmu` packaging, and
//! the importer and master that load FMUs (ours or anyone's) through libloading.

pub mod export;
pub mod import;
pub mod instance;
pub mod logging;
pub mod master;
pub mod model;
pub mod model_description;
pub mod package;
pub mod ssp;
pub mod state;
pub mod types;
pub mod uri;
pub mod variables;
