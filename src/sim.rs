//! The simulator: parameters → initial state → `step_to(t)`. Knows nothing of FMI.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use std::sync::Arc;

use crate::aero::magnus::{MagnusModel, MagnusOptions, MagnusReferenceTemperature};
use crate::aero::newtonian::{AlphaDotReading, NewtonianOptions};
use crate::aero::surface::{Evaluation, PressureTable, SurfaceGeometry, SurfaceModel};
use crate::aero::{AeroChoice, CoefficientModel, LinearCoefficients, Vacuum};
use crate::dynamics::{
    c_ei, idx, AttitudeFrame, ExternalInputs, Kinematics, RigidBody, StateVector, STATE_DIM,
};
use crate::environment::{AtmosphereModel, EarthModel, Geodetic};
use crate::integrator::{self, Control, IntegrationError, Method, SolverSettings, StepStatistics};
use crate::thermal::{self, ThermalCondition, ThermalError, ThermalOptions, ThermalState};
use crate::vehicle::mass_model::{
    check_cg_inside_body, check_inertia_triangle, layered_mass_properties, LayeredMass,
    MassModelError,
};
use crate::vehicle::{BodyShape, GeometryError, MassProperties};

/// Vehicle description (the `vehicle.*` parameters).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleParameters {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Base diameter d, m (aerodynamic reference length; reference area π d²/4).
    pub diameter_m: f64,
    /// L/d.
    pub length_to_diameter: f64,
    /// r_n/r_b.
    pub nose_radius_ratio: f64,
    /// Cone half-angle, rad.
    pub cone_half_angle_rad: f64,
    /// Centre of gravity, fraction of L behind the nose tip.
    pub cg_to_length: f64,
    /// Use the inertias of a homogeneous body of this shape (about its own centroid).
    pub inertia_from_shape: bool,
    /// Explicit principal inertias (I_x, I_y, I_z), kg·m², used when `inertia_from_shape` is false.
    pub inertia_kg_m2: [f64; 3],
    /// Build mass, cg and inertias from the layered model `mass_model` instead (overrides
    /// `mass_kg`, `cg_to_length`, `inertia_from_shape` and `inertia_kg_m2`).
    pub layered_mass: bool,
    /// Layered mass model: shell, core and fill (used when `layered_mass`).
    pub mass_model: LayeredMass,
}

/// The mass properties a run uses: mass, centre of gravity and principal inertias about it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EffectiveMass {
    pub mass_kg: f64,
    /// Centre of gravity, m behind the nose tip.
    pub cg_from_nose_m: f64,
    /// (I_x, I_y, I_z), kg·m².
    pub inertia_kg_m2: [f64; 3],
}

/// Initial conditions (the `initial.*` parameters).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InitialConditions {
    /// Altitude above the reference surface (ellipsoid or sphere), m.
    pub altitude_m: f64,
    /// Geodetic (WGS-84) or geocentric (sphere) latitude, rad.
    pub latitude_rad: f64,
    pub longitude_rad: f64,
    /// Earth-relative speed, m/s.
    pub speed_m_s: f64,
    /// Flight-path angle of the Earth-relative velocity above the local horizontal, rad.
    pub flight_path_angle_rad: f64,
    /// Heading of the Earth-relative velocity, clockwise from north, rad.
    pub heading_rad: f64,
    /// Angle of attack α = atan(w/u) of the Earth-relative velocity in body axes, rad.
    pub angle_of_attack_rad: f64,
    /// Sideslip β = asin(v/V), rad.
    pub sideslip_rad: f64,
    /// Body rates relative to inertial space in body axes (p, q, r), rad/s.
    pub body_rates_rad_s: [f64; 3],
    /// Derive the attitude from velocity, α, β and the bank angle `euler_rad[0]`.
    pub attitude_from_velocity: bool,
    /// Euler angles (φ, θ, ψ) of the body relative to local NED (3-2-1), rad.
    pub euler_rad: [f64; 3],
}

/// Environment options.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EnvironmentParameters {
    /// 1 US76, 2 exponential (A.13), 3 constant sea-level air.
    pub atmosphere: i32,
    /// 1 WGS-84 + J2 rotating, 2 spherical rotating (thesis), 3 spherical fixed.
    pub earth: i32,
    pub gravity: bool,
    /// Sea-level density of the exponential model, kg/m³.
    pub exponential_sea_level_density_kg_m3: f64,
    /// Scale height of the exponential model, m.
    pub exponential_scale_height_m: f64,
}

/// Aerodynamic options.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AeroParameters {
    /// 0 none, 1 coefficients, 2 embedded Newtonian, 3 modified Newtonian.
    pub model: i32,
    pub coefficients: LinearCoefficients,
    /// 1 table (default), 2 direct surface integration (models 2 and 3).
    pub evaluation: i32,
    /// 1 convective time lag carries 1/g* (errata, default), 2 as printed (× g*), App. B.2c/d.
    pub alphadot_reading: i32,
    /// 1 Magnus loading integrated along the body about the cg (default), 2 the thesis's printed
    /// closed forms 4.2.1.7–8 (with the wrong-sign transfer term).
    pub magnus_model: i32,
    /// 1 Eckert reference temperature with the boundary-layer edge Mach number (default),
    /// 2 with the free-stream Mach number (thesis 4.2.1.4 as printed).
    pub magnus_reference_temperature: i32,
    /// Side-wall temperature of the Magnus boundary layer, K.
    pub magnus_wall_temperature_k: f64,
    /// Ablation side force as a fraction of the normal force (thesis 3.2.2.3), default 0.
    pub ablation_side_force_ratio: f64,
}

/// Solver options.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverParameters {
    /// 1 Dormand–Prince 5(4), 2 RK4.
    pub method: i32,
    pub relative_tolerance: f64,
    /// Maximum step (DP5) or fixed step (RK4), s.
    pub max_step_s: f64,
}

/// All parameters of a run. Plain data; the defaults are the thesis's Ram Accelerator case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    pub vehicle: VehicleParameters,
    pub initial: InitialConditions,
    pub environment: EnvironmentParameters,
    pub aero: AeroParameters,
    pub solver: SolverParameters,
    /// status.tumbling latches once α_t exceeds this, rad.
    pub tumble_threshold_rad: f64,
    /// Heating and ablation (thesis Ch. 5).
    pub thermal: ThermalOptions,
    /// Point-mass (3-DOF) mode, see [`RigidBody::point_mass`].
    pub point_mass: bool,
}

