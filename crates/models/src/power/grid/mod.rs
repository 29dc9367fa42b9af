//! The dynamic simulation of an imported grid (PSS/E `.raw` + `.dyr`, MATPOWER + `.dyr`): each
//! generator built from role slots — a machine, and an optional exciter, stabiliser and governor,
//! each an enum over the device kinds ([`crate::power::devices::machine_slot`],
//! [`crate::power::devices::exciter_slot`], [`crate::power::devices::stabiliser_slot`],
//! [`crate::power::devices::governor_slot`]) — so that any combination a `.dyr` gives composes.
//!
//! # Network
//! Every machine model here is a voltage behind a source impedance (GENROU with X''q = X''d), so
//! the network is linear at an instant: its admittance matrix (the branches, the bus shunts, each
//! load as a constant admittance at its power-flow voltage, each machine's source admittance)
//! times the bus voltages equals the machines' Norton currents. At t = 0 and at each disturbance
//! it is factored (dense LU) and reduced to the buses with a machine: Z, the columns of Y⁻¹ at
//! those buses, gives every node's voltage from the machines' currents, so that an evaluation
//! costs an m×m product (m such buses) rather than a solve with Y (npcc, 140 buses and 48
//! machines: a 20-s fault run 2.5–3× faster, the trajectories equal to 1e-12 relative; the
//! factorisation itself stays dense, issue 26).

//! # Loads and netting ([`GridOptions`], docs/cases.md)
//! - loads: constant admittance at the power-flow voltage, P and Q (ANDES's default conversion,
//!   `PQ.config.p2z = q2z = 1`; PSS/E's `CONL` with 100 % admittance);
//! - a generator without a machine record is netted: a negative constant admittance carrying its
//!   power-flow output (reported);
//! - a record of a model gridfmu lacks refuses the case, listing such models and their counts,
//!   unless [`GridOptions::drop_unsupported`] (each dropped record reported; a dropped machine
//!   takes its generator's controllers with it and nets the generator).
//!
//! # Integration ([`simulate`])
//! Classical fourth-order Runge–Kutta at a fixed step (default 1/240 s, [`GridOptions::step_s`]),
//! steps shortened to land on every disturbance instant; the controllers' non-windup limits are
//! enforced after each step.

use std::collections::BTreeMap;

use nalgebra::DMatrix;
use thiserror::Error;

use crate::numeric::math;
use crate::power::case::Case;
use crate::power::devices::exciter_slot::ExciterSlot;
use crate::power::devices::governor_slot::GovernorSlot;
use crate::power::devices::machine_slot::{self, MachineSlot};
use crate::power::devices::slot::{MachineSignals, SlotDevice};
use crate::power::devices::stabiliser_slot::StabiliserSlot;
#[cfg(test)]
use crate::power::disturbance::{Disturbance, FaultKind};
use crate::power::import::dyr::DyrFile;
use crate::power::import::{ImportedCase, Location};
use crate::power::powerflow::{self, Complex64, PowerFlowSolution};

mod simulate;
pub use simulate::{
    GridRef, GridRun, GridStepper, StepperState, UnitInputs, simulate, state_matrix,
    states_at_limits,
};

/// Which published definition a model follows where PSS/E's and ANDES's differ (docs/cases.md,
/// "Where PSS/E and ANDES differ", with the measured difference).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Conventions {
    /// PSS/E's (the default): the shaft torque is the governor's power over the speed,
    /// Tm = Pm/ω; EXDC2's regulator limits scale with the terminal voltage (VT·VRMAX, VT·VRMIN).
    #[default]
    Psse,
    /// ANDES 2.0's: Tm = Pm; EXDC2's limits the constants VRMAX, VRMIN.
    Andes,
}

impl std::str::FromStr for Conventions {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "psse" => Ok(Self::Psse),
            "andes" => Ok(Self::Andes),
            _ => Err(format!("conventions `{s}`: psse or andes")),
        }
    }
}

/// Choices of the grid's dynamic model that a user can change (docs/cases.md).
#[derive(Debug, Clone, PartialEq)]
pub struct GridOptions {
    /// Where PSS/E and ANDES define a model differently, whose definition to follow.
    pub conventions: Conventions,
    /// Drop the records of models gridfmu lacks (each reported) instead of refusing the case.
    pub drop_unsupported: bool,
    /// Impedance of a 3-phase bus fault (pu, system base); default j1e-4 (ANDES's `Fault` default).
    pub fault_impedance: Complex64,
    /// Integrator step (s); default 1/240.
    pub step_s: f64,
    /// Loss of synchronism: the run ends when two machines' rotor angles differ by more than this
    /// (rad); default π.
    pub angle_limit_rad: f64,
}

impl Default for GridOptions {
    fn default() -> Self {
        Self {
            drop_unsupported: false,
            conventions: Conventions::Psse,
            fault_impedance: Complex64::new(0.0, 1e-4),
            step_s: 1.0 / 240.0,
            angle_limit_rad: std::f64::consts::PI,
        }
    }
}

