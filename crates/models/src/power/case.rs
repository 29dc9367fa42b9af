//! Case data: the network, the dispatch and every dynamic-model parameter of a study, in the project's
//! own TOML format, parsed with serde into [`Case`] and validated.
//!
//! # Built-in cases
//! All are embedded in the binary (`include_str!`), so `gridfmu --case NAME` works from any directory;
//! [`load_case`] also accepts the path of a user's own file in the same format.
//!
//! | name | what |
//! |---|---|
//! | `ne39-pai` | the published New England 39-bus system alone: no motors, every load constant impedance (docs/model.md §D1) |
//! | `ne39-paper` | the paper's modified system: the same network with the load composition of docs/model.md §P3 and induction motors at the generator terminals and load buses (docs/model.md §D3–D4), motor parameter set (b) |
//! | `ne39-paper-a` | `ne39-paper` with motor parameter set (a) (`extends`) |
//! | `ne39-paper-cgmes` | `ne39-paper` with the IEC 61970-302 `LoadMotor` typical motor data, set `cgmes` (`extends`) |
//!
//! # Inheritance
//! A case file may start with `extends = "<built-in name or path>"` and then hold only the keys it
//! changes: the base is read first (a built-in name wins over a file of the same name; a path is
//! relative to the extending file's folder; a built-in case extends built-in cases only), and the
//! extending file is merged into it key by key: tables merge deeply, arrays (the bus, branch and
//! machine tables, `motors.terminal`, …) and scalars replace the base's whole. A base may itself
//! extend another. Errors name the file and the key: an unknown base, a cycle of `extends`, a key
//! whose TOML type differs from the base's (integers and floats count as one), and every schema or
//! validation error of the merged case. Set `name` (and `description`) in the extending file:
//! otherwise it carries the base's name. Example, the `cgmes` motor set at its typical loading
//! factor 0.8 (the built-in `ne39-paper-a` and `ne39-paper-cgmes` are written the same way):
//!
//! ```toml
//! extends = "ne39-paper"
//! name = "my-variant"
//! description = "ne39-paper with motor set cgmes at loading factor 0.8"
//! [motors]
//! parameter_set = "cgmes"
//! loading_factor = 0.8
//! ```
//!
//! # Sources
//! - Network and dispatch (`buses`, `branches`, `generators`): a faithful copy of MATPOWER's pre-2009
//!   `case39.m` (loads 6150.5 MW + j1409.5 Mvar, based on M. A. Pai, *Energy Function Analysis for
//!   Power System Stability*, Kluwer 1989), kept in `tests/fixtures/reference/case39_pai.m`. The column
//!   meanings and units are MATPOWER's (case format v1): powers in MW/Mvar, shunts `gs_mw`/`bs_mvar` at
//!   1 pu voltage, `r`, `x`, `b` in pu on the 100 MVA base, `ratio` = 0 for a line (MATPOWER's
//!   convention: 0 means "no transformer", i.e. 1), `angle_deg` the phase shift. `base_kv` is 0 in the
//!   source (not given). The test `tests/power_case_reference.rs` proves every row equal to the reference.
//! - Machine data (`machines`): Pai's table (`tests/fixtures/reference/machines_pai.csv`), on the 100 MVA
//!   system base, G1 = bus 39 (aggregate external system), G2 = bus 31, G3..G9 = buses 32..38,
//!   G10 = bus 30 (docs/model.md §D1).
//!
//! # Defaults where the sources are silent (every value is a field of the case file)
//! | what | value | source / reason |
//! |---|---|---|
//! | frequency | 60 Hz | docs/model.md §P2 (ωs = 2π·60 rad/s) |
//! | swing bus | 31 (G2) at 0.982 pu; other generator buses PV at `vg` | docs/model.md §D1 |
//! | damping D | 0 for every machine | docs/model.md §D1 (the source gives none) |
//! | generator model | `one_axis` (also `classical`, `salient_one_axis`) | docs/model.md §D2, docs/model.md §P2, eqs 1–3 |
//! | static exciter | Ka = 50, Tr = 0.02 s, Efd from −7 to 7 pu | docs/model.md §D2 ranges (Ka 50–200, Tr 0.01–0.02 s, limits ±5–7 pu); Ka and Tr are those of the measured facts of §2; ±7 keeps field-forcing headroom for G5, whose high Xd puts Efd0 at 3.5 pu (4.0 with the salient model) on `ne39-pai`; a thyristor bridge's negative ceiling mirrors its positive one |
//! | ESAC1A exciter | mode `esac1a` (run inside the plant), data in the machine's optional `esac1a` table; absent: IEEE Std 421.5 AC1A sample data, KA 400, TA 0.02 s, TB = TC = 0, VAMAX/VAMIN ±14.5, VRMAX 6.03, VRMIN −5.43, TE 0.8 s, KF 0.03, TF 1 s, KC 0.20, KD 0.38, KE 1, (VE1, SE1) = (4.18, 0.10), (VE2, SE2) = (3.14, 0.03), TR 0.02 s; dEfd adds to its output, Vc is unused | docs/model.md §D2 (baseline); the files without the table parse unchanged |
//! | IEEEST stabiliser | `pss = { kind = "ieeest", a1 … a6, t1 … t6, ks, ls_min, ls_max }`, run inside the plant by [`crate::power::devices::ieeest`] (field for field); the configuration `baseline` puts G2's tuned set on it: KS 6.5, T1 = T3 0.247 s, T2 = T4 0.0731 s, T5 = T6 10 s, no A-filter, ±0.1 pu — two lead-lags compensating GEP's 65.7° lag at G2's mode (7.447 rad/s on `ne39-pai`), KS for ζ = 0.150 ([`crate::power::plant::config::baseline_ieeest`]) | docs/model.md §D2 ("tune it for G2 by the conventional method") |
//! | excitation modes | configuration `none`: G4 `fixed`; G2 `avr` without PSS; all others `avr` + conventional PSS | docs/model.md §D2 (the paper's open loop); commands apply other configurations on top |
//! | conventional PSS | K = 20, Tw = 10 s, T1 = T3 = 0.15 s, T2 = T4 = 0.05 s, Vs from −0.1 to 0.1 pu | docs/model.md §D2 (measured facts) and §7 (limits ±0.1 pu) |
//! | governor | `off` (constant Pm); `tgov1` available | docs/model.md §D1 |
//! | motor parameters | set (b): Rs 0.01, Xls 0.15, Xm 5.0, Rr 0.05, Xlr 0.15, Hm 3.0 s (ANDES `Motor3` defaults, after Milano); set (a) (Rs 0.0229, Xls 0.1153, Xm 3.469, Rr 0.0102, Xlr 0.0877, Hm 1.0 s) and `cgmes` (IEC 61970-302 `LoadMotor` typical values Ls 3.2, Lp 0.15, Ra 0, Tpo 1 s, H 0.4 s, converted with Xls = Xlr) listed beside it, selected by `ne39-paper-a` and `ne39-paper-cgmes` | docs/model.md §D3; the choice of (b): the study of docs/plant.md, "Motor data" |
//! | motor loading factor | 0.7 (electrical P / motor MVA rating at the operating point) | docs/model.md §D3 (0.6–0.8) |
//! | load torque | Tm = T0·(a + b·(1 − s)²), a = 1, b = 0 (constant torque) | docs/model.md §D3 form; constant torque as in the measurements of §8 and docs/model.md §P4 (s enters linearly) |
//! | terminal motors | 25 MW at each of buses 30, 32–38 (at 31 and 39 the listed load's motor share is the terminal motor) | docs/model.md §D3: calibrated (docs/design.md) so that `none` has G2's lightly damped mode of the paper's Table 1 |
//! | load composition | 35 % constant Z, 10 % constant P (→ Z below 0.7 pu), 5 % transformer exciting current, 50 % motor | docs/model.md §P3, docs/model.md §D4 |
//! | exciting current model | exponential, P ∝ V², Q ∝ V⁸ | docs/model.md §D4 (exponent 6–10 for Q); V² for the core losses of a transformer at no load |
//! | sequence networks | negative: positive-sequence network, generators at X'd, motors at Rs + jX', static loads as impedances; zero: lines R0 = 3R1, X0 = 3X1, B0 = 0.6B1; step-up transformers delta (generator side) – grounded wye; 11–12, 13–12, 19–20 grounded wye – grounded wye; G1 grounded behind X'd; loads ungrounded | docs/model.md §D5 |
//! | fault impedance | 3-phase shunt Zf = j1e-4 pu; 2LG Zf = 0 | docs/model.md §D5 |
//! | loss of synchronism | a generator's rotor angle more than 180° from the centre of inertia (Σ Hδ / Σ H) | brief of the plant issue |
//!
//! `ne39-pai` carries the same machine, exciter and PSS data (so every configuration runs on it too),
//! but 100 % constant-impedance loads and no motors (docs/model.md §D1).
//!
//! # Validation
//! [`Case::validate`] (run by [`load_case`] and [`parse_case`]) rejects, with an error naming the
//! field: duplicate bus numbers, a branch, generator or machine at an unknown bus, zero or negative
//! reactance, a generator without machine data, an islanded network, non-finite numbers, a missing or
//! repeated swing bus, PV buses without a generator, load shares that do not add up to 1, an unknown
//! motor parameter set and physically impossible machine or motor constants.
//!
//! Networks read from PSS/E or MATPOWER files ([`crate::power::import`]) carry no machine data:
//! [`Case::validate_network`] checks only their network tables (docs/cases.md).

