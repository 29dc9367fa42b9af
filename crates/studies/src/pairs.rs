//! The pairs of FMUs and how they are wired: the plant FMU beside the designed controller
//! (`RobustExcitation.fmu`, Design A or B) or the conventional baseline (`Ieee421Baseline.fmu`).
//! [`pairing`] is the one statement of each pair's connections; the master runs ([`run`]), the
//! SSP packages ([`ssp_system`]), the tests, the examples and the Python validation (through the
//! SSD) all take it from here.

use std::path::{Path, PathBuf};

use gridfmu_fmi::instance::FmiVersion;
use gridfmu_fmi::package::Binaries;
use gridfmu_host::import::InstantiateOptions;
use gridfmu_host::master::{Experiment, Master, MasterError, Ordering, Recording, RunEnd};
use gridfmu_host::ssp::{ConnectorKind, SspComponent, SspSystem};
use gridfmu_models::control::design_file::DesignFile;
use gridfmu_models::fmus::ieee421_baseline::BaselineConfig;
use gridfmu_models::fmus::new_england39::PlantFmuConfig;
use gridfmu_models::fmus::{self, FmuConfig};
use gridfmu_models::power::case::Case;
use gridfmu_models::power::disturbance::Scenario;
use gridfmu_models::power::plant::{Configuration, StudyGenerators};

use crate::error::{StudyError, load_case};

/// The plant signals every run records (G4 and G2 are the study's generators `g`).
pub fn signals(g: StudyGenerators) -> [String; 8] {
    let (g2, g4) = (g.pss, g.vc);
    [
        format!("G{g4}.Vt"),
        format!("G{g4}.P"),
        format!("G{g4}.Efd"),
        format!("G{g2}.Vt"),
        format!("G{g2}.Q"),
        format!("G{g2}.delta"),
        format!("G{g4}.delta"),
        "G5.delta".to_string(),
    ]
}

/// The controller FMUs a run may need.
pub struct Controllers {
    /// RobustExcitation.fmu of Design A.
    pub design_a: PathBuf,
    /// RobustExcitation.fmu of Design B.
    pub design_b: PathBuf,
    /// RobustExcitation.fmu of the enhanced controller (a design file with its section).
    pub enhanced: PathBuf,
    /// Ieee421Baseline.fmu (ESAC1A on G4, IEEEST on G2) at the case's operating point.
    pub baseline: PathBuf,
    /// The Vc limits of Design A, Design B and the enhanced controller (pu).
    pub vc_limits: [[f64; 2]; 3],
}

impl Controllers {
    /// The Vc limits of the controller FMU of `config` (pu), if it has one.
    pub fn vc_limits_of(&self, config: Configuration) -> Option<[f64; 2]> {
        match config {
            Configuration::Vc | Configuration::Designed => Some(self.vc_limits[0]),
            Configuration::DesignB => Some(self.vc_limits[1]),
            Configuration::Enhanced => Some(self.vc_limits[2]),
            _ => None,
        }
    }
}

impl Controllers {
    /// Export the designs' controller FMUs into `dir/A`, `dir/B`, `dir/enhanced` (`e` must have
    /// an `enhanced` section) and the baseline FMU of case `case` into `dir/baseline`.
    pub fn export(
        a: &DesignFile,
        b: &DesignFile,
        e: &DesignFile,
        case: &str,
        lib: &Path,
        dir: &Path,
    ) -> Result<Self, StudyError> {
        if e.enhanced.is_none() {
            return Err(StudyError::Invalid {
                what: "the enhanced controller's design".into(),
                reason: "it has no `enhanced` section".into(),
            });
        }
        let lib = &Binaries::host(lib);
        Ok(Self {
            design_a: export_controller(a, lib, FmiVersion::Fmi2, &dir.join("A"))?,
            design_b: export_controller(b, lib, FmiVersion::Fmi2, &dir.join("B"))?,
            enhanced: export_controller(e, lib, FmiVersion::Fmi2, &dir.join("enhanced"))?,
            baseline: export_baseline(case, lib, FmiVersion::Fmi2, &dir.join("baseline"))?,
            vc_limits: [
                a.vc_limits,
                b.vc_limits,
                e.enhanced
                    .as_ref()
                    .map_or(e.vc_limits, |s| [s.controller.vc_min, s.controller.vc_max]),
            ],
        })
    }
}

