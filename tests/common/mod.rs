//! Shared helpers of the integration tests: the built library and exported test FMUs.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use gridfmu::control::design::{self, Design, DesignOrder, DesignSettings, EnhancedOutcome};
use gridfmu::control::design_file::DesignFile;
use gridfmu::fmus::{self, FmuConfig, TEST_DESIGN};
use gridfmu::power::case::{DEFAULT_CASE, load_case};

/// The cdylib cargo built beside the test binaries (target/<profile>/libgridfmu_models.so).
pub fn library() -> PathBuf {
    let exe = std::env::current_exe().expect("test exe");
    let deps = exe.parent().expect("deps dir");
    for cand in [
        deps.join("libgridfmu_models.so"),
        deps.join("../libgridfmu_models.so"),
    ] {
        if cand.is_file() {
            return cand;
        }
    }
    panic!("libgridfmu_models.so not found near {}", exe.display());
}

/// A fresh temporary folder for one test.
pub fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "gridfmu-test-{tag}-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0)
    ));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// The built-in test design (order 7, closed-form response).
pub fn test_design() -> DesignFile {
    DesignFile::from_json(TEST_DESIGN).expect("test design")
}

/// Export a controller FMU for a design into `dir`.
pub fn export_controller(design: &DesignFile, dir: &Path) -> PathBuf {
    let cfg = FmuConfig::RobustExcitation {
        design: Box::new(design.clone()),
    };
    fmus::export(&cfg, library(), dir, "test").expect("export")
}

/// The test-design controller FMU, exported once per test binary.
pub fn controller_fmu() -> PathBuf {
    static P: OnceLock<PathBuf> = OnceLock::new();
    P.get_or_init(|| export_controller(&test_design(), &temp_dir("ctrl")))
        .clone()
}

/// A first-order design: dx/dt = −a·x + b·dVtr, Vc = c·x.
pub fn first_order_design(a: f64, b: f64, c: f64) -> DesignFile {
    let mut d = test_design();
    d.order = 1;
    d.controller.Ac = vec![vec![-a]];
    d.controller.Bc = gridfmu::control::design_file::VectorOrRows::Flat(vec![b]);
    d.controller.Cc = gridfmu::control::design_file::VectorOrRows::Flat(vec![c]);
    d
}

/// Designs A and B of the default case with default settings, both from one voltage design as
/// `gridfmu design` computes them; computed once for the whole test binary (about 25 s each).
///
/// With `GRIDFMU_DESIGN_DIR` set (test.sh sets it), their design files are also written there as
/// `design-A.json` and `design-B.json`, in `gridfmu design`'s format, and the default export's
/// (Design A with the enhanced controller) as `design-enhanced.json`, so that the Python
/// validation of the same run reads them instead of computing them again.
pub fn default_designs() -> &'static (Design, Design) {
    &all_designs().0
}

/// The enhanced controller on the voltage design of [`default_designs`].
pub fn enhanced_design() -> &'static EnhancedOutcome {
    &all_designs().1
}

fn all_designs() -> &'static ((Design, Design), EnhancedOutcome) {
    static D: OnceLock<((Design, Design), EnhancedOutcome)> = OnceLock::new();
    D.get_or_init(|| {
        let case = load_case(DEFAULT_CASE).expect("default case");
        let s = DesignSettings::default();
        let vc = design::voltage_design(&case, &s).expect("voltage design");
        let e = design::finish_enhanced(&case, &vc, &s).expect("enhanced");
        let a = design::finish(&case, vc.clone(), DesignOrder::A, &s).expect("design A");
        let b = design::finish(&case, vc, DesignOrder::B, &s).expect("design B");
        if let Some(dir) = std::env::var_os("GRIDFMU_DESIGN_DIR") {
            let dir = PathBuf::from(dir);
            std::fs::create_dir_all(&dir).expect("GRIDFMU_DESIGN_DIR");
            for (name, d) in [("A", &a), ("B", &b)] {
                let json = d.to_file(&case.name, &s).to_json();
                std::fs::write(dir.join(format!("design-{name}.json")), format!("{json}\n"))
                    .expect("design file in GRIDFMU_DESIGN_DIR");
            }
            let mut f = a.to_file(&case.name, &s);
            e.add_to(&mut f, &s);
            std::fs::write(
                dir.join("design-enhanced.json"),
                format!("{}\n", f.to_json()),
            )
            .expect("design file in GRIDFMU_DESIGN_DIR");
        }
        ((a, b), e)
    })
}

/// The paper's Design A of [`default_designs`] as a design file (no `enhanced` section).
pub fn design_a_file() -> DesignFile {
    let case = load_case(DEFAULT_CASE).expect("default case");
    default_designs()
        .0
        .to_file(&case.name, &DesignSettings::default())
}

/// Design A with the enhanced controller's section: what `fmus::default_design` returns (the
/// default export's controller FMU runs the enhanced controller).
pub fn default_design_file() -> DesignFile {
    let mut f = design_a_file();
    enhanced_design().add_to(&mut f, &DesignSettings::default());
    f
}

