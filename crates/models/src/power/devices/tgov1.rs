//! TGOV1 steam turbine-governor of a `.dyr` record, a slot device ([`SlotDevice`]) on its
//! machine's MVA base.
//!
//! Source: the PSS/E Model Library, TGOV1 (record `IBUS 'TGOV1' ID R T1 VMAX VMIN T2 T3 DT`); the
//! parameter order and names checked against ANDES's PSS/E mapping (`andes/io/psse-dyr.yaml`) and
//! its model (`andes/models/governor/tgov1.py`). The block diagram, with Δω = ω − 1:
//!
//! ```text
//! u  = (Pref − Δω)/R
//! x1 = u/(1 + sT1),                 held within [VMIN, VMAX] (non-windup lag)
//! x2: (1 + sT2)/(1 + sT3) of x1     (the lag state x2, dx2/dt = (x1 − x2)/T3)
//! PMECH = x2 + (T2/T3)·(x1 − x2) − Dt·Δω
//! output PMECH (the grid applies Tm = PMECH/ω or PMECH, `power::grid::Conventions`)
//! ```
//!
//! Pref enters before the droop gain 1/R, as in PSS/E's diagram: at the steady state of
//! mechanical torque Tm0 at ω = 1, `x1 = x2 = Tm0` and `Pref = R·Tm0` (ANDES's TGOV1 stores the
//! same `pref = R·tm0`; its TGOV1N adds Pref after the gain instead). Tm0 must lie within
//! [VMIN, VMAX]. A time constant of 0 removes its block (the [`super::blocks`] convention); T3 = 0
//! with T2 ≠ 0 is improper and refused.
//!
//! Differences from ANDES, which the integrator can measure:
//! - **power or torque**: PSS/E's governors give the machine PMECH, a power, and its machine
//!   models take the torque PMECH/ω; ANDES passes the governor's `pout` to the machine's `tm`
//!   unchanged (power taken as torque). Here the output is PMECH and the grid makes the torque by its `Conventions`: PMECH/ω (PSS/E, the default) or PMECH (ANDES). The two differ
//!   by the factor ω: at ω = 0.99, by 1 % of PMECH.
//! - **Dt**: both subtract Dt·Δω after the lead-lag (PSS/E's diagram; ANDES's `pout = LL_y −
//!   Dt·wd`), so the two agree there; with the torque conversion above the damping torque here is
//!   Dt·Δω/ω.
//! - **base**: here R, VMAX, VMIN, Dt are on the machine MVA base (PSS/E); ANDES converts them to
//!   its system base through the turbine rating `Tn`, which defaults to the machine's `Sn`, so
//!   the two agree when `Tn` is not given.

use super::blocks;
use super::dyr_check;
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};

/// The model name.
pub const MODEL: &str = "TGOV1";

/// Number of parameters of the record after the ID.
pub const PARAMS: usize = 7;

/// TGOV1 parameters in the order of the `.dyr` record, per unit on the machine base.
#[derive(Debug, Clone, PartialEq)]
pub struct Tgov1Params {
    /// Droop R (pu speed / pu power), > 0.
    pub r: f64,
    /// Valve time constant T1 (s).
    pub t1: f64,
    /// Upper valve limit VMAX (pu).
    pub vmax: f64,
    /// Lower valve limit VMIN (pu).
    pub vmin: f64,
    /// Lead time constant T2 (s).
    pub t2: f64,
    /// Lag (reheater) time constant T3 (s).
    pub t3: f64,
    /// Turbine damping Dt (pu power / pu speed).
    pub dt: f64,
}

impl Tgov1Params {
    /// The parameters of a record `R T1 VMAX VMIN T2 T3 DT` (7 values after the ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        slot::expect_params(MODEL, p, PARAMS, PARAMS)?;
        dyr_check::finite(MODEL, &["R", "T1", "VMAX", "VMIN", "T2", "T3", "DT"], p)?;
        let g = Self {
            r: p[0],
            t1: p[1],
            vmax: p[2],
            vmin: p[3],
            t2: p[4],
            t3: p[5],
            dt: p[6],
        };
        if g.r <= 0.0 {
            return Err(dyr_check::error(
                MODEL,
                format!(
                    "R = {} must be > 0 (the droop divides the speed error)",
                    g.r
                ),
            ));
        }
        for (name, v) in [("T1", g.t1), ("T2", g.t2), ("T3", g.t3)] {
            dyr_check::non_negative(MODEL, name, v)?;
        }
        dyr_check::proper(MODEL, "T2", g.t2, "T3", g.t3)?;
        if g.vmin >= g.vmax {
            return Err(dyr_check::error(
                MODEL,
                format!("VMIN = {} must be < VMAX = {}", g.vmin, g.vmax),
            ));
        }
        Ok(g)
    }
}

