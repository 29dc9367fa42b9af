//! Newton–Raphson power flow in polar form, and the bus admittance matrix.
//!
//! # Method
//! Unknowns: the voltage angle at every PV and PQ bus and the magnitude at every PQ bus; the swing
//! (REF) bus holds its generator's `vg` and the angle of its bus row. Mismatch
//! `F = [ΔP(pv ∪ pq); ΔQ(pq)]` with `ΔS = V·conj(Ybus·V) − Sbus`; Jacobian from the complex
//! derivatives of MATPOWER's `dSbus_dV` (polar form):
//! `∂S/∂Va = j·diag(V)·conj(diag(I) − Ybus·diag(V))`,
//! `∂S/∂Vm = diag(V)·conj(Ybus·diag(V/|V|)) + conj(diag(I))·diag(V/|V|)`, with `I = Ybus·V`.
//!
//! # Why dense
//! The 39-bus system gives a 67 × 67 real Jacobian: a dense LU (nalgebra) costs about 10⁵ flops,
//! microseconds, and needs no sparse-matrix dependency or ordering. The same holds up to a few
//! hundred buses; a much larger case would want a sparse factorisation.
//!
//! # Conventions (MATPOWER)
//! A branch with series admittance `ys = 1/(r + jx)`, total charging `b` and complex tap
//! `t = ratio·e^{j·angle}` (ratio 0 means 1) at the from side contributes
//! `Yff = (ys + jb/2)/|t|²`, `Yft = −ys/conj(t)`, `Ytf = −ys/t`, `Ytt = ys + jb/2`.
//! Bus shunts add `(gs_mw + j·bs_mvar)/base_mva`. Generator reactive limits are not enforced (the
//! source's are ±9999 Mvar). Several generators at one bus share its reactive output equally.
//!
//! Loads are the listed P + jQ of each bus, plus any extra constant demand given to [`solve`] (the
//! terminal motors of [`Case::terminal_motor_demands`], or what a later plant model needs).

use crate::numeric::math;
use nalgebra::Complex;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use thiserror::Error;

use super::case::{BusType, Case, CaseError};

/// Complex number of the admittance matrix (nalgebra's num-complex re-export).
pub type Complex64 = Complex<f64>;

/// Options of the Newton–Raphson iteration.
#[derive(Debug, Clone, PartialEq)]
pub struct PowerFlowOptions {
    /// Convergence when the largest |ΔP|, |ΔQ| is below this (pu); MATPOWER's default 1e-8.
    pub tolerance_pu: f64,
    /// Iterations allowed before giving up.
    pub max_iterations: usize,
    /// Start from 1 pu, 0° (else from the bus table's vm, va_deg).
    pub flat_start: bool,
}

impl Default for PowerFlowOptions {
    fn default() -> Self {
        Self {
            tolerance_pu: 1e-8,
            max_iterations: 20,
            flat_start: false,
        }
    }
}

/// A constant P + jQ demand at a bus, in addition to its listed load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BusDemand {
    /// Bus number.
    pub bus: u32,
    /// Active demand (MW).
    pub p_mw: f64,
    /// Reactive demand (Mvar).
    pub q_mvar: f64,
}

/// The solved operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct PowerFlowSolution {
    /// Bus numbers, in the order of the case's bus table (and of [`ybus`]).
    pub bus: Vec<u32>,
    /// Voltage magnitude (pu).
    pub vm: Vec<f64>,
    /// Voltage angle (rad).
    pub va_rad: Vec<f64>,
    /// Net injection (generation − load − extra demand) (MW).
    pub p_mw: Vec<f64>,
    /// Net injection (Mvar).
    pub q_mvar: Vec<f64>,
    /// Load at each bus: listed + extra (MW).
    pub load_p_mw: Vec<f64>,
    /// Load at each bus: listed + extra (Mvar).
    pub load_q_mvar: Vec<f64>,
    /// Output of each generator of the case's table (0 when out of service) (MW).
    pub gen_p_mw: Vec<f64>,
    /// Output of each generator (Mvar).
    pub gen_q_mvar: Vec<f64>,
    /// Newton iterations (Jacobian solves) taken.
    pub iterations: usize,
    /// Largest |ΔP|, |ΔQ| at the solution (pu).
    pub mismatch_pu: f64,
    /// System MVA base.
    pub base_mva: f64,
}

impl PowerFlowSolution {
    /// Complex bus voltages (pu).
    pub fn voltages(&self) -> Vec<Complex64> {
        self.vm
            .iter()
            .zip(&self.va_rad)
            .map(|(&m, &a)| math::polar(m, a))
            .collect()
    }

