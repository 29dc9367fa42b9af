//! Assembly and initialisation of the plant's devices, and the state derivatives `dx/dt = f(x, u)`
//! with the network solved inside (the algebraic variables are eliminated at every evaluation).
//!
//! # State vector (per generator, in generator-number order G1, G2, …, then per motor)
//! - generator: `δ` (rad), `ω` (pu), `E'q` (pu) (paper eqs 1–3; for the classical model E'q is
//!   kept as a state with zero derivative), `Vtr` (pu) (transducer, docs/model.md §P2);
//! - then, if it carries the conventional PSS, its three states (`pss_w`, `pss_1`, `pss_2`,
//!   [`crate::power::devices::lead_lag_pss`]); if it carries an IEEEST, its
//!   [`ieeest::state_count`] states `ieeest.x1`, `ieeest.x2`, … (filter, lead-lags, washout, in the
//!   order of [`crate::power::devices::ieeest`]); in mode `esac1a`, the exciter's five states
//!   `esac1a.VM`, `esac1a.xLL`, `esac1a.VA`, `esac1a.VE`, `esac1a.xF`
//!   ([`crate::power::devices::esac1a`]); if a TGOV1 governor is on, `gov_1`, `gov_2`;
//! - motor (dq form, docs/model.md §D3): `E'd`, `E'q`, `s`.
//!
//! # Initialisation (every derivative zero at t = 0)
//! 1. Power flow of the case with its terminal motors' P as extra demand (Q = 0: the compensating
//!    shunt cancels the motor's Q, so the bus's net demand is unchanged).
//! 2. Motors: each listed load bus gets one aggregate motor of `loads.motor · P0` (buses 31 and 39:
//!    this is the terminal motor), each `motors.terminal` entry its own; MVA base `P/loading_factor`;
//!    slip and E' from [`induction_motor::initialise`] at the bus voltage; load torque
//!    `T0 = Te0/(a + b(1 − s0)²)`; the compensating shunt makes the bus consume exactly the motor's
//!    share of Q0 (0 for a terminal motor) at the power-flow voltage (docs/model.md §D4).
//! 3. Static loads: the listed load's static shares at the power-flow voltage.
//! 4. Generators from the power flow's P + jQ and terminal voltage ([`one_axis::initialise`]):
//!    `Pm = Pe0`, `Efd0 = Ifd0`, `Vtr0 = Vt0`; PSS states 0 (lead-lag and IEEEST alike: both see
//!    Δω = 0); governor states `Pm0`. An ESAC1A from [`esac1a::initialise`] at Efd0, the field
//!    current `Ifd0 = E'q0 + (Xd − X'd)·Id0` (docs/model.md §D2; equal to Efd0 for the one-axis
//!    machine) and Vt0: VE0 inverts EFD = VE·FEX(KC·IFD/VE), VA0 = VR0 = VFE0, xF0 = VFE0, VM0 = Vt0,
//!    and `Vref = Vt0 + VA0/KA` held by the plant, so all five derivatives are zero.
//!
//! # ESAC1A inside the plant (mode `esac1a`)
//! `Efd = VE·FEX(KC·IFD/VE) + dEfd` ([`esac1a::field_voltage`]): the input dEfd adds to the exciter's
//! output (0 at the operating point), like `external_efd`'s Efd0 + dEfd; IFD is the machine's
//! `E'q + (Xd − X'd)·Id` at the same instant; Vs at the summing junction is the internal PSS's output
//! (lead-lag or IEEEST) plus the input Vs; Vc is not used. The static exciter's limits do not apply
//! (the ESAC1A has its own: VAMIN/VAMAX, VRMIN/VRMAX, VE ≥ 0; the two non-windup ones written as
//! continuous functions of the state for the implicit integrator, see [`esac1a::derivatives_continuous`]); its
//! transducer state `Vtr` stays (an output), beside the ESAC1A's own VM.

use nalgebra::{Complex, DMatrix};

