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
//!   generators' `1/(jX'd)` (one-axis "paper form" and classical: E'q behind X'd, docs/model.md §P2;
//!   the salient variant its rotation-invariant part, see [`salient_split`]), motors'
//!   `1/(Rs + jX')` scaled to the system base (E' behind Rs + jX', docs/model.md §D3),
//!   constant-impedance loads and motor-compensation shunts (docs/model.md §D4), and for every
//!   nonlinear static load the impedance it presents at the power-flow voltage. (Measured: that
//!   secant admittance needs fewer iterations during faults than the analytic part of the current's
//!   derivative at V0, which is exact only near V0.)
//! - `I_src` = Norton source currents of the machines (functions of the states only).
//! - `I_corr(V)` = what the nonlinear parts draw beyond the admittance put into `Y_aug`:
//!   constant-power (switched to Z below 0.7 pu) and exciting-current loads, and the saliency term
//!   of salient generators. It is zero at the power-flow solution, so the operating point solves
//!   in one linear solve.
//!
//! The nonlinear part is iterated by fixed point (Gauss–Jacobi on the injections with the factored
//! `Y_aug`): `V_{k+1} = Y_aug⁻¹·(I_src − I_corr(V_k))`, warm-started from the previous solution of
//! the same matrix (cold start `V_0 = Y_aug⁻¹·I_src` after every refactorisation): deterministic
//! for a given history; two histories that reach the same states agree within the tolerance.
//! Converged when `max |V_{k+1} − V_k| < tolerance` (default 1e-10 pu, [`NetworkOptions`]). The
//! contraction factor is the size of `Y_aug⁻¹·∂I_corr/∂V`, small here because `Y_aug` already
//! carries the nonlinear loads' first-order behaviour (measured on `ne39-paper`, `fault-bus16` in
//! `avr`: 3.5 linear solves per network solution on average with the warm start, 6.4 with cold
//! starts). A network that does not converge, or whose matrix is singular, is a [`NetworkError`],
//! never a NaN.
//!
//! # Why a dense LU, Kron-reduced
//! 39 (+ one node per split line) complex nodes, reduced to those with machines, motors or
//! nonlinear loads ([`NetworkSolver`]): 10 on `ne39-pai`, 35 on `ne39-paper`. A dense LU is done
//! once per topology change; each solve afterwards costs m² complex multiply-adds (m the reduced
//! size), no allocation, with the factors in contiguous split real/imaginary arrays
//! ([`super::dense::ComplexLu`]: nalgebra's solve bit for bit, vectorised). A much larger
//! case would want a sparse factorisation.

use crate::numeric::math;
use nalgebra::{Complex, DMatrix, DVector};
use thiserror::Error;

use super::case::Case;
use super::dense::ComplexLu;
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

/// A factored `Y_aug`, Kron-reduced to the nodes that carry sources or nonlinear injections, and
/// the fixed-point iteration on the nonlinear injections.
///
/// # Reduction
/// With the kept nodes k (machines, motors, nonlinear loads) and the eliminated ones e (passive
/// buses, fault nodes): `Y_red = Y_kk − Y_ke·Y_ee⁻¹·Y_ek` is solved for `V_k`; the eliminated
/// voltages follow as `V_e = −Y_ee⁻¹·Y_ek·V_k` ([`NetworkSolver::expand`]), computed only when
/// outputs are wanted. On `ne39-pai` this is a 10 × 10 system instead of 39 × 39. Vectors passed in
/// and out are always indexed by the full node numbering; between [`NetworkSolver::expand`] calls the
/// eliminated entries of `v` are stale.
#[derive(Debug, Clone)]
pub struct NetworkSolver {
    n: usize,
    kept: Vec<usize>,
    eliminated: Vec<usize>,
    lu: ComplexLu,
    /// `−Y_ee⁻¹·Y_ek` (eliminated × kept), row-major (one eliminated node's row contiguous).
    recover: Vec<Complex64>,
    next: DVector<Complex64>,
    out: Vec<Complex64>,
    options: NetworkOptions,
    /// Whether `v` given to [`NetworkSolver::solve`] holds the previous solution of this matrix.
    warm: bool,
}