/// [`design_a_file`] written to a file (once per test binary), for the command-line tests of
/// commands that take `--design` where the design is not what they test.
pub fn default_design_path() -> &'static Path {
    static P: OnceLock<PathBuf> = OnceLock::new();
    P.get_or_init(|| {
        let path = temp_dir("default-design").join("design-A.json");
        std::fs::write(&path, format!("{}\n", design_a_file().to_json()))
            .expect("default design file");
        path
    })
}

/// [`default_design_file`] (with the enhanced section) written to a file once per test binary.
pub fn enhanced_design_path() -> &'static Path {
    static P: OnceLock<PathBuf> = OnceLock::new();
    P.get_or_init(|| {
        let path = temp_dir("enhanced-design").join("design-enhanced.json");
        std::fs::write(&path, format!("{}\n", default_design_file().to_json()))
            .expect("enhanced design file");
        path
    })
}

/// The default export's configurations around [`default_design_file`].
pub fn default_configs() -> Vec<FmuConfig> {
    fmus::default_configs_for(default_design_file()).expect("default configs")
}

/// A 3-bus PSS/E v33 case with two machines, typed in (tests/fmu_grid_plant.rs, tests/cli.rs).
pub const THREE_BUS_RAW: &str = "\
0, 100.0, 33, 0, 1, 60.0 / three buses for GridPlant.fmu
THREE-BUS TEST CASE
TWO GENROU MACHINES
1,'GEN1', 20.0, 3, 1, 1, 1, 1.03, 0.0
2,'LOAD', 20.0, 1, 1, 1, 1, 1.0, 0.0
3,'GEN3', 20.0, 2, 1, 1, 1, 1.01, 0.0
0 / END OF BUS DATA
2,'1 ',1, 1, 1, 200.0, 30.0, 0.0, 0.0, 0.0, 0.0, 1
0 / END OF LOAD DATA
0 / END OF FIXED SHUNT DATA
1,'1 ', 80.0, 0.0, 999, -999, 1.03, 0, 100.0, 0.0, 0.25, 0, 0, 1.0, 1, 100.0, 300, 0
3,'1 ', 70.0, 0.0, 999, -999, 1.01, 0, 100.0, 0.0, 0.25, 0, 0, 1.0, 1, 100.0, 300, 0
0 / END OF GENERATOR DATA
1, 2,'1 ', 0.01, 0.1, 0.02, 100, 0, 0, 0, 0, 0, 0, 1
2, 3,'1 ', 0.01, 0.1, 0.02, 100, 0, 0, 0, 0, 0, 0, 1
1, 3,'1 ', 0.02, 0.2, 0.04, 100, 0, 0, 0, 0, 0, 0, 1
0 / END OF BRANCH DATA
0 / END OF TRANSFORMER DATA
0 / END OF AREA DATA
0 / END OF TWO-TERMINAL DC DATA
0 / END OF VSC DC LINE DATA
0 / END OF IMPEDANCE CORRECTION DATA
0 / END OF MULTI-TERMINAL DC DATA
0 / END OF MULTI-SECTION LINE DATA
0 / END OF ZONE DATA
0 / END OF INTER-AREA TRANSFER DATA
0 / END OF OWNER DATA
0 / END OF FACTS DEVICE DATA
0 / END OF SWITCHED SHUNT DATA
0 / END OF GNE DEVICE DATA
0 / END OF INDUCTION MACHINE DATA
Q
";

// The load (200 MW) is one where the power flow's last Newton iteration lands far below its
// 1e-8 pu tolerance: at 150 MW its residual (~1e-10 pu) makes the rotor angles drift by 1.5e-8
// rad in 2 s, a property of the initialisation, not of the FMU.
/// GENROU, EXDC2 and TGOV1 for the two machines of [`THREE_BUS_RAW`].
pub const THREE_BUS_DYR: &str = "\
1 'GENROU' 1 8.0 0.03 0.4 0.05 6.5 0.0 1.8 1.7 0.3 0.55 0.25 0.06 0.0 0.0 /
1 'EXDC2' 1 0.02 20.0 0.02 1.0 1.0 5.2 -4.16 1.0 0.83 0.0754 1.246 0.0 0.0 0.0 1.0 1.0 /
1 'TGOV1' 1 0.05 0.49 33.0 0.4 2.1 7.0 0.0 /
3 'GENROU' 1 8.0 0.03 0.4 0.05 5.0 0.0 1.8 1.7 0.3 0.55 0.25 0.06 0.0 0.0 /
3 'EXDC2' 1 0.02 20.0 0.02 1.0 1.0 5.2 -4.16 1.0 0.83 0.0754 1.246 0.0 0.0 0.0 1.0 1.0 /
3 'TGOV1' 1 0.05 0.49 33.0 0.4 2.1 7.0 0.0 /
";
