//! Control design and linear-system tools, FMI-free.

pub mod care;
#[cfg(feature = "design")]
pub mod design;
pub mod design_file;
#[cfg(feature = "design")]
pub mod enhanced;
pub mod feasibility;
#[cfg(feature = "design")]
pub mod identification;
pub mod iqc;
pub use crate::numeric::lti;
pub mod metrics;
pub mod minimax_lqg;
pub mod pss;
#[cfg(feature = "design")]
pub mod pss_tuning;
pub mod remainder;
pub mod uncertainty;

/// Serialise a matrix as a list of rows (the design file's convention).
pub(crate) fn rows_ser<S: serde::Serializer>(
    m: &nalgebra::DMatrix<f64>,
    s: S,
) -> Result<S::Ok, S::Error> {
    use serde::Serialize;
    rows_of(m).serialize(s)
}

/// A matrix as a list of rows.
pub fn rows_of(m: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|r| m.row(r).iter().copied().collect())
        .collect()
}
