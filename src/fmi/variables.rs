//! The variable table: the single source of truth for the FMI interface.
//!
//! Every exposed variable is one [`Variable`] entry. The table drives value-reference dispatch
//! (get/set), the per-variable set rules, `modelDescription.xml`, the HTML documentation and the
//! GUID (a hash of the table's contents). Value references are assigned in table order, per base
//! type, starting at 0.

use std::sync::OnceLock;

use crate::dynamics::ExternalInputs;
use crate::sim::{EffectiveMass, Outputs, Parameters};

/// FMI base type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    /// Computed from parameters (initial = calculated).
    CalculatedParameter,
    Input,
    Output,
    Independent,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// How a variable's value is read and written. All values travel as `f64`: Integer values are
/// exact in `f64`, Booleans are 0 or 1.
#[derive(Clone, Copy)]
pub enum Access {
    Param {
        get: fn(&Parameters) -> f64,
        set: fn(&mut Parameters, f64),
    },
    Input {
        get: fn(&ExternalInputs) -> f64,
        set: fn(&mut ExternalInputs, f64),
    },
    Output(fn(&Outputs) -> f64),
    /// A calculated parameter: the mass properties in use.
    Derived(fn(&EffectiveMass, &Parameters) -> f64),
    Time,
}

/// One interface variable.
#[derive(Clone)]
pub struct Variable {
    pub name: &'static str,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// SI unit ("" for dimensionless or non-Real).
    pub unit: &'static str,
    /// Display unit ("" for none); `deg` for angles.
    pub display_unit: &'static str,
    pub description: &'static str,
    /// Allowed range, checked on set (inclusive).
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Enumeration labels for Integer variables: (value, label).
    pub enumeration: &'static [(i32, &'static str)],
    pub access: Access,
}

impl Variable {
    /// Start value from the defaults (None for outputs and the independent variable).
    pub fn start(&self) -> Option<f64> {
        match self.access {
            Access::Param { get, .. } => Some(get(&Parameters::default())),
            Access::Input { get, .. } => Some(get(&ExternalInputs::default())),
            _ => None,
        }
    }

    /// Allowed range as text, for messages.
    pub fn range_text(&self) -> String {
        if !self.enumeration.is_empty() {
            let items: Vec<String> = self
                .enumeration
                .iter()
                .map(|(v, l)| format!("{v} {l}"))
                .collect();
            return format!("{{{}}}", items.join(", "));
        }
        let lo = self.min.map_or("-inf".to_string(), |v| format!("{v}"));
        let hi = self.max.map_or("inf".to_string(), |v| format!("{v}"));
        let unit = if self.unit.is_empty() || self.unit == "1" {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        format!("[{lo}, {hi}]{unit}")
    }
}

const PI: f64 = std::f64::consts::PI;

struct Builder {
    vars: Vec<Variable>,
    next: [u32; 3],
}

impl Builder {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        name: &'static str,
        var_type: VarType,
        causality: Causality,
        variability: Variability,
        unit: &'static str,
        description: &'static str,
        min: Option<f64>,
        max: Option<f64>,
        enumeration: &'static [(i32, &'static str)],
        access: Access,
    ) {
        let slot = match var_type {
            VarType::Real => 0,
            VarType::Integer => 1,
            VarType::Boolean => 2,
        };
        let vr = self.next[slot];
        self.next[slot] += 1;
        let display_unit = if unit == "rad" {
            "deg"
        } else if unit == "rad/s" {
            "deg/s"
        } else {
            ""
        };
        self.vars.push(Variable {
            name,
            value_reference: vr,
            var_type,
            causality,
            variability,
            unit,
            display_unit,
            description,
            min,
            max,
            enumeration,
            access,
        });
    }

    #[allow(clippy::too_many_arguments)]
    fn param(
        &mut self,
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        min: Option<f64>,
        max: Option<f64>,
        tunable: bool,
        get: fn(&Parameters) -> f64,
        set: fn(&mut Parameters, f64),
    ) {
        let v = if tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        self.push(
            name,
            VarType::Real,
            Causality::Parameter,
            v,
            unit,
            description,
            min,
            max,
            &[],
            Access::Param { get, set },
        );
    }

    fn flag(
        &mut self,
        name: &'static str,
        description: &'static str,
        get: fn(&Parameters) -> f64,
        set: fn(&mut Parameters, f64),
    ) {
        self.push(
            name,
            VarType::Boolean,
            Causality::Parameter,
            Variability::Fixed,
            "",
            description,
            None,
            None,
            &[],
            Access::Param { get, set },
        );
    }

    #[allow(clippy::too_many_arguments)]
    fn choice(
        &mut self,
        name: &'static str,
        description: &'static str,
        tunable: bool,
        enumeration: &'static [(i32, &'static str)],
        get: fn(&Parameters) -> f64,
        set: fn(&mut Parameters, f64),
    ) {
        let v = if tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        let min = enumeration.iter().map(|e| e.0).min().map(f64::from);
        let max = enumeration.iter().map(|e| e.0).max().map(f64::from);
        self.push(
            name,
            VarType::Integer,
            Causality::Parameter,
            v,
            "",
            description,
            min,
            max,
            enumeration,
            Access::Param { get, set },
        );
    }

    fn input(
        &mut self,
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        get: fn(&ExternalInputs) -> f64,
        set: fn(&mut ExternalInputs, f64),
    ) {
        self.push(
            name,
            VarType::Real,
            Causality::Input,
            Variability::Continuous,
            unit,
            description,
            None,
            None,
            &[],
            Access::Input { get, set },
        );
    }

    fn output(
        &mut self,
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        get: fn(&Outputs) -> f64,
    ) {
        self.push(
            name,
            VarType::Real,
            Causality::Output,
            Variability::Continuous,
            unit,
            description,
            None,
            None,
            &[],
            Access::Output(get),
        );
    }

    fn derived(
        &mut self,
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        get: fn(&EffectiveMass, &Parameters) -> f64,
    ) {
        self.push(
            name,
            VarType::Real,
            Causality::CalculatedParameter,
            Variability::Fixed,
            unit,
            description,
            None,
            None,
            &[],
            Access::Derived(get),
        );
    }

    fn status(&mut self, name: &'static str, description: &'static str, get: fn(&Outputs) -> f64) {
        self.push(
            name,
            VarType::Boolean,
            Causality::Output,
            Variability::Discrete,
            "",
            description,
            None,
            None,
            &[],
            Access::Output(get),
        );
    }
}

