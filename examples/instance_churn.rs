//! Instantiate/free churn for leak checking: loads an FMU once, then N times instantiates it,
//! initialises, runs a few steps with changing inputs, saves/serialises/restores a state, and
//! frees it. Run under valgrind (`./test.sh` does) or LeakSanitizer.
//!
//! Usage: instance_churn FMU [CYCLES]

use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::variables::VarType;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: instance_churn FMU [CYCLES]")?;
    let cycles: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(1000);
    let fmu = Fmu::load(std::path::Path::new(&path))?;
    let inputs: Vec<u32> = fmu
        .variables()
        .iter()
        .filter(|v| v.causality == "input" && v.ty == Some(VarType::Real))
        .map(|v| v.value_reference)
        .collect();
    for k in 0..cycles {
        let opts = InstantiateOptions {
            logging_on: k % 2 == 0,
            echo: false,
        };
        let i = Instance::new(&fmu, &format!("churn{k}"), opts)?;
        i.setup_experiment(0.0, None)?;
        i.enter_initialization_mode()?;
        i.exit_initialization_mode()?;
        let mut t = 0.0;
        for s in 0..10 {
            let u = vec![1e-3 * (s as f64); inputs.len()];
            i.set_real(&inputs, &u)?;
            i.do_step(t, 1e-3)?;
            t += 1e-3;
        }
        let st = i.serialize_state()?;
        i.restore_serialized(&st)?;
        let _ = i.do_step(t + 1.0, 1e-3); // an error path too (logged, refused)
        drop(i);
    }
    println!("{cycles} instantiate/run/free cycles of {path}: ok");
    Ok(())
}
