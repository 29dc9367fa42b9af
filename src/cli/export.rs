//! `gridfmu export` and `gridfmu model-descriptions`.

use std::path::PathBuf;

use anyhow::Context;
use gridfmu::fmi::instance::FmiVersion;
use gridfmu::fmus::{self, FmuConfig};
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::config::Configuration;
use gridfmu::studies::error::load_case;
use gridfmu::studies::pairs::{self, Controllers};
use gridfmu::studies::{cross_check, designs};

/// Arguments of `gridfmu export`.
#[derive(Debug, Clone, clap::Args)]
pub struct ExportArgs {
    /// Folder to write the .fmu files to, and the SSP package of the pair the plant side was
    /// exported for (`NewEngland39_RobustExcitation.ssp` for vc/designed/design-b,
    /// `NewEngland39_Ieee421Baseline.ssp` for baseline-fmu).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Design file (JSON, docs/model.md §Product "The design file") for RobustExcitation.fmu; without
    /// it the design is computed (`gridfmu design` with --order and --settings) and written
    /// beside the FMUs as design.json.
    #[arg(long, value_name = "FILE")]
    pub design: Option<PathBuf>,
    /// Which controller RobustExcitation.fmu runs when the design is computed: `enhanced` (the
    /// supervised minimax LQG controller with integral action on Design A's voltage design,
    /// docs/design.md) or `paper` (the paper's controller of --order).
    #[arg(long, value_enum, default_value = "enhanced")]
    pub controller: ControllerArg,
    /// Design order of the paper's controller (`--controller paper`): A or B.
    #[arg(long, default_value = "A")]
    pub order: gridfmu::control::design::DesignOrder,
    /// Design settings (TOML) when the design is computed.
    #[arg(long)]
    pub settings: Option<PathBuf>,
    /// Case of NewEngland39.fmu and of Ieee421Baseline.fmu's operating point: a built-in name (ne39-paper, ne39-paper-a, ne39-paper-cgmes, ne39-pai) or a case file;
    /// or an imported case (FILE.raw or FILE.m, with --dyr): then only its plant FMU,
    /// GridPlant.fmu, is written (docs/cases.md, "The plant FMU of an imported case").
    #[arg(long, default_value = "ne39-paper")]
    pub case: String,
    /// PSS/E dynamic data of an imported case (`--case FILE.raw` or `FILE.m`).
    #[arg(long, value_name = "FILE.dyr")]
    pub dyr: Option<PathBuf>,
    /// Imported cases: build the grid without the `.dyr` records of models gridfmu lacks.
    #[arg(long)]
    pub drop_unsupported: bool,
    /// Imported cases: psse (default) or andes conventions (docs/cases.md).
    #[arg(long, default_value = "psse")]
    pub conventions: gridfmu::power::grid::Conventions,
    /// Imported cases: the start value of the FMU's `integratorStep` (s; default 1/240).
    #[arg(long)]
    pub integrator_step: Option<f64>,
    /// Configuration whose excitation modes become the plant's start values (none, avr, manual,
    /// baseline, case; baseline-fmu: the plant side of Ieee421Baseline.fmu; vc, designed, design-b, enhanced: the plant side, G4 `external_vc` and G2's PSS outside,
    /// so that RobustExcitation.fmu connects to it); every mode stays a parameter of the FMU.
    #[arg(long, default_value = "designed")]
    pub plant_config: Configuration,
    /// Scenario whose disturbances become the start values of the plant's event slots (a name,
    /// or for an imported case also a scenario file, as `gridfmu simulate --scenario` takes).
    #[arg(long, default_value = "flat")]
    pub scenario: String,
    /// A built library to package: FILE for this platform (default: libgridfmu_models.so next
    /// to this executable), PLATFORM=FILE for another (win64=…/gridfmu_models.dll; default:
    /// target/x86_64-pc-windows-gnu/<profile>/, where cargo builds it). Repeatable.
    #[arg(long, value_name = "[PLATFORM=]FILE")]
    pub library: Vec<super::LibraryArg>,
    /// The platforms to put binaries for into every FMU, comma-separated (linux64, win64);
    /// default: every platform whose library is built (this platform's always).
    #[arg(long, value_delimiter = ',', value_name = "LIST")]
    pub platforms: Option<Vec<gridfmu::fmi::platform::Platform>>,
    /// The FMI versions to export, comma-separated: 2 (the .fmu files in OUT, and the SSP
    /// package) and 3 (FMI 3.0 co-simulation FMUs of the same three models in OUT/fmi3/, from
    /// the same variable tables and binaries, with Ac, Bc, Cc as array variables). Default 2:
    /// what every engine of docs/interop.md imports and the SSP package references (SSP 1.0
    /// names FMI 2.0 types).
    #[arg(long, value_delimiter = ',', value_name = "LIST", default_value = "2")]
    pub fmi: Vec<FmiArg>,
    /// Also write the FMI cross-check files of the three FMUs (`_in.csv`, `_ref.csv`, `_ref.opt`,
    /// ReadMe.md) under OUT/cross-check/fmus/2.0/cs/linux64/gridfmu/<version>/<Model>/.
    #[arg(long)]
    pub cross_check: bool,
}

