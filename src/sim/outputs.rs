//! Derived outputs: everything a user reads at a communication point, computed from the state
//! (kinematics, air data, aerodynamic loads and coefficients, heating, linear-theory stability),
//! and their declarations ([`output_fields`]: identifier, name, unit, description).

use std::sync::OnceLock;

use nalgebra::{Rotation3, UnitQuaternion, Vector3};

use crate::aero::{AeroChoice, AeroCoefficients, AeroDiagnostics, AeroModel, LinearCoefficients};
use crate::analysis::{
    stability, structure_state, Stability, StabilityInput, StructureParameters, StructureState,
};
use crate::config::fields::{flag, Field, FieldList};
use crate::dynamics::{idx, Kinematics, MechanicalEnergy, RigidBody, StateVector};
use crate::environment::GroundReference;
use crate::math::rotation::{euler_from_c_bn, rot_x};
use crate::thermal::ThermalState;
use crate::vehicle::BodyShape;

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
    pub coefficients: AeroCoefficients,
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
    /// Sidewall heating at this state (zero with `thermal.sidewall` off).
    pub sidewall: crate::thermal::sidewall::SidewallState,
    /// Net heat absorbed by the sidewall since the start, J.
    pub heat_sidewall_j: f64,
    /// Mass ablated from the sidewall since the start, kg.
    pub mass_lost_sidewall_kg: f64,
    /// Current mass, kg.
    pub mass_kg: f64,
    /// Whether the nose ablates in this run.
    pub ablating: bool,
    /// Linear-theory stability factors and modal rates from the current coefficients.
    pub stability: Stability,
    pub impact: bool,
    pub tumbling: bool,
    /// The surface aerodynamics (Newtonian pressure and Magnus) are applied to a boattail or a
    /// flare, outside the theories' calibration (see [`aft_body_extrapolated`]).
    pub aft_body_extrapolated: bool,
    /// Position in ECEF and in the inertial frame (ECI = ECEF at t = 0), m.
    pub position_ecef_m: [f64; 3],
    pub position_eci_m: [f64; 3],
    /// Earth-relative velocity in ECEF axes and inertial velocity in ECI axes, m/s.
    pub velocity_ecef_m_s: [f64; 3],
    pub velocity_eci_m_s: [f64; 3],
    /// Downrange and crossrange from the reference geodesic, m (crossrange positive to the
    /// right of the reference direction).
    pub downrange_m: f64,
    pub crossrange_m: f64,
    /// Attitude of the body relative to local NED, scalar first: v_NED = q v_B q*.
    pub quaternion_nb: [f64; 4],
    /// Angle of attack and sideslip of the air-relative velocity in the non-rolling frame, rad.
    pub alpha_nonrolling_rad: f64,
    pub beta_nonrolling_rad: f64,
    /// Roll angle of the body relative to the non-rolling frame, wrapped to (−π, π], rad.
    pub roll_angle_rad: f64,
    /// Non-gravitational acceleration at the cg in body axes (what an IMU measures), m/s².
    pub specific_force_body_m_s2: [f64; 3],
    /// Angular acceleration relative to inertial space in body axes, rad/s².
    pub angular_acceleration_body_rad_s2: [f64; 3],
    /// Applied control force and moment after limits and lag, control frame, N and N·m.
    pub control_force_n: [f64; 3],
    pub control_moment_nm: [f64; 3],
    /// Range flags and blend weight of the aerodynamic model.
    pub aero_diagnostics: AeroDiagnostics,
    /// Aerodynamic power F·v_air + M·(ω − Ω) (W), including the α̇ moment.
    pub aero_power_w: f64,
    /// Cumulative aerodynamic work by contribution (pressure, damping, Magnus, friction), J.
    pub aero_work_j: [f64; 4],
    /// Cumulative work of the control force and moment, J.
    pub work_control_j: f64,
    /// Mechanical energy carried away by the ablated mass, J.
    pub energy_ablated_j: f64,
    /// Mechanical energy in the Earth-fixed frame and its parts.
    pub energy: MechanicalEnergy,
    /// Spin stress, rim speed and the allowables ([`crate::analysis::structure`]).
    pub structure: StructureState,
    /// Where the flow state falls in the user aero table (aero.model = table), else None.
    pub aero_table: Option<crate::aero::user_table::TableQuery>,
}

/// The structural state of outputs `o` (spin about the body axis, load factors) for the
/// structure `s` of the body `shape`: the outer radius is the body's largest radius.
pub fn structure_now(s: &StructureParameters, shape: &BodyShape, o: &Outputs) -> StructureState {
    let outer = shape
        .segments
        .iter()
        .map(|seg| {
            let (s0, s1) = seg.span_m();
            seg.radius_at_m(s0).max(seg.radius_at_m(s1))
        })
        .fold(0.5 * shape.diameter_m, f64::max);
    let f = o.specific_force_body_m_s2;
    structure_state(
        s,
        o.body_rates_rad_s[0],
        outer,
        -f[0] / G0_M_S2,
        f[1].hypot(f[2]) / G0_M_S2,
    )
}

/// Standard gravity for load factors, m/s².
const G0_M_S2: f64 = crate::environment::atmosphere::STANDARD_GRAVITY_M_S2;

/// `x` wrapped to (−π, π].
fn wrap_pi(x: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let w = x - t * (x / t).round();
    if w <= -std::f64::consts::PI {
        w + t
    } else {
        w
    }
}

/// Total angle of attack of a state, rad (0 at zero airspeed).
pub fn alpha_total(k: &Kinematics) -> f64 {
    let v = k.v_air_f_m_s;
    let n = v.norm();
    if n > 0.0 {
        (v.x / n).clamp(-1.0, 1.0).acos()
    } else {
        0.0
    }
}

/// Whether the run applies the surface aerodynamics (`aero.model` = embedded or modified
/// Newtonian, which include the Vaughn–Reis Magnus model) to a body with a boattail or a flare:
/// the Magnus loading is extrapolated there (Vaughn & Reis treat the cone and the cylinder only),
/// and the embedded-Newtonian correlations were fitted on positive body angles (the thesis, 7.2.5:
/// they "cannot account for negative body angles"), so on a boattail only the modified-Newtonian
/// impact/shadow part is within its theory. Changes during a run only if `aero.model` is changed
/// at a communication point.
pub fn aft_body_extrapolated(body: &RigidBody) -> bool {
    match &body.aero {
        AeroChoice::Surface(m) => m.geometry.body.has_aft_frusta(),
        _ => false,
    }
}

