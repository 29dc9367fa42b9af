//! Continuous linear time-invariant systems `dx/dt = A·x + B·u`, `y = C·x + D·u`, their series
//! connection, and their exact discretisation under a zero-order hold of the input.

use nalgebra::{DMatrix, DVector};

/// A continuous-time state-space system with one input and one output (SISO), which is all the
/// controllers of this project need.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// n×n.
    pub a: DMatrix<f64>,
    /// n×1.
    pub b: DVector<f64>,
    /// 1×n (stored as a vector).
    pub c: DVector<f64>,
    /// Direct feedthrough.
    pub d: f64,
}

/// Shape problems in a state-space description.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum LtiError {
    /// Dimensions do not agree.
    #[error("state-space dimensions disagree: {0}")]
    Shape(String),
    /// A non-finite entry.
    #[error("state-space matrix {0} has a non-finite entry")]
    NonFinite(&'static str),
}

impl StateSpace {
    /// Build and check shapes and finiteness.
    pub fn new(
        a: DMatrix<f64>,
        b: DVector<f64>,
        c: DVector<f64>,
        d: f64,
    ) -> Result<Self, LtiError> {
        let n = a.nrows();
        if a.ncols() != n || b.len() != n || c.len() != n {
            return Err(LtiError::Shape(format!(
                "A is {}×{}, B has {} rows, C has {} columns",
                a.nrows(),
                a.ncols(),
                b.len(),
                c.len()
            )));
        }
        for (name, ok) in [
            ("A", a.iter().all(|x| x.is_finite())),
            ("B", b.iter().all(|x| x.is_finite())),
            ("C", c.iter().all(|x| x.is_finite())),
            ("D", d.is_finite()),
        ] {
            if !ok {
                return Err(LtiError::NonFinite(name));
            }
        }
        Ok(Self { a, b, c, d })
    }

    /// A pure gain (no state).
    pub fn gain(k: f64) -> Self {
        Self {
            a: DMatrix::zeros(0, 0),
            b: DVector::zeros(0),
            c: DVector::zeros(0),
            d: k,
        }
    }

    /// The order (number of states).
    pub fn order(&self) -> usize {
        self.a.nrows()
    }

    /// `other ∘ self`: the output of `self` feeds `other`.
    pub fn then(&self, other: &StateSpace) -> StateSpace {
        let (n1, n2) = (self.order(), other.order());
        let n = n1 + n2;
        let mut a = DMatrix::zeros(n, n);
        a.view_mut((0, 0), (n1, n1)).copy_from(&self.a);
        a.view_mut((n1, n1), (n2, n2)).copy_from(&other.a);
        // x2' = A2 x2 + B2 (C1 x1 + D1 u)
        let coupling = &other.b * self.c.transpose();
        a.view_mut((n1, 0), (n2, n1)).copy_from(&coupling);
        let mut b = DVector::zeros(n);
        b.rows_mut(0, n1).copy_from(&self.b);
        b.rows_mut(n1, n2).copy_from(&(&other.b * self.d));
        let mut c = DVector::zeros(n);
        c.rows_mut(0, n1).copy_from(&(&self.c * other.d));
        c.rows_mut(n1, n2).copy_from(&other.c);
        StateSpace {
            a,
            b,
            c,
            d: self.d * other.d,
        }
    }

    /// Whether every eigenvalue of A has a negative real part.
    pub fn is_stable(&self) -> bool {
        self.a.complex_eigenvalues().iter().all(|l| l.re < 0.0)
    }

    /// The largest real part of the eigenvalues of A (−∞ for a static gain).
    pub fn spectral_abscissa(&self) -> f64 {
        self.a
            .complex_eigenvalues()
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Exact discretisation over a step `h` with the input held: `x⁺ = Φ·x + Γ·u`, from the
    /// exponential of the augmented matrix `[[A, B], [0, 0]]·h` (Van Loan's construction).
    pub fn zoh(&self, h: f64) -> Discrete {
        let n = self.order();
        let mut m = DMatrix::zeros(n + 1, n + 1);
        m.view_mut((0, 0), (n, n)).copy_from(&(&self.a * h));
        m.view_mut((0, n), (n, 1)).copy_from(&(&self.b * h));
        let e = m.exp();
        Discrete {
            h,
            phi: e.view((0, 0), (n, n)).into_owned(),
            gamma: e.view((0, n), (n, 1)).column(0).into_owned(),
        }
    }
}

/// A system discretised for one step size.
#[derive(Debug, Clone, PartialEq)]
pub struct Discrete {
    /// The step (s).
    pub h: f64,
    /// State transition over h.
    pub phi: DMatrix<f64>,
    /// Input response over h.
    pub gamma: DVector<f64>,
}

impl Discrete {
    /// `x ← Φ·x + Γ·u`, in place through a scratch vector (no allocation).
    pub fn advance(&self, x: &mut DVector<f64>, u: f64, scratch: &mut DVector<f64>) {
        scratch.gemv(1.0, &self.phi, x, 0.0);
        scratch.axpy(u, &self.gamma, 1.0);
        std::mem::swap(x, scratch);
    }
}

/// Discretisations kept by exact step size (the bits of h), the most recent `capacity`: masters
/// that compute h = t_next − t send a few values one ulp apart, and each must get its own exact
/// Φ(h) (a restored state then reproduces the trajectory bit for bit whatever was cached before).
#[derive(Debug, Clone)]
pub struct ByStep<T> {
    entries: Vec<(u64, T)>,
    next: usize,
    capacity: usize,
}

impl<T> ByStep<T> {
    /// An empty cache of `capacity` (≥ 1) step sizes.
    pub fn new(capacity: usize) -> Self {
        Self {
            entries: Vec::new(),
            next: 0,
            capacity: capacity.max(1),
        }
    }

