//! gridfmu's integration tests, one test binary: each file below is a module (each was its own
//! binary, and every binary linked the whole crate and its dependencies again).
//!
//! Run one file's tests with `cargo test --release --test integration <file>::`.

mod common;

mod cli;
mod cli_cct;
mod cli_input;
mod control_design;
mod control_minimax;
mod fmi3_abi;
mod fmi3_conformance;
mod fmi3_host;
mod fmi_conformance;
mod fmi_controller;
mod fmi_misuse;
mod fmi_model_description;
mod fmi_ssp;
mod fmi_third_party;
mod fmu_baseline;
mod fmu_designed_pair;
mod fmu_enhanced;
mod fmu_grid_plant;
mod fmu_hardening;
mod fmu_plant;
mod fmu_pulse_modes;
mod host_hostile_archives;
mod power_case_extends;
mod power_case_reference;
mod power_case_validation;
mod power_devices_ieee;
mod power_flow_ne39;
mod power_jacobian;
mod power_modal;
mod power_plant_baseline;
mod power_plant_init;
mod power_plant_modes;
mod power_plant_runs;