fn b(x: bool) -> f64 {
    if x {
        1.0
    } else {
        0.0
    }
}

/// Enumeration of `aero.model`.
pub const AERO_MODELS: &[(i32, &str)] = &[
    (0, "none (vacuum)"),
    (1, "linear coefficients"),
    (2, "embedded Newtonian with Magnus (thesis Ch. 4, App. B)"),
    (3, "modified Newtonian with Magnus"),
];
/// Enumeration of `aero.evaluation`.
pub const EVALUATIONS: &[(i32, &str)] = &[
    (1, "table built at initialization"),
    (2, "direct surface integration"),
];
/// Enumeration of `aero.alphadot_reading`.
pub const ALPHADOT_READINGS: &[(i32, &str)] = &[
    (
        1,
        "convective time lag carries 1/g* (errata of App. B.2c/d)",
    ),
    (2, "as printed in App. B.2c/d (x g*)"),
];
/// Enumeration of `aero.magnus.model`.
pub const MAGNUS_MODELS: &[(i32, &str)] = &[
    (
        1,
        "loading 4.2.1.1-2 integrated along the body about the actual cg",
    ),
    (
        2,
        "thesis closed forms 4.2.1.7-8 as printed (wrong-sign transfer term)",
    ),
];
/// Enumeration of `aero.magnus.reference_temperature`.
pub const MAGNUS_TEMPERATURES: &[(i32, &str)] = &[
    (
        1,
        "Eckert reference temperature with the boundary-layer edge Mach number",
    ),
    (2, "with the free-stream Mach number"),
];
/// Enumeration of `environment.atmosphere`.
pub const ATMOSPHERES: &[(i32, &str)] = &[
    (1, "US Standard Atmosphere 1976"),
    (2, "exponential (thesis A.13)"),
    (3, "constant sea-level air"),
];
/// Enumeration of `environment.earth`.
pub const EARTHS: &[(i32, &str)] = &[
    (1, "WGS-84 ellipsoid with J2 gravity, rotating"),
    (2, "spherical, rotating (thesis)"),
    (3, "spherical, not rotating"),
];
/// Enumeration of `solver.method`.
pub const METHODS: &[(i32, &str)] = &[
    (1, "Dormand-Prince 5(4), adaptive"),
    (2, "classical RK4, fixed step solver.max_step"),
];