use std::collections::{BTreeMap, HashMap, HashSet, VecDeque};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::power::devices::esac1a::Esac1aParams;

/// The built-in cases: (name, TOML text). Embedded so the binary works from any directory.
pub const BUILTIN_CASES: [(&str, &str); 4] = [
    (
        "ne39-pai",
        include_str!("../../../../data/cases/ne39-pai.toml"),
    ),
    (
        "ne39-paper",
        include_str!("../../../../data/cases/ne39-paper.toml"),
    ),
    (
        "ne39-paper-a",
        include_str!("../../../../data/cases/ne39-paper-a.toml"),
    ),
    (
        "ne39-paper-cgmes",
        include_str!("../../../../data/cases/ne39-paper-cgmes.toml"),
    ),
];

/// Name of the default case of every command (docs/model.md §Product, "Scenarios").
pub const DEFAULT_CASE: &str = "ne39-paper";

/// A complete study case: network, dispatch, machines, controls, motors, loads and the assumptions
/// of the fault models. See the module documentation for the meaning and source of every default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Short name (`ne39-pai`, `ne39-paper`, or a user's own).
    pub name: String,
    /// One line saying what the case is.
    pub description: String,
    /// Where the data comes from.
    pub source: String,
    /// System MVA base of every per-unit quantity.
    pub base_mva: f64,
    /// Nominal frequency (Hz).
    pub frequency_hz: f64,
    /// Bus table (MATPOWER columns).
    pub buses: Vec<Bus>,
    /// Generator table (MATPOWER columns).
    pub generators: Vec<Generator>,
    /// Branch table (MATPOWER columns).
    pub branches: Vec<Branch>,
    /// Machine and control data, one entry per generator (matched by bus).
    pub machines: Vec<Machine>,
    /// Induction-motor data and placement.
    pub motors: Motors,
    /// Composition of the listed loads.
    pub loads: LoadComposition,
    /// Sequence-network assumptions for unbalanced faults.
    pub sequence: SequenceAssumptions,
    /// Fault defaults.
    pub faults: FaultDefaults,
    /// Stability criteria.
    pub stability: Stability,
}

/// Bus type, MATPOWER codes 1 (PQ), 2 (PV), 3 (reference / swing).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BusType {
    /// Load bus: P and Q given.
    PQ,
    /// Generator bus: P and |V| given.
    PV,
    /// Swing bus: |V| and angle given.
    REF,
}

/// One row of the bus table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bus {
    /// Bus number.
    pub bus: u32,
    /// Bus type.
    #[serde(rename = "type")]
    pub bus_type: BusType,
    /// Listed active load (MW).
    pub pd_mw: f64,
    /// Listed reactive load (Mvar).
    pub qd_mvar: f64,
    /// Shunt conductance (MW consumed at 1 pu).
    pub gs_mw: f64,
    /// Shunt susceptance (Mvar injected at 1 pu).
    pub bs_mvar: f64,
    /// Area number.
    pub area: u32,
    /// Voltage magnitude (pu) (initial guess of the power flow).
    pub vm: f64,
    /// Voltage angle (deg) (initial guess of the power flow).
    pub va_deg: f64,
    /// Base voltage (kV) (0: not given by the source).
    pub base_kv: f64,
    /// Loss zone.
    pub zone: u32,
    /// Maximum voltage (pu).
    pub vmax: f64,
    /// Minimum voltage (pu).
    pub vmin: f64,
}

/// One row of the generator table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Generator {
    /// Bus of the generator.
    pub bus: u32,
    /// Scheduled active power (MW).
    pub pg_mw: f64,
    /// Reactive power of the source's solution (Mvar).
    pub qg_mvar: f64,
    /// Maximum reactive power (Mvar).
    pub qmax_mvar: f64,
    /// Minimum reactive power (Mvar).
    pub qmin_mvar: f64,
    /// Voltage set point (pu).
    pub vg: f64,
    /// Machine MVA base of the source (the machine data here are on the system base).
    pub mbase_mva: f64,
    /// 1 in service, 0 out of service.
    pub status: u8,
    /// Maximum active power (MW).
    pub pmax_mw: f64,
    /// Minimum active power (MW).
    pub pmin_mw: f64,
}

/// One row of the branch table (line or transformer), MATPOWER conventions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Branch {
    /// From bus (the tap side of a transformer).
    pub from: u32,
    /// To bus.
    pub to: u32,
    /// Series resistance (pu).
    pub r: f64,
    /// Series reactance (pu).
    pub x: f64,
    /// Total line-charging susceptance (pu).
    pub b: f64,
    /// Long-term rating (MVA).
    pub rate_a_mva: f64,
    /// Short-term rating (MVA).
    pub rate_b_mva: f64,
    /// Emergency rating (MVA).
    pub rate_c_mva: f64,
    /// Off-nominal turns ratio at the from side; 0 means a line (ratio 1).
    pub ratio: f64,
    /// Phase shift (deg), positive: the from-side voltage leads.
    pub angle_deg: f64,
    /// 1 in service, 0 out of service.
    pub status: u8,
}

impl Branch {
    /// Whether the branch is a transformer (MATPOWER: a non-zero ratio or phase shift).
    pub fn is_transformer(&self) -> bool {
        self.ratio != 0.0 || self.angle_deg != 0.0
    }

    /// Effective tap magnitude (0 in the table means 1).
    pub fn tap(&self) -> f64 {
        if self.ratio == 0.0 { 1.0 } else { self.ratio }
    }