use crate::power::case::{
    Case, ExcitationMode, Exciter, Governor, LeadLagPss, LoadTorque, Pss, Tgov1,
};
use crate::power::devices::esac1a::{self, Esac1aInputs, Esac1aParams, Esac1aState};
use crate::power::devices::ieeest::{self, IeeestParams};
use crate::power::devices::induction_motor::{self, MotorConstants, MotorState};
use crate::power::devices::one_axis::{self, GeneratorParams, GeneratorState};
use crate::power::devices::static_exciter::{
    self, ExciterInputs, ExciterOperatingPoint, operating_point_within_limits,
};
use crate::power::devices::static_load::{StaticLoad, compensating_shunt_susceptance};
use crate::power::devices::{governor, lead_lag_pss};
use crate::power::network::{
    Complex64, NetworkError, NetworkModel, NetworkOptions, NetworkSolver, Topology, salient_split,
};
use crate::power::powerflow::{PowerFlowSolution, solve_case};

use super::{PlantError, PlantInputs};

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// A generator with its exciter, PSS and governor.
#[derive(Debug, Clone)]
pub(crate) struct GenUnit {
    pub number: u32,
    pub bus: u32,
    pub node: usize,
    pub p: GeneratorParams,
    pub exciter: Exciter,
    pub mode: ExcitationMode,
    pub pss: Option<LeadLagPss>,
    /// IEEEST stabiliser (validated), its state count and offset.
    pub ieeest: Option<IeeestUnit>,
    /// ESAC1A exciter (mode `esac1a`).
    pub esac1a: Option<Esac1aUnit>,
    pub governor: Option<Tgov1>,
    /// Linear supplementary voltage controller inside the plant (mode `external_vc`).
    pub vc_ctrl: Option<VcUnit>,
    pub op: ExciterOperatingPoint,
    pub pm0: f64,
    pub ifd0: f64,
    /// Norton admittance and saliency coefficient ([`salient_split`]).
    pub yg: Complex64,
    pub c_sal: f64,
    /// Offsets of δ (then ω, E'q, Vtr), of the PSS states and of the governor states.
    pub offset: usize,
    pub pss_offset: Option<usize>,
    pub gov_offset: Option<usize>,
}

/// A linear voltage controller inside the plant ([`crate::power::case::LinearVoltageController`]).
#[derive(Debug, Clone)]
pub(crate) struct VcUnit {
    pub ac: DMatrix<f64>,
    pub bc: Vec<f64>,
    pub cc: Vec<f64>,
    pub vc_min: f64,
    pub vc_max: f64,
    pub offset: usize,
}

impl VcUnit {
    /// Its output `clamp(Cc·x, vc_min, vc_max)`.
    pub fn output(&self, x: &[f64]) -> f64 {
        let n = self.cc.len();
        let y: f64 = self
            .cc
            .iter()
            .zip(&x[self.offset..self.offset + n])
            .map(|(c, v)| c * v)
            .sum();
        y.clamp(self.vc_min, self.vc_max)
    }
}

/// An IEEEST stabiliser inside the plant.
#[derive(Debug, Clone)]
pub(crate) struct IeeestUnit {
    pub p: IeeestParams,
    /// Number of states ([`ieeest::state_count`]).
    pub n: usize,
    pub offset: usize,
}

/// An ESAC1A exciter inside the plant.
#[derive(Debug, Clone)]
pub(crate) struct Esac1aUnit {
    pub p: Esac1aParams,
    /// Voltage reference holding the operating point ([`esac1a::initialise`]).
    pub vref: f64,
    /// Offset of its five states.
    pub offset: usize,
    /// Initial states (for x0).
    pub x0: [f64; esac1a::STATES],
}

