//! Rigid-body equations of motion over a rotating Earth.
//!
//! # Frames
//! * **I** — Earth-centred inertial. Coincides with ECEF at t = 0; the Earth turns about +z at
//!   ω_E, so ECEF = R_z(−ω_E t)·I.
//! * **E** — Earth-centred, Earth-fixed (x to latitude 0/longitude 0, z to the north pole).
//! * **N** — local North-East-Down at the vehicle (geodetic on WGS-84).
//! * **B** — body axes: x forward along the symmetry axis, y to starboard, z down; principal axes.
//! * **F** — the integration frame. For a body with I_y ≠ I_z it is **B**. For an axisymmetric body
//!   (I_y = I_z) it is the *non-rolling* frame of McCoy/Murphy: its x axis is the body axis, but it
//!   does not share the spin: its angular velocity is ω − (ω·x̂)x̂. The body is then at the spin angle
//!   φ_s about x from F. Nothing in the right-hand side then oscillates at the spin rate, so the
//!   step size is set by the nutation/precession and the trajectory, not by p (10³–3·10⁴ rad/s).
//! * **NR** — the non-rolling frame itself (x along the body axis, y and z not rolling, equal to
//!   the body axes at t = 0), for control inputs and outputs ([`control`]); it is F for an
//!   axisymmetric body, and is tracked through φ_s for any body.
//!
//! # State vector (31 components, SI)
//! `[r_I (m, 3), v_I (m/s, 3), q_IF (unit quaternion F→I, scalar first, 4), ω_F (rad/s, 3), φ_s (rad),
//!   r_n (m), m_conv (kg), m_rad (kg), Q_conv (J), Q_rad (J), F_c (N, 3), M_c (N·m, 3),
//!   W_pressure, W_damping, W_Magnus, W_friction, W_control, E_ablated (J)]`
//! where v_I is the inertial velocity, ω_F the body angular velocity relative to inertial space
//! resolved in F, φ_s the body's roll angle relative to the non-rolling frame (φ̇_s = ω_x; when
//! F = NR it is also the angle from F to B), r_n the current nose radius, m_conv/m_rad the mass
//! ablated by convective/radiative heating, Q_conv/Q_rad the heat absorbed by the nose (all
//! constant when heating is off), and F_c/M_c the lagged control force and moment in the control
//! frame (used when the actuator time constants are positive). The current mass is
//! m₀ − m_conv − m_rad; the inertias are held at their initial values (the thesis's mass loss is
//! 0.1 %).
//!
//! # Equations
//! Translational: `dv_I/dt = g(r) + (F_aero + F_control)/m` (Newton in the inertial frame). Expanded in
//! body axes with the Earth's rate this is the thesis's Appendix A (A.2–A.8, with the Coriolis and
//! curvature terms of its §3.1); integrating in I removes the gimbal-lock singularity of A.8 and the
//! approximations of a spherical Earth frame.
//! Rotational (Euler, in F): `I ω̇ = M − Ω_F × (I ω)`, with Ω_F = ω (F = B; thesis A.5 generalised to
//! I_y ≠ I_z) or Ω_F = (0, ω_y, ω_z) (non-rolling). Kinematics: `q̇ = ½ q ⊗ (0, Ω_F)`, `φ̇_s = ω_x`.
//! The quaternion's norm is not forced inside a step: the right-hand side normalises it before use,
//! and outputs use the normalised value.
//!
//! # Energy budget
//! The mechanical energy is taken in the Earth-fixed (rotating) frame E, where still air is at
//! rest ([`RigidBody::mechanical_energy`]):
//! ```text
//! E = ½ m |v_E|² + ½ ω_E'·I ω_E' + m [W(r) − W(r₀)] − ½ Ω·I Ω
//! v_E = v_I − Ω × r (Earth-relative velocity),  ω_E' = ω − Ω (body rate relative to the Earth)
//! W(r) = V_g(r) − ½ |Ω × r|²  (gravitational + centrifugal potential per unit mass, J2 field)
//! ```
//! with Ω the Earth's rotation vector and r₀ the launch position. This is the Jacobi integral
//! `½m|v_I|² + ½ω·Iω + m V_g − Ω·(m r × v_I + I ω)` up to a constant: the Coriolis force does no
//! work, gravity and the centrifugal force are in W, and the torque-free rotation of the rigid
//! body keeps it. Hence (inertias held constant, ablated mass leaving with the vehicle's velocity)
//! ```text
//! dE/dt = F_aero·v_E + M_aero·ω_E' + F_c·v_E + M_c·ω_E' + ṁ (½|v_E|² + W(r) − W(r₀))
//! ```
//! The first two terms are the aerodynamic power (`aero.power`, with v_E = v_air in still air);
//! the states W_pressure … W_friction integrate it by contribution ([`crate::aero::LoadParts`];
//! the α̇ moment counts as damping), W_control the control power, E_ablated the last term
//! (≤ 0 while the vehicle moves faster than it would need to return to the launch geopotential).
//! So `E(t) − E(t₀) = ΣW_aero + W_control + E_ablated` to the integrator's tolerance. With wind
//! the air moves and does work F_aero·v_wind on the vehicle, which is not booked (aero.power is
//! then the power in the air's frame, F_aero·v_air). These states are quadratures of the
//! trajectory: they are excluded from the step-size control so that they do not change it.

