//! A linear supplementary voltage controller inside the plant (mode `external_vc` with the
//! case's `voltage_controller`, [`LinearVoltageController`]): the paper's
//! controller form (Fig. 1) on the transducer's deviation,
//!
//! ```text
//! dxc/dt = Ac·xc + Bc·(Vtr − Vtr0),   Vc = clamp(Cc·xc, vc_min, vc_max)
//! ```
//!
//! with `xc = 0` at the operating point. Units: Vtr and Vc in pu, Ac in 1/s.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::{Device, Initialised};

/// A linear output-feedback voltage controller `dx/dt = Ac·x + Bc·(Vtr − Vtr0)`,
/// `Vc = clamp(Cc·x, vc_min, vc_max)` (paper Fig. 1; Bc acts on dVtr, docs/model.md §Product design file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearVoltageController {
    /// Ac (n × n, rows) (1/s).
    pub ac: Vec<Vec<f64>>,
    /// Bc (n) (1/s per pu of dVtr).
    pub bc: Vec<f64>,
    /// Cc (n) (pu of Vc per unit state).
    pub cc: Vec<f64>,
    /// Lower output limit (pu).
    pub vc_min: f64,
    /// Upper output limit (pu).
    pub vc_max: f64,
}

/// The controller as a plant device ([`Device`]).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearVc {
    /// Ac (1/s).
    pub ac: DMatrix<f64>,
    /// Bc (1/s per pu of dVtr).
    pub bc: Vec<f64>,
    /// Cc (pu of Vc per unit state).
    pub cc: Vec<f64>,
    /// Output limits (pu).
    pub vc_min: f64,
    /// Output limits (pu).
    pub vc_max: f64,
    /// Transducer output at the operating point Vtr0 (pu).
    pub vtr0: f64,
}

impl LinearVc {
    /// Its output `clamp(Cc·xc, vc_min, vc_max)` (pu).
    #[inline]
    pub fn output(&self, x: &[f64]) -> f64 {
        let y: f64 = self.cc.iter().zip(x).map(|(c, v)| c * v).sum();
        y.clamp(self.vc_min, self.vc_max)
    }
}

impl Device for LinearVc {
    type Params = LinearVoltageController;
    /// Vtr0 (pu).
    type OperatingPoint = f64;
    /// Transducer output Vtr (pu).
    type Inputs = f64;
    type Error = std::convert::Infallible;

    fn initialise(
        c: LinearVoltageController,
        vtr0: &f64,
    ) -> Result<Initialised<Self>, Self::Error> {
        let k = c.ac.len();
        Ok(Initialised {
            device: Self {
                ac: DMatrix::from_fn(k, k, |r, q| c.ac[r][q]),
                bc: c.bc,
                cc: c.cc,
                vc_min: c.vc_min,
                vc_max: c.vc_max,
                vtr0: *vtr0,
            },
            x0: vec![0.0; k],
        })
    }

    fn state_names(&self) -> Vec<String> {
        super::numbered_states("vc.x", self.bc.len())
    }

    fn state_count(&self) -> usize {
        self.bc.len()
    }

    #[inline]
    fn derivatives(&self, x: &[f64], vtr: &f64, dx: &mut [f64]) {
        let dvtr = vtr - self.vtr0;
        for (r, d) in dx.iter_mut().enumerate().take(self.bc.len()) {
            let mut acc = self.bc[r] * dvtr;
            for (q, xq) in x.iter().enumerate() {
                acc += self.ac[(r, q)] * xq;
            }
            *d = acc;
        }
    }

    fn jacobian(&self, _x: &[f64], _vtr: &f64) -> Option<DMatrix<f64>> {
        Some(self.ac.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rests_at_zero_and_its_jacobian_is_ac() {
        let c = LinearVoltageController {
            ac: vec![vec![-2.0, 1.0], vec![0.5, -3.0]],
            bc: vec![4.0, 0.0],
            cc: vec![1.0, -1.0],
            vc_min: -0.1,
            vc_max: 0.1,
        };
        let Ok(init) = LinearVc::initialise(c, &1.02);
        let mut dx = [1.0; 2];
        init.device.derivatives(&init.x0, &1.02, &mut dx);
        assert_eq!(dx, [0.0, 0.0]);
        let x = [0.01, -0.03];
        let fd = crate::power::devices::finite_difference_jacobian(&init.device, &x, &1.0);
        assert!((init.device.jacobian(&x, &1.0).unwrap() - fd).amax() < 1e-8);
        assert_eq!(init.device.output(&[1.0, 0.0]), 0.1);
        assert_eq!(init.device.state_names(), ["vc.x1", "vc.x2"]);
    }

    /// Off the operating point: dxc/dt = Ac·xc + Bc·(Vtr − Vtr0), Vc = clamp(Cc·xc), by hand.
    #[test]
    fn derivatives_and_output_off_the_operating_point() {
        let c = LinearVoltageController {
            ac: vec![vec![-2.0, 1.0], vec![0.5, -3.0]],
            bc: vec![4.0, -1.5],
            cc: vec![2.0, -1.0],
            vc_min: -0.1,
            vc_max: 0.1,
        };
        let Ok(init) = LinearVc::initialise(c, &1.02);
        let (x, vtr) = ([0.01, -0.03], 1.05);
        let mut dx = [0.0; 2];
        init.device.derivatives(&x, &vtr, &mut dx);
        let want = [
            -2.0 * 0.01 + 1.0 * -0.03 + 4.0 * 0.03,
            0.5 * 0.01 - 3.0 * -0.03 - 1.5 * 0.03,
        ];
        assert!(
            (dx[0] - want[0]).abs() < 1e-15 && (dx[1] - want[1]).abs() < 1e-15,
            "{dx:?}"
        );
        // Cc·xc = 2·0.01 + 0.03 = 0.05, inside the limits; beyond them, clamped.
        assert!((init.device.output(&x) - 0.05).abs() < 1e-15);
        assert_eq!(init.device.output(&[-1.0, 0.0]), -0.1);
        assert_eq!(init.device.state_count(), 2);
    }
}