impl Default for Parameters {
    fn default() -> Self {
        let deg = std::f64::consts::PI / 180.0;
        Self {
            vehicle: VehicleParameters {
                mass_kg: 2000.0,
                diameter_m: 0.65,
                length_to_diameter: 10.0,
                nose_radius_ratio: 0.13,
                cone_half_angle_rad: 10.0 * deg,
                cg_to_length: 0.7,
                inertia_from_shape: true,
                inertia_kg_m2: DEFAULT_INERTIA_KG_M2,
                layered_mass: false,
                mass_model: DEFAULT_LAYERED_MASS,
            },
            initial: InitialConditions {
                altitude_m: 0.0,
                latitude_rad: 0.0,
                longitude_rad: 0.0,
                speed_m_s: 10_000.0,
                flight_path_angle_rad: 20.0 * deg,
                heading_rad: 90.0 * deg,
                angle_of_attack_rad: 1.0 * deg,
                sideslip_rad: 0.0,
                body_rates_rad_s: [17_000.0, 0.0, 0.0],
                attitude_from_velocity: true,
                euler_rad: [0.0; 3],
            },
            environment: EnvironmentParameters {
                atmosphere: 1,
                earth: 1,
                gravity: true,
                exponential_sea_level_density_kg_m3: 1.225,
                exponential_scale_height_m: 7160.0,
            },
            aero: AeroParameters {
                model: 2,
                coefficients: DEFAULT_COEFFICIENTS,
                evaluation: 1,
                alphadot_reading: 1,
                magnus_model: 1,
                magnus_reference_temperature: 1,
                magnus_wall_temperature_k: 4000.0,
                ablation_side_force_ratio: 0.0,
            },
            solver: SolverParameters {
                method: 1,
                relative_tolerance: 1e-9,
                max_step_s: 0.01,
            },
            tumble_threshold_rad: 90.0 * deg,
            thermal: ThermalOptions::default(),
            point_mass: false,
        }
    }
}

/// Inertias of the default vehicle as a homogeneous body (I_x, I_y = I_z about its centroid),
/// kg·m²; the start values of `vehicle.inertia_*`. A unit test checks them against
/// [`BodyShape::homogeneous_mass_properties`].
pub const DEFAULT_INERTIA_KG_M2: [f64; 3] = [100.9, 5231.0, 5231.0];

/// Example layered body for `vehicle.layered_mass`: a 10 mm steel shell (7850 kg/m³) around a
/// tungsten-alloy core (17 500 kg/m³, radius 0.15 m) from 1.0 m to 2.5 m behind the tip, the rest
/// filled at 1500 kg/m³ (a dense payload forward moves the cg ahead of the homogeneous centroid,
/// the thesis's recommended direction for static stability).
pub const DEFAULT_LAYERED_MASS: LayeredMass = LayeredMass {
    shell_thickness_m: 0.01,
    shell_density_kg_m3: 7850.0,
    core_density_kg_m3: 17_500.0,
    core_start_m: 1.0,
    core_length_m: 1.5,
    core_radius_m: 0.15,
    fill_density_kg_m3: 1500.0,
};

/// Default linear coefficients of the thesis vehicle (aero.model = 1), from the modified-Newtonian
/// closed forms of a 10° sphere-cone with r_n/r_b = 0.13 (validation-references §4: C_Nα = 1.769)
/// and the thesis's C_A ≈ 0.17 (Ch. 7.1.1); C_Mα from the cone's centre of pressure
/// (≈ 1.6 d behind the tip) and the cg at 7 d; pitch damping −45 (thesis Fig. 12, read as
/// C_Mq + C_Mα̇ with d/V rates). The Magnus and roll-damping terms are left at zero here: the
/// Embedded Newtonian model (next issue) computes them.
pub const DEFAULT_COEFFICIENTS: LinearCoefficients = LinearCoefficients {
    cd0: 0.17,
    cd_alpha2: 0.0,
    cl_alpha: 1.60,
    cm_alpha: 9.5,
    cm_damping: -45.0,
    cn_p_alpha: 0.0,
    cm_p_alpha: 0.0,
    cl_p: 0.0,
};

/// A parameter value that is out of range or inconsistent with another.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParameterError {
    #[error("{name} = {value}: out of range; allowed {range}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        range: &'static str,
    },
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error(transparent)]
    Thermal(#[from] ThermalError),
    #[error(transparent)]
    MassModel(#[from] MassModelError),
}

/// Failures during a step.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimError {
    #[error(transparent)]
    Integration(#[from] IntegrationError),
    #[error("requested end time {requested_s} s is before the current time {current_s} s")]
    Backwards { requested_s: f64, current_s: f64 },
    #[error("the simulation has terminated (ground impact at t = {time_s} s); reset to run again")]
    Terminated { time_s: f64 },
}

/// How a step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// Reached the requested time.
    Completed,
    /// Stopped early at ground impact, at `time_s`.
    Impact { time_s: f64 },
}

/// The integrated state and the solver memory: everything that changes during a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunState {
    pub time_s: f64,
    pub y: [f64; STATE_DIM],
    /// Step size proposed by the last adaptive step (0: none yet), s.
    pub h_next_s: f64,
    pub impact: bool,
    pub tumbling: bool,
    pub stats: StepStatistics,
}

/// Outputs at the current time (units in the names).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    pub time_s: f64,
    pub altitude_m: f64,
    pub latitude_rad: f64,
    pub longitude_rad: f64,
    pub airspeed_m_s: f64,
    pub mach: f64,
    pub dynamic_pressure_pa: f64,
    pub flight_path_angle_rad: f64,
    pub heading_rad: f64,
    /// Earth-relative velocity, NED, m/s.
    pub velocity_ned_m_s: [f64; 3],
    /// Euler angles (φ, θ, ψ) relative to local NED, rad.
    pub euler_rad: [f64; 3],
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub alpha_total_rad: f64,
    /// Body rates relative to inertial space in body axes, rad/s.
    pub body_rates_rad_s: [f64; 3],
    pub density_kg_m3: f64,
    pub temperature_k: f64,
    pub pressure_pa: f64,
    pub speed_of_sound_m_s: f64,
    /// Aerodynamic force in body axes, N.
    pub aero_force_body_n: [f64; 3],
    /// Aerodynamic moment about the cg in body axes, N·m.
    pub aero_moment_body_nm: [f64; 3],
    /// Aerodynamic coefficients at this state.
    pub coefficients: crate::aero::AeroCoefficients,
    /// Stagnation-region heating at this state (zero for a sharp nose).
    pub heating: ThermalState,
    /// Current nose radius, m.
    pub nose_radius_m: f64,
    /// Nose radius over base radius.
    pub nose_radius_ratio: f64,
    /// Mass ablated so far by convective / radiative heating, kg.
    pub mass_lost_convective_kg: f64,
    pub mass_lost_radiative_kg: f64,
    /// Heat absorbed by the nose so far (convective, radiative), J.
    pub heat_absorbed_j: [f64; 2],
    /// Current mass, kg.
    pub mass_kg: f64,
    /// Whether the nose ablates in this run.
    pub ablating: bool,
    /// Linear-theory stability factors and modal rates from the current coefficients.
    pub stability: crate::analysis::Stability,
    pub impact: bool,
    pub tumbling: bool,
}