pub mod control;

use nalgebra::{Matrix3, Quaternion, SVector, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::aero::dispersion::AeroDispersion;
use crate::aero::{AeroChoice, AeroInput, AeroLoads, AeroModel};
use crate::environment::{
    Atmosphere, AtmosphereModel, AtmosphereSample, EarthModel, GeodeticPoint,
};
use crate::integrator::OdeSystem;
use crate::math::rotation::{c_ei, rot_x};
use crate::thermal::{self, ThermalCondition, ThermalOptions, ThermalState};

/// Dimension of the state vector.
pub const STATE_DIM: usize = 33;
/// The state vector.
pub type StateVector = SVector<f64, STATE_DIM>;

/// Index of the first component of each block in [`StateVector`].
pub mod idx {
    pub const POS: usize = 0;
    pub const VEL: usize = 3;
    pub const QUAT: usize = 6;
    pub const OMEGA: usize = 10;
    pub const SPIN: usize = 13;
    /// Nose radius, m.
    pub const NOSE_RADIUS: usize = 14;
    /// Mass ablated by convective heating, kg.
    pub const MASS_LOST_CONVECTIVE: usize = 15;
    /// Mass ablated by radiative heating, kg.
    pub const MASS_LOST_RADIATIVE: usize = 16;
    /// Convective heat absorbed by the nose, J.
    pub const HEAT_CONVECTIVE: usize = 17;
    /// Radiative heat absorbed by the nose, J.
    pub const HEAT_RADIATIVE: usize = 18;
    /// Lagged control force, control frame, N (3).
    pub const CONTROL_FORCE: usize = 19;
    /// Lagged control moment, control frame, N·m (3).
    pub const CONTROL_MOMENT: usize = 22;
    /// Work of the steady-pressure aerodynamic loads, J.
    pub const WORK_PRESSURE: usize = 25;
    /// Work of the damping moments (C_mq, C_mα̇, rate part of the crossflow moment), J.
    pub const WORK_DAMPING: usize = 26;
    /// Work of the Magnus force and moment, J.
    pub const WORK_MAGNUS: usize = 27;
    /// Work of skin friction and roll damping, J.
    pub const WORK_FRICTION: usize = 28;
    /// Work of the control force and moment, J.
    pub const WORK_CONTROL: usize = 29;
    /// Mechanical energy carried away by the ablated mass, J (≤ 0 in practice).
    pub const ENERGY_ABLATED: usize = 30;
    /// The energy-budget states (quadratures, excluded from the step-size control).
    pub const ENERGY_STATES: std::ops::RangeInclusive<usize> = WORK_PRESSURE..=ENERGY_ABLATED;
    /// Net heat absorbed by the sidewall (cone, cylinder, aft segments), J.
    pub const HEAT_SIDEWALL: usize = 31;
    /// Mass ablated from the sidewall, kg.
    pub const MASS_LOST_SIDEWALL: usize = 32;
}

/// Which integration frame F is used for the attitude.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum AttitudeFrame {
    /// F = body axes (needed when I_y ≠ I_z).
    Body,
    /// F = non-rolling frame (axisymmetric bodies).
    NonRolling,
}