    /// Whether the branch is in service.
    pub fn in_service(&self) -> bool {
        self.status != 0
    }
}

impl Generator {
    /// Whether the generator is in service.
    pub fn in_service(&self) -> bool {
        self.status != 0
    }
}

/// Generator model (docs/model.md §D2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MachineModel {
    /// One-axis, "E'q behind X'd" (docs/model.md §P2, eqs 1–3): δ, ω, E'q.
    OneAxis,
    /// Classical: constant E' behind X'd: δ, ω.
    Classical,
    /// Salient one-axis: Vd = Xq·Iq, Pe = E'q·Iq + (Xq − X'd)·Id·Iq.
    SalientOneAxis,
}

/// Machine and control data of one generator, on the system base.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Machine {
    /// Generator number of the paper (G1..G10).
    #[serde(rename = "gen")]
    pub generator: u32,
    /// Bus of the generator (matches a row of `generators`).
    pub bus: u32,
    /// Dynamic model.
    pub model: MachineModel,
    /// Inertia constant H (s).
    pub h: f64,
    /// Leakage reactance Xl (pu).
    pub xl: f64,
    /// Synchronous reactance Xd (pu).
    pub xd: f64,
    /// Transient reactance X'd (pu).
    pub xd_prime: f64,
    /// Synchronous reactance Xq (pu).
    pub xq: f64,
    /// Transient reactance X'q (pu).
    pub xq_prime: f64,
    /// Open-circuit transient time constant T'd0 (s).
    pub td0_prime: f64,
    /// Open-circuit transient time constant T'q0 (s) (unused by the one-axis model).
    pub tq0_prime: f64,
    /// Damping coefficient D (pu torque / pu speed); default 0 (docs/model.md §D1).
    #[serde(default)]
    pub d: f64,
    /// Static exciter constants.
    pub exciter: Exciter,
    /// Excitation mode (docs/model.md §D2).
    pub excitation: ExcitationMode,
    /// ESAC1A exciter data, used in mode `esac1a` only; absent means the IEEE Std 421.5 sample
    /// data ([`Esac1aParams::default`], TR = 0.02 s). Not written when absent, so older files and
    /// their serialisations are unchanged.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub esac1a: Option<Esac1aParams>,
    /// Power system stabiliser.
    pub pss: Pss,
    /// Speed governor (off by default).
    #[serde(default)]
    pub governor: Governor,
    /// A linear supplementary voltage controller run inside the plant (mode `external_vc` only):
    /// the designed controller of configurations `vc`, `designed`, `design-b` when no FMU provides
    /// Vc. Not written when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub voltage_controller: Option<LinearVoltageController>,
    /// The supervised voltage controller of configuration `enhanced`, run inside the plant as a
    /// sampled device at the integrator's step (mode `external_vc` only;
    /// [`crate::power::devices::supervised_vc`]). Not written when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub supervised_vc: Option<crate::power::devices::supervised_vc::SupervisedVcParams>,
}

/// A linear output-feedback voltage controller `dx/dt = Ac·x + Bc·(Vtr − Vtr0)`,
/// `Vc = clamp(Cc·x, vc_min, vc_max)` (paper Fig. 1; Bc acts on dVtr, docs/model.md §Product design file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearVoltageController {
    /// Ac (n × n, rows) (1/s).
    pub ac: Vec<Vec<f64>>,
    /// Bc (n) (1/s per pu of dVtr).
    pub bc: Vec<f64>,
    /// Cc (n) (pu of Vc per unit state).
    pub cc: Vec<f64>,
    /// Lower output limit (pu).
    pub vc_min: f64,
    /// Upper output limit (pu).
    pub vc_max: f64,
}

impl Machine {
    /// The ESAC1A data in force: the machine's own `esac1a` table, else the IEEE sample data.
    pub fn esac1a_params(&self) -> Esac1aParams {
        self.esac1a.clone().unwrap_or_default()
    }
}

/// Static exciter and terminal-voltage transducer (docs/model.md §P2, eq 4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Exciter {
    /// Gain Ka (pu/pu).
    pub ka: f64,
    /// Transducer time constant Tr (s).
    pub tr: f64,
    /// Lower field-voltage limit (pu).
    pub efd_min: f64,
    /// Upper field-voltage limit (pu).
    pub efd_max: f64,
}

/// How a generator's field voltage is made (docs/model.md §D2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ExcitationMode {
    /// Efd = Efd0 (manual excitation).
    Fixed,
    /// Efd = Efd0 + Ka·(Vtr0 − Vtr + Vs).
    Avr,
    /// Efd = Efd0 + Ka·(Vc + Vs), Vc an input (paper eq 4).
    ExternalVc,
    /// Efd = Efd0 + dEfd, dEfd an input.
    ExternalEfd,
    /// IEEE Std 421.5 ESAC1A exciter run inside the plant ([`crate::power::devices::esac1a`], the
    /// machine's `esac1a` data): Efd = VE·FEX(KC·IFD/VE) + dEfd, Vs (internal PSS + input) at its
    /// summing junction; Vc is not used.
    Esac1a,
}

/// Power system stabiliser of one generator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Pss {
    /// No stabiliser (Vs = 0).
    None,
    /// Conventional lead-lag on Δω (docs/model.md §P6).
    LeadLag(LeadLagPss),
    /// IEEE Std 421.5 IEEEST.
    Ieeest(IeeestPss),
    /// Vs is an input of the plant.
    External,
}

/// The conventional lead-lag PSS on Δω (docs/model.md §P6): the device's own parameters.
pub use crate::power::devices::lead_lag_pss::LeadLagPss;

/// IEEEST (IEEE Std 421.5), see docs/model.md §D2: the device's own parameters, so the case
/// file and the device model share one definition.
pub use crate::power::devices::ieeest::IeeestParams as IeeestPss;

/// Speed governor of one generator.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Governor {
    /// Constant mechanical power (the paper).
    #[default]
    Off,
    /// TGOV1 droop governor.
    Tgov1(Tgov1),
}

/// TGOV1: droop R, valve T1 with limits, reheat T2/T3, turbine damping Dt.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tgov1 {
    /// Permanent droop R (pu).
    pub r: f64,
    /// Valve time constant T1 (s).
    pub t1: f64,
    /// Lead T2 (s).
    pub t2: f64,
    /// Lag T3 (s).
    pub t3: f64,
    /// Turbine damping Dt (pu).
    pub dt: f64,
    /// Valve upper limit (pu on system base).
    pub v_max: f64,
    /// Valve lower limit (pu on system base).
    pub v_min: f64,
}

/// Induction-motor data and placement (docs/model.md §D3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Motors {
    /// Name of the parameter set in use (a key of `parameter_sets`).
    pub parameter_set: String,
    /// Available parameter sets, on the motor's own MVA base.
    pub parameter_sets: BTreeMap<String, MotorParameters>,
    /// Electrical P / motor MVA rating at the operating point (sets each motor's MVA base).
    pub loading_factor: f64,
    /// Load torque characteristic.
    pub torque: LoadTorque,
    /// Terminal motors at generator buses whose listed load is zero.
    pub terminal: Vec<TerminalMotor>,
}

