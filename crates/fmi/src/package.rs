//! Packaging: `.fmu` archives (zip: `modelDescription.xml`, `binaries/<platform>/<id>.<suffix>`
//! for each platform, `resources/`, `documentation/`) and `.ssp` archives.

use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;

use crate::instance::FmiVersion;
use crate::platform::Platform;

/// The shared library an FMU carries for each platform (one modelDescription serves them all).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Binaries(BTreeMap<Platform, PathBuf>);

impl Binaries {
    /// No binary yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// One library, for the platform this code was compiled for (linux64 where none applies).
    pub fn host(library: impl Into<PathBuf>) -> Self {
        Self::new().with(Platform::host().unwrap_or(Platform::Linux64), library)
    }

    /// Add (or replace) the library of `platform`.
    pub fn with(mut self, platform: Platform, library: impl Into<PathBuf>) -> Self {
        self.0.insert(platform, library.into());
        self
    }

    /// The library of `platform`, if any.
    pub fn get(&self, platform: Platform) -> Option<&Path> {
        self.0.get(&platform).map(PathBuf::as_path)
    }

    /// The platforms, in [`Platform`]'s order.
    pub fn platforms(&self) -> impl Iterator<Item = Platform> + '_ {
        self.0.keys().copied()
    }

    /// Each platform with its library.
    pub fn iter(&self) -> impl Iterator<Item = (Platform, &Path)> {
        self.0.iter().map(|(p, l)| (*p, l.as_path()))
    }

    /// No library at all.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

impl From<&Path> for Binaries {
    fn from(library: &Path) -> Self {
        Self::host(library)
    }
}

impl From<&PathBuf> for Binaries {
    fn from(library: &PathBuf) -> Self {
        Self::host(library)
    }
}

impl From<PathBuf> for Binaries {
    fn from(library: PathBuf) -> Self {
        Self::host(library)
    }
}

impl From<&Binaries> for Binaries {
    fn from(b: &Binaries) -> Self {
        b.clone()
    }
}

/// What goes into an FMU.
#[derive(Debug, Clone)]
pub struct FmuContents {
    /// FMI 2.0 or 3.0: where the binaries go (`binaries/linux64/` or `binaries/x86_64-linux/`).
    pub fmi_version: FmiVersion,
    /// modelIdentifier (the binary's name).
    pub model_identifier: String,
    /// The XML text.
    pub model_description: String,
    /// The shared libraries, copied in as `binaries/<platform>/<id>.<suffix>`.
    pub binaries: Binaries,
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
    /// A library that does not export the functions of the FMI version being packaged (one
    /// built from an older gridfmu, say).
    #[error(
        "{library}: the {platform} library does not export {function}: it was not built from this \
         gridfmu (rebuild it, README \"Platforms\")"
    )]
    MissingApi {
        /// The library file.
        library: String,
        /// Its platform.
        platform: String,
        /// The function it lacks.
        function: String,
    },
    /// An FMU with no binary for any platform.
    #[error("{0}: no binary to package (give the library of at least one platform)")]
    NoBinary(String),
    /// An archive entry that unpacking refuses (it would leave the folder, is a link, appears
    /// twice, or the archive inflates beyond the limits); nothing is written for it.
    #[error("{archive}: entry `{entry}` {why}")]
    Refused {
        /// The archive.
        archive: String,
        /// The entry's name as the archive stores it.
        entry: String,
        /// Why it is refused.
        why: String,
    },
}

/// What unpacking an archive may produce: a small archive can inflate to gigabytes (a zip bomb),
/// so the total size and the number of entries are capped, counting the bytes actually inflated
/// (the sizes an archive declares are not trusted).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ExtractLimits {
    /// Largest total of inflated bytes.
    pub max_total_bytes: u64,
    /// Largest number of entries.
    pub max_entries: usize,
}

impl Default for ExtractLimits {
    /// 2 GiB and 65 536 entries: an FMU with large resources stays well inside (gridfmu's are
    /// under 5 MB), a zip bomb does not.
    fn default() -> Self {
        Self {
            max_total_bytes: 2 << 30,
            max_entries: 65_536,
        }
    }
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
    if c.binaries.is_empty() {
        return Err(PackageError::NoBinary(path.display().to_string()));
    }
    let mut files = vec![(
        "modelDescription.xml".to_string(),
        c.model_description.clone().into_bytes(),
    )];
    for (platform, library) in c.binaries.iter() {
        let lib = std::fs::read(library)
            .map_err(|e| PackageError::Io(library.display().to_string(), e))?;
        // Export names are stored as plain strings in both ELF and PE export tables.
        let function = match c.fmi_version {
            FmiVersion::Fmi2 => "fmi2Instantiate",
            FmiVersion::Fmi3 => "fmi3InstantiateCoSimulation",
        };
        if !lib
            .windows(function.len())
            .any(|w| w == function.as_bytes())
        {
            return Err(PackageError::MissingApi {
                library: library.display().to_string(),
                platform: platform.to_string(),
                function: function.into(),
            });
        }
        let entry = match c.fmi_version {
            FmiVersion::Fmi2 => platform.binary_entry(&c.model_identifier),
            FmiVersion::Fmi3 => platform.fmi3_binary_entry(&c.model_identifier),
        };
        files.push((entry, lib));
    }
    for (n, d) in &c.resources {
        files.push((format!("resources/{n}"), d.clone()));
    }
    for (n, d) in &c.documentation {
        files.push((format!("documentation/{n}"), d.clone()));
    }
    write_zip(path, &files)
}

