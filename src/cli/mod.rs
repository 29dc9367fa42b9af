//! The subcommands. Errors carry context here (anyhow); the library uses typed errors.

/// `println!` that returns the write's error instead of panicking (a closed pipe, as in
/// `gridfmu powerflow | head`, ends the command quietly: [`is_broken_pipe`]).
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*)?
    }};
}

/// `print!` as [`outln!`].
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout().lock(), $($arg)*)?
    }};
}

pub mod cct;
pub mod cosim;
pub mod design;
pub mod experiments;
pub mod export;
pub mod figures;
pub mod grid;
pub mod modes;
pub mod powerflow;
pub mod reproduce;
pub mod robustness;
pub mod simulate;

use std::path::PathBuf;

use anyhow::{Context, bail};
use gridfmu::fmi::package::Binaries;
use gridfmu::fmi::platform::{Platform, UnknownPlatform};

/// The built `libgridfmu_models.so` that becomes every FMU's binary: `--library`, else
/// `$GRIDFMU_LIBRARY`, else next to the running executable (or one folder up, for test binaries).
pub fn library_path(explicit: Option<&PathBuf>) -> anyhow::Result<PathBuf> {
    if let Some(p) = explicit {
        if p.is_file() {
            return Ok(p.clone());
        }
        bail!("--library {} does not exist", p.display());
    }
    if let Ok(p) = std::env::var("GRIDFMU_LIBRARY") {
        let p = PathBuf::from(p);
        if p.is_file() {
            return Ok(p);
        }
        bail!("GRIDFMU_LIBRARY={} does not exist", p.display());
    }
    let exe = std::env::current_exe().context("locating the gridfmu executable")?;
    let dir = exe.parent().context("the executable has no folder")?;
    for cand in [
        dir.join("libgridfmu_models.so"),
        dir.join("../libgridfmu_models.so"),
    ] {
        if cand.is_file() {
            return Ok(cand);
        }
    }
    bail!(
        "cannot find libgridfmu_models.so next to {} (build with `cargo build --release`, or pass --library)",
        exe.display()
    )
}

/// The win64 library cargo builds for the FMUs, as the README's command puts it: the same
/// profile folder as this executable under `target/x86_64-pc-windows-gnu/`, or beside it.
fn default_library(platform: Platform) -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    let dir = exe.parent()?;
    let name = platform.cdylib_name("gridfmu_models");
    let mut cands = vec![dir.join(&name), dir.join("..").join(&name)];
    // target/<profile>/gridfmu (or target/<profile>/deps/… for test binaries)
    for profile_dir in [dir, dir.parent()?] {
        if let (Some(profile), Some(target)) = (profile_dir.file_name(), profile_dir.parent()) {
            cands.push(
                target
                    .join(platform.rust_target())
                    .join(profile)
                    .join(&name),
            );
        }
    }
    cands.into_iter().find(|c| c.is_file())
}

/// One `--library` value: `FILE` (the library of the platform this executable runs on) or
/// `PLATFORM=FILE`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LibraryArg {
    /// The platform (the host's when the value names none).
    pub platform: Option<Platform>,
    /// The file.
    pub file: PathBuf,
}

impl std::str::FromStr for LibraryArg {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.split_once('=') {
            Some((p, f)) if !p.contains(['/', '\\']) => Ok(Self {
                platform: Some(p.parse().map_err(|e: UnknownPlatform| e.to_string())?),
                file: PathBuf::from(f),
            }),
            _ => Ok(Self {
                platform: None,
                file: PathBuf::from(s),
            }),
        }
    }
}

/// The binaries an exported FMU carries. `--library` values first (FILE for this platform,
/// PLATFORM=FILE for another); the host's library is then found as [`library_path`] finds it,
/// every other platform's where cargo builds it (`$GRIDFMU_LIBRARY_<PLATFORM>`, else beside
/// this executable's target folder). With `platforms`, exactly those are packaged and each must
/// be found; without, the host's is required and every other one found is added.
pub fn binaries(
    libraries: &[LibraryArg],
    platforms: Option<&[Platform]>,
) -> anyhow::Result<Binaries> {
    let host = Platform::host().unwrap_or(Platform::Linux64);
    let mut explicit = std::collections::BTreeMap::new();
    for l in libraries {
        let p = l.platform.unwrap_or(host);
        if !l.file.is_file() {
            bail!("--library {p}={} does not exist", l.file.display());
        }
        if explicit.insert(p, l.file.clone()).is_some() {
            bail!("--library names the {p} library twice");
        }
    }
    let find = |p: Platform| -> anyhow::Result<Option<PathBuf>> {
        if let Some(f) = explicit.get(&p) {
            return Ok(Some(f.clone()));
        }
        if p == host {
            return library_path(None).map(Some);
        }
        let var = format!("GRIDFMU_LIBRARY_{}", p.folder().to_uppercase());
        if let Ok(f) = std::env::var(&var) {
            let f = PathBuf::from(f);
            if f.is_file() {
                return Ok(Some(f));
            }
            bail!("{var}={} does not exist", f.display());
        }
        Ok(default_library(p))
    };
    let mut b = Binaries::new();
    match platforms {
        Some(list) => {
            for &p in list {
                let Some(f) = find(p)? else {
                    bail!(
                        "--platforms {p}: no {p} library found (build it with `cargo build --release \
                         --target {t} -p gridfmu-models --no-default-features --lib`, or pass \
                         --library {p}=FILE)",
                        t = p.rust_target()
                    );
                };
                b = b.with(p, f);
            }
        }
        None => {
            for p in Platform::ALL {
                // The host's library is required: `find` errs when it is missing.
                if let Some(f) = find(p)? {
                    b = b.with(p, f);
                }
            }
        }
    }
    if let Some(p) = explicit.keys().find(|p| b.get(**p).is_none()) {
        bail!("--library {p}=… is given, but --platforms leaves {p} out");
    }
    Ok(b)
}

