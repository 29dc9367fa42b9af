//! Time-domain simulation of an imported grid: RK4 at a fixed step, the network solved at every
//! evaluation, disturbances at their instants.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Dyn, LU};

use super::{Conventions, Grid, GridError};
use crate::numeric::math;
use crate::power::devices::slot::{MachineSignals, SlotDevice};
use crate::power::disturbance::{Clearing, Disturbance, FaultKind};
use crate::power::powerflow::Complex64;

/// A run: one row of outputs per instant.
#[derive(Debug, Clone, PartialEq)]
pub struct GridRun {
    /// Instants (s).
    pub time: Vec<f64>,
    /// Output names: per generator `G<bus>.delta` (rad), `.omega` (pu), `.Vt` (pu), `.Pe`, `.Qe`
    /// (pu, system base), `.Efd` (pu), `.Tm` (pu, machine base), `.Vs` (pu); then, when asked,
    /// every bus's `V<bus>` (pu).
    pub names: Vec<String>,
    /// One row per instant, in the order of `names`.
    pub rows: Vec<Vec<f64>>,
    /// Why the run ended before its stop time, if it did.
    pub ended_early: Option<String>,
}

impl GridRun {
    /// The column of an output.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let c = self.names.iter().position(|n| n == name)?;
        Some(self.rows.iter().map(|r| r[c]).collect())
    }
}

/// A network change at an instant.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Change {
    Shunt {
        id: usize,
        bus: usize,
        on: bool,
    },
    /// A fault node along `branch` at `fraction` from its from bus (its shunt with it).
    Split {
        id: usize,
        branch: usize,
        fraction: f64,
        on: bool,
    },
    Trip {
        branch: usize,
    },
    Load {
        bus: usize,
        factor: f64,
    },
}

struct Topology {
    shunts: Vec<(usize, usize, Complex64)>,
    /// (disturbance, branch, fraction) of each fault node along a line, in order: node n_bus + j.
    splits: Vec<(usize, usize, f64)>,
    tripped: Vec<usize>,
    load_scale: Vec<f64>,
}

impl Topology {
    /// The network as the case gives it, before any disturbance.
    fn initial(grid: &Grid) -> Self {
        Self {
            shunts: Vec::new(),
            splits: Vec::new(),
            tripped: Vec::new(),
            load_scale: vec![1.0; grid.bus_numbers.len()],
        }
    }

    /// Applies one scheduled change (`yf`: the fault admittance).
    fn apply(&mut self, change: Change, yf: Complex64) {
        match change {
            Change::Shunt { id, bus, on: true } => self.shunts.push((id, bus, yf)),
            Change::Shunt { id, on: false, .. } => self.shunts.retain(|s| s.0 != id),
            Change::Trip { branch } => self.tripped.push(branch),
            Change::Split {
                id,
                branch,
                fraction,
                on: true,
            } => self.splits.push((id, branch, fraction)),
            Change::Split { id, on: false, .. } => self.splits.retain(|s| s.0 != id),
            Change::Load { bus, factor } => self.load_scale[bus] *= factor,
        }
    }
}

