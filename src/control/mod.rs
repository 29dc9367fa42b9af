//! Control design and linear-system tools, FMI-free.

pub mod care;
pub mod design_file;
pub mod lti;
pub mod minimax_lqg;
pub mod pss;