/// Downrange and crossrange of `o` from `reference`: the ground track of `o`'s latitude and
/// longitude.
pub fn ground_track(reference: &GroundReference, o: &mut Outputs) {
    (o.downrange_m, o.crossrange_m) = reference.along_and_across(o.latitude_rad, o.longitude_rad);
}

/// The outputs at time `t` and state `y`, with the latched event flags `impact` and `tumbling`,
/// without the ground track (downrange and crossrange NaN: [`ground_track`] fills them). The
/// aerodynamic model is evaluated once.
pub fn compute(body: &RigidBody, t: f64, y: &StateVector, impact: bool, tumbling: bool) -> Outputs {
    let k = body.kinematics(t, y);
    let aero_input = body.aero_input(&k, y);
    let (loads, coefficients) = body.aero.loads_and_coefficients(&aero_input);
    let loads = body.aero_dispersion.apply_loads(loads);
    let coefficients = body
        .aero_dispersion
        .apply_coefficients(coefficients, body.cg_from_nose_m);
    let aero_diagnostics = body.aero.diagnostics(&aero_input);
    let aero_table = body.aero.table_query(&aero_input);
    let ev = body.evaluate(y, &k, &loads);
    let g = k.geodetic.angles();
    let c_en = k.geodetic.ned_to_ecef();
    let v_ned = c_en.transpose() * k.v_earth_ecef_m_s;
    let horiz = v_ned.x.hypot(v_ned.y);
    // Body → NED: N←E · E←I · I←F · F←B.
    let c_ib = k.q_if.to_rotation_matrix().into_inner() * k.c_fb;
    let c_nb = c_en.transpose() * k.c_ei * c_ib;
    let euler = euler_from_c_bn(&c_nb.transpose());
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
    let omega_f = y.fixed_rows::<3>(idx::OMEGA).into_owned();
    let w_b = c_bf * omega_f;
    let f_b = c_bf * loads.force_n;
    let m_b = c_bf * loads.moment_nm;
    // Attitude relative to NED as a quaternion, scalar non-negative.
    let q_nb = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(c_nb));
    let q_nb = if q_nb.w < 0.0 {
        -q_nb.into_inner()
    } else {
        q_nb.into_inner()
    };
    // The air-relative velocity in the non-rolling frame (v_NR = R_x(φ) v_B).
    let v_air_nr = rot_x(y[idx::SPIN]) * v_air_b;
    let (alpha_nr, beta_nr) = if speed > 0.0 && !body.point_mass {
        (
            v_air_nr.z.atan2(v_air_nr.x),
            (v_air_nr.y / speed).clamp(-1.0, 1.0).asin(),
        )
    } else {
        (0.0, 0.0)
    };
    // dω_B/dt = C_BF dω_F/dt − (ω_x − Ω_x) x̂ × ω_B: B turns relative to F about x at ω_x − Ω_x.
    let roll_rate_fb = omega_f.x - body.frame_rate(&omega_f).x;
    let omega_dot_b = c_bf * ev.omega_dot_f_rad_s2 - roll_rate_fb * Vector3::x().cross(&w_b);
    let sf_b = c_bf * ev.specific_force_f_m_s2;
    let r_i = y.fixed_rows::<3>(idx::POS).into_owned();
    let v_i = y.fixed_rows::<3>(idx::VEL).into_owned();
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
        // The right-hand side's own heating evaluations where it made them (the same values).
        heating: ev
            .heating
            .or_else(|| body.heating(&k, y))
            .unwrap_or_default(),
        nose_radius_m: y[idx::NOSE_RADIUS],
        nose_radius_ratio: y[idx::NOSE_RADIUS] / (0.5 * body.diameter_m),
        mass_lost_convective_kg: y[idx::MASS_LOST_CONVECTIVE],
        mass_lost_radiative_kg: y[idx::MASS_LOST_RADIATIVE],
        heat_absorbed_j: [y[idx::HEAT_CONVECTIVE], y[idx::HEAT_RADIATIVE]],
        sidewall: ev.sidewall.unwrap_or_default(),
        heat_sidewall_j: y[idx::HEAT_SIDEWALL],
        mass_lost_sidewall_kg: y[idx::MASS_LOST_SIDEWALL],
        mass_kg: body.mass(y),
        ablating: body.ablating,
        stability: stability_now(body, &k, y, &coefficients, v_ned.z, speed, alpha_t),
        impact,
        tumbling,
        aft_body_extrapolated: aft_body_extrapolated(body),
        aero_table,
        position_ecef_m: k.r_ecef_m.into(),
        position_eci_m: r_i.into(),
        velocity_ecef_m_s: k.v_earth_ecef_m_s.into(),
        velocity_eci_m_s: v_i.into(),
        downrange_m: f64::NAN,
        crossrange_m: f64::NAN,
        quaternion_nb: [q_nb.w, q_nb.i, q_nb.j, q_nb.k],
        alpha_nonrolling_rad: alpha_nr,
        beta_nonrolling_rad: beta_nr,
        roll_angle_rad: wrap_pi(y[idx::SPIN]),
        specific_force_body_m_s2: sf_b.into(),
        angular_acceleration_body_rad_s2: omega_dot_b.into(),
        control_force_n: ev.control_force_n.into(),
        control_moment_nm: ev.control_moment_nm.into(),
        // Filled by the simulator, which holds the structure parameters.
        structure: StructureState::default(),
        aero_diagnostics,
        aero_power_w: ev.dy[idx::WORK_PRESSURE]
            + ev.dy[idx::WORK_DAMPING]
            + ev.dy[idx::WORK_MAGNUS]
            + ev.dy[idx::WORK_FRICTION],
        aero_work_j: [
            y[idx::WORK_PRESSURE],
            y[idx::WORK_DAMPING],
            y[idx::WORK_MAGNUS],
            y[idx::WORK_FRICTION],
        ],
        work_control_j: y[idx::WORK_CONTROL],
        energy_ablated_j: y[idx::ENERGY_ABLATED],
        energy: body.mechanical_energy(&k, y),
    }
}

