//! The FMI 2.0 Co-Simulation interface: variable table ([`variables`]), generated model
//! description and documentation ([`model_description`]), the instance state machine
//! ([`instance`], safe Rust) and the exported C functions (`ffi`, the only `unsafe` module).

pub mod ffi;
pub mod instance;
pub mod model_description;
pub mod variables;
