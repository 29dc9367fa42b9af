//! The FMUs: thin adapters exposing models through the FMI layer's [`Model`] trait, one
//! variable table each. One binary serves every FMU: `fmi2Instantiate` reads
//! `resources/gridfmu.json`, which names the model and carries its configuration (a design, a
//! case), builds the table from it and checks the GUID against it.
//!
//! [`Model`]: gridfmu_fmi::model::Model

pub mod grid_plant;
pub mod ieee421_baseline;
pub mod new_england39;
pub mod robust_excitation;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::control::design_file::DesignFile;
use gridfmu_fmi::instance::FmiVersion;
use gridfmu_fmi::model::ModelBundle;
use gridfmu_fmi::model_description::ModelDescription;
use gridfmu_fmi::package::{Binaries, FmuContents, PackageError, write_fmu};
use gridfmu_fmi::platform::Platform;

/// Name of the configuration file inside `resources/`.
pub const RESOURCE_FILE: &str = "gridfmu.json";
/// Version of the resource file format.
pub const RESOURCE_FORMAT: u32 = 1;

/// The content of `resources/gridfmu.json`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ResourceFile {
    /// Format version.
    pub format: u32,
    /// Which FMU.
    #[serde(flatten)]
    pub config: FmuConfig,
}

/// The model an FMU serves and its configuration.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "model")]
pub enum FmuConfig {
    /// The controller, from a design file.
    RobustExcitation {
        /// The design.
        design: Box<DesignFile>,
    },
    /// The plant, from a case, a configuration and the default events.
    NewEngland39 {
        /// The plant's configuration.
        plant: Box<new_england39::PlantFmuConfig>,
    },
    /// The conventional baseline (ESAC1A for G4, IEEEST for G2), from a case's operating point.
    Ieee421Baseline {
        /// Its constants and operating point.
        baseline: Box<ieee421_baseline::BaselineConfig>,
    },
    /// The plant of an imported case, from the text of its files (the network and the `.dyr`),
    /// the options and the default events.
    GridPlant {
        /// The files and options.
        plant: Box<grid_plant::GridFmuConfig>,
    },
}

impl FmuConfig {
    /// The model bundle (table + model) of this configuration.
    pub fn bundle(&self) -> Result<ModelBundle, String> {
        match self {
            Self::RobustExcitation { design } => robust_excitation::bundle(design),
            Self::NewEngland39 { plant } => new_england39::bundle(plant),
            Self::Ieee421Baseline { baseline } => ieee421_baseline::bundle(baseline),
            Self::GridPlant { plant } => grid_plant::bundle(plant),
        }
    }
}

/// A test design with a closed-form response (see its `note`), not the paper's controller: the
/// report's sections 1–2, the fuzz harness and the Python validation check the controller FMU
/// against it.
pub const TEST_DESIGN: &str = include_str!("../../../../data/designs/test-diagonal-7.json");

/// The design of the default export: `gridfmu design --enhanced` with default settings on the
/// default case (deterministic): Design A with the enhanced controller's section, which the
/// controller FMU runs (against Design A: Σ CCT 11.70 s against 10.77 s, though 5 ms lower on 5
/// of 36 sites; no load-step offset against 2.7 %; damping as good or better: docs/design.md).
#[cfg(feature = "design")]
pub fn default_design() -> Result<DesignFile, String> {
    use crate::control::design::{self, DesignOrder, DesignSettings};
    let case = crate::power::case::load_case(crate::power::case::DEFAULT_CASE)
        .map_err(|e| format!("default case: {e}"))?;
    let settings = DesignSettings::default();
    let vc = design::voltage_design(&case, &settings).map_err(|e| e.to_string())?;
    let e = design::finish_enhanced(&case, &vc, &settings).map_err(|e| e.to_string())?;
    let d = design::finish(&case, vc, DesignOrder::A, &settings).map_err(|e| e.to_string())?;
    let mut f = d.to_file(&case.name, &settings);
    e.add_to(&mut f, &settings);
    Ok(f)
}

/// The configurations of the default export (one per FMU): the controller of [`default_design`]
/// and the plant side of configuration `designed` (G4 `external_vc`, G2 `avr` with its PSS
/// outside), so that the two connect as they are; and the baseline of the default case
/// (connects to the plant side `baseline-fmu`).
#[cfg(feature = "design")]
pub fn default_configs() -> Result<Vec<FmuConfig>, String> {
    default_configs_for(default_design()?)
}

/// [`default_configs`] around a design already computed (it must be [`default_design`]'s for the
/// checked-in model descriptions).
pub fn default_configs_for(design: DesignFile) -> Result<Vec<FmuConfig>, String> {
    let case = crate::power::case::load_case(crate::power::case::DEFAULT_CASE)
        .map_err(|e| format!("default case: {e}"))?;
    let baseline = ieee421_baseline::BaselineConfig::new(&case)?;
    let plant = new_england39::PlantFmuConfig::new(
        case,
        crate::power::plant::config::Configuration::Designed,
        crate::power::disturbance::Scenario::flat(),
    )?;
    Ok(vec![
        FmuConfig::RobustExcitation {
            design: Box::new(design),
        },
        FmuConfig::NewEngland39 {
            plant: Box::new(plant),
        },
        FmuConfig::Ieee421Baseline {
            baseline: Box::new(baseline),
        },
    ])
}