/// Why an imported grid cannot be built or run.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GridError {
    /// The `.dyr` holds models gridfmu does not have.
    #[error(
        "the dynamic data hold models gridfmu does not have: {}; gridfmu has machines {}, exciters {}, stabilisers {}, governors {}; pass --drop-unsupported to run without them (each dropped record is reported)",
        list_counts(.models), machine_slot::SUPPORTED.join(" "), list_or_none(ExciterSlot::SUPPORTED), list_or_none(StabiliserSlot::SUPPORTED), list_or_none(GovernorSlot::SUPPORTED)
    )]
    Unsupported {
        /// Model name and its number of records.
        models: Vec<(String, usize)>,
    },
    /// A record cannot be used (bad parameters, no such generator, a second device in a slot).
    #[error("{at}: {record}: {message}")]
    Record {
        /// Where it is.
        at: Location,
        /// `MODEL at bus B id 'I'`.
        record: String,
        /// What is wrong.
        message: String,
    },
    /// The power flow failed.
    #[error("power flow: {0}")]
    PowerFlow(String),
    /// A generator's devices cannot hold its power-flow operating point.
    #[error("initialisation of {generator}: {message}")]
    Initialisation {
        /// Generator name (`G30`).
        generator: String,
        /// What is out of range.
        message: String,
    },
    /// The network admittance matrix is singular (an island without a machine, a fault with zero
    /// impedance).
    #[error("the network does not solve at t = {t} s: its admittance matrix is singular")]
    Network {
        /// Instant (s).
        t: f64,
    },
    /// A disturbance names what the grid lacks.
    #[error("disturbance {index}: {message}")]
    Disturbance {
        /// Position in the scenario (0-based).
        index: usize,
        /// What is wrong.
        message: String,
    },
    /// An option is out of range.
    #[error("{0}")]
    Option(String),
}

fn list_counts(m: &[(String, usize)]) -> String {
    m.iter()
        .map(|(n, c)| format!("{n} ({c} record{})", if *c == 1 { "" } else { "s" }))
        .collect::<Vec<_>>()
        .join(", ")
}

fn list_or_none(m: &[&str]) -> String {
    if m.is_empty() {
        "none".into()
    } else {
        m.join(" ")
    }
}

/// What the building of a grid changed or left out, one sentence each.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BuildReport {
    /// Records dropped (model gridfmu lacks, with `drop_unsupported`; a controller of a dropped or
    /// netted machine).
    pub dropped: Vec<String>,
    /// Generators netted as constant admittances (no machine record).
    pub netted: Vec<String>,
    /// Other notes (the readers', ANDES `Toggle` records ignored).
    pub notes: Vec<String>,
}

/// One generator built from its role slots.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    /// Name: `G<bus>`, or `G<bus>_<id>` where a bus has more than one machine.
    pub name: String,
    /// Bus number.
    pub bus: u32,
    /// Machine identifier.
    pub id: String,
    /// Index of its bus in the network.
    pub bus_index: usize,
    /// Machine MVA base over the system base.
    pub sn_over_sb: f64,
    /// The machine.
    pub machine: MachineSlot,
    /// The exciter (none: Efd held at its initial value).
    pub exciter: Option<ExciterSlot>,
    /// The stabiliser (none: Vs = 0).
    pub stabiliser: Option<StabiliserSlot>,
    /// The governor (none: Tm held at its initial value).
    pub governor: Option<GovernorSlot>,
    /// Offsets of the machine's, exciter's, stabiliser's and governor's states in the state vector.
    pub offsets: [usize; 4],
    /// Number of states of each slot.
    pub counts: [usize; 4],
    /// Efd at t = 0.
    pub efd0: f64,
    /// Tm at t = 0 (machine base).
    pub tm0: f64,
}

/// An imported grid ready to run.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// The network tables.
    pub case: Case,
    /// Bus numbers in network order.
    pub bus_numbers: Vec<u32>,
    /// The generators with machines.
    pub units: Vec<Unit>,
    /// Initial states.
    pub x0: Vec<f64>,
    /// State names (`G1.delta`, `G1.EXDC2.vr`, …).
    pub state_names: Vec<String>,
    /// Each bus's constant load (and netted generation) admittance (pu, system base).
    pub load_admittance: Vec<Complex64>,
    /// The power-flow voltages (pu).
    pub v0: Vec<Complex64>,
    /// Options in force.
    pub options: GridOptions,
    /// Nominal frequency (Hz).
    pub f_hz: f64,
}

fn record_name(model: &str, bus: u32, id: &str) -> String {
    format!("{model} at bus {bus} id '{id}'")
}

/// Which slot a model belongs in.
enum Role {
    Machine,
    Exciter,
    Stabiliser,
    Governor,
}

fn role_of(model: &str) -> Option<Role> {
    if machine_slot::SUPPORTED.contains(&model) {
        Some(Role::Machine)
    } else if ExciterSlot::SUPPORTED.contains(&model) {
        Some(Role::Exciter)
    } else if StabiliserSlot::SUPPORTED.contains(&model) {
        Some(Role::Stabiliser)
    } else if GovernorSlot::SUPPORTED.contains(&model) {
        Some(Role::Governor)
    } else {
        None
    }
}

