//! HYGOV hydro turbine-governor of a `.dyr` record, a slot device ([`SlotDevice`]) on its
//! machine's MVA base.
//!
//! Sources: the PSS/E Model Library, HYGOV (record `IBUS 'HYGOV' ID R r Tr Tf Tg VELM GMAX GMIN
//! TW At Dturb qNL`), after the IEEE Working Group report "Hydraulic turbine and turbine control
//! models for system dynamic studies", IEEE Trans. PWRS-7 (1992); the order and names checked
//! against ANDES's PSS/E mapping (`andes/io/psse-dyr.yaml`) and its model
//! (`andes/models/governor/hygov.py`); the structure also as in Dynawo's Modelica HYGOV (which
//! floors the gate in q/g the same way), and the realisation of the governor's velocity limit (a
//! limit on the whole rate of the desired gate c, the proportional path included, then a
//! non-windup integrator) as in OpalRT's Modelica library of the PSS/E models. With Δω = ω − 1:
//!
//! ```text
//! e    = (Pref − Δω − R·c)/(1 + sTf)                          (filter; Tf > 0)
//! dc/dt = clamp(e/(r·Tr) + (1/r)·de/dt, −VELM, VELM),  c held within [GMIN, GMAX]
//!                                                              ((1 + sTr)/(r·Tr·s), non-windup)
//! g    = c/(1 + sTg)                                           (gate servo)
//! h    = (q/g)²,   dq/dt = (1 − h)/TW                          (water column, unit head at the dam)
//! PMECH = At·h·(q − qNL) − Dturb·Δω·g   (the output; the grid makes the torque)
//! ```
//!
//! At the steady state of mechanical torque Tm0 at ω = 1: h = 1, `q = g = c = Tm0/At + qNL`
//! (within [GMIN, GMAX]), e = 0 and `Pref = R·c`. The gate g in q/g is floored at 1e-6 (a closed
//! gate would divide by 0).
//!
//! Differences from ANDES, which the integrator can measure:
//! - **power or torque**: PSS/E's machine models take the torque PMECH/ω; ANDES passes the
//!   governor's output to the machine's `tm` unchanged. Here the output is PMECH; the grid divides it by ω under PSS/E's conventions (the default).
//! - **velocity limit**: ANDES limits the rate of the governor's integral part to ±VELM − e/r
//!   and adds the proportional part e/r after the limiter, so its c can move faster than VELM
//!   (and past GMAX by e/r); here the whole rate of c is limited and c held within its limits.
//!   The two agree while neither limit is reached.

use super::blocks;
use super::dyr_check;
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};

/// The model name.
pub const MODEL: &str = "HYGOV";

/// Number of parameters of the record after the ID.
pub const PARAMS: usize = 12;

/// The floor of the gate opening in q/g.
pub const MIN_GATE: f64 = 1e-6;

const NAMES: [&str; PARAMS] = [
    "R", "r", "Tr", "Tf", "Tg", "VELM", "GMAX", "GMIN", "TW", "At", "Dturb", "qNL",
];

/// HYGOV parameters in the order of the `.dyr` record, per unit on the machine base.
#[derive(Debug, Clone, PartialEq)]
pub struct HygovParams {
    /// Permanent droop R, ≥ 0.
    pub r_perm: f64,
    /// Temporary droop r, > 0.
    pub r_temp: f64,
    /// Governor time constant Tr (s), > 0.
    pub tr: f64,
    /// Filter time constant Tf (s), > 0.
    pub tf: f64,
    /// Gate servo time constant Tg (s).
    pub tg: f64,
    /// Gate velocity limit VELM (pu/s), > 0.
    pub velm: f64,
    /// Upper gate limit GMAX (pu).
    pub gmax: f64,
    /// Lower gate limit GMIN (pu).
    pub gmin: f64,
    /// Water inertia time constant TW (s), > 0.
    pub tw: f64,
    /// Turbine gain At, > 0.
    pub at: f64,
    /// Turbine damping Dturb (pu power / pu speed).
    pub dturb: f64,
    /// No-load flow qNL (pu), ≥ 0.
    pub qnl: f64,
}

