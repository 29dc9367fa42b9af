//! GENSAL: salient-pole synchronous machine with quadratic saturation on the d axis (PSS/E Model
//! Library, "GENSAL"), five states δ, ω, E'q, ψkd, ψ''q; X''q = X''d as PSS/E assumes, so that
//! it is, like [`genrou`](super::genrou), a voltage behind Ra + jX''d towards the network.
//!
//! Sources: the PSS/E Model Library's GENSAL data sheet and block diagram (the `.dyr` record
//! T'd0 T''d0 T''q0 H D Xd Xq X'd X''d Xl S(1.0) S(1.2), 12 values, the order ANDES's mapping
//! `andes/io/psse-dyr.yaml` reads); the d axis is GENROU's d axis, the q axis has the one
//! sub-transient winding of a salient-pole rotor (no transient q-axis circuit: X'q = Xq).
//!
//! Equations (machine base, the dq frame of [`genrou`](super::genrou), turned by δ − π/2 from
//! the network's):
//! - γd1 = (X''d − Xl)/(X'd − Xl), γd2 = (X'd − X''d)/(X'd − Xl)²;
//! - ψ''d = γd1·E'q + (1 − γd1)·ψkd; ψ''q is a state;
//! - saturation of the d axis only, a function of E'q: Satd = Se(E'q)·E'q = B·(E'q − A)² above A,
//!   the quadratic through S(1.0) and S(1.2) ([`quadratic_saturation`], the form PSS/E's GENROU
//!   and GENSAL share; GENROU applies it to |ψ''| instead);
//! - XadIfd = E'q + (Xd − X'd)·(γd1·Id − γd2·ψkd + γd2·E'q) + Satd;
//! - T'd0·dE'q/dt = Efd − XadIfd; T''d0·dψkd/dt = E'q − ψkd − (X'd − Xl)·Id;
//!   T''q0·dψ''q/dt = −ψ''q + (Xq − X''q)·Iq;
//! - stator: (vd + j·vq) = (ψ''q + j·ψ''d) − (Ra + j·X''d)·(Id + j·Iq);
//! - 2H·dω/dt = Tm − Te − D·(ω − 1), Te = ψ''d·Iq + ψ''q·Id; dδ/dt = 2π·f·(ω − 1).
//!
//! The steady state is closed-form: the saturation acts on the field current only (not on the
//! air-gap voltage), so δ lies on the axis of V + (Ra + jXq)·I whatever S(1.0), S(1.2) are, and
//! Efd = E'q + (Xd − X'd)·Id + Satd(E'q).
//!
//! Differences:
//! - from PSS/E, as GENROU's: PSS/E multiplies the sub-transient flux by the speed in the stator
//!   equation; not modelled (docs/cases.md).
//! - ANDES 2.0 has no GENSAL: its reader maps a GENSAL record onto its GENROU with X'q = X'd,
//!   X''q = X''d and T'q0 = T'd0. That gives the q axis a transient circuit GENSAL has not (a
//!   slow E'd with T'q0 = T'd0 in place of the single ψ''q lag from Xq to X''q), and applies
//!   GENROU's saturation (of |ψ''|, on both axes, the q axis scaled by (Xq − Xl)/(Xd − Xl)) in
//!   place of GENSAL's (of E'q, d axis only): the same unsaturated steady state, a different
//!   saturated one (ANDES's rotor angle moves with the q-axis saturation, GENSAL's does not) and
//!   different q-axis dynamics. gridfmu follows PSS/E.

use crate::numeric::math;
use crate::power::devices::genrou::quadratic_saturation;
use crate::power::devices::slot::{ParamError, SlotInitError, expect_params};
use crate::power::powerflow::Complex64;

/// GENSAL's parameters in the order of its `.dyr` record (machine base).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct GensalParams {
    /// T'd0 (s).
    pub td0_prime: f64,
    /// T''d0 (s).
    pub td0_second: f64,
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
    /// X''d = X''q (pu).
    pub xd_second: f64,
    /// Leakage Xl (pu).
    pub xl: f64,
    /// Saturation at E'q = 1.0 pu, S(1.0).
    pub s10: f64,
    /// Saturation at E'q = 1.2 pu, S(1.2).
    pub s12: f64,
}

