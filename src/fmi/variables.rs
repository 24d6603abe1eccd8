//! The variable table: the single source of truth for the FMI interface.
//!
//! Every exposed variable is one [`Row`], made from the field declarations of the configuration
//! ([`crate::config::parameter_fields`], [`crate::config::input_fields`],
//! [`crate::config::derived_fields`]) and of the outputs ([`crate::sim::output_fields`]). The
//! declaration's identifier is the value reference (explicit, stable, unique across all base
//! types); its unit, display unit, range and choice items become the variable's type attributes;
//! every choice type becomes a `SimpleType` with an `Enumeration`. The table drives
//! value-reference dispatch (get/set), the per-variable set rules, `modelDescription.xml`, the
//! HTML documentation and the GUID.

use std::sync::OnceLock;

use fmi_glue::{
    ArrayVariable, Causality, EnumerationItem, EnumerationType, Kind, Variability, Variable,
};

use crate::config::fields::{Field, FieldKind};
use crate::config::{
    derived_fields, input_fields, parameter_fields, text_parameter_fields, Parameters,
};
use crate::dynamics::ExternalInputs;
use crate::sim::output_fields;

/// Value reference of the independent variable `time`.
pub const TIME_VR: u32 = 0;

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// `parameter_fields()[i]`.
    Parameter(usize),
    /// `input_fields()[i]`.
    Input(usize),
    /// `output_fields()[i]`.
    Output(usize),
    /// `derived_fields()[i]`.
    Derived(usize),
    /// `text_parameter_fields()[i]` (a String parameter).
    Text(usize),
    /// The simulation time.
    Time,
}

/// One interface variable and where its value lives.
#[derive(Debug, Clone)]
pub struct Row {
    pub var: Variable,
    pub access: Access,
}

fn kind_of<T>(f: &Field<T>) -> Kind {
    match &f.kind {
        FieldKind::Real {
            unit,
            display_unit,
            range,
        } => Kind::Real {
            unit,
            display_unit,
            min: range.min.is_finite().then_some(range.min),
            max: range.max.is_finite().then_some(range.max),
        },
        FieldKind::Boolean => Kind::Boolean,
        FieldKind::Choice(c) => Kind::Enumeration {
            declared_type: c.type_name,
        },
    }
}

fn row<T>(
    f: &Field<T>,
    causality: Causality,
    variability: Variability,
    start: Option<f64>,
    access: Access,
) -> Row {
    Row {
        var: Variable {
            name: f.name,
            value_reference: f.id,
            kind: kind_of(f),
            causality,
            variability,
            start,
            description: f.description,
        },
        access,
    }
}

fn build() -> Vec<Row> {
    let mut rows = vec![Row {
        var: Variable {
            name: "time",
            value_reference: TIME_VR,
            kind: Kind::Real {
                unit: "s",
                display_unit: "",
                min: None,
                max: None,
            },
            causality: Causality::Independent,
            variability: Variability::Continuous,
            start: None,
            description: "Simulation time",
        },
        access: Access::Time,
    }];
    let defaults = Parameters::default();
    for (i, p) in parameter_fields().iter().enumerate() {
        let variability = if p.tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        let start = Some((p.field.get)(&defaults));
        rows.push(row(
            &p.field,
            Causality::Parameter,
            variability,
            start,
            Access::Parameter(i),
        ));
        // The calculated parameters follow the vehicle parameters they are computed from.
        if p.field.name == "vehicle.mass_model.fill_density" {
            for (j, d) in derived_fields().iter().enumerate() {
                rows.push(row(
                    d,
                    Causality::CalculatedParameter,
                    Variability::Fixed,
                    None,
                    Access::Derived(j),
                ));
            }
        }
    }
    // The String parameters follow the numeric ones.
    for (i, f) in text_parameter_fields().iter().enumerate() {
        rows.push(Row {
            var: Variable {
                name: f.name,
                value_reference: f.id,
                kind: Kind::String {
                    start: Some(f.default.to_string()),
                },
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                start: None,
                description: f.description,
            },
            access: Access::Text(i),
        });
    }
    let inputs = ExternalInputs::default();
    for (i, f) in input_fields().iter().enumerate() {
        rows.push(row(
            f,
            Causality::Input,
            Variability::Continuous,
            Some((f.get)(&inputs)),
            Access::Input(i),
        ));
    }
    for (i, f) in output_fields().iter().enumerate() {
        let variability = if f.kind == FieldKind::Boolean {
            Variability::Discrete
        } else {
            Variability::Continuous
        };
        rows.push(row(
            f,
            Causality::Output,
            variability,
            None,
            Access::Output(i),
        ));
    }
    rows
}