/// The TGOV1 in a governor slot: its parameters and the reference Pref that holds its steady
/// state.
#[derive(Debug, Clone, PartialEq)]
pub struct Tgov1 {
    /// Parameters.
    pub p: Tgov1Params,
    /// Reference Pref (pu, before the gain 1/R: `R·Tm0`), set by [`SlotDevice::initialise`].
    pub pref: f64,
}

impl Tgov1 {
    /// The device of a record (Pref 0 until initialised).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        Ok(Self {
            p: Tgov1Params::from_dyr(p)?,
            pref: 0.0,
        })
    }

    /// The valve's input `(Pref − Δω)/R`.
    fn valve_input(&self, s: &MachineSignals) -> f64 {
        (self.pref - (s.omega - 1.0)) / self.p.r
    }

    /// The valve position (the non-windup lag's output).
    fn valve(&self, x: &[f64], s: &MachineSignals) -> f64 {
        let g = &self.p;
        blocks::lag_nonwindup_out(x[0], self.valve_input(s), 1.0, g.t1, g.vmin, g.vmax)
    }

    /// Mechanical power PMECH (pu on the machine base).
    pub fn pmech(&self, x: &[f64], s: &MachineSignals) -> f64 {
        let g = &self.p;
        blocks::lead_lag_out(x[1], self.valve(x, s), g.t2, g.t3) - g.dt * (s.omega - 1.0)
    }
}