/// Inputs held constant over a communication step (zero-order hold).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ExternalInputs {
    /// Wind velocity relative to the Earth, NED, m/s.
    pub wind_ned_m_s: [f64; 3],
    /// Commanded control force in the control frame ([`control::ControlFrame`]), N.
    pub control_force_n: [f64; 3],
    /// Commanded control moment about the centre of mass in the control frame, N·m.
    pub control_moment_nm: [f64; 3],
}

/// Everything the right-hand side needs besides the state.
#[derive(Debug, Clone)]
pub struct RigidBody {
    pub mass_kg: f64,
    /// Principal inertias (I_x, I_y, I_z), kg·m².
    pub inertia_kg_m2: Vector3<f64>,
    pub frame: AttitudeFrame,
    pub earth: EarthModel,
    pub gravity: bool,
    pub atmosphere: AtmosphereModel,
    pub aero: AeroChoice,
    /// Dispersion factors on the aerodynamic contributions (uncertainty studies; identity by
    /// default), applied to the loads and to the reported coefficients alike.
    pub aero_dispersion: AeroDispersion,
    /// Centre of gravity, m behind the nose tip (where the dispersed centre of pressure is placed
    /// from).
    pub cg_from_nose_m: f64,
    pub inputs: ExternalInputs,
    /// Heating and ablation options (thesis Ch. 5).
    pub thermal: ThermalOptions,
    /// Whether the nose ablates during the flight (thermal.ablation and a blunt nose).
    pub ablating: bool,
    /// Cone half-angle, rad (nose geometry for heating and recession).
    pub cone_half_angle_rad: f64,
    /// Sidewall heating and ablation (None: `thermal.sidewall` off).
    pub sidewall: Option<thermal::sidewall::SidewallHeating>,
    /// Base diameter, m.
    pub diameter_m: f64,
    /// Point-mass (3-DOF) mode: the body axis is held along the air-relative velocity (α_t = 0),
    /// the rotational state is frozen, the aerodynamic force is the zero-incidence axial force
    /// along −v̂ and moments are ignored. For trajectory and heating studies such as the thesis's
    /// α = 0 transit (Ch. 7.1.3).
    pub point_mass: bool,
    /// Control frame, actuators and force point.
    pub control: control::ControlSettings,
    /// Geopotential W(r₀) (gravitational + centrifugal, J/kg) at the launch position: the zero
    /// of the potential energy in [`RigidBody::mechanical_energy`].
    pub geopotential_reference_j_kg: f64,
}

/// The mechanical energy in the Earth-fixed frame and its parts, J (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MechanicalEnergy {
    /// ½ m |v_E|².
    pub translational_j: f64,
    /// ½ (ω − Ω)·I (ω − Ω).
    pub rotational_j: f64,
    /// m [W(r) − W(r₀)] − ½ Ω·I Ω.
    pub potential_j: f64,
}

impl MechanicalEnergy {
    /// The total.
    pub fn total_j(&self) -> f64 {
        self.translational_j + self.rotational_j + self.potential_j
    }
}