/// The simulator.
#[derive(Debug, Clone)]
pub struct Simulator {
    params: Parameters,
    body: RigidBody,
    settings: SolverSettings,
    atol_scale: StateVector,
    mass: MassProperties,
    state: RunState,
    tumble_threshold_rad: f64,
    /// Centre of gravity in use, m behind the nose tip.
    cg_from_nose_m: f64,
}

fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), ParameterError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ParameterError::OutOfRange { name, value, range })
    }
}

impl Parameters {
    /// Validate every parameter; the first failure is returned with the variable name, value and
    /// allowed range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let v = &self.vehicle;
        check("vehicle.mass", v.mass_kg, v.mass_kg > 0.0, "(0, inf) kg")?;
        check(
            "vehicle.diameter",
            v.diameter_m,
            v.diameter_m > 0.0,
            "(0, inf) m",
        )?;
        check(
            "vehicle.length_to_diameter",
            v.length_to_diameter,
            v.length_to_diameter > 0.0,
            "(0, inf)",
        )?;
        check(
            "vehicle.nose_radius_ratio",
            v.nose_radius_ratio,
            (0.0..1.0).contains(&v.nose_radius_ratio),
            "[0, 1)",
        )?;
        check(
            "vehicle.cone_half_angle",
            v.cone_half_angle_rad,
            v.cone_half_angle_rad > 0.0 && v.cone_half_angle_rad < 0.5 * std::f64::consts::PI,
            "(0, pi/2) rad",
        )?;
        check(
            "vehicle.cg_to_length",
            v.cg_to_length,
            v.cg_to_length > 0.0 && v.cg_to_length < 1.0,
            "(0, 1) (fraction of the length behind the nose tip)",
        )?;
        if !v.inertia_from_shape {
            let [ix, iy, iz] = v.inertia_kg_m2;
            check("vehicle.inertia_x", ix, ix > 0.0, "(0, inf) kg m2")?;
            check("vehicle.inertia_y", iy, iy > 0.0, "(0, inf) kg m2")?;
            check("vehicle.inertia_z", iz, iz > 0.0, "(0, inf) kg m2")?;
        }
        BodyShape::sphere_cone_cylinder(
            v.diameter_m,
            v.length_to_diameter,
            v.nose_radius_ratio,
            v.cone_half_angle_rad,
        )?;
        let i = &self.initial;
        check(
            "initial.altitude",
            i.altitude_m,
            (0.0..=2.0e6).contains(&i.altitude_m),
            "[0, 2e6] m",
        )?;
        check(
            "initial.latitude",
            i.latitude_rad,
            i.latitude_rad.abs() <= 0.5 * std::f64::consts::PI,
            "[-pi/2, pi/2] rad",
        )?;
        check(
            "initial.longitude",
            i.longitude_rad,
            i.longitude_rad.abs() <= 2.0 * std::f64::consts::PI,
            "[-2 pi, 2 pi] rad",
        )?;
        check(
            "initial.speed",
            i.speed_m_s,
            (0.0..=3.0e4).contains(&i.speed_m_s),
            "[0, 3e4] m/s",
        )?;
        check(
            "initial.flight_path_angle",
            i.flight_path_angle_rad,
            i.flight_path_angle_rad.abs() <= 0.5 * std::f64::consts::PI,
            "[-pi/2, pi/2] rad",
        )?;
        check(
            "initial.heading",
            i.heading_rad,
            i.heading_rad.abs() <= 2.0 * std::f64::consts::PI,
            "[-2 pi, 2 pi] rad",
        )?;
        check(
            "initial.angle_of_attack",
            i.angle_of_attack_rad,
            i.angle_of_attack_rad.abs() <= std::f64::consts::PI,
            "[-pi, pi] rad",
        )?;
        check(
            "initial.sideslip",
            i.sideslip_rad,
            i.sideslip_rad.abs() <= 0.5 * std::f64::consts::PI,
            "[-pi/2, pi/2] rad",
        )?;
        for (name, w) in [
            ("initial.roll_rate", i.body_rates_rad_s[0]),
            ("initial.pitch_rate", i.body_rates_rad_s[1]),
            ("initial.yaw_rate", i.body_rates_rad_s[2]),
        ] {
            check(name, w, w.abs() <= 1.0e5, "[-1e5, 1e5] rad/s")?;
        }
        for (name, a) in [
            ("initial.phi", i.euler_rad[0]),
            ("initial.theta", i.euler_rad[1]),
            ("initial.psi", i.euler_rad[2]),
        ] {
            check(
                name,
                a,
                a.abs() <= 2.0 * std::f64::consts::PI,
                "[-2 pi, 2 pi] rad",
            )?;
        }
        let e = &self.environment;
        check(
            "environment.atmosphere",
            e.atmosphere as f64,
            (1..=3).contains(&e.atmosphere),
            "{1 US76, 2 exponential, 3 constant sea-level air}",
        )?;
        check(
            "environment.earth",
            e.earth as f64,
            (1..=3).contains(&e.earth),
            "{1 WGS-84 + J2 rotating, 2 spherical rotating, 3 spherical non-rotating}",
        )?;
        check(
            "environment.exponential.sea_level_density",
            e.exponential_sea_level_density_kg_m3,
            e.exponential_sea_level_density_kg_m3 >= 0.0,
            "[0, inf) kg/m3",
        )?;
        check(
            "environment.exponential.scale_height",
            e.exponential_scale_height_m,
            e.exponential_scale_height_m > 0.0,
            "(0, inf) m",
        )?;
        thermal::validate(&self.thermal)?;
        self.validate_tunable()
    }

    /// Validate the parameters that may change at a communication point.
    pub fn validate_tunable(&self) -> Result<(), ParameterError> {
        let a = &self.aero;
        check(
            "aero.model",
            a.model as f64,
            (0..=3).contains(&a.model),
            "{0 none, 1 coefficients, 2 embedded Newtonian, 3 modified Newtonian}",
        )?;
        check(
            "aero.evaluation",
            a.evaluation as f64,
            (1..=2).contains(&a.evaluation),
            "{1 table, 2 direct}",
        )?;
        check(
            "aero.alphadot_reading",
            a.alphadot_reading as f64,
            (1..=2).contains(&a.alphadot_reading),
            "{1 convective lag 1/g* (errata), 2 as printed (x g*)}",
        )?;
        check(
            "aero.magnus.model",
            a.magnus_model as f64,
            (1..=2).contains(&a.magnus_model),
            "{1 integrated loading, 2 thesis closed form}",
        )?;
        check(
            "aero.magnus.reference_temperature",
            a.magnus_reference_temperature as f64,
            (1..=2).contains(&a.magnus_reference_temperature),
            "{1 edge Mach number, 2 free-stream Mach number}",
        )?;
        check(
            "aero.magnus.wall_temperature",
            a.magnus_wall_temperature_k,
            a.magnus_wall_temperature_k > 0.0 && a.magnus_wall_temperature_k <= 2.0e4,
            "(0, 2e4] K",
        )?;
        check(
            "aero.ablation_side_force_ratio",
            a.ablation_side_force_ratio,
            (0.0..=1.0).contains(&a.ablation_side_force_ratio),
            "[0, 1]",
        )?;
        let c = &a.coefficients;
        for (name, x) in [
            ("aero.coeff.cd0", c.cd0),
            ("aero.coeff.cd_alpha2", c.cd_alpha2),
            ("aero.coeff.cl_alpha", c.cl_alpha),
            ("aero.coeff.cm_alpha", c.cm_alpha),
            ("aero.coeff.cm_damping", c.cm_damping),
            ("aero.coeff.cn_p_alpha", c.cn_p_alpha),
            ("aero.coeff.cm_p_alpha", c.cm_p_alpha),
            ("aero.coeff.cl_p", c.cl_p),
        ] {
            check(name, x, x.abs() <= 1.0e4, "[-1e4, 1e4]")?;
        }
        let s = &self.solver;
        check(
            "solver.method",
            s.method as f64,
            (1..=2).contains(&s.method),
            "{1 Dormand-Prince 5(4), 2 RK4}",
        )?;
        check(
            "solver.relative_tolerance",
            s.relative_tolerance,
            (1e-14..=1e-2).contains(&s.relative_tolerance),
            "[1e-14, 1e-2]",
        )?;
        check(
            "solver.max_step",
            s.max_step_s,
            s.max_step_s > 0.0 && s.max_step_s <= 1.0e3,
            "(0, 1000] s",
        )?;
        check(
            "analysis.tumble_threshold",
            self.tumble_threshold_rad,
            self.tumble_threshold_rad > 0.0 && self.tumble_threshold_rad <= std::f64::consts::PI,
            "(0, pi] rad",
        )
    }

    fn earth_model(&self) -> EarthModel {
        match self.environment.earth {
            1 => EarthModel::wgs84_j2(),
            2 => EarthModel::spherical_rotating(),
            _ => EarthModel::spherical_fixed(),
        }
    }

    fn atmosphere_model(&self) -> AtmosphereModel {
        match self.environment.atmosphere {
            1 => AtmosphereModel::Us1976,
            2 => AtmosphereModel::Exponential {
                sea_level_density_kg_m3: self.environment.exponential_sea_level_density_kg_m3,
                scale_height_m: self.environment.exponential_scale_height_m,
            },
            _ => AtmosphereModel::ConstantSeaLevel,
        }
    }

    /// The aerodynamic model; `cache` is a pressure table to reuse when it matches.
    fn aero_model(&self, cg_from_nose_m: f64, cache: Option<&Arc<PressureTable>>) -> AeroChoice {
        let v = &self.vehicle;
        let a = &self.aero;
        match a.model {
            0 => AeroChoice::None(Vacuum),
            1 => AeroChoice::Coefficients(CoefficientModel {
                coefficients: a.coefficients,
                reference_length_m: v.diameter_m,
                cg_from_nose_m,
            }),
            _ => {
                let rn = 0.5 * v.nose_radius_ratio * v.diameter_m;
                let ablating = self.thermal.ablation && rn > 0.0;
                let geometry = SurfaceGeometry {
                    diameter_m: v.diameter_m,
                    length_m: v.length_to_diameter * v.diameter_m,
                    nose_radius_m: rn,
                    cone_half_angle_rad: v.cone_half_angle_rad,
                    cg_from_nose_m,
                    max_nose_radius_m: if ablating {
                        (1.5 * rn).min(0.999 * 0.5 * v.diameter_m)
                    } else {
                        rn
                    },
                };
                let mut options = if a.model == 3 {
                    NewtonianOptions::modified_newtonian()
                } else {
                    NewtonianOptions::default()
                };
                options.alpha_dot = if a.alphadot_reading == 2 {
                    AlphaDotReading::PrintedTimesGStar
                } else {
                    AlphaDotReading::ConvectiveLag
                };
                let magnus = MagnusOptions {
                    model: if a.magnus_model == 2 {
                        MagnusModel::ThesisClosedForm
                    } else {
                        MagnusModel::Integrated
                    },
                    reference_temperature: if a.magnus_reference_temperature == 2 {
                        MagnusReferenceTemperature::FreeStream
                    } else {
                        MagnusReferenceTemperature::Edge
                    },
                    wall_temperature_k: a.magnus_wall_temperature_k,
                    ablation_side_force_ratio: a.ablation_side_force_ratio,
                    ..MagnusOptions::default()
                };
                let evaluation = if a.evaluation == 2 {
                    Evaluation::Direct
                } else {
                    Evaluation::Table
                };
                AeroChoice::Surface(Box::new(SurfaceModel::new(
                    geometry, options, magnus, evaluation, cache,
                )))
            }
        }
    }

    fn solver_settings(&self) -> SolverSettings {
        SolverSettings {
            method: if self.solver.method == 2 {
                Method::Rk4
            } else {
                Method::DormandPrince54
            },
            relative_tolerance: self.solver.relative_tolerance,
            max_step_s: self.solver.max_step_s,
        }
    }

    /// The body shape described by the `vehicle.*` parameters.
    pub fn body_shape(&self) -> Result<BodyShape, ParameterError> {
        let v = &self.vehicle;
        Ok(BodyShape::sphere_cone_cylinder(
            v.diameter_m,
            v.length_to_diameter,
            v.nose_radius_ratio,
            v.cone_half_angle_rad,
        )?)
    }

    /// Mass, cg and inertias in use: the layered model, or the given mass and cg with the
    /// homogeneous-body or explicit inertias. Checks the triangle inequality and that the cg lies
    /// inside the body.
    pub fn effective_mass(&self) -> Result<EffectiveMass, ParameterError> {
        let v = &self.vehicle;
        let shape = self.body_shape()?;
        let m = if v.layered_mass {
            let lm = layered_mass_properties(&shape, &v.mass_model)?;
            EffectiveMass {
                mass_kg: lm.mass_kg,
                cg_from_nose_m: lm.cg_from_nose_m,
                inertia_kg_m2: [lm.inertia_x_kg_m2, lm.inertia_y_kg_m2, lm.inertia_y_kg_m2],
            }
        } else {
            let mp = self.mass_properties()?;
            EffectiveMass {
                mass_kg: v.mass_kg,
                cg_from_nose_m: v.cg_to_length * shape.length_m,
                inertia_kg_m2: [mp.inertia_x_kg_m2, mp.inertia_y_kg_m2, mp.inertia_z_kg_m2],
            }
        };
        check_cg_inside_body(&shape, m.cg_from_nose_m)?;
        let [ix, iy, iz] = m.inertia_kg_m2;
        check_inertia_triangle(ix, iy, iz)?;
        Ok(m)
    }

    /// Mass properties of the shape: homogeneous-body values, or the explicit inertias.
    pub fn mass_properties(&self) -> Result<MassProperties, ParameterError> {
        let v = &self.vehicle;
        let shape = BodyShape::sphere_cone_cylinder(
            v.diameter_m,
            v.length_to_diameter,
            v.nose_radius_ratio,
            v.cone_half_angle_rad,
        )?;
        let mut mp = shape.homogeneous_mass_properties(v.mass_kg);
        if !v.inertia_from_shape {
            mp.inertia_x_kg_m2 = v.inertia_kg_m2[0];
            mp.inertia_y_kg_m2 = v.inertia_kg_m2[1];
            mp.inertia_z_kg_m2 = v.inertia_kg_m2[2];
        }
        Ok(mp)
    }
}