/// An aggregate induction motor.
#[derive(Debug, Clone)]
pub(crate) struct MotorUnit {
    pub bus: u32,
    pub node: usize,
    pub c: MotorConstants,
    pub torque: LoadTorque,
    /// MVA base / system base (scaled by load steps: more motors).
    pub base_pu: f64,
    pub t0: f64,
    /// 1/(Rs + jX') on the motor base.
    pub y_motor: Complex64,
    pub offset: usize,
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

/// Everything `f(x, u)` needs, plus the work buffers of the network solution.
#[derive(Debug, Clone)]
pub(crate) struct Model {
    pub base_mva: f64,
    pub gens: Vec<GenUnit>,
    pub motors: Vec<MotorUnit>,
    pub loads: Vec<LoadUnit>,
    pub network: NetworkModel,
    pub topology: Topology,
    pub solver: NetworkSolver,
    pub net_options: NetworkOptions,
    /// Nodes kept by the Kron reduction: machines, motors, nonlinear loads.
    pub kept: Vec<usize>,
    pub n_states: usize,
    pub state_names: Vec<String>,
    pub x0: Vec<f64>,
    pub pf: PowerFlowSolution,
    /// Work: node voltages of the last evaluation, sources, rotations of salient machines.
    pub v: Vec<Complex64>,
    source: Vec<Complex64>,
    /// Per generator `e^{j(δ − π/2)}` at the last network solution, and its square.
    rot: Vec<Complex64>,
    rot2: Vec<Complex64>,
    pub last_iterations: usize,
    /// Linear network solves so far.
    pub linear_solves: usize,
}

impl Model {
    /// Assemble and initialise from a configured case.
    pub fn new(case: &Case, net_options: NetworkOptions) -> Result<Self, PlantError> {
        let pf = solve_case(case)?;
        let network = NetworkModel::from_case(case);
        let index = case.bus_index();
        let voltages = pf.voltages();
        let base = case.base_mva;
        let mut names = Vec::new();
        let mut offset = 0;

        // Generators, sorted by their number G1, G2, …
        let mut gen_rows: Vec<usize> = (0..case.generators.len())
            .filter(|&g| case.generators[g].in_service())
            .collect();
        gen_rows.sort_by_key(|&g| {
            case.machine_at(case.generators[g].bus)
                .map_or(u32::MAX, |m| m.generator)
        });
        let mut gens = Vec::new();
        for g in gen_rows {
            let row = &case.generators[g];
            let m = case
                .machine_at(row.bus)
                .ok_or(PlantError::MissingMachine { bus: row.bus })?;
            let node = index[&row.bus];
            let p = GeneratorParams::from_machine(m, case.frequency_hz);
            let s = Complex64::new(pf.gen_p_mw[g], pf.gen_q_mvar[g]) / base;
            let init = one_axis::initialise(&p, voltages[node], s);
            let regulated = matches!(
                m.excitation,
                ExcitationMode::Avr | ExcitationMode::ExternalVc
            );
            if regulated && !operating_point_within_limits(&m.exciter, init.efd) {
                return Err(PlantError::FieldVoltageOutsideLimits {
                    generator: m.generator,
                    efd0: init.efd,
                });
            }
            let pss = match &m.pss {
                Pss::LeadLag(p) => Some(p.clone()),
                Pss::None | Pss::External | Pss::Ieeest(_) => None,
            };
            let ieeest_params = match &m.pss {
                Pss::Ieeest(p) => {
                    let q = p.clone();
                    q.validate().map_err(|e| PlantError::Ieeest {
                        generator: m.generator,
                        error: e,
                    })?;
                    Some(q)
                }
                _ => None,
            };
            // ESAC1A: steady state at Efd0, Ifd0 = E'q0 + (Xd − X'd)·Id0, Vt0 (docs/model.md §D2).
            let esac1a_init = if m.excitation == ExcitationMode::Esac1a {
                let ep = m.esac1a_params();
                let ifd0 = one_axis::field_current(&p, init.state.e_qp, init.id);
                let (st, vref) = esac1a::initialise(&ep, init.efd, ifd0, init.vt).map_err(|e| {
                    PlantError::Esac1a {
                        generator: m.generator,
                        error: e,
                    }
                })?;
                Some((ep, st, vref))
            } else {
                None
            };
            let governor = match &m.governor {
                Governor::Off => None,
                Governor::Tgov1(t) => {
                    if !(init.pm >= t.v_min && init.pm <= t.v_max) {
                        return Err(PlantError::GovernorOutsideLimits {
                            generator: m.generator,
                            pm0: init.pm,
                        });
                    }
                    Some(t.clone())
                }
            };
            let xq_s = p.xq_stator();
            let (yg, c_sal) = salient_split(p.xd_prime, xq_s);
            let n = m.generator;
            for s in ["delta", "omega", "Eqp", "Vtr"] {
                names.push(format!("G{n}.{s}"));
            }
            let gen_offset = offset;
            offset += 4;
            let pss_offset = pss.as_ref().map(|_| {
                for s in ["pss_w", "pss_1", "pss_2"] {
                    names.push(format!("G{n}.{s}"));
                }
                offset += lead_lag_pss::STATES;
                offset - lead_lag_pss::STATES
            });
            let ieeest = ieeest_params.map(|q| {
                let k = ieeest::state_count(&q);
                for j in 1..=k {
                    names.push(format!("G{n}.ieeest.x{j}"));
                }
                offset += k;
                IeeestUnit {
                    p: q,
                    n: k,
                    offset: offset - k,
                }
            });
            let esac1a = esac1a_init.map(|(ep, st, vref)| {
                for s in ["VM", "xLL", "VA", "VE", "xF"] {
                    names.push(format!("G{n}.esac1a.{s}"));
                }
                offset += esac1a::STATES;
                Esac1aUnit {
                    p: ep,
                    vref,
                    offset: offset - esac1a::STATES,
                    x0: st.to_array(),
                }
            });
            let vc_ctrl = m.voltage_controller.as_ref().map(|c| {
                let k = c.ac.len();
                for j in 1..=k {
                    names.push(format!("G{n}.vc.x{j}"));
                }
                offset += k;
                VcUnit {
                    ac: DMatrix::from_fn(k, k, |r, q| c.ac[r][q]),
                    bc: c.bc.clone(),
                    cc: c.cc.clone(),
                    vc_min: c.vc_min,
                    vc_max: c.vc_max,
                    offset: offset - k,
                }
            });
            let gov_offset = governor.as_ref().map(|_| {
                for s in ["gov_1", "gov_2"] {
                    names.push(format!("G{n}.{s}"));
                }
                offset += governor::STATES;
                offset - governor::STATES
            });
            gens.push((
                GenUnit {
                    number: n,
                    bus: row.bus,
                    node,
                    p,
                    exciter: m.exciter.clone(),
                    mode: m.excitation,
                    pss,
                    ieeest,
                    esac1a,
                    governor,
                    vc_ctrl,
                    op: ExciterOperatingPoint {
                        efd0: init.efd,
                        vtr0: init.vt,
                    },
                    pm0: init.pm,
                    ifd0: init.efd,
                    yg,
                    c_sal,
                    offset: gen_offset,
                    pss_offset,
                    gov_offset,
                },
                init.state,
            ));
        }

        // Motors and static loads.
        let mut motors = Vec::new();
        let mut motor_states = Vec::new();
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
                let init = induction_motor::initialise(&c, v0, case.motors.loading_factor)
                    .map_err(|e| PlantError::Motor {
                        bus: bus.bus,
                        error: e.to_string(),
                    })?;
                let q_motor = init.power.im * base_pu;
                shunt_b = compensating_shunt_susceptance(q_share_mvar / base, q_motor, v0.norm());
                let tq = &case.motors.torque;
                let shape = tq.a + tq.b * (1.0 - init.state.slip).powi(2);
                if shape <= 0.0 {
                    return Err(PlantError::Unsupported {
                        what: "motors.torque: a + b(1 − s0)² must be positive".to_string(),
                    });
                }
                for s in ["Edp", "Eqp", "slip"] {
                    names.push(format!("IM{}.{s}", bus.bus));
                }
                motors.push(MotorUnit {
                    bus: bus.bus,
                    node: k,
                    c,
                    torque: tq.clone(),
                    base_pu,
                    t0: init.torque / shape,
                    y_motor: Complex64::new(1.0, 0.0) / Complex64::new(c.rs, c.x_prime),
                    offset,
                });
                offset += 3;
                motor_states.push(init.state);
            }
            let s0 = Complex64::new(bus.pd_mw, bus.qd_mvar) / base;
            if s0.norm() > 0.0 || shunt_b != 0.0 {
                let stat = StaticLoad::new(s0, v0.norm(), &case.loads);
                let y_eq = stat.power(v0.norm()).conj() / v0.norm_sqr();
                let l = &case.loads;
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

        let mut x0 = vec![0.0; offset];
        for (g, st) in &gens {
            x0[g.offset] = st.delta;
            x0[g.offset + 1] = st.omega;
            x0[g.offset + 2] = st.e_qp;
            x0[g.offset + 3] = g.op.vtr0;
            if let Some(o) = g.gov_offset {
                x0[o] = g.pm0;
                x0[o + 1] = g.pm0;
            }
            if let Some(e) = &g.esac1a {
                x0[e.offset..e.offset + esac1a::STATES].copy_from_slice(&e.x0);
            }
            // IEEEST states: 0 at Δω = 0 (ieeest::initial_state), already.
        }
        for (m, st) in motors.iter().zip(&motor_states) {
            x0[m.offset] = st.e_d;
            x0[m.offset + 1] = st.e_q;
            x0[m.offset + 2] = st.slip;
        }
        let gens: Vec<GenUnit> = gens.into_iter().map(|(g, _)| g).collect();
        let n_nodes = network.n_bus();
        let topology = Topology::default();
        let y = augmented_admittance(&network, &topology, &gens, &motors, &loads);
        let mut kept: Vec<usize> = gens.iter().map(|g| g.node).collect();
        kept.extend(motors.iter().map(|m| m.node));
        kept.extend(loads.iter().filter(|l| l.nonlinear).map(|l| l.node));
        kept.sort_unstable();
        kept.dedup();
        let solver = NetworkSolver::reduced(y, &kept, net_options)?;
        Ok(Self {
            base_mva: base,
            rot: vec![ZERO; gens.len()],
            rot2: vec![ZERO; gens.len()],
            gens,
            motors,
            loads,
            network,
            topology,
            solver,
            net_options,
            kept,
            n_states: offset,
            state_names: names,
            x0,
            pf,
            v: vec![ZERO; n_nodes + 8],
            source: vec![ZERO; n_nodes + 8],
            last_iterations: 0,
            linear_solves: 0,
        })
    }

