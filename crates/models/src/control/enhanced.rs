//! The `enhanced` controller (docs/design.md, "The enhanced controller"): beyond the paper, from
//! the same pipeline, a minimax LQG controller with integral action designed in, anti-windup,
//! output limits from the exciter's ceiling and floor, and fault supervision
//! ([`crate::power::devices::supervised_vc`]).
//!
//! The synthesis starts from the paper's voltage design ([`VoltageDesign`]: the design model at
//! the chosen scale of Ω with its IQCs and multipliers, so the nonlinearity's bound is the
//! paper's) and changes two things:
//!
//! 1. **Topology** (`topology`): `avr` closes the plant's own proportional regulator in the design
//!    model, `u = −kp·y + v` (kp = 1 is the plant's static AVR, `Efd = Efd0 + Ka·(Vtr0 − Vtr)`), and
//!    designs the robust signal v on top of it; `integral` designs u itself, as the paper does. The
//!    AVR term is linear, so the remainder r(x) and every IQC are unchanged by it.
//! 2. **Integral action**: the state z = ∫y dt joins the model (`dz/dt = C2·x + D2·ξ`) with weight
//!    `integral_weight` in R, measured exactly by the controller (a second output `z`). Two more ξ
//!    columns of size `integral_noise`, fictitious like D2 (docs/model.md §D6): one on z's
//!    measurement, so that D2·D2ᵀ stays > 0, one driving z, so that the filter equation (26) has
//!    a positive definite solution; both join the reference IQC channel (θ = 1).
//!
//! The minimax LQG controller of the augmented model (eqs 25–29, the τ line search) has inputs
//! (y, z) and the state x̂ (n + 1); the runtime controller holds z itself:
//!
//! ```text
//! states [z, x̂]:  dz/dt = dVtr,  dx̂/dt = Ac_mm·x̂ + L_y·dVtr + L_z·z + B1·(Vc − Vc_cmd)
//! Vc_cmd = −kp·dVtr + K·x̂
//! ```
//!
//! so `Ac = [[0, 0], [L_z, Ac_mm]]`, `Bc = [1; L_y]`, `Cc = [0, K]`, `Dc = −kp`, `Bw = [0; B1]`
//! (anti-windup: the observer is driven by the applied output), integrator state 0.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::design::{PipelineError, VoltageDesign};
use super::minimax_lqg::{self, DesignModel, MinimaxDesign, MinimaxOptions, Weights};
use crate::power::case::Exciter;
use crate::power::devices::supervised_vc::{SupervisedVcParams, Supervision};

/// Where the robust controller acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Topology {
    /// A robust signal on the plant's proportional AVR (designed on a model that includes it).
    Avr,
    /// The controller is the voltage regulator itself (the paper's topology), with integral action.
    Integral,
}

/// The output limits of the enhanced controller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Limits {
    /// From the exciter: `[(Efd_min − Efd0)/Ka, (Efd_max − Efd0)/Ka]`, the field's real floor and
    /// ceiling at the operating point.
    Exciter,
    /// Given `[min, max]` (pu).
    Given([f64; 2]),
}

/// Settings of the enhanced controller (the `[enhanced]` table of the design settings).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnhancedSettings {
    /// Where the controller acts.
    pub topology: Topology,
    /// kp of the `avr` topology (pu of Vc per pu of dVtr; 1 = the plant's static AVR).
    pub avr_gain: f64,
    /// Weight of z = ∫dVtr dt in R (1/(pu·s)²).
    pub integral_weight: f64,
    /// Weight of ω in R, replacing R's (1/pu²): the speed is what the damping is about.
    pub speed_weight: Option<f64>,
    /// The diagonal of R on the voltage design's states (δ, ω, E'q, Vtr, δm, s, E'm), replacing
    /// its R (empty: the voltage design's). The integral's weight is `integral_weight`.
    pub r_diag: Vec<f64>,
    /// The fictitious noise on the measurement of z (pu·s).
    pub integral_noise: f64,
    /// Output limits.
    pub limits: Limits,
    /// Authority of the robust signal (pu of Vc; `avr` topology: the regulator's own term is not
    /// limited by it); none if absent.
    pub authority: Option<f64>,
    /// Fault supervision.
    pub supervision: Supervision,
}

