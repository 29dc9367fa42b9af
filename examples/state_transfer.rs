//! Moves an FMU's serialised state between processes (and platforms): one run saves the state at
//! T1, another restores it in a fresh instance and continues. `./test.sh` saves on linux64 and
//! resumes on win64 under Wine, and the other way round (validation/test_win64.py).
//!
//! Usage:
//!   state_transfer run    FMU T_END CSV          one uninterrupted run from 0
//!   state_transfer save   FMU T1 STATE           run to T1, write fmi2SerializeFMUstate's bytes
//!   state_transfer resume FMU STATE T1 T_END CSV restore them in a fresh instance, go on to T_END
//!
//! Every real input is driven by the same sawtooth of the step index (no transcendental function,
//! so the driver computes the same bits everywhere): u = 1e-3·(k mod 50)/50, step 5 ms. The CSV
//! holds time and every real output at each communication point, each number in Rust's shortest
//! round-trip form, so that a reader compares bits, not printed digits.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::Arc;

use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::variables::VarType;

/// Communication step (s): the paper experiments' step (docs/experiments.md).
const STEP: f64 = 0.005;

type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

fn reals(fmu: &Fmu, causality: &str) -> Vec<(String, u32)> {
    fmu.variables()
        .iter()
        .filter(|v| v.causality == causality && v.ty == Some(VarType::Real))
        .map(|v| (v.name.clone(), v.value_reference))
        .collect()
}

fn input_at(k: u64) -> f64 {
    1e-3 * ((k % 50) as f64) / 50.0
}

fn initialised(fmu: &Arc<Fmu>) -> Result<Instance> {
    let i = Instance::new(fmu, "transfer", InstantiateOptions::default())?;
    i.setup_experiment(0.0, None)?;
    i.enter_initialization_mode()?;
    i.exit_initialization_mode()?;
    Ok(i)
}

/// Steps k0..k1 (t = k·STEP), appending a CSV row per communication point after k0.
fn steps(i: &Instance, fmu: &Fmu, k0: u64, k1: u64, csv: Option<&mut String>) -> Result<()> {
    let inputs: Vec<u32> = reals(fmu, "input").into_iter().map(|(_, r)| r).collect();
    let outputs: Vec<u32> = reals(fmu, "output").into_iter().map(|(_, r)| r).collect();
    let mut rows = csv;
    let mut y = vec![0.0; outputs.len()];
    for k in k0..k1 {
        i.set_real(&inputs, &vec![input_at(k); inputs.len()])?;
        i.do_step(k as f64 * STEP, STEP)?;
        if let Some(out) = rows.as_deref_mut() {
            i.get_real_into(&outputs, &mut y)?;
            write!(out, "{:?}", (k + 1) as f64 * STEP)?;
            for v in &y {
                write!(out, ",{v:?}")?;
            }
            out.push('\n');
        }
    }
    Ok(())
}

fn header(fmu: &Fmu) -> String {
    let mut h = String::from("time");
    for (n, _) in reals(fmu, "output") {
        h.push(',');
        h.push_str(&n);
    }
    h.push('\n');
    h
}

fn index(t: &str) -> Result<u64> {
    let t: f64 = t.parse()?;
    let k = (t / STEP).round();
    if !(k >= 0.0 && (k * STEP - t).abs() < 1e-9) {
        return Err(format!("{t} s is not a multiple of the {STEP} s step").into());
    }
    Ok(k as u64)
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    match a.as_slice() {
        ["run", fmu, t_end, csv] => {
            let fmu = Fmu::load(Path::new(fmu))?;
            let i = initialised(&fmu)?;
            let mut out = header(&fmu);
            steps(&i, &fmu, 0, index(t_end)?, Some(&mut out))?;
            std::fs::write(csv, out)?;
        }
        ["save", fmu, t1, state] => {
            let fmu = Fmu::load(Path::new(fmu))?;
            let i = initialised(&fmu)?;
            steps(&i, &fmu, 0, index(t1)?, None)?;
            std::fs::write(state, i.serialize_state()?)?;
        }
        ["resume", fmu, state, t1, t_end, csv] => {
            let fmu = Fmu::load(Path::new(fmu))?;
            let i = initialised(&fmu)?;
            i.restore_serialized(&std::fs::read(state)?)?;
            let mut out = header(&fmu);
            steps(&i, &fmu, index(t1)?, index(t_end)?, Some(&mut out))?;
            std::fs::write(csv, out)?;
        }
        _ => {
            return Err(
                "usage: state_transfer run FMU T_END CSV | save FMU T1 STATE | \
                        resume FMU STATE T1 T_END CSV"
                    .into(),
            );
        }
    }
    Ok(())
}