fn schedule(grid: &Grid, disturbances: &[Disturbance]) -> Result<Vec<(f64, Change)>, GridError> {
    let bus = |index: usize, b: u32| {
        grid.bus_numbers
            .iter()
            .position(|&n| n == b)
            .ok_or(GridError::Disturbance {
                index,
                message: format!("bus {b} is not in the case"),
            })
    };
    let time = |index: usize, t: f64| {
        if t.is_finite() && t >= 0.0 {
            Ok(t)
        } else {
            Err(GridError::Disturbance {
                index,
                message: format!("instant {t} s: must be finite and ≥ 0"),
            })
        }
    };
    let yf = Complex64::new(1.0, 0.0) / grid.options.fault_impedance;
    let mut out = Vec::new();
    for (index, d) in disturbances.iter().enumerate() {
        match *d {
            Disturbance::BusFault {
                bus: b,
                fault,
                at,
                clear_at,
            } => {
                if fault != FaultKind::ThreePhase {
                    return Err(GridError::Disturbance {
                        index,
                        message: "an imported grid has no sequence networks: only 3-phase faults"
                            .into(),
                    });
                }
                let k = bus(index, b)?;
                let (t0, t1) = (time(index, at)?, time(index, clear_at)?);
                if t1 <= t0 {
                    return Err(GridError::Disturbance {
                        index,
                        message: format!("cleared at {t1} s, not after the fault at {t0} s"),
                    });
                }
                let _ = yf;
                out.push((
                    t0,
                    Change::Shunt {
                        id: index,
                        bus: k,
                        on: true,
                    },
                ));
                out.push((
                    t1,
                    Change::Shunt {
                        id: index,
                        bus: k,
                        on: false,
                    },
                ));
            }
            Disturbance::LineTrip { from, to, at } => {
                let t = time(index, at)?;
                let branch = grid
                    .case
                    .branches
                    .iter()
                    .position(|br| {
                        br.in_service()
                            && ((br.from == from && br.to == to)
                                || (br.from == to && br.to == from))
                    })
                    .ok_or(GridError::Disturbance {
                        index,
                        message: format!("no branch in service between buses {from} and {to}"),
                    })?;
                out.push((t, Change::Trip { branch }));
            }
            Disturbance::LoadStep {
                bus: b,
                fraction,
                at,
            } => {
                let k = bus(index, b)?;
                if !(fraction.is_finite() && fraction > -1.0) {
                    return Err(GridError::Disturbance {
                        index,
                        message: format!("load step {fraction}: must be finite and > −1"),
                    });
                }
                out.push((
                    time(index, at)?,
                    Change::Load {
                        bus: k,
                        factor: 1.0 + fraction,
                    },
                ));
            }
            Disturbance::LineFault {
                from,
                to,
                fraction,
                fault,
                at,
                clear_at,
                clearing,
            } => {
                if fault != FaultKind::ThreePhase {
                    return Err(GridError::Disturbance {
                        index,
                        message: "an imported grid has no sequence networks: only 3-phase faults"
                            .into(),
                    });
                }
                if !(fraction > 0.0 && fraction < 1.0) {
                    return Err(GridError::Disturbance {
                        index,
                        message: format!("fraction {fraction}: must be strictly between 0 and 1"),
                    });
                }
                let (t0, t1) = (time(index, at)?, time(index, clear_at)?);
                if t1 <= t0 {
                    return Err(GridError::Disturbance {
                        index,
                        message: format!("cleared at {t1} s, not after the fault at {t0} s"),
                    });
                }
                let branch = grid
                    .case
                    .branches
                    .iter()
                    .position(|br| {
                        br.in_service()
                            && ((br.from == from && br.to == to)
                                || (br.from == to && br.to == from))
                    })
                    .ok_or(GridError::Disturbance {
                        index,
                        message: format!("no branch in service between buses {from} and {to}"),
                    })?;
                if grid.case.branches[branch].is_transformer() {
                    return Err(GridError::Disturbance {
                        index,
                        message: format!("{from}-{to} is a transformer: fault a bus at one end"),
                    });
                }
                // Along the branch as the table has it.
                let f = if grid.case.branches[branch].from == from {
                    fraction
                } else {
                    1.0 - fraction
                };
                out.push((
                    t0,
                    Change::Split {
                        id: index,
                        branch,
                        fraction: f,
                        on: true,
                    },
                ));
                out.push((
                    t1,
                    Change::Split {
                        id: index,
                        branch,
                        fraction: f,
                        on: false,
                    },
                ));
                if clearing == Clearing::TripLine {
                    out.push((t1, Change::Trip { branch }));
                }
            }
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(out)
}

/// The network at one topology, reduced to the buses with a machine: the network is linear and
/// only the machines inject current, so the node voltages are V = Z·I with Z the columns of Y⁻¹
/// at those buses. Computed once per topology (a dense LU of Y, then one solve per source bus);
/// an evaluation is then an m×m product (m source buses) instead of a solve with Y, and the
/// whole n×m product only where every bus voltage is asked for (the outputs).
struct Evaluator {
    /// For each unit, the index of its bus among the source buses.
    unit_source: Vec<usize>,
    /// Every node's voltage per unit current injected at each source bus (n_nodes × m).
    z: DMatrix<Complex64>,
    /// The rows of `z` at the source buses (m × m).
    z_sources: DMatrix<Complex64>,
}

/// What one evaluation gives besides dx/dt.
struct Snapshot {
    v: Vec<Complex64>,
    per_unit: Vec<[f64; 8]>,
}

impl Evaluator {
    fn new(grid: &Grid, topo: &Topology, t: f64) -> Result<Self, GridError> {
        let n = grid.bus_numbers.len();
        let yf = Complex64::new(1.0, 0.0) / grid.options.fault_impedance;
        let mut shunts: Vec<(usize, Complex64)> =
            topo.shunts.iter().map(|&(_, k, y)| (k, y)).collect();
        shunts.extend((0..topo.splits.len()).map(|j| (n + j, yf)));
        let splits: Vec<(usize, f64)> = topo.splits.iter().map(|&(_, b, f)| (b, f)).collect();
        let y: DMatrix<Complex64> =
            grid.admittance(&shunts, &topo.tripped, &topo.load_scale, &splits);
        let n_nodes = y.nrows();
        let lu: LU<Complex64, Dyn, Dyn> = y.lu();
        if !lu.is_invertible() {
            return Err(GridError::Network { t });
        }
        let mut sources: Vec<usize> = Vec::new();
        let unit_source: Vec<usize> = grid
            .units
            .iter()
            .map(|u| match sources.iter().position(|&b| b == u.bus_index) {
                Some(k) => k,
                None => {
                    sources.push(u.bus_index);
                    sources.len() - 1
                }
            })
            .collect();
        let m = sources.len();
        let mut unit_columns = DMatrix::from_element(n_nodes, m, Complex64::new(0.0, 0.0));
        for (k, &b) in sources.iter().enumerate() {
            unit_columns[(b, k)] = Complex64::new(1.0, 0.0);
        }
        let z = lu.solve(&unit_columns).ok_or(GridError::Network { t })?;
        if z.iter().any(|c| !(c.re.is_finite() && c.im.is_finite())) {
            return Err(GridError::Network { t });
        }
        let z_sources = DMatrix::from_fn(m, m, |r, c| z[(sources[r], c)]);
        Ok(Self {
            unit_source,
            z,
            z_sources,
        })
    }

    fn eval(
        &self,
        g: &Grid,
        x: &[f64],
        dx: &mut [f64],
        inputs: &[UnitInputs],
        snap: Option<&mut Snapshot>,
    ) -> Result<(), ()> {
        let mut inj = DVector::from_element(self.z_sources.ncols(), Complex64::new(0.0, 0.0));
        let mut sources = Vec::with_capacity(g.units.len());
        for (u, &k) in g.units.iter().zip(&self.unit_source) {
            let xm = &x[u.offsets[0]..u.offsets[0] + u.counts[0]];
            let e = u.machine.source_voltage(xm);
            let ys = Complex64::new(u.sn_over_sb, 0.0) / u.machine.source_impedance();
            inj[k] += e * ys;
            sources.push(e);
        }
        let v = &self.z_sources * &inj;
        if v.iter().any(|c| !(c.re.is_finite() && c.im.is_finite())) {
            return Err(());
        }
        let mut rows = Vec::new();
        for (n, (u, e)) in g.units.iter().zip(&sources).enumerate() {
            let input = inputs.get(n).copied().unwrap_or_default();
            let vk = v[self.unit_source[n]];
            let z = u.machine.source_impedance();
            let i = (e - vk) / z; // machine base
            let xm = &x[u.offsets[0]..u.offsets[0] + u.counts[0]];
            let mut s = MachineSignals {
                omega: xm[1],
                pe: (vk * i.conj()).re,
                tm: u.tm0,
                vt: math::abs(vk),
                v: vk,
                i,
                xadifd: u.machine.xadifd(xm, i),
                vs: 0.0,
                bus_frequency_deviation: 0.0,
            };
            let sl = |slot: usize| u.offsets[slot]..u.offsets[slot] + u.counts[slot];
            let tm = match &u.governor {
                Some(gv) => {
                    let pm = gv.output(&x[sl(3)], &s);
                    match g.options.conventions {
                        Conventions::Psse => pm / s.omega,
                        Conventions::Andes => pm,
                    }
                }
                None => u.tm0,
            };
            s.tm = tm;
            let vs = input.vs
                + match &u.stabiliser {
                    Some(ps) => ps.output(&x[sl(2)], &s),
                    None => 0.0,
                };
            s.vs = vs;
            let efd = input.d_efd
                + match &u.exciter {
                    Some(ex) => ex.output(&x[sl(1)], &s),
                    None => u.efd0,
                };
            if let Some(gv) = &u.governor {
                gv.derivatives(&x[sl(3)], &s, &mut dx[sl(3)]);
            }
            if let Some(ps) = &u.stabiliser {
                ps.derivatives(&x[sl(2)], &s, &mut dx[sl(2)]);
            }
            if let Some(ex) = &u.exciter {
                ex.derivatives(&x[sl(1)], &s, &mut dx[sl(1)]);
            }
            u.machine.derivatives(xm, i, efd, tm, &mut dx[sl(0)]);
            if snap.is_some() {
                let s_sys = vk * i.conj() * u.sn_over_sb;
                rows.push([xm[0], xm[1], s.vt, s_sys.re, s_sys.im, efd, tm, vs]);
            }
        }
        if let Some(sn) = snap {
            let all = &self.z * &inj;
            sn.v = all.iter().take(g.bus_numbers.len()).copied().collect();
            sn.per_unit = rows;
        }
        Ok(())
    }
}

/// External signals a host adds at each generator (an FMU's inputs), held over a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct UnitInputs {
    /// Added to the stabiliser's output at the exciter's summing junction (pu).
    pub vs: f64,
    /// Added to the exciter's output Efd (pu).
    pub d_efd: f64,
}

/// The grid a [`GridStepper`] integrates: borrowed (as [`simulate`] does) or shared (an owner
/// that keeps the stepper beside its grid, as the plant FMU of an imported case does).
#[derive(Debug, Clone)]
pub enum GridRef<'a> {
    /// Borrowed for the stepper's lifetime.
    Borrowed(&'a Grid),
    /// Shared ownership.
    Shared(Arc<Grid>),
}

impl std::ops::Deref for GridRef<'_> {
    type Target = Grid;
    fn deref(&self) -> &Grid {
        match self {
            Self::Borrowed(g) => g,
            Self::Shared(g) => g,
        }
    }
}

