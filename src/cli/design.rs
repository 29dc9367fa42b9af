//! `gridfmu design`: the paper's design pipeline, from the plant to a design file; and the helper
//! that gives `simulate`, `modes` and `export` the designed controllers of a configuration.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context;
use gridfmu::control::design::{self, Design, DesignOrder, DesignSettings, dominant};
use gridfmu::power::case::load_case;

/// Arguments of `gridfmu design`.
#[derive(Debug, Clone, clap::Args)]
pub struct DesignArgs {
    /// Built-in case name (ne39-paper, ne39-paper-a, ne39-paper-cgmes, ne39-pai) or a case file.
    #[arg(long, default_value = "ne39-paper")]
    pub case: String,
    /// Design order: A (voltage controller first, then the PSS with it in the loop) or B (PSS first).
    #[arg(long, default_value = "A")]
    pub order: DesignOrder,
    /// Design settings (TOML; every key optional, defaults in docs/design.md).
    #[arg(long)]
    pub settings: Option<PathBuf>,
    /// The design file to write.
    #[arg(long)]
    pub out: PathBuf,
    /// Also design the enhanced controller (beyond the paper: integral action, anti-windup,
    /// supervision; docs/design.md) on the voltage design and write it into the file's `enhanced`
    /// section (order A only).
    #[arg(long)]
    pub enhanced: bool,
}

pub use gridfmu::studies::designs::{compute, load_settings, plant_config};

/// Run `gridfmu design`.
pub fn run(a: &DesignArgs) -> anyhow::Result<()> {
    super::output_file("--out", &a.out)?;
    let case = load_case(&a.case).with_context(|| format!("loading case `{}`", a.case))?;
    let settings = load_settings(a.settings.as_deref())?;
    let started = Instant::now();
    if a.enhanced && a.order != DesignOrder::A {
        anyhow::bail!("--enhanced designs on Design A's voltage design: use it with --order A");
    }
    let (d, e) = if a.enhanced {
        let (d, e) = gridfmu::studies::designs::compute_enhanced(&case, &settings)?;
        (d, Some(e))
    } else {
        (compute(&case, &settings, a.order)?, None)
    };
    let wall = started.elapsed().as_secs_f64();
    let file = match &e {
        Some(e) => gridfmu::studies::designs::enhanced_file(&case.name, &d, e, &settings),
        None => d.to_file(&case.name, &settings),
    };
    std::fs::write(&a.out, format!("{}\n", file.to_json()))
        .with_context(|| format!("writing {}", a.out.display()))?;
    out!("{}", summary(&d, &settings));
    if let Some(e) = &e {
        out!("{}", enhanced_summary(e, &settings));
    }
    outln!("design computed in {wall:.3} s -> {}", a.out.display());
    Ok(())
}

/// A text summary of the enhanced controller.
pub fn enhanced_summary(e: &design::EnhancedOutcome, settings: &DesignSettings) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let es = &settings.enhanced;
    let p = &e.design.params;
    let m = &e.design.minimax;
    let _ = writeln!(
        s,
        "enhanced controller: topology {:?} (kp = {}), integral weight {}, order {}, Vc limits [{:.4}, {:.4}] pu (from the exciter), authority {}",
        es.topology,
        -p.dc,
        es.integral_weight,
        p.order(),
        p.vc_min,
        p.vc_max,
        p.authority.map_or("none".into(), |a| format!("±{a} pu"))
    );
    let _ = writeln!(
        s,
        "  τ* = {:.5e} in [{:.4e}, {:.4e}], V_τ* = {:.5e}; controller abscissa {:+.4} 1/s; design model in closed loop {:+.4} 1/s",
        m.tau,
        m.tau_interval.0,
        m.tau_interval.1,
        m.v_tau,
        e.design.controller_abscissa,
        m.closed_loop_abscissa
    );
    let sv = &p.supervision;
    let _ = writeln!(
        s,
        "  supervision: {} (dip {} pu, recovery {} pu, hold {} s, ramp {} s, overvoltage {} pu, reset {})",
        if sv.enabled { "on" } else { "off" },
        sv.dip_pu,
        sv.recover_pu,
        sv.hold_s,
        sv.ramp_s,
        sv.overvoltage_pu,
        sv.reset
    );
    let q = &e.pss;
    let _ = writeln!(
        s,
        "  PSS on G{} tuned with it: Kstab = {:.4}, Tw = {} s, T1 = T3 = {:.4} s, T2 = T4 = {:.4} s",
        settings.pss_generator, q.Kstab, q.Tw, q.T1, q.T2
    );
    let (right, osc) = dominant(&e.closed_loop);
    if let (Some(r), Some(o)) = (right, osc) {
        let _ = writeln!(
            s,
            "  full plant, enhanced: rightmost {:+.4} ± j{:.4}, rightmost oscillatory {:+.4} ± j{:.4} (ζ {:.4})",
            r.re,
            r.im.abs(),
            o.re,
            o.im.abs(),
            o.damping
        );
    }
    s
}

