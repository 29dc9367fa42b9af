//! The algebraic network of the dynamic plant, solved at every evaluation of the state derivatives.
//!
//! # Formulation (full Y-bus, devices as Norton equivalents)
//! Node voltages `V` (pu) satisfy
//!
//! ```text
//! Y_aug · V = I_src(x) − I_corr(V)
//! ```
//!
//! - `Y_aug` = branch/bus-shunt admittance matrix of the current topology ([`Topology`]: tripped
//!   branches, lines split at a fault node F, fault shunts) + every linear device admittance:
//!   generators' `1/(jX'd)` (one-axis "paper form" and classical: E'q behind X'd, paper.md §2;
//!   the salient variant its rotation-invariant part, see [`salient_split`]), motors'
//!   `1/(Rs + jX')` scaled to the system base (E' behind Rs + jX', reconstruction.md §3),
//!   constant-impedance loads and motor-compensation shunts (reconstruction.md §4), and every
//!   nonlinear static load *linearised as the impedance it presents at the power-flow voltage*.
//! - `I_src` = Norton source currents of the machines (functions of the states only).
//! - `I_corr(V)` = what the nonlinear parts draw beyond their impedance equivalent: constant-power
//!   (switched to Z below 0.7 pu) and exciting-current loads, and the saliency term of salient
//!   generators. It is zero at the power-flow solution, so the initial operating point solves in one
//!   linear solve.
//!
//! The nonlinear part is iterated by fixed point (Gauss–Jacobi on the injections with the factored
//! `Y_aug`): `V_{k+1} = Y_aug⁻¹·(I_src − I_corr(V_k))`, from `V_0 = Y_aug⁻¹·I_src` (so the result is
//! a pure function of the states: deterministic, independent of history). Converged when
//! `max |V_{k+1} − V_k| < tolerance` (default 1e-10 pu, [`NetworkOptions`]). The contraction factor
//! is the size of `Y_aug⁻¹·∂I_corr/∂V`, small here because the impedance equivalent already carries
//! the nonlinear loads' first-order behaviour (measured: 2–4 iterations during faults on
//! `ne39-paper`). A network that does not converge, or whose matrix is singular, is a
//! [`NetworkError`], never a NaN.
//!
//! # Why a dense LU
//! 39 (+ one node per split line) complex unknowns: a dense LU costs ~2·10⁴ complex flops, done
//! once per topology change; each solve afterwards is ~3·10³ (microseconds), no allocation.

use nalgebra::linalg::LU;
use nalgebra::{Complex, DMatrix, DVector, Dyn};
use thiserror::Error;

use super::case::Case;
use super::powerflow::branch_admittances;

/// Complex number (pu).
pub type Complex64 = Complex<f64>;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// Options of the network solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NetworkOptions {
    /// Converged when the largest change of a node voltage between iterations is below this (pu).
    pub tolerance_pu: f64,
    /// Iterations allowed before the network is declared unsolvable.
    pub max_iterations: usize,
}

impl Default for NetworkOptions {
    fn default() -> Self {
        Self {
            tolerance_pu: 1e-10,
            max_iterations: 60,
        }
    }
}

/// Errors of the network solution.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum NetworkError {
    /// The admittance matrix of the topology cannot be factorised.
    #[error("network admittance matrix is singular")]
    Singular,
    /// The fixed-point iteration on the nonlinear injections did not converge.
    #[error(
        "network did not converge after {iterations} iterations (last voltage change {change_pu:.3e} pu)"
    )]
    NotConverged {
        /// Iterations taken.
        iterations: usize,
        /// Largest voltage change of the last iteration (pu).
        change_pu: f64,
    },
    /// The iterate became NaN or infinite.
    #[error("network solution diverged (non-finite voltages)")]
    Diverged,
}

/// One branch of the base network, in node indices.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchData {
    /// From node.
    pub from: usize,
    /// To node.
    pub to: usize,
    /// Bus numbers (from, to).
    pub buses: (u32, u32),
    /// Series resistance (pu).
    pub r: f64,
    /// Series reactance (pu).
    pub x: f64,
    /// Total charging (pu).
    pub b: f64,
    /// Tap ratio (0 = line).
    pub ratio: f64,
    /// Phase shift (deg).
    pub angle_deg: f64,
    /// In service in the case.
    pub in_service: bool,
}

impl BranchData {
    /// Whether it is a transformer.
    pub fn is_transformer(&self) -> bool {
        self.ratio != 0.0 || self.angle_deg != 0.0
    }
}