/// Extract a zip into `dir` (which must exist) within the default [`ExtractLimits`].
pub fn extract_zip(archive: &Path, dir: &Path) -> Result<(), PackageError> {
    extract_zip_within(archive, dir, ExtractLimits::default())
}

/// Extract a zip into `dir` (which must exist and should be empty). Refused, before anything
/// is written for them: an entry whose path leaves `dir` (absolute, or through `..`), a symbolic
/// link, a name that appears twice, more entries or more inflated bytes than `limits` allow.
/// On a refusal the files already written stay in `dir` for the caller to remove (the importer
/// unpacks into a fresh temporary folder and removes it); nothing is ever written outside `dir`.
pub fn extract_zip_within(
    archive: &Path,
    dir: &Path,
    limits: ExtractLimits,
) -> Result<(), PackageError> {
    let p = archive.display().to_string();
    let f = std::fs::File::open(archive).map_err(|e| PackageError::Io(p.clone(), e))?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| PackageError::Unzip(p.clone(), e))?;
    let refuse = |entry: &str, why: String| PackageError::Refused {
        archive: p.clone(),
        entry: entry.to_string(),
        why,
    };
    if z.len() > limits.max_entries {
        return Err(refuse(
            "*",
            format!(
                "(one of {} entries): more than the limit of {}",
                z.len(),
                limits.max_entries
            ),
        ));
    }
    let mut inflated = 0u64;
    for i in 0..z.len() {
        let mut entry = z
            .by_index(i)
            .map_err(|e| PackageError::Unzip(p.clone(), e))?;
        let name = entry
            .name()
            .map_err(|e| PackageError::Unzip(p.clone(), e))?
            .to_string();
        // zip's enclosed_name reads "/x" as "x"; an absolute name (or a Windows drive or UNC
        // one) is refused outright, as an archive that carries one was not made to be unpacked.
        let bytes = name.as_bytes();
        let absolute = name.starts_with(['/', '\\'])
            || (bytes.len() >= 2 && bytes[0].is_ascii_alphabetic() && bytes[1] == b':');
        let relative = if absolute {
            None
        } else {
            entry.enclosed_name()
        };
        let Some(relative) = relative else {
            return Err(refuse(
                &name,
                "leaves the extraction folder (an absolute path or `..`)".into(),
            ));
        };
        if entry.is_symlink() {
            return Err(refuse(&name, "is a symbolic link".into()));
        }
        let target = dir.join(&relative);
        let io = |e: std::io::Error| PackageError::Io(target.display().to_string(), e);
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(io)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(io)?;
        }
        // create_new: a second entry of the same name does not overwrite the first.
        let mut out = match std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&target)
        {
            Ok(f) => f,
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                return Err(refuse(&name, "appears twice in the archive".into()));
            }
            Err(e) => return Err(io(e)),
        };
        let room = limits.max_total_bytes - inflated;
        let n = std::io::copy(&mut (&mut entry).take(room + 1), &mut out)
            .map_err(|e| PackageError::Unzip(p.clone(), zip::result::ZipError::Io(e)))?;
        if n > room {
            drop(out);
            let _ = std::fs::remove_file(&target);
            return Err(refuse(
                &name,
                format!(
                    "inflates the archive beyond the limit of {} bytes",
                    limits.max_total_bytes
                ),
            ));
        }
        inflated += n;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh folder under the system's temporary folder, removed when dropped.
    struct Scratch(PathBuf);
    impl Scratch {
        fn new(name: &str) -> Self {
            let d = std::env::temp_dir().join(format!("gridfmu-pkg-{}-{name}", std::process::id()));
            let _ = std::fs::remove_dir_all(&d);
            std::fs::create_dir_all(&d).unwrap();
            Self(d)
        }
    }
    impl Drop for Scratch {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    fn zip_of(s: &Scratch, entries: &[(&str, &[u8])]) -> PathBuf {
        let path = s.0.join("a.zip");
        let files: Vec<_> = entries
            .iter()
            .map(|(n, d)| (n.to_string(), d.to_vec()))
            .collect();
        write_zip(&path, &files).unwrap();
        path
    }

    fn refused(r: Result<(), PackageError>) -> String {
        match r {
            Err(PackageError::Refused { entry, .. }) => entry,
            other => panic!("not refused: {other:?}"),
        }
    }

    #[test]
    fn an_fmu_carries_its_description_binaries_resources_and_documentation() {
        let s = Scratch::new("fmu");
        let lib = s.0.join("lib.so");
        // Any bytes that contain the exported name pass the check (it is a byte search).
        std::fs::write(&lib, b"\x7fELF...fmi2Instantiate...").unwrap();
        let mut c = FmuContents {
            fmi_version: FmiVersion::Fmi2,
            model_identifier: "M".into(),
            model_description: "<fmiModelDescription/>".into(),
            binaries: Binaries::new(),
            resources: vec![("r.json".into(), b"{}".to_vec())],
            documentation: vec![("index.html".into(), b"<p/>".to_vec())],
        };
        let fmu = s.0.join("m.fmu");
        assert!(matches!(
            write_fmu(&fmu, &c),
            Err(PackageError::NoBinary(_))
        ));
        c.binaries = Binaries::new().with(Platform::Linux64, &lib);
        assert!(!c.binaries.is_empty());
        write_fmu(&fmu, &c).unwrap();
        let out = s.0.join("x");
        extract_zip(&fmu, &out).unwrap();
        // FMI 2.0 §2.4 archive layout.
        for (entry, data) in [
            ("modelDescription.xml", &b"<fmiModelDescription/>"[..]),
            ("binaries/linux64/M.so", b"\x7fELF...fmi2Instantiate..."),
            ("resources/r.json", b"{}"),
            ("documentation/index.html", b"<p/>"),
        ] {
            assert_eq!(std::fs::read(out.join(entry)).unwrap(), data, "{entry}");
        }
        // The same library for FMI 3.0 lacks fmi3InstantiateCoSimulation.
        c.fmi_version = FmiVersion::Fmi3;
        assert!(matches!(
            write_fmu(&fmu, &c),
            Err(PackageError::MissingApi { function, .. }) if function == "fmi3InstantiateCoSimulation"
        ));
        std::fs::write(&lib, b"fmi3InstantiateCoSimulation").unwrap();
        write_fmu(&fmu, &c).unwrap();
        let out = s.0.join("y");
        extract_zip(&fmu, &out).unwrap();
        // FMI 3.0 §2.5.1: binaries/<architecture-os>.
        assert!(out.join("binaries/x86_64-linux/M.so").is_file());
    }

    #[test]
    fn entries_that_leave_the_folder_are_refused() {
        for name in [
            "../up.txt",
            "a/../../up.txt",
            "/abs.txt",
            "\\abs.txt",
            "C:x.txt",
        ] {
            let s = Scratch::new("leave");
            let z = zip_of(&s, &[("ok.txt", b"1"), (name, b"2")]);
            assert_eq!(refused(extract_zip(&z, &s.0.join("x"))), name);
            assert!(!s.0.join("up.txt").exists());
        }
        // A name that merely contains a colon (not after a drive letter) or dots is fine.
        let s = Scratch::new("fine");
        let z = zip_of(&s, &[("ab:c/..d.txt", b"1"), ("dir/", b"")]);
        extract_zip(&z, &s.0.join("x")).unwrap();
        assert_eq!(std::fs::read(s.0.join("x/ab:c/..d.txt")).unwrap(), b"1");
        assert!(s.0.join("x/dir").is_dir());
    }

    #[test]
    fn duplicates_and_the_limits_are_refused() {
        let s = Scratch::new("dup");
        // Two names for one file (the zip writer refuses the same name twice).
        let z = zip_of(&s, &[("a.txt", b"first"), ("./a.txt", b"second")]);
        assert_eq!(refused(extract_zip(&z, &s.0.join("x"))), "./a.txt");
        assert_eq!(std::fs::read(s.0.join("x/a.txt")).unwrap(), b"first");

        let s = Scratch::new("limits");
        let z = zip_of(&s, &[("a", &[0u8; 600][..]), ("b", &[0u8; 400][..])]);
        let within = |max_total_bytes, max_entries| ExtractLimits {
            max_total_bytes,
            max_entries,
        };
        // 1000 bytes in 2 entries: exactly at both limits is allowed.
        extract_zip_within(&z, &s.0.join("x"), within(1000, 2)).unwrap();
        assert_eq!(
            refused(extract_zip_within(&z, &s.0.join("y"), within(999, 2))),
            "b"
        );
        assert!(
            !s.0.join("y/b").exists(),
            "the entry past the limit is removed"
        );
        assert_eq!(
            refused(extract_zip_within(&z, &s.0.join("z"), within(1000, 1))),
            "*"
        );
        assert_eq!(
            refused(extract_zip_within(&z, &s.0.join("w"), within(500, 2))),
            "a"
        );
        // Not a zip at all.
        std::fs::write(&z, b"not a zip").unwrap();
        assert!(matches!(
            extract_zip(&z, &s.0.join("v")),
            Err(PackageError::Unzip(..))
        ));
    }
}
