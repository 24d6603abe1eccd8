//! The executive: a validated configuration ([`crate::config::Parameters`]) → the models,
//! assembled once ([`assemble`]) → the initial state ([`initial`]) → `step_to(t)` with the
//! events of a step ([`events`]: ground impact, tumbling) → the outputs ([`outputs`]).
//! Knows nothing of FMI.
//!
//! ```
//! use hyperspin::aero::AeroModelKind;
//! use hyperspin::config::Parameters;
//! use hyperspin::sim::Simulator;
//! let mut p = Parameters::default();
//! p.aero.model = AeroModelKind::Vacuum;
//! let mut sim = Simulator::new(p, 0.0).unwrap();
//! sim.step_to(1.0).unwrap();
//! assert!(sim.outputs().altitude_m > 3000.0);
//! ```

pub mod assemble;
pub mod events;
pub mod initial;
pub mod outputs;

use std::sync::Arc;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::aero::surface::PressureTable;
use crate::aero::user_table::{TableExtrapolation, TableQuery};
use crate::aero::AeroChoice;
use crate::choice::Choice;
use crate::config::{EffectiveMass, ParameterError, Parameters};
use crate::dynamics::{idx, AttitudeFrame, ExternalInputs, RigidBody, StateVector, STATE_DIM};
use crate::environment::GroundReference;
use crate::integrator::{self, Control, IntegrationError, SolverSettings, StepStatistics};
use crate::vehicle::BodyShape;

pub use outputs::{output_fields, Outputs};

/// Failures during a step.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimError {
    /// The solver gave up; `cause` names what limited the step and the settings behind it.
    #[error("{error}; {cause}")]
    Integration {
        error: IntegrationError,
        cause: String,
    },
    #[error("requested end time {requested_s} s is before the current time {current_s} s")]
    Backwards { requested_s: f64, current_s: f64 },
    #[error("the simulation has terminated (ground impact at t = {time_s} s); reset to run again")]
    Terminated { time_s: f64 },
    /// The flow left the user aero table with `aero.table_extrapolation = error`; the state is
    /// the one before the step.
    #[error("aero.table_extrapolation = error: at t = {time_s} s the flow state left the aero table {file}: {what}; the step is refused (restore an FMU state, or use aero.table_extrapolation = clamp or a larger table)")]
    OutsideAeroTable {
        time_s: f64,
        file: String,
        what: String,
    },
}

/// How a step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// Reached the requested time.
    Completed,
    /// Stopped early at ground impact, at `time_s`.
    Impact { time_s: f64 },
}

/// Serde for the state array (serde derives arrays up to 32 elements only): a sequence of
/// exactly [`STATE_DIM`] numbers.
mod state_array {
    use super::STATE_DIM;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(y: &[f64; STATE_DIM], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(y.iter())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; STATE_DIM], D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        let n = v.len();
        v.try_into().map_err(|_| {
            serde::de::Error::custom(format!(
                "the state has {n} components, expected {STATE_DIM}"
            ))
        })
    }
}

/// The integrated state and the solver memory: everything that changes during a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunState {
    pub time_s: f64,
    #[serde(with = "state_array")]
    pub y: [f64; STATE_DIM],
    /// Step size proposed by the last adaptive step (0: none yet), s.
    pub h_next_s: f64,
    pub impact: bool,
    pub tumbling: bool,
    pub stats: StepStatistics,
    /// The right-hand side at the end of the last accepted Dormand–Prince step (its last stage),
    /// reused as the first stage of the next step when it is the evaluation at exactly this
    /// state and time and nothing else it depends on has changed (inputs, aerodynamic
    /// parameters: the simulator drops it then). Part of the solver memory, so a restored FMU
    /// state continues bit-identically. Absent in states saved before it existed.
    #[serde(default)]
    pub fsal: Option<FsalStage>,
}