impl<'a> From<&'a Grid> for GridRef<'a> {
    fn from(g: &'a Grid) -> Self {
        Self::Borrowed(g)
    }
}

impl From<Arc<Grid>> for GridRef<'static> {
    fn from(g: Arc<Grid>) -> Self {
        Self::Shared(g)
    }
}

/// A grid being integrated: the state, the instant, the network in force and the disturbances
/// still to come. [`simulate`] drives one to a stop time; the plant FMU of an imported case
/// drives one step by step (a `GridStepper<'static>` over an `Arc<Grid>`).
pub struct GridStepper<'a> {
    grid: GridRef<'a>,
    events: Vec<(f64, Change)>,
    next_event: usize,
    topo: Topology,
    ev: Evaluator,
    x: Vec<f64>,
    t: f64,
    ended: Option<String>,
    k: [Vec<f64>; 5],
}

/// The stepper's state between steps (an FMU state), restorable with [`GridStepper::restore`].
#[derive(Debug, Clone, PartialEq)]
pub struct StepperState {
    /// Instant (s).
    pub t: f64,
    /// States.
    pub x: Vec<f64>,
    /// Disturbance actions already applied.
    pub next_event: usize,
}

impl<'a> GridStepper<'a> {
    /// A stepper at t = 0 at the grid's initial state, with the disturbances' actions at t = 0
    /// applied.
    pub fn new(
        grid: impl Into<GridRef<'a>>,
        disturbances: &[Disturbance],
    ) -> Result<Self, GridError> {
        let grid: GridRef<'a> = grid.into();
        let events = schedule(&grid, disturbances)?;
        let topo = Topology::initial(&grid);
        let ev = Evaluator::new(&grid, &topo, 0.0)?;
        let n = grid.x0.len();
        let x = grid.x0.clone();
        let mut s = Self {
            grid,
            events,
            next_event: 0,
            topo,
            ev,
            x,
            t: 0.0,
            ended: None,
            k: std::array::from_fn(|_| vec![0.0; n]),
        };
        s.apply_events_up_to(0.0)?;
        Ok(s)
    }

