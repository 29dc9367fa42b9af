//! Time-domain simulation of an imported grid: RK4 at a fixed step, the network solved at every
//! evaluation, disturbances at their instants.

use nalgebra::{DMatrix, DVector, Dyn, LU};

use super::{Conventions, Grid, GridError};
use crate::numeric::math;
use crate::power::devices::slot::{MachineSignals, SlotDevice};
use crate::power::disturbance::{Disturbance, FaultKind};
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
    Shunt { id: usize, bus: usize, on: bool },
    Trip { branch: usize },
    Load { bus: usize, factor: f64 },
}

struct Topology {
    shunts: Vec<(usize, usize, Complex64)>,
    tripped: Vec<usize>,
    load_scale: Vec<f64>,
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
            Disturbance::LineFault { .. } => {
                return Err(GridError::Disturbance {
                    index,
                    message: "faults along a line are not yet run on imported grids: use a bus \
                              fault at one end and a line trip"
                        .into(),
                });
            }
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(out)
}

struct Evaluator<'a> {
    grid: &'a Grid,
    lu: LU<Complex64, Dyn, Dyn>,
    n_bus: usize,
}

/// What one evaluation gives besides dx/dt.
struct Snapshot {
    v: Vec<Complex64>,
    per_unit: Vec<[f64; 8]>,
}

impl<'a> Evaluator<'a> {
    fn new(grid: &'a Grid, topo: &Topology, t: f64) -> Result<Self, GridError> {
        let shunts: Vec<(usize, Complex64)> = topo.shunts.iter().map(|&(_, k, y)| (k, y)).collect();
        let y: DMatrix<Complex64> = grid.admittance(&shunts, &topo.tripped, &topo.load_scale);
        let n_bus = y.nrows();
        let lu = y.lu();
        if !lu.is_invertible() {
            return Err(GridError::Network { t });
        }
        Ok(Self { grid, lu, n_bus })
    }