/// Third-order induction-motor parameters, per unit on the motor base (docs/model.md §D3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorParameters {
    /// Stator resistance Rs.
    pub rs: f64,
    /// Stator leakage reactance Xls.
    pub xls: f64,
    /// Magnetising reactance Xm.
    pub xm: f64,
    /// Rotor resistance Rr.
    pub rr: f64,
    /// Rotor leakage reactance Xlr.
    pub xlr: f64,
    /// Inertia constant Hm (s).
    pub hm: f64,
}

impl MotorParameters {
    /// Open-circuit reactance Xs = Xls + Xm.
    pub fn xs(&self) -> f64 {
        self.xls + self.xm
    }

    /// Transient reactance X' = Xls + Xm·Xlr/(Xm + Xlr).
    pub fn x_prime(&self) -> f64 {
        self.xls + self.xm * self.xlr / (self.xm + self.xlr)
    }

    /// Rotor open-circuit time constant T'dom = (Xlr + Xm)/(ωs·Rr) (s).
    pub fn t_dom(&self, frequency_hz: f64) -> f64 {
        (self.xlr + self.xm) / (2.0 * std::f64::consts::PI * frequency_hz * self.rr)
    }
}

/// Tm = T0·(a + b·(1 − s)²), T0 from the operating point (docs/model.md §D3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadTorque {
    /// Constant part a.
    pub a: f64,
    /// Quadratic (speed squared) part b.
    pub b: f64,
}

/// A motor at a generator terminal whose demand is added to the bus.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TerminalMotor {
    /// Generator bus.
    pub bus: u32,
    /// Electrical active power at the operating point (MW).
    pub p_mw: f64,
}

/// Shares of each listed load P0 + jQ0 (docs/model.md §D4). They add up to 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadComposition {
    /// Constant-impedance share of P0 and Q0.
    pub constant_impedance: f64,
    /// Constant-power share of P0 and Q0.
    pub constant_power: f64,
    /// Below this voltage (pu) constant power becomes constant impedance.
    pub constant_power_to_z_below_pu: f64,
    /// Transformer exciting-current share of P0 and Q0.
    pub exciting_current: f64,
    /// Exciting-current load model.
    pub exciting_current_model: ExponentialLoad,
    /// Induction-motor share of P0 (the motor draws its own Q; a shunt makes up the difference).
    pub motor: f64,
    /// Other motor shares at some buses (the robustness study's motor-share points): the
    /// difference to `motor` is taken from (or given to) the constant-impedance share there. Not
    /// written when empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub motor_at: Vec<BusMotorShare>,
}

/// A bus's own motor share ([`LoadComposition::motor_at`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BusMotorShare {
    /// The bus.
    pub bus: u32,
    /// Its induction-motor share of P0.
    pub motor: f64,
}

impl LoadComposition {
    /// The composition at `bus` (its own motor share, the constant-impedance share adjusted).
    pub fn at(&self, bus: u32) -> LoadComposition {
        let mut c = self.clone();
        if let Some(m) = self.motor_at.iter().find(|m| m.bus == bus) {
            c.constant_impedance += self.motor - m.motor;
            c.motor = m.motor;
        }
        c.motor_at.clear();
        c
    }

    /// Sum of the shares (1 for a valid case).
    pub fn total_share(&self) -> f64 {
        self.constant_impedance + self.constant_power + self.exciting_current + self.motor
    }
}

/// P = P0·(V/V0)^p_exponent, Q = Q0·(V/V0)^q_exponent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExponentialLoad {
    /// Voltage exponent of P.
    pub p_exponent: f64,
    /// Voltage exponent of Q.
    pub q_exponent: f64,
}

/// A complex impedance in pu on the system base.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Impedance {
    /// Resistance (pu).
    pub r: f64,
    /// Reactance (pu).
    pub x: f64,
}

/// How the negative-sequence generator is represented.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NegativeSequenceGenerator {
    /// jX'd (no subtransient data in the source).
    XdPrime,
}

/// How the negative-sequence motor is represented.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NegativeSequenceMotor {
    /// Rs + jX' (locked-rotor-like impedance on the motor base).
    RsPlusJxPrime,
}

/// Winding connection of a transformer, for the zero-sequence network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WindingConnection {
    /// Grounded wye – grounded wye: the zero-sequence series impedance passes.
    YgYg,
    /// Delta on `delta_bus`, grounded wye on the other side: the reactance goes to ground on the wye
    /// side, the delta side is isolated.
    DeltaYg,
}

/// Connection of one transformer branch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransformerConnection {
    /// From bus of the branch.
    pub from: u32,
    /// To bus of the branch.
    pub to: u32,
    /// Winding connection.
    pub connection: WindingConnection,
    /// The delta side (required for `delta_yg`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delta_bus: Option<u32>,
}

/// Sequence-network assumptions (docs/model.md §D5; no public 39-bus sequence data exists).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SequenceAssumptions {
    /// Negative-sequence generator impedance.
    pub negative_generator: NegativeSequenceGenerator,
    /// Negative-sequence motor impedance.
    pub negative_motor: NegativeSequenceMotor,
    /// Zero-sequence line resistance R0/R1.
    pub zero_line_r_factor: f64,
    /// Zero-sequence line reactance X0/X1.
    pub zero_line_x_factor: f64,
    /// Zero-sequence line charging B0/B1.
    pub zero_line_b_factor: f64,
    /// Transformer winding connections (every transformer branch listed).
    pub transformers: Vec<TransformerConnection>,
    /// Buses whose generator is grounded behind X'd in the zero sequence.
    pub grounded_generator_buses: Vec<u32>,
    /// Whether static loads are grounded (carry zero-sequence current).
    pub loads_grounded: bool,
}

/// Default fault impedances (docs/model.md §D5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultDefaults {
    /// Shunt of a 3-phase fault at a bus or along a line (pu).
    pub three_phase_impedance: Impedance,
    /// Fault impedance Zf of unbalanced faults (2LG: Zsh = Z2 ∥ (Z0 + 3Zf)) (pu).
    pub unbalanced_zf: Impedance,
}

/// Stability criteria.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stability {
    /// Loss of synchronism when a generator's rotor angle lies further than this from the centre of
    /// inertia `Σ Hᵢδᵢ / Σ Hᵢ` (deg).
    pub loss_of_synchronism_deg: f64,
}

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

/// The key of a case file that names the case it inherits from (see "Inheritance" in the module
/// documentation).
pub const EXTENDS_KEY: &str = "extends";

/// Load a case by built-in name ([`builtin_names`]) or by file path, resolve its `extends` chain,
/// and validate it.
pub fn load_case(name_or_path: &str) -> Result<Case, CaseError> {
    if let Some(text) = builtin_case_text(name_or_path) {
        return parse_from(text, &Origin::Builtin(name_or_path.to_string()));
    }
    let text =
        std::fs::read_to_string(Path::new(name_or_path)).map_err(|error| CaseError::NotFound {
            name: name_or_path.to_string(),
            builtins: builtin_names().join(", "),
            error,
        })?;
    parse_from(&text, &Origin::File(PathBuf::from(name_or_path)))
}

/// The TOML text of a built-in case, if `name` is one.
pub fn builtin_case_text(name: &str) -> Option<&'static str> {
    BUILTIN_CASES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, text)| *text)
}

/// Names of the built-in cases.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN_CASES.iter().map(|(n, _)| *n).collect()
}

/// Parse a case from TOML text and validate it; `origin` names it in error messages and is taken
/// as the text's file path: a relative `extends` path is resolved against its folder.
pub fn parse_case(text: &str, origin: &str) -> Result<Case, CaseError> {
    parse_from(text, &Origin::File(PathBuf::from(origin)))
}