    /// The grid integrated.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The current instant (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The current states.
    pub fn states(&self) -> &[f64] {
        &self.x
    }

    /// Why the run cannot go on (loss of synchronism, states no longer finite), if so.
    pub fn ended(&self) -> Option<&str> {
        self.ended.as_deref()
    }

    /// The output names (see [`GridRun::names`]).
    pub fn output_names(&self, bus_voltages: bool) -> Vec<String> {
        let mut names = Vec::new();
        for u in &self.grid.units {
            for q in ["delta", "omega", "Vt", "Pe", "Qe", "Efd", "Tm", "Vs"] {
                names.push(format!("{}.{q}", u.name));
            }
        }
        if bus_voltages {
            for b in &self.grid.bus_numbers {
                names.push(format!("V{b}"));
            }
        }
        names
    }

    /// The outputs at the current instant, in the order of [`GridStepper::output_names`].
    pub fn outputs(
        &mut self,
        inputs: &[UnitInputs],
        bus_voltages: bool,
    ) -> Result<Vec<f64>, GridError> {
        let mut snap = Snapshot {
            v: Vec::new(),
            per_unit: Vec::new(),
        };
        let mut scratch = std::mem::take(&mut self.k[4]);
        let r = self
            .ev
            .eval(&self.grid, &self.x, &mut scratch, inputs, Some(&mut snap));
        self.k[4] = scratch;
        r.map_err(|_| GridError::Network { t: self.t })?;
        let mut row: Vec<f64> = snap
            .per_unit
            .iter()
            .flat_map(|r| r.iter().copied())
            .collect();
        if bus_voltages {
            row.extend(snap.v.iter().map(math::abs));
        }
        Ok(row)
    }

