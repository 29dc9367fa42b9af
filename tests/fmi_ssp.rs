//! SSP 1.0 packages (`gridfmu::fmi::ssp`): what a written package holds, and the errors a wiring
//! that does not match the FMUs gets (each names what is wrong). fmpy runs the packages in
//! `validation/test_ssp.py`.

use crate::common;

use std::io::Read;

use gridfmu::fmi::ssp::{ConnectorKind, SspComponent, SspSystem, system_structure, write_ssp};

fn system() -> SspSystem {
    let ctrl = common::controller_fmu();
    SspSystem {
        name: "loop".into(),
        components: vec![SspComponent {
            name: "ctrl".into(),
            fmu: ctrl,
            connectors: vec![
                ("G4.dVtr".into(), ConnectorKind::Input),
                ("G4.Vc".into(), ConnectorKind::Output),
                ("enablePss".into(), ConnectorKind::Parameter),
            ],
        }],
        connections: vec![(
            "ctrl".into(),
            "G4.Vc".into(),
            "ctrl".into(),
            "G4.dVtr".into(),
        )],
        parameters: vec![("ctrl".into(), "enablePss".into(), 0.0)],
        default_experiment: Some((0.0, 2.5)),
        communication_step: Some(0.001),
        description: "test".into(),
    }
}

#[test]
fn a_package_holds_the_ssd_and_the_fmus() {
    let dir = common::temp_dir("ssp");
    let path = write_ssp(&system(), &dir.join("sub").join("loop.ssp")).expect("written");
    let mut z = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
    let mut ssd = String::new();
    z.by_name("SystemStructure.ssd")
        .unwrap()
        .read_to_string(&mut ssd)
        .unwrap();
    let fmu_len = z
        .by_name("resources/ctrl_RobustExcitation.fmu")
        .unwrap()
        .size();
    assert_eq!(
        fmu_len,
        std::fs::metadata(common::controller_fmu()).unwrap().len()
    );
    for needle in [
        r#"version="1.0""#,
        r#"source="resources/ctrl_RobustExcitation.fmu""#,
        r#"<ssd:Connector name="G4.dVtr" kind="input"><ssc:Real/></ssd:Connector>"#,
        r#"<ssd:Connector name="enablePss" kind="parameter"><ssc:Boolean/></ssd:Connector>"#,
        r#"<ssv:Parameter name="enablePss"><ssv:Boolean value="false"/></ssv:Parameter>"#,
        r#"startElement="ctrl" startConnector="G4.Vc" endElement="ctrl" endConnector="G4.dVtr""#,
        r#"<ssd:DefaultExperiment startTime="0.0" stopTime="2.5">"#,
        // The step as the Open Simulation Platform's annotation (what libcosim reads).
        r#"xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations""#,
        r#"<ssc:Annotation type="com.opensimulationplatform">"#,
        r#"<osp:FixedStepAlgorithm baseStepSize="0.001"/>"#,
    ] {
        assert!(ssd.contains(needle), "missing {needle} in\n{ssd}");
    }
}

#[test]
fn a_wiring_that_does_not_match_the_fmus_is_refused_with_what_is_wrong() {
    let mut s = system();
    s.components[0].connectors[0].0 = "G4.noSuchInput".into();
    let e = system_structure(&s).unwrap_err().to_string();
    assert!(e.contains("no variable `G4.noSuchInput`"), "{e}");

    let mut s = system();
    s.components[0].connectors[1].1 = ConnectorKind::Input; // G4.Vc is an output
    let e = system_structure(&s).unwrap_err().to_string();
    assert!(e.contains("`G4.Vc` has causality `output`"), "{e}");

    let mut s = system();
    s.connections[0] = (
        "ctrl".into(),
        "G4.dVtr".into(),
        "ctrl".into(),
        "G4.Vc".into(),
    );
    let e = system_structure(&s).unwrap_err().to_string();
    assert!(e.contains("ctrl.G4.dVtr is not an output connector"), "{e}");

    let mut s = system();
    s.parameters[0].1 = "Kstab".into();
    let e = system_structure(&s).unwrap_err().to_string();
    assert!(
        e.contains("parameter ctrl.Kstab has no parameter connector"),
        "{e}"
    );

    let mut s = system();
    s.components[0].fmu = "/nonexistent/x.fmu".into();
    let e = system_structure(&s).unwrap_err().to_string();
    assert!(
        e.contains("/nonexistent/x.fmu") && e.contains("cannot open"),
        "{e}"
    );

    // Nothing is written when the check fails.
    let dir = common::temp_dir("ssp-bad");
    let p = dir.join("bad.ssp");
    assert!(write_ssp(&s, &p).is_err());
    assert!(!p.exists());
}
