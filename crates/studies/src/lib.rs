//! gridfmu's studies as a library (no printing; the command line writes the text): which
//! controllers a configuration carries ([`designs`]), how each pair of FMUs is wired and run
//! ([`pairs`]), the paper's experiments and their figures of merit ([`experiments`]), the steps
//! of `gridfmu reproduce` ([`reproduce`]), critical clearing times ([`cct`]), the title's two claims
//! ([`title`]) and the FMI
//! cross-check files ([`cross_check`]). Errors are [`StudyError`].

pub mod cct;
pub mod cross_check;
pub mod designs;
pub mod error;
pub mod experiments;
pub mod grid_cct;
pub mod pairs;
pub mod reproduce;
pub mod robustness;
pub mod title;

pub use error::StudyError;