    fn apply_events_up_to(&mut self, t: f64) -> Result<bool, GridError> {
        let eps = 1e-9 * self.grid.options.step_s;
        let yf = Complex64::new(1.0, 0.0) / self.grid.options.fault_impedance;
        let mut changed = false;
        while self.next_event < self.events.len() && self.events[self.next_event].0 <= t + eps {
            self.topo.apply(self.events[self.next_event].1, yf);
            self.next_event += 1;
            changed = true;
        }
        if changed {
            self.ev = Evaluator::new(&self.grid, &self.topo, t)?;
        }
        Ok(changed)
    }

    fn rebuild_topology(&mut self) -> Result<(), GridError> {
        self.topo = Topology::initial(&self.grid);
        let upto = self.next_event;
        self.next_event = 0;
        let yf = Complex64::new(1.0, 0.0) / self.grid.options.fault_impedance;
        while self.next_event < upto {
            self.topo.apply(self.events[self.next_event].1, yf);
            self.next_event += 1;
        }
        self.ev = Evaluator::new(&self.grid, &self.topo, self.t)?;
        Ok(())
    }

    /// The state between steps.
    pub fn save(&self) -> StepperState {
        StepperState {
            t: self.t,
            x: self.x.clone(),
            next_event: self.next_event,
        }
    }

    /// Back to a saved state.
    pub fn restore(&mut self, s: &StepperState) -> Result<(), GridError> {
        if s.x.len() != self.x.len() || s.next_event > self.events.len() || !s.t.is_finite() {
            return Err(GridError::Option("a state of another grid".into()));
        }
        self.t = s.t;
        self.x.clone_from(&s.x);
        self.next_event = s.next_event;
        self.ended = None;
        self.rebuild_topology()
    }