/// The outcome of one run.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// Configuration.
    pub config: Configuration,
    /// The recording.
    pub rec: Recording,
    /// How it ended.
    pub end: RunEnd,
}

impl RunResult {
    /// Whether it reached the stop time.
    pub fn completed(&self) -> bool {
        self.end == RunEnd::Completed
    }

    /// A column of the recording (`plant.` prefix implied).
    pub fn signal(&self, s: &str) -> Vec<f64> {
        self.rec.column(&format!("plant.{s}")).unwrap_or_default()
    }
}

/// The plant-side configuration of the exported plant FMU for a run in `config`: the designed
/// configurations read Vc and G2's Vs from RobustExcitation.fmu; `baseline` reads dEfd and G2's Vs
/// from Ieee421Baseline.fmu.
fn plant_side(config: Configuration) -> Configuration {
    match config {
        c if c.is_designed() => Configuration::Designed,
        Configuration::Baseline => Configuration::BaselineFmu,
        c => c,
    }
}

/// Export the plant FMU of `scenario` in `config` into `dir`.
pub fn export_plant(
    case: &Case,
    config: Configuration,
    scenario: &Scenario,
    lib: &Path,
    dir: &Path,
) -> Result<PathBuf, StudyError> {
    export_plant_as(
        case,
        plant_side(config),
        scenario,
        &Binaries::host(lib),
        FmiVersion::Fmi2,
        dir,
    )
}

/// Export the plant FMU of `scenario` with the plant-side configuration `config` as it is (e.g.
/// `designed`: G4 `external_vc` and G2's PSS outside, ready for the controller) into `dir`,
/// with the binaries `lib`, as an FMU of FMI `version`.
pub fn export_plant_as(
    case: &Case,
    config: Configuration,
    scenario: &Scenario,
    lib: &Binaries,
    version: FmiVersion,
    dir: &Path,
) -> Result<PathBuf, StudyError> {
    let what = || format!("NewEngland39.fmu (case `{}`, `{config}`)", case.name);
    let cfg = PlantFmuConfig::new(case.clone(), config, scenario.clone()).map_err(|reason| {
        StudyError::Invalid {
            what: what(),
            reason,
        }
    })?;
    let readme = plant_readme(&cfg);
    fmus::export_as(
        version,
        &FmuConfig::NewEngland39 {
            plant: Box::new(cfg),
        },
        lib,
        dir,
        &readme,
    )
    .map_err(|source| StudyError::Package {
        what: what(),
        source,
    })
}