/// Everything the equations of motion give at one state: the derivative and the accelerations
/// and applied controls behind it (for outputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    pub dy: StateVector,
    /// Non-gravitational (aerodynamic + control) acceleration in F, m/s² (what an
    /// accelerometer at the cg measures).
    pub specific_force_f_m_s2: Vector3<f64>,
    /// dω_F/dt, rad/s².
    pub omega_dot_f_rad_s2: Vector3<f64>,
    /// Applied control force and moment after limits and lag, control frame, N and N·m.
    pub control_force_n: Vector3<f64>,
    pub control_moment_nm: Vector3<f64>,
    /// The nose heating behind the ablation rates (None when not ablating or for a sharp
    /// nose: [`RigidBody::heating`] then gives it), and the sidewall heating (None with
    /// `thermal.sidewall` off), so that the outputs need not evaluate them again.
    pub heating: Option<ThermalState>,
    pub sidewall: Option<thermal::sidewall::SidewallState>,
}

/// Quantities derived from a state, shared by the right-hand side and the outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// Normalised attitude of F relative to I.
    pub q_if: UnitQuaternion<f64>,
    /// Rotation from body axes to F (about x by φ_s).
    pub c_fb: Matrix3<f64>,
    /// Position in ECEF, m.
    pub r_ecef_m: Vector3<f64>,
    /// Rotation matrix I → E at this time.
    pub c_ei: Matrix3<f64>,
    /// Position on the Earth model (altitude; angles and NED axes on demand).
    pub geodetic: GeodeticPoint,
    pub air: AtmosphereSample,
    /// Air-relative velocity in F, m/s.
    pub v_air_f_m_s: Vector3<f64>,
    /// Earth-relative velocity in ECEF axes, m/s.
    pub v_earth_ecef_m_s: Vector3<f64>,
}

impl RigidBody {
    /// The quantities of [`Kinematics`] at (t, y).
    pub fn kinematics(&self, t: f64, y: &StateVector) -> Kinematics {
        let r_i = y.fixed_rows::<3>(idx::POS).into_owned();
        let v_i = y.fixed_rows::<3>(idx::VEL).into_owned();
        let q_if = UnitQuaternion::from_quaternion(Quaternion::new(
            y[idx::QUAT],
            y[idx::QUAT + 1],
            y[idx::QUAT + 2],
            y[idx::QUAT + 3],
        ));
        let c_fb = match self.frame {
            AttitudeFrame::NonRolling => rot_x(y[idx::SPIN]),
            AttitudeFrame::Body => Matrix3::identity(),
        };
        let we = self.earth.rotation_rate_rad_s;
        let c_ei = c_ei(we, t);
        let r_e = c_ei * r_i;
        let geodetic = self.earth.locate(&r_e);
        let air = self.atmosphere.sample(geodetic.altitude_m);
        let omega_e = Vector3::new(0.0, 0.0, we);
        // Earth-relative velocity, in inertial axes then ECEF axes.
        let v_rel_i = v_i - omega_e.cross(&r_i);
        let v_earth_ecef = c_ei * v_rel_i;
        let w = self.inputs.wind_ned_m_s;
        let v_air_i = if w == [0.0; 3] {
            v_rel_i
        } else {
            let c_en = geodetic.ned_to_ecef();
            v_rel_i - c_ei.transpose() * (c_en * Vector3::new(w[0], w[1], w[2]))
        };
        let v_air_f = q_if.inverse_transform_vector(&v_air_i);
        Kinematics {
            q_if,
            c_fb,
            r_ecef_m: r_e,
            c_ei,
            geodetic,
            air,
            v_air_f_m_s: v_air_f,
            v_earth_ecef_m_s: v_earth_ecef,
        }
    }

    /// Aerodynamic loads (in F) for a state whose kinematics are known.
    pub fn aero_loads(&self, k: &Kinematics, y: &StateVector) -> AeroLoads {
        self.aero_dispersion
            .apply_loads(self.aero.loads(&self.aero_input(k, y)))
    }