    /// One integrator step of at most the grid's step, shortened to land on `limit` and on the
    /// next disturbance; the disturbances at the new instant are applied. Returns whether the
    /// network changed.
    pub fn step(&mut self, limit: f64, inputs: &[UnitInputs]) -> Result<bool, GridError> {
        let h0 = self.grid.options.step_s;
        let eps = 1e-9 * h0;
        let t = self.t;
        let mut target = (t + h0).min(limit);
        if self.next_event < self.events.len() && self.events[self.next_event].0 < target - eps {
            target = self.events[self.next_event].0;
        }
        let h = target - t;
        if h <= 0.0 {
            return Ok(false);
        }
        let n = self.x.len();
        let [k1, k2, k3, k4, tmp] = &mut self.k;
        let fail = |_| GridError::Network { t };
        let x = &mut self.x;
        let g: &Grid = &self.grid;
        self.ev.eval(g, x, k1, inputs, None).map_err(fail)?;
        for j in 0..n {
            tmp[j] = x[j] + 0.5 * h * k1[j];
        }
        self.ev.eval(g, tmp, k2, inputs, None).map_err(fail)?;
        for j in 0..n {
            tmp[j] = x[j] + 0.5 * h * k2[j];
        }
        self.ev.eval(g, tmp, k3, inputs, None).map_err(fail)?;
        for j in 0..n {
            tmp[j] = x[j] + h * k3[j];
        }
        self.ev.eval(g, tmp, k4, inputs, None).map_err(fail)?;
        for j in 0..n {
            x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        for u in &self.grid.units {
            let sl = |slot: usize| u.offsets[slot]..u.offsets[slot] + u.counts[slot];
            if let Some(d) = &u.exciter {
                d.enforce_limits(&mut x[sl(1)]);
            }
            if let Some(d) = &u.stabiliser {
                d.enforce_limits(&mut x[sl(2)]);
            }
            if let Some(d) = &u.governor {
                d.enforce_limits(&mut x[sl(3)]);
            }
        }
        self.t = if (target - limit).abs() <= eps {
            limit
        } else {
            target
        };
        let changed = self.apply_events_up_to(self.t)?;
        if self.x.iter().any(|v| !v.is_finite()) {
            self.ended = Some(format!(
                "the states are no longer finite at t = {:.4} s",
                self.t
            ));
        } else if self.grid.units.len() > 1 {
            let (lo, hi) = self
                .grid
                .units
                .iter()
                .map(|u| self.x[u.offsets[0]])
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), d| {
                    (a.min(d), b.max(d))
                });
            if hi - lo > self.grid.options.angle_limit_rad {
                self.ended = Some(format!(
                    "loss of synchronism at t = {:.4} s: rotor angles {:.1}° apart (limit {:.1}°)",
                    self.t,
                    (hi - lo).to_degrees(),
                    self.grid.options.angle_limit_rad.to_degrees()
                ));
            }
        }
        Ok(changed)
    }
}

/// Runs the grid from its initial state to `stop_s` through `disturbances`, recording every
/// `record_every` integrator steps (1: every step), at every disturbance and at the end, and,
/// with `bus_voltages`, every bus's |V|.
pub fn simulate(
    grid: &Grid,
    disturbances: &[Disturbance],
    stop_s: f64,
    record_every: usize,
    bus_voltages: bool,
) -> Result<GridRun, GridError> {
    if !(stop_s > 0.0 && stop_s.is_finite()) {
        return Err(GridError::Option(format!(
            "the stop time must be positive, not {stop_s}"
        )));
    }
    let record_every = record_every.max(1);
    let inputs = vec![UnitInputs::default(); grid.units.len()];
    let mut st = GridStepper::new(grid, disturbances)?;
    let mut run = GridRun {
        time: vec![0.0],
        names: st.output_names(bus_voltages),
        rows: vec![st.outputs(&inputs, bus_voltages)?],
        ended_early: None,
    };
    let eps = 1e-9 * grid.options.step_s;
    let mut steps = 0usize;
    while st.time() < stop_s - eps {
        let changed = st.step(stop_s, &inputs)?;
        steps += 1;
        let t = st.time();
        if changed || steps % record_every == 0 || t >= stop_s - eps || st.ended().is_some() {
            run.time.push(t);
            run.rows.push(st.outputs(&inputs, bus_voltages)?);
        }
        if let Some(reason) = st.ended() {
            run.ended_early = Some(reason.to_string());
            break;
        }
    }
    Ok(run)
}

