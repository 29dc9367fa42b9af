//! The FMI 3.0 side of `instance_churn`, for the leak check: loads an FMI 3.0 FMU's library once,
//! then N times instantiates it (fmi3InstantiateCoSimulation), initialises, steps with changing
//! inputs, saves, serialises, deserialises and restores a state, refuses a misuse, and frees it.
//! Run under valgrind (`./test.sh` does).
//!
//! Usage: instance_churn3 FMU [CYCLES]

use std::ffi::{CString, c_char, c_void};
use std::ptr::{null, null_mut};

use gridfmu::fmi::types::fmi3_fn::{
    DeserializeFmuState as Deserialize, DoStep, EnterInitializationMode as EnterInit,
    FreeInstance as Free, GetFloat64 as GetF64, GetFmuState as GetState,
    InstantiateCoSimulation as Instantiate, SerializeFmuState as Serialize,
    SerializedFmuStateSize as StateSize, SetFloat64 as SetF64, SetFmuState as SetState, Unary,
};

unsafe extern "C" fn quiet(_: *mut c_void, _: i32, _: *const c_char, _: *const c_char) {}

fn attr<'a>(xml: &'a str, tag: &str) -> Option<&'a str> {
    xml.split(&format!("{tag}=\"")).nth(1)?.split('"').next()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let fmu = args.next().ok_or("usage: instance_churn3 FMU [CYCLES]")?;
    let cycles: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(1000);
    let dir = std::env::temp_dir().join(format!("gridfmu-churn3-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    gridfmu::fmi::package::extract_zip(std::path::Path::new(&fmu), &dir)?;
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))?;
    let token = CString::new(attr(&xml, "instantiationToken").ok_or("no token")?)?;
    let id = attr(&xml, "modelIdentifier").ok_or("no modelIdentifier")?;
    // Inputs: the Float64 variables of causality input (value references from the XML).
    let inputs: Vec<u32> = xml
        .split("<Float64 ")
        .skip(1)
        .filter(|v| v.contains("causality=\"input\""))
        .filter_map(|v| attr(v, "valueReference")?.parse().ok())
        .collect();
    let res = CString::new(format!("{}/", dir.join("resources").display()))?;
    // SAFETY: the FMU's own library; every symbol has the FMI 3.0 type named here.
    unsafe {
        let lib = libloading::Library::new(dir.join(format!("binaries/x86_64-linux/{id}.so")))?;
        let sym = |n: &str| -> Result<*const c_void, libloading::Error> {
            lib.get::<*const c_void>(format!("{n}\0").as_bytes())
                .map(|s| *s)
        };
        let instantiate: Instantiate = std::mem::transmute(sym("fmi3InstantiateCoSimulation")?);
        let enter: EnterInit = std::mem::transmute(sym("fmi3EnterInitializationMode")?);
        let exit: Unary = std::mem::transmute(sym("fmi3ExitInitializationMode")?);
        let set: SetF64 = std::mem::transmute(sym("fmi3SetFloat64")?);
        let get: GetF64 = std::mem::transmute(sym("fmi3GetFloat64")?);
        let step: DoStep = std::mem::transmute(sym("fmi3DoStep")?);
        let get_state: GetState = std::mem::transmute(sym("fmi3GetFMUState")?);
        let set_state: SetState = std::mem::transmute(sym("fmi3SetFMUState")?);
        let free_state: GetState = std::mem::transmute(sym("fmi3FreeFMUState")?);
        let size: StateSize = std::mem::transmute(sym("fmi3SerializedFMUStateSize")?);
        let serialize: Serialize = std::mem::transmute(sym("fmi3SerializeFMUState")?);
        let deserialize: Deserialize = std::mem::transmute(sym("fmi3DeserializeFMUState")?);
        let free: Free = std::mem::transmute(sym("fmi3FreeInstance")?);
        let name = CString::new("churn")?;
        for k in 0..cycles {
            let i = instantiate(
                name.as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                false,
                k % 2 == 0,
                false,
                false,
                null(),
                0,
                null_mut(),
                Some(quiet),
                null(),
            );
            if i.is_null() {
                return Err("fmi3InstantiateCoSimulation returned NULL".into());
            }
            enter(i, false, 0.0, 0.0, false, 0.0);
            exit(i);
            let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
            let mut t = 0.0;
            for s in 0..10 {
                let u = vec![1e-3 * s as f64; inputs.len()];
                set(i, inputs.as_ptr(), inputs.len(), u.as_ptr(), u.len());
                step(i, t, 1e-3, true, &mut a, &mut b, &mut c, &mut last);
                t += 1e-3;
            }
            let mut state = null_mut();
            get_state(i, &mut state);
            let mut n = 0;
            size(i, state, &mut n);
            let mut bytes = vec![0u8; n];
            serialize(i, state, bytes.as_mut_ptr(), n);
            let mut back = null_mut();
            deserialize(i, bytes.as_ptr(), n, &mut back);
            set_state(i, back);
            free_state(i, &mut back);
            free_state(i, &mut state);
            let mut y = [0.0];
            get(i, [u32::MAX].as_ptr(), 1, y.as_mut_ptr(), 1); // refused, logged
            free(i);
        }
    }
    std::fs::remove_dir_all(&dir)?;
    println!("{cycles} FMI 3.0 instantiate/run/free cycles of {fmu}: ok");
    Ok(())
}