impl HygovParams {
    /// The parameters of a record `R r Tr Tf Tg VELM GMAX GMIN TW At Dturb qNL` (12 values after
    /// the ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        slot::expect_params(MODEL, p, PARAMS, PARAMS)?;
        dyr_check::finite(MODEL, &NAMES, p)?;
        let g = Self {
            r_perm: p[0],
            r_temp: p[1],
            tr: p[2],
            tf: p[3],
            tg: p[4],
            velm: p[5],
            gmax: p[6],
            gmin: p[7],
            tw: p[8],
            at: p[9],
            dturb: p[10],
            qnl: p[11],
        };
        dyr_check::non_negative(MODEL, "R", g.r_perm)?;
        dyr_check::non_negative(MODEL, "Tg", g.tg)?;
        dyr_check::non_negative(MODEL, "qNL", g.qnl)?;
        for (name, v, why) in [
            ("r", g.r_temp, "the governor divides by it"),
            ("Tr", g.tr, "the governor divides by it"),
            ("Tf", g.tf, "the governor reads the filter's rate"),
            ("VELM", g.velm, "it is the gate's velocity limit"),
            ("TW", g.tw, "the water column divides by it"),
            ("At", g.at, "the initial gate is Tm0/At + qNL"),
        ] {
            if v <= 0.0 {
                return Err(dyr_check::error(
                    MODEL,
                    format!("{name} = {v} must be > 0 ({why})"),
                ));
            }
        }
        if g.gmin >= g.gmax {
            return Err(dyr_check::error(
                MODEL,
                format!("GMIN = {} must be < GMAX = {}", g.gmin, g.gmax),
            ));
        }
        Ok(g)
    }
}

/// The HYGOV in a governor slot: its parameters and the reference Pref.
#[derive(Debug, Clone, PartialEq)]
pub struct Hygov {
    /// Parameters.
    pub p: HygovParams,
    /// Reference Pref (pu, `R·c0`), set by [`SlotDevice::initialise`].
    pub pref: f64,
}

impl Hygov {
    /// The device of a record (Pref 0 until initialised).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        Ok(Self {
            p: HygovParams::from_dyr(p)?,
            pref: 0.0,
        })
    }

    /// The filter's rate de/dt.
    fn filter_rate(&self, x: &[f64], s: &MachineSignals) -> f64 {
        let g = &self.p;
        let c = x[1].clamp(g.gmin, g.gmax);
        blocks::lag_dx(x[0], self.pref - (s.omega - 1.0) - g.r_perm * c, 1.0, g.tf)
    }

    /// The gate opening g.
    fn gate(&self, x: &[f64]) -> f64 {
        let g = &self.p;
        blocks::lag_out(x[2], x[1].clamp(g.gmin, g.gmax), 1.0, g.tg)
    }

    /// The head h = (q/g)².
    fn head(&self, x: &[f64]) -> f64 {
        let ratio = x[3] / self.gate(x).max(MIN_GATE);
        ratio * ratio
    }

    /// Mechanical power PMECH (pu on the machine base).
    pub fn pmech(&self, x: &[f64], s: &MachineSignals) -> f64 {
        let g = &self.p;
        g.at * self.head(x) * (x[3] - g.qnl) - g.dturb * (s.omega - 1.0) * self.gate(x)
    }
}