    fn eval(&self, x: &[f64], dx: &mut [f64], snap: Option<&mut Snapshot>) -> Result<(), ()> {
        let g = self.grid;
        let mut inj = DVector::from_element(self.n_bus, Complex64::new(0.0, 0.0));
        let mut sources = Vec::with_capacity(g.units.len());
        for u in &g.units {
            let xm = &x[u.offsets[0]..u.offsets[0] + u.counts[0]];
            let e = u.machine.source_voltage(xm);
            let ys = Complex64::new(u.sn_over_sb, 0.0) / u.machine.source_impedance();
            inj[u.bus_index] += e * ys;
            sources.push(e);
        }
        let v = self.lu.solve(&inj).ok_or(())?;
        if v.iter().any(|c| !(c.re.is_finite() && c.im.is_finite())) {
            return Err(());
        }
        let mut rows = Vec::new();
        for (u, e) in g.units.iter().zip(&sources) {
            let vk = v[u.bus_index];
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
            let vs = match &u.stabiliser {
                Some(ps) => ps.output(&x[sl(2)], &s),
                None => 0.0,
            };
            s.vs = vs;
            let efd = match &u.exciter {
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
            sn.v = v.iter().copied().collect();
            sn.per_unit = rows;
        }
        Ok(())
    }
}

/// Runs the grid from its initial state to `stop_s` through `disturbances`, recording every
/// `record_every` integrator steps (1: every step) and, with `bus_voltages`, every bus's |V|.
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
    let events = schedule(grid, disturbances)?;
    let yf = Complex64::new(1.0, 0.0) / grid.options.fault_impedance;
    let n_bus = grid.bus_numbers.len();
    let mut topo = Topology {
        shunts: Vec::new(),
        tripped: Vec::new(),
        load_scale: vec![1.0; n_bus],
    };
    let mut names = Vec::new();
    for u in &grid.units {
        for q in ["delta", "omega", "Vt", "Pe", "Qe", "Efd", "Tm", "Vs"] {
            names.push(format!("{}.{q}", u.name));
        }
    }
    if bus_voltages {
        for b in &grid.bus_numbers {
            names.push(format!("V{b}"));
        }
    }
    let mut run = GridRun {
        time: Vec::new(),
        names,
        rows: Vec::new(),
        ended_early: None,
    };
    let n = grid.x0.len();
    let mut x = grid.x0.clone();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut tmp = vec![0.0; n];
    let mut t = 0.0f64;
    let mut next_event = 0usize;
    let apply = |topo: &mut Topology, ch: Change| match ch {
        Change::Shunt { id, bus, on: true } => topo.shunts.push((id, bus, yf)),
        Change::Shunt { id, on: false, .. } => topo.shunts.retain(|s| s.0 != id),
        Change::Trip { branch } => topo.tripped.push(branch),
        Change::Load { bus, factor } => topo.load_scale[bus] *= factor,
    };
    while next_event < events.len() && events[next_event].0 <= 0.0 {
        apply(&mut topo, events[next_event].1);
        next_event += 1;
    }
    let mut ev = Evaluator::new(grid, &topo, t)?;
    let record = |ev: &Evaluator,
                  x: &[f64],
                  t: f64,
                  run: &mut GridRun,
                  scratch: &mut [f64]|
     -> Result<(), GridError> {
        let mut snap = Snapshot {
            v: Vec::new(),
            per_unit: Vec::new(),
        };
        ev.eval(x, scratch, Some(&mut snap))
            .map_err(|_| GridError::Network { t })?;
        let mut row: Vec<f64> = snap
            .per_unit
            .iter()
            .flat_map(|r| r.iter().copied())
            .collect();
        if bus_voltages {
            row.extend(snap.v.iter().map(math::abs));
        }
        run.time.push(t);
        run.rows.push(row);
        Ok(())
    };
    record(&ev, &x, t, &mut run, &mut tmp)?;
    let h0 = grid.options.step_s;
    let mut steps = 0usize;
    let eps = 1e-9 * h0;
    while t < stop_s - eps {
        let mut target = (t + h0).min(stop_s);
        if next_event < events.len() && events[next_event].0 < target - eps {
            target = events[next_event].0;
        }
        let h = target - t;
        let fail = |t: f64| GridError::Network { t };
        ev.eval(&x, &mut k1, None).map_err(|_| fail(t))?;
        for j in 0..n {
            tmp[j] = x[j] + 0.5 * h * k1[j];
        }
        ev.eval(&tmp, &mut k2, None).map_err(|_| fail(t))?;
        for j in 0..n {
            tmp[j] = x[j] + 0.5 * h * k2[j];
        }
        ev.eval(&tmp, &mut k3, None).map_err(|_| fail(t))?;
        for j in 0..n {
            tmp[j] = x[j] + h * k3[j];
        }
        ev.eval(&tmp, &mut k4, None).map_err(|_| fail(t))?;
        for j in 0..n {
            x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        for u in &grid.units {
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
        t = if (target - stop_s).abs() <= eps {
            stop_s
        } else {
            target
        };
        steps += 1;
        let mut changed = false;
        while next_event < events.len() && events[next_event].0 <= t + eps {
            apply(&mut topo, events[next_event].1);
            next_event += 1;
            changed = true;
        }
        if changed {
            ev = Evaluator::new(grid, &topo, t)?;
        }
        if x.iter().any(|v| !v.is_finite()) {
            run.ended_early = Some(format!("the states are no longer finite at t = {t:.4} s"));
            break;
        }
        if changed || steps % record_every == 0 || t >= stop_s - eps {
            record(&ev, &x, t, &mut run, &mut tmp)?;
        }
        let deltas = grid.units.iter().map(|u| x[u.offsets[0]]);
        let (lo, hi) = deltas.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), d| {
            (a.min(d), b.max(d))
        });
        if grid.units.len() > 1 && hi - lo > grid.options.angle_limit_rad {
            run.ended_early = Some(format!(
                "loss of synchronism at t = {t:.4} s: rotor angles {:.1}° apart (limit {:.1}°)",
                (hi - lo).to_degrees(),
                grid.options.angle_limit_rad.to_degrees()
            ));
            if run.time.last() != Some(&t) {
                record(&ev, &x, t, &mut run, &mut tmp)?;
            }
            break;
        }
    }
    Ok(run)
}