/// Where the TOML text of a case comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Origin {
    /// A built-in case, by name.
    Builtin(String),
    /// A file (or text labelled with a file path).
    File(PathBuf),
}

impl Origin {
    /// How error messages name it.
    fn label(&self) -> String {
        match self {
            Self::Builtin(name) => name.clone(),
            Self::File(path) => path.display().to_string(),
        }
    }

    /// What identifies it in an `extends` chain (files by their canonical path when it exists).
    fn identity(&self) -> String {
        match self {
            Self::Builtin(name) => format!("built-in {name}"),
            Self::File(path) => std::fs::canonicalize(path)
                .unwrap_or_else(|_| path.clone())
                .display()
                .to_string(),
        }
    }

    /// The case named by `extends = "base"` in this one, with its text: a built-in name first,
    /// else (for a file) a path relative to this file's folder. Built-in cases extend built-in
    /// cases only.
    fn base(&self, base: &str) -> Result<(Origin, String), CaseError> {
        if let Some(text) = builtin_case_text(base) {
            return Ok((Origin::Builtin(base.to_string()), text.to_string()));
        }
        let unknown = |tried: String, error: std::io::Error| {
            CaseError::UnknownBase(Box::new(UnknownBase {
                origin: self.label(),
                base: base.to_string(),
                builtins: builtin_names().join(", "),
                tried,
                error,
            }))
        };
        match self {
            Self::Builtin(_) => Err(unknown(
                "no file: a built-in case extends built-in cases only".to_string(),
                std::io::Error::from(std::io::ErrorKind::NotFound),
            )),
            Self::File(path) => {
                let dir = path.parent().unwrap_or_else(|| Path::new(""));
                let file = dir.join(base);
                match std::fs::read_to_string(&file) {
                    Ok(text) => Ok((Origin::File(file), text)),
                    Err(error) => Err(unknown(format!("the file {}", file.display()), error)),
                }
            }
        }
    }
}

/// Parse, resolve `extends`, deserialise and validate. A file without `extends` is deserialised
/// from its text (so that schema errors keep their line and column); an extended one from the
/// merged table.
fn parse_from(text: &str, origin: &Origin) -> Result<Case, CaseError> {
    let parse_error = |origin: String, e: toml::de::Error| CaseError::Parse {
        origin,
        error: Box::new(e),
    };
    let table: toml::Table = text.parse().map_err(|e| parse_error(origin.label(), e))?;
    let case: Case = if table.contains_key(EXTENDS_KEY) {
        let (merged, chain) = resolve(table, origin, &mut Vec::new())?;
        toml::Value::Table(merged)
            .try_into()
            .map_err(|e| parse_error(chain.join(" extends "), e))?
    } else {
        toml::from_str(text).map_err(|e| parse_error(origin.label(), e))?
    };
    case.validate()?;
    Ok(case)
}

/// The table of `origin` (parsed as `table`) with its `extends` chain merged in, base first, and
/// the labels of the chain (this case first). `seen` holds the identities of the cases that
/// extend this one, to find cycles.
fn resolve(
    mut table: toml::Table,
    origin: &Origin,
    seen: &mut Vec<String>,
) -> Result<(toml::Table, Vec<String>), CaseError> {
    let id = origin.identity();
    if seen.contains(&id) {
        let mut chain = seen.clone();
        chain.push(id);
        return Err(CaseError::ExtendsCycle { chain });
    }
    let Some(extends) = table.remove(EXTENDS_KEY) else {
        return Ok((table, vec![origin.label()]));
    };
    let toml::Value::String(base) = extends else {
        return Err(CaseError::ExtendsNotAString {
            origin: origin.label(),
            found: extends.type_str(),
        });
    };
    let (base_origin, base_text) = origin.base(&base)?;
    let base_table: toml::Table = base_text.parse().map_err(|e| CaseError::Parse {
        origin: base_origin.label(),
        error: Box::new(e),
    })?;
    seen.push(id);
    let (mut merged, base_chain) = resolve(base_table, &base_origin, seen)?;
    seen.pop();
    merge_tables(
        &mut merged,
        table,
        "",
        &origin.label(),
        &base_origin.label(),
    )?;
    let mut chain = vec![origin.label()];
    chain.extend(base_chain);
    Ok((merged, chain))
}

/// Merge `over` into `base` key by key: tables merge deeply, arrays and scalars replace. A key whose
/// value has another TOML type than the base's (integers and floats count as one: numbers) is an
/// error naming `origin`, the key's dotted path and `base_origin`.
pub fn merge_tables(
    base: &mut toml::Table,
    over: toml::Table,
    path: &str,
    origin: &str,
    base_origin: &str,
) -> Result<(), CaseError> {
    for (key, value) in over {
        let key_path = if path.is_empty() {
            key.clone()
        } else {
            format!("{path}.{key}")
        };
        match base.get_mut(&key) {
            Some(toml::Value::Table(b)) if value.is_table() => {
                let toml::Value::Table(o) = value else {
                    unreachable!("checked by the guard")
                };
                merge_tables(b, o, &key_path, origin, base_origin)?;
            }
            Some(b) if !same_kind(b, &value) => {
                return Err(CaseError::WrongType(Box::new(WrongType {
                    origin: origin.to_string(),
                    key: key_path,
                    found: value.type_str(),
                    expected: b.type_str(),
                    base: base_origin.to_string(),
                })));
            }
            Some(b) => *b = value,
            None => {
                base.insert(key, value);
            }
        }
    }
    Ok(())
}

/// Whether two TOML values may replace one another: the same type, or both numbers.
fn same_kind(a: &toml::Value, b: &toml::Value) -> bool {
    let number = |v: &toml::Value| matches!(v, toml::Value::Integer(_) | toml::Value::Float(_));
    a.same_type(b) || (number(a) && number(b))
}

impl Case {
    /// Check the case; the first problem found is returned, naming its field.
    pub fn validate(&self) -> Result<(), CaseError> {
        check_finite(self)?;
        self.check_scalars()?;
        let index = self.check_buses()?;
        self.check_branches(&index)?;
        self.check_generators(&index)?;
        self.check_machines(&index)?;
        self.check_motors(&index)?;
        self.check_loads()?;
        self.check_sequence(&index)?;
        self.check_connected(&index)
    }

    /// Check the network tables only (buses, branches, generators, connectivity, finite numbers,
    /// base and frequency): what a power flow needs, without the machine, motor, load-composition
    /// and sequence data that [`Case::validate`] demands. For networks read from PSS/E or MATPOWER
    /// files ([`crate::power::import`]), which carry no machine data: a branch may have a negative
    /// reactance (series capacitors, the star branches of three-winding transformers) or resistance,
    /// but not a zero impedance.
    pub fn validate_network(&self) -> Result<(), CaseError> {
        check_finite(self)?;
        positive("base_mva", self.base_mva)?;
        positive("frequency_hz", self.frequency_hz)?;
        let index = self.check_buses()?;
        for (i, br) in self.branches.iter().enumerate() {
            known_bus(&index, &format!("branches[{i}].from"), br.from)?;
            known_bus(&index, &format!("branches[{i}].to"), br.to)?;
            if br.r == 0.0 && br.x == 0.0 {
                return Err(invalid(
                    &format!("branches[{i}].x"),
                    br.x,
                    "a branch needs a non-zero impedance",
                ));
            }
            non_negative(&format!("branches[{i}].ratio"), br.ratio)?;
            if br.from == br.to {
                return Err(invalid(
                    &format!("branches[{i}].to"),
                    f64::from(br.to),
                    "a branch must join two different buses",
                ));
            }
        }
        self.check_generators(&index)?;
        self.check_connected(&index)
    }