/// The factory `fmi2Instantiate` calls.
pub fn factory(resources: &Path) -> Result<ModelBundle, String> {
    let path = resources.join(RESOURCE_FILE);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let res: ResourceFile = serde_json::from_str(&text).map_err(|e| {
        format!(
            "{} is not a valid gridfmu resource file: {e}",
            path.display()
        )
    })?;
    if res.format != RESOURCE_FORMAT {
        return Err(format!(
            "{} has format {}, this binary reads format {RESOURCE_FORMAT}",
            path.display(),
            res.format
        ));
    }
    res.config.bundle()
}

gridfmu_fmi::export_fmi2!(crate::fmus::factory);
gridfmu_fmi::export_fmi3!(crate::fmus::factory);

/// The modelDescription.xml of a configuration.
pub fn model_description(config: &FmuConfig) -> Result<ModelDescription, String> {
    let b = config.bundle()?;
    Ok(ModelDescription::from_table(&b.info, &b.table))
}

/// The FMI 3.0 modelDescription.xml of a configuration.
pub fn model_description_fmi3(config: &FmuConfig) -> Result<String, String> {
    let b = config.bundle()?;
    Ok(gridfmu_fmi::fmi3::description::to_xml(&b.info, &b.table))
}

/// Write `<out_dir>/<modelIdentifier>.fmu` for a configuration, with `binaries` (the built
/// `libgridfmu_models.so`, a path, or one library per platform) as its binaries; the README
/// gets a paragraph naming them. Returns the path written.
pub fn export(
    config: &FmuConfig,
    binaries: impl Into<Binaries>,
    out_dir: &Path,
    readme: &str,
) -> Result<PathBuf, PackageError> {
    export_as(FmiVersion::Fmi2, config, binaries, out_dir, readme)
}

/// [`export`] as an FMI 2.0 or an FMI 3.0 FMU: the same binaries (the cdylib exports both
/// APIs), resources and documentation; the modelDescription.xml and the binaries' folders of
/// that version.
pub fn export_as(
    version: FmiVersion,
    config: &FmuConfig,
    binaries: impl Into<Binaries>,
    out_dir: &Path,
    readme: &str,
) -> Result<PathBuf, PackageError> {
    let binaries = binaries.into();
    let b = config.bundle().map_err(PackageError::Model)?;
    let readme = format!(
        "{readme}\n{}",
        binaries_paragraph(&binaries, &b.info.model_identifier, version)
    );
    let readme = readme.as_str();
    let md = ModelDescription::from_table(&b.info, &b.table);
    let resource = serde_json::to_string_pretty(&ResourceFile {
        format: RESOURCE_FORMAT,
        config: config.clone(),
    })
    .expect("resource file serialises");
    let id = &b.info.model_identifier;
    let model_description = match version {
        FmiVersion::Fmi2 => md.to_xml(),
        FmiVersion::Fmi3 => gridfmu_fmi::fmi3::description::to_xml(&b.info, &b.table),
    };
    let contents = FmuContents {
        fmi_version: version,
        model_identifier: id.clone(),
        model_description,
        binaries,
        resources: vec![(RESOURCE_FILE.into(), resource.into_bytes())],
        documentation: vec![
            ("README.md".into(), readme.as_bytes().to_vec()),
            (
                "index.html".into(),
                documentation_html(&md, readme).into_bytes(),
            ),
        ],
    };
    std::fs::create_dir_all(out_dir)
        .map_err(|e| PackageError::Io(out_dir.display().to_string(), e))?;
    let path = out_dir.join(format!("{id}.fmu"));
    write_fmu(&path, &contents)?;
    Ok(path)
}

/// What the README says of each binary: where it is, what it was built for, what it needs.
fn binaries_paragraph(binaries: &Binaries, id: &str, version: FmiVersion) -> String {
    let mut s = String::from("Binaries (one modelDescription.xml serves them all):\n");
    for p in binaries.platforms() {
        let needs = match p {
            Platform::Linux64 => "x86-64 Linux, glibc 2.34 or later (built on Debian 12)",
            Platform::Win64 => {
                "x86-64 Windows 10 or later (Rust target x86_64-pc-windows-gnu; \
                 imports only Windows system DLLs)"
            }
        };
        let entry = match version {
            FmiVersion::Fmi2 => p.binary_entry(id),
            FmiVersion::Fmi3 => p.fmi3_binary_entry(id),
        };
        s.push_str(&format!("  {entry}: {needs}\n"));
    }
    s
}

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn documentation_html(md: &ModelDescription, readme: &str) -> String {
    let mut rows = String::new();
    for v in &md.model_variables.variables {
        let (ty, attrs) = v
            .type_and_attrs()
            .map(|(t, a)| (t.xml_name(), a.clone()))
            .unwrap_or(("?", Default::default()));
        rows.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape_html(&v.name),
            ty,
            v.causality.as_deref().unwrap_or("local"),
            attrs.unit.as_deref().unwrap_or(""),
            attrs.start.as_deref().unwrap_or(""),
            escape_html(v.description.as_deref().unwrap_or(""))
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title></head><body>\n\
         <h1>{name}</h1>\n<pre>{readme}</pre>\n<h2>Variables</h2>\n<table border=\"1\">\n\
         <tr><th>name</th><th>type</th><th>causality</th><th>unit</th><th>start</th><th>description</th></tr>\n\
         {rows}</table>\n</body></html>\n",
        name = escape_html(&md.model_name),
        readme = escape_html(readme)
    )
}