    /// Refactor `Y_aug` after a change of topology or of a load scale.
    pub fn rebuild(&mut self) -> Result<(), NetworkError> {
        let y = augmented_admittance(
            &self.network,
            &self.topology,
            &self.gens,
            &self.motors,
            &self.loads,
        );
        let n = y.nrows();
        if self.v.len() < n {
            self.v.resize(n, ZERO);
            self.source.resize(n, ZERO);
        }
        self.solver = NetworkSolver::reduced(y, &self.kept, self.net_options)?;
        Ok(())
    }

    /// Number of network nodes of the current topology.
    pub fn node_count(&self) -> usize {
        self.solver.size()
    }

    /// Solve the network for the states `x` (node voltages into `self.v`).
    pub fn solve_network(&mut self, x: &[f64]) -> Result<(), NetworkError> {
        let n = self.node_count();
        self.source[..n].fill(ZERO);
        for (i, g) in self.gens.iter().enumerate() {
            let delta = x[g.offset];
            let e_qp = x[g.offset + 2];
            let r = Complex64::from_polar(1.0, delta - std::f64::consts::FRAC_PI_2);
            // Norton source of the stator: I_dq = E'q/X'd along d (module network, salient_split).
            self.source[g.node] += r * (e_qp / g.p.xd_prime);
            self.rot[i] = r;
            self.rot2[i] = r * r;
        }
        for m in &self.motors {
            let e = Complex64::new(x[m.offset], x[m.offset + 1]);
            // Norton source of E' behind Rs + jX' on the system base (docs/model.md §D3).
            self.source[m.node] += m.y_motor * m.base_pu * e;
        }
        let nonlinear =
            self.loads.iter().any(|l| l.nonlinear) || self.gens.iter().any(|g| g.c_sal != 0.0);
        if !nonlinear {
            self.last_iterations = self.solver.solve_linear(&self.source, &mut self.v)?;
            self.linear_solves += 1;
            return Ok(());
        }
        let gens = &self.gens;
        let rot2 = &self.rot2;
        let loads = &self.loads;
        let correction = |v: &[Complex64], out: &mut [Complex64]| {
            for l in loads.iter().filter(|l| l.nonlinear) {
                let vk = v[l.node];
                out[l.node] += (l.stat.current(vk) - l.y_eq * vk) * l.scale;
            }
            for (g, r2) in gens.iter().zip(rot2) {
                if g.c_sal != 0.0 {
                    // Injection j·c·conj(V)·e^{j2(δ−π/2)} leaves the machine: subtract as a draw.
                    out[g.node] -= Complex64::new(0.0, g.c_sal) * v[g.node].conj() * r2;
                }
            }
        };
        self.last_iterations = self.solver.solve(&self.source, correction, &mut self.v)?;
        self.linear_solves += self.last_iterations;
        Ok(())
    }

