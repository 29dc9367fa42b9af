//! GENROU: round-rotor synchronous machine with quadratic saturation (PSS/E Model Library,
//! "GENROU"), six states δ, ω, E'q, E'd, ψkd, ψkq; X''q = X''d as PSS/E assumes.
//!
//! Equations (machine base; the form of ANDES 2.0's `GENROU`, whose initialisation ANDES
//! reports identical to PSS/E's):
//! - γd1 = (X''d − Xl)/(X'd − Xl), γq1 = (X''q − Xl)/(X'q − Xl), γd2 = (X'd − X''d)/(X'd − Xl)²,
//!   γq2 = (X'q − X''q)/(X'q − Xl)², γqd = (Xq − Xl)/(Xd − Xl);
//! - sub-transient flux ψ''d = γd1·E'q + (1 − γd1)·ψkd, ψ''q = γq1·E'd + (1 − γq1)·ψkq;
//! - saturation Se(ψ'') = B·(ψ'' − A)²/ψ'' above A ([`quadratic_saturation`], S(1.0), S(1.2));
//! - XadIfd = E'q + (Xd − X'd)·(γd1·Id − γd2·ψkd + γd2·E'q) + Se·ψ''d;
//!   XaqI1q = E'd + (Xq − X'q)·(γq2·E'd − γq2·ψkq − γq1·Iq) + Se·γqd·ψ''q;
//! - T'd0·dE'q/dt = Efd − XadIfd; T'q0·dE'd/dt = −XaqI1q;
//!   T''d0·dψkd/dt = E'q − ψkd − (X'd − Xl)·Id; T''q0·dψkq/dt = E'd − ψkq + (X'q − Xl)·Iq;
//! - stator: (vd + j·vq) = (ψ''q + j·ψ''d) − (Ra + j·X''d)·(Id + j·Iq), the dq frame turned by
//!   δ − π/2 from the network's;
//! - 2H·dω/dt = Tm − Te − D·(ω − 1), Te = ψ''d·Iq + ψ''q·Id; dδ/dt = 2π·f·(ω − 1).
//!
//! Difference from PSS/E, measured in docs/cases.md: PSS/E multiplies the sub-transient flux by
//! the speed in the stator equation and takes Tm = Pm/ω; ANDES, and this model, do neither (the
//! speed deviations of a stable swing are below 1 %).

use crate::numeric::math;
use crate::power::devices::slot::{ParamError, SlotInitError, expect_params};
use crate::power::powerflow::Complex64;

/// GENROU's parameters in the order of its `.dyr` record (machine base).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct GenrouParams {
    /// T'd0 (s).
    pub td0_prime: f64,
    /// T''d0 (s).
    pub td0_second: f64,
    /// T'q0 (s).
    pub tq0_prime: f64,
    /// T''q0 (s).
    pub tq0_second: f64,
    /// Inertia H (s).
    pub h: f64,
    /// Damping D (pu torque / pu speed).
    pub d: f64,
    /// Xd (pu).
    pub xd: f64,
    /// Xq (pu).
    pub xq: f64,
    /// X'd (pu).
    pub xd_prime: f64,
    /// X'q (pu).
    pub xq_prime: f64,
    /// X''d = X''q (pu).
    pub xd_second: f64,
    /// Leakage Xl (pu).
    pub xl: f64,
    /// Saturation at 1.0 pu flux S(1.0).
    pub s10: f64,
    /// Saturation at 1.2 pu flux S(1.2).
    pub s12: f64,
}

impl GenrouParams {
    /// From a `.dyr` record's parameters (14 values) and the generator's source resistance.
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        expect_params("GENROU", p, 14, 14)?;
        let g = Self {
            td0_prime: p[0],
            td0_second: p[1],
            tq0_prime: p[2],
            tq0_second: p[3],
            h: p[4],
            d: p[5],
            xd: p[6],
            xq: p[7],
            xd_prime: p[8],
            xq_prime: p[9],
            xd_second: p[10],
            xl: p[11],
            s10: p[12],
            s12: p[13],
        };
        g.check()?;
        Ok(g)
    }

    fn check(&self) -> Result<(), ParamError> {
        let bad = |m: String| Err(ParamError { message: m });
        for (name, v) in [
            ("T'd0", self.td0_prime),
            ("T''d0", self.td0_second),
            ("T'q0", self.tq0_prime),
            ("T''q0", self.tq0_second),
            ("H", self.h),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return bad(format!("GENROU {name} = {v}: must be positive"));
            }
        }
        if !(self.xd >= self.xd_prime
            && self.xd_prime >= self.xd_second
            && self.xq >= self.xq_prime
            && self.xq_prime >= self.xd_second
            && self.xd_second >= self.xl
            && self.xl >= 0.0)
        {
            return bad(format!(
                "GENROU reactances must satisfy Xd ≥ X'd ≥ X''d ≥ Xl ≥ 0 and Xq ≥ X'q ≥ X''d: \
                 Xd {} X'd {} X''d {} Xl {} Xq {} X'q {}",
                self.xd, self.xd_prime, self.xd_second, self.xl, self.xq, self.xq_prime
            ));
        }
        if self.xd_prime == self.xl || self.xq_prime == self.xl || self.xd == self.xl {
            return bad("GENROU: X'd, X'q and Xd must exceed Xl".into());
        }
        if !(self.d.is_finite() && self.s10 >= 0.0 && self.s12 >= 0.0) {
            return bad(format!(
                "GENROU D {} S(1.0) {} S(1.2) {}: D finite, saturation factors ≥ 0",
                self.d, self.s10, self.s12
            ));
        }
        Ok(())
    }
}