fn build() -> Vec<Variable> {
    let mut t = Builder {
        vars: Vec::new(),
        next: [0; 3],
    };
    let pos = Some(0.0);
    t.push(
        "time",
        VarType::Real,
        Causality::Independent,
        Variability::Continuous,
        "s",
        "Simulation time",
        None,
        None,
        &[],
        Access::Time,
    );
    // --- vehicle ---
    t.param(
        "vehicle.mass",
        "kg",
        "Vehicle mass",
        pos,
        None,
        false,
        |p| p.vehicle.mass_kg,
        |p, v| p.vehicle.mass_kg = v,
    );
    t.param("vehicle.diameter", "m", "Base (cylinder) diameter d; aerodynamic reference length, reference area pi d^2/4. Default 0.65 m: the thesis does not state it; its C_A ~ 0.17 and 65% velocity retention imply 0.63-0.71 m", pos, None, false, |p| p.vehicle.diameter_m, |p, v| p.vehicle.diameter_m = v);
    t.param(
        "vehicle.length_to_diameter",
        "1",
        "Body length over diameter L/d",
        pos,
        None,
        false,
        |p| p.vehicle.length_to_diameter,
        |p, v| p.vehicle.length_to_diameter = v,
    );
    t.param(
        "vehicle.nose_radius_ratio",
        "1",
        "Nose radius over base radius r_n/r_b (thesis d_n/d)",
        Some(0.0),
        Some(0.999),
        false,
        |p| p.vehicle.nose_radius_ratio,
        |p, v| p.vehicle.nose_radius_ratio = v,
    );
    t.param(
        "vehicle.cone_half_angle",
        "rad",
        "Half-angle of the nose cone (tangent to the spherical cap)",
        Some(1e-3),
        Some(PI / 2.0 - 1e-3),
        false,
        |p| p.vehicle.cone_half_angle_rad,
        |p, v| p.vehicle.cone_half_angle_rad = v,
    );
    t.param(
        "vehicle.cg_to_length",
        "1",
        "Centre of gravity behind the nose tip, as a fraction of the length x_cg/L",
        Some(1e-3),
        Some(0.999),
        false,
        |p| p.vehicle.cg_to_length,
        |p, v| p.vehicle.cg_to_length = v,
    );
    t.flag("vehicle.inertia_from_shape", "True: inertias of a homogeneous body of the given shape and mass about its own centroid (thesis reading); false: vehicle.inertia_x/y/z", |p| b(p.vehicle.inertia_from_shape), |p, v| p.vehicle.inertia_from_shape = v != 0.0);
    t.param(
        "vehicle.inertia_x",
        "kg.m2",
        "Principal (roll) inertia I_x, used when vehicle.inertia_from_shape is false",
        pos,
        None,
        false,
        |p| p.vehicle.inertia_kg_m2[0],
        |p, v| p.vehicle.inertia_kg_m2[0] = v,
    );
    t.param("vehicle.inertia_y", "kg.m2", "Principal inertia I_y about the body y axis, used when vehicle.inertia_from_shape is false", pos, None, false, |p| p.vehicle.inertia_kg_m2[1], |p, v| p.vehicle.inertia_kg_m2[1] = v);
    t.param("vehicle.inertia_z", "kg.m2", "Principal inertia I_z about the body z axis, used when vehicle.inertia_from_shape is false", pos, None, false, |p| p.vehicle.inertia_kg_m2[2], |p, v| p.vehicle.inertia_kg_m2[2] = v);
    t.flag("vehicle.layered_mass", "True: mass, cg and inertias come from the layered mass model vehicle.mass_model.* (overriding vehicle.mass, vehicle.cg_to_length and the inertias)", |p| b(p.vehicle.layered_mass), |p, v| p.vehicle.layered_mass = v != 0.0);
    t.param(
        "vehicle.mass_model.shell_thickness",
        "m",
        "Layered model: radial wall thickness of the shell (side wall, no base plate)",
        Some(0.0),
        None,
        false,
        |p| p.vehicle.mass_model.shell_thickness_m,
        |p, v| p.vehicle.mass_model.shell_thickness_m = v,
    );
    t.param(
        "vehicle.mass_model.shell_density",
        "kg/m3",
        "Layered model: shell density",
        Some(0.0),
        None,
        false,
        |p| p.vehicle.mass_model.shell_density_kg_m3,
        |p, v| p.vehicle.mass_model.shell_density_kg_m3 = v,
    );
    t.param(
        "vehicle.mass_model.core_density",
        "kg/m3",
        "Layered model: density of the cylindrical core on the axis",
        Some(0.0),
        None,
        false,
        |p| p.vehicle.mass_model.core_density_kg_m3,
        |p, v| p.vehicle.mass_model.core_density_kg_m3 = v,
    );
    t.param(
        "vehicle.mass_model.core_start",
        "m",
        "Layered model: axial start of the core behind the nose tip",
        Some(0.0),
        None,
        false,
        |p| p.vehicle.mass_model.core_start_m,
        |p, v| p.vehicle.mass_model.core_start_m = v,
    );
    t.param(
        "vehicle.mass_model.core_length",
        "m",
        "Layered model: axial length of the core",
        Some(0.0),
        None,
        false,
        |p| p.vehicle.mass_model.core_length_m,
        |p, v| p.vehicle.mass_model.core_length_m = v,
    );
    t.param(
        "vehicle.mass_model.core_radius",
        "m",
        "Layered model: core radius (clipped to the shell's inner surface)",
        Some(0.0),
        None,
        false,
        |p| p.vehicle.mass_model.core_radius_m,
        |p, v| p.vehicle.mass_model.core_radius_m = v,
    );
    t.param(
        "vehicle.mass_model.fill_density",
        "kg/m3",
        "Layered model: density of the rest of the interior (may be 0)",
        Some(0.0),
        None,
        false,
        |p| p.vehicle.mass_model.fill_density_kg_m3,
        |p, v| p.vehicle.mass_model.fill_density_kg_m3 = v,
    );
    t.derived(
        "vehicle.derived.mass",
        "kg",
        "Mass in use (vehicle.mass, or the layered model's)",
        |m, _| m.mass_kg,
    );
    t.derived(
        "vehicle.derived.cg_to_length",
        "1",
        "Centre of gravity in use, as a fraction of the length behind the nose tip",
        |m, p| m.cg_from_nose_m / (p.vehicle.length_to_diameter * p.vehicle.diameter_m),
    );
    t.derived(
        "vehicle.derived.inertia_x",
        "kg.m2",
        "Roll inertia I_x in use (homogeneous body, explicit, or layered)",
        |m, _| m.inertia_kg_m2[0],
    );
    t.derived(
        "vehicle.derived.inertia_y",
        "kg.m2",
        "Inertia I_y about the cg in use",
        |m, _| m.inertia_kg_m2[1],
    );
    t.derived(
        "vehicle.derived.inertia_z",
        "kg.m2",
        "Inertia I_z about the cg in use",
        |m, _| m.inertia_kg_m2[2],
    );
    // --- initial conditions ---
    t.param(
        "initial.altitude",
        "m",
        "Initial altitude above the reference surface (WGS-84 ellipsoid or sphere)",
        Some(0.0),
        Some(2.0e6),
        false,
        |p| p.initial.altitude_m,
        |p, v| p.initial.altitude_m = v,
    );
    t.param(
        "initial.latitude",
        "rad",
        "Initial latitude (geodetic on WGS-84, geocentric on the sphere)",
        Some(-PI / 2.0),
        Some(PI / 2.0),
        false,
        |p| p.initial.latitude_rad,
        |p, v| p.initial.latitude_rad = v,
    );
    t.param(
        "initial.longitude",
        "rad",
        "Initial longitude, east positive",
        Some(-2.0 * PI),
        Some(2.0 * PI),
        false,
        |p| p.initial.longitude_rad,
        |p, v| p.initial.longitude_rad = v,
    );
    t.param(
        "initial.speed",
        "m/s",
        "Initial speed relative to the Earth",
        Some(0.0),
        Some(3.0e4),
        false,
        |p| p.initial.speed_m_s,
        |p, v| p.initial.speed_m_s = v,
    );
    t.param(
        "initial.flight_path_angle",
        "rad",
        "Initial flight-path angle of the Earth-relative velocity above the local horizontal",
        Some(-PI / 2.0),
        Some(PI / 2.0),
        false,
        |p| p.initial.flight_path_angle_rad,
        |p, v| p.initial.flight_path_angle_rad = v,
    );
    t.param(
        "initial.heading",
        "rad",
        "Initial heading of the Earth-relative velocity, clockwise from north (pi/2 = east)",
        Some(-2.0 * PI),
        Some(2.0 * PI),
        false,
        |p| p.initial.heading_rad,
        |p, v| p.initial.heading_rad = v,
    );
    t.param("initial.angle_of_attack", "rad", "Initial angle of attack alpha = atan(w/u) of the Earth-relative velocity in body axes (used when initial.attitude_from_velocity)", Some(-PI), Some(PI), false, |p| p.initial.angle_of_attack_rad, |p, v| p.initial.angle_of_attack_rad = v);
    t.param(
        "initial.sideslip",
        "rad",
        "Initial sideslip beta = asin(v/V) (used when initial.attitude_from_velocity)",
        Some(-PI / 2.0),
        Some(PI / 2.0),
        false,
        |p| p.initial.sideslip_rad,
        |p, v| p.initial.sideslip_rad = v,
    );
    t.param("initial.roll_rate", "rad/s", "Initial body rate p about x, relative to inertial space, body axes. Default 17000 rad/s: the spin the thesis finds necessary for S_g = 1 (Ch. 7.1.2)", Some(-1.0e5), Some(1.0e5), false, |p| p.initial.body_rates_rad_s[0], |p, v| p.initial.body_rates_rad_s[0] = v);
    t.param(
        "initial.pitch_rate",
        "rad/s",
        "Initial body rate q about y, relative to inertial space, body axes",
        Some(-1.0e5),
        Some(1.0e5),
        false,
        |p| p.initial.body_rates_rad_s[1],
        |p, v| p.initial.body_rates_rad_s[1] = v,
    );
    t.param(
        "initial.yaw_rate",
        "rad/s",
        "Initial body rate r about z, relative to inertial space, body axes",
        Some(-1.0e5),
        Some(1.0e5),
        false,
        |p| p.initial.body_rates_rad_s[2],
        |p, v| p.initial.body_rates_rad_s[2] = v,
    );
    t.flag("initial.attitude_from_velocity", "True: attitude from flight-path angle, heading, alpha, beta and the bank angle initial.phi; false: from initial.phi/theta/psi", |p| b(p.initial.attitude_from_velocity), |p, v| p.initial.attitude_from_velocity = v != 0.0);
    t.param("initial.phi", "rad", "Initial roll Euler angle relative to local NED (3-2-1); when initial.attitude_from_velocity it is the bank angle of the wind axes about the velocity", Some(-2.0 * PI), Some(2.0 * PI), false, |p| p.initial.euler_rad[0], |p, v| p.initial.euler_rad[0] = v);
    t.param("initial.theta", "rad", "Initial pitch Euler angle relative to local NED (used when initial.attitude_from_velocity is false)", Some(-2.0 * PI), Some(2.0 * PI), false, |p| p.initial.euler_rad[1], |p, v| p.initial.euler_rad[1] = v);
    t.param("initial.psi", "rad", "Initial yaw Euler angle relative to local NED (used when initial.attitude_from_velocity is false)", Some(-2.0 * PI), Some(2.0 * PI), false, |p| p.initial.euler_rad[2], |p, v| p.initial.euler_rad[2] = v);
    // --- environment ---
    t.choice(
        "environment.atmosphere",
        "Atmosphere model",
        false,
        ATMOSPHERES,
        |p| f64::from(p.environment.atmosphere),
        |p, v| p.environment.atmosphere = v as i32,
    );
    t.choice(
        "environment.earth",
        "Earth model",
        false,
        EARTHS,
        |p| f64::from(p.environment.earth),
        |p, v| p.environment.earth = v as i32,
    );
    t.flag(
        "dynamics.point_mass",
        "True: point-mass (3-DOF) flight with the body axis held along the air-relative velocity (alpha_total = 0, rotational state frozen, zero-incidence axial force only, control moments ignored), e.g. for the thesis's alpha = 0 heating transit",
        |p| b(p.point_mass),
        |p, v| p.point_mass = v != 0.0,
    );
    t.flag(
        "environment.gravity",
        "Gravitation on (true) or off",
        |p| b(p.environment.gravity),
        |p, v| p.environment.gravity = v != 0.0,
    );
    t.param(
        "environment.exponential.sea_level_density",
        "kg/m3",
        "Sea-level density rho_0 of the exponential atmosphere (thesis A.13)",
        Some(0.0),
        None,
        false,
        |p| p.environment.exponential_sea_level_density_kg_m3,
        |p, v| p.environment.exponential_sea_level_density_kg_m3 = v,
    );
    t.param("environment.exponential.scale_height", "m", "Scale height H = 1/beta of the exponential atmosphere (thesis A.13); 7160 m is the 0-30 km secant of US76", pos, None, false, |p| p.environment.exponential_scale_height_m, |p, v| p.environment.exponential_scale_height_m = v);
    // --- aerodynamics ---
    t.choice(
        "aero.model",
        "Aerodynamic model",
        true,
        AERO_MODELS,
        |p| f64::from(p.aero.model),
        |p, v| p.aero.model = v as i32,
    );
    t.choice(
        "aero.evaluation",
        "How the surface-pressure coefficients are evaluated (aero.model 2, 3)",
        false,
        EVALUATIONS,
        |p| f64::from(p.aero.evaluation),
        |p, v| p.aero.evaluation = v as i32,
    );
    t.choice(
        "aero.alphadot_reading",
        "Reading of the alpha-dot (convective time-lag) terms of App. B.2c/d",
        false,
        ALPHADOT_READINGS,
        |p| f64::from(p.aero.alphadot_reading),
        |p, v| p.aero.alphadot_reading = v as i32,
    );
    t.choice(
        "aero.magnus.model",
        "Magnus force and moment model (thesis 4.2.1)",
        false,
        MAGNUS_MODELS,
        |p| f64::from(p.aero.magnus_model),
        |p, v| p.aero.magnus_model = v as i32,
    );
    t.choice(
        "aero.magnus.reference_temperature",
        "Mach number in Eckert's reference temperature 4.2.1.4",
        false,
        MAGNUS_TEMPERATURES,
        |p| f64::from(p.aero.magnus_reference_temperature),
        |p, v| p.aero.magnus_reference_temperature = v as i32,
    );
    t.param(
        "aero.magnus.wall_temperature",
        "K",
        "Side-wall temperature T_w in 4.2.1.4 (default 4000 K: the ablating wall)",
        Some(1.0),
        Some(2.0e4),
        false,
        |p| p.aero.magnus_wall_temperature_k,
        |p, v| p.aero.magnus_wall_temperature_k = v,
    );
    t.param("aero.ablation_side_force_ratio", "1", "Ablation side force as a fraction of the normal force, opposite to the Magnus force, at the forebody planform centroid (thesis 3.2.2.3; default 0, 'may be neglected')", Some(0.0), Some(1.0), false, |p| p.aero.ablation_side_force_ratio, |p, v| p.aero.ablation_side_force_ratio = v);
    t.param(
        "aero.coeff.cd0",
        "1",
        "Zero-yaw drag coefficient C_D0 (reference area pi d^2/4)",
        Some(-1e4),
        Some(1e4),
        true,
        |p| p.aero.coefficients.cd0,
        |p, v| p.aero.coefficients.cd0 = v,
    );
    t.param(
        "aero.coeff.cd_alpha2",
        "1",
        "Yaw-drag coefficient C_D,delta2 (C_D = C_D0 + C_D,delta2 sin^2 alpha_t)",
        Some(-1e4),
        Some(1e4),
        true,
        |p| p.aero.coefficients.cd_alpha2,
        |p, v| p.aero.coefficients.cd_alpha2 = v,
    );
    t.param(
        "aero.coeff.cl_alpha",
        "1",
        "Lift-force slope C_L,alpha per rad",
        Some(-1e4),
        Some(1e4),
        true,
        |p| p.aero.coefficients.cl_alpha,
        |p, v| p.aero.coefficients.cl_alpha = v,
    );
    t.param("aero.coeff.cm_alpha", "1", "Overturning-moment slope C_M,alpha per rad about the cg (positive: statically unstable); reference length d", Some(-1e4), Some(1e4), true, |p| p.aero.coefficients.cm_alpha, |p, v| p.aero.coefficients.cm_alpha = v);
    t.param(
        "aero.coeff.cm_damping",
        "1",
        "Pitch-damping sum C_Mq + C_M,alphadot (rates normalised by d/V)",
        Some(-1e4),
        Some(1e4),
        true,
        |p| p.aero.coefficients.cm_damping,
        |p, v| p.aero.coefficients.cm_damping = v,
    );
    t.param(
        "aero.coeff.cn_p_alpha",
        "1",
        "Magnus-force coefficient C_Np,alpha (spin normalised by d/V)",
        Some(-1e4),
        Some(1e4),
        true,
        |p| p.aero.coefficients.cn_p_alpha,
        |p, v| p.aero.coefficients.cn_p_alpha = v,
    );
    t.param(
        "aero.coeff.cm_p_alpha",
        "1",
        "Magnus-moment coefficient C_Mp,alpha (spin normalised by d/V)",
        Some(-1e4),
        Some(1e4),
        true,
        |p| p.aero.coefficients.cm_p_alpha,
        |p, v| p.aero.coefficients.cm_p_alpha = v,
    );
    t.param(
        "aero.coeff.cl_p",
        "1",
        "Roll-damping coefficient C_lp (spin normalised by d/V)",
        Some(-1e4),
        Some(1e4),
        true,
        |p| p.aero.coefficients.cl_p,
        |p, v| p.aero.coefficients.cl_p = v,
    );
    // --- solver and analysis ---
    t.choice(
        "solver.method",
        "Integration method",
        true,
        METHODS,
        |p| f64::from(p.solver.method),
        |p, v| p.solver.method = v as i32,
    );
    t.param("solver.relative_tolerance", "1", "Relative tolerance of the adaptive solver (absolute scales: 1 m, 1 m/s, 1 rad/s, 1 rad times this)", Some(1e-14), Some(1e-2), true, |p| p.solver.relative_tolerance, |p, v| p.solver.relative_tolerance = v);
    t.param(
        "solver.max_step",
        "s",
        "Maximum step of the adaptive solver; the fixed step of RK4",
        Some(1e-9),
        Some(1e3),
        true,
        |p| p.solver.max_step_s,
        |p, v| p.solver.max_step_s = v,
    );
    t.param(
        "analysis.tumble_threshold",
        "rad",
        "status.tumbling latches true once the total angle of attack exceeds this (default 90 deg: the vehicle is flying sideways or backwards)",
        Some(1e-6),
        Some(PI),
        true,
        |p| p.tumble_threshold_rad,
        |p, v| p.tumble_threshold_rad = v,
    );
    // --- heating and ablation (thesis Ch. 5) ---
    t.flag("thermal.ablation", "True: the graphite nose ablates (blowing, mass loss at the tip, shape-preserving recession: r_n grows); false: a non-ablating hot wall", |p| b(p.thermal.ablation), |p, v| p.thermal.ablation = v != 0.0);
    t.flag(
        "thermal.radiation",
        "True: shock-layer radiation (thesis 5.2.1-5.2.3) heats and ablates the nose",
        |p| b(p.thermal.radiation),
        |p, v| p.thermal.radiation = v != 0.0,
    );
    t.param("thermal.wall_temperature", "K", "Wall (ablation) temperature T_w in the hot-wall Tauber form (5.1.1) and in 5.2.1; thesis: about 4000 K. Must be below the post-shock temperature at a hypersonic launch", Some(1.0), Some(2.0e4), false, |p| p.thermal.wall_temperature_k, |p, v| p.thermal.wall_temperature_k = v);
    t.param("thermal.heat_of_ablation", "J/kg", "Heat of ablation of the nose material; default graphite sublimation to C(g), 59.7 MJ/kg (effective values for C3-dominated vapour 20-60 MJ/kg)", Some(1.0), Some(1.0e9), false, |p| p.thermal.heat_of_ablation_j_kg, |p, v| p.thermal.heat_of_ablation_j_kg = v);
    t.param(
        "thermal.nose_density",
        "kg/m3",
        "Density of the nose material (bulk graphite 1800 kg/m3)",
        Some(1.0),
        Some(3.0e4),
        false,
        |p| p.thermal.nose_density_kg_m3,
        |p, v| p.thermal.nose_density_kg_m3 = v,
    );
    t.param(
        "thermal.emissivity",
        "1",
        "Grey-wall emissivity (= absorptivity) of the nose in 5.2.1 (graphite 0.85-0.9)",
        Some(0.0),
        Some(1.0),
        false,
        |p| p.thermal.emissivity,
        |p, v| p.thermal.emissivity = v,
    );
    t.param("thermal.chemistry_enthalpy_ratio", "1", "Chemistry term Delta H_c / H_e of the Putz-Bartlett blowing correction (5.1.6); 0: no correction (the thesis gives no value)", Some(0.0), Some(10.0), false, |p| p.thermal.chemistry_enthalpy_ratio, |p, v| p.thermal.chemistry_enthalpy_ratio = v);
    t.param("thermal.opacity_reference", "1/m", "Reference absorption coefficient alpha_r of the Park-Bowen opacity correlation (5.2.2) at sea-level ambient conditions; thesis 0.16 1/cm", Some(0.0), Some(1.0e6), false, |p| p.thermal.opacity_reference_per_m, |p, v| p.thermal.opacity_reference_per_m = v);
    // --- inputs ---
    t.input(
        "wind.north",
        "m/s",
        "Wind velocity relative to the Earth, north component (NED)",
        |i| i.wind_ned_m_s[0],
        |i, v| i.wind_ned_m_s[0] = v,
    );
    t.input(
        "wind.east",
        "m/s",
        "Wind velocity relative to the Earth, east component (NED)",
        |i| i.wind_ned_m_s[1],
        |i, v| i.wind_ned_m_s[1] = v,
    );
    t.input(
        "wind.down",
        "m/s",
        "Wind velocity relative to the Earth, down component (NED)",
        |i| i.wind_ned_m_s[2],
        |i, v| i.wind_ned_m_s[2] = v,
    );
    t.input(
        "control.force_x",
        "N",
        "External control force, body x axis (through the cg)",
        |i| i.control_force_body_n[0],
        |i, v| i.control_force_body_n[0] = v,
    );
    t.input(
        "control.force_y",
        "N",
        "External control force, body y axis (through the cg)",
        |i| i.control_force_body_n[1],
        |i, v| i.control_force_body_n[1] = v,
    );
    t.input(
        "control.force_z",
        "N",
        "External control force, body z axis (through the cg)",
        |i| i.control_force_body_n[2],
        |i, v| i.control_force_body_n[2] = v,
    );
    t.input(
        "control.moment_x",
        "N.m",
        "External control moment about the cg, body x axis",
        |i| i.control_moment_body_nm[0],
        |i, v| i.control_moment_body_nm[0] = v,
    );
    t.input(
        "control.moment_y",
        "N.m",
        "External control moment about the cg, body y axis",
        |i| i.control_moment_body_nm[1],
        |i, v| i.control_moment_body_nm[1] = v,
    );
    t.input(
        "control.moment_z",
        "N.m",
        "External control moment about the cg, body z axis",
        |i| i.control_moment_body_nm[2],
        |i, v| i.control_moment_body_nm[2] = v,
    );
    // --- outputs ---
    t.output(
        "position.altitude",
        "m",
        "Altitude above the reference surface (WGS-84 ellipsoid or sphere)",
        |o| o.altitude_m,
    );
    t.output(
        "position.latitude",
        "rad",
        "Latitude (geodetic on WGS-84, geocentric on the sphere)",
        |o| o.latitude_rad,
    );
    t.output(
        "position.longitude",
        "rad",
        "Longitude, east positive",
        |o| o.longitude_rad,
    );
    t.output(
        "velocity.airspeed",
        "m/s",
        "Speed relative to the air",
        |o| o.airspeed_m_s,
    );
    t.output(
        "velocity.mach",
        "1",
        "Mach number (airspeed over local speed of sound)",
        |o| o.mach,
    );
    t.output(
        "velocity.dynamic_pressure",
        "Pa",
        "Dynamic pressure 0.5 rho V^2 (air-relative)",
        |o| o.dynamic_pressure_pa,
    );
    t.output(
        "velocity.flight_path_angle",
        "rad",
        "Flight-path angle of the Earth-relative velocity above the local horizontal",
        |o| o.flight_path_angle_rad,
    );
    t.output(
        "velocity.heading",
        "rad",
        "Heading of the Earth-relative velocity, clockwise from north",
        |o| o.heading_rad,
    );
    t.output(
        "velocity.north",
        "m/s",
        "Earth-relative velocity, north (NED)",
        |o| o.velocity_ned_m_s[0],
    );
    t.output(
        "velocity.east",
        "m/s",
        "Earth-relative velocity, east (NED)",
        |o| o.velocity_ned_m_s[1],
    );
    t.output(
        "velocity.down",
        "m/s",
        "Earth-relative velocity, down (NED)",
        |o| o.velocity_ned_m_s[2],
    );
    t.output(
        "attitude.phi",
        "rad",
        "Roll Euler angle relative to local NED (3-2-1)",
        |o| o.euler_rad[0],
    );
    t.output(
        "attitude.theta",
        "rad",
        "Pitch Euler angle relative to local NED (3-2-1)",
        |o| o.euler_rad[1],
    );
    t.output(
        "attitude.psi",
        "rad",
        "Yaw Euler angle relative to local NED (3-2-1)",
        |o| o.euler_rad[2],
    );
    t.output(
        "attitude.alpha",
        "rad",
        "Angle of attack atan2(w, u) of the air-relative velocity in body axes",
        |o| o.alpha_rad,
    );
    t.output(
        "attitude.beta",
        "rad",
        "Sideslip asin(v/V) of the air-relative velocity in body axes",
        |o| o.beta_rad,
    );
    t.output(
        "attitude.alpha_total",
        "rad",
        "Total angle of attack between the body axis and the air-relative velocity",
        |o| o.alpha_total_rad,
    );
    t.output(
        "rates.p",
        "rad/s",
        "Body rate about x, relative to inertial space, body axes",
        |o| o.body_rates_rad_s[0],
    );
    t.output(
        "rates.q",
        "rad/s",
        "Body rate about y, relative to inertial space, body axes",
        |o| o.body_rates_rad_s[1],
    );
    t.output(
        "rates.r",
        "rad/s",
        "Body rate about z, relative to inertial space, body axes",
        |o| o.body_rates_rad_s[2],
    );
    t.output(
        "atmosphere.density",
        "kg/m3",
        "Free-stream air density",
        |o| o.density_kg_m3,
    );
    t.output(
        "atmosphere.temperature",
        "K",
        "Free-stream air temperature",
        |o| o.temperature_k,
    );
    t.output(
        "atmosphere.pressure",
        "Pa",
        "Free-stream static pressure",
        |o| o.pressure_pa,
    );
    t.output(
        "atmosphere.speed_of_sound",
        "m/s",
        "Free-stream speed of sound",
        |o| o.speed_of_sound_m_s,
    );
    t.output("aero.force_x", "N", "Aerodynamic force, body x axis", |o| {
        o.aero_force_body_n[0]
    });
    t.output("aero.force_y", "N", "Aerodynamic force, body y axis", |o| {
        o.aero_force_body_n[1]
    });
    t.output("aero.force_z", "N", "Aerodynamic force, body z axis", |o| {
        o.aero_force_body_n[2]
    });
    t.output(
        "aero.moment_x",
        "N.m",
        "Aerodynamic moment about the cg, body x axis",
        |o| o.aero_moment_body_nm[0],
    );
    t.output(
        "aero.moment_y",
        "N.m",
        "Aerodynamic moment about the cg, body y axis",
        |o| o.aero_moment_body_nm[1],
    );
    t.output(
        "aero.moment_z",
        "N.m",
        "Aerodynamic moment about the cg, body z axis",
        |o| o.aero_moment_body_nm[2],
    );
    t.output(
        "aero.ca",
        "1",
        "Axial-force coefficient C_A (positive rearward; reference area pi d^2/4)",
        |o| o.coefficients.ca,
    );
    t.output("aero.cn", "1", "Normal-force coefficient C_N in the plane of the total angle of attack (positive away from the windward side)", |o| o.coefficients.cn);
    t.output("aero.cm", "1", "Pitching-moment coefficient C_m about the cg in the plane of the total angle of attack (positive nose-up, i.e. increasing alpha_total; reference length d)", |o| o.coefficients.cm);
    t.output(
        "aero.cn_alpha",
        "1",
        "Normal-force derivative dC_N/dalpha at the current state, per rad",
        |o| o.coefficients.cn_alpha,
    );
    t.output("aero.cm_alpha", "1", "Pitching-moment derivative dC_m/dalpha about the cg, per rad (positive: statically unstable)", |o| o.coefficients.cm_alpha);
    t.output(
        "aero.cm_q",
        "1",
        "Pitch-damping derivative C_mq, per unit q d/V",
        |o| o.coefficients.cm_q,
    );
    t.output(
        "aero.cm_alphadot",
        "1",
        "Convective time-lag derivative C_m,alphadot, per unit alphadot d/V",
        |o| o.coefficients.cm_alphadot,
    );
    t.output("aero.cm_damping", "1", "Damping sum C_mq + C_m,alphadot, per unit rate d/V (thesis Fig. 12 C_m,thetadot uses rate d/U: same thing for U = V)", |o| o.coefficients.cm_q + o.coefficients.cm_alphadot);
    t.output("aero.cy_p_alpha", "1", "Magnus FORCE coefficient (thesis C_Yp,alpha; McCoy C_Np,alpha): F = qbar S (p d/V) C sin(alpha_total) along v x x_body / |v x x_body|; negative for the classical direction", |o| o.coefficients.magnus_force);
    t.output("aero.cn_p_alpha", "1", "Magnus MOMENT coefficient about the cg (thesis C_Np,alpha; McCoy C_Mp,alpha): M = qbar S d (p d/V) C sin(alpha_total) along the crossflow direction", |o| o.coefficients.magnus_moment);
    t.output(
        "aero.x_cp",
        "m",
        "Centre of pressure of the normal force, behind the nose tip: x_cg - C_m d / C_N",
        |o| o.coefficients.x_cp_m,
    );
    t.output("thermal.q_convective", "W/m2", "Stagnation-point convective heat flux with blowing (Tauber hot wall 5.1.1 x Putz-Bartlett 5.1.3-5.1.6)", |o| o.heating.q_convective_w_m2);
    t.output(
        "thermal.q_convective_unblown",
        "W/m2",
        "Stagnation-point convective heat flux without blowing (Tauber hot wall, 5.1.1)",
        |o| o.heating.q_convective_unblown_w_m2,
    );
    t.output("thermal.q_radiative", "W/m2", "Stagnation-point radiative heat flux absorbed by the wall (Probstein radiation slip 5.2.1 with Park-Bowen opacity)", |o| o.heating.q_radiative_w_m2);
    t.output(
        "thermal.q_radiative_blackbody",
        "W/m2",
        "Black-body limit of the radiative flux, sigma (T_s^4 - T_w^4)",
        |o| o.heating.q_radiative_blackbody_w_m2,
    );
    t.output(
        "thermal.shock_temperature",
        "K",
        "Post-shock (shock-layer) temperature from the enthalpy correlation 5.2.3",
        |o| o.heating.shock_temperature_k,
    );
    t.output(
        "thermal.stagnation_pressure",
        "Pa",
        "Stagnation (pitot) pressure behind the normal shock",
        |o| o.heating.stagnation_pressure_pa,
    );
    t.output(
        "thermal.blowing_parameter",
        "1",
        "Putz-Bartlett mass-addition parameter B (5.1.3)",
        |o| o.heating.blowing_parameter,
    );
    t.output(
        "thermal.goulard",
        "1",
        "Goulard number 2 sigma T_s^4 / (0.5 rho U^3) (thesis 7.2.6.1)",
        |o| o.heating.goulard,
    );
    t.output("thermal.mass_loss_rate", "kg/s", "Ablation mass-loss rate at the tip (convective + radiative); 0 when thermal.ablation is false", |o| if o.ablating { o.heating.mass_loss_rate_kg_s } else { 0.0 });
    t.output(
        "thermal.mass_lost",
        "kg",
        "Mass ablated since the start",
        |o| o.mass_lost_convective_kg + o.mass_lost_radiative_kg,
    );
    t.output(
        "thermal.mass_lost_convective",
        "kg",
        "Mass ablated by convective heating since the start",
        |o| o.mass_lost_convective_kg,
    );
    t.output(
        "thermal.mass_lost_radiative",
        "kg",
        "Mass ablated by radiative heating since the start",
        |o| o.mass_lost_radiative_kg,
    );
    t.output(
        "thermal.nose_radius",
        "m",
        "Current nose radius (grows as the nose recedes shape-preservingly)",
        |o| o.nose_radius_m,
    );
    t.output(
        "thermal.nose_radius_ratio",
        "1",
        "Current nose radius over base radius r_n/r_b",
        |o| o.nose_radius_ratio,
    );
    t.output("thermal.heat_absorbed", "J", "Heat absorbed by the nose since the start (convective + radiative), equal to thermal.mass_lost times thermal.heat_of_ablation", |o| o.heat_absorbed_j[0] + o.heat_absorbed_j[1]);
    t.output(
        "vehicle.current_mass",
        "kg",
        "Current vehicle mass (vehicle.mass less the ablated mass)",
        |o| o.mass_kg,
    );
    t.output("stability.gyroscopic", "1", "Gyroscopic stability factor S_g = P^2/(4M) of linear theory from the current coefficients (equals thesis Eq. 6.1.1); > 1 needed", |o| o.stability.gyroscopic);
    t.output("stability.dynamic", "1", "Dynamic stability factor S_d = 2T/H of linear theory (McCoy; errata of thesis Eq. 6.2.1); both modes damped iff 1/S_g < S_d (2 - S_d)", |o| o.stability.dynamic);
    t.output("stability.dynamic_thesis", "1", "The thesis's printed Eq. 6.2.1 (coefficients converted to its p d/(2V) normalisation), for comparison", |o| o.stability.dynamic_thesis);
    t.output("stability.margin", "1", "S_g - 1/(S_d (2 - S_d)): positive when linear theory predicts both modes damped; -1e12 when no spin can stabilise (S_d outside (0, 2) or H <= 0), +1e12 when every spin does", |o| o.stability.margin);
    t.output(
        "stability.required_spin",
        "rad/s",
        "Spin for S_g = 1 at the current flight condition (0 for a statically stable body)",
        |o| o.stability.required_spin_gyroscopic_rad_s,
    );
    t.output("stability.required_spin_full", "rad/s", "Spin that satisfies the full criterion 1/S_g < S_d (2 - S_d) at the current condition; -1 where none exists", |o| o.stability.required_spin_full_rad_s);
    t.output(
        "stability.fast_frequency",
        "rad/s",
        "Turning rate of the fast (nutation) epicyclic mode",
        |o| o.stability.fast_frequency_rad_s,
    );
    t.output(
        "stability.fast_damping",
        "1/s",
        "Damping exponent of the fast mode (negative: damped)",
        |o| o.stability.fast_damping_1_s,
    );
    t.output(
        "stability.slow_frequency",
        "rad/s",
        "Turning rate of the slow (precession) epicyclic mode",
        |o| o.stability.slow_frequency_rad_s,
    );
    t.output(
        "stability.slow_damping",
        "1/s",
        "Damping exponent of the slow mode (negative: damped)",
        |o| o.stability.slow_damping_1_s,
    );
    t.output(
        "stability.yaw_of_repose",
        "rad",
        "Yaw of repose 2 I_x p g cos(gamma) / (rho S d V^3 C_M,alpha) (McCoy), clamped to +-pi/2",
        |o| o.stability.yaw_of_repose_rad,
    );
    t.status("status.impact", "True once the vehicle has reached the ground (altitude 0); the step that hits it ends there with fmi2Discard", |o| b(o.impact));
    t.status(
        "status.tumbling",
        "True once the total angle of attack has exceeded analysis.tumble_threshold (latched)",
        |o| b(o.tumbling),
    );
    t.vars
}

