//! The design file (docs/model.md §Product, "The design file"): JSON written by `gridfmu design` and
//! turned into a controller FMU by `gridfmu export`. The controller is
//! `dx/dt = Ac·x + Bc·dVtr`, `Vc = Cc·x` (so `Bc` is the observer gain L of eq. 28, acting on
//! dVtr = Vtr − Vtr0), plus the PSS of [`LeadLagPss`].

use std::path::Path;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::lti::StateSpace;
use super::pss::{self, LeadLagPss};
use crate::power::devices::supervised_vc::SupervisedVcParams;

/// A matrix as a list of rows.
pub type Rows = Vec<Vec<f64>>;

/// A vector written either flat (`[1, 2]`) or as a list of one-element rows / one row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum VectorOrRows {
    /// `[1, 2, 3]`
    Flat(Vec<f64>),
    /// `[[1], [2], [3]]` or `[[1, 2, 3]]`
    Rows(Rows),
}

impl VectorOrRows {
    fn to_vec(&self, name: &str) -> Result<Vec<f64>, DesignError> {
        match self {
            Self::Flat(v) => Ok(v.clone()),
            Self::Rows(r) if r.iter().all(|row| row.len() == 1) => {
                Ok(r.iter().map(|row| row[0]).collect())
            }
            Self::Rows(r) if r.len() == 1 => Ok(r[0].clone()),
            Self::Rows(_) => Err(DesignError::Shape(format!(
                "{name} must be a vector (a list of numbers, of 1-element rows, or one row)"
            ))),
        }
    }
}

/// The controller matrices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[allow(non_snake_case)]
pub struct ControllerMatrices {
    /// n×n.
    pub Ac: Rows,
    /// n×1, acting on dVtr.
    pub Bc: VectorOrRows,
    /// 1×n, giving Vc.
    pub Cc: VectorOrRows,
}

/// The design file. Keys beyond those the controller FMU needs (the design model, weights, α,
/// τ, X, Y, modes…) are kept as they were written, for the record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignFile {
    /// The case the design was made on.
    pub case: String,
    /// The generator the voltage controller acts on (e.g. "G4").
    pub vc_generator: String,
    /// The generator carrying the PSS (e.g. "G2").
    pub pss_generator: String,
    /// The transducer voltage at the design operating point (pu).
    pub vtr0: f64,
    /// The controller order n.
    pub order: usize,
    /// Ac, Bc, Cc.
    pub controller: ControllerMatrices,
    /// [min, max] of Vc (pu).
    pub vc_limits: [f64; 2],
    /// PSS constants (keys `Kstab`, `Tw`, …, `VsMax`).
    #[serde(with = "pss::design_names")]
    pub pss: LeadLagPss,
    /// Free-text provenance (e.g. "test design with a closed-form response").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// The enhanced controller (docs/design.md, "The enhanced controller"): when present, the
    /// controller FMU runs it instead of `controller` (which stays the paper's Design A, for the
    /// record and for configuration `designed`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub enhanced: Option<EnhancedSection>,
    /// Everything else the pipeline wrote.
    #[serde(flatten)]
    pub extra: serde_json::Map<String, serde_json::Value>,
}

/// The enhanced controller of a design file: the supervised voltage controller and the PSS tuned
/// with it (keys as the top-level `pss`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnhancedSection {
    /// The supervised voltage controller ([`SupervisedVcParams`]).
    pub controller: SupervisedVcParams,
    /// The PSS tuned with it in the loop.
    #[serde(with = "pss::design_names")]
    pub pss: LeadLagPss,
}

/// What is wrong with a design file.
#[derive(Debug, thiserror::Error)]
pub enum DesignError {
    /// Cannot be read.
    #[error("cannot read the file: {source}")]
    Io {
        /// Path.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
    /// Not valid JSON or missing keys.
    #[error("design file is not valid: {0}")]
    Parse(String),
    /// Inconsistent sizes.
    #[error("design file has inconsistent matrix sizes: {0}")]
    Shape(String),
    /// Bad numbers.
    #[error("design file value out of range: {0}")]
    Value(String),
}

/// The checked controller of a design.
#[derive(Debug, Clone)]
pub struct Controller {
    /// Ac, Bc, Cc as a state-space system (D = 0).
    pub vc: StateSpace,
    /// Vc limits (pu).
    pub vc_limits: [f64; 2],
    /// PSS constants.
    pub pss: LeadLagPss,
}

impl DesignFile {
    /// Read and check a file.
    pub fn load(path: &Path) -> Result<Self, DesignError> {
        let text = std::fs::read_to_string(path).map_err(|e| DesignError::Io {
            path: path.display().to_string(),
            source: e,
        })?;
        Self::from_json(&text)
    }

    /// Parse and check JSON text.
    pub fn from_json(text: &str) -> Result<Self, DesignError> {
        let d: DesignFile =
            serde_json::from_str(text).map_err(|e| DesignError::Parse(e.to_string()))?;
        d.controller()?;
        Ok(d)
    }