    /// Total generation (MW).
    pub fn total_generation_mw(&self) -> f64 {
        self.gen_p_mw.iter().sum()
    }

    /// Total load, listed plus extra demand (MW).
    pub fn total_load_mw(&self) -> f64 {
        self.load_p_mw.iter().sum()
    }

    /// Active power consumed by bus shunts and branches: generation − load (MW).
    pub fn losses_mw(&self) -> f64 {
        self.total_generation_mw() - self.total_load_mw()
    }

    /// Position of a bus number in the vectors.
    pub fn index_of(&self, bus: u32) -> Option<usize> {
        self.bus.iter().position(|&b| b == bus)
    }

    /// Voltage magnitude of a bus (pu).
    pub fn vm_of(&self, bus: u32) -> Option<f64> {
        self.index_of(bus).map(|i| self.vm[i])
    }
}

/// Errors of the power flow.
#[derive(Debug, Error)]
pub enum PowerFlowError {
    /// The iteration did not reach the tolerance.
    #[error(
        "power flow did not converge after {iterations} iterations: largest mismatch {mismatch_pu:.3e} pu"
    )]
    NotConverged {
        /// Iterations taken.
        iterations: usize,
        /// Largest |ΔP|, |ΔQ| at the last iterate (pu).
        mismatch_pu: f64,
    },
    /// The Jacobian could not be factorised.
    #[error("power flow: singular Jacobian at iteration {iteration}")]
    SingularJacobian {
        /// Iteration at which it happened.
        iteration: usize,
    },
    /// An extra demand names a bus that is not in the case.
    #[error("power flow: extra demand at unknown bus {bus}")]
    UnknownBus {
        /// The bus number.
        bus: u32,
    },
    /// An extra demand is not a finite number.
    #[error("power flow: extra demand at bus {bus} is not finite")]
    NonFiniteDemand {
        /// The bus number.
        bus: u32,
    },
    /// The iterate became NaN or infinite (divergence).
    #[error("power flow diverged (non-finite voltages) at iteration {iteration}")]
    Diverged {
        /// Iteration at which it happened.
        iteration: usize,
    },
    /// The case itself is invalid.
    #[error(transparent)]
    Case(#[from] CaseError),
}

impl Case {
    /// The demand of the terminal motors (docs/model.md §D3) as extra bus demands: `p_mw` each,
    /// Q = 0 at this stage (at a PV bus the motor's Q changes only its generator's Q; the plant adds
    /// the motor's Q and compensating shunt later).
    pub fn terminal_motor_demands(&self) -> Vec<BusDemand> {
        self.motors
            .terminal
            .iter()
            .map(|t| BusDemand {
                bus: t.bus,
                p_mw: t.p_mw,
                q_mvar: 0.0,
            })
            .collect()
    }
}

/// The four admittances `(Yff, Yft, Ytf, Ytt)` of a branch (MATPOWER convention).
pub fn branch_admittances(r: f64, x: f64, b: f64, ratio: f64, angle_deg: f64) -> [Complex64; 4] {
    let ys = Complex64::new(1.0, 0.0) / Complex64::new(r, x);
    let tap_mag = if ratio == 0.0 { 1.0 } else { ratio };
    let tap = math::polar(tap_mag, angle_deg.to_radians());
    let ytt = ys + Complex64::new(0.0, b / 2.0);
    [ytt / (tap_mag * tap_mag), -ys / tap.conj(), -ys / tap, ytt]
}

/// Bus admittance matrix (pu) in the order of `case.buses`; out-of-service branches are left out.
/// Branches at unknown buses are skipped: validate the case first ([`super::case::load_case`] does).
pub fn ybus(case: &Case) -> DMatrix<Complex64> {
    let n = case.buses.len();
    let index = case.bus_index();
    let mut y = DMatrix::from_element(n, n, Complex64::new(0.0, 0.0));
    for br in case.branches.iter().filter(|b| b.in_service()) {
        let (Some(&f), Some(&t)) = (index.get(&br.from), index.get(&br.to)) else {
            continue;
        };
        let [yff, yft, ytf, ytt] = branch_admittances(br.r, br.x, br.b, br.ratio, br.angle_deg);
        y[(f, f)] += yff;
        y[(f, t)] += yft;
        y[(t, f)] += ytf;
        y[(t, t)] += ytt;
    }
    for (k, bus) in case.buses.iter().enumerate() {
        y[(k, k)] += Complex64::new(bus.gs_mw, bus.bs_mvar) / case.base_mva;
    }
    y
}

