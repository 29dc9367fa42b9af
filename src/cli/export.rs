//! `gridfmu export` and `gridfmu model-descriptions`.

use std::path::{Path, PathBuf};

use anyhow::bail;
use gridfmu::control::design_file::DesignFile;
use gridfmu::fmus::{self, FmuConfig};

/// Arguments of `gridfmu export`.
#[derive(Debug, Clone, clap::Args)]
pub struct ExportArgs {
    /// Folder to write the .fmu files to.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Design file (JSON, spec/product.md "The design file") for RobustExcitation.fmu.
    #[arg(long, value_name = "FILE")]
    pub design: Option<PathBuf>,
    /// The built libgridfmu.so to package (default: next to this executable).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
}

/// README carried inside RobustExcitation.fmu.
pub fn controller_readme(design: &DesignFile) -> String {
    format!(
        "RobustExcitation.fmu (gridfmu {ver})\n\n\
         Robust excitation control after Hossain, Mahmud, Roy, Pota (2013): a dynamic output-feedback\n\
         voltage controller dx/dt = Ac x + Bc dVtr, Vc = Cc x (eqs 28-29) for {g}, and a conventional PSS\n\
         Vs = Kstab sTw/(1+sTw) (1+sT1)/(1+sT2) (1+sT3)/(1+sT4) dOmega for {p}.\n\n\
         Inputs:  {g}.dVtr = Vtr - Vtr0 (pu, Vtr0 = {vtr0}), {p}.dOmega = omega - 1 (pu)\n\
         Outputs: {g}.Vc (pu, limited to [VcMin, VcMax]), {p}.Vs (pu, limited to [VsMin, VsMax])\n\
         Every signal is a deviation: 0 at the operating point.\n\n\
         Each communication step is integrated exactly for inputs held over the step (zero-order hold).\n\
         Order n = {n}. Case: {case}.\n{note}\n\n\
         Binary: binaries/linux64/RobustExcitation.so, built on Debian 12 (needs GLIBC >= 2.34).\n\
         The binary is generic: it reads resources/gridfmu.json (the design) at fmi2Instantiate.\n",
        ver = env!("CARGO_PKG_VERSION"),
        g = design.vc_generator,
        p = design.pss_generator,
        vtr0 = design.vtr0,
        n = design.order,
        case = design.case,
        note = design
            .note
            .as_deref()
            .map(|n| format!("Note: {n}"))
            .unwrap_or_default(),
    )
}

/// Export one controller FMU.
pub fn export_controller(
    design: &DesignFile,
    library: &Path,
    out: &Path,
) -> anyhow::Result<PathBuf> {
    let ctrl = design.controller()?;
    let sa = ctrl.vc.spectral_abscissa();
    if sa >= 0.0 {
        eprintln!(
            "warning: Ac is not Hurwitz (largest real part {sa:.4} 1/s): the controller is unstable \
             on its own, which an LQG controller may be; exporting anyway"
        );
    }
    let config = FmuConfig::RobustExcitation {
        design: Box::new(design.clone()),
    };
    Ok(fmus::export(
        &config,
        library,
        out,
        &controller_readme(design),
    )?)
}

/// Run `gridfmu export`.
pub fn run(args: &ExportArgs) -> anyhow::Result<()> {
    let Some(design_path) = &args.design else {
        bail!(
            "RobustExcitation.fmu needs a design file: pass --design FILE (the design pipeline that \
             computes the paper's controller is not implemented yet; data/designs/test-diagonal-7.json \
             is a test design with a closed-form response)"
        );
    };
    let design = DesignFile::load(design_path)?;
    let lib = super::library_path(args.library.as_ref())?;
    let path = export_controller(&design, &lib, &args.out)?;
    println!("wrote {}", path.display());
    Ok(())
}

/// Arguments of `gridfmu model-descriptions`.
#[derive(Debug, Clone, clap::Args)]
pub struct ModelDescriptionsArgs {
    /// Folder to write <modelIdentifier>.xml files to.
    #[arg(long, value_name = "DIR", default_value = "modelDescription")]
    pub out: PathBuf,
}

/// Write the modelDescription.xml of every FMU of the default export.
pub fn run_model_descriptions(args: &ModelDescriptionsArgs) -> anyhow::Result<()> {
    std::fs::create_dir_all(&args.out)?;
    for c in fmus::default_configs().map_err(anyhow::Error::msg)? {
        let md = fmus::model_description(&c).map_err(anyhow::Error::msg)?;
        let id = md
            .co_simulation
            .as_ref()
            .map(|c| c.model_identifier.clone())
            .unwrap_or_default();
        let path = args.out.join(format!("{id}.xml"));
        std::fs::write(&path, md.to_xml())?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
