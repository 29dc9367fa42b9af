//! Initialisation of the dynamic plant: every derivative zero at t = 0 in every case and
//! configuration (issue 3 item 4), and the network reproduces the power flow.

use gridfmu::power::case::load_case;
use gridfmu::power::plant::{Configuration, Plant, PlantConfig};

fn max_abs(v: &[f64]) -> (usize, f64) {
    v.iter().enumerate().fold(
        (0, 0.0),
        |(k, m), (i, x)| if x.abs() > m { (i, x.abs()) } else { (k, m) },
    )
}

#[test]
fn every_case_and_configuration_starts_in_equilibrium() {
    for case_name in ["ne39-pai", "ne39-paper"] {
        let case = load_case(case_name).expect("case");
        for config in Configuration::ALL {
            let mut plant = Plant::new(&case, &PlantConfig::new(config)).expect("plant");
            let dx = plant.derivatives().expect("derivatives");
            let (k, m) = max_abs(&dx);
            println!(
                "{case_name} {config}: {} states, max |dx/dt| = {m:.3e} ({})",
                dx.len(),
                plant.state_names()[k]
            );
            assert!(
                m < 1e-8,
                "{case_name} {config}: {} = {m:e}",
                plant.state_names()[k]
            );
            // The network at t = 0 reproduces the power-flow voltages.
            let pf = plant.power_flow().clone();
            for (k, vm) in plant.outputs().bus_vm.iter().enumerate() {
                assert!(
                    (vm - pf.vm[k]).abs() < 1e-9,
                    "{case_name} bus {}",
                    pf.bus[k]
                );
            }
            // Generator outputs match the power flow dispatch.
            let p_total: f64 = plant.outputs().generators.iter().map(|g| g.p_mw).sum();
            assert!(
                (p_total - pf.total_generation_mw()).abs() < 1e-6,
                "{p_total}"
            );
        }
    }
}

#[test]
fn classical_and_salient_variants_start_flat_and_ride_a_fault() {
    use gridfmu::power::case::MachineModel;
    use gridfmu::power::disturbance::Scenario;
    use gridfmu::power::plant::simulate;
    for model in [MachineModel::Classical, MachineModel::SalientOneAxis] {
        for case_name in ["ne39-pai", "ne39-paper"] {
            let mut case = load_case(case_name).expect("case");
            for m in &mut case.machines {
                m.model = model;
            }
            let cfg = PlantConfig::new(Configuration::None);
            let mut plant = Plant::new(&case, &cfg).expect("plant");
            let (k, m) = max_abs(&plant.derivatives().expect("derivatives"));
            println!(
                "{case_name} {model:?}: max |dx/dt| = {m:.3e} ({})",
                plant.state_names()[k]
            );
            assert!(m < 1e-8, "{case_name} {model:?}: {m:e}");
            let ts = simulate(&case, &cfg, &Scenario::fault_bus16(), 2.0, 0.01).expect("runs");
            assert!(ts.values.iter().all(|r| r.iter().all(|v| v.is_finite())));
            println!(
                "  fault-bus16 to 2 s: {:?}",
                ts.termination.map(|t| t.reason)
            );
        }
    }
}