    /// Map from bus number to its position in `buses` (the row/column of [`crate::power::powerflow::ybus`]).
    pub fn bus_index(&self) -> HashMap<u32, usize> {
        self.buses
            .iter()
            .enumerate()
            .map(|(i, b)| (b.bus, i))
            .collect()
    }

    /// The machine data of the generator at `bus`, if any.
    pub fn machine_at(&self, bus: u32) -> Option<&Machine> {
        self.machines.iter().find(|m| m.bus == bus)
    }

    /// The motor parameter set in use.
    pub fn motor_parameters(&self) -> Option<&MotorParameters> {
        self.motors.parameter_sets.get(&self.motors.parameter_set)
    }

    /// The swing (REF) bus number.
    pub fn swing_bus(&self) -> Option<u32> {
        self.buses
            .iter()
            .find(|b| b.bus_type == BusType::REF)
            .map(|b| b.bus)
    }

    /// Total listed load (MW).
    pub fn listed_load_mw(&self) -> f64 {
        self.buses.iter().map(|b| b.pd_mw).sum()
    }

    /// Nominal angular frequency ωs = 2π·f (rad/s).
    pub fn omega_s(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.frequency_hz
    }

    fn check_scalars(&self) -> Result<(), CaseError> {
        positive("base_mva", self.base_mva)?;
        positive("frequency_hz", self.frequency_hz)?;
        positive(
            "stability.loss_of_synchronism_deg",
            self.stability.loss_of_synchronism_deg,
        )
    }

    fn check_buses(&self) -> Result<HashMap<u32, usize>, CaseError> {
        let mut index = HashMap::new();
        for (i, b) in self.buses.iter().enumerate() {
            if index.insert(b.bus, i).is_some() {
                return Err(CaseError::DuplicateBus {
                    index: i,
                    bus: b.bus,
                });
            }
            positive(&format!("buses[{i}].vm"), b.vm)?;
        }
        let count = self
            .buses
            .iter()
            .filter(|b| b.bus_type == BusType::REF)
            .count();
        if count != 1 {
            return Err(CaseError::SwingBusCount { count });
        }
        Ok(index)
    }

    fn check_branches(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        for (i, br) in self.branches.iter().enumerate() {
            known_bus(index, &format!("branches[{i}].from"), br.from)?;
            known_bus(index, &format!("branches[{i}].to"), br.to)?;
            if br.x <= 0.0 {
                return Err(CaseError::NonPositiveReactance {
                    index: i,
                    from: br.from,
                    to: br.to,
                    x: br.x,
                });
            }
            non_negative(&format!("branches[{i}].r"), br.r)?;
            non_negative(&format!("branches[{i}].ratio"), br.ratio)?;
            if br.from == br.to {
                return Err(CaseError::InvalidValue {
                    field: format!("branches[{i}].to"),
                    value: f64::from(br.to),
                    reason: "a branch must join two different buses",
                });
            }
        }
        Ok(())
    }

    fn check_generators(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        for (i, g) in self.generators.iter().enumerate() {
            known_bus(index, &format!("generators[{i}].bus"), g.bus)?;
            positive(&format!("generators[{i}].vg"), g.vg)?;
        }
        for (i, b) in self.buses.iter().enumerate() {
            let has_gen = self
                .generators
                .iter()
                .any(|g| g.bus == b.bus && g.in_service());
            if b.bus_type != BusType::PQ && !has_gen {
                return Err(CaseError::VoltageControlWithoutGenerator {
                    index: i,
                    bus: b.bus,
                    bus_type: b.bus_type,
                });
            }
        }
        Ok(())
    }

    fn check_machines(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        let (mut buses, mut gens) = (HashSet::new(), HashSet::new());
        for (i, m) in self.machines.iter().enumerate() {
            known_bus(index, &format!("machines[{i}].bus"), m.bus)?;
            if !self.generators.iter().any(|g| g.bus == m.bus) {
                return Err(CaseError::UnknownBus {
                    field: format!("machines[{i}].bus (no generator there)"),
                    bus: m.bus,
                });
            }
            if !buses.insert(m.bus) {
                return Err(duplicate_machine(i, "bus", m.bus));
            }
            if !gens.insert(m.generator) {
                return Err(duplicate_machine(i, "gen", m.generator));
            }
            check_machine(i, m)?;
        }
        for (i, g) in self.generators.iter().enumerate() {
            if g.in_service() && !buses.contains(&g.bus) {
                return Err(CaseError::MissingMachine {
                    index: i,
                    bus: g.bus,
                });
            }
        }
        Ok(())
    }