/// The variable table (built once; immutable).
pub fn table() -> &'static [Variable] {
    static TABLE: OnceLock<Vec<Variable>> = OnceLock::new();
    TABLE.get_or_init(build)
}

/// Index into [`table`] of the variable with this type and value reference.
pub fn lookup(var_type: VarType, vr: u32) -> Option<&'static Variable> {
    static INDEX: OnceLock<[Vec<usize>; 3]> = OnceLock::new();
    let index = INDEX.get_or_init(|| {
        let mut idx: [Vec<usize>; 3] = [Vec::new(), Vec::new(), Vec::new()];
        for (i, v) in table().iter().enumerate() {
            let slot = match v.var_type {
                VarType::Real => 0,
                VarType::Integer => 1,
                VarType::Boolean => 2,
            };
            debug_assert_eq!(idx[slot].len(), v.value_reference as usize);
            idx[slot].push(i);
        }
        idx
    });
    let slot = match var_type {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
    };
    index[slot].get(vr as usize).map(|&i| &table()[i])
}

/// Find a variable by name.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    table().iter().find(|v| v.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_and_value_references_are_unique() {
        let mut names = HashSet::new();
        let mut vrs = HashSet::new();
        for v in table() {
            assert!(names.insert(v.name), "duplicate name {}", v.name);
            assert!(
                vrs.insert((v.var_type, v.value_reference)),
                "duplicate vr {}",
                v.name
            );
            assert!(!v.description.is_empty(), "{} has no description", v.name);
            assert_eq!(lookup(v.var_type, v.value_reference).unwrap().name, v.name);
        }
    }

    #[test]
    fn start_values_lie_in_their_ranges() {
        for v in table() {
            if let Some(s) = v.start() {
                assert!(
                    v.min.is_none_or(|m| s >= m),
                    "{} start {s} below min",
                    v.name
                );
                assert!(
                    v.max.is_none_or(|m| s <= m),
                    "{} start {s} above max",
                    v.name
                );
            }
        }
    }

    #[test]
    fn every_parameter_setter_round_trips() {
        for v in table() {
            if let Access::Param { get, set } = v.access {
                let mut p = Parameters::default();
                let x = if v.var_type == VarType::Real {
                    0.123_456
                } else {
                    1.0
                };
                set(&mut p, x);
                assert_eq!(get(&p), x, "{}", v.name);
            }
        }
    }
}
