//! Initialisation: every device of the plant from the power flow, placed in the state vector, with
//! every derivative zero at t = 0.
//!
//! 1. Power flow of the case with its terminal motors' P as extra demand (Q = 0: the compensating
//!    shunt cancels the motor's Q, so the bus's net demand is unchanged).
//! 2. Generators in number order G1, G2, …, each from the power flow's P + jQ and terminal voltage
//!    ([`OneAxis`]: `Pm = Pe0`, `Efd0 = Ifd0`), then its devices in this order, each initialised
//!    from what the machine's steady state gives it ([`Device::initialise`]):
//!    static exciter and transducer (`Vtr0 = Vt0`), lead-lag PSS or IEEEST (states 0 at Δω = 0),
//!    ESAC1A (at Efd0, `Ifd0 = E'q0 + (Xd − X'd)·Id0` (docs/model.md §D2) and Vt0, with the Vref
//!    that holds them), linear voltage controller (states 0), TGOV1 (`x1 = x2 = Pm0`).
//! 3. Motors: each listed load bus gets one aggregate motor of `loads.motor · P0` (buses 31 and 39:
//!    this is the terminal motor), each `motors.terminal` entry its own; MVA base `P/loading_factor`;
//!    slip and E' at the bus voltage ([`InductionMotor`]); the compensating shunt makes the bus
//!    consume exactly the motor's share of Q0 (0 for a terminal motor) at the power-flow voltage
//!    (docs/model.md §D4).
//! 4. Static loads: the listed load's static shares at the power-flow voltage.
//!
//! Each device's states follow the previous ones; their names are the owner (`G4`, `IM12`) and
//! the device's own [`Device::state_names`].

use crate::numeric::math;
use std::collections::BTreeMap;
use std::ops::Range;

use crate::power::case::{Case, ExcitationMode, Governor, Pss};
use crate::power::devices::esac1a::{Esac1a, Esac1aError, Esac1aOperatingPoint};
use crate::power::devices::governor::{GovernorError, Tgov1Governor};
use crate::power::devices::ieeest::Ieeest;
use crate::power::devices::induction_motor::{
    InductionMotor, InductionMotorParams, MotorConstants, MotorError, MotorOperatingPoint,
};
use crate::power::devices::lead_lag_pss::LeadLagPss;
use crate::power::devices::linear_vc::LinearVc;
use crate::power::devices::one_axis::{self, GeneratorParams, OneAxis, TerminalFlow};
use crate::power::devices::static_exciter::{
    ExciterOperatingPoint, StaticExciter, StaticExciterError, StaticExciterParams,
};
use crate::power::devices::static_load::{StaticLoad, compensating_shunt_susceptance};
use crate::power::devices::supervised_vc::SupervisedVc;
use crate::power::devices::{Device, Initialised};
use crate::power::network::{Complex64, NetworkModel, salient_split};
use crate::power::powerflow::{PowerFlowSolution, solve_case};

use super::PlantError;

/// A device placed in the plant's state vector: its states are `x[offset..offset + n]`.
#[derive(Debug, Clone)]
pub(crate) struct Placed<D> {
    pub device: D,
    pub offset: usize,
    pub n: usize,
}

impl<D: Device> Placed<D> {
    /// Its slice of the state vector.
    #[inline]
    pub fn range(&self) -> Range<usize> {
        self.offset..self.offset + self.n
    }

    /// Its states in `x`.
    pub fn states<'a>(&self, x: &'a [f64]) -> &'a [f64] {
        &x[self.range()]
    }

    /// Its derivatives from the full state vector into the full derivative vector.
    #[inline]
    pub fn derivatives(&self, x: &[f64], u: &D::Inputs, dx: &mut [f64]) {
        let r = self.range();
        self.device.derivatives(&x[r.clone()], u, &mut dx[r]);
    }
}

/// The state vector being laid out: names and initial values.
#[derive(Debug, Default)]
struct Layout {
    names: Vec<String>,
    x0: Vec<f64>,
}