/// The quadratic saturation through (1.0, S(1.0)) and (1.2, S(1.2)): `(A, B)` of
/// `Se(x) = B·(x − A)²/x` for x > A. No saturation (B = 0) where either factor is 0.
pub fn quadratic_saturation(s10: f64, s12: f64) -> (f64, f64) {
    if s10 <= 0.0 || s12 <= 0.0 {
        return (1.0, 0.0);
    }
    let a = (s10 * 1.0 / (s12 * 1.2)).sqrt();
    if a == 1.0 {
        return (1.0, 0.0);
    }
    let sat_a = 1.2 - (1.0 - 1.2) / (a - 1.0);
    let sat_b = s12 * 1.2 * (a - 1.0) * (a - 1.0) / ((1.0 - 1.2) * (1.0 - 1.2));
    (sat_a, sat_b)
}

/// A GENROU machine: its parameters, source resistance and the constants derived from them.
#[derive(Debug, Clone, PartialEq)]
pub struct Genrou {
    /// Its parameters.
    pub p: GenrouParams,
    /// Armature resistance Ra (PSS/E: ZSORCE's R) (pu).
    pub ra: f64,
    /// Nominal frequency (Hz).
    pub f_hz: f64,
    gd1: f64,
    gq1: f64,
    gd2: f64,
    gq2: f64,
    gqd: f64,
    sat: (f64, f64),
}

/// Indices of GENROU's states.
pub mod state {
    /// Rotor angle δ (rad).
    pub const DELTA: usize = 0;
    /// Speed ω (pu).
    pub const OMEGA: usize = 1;
    /// E'q (pu).
    pub const EQ1: usize = 2;
    /// E'd (pu).
    pub const ED1: usize = 3;
    /// ψkd (pu).
    pub const PSIKD: usize = 4;
    /// ψkq (pu).
    pub const PSIKQ: usize = 5;
}

impl Genrou {
    /// The machine from its parameters.
    pub fn new(p: GenrouParams, ra: f64, f_hz: f64) -> Self {
        let xl = p.xl;
        Self {
            gd1: (p.xd_second - xl) / (p.xd_prime - xl),
            gq1: (p.xd_second - xl) / (p.xq_prime - xl),
            gd2: (p.xd_prime - p.xd_second) / ((p.xd_prime - xl) * (p.xd_prime - xl)),
            gq2: (p.xq_prime - p.xd_second) / ((p.xq_prime - xl) * (p.xq_prime - xl)),
            gqd: (p.xq - xl) / (p.xd - xl),
            sat: quadratic_saturation(p.s10, p.s12),
            p,
            ra,
            f_hz,
        }
    }