/// A right-hand side evaluated at (`time_s`, `y`): `derivative` = f(time_s, y).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FsalStage {
    /// Time of the evaluation, s.
    pub time_s: f64,
    /// State of the evaluation.
    #[serde(with = "state_array")]
    pub y: [f64; STATE_DIM],
    /// The right-hand side there (units of each state component per second).
    #[serde(with = "state_array")]
    pub derivative: [f64; STATE_DIM],
    /// The inputs it was evaluated with (it is reused only with the same inputs, bit for bit).
    pub inputs: ExternalInputs,
}

impl FsalStage {
    fn from_stage(s: &integrator::Stage<STATE_DIM>, inputs: ExternalInputs) -> Self {
        Self {
            time_s: s.t,
            y: s.y.into(),
            derivative: s.f.into(),
            inputs,
        }
    }

    fn to_stage(&self) -> integrator::Stage<STATE_DIM> {
        integrator::Stage {
            t: self.time_s,
            y: StateVector::from(self.y),
            f: StateVector::from(self.derivative),
        }
    }
}

impl RunState {
    /// Whether this can be a state of a run: finite values, a unit quaternion, a nose
    /// radius that is not negative (0: a sharp cone), non-negative ablated mass and absorbed heat, a usable step proposal. Says which
    /// value is wrong.
    pub fn check(&self) -> Result<(), String> {
        if !self.time_s.is_finite() {
            return Err(format!("run time {} is not finite", self.time_s));
        }
        if let Some(i) = self.y.iter().position(|v| !v.is_finite()) {
            return Err(format!("state component {i} = {} is not finite", self.y[i]));
        }
        let q = &self.y[idx::QUAT..idx::QUAT + 4];
        let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
        if (norm - 1.0).abs() > 1e-6 {
            return Err(format!("the attitude quaternion has norm {norm}, not 1"));
        }
        let r = self.y[..3].iter().map(|c| c * c).sum::<f64>().sqrt();
        if r < 1e6 {
            return Err(format!("the position is {r} m from the Earth's centre"));
        }
        if self.y[idx::NOSE_RADIUS] < 0.0 {
            return Err(format!(
                "nose radius {} m is negative",
                self.y[idx::NOSE_RADIUS]
            ));
        }
        for (i, what) in [
            (idx::MASS_LOST_CONVECTIVE, "convectively ablated mass"),
            (idx::MASS_LOST_RADIATIVE, "radiatively ablated mass"),
            (idx::MASS_LOST_SIDEWALL, "sidewall ablated mass"),
        ] {
            if self.y[i] < 0.0 {
                return Err(format!("{what} {} kg is negative", self.y[i]));
            }
        }
        if !(self.h_next_s.is_finite() && self.h_next_s >= 0.0) {
            return Err(format!(
                "step proposal {} s is not a finite step >= 0",
                self.h_next_s
            ));
        }
        if let Some(f) = &self.fsal {
            let u = &f.inputs;
            let all_finite = f.time_s.is_finite()
                && f.y
                    .iter()
                    .chain(&f.derivative)
                    .chain(&u.wind_ned_m_s)
                    .chain(&u.control_force_n)
                    .chain(&u.control_moment_nm)
                    .all(|v| v.is_finite());
            if !all_finite {
                return Err("the stored right-hand side (fsal) is not finite".into());
            }
        }
        Ok(())
    }
}

/// The simulator: the assembled models, the solver settings and the run state.
#[derive(Debug, Clone)]
pub struct Simulator {
    params: Parameters,
    /// The body geometry, built once from the parameters.
    shape: BodyShape,
    /// The mass properties in use.
    mass: EffectiveMass,
    body: RigidBody,
    settings: SolverSettings,
    atol_scale: StateVector,
    state: RunState,
    /// The reference geodesic of downrange and crossrange.
    reference: GroundReference,
}