    fn check_motors(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        let m = &self.motors;
        let Some(p) = self.motor_parameters() else {
            return Err(CaseError::UnknownMotorParameterSet {
                name: m.parameter_set.clone(),
                available: m
                    .parameter_sets
                    .keys()
                    .cloned()
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        };
        let set = format!("motors.parameter_sets.{}", m.parameter_set);
        non_negative(&format!("{set}.rs"), p.rs)?;
        positive(&format!("{set}.xls"), p.xls)?;
        positive(&format!("{set}.xm"), p.xm)?;
        positive(&format!("{set}.rr"), p.rr)?;
        positive(&format!("{set}.xlr"), p.xlr)?;
        positive(&format!("{set}.hm"), p.hm)?;
        let lf = m.loading_factor;
        if !(lf > 0.0 && lf <= 1.0) {
            return Err(invalid("motors.loading_factor", lf, "must be in (0, 1]"));
        }
        for (i, t) in m.terminal.iter().enumerate() {
            let field = format!("motors.terminal[{i}].bus");
            let pos = known_bus(index, &field, t.bus)?;
            if !self.generators.iter().any(|g| g.bus == t.bus) {
                return Err(CaseError::UnknownBus {
                    field: format!("{field} (no generator there)"),
                    bus: t.bus,
                });
            }
            if self.buses[pos].pd_mw != 0.0 {
                return Err(CaseError::TerminalMotorAtLoadBus {
                    index: i,
                    bus: t.bus,
                });
            }
            non_negative(&format!("motors.terminal[{i}].p_mw"), t.p_mw)?;
        }
        Ok(())
    }

    fn check_loads(&self) -> Result<(), CaseError> {
        let l = &self.loads;
        for (name, v) in [
            ("constant_impedance", l.constant_impedance),
            ("constant_power", l.constant_power),
            ("exciting_current", l.exciting_current),
            ("motor", l.motor),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err(invalid(&format!("loads.{name}"), v, "must be in [0, 1]"));
            }
        }
        let sum = l.total_share();
        if (sum - 1.0).abs() > 1e-9 {
            return Err(invalid(
                "loads",
                sum,
                "constant_impedance + constant_power + exciting_current + motor must be 1",
            ));
        }
        for (i, m) in l.motor_at.iter().enumerate() {
            if !self.buses.iter().any(|b| b.bus == m.bus) {
                return Err(invalid(
                    &format!("loads.motor_at[{i}].bus"),
                    f64::from(m.bus),
                    "no such bus",
                ));
            }
            let z = l.constant_impedance + l.motor - m.motor;
            if !(0.0..=1.0).contains(&m.motor) || z < -1e-12 {
                return Err(invalid(
                    &format!("loads.motor_at[{i}].motor"),
                    m.motor,
                    "must be in [0, 1] and at most motor + constant_impedance (the difference comes from the constant-impedance share)",
                ));
            }
        }
        non_negative(
            "loads.constant_power_to_z_below_pu",
            l.constant_power_to_z_below_pu,
        )
    }

    fn check_sequence(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        let s = &self.sequence;
        non_negative("sequence.zero_line_r_factor", s.zero_line_r_factor)?;
        positive("sequence.zero_line_x_factor", s.zero_line_x_factor)?;
        non_negative("sequence.zero_line_b_factor", s.zero_line_b_factor)?;
        for (i, t) in s.transformers.iter().enumerate() {
            let field = format!("sequence.transformers[{i}]");
            known_bus(index, &format!("{field}.from"), t.from)?;
            known_bus(index, &format!("{field}.to"), t.to)?;
            let exists = self
                .branches
                .iter()
                .any(|b| b.is_transformer() && b.from == t.from && b.to == t.to);
            if !exists {
                return Err(CaseError::UnknownBus {
                    field: format!("{field}.to (no transformer branch {}-{})", t.from, t.to),
                    bus: t.to,
                });
            }
            if t.connection == WindingConnection::DeltaYg {
                match t.delta_bus {
                    Some(d) if d == t.from || d == t.to => {}
                    Some(d) => {
                        return Err(CaseError::UnknownBus {
                            field: format!("{field}.delta_bus (not an end of the branch)"),
                            bus: d,
                        });
                    }
                    None => {
                        return Err(invalid(
                            &format!("{field}.delta_bus"),
                            f64::NAN,
                            "required for a delta_yg transformer",
                        ));
                    }
                }
            }
        }
        for (i, &bus) in s.grounded_generator_buses.iter().enumerate() {
            let field = format!("sequence.grounded_generator_buses[{i}]");
            known_bus(index, &field, bus)?;
            if self.machine_at(bus).is_none() {
                return Err(CaseError::UnknownBus {
                    field: format!("{field} (no machine there)"),
                    bus,
                });
            }
        }
        Ok(())
    }

    /// Breadth-first search from the swing bus over in-service branches.
    fn check_connected(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        let n = self.buses.len();
        let mut adjacency = vec![Vec::new(); n];
        for br in self.branches.iter().filter(|b| b.in_service()) {
            if let (Some(&f), Some(&t)) = (index.get(&br.from), index.get(&br.to)) {
                adjacency[f].push(t);
                adjacency[t].push(f);
            }
        }
        let reference = self.swing_bus().unwrap_or(self.buses[0].bus);
        let start = index.get(&reference).copied().unwrap_or(0);
        let mut seen = vec![false; n];
        seen[start] = true;
        let mut queue = VecDeque::from([start]);
        while let Some(k) = queue.pop_front() {
            for &j in &adjacency[k] {
                if !seen[j] {
                    seen[j] = true;
                    queue.push_back(j);
                }
            }
        }
        let buses: Vec<u32> = (0..n)
            .filter(|&k| !seen[k])
            .map(|k| self.buses[k].bus)
            .collect();
        if buses.is_empty() {
            Ok(())
        } else {
            Err(CaseError::Islanded { reference, buses })
        }
    }
}

fn check_machine(i: usize, m: &Machine) -> Result<(), CaseError> {
    let f = |name: &str| format!("machines[{i}].{name}");
    positive(&f("h"), m.h)?;
    non_negative(&f("xl"), m.xl)?;
    positive(&f("xd_prime"), m.xd_prime)?;
    positive(&f("xq_prime"), m.xq_prime)?;
    non_negative(&f("tq0_prime"), m.tq0_prime)?;
    non_negative(&f("d"), m.d)?;
    if m.xd < m.xd_prime {
        return Err(invalid(&f("xd"), m.xd, "must not be below xd_prime"));
    }
    if m.xq <= 0.0 {
        return Err(invalid(&f("xq"), m.xq, "must be positive"));
    }
    if m.model != MachineModel::Classical {
        positive(&f("td0_prime"), m.td0_prime)?;
    }
    let e = &m.exciter;
    non_negative(&f("exciter.ka"), e.ka)?;
    positive(&f("exciter.tr"), e.tr)?;
    if e.efd_min >= e.efd_max {
        return Err(invalid(
            &f("exciter.efd_min"),
            e.efd_min,
            "must be below efd_max",
        ));
    }
    match &m.pss {
        Pss::LeadLag(p) => {
            positive(&f("pss.tw"), p.Tw)?;
            positive(&f("pss.t2"), p.T2)?;
            positive(&f("pss.t4"), p.T4)?;
            if p.VsMin >= p.VsMax {
                return Err(invalid(&f("pss.vs_min"), p.VsMin, "must be below vs_max"));
            }
        }
        Pss::Ieeest(p) => {
            positive(&f("pss.t6"), p.t6)?;
            if p.ls_min >= p.ls_max {
                return Err(invalid(&f("pss.ls_min"), p.ls_min, "must be below ls_max"));
            }
            p.validate().map_err(|e| CaseError::InvalidDevice {
                field: f(&format!("pss.{}", e.field)),
                reason: e.reason,
            })?;
        }
        Pss::None | Pss::External => {}
    }
    if let Some(p) = &m.esac1a {
        p.validate().map_err(|e| {
            let (field, reason) = match e {
                crate::power::devices::esac1a::Esac1aError::Parameter { field, reason }
                | crate::power::devices::esac1a::Esac1aError::OperatingPoint { field, reason } => {
                    (field, reason)
                }
            };
            CaseError::InvalidDevice {
                field: f(&format!("esac1a.{field}")),
                reason,
            }
        })?;
    }
    if let Governor::Tgov1(g) = &m.governor {
        positive(&f("governor.r"), g.r)?;
        positive(&f("governor.t1"), g.t1)?;
        positive(&f("governor.t3"), g.t3)?;
    }
    if let Some(c) = &m.voltage_controller {
        let n = c.ac.len();
        if n == 0 || c.ac.iter().any(|r| r.len() != n) || c.bc.len() != n || c.cc.len() != n {
            return Err(invalid(
                &f("voltage_controller.ac"),
                n as f64,
                "Ac must be square n × n with Bc and Cc of length n, n ≥ 1",
            ));
        }
        let all = c.ac.iter().flatten().chain(&c.bc).chain(&c.cc);
        if all.chain([&c.vc_min, &c.vc_max]).any(|v| !v.is_finite()) {
            return Err(CaseError::NonFinite {
                field: f("voltage_controller"),
            });
        }
        if c.vc_min >= c.vc_max {
            return Err(invalid(
                &f("voltage_controller.vc_min"),
                c.vc_min,
                "must be below vc_max",
            ));
        }
        if m.excitation != ExcitationMode::ExternalVc {
            return Err(invalid(
                &f("voltage_controller"),
                n as f64,
                "needs excitation = \"external_vc\" (the controller's Vc drives the exciter)",
            ));
        }
    }
    Ok(())
}

fn known_bus(index: &HashMap<u32, usize>, field: &str, bus: u32) -> Result<usize, CaseError> {
    index
        .get(&bus)
        .copied()
        .ok_or_else(|| CaseError::UnknownBus {
            field: field.to_string(),
            bus,
        })
}

fn duplicate_machine(index: usize, field: &'static str, value: u32) -> CaseError {
    CaseError::DuplicateMachine {
        index,
        field,
        value,
    }
}

fn invalid(field: &str, value: f64, reason: &'static str) -> CaseError {
    CaseError::InvalidValue {
        field: field.to_string(),
        value,
        reason,
    }
}

fn positive(field: &str, value: f64) -> Result<(), CaseError> {
    if value > 0.0 {
        Ok(())
    } else {
        Err(invalid(field, value, "must be positive"))
    }
}

fn non_negative(field: &str, value: f64) -> Result<(), CaseError> {
    if value >= 0.0 {
        Ok(())
    } else {
        Err(invalid(field, value, "must not be negative"))
    }
}

/// Every number of the case must be finite. The case is walked through its serde form: serde_json
/// turns a non-finite f64 into `null`, and no field of a case serialises to `null` otherwise (the
/// only optional field is skipped when absent), so every `null` is a non-finite number.
fn check_finite(case: &Case) -> Result<(), CaseError> {
    let value = serde_json::to_value(case).map_err(|_| CaseError::NonFinite {
        field: "<case>".to_string(),
    })?;
    match first_null(&value, String::new()) {
        Some(field) => Err(CaseError::NonFinite { field }),
        None => Ok(()),
    }
}

fn first_null(value: &serde_json::Value, path: String) -> Option<String> {
    match value {
        serde_json::Value::Null => Some(path),
        serde_json::Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, v)| first_null(v, format!("{path}[{i}]"))),
        serde_json::Value::Object(map) => map.iter().find_map(|(k, v)| {
            let p = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            first_null(v, p)
        }),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> Case {
        load_case("ne39-paper").expect("built-in case loads")
    }