    /// State names.
    pub fn state_names(&self) -> Vec<&'static str> {
        vec!["delta", "omega", "Eq1", "Ed1", "psikd", "psikq"]
    }

    /// The source impedance Ra + jX''d (machine base).
    pub fn source_impedance(&self) -> Complex64 {
        Complex64::new(self.ra, self.p.xd_second)
    }

    fn flux(&self, x: &[f64]) -> (f64, f64) {
        let psi2d = self.gd1 * x[state::EQ1] + (1.0 - self.gd1) * x[state::PSIKD];
        let psi2q = self.gq1 * x[state::ED1] + (1.0 - self.gq1) * x[state::PSIKQ];
        (psi2d, psi2q)
    }

    fn saturation(&self, psi2d: f64, psi2q: f64) -> f64 {
        let (a, b) = self.sat;
        let psi = math::hypot(psi2d, psi2q);
        if b > 0.0 && psi > a {
            b * (psi - a) * (psi - a) / psi
        } else {
            0.0
        }
    }

    /// The voltage behind the source impedance, network frame.
    pub fn source_voltage(&self, x: &[f64]) -> Complex64 {
        let (psi2d, psi2q) = self.flux(x);
        Complex64::new(psi2q, psi2d)
            * math::polar(1.0, x[state::DELTA] - std::f64::consts::FRAC_PI_2)
    }

    /// (Id, Iq) of a current in the network frame.
    pub fn dq(&self, x: &[f64], i: Complex64) -> (f64, f64) {
        let r = i * math::polar(1.0, std::f64::consts::FRAC_PI_2 - x[state::DELTA]);
        (r.re, r.im)
    }

    /// The field current XadIfd at states `x` and stator current `i` (network frame).
    pub fn xadifd(&self, x: &[f64], i: Complex64) -> f64 {
        let (id, _) = self.dq(x, i);
        let (psi2d, psi2q) = self.flux(x);
        let se = self.saturation(psi2d, psi2q);
        x[state::EQ1]
            + (self.p.xd - self.p.xd_prime)
                * (self.gd1 * id - self.gd2 * x[state::PSIKD] + self.gd2 * x[state::EQ1])
            + se * psi2d
    }

    /// The electrical torque Te.
    pub fn torque(&self, x: &[f64], i: Complex64) -> f64 {
        let (id, iq) = self.dq(x, i);
        let (psi2d, psi2q) = self.flux(x);
        psi2d * iq + psi2q * id
    }

    /// dx/dt at states `x`, stator current `i` (network frame), field voltage and torque.
    pub fn derivatives(&self, x: &[f64], i: Complex64, efd: f64, tm: f64, dx: &mut [f64]) {
        let p = &self.p;
        let (id, iq) = self.dq(x, i);
        let (psi2d, psi2q) = self.flux(x);
        let se = self.saturation(psi2d, psi2q);
        let xadifd = x[state::EQ1]
            + (p.xd - p.xd_prime)
                * (self.gd1 * id - self.gd2 * x[state::PSIKD] + self.gd2 * x[state::EQ1])
            + se * psi2d;
        let xaqi1q = x[state::ED1]
            + (p.xq - p.xq_prime)
                * (self.gq2 * x[state::ED1] - self.gq2 * x[state::PSIKQ] - self.gq1 * iq)
            + se * psi2q * self.gqd;
        let te = psi2d * iq + psi2q * id;
        let w = x[state::OMEGA];
        dx[state::DELTA] = 2.0 * std::f64::consts::PI * self.f_hz * (w - 1.0);
        dx[state::OMEGA] = (tm - te - p.d * (w - 1.0)) / (2.0 * p.h);
        dx[state::EQ1] = (efd - xadifd) / p.td0_prime;
        dx[state::ED1] = -xaqi1q / p.tq0_prime;
        dx[state::PSIKD] =
            (x[state::EQ1] - x[state::PSIKD] - (p.xd_prime - p.xl) * id) / p.td0_second;
        dx[state::PSIKQ] =
            (x[state::ED1] - x[state::PSIKQ] + (p.xq_prime - p.xl) * iq) / p.tq0_second;
    }

    /// Steady state at terminal voltage `v` and current `i` (network frame, machine base): the
    /// states, Efd0 and Tm0. Newton on δ, E'q, E'd, ψkd, ψkq and Efd from the unsaturated
    /// solution (δ on the axis of V + (Ra + jXq)·I).
    pub fn steady_state(
        &self,
        v: Complex64,
        i: Complex64,
    ) -> Result<(Vec<f64>, f64, f64), SlotInitError> {
        let p = &self.p;
        let eq_axis = v + Complex64::new(self.ra, p.xq) * i;
        let delta0 = math::arg(eq_axis);
        // Unsaturated guess.
        let mut x = vec![delta0, 1.0, 0.0, 0.0, 0.0, 0.0];
        let (id, iq) = self.dq(&x, i);
        let e_behind = v + self.source_impedance() * i;
        let e_dq = e_behind * math::polar(1.0, std::f64::consts::FRAC_PI_2 - delta0);
        // e_dq = ψ''q + jψ''d
        x[state::ED1] = (p.xq - p.xq_prime) * iq;
        x[state::PSIKQ] = x[state::ED1] + (p.xq_prime - p.xl) * iq;
        x[state::EQ1] = e_dq.im + (p.xd_prime - p.xd_second) * id;
        x[state::PSIKD] = x[state::EQ1] - (p.xd_prime - p.xl) * id;
        let mut efd = self.xadifd(&x, i);
        let mut u = [x[0], x[2], x[3], x[4], x[5], efd];
        let residual = |u: &[f64; 6]| -> [f64; 6] {
            let xs = [u[0], 1.0, u[1], u[2], u[3], u[4]];
            let mut dx = [0.0; 6];
            self.derivatives(&xs, i, u[5], 0.0, &mut dx);
            let e = self.source_voltage(&xs) - e_behind;
            [
                dx[2] * p.td0_prime,
                dx[3] * p.tq0_prime,
                dx[4] * p.td0_second,
                dx[5] * p.tq0_second,
                e.re,
                e.im,
            ]
        };
        for _ in 0..50 {
            let r = residual(&u);
            let norm = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if norm < 1e-13 {
                break;
            }
            let mut jac = nalgebra::SMatrix::<f64, 6, 6>::zeros();
            for c in 0..6 {
                let h = 1e-7 * u[c].abs().max(1.0);
                let mut up = u;
                up[c] += h;
                let rp = residual(&up);
                for row in 0..6 {
                    jac[(row, c)] = (rp[row] - r[row]) / h;
                }
            }
            let rhs = nalgebra::SVector::<f64, 6>::from_column_slice(&r);
            let Some(step) = jac.lu().solve(&rhs) else {
                return Err(SlotInitError {
                    model: "GENROU",
                    message: "no steady state: singular initialisation".into(),
                });
            };
            for k in 0..6 {
                u[k] -= step[k];
            }
        }
        let r = residual(&u);
        if r.iter().any(|v| v.is_nan() || v.abs() >= 1e-9) {
            return Err(SlotInitError {
                model: "GENROU",
                message: format!("no steady state found (residual {:?})", r),
            });
        }
        x = vec![u[0], 1.0, u[1], u[2], u[3], u[4]];
        efd = u[5];
        let tm0 = self.torque(&x, i);
        Ok((x, efd, tm0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GENROU of ANDES's ieee14.dyr, machine 1 (typed in).
    fn ieee14_g1() -> GenrouParams {
        GenrouParams::from_dyr(&[
            6.5, 0.06, 0.2, 0.05, 4.0, 0.0, 1.8, 1.75, 0.6, 0.8, 0.23, 0.15, 0.09, 0.38,
        ])
        .unwrap()
    }

    #[test]
    fn saturation_passes_through_its_two_points() {
        let (a, b) = quadratic_saturation(0.09, 0.38);
        let se = |x: f64| b * (x - a) * (x - a) / x;
        assert!((se(1.0) - 0.09).abs() < 1e-12);
        assert!((se(1.2) - 0.38).abs() < 1e-12);
        assert_eq!(quadratic_saturation(0.0, 0.0).1, 0.0);
    }

    #[test]
    fn steady_state_has_zero_derivatives_and_matches_the_terminal() {
        let g = Genrou::new(ieee14_g1(), 0.0, 60.0);
        let v = math::polar(1.06, 0.0);
        let s = Complex64::new(2.32, -0.16);
        let i = (s / v).conj();
        let (x, efd, tm) = g.steady_state(v, i).unwrap();
        let mut dx = [0.0; 6];
        g.derivatives(&x, i, efd, tm, &mut dx);
        assert!(dx.iter().all(|d| d.abs() < 1e-10), "{dx:?}");
        let vt = g.source_voltage(&x) - g.source_impedance() * i;
        assert!((vt - v).norm_sqr() < 1e-20);
        // Tm = P + Ra·I² with Ra = 0.
        assert!((tm - 2.32).abs() < 1e-10);
        // Saturated: Efd above the unsaturated value Eq + (Xd − Xq)·Id.
        assert!(efd > 1.0 && efd < 5.0, "{efd}");
    }

    #[test]
    fn unsaturated_steady_state_is_the_phasor_diagram() {
        let mut p = ieee14_g1();
        p.s10 = 0.0;
        p.s12 = 0.0;
        let g = Genrou::new(p.clone(), 0.01, 60.0);
        let v = math::polar(1.0, 0.3);
        let i = Complex64::new(0.8, -0.3);
        let (x, efd, _) = g.steady_state(v, i).unwrap();
        // δ on the axis of E_Q = V + (Ra + jXq)·I; Efd = |E_Q| + (Xd − Xq)·Id.
        let eq = v + Complex64::new(0.01, p.xq) * i;
        assert!((x[0] - math::arg(eq)).abs() < 1e-10);
        let (id, _) = g.dq(&x, i);
        assert!((efd - (math::abs(eq) + (p.xd - p.xq) * id)).abs() < 1e-9);
    }

    #[test]
    fn bad_records_are_refused() {
        assert!(GenrouParams::from_dyr(&[1.0; 13]).is_err());
        let mut r = [
            6.5, 0.06, 0.2, 0.05, 4.0, 0.0, 1.8, 1.75, 0.6, 0.8, 0.23, 0.15, 0.09, 0.38,
        ];
        r[4] = 0.0;
        assert!(
            GenrouParams::from_dyr(&r)
                .unwrap_err()
                .message
                .contains("H = 0")
        );
        r[4] = 4.0;
        r[10] = 0.1;
        assert!(GenrouParams::from_dyr(&r).is_err());
    }
}