/// The controller `gridfmu export` computes for RobustExcitation.fmu.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ControllerArg {
    /// The enhanced controller (Design A's file with its `enhanced` section).
    Enhanced,
    /// The paper's controller of `--order`.
    Paper,
}

/// An FMI version `gridfmu export` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FmiArg {
    /// FMI 2.0.
    #[value(name = "2")]
    Fmi2,
    /// FMI 3.0.
    #[value(name = "3")]
    Fmi3,
}

/// Run `gridfmu export`.
pub fn run(args: &ExportArgs) -> anyhow::Result<()> {
    if gridfmu::power::import::is_network_file(&args.case) {
        return run_grid(args);
    }
    if args.dyr.is_some() || args.drop_unsupported || args.integrator_step.is_some() {
        anyhow::bail!(
            "--dyr, --drop-unsupported and --integrator-step are for imported cases (--case \
             FILE.raw or FILE.m); case `{}` is a gridfmu case file",
            args.case
        );
    }
    // Every input is read and checked, and the design is ready, before the first file is written.
    let lib = super::binaries(&args.library, args.platforms.as_deref())?;
    let case = load_case(&args.case)?;
    let scenario = Scenario::named(&args.scenario)?;
    super::output_folder("--out", &args.out)?;
    let (design, computed) = match &args.design {
        Some(design_path) => (
            gridfmu::control::design_file::DesignFile::load(design_path)
                .with_context(|| format!("--design {}", design_path.display()))?,
            false,
        ),
        None => {
            let settings = designs::load_settings(args.settings.as_deref())?;
            match args.controller {
                ControllerArg::Paper => {
                    let d = designs::compute(&case, &settings, args.order)?;
                    (d.to_file(&case.name, &settings), true)
                }
                ControllerArg::Enhanced => {
                    if args.order != gridfmu::control::design::DesignOrder::A {
                        anyhow::bail!(
                            "--order B: the enhanced controller is designed on Design A's voltage \
                             design; use --controller paper --order B for the paper's Design B"
                        );
                    }
                    let (a, e) = designs::compute_enhanced(&case, &settings)?;
                    (designs::enhanced_file(&case.name, &a, &e, &settings), true)
                }
            }
        }
    };
    let warning = pairs::controller_warning(&design).with_context(|| match &args.design {
        Some(p) => format!("--design {}", p.display()),
        None => "the computed design".to_string(),
    })?;
    let platforms = lib
        .platforms()
        .map(|p| p.to_string())
        .collect::<Vec<_>>()
        .join(", ");
    if computed {
        let p = args.out.join("design.json");
        std::fs::write(&p, format!("{}\n", design.to_json()))
            .with_context(|| format!("writing {}", p.display()))?;
        match args.controller {
            ControllerArg::Paper => {
                outln!("wrote {} (computed: order {:?})", p.display(), args.order)
            }
            ControllerArg::Enhanced => outln!(
                "wrote {} (computed: Design A with the enhanced controller, which RobustExcitation.fmu runs)",
                p.display()
            ),
        }
    }
    if let Some(w) = warning {
        eprintln!("warning: {w}");
    }
    if args.fmi.contains(&FmiArg::Fmi2) {
        let v = FmiVersion::Fmi2;
        let plant =
            pairs::export_plant_as(&case, args.plant_config, &scenario, &lib, v, &args.out)?;
        outln!("wrote {} ({platforms})", plant.display());
        let baseline = pairs::export_baseline(&args.case, &lib, v, &args.out)?;
        outln!("wrote {} ({platforms})", baseline.display());
        let ctrl = pairs::export_controller(&design, &lib, v, &args.out)?;
        outln!("wrote {} ({platforms})", ctrl.display());
        // The SSP of the pair the plant was exported for (its plant side decides the controller).
        let config = match args.plant_config {
            Configuration::BaselineFmu => Some(Configuration::Baseline),
            c if c.is_designed() => Some(c),
            _ => None,
        };
        if let Some(config) = config {
            // `pairing` picks the controller by configuration; here there is just the one exported.
            let ctrls = Controllers {
                design_a: ctrl.clone(),
                design_b: ctrl.clone(),
                enhanced: ctrl.clone(),
                vc_limits: [design.vc_limits; 3],
                baseline: baseline.clone(),
            };
            let partner = if config == Configuration::Baseline {
                "Ieee421Baseline"
            } else {
                "RobustExcitation"
            };
            let name = format!("NewEngland39_{partner}");
            let stop = scenario.default_stop;
            let sys = pairs::ssp_system(
                &name,
                &plant,
                config,
                &ctrls,
                stop,
                pairs::DEFAULT_COMMUNICATION_STEP,
            );
            let path = gridfmu::fmi::ssp::write_ssp(&sys, &args.out.join(format!("{name}.ssp")))?;
            outln!("wrote {} (configuration {config})", path.display());
        }
        if args.cross_check {
            let fmus = [
                ("RobustExcitation".to_string(), ctrl),
                ("Ieee421Baseline".to_string(), baseline),
                ("NewEngland39".to_string(), plant),
            ];
            for dir in cross_check::write_all(&fmus, &args.out.join("cross-check"))? {
                outln!("wrote {}", dir.display());
            }
        }
    }
    if args.fmi.contains(&FmiArg::Fmi3) {
        let dir = args.out.join("fmi3");
        let v = FmiVersion::Fmi3;
        let p = pairs::export_plant_as(&case, args.plant_config, &scenario, &lib, v, &dir)?;
        outln!("wrote {} (FMI 3.0; {platforms})", p.display());
        let b = pairs::export_baseline(&args.case, &lib, v, &dir)?;
        outln!("wrote {} (FMI 3.0; {platforms})", b.display());
        let c = pairs::export_controller(&design, &lib, v, &dir)?;
        outln!("wrote {} (FMI 3.0; {platforms})", c.display());
    }
    Ok(())
}