/// A text summary of a design, beside the paper's numbers.
pub fn summary(d: &Design, settings: &DesignSettings) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let vc = &d.vc;
    let m = &vc.minimax;
    let u = &vc.local.unit;
    let _ = writeln!(
        s,
        "design model: G{} + exciter (Ka = {}, Tr = {} s) + transducer{} against Z_th = {:.5}{:+.5}j pu",
        u.generator,
        u.exciter.ka,
        u.exciter.tr,
        if u.motor.is_some() {
            " + IM at its terminal"
        } else {
            ""
        },
        u.thevenin.z.re,
        u.thevenin.z.im
    );
    let names = vc.local.state_names();
    let nl: Vec<&str> = vc.nonlinear.iter().map(|&i| names[i].as_str()).collect();
    let _ = writeln!(
        s,
        "Ω: {}; nonlinear states (C̃1): {}",
        match settings.polytope_source {
            design::PolytopeSource::Paper => "the paper's corners",
            design::PolytopeSource::Faults => "the simulated faults' excursions",
        },
        nl.join(", ")
    );
    let _ = writeln!(
        s,
        "uncertainty descriptions: the largest scale of Ω with a controller ({}), the H∞ level γ* there (< 1: feasible; (27) alone / (26) alone), and α at the paper's Ω (sampled … certified; the paper's α = 0.925):",
        if settings.uncertainty.certify {
            "α certified by branch and bound"
        } else {
            "α sampled, not certified"
        }
    );
    let _ = writeln!(
        s,
        "  {:<20} {:>4}  {:>13}  {:>22}  {:>26}  {:>8}",
        "description", "IQCs", "largest scale", "γ* (X / Y)", "α at scale 1", "γ* at 1"
    );
    for r in &vc.descriptions {
        let (scale, gamma) = match &r.largest {
            Some(e) => (
                format!("{:.4}{}", e.scale, if e.certified { "" } else { " (s)" }),
                format!(
                    "{:.3} ({:.3} / {:.3})",
                    e.multipliers.gamma, e.multipliers.gamma_x, e.multipliers.gamma_y
                ),
            ),
            None => ("none".into(), r.failure.clone().unwrap_or_default()),
        };
        let k = r.at_full.first().map_or(0, |e| e.channels.len());
        let alpha = if k == 1 {
            let lo = r
                .at_full
                .iter()
                .find(|e| !e.certified)
                .map(|e| e.channels[0].alpha);
            let up = r
                .at_full
                .iter()
                .find(|e| e.certified)
                .map(|e| e.channels[0].alpha);
            match (lo, up) {
                (Some(l), Some(u)) => format!("{l:.4} … {u:.4}"),
                (Some(l), None) => format!("{l:.4}"),
                _ => "-".into(),
            }
        } else {
            format!("{k} channels")
        };
        let g1 = r
            .at_full
            .first()
            .map_or("-".into(), |e| format!("{:.3}", e.multipliers.gamma));
        let _ = writeln!(
            s,
            "  {:<20} {:>4}  {:>13}  {:>22}  {:>26}  {:>8}",
            r.spec.name, k, scale, gamma, alpha, g1
        );
    }
    let half = vc.polytope.half_widths(vc.local.n(), vc.scale);
    let _ = writeln!(
        s,
        "designed with '{}' ({}) at scale {:.4} of Ω: {}",
        vc.description,
        if settings.uncertainty.design_with == "best" {
            "the largest certified scale"
        } else {
            "as set"
        },
        vc.scale,
        names
            .iter()
            .zip(&half)
            .map(|(n, h)| if n.starts_with("delta") {
                format!("{n} ± {:.2}°", h.to_degrees())
            } else {
                format!("{n} ± {h:.4}")
            })
            .collect::<Vec<_>>()
            .join(", ")
    );
    if vc.fractions.len() > 1 || vc.fractions.first().is_some_and(|f| f.0 < 1.0) {
        let _ = writeln!(
            s,
            "  for a stable controller (Ac Hurwitz) the scale was lowered: {}",
            vc.fractions
                .iter()
                .map(|(f, sc, a)| format!("{f:.3} × edge = {sc:.4}: abscissa of Ac {a:+.3}"))
                .collect::<Vec<_>>()
                .join("; ")
        );
    }
    let mm = &vc.multipliers;
    for (ch, th) in vc.described.channels.iter().zip(&mm.theta) {
        let _ = writeln!(
            s,
            "  IQC {:<8} α = {:.4e} (sampled {:.4e}{}), θ = {:.3e}",
            ch.name,
            ch.alpha,
            ch.alpha_lower,
            ch.alpha_upper
                .map_or(String::new(), |u| format!(", certified ≤ {u:.4e}")),
            th
        );
    }
    let _ = writeln!(
        s,
        "  multipliers: τ = {:.4e}, γ* = {:.4} ((27) alone {:.4}, (26) alone {:.4})",
        mm.tau, mm.gamma, mm.gamma_x, mm.gamma_y
    );
    let _ = writeln!(
        s,
        "the paper's single IQC at the paper's Ω: {}",
        vc.paper_conditions.summary
    );
    let _ = writeln!(
        s,
        "tau interval [{:.6e}, {:.6e}], tau* = {:.6e}, V_tau* = {:.6e}, rho(XY) = {:.4e}, Riccati residuals {:.1e} / {:.1e}",
        m.tau_interval.0, m.tau_interval.1, m.tau, m.v_tau, m.rho_xy, m.residuals.0, m.residuals.1
    );
    let _ = writeln!(
        s,
        "design model in closed loop: spectral abscissa {:.4} 1/s",
        m.closed_loop_abscissa
    );
    let p = &d.pss;
    let _ = writeln!(
        s,
        "PSS on G{} ({:?}): Kstab = {:.4}, Tw = {} s, T1 = {:.4} s, T2 = {:.4} s, T3 = {:.4} s, T4 = {:.4} s (paper: 0.43, 5, 0.25, 0.02, 0.252, 0.039)",
        settings.pss_generator, settings.pss, p.Kstab, p.Tw, p.T1, p.T2, p.T3, p.T4
    );
    if let Some(t) = &d.tuning {
        let _ = writeln!(
            s,
            "  tuned at G{}'s mode {:+.4} ± j{:.4} (ζ {:.4}): GEP phase {:.1}°, lead {:.1}°, -> {:+.4} ± j{:.4} (ζ {:.4}{})",
            settings.pss_generator,
            t.mode_before.re,
            t.mode_before.im,
            t.mode_before.damping,
            t.gep_phase_deg,
            t.lead_deg,
            t.mode_after.re,
            t.mode_after.im,
            t.mode_after.damping,
            if t.reached_target {
                ""
            } else {
                ", target not reached"
            }
        );
    }
    let (right, osc) = dominant(&d.closed_loop);
    let paper = match d.order {
        DesignOrder::A => "-0.51 ± j0.326",
        DesignOrder::B => "-0.0091 ± j3.04",
    };
    let fmt = |m: Option<gridfmu::control::pss_tuning::ModeSummary>| {
        m.map_or("none".to_string(), |m| {
            format!(
                "{:+.4} ± j{:.4} ({:.3} Hz, ζ {:.4})",
                m.re, m.im, m.freq_hz, m.damping
            )
        })
    };
    let _ = writeln!(
        s,
        "full plant, Design {:?}: rightmost {}, rightmost oscillatory {}  (paper's dominant mode {paper})",
        d.order,
        fmt(right),
        fmt(osc)
    );
    let (vr, vo) = dominant(&d.vc.vc_only);
    let _ = writeln!(
        s,
        "full plant, voltage controller only (vc): rightmost {}, rightmost oscillatory {}",
        fmt(vr),
        fmt(vo)
    );
    s
}
