//! The design pipeline end to end on the full plant: Design A and B stabilise every mode of the
//! linearised plant; the design file carries the pipeline's record and rebuilds the same closed
//! loop; infeasible and bad settings are reported with their reason.

use crate::common;

use gridfmu::control::design::{
    self, Design, DesignOrder, DesignSettings, PipelineError, ZERO_MODE_TOLERANCE,
    supplementary_from_file,
};
use gridfmu::control::design_file::DesignFile;
use gridfmu::power::case::{Case, load_case};
use gridfmu::power::plant::Configuration;

fn case() -> Case {
    load_case("ne39-paper").expect("case")
}

fn designs() -> &'static (Design, Design) {
    common::default_designs()
}

/// The settings with one description only (the structured gain reading), for tests about other
/// parts of the pipeline.
fn single(mut s: DesignSettings) -> DesignSettings {
    s.uncertainty
        .descriptions
        .retain(|d| d.name == "gain-rows-weighted");
    s
}

fn rightmost(modes: &[gridfmu::power::modal::Mode]) -> f64 {
    design::nonzero(modes)
        .iter()
        .map(|m| m.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn both_designs_stabilise_every_mode_of_the_full_plant() {
    let (a, b) = designs();
    for d in [a, b] {
        let r = rightmost(&d.closed_loop);
        assert!(r < 0.0, "{:?}: rightmost mode {r}", d.order);
        // The structural zeros are the only modes left out, and there are exactly two.
        let zeros = d
            .closed_loop
            .iter()
            .filter(|m| m.magnitude() < ZERO_MODE_TOLERANCE)
            .map(|m| if m.im > 0.0 { 2 } else { 1 })
            .sum::<usize>();
        assert!(zeros <= 2, "{:?}: {zeros} near-zero eigenvalues", d.order);
        // The Riccati solutions were checked and the design model's loop is stable.
        let m = &d.vc.minimax;
        assert!(m.residuals.0 < 1e-10 && m.residuals.1 < 1e-10);
        assert!(m.closed_loop_abscissa < 0.0);
        assert!(m.rho_xy < m.tau);
        assert!(m.tau >= m.tau_interval.0 && m.tau <= m.tau_interval.1);
        // The tuned PSS reached its target on the linearisation it was tuned on.
        let t = d.tuning.as_ref().expect("tuned");
        assert!(t.reached_target && (t.mode_after.damping - 0.15).abs() < 1e-3);
    }
}

#[test]
fn every_description_reports_its_largest_certified_scale_and_the_best_is_designed_with() {
    let (a, _) = designs();
    let vc = &a.vc;
    let s = DesignSettings::default();
    assert_eq!(vc.descriptions.len(), s.uncertainty.descriptions.len());
    // C̃1 selects δ, E'q, δm, E'm (docs/model.md §D6), derived from the Jacobian.
    assert_eq!(vc.nonlinear, vec![0, 2, 4, 6]);
    for r in &vc.descriptions {
        // At the paper's Ω nothing is feasible; there the certified α are at least the sampled.
        let sampled = &r.at_full[0];
        assert_eq!((sampled.scale, sampled.certified), (1.0, false));
        assert!(!sampled.feasible(), "{}: feasible at scale 1?", r.spec.name);
        if let Some(c) = r.at_full.iter().find(|e| e.certified) {
            for (lo, up) in sampled.channels.iter().zip(&c.channels) {
                assert!(up.alpha >= lo.alpha, "{}: {up:?} below {lo:?}", r.spec.name);
            }
        }
        let e = r
            .largest
            .as_ref()
            .unwrap_or_else(|| panic!("{}: {:?}", r.spec.name, r.failure));
        assert!(
            e.certified && e.feasible() && e.scale < 1.0,
            "{}: {e:?}",
            r.spec.name
        );
        for ch in &e.channels {
            let up = ch.alpha_upper.expect("certified");
            assert!(
                up == ch.alpha && up >= ch.alpha_lower,
                "{}: {ch:?}",
                r.spec.name
            );
        }
        // Above the largest scale something was found infeasible.
        if let Some(h) = &r.infeasible_above {
            assert!(h.scale > e.scale && !h.feasible(), "{}", r.spec.name);
        }
    }
    // The design uses the description with the largest certified scale, at or below it.
    let best = vc
        .descriptions
        .iter()
        .max_by(|x, y| {
            let sx = x.largest.as_ref().map_or(0.0, |e| e.scale);
            let sy = y.largest.as_ref().map_or(0.0, |e| e.scale);
            sx.total_cmp(&sy)
        })
        .unwrap();
    assert_eq!(vc.description, best.spec.name);
    assert!(vc.scale <= best.largest.as_ref().unwrap().scale);
    // Structure helps: every structured description reaches a larger scale than the paper's.
    let paper = vc
        .descriptions
        .iter()
        .find(|r| r.spec.name == "paper")
        .unwrap();
    let paper_scale = paper.largest.as_ref().unwrap().scale;
    assert!(best.largest.as_ref().unwrap().scale > 10.0 * paper_scale);
    // The controller is stable (the default requires it) and so is the design model's loop.
    let ac = &vc.minimax.ac;
    assert!(gridfmu::control::care::spectral_abscissa(ac).unwrap() < 0.0);
    assert!(vc.minimax.closed_loop_abscissa < 0.0);
}

#[test]
fn the_default_design_is_feasible_at_the_scale_it_reports() {
    use gridfmu::control::minimax_lqg::Problem;
    let (a, _) = designs();
    let vc = &a.vc;
    // The synthesis model's conditions hold at the controller's τ: re-solved from the model.
    let p = Problem::new(&vc.model, &vc.weights).expect("valid model");
    let sol = p.solve(vc.minimax.tau).expect("feasible at τ*");
    assert!((sol.rho_xy - vc.minimax.rho_xy).abs() <= 1e-9 * sol.rho_xy);
    // The model is the chosen description at the reported scale with its multipliers, and the
    // H∞ level of its multiplier search is below 1 there.
    let again = vc.described.scaled(&vc.multipliers.theta);
    assert_eq!(again, vc.model);
    assert!(vc.multipliers.gamma < 1.0);
    for ch in &vc.described.channels {
        assert!(
            ch.alpha_upper.is_some(),
            "designed with a certified α: {ch:?}"
        );
    }
    let half = vc.polytope.half_widths(vc.local.n(), vc.scale);
    assert!(half.iter().all(|h| *h > 0.0));
}

#[test]
fn the_design_file_rebuilds_the_same_closed_loop() {
    let (a, _) = designs();
    let s = DesignSettings::default();
    let f = a.to_file("ne39-paper", &s);
    let text = f.to_json();
    let back = DesignFile::from_json(&text).expect("parses");
    for key in [
        "design_model",
        "weights",
        "polytope",
        "alpha",
        "uncertainty",
        "tau_interval",
        "tau",
        "v_tau",
        "X",
        "Y",
        "closed_loop_modes",
    ] {
        assert!(back.extra.contains_key(key), "missing {key}");
    }
    assert_eq!(back.order, 7);
    let sup = supplementary_from_file(&back).expect("supplementary");
    let modes = design::plant_modes(&case(), Configuration::Designed, &sup).expect("modes");
    let (r1, r2) = (rightmost(&modes), rightmost(&a.closed_loop));
    assert!((r1 - r2).abs() < 1e-9, "{r1} vs {r2}");
}

#[test]
fn infeasible_polytopes_and_bad_settings_are_reported_with_the_reason() {
    // No shrinking below half the paper's Ω: no description has a controller there.
    let mut s = single(DesignSettings::default());
    s.polytope_search.shrink_to = 0.5;
    match design::voltage_design(&case(), &s) {
        Err(PipelineError::Infeasible { scale, source }) => {
            assert_eq!(scale, 0.5);
            let msg = source.to_string();
            assert!(msg.contains("no feasible") || msg.contains("τ"), "{msg}");
        }
        other => panic!("expected infeasible, got {:?}", other.map(|d| d.scale)),
    }
    for (what, f) in [
        (
            "g",
            Box::new(|s: &mut DesignSettings| s.g = 0.0) as Box<dyn Fn(&mut DesignSettings)>,
        ),
        ("d2", Box::new(|s: &mut DesignSettings| s.d2 = 0.0)),
        (
            "r_diag",
            Box::new(|s: &mut DesignSettings| s.r_diag = vec![1.0, -1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
        ),
        (
            "r_diag",
            Box::new(|s: &mut DesignSettings| s.r_diag = vec![1.0; 3]),
        ),
    ] {
        let mut s = DesignSettings::default();
        f(&mut s);
        match design::voltage_design(&case(), &s) {
            Err(PipelineError::Settings(m)) => assert!(m.contains(what), "{m}"),
            other => panic!(
                "{what}: expected a settings error, got {:?}",
                other.map(|d| d.scale)
            ),
        }
    }
}

#[test]
fn the_pipeline_also_runs_without_a_motor() {
    // ne39-pai has no motors: a 4-state design model (δ, ω, E'q, Vtr).
    let s = single(DesignSettings::default());
    let d = design::design(&load_case("ne39-pai").unwrap(), &s, DesignOrder::A).expect("design");
    assert_eq!(d.vc.local.n(), 4);
    assert!(rightmost(&d.closed_loop) < 0.0);
}

#[test]
fn omega_can_come_from_the_excursions_of_simulated_faults() {
    // Paper §5 step 1: Ω from simulated faults (configuration `avr`). With motor set (b), the
    // default (docs/plant.md, "Motor data"), all four paper scenarios ride through and bound Ω.
    let opts = design::FaultPolytope::default();
    let (_, runs) = design::fault_polytope(&case(), 4, &opts).expect("fault polytope");
    assert!(runs.iter().all(|r| r.rode_through), "{runs:?}");
    assert_eq!(runs.len(), 4);
    // With set (a) (`ne39-paper-a`) the 3-phase fault at bus 20 loses synchronism (G5) and is left
    // out, the other three bound Ω.
    let case = load_case("ne39-paper-a").expect("case");
    let (poly, runs) = design::fault_polytope(&case, 4, &opts).expect("fault polytope");
    let rode: Vec<&str> = runs
        .iter()
        .filter(|r| r.rode_through)
        .map(|r| r.scenario.as_str())
        .collect();
    assert_eq!(rode, ["line16-19-3ph", "line5-6-2lg", "bus20-load-step"]);
    // Ω = margin × the largest excursion of the runs that rode through.
    let worst_delta = runs
        .iter()
        .filter(|r| r.rode_through)
        .map(|r| r.excursion[0])
        .fold(0.0, f64::max);
    assert!((poly.delta_deg - (worst_delta * opts.margin).to_degrees()).abs() < 1e-9);
    assert!(poly.vtr_pu > 0.1 && poly.omega_pu > 0.0 && poly.em_pu > 0.0);
    // The pipeline designs on it.
    let s = single(DesignSettings {
        polytope_source: design::PolytopeSource::Faults,
        ..DesignSettings::default()
    });
    let vc = design::voltage_design(&case, &s).expect("design on the fault polytope");
    assert_eq!(vc.polytope, poly);
    assert_eq!(vc.fault_runs.len(), 4);
}