/// Linear-theory stability at the current state: the local coefficients linearised about the
/// current total angle of attack (C_D along the velocity, C_Lα = C_Nα − C_D), the current mass and
/// inertias, spin p, airspeed and density; the gravity component normal to the Earth-relative
/// velocity for the yaw of repose.
fn stability_now(
    body: &RigidBody,
    k: &Kinematics,
    y: &StateVector,
    c: &AeroCoefficients,
    v_down: f64,
    speed: f64,
    alpha_t: f64,
) -> Stability {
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
    stability(&StabilityInput {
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

fn build() -> Vec<Field<Outputs>> {
    let mut t: FieldList<Outputs> = FieldList::default();
    t.output(
        2000,
        "position.altitude",
        "m",
        "Altitude above the reference surface (WGS-84 ellipsoid or sphere)",
        |o| o.altitude_m,
    )
    .display("km");
    t.output(
        2001,
        "position.latitude",
        "rad",
        "Latitude (geodetic on WGS-84, geocentric on the sphere)",
        |o| o.latitude_rad,
    );
    t.output(
        2002,
        "position.longitude",
        "rad",
        "Longitude, east positive",
        |o| o.longitude_rad,
    );
    t.output(
        2010,
        "velocity.airspeed",
        "m/s",
        "Speed relative to the air",
        |o| o.airspeed_m_s,
    )
    .display("km/s");
    t.output(
        2011,
        "velocity.mach",
        "1",
        "Mach number (airspeed over local speed of sound)",
        |o| o.mach,
    );
    t.output(
        2012,
        "velocity.dynamic_pressure",
        "Pa",
        "Dynamic pressure 0.5 rho V^2 (air-relative)",
        |o| o.dynamic_pressure_pa,
    )
    .display("kPa");
    t.output(
        2013,
        "velocity.flight_path_angle",
        "rad",
        "Flight-path angle of the Earth-relative velocity above the local horizontal",
        |o| o.flight_path_angle_rad,
    );
    t.output(
        2014,
        "velocity.heading",
        "rad",
        "Heading of the Earth-relative velocity, clockwise from north",
        |o| o.heading_rad,
    );
    t.output(
        2015,
        "velocity.north",
        "m/s",
        "Earth-relative velocity, north (NED)",
        |o| o.velocity_ned_m_s[0],
    );
    t.output(
        2016,
        "velocity.east",
        "m/s",
        "Earth-relative velocity, east (NED)",
        |o| o.velocity_ned_m_s[1],
    );
    t.output(
        2017,
        "velocity.down",
        "m/s",
        "Earth-relative velocity, down (NED)",
        |o| o.velocity_ned_m_s[2],
    );
    t.output(
        2030,
        "attitude.phi",
        "rad",
        "Roll Euler angle relative to local NED (3-2-1)",
        |o| o.euler_rad[0],
    );
    t.output(
        2031,
        "attitude.theta",
        "rad",
        "Pitch Euler angle relative to local NED (3-2-1)",
        |o| o.euler_rad[1],
    );
    t.output(
        2032,
        "attitude.psi",
        "rad",
        "Yaw Euler angle relative to local NED (3-2-1)",
        |o| o.euler_rad[2],
    );
    t.output(
        2033,
        "attitude.alpha",
        "rad",
        "Angle of attack atan2(w, u) of the air-relative velocity in body axes",
        |o| o.alpha_rad,
    );
    t.output(
        2034,
        "attitude.beta",
        "rad",
        "Sideslip asin(v/V) of the air-relative velocity in body axes",
        |o| o.beta_rad,
    );
    t.output(
        2035,
        "attitude.alpha_total",
        "rad",
        "Total angle of attack between the body axis and the air-relative velocity",
        |o| o.alpha_total_rad,
    );
    t.output(
        2050,
        "rates.p",
        "rad/s",
        "Body rate about x (spin), relative to inertial space, body axes",
        |o| o.body_rates_rad_s[0],
    )
    .display("rpm");
    t.output(
        2051,
        "rates.q",
        "rad/s",
        "Body rate about y, relative to inertial space, body axes",
        |o| o.body_rates_rad_s[1],
    );
    t.output(
        2052,
        "rates.r",
        "rad/s",
        "Body rate about z, relative to inertial space, body axes",
        |o| o.body_rates_rad_s[2],
    );
    t.output(
        2060,
        "atmosphere.density",
        "kg/m3",
        "Free-stream air density",
        |o| o.density_kg_m3,
    );
    t.output(
        2061,
        "atmosphere.temperature",
        "K",
        "Free-stream air temperature",
        |o| o.temperature_k,
    );
    t.output(
        2062,
        "atmosphere.pressure",
        "Pa",
        "Free-stream static pressure",
        |o| o.pressure_pa,
    )
    .display("kPa");
    t.output(
        2063,
        "atmosphere.speed_of_sound",
        "m/s",
        "Free-stream speed of sound",
        |o| o.speed_of_sound_m_s,
    );
    t.output(
        2100,
        "aero.force_x",
        "N",
        "Aerodynamic force, body x axis",
        |o| o.aero_force_body_n[0],
    );
    t.output(
        2101,
        "aero.force_y",
        "N",
        "Aerodynamic force, body y axis",
        |o| o.aero_force_body_n[1],
    );
    t.output(
        2102,
        "aero.force_z",
        "N",
        "Aerodynamic force, body z axis",
        |o| o.aero_force_body_n[2],
    );
    t.output(
        2103,
        "aero.moment_x",
        "N.m",
        "Aerodynamic moment about the cg, body x axis",
        |o| o.aero_moment_body_nm[0],
    );
    t.output(
        2104,
        "aero.moment_y",
        "N.m",
        "Aerodynamic moment about the cg, body y axis",
        |o| o.aero_moment_body_nm[1],
    );
    t.output(
        2105,
        "aero.moment_z",
        "N.m",
        "Aerodynamic moment about the cg, body z axis",
        |o| o.aero_moment_body_nm[2],
    );
    t.output(
        2110,
        "aero.ca",
        "1",
        "Axial-force coefficient C_A (positive rearward; reference area pi d^2/4)",
        |o| o.coefficients.ca,
    );
    t.output(
        2111,
        "aero.cn",
        "1",
        "Normal-force coefficient C_N in the plane of the total angle of attack (positive away from the windward side)",
        |o| o.coefficients.cn,
    );
    t.output(
        2112,
        "aero.cm",
        "1",
        "Pitching-moment coefficient C_m about the cg in the plane of the total angle of attack (positive nose-up, i.e. increasing alpha_total; reference length d)",
        |o| o.coefficients.cm,
    );
    t.output(
        2113,
        "aero.cn_alpha",
        "1/rad",
        "Normal-force derivative dC_N/dalpha at the current state, per rad",
        |o| o.coefficients.cn_alpha,
    );
    t.output(
        2114,
        "aero.cm_alpha",
        "1/rad",
        "Pitching-moment derivative dC_m/dalpha about the cg, per rad (positive: statically unstable)",
        |o| o.coefficients.cm_alpha,
    );
    t.output(
        2115,
        "aero.cm_q",
        "1",
        "Pitch-damping derivative C_mq, per unit q d/V",
        |o| o.coefficients.cm_q,
    );
    t.output(
        2116,
        "aero.cm_alphadot",
        "1",
        "Convective time-lag derivative C_m,alphadot, per unit alphadot d/V",
        |o| o.coefficients.cm_alphadot,
    );
    t.output(
        2117,
        "aero.cm_damping",
        "1",
        "Damping sum C_mq + C_m,alphadot, per unit rate d/V (thesis Fig. 12 C_m,thetadot uses rate d/U: same thing for U = V)",
        |o| o.coefficients.cm_q + o.coefficients.cm_alphadot,
    );
    t.output(
        2118,
        "aero.cy_p_alpha",
        "1",
        "Magnus FORCE coefficient (thesis C_Yp,alpha; McCoy C_Np,alpha): F = qbar S (p d/V) C sin(alpha_total) along v x x_body / |v x x_body|; negative for the classical direction",
        |o| o.coefficients.magnus_force,
    );
    t.output(
        2119,
        "aero.cn_p_alpha",
        "1",
        "Magnus MOMENT coefficient about the cg (thesis C_Np,alpha; McCoy C_Mp,alpha): M = qbar S d (p d/V) C sin(alpha_total) along the crossflow direction",
        |o| o.coefficients.magnus_moment,
    );
    t.output(
        2120,
        "aero.x_cp",
        "m",
        "Centre of pressure of the normal force, behind the nose tip: x_cg - C_m d / C_N",
        |o| o.coefficients.x_cp_m,
    );
    t.output(
        2140,
        "aero.power",
        "W",
        "Aerodynamic power F_aero . v_air + M_aero . (omega - Omega_Earth): the rate of work of the aerodynamic loads on the vehicle in the frame of the (co-rotating) air; negative when they take energy out",
        |o| o.aero_power_w,
    )
    .display("MW");
    t.output(
        2141,
        "aero.work_pressure",
        "J",
        "Cumulative work of the steady surface pressure (axial and normal force, overturning moment, ablation side force) and of the rate-dependent normal forces (C_Nq, rate part of the low-speed crossflow force), since the start",
        |o| o.aero_work_j[0],
    )
    .display("MJ");
    t.output(
        2142,
        "aero.work_damping",
        "J",
        "Cumulative work of the damping moments (C_mq, C_m,alphadot, rate part of the low-speed crossflow moment) since the start; never positive in still air",
        |o| o.aero_work_j[1],
    )
    .display("MJ");
    t.output(
        2143,
        "aero.work_magnus",
        "J",
        "Cumulative work of the Magnus force and moment since the start",
        |o| o.aero_work_j[2],
    )
    .display("MJ");
    t.output(
        2144,
        "aero.work_friction",
        "J",
        "Cumulative work of skin friction and roll damping (C_lp) since the start; never positive in still air",
        |o| o.aero_work_j[3],
    )
    .display("MJ");
    t.output(
        2130,
        "aero.ca_friction",
        "1",
        "Skin-friction part of aero.ca (boundary layer at zero incidence times cos alpha_t; aero.friction); 0 for models without a boundary layer",
        |o| o.coefficients.ca_friction,
    );
    t.output(
        2131,
        "aero.cl_p",
        "1",
        "Roll-damping coefficient C_lp (roll moment q S d (p d/V) C_lp; negative: the spin decays): the boundary layer's circumferential wall shear, or the coefficient of the coefficient/table models",
        |o| o.coefficients.cl_p,
    );
    t.output(
        2145,
        "aero.low_mach_weight",
        "1",
        "Weight of the low-speed model (slender body + viscous crossflow + zero-yaw drag curve) in the aerodynamic loads: 1 below aero.low_mach.mach_low, 0 above aero.low_mach.mach_high and for models without the blend",
        |o| o.aero_diagnostics.low_mach_weight,
    );
    t.output(
        2152,
        "aero.magnus_spin_parameter",
        "1",
        "Spin parameter nu = (|p| d/2V)(L/d) of the Magnus factor h (thesis 4.2.1.3) at the flight condition, before the bound of aero.magnus.spin_bound; above 2.69 the Magnus model is outside its theory (status.magnus_extrapolated). 0 for models without the Magnus model of 4.2.1",
        |o| o.aero_diagnostics.magnus_spin_parameter,
    );
    t.output(
        2146,
        "energy.mechanical",
        "J",
        "Mechanical energy in the Earth-fixed frame: energy.translational + energy.rotational + energy.potential; in still air its change equals the sum of aero.work_*, energy.work_control and energy.ablated_mass",
        |o| o.energy.total_j(),
    )
    .display("MJ");
    t.output(
        2147,
        "energy.translational",
        "J",
        "Kinetic energy of the Earth-relative motion of the centre of mass, m |v_E|^2 / 2",
        |o| o.energy.translational_j,
    )
    .display("MJ");
    t.output(
        2148,
        "energy.rotational",
        "J",
        "Kinetic energy of the rotation relative to the Earth, (omega - Omega)^T I (omega - Omega) / 2",
        |o| o.energy.rotational_j,
    )
    .display("MJ");
    t.output(
        2149,
        "energy.potential",
        "J",
        "Gravitational (J2) and centrifugal potential energy relative to the launch point, m [W(r) - W(r0)] - Omega^T I Omega / 2",
        |o| o.energy.potential_j,
    )
    .display("MJ");
    t.output(
        2150,
        "energy.work_control",
        "J",
        "Cumulative work of the applied control force and moment since the start",
        |o| o.work_control_j,
    )
    .display("MJ");
    t.output(
        2151,
        "energy.ablated_mass",
        "J",
        "Mechanical energy carried away by the ablated mass since the start (integral of dm/dt [|v_E|^2/2 + W(r) - W(r0)]); the inertias are held constant",
        |o| o.energy_ablated_j,
    )
    .display("MJ");
    t.output(
        2200,
        "thermal.q_convective",
        "W/m2",
        "Stagnation-point convective heat flux with blowing (Tauber hot wall 5.1.1 x Putz-Bartlett 5.1.3-5.1.6)",
        |o| o.heating.q_convective_w_m2,
    )
    .display("kW/cm2");
    t.output(
        2201,
        "thermal.q_convective_unblown",
        "W/m2",
        "Stagnation-point convective heat flux without blowing (Tauber hot wall, 5.1.1)",
        |o| o.heating.q_convective_unblown_w_m2,
    )
    .display("kW/cm2");
    t.output(
        2202,
        "thermal.q_radiative",
        "W/m2",
        "Stagnation-point radiative heat flux from the shock layer absorbed by the wall, by thermal.radiation_model (default isothermal grey slab; Park-Bowen opacity); the wall's own emission is thermal.q_reradiated",
        |o| o.heating.q_radiative_w_m2,
    )
    .display("kW/cm2");
    t.output(
        2203,
        "thermal.q_radiative_blackbody",
        "W/m2",
        "Black-body limit of the radiative flux, sigma (T_s^4 - T_w^4)",
        |o| o.heating.q_radiative_blackbody_w_m2,
    )
    .display("kW/cm2");
    t.output(
        2204,
        "thermal.shock_temperature",
        "K",
        "Post-shock (shock-layer) temperature from the enthalpy correlation 5.2.3",
        |o| o.heating.shock_temperature_k,
    );
    t.output(
        2205,
        "thermal.stagnation_pressure",
        "Pa",
        "Stagnation (pitot) pressure behind the normal shock",
        |o| o.heating.stagnation_pressure_pa,
    )
    .display("MPa");
    t.output(
        2206,
        "thermal.blowing_parameter",
        "1",
        "Putz-Bartlett mass-addition parameter B (5.1.3)",
        |o| o.heating.blowing_parameter,
    );
    t.output(
        2207,
        "thermal.goulard",
        "1",
        "Goulard number 2 sigma T_s^4 / (0.5 rho U^3) (thesis 7.2.6.1)",
        |o| o.heating.goulard,
    );
    t.output(
        2208,
        "thermal.mass_loss_rate",
        "kg/s",
        "Ablation mass-loss rate at the tip (convective + radiative); 0 when thermal.ablation is false",
        |o| { if o.ablating { o.heating.mass_loss_rate_kg_s } else { 0.0 } },
    );
    t.output(
        2209,
        "thermal.mass_lost",
        "kg",
        "Mass ablated from the nose since the start (the sidewall's is thermal.mass_lost_sidewall)",
        |o| o.mass_lost_convective_kg + o.mass_lost_radiative_kg,
    );
    t.output(
        2210,
        "thermal.mass_lost_convective",
        "kg",
        "Mass ablated by convective heating since the start",
        |o| o.mass_lost_convective_kg,
    );
    t.output(
        2211,
        "thermal.mass_lost_radiative",
        "kg",
        "Mass ablated by radiative heating since the start",
        |o| o.mass_lost_radiative_kg,
    );
    t.output(
        2212,
        "thermal.nose_radius",
        "m",
        "Current nose radius (grows as the nose recedes shape-preservingly)",
        |o| o.nose_radius_m,
    );
    t.output(
        2213,
        "thermal.nose_radius_ratio",
        "1",
        "Current nose radius over base radius r_n/r_b",
        |o| o.nose_radius_ratio,
    );
    t.output(
        2214,
        "thermal.heat_absorbed",
        "J",
        "Heat that has ablated the nose since the start (convective + absorbed radiative - re-radiated), equal to thermal.mass_lost times the heat of ablation while that is constant",
        |o| o.heat_absorbed_j[0] + o.heat_absorbed_j[1],
    )
    .display("MJ");
    t.output(
        2230,
        "thermal.q_sidewall_total",
        "W",
        "Hot-wall convective heat rate into the sidewall (forebody cone, cylinder, aft segments; the cap excluded) from the boundary layer (reference enthalpy, laminar/turbulent with transition, Reynolds analogy, wall at thermal.wall_temperature); 0 with thermal.sidewall = false",
        |o| o.sidewall.boundary_layer.heat_rate_w,
    )
    .display("MW");
    t.output(
        2231,
        "thermal.q_sidewall_net",
        "W",
        "Sidewall heat rate that ablates it: thermal.q_sidewall_total less the re-radiation eps sigma T_w^4 (with thermal.reradiation), element by element and not below 0",
        |o| o.sidewall.boundary_layer.net_heat_rate_w,
    )
    .display("MW");
    t.output(
        2232,
        "thermal.heat_load_sidewall",
        "J",
        "Net heat absorbed by the sidewall since the start (time integral of thermal.q_sidewall_net)",
        |o| o.heat_sidewall_j,
    )
    .display("MJ");
    t.output(
        2233,
        "thermal.heat_load_total",
        "J",
        "Heat absorbed by the vehicle since the start: the nose (thermal.heat_absorbed) plus the sidewall (thermal.heat_load_sidewall)",
        |o| o.heat_absorbed_j[0] + o.heat_absorbed_j[1] + o.heat_sidewall_j,
    )
    .display("MJ");
    t.output(
        2234,
        "thermal.mass_lost_sidewall",
        "kg",
        "Mass ablated from the sidewall since the start (thermal.heat_load_sidewall / thermal.heat_of_ablation; 0 with thermal.ablation = false); removed from the vehicle's mass",
        |o| o.mass_lost_sidewall_kg,
    );
    t.output(
        2235,
        "thermal.q_cone_mean",
        "W/m2",
        "Area-mean hot-wall convective flux on the forebody cone (boundary layer)",
        |o| o.sidewall.boundary_layer.cone_mean_flux_w_m2,
    )
    .display("kW/cm2");
    t.output(
        2236,
        "thermal.q_cylinder_mean",
        "W/m2",
        "Area-mean hot-wall convective flux on the cylinder (boundary layer)",
        |o| o.sidewall.boundary_layer.cylinder_mean_flux_w_m2,
    )
    .display("kW/cm2");
    t.output(
        2237,
        "thermal.transition_station",
        "m",
        "Axial station of the boundary-layer transition behind the current nose tip (aero.bl.transition_re_theta_over_me; the body length when laminar throughout)",
        |o| o.sidewall.boundary_layer.transition_station_m,
    );
    t.output(
        2238,
        "thermal.mass_lost_total",
        "kg",
        "Mass ablated since the start from the nose (thermal.mass_lost) and the sidewall (thermal.mass_lost_sidewall)",
        |o| o.mass_lost_convective_kg + o.mass_lost_radiative_kg + o.mass_lost_sidewall_kg,
    );
    t.output(
        2220,
        "thermal.q_radiative_low",
        "W/m2",
        "Lower reading of the absorbed radiative flux: the thesis's radiatively cooled layer (5.2.1) with the slab's thin limit, eps sigma T_s^4 (1 - 2 E3(tau))/(1 + 3 eps tau/4)",
        |o| o.heating.q_radiative_low_w_m2,
    )
    .display("kW/cm2");
    t.output(
        2221,
        "thermal.q_radiative_high",
        "W/m2",
        "Upper reading of the absorbed radiative flux: isothermal grey slab at the post-shock temperature, eps sigma T_s^4 (1 - 2 E3(tau))",
        |o| o.heating.q_radiative_high_w_m2,
    )
    .display("kW/cm2");
    t.output(
        2222,
        "thermal.q_reradiated",
        "W/m2",
        "Emission of the wall subtracted in the ablation energy balance, eps sigma T_w^4 (thermal.reradiation; thesis reading: the -T_w^4 term of 5.2.1)",
        |o| o.heating.q_reradiated_w_m2,
    )
    .display("kW/cm2");
    t.output(
        2223,
        "thermal.surface_temperature",
        "K",
        "Stagnation-point surface temperature used: the ablation temperature (the triple-point temperature above the triple point in the melting regime), or the radiative-equilibrium temperature when the wall does not ablate",
        |o| o.heating.surface_temperature_k,
    );
    t.output(
        2224,
        "thermal.heat_of_ablation_effective",
        "J/kg",
        "Heat of ablation in use (thermal.heat_of_ablation, or thermal.heat_of_ablation_melting above the triple point in the melting regime)",
        |o| o.heating.heat_of_ablation_j_kg,
    )
    .display("MJ/kg");
    t.output(
        2225,
        "thermal.optical_depth",
        "1",
        "Optical depth of the shock layer tau = Delta alpha (Billig stand-off, Park-Bowen opacity 5.2.2)",
        |o| o.heating.optical_depth,
    );
    t.output(
        2226,
        "thermal.shock_layer_density",
        "kg/m3",
        "Shock-layer (stagnation) density used in the opacity 5.2.2 (thermal.shock_density)",
        |o| o.heating.shock_density_kg_m3,
    );
    t.output(
        2227,
        "thermal.shock_stand_off",
        "m",
        "Shock stand-off distance at the stagnation point",
        |o| o.heating.shock_stand_off_m,
    );
    t.output(
        2228,
        "thermal.stagnation_pressure_coefficient",
        "1",
        "Stagnation pressure coefficient C_pmax = (p0 - p)/(0.5 rho V^2) of thermal.gas_model (perfect gas: Rayleigh pitot; equilibrium air: equilibrium normal shock)",
        |o| o.heating.stagnation_pressure_coefficient,
    );
    t.output(
        2229,
        "thermal.shock_density_ratio",
        "1",
        "Density ratio rho_2/rho across the normal shock of thermal.gas_model",
        |o| o.heating.shock_density_ratio,
    );
    t.output(
        2250,
        "vehicle.current_mass",
        "kg",
        "Current vehicle mass (vehicle.mass less the ablated mass)",
        |o| o.mass_kg,
    );
    t.output(
        2300,
        "stability.gyroscopic",
        "1",
        "Gyroscopic stability factor S_g = P^2/(4M) of linear theory from the current coefficients (equals thesis Eq. 6.1.1); > 1 needed; extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.gyroscopic,
    );
    t.output(
        2301,
        "stability.dynamic",
        "1",
        "Dynamic stability factor S_d = 2T/H of linear theory (McCoy; docs/thesis-readings.md, 6.2.1); both modes damped iff 1/S_g < S_d (2 - S_d); extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.dynamic,
    );
    t.output(
        2302,
        "stability.dynamic_thesis",
        "1",
        "The thesis's printed Eq. 6.2.1 (coefficients converted to its p d/(2V) normalisation), for comparison; extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.dynamic_thesis,
    );
    t.output(
        2303,
        "stability.margin",
        "1",
        "S_g - 1/(S_d (2 - S_d)): positive when linear theory predicts both modes damped; -1e12 when no spin can stabilise (S_d outside (0, 2) or H <= 0), +1e12 when every spin does; extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.margin,
    );
    t.output(
        2304,
        "stability.required_spin",
        "rad/s",
        "Spin for S_g = 1 at the current flight condition (0 for a statically stable body); extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.required_spin_gyroscopic_rad_s,
    )
    .display("rpm");
    t.output(
        2305,
        "stability.required_spin_full",
        "rad/s",
        "Spin that satisfies the full criterion 1/S_g < S_d (2 - S_d) at the current condition; -1 where none exists; extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.required_spin_full_rad_s,
    )
    .display("rpm");
    t.output(
        2306,
        "stability.fast_frequency",
        "rad/s",
        "Turning rate of the fast (nutation) epicyclic mode; extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.fast_frequency_rad_s,
    );
    t.output(
        2307,
        "stability.fast_damping",
        "1/s",
        "Damping exponent of the fast mode (negative: damped); extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.fast_damping_1_s,
    );
    t.output(
        2308,
        "stability.slow_frequency",
        "rad/s",
        "Turning rate of the slow (precession) epicyclic mode; extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.slow_frequency_rad_s,
    );
    t.output(
        2309,
        "stability.slow_damping",
        "1/s",
        "Damping exponent of the slow mode (negative: damped); extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.slow_damping_1_s,
    );
    t.output(
        2310,
        "stability.yaw_of_repose",
        "rad",
        "Yaw of repose 2 I_x p g cos(gamma) / (rho S d V^3 C_M,alpha) (McCoy), clamped to +-pi/2; extrapolated coefficients when status.stability_extrapolated",
        |o| o.stability.yaw_of_repose_rad,
    );
    // Navigation: ECEF/ECI position and velocity, ground track.
    t.output(
        2003,
        "position.ecef_x",
        "m",
        "Position in ECEF (x to latitude 0 / longitude 0)",
        |o| o.position_ecef_m[0],
    );
    t.output(
        2004,
        "position.ecef_y",
        "m",
        "Position in ECEF (y to latitude 0 / longitude 90 E)",
        |o| o.position_ecef_m[1],
    );
    t.output(
        2005,
        "position.ecef_z",
        "m",
        "Position in ECEF (z to the north pole)",
        |o| o.position_ecef_m[2],
    );
    t.output(
        2006,
        "position.eci_x",
        "m",
        "Position in the inertial frame (ECI, aligned with ECEF at t = 0), x",
        |o| o.position_eci_m[0],
    );
    t.output(
        2007,
        "position.eci_y",
        "m",
        "Position in the inertial frame (ECI, aligned with ECEF at t = 0), y",
        |o| o.position_eci_m[1],
    );
    t.output(
        2008,
        "position.eci_z",
        "m",
        "Position in the inertial frame (ECI, aligned with ECEF at t = 0), z",
        |o| o.position_eci_m[2],
    );
    t.output(2021, "position.downrange", "m", "Distance along the reference geodesic (launch point, initial heading or navigation.reference_heading) to the foot point of the ground position, on the reference surface (WGS-84 ellipsoid or sphere)", |o| o.downrange_m).display("km");
    t.output(2022, "position.crossrange", "m", "Geodesic distance of the ground position from the reference geodesic, positive to the right of the reference direction", |o| o.crossrange_m).display("km");
    t.output(
        2023,
        "velocity.ecef_x",
        "m/s",
        "Earth-relative velocity in ECEF axes, x",
        |o| o.velocity_ecef_m_s[0],
    );
    t.output(
        2024,
        "velocity.ecef_y",
        "m/s",
        "Earth-relative velocity in ECEF axes, y",
        |o| o.velocity_ecef_m_s[1],
    );
    t.output(
        2025,
        "velocity.ecef_z",
        "m/s",
        "Earth-relative velocity in ECEF axes, z",
        |o| o.velocity_ecef_m_s[2],
    );
    t.output(
        2026,
        "velocity.eci_x",
        "m/s",
        "Inertial velocity in ECI axes, x",
        |o| o.velocity_eci_m_s[0],
    );
    t.output(
        2027,
        "velocity.eci_y",
        "m/s",
        "Inertial velocity in ECI axes, y",
        |o| o.velocity_eci_m_s[1],
    );
    t.output(
        2028,
        "velocity.eci_z",
        "m/s",
        "Inertial velocity in ECI axes, z",
        |o| o.velocity_eci_m_s[2],
    );
    // Attitude as a quaternion and in the non-rolling frame.
    t.output(2036, "attitude.q_w", "1", "Attitude of the body relative to local NED as a unit quaternion, scalar part (v_NED = q v_body q*, q_w >= 0)", |o| o.quaternion_nb[0]);
    t.output(
        2037,
        "attitude.q_x",
        "1",
        "Attitude quaternion (body relative to local NED), x part",
        |o| o.quaternion_nb[1],
    );
    t.output(
        2038,
        "attitude.q_y",
        "1",
        "Attitude quaternion (body relative to local NED), y part",
        |o| o.quaternion_nb[2],
    );
    t.output(
        2039,
        "attitude.q_z",
        "1",
        "Attitude quaternion (body relative to local NED), z part",
        |o| o.quaternion_nb[3],
    );
    t.output(2040, "attitude.alpha_nonrolling", "rad", "Angle of attack atan2(w, u) of the air-relative velocity in the non-rolling frame (does not oscillate at the spin rate)", |o| o.alpha_nonrolling_rad);
    t.output(
        2041,
        "attitude.beta_nonrolling",
        "rad",
        "Sideslip asin(v/V) of the air-relative velocity in the non-rolling frame",
        |o| o.beta_nonrolling_rad,
    );
    t.output(2042, "attitude.roll_angle", "rad", "Roll angle of the body about its axis relative to the non-rolling frame (0 at t = 0), wrapped to (-pi, pi]: v_NR = R_x(roll_angle) v_body", |o| o.roll_angle_rad);
    // Control as applied.
    t.output(
        2400,
        "control.applied.force_x",
        "N",
        "Control force applied after the limit and the lag, x axis of control.frame",
        |o| o.control_force_n[0],
    );
    t.output(
        2401,
        "control.applied.force_y",
        "N",
        "Control force applied after the limit and the lag, y axis of control.frame",
        |o| o.control_force_n[1],
    );
    t.output(
        2402,
        "control.applied.force_z",
        "N",
        "Control force applied after the limit and the lag, z axis of control.frame",
        |o| o.control_force_n[2],
    );
    t.output(2403, "control.applied.moment_x", "N.m", "Control moment applied after the limit and the lag, x axis of control.frame (without the thruster's r x F)", |o| o.control_moment_nm[0]);
    t.output(2404, "control.applied.moment_y", "N.m", "Control moment applied after the limit and the lag, y axis of control.frame (without the thruster's r x F)", |o| o.control_moment_nm[1]);
    t.output(2405, "control.applied.moment_z", "N.m", "Control moment applied after the limit and the lag, z axis of control.frame (without the thruster's r x F)", |o| o.control_moment_nm[2]);
    // Inertial measurements and load factors.
    t.output(2410, "imu.specific_force_x", "m/s2", "Specific force (non-gravitational acceleration: aerodynamic + control) at the cg, body x axis; 0 in free fall", |o| o.specific_force_body_m_s2[0]);
    t.output(
        2411,
        "imu.specific_force_y",
        "m/s2",
        "Specific force at the cg, body y axis",
        |o| o.specific_force_body_m_s2[1],
    );
    t.output(
        2412,
        "imu.specific_force_z",
        "m/s2",
        "Specific force at the cg, body z axis",
        |o| o.specific_force_body_m_s2[2],
    );
    t.output(
        2413,
        "imu.angular_acceleration_x",
        "rad/s2",
        "Angular acceleration relative to inertial space, body x axis",
        |o| o.angular_acceleration_body_rad_s2[0],
    );
    t.output(
        2414,
        "imu.angular_acceleration_y",
        "rad/s2",
        "Angular acceleration relative to inertial space, body y axis",
        |o| o.angular_acceleration_body_rad_s2[1],
    );
    t.output(
        2415,
        "imu.angular_acceleration_z",
        "rad/s2",
        "Angular acceleration relative to inertial space, body z axis",
        |o| o.angular_acceleration_body_rad_s2[2],
    );
    t.output(2420, "loads.axial_load_factor", "1", "Axial load factor in g: -imu.specific_force_x / 9.80665 (positive when the vehicle decelerates along its axis)", |o| -o.specific_force_body_m_s2[0] / G0_M_S2);
    t.output(
        2421,
        "loads.lateral_load_factor",
        "1",
        "Lateral load factor in g: |(imu.specific_force_y, imu.specific_force_z)| / 9.80665",
        |o| o.specific_force_body_m_s2[1].hypot(o.specific_force_body_m_s2[2]) / G0_M_S2,
    );
    t.output(
        2430,
        "structure.rim_speed",
        "m/s",
        "Rim speed of the spin: |rates.p| times the body's largest radius",
        |o| o.structure.rim_speed_m_s,
    );
    t.output(
        2431,
        "structure.hoop_stress",
        "Pa",
        "Largest spin stress in the body (hoop stress at the axis of a solid body or at the bore of a hollow one; structure.stress_model)",
        |o| o.structure.hoop_stress_pa,
    );
    t.output(
        2432,
        "structure.spin_margin",
        "1",
        "structure.allowable_stress / structure.hoop_stress: below 1 the spin breaks the structure (1e12 at zero spin)",
        |o| o.structure.spin_margin,
    );
    t.output(
        2433,
        "structure.stress_ratio",
        "1",
        "structure.hoop_stress / structure.allowable_stress (0 at zero spin)",
        |o| o.structure.stress_ratio,
    );
    t.status(
        2900,
        "status.impact",
        "True once the vehicle has reached the ground (altitude 0); the step that hits it ends there with fmi2Discard",
        |o| flag(o.impact),
    );
    t.status(
        2901,
        "status.tumbling",
        "True once the total angle of attack has exceeded analysis.tumble_threshold (latched)",
        |o| flag(o.tumbling),
    );
    t.status(
        2950,
        "status.aft_body_extrapolated",
        "True when the surface aerodynamics (aero.model embedded_newtonian or modified_newtonian) are applied to a boattail or flare (vehicle.boattail_length_to_diameter or vehicle.flare_length_to_diameter > 0): the Vaughn-Reis Magnus loading (cone and cylinder theory) is extrapolated there, and on a boattail the embedded-Newtonian correlations (fitted on positive body angles) are too. Warned at initialization, or when aero.model is switched to a surface model at a communication point",
        |o| flag(o.aft_body_extrapolated),
    );
    t.status(
        2960,
        "status.structural_limit",
        "True while the spin stress exceeds structure.allowable_stress, |loads.axial_load_factor| exceeds structure.axial_load_limit or loads.lateral_load_factor exceeds structure.lateral_load_limit (a warning once per crossing)",
        |o| flag(o.structure.any_limit()),
    );
    t.status(
        2930,
        "status.aero_low_mach_model",
        "True while the low-speed aerodynamic model carries weight (Mach number below aero.low_mach.mach_high)",
        |o| flag(o.aero_diagnostics.validity.low_mach_model),
    );
    t.status(
        2931,
        "status.aero_extrapolated",
        "True while an aerodynamic correlation is used outside its range: Newtonian model below Mach 3 or outside its table, base-drag correlation below Mach 0.5, linear damping derivatives beyond small rates, the Magnus model outside its theory (status.magnus_extrapolated)",
        |o| flag(o.aero_diagnostics.validity.extrapolated()),
    );
    t.status(
        2925,
        "status.magnus_extrapolated",
        "True while the Magnus model (Vaughn-Reis, thesis 4.2.1) is used outside its theory's range: spin parameter (p d/2V)(L/d) above 2.69 (bounded per aero.magnus.spin_bound), Mach number below 2 (supersonic factor held), body-length Reynolds number below 5e5 (turbulent law in a non-turbulent boundary layer), total angle of attack beyond 0.2 rad (saturated loading); each logged once per crossing",
        |o| flag(o.aero_diagnostics.validity.magnus_extrapolated()),
    );
    t.status(
        2926,
        "status.stability_extrapolated",
        "True while a coefficient feeding the stability.* outputs is extrapolated: the Magnus model outside its theory (status.magnus_extrapolated), the Newtonian model below Mach 3 or clamped, the low-speed model's base drag below Mach 0.5, linear damping derivatives beyond small rates (status.aero_extrapolated), or the user aero table outside its axes (status.aero_table_extrapolated)",
        |o| flag(stability_extrapolated(o)),
    );
    t.status(
        2932,
        "status.aero_rates_beyond_linear",
        "True while the rate-induced incidence at the body ends (|omega_transverse| max(x_cg, L - x_cg) / V) exceeds 0.1 rad, beyond the small-perturbation range of the linear damping derivatives",
        |o| flag(o.aero_diagnostics.validity.rates_beyond_linear),
    );
    t.status(
        2955,
        "status.aero_table_extrapolated",
        "True while the flow state lies outside the Mach, alpha_t or spin axis of the user aero table (aero.model = table, aero.table_extrapolation = clamp): the coefficients are held at the table's edge",
        |o| flag(o.aero_table.is_some_and(|q| q.outside())),
    );
    t.status(
        2910,
        "status.heating_extrapolated",
        "True while a heating correlation is used outside its stated range or clamped (Tauber speed or wall-temperature range, Putz-Bartlett clamp, Park-Bowen fits below 1 atm, 5.2.3 clamp, thesis 5.2.1 at tau < 1); each is also logged once per crossing",
        |o| flag(o.heating.validity.heating_extrapolated()),
    );
    t.status(
        2911,
        "status.surface_above_triple_point",
        "True while the stagnation pressure is above graphite's triple point (thermal.triple_point_pressure): the surface melts rather than sublimes",
        |o| flag(o.heating.above_triple_point),
    );
    t.status(
        2920,
        "status.bl_extrapolated",
        "True while the sidewall boundary layer is used outside its range: Reynolds number outside the skin-friction laws, subsonic free stream or edge Mach number above 20, reference temperature above 3000 K (perfect-gas Sutherland properties); each is also logged once per crossing (with thermal.sidewall)",
        |o| flag(o.sidewall.boundary_layer.validity.extrapolated()),
    );
    t.status(
        2921,
        "status.bl_turbulent",
        "True while the boundary layer transitions to turbulent on the body (thermal.transition_station below the body length; with thermal.sidewall)",
        |o| flag(o.sidewall.boundary_layer.transition_station_m < o.sidewall.body_length_m),
    );
    t.status(
        2912,
        "status.wall_below_ablation_temperature",
        "True while the absorbed heating is below the re-radiation at the ablation temperature: the nose is in radiative equilibrium and does not ablate",
        |o| flag(o.heating.validity.wall_below_ablation_temperature),
    );
    t.fields
}

/// Whether the stability outputs rest on an extrapolated coefficient (`status.stability_extrapolated`).
pub fn stability_extrapolated(o: &Outputs) -> bool {
    o.aero_diagnostics.validity.stability_extrapolated()
        || o.aero_table.is_some_and(|q| q.outside())
}

/// Every output, in declaration order. Identifiers are 2xxx, grouped by tens and hundreds
/// (position 200x and 202x, velocity 201x and 202x, attitude 203x–204x, rates 205x, atmosphere
/// 206x, aerodynamics 21xx, heating 22xx, mass 225x, stability 23xx, control and IMU 24xx,
/// status flags 29xx) and never renumbered.
pub fn output_fields() -> &'static [Field<Outputs>] {
    static FIELDS: OnceLock<Vec<Field<Outputs>>> = OnceLock::new();
    FIELDS.get_or_init(build)
}
