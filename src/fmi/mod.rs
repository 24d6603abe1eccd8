//! HyperSpin behind the FMI interface: the variable table ([`variables`]), the model that the
//! version-neutral instance core of [`fmi_glue`] drives ([`HyperSpin`], safe Rust), and the
//! export of the C functions (`exports`, the only module that allows `unsafe`: one macro
//! invocation, the code lives once in `fmi_glue::fmi2`).
//!
//! The instance core owns the state machine, the experiment, the set rules and the log; this
//! model owns the parameters, the inputs and the [`Simulator`], and reports the model's own
//! events (initialization, tumbling, heating- and aerodynamic-validity crossings, ground impact).

mod exports;
pub mod probe;
pub mod variables;

use crate::validity::RangeFlags;
use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use fmi_glue::{Context, DefaultExperiment, Model, ModelInfo, StepError, StepOutcome, Variable};

use crate::aero::user_table::{Side, TableExtrapolation, TableQuery};
use crate::aero::Validity as AeroValidity;
use crate::config::fields::fmt_number;
use crate::config::{
    derived_fields, input_fields, parameter_fields, text_parameter_fields, Parameters,
};
use crate::dynamics::ExternalInputs;
use crate::sim::{output_fields, Outputs, RunState, SimError, Simulator, StepOutcome as SimStep};
use crate::thermal::Validity;
use variables::{accesses, table, Access};

/// Model identifier (the shared-library name inside the FMU).
pub const MODEL_IDENTIFIER: &str = "HyperSpin";

/// Descriptions of the four declared log categories.
const CATEGORY_DESCRIPTIONS: [&str; 4] = [
    "Calls that return fmi2Error or fmi2Fatal, with the reason",
    "Calls that return fmi2Warning or fmi2Discard, and model-validity warnings",
    "Events: initialization, tumbling onset, ground impact",
    "Details of the FMI calls (experiment setup, state save/restore)",
];

/// The interface of the HyperSpin FMU, built once from the variable table.
pub fn model_info() -> &'static ModelInfo {
    static INFO: OnceLock<ModelInfo> = OnceLock::new();
    INFO.get_or_init(|| {
        ModelInfo::new(
            "HyperSpin",
            MODEL_IDENTIFIER,
            "6-DOF atmospheric transit of a hypersonic, axisymmetric, spin-stabilized vehicle over a rotating Earth (after Kaloupis)",
            env!("CARGO_PKG_VERSION"),
            table().iter().map(|r| r.var.clone()).collect(),
            variables::enumeration_types(),
            CATEGORY_DESCRIPTIONS,
            Some(DefaultExperiment {
                start_time_s: 0.0,
                stop_time_s: 60.0,
                step_size_s: 0.01,
            }),
            include_str!("../../docs/model.html"),
        )
        .and_then(|info| info.with_arrays(variables::fmi3_arrays()))
        .unwrap_or_else(|e| panic!("the HyperSpin variable table is inconsistent: {e}"))
    })
}

/// The GUID of this build's interface.
pub fn guid() -> &'static str {
    model_info().guid()
}

/// The FMI 2.0 `modelDescription.xml`.
pub fn model_description_xml() -> String {
    model_info().fmi2_model_description()
}

/// `documentation/index.html`.
pub fn documentation_html() -> String {
    model_info().documentation_html()
}

