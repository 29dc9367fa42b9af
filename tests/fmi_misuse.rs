//! Bad input at the FMI boundary of RobustExcitation.fmu, through the real shared library: each
//! gets a specific status and a message naming the problem, and the instance (and the host)
//! survive.

use crate::common;

use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::Arc;

use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::types::*;

fn fmu() -> Arc<Fmu> {
    Fmu::load(&common::controller_fmu()).unwrap()
}

/// The FMI 2.0 functions of an FMI 2.0 FMU (these tests call them directly).
fn api(f: &Fmu) -> &gridfmu::fmi::import::Api {
    &f.fmi2().expect("an FMI 2.0 FMU").api
}

fn last_error(i: &Instance) -> String {
    i.log()
        .iter()
        .rev()
        .find(|m| m.status >= Fmi2Status::Discard)
        .map(|m| m.message.clone())
        .unwrap_or_default()
}

#[test]
fn instantiate_refuses_wrong_guid_empty_name_model_exchange_and_null_callbacks() {
    let f = fmu();
    let e = Instance::with_guid(
        &f,
        "x",
        "{00000000-0000-0000-0000-000000000000}",
        Default::default(),
    )
    .err()
    .unwrap()
    .to_string();
    assert!(e.contains("GUID mismatch"), "{e}");
    let e = Instance::new(&f, "", Default::default())
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("instanceName"), "{e}");
    let guid = f.instantiation_token().to_string();
    let e = Instance::instantiate_as(&f, "me", &guid, FMI2_MODEL_EXCHANGE, Default::default())
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("only co-simulation"), "{e}");
    let name = CString::new("n").unwrap();
    let g = CString::new(guid).unwrap();
    let uri = CString::new(f.resource_uri()).unwrap();
    // SAFETY: deliberate NULL callbacks; the FMU must return NULL without touching them.
    let c = unsafe {
        (api(&f).instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            g.as_ptr(),
            uri.as_ptr(),
            null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
    // A resource location that is not a file URI, or that holds no resources.
    let bad = CString::new("http://example.invalid/x").unwrap();
    let c = unsafe {
        (api(&f).instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            g.as_ptr(),
            bad.as_ptr(),
            null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
    // Still works afterwards.
    assert!(Instance::new(&f, "ok", Default::default()).is_ok());
}

#[test]
fn wrong_call_order_is_an_illegal_call_sequence() {
    let f = fmu();
    let i = Instance::new(&f, "seq", Default::default()).unwrap();
    let e = i.do_step(0.0, 1e-3).unwrap_err().to_string();
    assert!(e.contains("fmi2DoStep: Illegal call sequence."), "{e}");
    assert!(
        i.get_real(&[0]).is_err(),
        "no get before initialisation mode"
    );
    assert!(i.exit_initialization_mode().is_err());
    assert!(i.terminate().is_err());
    i.setup_experiment(0.0, Some(1.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    assert!(i.setup_experiment(0.0, None).is_err());
    assert!(i.enter_initialization_mode().is_err());
    i.exit_initialization_mode().unwrap();
    assert!(last_error(&i).contains("Illegal call sequence."));
    // CancelStep outside an asynchronous step; unsupported functions log and fail.
    assert_eq!(
        unsafe { (api(&f).cancel_step)(i.raw()) },
        Fmi2Status::Error as i32
    );
    i.do_step(0.0, 0.5).unwrap();
    i.terminate().unwrap();
    assert!(i.do_step(0.5, 0.1).is_err(), "no step after terminate");
    assert!(i.get_real(&[0]).is_ok(), "get is allowed after terminate");
    i.reset().unwrap();
    assert!(
        i.do_step(0.0, 0.1).is_err(),
        "reset goes back to instantiated"
    );
}

#[test]
fn do_step_checks_step_size_continuity_and_stop_time() {
    let f = fmu();
    let i = Instance::new(&f, "step", Default::default()).unwrap();
    i.setup_experiment(0.0, Some(1.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(i.do_step(0.0, h).is_err(), "h = {h}");
        assert!(
            last_error(&i).contains("communicationStepSize"),
            "{}",
            last_error(&i)
        );
    }
    i.do_step(0.0, 0.1).unwrap();
    assert!(i.do_step(0.2, 0.1).is_err());
    assert!(
        last_error(&i).contains("does not continue"),
        "{}",
        last_error(&i)
    );
    assert!(i.do_step(0.1, 1.0).is_err());
    assert!(last_error(&i).contains("stop time"), "{}", last_error(&i));
    // The instance is still usable and its time unchanged.
    i.do_step(0.1, 0.1).unwrap();
    assert!((i.last_successful_time().unwrap() - 0.2).abs() < 1e-15);
    assert!(!i.terminated().unwrap());
}

#[test]
fn value_references_values_and_settability_are_checked() {
    let f = fmu();
    let i = Instance::new(&f, "vr", Default::default()).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let dvtr = f.reference("G4.dVtr").unwrap().1;
    let vc = f.reference("G4.Vc").unwrap().1;
    assert!(i.get_real(&[9999]).is_err());
    assert!(
        last_error(&i).contains("unknown value reference 9999"),
        "{}",
        last_error(&i)
    );
    assert!(i.get_boolean(&[77]).is_err());
    // NaN and infinite inputs are refused and leave the old value.
    i.set_real(&[dvtr], &[0.25]).unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(i.set_real(&[dvtr], &[bad]).is_err());
        assert!(last_error(&i).contains("G4.dVtr"), "{}", last_error(&i));
    }
    assert_eq!(i.get_real(&[dvtr]).unwrap()[0], 0.25);
    // A refused multi-value set changes nothing, not even the valid part.
    assert!(i.set_real(&[dvtr, 9999], &[0.5, 1.0]).is_err());
    assert_eq!(i.get_real(&[dvtr]).unwrap()[0], 0.25);
    // Outputs, constants and fixed parameters after initialisation cannot be set.
    assert!(i.set_real(&[vc], &[1.0]).is_err());
    assert!(last_error(&i).contains("G4.Vc"), "{}", last_error(&i));
    assert!(i.set_by_name("Ac[1,1]", -3.0).is_err());
    assert!(
        last_error(&i).contains("fixed parameter"),
        "{}",
        last_error(&i)
    );
    assert!(i.set_by_name("order", 3.0).is_err());
    // NULL arrays with n > 0.
    let mut buf = [0.0f64; 1];
    let r = unsafe { (api(&f).get_real)(i.raw(), null(), 1, buf.as_mut_ptr()) };
    assert_eq!(r, Fmi2Status::Error as i32);
    let r = unsafe { (api(&f).set_real)(i.raw(), &dvtr, 1, null()) };
    assert_eq!(r, Fmi2Status::Error as i32);
    // A NULL or foreign component is refused without being dereferenced.
    let r = unsafe { (api(&f).do_step)(null_mut(), 0.0, 1.0, 0) };
    assert_eq!(r, Fmi2Status::Error as i32);
    let mut junk = [0u8; 64];
    let r = unsafe { (api(&f).do_step)(junk.as_mut_ptr() as Fmi2Component, 0.0, 1.0, 0) };
    assert_eq!(r, Fmi2Status::Error as i32);
    // Still fine.
    i.do_step(0.0, 1e-3).unwrap();
}

#[test]
fn fixed_parameters_are_settable_before_initialisation_and_checked_at_exit() {
    let f = fmu();
    let i = Instance::new(&f, "p", Default::default()).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.set_by_name("T2", 0.0).unwrap(); // improper PSS: caught when the model initialises
    i.enter_initialization_mode().unwrap();
    let e = i.exit_initialization_mode().unwrap_err().to_string();
    assert!(e.contains("T2"), "{e}");
    // Min/max from the table: nothing declared for T2 beyond the check, but VcMin < VcMax is checked.
    i.reset().unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    assert!(i.set_by_name("VcMax", -1.0).is_err());
}

#[test]
fn corrupted_foreign_and_truncated_states_are_refused_and_change_nothing() {
    let f = fmu();
    let i = Instance::new(&f, "s", Default::default()).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let dvtr = f.reference("G4.dVtr").unwrap().1;
    i.set_real(&[dvtr], &[0.1]).unwrap();
    i.do_step(0.0, 0.5).unwrap();
    let good = i.serialize_state().unwrap();
    let vc_before = i.get_by_name("G4.Vc").unwrap();
    let mut corrupt = good.clone();
    corrupt[40] ^= 1;
    let mut version = good.clone();
    version[8] = 2;
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("truncated", good[..good.len() / 2].to_vec(), "checksum"),
        ("empty", vec![], "not a gridfmu FMU state"),
        ("corrupted", corrupt, "checksum"),
        ("future version", version, "format version 2"),
        (
            "random",
            (0..200).map(|k| (k * 37 % 251) as u8).collect(),
            "not a gridfmu",
        ),
    ];
    for (what, bytes, msg) in cases {
        let e = i.restore_serialized(&bytes).unwrap_err().to_string();
        assert!(e.contains(msg), "{what}: {e}");
    }
    // A state of another FMU (a first-order design: another interface).
    let other = Fmu::load(&common::export_controller(
        &common::first_order_design(1.0, 1.0, 1.0),
        &common::temp_dir("other"),
    ))
    .unwrap();
    let j = Instance::new(&other, "o", Default::default()).unwrap();
    j.setup_experiment(0.0, None).unwrap();
    j.enter_initialization_mode().unwrap();
    j.exit_initialization_mode().unwrap();
    let foreign = j.serialize_state().unwrap();
    let e = i.restore_serialized(&foreign).unwrap_err().to_string();
    assert!(e.contains("another FMU"), "{e}");
    // Nothing changed.
    assert_eq!(i.get_by_name("G4.Vc").unwrap(), vc_before);
    assert!((i.last_successful_time().unwrap() - 0.5).abs() < 1e-15);
    i.do_step(0.5, 0.5).unwrap();
    // FMU-state pointers not made by this instance are refused.
    let r = unsafe { (api(&f).set_fmu_state)(i.raw(), 0x1234 as Fmi2FmuState) };
    assert_eq!(r, Fmi2Status::Error as i32);
}

#[test]
fn debug_logging_categories_are_checked_and_honoured() {
    let f = fmu();
    let opts = InstantiateOptions {
        logging_on: true,
        echo: false,
    };
    let i = Instance::new(&f, "log", opts).unwrap();
    let bad = CString::new("logNoSuchThing").unwrap();
    let cats = [bad.as_ptr()];
    let r = unsafe { (api(&f).set_debug_logging)(i.raw(), 1, 1, cats.as_ptr()) };
    assert_eq!(r, Fmi2Status::Error as i32);
    assert!(last_error(&i).contains("logNoSuchThing"));
    // With logging off, events are not sent but errors still are.
    let r = unsafe { (api(&f).set_debug_logging)(i.raw(), 0, 0, null()) };
    assert_eq!(r, Fmi2Status::Ok as i32);
    i.clear_log();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let st = i.serialize_state().unwrap();
    i.restore_serialized(&st).unwrap(); // logs an event when logging is on
    assert!(i.log().is_empty(), "{:?}", i.log());
    assert!(i.do_step(5.0, 1.0).is_err());
    assert_eq!(i.log().len(), 1);
    // Turning logEvents on brings events back; a '%' in a message arrives intact.
    let ev = CString::new("logEvents").unwrap();
    let cats = [ev.as_ptr()];
    unsafe { (api(&f).set_debug_logging)(i.raw(), 1, 1, cats.as_ptr()) };
    i.restore_serialized(&st).unwrap();
    assert!(i.log().iter().any(|m| m.category == "logEvents"));
}