/// Exit status of a run that ended before its stop time (loss of synchronism, a network that no
/// longer solves): its outputs are written up to the end. 0 is a run to the stop time, 1 an error
/// (nothing written), 2 a usage error (clap's).
pub const EXIT_ENDED_EARLY: i32 = 3;

/// Whether an error is stdout's reader having gone away (a closed pipe): the command then ends
/// quietly, with the status a shell gives a process killed by SIGPIPE (141).
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// How a command ended, when it did not fail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Everything ran to the end.
    Completed,
    /// A simulation ended early (exit status [`EXIT_ENDED_EARLY`]).
    EndedEarly,
}

/// `--out` as a folder: refused if it is a file; created if missing; refused if nothing can be
/// written into it. Called before any computation, so that a bad folder costs nothing.
pub fn output_folder(option: &str, dir: &std::path::Path) -> anyhow::Result<()> {
    if dir.exists() && !dir.is_dir() {
        bail!("{option} {}: is a file, not a folder", dir.display());
    }
    std::fs::create_dir_all(dir)
        .with_context(|| format!("{option} {}: cannot create the folder", dir.display()))?;
    let probe = dir.join(format!(".gridfmu-write-test-{}", std::process::id()));
    std::fs::write(&probe, b"")
        .with_context(|| format!("{option} {}: cannot write into the folder", dir.display()))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// `--out` as a file: refused if it is a folder or its folder does not exist.
pub fn output_file(option: &str, file: &std::path::Path) -> anyhow::Result<()> {
    if file.is_dir() {
        bail!("{option} {}: is a folder, not a file", file.display());
    }
    let parent = file.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(p) = parent {
        if !p.is_dir() {
            bail!(
                "{option} {}: the folder {} does not exist",
                file.display(),
                p.display()
            );
        }
    }
    Ok(())
}

/// A time option: a finite number > 0 (s).
pub fn positive_seconds(option: &str, value: f64) -> anyhow::Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        bail!("{option} must be a finite number of seconds > 0, is {value}")
    }
}

/// An error and its causes on one line, each cause once: a message that already quotes its cause
/// (`design file x.json: EOF while parsing`) does not get it appended a second time.
pub fn error_report(e: &anyhow::Error) -> String {
    let mut msg = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if msg.contains(&text) {
            continue;
        }
        if !msg.is_empty() {
            msg.push_str(": ");
        }
        msg.push_str(&text);
    }
    msg
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cause_quoted_by_its_error_is_reported_once() {
        let inner = std::io::Error::other("EOF while parsing");
        let outer = anyhow::Error::new(inner).context("design file x.json: EOF while parsing");
        assert_eq!(
            error_report(&outer),
            "design file x.json: EOF while parsing"
        );
        let e = anyhow::anyhow!("root cause").context("reading y");
        assert_eq!(error_report(&e), "reading y: root cause");
    }

    #[test]
    fn library_values_name_their_platform_or_the_hosts() {
        let l: LibraryArg = "win64=/x/gridfmu_models.dll".parse().unwrap();
        assert_eq!(l.platform, Some(Platform::Win64));
        assert_eq!(l.file, PathBuf::from("/x/gridfmu_models.dll"));
        let l: LibraryArg = "/a=b/libgridfmu_models.so".parse().unwrap();
        assert_eq!(
            (l.platform, l.file),
            (None, PathBuf::from("/a=b/libgridfmu_models.so"))
        );
        let e = "darwin64=/x.dylib".parse::<LibraryArg>().unwrap_err();
        assert!(e.contains("unknown platform `darwin64`"), "{e}");
    }

    #[test]
    fn times_must_be_finite_and_positive() {
        for bad in [f64::NAN, f64::INFINITY, -5.0, 0.0] {
            let e = positive_seconds("--stop-time", bad)
                .unwrap_err()
                .to_string();
            assert!(e.starts_with("--stop-time must be"), "{e}");
        }
        assert_eq!(positive_seconds("--step", 0.01).unwrap(), 0.01);
    }
}