/// The variable groups of the OSP model description (`HyperSpin_OspModelDescription.xml`).
pub const OSP_GROUPS: &[fmi_glue::VariableGroup] = &[
    fmi_glue::VariableGroup {
        name: "position",
        variables: &[
            "position.altitude",
            "position.latitude",
            "position.longitude",
            "position.ecef_x",
            "position.ecef_y",
            "position.ecef_z",
            "position.eci_x",
            "position.eci_y",
            "position.eci_z",
            "position.downrange",
            "position.crossrange",
        ],
    },
    fmi_glue::VariableGroup {
        name: "velocity",
        variables: &[
            "velocity.airspeed",
            "velocity.mach",
            "velocity.dynamic_pressure",
            "velocity.flight_path_angle",
            "velocity.heading",
            "velocity.north",
            "velocity.east",
            "velocity.down",
            "velocity.ecef_x",
            "velocity.ecef_y",
            "velocity.ecef_z",
            "velocity.eci_x",
            "velocity.eci_y",
            "velocity.eci_z",
        ],
    },
    fmi_glue::VariableGroup {
        name: "attitude",
        variables: &[
            "attitude.phi",
            "attitude.theta",
            "attitude.psi",
            "attitude.q_w",
            "attitude.q_x",
            "attitude.q_y",
            "attitude.q_z",
            "attitude.alpha",
            "attitude.beta",
            "attitude.alpha_total",
            "attitude.alpha_nonrolling",
            "attitude.beta_nonrolling",
            "attitude.roll_angle",
        ],
    },
    fmi_glue::VariableGroup {
        name: "rates",
        variables: &[
            "rates.p",
            "rates.q",
            "rates.r",
            "imu.angular_acceleration_x",
            "imu.angular_acceleration_y",
            "imu.angular_acceleration_z",
        ],
    },
    fmi_glue::VariableGroup {
        name: "loads",
        variables: &[
            "imu.specific_force_x",
            "imu.specific_force_y",
            "imu.specific_force_z",
            "loads.axial_load_factor",
            "loads.lateral_load_factor",
            "aero.force_x",
            "aero.force_y",
            "aero.force_z",
            "aero.moment_x",
            "aero.moment_y",
            "aero.moment_z",
        ],
    },
    fmi_glue::VariableGroup {
        name: "control",
        variables: &[
            "control.force_x",
            "control.force_y",
            "control.force_z",
            "control.moment_x",
            "control.moment_y",
            "control.moment_z",
        ],
    },
    fmi_glue::VariableGroup {
        name: "control_applied",
        variables: &[
            "control.applied.force_x",
            "control.applied.force_y",
            "control.applied.force_z",
            "control.applied.moment_x",
            "control.applied.moment_y",
            "control.applied.moment_z",
        ],
    },
    // The feedback and the command of the example AttitudeController, in its order.
    fmi_glue::VariableGroup {
        name: "attitude_feedback",
        variables: &[
            "attitude.alpha",
            "attitude.beta",
            "rates.q",
            "rates.r",
            "velocity.dynamic_pressure",
            "aero.cm_alpha",
        ],
    },
    fmi_glue::VariableGroup {
        name: "control_moment_yz",
        variables: &["control.moment_y", "control.moment_z"],
    },
];