impl Simulator {
    /// Build a simulator at t = `start_time_s` from the parameters (validated here).
    pub fn new(params: Parameters, start_time_s: f64) -> Result<Self, ParameterError> {
        Self::build(params, start_time_s, None)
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

    fn build(
        params: Parameters,
        start_time_s: f64,
        table: Option<&Arc<PressureTable>>,
    ) -> Result<Self, ParameterError> {
        params.validate()?;
        let shape = params.body_shape()?;
        let mass = params.mass_properties(&shape)?;
        let inertia = Vector3::from(mass.inertia_kg_m2);
        let axisymmetric = (inertia.y - inertia.z).abs() <= 1e-12 * inertia.y.max(inertia.z);
        let earth = params.environment.earth.model();
        let body = RigidBody {
            mass_kg: mass.mass_kg,
            inertia_kg_m2: inertia,
            frame: if axisymmetric {
                AttitudeFrame::NonRolling
            } else {
                AttitudeFrame::Body
            },
            earth,
            gravity: params.environment.gravity,
            atmosphere: assemble::atmosphere(&params),
            aero: assemble::aero_model(&params, &shape, &mass, table),
            aero_dispersion: params.aero.dispersion,
            cg_from_nose_m: mass.cg_from_nose_m,
            inputs: ExternalInputs::default(),
            thermal: params.thermal,
            ablating: assemble::ablating(&params, &shape),
            cone_half_angle_rad: shape.cone_half_angle_rad,
            sidewall: assemble::sidewall(&params, &shape),
            diameter_m: shape.diameter_m,
            point_mass: params.point_mass,
            control: assemble::control(&params, &mass),
            geopotential_reference_j_kg: 0.0,
        };
        let y0 = initial::initial_state(&params, &earth, shape.nose_radius_m, start_time_s);
        let mut body = body;
        body.geopotential_reference_j_kg =
            body.geopotential(&y0.fixed_rows::<3>(idx::POS).into_owned());
        let mut atol_scale = StateVector::from_element(1.0);
        // Absolute scales: 1 m, 1 m/s, 1 (quaternion), 1 rad/s, 1 rad; 1 mm of nose radius,
        // 1 g of ablated mass, 1 J of absorbed heat.
        atol_scale[idx::NOSE_RADIUS] = 1e-3;
        atol_scale[idx::MASS_LOST_CONVECTIVE] = 1e-3;
        atol_scale[idx::MASS_LOST_RADIATIVE] = 1e-3;
        atol_scale[idx::MASS_LOST_SIDEWALL] = 1e-3;
        // The sidewall heat load is a quadrature of the trajectory (as the energy states).
        atol_scale[idx::HEAT_SIDEWALL] = f64::INFINITY;
        // The energy-budget states are quadratures of the trajectory: no step-size control
        // (an infinite scale removes a component from the error norm, see the integrator).
        for i in idx::ENERGY_STATES {
            atol_scale[i] = f64::INFINITY;
        }
        let settings = assemble::solver_settings(&params);
        let reference = assemble::ground_reference(&params, &earth);
        let mut sim = Self {
            params,
            shape,
            mass,
            body,
            settings,
            atol_scale,
            state: RunState {
                time_s: start_time_s,
                y: y0.into(),
                h_next_s: 0.0,
                impact: false,
                tumbling: false,
                stats: StepStatistics::default(),
                fsal: None,
            },
            reference,
        };
        sim.state.tumbling = sim.outputs().alpha_total_rad > sim.params.tumble_threshold_rad;
        Ok(sim)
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

    /// The body geometry of the run.
    pub fn shape(&self) -> &BodyShape {
        &self.shape
    }

    /// The mass properties in use (mass, cg, inertias).
    pub fn mass_properties(&self) -> &EffectiveMass {
        &self.mass
    }

    pub fn rigid_body(&self) -> &RigidBody {
        &self.body
    }

    pub fn state(&self) -> &RunState {
        &self.state
    }

    /// Replace the run state (FMU state restore). The parameters must be those the state was
    /// made with (its stored right-hand side, [`RunState::fsal`], assumes them; it is used only
    /// with the inputs it was evaluated with).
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
            self.state.fsal = None;
            let table = self.pressure_table().cloned();
            self.body.aero =
                assemble::aero_model(&self.params, &self.shape, &self.mass, table.as_ref());
        }
        self.settings = assemble::solver_settings(&self.params);
        self.state.h_next_s = self.state.h_next_s.min(self.settings.max_step_s);
        Ok(())
    }

