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
//! # Initialisation
//! Every derivative is zero at t = 0: [`super::initialisation`] builds the devices from the power
//! flow and places their states.
//!
//! # ESAC1A inside the plant (mode `esac1a`)
//! `Efd = VE·FEX(KC·IFD/VE) + dEfd` ([`esac1a::field_voltage`]): the input dEfd adds to the exciter's
//! output (0 at the operating point), like `external_efd`'s Efd0 + dEfd; IFD is the machine's
//! `E'q + (Xd − X'd)·Id` at the same instant; Vs at the summing junction is the internal PSS's output
//! (lead-lag or IEEEST) plus the input Vs; Vc is not used. The static exciter's limits do not apply
//! (the ESAC1A has its own: VAMIN/VAMAX, VRMIN/VRMAX, VE ≥ 0; the two non-windup ones written as
//! continuous functions of the state for the implicit integrator, see [`esac1a::derivatives_continuous`]); its
//! transducer state `Vtr` stays (an output), beside the ESAC1A's own VM.

use crate::numeric::math;
use nalgebra::{Complex, DMatrix};

use crate::power::case::Case;
use crate::power::devices::esac1a::Esac1aTerminal;
use crate::power::devices::one_axis;
use crate::power::devices::one_axis::MachineInputs;
use crate::power::devices::static_exciter::ExciterInputs;
use crate::power::network::{
    Complex64, NetworkError, NetworkModel, NetworkOptions, NetworkSolver, Topology,
};
use crate::power::powerflow::PowerFlowSolution;

pub(crate) use super::initialisation::{GenUnit, LoadUnit, MotorUnit};
use super::{PlantError, PlantInputs};

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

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
        let init = super::initialisation::initialise(case)?;
        let (network, gens, motors, loads) = (init.network, init.gens, init.motors, init.loads);
        let base = case.base_mva;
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
            n_states: init.x0.len(),
            state_names: init.state_names,
            x0: init.x0,
            pf: init.pf,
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
            let r = math::polar(1.0, delta - std::f64::consts::FRAC_PI_2);
            // Norton source of the stator: I_dq = E'q/X'd along d (module network, salient_split).
            self.source[g.node] += r * (e_qp / g.p().xd_prime);
            self.rot[i] = r;
            self.rot2[i] = r * r;
        }
        for m in &self.motors {
            let o = m.motor.offset;
            let e = Complex64::new(x[o], x[o + 1]);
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
            let omega = x[g.offset + 1];
            let machine = MachineInputs {
                id: s.id,
                iq: s.iq,
                pm: s.pm,
                efd: s.efd,
            };
            g.machine.derivatives(x, &machine, dx);
            g.exciter.derivatives(x, &s.vt, dx);
            if let Some(p) = &g.pss {
                p.derivatives(x, &(omega - 1.0), dx);
            }
            if let Some(p) = &g.ieeest {
                p.derivatives(x, &(omega - 1.0), dx);
            }
            if let Some(e) = &g.esac1a {
                let terminal = Esac1aTerminal {
                    vt: s.vt,
                    ifd: s.ifd,
                    vs: s.vs,
                };
                e.derivatives(x, &terminal, dx);
            }
            if let Some(t) = &g.governor {
                t.derivatives(x, &omega, dx);
            }
            if let Some(c) = &g.vc_ctrl {
                // dxc/dt = Ac·xc + Bc·(Vtr − Vtr0) (paper Fig. 1, Bc on dVtr).
                c.derivatives(x, &x[g.exciter.offset], dx);
            }
        }
        for m in &self.motors {
            m.motor.derivatives(x, &self.v[m.node], dx);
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
    let to_dq = math::polar(1.0, -(delta - std::f64::consts::FRAC_PI_2));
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
    let (omega, e_qp, vtr) = (x[o + 1], x[o + 2], x[g.exciter.offset]);
    let p = g.p();
    let vbus = v[g.node];
    // Stator (one_axis::stator_currents, with one rotation): Id = (E'q − Vq)/X'd, Iq = Vd/Xq_s.
    let r = vbus * to_dq;
    let (vd, vq) = (r.re, r.im);
    let id = (e_qp - vq) / p.xd_prime;
    let iq = vd / p.xq_stator();
    let internal_vs = match (&g.pss, &g.ieeest) {
        (Some(s), _) => s.device.output(s.states(x), omega - 1.0),
        // IEEEST output, clamped to [LSMIN, LSMAX] (devices::ieeest).
        (_, Some(s)) => s.device.output(s.states(x), omega - 1.0),
        _ => 0.0,
    };
    let ifd = one_axis::field_current(p, e_qp, id);
    let vs = internal_vs + u.vs.get(i).copied().unwrap_or(0.0);
    let internal_vc = match (&g.vc_ctrl, &g.svc) {
        (Some(c), _) => c.device.output(c.states(x)),
        // Sampled: the output it gave for the present internal step.
        (_, Some(c)) => c.last_output(),
        _ => 0.0,
    };
    let inputs = ExciterInputs {
        vtr,
        vc: internal_vc + u.vc.get(i).copied().unwrap_or(0.0),
        vs,
        d_efd: u.d_efd.get(i).copied().unwrap_or(0.0),
    };
    let efd = match &g.esac1a {
        // ESAC1A: Efd = VE·FEX(KC·IFD/VE) + dEfd (module docs; IEEE 421.5 AC1A).
        Some(e) => e.device.output(e.states(x), ifd) + inputs.d_efd,
        None => g.exciter.device.output(&inputs),
    };
    let pm = match &g.governor {
        Some(t) => t.device.output(t.states(x), omega),
        None => g.pm0(),
    };
    GenSignals {
        id,
        iq,
        vt: math::abs(vbus),
        efd,
        ifd,
        vs,
        pm,
        p: vd * id + vq * iq,
        q: vq * id - vd * iq,
    }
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
        y[(g.node, g.node)] += Complex64::new(0.0, -1.0 / g.p().xd_prime);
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
            y[(g.node, g.node)] += Complex64::new(0.0, -1.0 / g.p().xd_prime);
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
