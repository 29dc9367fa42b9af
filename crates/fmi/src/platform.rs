//! The platforms an FMU carries binaries for: `binaries/<folder>/<modelIdentifier>.<suffix>`.
//!
//! Folder names are FMI 2.0's (standard §2.1, "FMU distribution": win32, win64, linux32, linux64,
//! darwin32, darwin64). A platform FMI 2.0 does not name (aarch64 Linux, say) is added here as a
//! variant with the folder the importing tools look for (FMI 3.0's tuple, `aarch64-linux`, is the
//! usual choice) and its Rust target.

use std::fmt;
use std::str::FromStr;

/// A platform an FMU can carry a binary for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Platform {
    /// x86-64 Linux: `binaries/linux64/<id>.so`.
    Linux64,
    /// x86-64 Windows: `binaries/win64/<id>.dll`.
    Win64,
}

impl Platform {
    /// Every platform gridfmu knows how to package, in the order they are written.
    pub const ALL: [Platform; 2] = [Platform::Linux64, Platform::Win64];

    /// The folder under `binaries/` (FMI 2.0 §2.1).
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
        }
    }

    /// The folder under `binaries/` in an FMI 3.0 FMU (standard 3.0 §2.5.1.4: the platform
    /// tuple `<arch>-<sys>`).
    pub fn fmi3_folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-linux",
            Platform::Win64 => "x86_64-windows",
        }
    }

    /// The path of a model's binary inside an FMI 3.0 FMU.
    pub fn fmi3_binary_entry(self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.fmi3_folder(),
            self.suffix()
        )
    }

    /// The shared library's file suffix, without the dot.
    pub fn suffix(self) -> &'static str {
        match self {
            Platform::Linux64 => "so",
            Platform::Win64 => "dll",
        }
    }

    /// The Rust target triple whose `cdylib` is this platform's binary.
    pub fn rust_target(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-unknown-linux-gnu",
            Platform::Win64 => "x86_64-pc-windows-gnu",
        }
    }

    /// The file name cargo gives a crate's `cdylib` on this platform (`lib` prefix on Linux).
    pub fn cdylib_name(self, crate_name: &str) -> String {
        match self {
            Platform::Linux64 => format!("lib{crate_name}.so"),
            Platform::Win64 => format!("{crate_name}.dll"),
        }
    }

    /// The path of a model's binary inside an FMU: `binaries/<folder>/<id>.<suffix>`.
    pub fn binary_entry(self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.folder(),
            self.suffix()
        )
    }

    /// The platform this code was compiled for, if an FMU can carry a binary for it.
    pub fn host() -> Option<Platform> {
        if cfg!(all(target_arch = "x86_64", target_os = "linux")) {
            Some(Platform::Linux64)
        } else if cfg!(all(target_arch = "x86_64", target_os = "windows")) {
            Some(Platform::Win64)
        } else {
            None
        }
    }
}

impl fmt::Display for Platform {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.folder())
    }
}

/// A platform name that is not one of [`Platform::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown platform `{0}` (known: linux64, win64)")]
pub struct UnknownPlatform(pub String);

impl FromStr for Platform {
    type Err = UnknownPlatform;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Platform::ALL
            .into_iter()
            .find(|p| p.folder() == s)
            .ok_or_else(|| UnknownPlatform(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_entries_follow_fmi2() {
        for p in Platform::ALL {
            assert_eq!(p.folder().parse::<Platform>(), Ok(p));
        }
        assert_eq!(
            Platform::Win64.binary_entry("RobustExcitation"),
            "binaries/win64/RobustExcitation.dll"
        );
        assert_eq!(
            Platform::Linux64.cdylib_name("gridfmu_models"),
            "libgridfmu_models.so"
        );
        assert!("darwin64".parse::<Platform>().is_err());
    }
}
