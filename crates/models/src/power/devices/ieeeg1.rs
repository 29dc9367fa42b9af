//! IEEEG1, the IEEE type 1 speed-governing model of steam turbines, of a `.dyr` record: a slot
//! device ([`SlotDevice`]) on its machine's MVA base.
//!
//! Sources: IEEE Committee Report, "Dynamic models for steam and hydro turbines in power system
//! studies", IEEE Trans. PAS-92 (1973), and "Dynamic models for fossil fueled steam units in
//! power system studies", IEEE Trans. PWRS-6 (1991); the PSS/E Model Library, IEEEG1 (record
//! `IBUS 'IEEEG1' ID JBUS M K T1 T2 T3 UO UC PMAX PMIN T4 K1 K2 T5 K3 K4 T6 K5 K6 T7 K7 K8`,
//! where JBUS, M name the machine of the low-pressure shaft, 0 for none); the order and names
//! checked against ANDES's PSS/E mapping (`andes/io/psse-dyr.yaml`) and its model
//! (`andes/models/governor/ieeeg1.py`). The block diagram, with Δω = ω − 1:
//!
//! ```text
//! y    = K·(1 + sT2)/(1 + sT1) · Δω                          (speed relay)
//! rate = clamp((P0 − y − GV)/T3, UC, UO)                       (valve servo, rate limits)
//! GV   = ∫ rate dt,  held within [PMIN, PMAX]                  (valve position, non-windup)
//! y4 = GV/(1 + sT4),  y5 = y4/(1 + sT5),  y6 = y5/(1 + sT6),  y7 = y6/(1 + sT7)
//! PMECH_HP = K1·y4 + K3·y5 + K5·y6 + K7·y7
//! PMECH_LP = K2·y4 + K4·y5 + K6·y6 + K8·y7
//! ```
//!
//! PSS/E gives PMECH_HP to the machine of the record's bus and PMECH_LP to the machine JBUS, M.
//! gridfmu supports the common case of one machine: with JBUS = 0 both parts drive the record's
//! machine, `PMECH_HP + PMECH_LP` (the grid makes the torque by its `Conventions`). A record with a second machine (JBUS ≠ 0) is refused
//! when it gives that machine power (K2, K4, K6 or K8 ≠ 0); with all four 0 the second machine
//! receives nothing, and it is left alone here.
//!
//! At the steady state of mechanical torque Tm0 at ω = 1: `GV = y4 = … = y7 = Tm0/ΣK` (ΣK =
//! K1 + … + K8), which must lie within [PMIN, PMAX], the speed relay's state 0 and the reference
//! `P0 = GV`. A time constant of 0 removes its lag (the [`super::blocks`] convention); T3 must be
//! > 0 (it divides), T2 ≠ 0 with T1 = 0 is improper.
//!
//! Differences from ANDES, which the integrator can measure:
//! - **power or torque**: PSS/E's machine models take the torque PMECH/ω; ANDES passes the
//!   governor's output to the machine's `tm` unchanged. Here the output is PMECH; the grid divides it by ω under PSS/E's conventions (the default), not under ANDES's.
//! - **the fractions**: here K1..K8 are used as the record gives them (PSS/E); ANDES divides each
//!   by their sum. Identical when they sum to 1, as in ANDES's `ieee14.dyr`.
//! - **no second machine**: ANDES then gives its machine PMECH_HP only (the LP part is dropped);
//!   here both parts, as above. Identical when K2 = K4 = K6 = K8 = 0 (`ieee14.dyr`).

use super::blocks;
use super::dyr_check;
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};

/// The model name.
pub const MODEL: &str = "IEEEG1";

/// Number of parameters of the record after the ID (JBUS, M and 20 constants).
pub const PARAMS: usize = 22;

const NAMES: [&str; PARAMS] = [
    "JBUS", "M", "K", "T1", "T2", "T3", "UO", "UC", "PMAX", "PMIN", "T4", "K1", "K2", "T5", "K3",
    "K4", "T6", "K5", "K6", "T7", "K7", "K8",
];