impl GensalParams {
    /// From a `.dyr` record's parameters (12 values).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        expect_params("GENSAL", p, 12, 12)?;
        let g = Self {
            td0_prime: p[0],
            td0_second: p[1],
            tq0_second: p[2],
            h: p[3],
            d: p[4],
            xd: p[5],
            xq: p[6],
            xd_prime: p[7],
            xd_second: p[8],
            xl: p[9],
            s10: p[10],
            s12: p[11],
        };
        g.check()?;
        Ok(g)
    }

    fn check(&self) -> Result<(), ParamError> {
        let bad = |m: String| Err(ParamError { message: m });
        for (name, v) in [
            ("T'd0", self.td0_prime),
            ("T''d0", self.td0_second),
            ("T''q0", self.tq0_second),
            ("H", self.h),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return bad(format!("GENSAL {name} = {v}: must be positive"));
            }
        }
        if !(self.xd.is_finite()
            && self.xq.is_finite()
            && self.xd >= self.xd_prime
            && self.xd_prime >= self.xd_second
            && self.xq >= self.xd_second
            && self.xd_second >= self.xl
            && self.xd_prime > self.xl
            && self.xl >= 0.0)
        {
            return bad(format!(
                "GENSAL reactances must satisfy Xd ≥ X'd ≥ X''d ≥ Xl ≥ 0, X'd > Xl and Xq ≥ X''d: \
                 Xd {} X'd {} X''d {} Xl {} Xq {}",
                self.xd, self.xd_prime, self.xd_second, self.xl, self.xq
            ));
        }
        if !(self.d.is_finite()
            && self.s10 >= 0.0
            && self.s12 >= 0.0
            && self.s10.is_finite()
            && self.s12.is_finite())
        {
            return bad(format!(
                "GENSAL D {} S(1.0) {} S(1.2) {}: D finite, saturation factors finite and ≥ 0",
                self.d, self.s10, self.s12
            ));
        }
        if self.s10 > 0.0 && self.s12 > 0.0 && self.s12 * 1.2 <= self.s10 {
            return bad(format!(
                "GENSAL S(1.0) {} S(1.2) {}: S(1.2)·1.2 must exceed S(1.0)",
                self.s10, self.s12
            ));
        }
        Ok(())
    }
}

/// A GENSAL machine: its parameters, source resistance and the constants derived from them.
#[derive(Debug, Clone, PartialEq)]
pub struct Gensal {
    /// Its parameters.
    pub p: GensalParams,
    /// Armature resistance Ra (PSS/E: ZSORCE's R) (pu).
    pub ra: f64,
    /// Nominal frequency (Hz).
    pub f_hz: f64,
    gd1: f64,
    gd2: f64,
    sat: (f64, f64),
}

/// Indices of GENSAL's states.
pub mod state {
    /// Rotor angle δ (rad).
    pub const DELTA: usize = 0;
    /// Speed ω (pu).
    pub const OMEGA: usize = 1;
    /// E'q (pu).
    pub const EQ1: usize = 2;
    /// ψkd (pu).
    pub const PSIKD: usize = 3;
    /// ψ''q (pu).
    pub const PSI2Q: usize = 4;
}

impl Gensal {
    /// The machine from its parameters.
    pub fn new(p: GensalParams, ra: f64, f_hz: f64) -> Self {
        let xl = p.xl;
        Self {
            gd1: (p.xd_second - xl) / (p.xd_prime - xl),
            gd2: (p.xd_prime - p.xd_second) / ((p.xd_prime - xl) * (p.xd_prime - xl)),
            sat: quadratic_saturation(p.s10, p.s12),
            p,
            ra,
            f_hz,
        }
    }

