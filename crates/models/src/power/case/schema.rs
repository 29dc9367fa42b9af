//! The tables of a case file, as serde reads them (module documentation: [`super`]).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::power::devices::esac1a::Esac1aParams;
// Device parameters live with their devices; the case file's tables name them here.
pub use crate::power::devices::governor::Tgov1;
pub use crate::power::devices::induction_motor::{LoadTorque, MotorParameters};
pub use crate::power::devices::linear_vc::LinearVoltageController;
pub use crate::power::devices::one_axis::MachineModel;
pub use crate::power::devices::static_exciter::{ExcitationMode, Exciter};
pub use crate::power::devices::static_load::{BusMotorShare, ExponentialLoad, LoadComposition};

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

impl crate::power::devices::one_axis::GeneratorParams {
    /// From a case's machine entry and the system frequency (Hz) (here, beside the case's
    /// tables: the device knows nothing of case files).
    pub fn from_machine(m: &Machine, frequency_hz: f64) -> Self {
        Self {
            model: m.model,
            h: m.h,
            d: m.d,
            xd: m.xd,
            xd_prime: m.xd_prime,
            xq: m.xq,
            td0_prime: m.td0_prime,
            omega_s: 2.0 * std::f64::consts::PI * frequency_hz,
        }
    }
}

impl Machine {
    /// The ESAC1A data in force: the machine's own `esac1a` table, else the IEEE sample data.
    pub fn esac1a_params(&self) -> Esac1aParams {
        self.esac1a.clone().unwrap_or_default()
    }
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

/// A motor at a generator terminal whose demand is added to the bus.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TerminalMotor {
    /// Generator bus.
    pub bus: u32,
    /// Electrical active power at the operating point (MW).
    pub p_mw: f64,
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