    /// Fill the voltages of the nodes the reduction eliminated (for outputs).
    pub fn expand_voltages(&mut self) {
        self.solver.expand(&mut self.v);
    }

    /// `dx/dt = f(x, u)` into `dx`; the network solution stays in `self.v`.
    pub fn rhs(&mut self, x: &[f64], u: &PlantInputs, dx: &mut [f64]) -> Result<(), PlantError> {
        self.solve_network(x)?;
        for (i, g) in self.gens.iter().enumerate() {
            // conj(e^{j(δ − π/2)}) is the rotation `one_axis::to_dq` computes, bit for bit (cos is
            // even and sin odd in libm): one sin/cos per machine and evaluation instead of two.
            let s = gen_signals_rotated(g, x, &self.v, u, i, self.rot[i].conj());
            let o = g.offset;
            let state = GeneratorState {
                delta: x[o],
                omega: x[o + 1],
                e_qp: x[o + 2],
            };
            let d = one_axis::derivatives(&g.p, &state, s.id, s.iq, s.pm, s.efd);
            dx[o..o + 3].copy_from_slice(&d);
            dx[o + 3] = static_exciter::transducer_derivative(&g.exciter, s.vt, x[o + 3]);
            if let (Some(p), Some(po)) = (&g.pss, g.pss_offset) {
                let (_, dp) = lead_lag_pss::evaluate(p, &x[po..po + 3], x[o + 1] - 1.0);
                dx[po..po + 3].copy_from_slice(&dp);
            }
            if let Some(u) = &g.ieeest {
                let r = u.offset..u.offset + u.n;
                ieeest::derivatives_into(&u.p, &x[r.clone()], x[o + 1] - 1.0, &mut dx[r]);
            }
            if let Some(e) = &g.esac1a {
                let r = e.offset..e.offset + esac1a::STATES;
                let st = Esac1aState::from_slice(&x[r.clone()]);
                let inputs = Esac1aInputs {
                    vt: s.vt,
                    ifd: s.ifd,
                    vs: s.vs,
                    vref: e.vref,
                };
                dx[r].copy_from_slice(&esac1a::derivatives_continuous(&e.p, &st, &inputs));
            }
            if let (Some(t), Some(go)) = (&g.governor, g.gov_offset) {
                let (_, dg) = governor::evaluate(t, &x[go..go + 2], g.pm0, x[o + 1]);
                dx[go..go + 2].copy_from_slice(&dg);
            }
            if let Some(c) = &g.vc_ctrl {
                // dxc/dt = Ac·xc + Bc·(Vtr − Vtr0) (paper Fig. 1, Bc on dVtr).
                let k = c.bc.len();
                let xc = &x[c.offset..c.offset + k];
                let dvtr = x[o + 3] - g.op.vtr0;
                for r in 0..k {
                    let mut acc = c.bc[r] * dvtr;
                    for (q, xq) in xc.iter().enumerate() {
                        acc += c.ac[(r, q)] * xq;
                    }
                    dx[c.offset + r] = acc;
                }
            }
        }
        for m in &self.motors {
            let o = m.offset;
            let st = MotorState {
                e_d: x[o],
                e_q: x[o + 1],
                slip: x[o + 2],
            };
            let tm = induction_motor::load_torque(&m.torque, m.t0, st.slip);
            let mut d = induction_motor::derivatives_dq(&m.c, &st, self.v[m.node], tm);
            // A stalled rotor stays at standstill: the load cannot drive it backwards.
            if st.slip >= 1.0 && d[2] > 0.0 {
                d[2] = 0.0;
            }
            dx[o..o + 3].copy_from_slice(&d);
        }
        Ok(())
    }
}

/// The algebraic signals of one generator at the last network solution.
#[derive(Debug, Clone, Copy)]
pub(crate) struct GenSignals {
    pub id: f64,
    pub iq: f64,
    pub vt: f64,
    pub efd: f64,
    /// Field current Ifd = E'q + (Xd − X'd)·Id (pu).
    pub ifd: f64,
    /// Stabiliser signal at the exciter: internal PSS + input Vs (pu).
    pub vs: f64,
    pub pm: f64,
    pub p: f64,
    pub q: f64,
}

/// Stator currents, terminal voltage, stabiliser and field voltage of generator `g` (index `i`).
pub(crate) fn gen_signals(
    g: &GenUnit,
    x: &[f64],
    v: &[Complex64],
    u: &PlantInputs,
    i: usize,
) -> GenSignals {
    let delta = x[g.offset];
    let to_dq = Complex64::from_polar(1.0, -(delta - std::f64::consts::FRAC_PI_2));
    gen_signals_rotated(g, x, v, u, i, to_dq)
}

/// [`gen_signals`] with the rotation into the machine frame `e^{−j(δ − π/2)}` given.
fn gen_signals_rotated(
    g: &GenUnit,
    x: &[f64],
    v: &[Complex64],
    u: &PlantInputs,
    i: usize,
    to_dq: Complex64,
) -> GenSignals {
    let o = g.offset;
    let (omega, e_qp, vtr) = (x[o + 1], x[o + 2], x[o + 3]);
    let vbus = v[g.node];
    // Stator (one_axis::stator_currents, with one rotation): Id = (E'q − Vq)/X'd, Iq = Vd/Xq_s.
    let r = vbus * to_dq;
    let (vd, vq) = (r.re, r.im);
    let id = (e_qp - vq) / g.p.xd_prime;
    let iq = vd / g.p.xq_stator();
    let internal_vs = match (&g.pss, g.pss_offset, &g.ieeest) {
        (Some(p), Some(po), _) => lead_lag_pss::evaluate(p, &x[po..po + 3], omega - 1.0).0,
        (_, _, Some(u)) => {
            // IEEEST output, clamped to [LSMIN, LSMAX] (devices::ieeest).
            let mut work = [0.0; ieeest::MAX_STATES];
            let y = ieeest::derivatives_into(
                &u.p,
                &x[u.offset..u.offset + u.n],
                omega - 1.0,
                &mut work[..u.n],
            );
            y.clamp(u.p.ls_min, u.p.ls_max)
        }
        _ => 0.0,
    };
    let ifd = one_axis::field_current(&g.p, e_qp, id);
    let vs = internal_vs + u.vs.get(i).copied().unwrap_or(0.0);
    let internal_vc = g.vc_ctrl.as_ref().map_or(0.0, |c| c.output(x));
    let inputs = ExciterInputs {
        vtr,
        vc: internal_vc + u.vc.get(i).copied().unwrap_or(0.0),
        vs,
        d_efd: u.d_efd.get(i).copied().unwrap_or(0.0),
    };
    let efd = match &g.esac1a {
        // ESAC1A: Efd = VE·FEX(KC·IFD/VE) + dEfd (module docs; IEEE 421.5 AC1A).
        Some(e) => {
            let st = Esac1aState::from_slice(&x[e.offset..e.offset + esac1a::STATES]);
            esac1a::field_voltage(&e.p, &st, ifd) + inputs.d_efd
        }
        None => static_exciter::field_voltage(g.mode, &g.exciter, &g.op, &inputs).0,
    };
    let pm = match (&g.governor, g.gov_offset) {
        (Some(t), Some(go)) => governor::evaluate(t, &x[go..go + 2], g.pm0, omega).0,
        _ => g.pm0,
    };
    GenSignals {
        id,
        iq,
        vt: vbus.norm(),
        efd,
        ifd,
        vs,
        pm,
        p: vd * id + vq * iq,
        q: vq * id - vd * iq,
    }
}

/// Motor sizes per bus: (P in MW, share of Q0 the motor + shunt must draw, Mvar).
fn motor_sizes(case: &Case) -> std::collections::BTreeMap<u32, (f64, f64)> {
    let mut sizes = std::collections::BTreeMap::new();
    let share = case.loads.motor;
    if share > 0.0 {
        for b in case.buses.iter().filter(|b| b.pd_mw > 0.0) {
            sizes.insert(b.bus, (share * b.pd_mw, share * b.qd_mvar));
        }
    }
    for t in case.motors.terminal.iter().filter(|t| t.p_mw > 0.0) {
        sizes.insert(t.bus, (t.p_mw, 0.0));
    }
    sizes
}

/// `Y_aug` = network of the topology + every linear device admittance (module network).
fn augmented_admittance(
    network: &NetworkModel,
    topology: &Topology,
    gens: &[GenUnit],
    motors: &[MotorUnit],
    loads: &[LoadUnit],
) -> DMatrix<Complex64> {
    let mut y = network.admittance(topology);
    for g in gens {
        y[(g.node, g.node)] += g.yg;
    }
    for m in motors {
        y[(m.node, m.node)] += m.y_motor * m.base_pu;
    }
    for l in loads {
        y[(l.node, l.node)] += (l.y_eq + Complex::new(0.0, l.shunt_b)) * l.scale;
    }
    y
}

/// `Y_aug` of the model's current topology and load scales.
pub(crate) fn augmented_admittance_of(model: &Model) -> DMatrix<Complex64> {
    augmented_admittance(
        &model.network,
        &model.topology,
        &model.gens,
        &model.motors,
        &model.loads,
    )
}

/// Negative-sequence admittance matrix (docs/model.md §D5): the positive-sequence network of the
/// topology with generators at jX'd, motors at Rs + jX', static loads and shunts as impedances.
pub(crate) fn negative_sequence(model: &Model) -> DMatrix<Complex64> {
    let mut y = model.network.admittance(&model.topology);
    for g in &model.gens {
        y[(g.node, g.node)] += Complex64::new(0.0, -1.0 / g.p.xd_prime);
    }
    for m in &model.motors {
        y[(m.node, m.node)] += m.y_motor * m.base_pu;
    }
    for l in &model.loads {
        y[(l.node, l.node)] += (l.y_eq + Complex::new(0.0, l.shunt_b)) * l.scale;
    }
    y
}

/// Leakage conductance to ground at every zero-sequence node (pu), so that nodes the zero-sequence
/// network leaves floating (the delta side of the step-up transformers) keep the matrix regular.
pub const ZERO_SEQUENCE_LEAKAGE_PU: f64 = 1e-6;

/// Zero-sequence admittance matrix (docs/model.md §D5): lines with R0 = kr·R1, X0 = kx·X1,
/// B0 = kb·B1; grounded wye – grounded wye transformers pass their series impedance; delta –
/// grounded wye ones put it to ground on the wye side; transformers not listed in the case's
/// `sequence.transformers` are open; grounded generators behind jX'd; loads only if grounded.
pub(crate) fn zero_sequence(
    model: &Model,
    case_seq: &crate::power::case::SequenceAssumptions,
) -> DMatrix<Complex64> {
    use crate::power::case::WindingConnection;
    let net = &model.network;
    let n = model.topology.node_count(net.n_bus());
    let mut y = DMatrix::from_element(n, n, ZERO);
    let connection = |br: &crate::power::network::BranchData| {
        case_seq
            .transformers
            .iter()
            .find(|t| (t.from, t.to) == br.buses || (t.to, t.from) == br.buses)
    };
    // Lines (and their splits) with the zero-sequence factors.
    let lines_only = Topology {
        tripped: model
            .topology
            .tripped
            .iter()
            .copied()
            .chain(
                net.branches
                    .iter()
                    .enumerate()
                    .filter(|(_, b)| b.is_transformer())
                    .map(|(i, _)| i),
            )
            .collect(),
        ..model.topology.clone()
    };
    net.stamp_branches(&mut y, &lines_only, |br| {
        [
            br.r * case_seq.zero_line_r_factor,
            br.x * case_seq.zero_line_x_factor,
            br.b * case_seq.zero_line_b_factor,
            0.0,
            0.0,
        ]
    });
    for (i, br) in net.branches.iter().enumerate() {
        if !br.is_transformer() || !br.in_service || model.topology.tripped.contains(&i) {
            continue;
        }
        let ys = Complex64::new(1.0, 0.0) / Complex64::new(br.r, br.x);
        match connection(br).map(|t| (t.connection, t.delta_bus)) {
            Some((WindingConnection::YgYg, _)) => {
                y[(br.from, br.from)] += ys;
                y[(br.to, br.to)] += ys;
                y[(br.from, br.to)] -= ys;
                y[(br.to, br.from)] -= ys;
            }
            Some((WindingConnection::DeltaYg, delta)) => {
                let wye = if delta == Some(br.buses.0) {
                    br.to
                } else {
                    br.from
                };
                y[(wye, wye)] += ys;
            }
            None => {}
        }
    }
    for g in &model.gens {
        if case_seq.grounded_generator_buses.contains(&g.bus) {
            y[(g.node, g.node)] += Complex64::new(0.0, -1.0 / g.p.xd_prime);
        }
    }
    if case_seq.loads_grounded {
        for l in &model.loads {
            y[(l.node, l.node)] += l.y_eq * l.scale;
        }
    }
    for k in 0..n {
        y[(k, k)] += Complex64::new(ZERO_SEQUENCE_LEAKAGE_PU, 0.0);
    }
    y
}