    /// The flow state seen by the aerodynamic model.
    pub fn aero_input(&self, k: &Kinematics, y: &StateVector) -> AeroInput {
        let (velocity_air_m_s, angular_velocity_rad_s) = if self.point_mass {
            (
                Vector3::new(k.v_air_f_m_s.norm(), 0.0, 0.0),
                Vector3::zeros(),
            )
        } else {
            (k.v_air_f_m_s, y.fixed_rows::<3>(idx::OMEGA).into_owned())
        };
        AeroInput {
            velocity_air_m_s,
            angular_velocity_rad_s,
            density_kg_m3: k.air.density_kg_m3,
            speed_of_sound_m_s: k.air.speed_of_sound_m_s,
            temperature_k: k.air.temperature_k,
            nose_radius_m: y[idx::NOSE_RADIUS],
        }
    }

    /// Heating at the stagnation region for this state (None for a sharp nose, where the
    /// stagnation-point correlations are singular).
    pub fn heating(&self, k: &Kinematics, y: &StateVector) -> Option<ThermalState> {
        let r_n = y[idx::NOSE_RADIUS];
        if r_n <= 0.0 {
            return None;
        }
        Some(thermal::evaluate(
            &ThermalCondition {
                speed_m_s: k.v_air_f_m_s.norm(),
                density_kg_m3: k.air.density_kg_m3,
                pressure_pa: k.air.pressure_pa,
                temperature_k: k.air.temperature_k,
                nose_radius_m: r_n,
                cone_half_angle_rad: self.cone_half_angle_rad,
            },
            &self.thermal,
        ))
    }

    /// Sidewall heating for this state (None with `thermal.sidewall` off), from the boundary
    /// layer of the aerodynamic loads `loads` of the same state when they carry one (same
    /// options, the body at the current nose radius), else evaluated here.
    pub fn sidewall_heating(
        &self,
        k: &Kinematics,
        loads: &AeroLoads,
    ) -> Option<thermal::sidewall::SidewallState> {
        self.sidewall.as_ref().map(|s| match loads.boundary_layer {
            Some(bl) => s.from_boundary_layer(bl),
            None => s.evaluate(
                k.v_air_f_m_s.norm(),
                k.air.density_kg_m3,
                k.air.temperature_k,
            ),
        })
    }

    /// Current mass, kg (initial mass less the ablated mass).
    #[inline]
    pub fn mass(&self, y: &StateVector) -> f64 {
        self.mass_kg
            - y[idx::MASS_LOST_CONVECTIVE]
            - y[idx::MASS_LOST_RADIATIVE]
            - y[idx::MASS_LOST_SIDEWALL]
    }

    /// dm/dt from a state derivative (≤ 0; the mass states of [`RigidBody::mass`]).
    #[inline]
    pub fn mass_rate(&self, dy: &StateVector) -> f64 {
        -dy[idx::MASS_LOST_CONVECTIVE] - dy[idx::MASS_LOST_RADIATIVE] - dy[idx::MASS_LOST_SIDEWALL]
    }

    /// Geopotential W = V_g − ½|Ω × r|² per unit mass at the inertial position `r_i`, J/kg
    /// (V_g = 0 with gravity off).
    pub fn geopotential(&self, r_i: &Vector3<f64>) -> f64 {
        let omega_e = Vector3::new(0.0, 0.0, self.earth.rotation_rate_rad_s);
        let g = if self.gravity {
            self.earth.gravitational_potential_j_kg(r_i)
        } else {
            0.0
        };
        g - 0.5 * omega_e.cross(r_i).norm_squared()
    }

    /// The Earth's rotation vector resolved in F for the attitude `q_if`, rad/s.
    fn earth_rate_f(&self, q_if: &UnitQuaternion<f64>) -> Vector3<f64> {
        q_if.inverse_transform_vector(&Vector3::new(0.0, 0.0, self.earth.rotation_rate_rad_s))
    }

