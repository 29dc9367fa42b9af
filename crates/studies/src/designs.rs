//! The designed controllers of a configuration: from a design file, or computed by the pipeline.

use std::path::Path;

use gridfmu_models::control::design::{
    self, Design, DesignOrder, DesignSettings, EnhancedOutcome, supplementary_from_file,
};
use gridfmu_models::control::design_file::DesignFile;
use gridfmu_models::power::case::Case;
use gridfmu_models::power::plant::config::Configuration;
use gridfmu_models::power::plant::{PlantConfig, Supplementary};

use crate::error::StudyError;

/// Design settings from a TOML file (every key optional), or the defaults if `None`.
pub fn load_settings(path: Option<&Path>) -> Result<DesignSettings, StudyError> {
    match path {
        None => Ok(DesignSettings::default()),
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(StudyError::io(p))?;
            toml::from_str(&text).map_err(|e| StudyError::Invalid {
                what: format!("design settings {}", p.display()),
                reason: e.to_string(),
            })
        }
    }
}

/// Run the design pipeline on `case`.
pub fn compute(
    case: &Case,
    settings: &DesignSettings,
    order: DesignOrder,
) -> Result<Design, StudyError> {
    design::design(case, settings, order).map_err(|source| StudyError::Design {
        case: case.name.clone(),
        order: format!("{order:?}"),
        source,
    })
}

/// Design A and the enhanced controller on its voltage design (`gridfmu design --enhanced`).
pub fn compute_enhanced(
    case: &Case,
    settings: &DesignSettings,
) -> Result<(Design, EnhancedOutcome), StudyError> {
    let err = |source| StudyError::Design {
        case: case.name.clone(),
        order: "enhanced".into(),
        source,
    };
    let vc = design::voltage_design(case, settings).map_err(err)?;
    let e = design::finish_enhanced(case, &vc, settings).map_err(err)?;
    let a = design::finish(case, vc, DesignOrder::A, settings).map_err(err)?;
    Ok((a, e))
}

/// The design file of Design A with the enhanced controller's section.
pub fn enhanced_file(
    case_name: &str,
    a: &Design,
    e: &EnhancedOutcome,
    settings: &DesignSettings,
) -> DesignFile {
    let mut f = a.to_file(case_name, settings);
    e.add_to(&mut f, settings);
    f
}

/// A design file from disk.
pub fn load_design_file(path: &Path) -> Result<DesignFile, StudyError> {
    DesignFile::load(path).map_err(|source| StudyError::DesignFile {
        path: path.to_path_buf(),
        source,
    })
}

/// The designed controllers for `config`: from `design_file` if given (its PSS for `designed` and
/// `design-b` alike; its `enhanced` section for `enhanced`), else computed by the pipeline with
/// default settings (order A for `designed` and `vc`, B for `design-b`, A and the enhanced
/// controller for `enhanced`). `None` for configurations without designed controllers.
pub fn supplementary_for(
    case: &Case,
    config: Configuration,
    design_file: Option<&Path>,
) -> Result<Option<Supplementary>, StudyError> {
    if !config.is_designed() {
        return Ok(None);
    }
    if let Some(p) = design_file {
        let f = load_design_file(p)?;
        if config == Configuration::Enhanced && f.enhanced.is_none() {
            return Err(StudyError::Invalid {
                what: format!("design file {}", p.display()),
                reason: "configuration `enhanced` needs a design file with an `enhanced` section                          (gridfmu design --enhanced); this one has the paper's controller only"
                    .into(),
            });
        }
        let sup = supplementary_from_file(&f).map_err(|reason| StudyError::Invalid {
            what: format!("design file {}", p.display()),
            reason,
        })?;
        return Ok(Some(sup));
    }
    if config == Configuration::Enhanced {
        let settings = DesignSettings::default();
        let (a, e) = compute_enhanced(case, &settings)?;
        let mut sup = design::supplementary(&a.vc, &a.pss, &settings);
        sup.enhanced = Some(e.controllers());
        return Ok(Some(sup));
    }
    let order = if config == Configuration::DesignB {
        DesignOrder::B
    } else {
        DesignOrder::A
    };
    let settings = DesignSettings::default();
    let d = compute(case, &settings, order)?;
    Ok(Some(design::supplementary(&d.vc, &d.pss, &settings)))
}

/// A plant configuration with the designed controllers of `config`.
pub fn plant_config(
    case: &Case,
    config: Configuration,
    design_file: Option<&Path>,
) -> Result<PlantConfig, StudyError> {
    let mut c = PlantConfig::new(config);
    c.supplementary = supplementary_for(case, config, design_file)?;
    Ok(c)
}
