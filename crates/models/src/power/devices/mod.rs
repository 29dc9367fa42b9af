//! Device models, one per file, FMI-free pure functions with their equations referenced to the
//! paper (docs/model.md) or to the project's defaults (docs/model.md).
//!
//! - [`one_axis`]: synchronous generator, one-axis (paper eqs 1–3), classical and salient variants;
//! - [`static_exciter`]: static exciter and transducer in the four excitation modes;
//! - [`induction_motor`]: third-order induction motor, dq form and the derived polar form;
//! - [`static_load`]: constant-impedance, constant-power and exciting-current loads, compensating shunt;
//! - [`lead_lag_pss`]: the conventional lead-lag PSS on Δω;
//! - [`governor`]: the optional TGOV1 governor;
//! - [`esac1a`]: the IEEE Std 421.5 AC1A exciter (the baseline of the paper's Figs 11–12);
//! - [`ieeest`]: the IEEE Std 421.5 IEEEST stabiliser;
//! - [`linear_vc`]: a linear voltage controller (a designed controller inside the plant);
//! - [`supervised_vc`]: the supervised voltage controller of `enhanced`, a sampled device;
//! - [`genrou`], [`gensal`], [`gencls`]: the PSS/E machine models of imported grids, in
//!   [`machine_slot`];
//! - [`slot`]: the shape of a device in a generator's role slot of an imported grid, and
//!   [`blocks`]: the transfer-function blocks such devices are drawn from;
//! - slot governors of `.dyr` records, machine base: [`tgov1`] (PSS/E TGOV1), [`ieeeg1`]
//!   (IEEE type 1 steam governor), [`hygov`] (PSS/E HYGOV hydro governor), gathered in
//!   [`governor_slot`];
//! - slot stabilisers of `.dyr` records: [`ieeest_dyr`] (PSS/E IEEEST over [`ieeest`]'s
//!   equations), [`st2cut`] (PSS/E ST2CUT), gathered in [`stabiliser_slot`].
//! - the PSS/E exciters as slot devices: [`exdc2`] (IEEE DC2), [`ieeex1`] (IEEE DC1),
//!   [`ieeet1`] (IEEE 1968 type 1), [`esdc1a`] (IEEE DC1A), [`esdc2a`] (IEEE DC2A), [`exst1`]
//!   (IEEE ST1), [`esst3a`] (IEEE ST3A), [`esst4b`] (IEEE ST4B), [`sexs`] (simplified), and
//!   [`exciter_slot`]: the one enum over them, built from a `.dyr` record.
//!
//! Every device with states implements [`Device`]; the plant places them in its state vector
//! (`power::plant::initialisation`). Static loads have no state and no [`Device`] impl.

use nalgebra::DMatrix;

pub mod blocks;
pub mod esac1a;
pub mod esdc1a;
pub mod esdc2a;
pub mod esst3a;
pub mod esst4b;
pub mod exciter_slot;
pub mod exdc2;
pub mod exst1;
pub mod gencls;
pub mod genrou;
pub mod gensal;
pub mod governor;
pub mod governor_slot;
pub mod hygov;
pub mod ieeeg1;
pub mod ieeest;
pub mod ieeest_dyr;
pub mod ieeet1;
pub mod ieeex1;
pub mod induction_motor;
pub mod lead_lag_pss;
pub mod linear_vc;
pub mod machine_slot;
pub mod one_axis;
pub mod sexs;
pub mod slot;
pub mod st2cut;
pub mod stabiliser_slot;
pub mod static_exciter;
pub mod static_load;
pub mod supervised_vc;
pub mod tgov1;

/// The one shape of a dynamic device.
///
/// A device owns its parameters. [`Device::initialise`] takes them and the operating point the
/// power flow gives the device, and returns the device (with whatever reference holds that point,
/// e.g. the ESAC1A's Vref) and its initial states, at which every derivative is zero.
/// [`Device::derivatives`] writes `dx/dt` of the device's own slice of the state vector from that
/// slice and the signals it reads at the instant; [`Device::jacobian`] is the analytic block
/// `∂(dx/dt)/∂x` for those signals held, where the device has one. Outputs (Efd, Vs, Pm, …) are each
/// device's own `output` method: they differ in kind from device to device.
pub trait Device: Sized {
    /// Its parameters as a case or design file holds them.
    type Params;
    /// What the power flow gives it at t = 0.
    type OperatingPoint;
    /// The signals it reads at one instant.
    type Inputs;
    /// Why it cannot hold its operating point.
    type Error;

    /// The device at its operating point and its initial states.
    fn initialise(
        params: Self::Params,
        at: &Self::OperatingPoint,
    ) -> Result<Initialised<Self>, Self::Error>;

    /// Names of its states in the order of its slice of the state vector (the plant prefixes the
    /// owner, `G4.` or `IM12.`).
    fn state_names(&self) -> Vec<String>;

    /// Number of states.
    fn state_count(&self) -> usize {
        self.state_names().len()
    }