/// Solve the case's own operating point: listed loads plus its terminal motors, default options.
pub fn solve_case(case: &Case) -> Result<PowerFlowSolution, PowerFlowError> {
    solve(
        case,
        &case.terminal_motor_demands(),
        &PowerFlowOptions::default(),
    )
}

/// Solve the power flow with the listed loads plus `extra` constant demands.
pub fn solve(
    case: &Case,
    extra: &[BusDemand],
    options: &PowerFlowOptions,
) -> Result<PowerFlowSolution, PowerFlowError> {
    case.validate()?;
    let problem = Problem::new(case, extra)?;
    let y = ybus(case);
    let (v, iterations, mismatch_pu) = newton(&problem, &y, options)?;
    Ok(problem.solution(case, &y, &v, iterations, mismatch_pu))
}

/// [`solve`] for a network without machine data (an imported PSS/E or MATPOWER case): the case is
/// checked by [`Case::validate_network`] instead of [`Case::validate`]; everything else is the same.
pub fn solve_network(
    case: &Case,
    extra: &[BusDemand],
    options: &PowerFlowOptions,
) -> Result<PowerFlowSolution, PowerFlowError> {
    case.validate_network()?;
    let problem = Problem::new(case, extra)?;
    let y = ybus(case);
    let (v, iterations, mismatch_pu) = newton(&problem, &y, options)?;
    Ok(problem.solution(case, &y, &v, iterations, mismatch_pu))
}

/// The data of one solve, in per unit and bus order.
struct Problem {
    /// Scheduled injection (generation − load) (pu); only P at PV and P, Q at PQ buses are used.
    s_scheduled: Vec<Complex64>,
    /// Load (listed + extra) (pu).
    load: Vec<Complex64>,
    /// Initial voltages (pu).
    v_start_mag: Vec<f64>,
    v_start_ang: Vec<f64>,
    /// Positions of PV ∪ PQ buses, then of PQ buses.
    pvpq: Vec<usize>,
    pq: Vec<usize>,
    /// Bus position of each generator (None when out of service).
    gen_pos: Vec<Option<usize>>,
}

impl Problem {
    fn new(case: &Case, extra: &[BusDemand]) -> Result<Self, PowerFlowError> {
        let index = case.bus_index();
        let base = case.base_mva;
        let mut load: Vec<Complex64> = case
            .buses
            .iter()
            .map(|b| Complex64::new(b.pd_mw, b.qd_mvar) / base)
            .collect();
        for d in extra {
            if !(d.p_mw.is_finite() && d.q_mvar.is_finite()) {
                return Err(PowerFlowError::NonFiniteDemand { bus: d.bus });
            }
            let &k = index
                .get(&d.bus)
                .ok_or(PowerFlowError::UnknownBus { bus: d.bus })?;
            load[k] += Complex64::new(d.p_mw, d.q_mvar) / base;
        }
        let mut s_scheduled: Vec<Complex64> = load.iter().map(|l| -l).collect();
        let mut v_start_mag: Vec<f64> = case.buses.iter().map(|b| b.vm).collect();
        let v_start_ang: Vec<f64> = case.buses.iter().map(|b| b.va_deg.to_radians()).collect();
        let mut gen_pos = Vec::with_capacity(case.generators.len());
        for g in &case.generators {
            let pos = index.get(&g.bus).copied().filter(|_| g.in_service());
            if let Some(k) = pos {
                s_scheduled[k] += Complex64::new(g.pg_mw, g.qg_mvar) / base;
                if case.buses[k].bus_type != BusType::PQ {
                    v_start_mag[k] = g.vg;
                }
            }
            gen_pos.push(pos);
        }
        let of_type = |types: &[BusType]| -> Vec<usize> {
            (0..case.buses.len())
                .filter(|&k| types.contains(&case.buses[k].bus_type))
                .collect()
        };
        Ok(Self {
            s_scheduled,
            load,
            v_start_mag,
            v_start_ang,
            pvpq: of_type(&[BusType::PV, BusType::PQ]),
            pq: of_type(&[BusType::PQ]),
            gen_pos,
        })
    }