/// Builds the grid of an imported case and its dynamic data, initialised at its power flow.
pub fn build(
    imported: &ImportedCase,
    dyr: &DyrFile,
    options: &GridOptions,
) -> Result<(Grid, BuildReport), GridError> {
    if !(options.step_s > 0.0 && options.step_s.is_finite()) {
        return Err(GridError::Option(format!(
            "the integrator step must be positive, not {}",
            options.step_s
        )));
    }
    let mut report = BuildReport {
        notes: imported.notes.clone(),
        ..BuildReport::default()
    };
    report.notes.extend(dyr.ignored.iter().cloned());
    let case = &imported.case;

    // Unsupported models: refuse, or drop with a report.
    let mut unsupported: BTreeMap<String, usize> = BTreeMap::new();
    for r in &dyr.records {
        if role_of(&r.model).is_none() {
            *unsupported.entry(r.model.clone()).or_default() += 1;
        }
    }
    if !unsupported.is_empty() && !options.drop_unsupported {
        return Err(GridError::Unsupported {
            models: unsupported.into_iter().collect(),
        });
    }

    // The generators by (bus, id).
    let key = |bus: u32, id: &str| (bus, id.trim().to_string());
    let mut gen_row: BTreeMap<(u32, String), usize> = BTreeMap::new();
    for (g, ig) in imported.generators.iter().enumerate() {
        gen_row.insert(key(ig.bus, &ig.id), g);
    }

    // Slots per generator row, in file order.
    #[derive(Default)]
    struct Slots<'a> {
        machine: Option<&'a crate::power::import::DyrRecord>,
        exciter: Option<&'a crate::power::import::DyrRecord>,
        stabiliser: Option<&'a crate::power::import::DyrRecord>,
        governor: Option<&'a crate::power::import::DyrRecord>,
    }
    let mut slots: BTreeMap<usize, Slots> = BTreeMap::new();
    for r in &dyr.records {
        let name = record_name(&r.model, r.bus, &r.id);
        let Some(role) = role_of(&r.model) else {
            report.dropped.push(format!(
                "{}: {name}: dropped (gridfmu has no {})",
                r.at, r.model
            ));
            continue;
        };
        let Some(&g) = gen_row.get(&key(r.bus, &r.id)) else {
            return Err(GridError::Record {
                at: r.at.clone(),
                record: name,
                message: "no generator with this bus and ID in the power-flow data".into(),
            });
        };
        if !case.generators[g].in_service() {
            report.dropped.push(format!(
                "{}: {name}: dropped (its generator is out of service)",
                r.at
            ));
            continue;
        }
        if let Some((pos, text)) = &r.not_a_number {
            return Err(GridError::Record {
                at: r.at.clone(),
                record: name,
                message: format!("parameter {pos} `{text}` is not a number"),
            });
        }
        let s = slots.entry(g).or_default();
        let slot = match role {
            Role::Machine => &mut s.machine,
            Role::Exciter => &mut s.exciter,
            Role::Stabiliser => &mut s.stabiliser,
            Role::Governor => &mut s.governor,
        };
        if let Some(first) = slot {
            return Err(GridError::Record {
                at: r.at.clone(),
                record: name,
                message: format!(
                    "the generator already has {} in this slot ({})",
                    first.model, first.at
                ),
            });
        }
        *slot = Some(r);
    }

    // Power flow.
    let pf: PowerFlowSolution =
        powerflow::solve_network(case, &[], &powerflow::PowerFlowOptions::default())
            .map_err(|e| GridError::PowerFlow(e.to_string()))?;
    let v0 = pf.voltages();
    let index = case.bus_index();
    let base = case.base_mva;
    let f_hz = case.frequency_hz;

    // Loads at their power-flow voltage.
    let mut load_admittance: Vec<Complex64> = (0..case.buses.len())
        .map(|k| {
            let vm2 = pf.vm[k] * pf.vm[k];
            Complex64::new(pf.load_p_mw[k], -pf.load_q_mvar[k]) / (base * vm2)
        })
        .collect();

    // Machines per bus (for the names).
    let mut per_bus: BTreeMap<u32, usize> = BTreeMap::new();
    for (&g, s) in &slots {
        if s.machine.is_some() {
            *per_bus.entry(case.generators[g].bus).or_default() += 1;
        }
    }

    let mut units = Vec::new();
    let mut x0 = Vec::new();
    let mut state_names = Vec::new();
    for (g, unit_gen) in case.generators.iter().enumerate() {
        if !unit_gen.in_service() {
            continue;
        }
        let ig = &imported.generators[g];
        let k = index[&unit_gen.bus];
        let s_sys = Complex64::new(pf.gen_p_mw[g], pf.gen_q_mvar[g]) / base;
        let s = slots.remove(&g).unwrap_or_default();
        let Some(mrec) = s.machine else {
            // Netting: a negative constant admittance carrying its output.
            let vm2 = pf.vm[k] * pf.vm[k];
            load_admittance[k] -= s_sys.conj() / vm2;
            report.netted.push(format!(
                "generator at bus {} id '{}' ({}): no machine record, netted as a constant \
                 admittance carrying {:.3} MW, {:.3} Mvar",
                unit_gen.bus,
                ig.id.trim(),
                ig.at,
                pf.gen_p_mw[g],
                pf.gen_q_mvar[g]
            ));
            for r in [s.exciter, s.stabiliser, s.governor].into_iter().flatten() {
                report.dropped.push(format!(
                    "{}: {}: dropped (its generator has no machine record and is netted)",
                    r.at,
                    record_name(&r.model, r.bus, &r.id)
                ));
            }
            continue;
        };
        let name = if per_bus.get(&unit_gen.bus).copied().unwrap_or(0) > 1 {
            format!("G{}_{}", unit_gen.bus, ig.id.trim())
        } else {
            format!("G{}", unit_gen.bus)
        };
        let rec_err = |r: &crate::power::import::DyrRecord, message: String| GridError::Record {
            at: r.at.clone(),
            record: record_name(&r.model, r.bus, &r.id),
            message,
        };
        if ig.mbase_mva.is_nan() || ig.mbase_mva <= 0.0 {
            return Err(rec_err(
                mrec,
                format!(
                    "the generator's MBASE is {} MVA: must be positive",
                    ig.mbase_mva
                ),
            ));
        }
        let sn_over_sb = ig.mbase_mva / base;
        let z_source = Complex64::new(ig.r_source, ig.x_source);
        let mut machine = MachineSlot::from_dyr(&mrec.model, &mrec.params, z_source, f_hz)
            .expect("role checked")
            .map_err(|e| rec_err(mrec, e.message))?;
        let mut exciter = match s.exciter {
            Some(r) => Some(
                ExciterSlot::from_dyr(&r.model, &r.params)
                    .expect("role checked")
                    .map_err(|e| rec_err(r, e.message))?,
            ),
            None => None,
        };
        if options.conventions == Conventions::Andes {
            if let Some(ExciterSlot::Exdc2(e)) = exciter.as_mut() {
                e.set_vt_limits(false);
            }
        }
        if exciter.is_some() && !machine.has_field() {
            let r = s.exciter.expect("present");
            report.dropped.push(format!(
                "{}: {}: dropped ({} has no field winding)",
                r.at,
                record_name(&r.model, r.bus, &r.id),
                machine.model()
            ));
            exciter = None;
        }
        let mut stabiliser = match s.stabiliser {
            Some(r) => Some(
                StabiliserSlot::from_dyr(&r.model, &r.params)
                    .expect("role checked")
                    .map_err(|e| rec_err(r, e.message))?,
            ),
            None => None,
        };
        if stabiliser.is_some() && exciter.is_none() {
            let r = s.stabiliser.expect("present");
            report.dropped.push(format!(
                "{}: {}: dropped (no exciter to take its output)",
                r.at,
                record_name(&r.model, r.bus, &r.id)
            ));
            stabiliser = None;
        }
        let mut governor = match s.governor {
            Some(r) => Some(
                GovernorSlot::from_dyr(&r.model, &r.params)
                    .expect("role checked")
                    .map_err(|e| rec_err(r, e.message))?,
            ),
            None => None,
        };

        // Steady state at the power-flow point.
        let v = v0[k];
        let i_sys = (s_sys / v).conj();
        let i = i_sys / sn_over_sb;
        let init_err = |m: String| GridError::Initialisation {
            generator: name.clone(),
            message: m,
        };
        let ss = machine
            .steady_state(v, i)
            .map_err(|e| init_err(e.to_string()))?;
        let mut sig = MachineSignals {
            omega: 1.0,
            pe: (v * i.conj()).re,
            tm: ss.tm0,
            vt: math::abs(v),
            v,
            i,
            xadifd: machine.xadifd(&ss.x0, i),
            vs: 0.0,
            bus_frequency_deviation: 0.0,
        };
        let offset0 = x0.len();
        let mut counts = [ss.x0.len(), 0, 0, 0];
        for n in machine.state_names() {
            state_names.push(format!("{name}.{n}"));
        }
        x0.extend_from_slice(&ss.x0);
        let mut place = |dev: &mut dyn SlotDevice,
                         out0: f64,
                         sig: &MachineSignals,
                         slot: usize,
                         x0: &mut Vec<f64>,
                         counts: &mut [usize; 4]|
         -> Result<Option<String>, GridError> {
            let n = dev.state_count();
            let mut xs = vec![0.0; n];
            if let Err(e) = dev.initialise(out0, sig, &mut xs) {
                // With --drop-unsupported a controller that cannot hold its machine's operating
                // point is dropped (reported) and its output held; otherwise the case is refused.
                if options.drop_unsupported {
                    return Ok(Some(format!(
                        "{name}: {} dropped (it cannot hold the power-flow operating point: {e}); its output is held at its initial value",
                        dev.model()
                    )));
                }
                return Err(init_err(e.to_string()));
            }
            for s in dev.state_names() {
                state_names.push(format!("{name}.{}.{s}", dev.model()));
            }
            x0.extend_from_slice(&xs);
            counts[slot] = n;
            Ok(None)
        };
        let mut dropped_here = Vec::new();
        if let Some(gv) = governor.as_mut() {
            // Pm0 = Tm0 at ω = 1 under either convention.
            if let Some(why) = place(gv, ss.tm0, &sig, 3, &mut x0, &mut counts)? {
                dropped_here.push(why);
                governor = None;
            }
        }
        if let Some(ps) = stabiliser.as_mut() {
            if let Some(why) = place(ps, 0.0, &sig, 2, &mut x0, &mut counts)? {
                dropped_here.push(why);
                stabiliser = None;
            } else {
                let xs = &x0[x0.len() - counts[2]..];
                sig.vs = ps.output(xs, &sig);
            }
        }
        if let Some(ex) = exciter.as_mut() {
            if let Some(why) = place(ex, ss.efd0, &sig, 1, &mut x0, &mut counts)? {
                dropped_here.push(why);
                exciter = None;
            }
        }
        report.dropped.extend(dropped_here);
        // State order: machine, governor, stabiliser, exciter (the order placed).
        let mut offsets = [0; 4];
        offsets[0] = offset0;
        offsets[3] = offset0 + counts[0];
        offsets[2] = offsets[3] + counts[3];
        offsets[1] = offsets[2] + counts[2];
        units.push(Unit {
            name,
            bus: unit_gen.bus,
            id: ig.id.trim().to_string(),
            bus_index: k,
            sn_over_sb,
            machine,
            exciter,
            stabiliser,
            governor,
            offsets,
            counts,
            efd0: ss.efd0,
            tm0: ss.tm0,
        });
    }
    let grid = Grid {
        case: case.clone(),
        bus_numbers: case.buses.iter().map(|b| b.bus).collect(),
        units,
        x0,
        state_names,
        load_admittance,
        v0,
        options: options.clone(),
        f_hz,
    };
    Ok((grid, report))
}