/// IEEEG1 parameters in the order of the `.dyr` record, per unit on the machine base.
#[derive(Debug, Clone, PartialEq)]
pub struct Ieeeg1Params {
    /// Bus of the low-pressure machine JBUS (0: none).
    pub jbus: f64,
    /// Machine ID M of the low-pressure machine at JBUS.
    pub m: f64,
    /// Speed-relay gain K = 1/R (pu power / pu speed).
    pub k: f64,
    /// Speed-relay lag T1 (s).
    pub t1: f64,
    /// Speed-relay lead T2 (s).
    pub t2: f64,
    /// Servo time constant T3 (s), > 0.
    pub t3: f64,
    /// Valve opening rate limit UO (pu/s), > 0.
    pub uo: f64,
    /// Valve closing rate limit UC (pu/s), < 0.
    pub uc: f64,
    /// Upper valve limit PMAX (pu).
    pub pmax: f64,
    /// Lower valve limit PMIN (pu).
    pub pmin: f64,
    /// Steam chest time constant T4 (s).
    pub t4: f64,
    /// HP fraction after T4, K1.
    pub k1: f64,
    /// LP fraction after T4, K2.
    pub k2: f64,
    /// Reheater time constant T5 (s).
    pub t5: f64,
    /// HP fraction after T5, K3.
    pub k3: f64,
    /// LP fraction after T5, K4.
    pub k4: f64,
    /// Crossover time constant T6 (s).
    pub t6: f64,
    /// HP fraction after T6, K5.
    pub k5: f64,
    /// LP fraction after T6, K6.
    pub k6: f64,
    /// Second reheater time constant T7 (s).
    pub t7: f64,
    /// HP fraction after T7, K7.
    pub k7: f64,
    /// LP fraction after T7, K8.
    pub k8: f64,
}

impl Ieeeg1Params {
    /// The parameters of a record `JBUS M K T1 … K8` (22 values after the ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        slot::expect_params(MODEL, p, PARAMS, PARAMS)?;
        dyr_check::finite(MODEL, &NAMES, p)?;
        let g = Self {
            jbus: p[0],
            m: p[1],
            k: p[2],
            t1: p[3],
            t2: p[4],
            t3: p[5],
            uo: p[6],
            uc: p[7],
            pmax: p[8],
            pmin: p[9],
            t4: p[10],
            k1: p[11],
            k2: p[12],
            t5: p[13],
            k3: p[14],
            k4: p[15],
            t6: p[16],
            k5: p[17],
            k6: p[18],
            t7: p[19],
            k7: p[20],
            k8: p[21],
        };
        let jbus = dyr_check::integer(MODEL, "JBUS", g.jbus)?;
        if jbus < 0 {
            return Err(dyr_check::error(
                MODEL,
                format!("JBUS = {jbus} is not a bus number"),
            ));
        }
        let lp = [("K2", g.k2), ("K4", g.k4), ("K6", g.k6), ("K8", g.k8)];
        if jbus != 0 {
            if let Some((name, v)) = lp.iter().find(|(_, v)| *v != 0.0) {
                return Err(dyr_check::error(
                    MODEL,
                    format!(
                        "the record drives a second (low-pressure) machine, JBUS = {jbus}, M = {} \
                         ({name} = {v}); gridfmu supports one machine per governor: set JBUS = 0 \
                         to put both shafts' power on the record's machine",
                        g.m
                    ),
                ));
            }
        }
        dyr_check::non_negative(MODEL, "K", g.k)?;
        for (name, v) in [
            ("T1", g.t1),
            ("T2", g.t2),
            ("T4", g.t4),
            ("T5", g.t5),
            ("T6", g.t6),
            ("T7", g.t7),
        ] {
            dyr_check::non_negative(MODEL, name, v)?;
        }
        if g.t3 <= 0.0 {
            return Err(dyr_check::error(
                MODEL,
                format!("T3 = {} must be > 0 (the servo divides by it)", g.t3),
            ));
        }
        dyr_check::proper(MODEL, "T2", g.t2, "T1", g.t1)?;
        if g.uo <= 0.0 {
            return Err(dyr_check::error(
                MODEL,
                format!("UO = {} must be > 0", g.uo),
            ));
        }
        if g.uc >= 0.0 {
            return Err(dyr_check::error(
                MODEL,
                format!("UC = {} must be < 0", g.uc),
            ));
        }
        if g.pmin >= g.pmax {
            return Err(dyr_check::error(
                MODEL,
                format!("PMIN = {} must be < PMAX = {}", g.pmin, g.pmax),
            ));
        }
        for (name, v) in [("K1", g.k1), ("K3", g.k3), ("K5", g.k5), ("K7", g.k7)]
            .into_iter()
            .chain(lp)
        {
            dyr_check::non_negative(MODEL, name, v)?;
        }
        if g.fraction_sum() <= 0.0 {
            return Err(dyr_check::error(
                MODEL,
                "K1 .. K8 are all 0: the turbine gives no power",
            ));
        }
        Ok(g)
    }

    /// ΣK = K1 + … + K8.
    pub fn fraction_sum(&self) -> f64 {
        self.k1 + self.k2 + self.k3 + self.k4 + self.k5 + self.k6 + self.k7 + self.k8
    }
}