/// Direction cosine matrix NED → body for 3-2-1 Euler angles (thesis A.14, L_BV).
pub fn dcm_body_from_ned(phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    Matrix3::new(
        ct * cp,
        ct * sp,
        -st,
        sf * st * cp - cf * sp,
        sf * st * sp + cf * cp,
        sf * ct,
        cf * st * cp + sf * sp,
        cf * st * sp - sf * cp,
        cf * ct,
    )
}

/// 3-2-1 Euler angles (φ, θ, ψ) of a NED → body matrix.
pub fn euler_from_dcm(c_bn: &Matrix3<f64>) -> [f64; 3] {
    let theta = (-c_bn[(0, 2)]).clamp(-1.0, 1.0).asin();
    let phi = c_bn[(1, 2)].atan2(c_bn[(2, 2)]);
    let psi = c_bn[(0, 1)].atan2(c_bn[(0, 0)]);
    [phi, theta, psi]
}

/// Body-from-wind axes for angle of attack α and sideslip β (velocity along wind x).
fn dcm_body_from_wind(alpha: f64, beta: f64) -> Matrix3<f64> {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    Matrix3::new(ca * cb, -ca * sb, -sa, sb, cb, 0.0, sa * cb, -sa * sb, ca)
}

impl Simulator {
    /// Build a simulator at t = `start_time_s` from validated parameters.
    pub fn new(params: Parameters, start_time_s: f64) -> Result<Self, ParameterError> {
        Self::build(params, start_time_s, None)
    }