impl Default for EnhancedSettings {
    /// The values chosen by the sweep of docs/design.md ("The enhanced controller").
    fn default() -> Self {
        Self {
            topology: Topology::Avr,
            avr_gain: 1.0,
            integral_weight: 1.0,
            speed_weight: None,
            // The voltage weighted 30 times δ, E'q and the motor's states (whose equilibrium
            // moves with a disturbance: weighting them pulls the machine back to the old operating
            // point against the regulation), ω as the paper's R = I: the sweep's choice
            // (docs/design.md), a stable controller (but for the integral).
            r_diag: vec![0.1, 1.0, 0.1, 3.0, 0.1, 0.1, 0.1],
            integral_noise: 0.01,
            limits: Limits::Exciter,
            authority: Some(0.05),
            // Off in the `avr` topology: the regulator's own term puts the field on its ceiling in
            // any dip deeper than (VcMax + authority)/kp, and freezing the observer there cost
            // 5 ms of CCT on the bus-16 fault (docs/design.md). The thresholds are those measured.
            supervision: Supervision {
                enabled: false,
                hold_s: 0.0,
                ramp_s: 0.2,
                ..Supervision::default()
            },
        }
    }
}

/// The enhanced controller and its record.
#[derive(Debug, Clone)]
pub struct EnhancedDesign {
    /// The runtime controller's data.
    pub params: SupervisedVcParams,
    /// The augmented design model it was synthesised on.
    pub model: DesignModel,
    /// Its weights.
    pub weights: Weights,
    /// The minimax LQG design of the augmented model.
    pub minimax: MinimaxDesign,
    /// Spectral abscissa of the runtime controller's linear part without the integral's pole at
    /// 0 (1/s).
    pub controller_abscissa: f64,
}

/// The design model with the regulator `u = −kp·y + v` closed and the integral z = ∫y dt added
/// (states [x, z], outputs [y, z], one more ξ column for z's measurement), and its weights.
pub fn augment(
    model: &DesignModel,
    weights: &Weights,
    kp: f64,
    integral_weight: f64,
    integral_noise: f64,
    speed: Option<(usize, f64)>,
) -> (DesignModel, Weights) {
    let n = model.a.nrows();
    let k = model.b2.ncols();
    let q = model.c1.nrows();
    let b1 = &model.b1;
    // u = −kp·(C2·x + D2·ξ) + v.
    let a_cl = &model.a - b1 * &model.c2 * kp;
    let b2_cl = &model.b2 - b1 * &model.d2 * kp;
    let mut a = DMatrix::zeros(n + 1, n + 1);
    a.view_mut((0, 0), (n, n)).copy_from(&a_cl);
    a.view_mut((n, 0), (1, n)).copy_from(&model.c2);
    let mut b1a = DMatrix::zeros(n + 1, b1.ncols());
    b1a.view_mut((0, 0), (n, b1.ncols())).copy_from(b1);
    // Two more ξ columns: z's measurement noise (k) and a noise driving z itself (k + 1): without
    // the second, z gets no noise independent of its measurement and the filter equation (26)
    // has no positive definite solution.
    let mut b2 = DMatrix::zeros(n + 1, k + 2);
    b2.view_mut((0, 0), (n, k)).copy_from(&b2_cl);
    b2.view_mut((n, 0), (1, k)).copy_from(&model.d2);
    b2[(n, k + 1)] = integral_noise;
    let mut c1 = DMatrix::zeros(q, n + 1);
    c1.view_mut((0, 0), (q, n)).copy_from(&model.c1);
    let mut c2 = DMatrix::zeros(2, n + 1);
    c2.view_mut((0, 0), (1, n)).copy_from(&model.c2);
    c2[(1, n)] = 1.0;
    let mut d2 = DMatrix::zeros(2, k + 2);
    d2.view_mut((0, 0), (1, k)).copy_from(&model.d2);
    d2[(1, k)] = integral_noise;
    let mut r = DMatrix::zeros(n + 1, n + 1);
    r.view_mut((0, 0), (n, n)).copy_from(&weights.r);
    if let Some((i, w)) = speed {
        r[(i, i)] = w;
    }
    r[(n, n)] = integral_weight;
    (
        DesignModel {
            a,
            b1: b1a,
            b2,
            c1,
            c2,
            d2,
        },
        Weights {
            r,
            g: weights.g.clone(),
        },
    )
}