impl Grid {
    /// The network admittance matrix with every load and machine source admittance, the extra
    /// shunts given (faults; node indices), without the branches listed as tripped, and with a
    /// fault node `n_bus + j` along the branch of each `splits[j]` = (branch, fraction from its
    /// from bus) in place of that branch.
    pub fn admittance(
        &self,
        shunts: &[(usize, Complex64)],
        tripped: &[usize],
        load_scale: &[f64],
        splits: &[(usize, f64)],
    ) -> DMatrix<Complex64> {
        let mut case = self.case.clone();
        for &b in tripped {
            case.branches[b].status = 0;
        }
        for &(b, _) in splits {
            case.branches[b].status = 0;
        }
        let n = case.buses.len();
        let mut y =
            DMatrix::from_element(n + splits.len(), n + splits.len(), Complex64::new(0.0, 0.0));
        y.view_mut((0, 0), (n, n))
            .copy_from(&powerflow::ybus(&case));
        let index = case.bus_index();
        for (j, &(b, f)) in splits.iter().enumerate() {
            let br = &self.case.branches[b];
            if tripped.contains(&b) {
                continue;
            }
            let m = n + j;
            let (from, to) = (index[&br.from], index[&br.to]);
            for (a, c, share) in [(from, m, f), (m, to, 1.0 - f)] {
                let [yff, yft, ytf, ytt] = powerflow::branch_admittances(
                    br.r * share,
                    br.x * share,
                    br.b * share,
                    0.0,
                    0.0,
                );
                y[(a, a)] += yff;
                y[(a, c)] += yft;
                y[(c, a)] += ytf;
                y[(c, c)] += ytt;
            }
        }
        for (k, yl) in self.load_admittance.iter().enumerate() {
            y[(k, k)] += yl * load_scale.get(k).copied().unwrap_or(1.0);
        }
        for u in &self.units {
            let z = u.machine.source_impedance();
            y[(u.bus_index, u.bus_index)] += Complex64::new(u.sn_over_sb, 0.0) / z;
        }
        for &(k, ys) in shunts {
            y[(k, k)] += ys;
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::power::case::load_case;
    use crate::power::import::ImportedGenerator;
    use crate::power::import::dyr;

    /// The 39-bus network tables with its ten generators as an imported case (MBASE 1000 MVA,
    /// ZSORCE j0.25), and `.dyr` text giving each a GENROU (every third a GENCLS).
    fn ne39_imported() -> (ImportedCase, DyrFile) {
        ne39_with(|k, bus| {
            if k % 3 == 2 {
                format!("{bus} 'GENCLS' 1 4.0 0.0 /\n")
            } else {
                format!(
                    "{bus} 'GENROU' 1 6.5 0.06 0.2 0.05 4.0 0.0 1.8 1.75 0.6 0.8 0.25 0.15 0.09 0.38 /\n"
                )
            }
        })
    }

    /// The 39-bus network as [`ne39_imported`] builds it, with the `.dyr` records
    /// `records(k, bus)` gives its k-th generator.
    fn ne39_with(records: impl Fn(usize, u32) -> String) -> (ImportedCase, DyrFile) {
        let case = load_case("ne39-pai").unwrap();
        let at = Location {
            file: "t.raw".into(),
            line: 1,
        };
        let generators = case
            .generators
            .iter()
            .map(|g| ImportedGenerator {
                bus: g.bus,
                id: "1".into(),
                mbase_mva: 1000.0,
                r_source: 0.0,
                x_source: 0.25,
                at: at.clone(),
            })
            .collect();
        let mut text = String::new();
        for (k, g) in case.generators.iter().enumerate() {
            text += &records(k, g.bus);
        }
        let dyr = dyr::parse(&text, "t.dyr").unwrap();
        (
            ImportedCase {
                case,
                generators,
                loads: Vec::new(),
                bus_names: Vec::new(),
                area_names: Vec::new(),
                zone_names: Vec::new(),
                owner_names: Vec::new(),
                notes: Vec::new(),
            },
            dyr,
        )
    }

    #[test]
    fn the_initial_state_reproduces_the_power_flow_and_stays_at_rest() {
        let (ic, dyr) = ne39_imported();
        let (grid, report) = build(&ic, &dyr, &GridOptions::default()).unwrap();
        assert_eq!(grid.units.len(), 10);
        assert!(report.netted.is_empty() && report.dropped.is_empty());
        let run = simulate(&grid, &[], 2.0, 24, true).unwrap();
        assert!(run.ended_early.is_none());
        // Bus voltages at t = 0 are the power flow's.
        for (k, b) in grid.bus_numbers.iter().enumerate() {
            let v = run.column(&format!("V{b}")).unwrap();
            assert!(
                (v[0] - math::abs(grid.v0[k])).abs() < 1e-9,
                "bus {b}: {} vs {}",
                v[0],
                grid.v0[k]
            );
            assert!((v[v.len() - 1] - v[0]).abs() < 1e-8, "bus {b} drifts");
        }
        for u in &grid.units {
            let d = run.column(&format!("{}.delta", u.name)).unwrap();
            assert!(
                (d[d.len() - 1] - d[0]).abs() < 1e-8,
                "{} drifts: {}",
                u.name,
                d[d.len() - 1] - d[0]
            );
        }
    }

    #[test]
    fn a_bus_fault_swings_the_machines_and_they_recover() {
        let (ic, dyr) = ne39_imported();
        let (grid, _) = build(&ic, &dyr, &GridOptions::default()).unwrap();
        let fault = Disturbance::BusFault {
            bus: 16,
            fault: FaultKind::ThreePhase,
            at: 0.5,
            clear_at: 0.55,
        };
        let run = simulate(&grid, &[fault], 3.0, 1, false).unwrap();
        assert!(run.ended_early.is_none(), "{:?}", run.ended_early);
        let w = run.column("G31.omega").unwrap();
        let peak = w.iter().fold(0.0f64, |m, v| m.max((v - 1.0).abs()));
        assert!(peak > 1e-4 && peak < 0.02, "{peak}");
        // During the fault the faulted bus's neighbours' voltages collapse.
        let i = run.time.iter().position(|&t| t > 0.52).unwrap();
        let vt = run.column("G39.Vt").unwrap();
        assert!(vt[i] < vt[0] - 0.05);
    }

    #[test]
    fn a_fault_near_a_line_end_is_the_bus_fault_and_a_line_fault_can_trip_its_line() {
        use crate::power::disturbance::Clearing;
        let (ic, dyr) = ne39_imported();
        let (grid, _) = build(&ic, &dyr, &GridOptions::default()).unwrap();
        let bus = Disturbance::BusFault {
            bus: 16,
            fault: FaultKind::ThreePhase,
            at: 0.5,
            clear_at: 0.6,
        };
        let line = |fraction: f64, clearing: Clearing| Disturbance::LineFault {
            from: 16,
            to: 17,
            fraction,
            fault: FaultKind::ThreePhase,
            at: 0.5,
            clear_at: 0.6,
            clearing,
        };
        let a = simulate(&grid, &[bus], 2.0, 1, false).unwrap();
        let b = simulate(&grid, &[line(1e-6, Clearing::RemoveFault)], 2.0, 1, false).unwrap();
        let (da, db) = (
            a.column("G34.delta").unwrap(),
            b.column("G34.delta").unwrap(),
        );
        let worst = da
            .iter()
            .zip(&db)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        assert!(worst < 1e-5, "{worst}");
        // Mid-line, then the line tripped: a different post-fault network.
        let c = simulate(&grid, &[line(0.5, Clearing::TripLine)], 2.0, 1, false).unwrap();
        let d = simulate(&grid, &[line(0.5, Clearing::RemoveFault)], 2.0, 1, false).unwrap();
        let (dc, dd) = (
            c.column("G34.delta").unwrap(),
            d.column("G34.delta").unwrap(),
        );
        assert!((dc[dc.len() - 1] - dd[dd.len() - 1]).abs() > 1e-4);
        let bad = Disturbance::LineFault {
            from: 16,
            to: 17,
            fraction: 1.0,
            fault: FaultKind::ThreePhase,
            at: 0.5,
            clear_at: 0.6,
            clearing: Clearing::TripLine,
        };
        assert!(
            simulate(&grid, &[bad], 1.0, 1, false)
                .unwrap_err()
                .to_string()
                .contains("fraction 1")
        );
    }

    #[test]
    fn a_controller_that_cannot_hold_its_operating_point_refuses_the_case_or_is_dropped() {
        let (ic, mut dyr) = ne39_imported();
        // G at bus 31 (572.9 MW on 1000 MVA): a valve limit of 0.3 pu cannot hold it.
        let gov = dyr::parse("31 'TGOV1' 1 0.05 0.49 0.3 0.0 2.1 7.0 0.0 /\n", "g.dyr").unwrap();
        dyr.records.extend(gov.records);
        let e = build(&ic, &dyr, &GridOptions::default()).unwrap_err();
        assert!(
            e.to_string().starts_with("initialisation of G31: TGOV1"),
            "{e}"
        );
        let opt = GridOptions {
            drop_unsupported: true,
            ..GridOptions::default()
        };
        let (grid, report) = build(&ic, &dyr, &opt).unwrap();
        assert_eq!(report.dropped.len(), 1);
        assert!(
            report.dropped[0].starts_with("G31: TGOV1 dropped"),
            "{}",
            report.dropped[0]
        );
        let g31 = grid.units.iter().find(|u| u.name == "G31").unwrap();
        assert!(g31.governor.is_none());
        let run = simulate(&grid, &[], 1.0, 240, false).unwrap();
        let d = run.column("G31.delta").unwrap();
        assert!((d[d.len() - 1] - d[0]).abs() < 1e-8);
    }

    #[test]
    fn unsupported_models_are_refused_with_their_counts_or_dropped_and_reported() {
        let (ic, mut dyr) = ne39_imported();
        let extra = dyr::parse(
            "30 'GGOV9' 1 1 2 3 /\n31 'GGOV9' 1 1 /\n32 'XYZ' 1 /\n",
            "u.dyr",
        )
        .unwrap();
        dyr.records.extend(extra.records);
        let e = build(&ic, &dyr, &GridOptions::default()).unwrap_err();
        let m = e.to_string();
        assert!(m.contains("GGOV9 (2 records), XYZ (1 record)"), "{m}");
        assert!(m.contains("--drop-unsupported"), "{m}");
        let opt = GridOptions {
            drop_unsupported: true,
            ..GridOptions::default()
        };
        let (_, report) = build(&ic, &dyr, &opt).unwrap();
        assert_eq!(report.dropped.len(), 3);
        assert!(
            report.dropped[0].starts_with("u.dyr:1: GGOV9 at bus 30 id '1'"),
            "{}",
            report.dropped[0]
        );
    }

    #[test]
    fn machines_without_records_are_netted_and_bad_records_named() {
        let (ic, mut dyr) = ne39_imported();
        dyr.records.retain(|r| r.bus != 30);
        let (grid, report) = build(&ic, &dyr, &GridOptions::default()).unwrap();
        assert_eq!(grid.units.len(), 9);
        assert_eq!(report.netted.len(), 1);
        assert!(report.netted[0].contains("bus 30"), "{}", report.netted[0]);
        // The netted case still starts at rest.
        let run = simulate(&grid, &[], 1.0, 240, false).unwrap();
        let d = run.column("G31.delta").unwrap();
        assert!((d[d.len() - 1] - d[0]).abs() < 1e-8);
        let mut bad = ne39_imported().1;
        bad.records[0].params[4] = -1.0;
        let e = build(&ic, &bad, &GridOptions::default()).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("t.dyr:1: GENROU at bus 30 id '1': GENROU H = -1"),
            "{e}"
        );
        let stray = dyr::parse("7 'GENCLS' 1 4.0 0.0 /\n", "s.dyr").unwrap();
        let e = build(&ic, &stray, &GridOptions::default()).unwrap_err();
        assert!(
            e.to_string()
                .contains("s.dyr:1: GENCLS at bus 7 id '1': no generator"),
            "{e}"
        );
    }

    /// GENSAL of a hydro unit (X''d = 0.25, the case's ZSORCE).
    const GENSAL: &str = "'GENSAL' 1 5.0 0.05 0.1 3.0 0.0 1.0 0.6 0.3 0.25 0.15 0.1 0.3";
    const GENROU: &str =
        "'GENROU' 1 6.5 0.06 0.2 0.05 4.0 0.0 1.8 1.75 0.6 0.8 0.25 0.15 0.09 0.38";
    /// Typical DC1A, DC2A and ST4B records (the exciters' unit tests' data).
    const ESDC1A: &str =
        "'ESDC1A' 1 0.0 46.0 0.06 0.0 0.0 1.0 -0.9 0.0 0.46 0.1 1.0 0.0 3.1 0.33 2.3 0.1";
    const ESDC2A: &str =
        "'ESDC2A' 1 0.02 300.0 0.01 0.0 0.0 4.95 -4.9 1.0 1.33 0.1 0.675 0.0 3.05 0.279 2.29 0.117";
    const ESST4B: &str =
        "'ESST4B' 1 0.02 3.15 3.15 1.0 -0.87 0.02 1.0 0.0 1.0 -0.87 0.0 6.5 0.0 8.41 0.08 0.0 0.0";
    /// IEEE Std 421.5's AC1A sample data (docs/model.md §D2, G4's exciter in the 39-bus
    /// baseline), TR = 0.02 s.
    const ESAC1A: &str = "'ESAC1A' 1 0.02 0 0 400 0.02 14.5 -14.5 0.8 0.03 1 0.2 0.38 1 4.18 \
                          0.1 3.14 0.03 6.03 -5.43";

    /// The 39-bus network with `model` in the slots of every other generator (a machine: in
    /// place of GENROU; an exciter: on GENROU machines and, every other one, GENSAL), the other
    /// machines GENROU.
    fn ne39_featuring(model: &str) -> (ImportedCase, DyrFile) {
        let model = model.to_string();
        ne39_with(move |k, bus| {
            let featured = k % 2 == 0;
            // GENSAL in the featured slots, or (with an exciter featured) under every other one.
            let machine = if (model == "GENSAL" && featured) || (model != "GENSAL" && k % 4 == 2) {
                GENSAL
            } else {
                GENROU
            };
            let mut text = format!("{bus} {machine} /\n");
            let exciter = match model.as_str() {
                "ESDC1A" => Some(ESDC1A),
                "ESDC2A" => Some(ESDC2A),
                "ESST4B" => Some(ESST4B),
                "ESAC1A" => Some(ESAC1A),
                _ => None,
            };
            if let (Some(e), true) = (exciter, featured) {
                text += &format!("{bus} {e} /\n");
            }
            text
        })
    }

    #[test]
    fn each_new_model_starts_at_rest_and_recovers_from_a_bus_fault() {
        for model in ["GENSAL", "ESDC1A", "ESDC2A", "ESST4B", "ESAC1A"] {
            let (ic, dyr) = ne39_featuring(model);
            let (grid, report) = build(&ic, &dyr, &GridOptions::default()).unwrap();
            assert!(report.dropped.is_empty(), "{model}: {:?}", report.dropped);
            let featured = grid
                .units
                .iter()
                .filter(|u| {
                    u.machine.model() == model
                        || u.exciter.as_ref().is_some_and(|e| e.model() == model)
                })
                .count();
            assert_eq!(featured, 5, "{model}");
            // At rest for 2 s.
            let run = simulate(&grid, &[], 2.0, 24, true).unwrap();
            assert!(run.ended_early.is_none(), "{model}");
            for (k, b) in grid.bus_numbers.iter().enumerate() {
                let v = run.column(&format!("V{b}")).unwrap();
                assert!(
                    (v[0] - math::abs(grid.v0[k])).abs() < 1e-9,
                    "{model} bus {b}"
                );
                assert!(
                    (v[v.len() - 1] - v[0]).abs() < 1e-8,
                    "{model}: bus {b} drifts"
                );
            }
            for u in &grid.units {
                for c in ["delta", "Efd"] {
                    let d = run.column(&format!("{}.{c}", u.name)).unwrap();
                    assert!(
                        (d[d.len() - 1] - d[0]).abs() < 1e-8,
                        "{model}: {}.{c} drifts by {}",
                        u.name,
                        d[d.len() - 1] - d[0]
                    );
                }
            }
            // A 50-ms fault at bus 16: the machines swing and recover.
            let fault = Disturbance::BusFault {
                bus: 16,
                fault: FaultKind::ThreePhase,
                at: 0.5,
                clear_at: 0.55,
            };
            let run = simulate(&grid, &[fault], 5.0, 1, false).unwrap();
            assert!(run.ended_early.is_none(), "{model}: {:?}", run.ended_early);
            let n = run.time.len();
            let tail = run.time.iter().position(|&t| t > 4.0).unwrap();
            for u in &grid.units {
                let w = run.column(&format!("{}.omega", u.name)).unwrap();
                let peak = w.iter().fold(0.0f64, |m, v| m.max((v - 1.0).abs()));
                assert!(peak < 0.02, "{model}: {} ω peak {peak}", u.name);
                let vt = run.column(&format!("{}.Vt", u.name)).unwrap();
                for &v in &vt[tail..n] {
                    assert!(
                        (v - vt[0]).abs() < 0.05,
                        "{model}: {} Vt {v} vs {}",
                        u.name,
                        vt[0]
                    );
                }
            }
            // The featured exciters acted: field forcing during the fault.
            if model != "GENSAL" {
                let i = run.time.iter().position(|&t| t > 0.54).unwrap();
                let u = grid
                    .units
                    .iter()
                    .find(|u| u.exciter.is_some() && u.bus == 39)
                    .or_else(|| grid.units.iter().find(|u| u.exciter.is_some()))
                    .unwrap();
                let efd = run.column(&format!("{}.Efd", u.name)).unwrap();
                assert!(
                    efd[i] > efd[0] + 1e-3,
                    "{model}: {} Efd {} vs {}",
                    u.name,
                    efd[i],
                    efd[0]
                );
            }
        }
    }

    #[test]
    fn the_state_matrix_predicts_a_small_deviation_as_the_simulation_runs_it() {
        // GENROU and GENSAL machines with ESST4B exciters: a kick of 1e-5 pu on one machine's
        // speed, run 0.5 s by the integrator, against exp(A·t)·δx.
        let (ic, dyr) = ne39_featuring("ESST4B");
        let (grid, _) = build(&ic, &dyr, &GridOptions::default()).unwrap();
        let a = state_matrix(&grid, 1e-6).unwrap();
        let n = grid.x0.len();
        let w = grid.units[3].offsets[0] + 1;
        assert_eq!(grid.state_names[w], format!("{}.omega", grid.units[3].name));
        let mut dx0 = nalgebra::DVector::zeros(n);
        dx0[w] = 1e-5;
        let mut st = GridStepper::new(&grid, &[]).unwrap();
        let mut x = grid.x0.clone();
        x[w] += 1e-5;
        st.restore(&StepperState {
            t: 0.0,
            x,
            next_event: 0,
        })
        .unwrap();
        let inputs = vec![UnitInputs::default(); grid.units.len()];
        while st.time() < 0.5 - 1e-12 {
            st.step(0.5, &inputs).unwrap();
        }
        let predicted = (a * 0.5).exp() * dx0;
        let ran = nalgebra::DVector::from_iterator(
            n,
            st.states().iter().zip(&grid.x0).map(|(x, x0)| x - x0),
        );
        let err = (&ran - &predicted).amax() / predicted.amax();
        // Resolution: the nonlinearity at a 1e-5 kick (of its order) and RK4's error.
        assert!(err < 1e-3, "relative difference {err:e}");
        // The kick did move the other machines (the prediction is not just the kick).
        assert!(predicted.amax() > 1e-6);
    }

    #[test]
    fn a_valve_at_its_lower_limit_is_found_and_linearised_on_the_free_side() {
        let with_tgov1 = |vmin: f64| {
            ne39_with(move |k, bus| {
                let mut s = format!("{bus} {GENROU} /\n");
                if k == 0 {
                    s += &format!("{bus} 'TGOV1' 1 0.05 0.05 1.05 {vmin:.17e} 1.0 2.1 0.0 /\n");
                }
                s
            })
        };
        let (ic, dyr) = with_tgov1(0.0);
        let (free, _) = build(&ic, &dyr, &GridOptions::default()).unwrap();
        assert!(states_at_limits(&free, 1e-6).is_empty());
        let tm0 = free.units[0].tm0;
        let (ic, dyr) = with_tgov1(tm0);
        let (held, _) = build(&ic, &dyr, &GridOptions::default()).unwrap();
        let valve = held.units[0].offsets[3];
        assert_eq!(states_at_limits(&held, 1e-6), vec![(valve, 1.0)]);
        // At the operating point the limit is inactive: the same matrix as with the limit away.
        let (a, b) = (
            state_matrix(&free, 1e-6).unwrap(),
            state_matrix(&held, 1e-6).unwrap(),
        );
        let diff = (&a - &b).amax() / a.amax();
        assert!(diff < 1e-5, "relative difference {diff:e}");
    }
}
