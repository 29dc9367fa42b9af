//! The conformance matrix (examples/conformance.rs) on freshly exported FMUs: every one of the
//! 34 functions in every reachable state and with bad arguments gives the status of the
//! docs/model.md §F table, logs every error, and leaves the instance usable.

use crate::common;

#[allow(dead_code)]
#[path = "../examples/conformance.rs"]
mod conformance;

use gridfmu::fmus;

/// Open findings (reported, FMU not yet changed): add a line per finding, remove it when fixed.
/// (The first run found one — fmi2SetFMUstate refused a state taken in the Error phase because it
/// re-validated the parameters — and it was fixed in the controller.)
const KNOWN_FINDINGS: &[&str] = &[];

#[test]
fn every_exported_fmu_passes_the_conformance_matrix() {
    let dir = common::temp_dir("conformance");
    for cfg in common::default_configs() {
        fmus::export(&cfg, common::library(), &dir, "conformance test").expect("export");
    }
    let found = conformance::gridfmu_fmus(&dir).expect("list");
    assert!(found.len() >= 2, "{found:?}");
    let rep = conformance::check_dir(&dir).expect("conformance run");
    println!("{}", rep.summary());
    assert!(rep.calls > 500, "{}", rep.summary());
    // Findings of the matrix that are reported and not yet fixed in the FMU (the expected
    // table is not bent to hide them): each must stay the exact problem it was, and any other
    // mismatch fails.
    let unknown: Vec<&String> = rep
        .problems
        .iter()
        .filter(|p| !KNOWN_FINDINGS.iter().any(|k| p.starts_with(k)))
        .collect();
    for p in &rep.problems {
        println!("finding: {p}");
    }
    assert!(
        unknown.is_empty(),
        "{}\n{}",
        rep.summary(),
        unknown
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
    assert!(
        rep.mismatches + rep.unlogged <= KNOWN_FINDINGS.len(),
        "{}",
        rep.summary()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_expected_table_follows_the_spec() {
    use conformance::{Expect, St, expected};
    use gridfmu::fmi::types::Fmi2Status::*;
    assert_eq!(
        expected("fmi2DoStep", St::StepComplete, true),
        Expect::Status(Ok)
    );
    assert_eq!(
        expected("fmi2DoStep", St::StepFailed, true),
        Expect::Status(Error)
    );
    assert_eq!(
        expected("fmi2GetReal", St::Instantiated, true),
        Expect::Status(Error)
    );
    assert_eq!(
        expected("fmi2SetReal", St::Terminated, true),
        Expect::Status(Error)
    );
    assert_eq!(
        expected("fmi2Terminate", St::Terminated, true),
        Expect::Status(Error)
    );
    assert_eq!(
        expected("fmi2GetStatus", St::StepFailed, true),
        Expect::Status(Discard)
    );
    assert_eq!(
        expected("fmi2CancelStep", St::StepComplete, true),
        Expect::Status(Error)
    );
    assert_eq!(
        expected("fmi2EnterInitializationMode", St::AfterReset, true),
        Expect::Status(Ok)
    );
    assert_eq!(expected("fmi2FreeInstance", St::Error, true), Expect::Void);
}