/// A line split at a fault node F at `fraction` of its length from its from-bus.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Split {
    /// Branch index.
    pub branch: usize,
    /// Fraction along the line from the from-bus, in (0, 1).
    pub fraction: f64,
    /// Identifier of the disturbance that made it (to find its node).
    pub id: usize,
}

/// Where a fault shunt sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FaultNode {
    /// A bus (node index).
    Bus(usize),
    /// The node F of the split with this identifier.
    Split(usize),
}

/// A shunt admittance applied by a fault.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaultShunt {
    /// Where.
    pub node: FaultNode,
    /// Admittance (pu).
    pub y: Complex64,
    /// Identifier of the disturbance that applied it.
    pub id: usize,
}

/// The switching state of the network.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Topology {
    /// Branches tripped by events (index of [`NetworkModel::branches`]).
    pub tripped: Vec<usize>,
    /// Lines split at a fault node.
    pub splits: Vec<Split>,
    /// Fault shunts.
    pub shunts: Vec<FaultShunt>,
}

impl Topology {
    /// Number of nodes: base buses plus one per split.
    pub fn node_count(&self, n_bus: usize) -> usize {
        n_bus + self.splits.len()
    }

    /// Node index of a fault location, if it exists.
    pub fn node_of(&self, node: FaultNode, n_bus: usize) -> Option<usize> {
        match node {
            FaultNode::Bus(k) => (k < n_bus).then_some(k),
            FaultNode::Split(id) => self
                .splits
                .iter()
                .position(|s| s.id == id)
                .map(|p| n_bus + p),
        }
    }
}

/// The passive network of a case: branches and bus shunts.
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkModel {
    /// Bus numbers in node order (the case's bus table order).
    pub bus_numbers: Vec<u32>,
    /// Branches.
    pub branches: Vec<BranchData>,
    /// Bus shunts (gs + j·bs)/base (pu).
    pub bus_shunts: Vec<Complex64>,
}

impl NetworkModel {
    /// From a validated case.
    pub fn from_case(case: &Case) -> Self {
        let index = case.bus_index();
        let branches = case
            .branches
            .iter()
            .filter_map(|b| {
                Some(BranchData {
                    from: *index.get(&b.from)?,
                    to: *index.get(&b.to)?,
                    buses: (b.from, b.to),
                    r: b.r,
                    x: b.x,
                    b: b.b,
                    ratio: b.ratio,
                    angle_deg: b.angle_deg,
                    in_service: b.in_service(),
                })
            })
            .collect();
        Self {
            bus_numbers: case.buses.iter().map(|b| b.bus).collect(),
            branches,
            bus_shunts: case
                .buses
                .iter()
                .map(|b| Complex64::new(b.gs_mw, b.bs_mvar) / case.base_mva)
                .collect(),
        }
    }

    /// Number of buses.
    pub fn n_bus(&self) -> usize {
        self.bus_numbers.len()
    }

    /// Index of the first in-service branch joining `a` and `b` (either direction).
    pub fn find_branch(&self, a: u32, b: u32) -> Option<usize> {
        self.branches
            .iter()
            .position(|br| br.in_service && (br.buses == (a, b) || br.buses == (b, a)))
    }

    /// Positive-sequence branch admittance matrix of `topology` with bus shunts and fault shunts
    /// (no devices). Split lines: two π sections of `fraction` and `1 − fraction` of R, X, B.
    pub fn admittance(&self, topology: &Topology) -> DMatrix<Complex64> {
        let n = self.n_bus();
        let mut y = DMatrix::from_element(topology.node_count(n), topology.node_count(n), ZERO);
        self.stamp_branches(&mut y, topology, |br| {
            [br.r, br.x, br.b, br.ratio, br.angle_deg]
        });
        for (k, s) in self.bus_shunts.iter().enumerate() {
            y[(k, k)] += s;
        }
        for sh in &topology.shunts {
            if let Some(k) = topology.node_of(sh.node, n) {
                y[(k, k)] += sh.y;
            }
        }
        y
    }