/// `HyperSpin_OspModelDescription.xml` for OSP tools (libcosim).
pub fn osp_model_description() -> String {
    model_info()
        .osp_model_description(OSP_GROUPS)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The parameters the README lists as the key ones, in its order.
pub const README_PARAMETERS: &[&str] = &[
    "vehicle.mass",
    "vehicle.diameter",
    "vehicle.length_to_diameter",
    "vehicle.nose_radius_ratio",
    "vehicle.cone_half_angle",
    "vehicle.cg_to_length",
    "initial.altitude",
    "initial.speed",
    "initial.flight_path_angle",
    "initial.heading",
    "initial.angle_of_attack",
    "initial.roll_rate",
    "thermal.ablation",
    "thermal.radiation",
    "aero.table_file",
    "solver.relative_tolerance",
    "solver.max_step",
];

/// The outputs the README lists as the key ones, in its order.
pub const README_OUTPUTS: &[&str] = &[
    "position.altitude",
    "position.latitude",
    "position.longitude",
    "velocity.airspeed",
    "velocity.mach",
    "attitude.alpha_total",
    "rates.p",
    "aero.cm_alpha",
    "thermal.q_convective",
    "thermal.q_radiative",
    "thermal.mass_lost",
    "stability.gyroscopic",
    "stability.dynamic",
    "stability.margin",
    "status.tumbling",
    "status.impact",
];

/// The README's generated tables (key parameters, every switch with its items, key outputs),
/// from the variable table; `tests/readme.rs` checks the README holds exactly this text.
pub fn readme_tables() -> String {
    use std::fmt::Write;
    let info = model_info();
    let var = |n: &str| {
        info.by_name(n)
            .unwrap_or_else(|| panic!("README lists the unknown variable {n}"))
    };
    let unit = |v: &Variable| match v.unit() {
        "" | "1" => String::new(),
        u => u.to_string(),
    };
    // Angles in degrees for the reader (the FMU takes radians).
    let deg = |x: f64| {
        let d = x.to_degrees();
        let r = (d * 1e4).round() / 1e4;
        format!("{r}°")
    };
    let mut s =
        String::from("| parameter | default | unit | allowed | meaning |\n|---|---|---|---|---|\n");
    for n in README_PARAMETERS {
        let v = var(n);
        let (start, allowed) = match v.kind {
            fmi_glue::Kind::Real {
                unit: "rad",
                min: Some(lo),
                max: Some(hi),
                ..
            } => (
                format!(
                    "{} ({})",
                    info.start_text(v),
                    deg(v.start.unwrap_or_default())
                ),
                format!("[{}, {}]", deg(lo), deg(hi)),
            ),
            _ => (
                info.start_text(v),
                info.range_text(v)
                    .trim_end_matches(v.unit())
                    .trim_end()
                    .to_string(),
            ),
        };
        let _ = writeln!(
            s,
            "| `{}` | {} | {} | {} | {} |",
            v.name,
            start,
            unit(v),
            allowed,
            v.description
        );
    }
    s.push_str("\n| switch | items (value name: meaning; default first marked *) |\n|---|---|\n");
    for v in &info.variables {
        if let fmi_glue::Kind::Enumeration { declared_type } = v.kind {
            let t = info.enumeration(declared_type).expect("declared");
            let items: Vec<String> = t
                .items
                .iter()
                .map(|i| {
                    let star = if v.start == Some(f64::from(i.value)) {
                        "*"
                    } else {
                        ""
                    };
                    format!("{} `{}`{star}: {}", i.value, i.name, i.description)
                })
                .collect();
            let _ = writeln!(s, "| `{}` | {} |", v.name, items.join("; "));
        }
    }
    s.push_str("\n| output | unit | meaning |\n|---|---|---|\n");
    for n in README_OUTPUTS {
        let v = var(n);
        let _ = writeln!(s, "| `{}` | {} | {} |", v.name, unit(v), v.description);
    }
    s
}

/// Warning when the surface aerodynamics meet a boattail or flare (`status.aft_body_extrapolated`),
/// logged at initialization or when `aero.model` is switched to them at a communication point.
const AFT_BODY_WARNING: &str = "the body has a boattail or flare (vehicle.boattail_length_to_diameter, vehicle.flare_length_to_diameter); the Vaughn-Reis Magnus loading is extrapolated there (a cone-cylinder theory), and on a boattail the embedded-Newtonian correlations (fitted on positive body angles) are too; status.aft_body_extrapolated = true";

/// The HyperSpin model behind one FMU instance.
#[derive(Debug, Default)]
pub struct HyperSpin {
    params: Parameters,
    inputs: ExternalInputs,
    /// The running simulator (after initialization).
    sim: Option<Simulator>,
    /// A simulator built from the current parameters before initialization ends (for outputs),
    /// and the cache of derived data (the aerodynamic table) across rebuilds and resets.
    provisional: Option<Simulator>,
    /// status.tumbling at the last communication point (to log its onset once).
    tumbling_seen: bool,
    /// Validity flags of the heating model at the last communication point (to warn once per
    /// crossing into a region where a correlation leaves its range).
    validity_seen: Validity,
    /// The same for the aerodynamic model.
    aero_validity_seen: AeroValidity,
    /// The same for the sidewall boundary layer.
    bl_validity_seen: crate::aero::boundary_layer::BoundaryLayerValidity,
    /// Structural limits exceeded at the last communication point (spin, axial, lateral), to
    /// warn once per crossing.
    structure_seen: [bool; 3],
    /// The sides of the user aero table's axes the flow was outside at the last communication
    /// point ([`table_sides`]; to warn once per crossing).
    table_seen: u8,
    /// The outputs of the current state, computed once: filled by the first output read or by
    /// the call that computes them anyway (initialization, a step, a state restore) and
    /// dropped by every call that may change them (a set of a parameter, input or String, a
    /// step, a state restore, a reset; a new start time rebuilds the provisional simulator).
    /// Always equal, bit for bit, to a fresh [`Simulator::outputs`] (`tests/output_cache.rs`).
    outputs_cache: OutputCache,
}

/// The outputs of the current state ([`HyperSpin::outputs_cache`]) and the values read from them
/// so far: a read of an output already read in this state is one array load (issue 13, item 1:
/// fmi2GetReal of every output ≤ 0.5 µs).
#[derive(Debug, Default)]
struct OutputCache {
    outputs: Option<Outputs>,
    /// `output_fields()[j].get` of `outputs`, NaN until first read (a non-finite output is
    /// refused by the getter anyway, so it is simply computed again); empty after a change.
    values: Vec<f64>,
}

impl OutputCache {
    /// Hold `outputs` (or nothing); forgets every value read.
    fn set(&mut self, outputs: Option<Outputs>) {
        self.outputs = outputs;
        self.values.clear();
    }

    fn is_none(&self) -> bool {
        self.outputs.is_none()
    }

    /// Output `j` if it was read already in this state.
    #[inline]
    fn cached(&self, j: usize) -> Option<f64> {
        self.values.get(j).copied().filter(|v| !v.is_nan())
    }

    /// The first read of output `j` of the held outputs (which must be there); `sim` fills the
    /// ground track the held outputs were computed without ([`Simulator::outputs_deferred`]).
    fn compute(&mut self, j: usize, sim: Option<&Simulator>) -> f64 {
        let fields = output_fields();
        if self.values.len() != fields.len() {
            self.values.clear();
            self.values.resize(fields.len(), f64::NAN);
        }
        let o = self.outputs.as_mut().expect("outputs held");
        let mut v = (fields[j].get)(o);
        if v.is_nan() && o.downrange_m.is_nan() {
            // A ground-track output of deferred outputs (or a NaN output: the ground track is
            // then simply computed, and the value read again).
            if let Some(sim) = sim {
                sim.fill_ground_track(o);
                v = (fields[j].get)(o);
            }
        }
        self.values[j] = v;
        v
    }
}

/// Warnings for the structural limits newly exceeded in `o` against `seen` (spin, axial,
/// lateral); returns the new flags.
fn structure_warnings(
    ctx: &mut Context,
    p: &Parameters,
    o: &Outputs,
    seen: [bool; 3],
    when: &str,
) -> [bool; 3] {
    let st = &o.structure;
    let now = [st.spin_limit, st.axial_limit, st.lateral_limit];
    let s = &p.structure;
    if now[0] && !seen[0] {
        ctx.warning(format!(
            "structure {when}: the spin stress {:.4} GPa (rim speed {:.1} m/s at {:.1} rad/s) exceeds structure.allowable_stress = {:.4} GPa (structure.spin_margin {:.4})",
            st.hoop_stress_pa * 1e-9,
            st.rim_speed_m_s,
            o.body_rates_rad_s[0],
            s.allowable_stress_pa * 1e-9,
            st.spin_margin
        ));
    }
    let f = o.specific_force_body_m_s2;
    if now[1] && !seen[1] {
        ctx.warning(format!(
            "structure {when}: the axial load factor {:.1} g exceeds structure.axial_load_limit = {} g",
            -f[0] / crate::environment::atmosphere::STANDARD_GRAVITY_M_S2,
            fmt_number(s.axial_load_limit_g)
        ));
    }
    if now[2] && !seen[2] {
        ctx.warning(format!(
            "structure {when}: the lateral load factor {:.1} g exceeds structure.lateral_load_limit = {} g",
            f[1].hypot(f[2]) / crate::environment::atmosphere::STANDARD_GRAVITY_M_S2,
            fmt_number(s.lateral_load_limit_g)
        ));
    }
    now
}

/// The axis sides a table query is outside of, as bits (Mach below/above, α_t below/above,
/// spin below/above).
fn table_sides(q: Option<&TableQuery>) -> u8 {
    let Some(q) = q else { return 0 };
    let bit = |s: Side, shift: u8| match s {
        Side::Inside => 0,
        Side::Below => 1 << shift,
        Side::Above => 2 << shift,
    };
    bit(q.mach_side, 0) | bit(q.alpha_side, 2) | bit(q.spin_side, 4)
}

/// The model's part of an FMU state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HyperSpinState {
    pub params: Parameters,
    pub inputs: ExternalInputs,
    pub run: Option<RunState>,
}