/// The runtime controller of a minimax design of an augmented model (module docs).
pub fn controller(
    minimax: &MinimaxDesign,
    b1: &DMatrix<f64>,
    kp: f64,
    limits: [f64; 2],
    supervision: Supervision,
) -> SupervisedVcParams {
    let m = minimax.ac.nrows();
    let n = m + 1;
    let mut ac = DMatrix::zeros(n, n);
    ac.view_mut((1, 1), (m, m)).copy_from(&minimax.ac);
    ac.view_mut((1, 0), (m, 1)).copy_from(&minimax.bc.column(1));
    let mut bc = DVector::zeros(n);
    bc[0] = 1.0;
    bc.rows_mut(1, m).copy_from(&minimax.bc.column(0));
    let mut cc = DVector::zeros(n);
    cc.rows_mut(1, m).copy_from(&minimax.cc.row(0).transpose());
    let mut bw = DVector::zeros(n);
    bw.rows_mut(1, m).copy_from(&b1.column(0));
    SupervisedVcParams {
        ac: super::rows_of(&ac),
        bc: bc.iter().copied().collect(),
        cc: cc.iter().copied().collect(),
        dc: -kp,
        bw: bw.iter().copied().collect(),
        integrator: Some(0),
        authority: None,
        vc_min: limits[0],
        vc_max: limits[1],
        supervision,
    }
}

/// The output limits for `limits` at the operating point (Efd0, the exciter's constants).
pub fn output_limits(limits: Limits, exciter: &Exciter, efd0: f64) -> Result<[f64; 2], String> {
    let l = match limits {
        Limits::Exciter => [
            (exciter.efd_min - efd0) / exciter.ka,
            (exciter.efd_max - efd0) / exciter.ka,
        ],
        Limits::Given(l) => l,
    };
    if l[0].is_finite() && l[1].is_finite() && l[0] < 0.0 && l[1] > 0.0 {
        Ok(l)
    } else {
        Err(format!(
            "enhanced.limits {l:?}: need min < 0 < max (the operating point inside them)"
        ))
    }
}

/// The enhanced controller on the voltage design `vd` (the paper's Ω, IQCs and multipliers).
pub fn synthesise(
    vd: &VoltageDesign,
    settings: &EnhancedSettings,
    tau: &MinimaxOptions,
) -> Result<EnhancedDesign, PipelineError> {
    let unit = &vd.local.unit;
    let on = Basis {
        model: &vd.model,
        weights: &vd.weights,
        tau: vd.multipliers.tau,
        scale: vd.scale,
        exciter: &unit.exciter,
        efd0: unit.efd0,
    };
    synthesise_on(&on, settings, tau)
}

/// What the enhanced controller is synthesised on: the voltage design's model (scaled, with its
/// IQCs and multipliers) and weights, the τ its multipliers found, the scale of Ω, and the
/// exciter and Efd0 of the controlled machine (for the limits).
#[derive(Debug, Clone, Copy)]
pub struct Basis<'a> {
    /// The voltage design's model.
    pub model: &'a DesignModel,
    /// Its weights.
    pub weights: &'a Weights,
    /// A feasible τ of it (the τ search's range is widened to hold τ·[1e-3, 1e3]).
    pub tau: f64,
    /// The scale of Ω (for the record of an infeasible design).
    pub scale: f64,
    /// The controlled machine's exciter.
    pub exciter: &'a Exciter,
    /// Its Efd0 (pu).
    pub efd0: f64,
}