/// The states of the grid's controllers that sit at one of their non-windup limits at the
/// initial operating point (within `eps`·max(1, |x|), the perturbation of [`state_matrix`]):
/// their indices in the state vector, each with the direction that leaves the limit (+1 at a
/// lower limit, −1 at an upper one).
pub fn states_at_limits(grid: &Grid, eps: f64) -> Vec<(usize, f64)> {
    let mut out = Vec::new();
    for u in &grid.units {
        let devices: [(usize, Option<&dyn SlotDevice>); 3] = [
            (1, u.exciter.as_ref().map(|d| d as &dyn SlotDevice)),
            (2, u.stabiliser.as_ref().map(|d| d as &dyn SlotDevice)),
            (3, u.governor.as_ref().map(|d| d as &dyn SlotDevice)),
        ];
        for (slot, d) in devices {
            let Some(d) = d else { continue };
            let range = u.offsets[slot]..u.offsets[slot] + u.counts[slot];
            let x0 = &grid.x0[range.clone()];
            for k in 0..x0.len() {
                let h = eps * x0[k].abs().max(1.0);
                let held = |dx: f64| {
                    let mut x = x0.to_vec();
                    x[k] += dx;
                    d.enforce_limits(&mut x);
                    x[k] != x0[k] + dx
                };
                match (held(-h), held(h)) {
                    (true, false) => out.push((range.start + k, 1.0)),
                    (false, true) => out.push((range.start + k, -1.0)),
                    _ => {}
                }
            }
        }
    }
    out
}

/// The grid's state matrix at its initial operating point (the power flow's), A = ∂f/∂x with the
/// network solved at each evaluation as the integrator sees it: central differences, state j
/// moved by ±`eps`·max(1, |x_j|). At a controller state sitting at one of its non-windup limits
/// ([`states_at_limits`]) the equations have a kink (held on one side, free on the other), which
/// a central difference would average: the limit counts as inactive at the operating point, as
/// ANDES's eigenvalue analysis has it (docs/cases.md, "Modes against ANDES"). So that state's
/// column is the one-sided difference towards the inside of the limits, and in its row each
/// entry whose two one-sided differences differ by more than 10⁻³ relative takes the larger in
/// magnitude (the held side's is zero).
pub fn state_matrix(grid: &Grid, eps: f64) -> Result<DMatrix<f64>, GridError> {
    if !(eps.is_finite() && eps > 0.0) {
        return Err(GridError::Option(format!(
            "the relative perturbation must be positive, not {eps}"
        )));
    }
    let topo = Topology::initial(grid);
    let ev = Evaluator::new(grid, &topo, 0.0)?;
    let inputs = vec![UnitInputs::default(); grid.units.len()];
    let n = grid.x0.len();
    let mut a = DMatrix::zeros(n, n);
    let mut x = grid.x0.clone();
    let (mut fp, mut fm, mut f0) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let fail = |_| GridError::Network { t: 0.0 };
    ev.eval(grid, &x, &mut f0, &inputs, None).map_err(fail)?;
    let at_limits = states_at_limits(grid, eps);
    for j in 0..n {
        let h = eps * grid.x0[j].abs().max(1.0);
        x[j] = grid.x0[j] + h;
        ev.eval(grid, &x, &mut fp, &inputs, None).map_err(fail)?;
        x[j] = grid.x0[j] - h;
        ev.eval(grid, &x, &mut fm, &inputs, None).map_err(fail)?;
        x[j] = grid.x0[j];
        match at_limits.iter().find(|&&(k, _)| k == j) {
            Some(&(_, side)) if side > 0.0 => {
                for i in 0..n {
                    a[(i, j)] = (fp[i] - f0[i]) / h;
                }
                continue;
            }
            Some(_) => {
                for i in 0..n {
                    a[(i, j)] = (f0[i] - fm[i]) / h;
                }
                continue;
            }
            None => {}
        }
        for i in 0..n {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
        for &(i, _) in &at_limits {
            let (up, down) = ((fp[i] - f0[i]) / h, (f0[i] - fm[i]) / h);
            if (up - down).abs() > 1e-3 * up.abs().max(down.abs()) {
                a[(i, j)] = if up.abs() > down.abs() { up } else { down };
            }
        }
    }
    Ok(a)
}