fn factor(
    y: DMatrix<Complex64>,
) -> Result<nalgebra::linalg::LU<Complex64, nalgebra::Dyn, nalgebra::Dyn>, NetworkError> {
    let lu = y.lu();
    if !lu.is_invertible() || !lu.u().diagonal().iter().all(|d| math::abs(d) > 1e-14) {
        return Err(NetworkError::Singular);
    }
    Ok(lu)
}

impl NetworkSolver {
    /// Factor `y_aug` without reduction (every node kept).
    pub fn new(y_aug: DMatrix<Complex64>, options: NetworkOptions) -> Result<Self, NetworkError> {
        let all: Vec<usize> = (0..y_aug.nrows()).collect();
        Self::reduced(y_aug, &all, options)
    }

    /// Factor `y_aug` reduced to the nodes `kept` (sources and nonlinear injections must lie
    /// there only); indices out of range are ignored.
    pub fn reduced(
        y_aug: DMatrix<Complex64>,
        kept: &[usize],
        options: NetworkOptions,
    ) -> Result<Self, NetworkError> {
        let n = y_aug.nrows();
        let mut keep = vec![false; n];
        for &k in kept.iter().filter(|&&k| k < n) {
            keep[k] = true;
        }
        let kept: Vec<usize> = (0..n).filter(|&k| keep[k]).collect();
        let eliminated: Vec<usize> = (0..n).filter(|&k| !keep[k]).collect();
        let m = kept.len();
        let (lu, recover) = if eliminated.is_empty() {
            (factor(y_aug)?, DMatrix::from_element(0, m, ZERO))
        } else {
            let y_kk = y_aug.select_rows(kept.iter()).select_columns(kept.iter());
            let y_ke = y_aug
                .select_rows(kept.iter())
                .select_columns(eliminated.iter());
            let y_ek = y_aug
                .select_rows(eliminated.iter())
                .select_columns(kept.iter());
            let y_ee = y_aug
                .select_rows(eliminated.iter())
                .select_columns(eliminated.iter());
            let lu_ee = factor(y_ee)?;
            let recover = -lu_ee.solve(&y_ek).ok_or(NetworkError::Singular)?;
            let y_red = y_kk + y_ke * &recover;
            (factor(y_red)?, recover)
        };
        let lu = ComplexLu::from_lu(&lu);
        let recover = (0..recover.nrows())
            .flat_map(|r| (0..m).map(move |c| (r, c)))
            .map(|(r, c)| recover[(r, c)])
            .collect();
        Ok(Self {
            n,
            kept,
            eliminated,
            lu,
            recover,
            next: DVector::from_element(m, ZERO),
            out: vec![ZERO; n],
            options,
            warm: false,
        })
    }

    /// Number of nodes (full numbering).
    pub fn size(&self) -> usize {
        self.n
    }

    /// Whether the next [`NetworkSolver::solve`] warm-starts from the `v` it is given.
    pub fn is_warm(&self) -> bool {
        self.warm
    }

    /// Set the warm-start flag (restoring a saved plant).
    pub fn set_warm(&mut self, warm: bool) {
        self.warm = warm;
    }

    /// Number of unknowns after the reduction.
    pub fn reduced_size(&self) -> usize {
        self.kept.len()
    }

    /// Fill the eliminated entries of `v` from the kept ones.
    pub fn expand(&self, v: &mut [Complex64]) {
        let m = self.kept.len();
        for (row, &e) in self.recover.chunks_exact(m).zip(&self.eliminated) {
            let mut acc = ZERO;
            for (y, &k) in row.iter().zip(&self.kept) {
                acc += y * v[k];
            }
            v[e] = acc;
        }
    }

    /// One linear solve of `Y_red·V_k = rhs_k` (in `self.next`).
    fn linear(&mut self) -> Result<(), NetworkError> {
        if !self.lu.solve_mut(self.next.as_mut_slice()) {
            return Err(NetworkError::Singular);
        }
        if self
            .next
            .iter()
            .any(|c| !(c.re.is_finite() && c.im.is_finite()))
        {
            return Err(NetworkError::Diverged);
        }
        Ok(())
    }

    /// Solve the linear network `Y_aug·V = source` into `v` (no nonlinear injections).
    pub fn solve_linear(
        &mut self,
        source: &[Complex64],
        v: &mut [Complex64],
    ) -> Result<usize, NetworkError> {
        for (i, &k) in self.kept.iter().enumerate() {
            self.next[i] = source[k];
        }
        self.linear()?;
        for (i, &k) in self.kept.iter().enumerate() {
            v[k] = self.next[i];
        }
        Ok(1)
    }