/// The IEEEG1 in a governor slot: its parameters and the reference P0.
#[derive(Debug, Clone, PartialEq)]
pub struct Ieeeg1 {
    /// Parameters.
    pub p: Ieeeg1Params,
    /// Reference P0 (pu valve position), set by [`SlotDevice::initialise`].
    pub p0: f64,
}

/// The turbine's outputs at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ieeeg1Outputs {
    /// PMECH_HP (pu).
    pub hp: f64,
    /// PMECH_LP (pu).
    pub lp: f64,
}

impl Ieeeg1 {
    /// The device of a record (P0 = 0 until initialised).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        Ok(Self {
            p: Ieeeg1Params::from_dyr(p)?,
            p0: 0.0,
        })
    }

    /// The four lags' outputs y4..y7 from the valve position.
    fn stages(&self, x: &[f64]) -> [f64; 4] {
        let g = &self.p;
        let gv = x[1].clamp(g.pmin, g.pmax);
        let y4 = blocks::lag_out(x[2], gv, 1.0, g.t4);
        let y5 = blocks::lag_out(x[3], y4, 1.0, g.t5);
        let y6 = blocks::lag_out(x[4], y5, 1.0, g.t6);
        let y7 = blocks::lag_out(x[5], y6, 1.0, g.t7);
        [y4, y5, y6, y7]
    }

    /// PMECH_HP and PMECH_LP (pu on the machine base).
    pub fn pmech(&self, x: &[f64]) -> Ieeeg1Outputs {
        let g = &self.p;
        let [y4, y5, y6, y7] = self.stages(x);
        Ieeeg1Outputs {
            hp: g.k1 * y4 + g.k3 * y5 + g.k5 * y6 + g.k7 * y7,
            lp: g.k2 * y4 + g.k4 * y5 + g.k6 * y6 + g.k8 * y7,
        }
    }

    /// The servo's rate-limited valve speed.
    fn valve_rate(&self, x: &[f64], s: &MachineSignals) -> f64 {
        let g = &self.p;
        let dw = s.omega - 1.0;
        let y = g.k * blocks::lead_lag_out(x[0], dw, g.t2, g.t1);
        ((self.p0 - y - x[1]) / g.t3).clamp(g.uc, g.uo)
    }
}