    /// The per-unit operating point, generator outputs in MW/Mvar.
    fn solution(
        &self,
        case: &Case,
        y: &DMatrix<Complex64>,
        v: &DVector<Complex64>,
        iterations: usize,
        mismatch_pu: f64,
    ) -> PowerFlowSolution {
        let base = case.base_mva;
        let s = injections(y, v);
        let mut gen_p_mw = vec![0.0; case.generators.len()];
        let mut gen_q_mvar = vec![0.0; case.generators.len()];
        for (k, s_k) in s.iter().enumerate() {
            let at_bus: Vec<usize> = (0..self.gen_pos.len())
                .filter(|&g| self.gen_pos[g] == Some(k))
                .collect();
            if at_bus.is_empty() {
                continue;
            }
            let gen_total = (s_k + self.load[k]) * base;
            let count = at_bus.len() as f64;
            for &g in &at_bus {
                // P: the schedule, except at the swing bus, which takes the balance.
                gen_p_mw[g] = if case.buses[k].bus_type == BusType::REF {
                    gen_total.re / count
                } else {
                    case.generators[g].pg_mw
                };
                gen_q_mvar[g] = if case.buses[k].bus_type == BusType::PQ {
                    case.generators[g].qg_mvar
                } else {
                    gen_total.im / count
                };
            }
        }
        PowerFlowSolution {
            bus: case.buses.iter().map(|b| b.bus).collect(),
            vm: v.iter().map(math::abs).collect(),
            va_rad: v.iter().map(math::arg).collect(),
            p_mw: s.iter().map(|c| c.re * base).collect(),
            q_mvar: s.iter().map(|c| c.im * base).collect(),
            load_p_mw: self.load.iter().map(|c| c.re * base).collect(),
            load_q_mvar: self.load.iter().map(|c| c.im * base).collect(),
            gen_p_mw,
            gen_q_mvar,
            iterations,
            mismatch_pu,
            base_mva: base,
        }
    }

    /// Mismatch vector `[ΔP(pvpq); ΔQ(pq)]` and its largest magnitude.
    fn mismatch(&self, y: &DMatrix<Complex64>, v: &DVector<Complex64>) -> (DVector<f64>, f64) {
        let s = injections(y, v);
        let (npvpq, npq) = (self.pvpq.len(), self.pq.len());
        let mut f = DVector::zeros(npvpq + npq);
        for (r, &k) in self.pvpq.iter().enumerate() {
            f[r] = s[k].re - self.s_scheduled[k].re;
        }
        for (r, &k) in self.pq.iter().enumerate() {
            f[npvpq + r] = s[k].im - self.s_scheduled[k].im;
        }
        let norm = f.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        (f, norm)
    }

    /// Polar Jacobian `[[∂P/∂Va, ∂P/∂Vm], [∂Q/∂Va, ∂Q/∂Vm]]` over (pvpq, pq).
    fn jacobian(&self, y: &DMatrix<Complex64>, v: &DVector<Complex64>) -> DMatrix<f64> {
        let i_bus = y * v;
        let j = Complex64::new(0.0, 1.0);
        let vn: Vec<Complex64> = v.iter().map(|c| c / math::abs(c)).collect();
        let ds_dva = |r: usize, c: usize| -> Complex64 {
            let diag = if r == c {
                i_bus[r]
            } else {
                Complex64::new(0.0, 0.0)
            };
            j * v[r] * (diag - y[(r, c)] * v[c]).conj()
        };
        let ds_dvm = |r: usize, c: usize| -> Complex64 {
            let diag = if r == c {
                i_bus[r].conj() * vn[r]
            } else {
                Complex64::new(0.0, 0.0)
            };
            v[r] * (y[(r, c)] * vn[c]).conj() + diag
        };
        let (npvpq, npq) = (self.pvpq.len(), self.pq.len());
        let mut jac = DMatrix::zeros(npvpq + npq, npvpq + npq);
        for (r, &br) in self.pvpq.iter().enumerate() {
            for (c, &bc) in self.pvpq.iter().enumerate() {
                jac[(r, c)] = ds_dva(br, bc).re;
            }
            for (c, &bc) in self.pq.iter().enumerate() {
                jac[(r, npvpq + c)] = ds_dvm(br, bc).re;
            }
        }
        for (r, &br) in self.pq.iter().enumerate() {
            for (c, &bc) in self.pvpq.iter().enumerate() {
                jac[(npvpq + r, c)] = ds_dva(br, bc).im;
            }
            for (c, &bc) in self.pq.iter().enumerate() {
                jac[(npvpq + r, npvpq + c)] = ds_dvm(br, bc).im;
            }
        }
        jac
    }
}

/// Complex power injections `S = V·conj(Ybus·V)` (pu).
pub fn injections(y: &DMatrix<Complex64>, v: &DVector<Complex64>) -> Vec<Complex64> {
    let i_bus = y * v;
    v.iter()
        .zip(i_bus.iter())
        .map(|(v, i)| v * i.conj())
        .collect()
}

