//! Packaging: `.fmu` archives (zip: `modelDescription.xml`, `binaries/linux64/<id>.so`,
//! `resources/`, `documentation/`) and `.ssp` archives.

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;

/// What goes into an FMU.
#[derive(Debug, Clone)]
pub struct FmuContents {
    /// modelIdentifier (the binary's name).
    pub model_identifier: String,
    /// The XML text.
    pub model_description: String,
    /// The shared library to copy in as `binaries/linux64/<id>.so`.
    pub library: PathBuf,
    /// Files under `resources/` (name, bytes).
    pub resources: Vec<(String, Vec<u8>)>,
    /// Files under `documentation/` (name, bytes).
    pub documentation: Vec<(String, Vec<u8>)>,
}

/// Packaging failures.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// File-system error.
    #[error("{0}: {1}")]
    Io(String, std::io::Error),
    /// Zip error while writing an archive.
    #[error("writing zip {0}: {1}")]
    Zip(String, zip::result::ZipError),
    /// An archive that cannot be read: not a zip file (an FMU is one), or a damaged one.
    #[error("{0} is not a readable zip archive (an FMU must be one): {1}")]
    Unzip(String, zip::result::ZipError),
    /// The model could not be built.
    #[error("cannot build the FMU's model: {0}")]
    Model(String),
}

/// Write files into a zip at `path`.
pub fn write_zip(path: &Path, files: &[(String, Vec<u8>)]) -> Result<(), PackageError> {
    let p = path.display().to_string();
    let f = std::fs::File::create(path).map_err(|e| PackageError::Io(p.clone(), e))?;
    let mut z = zip::ZipWriter::new(f);
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, data) in files {
        z.start_file(name.as_str(), opts)
            .map_err(|e| PackageError::Zip(p.clone(), e))?;
        z.write_all(data)
            .map_err(|e| PackageError::Io(p.clone(), e))?;
    }
    z.finish().map_err(|e| PackageError::Zip(p.clone(), e))?;
    Ok(())
}

/// Write an FMU archive.
pub fn write_fmu(path: &Path, c: &FmuContents) -> Result<(), PackageError> {
    let lib = std::fs::read(&c.library)
        .map_err(|e| PackageError::Io(c.library.display().to_string(), e))?;
    let mut files = vec![
        (
            "modelDescription.xml".to_string(),
            c.model_description.clone().into_bytes(),
        ),
        (format!("binaries/linux64/{}.so", c.model_identifier), lib),
    ];
    for (n, d) in &c.resources {
        files.push((format!("resources/{n}"), d.clone()));
    }
    for (n, d) in &c.documentation {
        files.push((format!("documentation/{n}"), d.clone()));
    }
    write_zip(path, &files)
}

/// Extract a zip into `dir` (which must exist), refusing entries that escape it.
pub fn extract_zip(archive: &Path, dir: &Path) -> Result<(), PackageError> {
    let p = archive.display().to_string();
    let f = std::fs::File::open(archive).map_err(|e| PackageError::Io(p.clone(), e))?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| PackageError::Unzip(p.clone(), e))?;
    z.extract(dir).map_err(|e| PackageError::Unzip(p, e))
}