    #[test]
    fn builtins_load_and_differ_in_loads_and_motors() {
        let pai = load_case("ne39-pai").expect("ne39-pai loads");
        let paper = paper();
        assert_eq!(pai.buses, paper.buses);
        assert_eq!(pai.branches, paper.branches);
        assert_eq!(pai.loads.constant_impedance, 1.0);
        assert_eq!(pai.loads.motor, 0.0);
        assert!(pai.motors.terminal.is_empty());
        assert_eq!(paper.loads.motor, 0.5);
        assert_eq!(paper.motors.terminal.len(), 8);
    }

    #[test]
    fn motor_set_a_derived_constants() {
        // docs/model.md §D3 quotes X' = 0.201 and T'dom = 0.925 s for set (a), the set of the
        // built-in `ne39-paper-a`.
        let case = load_case("ne39-paper-a").expect("built-in case loads");
        assert_eq!(case.motors.parameter_set, "a");
        let p = case.motor_parameters().expect("set a");
        assert!((p.x_prime() - 0.201).abs() < 5e-4, "{}", p.x_prime());
        assert!((p.t_dom(60.0) - 0.925).abs() < 5e-4, "{}", p.t_dom(60.0));
    }

    #[test]
    fn motor_set_cgmes_reproduces_the_loadmotor_constants() {
        // IEC 61970-302 LoadMotor typical values: Ls = 3.2, Lp = 0.15, Tpo = 1 s, Ra = 0, H = 0.4 s;
        // the case file converts them with Xls = Xlr (its comment gives the derivation).
        let case = paper();
        let p = &case.motors.parameter_sets["cgmes"];
        assert!((p.xs() - 3.2).abs() < 1e-9, "{}", p.xs());
        assert!((p.x_prime() - 0.15).abs() < 1e-9, "{}", p.x_prime());
        assert!((p.t_dom(60.0) - 1.0).abs() < 1e-9, "{}", p.t_dom(60.0));
        assert_eq!(p.xls, p.xlr);
        assert_eq!((p.rs, p.hm), (0.0, 0.4));
    }

    #[test]
    fn merge_replaces_scalars_and_arrays_and_merges_tables() {
        let mut base: toml::Table = "a = 1\nl = [1, 2]\n[t]\nx = 1.5\ny = \"k\"\n"
            .parse()
            .unwrap();
        let over: toml::Table = "a = 2.5\nl = [3]\nn = true\n[t]\ny = \"m\"\n"
            .parse()
            .unwrap();
        merge_tables(&mut base, over, "", "over", "base").unwrap();
        let want: toml::Table = "a = 2.5\nl = [3]\nn = true\n[t]\nx = 1.5\ny = \"m\"\n"
            .parse()
            .unwrap();
        assert_eq!(base, want);
        let over: toml::Table = "[t]\nx = [1]\n".parse().unwrap();
        let err = merge_tables(&mut base, over, "", "over", "base").unwrap_err();
        assert!(
            matches!(&err, CaseError::WrongType(w) if w.key == "t.x" && (w.found, w.expected) == ("array", "float")),
            "{err}"
        );
    }

    #[test]
    fn unknown_name_is_reported_with_builtins() {
        let err = load_case("no-such-case").expect_err("must fail");
        let msg = err.to_string();
        assert!(
            msg.contains("ne39-pai") && msg.contains("no-such-case"),
            "{msg}"
        );
    }

    #[test]
    fn nan_in_toml_is_named() {
        let text = builtin_case_text("ne39-pai")
            .expect("built-in")
            .replace("x = 0.0411,", "x = nan,");
        let err = parse_case(&text, "test").expect_err("must fail");
        assert!(
            matches!(&err, CaseError::NonFinite { field } if field == "branches[0].x"),
            "{err}"
        );
    }

    #[test]
    fn malformed_toml_names_origin() {
        let err = parse_case("name = ", "broken.toml").expect_err("must fail");
        assert!(err.to_string().contains("broken.toml"), "{err}");
    }

    #[test]
    fn every_pss_and_governor_kind_parses() {
        let text = builtin_case_text("ne39-paper")
            .expect("built-in")
            .replacen(
                "governor = { kind = \"off\" }",
                "governor = { kind = \"tgov1\", r = 0.05, t1 = 0.5, t2 = 1.0, t3 = 3.0, dt = 0.0, \
                 v_max = 7.5, v_min = 0.0 }",
                1,
            )
            .replacen(
                "pss = { kind = \"none\" }",
                "pss = { kind = \"ieeest\", a1 = 0.0, a2 = 0.0, a3 = 0.0, a4 = 0.0, a5 = 0.0, \
                 a6 = 0.0, t1 = 0.15, t2 = 0.05, t3 = 0.15, t4 = 0.05, t5 = 10.0, t6 = 10.0, \
                 ks = 20.0, ls_min = -0.1, ls_max = 0.1 }",
                1,
            )
            .replacen(
                "pss = { kind = \"none\" }",
                "pss = { kind = \"external\" }",
                1,
            );
        let case = parse_case(&text, "variant").expect("parses");
        assert!(matches!(&case.machines[0].governor, Governor::Tgov1(g) if g.v_max == 7.5));
        // G2 (second entry) and G4 (fourth) had no PSS in the built-in file.
        assert!(matches!(&case.machines[1].pss, Pss::Ieeest(p) if p.ks == 20.0));
        assert_eq!(case.machines[3].pss, Pss::External);
        assert_eq!(case.machines[3].excitation, ExcitationMode::Fixed);
        assert!(
            matches!(&case.machines[2].pss, Pss::LeadLag(p) if p.Kstab == 20.0 && p.Tw == 10.0)
        );
    }

    #[test]
    fn round_trip_through_toml() {
        let case = paper();
        let text = toml::to_string(&case).expect("serialises");
        let again = parse_case(&text, "round trip").expect("parses back");
        assert_eq!(case, again);
    }
}
