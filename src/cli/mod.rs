//! The subcommands. Errors carry context here (anyhow); the library uses typed errors.

pub mod cct;
pub mod cosim;
pub mod design;
pub mod experiments;
pub mod export;
pub mod figures;
pub mod modes;
pub mod powerflow;
pub mod reproduce;
pub mod simulate;

use std::path::PathBuf;

use anyhow::{Context, bail};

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

/// Exit status of a run that ended before its stop time (loss of synchronism, a network that no
/// longer solves): its outputs are written up to the end. 0 is a run to the stop time, 1 an error
/// (nothing written), 2 a usage error (clap's).
pub const EXIT_ENDED_EARLY: i32 = 3;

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