impl Layout {
    /// Place an initialised device after the states so far, its states named `owner.name`.
    fn place<D: Device>(&mut self, owner: &str, init: Initialised<D>) -> Placed<D> {
        let offset = self.x0.len();
        let n = init.device.state_count();
        debug_assert_eq!(init.x0.len(), n);
        self.names.extend(
            init.device
                .state_names()
                .into_iter()
                .map(|s| format!("{owner}.{s}")),
        );
        self.x0.extend(init.x0);
        Placed {
            device: init.device,
            offset,
            n,
        }
    }
}

/// A generator with its exciter, PSS and governor.
#[derive(Debug, Clone)]
pub(crate) struct GenUnit {
    pub number: u32,
    pub bus: u32,
    pub node: usize,
    /// δ, ω, E'q.
    pub machine: Placed<OneAxis>,
    /// Static exciter and its transducer state Vtr (right after E'q).
    pub exciter: Placed<StaticExciter>,
    pub pss: Option<Placed<LeadLagPss>>,
    pub ieeest: Option<Placed<Ieeest>>,
    /// ESAC1A exciter (mode `esac1a`).
    pub esac1a: Option<Placed<Esac1a>>,
    /// Linear supplementary voltage controller inside the plant (mode `external_vc`).
    pub vc_ctrl: Option<Placed<LinearVc>>,
    /// The supervised voltage controller (configuration `enhanced`): a sampled device, its states
    /// outside the state vector, stepped by the plant before each internal step.
    pub svc: Option<SupervisedVc>,
    pub governor: Option<Placed<Tgov1Governor>>,
    /// Norton admittance and saliency coefficient ([`salient_split`]).
    pub yg: Complex64,
    pub c_sal: f64,
    /// Offset of δ (then ω, E'q, Vtr).
    pub offset: usize,
}

impl GenUnit {
    /// Machine constants.
    #[inline]
    pub fn p(&self) -> &GeneratorParams {
        &self.machine.device.p
    }

    /// Transducer output at the operating point, Vtr0 = Vt0 (pu).
    #[inline]
    pub fn vtr0(&self) -> f64 {
        self.exciter.device.op.vtr0
    }

    /// Field voltage at the operating point (pu).
    #[inline]
    pub fn efd0(&self) -> f64 {
        self.exciter.device.op.efd0
    }

    /// Field current at the operating point (pu; = Efd0 for the one-axis machine).
    #[inline]
    pub fn ifd0(&self) -> f64 {
        self.machine.device.steady.efd
    }

    /// Mechanical power at the operating point (pu).
    #[inline]
    pub fn pm0(&self) -> f64 {
        self.machine.device.steady.pm
    }
}

/// An aggregate induction motor.
#[derive(Debug, Clone)]
pub(crate) struct MotorUnit {
    pub bus: u32,
    pub node: usize,
    /// E'd, E'q, s.
    pub motor: Placed<InductionMotor>,
    /// MVA base / system base (scaled by load steps: more motors).
    pub base_pu: f64,
    /// 1/(Rs + jX') on the motor base.
    pub y_motor: Complex64,
}

/// The static part of a bus's load and its compensating shunt.
#[derive(Debug, Clone)]
pub(crate) struct LoadUnit {
    pub node: usize,
    pub stat: StaticLoad,
    /// Compensating shunt susceptance at scale 1 (pu).
    pub shunt_b: f64,
    /// Admittance of the static load at its power-flow voltage (the impedance it presents there):
    /// in `Y_aug` and in the sequence networks.
    pub y_eq: Complex64,
    /// Load-step multiplier.
    pub scale: f64,
    /// Whether a part of it is not constant impedance.
    pub nonlinear: bool,
}

/// The plant's devices at t = 0.
#[derive(Debug)]
pub(crate) struct Initial {
    pub pf: PowerFlowSolution,
    pub network: NetworkModel,
    pub gens: Vec<GenUnit>,
    pub motors: Vec<MotorUnit>,
    pub loads: Vec<LoadUnit>,
    pub state_names: Vec<String>,
    pub x0: Vec<f64>,
}