    /// Stamp the in-service branches with the parameters `params(branch)` = [r, x, b, ratio, angle].
    pub fn stamp_branches(
        &self,
        y: &mut DMatrix<Complex64>,
        topology: &Topology,
        params: impl Fn(&BranchData) -> [f64; 5],
    ) {
        let n = self.n_bus();
        for (i, br) in self.branches.iter().enumerate() {
            if !br.in_service || topology.tripped.contains(&i) {
                continue;
            }
            let [r, x, b, ratio, angle] = params(br);
            match topology.splits.iter().position(|s| s.branch == i) {
                None => stamp(y, br.from, br.to, branch_admittances(r, x, b, ratio, angle)),
                Some(p) => {
                    let f = topology.splits[p].fraction;
                    let node = n + p;
                    let first = branch_admittances(r * f, x * f, b * f, 0.0, 0.0);
                    let second =
                        branch_admittances(r * (1.0 - f), x * (1.0 - f), b * (1.0 - f), 0.0, 0.0);
                    stamp(y, br.from, node, first);
                    stamp(y, node, br.to, second);
                }
            }
        }
    }
}

/// Add a branch's (Yff, Yft, Ytf, Ytt) between nodes f and t.
fn stamp(y: &mut DMatrix<Complex64>, f: usize, t: usize, a: [Complex64; 4]) {
    y[(f, f)] += a[0];
    y[(f, t)] += a[1];
    y[(t, f)] += a[2];
    y[(t, t)] += a[3];
}

/// Salient one-axis stator as a Norton equivalent in the network frame (derivation: with the rotor
/// frame `x_dq = x·e^{−j(δ−π/2)}`, `Id = (E'q − Vq)/X'd`, `Iq = Vd/Xq` give
/// `I_dq = E'q/X'd − Y_g·V_dq + j·c·conj(V_dq)`), returning `(Y_g, c)`:
/// `Y_g = −j·(1/X'd + 1/Xq)/2`, `c = (1/Xq − 1/X'd)/2`. In the network frame the last term is
/// `j·c·conj(V)·e^{j2(δ−π/2)}`, iterated as a correction. For Xq = X'd (one-axis, classical)
/// `c = 0` and `Y_g = 1/(jX'd)`.
pub fn salient_split(xd_prime: f64, xq: f64) -> (Complex64, f64) {
    let yg = Complex64::new(0.0, -(1.0 / xd_prime + 1.0 / xq) / 2.0);
    (yg, (1.0 / xq - 1.0 / xd_prime) / 2.0)
}

/// A factored `Y_aug` and the fixed-point iteration on the nonlinear injections.
#[derive(Debug, Clone)]
pub struct NetworkSolver {
    lu: LU<Complex64, Dyn, Dyn>,
    rhs: DVector<Complex64>,
    next: DVector<Complex64>,
    options: NetworkOptions,
}

impl NetworkSolver {
    /// Factor `y_aug`.
    pub fn new(y_aug: DMatrix<Complex64>, options: NetworkOptions) -> Result<Self, NetworkError> {
        let n = y_aug.nrows();
        let lu = y_aug.lu();
        if !lu.is_invertible() || !lu.u().diagonal().iter().all(|d| d.norm() > 1e-14) {
            return Err(NetworkError::Singular);
        }
        Ok(Self {
            lu,
            rhs: DVector::from_element(n, ZERO),
            next: DVector::from_element(n, ZERO),
            options,
        })
    }

    /// Number of nodes.
    pub fn size(&self) -> usize {
        self.rhs.len()
    }

    /// Solve `Y_aug·V = source − correction(V)` into `v`; `correction(v, out)` adds the nonlinear
    /// currents drawn at `v` into `out` (zeroed first). Returns the number of linear solves.
    pub fn solve(
        &mut self,
        source: &[Complex64],
        mut correction: impl FnMut(&[Complex64], &mut [Complex64]),
        v: &mut [Complex64],
    ) -> Result<usize, NetworkError> {
        let n = self.size();
        self.next.as_mut_slice().copy_from_slice(&source[..n]);
        if !self.lu.solve_mut(&mut self.next) {
            return Err(NetworkError::Singular);
        }
        v[..n].copy_from_slice(self.next.as_slice());
        let mut change = f64::INFINITY;
        for iteration in 1..=self.options.max_iterations {
            self.rhs.fill(ZERO);
            correction(&v[..n], self.rhs.as_mut_slice());
            for k in 0..n {
                self.next[k] = source[k] - self.rhs[k];
            }
            if !self.lu.solve_mut(&mut self.next) {
                return Err(NetworkError::Singular);
            }
            change = 0.0;
            for k in 0..n {
                change = change.max((self.next[k] - v[k]).norm());
                v[k] = self.next[k];
            }
            if !change.is_finite() {
                return Err(NetworkError::Diverged);
            }
            if change < self.options.tolerance_pu {
                return Ok(iteration + 1);
            }
        }
        Err(NetworkError::NotConverged {
            iterations: self.options.max_iterations,
            change_pu: change,
        })
    }
}

