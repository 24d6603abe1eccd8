//! Helpers shared by the tests that import the packaged FMUs with the Rust `fmi` crate
//! (`tests/fmi_crate_import.rs`, `tests/fmi3_crate_import.rs`).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use fmi::traits::FmiImport;

/// (name, value reference) of every Real output of the FMI 2.0 FMU, in modelDescription order
/// (the FMI 3.0 FMU declares the same names and value references: tests/interface.rs).
pub fn real_outputs(import: &Fmi2Import) -> Vec<(String, u32)> {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .filter(|v| {
            v.causality == Causality::Output && matches!(v.elem, ScalarVariableElement::Real(_))
        })
        .map(|v| (v.name.clone(), v.value_reference))
        .collect()
}

/// The value reference of the variable `name`.
pub fn vr_of(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|e| panic!("no variable {name}: {e}"))
        .value_reference
}