    /// Set the inputs held over the following steps.
    /// The stored right-hand side (the solver's FSAL stage) is dropped when the inputs change
    /// (bit for bit: setting the same values keeps it).
    pub fn set_inputs(&mut self, inputs: ExternalInputs) {
        if !same_bits(&self.body.inputs, &inputs) {
            self.state.fsal = None;
        }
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
        let tumble = self.params.tumble_threshold_rad;
        let mut h_next = self.state.h_next_s;
        let mut stats = self.state.stats;
        let mut fsal = self
            .state
            .fsal
            .take()
            .filter(|f| same_bits(&f.inputs, &self.body.inputs))
            .map(|f| f.to_stage());
        // With aero.table_extrapolation = error every accepted step is checked against the
        // user table's axes.
        let table_strict = matches!(body.aero, AeroChoice::Table(_))
            && self.params.aero_table.extrapolation == TableExtrapolation::Refuse;
        let mut left_table: Option<(f64, TableQuery)> = None;
        let (t, y) = integrator::integrate_fsal(
            body,
            &settings,
            &self.atol_scale,
            t0,
            y0,
            t_end_s,
            &mut h_next,
            &mut stats,
            &mut fsal,
            |step| {
                let k1 = body.kinematics(step.t1, step.y1);
                if k1.geodetic.altitude_m < 0.0 {
                    impact = Some(events::locate_impact(
                        body, &settings, step.t0, step.y0, step.t1, step.y1,
                    ));
                    return Control::Stop;
                }
                if !tumbling && !body.point_mass && outputs::alpha_total(&k1) > tumble {
                    tumbling = true;
                }
                if table_strict {
                    if let Some(q) = body.aero.table_query(&body.aero_input(&k1, step.y1)) {
                        if q.outside() {
                            left_table = Some((step.t1, q));
                            return Control::Stop;
                        }
                    }
                }
                Control::Continue
            },
        )
        .map_err(|error| SimError::Integration {
            cause: self.explain(&error),
            error,
        })?;
        if let Some((time_s, q)) = left_table {
            return Err(self.outside_table_error(time_s, &q));
        }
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
        self.state.fsal = fsal
            .as_ref()
            .map(|f| FsalStage::from_stage(f, self.body.inputs));
        Ok(StepOutcome::Completed)
    }

    /// What limited the step of a failed integration, in terms of the parameters and inputs
    /// that drive that part of the state.
    fn explain(&self, e: &IntegrationError) -> String {
        let u = &self.body.inputs;
        let p = &self.params;
        let v3 = |v: [f64; 3]| format!("({}, {}, {})", v[0], v[1], v[2]);
        let Some(i) = e.component() else {
            return format!(
                "solver.method = {}, solver.max_step = {} s",
                p.solver.method.name(),
                p.solver.max_step_s
            );
        };
        let what = match i {
            0..=5 => format!(
                "the translation (state {}) limits the step: control.force_x/y/z = {} N on vehicle.mass = {} kg, wind.* = {} m/s",
                if i < 3 { "position" } else { "velocity" },
                v3(u.control_force_n),
                self.mass.mass_kg,
                v3(u.wind_ned_m_s)
            ),
            6..=13 => format!(
                "the rotation (state {}) limits the step: control.moment_x/y/z = {} N.m, inertias ({}, {}, {}) kg.m2, initial body rates {} rad/s",
                match i {
                    6..=9 => "attitude quaternion",
                    10..=12 => "angular velocity",
                    _ => "roll angle",
                },
                v3(u.control_moment_nm),
                self.mass.inertia_kg_m2[0],
                self.mass.inertia_kg_m2[1],
                self.mass.inertia_kg_m2[2],
                v3(p.initial.body_rates_rad_s)
            ),
            idx::NOSE_RADIUS..=idx::HEAT_RADIATIVE => format!(
                "the ablation (state {}) limits the step: thermal.heat_of_ablation = {} J/kg sets the mass-loss rate (heat flux / heat of ablation), thermal.nose_density = {} kg/m3",
                match i {
                    idx::NOSE_RADIUS => "nose radius",
                    idx::MASS_LOST_CONVECTIVE | idx::MASS_LOST_RADIATIVE => "ablated mass",
                    _ => "absorbed heat",
                },
                p.thermal.heat_of_ablation_j_kg,
                p.thermal.nose_density_kg_m3
            ),
            _ if i < idx::CONTROL_MOMENT => format!(
                "the force actuator lag limits the step: control.force_time_constant = {} s",
                p.control.force_time_constant_s
            ),
            idx::HEAT_SIDEWALL | idx::MASS_LOST_SIDEWALL => format!(
                "the sidewall ablation (state {i}) limits the step: thermal.heat_of_ablation = {} J/kg sets the sidewall mass-loss rate (thermal.sidewall = false removes it)",
                p.thermal.heat_of_ablation_j_kg
            ),
            _ if i < idx::WORK_PRESSURE => format!(
                "the moment actuator lag limits the step: control.moment_time_constant = {} s",
                p.control.moment_time_constant_s
            ),
            _ => format!(
                "the energy bookkeeping (state {i}) limits the step: solver.method = {}, solver.max_step = {} s",
                p.solver.method.name(),
                p.solver.max_step_s
            ),
        };
        format!(
            "{what} (solver.relative_tolerance = {})",
            p.solver.relative_tolerance
        )
    }