impl HyperSpin {
    /// The current parameters.
    pub fn parameters(&self) -> &Parameters {
        &self.params
    }

    /// The running simulator, if initialization has ended.
    pub fn simulator(&self) -> Option<&Simulator> {
        self.sim.as_ref()
    }

    /// Make [`HyperSpin::outputs_cache`] hold the outputs now: from the running simulator, or
    /// from a provisional one built from the current parameters (rebuilt only when a parameter
    /// or the start time changed, reusing the aerodynamic table when the geometry did not
    /// change). Computes them only when the cache is empty.
    fn ensure_outputs(&mut self, start_time_s: f64) -> Result<(), String> {
        if self.sim.is_none() {
            let stale = self
                .provisional
                .as_ref()
                .is_none_or(|p| p.parameters() != &self.params || p.time_s() != start_time_s);
            if stale {
                let sim = Simulator::new_reusing(
                    self.params.clone(),
                    start_time_s,
                    self.provisional.as_ref(),
                )
                .map_err(|e| e.to_string())?;
                self.provisional = Some(sim);
                self.outputs_cache.set(None);
            }
        }
        if self.outputs_cache.is_none() {
            let sim = match self.sim.as_ref() {
                Some(sim) => sim,
                None => {
                    let p = self.provisional.as_mut().expect("built above");
                    p.set_inputs(self.inputs);
                    p
                }
            };
            self.outputs_cache.set(Some(sim.outputs_deferred()));
        }
        Ok(())
    }
}