/// `gridfmu export --case FILE.raw|FILE.m --dyr FILE.dyr`: GridPlant.fmu in the FMI versions
/// asked (FMI 3.0 in OUT/fmi3/), for the platforms asked.
fn run_grid(args: &ExportArgs) -> anyhow::Result<()> {
    use gridfmu::fmus::grid_plant::{self, GridFmuConfig};
    use gridfmu::power::grid::Conventions;
    use gridfmu::power::import;
    let Some(dyr) = &args.dyr else {
        anyhow::bail!(
            "an imported case needs its dynamic data: --dyr FILE.dyr (the machines, exciters, \
             stabilisers and governors of its generators)"
        );
    };
    if args.design.is_some() || args.cross_check || args.settings.is_some() {
        anyhow::bail!(
            "--design, --settings and --cross-check are for the 39-bus FMUs; an imported case \
             exports its plant FMU only"
        );
    }
    let lib = super::binaries(&args.library, args.platforms.as_deref())?;
    let scenario = super::simulate::load_scenario(&args.scenario)?;
    let name_of = |p: &std::path::Path| {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| p.display().to_string())
    };
    let case_path = std::path::Path::new(&args.case);
    let (network_text, _) = import::read_text(case_path)?;
    let (dyr_text, _) = import::read_text(dyr)?;
    let mut cfg = GridFmuConfig::new(&name_of(case_path), &network_text, &name_of(dyr), &dyr_text);
    cfg.conventions = match args.conventions {
        Conventions::Psse => "psse",
        Conventions::Andes => "andes",
    }
    .into();
    cfg.drop_unsupported = args.drop_unsupported;
    if let Some(h) = args.integrator_step {
        if !(h.is_finite() && h > 0.0 && h <= 0.1) {
            anyhow::bail!("--integrator-step {h} s: must be in (0, 0.1] s");
        }
        cfg.integrator_step = h;
    }
    cfg.scenario = scenario;
    // Built here once for the report and the errors (naming file, line and record) before any
    // file is written; the FMU builds it again at instantiation.
    let (g, report) = cfg
        .build()
        .map_err(anyhow::Error::msg)
        .with_context(|| format!("--case {} --dyr {}", args.case, dyr.display()))?;
    for line in &report {
        outln!("{line}");
    }
    super::output_folder("--out", &args.out)?;
    let platforms = lib
        .platforms()
        .map(|p| p.to_string())
        .collect::<Vec<_>>()
        .join(", ");
    let readme = grid_readme(&cfg, &g);
    let config = FmuConfig::GridPlant {
        plant: Box::new(cfg),
    };
    let what = format!(
        "{} generators, {} buses, {} states",
        g.units.len(),
        g.bus_numbers.len(),
        g.x0.len()
    );
    for (arg, version, dir, tag) in [
        (FmiArg::Fmi2, FmiVersion::Fmi2, args.out.clone(), "FMI 2.0"),
        (
            FmiArg::Fmi3,
            FmiVersion::Fmi3,
            args.out.join("fmi3"),
            "FMI 3.0",
        ),
    ] {
        if args.fmi.contains(&arg) {
            let p = fmus::export_as(version, &config, &lib, &dir, &readme).with_context(|| {
                format!("writing {}.fmu ({what})", grid_plant::MODEL_IDENTIFIER)
            })?;
            outln!("wrote {} ({tag}; {what}; {platforms})", p.display());
        }
    }
    Ok(())
}

