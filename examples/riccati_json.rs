//! Riccati and minimax LQG solves as a JSON filter, for cross-checks from other tools
//! (`validation/test_riccati.py` compares with scipy).
//!
//! `cargo run --release --example riccati_json < IN.json` reads one JSON object from stdin:
//! - `{"a": [[..]], "s": [[..]], "q": [[..]]}`: `care(a, s, q)`;
//! - `{"a", "b", "r", "q"}`: `care_standard(a, b, r, q)` (S = B·R⁻¹·Bᵀ);
//! - `{"model": {"a","b1","b2","c1","c2","d2"}, "weights": {"r","g"}, "tau": τ}`: `solve_tau`;
//! - the same without `tau` (optionally `"options": {"tau_min","tau_max","points","rel_tol"}`):
//!   `optimise`.
//!
//! Matrices are lists of rows. Prints the result as JSON on stdout; on failure prints
//! `{"error": MESSAGE, "kind": VARIANT}` and exits with status 2 (status 1: unreadable input).

use std::io::Read;

use gridfmu::control::care::{care, care_standard, rows};
use gridfmu::control::minimax_lqg::{DesignModel, MinimaxOptions, Weights, optimise, solve_tau};
use nalgebra::DMatrix;
use serde::Deserialize;
use serde_json::{Value, json};

#[derive(Deserialize)]
struct Plain {
    #[serde(with = "rows")]
    a: DMatrix<f64>,
    #[serde(with = "rows")]
    s: DMatrix<f64>,
    #[serde(with = "rows")]
    q: DMatrix<f64>,
}

#[derive(Deserialize)]
struct Standard {
    #[serde(with = "rows")]
    a: DMatrix<f64>,
    #[serde(with = "rows")]
    b: DMatrix<f64>,
    #[serde(with = "rows")]
    r: DMatrix<f64>,
    #[serde(with = "rows")]
    q: DMatrix<f64>,
}

#[derive(Deserialize)]
struct Design {
    model: DesignModel,
    weights: Weights,
    tau: Option<f64>,
    #[serde(default)]
    options: Option<MinimaxOptions>,
}

/// The variant name of an error's Debug form ("SingularU1 { rcond: .. }" → "SingularU1").
fn kind<E: std::fmt::Debug>(e: &E) -> String {
    format!("{e:?}")
        .split(|c: char| !c.is_alphanumeric() && c != '_')
        .next()
        .unwrap_or_default()
        .to_string()
}

fn failure<E: std::fmt::Debug + std::fmt::Display>(e: E) -> Value {
    json!({"error": e.to_string(), "kind": kind(&e)})
}

fn run(input: Value) -> Result<Value, String> {
    let obj = input.as_object().ok_or("the input must be a JSON object")?;
    let out = if obj.contains_key("model") {
        let d: Design = serde_json::from_value(input).map_err(|e| e.to_string())?;
        match d.tau {
            Some(tau) => match solve_tau(&d.model, &d.weights, tau) {
                Ok(s) => serde_json::to_value(s),
                Err(e) => Ok(failure(e)),
            },
            None => match optimise(&d.model, &d.weights, &d.options.unwrap_or_default()) {
                Ok(s) => serde_json::to_value(s),
                Err(e) => Ok(failure(e)),
            },
        }
    } else if obj.contains_key("b") {
        let p: Standard = serde_json::from_value(input).map_err(|e| e.to_string())?;
        match care_standard(&p.a, &p.b, &p.r, &p.q) {
            Ok(s) => serde_json::to_value(s),
            Err(e) => Ok(failure(e)),
        }
    } else {
        let p: Plain = serde_json::from_value(input).map_err(|e| e.to_string())?;
        match care(&p.a, &p.s, &p.q) {
            Ok(s) => serde_json::to_value(s),
            Err(e) => Ok(failure(e)),
        }
    };
    out.map_err(|e| e.to_string())
}

fn main() {
    let mut text = String::new();
    if let Err(e) = std::io::stdin().read_to_string(&mut text) {
        eprintln!("riccati_json: cannot read stdin: {e}");
        std::process::exit(1);
    }
    let input: Value = match serde_json::from_str(&text) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("riccati_json: input is not JSON: {e}");
            std::process::exit(1);
        }
    };
    match run(input) {
        Ok(v) => {
            println!("{v}");
            if v.get("error").is_some() {
                std::process::exit(2);
            }
        }
        Err(e) => {
            eprintln!("riccati_json: {e}");
            std::process::exit(1);
        }
    }
}