/// Driving-point impedance `[Y⁻¹]_kk` of node `k` (Thevenin impedance seen there), for the
/// sequence networks of unbalanced faults (reconstruction.md §5).
pub fn driving_point_impedance(y: DMatrix<Complex64>, k: usize) -> Result<Complex64, NetworkError> {
    let n = y.nrows();
    let lu = y.lu();
    let mut e = DVector::from_element(n, ZERO);
    e[k] = Complex64::new(1.0, 0.0);
    if !lu.solve_mut(&mut e) || !e[k].re.is_finite() || !e[k].im.is_finite() {
        return Err(NetworkError::Singular);
    }
    Ok(e[k])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::power::case::load_case;
    use crate::power::powerflow::ybus;

    #[test]
    fn base_admittance_equals_the_power_flow_ybus() {
        let case = load_case("ne39-pai").expect("case");
        let net = NetworkModel::from_case(&case);
        let y = net.admittance(&Topology::default());
        let y0 = ybus(&case);
        assert!((y - y0).iter().all(|d| d.norm() < 1e-12));
    }

    #[test]
    fn split_line_at_its_middle_is_two_halves() {
        let case = load_case("ne39-pai").expect("case");
        let net = NetworkModel::from_case(&case);
        let br = net.find_branch(16, 19).expect("line 16-19");
        let topo = Topology {
            splits: vec![Split {
                branch: br,
                fraction: 0.5,
                id: 7,
            }],
            ..Topology::default()
        };
        let y = net.admittance(&topo);
        assert_eq!(y.nrows(), 40);
        let node = topo.node_of(FaultNode::Split(7), 39).expect("node");
        assert_eq!(node, 39);
        let b = &net.branches[br];
        let half = Complex64::new(1.0, 0.0) / Complex64::new(b.r / 2.0, b.x / 2.0);
        assert!((y[(b.from, node)] + half).norm() < 1e-9);
        assert!((y[(node, b.to)] + half).norm() < 1e-9);
        // F carries the charging of both halves: B/4 + B/4.
        assert!((y[(node, node)] - 2.0 * half - Complex64::new(0.0, b.b / 2.0)).norm() < 1e-9);
    }

    #[test]
    fn fixed_point_solves_a_nonlinear_injection() {
        // One node to ground through y = 1 − 10j, source 1 + 0j, and a constant-power load
        // of 0.1 pu linearised at V = 1 (admittance 0.1 in Y, correction conj(S/V) − 0.1·V).
        let y = DMatrix::from_element(1, 1, Complex64::new(1.1, -10.0));
        let mut s = NetworkSolver::new(y, NetworkOptions::default()).expect("factor");
        let mut v = [ZERO];
        let src = [Complex64::new(10.0, 0.0)];
        let load = Complex64::new(0.1, 0.0);
        let iters = s
            .solve(
                &src,
                |v, out| out[0] += (load / v[0]).conj() - Complex64::new(0.1, 0.0) * v[0],
                &mut v,
            )
            .expect("converges");
        let y_net = Complex64::new(1.0, -10.0);
        let residual = y_net * v[0] + (load / v[0]).conj() - src[0];
        assert!(residual.norm() < 1e-9, "{residual}");
        assert!(iters < 10, "{iters}");
    }

    #[test]
    fn divergence_is_an_error_not_a_nan() {
        let y = DMatrix::from_element(1, 1, Complex64::new(0.0, -1.0));
        let mut s = NetworkSolver::new(
            y,
            NetworkOptions {
                tolerance_pu: 1e-10,
                max_iterations: 30,
            },
        )
        .expect("factor");
        let mut v = [ZERO];
        // A correction with gain 3: the iteration cannot contract.
        let r = s.solve(
            &[Complex64::new(1.0, 0.0)],
            |v, out| out[0] += Complex64::new(0.0, -3.0) * v[0],
            &mut v,
        );
        assert!(r.is_err(), "{r:?}");
    }

    #[test]
    fn singular_matrix_is_reported() {
        let y = DMatrix::from_element(2, 2, Complex64::new(1.0, 0.0));
        assert!(matches!(
            NetworkSolver::new(y, NetworkOptions::default()),
            Err(NetworkError::Singular)
        ));
    }
}