/// README carried inside GridPlant.fmu.
fn grid_readme(
    cfg: &gridfmu::fmus::grid_plant::GridFmuConfig,
    g: &gridfmu::power::grid::Grid,
) -> String {
    let names: Vec<&str> = g.units.iter().map(|u| u.name.as_str()).collect();
    format!(
        "GridPlant.fmu (gridfmu {ver})\n\n\
         The plant of the imported case {net} with {dyr} ({conv} conventions{drop}): {n} generators \
         ({names}), {buses} buses, {states} states, integrated inside fmi2DoStep by fourth-order \
         Runge-Kutta (internal step `integratorStep`, default {h} s). Its modelDescription.xml is \
         generated from the case by `gridfmu export`; the FMU carries the text of both files in \
         resources/gridfmu.json and builds the grid at fmi2Instantiate.\n\n\
         Inputs per generator G.Vs, G.dEfd (0 at the operating point). Outputs per generator delta \
         (rad), omega, Vt, Pe, Qe (pu, system base), Efd, Tm (pu, machine base), VsTotal (simulate's Vs); per bus V<bus>; \
         lossOfSynchronism. Disturbances: {slots} event slots event[k].kind/time/bus/from/to/\
         fraction/clearTime (kind: 0 none, 1 bus 3-phase fault, 5 line trip, 6 load step).\n",
        ver = env!("CARGO_PKG_VERSION"),
        net = cfg.network_file,
        dyr = cfg.dyr_file,
        conv = cfg.conventions,
        drop = if cfg.drop_unsupported {
            ", unsupported records dropped"
        } else {
            ""
        },
        n = g.units.len(),
        names = names.join(", "),
        buses = g.bus_numbers.len(),
        states = g.x0.len(),
        h = cfg.integrator_step,
        slots = gridfmu::fmus::grid_plant::EVENT_SLOTS,
    )
}

/// Arguments of `gridfmu model-descriptions`.
#[derive(Debug, Clone, clap::Args)]
pub struct ModelDescriptionsArgs {
    /// Folder to write <modelIdentifier>.xml files to (FMI 2.0), and fmi3/<modelIdentifier>.xml
    /// (FMI 3.0).
    #[arg(long, value_name = "DIR", default_value = "modelDescription")]
    pub out: PathBuf,
}

/// Write the modelDescription.xml of every FMU of the default export.
pub fn run_model_descriptions(args: &ModelDescriptionsArgs) -> anyhow::Result<()> {
    std::fs::create_dir_all(&args.out)?;
    for c in fmus::default_configs().map_err(anyhow::Error::msg)? {
        let md = fmus::model_description(&c).map_err(anyhow::Error::msg)?;
        let id = md
            .co_simulation
            .as_ref()
            .map(|c| c.model_identifier.clone())
            .unwrap_or_default();
        let path = args.out.join(format!("{id}.xml"));
        std::fs::write(&path, md.to_xml())?;
        outln!("wrote {}", path.display());
        let dir3 = args.out.join("fmi3");
        std::fs::create_dir_all(&dir3)?;
        let path = dir3.join(format!("{id}.xml"));
        std::fs::write(
            &path,
            fmus::model_description_fmi3(&c).map_err(anyhow::Error::msg)?,
        )?;
        outln!("wrote {}", path.display());
    }
    Ok(())
}
