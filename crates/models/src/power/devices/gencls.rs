//! GENCLS: the classical machine (PSS/E Model Library, "GENCLS"): a constant voltage E' behind
//! the source impedance Ra + jX'd (PSS/E takes both from the generator's ZSORCE), states δ, ω;
//! 2H·dω/dt = Tm − Te − D·(ω − 1), Te = Re(E'·conj(I)), dδ/dt = 2π·f·(ω − 1) (machine base).

use crate::numeric::math;
use crate::power::devices::slot::{ParamError, SlotInitError, expect_params};
use crate::power::powerflow::Complex64;

/// GENCLS's parameters in the order of its `.dyr` record (machine base).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct GenclsParams {
    /// Inertia H (s).
    pub h: f64,
    /// Damping D (pu torque / pu speed).
    pub d: f64,
}

impl GenclsParams {
    /// From a `.dyr` record's parameters (H, D).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        expect_params("GENCLS", p, 2, 2)?;
        if !(p[0] > 0.0 && p[0].is_finite() && p[1].is_finite()) {
            return Err(ParamError {
                message: format!(
                    "GENCLS H = {}, D = {}: H must be positive, D finite",
                    p[0], p[1]
                ),
            });
        }
        Ok(Self { h: p[0], d: p[1] })
    }
}

/// A GENCLS machine.
#[derive(Debug, Clone, PartialEq)]
pub struct Gencls {
    /// Its parameters.
    pub p: GenclsParams,
    /// Source impedance Ra + jX'd (pu, machine base).
    pub z: Complex64,
    /// Nominal frequency (Hz).
    pub f_hz: f64,
    /// |E'|, set by [`Gencls::steady_state`].
    pub e_magnitude: f64,
}

impl Gencls {
    /// The machine; its |E'| is set at initialisation.
    pub fn new(p: GenclsParams, z: Complex64, f_hz: f64) -> Self {
        Self {
            p,
            z,
            f_hz,
            e_magnitude: 1.0,
        }
    }

    /// State names.
    pub fn state_names(&self) -> Vec<&'static str> {
        vec!["delta", "omega"]
    }

    /// The voltage behind the source impedance, network frame.
    pub fn source_voltage(&self, x: &[f64]) -> Complex64 {
        math::polar(self.e_magnitude, x[0])
    }

    /// Electrical torque.
    pub fn torque(&self, x: &[f64], i: Complex64) -> f64 {
        (self.source_voltage(x) * i.conj()).re
    }

    /// dx/dt.
    pub fn derivatives(&self, x: &[f64], i: Complex64, tm: f64, dx: &mut [f64]) {
        dx[0] = 2.0 * std::f64::consts::PI * self.f_hz * (x[1] - 1.0);
        dx[1] = (tm - self.torque(x, i) - self.p.d * (x[1] - 1.0)) / (2.0 * self.p.h);
    }

    /// Steady state at terminal `v`, `i`: sets |E'| and returns the states and Tm0.
    pub fn steady_state(
        &mut self,
        v: Complex64,
        i: Complex64,
    ) -> Result<(Vec<f64>, f64), SlotInitError> {
        if self.z.norm_sqr() == 0.0 {
            return Err(SlotInitError {
                model: "GENCLS",
                message: "the generator's source impedance (ZSORCE) is zero".into(),
            });
        }
        let e = v + self.z * i;
        self.e_magnitude = math::abs(e);
        let x = vec![math::arg(e), 1.0];
        let tm = self.torque(&x, i);
        Ok((x, tm))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steady_state_is_at_rest() {
        let mut g = Gencls::new(
            GenclsParams::from_dyr(&[5.0, 1.0]).unwrap(),
            Complex64::new(0.0, 0.3),
            60.0,
        );
        let v = math::polar(1.02, 0.2);
        let i = Complex64::new(0.9, -0.2);
        let (x, tm) = g.steady_state(v, i).unwrap();
        let mut dx = [0.0; 2];
        g.derivatives(&x, i, tm, &mut dx);
        assert!(dx.iter().all(|d| d.abs() < 1e-12));
        assert!(
            (tm - (v * i.conj()).re).abs() < 1e-12,
            "lossless source: Tm = P"
        );
        assert!(GenclsParams::from_dyr(&[0.0, 0.0]).is_err());
        assert!(GenclsParams::from_dyr(&[1.0]).is_err());
    }
}
