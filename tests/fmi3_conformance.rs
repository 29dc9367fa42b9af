//! The FMI 3.0 conformance matrix (examples/conformance3.rs) on freshly exported FMI 3.0 FMUs:
//! every one of the 75 functions in every reachable state of the FMI 3.0 co-simulation state
//! machine, and with bad arguments, gives the status of the table written from the FMI 3.0
//! standard, logs every status other than fmi3OK, and leaves the instance in Terminated after
//! every fmi3Error.

use crate::common;

#[allow(dead_code)]
#[path = "../examples/conformance3.rs"]
mod conformance3;

use gridfmu::fmi::instance::FmiVersion;
use gridfmu::fmus;

/// The three FMUs of the default export (the controller with the test design: the state machine
/// does not depend on the design), as FMI 3.0 FMUs in a fresh folder.
fn export_fmi3() -> std::path::PathBuf {
    let dir = common::temp_dir("conformance3");
    for cfg in fmus::default_configs_for(common::test_design()).expect("configs") {
        fmus::export_as(
            FmiVersion::Fmi3,
            &cfg,
            common::library(),
            &dir,
            "conformance test",
        )
        .expect("export");
    }
    dir
}

#[test]
fn every_exported_fmi3_fmu_passes_the_conformance_matrix() {
    let dir = export_fmi3();
    let found = conformance3::fmi3_fmus(&dir).expect("list");
    assert_eq!(found.len(), 3, "{found:?}");
    let rep = conformance3::check_dir(&dir).expect("conformance run");
    println!("{}", rep.summary());
    assert!(rep.calls > 2000, "{}", rep.summary());
    assert!(
        rep.mismatches + rep.unlogged == 0,
        "{}\n{}",
        rep.summary(),
        rep.problems.join("\n")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_fmi3_expected_table_follows_the_standard() {
    use conformance3::{Caps, DISCARD, ERROR, Expect, OK, St, expected};
    let caps = Caps {
        can_get_set_state: true,
        can_serialize_state: true,
        ..Caps::default()
    };
    let e = |f: &str, s: St| expected(f, s, &caps);
    assert_eq!(e("fmi3DoStep", St::StepMode), Expect::Status(OK));
    assert_eq!(
        e("fmi3DoStep", St::StepDiscard),
        Expect::Either(OK, DISCARD)
    );
    assert_eq!(
        e("fmi3DoStep", St::InitializationMode),
        Expect::Status(ERROR)
    );
    // FMI 3.0 reads start values in Instantiated (FMI 2.0 does not).
    assert_eq!(e("fmi3GetFloat64", St::Instantiated), Expect::Status(OK));
    assert_eq!(
        e("fmi3GetFloat64", St::TerminatedAfterError),
        Expect::Status(OK)
    );
    assert_eq!(e("fmi3SetFloat64", St::Terminated), Expect::Status(ERROR));
    assert_eq!(e("fmi3SetFloat64", St::StepDiscard), Expect::Status(OK));
    assert_eq!(e("fmi3Terminate", St::Terminated), Expect::Status(ERROR));
    assert_eq!(e("fmi3Terminate", St::StepDiscard), Expect::Status(OK));
    assert_eq!(
        e("fmi3EnterConfigurationMode", St::Instantiated),
        Expect::Status(ERROR)
    );
    assert_eq!(e("fmi3EnterEventMode", St::StepMode), Expect::Status(ERROR));
    assert_eq!(
        e("fmi3GetFMUState", St::TerminatedAfterError),
        Expect::Status(OK)
    );
    assert_eq!(
        e("fmi3EnterInitializationMode", St::AfterReset),
        Expect::Status(OK)
    );
    assert_eq!(
        e("fmi3FreeInstance", St::TerminatedAfterError),
        Expect::Void
    );
    // Capabilities not declared: refused in every state.
    assert_eq!(
        e("fmi3GetDirectionalDerivative", St::StepMode),
        Expect::Status(ERROR)
    );
    let no_state = Caps::default();
    assert_eq!(
        expected("fmi3GetFMUState", St::StepMode, &no_state),
        Expect::Status(ERROR)
    );
}

/// The light scan of modelDescription.xml takes array variables (with `<Dimension>` children,
/// as the controller's Ac, Bc, Cc are to become) for arrays, never for scalars.
#[test]
fn the_description_scan_tells_arrays_from_scalars() {
    let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}">
  <CoSimulation modelIdentifier="M" canGetAndSetFMUState="true" hasEventMode="false"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="Ac" valueReference="6" causality="parameter" variability="fixed" start="1 2 3 4 5 6">
      <Dimension start="2"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="u" valueReference="7" description="a > b" causality="input" start="0"/>
    <Int32 name="n" valueReference="8" causality="structuralParameter" variability="fixed" start="2"/>
  </ModelVariables>
</fmiModelDescription>"#;
    let d = conformance3::Desc::parse(xml).expect("scan");
    assert_eq!(d.fmi_version, "3.0");
    assert_eq!(d.model_identifier, "M");
    assert!(d.caps.can_get_set_state && !d.caps.can_serialize_state && d.caps.structural);
    let names: Vec<(&str, u32, Option<Option<usize>>)> = d
        .vars
        .iter()
        .map(|v| (v.name.as_str(), v.vr, v.elements))
        .collect();
    assert_eq!(
        names,
        [
            ("time", 0, None),
            ("Ac", 6, Some(Some(6))),
            ("u", 7, None),
            ("n", 8, None)
        ]
    );
    assert_eq!(d.vars[2].causality, "input");
}