    /// `dx/dt` of its states `x` into `dx` (both of [`Device::state_count`] values).
    fn derivatives(&self, x: &[f64], u: &Self::Inputs, dx: &mut [f64]);

    /// The analytic Jacobian block `∂(dx/dt)/∂x` at `x` with the inputs `u` held, if it has one.
    fn jacobian(&self, _x: &[f64], _u: &Self::Inputs) -> Option<DMatrix<f64>> {
        None
    }
}

/// A device at its operating point and its initial states.
#[derive(Debug, Clone, PartialEq)]
pub struct Initialised<D> {
    /// The device.
    pub device: D,
    /// Its states at t = 0 ([`Device::state_count`] values).
    pub x0: Vec<f64>,
}

/// Names of `n` numbered states `prefix1`, `prefix2`, … (devices whose state count depends on
/// their parameters).
pub(crate) fn numbered_states(prefix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|j| format!("{prefix}{j}")).collect()
}

/// Central finite-difference Jacobian of a device (tests of the analytic blocks).
#[cfg(test)]
pub(crate) fn finite_difference_jacobian<D: Device>(
    d: &D,
    x: &[f64],
    u: &D::Inputs,
) -> DMatrix<f64> {
    let n = x.len();
    let mut j = DMatrix::zeros(n, n);
    let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
    for c in 0..n {
        let h = 1e-6 * x[c].abs().max(1.0);
        let mut xp = x.to_vec();
        xp[c] += h;
        d.derivatives(&xp, u, &mut fp);
        let mut xm = x.to_vec();
        xm[c] -= h;
        d.derivatives(&xm, u, &mut fm);
        for r in 0..n {
            j[(r, c)] = (fp[r] - fm[r]) / (2.0 * h);
        }
    }
    j
}

/// Runs a slot device from `x` for `t_end` s at the signals `s` held, classical fourth-order
/// Runge–Kutta with step `h`, holding its non-windup limits after each step (tests of the slot
/// devices' step responses).
#[cfg(test)]
pub(crate) fn run_slot<D: slot::SlotDevice + ?Sized>(
    d: &D,
    x: &mut [f64],
    s: &slot::MachineSignals,
    t_end: f64,
    h: f64,
) {
    let n = x.len();
    let steps = (t_end / h).round() as usize;
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut xt = vec![0.0; n];
    for _ in 0..steps {
        d.derivatives(x, s, &mut k1);
        for j in 0..n {
            xt[j] = x[j] + 0.5 * h * k1[j];
        }
        d.derivatives(&xt, s, &mut k2);
        for j in 0..n {
            xt[j] = x[j] + 0.5 * h * k2[j];
        }
        d.derivatives(&xt, s, &mut k3);
        for j in 0..n {
            xt[j] = x[j] + h * k3[j];
        }
        d.derivatives(&xt, s, &mut k4);
        for j in 0..n {
            x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        d.enforce_limits(x);
    }
}

/// Checks shared by the slot devices' `from_dyr` (messages name the model, the parameter as the
/// `.dyr` record's definition spells it, and its value).
pub(crate) mod dyr_check {
    use super::slot::ParamError;

    /// A `ParamError` for `model`.
    pub(crate) fn error(model: &str, message: impl std::fmt::Display) -> ParamError {
        ParamError {
            message: format!("{model}: {message}"),
        }
    }

    /// Every parameter finite (`names[j]` names `p[j]`).
    pub(crate) fn finite(model: &str, names: &[&str], p: &[f64]) -> Result<(), ParamError> {
        for (name, v) in names.iter().zip(p) {
            if !v.is_finite() {
                return Err(error(model, format!("{name} = {v} is not a finite number")));
            }
        }
        Ok(())
    }

    /// A time constant (or another parameter that cannot be negative) ≥ 0.
    pub(crate) fn non_negative(model: &str, name: &str, v: f64) -> Result<(), ParamError> {
        if v < 0.0 {
            return Err(error(model, format!("{name} = {v} must not be negative")));
        }
        Ok(())
    }

    /// A lead-lag `(1 + s·lead)/(1 + s·lag)` (or washout `s·lead/(1 + s·lag)`): a lead without
    /// its lag is a pure derivative, which no block realises.
    pub(crate) fn proper(
        model: &str,
        lead_name: &str,
        lead: f64,
        lag_name: &str,
        lag: f64,
    ) -> Result<(), ParamError> {
        if lag == 0.0 && lead != 0.0 {
            return Err(error(
                model,
                format!("{lead_name} = {lead} with {lag_name} = 0 is a pure derivative (improper)"),
            ));
        }
        Ok(())
    }

    /// An integer code (input code, bus number) carried as a number of the record.
    pub(crate) fn integer(model: &str, name: &str, v: f64) -> Result<i64, ParamError> {
        if v.fract() != 0.0 || v.abs() > 1e9 {
            return Err(error(model, format!("{name} = {v} must be an integer")));
        }
        Ok(v as i64)
    }
}
