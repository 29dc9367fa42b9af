//! Control design and linear-system tools, FMI-free.

pub mod design_file;
pub mod identification;
pub mod lti;
pub mod pss;