    fn build(
        params: Parameters,
        start_time_s: f64,
        table: Option<&Arc<PressureTable>>,
    ) -> Result<Self, ParameterError> {
        params.validate()?;
        let mut mass = params.mass_properties()?;
        let eff = params.effective_mass()?;
        mass.mass_kg = eff.mass_kg;
        mass.inertia_x_kg_m2 = eff.inertia_kg_m2[0];
        mass.inertia_y_kg_m2 = eff.inertia_kg_m2[1];
        mass.inertia_z_kg_m2 = eff.inertia_kg_m2[2];
        let inertia = Vector3::from(eff.inertia_kg_m2);
        let axisymmetric = (inertia.y - inertia.z).abs() <= 1e-12 * inertia.y.max(inertia.z);
        let earth = params.earth_model();
        let body = RigidBody {
            mass_kg: eff.mass_kg,
            inertia_kg_m2: inertia,
            frame: if axisymmetric {
                AttitudeFrame::NonRolling
            } else {
                AttitudeFrame::Body
            },
            earth,
            gravity: params.environment.gravity,
            atmosphere: params.atmosphere_model(),
            aero: params.aero_model(eff.cg_from_nose_m, table),
            inputs: ExternalInputs::default(),
            thermal: params.thermal,
            ablating: params.thermal.ablation && params.vehicle.nose_radius_ratio > 0.0,
            cone_half_angle_rad: params.vehicle.cone_half_angle_rad,
            diameter_m: params.vehicle.diameter_m,
            point_mass: params.point_mass,
        };
        let y0 = initial_state(&params, &earth, start_time_s);
        // A wall hotter than the post-shock gas is non-physical: checked at a hypersonic launch
        // (Mach >= 5, where the heating model is meant to apply).
        {
            let k = body.kinematics(start_time_s, &y0);
            let speed = k.v_air_f_m_s.norm();
            if params.vehicle.nose_radius_ratio > 0.0
                && k.air.density_kg_m3 > 0.0
                && speed >= 5.0 * k.air.speed_of_sound_m_s
            {
                thermal::check_condition(
                    &ThermalCondition {
                        speed_m_s: speed,
                        density_kg_m3: k.air.density_kg_m3,
                        pressure_pa: k.air.pressure_pa,
                        temperature_k: k.air.temperature_k,
                        nose_radius_m: y0[idx::NOSE_RADIUS],
                        cone_half_angle_rad: params.vehicle.cone_half_angle_rad,
                    },
                    &params.thermal,
                )?;
            }
        }
        let mut atol_scale = StateVector::from_element(1.0);
        // Absolute scales: 1 m, 1 m/s, 1 (quaternion), 1 rad/s, 1 rad; 1 mm of nose radius,
        // 1 g of ablated mass, 1 J of absorbed heat.
        atol_scale[idx::NOSE_RADIUS] = 1e-3;
        atol_scale[idx::MASS_LOST_CONVECTIVE] = 1e-3;
        atol_scale[idx::MASS_LOST_RADIATIVE] = 1e-3;
        let settings = params.solver_settings();
        let tumble = params.tumble_threshold_rad;
        let mut sim = Self {
            params,
            body,
            settings,
            atol_scale,
            mass,
            state: RunState {
                time_s: start_time_s,
                y: y0.into(),
                h_next_s: 0.0,
                impact: false,
                tumbling: false,
                stats: StepStatistics::default(),
            },
            tumble_threshold_rad: tumble,
            cg_from_nose_m: eff.cg_from_nose_m,
        };
        sim.state.tumbling = sim.outputs().alpha_total_rad > tumble;
        Ok(sim)
    }

