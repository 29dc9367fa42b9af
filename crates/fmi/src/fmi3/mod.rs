//! FMI 3.0 co-simulation over the same instance machinery and variable tables as FMI 2.0:
//! the modelDescription.xml it needs ([`description`], the writer), its C functions
//! ([`export`]), and the reader of any FMI 3.0 modelDescription.xml ([`model_description`]).

pub mod description;
pub mod export;
pub mod model_description;