    /// The entry for step `h`, made by `make` if it is not kept (replacing the oldest when full).
    pub fn get_or_make(&mut self, h: f64, make: impl FnOnce() -> T) -> &T {
        let key = h.to_bits();
        if let Some(i) = self.entries.iter().position(|(k, _)| *k == key) {
            return &self.entries[i].1;
        }
        let entry = (key, make());
        let i = if self.entries.len() < self.capacity {
            self.entries.push(entry);
            self.entries.len() - 1
        } else {
            let i = self.next;
            self.entries[i] = entry;
            self.next = (i + 1) % self.capacity;
            i
        };
        &self.entries[i].1
    }

    /// Forget every entry.
    pub fn clear(&mut self) {
        self.entries.clear();
        self.next = 0;
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn by_step_keeps_the_most_recent_step_sizes_by_their_bits() {
        let mut c = super::ByStep::new(2);
        let made = std::cell::Cell::new(0);
        let mut get = |h: f64| {
            *c.get_or_make(h, || {
                made.set(made.get() + 1);
                2.0 * h
            })
        };
        assert_eq!(get(0.1), 0.2);
        assert_eq!(get(0.1), 0.2);
        let one_ulp = f64::from_bits(0.1f64.to_bits() + 1);
        get(one_ulp);
        get(0.3); // replaces 0.1, the oldest
        get(0.1);
        assert_eq!(made.get(), 4, "0.1 twice, its neighbour, 0.3");
    }

    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn zoh_of_a_first_order_lag_is_exact() {
        // dx/dt = −a x + b u: x(h) = e^{−ah} x0 + (b/a)(1 − e^{−ah}) u.
        let (a, b, h) = (3.0, 2.0, 0.1);
        let s = StateSpace::new(
            DMatrix::from_element(1, 1, -a),
            DVector::from_element(1, b),
            DVector::from_element(1, 1.0),
            0.0,
        )
        .unwrap();
        let d = s.zoh(h);
        assert_relative_eq!(
            d.phi[(0, 0)],
            crate::numeric::math::exp(-a * h),
            max_relative = 1e-14
        );
        assert_relative_eq!(
            d.gamma[0],
            b / a * (1.0 - crate::numeric::math::exp(-a * h)),
            max_relative = 1e-14
        );
    }

    #[test]
    fn zoh_of_an_oscillator_rotates() {
        // x'' = −w² x: Φ = [[cos wh, sin wh / w], [−w sin wh, cos wh]].
        let w: f64 = 2.0;
        let h = 0.3;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, 0.0]);
        let s = StateSpace::new(a, DVector::zeros(2), DVector::zeros(2), 0.0).unwrap();
        let d = s.zoh(h);
        assert_relative_eq!(
            d.phi[(0, 0)],
            crate::numeric::math::cos(w * h),
            epsilon = 1e-14
        );
        assert_relative_eq!(
            d.phi[(0, 1)],
            crate::numeric::math::sin(w * h) / w,
            epsilon = 1e-14
        );
        assert_relative_eq!(
            d.phi[(1, 0)],
            -w * crate::numeric::math::sin(w * h),
            epsilon = 1e-14
        );
    }

    #[test]
    fn series_connection_multiplies_dc_gains() {
        let lag = |k: f64, t: f64| {
            StateSpace::new(
                DMatrix::from_element(1, 1, -1.0 / t),
                DVector::from_element(1, 1.0 / t),
                DVector::from_element(1, k),
                0.0,
            )
            .unwrap()
        };
        let s = lag(2.0, 0.5).then(&lag(3.0, 0.2));
        // DC gain = D − C A⁻¹ B.
        let ainv = s.a.clone().try_inverse().unwrap();
        let dc = s.d - (s.c.transpose() * ainv * &s.b)[0];
        assert_relative_eq!(dc, 6.0, max_relative = 1e-12);
        assert!(s.is_stable());
    }

    #[test]
    fn rejects_bad_shapes_and_nan() {
        assert!(matches!(
            StateSpace::new(
                DMatrix::zeros(2, 2),
                DVector::zeros(1),
                DVector::zeros(2),
                0.0
            ),
            Err(LtiError::Shape(_))
        ));
        assert_eq!(
            StateSpace::new(
                DMatrix::zeros(1, 1),
                DVector::zeros(1),
                DVector::zeros(1),
                f64::NAN
            ),
            Err(LtiError::NonFinite("D"))
        );
    }
}