    /// JSON text (pretty).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("design serialises")
    }

    /// Check sizes and values, and build the controller.
    pub fn controller(&self) -> Result<Controller, DesignError> {
        let n = self.order;
        if n == 0 {
            return Err(DesignError::Value("order must be at least 1".into()));
        }
        let ac = &self.controller.Ac;
        if ac.len() != n || ac.iter().any(|r| r.len() != n) {
            return Err(DesignError::Shape(format!(
                "Ac must be {n}×{n} (order {n}), it has {} rows of lengths {:?}",
                ac.len(),
                ac.iter().map(|r| r.len()).collect::<Vec<_>>()
            )));
        }
        let bc = self.controller.Bc.to_vec("Bc")?;
        let cc = self.controller.Cc.to_vec("Cc")?;
        if bc.len() != n {
            return Err(DesignError::Shape(format!(
                "Bc has {} entries, order is {n}",
                bc.len()
            )));
        }
        if cc.len() != n {
            return Err(DesignError::Shape(format!(
                "Cc has {} entries, order is {n}",
                cc.len()
            )));
        }
        let a = DMatrix::from_fn(n, n, |i, j| ac[i][j]);
        let vc = StateSpace::new(a, DVector::from_vec(bc), DVector::from_vec(cc), 0.0)
            .map_err(|e| DesignError::Value(e.to_string()))?;
        let [lo, hi] = self.vc_limits;
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(DesignError::Value(format!(
                "vc_limits [{lo}, {hi}] must be finite with min < max"
            )));
        }
        if !self.vtr0.is_finite() || self.vtr0 <= 0.0 {
            return Err(DesignError::Value(format!(
                "vtr0 = {} must be a positive voltage (pu)",
                self.vtr0
            )));
        }
        for (what, g) in [
            ("vc_generator", &self.vc_generator),
            ("pss_generator", &self.pss_generator),
        ] {
            let ok =
                g.len() > 1 && g.starts_with('G') && g[1..].chars().all(|c| c.is_ascii_digit());
            if !ok {
                return Err(DesignError::Value(format!(
                    "{what} `{g}` must name a generator as G<number>"
                )));
            }
        }
        self.pss
            .validate()
            .map_err(|e| DesignError::Value(e.to_string()))?;
        if let Some(e) = &self.enhanced {
            e.controller
                .validate()
                .map_err(|e| DesignError::Value(format!("enhanced.controller: {e}")))?;
            e.pss
                .validate()
                .map_err(|e| DesignError::Value(format!("enhanced.pss: {e}")))?;
        }
        Ok(Controller {
            vc,
            vc_limits: self.vc_limits,
            pss: self.pss.clone(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn json(ac: &str, bc: &str, cc: &str) -> String {
        format!(
            r#"{{"case":"ne39-paper","vc_generator":"G4","pss_generator":"G2","vtr0":1.0,"order":2,
            "controller":{{"Ac":{ac},"Bc":{bc},"Cc":{cc}}},"vc_limits":[-0.5,0.5],
            "pss":{{"Kstab":0.43,"Tw":5,"T1":0.25,"T2":0.02,"T3":0.252,"T4":0.039,"VsMin":-0.1,"VsMax":0.1}},
            "alpha":0.9}}"#
        )
    }

    #[test]
    fn reads_both_vector_forms_and_keeps_extra_keys() {
        let d = DesignFile::from_json(&json("[[-1,0],[0,-2]]", "[[1],[2]]", "[[3,4]]")).unwrap();
        let c = d.controller().unwrap();
        assert_eq!(c.vc.b.as_slice(), &[1.0, 2.0]);
        assert_eq!(c.vc.c.as_slice(), &[3.0, 4.0]);
        assert_eq!(d.extra["alpha"], 0.9);
        let d2 = DesignFile::from_json(&json("[[-1,0],[0,-2]]", "[1,2]", "[3,4]")).unwrap();
        assert_eq!(d2.controller().unwrap().vc.b, c.vc.b);
        let back = DesignFile::from_json(&d.to_json()).unwrap();
        assert_eq!(back, d);
    }

    #[test]
    fn mismatched_sizes_and_missing_keys_are_named() {
        let e = DesignFile::from_json(&json("[[-1,0]]", "[1,2]", "[3,4]")).unwrap_err();
        assert!(e.to_string().contains("Ac must be 2×2"), "{e}");
        let e = DesignFile::from_json(&json("[[-1,0],[0,-2]]", "[1,2,3]", "[3,4]")).unwrap_err();
        assert!(e.to_string().contains("Bc has 3 entries"), "{e}");
        let e = DesignFile::from_json(r#"{"case":"x"}"#).unwrap_err();
        assert!(e.to_string().contains("missing field"), "{e}");
    }
}
