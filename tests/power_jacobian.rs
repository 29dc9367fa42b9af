//! The plant's finite-difference Jacobian (what `gridfmu modes` and the design use) against an
//! analytic one on a case where they must agree exactly: on `ne39-pai` (linear network, constant-
//! impedance loads, no motors) the rows and columns of G4's own states in the full plant's Jacobian
//! are the analytic Jacobian of G4 against its Thevenin equivalent (every other state held, the
//! network linear: perturbing G4 alone sees exactly that equivalent).

use gridfmu::power::case::load_case;
use gridfmu::power::plant::local::LocalModel;
use gridfmu::power::plant::{Configuration, Plant, PlantConfig};

#[test]
fn finite_differences_of_the_plant_match_the_analytic_jacobian() {
    let case = load_case("ne39-pai").unwrap();
    let mut plant = Plant::new(&case, &PlantConfig::new(Configuration::None)).unwrap();
    let names = plant.state_names().to_vec();
    let local = LocalModel::new(plant.local_unit(4).unwrap());
    let analytic = local.jacobian(&local.x0());
    let idx: Vec<usize> = ["delta", "omega", "Eqp", "Vtr"]
        .iter()
        .map(|s| names.iter().position(|n| n == &format!("G4.{s}")).unwrap())
        .collect();
    for eps in [1e-4, 1e-6] {
        let j = plant.linearise(eps).unwrap();
        let mut worst: f64 = 0.0;
        for (r, &pr) in idx.iter().enumerate() {
            for (c, &pc) in idx.iter().enumerate() {
                let a = analytic[r][c];
                worst = worst.max((j[(pr, pc)] - a).abs() / (1.0 + a.abs()));
            }
        }
        println!("eps {eps:e}: worst relative difference {worst:.2e}");
        // Central differences: truncation ~eps², rounding ~1e-16/eps.
        assert!(worst < 1e-7, "eps {eps}: {worst:e}");
    }
}