    /// The mechanical energy of the state (module docs).
    pub fn mechanical_energy(&self, k: &Kinematics, y: &StateVector) -> MechanicalEnergy {
        let r_i = y.fixed_rows::<3>(idx::POS).into_owned();
        let v_i = y.fixed_rows::<3>(idx::VEL).into_owned();
        let omega_e = Vector3::new(0.0, 0.0, self.earth.rotation_rate_rad_s);
        let v_rel = v_i - omega_e.cross(&r_i);
        let m = self.mass(y);
        let i = self.inertia_kg_m2;
        let we_f = self.earth_rate_f(&k.q_if);
        let w_rel = y.fixed_rows::<3>(idx::OMEGA).into_owned() - we_f;
        MechanicalEnergy {
            translational_j: 0.5 * m * v_rel.norm_squared(),
            rotational_j: 0.5
                * (i.x * w_rel.x * w_rel.x + i.y * w_rel.y * w_rel.y + i.z * w_rel.z * w_rel.z),
            potential_j: m * (self.geopotential(&r_i) - self.geopotential_reference_j_kg)
                - 0.5 * (i.x * we_f.x * we_f.x + i.y * we_f.y * we_f.y + i.z * we_f.z * we_f.z),
        }
    }

    /// ω_α̇ = (dv̂/dt) × x̂ in F: the angular rate of the air-relative flow direction seen from the
    /// body, from the inertial acceleration `accel_i` (wind held constant over the step).
    pub fn alpha_dot_rate(
        &self,
        k: &Kinematics,
        y: &StateVector,
        accel_i: &Vector3<f64>,
    ) -> Vector3<f64> {
        let v = k.v_air_f_m_s;
        let speed = v.norm();
        if speed <= 0.0 {
            return Vector3::zeros();
        }
        let v_i = y.fixed_rows::<3>(idx::VEL).into_owned();
        let omega_e = Vector3::new(0.0, 0.0, self.earth.rotation_rate_rad_s);
        let dv_air_i = accel_i - omega_e.cross(&v_i);
        let omega = y.fixed_rows::<3>(idx::OMEGA).into_owned();
        let dv_f = k.q_if.inverse_transform_vector(&dv_air_i) - self.frame_rate(&omega).cross(&v);
        let vh = v / speed;
        let dvh = (dv_f - vh * vh.dot(&dv_f)) / speed;
        dvh.cross(&Vector3::x())
    }

    /// Ω_F × (I ω), in the factored form of Euler's equations, so that a component that vanishes
    /// analytically (the x component when I_y = I_z) is exactly 0 in floating point.
    #[inline]
    pub fn gyroscopic_moment(&self, omega_f: &Vector3<f64>) -> Vector3<f64> {
        let i = self.inertia_kg_m2;
        let w = omega_f;
        match self.frame {
            // Ω = ω.
            AttitudeFrame::Body => Vector3::new(
                (i.z - i.y) * w.y * w.z,
                (i.x - i.z) * w.z * w.x,
                (i.y - i.x) * w.x * w.y,
            ),
            // Ω = (0, ω_y, ω_z).
            AttitudeFrame::NonRolling => {
                Vector3::new((i.z - i.y) * w.y * w.z, i.x * w.x * w.z, -(i.x * w.x * w.y))
            }
        }
    }

    /// Angular velocity of the frame F relative to inertial space, in F.
    #[inline]
    pub fn frame_rate(&self, omega_f: &Vector3<f64>) -> Vector3<f64> {
        match self.frame {
            AttitudeFrame::Body => *omega_f,
            AttitudeFrame::NonRolling => Vector3::new(0.0, omega_f.y, omega_f.z),
        }
    }
}