impl SlotDevice for Ieeeg1 {
    fn model(&self) -> &'static str {
        MODEL
    }

    fn state_names(&self) -> Vec<&'static str> {
        vec![
            "ieeeg1_relay",
            "ieeeg1_valve",
            "ieeeg1_t4",
            "ieeeg1_t5",
            "ieeeg1_t6",
            "ieeeg1_t7",
        ]
    }

    /// Valve and lags at Tm0/ΣK (within [PMIN, PMAX]), the relay at 0, P0 = Tm0/ΣK.
    fn initialise(
        &mut self,
        tm0: f64,
        _s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        let g = &self.p;
        let gv = tm0 / g.fraction_sum();
        if !(gv >= g.pmin && gv <= g.pmax) {
            return Err(SlotInitError {
                model: MODEL,
                message: format!(
                    "the valve position Tm0/(K1 + … + K8) = {tm0}/{} = {gv} pu lies outside the \
                     valve limits PMIN = {} .. PMAX = {}",
                    g.fraction_sum(),
                    g.pmin,
                    g.pmax
                ),
            });
        }
        self.p0 = gv;
        x[0] = 0.0;
        x[1..6].fill(gv);
        Ok(())
    }

    /// PMECH_HP + PMECH_LP (one machine: both shafts).
    fn output(&self, x: &[f64], _s: &MachineSignals) -> f64 {
        let o = self.pmech(x);
        o.hp + o.lp
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let g = &self.p;
        let dw = s.omega - 1.0;
        dx[0] = blocks::lead_lag_dx(x[0], dw, g.t1);
        dx[1] = blocks::integrator_nonwindup_dx(x[1], self.valve_rate(x, s), 1.0, g.pmin, g.pmax);
        let gv = x[1].clamp(g.pmin, g.pmax);
        let [y4, y5, y6, _] = self.stages(x);
        dx[2] = blocks::lag_dx(x[2], gv, 1.0, g.t4);
        dx[3] = blocks::lag_dx(x[3], y4, 1.0, g.t5);
        dx[4] = blocks::lag_dx(x[4], y5, 1.0, g.t6);
        dx[5] = blocks::lag_dx(x[5], y6, 1.0, g.t7);
    }

    fn enforce_limits(&self, x: &mut [f64]) {
        x[1] = x[1].clamp(self.p.pmin, self.p.pmax);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::math;
    use crate::power::devices::run_slot;

    /// ieee14.dyr (ANDES), generators 2 and 3: `JBUS M K T1 T2 T3 UO UC PMAX PMIN T4 K1 K2 T5 K3
    /// K4 T6 K5 K6 T7 K7 K8`.
    const IEEE14: [f64; 22] = [
        0.0, 0.0, 20.0, 0.1, 0.0, 0.2, 1.0, -1.0, 0.95, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.3, 0.0, 8.72, 0.7, 0.0,
    ];
    /// A tandem-compound set with LP fractions (K2 = 0.2, K4 = 0.2, K6 = 0.1) on one machine.
    const TANDEM: [f64; 22] = [
        0.0, 0.0, 20.0, 0.5, 0.2, 0.25, 0.5, -0.5, 1.0, 0.0, 0.3, 0.2, 0.2, 7.0, 0.2, 0.2, 0.6,
        0.1, 0.1, 0.0, 0.0, 0.0,
    ];

    fn at(omega: f64) -> MachineSignals {
        MachineSignals {
            omega,
            vt: 1.0,
            ..MachineSignals::default()
        }
    }

    fn started(p: &[f64], tm0: f64) -> (Ieeeg1, Vec<f64>) {
        let mut g = Ieeeg1::from_dyr(p).unwrap();
        let mut x = vec![f64::NAN; g.state_count()];
        g.initialise(tm0, &at(1.0), &mut x).unwrap();
        (g, x)
    }

    #[test]
    fn the_steady_state_holds_tm0() {
        for (p, tm0) in [(IEEE14, 0.4), (IEEE14, 0.95), (TANDEM, 0.7)] {
            let (g, x) = started(&p, tm0);
            let mut dx = [1.0; 6];
            g.derivatives(&x, &at(1.0), &mut dx);
            assert!(dx.iter().all(|d| d.abs() < 1e-12), "{dx:?}");
            assert!((g.output(&x, &at(1.0)) - tm0).abs() < 1e-12);
        }
        let (g, x) = started(&TANDEM, 0.7);
        let o = g.pmech(&x);
        assert!((o.hp - 0.5 * 0.7).abs() < 1e-12 && (o.lp - 0.5 * 0.7).abs() < 1e-12);
    }

    /// A speed step Δω in the linear range (|rate| < UO). With T2 = 0 the relay is K/(1 + sT1) and
    /// the servo loop 1/(1 + sT3), so the valve moves by −K·Δω·[1 − (T1·e^(−t/T1) −
    /// T3·e^(−t/T3))/(T1 − T3)]; at the end PMECH = Tm0 − K·Δω·ΣK (ΣK = 1).
    #[test]
    fn a_speed_step_gives_the_droop_response() {
        let tm0 = 0.5;
        let dw = -0.001;
        let (g, mut x) = started(&IEEE14, tm0);
        let s = at(1.0 + dw);
        let (k, t1, t3) = (20.0, 0.1, 0.2);
        let gv = |t: f64| {
            tm0 - k * dw * (1.0 - (t1 * math::exp(-t / t1) - t3 * math::exp(-t / t3)) / (t1 - t3))
        };
        let mut t = 0.0;
        for t_next in [0.1, 0.3, 1.0] {
            run_slot(&g, &mut x, &s, t_next - t, 1e-4);
            t = t_next;
            assert!((x[1] - gv(t)).abs() < 1e-10, "t {t}: {} vs {}", x[1], gv(t));
        }
        run_slot(&g, &mut x, &s, 250.0 - t, 1e-2);
        let pm = g.output(&x, &s);
        assert!((pm - (tm0 - k * dw)).abs() < 1e-8, "{pm}");
        // Both shafts of the tandem set, with its lead T2: the same final droop.
        let (g, mut x) = started(&TANDEM, 0.7);
        run_slot(&g, &mut x, &s, 120.0, 1e-3);
        let pm = g.output(&x, &s);
        assert!((pm - (0.7 - 20.0 * dw)).abs() < 1e-8, "{pm}");
    }

    /// A large under-speed: the valve opens at the rate limit UO, stops on PMAX, and closes at
    /// once when the speed returns (no windup of the integrator).
    #[test]
    fn the_rate_and_valve_limits_hold_without_windup() {
        let (g, mut x) = started(&IEEE14, 0.5);
        let low = at(0.95); // K·Δω = −1: a servo speed of 1/0.2 = 5 pu/s, limited to UO = 1
        x[0] = -0.05; // the relay at rest at the new speed
        let mut dx = [0.0; 6];
        g.derivatives(&x, &low, &mut dx);
        assert_eq!(dx[1], 1.0);
        run_slot(&g, &mut x, &low, 0.2, 1e-4);
        assert!((x[1] - 0.7).abs() < 1e-12, "{}", x[1]); // 0.2 s at 1 pu/s
        run_slot(&g, &mut x, &low, 5.0, 1e-3);
        assert_eq!(x[1], 0.95);
        g.derivatives(&x, &low, &mut dx);
        assert_eq!(dx[1], 0.0);
        // Speed back above 1: the servo closes at once, at UC = −1 (servo input −5 pu/s).
        x[0] = 0.05;
        g.derivatives(&x, &at(1.05), &mut dx);
        assert_eq!(dx[1], -1.0);
        // And from PMIN.
        let (g, mut x) = started(&IEEE14, 0.1);
        run_slot(&g, &mut x, &at(1.05), 5.0, 1e-3);
        assert_eq!(x[1], 0.0);
    }

    #[test]
    fn tm0_outside_the_valve_limits_is_refused() {
        let mut g = Ieeeg1::from_dyr(&IEEE14).unwrap();
        let mut x = [0.0; 6];
        let e = g.initialise(1.0, &at(1.0), &mut x).unwrap_err();
        assert_eq!(e.model, "IEEEG1");
        assert!(e.message.contains("PMAX = 0.95"), "{e}");
        let e = g.initialise(-0.1, &at(1.0), &mut x).unwrap_err();
        assert!(e.message.contains("PMIN = 0"), "{e}");
    }

    #[test]
    fn bad_records_are_refused() {
        let msg = |p: &[f64]| Ieeeg1::from_dyr(p).unwrap_err().message;
        assert!(msg(&IEEE14[2..]).contains("takes 22 parameters"));
        assert!(msg(&IEEE14[..21]).contains("the record has 21"));
        let with = |j: usize, v: f64| {
            let mut p = IEEE14;
            p[j] = v;
            msg(&p)
        };
        assert!(with(5, 0.0).contains("T3 = 0"));
        assert!(with(2, -20.0).contains("K = -20"));
        assert!(with(3, -0.1).contains("T1 = -0.1"));
        assert!(with(6, 0.0).contains("UO = 0"));
        assert!(with(7, 0.5).contains("UC = 0.5"));
        assert!(with(9, 1.0).contains("PMIN = 1"));
        assert!(with(17, -0.3).contains("K5 = -0.3"));
        assert!(with(19, f64::NAN).contains("T7 = NaN"));
        assert!(with(0, 2.5).contains("JBUS = 2.5"));
        let mut p = TANDEM;
        p[3] = 0.0;
        assert!(msg(&p).contains("T2 = 0.2 with T1 = 0"));
        // A second machine that receives LP power is refused; one that receives none is not.
        let mut p = TANDEM;
        p[0] = 3.0;
        p[1] = 1.0;
        let m = msg(&p);
        assert!(m.contains("JBUS = 3") && m.contains("K2 = 0.2"), "{m}");
        let mut p = IEEE14;
        p[0] = 3.0;
        assert!(Ieeeg1::from_dyr(&p).is_ok());
        let mut p = IEEE14;
        p[17] = 0.0;
        p[20] = 0.0;
        assert!(msg(&p).contains("all 0"));
    }
}