    /// Solve `Y_aug·V = source − correction(V)` into `v`; `correction(v, out)` adds the nonlinear
    /// currents drawn at `v` into `out` (zeroed first). Returns the number of linear solves.
    pub fn solve(
        &mut self,
        source: &[Complex64],
        mut correction: impl FnMut(&[Complex64], &mut [Complex64]),
        v: &mut [Complex64],
    ) -> Result<usize, NetworkError> {
        let warm = self.warm
            && self
                .kept
                .iter()
                .all(|&k| v[k].re.is_finite() && v[k].im.is_finite());
        self.warm = false;
        if !warm {
            self.solve_linear(source, v)?;
        }
        // `max |ΔV| < tolerance` decided without a `hypot` per node where |ΔV|² is clearly on one
        // side of tolerance² (margin 1e-9, far above the rounding of either): the same decision.
        let tol = self.options.tolerance_pu;
        let (below, above) = (tol * tol * (1.0 - 1e-9), tol * tol * (1.0 + 1e-9));
        let mut change = f64::INFINITY;
        for iteration in 1..=self.options.max_iterations {
            self.out.fill(ZERO);
            correction(&v[..self.n], &mut self.out);
            for (i, &k) in self.kept.iter().enumerate() {
                self.next[i] = source[k] - self.out[k];
            }
            self.linear()?;
            let mut converged = true;
            let mut finite = true;
            for (i, &k) in self.kept.iter().enumerate() {
                let d = self.next[i] - v[k];
                let q = d.norm_sqr();
                finite &= d.re.is_finite() && d.im.is_finite();
                if q >= below && (q > above || math::abs(d) >= tol) {
                    converged = false;
                }
                if iteration == self.options.max_iterations {
                    change = if i == 0 {
                        math::abs(d)
                    } else {
                        change.max(math::abs(d))
                    };
                }
                v[k] = self.next[i];
            }
            if !finite {
                return Err(NetworkError::Diverged);
            }
            if converged {
                self.warm = true;
                return Ok(iteration + usize::from(!warm));
            }
        }
        Err(NetworkError::NotConverged {
            iterations: self.options.max_iterations,
            change_pu: change,
        })
    }
}

/// Driving-point impedance `[Y⁻¹]_kk` of node `k` (Thevenin impedance seen there), for the
/// sequence networks of unbalanced faults (docs/model.md §D5).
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
        assert!((y - y0).iter().all(|d| math::abs(d) < 1e-12));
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
        assert!(math::abs(y[(b.from, node)] + half) < 1e-9);
        assert!(math::abs(y[(node, b.to)] + half) < 1e-9);
        // F carries the charging of both halves: B/4 + B/4.
        assert!(math::abs(y[(node, node)] - 2.0 * half - Complex64::new(0.0, b.b / 2.0)) < 1e-9);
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
        assert!(math::abs(residual) < 1e-9, "{residual}");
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
    fn kron_reduction_gives_the_full_solution() {
        let case = load_case("ne39-pai").expect("case");
        let net = NetworkModel::from_case(&case);
        let mut y = net.admittance(&Topology::default());
        // Generator-like shunts at three nodes, sources there.
        let kept = [0usize, 5, 30];
        for &k in &kept {
            y[(k, k)] += Complex64::new(0.0, -20.0);
        }
        let mut src = vec![ZERO; 39];
        src[0] = Complex64::new(3.0, -20.0);
        src[5] = Complex64::new(1.0, -19.0);
        src[30] = Complex64::new(-2.0, -21.0);
        let mut full = NetworkSolver::new(y.clone(), NetworkOptions::default()).expect("full");
        let mut red = NetworkSolver::reduced(y, &kept, NetworkOptions::default()).expect("red");
        assert_eq!(red.reduced_size(), 3);
        let (mut v1, mut v2) = (vec![ZERO; 39], vec![ZERO; 39]);
        full.solve_linear(&src, &mut v1).expect("solves");
        red.solve_linear(&src, &mut v2).expect("solves");
        red.expand(&mut v2);
        let err = v1
            .iter()
            .zip(&v2)
            .map(|(a, b)| math::abs(a - b))
            .fold(0.0, f64::max);
        assert!(err < 1e-12, "{err}");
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