    /// Like [`Simulator::new`], reusing the expensive derived data (the aerodynamic table) of
    /// `cache` when the parameters it depends on are unchanged.
    pub fn new_reusing(
        params: Parameters,
        start_time_s: f64,
        cache: Option<&Simulator>,
    ) -> Result<Self, ParameterError> {
        Self::build(params, start_time_s, cache.and_then(|c| c.pressure_table()))
    }

    /// The pressure table in use, if any.
    pub fn pressure_table(&self) -> Option<&Arc<PressureTable>> {
        match &self.body.aero {
            AeroChoice::Surface(m) => m.table.as_ref(),
            _ => None,
        }
    }

    pub fn parameters(&self) -> &Parameters {
        &self.params
    }

    pub fn mass_properties(&self) -> &MassProperties {
        &self.mass
    }

    pub fn rigid_body(&self) -> &RigidBody {
        &self.body
    }

    pub fn state(&self) -> &RunState {
        &self.state
    }

    /// Replace the run state (FMU state restore). The parameters must be those the state was made with.
    pub fn set_state(&mut self, state: RunState) {
        self.state = state;
    }

    pub fn time_s(&self) -> f64 {
        self.state.time_s
    }

    /// Change the tunable parameters (aero coefficients and model, solver settings, tumble
    /// threshold) at a communication point. The fixed parameters of `params` are ignored.
    pub fn set_tunable(&mut self, params: &Parameters) -> Result<(), ParameterError> {
        params.validate_tunable()?;
        let aero_changed = self.params.aero != params.aero;
        self.params.aero = params.aero;
        self.params.solver = params.solver;
        self.params.tumble_threshold_rad = params.tumble_threshold_rad;
        if aero_changed {
            let table = self.pressure_table().cloned();
            self.body.aero = self.params.aero_model(self.cg_from_nose_m, table.as_ref());
        }
        self.settings = self.params.solver_settings();
        self.tumble_threshold_rad = params.tumble_threshold_rad;
        self.state.h_next_s = self.state.h_next_s.min(self.settings.max_step_s);
        Ok(())
    }

    /// Set the inputs held over the following steps.
    pub fn set_inputs(&mut self, inputs: ExternalInputs) {
        self.body.inputs = inputs;
    }

    pub fn inputs(&self) -> &ExternalInputs {
        &self.body.inputs
    }

    /// Integrate to exactly `t_end_s`, or to ground impact before it.
    pub fn step_to(&mut self, t_end_s: f64) -> Result<StepOutcome, SimError> {
        if self.state.impact {
            return Err(SimError::Terminated {
                time_s: self.state.time_s,
            });
        }
        let t0 = self.state.time_s;
        if t_end_s < t0 {
            return Err(SimError::Backwards {
                requested_s: t_end_s,
                current_s: t0,
            });
        }
        if t_end_s == t0 {
            return Ok(StepOutcome::Completed);
        }
        let y0 = StateVector::from(self.state.y);
        let body = &self.body;
        let settings = self.settings;
        let mut impact: Option<(f64, StateVector)> = None;
        let mut tumbling = self.state.tumbling;
        let tumble = self.tumble_threshold_rad;
        let mut h_next = self.state.h_next_s;
        let mut stats = self.state.stats;
        let (t, y) = integrator::integrate(
            body,
            &settings,
            &self.atol_scale,
            t0,
            y0,
            t_end_s,
            &mut h_next,
            &mut stats,
            |step| {
                let alt1 = body.kinematics(step.t1, step.y1).geodetic.altitude_m;
                if alt1 < 0.0 {
                    impact = Some(locate_impact(
                        body, &settings, step.t0, step.y0, step.t1, step.y1,
                    ));
                    return Control::Stop;
                }
                if !tumbling
                    && !body.point_mass
                    && alpha_total(&body.kinematics(step.t1, step.y1)) > tumble
                {
                    tumbling = true;
                }
                Control::Continue
            },
        )?;
        self.state.h_next_s = h_next;
        self.state.stats = stats;
        self.state.tumbling = tumbling;
        if let Some((ti, yi)) = impact {
            self.state.time_s = ti;
            self.state.y = yi.into();
            self.state.impact = true;
            return Ok(StepOutcome::Impact { time_s: ti });
        }
        self.state.time_s = t;
        self.state.y = y.into();
        Ok(StepOutcome::Completed)
    }

    /// Outputs at the current state.
    pub fn outputs(&self) -> Outputs {
        let y = StateVector::from(self.state.y);
        let t = self.state.time_s;
        let k = self.body.kinematics(t, &y);
        let loads = self.body.aero_loads(&k, &y);
        compute_outputs(&self.body, t, &y, &k, &loads, &self.state)
    }
}

fn alpha_total(k: &Kinematics) -> f64 {
    let v = k.v_air_f_m_s;
    let n = v.norm();
    if n > 0.0 {
        (v.x / n).clamp(-1.0, 1.0).acos()
    } else {
        0.0
    }
}