/// How a configuration is wired: the controller FMU beside the plant (if any), the connections,
/// the controller's parameters and the controller signals to record.
#[derive(Debug, Clone)]
pub struct Pairing {
    /// Instance name and FMU of the controller.
    pub partner: Option<(&'static str, PathBuf)>,
    /// Connections `(from, to)`, signal names `instance.variable`.
    pub connections: Vec<(String, String)>,
    /// Parameters `(instance.variable, value)` set before initialisation.
    pub parameters: Vec<(&'static str, f64)>,
    /// The controller outputs recorded.
    pub recorded: Vec<String>,
}

impl Pairing {
    /// Wire the pair into `m`, which holds the plant as instance `plant`: add the controller,
    /// connect, set its parameters, record its outputs.
    pub fn wire(&self, m: &mut Master) -> Result<(), MasterError> {
        if let Some((name, fmu)) = &self.partner {
            m.add_fmu(name, fmu, InstantiateOptions::default())?;
        }
        for (a, b) in &self.connections {
            m.connect(a, b)?;
        }
        for (sig, v) in &self.parameters {
            m.set_parameter(sig, *v)?;
        }
        for sig in &self.recorded {
            m.record(sig)?;
        }
        Ok(())
    }
}

/// The wiring of `config` (the plant is instance `plant`) with the controller FMUs of `ctrls`,
/// the study's controllers on the default generators.
pub fn pairing(config: Configuration, ctrls: &Controllers) -> Pairing {
    let partner = match config {
        Configuration::DesignB => &ctrls.design_b,
        Configuration::Baseline => &ctrls.baseline,
        Configuration::Enhanced => &ctrls.enhanced,
        _ => &ctrls.design_a,
    };
    pairing_with(config, partner, StudyGenerators::default())
}

/// The wiring of `config` with `partner` as its controller FMU (RobustExcitation.fmu for the
/// designed configurations, Ieee421Baseline.fmu for `baseline`; unused for configurations
/// without a controller FMU), on the generators `g`.
pub fn pairing_with(config: Configuration, partner: &Path, g: StudyGenerators) -> Pairing {
    let (g2, g4) = (g.pss, g.vc);
    let designed = |fmu: &Path, pss_off: bool| Pairing {
        partner: Some(("ctrl", fmu.to_path_buf())),
        connections: vec![
            (format!("plant.G{g4}.dVtr"), format!("ctrl.G{g4}.dVtr")),
            (format!("plant.G{g2}.dOmega"), format!("ctrl.G{g2}.dOmega")),
            (format!("ctrl.G{g4}.Vc"), format!("plant.G{g4}.Vc")),
            (format!("ctrl.G{g2}.Vs"), format!("plant.G{g2}.Vs")),
        ],
        // "Voltage controller only": the PSS output off.
        parameters: if pss_off {
            vec![("ctrl.enablePss", 0.0)]
        } else {
            vec![]
        },
        recorded: vec![format!("ctrl.G{g4}.Vc"), format!("ctrl.G{g2}.Vs")],
    };
    match config {
        Configuration::Designed | Configuration::DesignB | Configuration::Enhanced => {
            designed(partner, false)
        }
        Configuration::Vc => designed(partner, true),
        Configuration::Baseline => Pairing {
            partner: Some(("base", partner.to_path_buf())),
            connections: vec![
                (format!("plant.G{g4}.dVt"), format!("base.G{g4}.dVt")),
                (format!("plant.G{g4}.dIfd"), format!("base.G{g4}.dIfd")),
                (format!("plant.G{g2}.dOmega"), format!("base.G{g2}.dOmega")),
                (format!("base.G{g4}.dEfd"), format!("plant.G{g4}.dEfd")),
                (format!("base.G{g2}.Vs"), format!("plant.G{g2}.Vs")),
            ],
            parameters: vec![],
            recorded: vec![format!("base.G{g4}.dEfd"), format!("base.G{g2}.Vs")],
        },
        _ => Pairing {
            partner: None,
            connections: vec![],
            parameters: vec![],
            recorded: vec![],
        },
    }
}

/// Run one configuration of a scenario through the master.
pub fn run(
    plant: &Path,
    config: Configuration,
    ctrls: &Controllers,
    stop: f64,
    step: f64,
    ordering: Ordering,
) -> Result<RunResult, StudyError> {
    let e = |what: &str| StudyError::master(format!("{what} (configuration `{config}`)"));
    let mut m = Master::new();
    m.add_fmu("plant", plant, InstantiateOptions::default())
        .map_err(e("loading the plant FMU"))?;
    pairing(config, ctrls)
        .wire(&mut m)
        .map_err(e("wiring the controller FMU"))?;
    for s in signals(StudyGenerators::default()) {
        m.record(&format!("plant.{s}")).map_err(e("recording"))?;
    }
    let (rec, end) = m
        .run(&Experiment {
            start: 0.0,
            stop,
            step,
            ordering,
            record_every: 1,
        })
        .map_err(e("running"))?;
    Ok(RunResult { config, rec, end })
}

/// The SSP 1.0 system of one run: the plant FMU and its controller, wired as [`pairing`] says,
/// with the plant's [`signals`] as extra output connectors (so that SSP tools record them), the
/// default experiment 0 … `stop` and the communication step `step` (s).
pub fn ssp_system(
    name: &str,
    plant: &Path,
    config: Configuration,
    ctrls: &Controllers,
    stop: f64,
    step: f64,
) -> SspSystem {
    let p = pairing(config, ctrls);
    let split = |sig: &str| {
        let (i, v) = sig.split_once('.').unwrap_or(("", sig));
        (i.to_string(), v.to_string())
    };
    let mut comps: Vec<SspComponent> = vec![SspComponent {
        name: "plant".into(),
        fmu: plant.to_path_buf(),
        connectors: vec![],
    }];
    if let Some((n, fmu)) = &p.partner {
        comps.push(SspComponent {
            name: (*n).into(),
            fmu: fmu.clone(),
            connectors: vec![],
        });
    }
    let mut add = |sig: &str, kind: ConnectorKind| {
        let (i, v) = split(sig);
        if let Some(c) = comps.iter_mut().find(|c| c.name == i)
            && !c.connectors.iter().any(|(n, _)| n == &v)
        {
            c.connectors.push((v, kind));
        }
    };
    for (a, b) in &p.connections {
        add(a, ConnectorKind::Output);
        add(b, ConnectorKind::Input);
    }
    for (sig, _) in &p.parameters {
        add(sig, ConnectorKind::Parameter);
    }
    for s in signals(StudyGenerators::default()) {
        add(&format!("plant.{s}"), ConnectorKind::Output);
    }
    for s in &p.recorded {
        add(s, ConnectorKind::Output);
    }
    SspSystem {
        name: name.to_string(),
        components: comps,
        connections: p
            .connections
            .iter()
            .map(|(a, b)| {
                let (fc, fv) = split(a);
                let (tc, tv) = split(b);
                (fc, fv, tc, tv)
            })
            .collect(),
        parameters: p
            .parameters
            .iter()
            .map(|(sig, v)| {
                let (c, n) = split(sig);
                (c, n, *v)
            })
            .collect(),
        default_experiment: Some((0.0, stop)),
        communication_step: Some(step),
        description: format!(
            "gridfmu: NewEngland39.fmu in configuration `{config}` with its controller"
        ),
    }
}

/// The communication step an exported SSP package carries when nothing else sets it (s): the
/// step of the paper's experiments here (docs/experiments.md, chosen from the step study).
pub const DEFAULT_COMMUNICATION_STEP: f64 = 0.005;

/// A design held in memory that does not describe a controller.
fn in_memory(source: gridfmu_models::control::design_file::DesignError) -> StudyError {
    StudyError::DesignFile {
        path: PathBuf::new(),
        source,
    }
}

/// The warning to give before exporting `design`: its Ac is not Hurwitz (the controller is
/// unstable on its own, which an LQG controller may be). `None` if it is.
pub fn controller_warning(design: &DesignFile) -> Result<Option<String>, StudyError> {
    let ctrl = design.controller().map_err(in_memory)?;
    if let Some(e) = &design.enhanced {
        // The integral's own pole at 0 is the point of it, not an instability.
        let sa = e.controller.abscissa_without_integral();
        let sat = e.controller.saturated_abscissa();
        return Ok((sa >= 0.0 || sat >= 0.0).then(|| {
            format!(
                "the enhanced controller: largest real part of Ac's eigenvalues without the \
                 integral's {sa:.4} 1/s{}; on a limit its states follow Ac − Bw·Cc with the \
                 integral held, largest real part {sat:.4} 1/s{}; exporting anyway",
                if sa >= 0.0 {
                    " (unstable on its own, which an LQG controller may be)"
                } else {
                    ""
                },
                if sat < 0.0 {
                    ": no windup"
                } else {
                    ": **it can wind up**"
                }
            )
        }));
    }
    let sa = ctrl.vc.spectral_abscissa();
    Ok((sa >= 0.0).then(|| {
        format!(
            "Ac is not Hurwitz (largest real part {sa:.4} 1/s): the controller is unstable on its \
             own, which an LQG controller may be; exporting anyway"
        )
    }))
}

/// Export one controller FMU (see [`controller_warning`] for what to say first).
pub fn export_controller(
    design: &DesignFile,
    library: &Binaries,
    version: FmiVersion,
    out: &Path,
) -> Result<PathBuf, StudyError> {
    design.controller().map_err(in_memory)?;
    let config = FmuConfig::RobustExcitation {
        design: Box::new(design.clone()),
    };
    fmus::export_as(version, &config, library, out, &controller_readme(design)).map_err(|source| {
        StudyError::Package {
            what: "RobustExcitation.fmu".into(),
            source,
        }
    })
}

/// Export the baseline FMU (ESAC1A for G4, IEEEST for G2) at the operating point of `case`.
pub fn export_baseline(
    case: &str,
    library: &Binaries,
    version: FmiVersion,
    out: &Path,
) -> Result<PathBuf, StudyError> {
    let case = load_case(case)?;
    let what = || format!("Ieee421Baseline.fmu (case `{}`)", case.name);
    let cfg = BaselineConfig::new(&case).map_err(|reason| StudyError::Invalid {
        what: what(),
        reason,
    })?;
    let readme = baseline_readme(&cfg);
    fmus::export_as(
        version,
        &FmuConfig::Ieee421Baseline {
            baseline: Box::new(cfg),
        },
        library,
        out,
        &readme,
    )
    .map_err(|source| StudyError::Package {
        what: what(),
        source,
    })
}

/// README carried inside RobustExcitation.fmu.
pub fn controller_readme(design: &DesignFile) -> String {
    let note = design
        .note
        .as_deref()
        .map(|n| format!("Note: {n}"))
        .unwrap_or_default();
    let (g, p) = (&design.vc_generator, &design.pss_generator);
    let ver = env!("CARGO_PKG_VERSION");
    if let Some(e) = &design.enhanced {
        let c = &e.controller;
        let s = &c.supervision;
        return format!(
            "RobustExcitation.fmu (gridfmu {ver}): the enhanced controller\n\n\
             Beyond the paper (Hossain, Mahmud, Roy, Pota 2013), from the same design pipeline: a\n\
             minimax LQG controller with integral action designed in, on {g}'s own proportional regulator,\n\
             with anti-windup and fault supervision, and a conventional PSS for {p}:\n\n\
               Vc = clamp(Dc dVtr + clamp(Cc x, +-VcAuthority), VcMin, VcMax)   (Dc = {dc}: the regulator)\n\
               dx/dt = Ac x + Bc dVtr + Bw (Vc - Vc_cmd)                         (anti-windup: the observer sees\n\
                                                                                  the output actually applied)\n\
             State {int} is the integral of dVtr (zero offset after a load step), held while Vc is on a limit.\n\
             VcMin, VcMax = [{lo:.4}, {hi:.4}] pu are the exciter's floor and ceiling at the operating point.\n\
             Supervision ({sup}): dVtr < -{dip} pu forces VcMax and freezes the states until dVtr > -{rec} pu,\n\
             then VcMax is held {hold} s, the states reset ({reset}) and the output ramps back over {ramp} s.\n\n\
             PSS: Vs = Kstab sTw/(1+sTw) (1+sT1)/(1+sT2) (1+sT3)/(1+sT4) dOmega, tuned with this controller.\n\n\
             Inputs:  {g}.dVtr = Vtr - Vtr0 (pu, Vtr0 = {vtr0}), {p}.dOmega = omega - 1 (pu)\n\
             Outputs: {g}.Vc (pu; depends on {g}.dVtr at the same instant), {p}.Vs (pu)\n\
             Every signal is a deviation: 0 at the operating point. The states, the supervision's mode and\n\
             its timer are in the FMU state. Order n = {n}. Case: {case}.\n{note}\n\n\
             The binary is generic: it reads resources/gridfmu.json (the design) at fmi2Instantiate.\n",
            dc = c.dc,
            int = c.integrator.map_or("none".into(), |i| (i + 1).to_string()),
            lo = c.vc_min,
            hi = c.vc_max,
            sup = if s.enabled {
                "on"
            } else {
                "off by default; parameter `supervision`"
            },
            dip = s.dip_pu,
            rec = s.recover_pu,
            hold = s.hold_s,
            reset = if s.reset { "yes" } else { "no" },
            ramp = s.ramp_s,
            vtr0 = design.vtr0,
            n = c.order(),
            case = design.case,
        );
    }
    format!(
        "RobustExcitation.fmu (gridfmu {ver})\n\n\
         Robust excitation control after Hossain, Mahmud, Roy, Pota (2013): a dynamic output-feedback\n\
         voltage controller dx/dt = Ac x + Bc dVtr, Vc = Cc x (eqs 28-29) for {g}, and a conventional PSS\n\
         Vs = Kstab sTw/(1+sTw) (1+sT1)/(1+sT2) (1+sT3)/(1+sT4) dOmega for {p}.\n\n\
         Inputs:  {g}.dVtr = Vtr - Vtr0 (pu, Vtr0 = {vtr0}), {p}.dOmega = omega - 1 (pu)\n\
         Outputs: {g}.Vc (pu, limited to [VcMin, VcMax]), {p}.Vs (pu, limited to [VsMin, VsMax])\n\
         Every signal is a deviation: 0 at the operating point.\n\n\
         Each communication step is integrated exactly for inputs held over the step (zero-order hold).\n\
         Order n = {n}. Case: {case}.\n{note}\n\n\
         The binary is generic: it reads resources/gridfmu.json (the design) at fmi2Instantiate.\n",
        vtr0 = design.vtr0,
        n = design.order,
        case = design.case,
    )
}

/// README carried inside NewEngland39.fmu.
pub fn plant_readme(cfg: &PlantFmuConfig) -> String {
    format!(
        "NewEngland39.fmu (gridfmu {ver})\n\n\
         The New England 39-bus system (case `{case}`, configuration `{conf}`) with one-axis generators,\n\
         static exciters, induction motors and composite loads, integrated inside fmi2DoStep by an\n\
         implicit trapezoidal method (internal step `integratorStep`, default {h} s).\n\n\
         Inputs G<i>.Vc, G<i>.Vs, G<i>.dEfd are deviations (0 at the operating point); which one a\n\
         generator uses follows G<i>.excitationMode (0 fixed, 1 avr, 2 external_vc, 3 external_efd).\n\
         Outputs: per generator delta (rad, from the centre of inertia), omega, Vt, Vtr, Efd, Ifd, Eqp,\n\
         P (MW), Q (Mvar), and the deviations dVtr, dVt, dOmega, dIfd; per motor slip and P (MW);\n\
         Bus<k>.Vm; BusF.Vm (the fault node while it exists, else 0); lossOfSynchronism, motorStalled.\n\n\
         Disturbances: {slots} event slots event[k].kind/time/bus/from/to/fraction/clearTime/tripLine\n\
         (kind: 0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault,\n\
         5 line trip, 6 load step). Loss of synchronism (angle separation beyond\n\
         lossOfSynchronismAngle) or a network that no longer solves makes fmi2DoStep return\n\
         fmi2Discard with fmi2Terminated = true. A stalled motor sets motorStalled and the run goes on.\n\n\
         The binary is generic: it reads resources/gridfmu.json at fmi2Instantiate.\n",
        ver = env!("CARGO_PKG_VERSION"),
        case = cfg.case.name,
        conf = cfg.configuration,
        h = cfg.integrator_step,
        slots = gridfmu_models::fmus::new_england39::EVENT_SLOTS,
    )
}

/// README carried inside Ieee421Baseline.fmu.
pub fn baseline_readme(cfg: &BaselineConfig) -> String {
    format!(
        "Ieee421Baseline.fmu (gridfmu {ver})\n\n\
         The conventional comparison: an IEEE Std 421.5 ESAC1A exciter for G{g} (IEEE sample data)\n\
         and an IEEEST stabiliser for G{p} (tuned for G{p}), at the operating point of case `{case}`:\n\
         Vt0 = {vt0} pu, Ifd0 = {ifd0} pu, Efd0 = {efd0} pu (parameters).\n\n\
         Inputs:  G{g}.dVt = Vt - Vt0, G{g}.dIfd = Ifd - Ifd0, G{p}.dOmega = omega - 1 (pu)\n\
         Outputs: G{g}.dEfd = Efd - Efd0 (ESAC1A, Efd = VE*FEX(KC*IFD/VE)), G{p}.Vs (IEEEST, limited)\n\
         Every signal is a deviation: 0 at the operating point. Connect to NewEngland39.fmu exported\n\
         with --plant-config baseline-fmu (G{g} external_efd, G{p} PSS outside).\n\n\
         States integrated inside fmi2DoStep by RK4 in substeps of integratorStep (default {h} s).\n\
         The binary is generic: it reads resources/gridfmu.json at fmi2Instantiate.\n",
        ver = env!("CARGO_PKG_VERSION"),
        g = cfg.esac1a_generator,
        p = cfg.pss_generator,
        case = cfg.case,
        vt0 = cfg.vt0,
        ifd0 = cfg.ifd0,
        efd0 = cfg.efd0,
        h = cfg.integrator_step,
    )
}