impl Model for HyperSpin {
    type State = HyperSpinState;

    /// The aerodynamic and cone tables are shared through a process-wide cache
    /// ([`crate::aero::shared_tables`]) that must outlive an importer's unload between runs.
    const KEEP_LOADED: bool = true;

    fn info() -> &'static ModelInfo {
        model_info()
    }

    fn new() -> Self {
        Self::default()
    }

    fn reset(&mut self) {
        self.outputs_cache.set(None);
        // Keep the last simulator as a cache of derived data (the aerodynamic table).
        if let Some(sim) = self.sim.take() {
            self.provisional = Some(sim);
        }
        self.params = Parameters::default();
        self.inputs = ExternalInputs::default();
        self.tumbling_seen = false;
        self.validity_seen = Validity::default();
        self.structure_seen = [false; 3];
        self.aero_validity_seen = AeroValidity::default();
        self.bl_validity_seen = Default::default();
        self.table_seen = 0;
    }

    /// The same check (and message) as [`Parameters::set`]: the range declared with the field.
    fn check_value(&self, var: &Variable, value: f64) -> Result<(), String> {
        let row = &table()[model_info()
            .index_of(var.value_reference)
            .expect("the core resolved it")];
        let r = match row.access {
            Access::Parameter(i) => parameter_fields()[i].field.check(value),
            Access::Input(i) => input_fields()[i].check(value),
            _ => Ok(()),
        };
        r.map_err(|e| e.to_string())
    }

    fn get(&mut self, ctx: &mut Context, indices: &[usize], out: &mut [f64]) -> Result<(), String> {
        // One pass: the outputs made current and the derived parameters computed at the first
        // value that needs them (the compact access table keeps the loop in a few cache lines).
        let access = accesses();
        let mut outputs_current = false;
        let mut derived = None;
        for (&i, o) in indices.iter().zip(out.iter_mut()) {
            *o = match access[i] {
                Access::Parameter(j) => (parameter_fields()[j].field.get)(&self.params),
                Access::Input(j) => (input_fields()[j].get)(&self.inputs),
                Access::Output(j) => {
                    if !outputs_current {
                        self.ensure_outputs(ctx.start_time_s)?;
                        outputs_current = true;
                    }
                    match self.outputs_cache.cached(j) {
                        Some(v) => v,
                        None => {
                            let sim = self.sim.as_ref().or(self.provisional.as_ref());
                            self.outputs_cache.compute(j, sim)
                        }
                    }
                }
                Access::Derived(j) => {
                    if derived.is_none() {
                        derived = Some(self.params.derived().map_err(|e| e.to_string())?);
                    }
                    (derived_fields()[j].get)(derived.as_ref().expect("just computed"))
                }
                Access::Time => self.sim.as_ref().map_or(ctx.start_time_s, |s| s.time_s()),
                Access::Text(_) => return Err(format!("{} is a String", table()[i].var.name)),
            };
        }
        Ok(())
    }

    fn get_strings(
        &mut self,
        _ctx: &mut Context,
        indices: &[usize],
        out: &mut [String],
    ) -> Result<(), String> {
        let rows = table();
        for (&i, o) in indices.iter().zip(out.iter_mut()) {
            *o = match rows[i].access {
                Access::Text(j) => (text_parameter_fields()[j].get)(&self.params),
                _ => return Err(format!("{} is not a String", rows[i].var.name)),
            };
        }
        Ok(())
    }

    /// A table file is found, read and checked here (the error names aero.table_file and the
    /// value); nothing changes unless every value is accepted.
    fn set_strings(
        &mut self,
        ctx: &mut Context,
        indices: &[usize],
        values: &[&str],
    ) -> Result<(), String> {
        self.outputs_cache.set(None);
        let rows = table();
        let mut params = self.params.clone();
        for (&i, &v) in indices.iter().zip(values) {
            match rows[i].access {
                Access::Text(j) => {
                    (text_parameter_fields()[j].set)(&mut params, v, ctx.resource_dir)
                        .map_err(|e| e.to_string())?
                }
                _ => return Err(format!("{} is not a String", rows[i].var.name)),
            }
        }
        if let Some(src) = &params.aero_table.source {
            if self.params.aero_table.source.as_ref() != Some(src) {
                ctx.verbose(format!(
                    "aero.table_file = \"{}\": read {} ({} nodes: {})",
                    src.name(),
                    src.path(),
                    src.table().len(),
                    src.table().range_text()
                ));
            }
        }
        self.params = params;
        Ok(())
    }

    fn set(&mut self, ctx: &mut Context, indices: &[usize], values: &[f64]) -> Result<(), String> {
        self.outputs_cache.set(None);
        let rows = table();
        let mut params = self.params.clone();
        let mut inputs = self.inputs;
        let mut params_changed = false;
        for (&i, &x) in indices.iter().zip(values) {
            match rows[i].access {
                Access::Parameter(j) => {
                    (parameter_fields()[j].field.set.expect("writable"))(&mut params, x);
                    params_changed = true;
                }
                Access::Input(j) => (input_fields()[j].set.expect("writable"))(&mut inputs, x),
                _ => return Err(format!("{} cannot be set", rows[i].var.name)),
            }
        }
        if let Some(sim) = self.sim.as_mut() {
            if params_changed {
                let aft_before = crate::sim::outputs::aft_body_extrapolated(sim.rigid_body());
                sim.set_tunable(&params).map_err(|e| e.to_string())?;
                if !aft_before && crate::sim::outputs::aft_body_extrapolated(sim.rigid_body()) {
                    ctx.warning(format!(
                        "aerodynamic model at t = {:.6} s: {AFT_BODY_WARNING}",
                        sim.time_s()
                    ));
                }
            }
            sim.set_inputs(inputs);
        }
        self.params = params;
        self.inputs = inputs;
        Ok(())
    }

    fn exit_initialization(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.outputs_cache.set(None);
        let mut sim = Simulator::new_reusing(
            self.params.clone(),
            ctx.start_time_s,
            self.provisional.as_ref(),
        )
        .map_err(|e| e.to_string())?;
        self.provisional = None;
        sim.set_inputs(self.inputs);
        let outputs = sim.outputs_deferred();
        for what in outputs.heating.validity.newly_set(&Validity::default()) {
            ctx.warning(format!("heating model at the start: {what}"));
        }
        if sim.shape().nose_radius_m == 0.0 {
            ctx.warning(
                "heating model: a sharp nose (vehicle.nose_radius_ratio = 0) has no stagnation point for the thesis's correlations (5.1.1, 5.2.1); no heating or ablation is computed and the thermal outputs are 0",
            );
        }
        if outputs.aft_body_extrapolated {
            ctx.warning(format!(
                "aerodynamic model at the start: {AFT_BODY_WARNING}"
            ));
        }
        self.validity_seen = outputs.heating.validity;
        let aero_validity = outputs.aero_diagnostics.validity;
        for what in aero_validity.newly_set(&AeroValidity::default()) {
            ctx.warning(format!("aerodynamic model at the start: {what}"));
        }
        self.aero_validity_seen = aero_validity;
        let bl_validity = outputs.sidewall.boundary_layer.validity;
        for what in bl_validity.newly_set(&Default::default()) {
            ctx.warning(format!("sidewall heating at the start: {what}"));
        }
        self.bl_validity_seen = bl_validity;
        self.tumbling_seen = outputs.tumbling;
        self.structure_seen =
            structure_warnings(ctx, &self.params, &outputs, [false; 3], "at the start");
        if let Some(q) = outputs.aero_table.filter(TableQuery::outside) {
            let what = sim.table_outside_text(&q);
            if self.params.aero_table.extrapolation == TableExtrapolation::Refuse {
                return Err(format!(
                    "aero.table_extrapolation = error: the initial flow state lies outside the aero table \"{}\": {what}; allowed: a start inside the table ({}), or aero.table_extrapolation = clamp",
                    self.params.aero_table.source.as_ref().map_or("", |s| s.name()),
                    self.params.aero_table.source.as_ref().map_or_else(String::new, |s| s.table().range_text())
                ));
            }
            ctx.warning(format!(
                "aero table at the start: {what}; the coefficients are held at the table's edge (aero.table_extrapolation = clamp)"
            ));
        }
        self.table_seen = table_sides(outputs.aero_table.as_ref());
        let m = *sim.mass_properties();
        ctx.event(format!(
            "initialized at t = {} s: mass {} kg, cg {:.6} m behind the tip, I = ({:.6}, {:.6}, {:.6}) kg m2",
            ctx.start_time_s,
            m.mass_kg,
            m.cg_from_nose_m,
            m.inertia_kg_m2[0],
            m.inertia_kg_m2[1],
            m.inertia_kg_m2[2]
        ));
        self.sim = Some(sim);
        self.outputs_cache.set(Some(outputs));
        Ok(())
    }

    fn do_step(
        &mut self,
        ctx: &mut Context,
        _t_start_s: f64,
        t_end_s: f64,
    ) -> Result<StepOutcome, StepError> {
        self.outputs_cache.set(None);
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| StepError::Failed("no running simulation".into()))?;
        match sim.step_to(t_end_s) {
            Ok(SimStep::Completed) => {
                let outputs = sim.outputs_deferred();
                if !sim.state().y.iter().all(|v| v.is_finite()) || !outputs.altitude_m.is_finite() {
                    return Err(StepError::Failed(format!(
                        "non-finite state at t = {t_end_s} s (divergence)"
                    )));
                }
                if outputs.tumbling && !self.tumbling_seen {
                    ctx.event(format!(
                        "tumbling: total angle of attack exceeded analysis.tumble_threshold = {} rad by t = {t_end_s} s",
                        self.params.tumble_threshold_rad
                    ));
                }
                self.tumbling_seen = outputs.tumbling;
                let validity = outputs.heating.validity;
                for what in validity.newly_set(&self.validity_seen) {
                    ctx.warning(format!("heating model at t = {t_end_s:.6} s: {what}"));
                }
                self.validity_seen = validity;
                self.structure_seen = structure_warnings(
                    ctx,
                    &self.params,
                    &outputs,
                    self.structure_seen,
                    &format!("at t = {t_end_s:.6} s"),
                );
                let aero_validity = outputs.aero_diagnostics.validity;
                for what in aero_validity.newly_set(&self.aero_validity_seen) {
                    ctx.warning(format!("aerodynamic model at t = {t_end_s:.6} s: {what}"));
                }
                self.aero_validity_seen = aero_validity;
                let bl_validity = outputs.sidewall.boundary_layer.validity;
                for what in bl_validity.newly_set(&self.bl_validity_seen) {
                    ctx.warning(format!("sidewall heating at t = {t_end_s:.6} s: {what}"));
                }
                self.bl_validity_seen = bl_validity;
                let sides = table_sides(outputs.aero_table.as_ref());
                if sides & !self.table_seen != 0 {
                    if let Some(q) = &outputs.aero_table {
                        ctx.warning(format!(
                            "aero table at t = {t_end_s:.6} s: {}; the coefficients are held at the table's edge (aero.table_extrapolation = clamp)",
                            sim.table_outside_text(q)
                        ));
                    }
                }
                self.table_seen = sides;
                self.outputs_cache.set(Some(outputs));
                Ok(StepOutcome::Completed)
            }
            Ok(SimStep::Impact { time_s }) => {
                ctx.event(format!("ground impact at t = {time_s} s"));
                Ok(StepOutcome::Terminated {
                    time_s,
                    reason: "ground impact".into(),
                })
            }
            Err(e @ SimError::Integration { .. }) => Err(StepError::Failed(e.to_string())),
            Err(e) => Err(StepError::Rejected(e.to_string())),
        }
    }

    fn snapshot(&self) -> HyperSpinState {
        HyperSpinState {
            params: self.params.clone(),
            inputs: self.inputs,
            run: self.sim.as_ref().map(|s| s.state().clone()),
        }
    }

    /// Valid parameters (every range and cross-check), inputs inside their ranges, a run state
    /// exactly when initialization has ended, at the core's time, with finite and consistent
    /// values, terminated exactly when the run has hit the ground.
    fn validate_state(
        s: &HyperSpinState,
        model_state: fmi_glue::ModelState,
        time_s: f64,
        terminated: bool,
    ) -> Result<(), String> {
        use fmi_glue::ModelState as St;
        let before_run = matches!(model_state, St::Instantiated | St::InitializationMode);
        // Before the run (also an error state without one) the parameters are what the setters
        // accepted, one value at a time: the cross-field conditions are checked when
        // initialization ends, so a state taken before then may hold a configuration that will
        // fail there (fuzz seed 143: a boattail longer than the body, set in Instantiated).
        let params = if before_run || (model_state == St::Error && s.run.is_none()) {
            s.params.validate_fields()
        } else {
            s.params.validate()
        };
        params.map_err(|e| format!("invalid parameter: {e}"))?;
        for f in input_fields() {
            f.check((f.get)(&s.inputs))
                .map_err(|e| format!("invalid input: {e}"))?;
        }
        if model_state == St::Error {
            // An error can come before or after initialization, and a failed step may
            // have left the run anywhere inside the step: only the values are checked
            // (the restored instance is in the error state, where only getters, Reset
            // and FreeInstance are allowed).
            return s.run.as_ref().map_or(Ok(()), |run| run.check());
        }
        match (&s.run, before_run) {
            (Some(_), true) => Err("a run state before the end of initialization".into()),
            (None, false) => Err("no run state after initialization".into()),
            (None, true) => Ok(()),
            (Some(run), false) => {
                if run.time_s != time_s {
                    return Err(format!(
                        "the run is at t = {} s, the instance at t = {time_s} s",
                        run.time_s
                    ));
                }
                if run.impact != terminated {
                    return Err(format!(
                        "ground impact {} but fmi2Terminated {terminated}",
                        run.impact
                    ));
                }
                run.check()
            }
        }
    }

    fn restore(&mut self, ctx: &mut Context, s: &HyperSpinState) -> Result<(), String> {
        self.outputs_cache.set(None);
        let sim = match &s.run {
            Some(run) => {
                let cache = self.sim.as_ref().or(self.provisional.as_ref());
                let mut sim = Simulator::new_reusing(s.params.clone(), ctx.start_time_s, cache)
                    .map_err(|e| format!("the FMU state holds invalid parameters: {e}"))?;
                sim.set_inputs(s.inputs);
                sim.set_state(run.clone());
                Some(sim)
            }
            None => None,
        };
        if let Some(old) = self.sim.take() {
            self.provisional = Some(old);
        }
        self.tumbling_seen = s.run.as_ref().is_some_and(|r| r.tumbling);
        let outputs = sim.as_ref().map(Simulator::outputs_deferred);
        self.validity_seen = outputs
            .as_ref()
            .map(|o| o.heating.validity)
            .unwrap_or_default();
        self.aero_validity_seen = outputs
            .as_ref()
            .map(|o| o.aero_diagnostics.validity)
            .unwrap_or_default();
        self.bl_validity_seen = outputs
            .as_ref()
            .map(|o| o.sidewall.boundary_layer.validity)
            .unwrap_or_default();
        self.structure_seen = outputs
            .as_ref()
            .map(|o| {
                let st = o.structure;
                [st.spin_limit, st.axial_limit, st.lateral_limit]
            })
            .unwrap_or_default();
        self.table_seen = table_sides(outputs.as_ref().and_then(|o| o.aero_table.as_ref()));
        self.sim = sim;
        self.params = s.params.clone();
        self.inputs = s.inputs;
        self.outputs_cache.set(outputs);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_glue::{deserialize_state, serialize_state, Instance, Status};

    #[test]
    fn serialized_state_round_trips_bit_identically() {
        let mut i = Instance::<HyperSpin>::instantiate("a", true, guid(), None, false).unwrap();
        i.setup_experiment(None, 0.0, None);
        i.enter_initialization_mode();
        assert!(i.exit_initialization_mode() <= Status::Warning); // the spin stress warns
        assert_eq!(i.do_step(0.0, 0.05), Status::Ok);
        let s = i.snapshot().unwrap();
        let back = deserialize_state::<HyperSpin>(&serialize_state::<HyperSpin>(&s)).unwrap();
        assert_eq!(s, back);
    }

    #[test]
    fn osp_groups_name_existing_variables() {
        let x = osp_model_description();
        assert!(x.contains(r#"<Generic name="attitude_feedback">"#));
        assert!(x.contains(r#"<Variable ref="rates.q" unit="rad/s"/>"#));
    }

    #[test]
    fn committed_model_description_is_current() {
        let committed =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml"))
                .expect("modelDescription.xml is committed at the repository root");
        assert!(
            committed == model_description_xml(),
            "modelDescription.xml is stale: regenerate it with `./fmu-build xml`"
        );
    }
}