/// Ground impact inside the accepted step (t0, y0) → (t1, y1): altitude(t0) ≥ 0 > altitude(t1).
/// Located by the Illinois (modified regula falsi) method on the altitude of a single step of the
/// same method from y0, to 1e-9 s or 1e-6 m.
fn locate_impact(
    body: &RigidBody,
    settings: &SolverSettings,
    t0: f64,
    y0: &StateVector,
    t1: f64,
    y1: &StateVector,
) -> (f64, StateVector) {
    use crate::integrator::OdeSystem;
    let k1 = body.derivative(t0, y0);
    let advance = |h: f64| -> StateVector {
        match settings.method {
            Method::Rk4 => integrator::rk4_step(body, t0, y0, h),
            Method::DormandPrince54 => integrator::dopri_step(body, t0, y0, &k1, h).0,
        }
    };
    let alt = |y: &StateVector, t: f64| body.kinematics(t, y).geodetic.altitude_m;
    let (mut a, mut fa) = (0.0, alt(y0, t0));
    let (mut b, mut fb) = (t1 - t0, alt(y1, t1));
    let mut yb = *y1;
    if fa <= 0.0 {
        return (t0, *y0);
    }
    let mut side = 0;
    for _ in 0..100 {
        let c = (a * fb - b * fa) / (fb - fa);
        let c = if c.is_finite() && c > a && c < b {
            c
        } else {
            0.5 * (a + b)
        };
        let yc = advance(c);
        let fc = alt(&yc, t0 + c);
        if fc < 0.0 {
            b = c;
            fb = fc;
            yb = yc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
        if fc.abs() < 1e-6 || (b - a) < 1e-9 {
            let yc = if fc < 0.0 { yc } else { advance(c) };
            return (t0 + c, yc);
        }
    }
    (t0 + b, yb)
}

/// The initial state from the parameters, at time `t0` (the inertial frame coincides with ECEF at
/// t = 0).
fn initial_state(p: &Parameters, earth: &EarthModel, t0: f64) -> StateVector {
    let i = &p.initial;
    let geo = Geodetic {
        latitude_rad: i.latitude_rad,
        longitude_rad: i.longitude_rad,
        altitude_m: i.altitude_m,
    };
    let c_ie = c_ei(earth.rotation_rate_rad_s, t0).transpose();
    let r_e = earth.ecef_from_geodetic(&geo);
    let c_en = earth.ned_to_ecef(i.latitude_rad, i.longitude_rad);
    let (sg, cg) = i.flight_path_angle_rad.sin_cos();
    let (sh, ch) = i.heading_rad.sin_cos();
    let v_ned = Vector3::new(
        i.speed_m_s * cg * ch,
        i.speed_m_s * cg * sh,
        -i.speed_m_s * sg,
    );
    let r_i = c_ie * r_e;
    let omega_e = earth.rotation_vector();
    let v_i = c_ie * (c_en * v_ned) + omega_e.cross(&r_i);
    let c_bn = if i.attitude_from_velocity {
        // Wind axes: x along the Earth-relative velocity, banked by φ about it.
        let c_wn = dcm_body_from_ned(i.euler_rad[0], i.flight_path_angle_rad, i.heading_rad);
        dcm_body_from_wind(i.angle_of_attack_rad, i.sideslip_rad) * c_wn
    } else {
        dcm_body_from_ned(i.euler_rad[0], i.euler_rad[1], i.euler_rad[2])
    };
    let c_ib = c_ie * c_en * c_bn.transpose();
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(c_ib));
    let mut y = StateVector::zeros();
    y.fixed_rows_mut::<3>(idx::POS).copy_from(&r_i);
    y.fixed_rows_mut::<3>(idx::VEL).copy_from(&v_i);
    y[idx::QUAT] = q.w;
    y[idx::QUAT + 1] = q.i;
    y[idx::QUAT + 2] = q.j;
    y[idx::QUAT + 3] = q.k;
    let w = i.body_rates_rad_s;
    y.fixed_rows_mut::<3>(idx::OMEGA)
        .copy_from(&Vector3::new(w[0], w[1], w[2]));
    y[idx::NOSE_RADIUS] = 0.5 * p.vehicle.nose_radius_ratio * p.vehicle.diameter_m;
    y
}

/// Linear-theory stability at the current state: the local coefficients linearised about the
/// current total angle of attack (C_D along the velocity, C_Lα = C_Nα − C_D), the current mass and
/// inertias, spin p, airspeed and density; the gravity component normal to the Earth-relative
/// velocity for the yaw of repose.
fn stability_now(
    body: &RigidBody,
    k: &Kinematics,
    y: &StateVector,
    c: &crate::aero::AeroCoefficients,
    v_down: f64,
    speed: f64,
    alpha_t: f64,
) -> crate::analysis::Stability {
    let (sa, ca) = alpha_t.sin_cos();
    let cd = c.ca * ca + c.cn * sa;
    let r = y.fixed_rows::<3>(idx::POS).into_owned();
    let g = if body.gravity {
        body.earth.gravitation(&r).norm()
    } else {
        0.0
    };
    let v_earth = k.v_earth_ecef_m_s.norm();
    let cos_gamma = if v_earth > 0.0 {
        (1.0 - (v_down / v_earth).powi(2)).max(0.0).sqrt()
    } else {
        1.0
    };
    crate::analysis::stability(&crate::analysis::StabilityInput {
        mass_kg: body.mass(y),
        inertia_x_kg_m2: body.inertia_kg_m2.x,
        inertia_y_kg_m2: 0.5 * (body.inertia_kg_m2.y + body.inertia_kg_m2.z),
        diameter_m: body.diameter_m,
        speed_m_s: speed,
        density_kg_m3: k.air.density_kg_m3,
        spin_rad_s: y[idx::OMEGA],
        gravity_normal_m_s2: g * cos_gamma,
        coefficients: LinearCoefficients {
            cd0: cd,
            cd_alpha2: 0.0,
            cl_alpha: c.cn_alpha - cd,
            cm_alpha: c.cm_alpha,
            cm_damping: c.cm_q + c.cm_alphadot,
            cn_p_alpha: c.magnus_force,
            cm_p_alpha: c.magnus_moment,
            cl_p: c.cl_p,
        },
        alpha_t_rad: alpha_t,
    })
}