/// The Newton iteration; returns the voltages, the number of Jacobian solves and the final mismatch.
fn newton(
    p: &Problem,
    y: &DMatrix<Complex64>,
    options: &PowerFlowOptions,
) -> Result<(DVector<Complex64>, usize, f64), PowerFlowError> {
    let n = p.v_start_mag.len();
    let (mut vm, mut va) = if options.flat_start {
        // Flat start keeps the held magnitudes of PV and REF buses.
        let mut vm = vec![1.0; n];
        for k in (0..n).filter(|k| !p.pq.contains(k)) {
            vm[k] = p.v_start_mag[k];
        }
        (vm, vec![0.0; n])
    } else {
        (p.v_start_mag.clone(), p.v_start_ang.clone())
    };
    let compose = |vm: &[f64], va: &[f64]| -> DVector<Complex64> {
        DVector::from_iterator(n, vm.iter().zip(va).map(|(&m, &a)| math::polar(m, a)))
    };
    let mut v = compose(&vm, &va);
    let npvpq = p.pvpq.len();
    for iteration in 0..=options.max_iterations {
        let (f, norm) = p.mismatch(y, &v);
        if !norm.is_finite() {
            return Err(PowerFlowError::Diverged { iteration });
        }
        if norm < options.tolerance_pu {
            return Ok((v, iteration, norm));
        }
        if iteration == options.max_iterations {
            return Err(PowerFlowError::NotConverged {
                iterations: iteration,
                mismatch_pu: norm,
            });
        }
        let dx = p
            .jacobian(y, &v)
            .lu()
            .solve(&(-f))
            .ok_or(PowerFlowError::SingularJacobian { iteration })?;
        for (r, &k) in p.pvpq.iter().enumerate() {
            va[k] += dx[r];
        }
        for (r, &k) in p.pq.iter().enumerate() {
            vm[k] += dx[npvpq + r];
        }
        v = compose(&vm, &va);
    }
    // The loop returns at iteration == max_iterations at the latest.
    Err(PowerFlowError::NotConverged {
        iterations: options.max_iterations,
        mismatch_pu: f64::NAN,
    })
}

/// Serialisable summary of a solved power flow.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PowerFlowReport {
    /// Case name.
    pub case: String,
    /// One row per bus.
    pub buses: Vec<BusReport>,
    /// One row per generator.
    pub generators: Vec<GeneratorReport>,
    /// Total generation (MW).
    pub total_generation_mw: f64,
    /// Total load, listed plus extra demand (MW).
    pub total_load_mw: f64,
    /// Generation − load (MW).
    pub losses_mw: f64,
    /// Newton iterations.
    pub iterations: usize,
    /// Largest mismatch at the solution (pu).
    pub mismatch_pu: f64,
}

/// One bus of a [`PowerFlowReport`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BusReport {
    /// Bus number.
    pub bus: u32,
    /// Voltage magnitude (pu).
    pub vm: f64,
    /// Voltage angle (deg).
    pub va_deg: f64,
    /// Net active injection (MW).
    pub p_mw: f64,
    /// Net reactive injection (Mvar).
    pub q_mvar: f64,
}

/// One generator of a [`PowerFlowReport`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GeneratorReport {
    /// Generator number of the paper (G1..G10), from the machine data.
    pub generator: Option<u32>,
    /// Bus.
    pub bus: u32,
    /// Active output (MW).
    pub p_mw: f64,
    /// Reactive output (Mvar).
    pub q_mvar: f64,
}

impl PowerFlowReport {
    /// Summarise a solution of `case`.
    pub fn new(case: &Case, sol: &PowerFlowSolution) -> Self {
        let buses = (0..sol.bus.len())
            .map(|k| BusReport {
                bus: sol.bus[k],
                vm: sol.vm[k],
                va_deg: sol.va_rad[k].to_degrees(),
                p_mw: sol.p_mw[k],
                q_mvar: sol.q_mvar[k],
            })
            .collect();
        let generators = case
            .generators
            .iter()
            .enumerate()
            .map(|(g, unit)| GeneratorReport {
                generator: case.machine_at(unit.bus).map(|m| m.generator),
                bus: unit.bus,
                p_mw: sol.gen_p_mw[g],
                q_mvar: sol.gen_q_mvar[g],
            })
            .collect();
        Self {
            case: case.name.clone(),
            buses,
            generators,
            total_generation_mw: sol.total_generation_mw(),
            total_load_mw: sol.total_load_mw(),
            losses_mw: sol.losses_mw(),
            iterations: sol.iterations,
            mismatch_pu: sol.mismatch_pu,
        }
    }
}
