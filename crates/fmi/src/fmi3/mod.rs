//! FMI 3.0 co-simulation over the same instance machinery and variable tables as FMI 2.0:
//! the modelDescription.xml it needs ([`description`]) and its C functions ([`export`]).

pub mod description;
pub mod export;