    /// Where the current flow state falls in the user aero table (None for the other models).
    pub fn table_query(&self) -> Option<TableQuery> {
        let y = StateVector::from(self.state.y);
        let k = self.body.kinematics(self.state.time_s, &y);
        self.body.aero.table_query(&self.body.aero_input(&k, &y))
    }

    /// What a query outside the user aero table left, as text ("" when inside or no table).
    pub fn table_outside_text(&self, q: &TableQuery) -> String {
        self.params
            .aero_table
            .source
            .as_ref()
            .map(|s| s.table().outside_text(q))
            .unwrap_or_default()
    }

    fn outside_table_error(&self, time_s: f64, q: &TableQuery) -> SimError {
        SimError::OutsideAeroTable {
            time_s,
            file: self
                .params
                .aero_table
                .source
                .as_ref()
                .map_or_else(String::new, |s| format!("\"{}\"", s.name())),
            what: self.table_outside_text(q),
        }
    }

    /// Outputs at the current state.
    pub fn outputs(&self) -> Outputs {
        let mut o = self.outputs_deferred();
        self.fill_ground_track(&mut o);
        o
    }

    /// [`Self::outputs`] without the ground track: `downrange_m` and `crossrange_m` are NaN until
    /// [`Self::fill_ground_track`] (a geodesic foot-point problem, the costliest output, which
    /// nothing else needs: the FMU computes it at the first read of either).
    pub fn outputs_deferred(&self) -> Outputs {
        let y = StateVector::from(self.state.y);
        let mut o = outputs::compute(
            &self.body,
            self.state.time_s,
            &y,
            self.state.impact,
            self.state.tumbling,
        );
        o.structure = outputs::structure_now(&self.params.structure, &self.shape, &o);
        o
    }

    /// Downrange and crossrange of `o` (outputs of this simulator) from its reference geodesic.
    pub fn fill_ground_track(&self, o: &mut Outputs) {
        outputs::ground_track(&self.reference, o);
    }
}

/// Whether two input sets are equal bit for bit (the destructuring names every field, so a new
/// input cannot be forgotten here).
fn same_bits(a: &ExternalInputs, b: &ExternalInputs) -> bool {
    let flat = |u: &ExternalInputs| {
        let ExternalInputs {
            wind_ned_m_s,
            control_force_n,
            control_moment_nm,
        } = *u;
        let mut v = [0u64; 9];
        for (o, x) in v.iter_mut().zip(
            wind_ned_m_s
                .iter()
                .chain(&control_force_n)
                .chain(&control_moment_nm),
        ) {
            *o = x.to_bits();
        }
        v
    };
    flat(a) == flat(b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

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
    fn output_identifiers_are_unique_and_in_the_output_block() {
        let mut ids: Vec<u32> = output_fields().iter().map(|f| f.id).collect();
        assert!(ids.iter().all(|&i| (2000..3000).contains(&i)));
        let n = ids.len();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), n);
    }
}