    /// State names.
    pub fn state_names(&self) -> Vec<&'static str> {
        vec!["delta", "omega", "Eq1", "psikd", "psi2q"]
    }

    /// The source impedance Ra + jX''d (machine base).
    pub fn source_impedance(&self) -> Complex64 {
        Complex64::new(self.ra, self.p.xd_second)
    }

    fn psi2d(&self, x: &[f64]) -> f64 {
        self.gd1 * x[state::EQ1] + (1.0 - self.gd1) * x[state::PSIKD]
    }

    /// Satd = Se(E'q)·E'q = B·(E'q − A)² above A.
    pub fn saturation(&self, eq1: f64) -> f64 {
        let (a, b) = self.sat;
        if b > 0.0 && eq1 > a {
            b * (eq1 - a) * (eq1 - a)
        } else {
            0.0
        }
    }

    /// The voltage behind the source impedance, network frame.
    pub fn source_voltage(&self, x: &[f64]) -> Complex64 {
        Complex64::new(x[state::PSI2Q], self.psi2d(x))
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
        let eq1 = x[state::EQ1];
        eq1 + (self.p.xd - self.p.xd_prime)
            * (self.gd1 * id - self.gd2 * x[state::PSIKD] + self.gd2 * eq1)
            + self.saturation(eq1)
    }

    /// The electrical torque Te.
    pub fn torque(&self, x: &[f64], i: Complex64) -> f64 {
        let (id, iq) = self.dq(x, i);
        self.psi2d(x) * iq + x[state::PSI2Q] * id
    }

    /// dx/dt at states `x`, stator current `i` (network frame), field voltage and torque.
    pub fn derivatives(&self, x: &[f64], i: Complex64, efd: f64, tm: f64, dx: &mut [f64]) {
        let p = &self.p;
        let (id, iq) = self.dq(x, i);
        let te = self.psi2d(x) * iq + x[state::PSI2Q] * id;
        let w = x[state::OMEGA];
        dx[state::DELTA] = 2.0 * std::f64::consts::PI * self.f_hz * (w - 1.0);
        dx[state::OMEGA] = (tm - te - p.d * (w - 1.0)) / (2.0 * p.h);
        dx[state::EQ1] = (efd - self.xadifd(x, i)) / p.td0_prime;
        dx[state::PSIKD] =
            (x[state::EQ1] - x[state::PSIKD] - (p.xd_prime - p.xl) * id) / p.td0_second;
        dx[state::PSI2Q] = (-x[state::PSI2Q] + (p.xq - p.xd_second) * iq) / p.tq0_second;
    }

    /// Steady state at terminal voltage `v` and current `i` (network frame, machine base): the
    /// states, Efd0 and Tm0, in closed form (δ on the axis of V + (Ra + jXq)·I).
    pub fn steady_state(
        &self,
        v: Complex64,
        i: Complex64,
    ) -> Result<(Vec<f64>, f64, f64), SlotInitError> {
        let p = &self.p;
        let finite = v.re.is_finite() && v.im.is_finite() && i.re.is_finite() && i.im.is_finite();
        let eq_axis = v + Complex64::new(self.ra, p.xq) * i;
        if !finite || math::abs(eq_axis) < 1e-9 {
            return Err(SlotInitError {
                model: "GENSAL",
                message: format!("no steady state at V = {v}, I = {i}"),
            });
        }
        let mut x = vec![math::arg(eq_axis), 1.0, 0.0, 0.0, 0.0];
        let (id, iq) = self.dq(&x, i);
        let e2 = (v + self.source_impedance() * i)
            * math::polar(1.0, std::f64::consts::FRAC_PI_2 - x[state::DELTA]);
        // e2 = ψ''q + jψ''d; its real part is (Xq − X''d)·Iq by the choice of δ.
        x[state::PSI2Q] = (p.xq - p.xd_second) * iq;
        x[state::EQ1] = e2.im + (p.xd_prime - p.xd_second) * id;
        x[state::PSIKD] = x[state::EQ1] - (p.xd_prime - p.xl) * id;
        let efd = self.xadifd(&x, i);
        let tm0 = self.torque(&x, i);
        Ok((x, efd, tm0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hydro unit's GENSAL record (typical salient-pole data: T'd0 5 s, T''d0 0.05 s,
    /// T''q0 0.1 s, H 3 s, Xd 1.0, Xq 0.6, X'd 0.3, X''d 0.2, Xl 0.15, S(1.0) 0.1, S(1.2) 0.3).
    const HYDRO: [f64; 12] = [5.0, 0.05, 0.1, 3.0, 0.0, 1.0, 0.6, 0.3, 0.2, 0.15, 0.1, 0.3];

    fn machine(ra: f64) -> Gensal {
        Gensal::new(GensalParams::from_dyr(&HYDRO).unwrap(), ra, 60.0)
    }

    #[test]
    fn the_record_reads_in_order() {
        let p = GensalParams::from_dyr(&HYDRO).unwrap();
        assert_eq!(
            (p.td0_prime, p.td0_second, p.tq0_second, p.h),
            (5.0, 0.05, 0.1, 3.0)
        );
        assert_eq!(
            (p.xd, p.xq, p.xd_prime, p.xd_second, p.xl),
            (1.0, 0.6, 0.3, 0.2, 0.15)
        );
        assert_eq!((p.s10, p.s12), (0.1, 0.3));
    }

    #[test]
    fn saturation_is_of_eq1_through_its_two_points() {
        let g = machine(0.0);
        assert!((g.saturation(1.0) - 0.1 * 1.0).abs() < 1e-12);
        assert!((g.saturation(1.2) - 0.3 * 1.2).abs() < 1e-12);
        assert_eq!(g.saturation(0.5), 0.0);
    }

    #[test]
    fn steady_state_has_zero_derivatives_and_matches_the_terminal() {
        let g = machine(0.003);
        // 0.9 pu of power at 0.3 pu of reactive power out, 1.02 pu at 0.2 rad.
        let v = math::polar(1.02, 0.2);
        let i = (Complex64::new(0.9, 0.3) / v).conj();
        let (x, efd, tm) = g.steady_state(v, i).unwrap();
        let mut dx = [0.0; 5];
        g.derivatives(&x, i, efd, tm, &mut dx);
        assert!(dx.iter().all(|d| d.abs() < 1e-12), "{dx:?}");
        let vt = g.source_voltage(&x) - g.source_impedance() * i;
        assert!((vt - v).norm_sqr() < 1e-24);
        // Tm = P + Ra·|I|².
        assert!((tm - (0.9 + 0.003 * i.norm_sqr())).abs() < 1e-12);
        // Saturated: E'q above A, Efd above its unsaturated value by Satd(E'q).
        assert!(x[state::EQ1] > 1.0);
        let (id, _) = g.dq(&x, i);
        let unsat = x[state::EQ1] + (1.0 - 0.3) * id;
        assert!((efd - unsat - g.saturation(x[state::EQ1])).abs() < 1e-12);
        assert!(efd > unsat + 0.05, "{efd} vs {unsat}");
        assert!((g.xadifd(&x, i) - efd).abs() < 1e-12);
    }

    #[test]
    fn unsaturated_steady_state_is_the_phasor_diagram() {
        let mut p = GensalParams::from_dyr(&HYDRO).unwrap();
        (p.s10, p.s12) = (0.0, 0.0);
        let g = Gensal::new(p.clone(), 0.01, 50.0);
        let v = math::polar(1.0, 0.3);
        let i = Complex64::new(0.8, -0.3);
        let (x, efd, _) = g.steady_state(v, i).unwrap();
        // δ on the axis of E_Q = V + (Ra + jXq)·I; Efd = |E_Q| + (Xd − Xq)·Id.
        let eq = v + Complex64::new(0.01, p.xq) * i;
        assert!((x[0] - math::arg(eq)).abs() < 1e-12);
        let (id, _) = g.dq(&x, i);
        assert!((efd - (math::abs(eq) + (p.xd - p.xq) * id)).abs() < 1e-12);
        // The saturated machine has the same rotor angle (saturation of the field only).
        let (xs, efds, _) = machine(0.01).steady_state(v, i).unwrap();
        assert!((xs[0] - x[0]).abs() < 1e-15);
        assert!(efds > efd);
    }

    #[test]
    fn a_step_in_efd_raises_eq1_at_the_open_circuit_rate() {
        let g = machine(0.0);
        let v = math::polar(1.0, 0.0);
        let i = Complex64::new(0.5, -0.1);
        let (x, efd, tm) = g.steady_state(v, i).unwrap();
        let mut dx = [0.0; 5];
        g.derivatives(&x, i, efd + 0.1, tm, &mut dx);
        assert!((dx[state::EQ1] - 0.1 / 5.0).abs() < 1e-12);
        assert!(dx[state::PSIKD].abs() < 1e-14);
    }

    #[test]
    fn bad_records_are_refused() {
        assert!(
            GensalParams::from_dyr(&HYDRO[..11])
                .unwrap_err()
                .message
                .contains("takes 12")
        );
        let mut r = HYDRO;
        r[3] = 0.0;
        assert!(
            GensalParams::from_dyr(&r)
                .unwrap_err()
                .message
                .contains("H = 0")
        );
        let mut r = HYDRO;
        r[8] = 0.1; // X''d below Xl
        assert!(GensalParams::from_dyr(&r).is_err());
        let mut r = HYDRO;
        r[6] = 0.1; // Xq below X''d
        assert!(GensalParams::from_dyr(&r).is_err());
        let mut r = HYDRO;
        r[7] = 0.19; // X'd below X''d
        assert!(GensalParams::from_dyr(&r).is_err());
        r[7] = 0.2; // X'd = X''d: no sub-transient d-axis effect, accepted
        assert!(GensalParams::from_dyr(&r).is_ok());
        let mut r = HYDRO;
        r[10] = f64::NAN;
        assert!(GensalParams::from_dyr(&r).is_err());
        let mut r = HYDRO;
        (r[10], r[11]) = (0.3, 0.1);
        assert!(
            GensalParams::from_dyr(&r)
                .unwrap_err()
                .message
                .contains("must exceed")
        );
    }
}