/// [`synthesise`] on explicit data.
pub fn synthesise_on(
    on: &Basis<'_>,
    settings: &EnhancedSettings,
    tau: &MinimaxOptions,
) -> Result<EnhancedDesign, PipelineError> {
    let s = settings;
    let ok = s.avr_gain.is_finite()
        && s.avr_gain >= 0.0
        && s.integral_weight.is_finite()
        && s.integral_weight > 0.0
        && s.integral_noise.is_finite()
        && s.integral_noise != 0.0
        && s.speed_weight.is_none_or(|w| w.is_finite() && w >= 0.0)
        && s.r_diag.iter().all(|w| w.is_finite() && *w >= 0.0)
        && (s.r_diag.is_empty() || s.r_diag.len() == on.model.a.nrows());
    if !ok {
        return Err(PipelineError::Settings(format!(
            "enhanced: need avr_gain ≥ 0, integral_weight > 0, integral_noise ≠ 0, speed_weight ≥ 0, \
             r_diag empty or one weight ≥ 0 per state of the design model (got {s:?})"
        )));
    }
    let kp = match s.topology {
        Topology::Avr => s.avr_gain,
        Topology::Integral => 0.0,
    };
    let limits = output_limits(s.limits, on.exciter, on.efd0).map_err(PipelineError::Settings)?;
    let speed = s
        .speed_weight
        .map(|w| (crate::power::plant::local::idx::OMEGA, w));
    let own_r;
    let base_weights = if s.r_diag.is_empty() {
        on.weights
    } else {
        own_r = Weights {
            r: DMatrix::from_diagonal(&DVector::from_vec(s.r_diag.clone())),
            g: on.weights.g.clone(),
        };
        &own_r
    };
    let (model, weights) = augment(
        on.model,
        base_weights,
        kp,
        s.integral_weight,
        s.integral_noise,
        speed,
    );
    let t = on.tau;
    let opts = MinimaxOptions {
        tau_min: tau.tau_min.min(t * 1e-3),
        tau_max: tau.tau_max.max(t * 1e3),
        ..tau.clone()
    };
    let minimax = minimax_lqg::optimise(&model, &weights, &opts).map_err(|source| {
        PipelineError::Infeasible {
            scale: on.scale,
            source,
        }
    })?;
    let mut params = controller(&minimax, &model.b1, kp, limits, s.supervision.clone());
    params.authority = s.authority;
    // The integral's own pole at 0 left out: it is the point of the integral.
    let controller_abscissa = params.abscissa_without_integral();
    Ok(EnhancedDesign {
        params,
        model,
        weights,
        minimax,
        controller_abscissa,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scalar plant x' = −a·x + b·u, y = x, with the AVR closed and the integral added: the
    /// augmented matrices by hand.
    #[test]
    fn augmentation_of_a_scalar_plant() {
        let (a, b, kp, d) = (2.0, 3.0, 0.5, 0.01);
        let model = DesignModel {
            a: DMatrix::from_element(1, 1, -a),
            b1: DMatrix::from_element(1, 1, b),
            b2: DMatrix::from_row_slice(1, 2, &[0.0, 1.0]),
            c1: DMatrix::from_element(1, 1, 0.3),
            c2: DMatrix::from_element(1, 1, 1.0),
            d2: DMatrix::from_row_slice(1, 2, &[d, 0.0]),
        };
        let w = Weights {
            r: DMatrix::from_element(1, 1, 1.0),
            g: DMatrix::from_element(1, 1, 1.0),
        };
        let (m, wa) = augment(&model, &w, kp, 4.0, 0.02, None);
        assert_eq!(
            m.a,
            DMatrix::from_row_slice(2, 2, &[-a - b * kp, 0.0, 1.0, 0.0])
        );
        assert_eq!(m.b1, DMatrix::from_row_slice(2, 1, &[b, 0.0]));
        // ξ's first column (the noise) reaches the state through the AVR: −b·kp·d.
        assert_eq!(
            m.b2,
            DMatrix::from_row_slice(2, 4, &[-b * kp * d, 1.0, 0.0, 0.0, d, 0.0, 0.0, 0.02])
        );
        assert_eq!(m.c2, DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 1.0]));
        assert_eq!(
            m.d2,
            DMatrix::from_row_slice(2, 4, &[d, 0.0, 0.0, 0.0, 0.0, 0.0, 0.02, 0.0])
        );
        assert_eq!(m.c1, DMatrix::from_row_slice(1, 2, &[0.3, 0.0]));
        assert_eq!(wa.r, DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 4.0]));
        minimax_lqg::validate(&m, &wa).expect("a valid design model");
    }

    /// The integral removes the steady-state error: the controller of the scalar plant above,
    /// closed around the plant with a constant disturbance, settles with y = 0.
    #[test]
    fn integral_action_gives_zero_offset() {
        let (a, b) = (2.0, 3.0);
        let model = DesignModel {
            a: DMatrix::from_element(1, 1, -a),
            b1: DMatrix::from_element(1, 1, b),
            b2: DMatrix::from_row_slice(1, 2, &[0.0, 0.1]),
            c1: DMatrix::from_element(1, 1, 0.1),
            c2: DMatrix::from_element(1, 1, 1.0),
            d2: DMatrix::from_row_slice(1, 2, &[0.01, 0.0]),
        };
        let w = Weights {
            r: DMatrix::from_element(1, 1, 1.0),
            g: DMatrix::from_element(1, 1, 1.0),
        };
        let (m, wa) = augment(&model, &w, 0.0, 10.0, 0.01, None);
        let mm = minimax_lqg::optimise(&m, &wa, &MinimaxOptions::default()).expect("feasible");
        let p = controller(&mm, &m.b1, 0.0, [-10.0, 10.0], Supervision::off());
        let lin = p.linear();
        // Closed loop with the plant x' = −a·x + b·u + dist, y = x: solve for the equilibrium.
        let nc = lin.order();
        let mut cl = DMatrix::zeros(nc + 1, nc + 1);
        cl[(0, 0)] = -a + b * lin.d;
        for j in 0..nc {
            cl[(0, 1 + j)] = b * lin.c[j];
            cl[(1 + j, 0)] = lin.b[j];
            for i in 0..nc {
                cl[(1 + i, 1 + j)] = lin.a[(i, j)];
            }
        }
        let abscissa = crate::control::care::spectral_abscissa(&cl).unwrap();
        assert!(abscissa < 0.0, "closed loop stable: {abscissa}");
        let mut rhs = DVector::zeros(nc + 1);
        rhs[0] = -1.0; // a constant disturbance of 1 on x'
        let eq = cl.lu().solve(&rhs).expect("regular");
        assert!(eq[0].abs() < 1e-9, "y at equilibrium {}", eq[0]);
    }

    #[test]
    fn limits_from_the_exciter() {
        let e = Exciter {
            ka: 50.0,
            tr: 0.02,
            efd_min: -7.0,
            efd_max: 7.0,
        };
        let l = output_limits(Limits::Exciter, &e, 1.65).unwrap();
        assert!(
            (l[0] + 0.173).abs() < 1e-12 && (l[1] - 0.107).abs() < 1e-12,
            "{l:?}"
        );
        assert!(output_limits(Limits::Given([0.1, 0.2]), &e, 1.65).is_err());
        assert!(output_limits(Limits::Exciter, &e, 7.5).is_err());
    }
}