impl SlotDevice for Tgov1 {
    fn model(&self) -> &'static str {
        MODEL
    }

    fn state_names(&self) -> Vec<&'static str> {
        vec!["tgov1_valve", "tgov1_turbine"]
    }

    /// `x1 = x2 = Tm0`, `Pref = R·Tm0`; Tm0 must lie within [VMIN, VMAX].
    fn initialise(
        &mut self,
        tm0: f64,
        _s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        let g = &self.p;
        if !(tm0 >= g.vmin && tm0 <= g.vmax) {
            return Err(SlotInitError {
                model: MODEL,
                message: format!(
                    "Tm0 = {tm0} pu lies outside the valve limits VMIN = {} .. VMAX = {}",
                    g.vmin, g.vmax
                ),
            });
        }
        self.pref = g.r * tm0;
        x[0] = tm0;
        x[1] = tm0;
        Ok(())
    }

    /// PMECH (pu on the machine base).
    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        self.pmech(x, s)
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let g = &self.p;
        dx[0] = blocks::lag_nonwindup_dx(x[0], self.valve_input(s), 1.0, g.t1, g.vmin, g.vmax);
        dx[1] = blocks::lead_lag_dx(x[1], self.valve(x, s), g.t3);
    }

    fn enforce_limits(&self, x: &mut [f64]) {
        x[0] = x[0].clamp(self.p.vmin, self.p.vmax);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::math;
    use crate::power::devices::run_slot;

    /// kundur_full.dyr (ANDES): `R T1 VMAX VMIN T2 T3 DT`.
    const KUNDUR: [f64; 7] = [0.05, 0.49, 33.0, 0.4, 2.1, 7.0, 0.0];
    /// ieee14.dyr (ANDES).
    const IEEE14: [f64; 7] = [0.05, 0.05, 1.05, 0.3, 1.0, 2.1, 0.0];

    fn at(omega: f64) -> MachineSignals {
        MachineSignals {
            omega,
            vt: 1.0,
            ..MachineSignals::default()
        }
    }

    fn started(p: &[f64], tm0: f64) -> (Tgov1, Vec<f64>) {
        let mut g = Tgov1::from_dyr(p).unwrap();
        let mut x = vec![f64::NAN; g.state_count()];
        g.initialise(tm0, &at(1.0), &mut x).unwrap();
        (g, x)
    }

    #[test]
    fn the_steady_state_holds_tm0() {
        for (p, tm0) in [
            (KUNDUR, 0.778),
            (IEEE14, 0.4),
            (IEEE14, 1.05),
            (IEEE14, 0.3),
        ] {
            let (g, x) = started(&p, tm0);
            let mut dx = [1.0; 2];
            g.derivatives(&x, &at(1.0), &mut dx);
            assert!(dx.iter().all(|d| d.abs() < 1e-12), "{dx:?}");
            assert!((g.output(&x, &at(1.0)) - tm0).abs() < 1e-12);
            assert!((g.pref - 0.05 * tm0).abs() < 1e-15);
        }
        assert_eq!(g_state_names(), ["tgov1_valve", "tgov1_turbine"]);
    }

    fn g_state_names() -> Vec<&'static str> {
        Tgov1::from_dyr(&KUNDUR).unwrap().state_names()
    }

    /// A speed step Δω through (1/R)/(1 + sT1) · (1 + sT2)/(1 + sT3): PMECH − Pm0 =
    /// A·[1 − (T1 − T2)/(T1 − T3)·e^(−t/T1) − (T3 − T2)/(T3 − T1)·e^(−t/T3)], A = −Δω/R,
    /// by partial fractions, and −Δω/R at the end.
    #[test]
    fn a_speed_step_gives_the_droop_response() {
        for (p, tm0, dw) in [(KUNDUR, 0.778, -0.002), (IEEE14, 0.5, 0.003)] {
            let (g, mut x) = started(&p, tm0);
            let s = at(1.0 + dw);
            let (t1, t2, t3) = (p[1], p[4], p[5]);
            let a = -dw / p[0];
            let want = |t: f64| {
                tm0 + a
                    * (1.0
                        - (t1 - t2) / (t1 - t3) * math::exp(-t / t1)
                        - (t3 - t2) / (t3 - t1) * math::exp(-t / t3))
            };
            // At the step the lags have not moved: PMECH = Pm0.
            assert!((g.output(&x, &s) - tm0).abs() < 1e-12);
            let mut t = 0.0;
            for t_next in [0.5, 2.0, 10.0] {
                run_slot(&g, &mut x, &s, t_next - t, 1e-3);
                t = t_next;
                let pm = g.output(&x, &s);
                assert!((pm - want(t)).abs() < 1e-9, "t {t}: {pm} vs {}", want(t));
            }
            run_slot(&g, &mut x, &s, 150.0 - t, 1e-2);
            let pm = g.output(&x, &s);
            assert!((pm - (tm0 - dw / p[0])).abs() < 1e-8, "{pm}");
        }
    }

    #[test]
    fn dt_damps_by_the_speed_deviation() {
        let mut p = IEEE14;
        p[6] = 0.5;
        let (g, x) = started(&p, 0.6);
        let s = at(1.02);
        assert!((g.output(&x, &s) - (0.6 - 0.5 * 0.02)).abs() < 1e-12);
    }

    /// A large under-speed drives the valve onto VMAX, where it stays; when the speed returns
    /// the valve leaves VMAX at once (no windup).
    #[test]
    fn the_valve_limits_hold_without_windup() {
        let (g, mut x) = started(&IEEE14, 0.9);
        let low = at(0.95); // demand 0.9 + 0.05/0.05 = 1.9 > VMAX = 1.05
        run_slot(&g, &mut x, &low, 40.0, 1e-3);
        assert_eq!(x[0], 1.05);
        assert!((g.output(&x, &low) - 1.05).abs() < 1e-6);
        let mut dx = [0.0; 2];
        g.derivatives(&x, &low, &mut dx);
        assert_eq!(dx[0], 0.0);
        // Back to 1.001: demand 0.9 − 0.02 = 0.88; the valve turns down at once at the lag's rate.
        let back = at(1.001);
        g.derivatives(&x, &back, &mut dx);
        assert!((dx[0] - (0.88 - 1.05) / 0.05).abs() < 1e-9, "{dx:?}");
        // Over-speed onto VMIN = 0.3.
        let (g, mut x) = started(&IEEE14, 0.5);
        run_slot(&g, &mut x, &at(1.05), 20.0, 1e-3);
        assert_eq!(x[0], 0.3);
        // T1 = 0: the valve is the clamped input.
        let mut p = IEEE14;
        p[1] = 0.0;
        let (g, x) = started(&p, 0.5);
        assert!((g.valve(&x, &at(0.9)) - 1.05).abs() < 1e-15);
        assert!((g.valve(&x, &at(1.01)) - 0.3).abs() < 1e-15);
    }

    #[test]
    fn tm0_outside_the_valve_limits_is_refused() {
        let mut g = Tgov1::from_dyr(&IEEE14).unwrap();
        let mut x = [0.0; 2];
        let e = g.initialise(1.2, &at(1.0), &mut x).unwrap_err();
        assert_eq!(e.model, "TGOV1");
        assert!(
            e.message.contains("1.2") && e.message.contains("VMAX = 1.05"),
            "{e}"
        );
        let e = g.initialise(0.1, &at(1.0), &mut x).unwrap_err();
        assert!(e.message.contains("VMIN = 0.3"), "{e}");
    }

    #[test]
    fn bad_records_are_refused() {
        let msg = |p: &[f64]| Tgov1::from_dyr(p).unwrap_err().message;
        assert!(msg(&KUNDUR[..6]).contains("takes 7 parameters"));
        assert!(msg(&[KUNDUR.as_slice(), &[1.0]].concat()).contains("the record has 8"));
        let with = |j: usize, v: f64| {
            let mut p = KUNDUR;
            p[j] = v;
            msg(&p)
        };
        assert!(with(0, 0.0).contains("R = 0"));
        assert!(with(0, -0.05).contains("R = -0.05"));
        assert!(with(1, -0.49).contains("T1 = -0.49"));
        assert!(with(5, 0.0).contains("T2 = 2.1 with T3 = 0"));
        assert!(with(3, 40.0).contains("VMIN = 40"));
        assert!(with(2, f64::NAN).contains("VMAX = NaN"));
        assert!(with(6, f64::INFINITY).contains("DT = inf"));
    }
}