/// Solve the power flow of a configured case and initialise every device from it.
pub(crate) fn initialise(case: &Case) -> Result<Initial, PlantError> {
    let pf = solve_case(case)?;
    let mut layout = Layout::default();
    let gens = generators(case, &pf, &mut layout)?;
    let (motors, loads) = motors_and_loads(case, &pf, &mut layout)?;
    Ok(Initial {
        network: NetworkModel::from_case(case),
        pf,
        gens,
        motors,
        loads,
        state_names: layout.names,
        x0: layout.x0,
    })
}

/// Generators in number order, each with its devices.
fn generators(
    case: &Case,
    pf: &PowerFlowSolution,
    layout: &mut Layout,
) -> Result<Vec<GenUnit>, PlantError> {
    let index = case.bus_index();
    let voltages = pf.voltages();
    let mut rows: Vec<usize> = (0..case.generators.len())
        .filter(|&g| case.generators[g].in_service())
        .collect();
    rows.sort_by_key(|&g| {
        case.machine_at(case.generators[g].bus)
            .map_or(u32::MAX, |m| m.generator)
    });
    let mut gens = Vec::new();
    for g in rows {
        let row = &case.generators[g];
        let m = case
            .machine_at(row.bus)
            .ok_or(PlantError::MissingMachine { bus: row.bus })?;
        let generator = m.generator;
        let owner = format!("G{generator}");
        let node = index[&row.bus];
        let at = TerminalFlow {
            v: voltages[node],
            s: Complex64::new(pf.gen_p_mw[g], pf.gen_q_mvar[g]) / case.base_mva,
        };
        let Ok(machine) =
            OneAxis::initialise(GeneratorParams::from_machine(m, case.frequency_hz), &at);
        let p = machine.device.p;
        let steady = machine.device.steady;
        let machine = layout.place(&owner, machine);
        let exciter = StaticExciter::initialise(
            StaticExciterParams {
                exciter: m.exciter.clone(),
                mode: m.excitation,
            },
            &ExciterOperatingPoint {
                efd0: steady.efd,
                vtr0: steady.vt,
            },
        )
        .map_err(|e| match e {
            StaticExciterError::FieldVoltageOutsideLimits { efd0 } => {
                PlantError::FieldVoltageOutsideLimits { generator, efd0 }
            }
        })?;
        let exciter = layout.place(&owner, exciter);
        let pss = match &m.pss {
            Pss::LeadLag(q) => {
                let Ok(init) = LeadLagPss::initialise(q.clone(), &());
                Some(layout.place(&owner, init))
            }
            Pss::None | Pss::External | Pss::Ieeest(_) => None,
        };
        let ieeest = match &m.pss {
            Pss::Ieeest(q) => {
                let init = Ieeest::initialise(q.clone(), &())
                    .map_err(|error| PlantError::Ieeest { generator, error })?;
                Some(layout.place(&owner, init))
            }
            _ => None,
        };
        let esac1a = if m.excitation == ExcitationMode::Esac1a {
            let at = Esac1aOperatingPoint {
                efd0: steady.efd,
                ifd0: one_axis::field_current(&p, steady.state.e_qp, steady.id),
                vt0: steady.vt,
            };
            let init = Esac1a::initialise(m.esac1a_params(), &at)
                .map_err(|error: Esac1aError| PlantError::Esac1a { generator, error })?;
            Some(layout.place(&owner, init))
        } else {
            None
        };
        let vc_ctrl = m.voltage_controller.as_ref().map(|c| {
            let Ok(init) = LinearVc::initialise(c.clone(), &steady.vt);
            layout.place(&owner, init)
        });
        let svc = m
            .supervised_vc
            .as_ref()
            .map(|p| SupervisedVc::new(p.clone()))
            .transpose()
            .map_err(|error| PlantError::SupervisedVc { generator, error })?;
        let governor = match &m.governor {
            Governor::Off => None,
            Governor::Tgov1(t) => {
                let init =
                    Tgov1Governor::initialise(t.clone(), &steady.pm).map_err(|e| match e {
                        GovernorError::OutsideLimits { pm0 } => {
                            PlantError::GovernorOutsideLimits { generator, pm0 }
                        }
                    })?;
                Some(layout.place(&owner, init))
            }
        };
        let (yg, c_sal) = salient_split(p.xd_prime, p.xq_stator());
        gens.push(GenUnit {
            number: generator,
            bus: row.bus,
            node,
            offset: machine.offset,
            machine,
            exciter,
            pss,
            ieeest,
            esac1a,
            vc_ctrl,
            svc,
            governor,
            yg,
            c_sal,
        });
    }
    Ok(gens)
}

