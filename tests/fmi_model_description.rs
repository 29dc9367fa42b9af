//! The checked-in modelDescription/ files are those the code generates, and they follow the
//! rules of docs/model.md §F that fmpy's validator does not all check.

use crate::common;

use gridfmu::fmi::model_description::ModelDescription;
use gridfmu::fmus;

#[test]
fn checked_in_model_descriptions_are_up_to_date() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    // `fmus::default_configs()` is `default_configs_for(default_design())`; the cached design is
    // that one (computed in the same way), and the export test runs the uncached path.
    for cfg in common::default_configs() {
        let md = fmus::model_description(&cfg).unwrap();
        let id = md.co_simulation.as_ref().unwrap().model_identifier.clone();
        let path = dir.join(format!("{id}.xml"));
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            on_disk == md.to_xml(),
            "{} is stale or missing: run `cargo run -- model-descriptions --out modelDescription` \
             and review the interface change",
            path.display()
        );
        let path = dir.join("fmi3").join(format!("{id}.xml"));
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            on_disk == fmus::model_description_fmi3(&cfg).unwrap(),
            "{} is stale or missing: run `cargo run -- model-descriptions --out modelDescription` \
             and review the interface change",
            path.display()
        );
    }
}

#[test]
fn generated_xml_follows_the_structure_rules() {
    for cfg in common::default_configs() {
        let md = fmus::model_description(&cfg).unwrap();
        let xml = md.to_xml();
        assert!(
            !xml.contains(" =\"") && !xml.contains("= \""),
            "attributes as a=\"v\""
        );
        let back = ModelDescription::from_xml(&xml).unwrap();
        let vars = &back.model_variables.variables;
        let outputs: Vec<usize> = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality.as_deref() == Some("output"))
            .map(|(i, _)| i + 1)
            .collect();
        let listed: Vec<usize> = back
            .model_structure
            .outputs
            .as_ref()
            .unwrap()
            .unknowns
            .iter()
            .map(|u| u.index)
            .collect();
        assert_eq!(outputs, listed, "one Unknown per output, in index order");
        for v in vars {
            let (_, a) = v.type_and_attrs().unwrap();
            if v.causality.as_deref() == Some("input") {
                assert!(a.start.is_some() && v.initial.is_none(), "{}", v.name);
            }
            if v.initial.as_deref() == Some("calculated") {
                assert!(a.start.is_none(), "{}", v.name);
            }
            if let Some(u) = &a.unit {
                let defs = back.unit_definitions.as_ref().unwrap();
                assert!(defs.units.iter().any(|d| &d.name == u), "unit {u} declared");
            }
        }
        // The binary checks the same GUID the XML carries.
        assert_eq!(back.guid, cfg.bundle().unwrap().guid());
    }
}