impl RigidBody {
    /// The equations of motion at (t, y) with the kinematics `k` and aerodynamic loads `loads`
    /// of that state already computed (the outputs reuse them).
    pub fn evaluate(&self, y: &StateVector, k: &Kinematics, loads: &AeroLoads) -> Evaluation {
        let c = &self.control;
        // Applied controls in the control frame: clipped, then lagged.
        let f_state = y.fixed_rows::<3>(idx::CONTROL_FORCE).into_owned();
        let m_state = y.fixed_rows::<3>(idx::CONTROL_MOMENT).into_owned();
        let (f_ctl, f_rate) = control::actuator(
            control::clip(self.inputs.control_force_n, &c.force_limit_n),
            f_state,
            c.force_time_constant_s,
        );
        let (m_ctl, m_rate) = control::actuator(
            control::clip(self.inputs.control_moment_nm, &c.moment_limit_nm),
            m_state,
            c.moment_time_constant_s,
        );
        let c_if = k.q_if.to_rotation_matrix().into_inner();
        let to_f = if f_ctl == Vector3::zeros() && m_ctl == Vector3::zeros() {
            Matrix3::identity()
        } else {
            control::control_to_f(c.frame, &k.c_fb, y[idx::SPIN], &c_if, &k.c_ei, || {
                k.geodetic.ned_to_ecef()
            })
        };
        let control_f = to_f * f_ctl;
        let mut control_moment_f = to_f * m_ctl;
        if c.force_point == control::ForcePoint::ThrusterStation {
            // r from the cg to the station, along the body axis (the same x̂ in B and F).
            let r = Vector3::new(c.cg_from_nose_m - c.thruster_station_m, 0.0, 0.0);
            control_moment_f += r.cross(&control_f);
        }
        let mut moment_f = loads.moment_nm + control_moment_f;

        let r_i = y.fixed_rows::<3>(idx::POS).into_owned();
        let specific_force_f = if self.point_mass {
            // Zero-incidence axial force along −v̂ (loads.force_n.x = −q∞ S C_A(0)).
            let speed = k.v_air_f_m_s.norm();
            let drag_f = if speed > 0.0 {
                k.v_air_f_m_s * (loads.force_n.x / speed)
            } else {
                Vector3::zeros()
            };
            (drag_f + control_f) / self.mass(y)
        } else {
            (loads.force_n + control_f) / self.mass(y)
        };
        let mut accel_i = c_if * specific_force_f;
        if self.gravity {
            // J2 is symmetric about the polar axis, shared by I and E: evaluate in I directly.
            accel_i += self.earth.gravitation(&r_i);
        }
        let alpha_dot_moment_f = if loads.alpha_dot_gain_nm_s != 0.0 {
            loads.alpha_dot_gain_nm_s * self.alpha_dot_rate(k, y, &accel_i)
        } else {
            Vector3::zeros()
        };
        moment_f += alpha_dot_moment_f;

        let omega = y.fixed_rows::<3>(idx::OMEGA).into_owned();
        let inertia = self.inertia_kg_m2;
        let big_omega = if self.point_mass {
            Vector3::zeros()
        } else {
            self.frame_rate(&omega)
        };
        let omega_dot = if self.point_mass {
            Vector3::zeros()
        } else {
            (moment_f - self.gyroscopic_moment(&omega)).component_div(&inertia)
        };
        // Quaternion kinematics on the raw (unnormalised) state: q̇ = ½ q ⊗ (0, Ω).
        let q = Quaternion::new(
            y[idx::QUAT],
            y[idx::QUAT + 1],
            y[idx::QUAT + 2],
            y[idx::QUAT + 3],
        );
        let q_dot = q * Quaternion::from_imag(big_omega) * 0.5;

        let mut dy = StateVector::zeros();
        dy.fixed_rows_mut::<3>(idx::POS)
            .copy_from(&y.fixed_rows::<3>(idx::VEL));
        dy.fixed_rows_mut::<3>(idx::VEL).copy_from(&accel_i);
        dy[idx::QUAT] = q_dot.w;
        dy[idx::QUAT + 1] = q_dot.i;
        dy[idx::QUAT + 2] = q_dot.j;
        dy[idx::QUAT + 3] = q_dot.k;
        dy.fixed_rows_mut::<3>(idx::OMEGA).copy_from(&omega_dot);
        // The body's roll angle relative to the non-rolling frame.
        dy[idx::SPIN] = if self.point_mass { 0.0 } else { omega.x };
        let heating = if self.ablating {
            self.heating(k, y)
        } else {
            None
        };
        if let Some(h) = &heating {
            dy[idx::NOSE_RADIUS] = h.nose_radius_rate_m_s;
            dy[idx::MASS_LOST_CONVECTIVE] = h.mass_loss_rate_convective_kg_s;
            dy[idx::MASS_LOST_RADIATIVE] = h.mass_loss_rate_radiative_kg_s;
            dy[idx::HEAT_CONVECTIVE] = h.heat_rate_convective_w;
            dy[idx::HEAT_RADIATIVE] = h.heat_rate_radiative_w;
        }
        let sidewall = self.sidewall_heating(k, loads);
        if let Some(s) = &sidewall {
            dy[idx::HEAT_SIDEWALL] = s.boundary_layer.net_heat_rate_w;
            dy[idx::MASS_LOST_SIDEWALL] = s.mass_loss_rate_kg_s;
        }
        dy.fixed_rows_mut::<3>(idx::CONTROL_FORCE)
            .copy_from(&f_rate);
        dy.fixed_rows_mut::<3>(idx::CONTROL_MOMENT)
            .copy_from(&m_rate);

        // Energy budget (module docs): powers in the Earth-fixed frame.
        let we_f = self.earth_rate_f(&k.q_if);
        let omega_e = Vector3::new(0.0, 0.0, self.earth.rotation_rate_rad_s);
        let v_rel_i = y.fixed_rows::<3>(idx::VEL).into_owned() - omega_e.cross(&r_i);
        let v_rel_f = k.q_if.inverse_transform_vector(&v_rel_i);
        let p = &loads.parts;
        let (w_pressure, w_damping, w_magnus, w_friction, w_control) = if self.point_mass {
            // Only the axial force acts, along −v̂ (see specific_force_f): F·v = F_x |v|.
            let speed = k.v_air_f_m_s.norm();
            (
                p.pressure.force_n.x * speed,
                p.damping.force_n.x * speed,
                p.magnus.force_n.x * speed,
                p.friction.force_n.x * speed,
                control_f.dot(&v_rel_f),
            )
        } else {
            let w_rel = omega - we_f;
            let v = &k.v_air_f_m_s;
            (
                p.pressure.power_w(v, &w_rel),
                p.damping.power_w(v, &w_rel) + alpha_dot_moment_f.dot(&w_rel),
                p.magnus.power_w(v, &w_rel),
                p.friction.power_w(v, &w_rel),
                control_f.dot(&v_rel_f) + control_moment_f.dot(&w_rel),
            )
        };
        dy[idx::WORK_PRESSURE] = w_pressure;
        dy[idx::WORK_DAMPING] = w_damping;
        dy[idx::WORK_MAGNUS] = w_magnus;
        dy[idx::WORK_FRICTION] = w_friction;
        dy[idx::WORK_CONTROL] = w_control;
        let mdot = self.mass_rate(&dy);
        dy[idx::ENERGY_ABLATED] = if mdot != 0.0 {
            mdot * (0.5 * v_rel_i.norm_squared() + self.geopotential(&r_i)
                - self.geopotential_reference_j_kg)
        } else {
            0.0
        };
        Evaluation {
            dy,
            specific_force_f_m_s2: specific_force_f,
            omega_dot_f_rad_s2: omega_dot,
            control_force_n: f_ctl,
            control_moment_nm: m_ctl,
            heating,
            sidewall,
        }
    }
}

impl OdeSystem<STATE_DIM> for RigidBody {
    fn derivative(&self, t: f64, y: &StateVector) -> StateVector {
        let k = self.kinematics(t, y);
        let loads = self.aero_loads(&k, y);
        self.evaluate(y, &k, &loads).dy
    }
}