/// Motors and static loads, bus by bus.
fn motors_and_loads(
    case: &Case,
    pf: &PowerFlowSolution,
    layout: &mut Layout,
) -> Result<(Vec<MotorUnit>, Vec<LoadUnit>), PlantError> {
    let voltages = pf.voltages();
    let base = case.base_mva;
    let mut motors = Vec::new();
    let mut loads = Vec::new();
    let sizes = motor_sizes(case);
    let params = case
        .motor_parameters()
        .ok_or_else(|| PlantError::Unsupported {
            what: "unknown motor parameter set".to_string(),
        })?;
    let c = MotorConstants::new(params, case.frequency_hz);
    for (k, bus) in case.buses.iter().enumerate() {
        let v0 = voltages[k];
        let mut shunt_b = 0.0;
        if let Some(&(p_mw, q_share_mvar)) = sizes.get(&bus.bus) {
            let base_pu = p_mw / case.motors.loading_factor / base;
            let init = InductionMotor::initialise(
                InductionMotorParams {
                    c,
                    torque: case.motors.torque.clone(),
                },
                &MotorOperatingPoint {
                    v: v0,
                    p_pu: case.motors.loading_factor,
                },
            )
            .map_err(|e| match e {
                MotorError::TorqueShape { .. } => PlantError::Unsupported {
                    what: "motors.torque: a + b(1 − s0)² must be positive".to_string(),
                },
                e => PlantError::Motor {
                    bus: bus.bus,
                    error: e.to_string(),
                },
            })?;
            let q_motor = init.device.power0.im * base_pu;
            shunt_b = compensating_shunt_susceptance(q_share_mvar / base, q_motor, math::abs(v0));
            motors.push(MotorUnit {
                bus: bus.bus,
                node: k,
                motor: layout.place(&format!("IM{}", bus.bus), init),
                base_pu,
                y_motor: Complex64::new(1.0, 0.0) / Complex64::new(c.rs, c.x_prime),
            });
        }
        let s0 = Complex64::new(bus.pd_mw, bus.qd_mvar) / base;
        if math::abs(s0) > 0.0 || shunt_b != 0.0 {
            let l = &case.loads.at(bus.bus);
            let stat = StaticLoad::new(s0, math::abs(v0), l);
            let y_eq = stat.power(math::abs(v0)).conj() / v0.norm_sqr();
            loads.push(LoadUnit {
                node: k,
                stat,
                shunt_b,
                y_eq,
                scale: 1.0,
                nonlinear: l.constant_power > 0.0 || l.exciting_current > 0.0,
            });
        }
    }
    Ok((motors, loads))
}

/// Motor sizes per bus: (P in MW, share of Q0 the motor + shunt must draw, Mvar).
fn motor_sizes(case: &Case) -> BTreeMap<u32, (f64, f64)> {
    let mut sizes = BTreeMap::new();
    for b in case.buses.iter().filter(|b| b.pd_mw > 0.0) {
        let share = case.loads.at(b.bus).motor;
        if share > 0.0 {
            sizes.insert(b.bus, (share * b.pd_mw, share * b.qd_mvar));
        }
    }
    for t in case.motors.terminal.iter().filter(|t| t.p_mw > 0.0) {
        sizes.insert(t.bus, (t.p_mw, 0.0));
    }
    sizes
}