impl SlotDevice for Hygov {
    fn model(&self) -> &'static str {
        MODEL
    }

    fn state_names(&self) -> Vec<&'static str> {
        vec![
            "hygov_filter",
            "hygov_desired_gate",
            "hygov_gate",
            "hygov_flow",
        ]
    }

    /// `q = g = c = Tm0/At + qNL` within [GMIN, GMAX], e = 0, `Pref = R·c`.
    fn initialise(
        &mut self,
        tm0: f64,
        _s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        let g = &self.p;
        let c0 = tm0 / g.at + g.qnl;
        if !(c0 >= g.gmin && c0 <= g.gmax) {
            return Err(SlotInitError {
                model: MODEL,
                message: format!(
                    "the gate Tm0/At + qNL = {tm0}/{} + {} = {c0} pu lies outside the gate \
                     limits GMIN = {} .. GMAX = {}",
                    g.at, g.qnl, g.gmin, g.gmax
                ),
            });
        }
        self.pref = g.r_perm * c0;
        x[0] = 0.0;
        x[1] = c0;
        x[2] = c0;
        x[3] = c0;
        Ok(())
    }

    /// PMECH (pu on the machine base).
    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        self.pmech(x, s)
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let g = &self.p;
        dx[0] = self.filter_rate(x, s);
        let rate = (x[0] / (g.r_temp * g.tr) + dx[0] / g.r_temp).clamp(-g.velm, g.velm);
        dx[1] = blocks::integrator_nonwindup_dx(x[1], rate, 1.0, g.gmin, g.gmax);
        dx[2] = blocks::lag_dx(x[2], x[1].clamp(g.gmin, g.gmax), 1.0, g.tg);
        dx[3] = (1.0 - self.head(x)) / g.tw;
    }

    fn enforce_limits(&self, x: &mut [f64]) {
        x[1] = x[1].clamp(self.p.gmin, self.p.gmax);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::power::devices::run_slot;

    /// nordic44 `N44_BC.dyr` (ANDES), bus 3115: `R r Tr Tf Tg VELM GMAX GMIN TW At Dturb qNL`.
    const N44: [f64; 12] = [
        0.06, 0.4, 5.0, 0.05, 0.2, 0.1, 1.0, 0.0, 1.0, 1.0577, 0.5, 0.1,
    ];

    fn at(omega: f64) -> MachineSignals {
        MachineSignals {
            omega,
            vt: 1.0,
            ..MachineSignals::default()
        }
    }

    fn started(p: &[f64], tm0: f64) -> (Hygov, Vec<f64>) {
        let mut g = Hygov::from_dyr(p).unwrap();
        let mut x = vec![f64::NAN; g.state_count()];
        g.initialise(tm0, &at(1.0), &mut x).unwrap();
        (g, x)
    }

    #[test]
    fn the_steady_state_holds_tm0() {
        for tm0 in [0.2, 0.6, 0.9] {
            let (g, x) = started(&N44, tm0);
            let mut dx = [1.0; 4];
            g.derivatives(&x, &at(1.0), &mut dx);
            assert!(dx.iter().all(|d| d.abs() < 1e-12), "{dx:?}");
            assert!((g.output(&x, &at(1.0)) - tm0).abs() < 1e-12);
            assert!((x[1] - (tm0 / 1.0577 + 0.1)).abs() < 1e-15);
        }
    }

    /// A speed step Δω: at the step the filter's rate is −Δω/Tf, so the desired gate starts at
    /// −Δω/(r·Tf) (the proportional path of (1 + sTr)/(r·Tr·s)) and Dturb takes Dturb·Δω·g at
    /// once; in the end e = 0 and the filter's input is 0, so c = g = q = c0 − Δω/R with h = 1
    /// and PMECH = At·(c − qNL) − Dturb·Δω·c.
    #[test]
    fn a_speed_step_gives_the_droop_response() {
        let tm0 = 0.6;
        let dw = 1e-4;
        let (g, mut x) = started(&N44, tm0);
        let s = at(1.0 + dw);
        let mut dx = [0.0; 4];
        g.derivatives(&x, &s, &mut dx);
        assert!((dx[1] - (-dw / (0.4 * 0.05))).abs() < 1e-15, "{dx:?}");
        let c0 = tm0 / 1.0577 + 0.1;
        assert!((g.pmech(&x, &s) - (tm0 - 0.5 * dw * c0)).abs() < 1e-15);
        run_slot(&g, &mut x, &s, 1000.0, 5e-3); // the slow mode's time constant ≈ r·Tr/R = 33 s
        let c = c0 - dw / 0.06;
        let want = 1.0577 * (c - 0.1) - 0.5 * dw * c;
        assert!((x[1] - c).abs() < 1e-9, "{} vs {c}", x[1]);
        assert!((g.output(&x, &s) - want).abs() < 1e-9);
    }

    /// A large under-speed opens the desired gate at VELM and stops it on GMAX; back at speed it
    /// closes at once (no windup).
    #[test]
    fn the_velocity_and_gate_limits_hold_without_windup() {
        let (g, mut x) = started(&N44, 0.8);
        let low = at(0.9);
        let mut dx = [0.0; 4];
        g.derivatives(&x, &low, &mut dx);
        assert_eq!(dx[1], 0.1); // 0.1/(0.4·0.05) = 5 pu/s, limited to VELM
        run_slot(&g, &mut x, &low, 0.1, 1e-4);
        let c0 = 0.8 / 1.0577 + 0.1;
        assert!((x[1] - (c0 + 0.01)).abs() < 1e-12, "{}", x[1]); // 0.1 s at VELM
        run_slot(&g, &mut x, &low, 10.0, 1e-3);
        assert_eq!(x[1], 1.0);
        g.derivatives(&x, &low, &mut dx);
        assert_eq!(dx[1], 0.0);
        g.derivatives(&x, &at(1.1), &mut dx);
        assert_eq!(dx[1], -0.1);
    }

    #[test]
    fn tm0_outside_the_gate_limits_is_refused() {
        let mut g = Hygov::from_dyr(&N44).unwrap();
        let mut x = [0.0; 4];
        let e = g.initialise(1.0, &at(1.0), &mut x).unwrap_err();
        assert_eq!(e.model, "HYGOV");
        assert!(e.message.contains("GMAX = 1"), "{e}");
        let e = g.initialise(-0.2, &at(1.0), &mut x).unwrap_err();
        assert!(e.message.contains("GMIN = 0"), "{e}");
    }

    #[test]
    fn bad_records_are_refused() {
        let msg = |p: &[f64]| Hygov::from_dyr(p).unwrap_err().message;
        assert!(msg(&N44[..11]).contains("takes 12 parameters"));
        let with = |j: usize, v: f64| {
            let mut p = N44;
            p[j] = v;
            msg(&p)
        };
        assert!(with(0, -0.06).contains("R = -0.06"));
        assert!(with(1, 0.0).contains("r = 0 must be > 0"));
        assert!(with(3, 0.0).contains("Tf = 0"));
        assert!(with(8, 0.0).contains("TW = 0"));
        assert!(with(5, -0.1).contains("VELM = -0.1"));
        assert!(with(7, 1.0).contains("GMIN = 1"));
        assert!(with(9, f64::NAN).contains("At = NaN"));
    }
}