/// The variable table (built once; immutable), in model-description order.
pub fn table() -> &'static [Row] {
    static TABLE: OnceLock<Vec<Row>> = OnceLock::new();
    TABLE.get_or_init(build)
}

/// `table()[i].access` for every row: the part of the table a get reads, kept compact.
pub fn accesses() -> &'static [Access] {
    static ACCESS: OnceLock<Vec<Access>> = OnceLock::new();
    ACCESS.get_or_init(|| table().iter().map(|r| r.access).collect())
}

/// The FMI 3.0 array outputs: the vectors of the interface as one `Float64` array each
/// (`<Dimension>`), beside their scalar elements, which both FMUs keep under the same names
/// and value references. Outputs only: an input array would be a second input for the same
/// value. Value references 3000–3099 (pinned in `tests/data/value_references.csv`).
pub fn fmi3_arrays() -> Vec<ArrayVariable> {
    let a = |value_reference, name, description, elements| ArrayVariable {
        name,
        value_reference,
        description,
        elements,
    };
    vec![
        a(3000, "position.ecef", "Position in ECEF (x to latitude 0 / longitude 0, z to the north pole): position.ecef_x, _y, _z",
            &["position.ecef_x", "position.ecef_y", "position.ecef_z"]),
        a(3001, "position.eci", "Position in the inertial frame (ECI, aligned with ECEF at t = 0): position.eci_x, _y, _z",
            &["position.eci_x", "position.eci_y", "position.eci_z"]),
        a(3002, "velocity.ecef", "Earth-relative velocity in ECEF axes: velocity.ecef_x, _y, _z",
            &["velocity.ecef_x", "velocity.ecef_y", "velocity.ecef_z"]),
        a(3003, "velocity.eci", "Inertial velocity in ECI axes: velocity.eci_x, _y, _z",
            &["velocity.eci_x", "velocity.eci_y", "velocity.eci_z"]),
        a(3004, "attitude.q", "Attitude of the body relative to local NED as a unit quaternion (w, x, y, z): attitude.q_w, _x, _y, _z",
            &["attitude.q_w", "attitude.q_x", "attitude.q_y", "attitude.q_z"]),
        a(3005, "rates.body", "Body rates relative to inertial space, body axes (p, q, r): rates.p, rates.q, rates.r",
            &["rates.p", "rates.q", "rates.r"]),
        a(3006, "aero.force", "Aerodynamic force, body axes: aero.force_x, _y, _z",
            &["aero.force_x", "aero.force_y", "aero.force_z"]),
        a(3007, "aero.moment", "Aerodynamic moment about the cg, body axes: aero.moment_x, _y, _z",
            &["aero.moment_x", "aero.moment_y", "aero.moment_z"]),
        a(3008, "control.applied.force", "Control force applied after the limit and the lag, axes of control.frame: control.applied.force_x, _y, _z",
            &["control.applied.force_x", "control.applied.force_y", "control.applied.force_z"]),
        a(3009, "control.applied.moment", "Control moment applied after the limit and the lag, axes of control.frame: control.applied.moment_x, _y, _z",
            &["control.applied.moment_x", "control.applied.moment_y", "control.applied.moment_z"]),
        a(3010, "imu.specific_force", "Specific force at the cg, body axes: imu.specific_force_x, _y, _z",
            &["imu.specific_force_x", "imu.specific_force_y", "imu.specific_force_z"]),
        a(3011, "imu.angular_acceleration", "Angular acceleration relative to inertial space, body axes: imu.angular_acceleration_x, _y, _z",
            &["imu.angular_acceleration_x", "imu.angular_acceleration_y", "imu.angular_acceleration_z"]),
    ]
}

/// The enumeration types of the choices, in the order of first use.
pub fn enumeration_types() -> Vec<EnumerationType> {
    let mut types: Vec<EnumerationType> = Vec::new();
    for p in parameter_fields() {
        if let FieldKind::Choice(c) = &p.field.kind {
            if types.iter().all(|t| t.name != c.type_name) {
                types.push(EnumerationType {
                    name: c.type_name,
                    description: c.description,
                    items: c
                        .items
                        .iter()
                        .map(|i| EnumerationItem {
                            name: i.name,
                            value: i.code,
                            description: i.label,
                        })
                        .collect(),
                });
            }
        }
    }
    types
}

/// The row of the variable named `name`.
pub fn by_name(name: &str) -> Option<&'static Row> {
    table().iter().find(|r| r.var.name == name)
}