fn compute_outputs(
    body: &RigidBody,
    t: f64,
    y: &StateVector,
    k: &Kinematics,
    loads: &crate::aero::AeroLoads,
    st: &RunState,
) -> Outputs {
    let g = k.geodetic;
    let c_en = body.earth.ned_to_ecef(g.latitude_rad, g.longitude_rad);
    let v_ned = c_en.transpose() * k.v_earth_ecef_m_s;
    let horiz = v_ned.x.hypot(v_ned.y);
    // Body → NED: N←E · E←I · I←F · F←B.
    let c_ib = k.q_if.to_rotation_matrix().into_inner() * k.c_fb;
    let c_nb = c_en.transpose() * k.c_ei * c_ib;
    let euler = euler_from_dcm(&c_nb.transpose());
    let c_bf = k.c_fb.transpose();
    let v_air_b = c_bf * k.v_air_f_m_s;
    let speed = v_air_b.norm();
    let euler = if body.point_mass {
        // The body axis follows the air-relative velocity: Euler angles of that direction.
        let v_air_ned = c_en.transpose() * k.c_ei * (k.q_if.transform_vector(&k.v_air_f_m_s));
        let h = v_air_ned.x.hypot(v_air_ned.y);
        [
            euler[0],
            (-v_air_ned.z).atan2(h),
            v_air_ned.y.atan2(v_air_ned.x),
        ]
    } else {
        euler
    };
    let (alpha, beta, alpha_t) = if body.point_mass {
        (0.0, 0.0, 0.0)
    } else if speed > 0.0 {
        (
            v_air_b.z.atan2(v_air_b.x),
            (v_air_b.y / speed).clamp(-1.0, 1.0).asin(),
            (v_air_b.x / speed).clamp(-1.0, 1.0).acos(),
        )
    } else {
        (0.0, 0.0, 0.0)
    };
    let w_b = c_bf * y.fixed_rows::<3>(idx::OMEGA).into_owned();
    let coefficients = crate::aero::AeroModel::coefficients(&body.aero, &body.aero_input(k, y));
    let f_b = c_bf * loads.force_n;
    let m_b = c_bf * loads.moment_nm;
    Outputs {
        time_s: t,
        altitude_m: g.altitude_m,
        latitude_rad: g.latitude_rad,
        longitude_rad: g.longitude_rad,
        airspeed_m_s: speed,
        mach: speed / k.air.speed_of_sound_m_s,
        dynamic_pressure_pa: 0.5 * k.air.density_kg_m3 * speed * speed,
        flight_path_angle_rad: (-v_ned.z).atan2(horiz),
        heading_rad: if horiz > 0.0 {
            v_ned.y.atan2(v_ned.x)
        } else {
            0.0
        },
        velocity_ned_m_s: v_ned.into(),
        euler_rad: euler,
        alpha_rad: alpha,
        beta_rad: beta,
        alpha_total_rad: alpha_t,
        body_rates_rad_s: w_b.into(),
        density_kg_m3: k.air.density_kg_m3,
        temperature_k: k.air.temperature_k,
        pressure_pa: k.air.pressure_pa,
        speed_of_sound_m_s: k.air.speed_of_sound_m_s,
        aero_force_body_n: f_b.into(),
        aero_moment_body_nm: m_b.into(),
        coefficients,
        heating: body.heating(k, y).unwrap_or_default(),
        nose_radius_m: y[idx::NOSE_RADIUS],
        nose_radius_ratio: y[idx::NOSE_RADIUS] / (0.5 * body.diameter_m),
        mass_lost_convective_kg: y[idx::MASS_LOST_CONVECTIVE],
        mass_lost_radiative_kg: y[idx::MASS_LOST_RADIATIVE],
        heat_absorbed_j: [y[idx::HEAT_CONVECTIVE], y[idx::HEAT_RADIATIVE]],
        mass_kg: body.mass(y),
        ablating: body.ablating,
        stability: stability_now(body, k, y, &coefficients, v_ned.z, speed, alpha_t),
        impact: st.impact,
        tumbling: st.tumbling,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn default_inertia_constants_match_the_homogeneous_body() {
        let p = Parameters::default();
        let mp = p.mass_properties().unwrap();
        // The start values are rounded to 4 significant figures.
        assert_relative_eq!(
            mp.inertia_x_kg_m2,
            DEFAULT_INERTIA_KG_M2[0],
            max_relative = 5e-4
        );
        assert_relative_eq!(
            mp.inertia_y_kg_m2,
            DEFAULT_INERTIA_KG_M2[1],
            max_relative = 5e-4
        );
    }

    #[test]
    fn initial_outputs_reproduce_the_initial_conditions() {
        let mut p = Parameters::default();
        p.initial.altitude_m = 1000.0;
        p.initial.latitude_rad = 0.3;
        p.initial.longitude_rad = -1.1;
        p.initial.sideslip_rad = 0.02;
        p.initial.euler_rad[0] = 0.4;
        p.initial.body_rates_rad_s = [100.0, 0.5, -0.25];
        let sim = Simulator::new(p.clone(), 0.0).unwrap();
        let o = sim.outputs();
        assert_relative_eq!(o.altitude_m, 1000.0, epsilon = 1e-6);
        assert_relative_eq!(o.latitude_rad, 0.3, epsilon = 1e-12);
        assert_relative_eq!(o.longitude_rad, -1.1, epsilon = 1e-12);
        assert_relative_eq!(
            o.flight_path_angle_rad,
            p.initial.flight_path_angle_rad,
            epsilon = 1e-12
        );
        assert_relative_eq!(o.heading_rad, p.initial.heading_rad, epsilon = 1e-12);
        assert_relative_eq!(o.alpha_rad, p.initial.angle_of_attack_rad, epsilon = 1e-12);
        assert_relative_eq!(o.beta_rad, 0.02, epsilon = 1e-12);
        assert_relative_eq!(o.airspeed_m_s, 10_000.0, max_relative = 1e-12);
        for (a, b) in o.body_rates_rad_s.iter().zip(p.initial.body_rates_rad_s) {
            assert_relative_eq!(*a, b, epsilon = 1e-12);
        }
    }

    #[test]
    fn euler_round_trip() {
        let c = dcm_body_from_ned(0.3, -0.7, 2.5);
        let e = euler_from_dcm(&c);
        assert_relative_eq!(e[0], 0.3, epsilon = 1e-14);
        assert_relative_eq!(e[1], -0.7, epsilon = 1e-14);
        assert_relative_eq!(e[2], 2.5, epsilon = 1e-14);
    }
}
