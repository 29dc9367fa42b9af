//! The one error type of the studies: what failed, with the layer's own error as its source.

use std::path::PathBuf;

use gridfmu_fmi::package::PackageError;
use gridfmu_host::master::MasterError;
use gridfmu_models::control::design::PipelineError;
use gridfmu_models::control::design_file::DesignError;
use gridfmu_models::power::case::CaseError;
use gridfmu_models::power::disturbance::DisturbanceError;
use gridfmu_models::power::modal::ModalError;
use gridfmu_models::power::plant::PlantError;
use gridfmu_models::power::powerflow::PowerFlowError;

/// Why a study could not be run.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The request itself is wrong (a fault site, a bracket, a configuration list).
    #[error("{0}")]
    Request(String),
    /// A case that does not load.
    #[error("loading case `{name}`: {source}")]
    Case {
        /// Case name or path.
        name: String,
        /// Why.
        #[source]
        source: CaseError,
    },
    /// A scenario that does not exist or does not apply.
    #[error("scenario: {0}")]
    Scenario(#[from] DisturbanceError),
    /// An imported grid cannot be built or run.
    #[error("{what}: {source}")]
    Grid {
        /// What was being done.
        what: String,
        /// The grid's error.
        #[source]
        source: gridfmu_models::power::grid::GridError,
    },
    /// A plant that cannot be built or run.
    #[error("{what}: {source}")]
    Plant {
        /// Which plant, doing what.
        what: String,
        /// Why.
        #[source]
        source: PlantError,
    },
    /// The design pipeline failed.
    #[error("designing on `{case}` (order {order}): {source}")]
    Design {
        /// Case name.
        case: String,
        /// Design order (A or B).
        order: String,
        /// Why.
        #[source]
        source: PipelineError,
    },
    /// A design file that does not load or does not describe a controller.
    #[error("design file {path}: {source}")]
    DesignFile {
        /// The file (empty for a design held in memory).
        path: PathBuf,
        /// Why.
        #[source]
        source: DesignError,
    },
    /// A design or settings file whose content is wrong.
    #[error("{what}: {reason}")]
    Invalid {
        /// Which file or object.
        what: String,
        /// Why.
        reason: String,
    },
    /// An FMU that cannot be configured or packaged.
    #[error("exporting {what}: {source}")]
    Package {
        /// Which FMU.
        what: String,
        /// Why.
        #[source]
        source: PackageError,
    },
    /// A co-simulation that cannot be set up or run.
    #[error("{what}: {source}")]
    Master {
        /// Which run, doing what.
        what: String,
        /// Why.
        #[source]
        source: MasterError,
    },
    /// A power flow that does not solve.
    #[error("power flow of `{case}`: {source}")]
    PowerFlow {
        /// Case name.
        case: String,
        /// Why.
        #[source]
        source: PowerFlowError,
    },
    /// A modal analysis that fails.
    #[error("{what}: {source}")]
    Modal {
        /// Which plant.
        what: String,
        /// Why.
        #[source]
        source: ModalError,
    },
    /// A result that disagrees with what it is checked against (a closed form, a run that must
    /// complete).
    #[error("{0}")]
    Check(String),
    /// A CSV file that cannot be written.
    #[error("{}: {source}", path.display())]
    Csv {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: csv::Error,
    },
    /// A file or folder that cannot be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
}

impl StudyError {
    /// An I/O error at `path`.
    pub fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| Self::Io { path, source }
    }

    /// A plant error, saying what was being done.
    pub fn plant(what: impl Into<String>) -> impl FnOnce(PlantError) -> Self {
        let what = what.into();
        move |source| Self::Plant { what, source }
    }

    /// A master error, saying what was being done.
    pub fn master(what: impl Into<String>) -> impl FnOnce(MasterError) -> Self {
        let what = what.into();
        move |source| Self::Master { what, source }
    }
}

/// A case by name or path, or the reason it does not load.
pub fn load_case(name: &str) -> Result<gridfmu_models::power::case::Case, StudyError> {
    gridfmu_models::power::case::load_case(name).map_err(|source| StudyError::Case {
        name: name.to_string(),
        source,
    })
}
