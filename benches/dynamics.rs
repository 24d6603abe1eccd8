//! Criterion benchmarks: the right-hand side of the equations of motion, one FMI DoStep of the
//! default case (through the instance state machine that `fmi2DoStep` calls), the aerodynamic
//! table (lookup, build) against one direct surface integration, and one heating evaluation.
//! Issue 13: reading every output (cached per state), doStep + getReal(2) in vacuum at
//! h = 1e-5 s (the FMI and integrator overhead), the table build cold against a table shared
//! through the process-wide cache, and a whole simulator set-up with the table shared.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fmi_glue::Status;
use hyperspin::config::Parameters;
use hyperspin::dynamics::StateVector;
use hyperspin::fmi::{guid, HyperSpin};
use hyperspin::integrator::OdeSystem;
use hyperspin::sim::Simulator;

type Instance = fmi_glue::Instance<HyperSpin>;

fn rhs(c: &mut Criterion) {
    let sim = Simulator::new(Parameters::default(), 0.0).unwrap();
    let y = StateVector::from(sim.state().y);
    let body = sim.rigid_body().clone();
    c.bench_function("rhs_default_case", |b| {
        b.iter(|| body.derivative(black_box(0.0), black_box(&y)))
    });
}

fn do_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("fmi2DoStep");
    for h in [1e-3, 1e-2] {
        group.bench_function(format!("default_case_h_{h}"), |b| {
            b.iter_batched_ref(
                || {
                    let mut i = Instance::instantiate("bench", true, guid(), None, false).unwrap();
                    i.setup_experiment(None, 0.0, None);
                    i.enter_initialization_mode();
                    assert_eq!(i.exit_initialization_mode(), Status::Ok);
                    // Warm up the step-size controller so the proposal is representative.
                    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
                    i
                },
                |i| {
                    let t = 0.1;
                    assert_eq!(i.do_step(black_box(t), h), Status::Ok);
                },
                criterion::BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

fn aero(c: &mut Criterion) {
    use hyperspin::aero::newtonian::{coefficients, FlowCondition, NewtonianOptions};
    use hyperspin::aero::surface::{PressureTable, SurfaceGeometry, TableKey};
    use hyperspin::vehicle::BodyShape;
    let body = BodyShape::sphere_cone_cylinder(0.65, 10.0, 0.13, 10f64.to_radians()).unwrap();
    let geometry = SurfaceGeometry {
        body: body.clone(),
        cg_from_nose_m: 4.55,
        max_nose_radius_m: 0.04225,
    };
    let key = TableKey {
        geometry: geometry.clone(),
        options: NewtonianOptions::default(),
    };
    let table = PressureTable::build(key.clone());
    let mut group = c.benchmark_group("aero");
    group.bench_function("table_lookup", |b| {
        b.iter(|| table.eval(black_box(0.0174), black_box(29.4), black_box(0.04225)))
    });
    group.bench_function("direct_evaluation_alpha_1deg", |b| {
        b.iter(|| {
            coefficients(
                &body,
                4.55,
                &FlowCondition::air(black_box(29.4)),
                black_box(0.0174),
                &NewtonianOptions::default(),
            )
        })
    });
    group.sample_size(10);
    group.bench_function("table_build_fixed_nose", |b| {
        b.iter(|| PressureTable::build(black_box(key.clone())))
    });
    // The same table through the process-wide cache while an instance holds it.
    let held = hyperspin::aero::shared_tables::shared(key.clone());
    group.sample_size(100);
    group.bench_function("table_shared_cached", |b| {
        b.iter(|| hyperspin::aero::shared_tables::shared(black_box(key.clone())))
    });
    drop(held);
    // The table for a new cg made from the geometry's surface integrals (issue 13, item 4: the
    // surface is integrated once per geometry, not once per cg).
    let moments = hyperspin::aero::surface::MomentTable::build(key.moments());
    group.sample_size(50);
    group.bench_function("table_for_another_cg", |b| {
        b.iter(|| PressureTable::from_moments(black_box(key.clone()), &moments))
    });
    group.finish();
    let mut group = c.benchmark_group("setup");
    group.sample_size(10);
    // A whole simulator of the default case (the ablating nose: 3 nose radii in the table);
    // cold: no table of this geometry alive in the process.
    group.bench_function("simulator_new_default_cold", |b| {
        b.iter(|| {
            hyperspin::aero::shared_tables::release_recent();
            Simulator::new(Parameters::default(), 0.0).unwrap()
        })
    });
    let held = Simulator::new(Parameters::default(), 0.0).unwrap();
    group.sample_size(50);
    group.bench_function("simulator_new_default_shared", |b| {
        b.iter(|| Simulator::new(Parameters::default(), 0.0).unwrap())
    });
    // A new cg at every simulator (a dispersion study's sample): the geometry's moment table is
    // shared, the pressure table for the cg is new.
    let mut cg = 0.6;
    group.bench_function("simulator_new_default_other_cg", |b| {
        b.iter(|| {
            cg += 1e-7;
            let mut p = Parameters::default();
            p.vehicle.cg_to_length = cg;
            Simulator::new(p, 0.0).unwrap()
        })
    });
    drop(held);
    group.finish();
}

fn initialized(vacuum: bool) -> Instance {
    use hyperspin::fmi::variables::by_name;
    let mut i = Instance::instantiate("bench", true, guid(), None, false).unwrap();
    i.setup_experiment(None, 0.0, None);
    i.enter_initialization_mode();
    if vacuum {
        let v = &by_name("aero.model").unwrap().var;
        assert_eq!(
            i.set(v.base_type(), &[v.value_reference], &[0.0]),
            Status::Ok
        );
    }
    assert!(i.exit_initialization_mode() <= Status::Warning);
    i
}

fn fmi_overhead(c: &mut Criterion) {
    use hyperspin::fmi::variables::by_name;
    use hyperspin::sim::output_fields;
    let vr = |n: &str| by_name(n).unwrap().var.value_reference;
    let real_outputs: Vec<u32> = output_fields()
        .iter()
        .filter(|f| by_name(f.name).unwrap().var.base_type() == fmi_glue::BaseType::Real)
        .map(|f| f.id)
        .collect();
    let mut group = c.benchmark_group("fmi_overhead");
    let mut i = initialized(false);
    assert!(i.do_step(0.0, 1e-3) <= Status::Warning);
    let mut out = vec![0.0; real_outputs.len()];
    group.bench_function("get_all_real_outputs_default_case", |b| {
        b.iter(|| i.get(fmi_glue::BaseType::Real, black_box(&real_outputs), &mut out))
    });
    let mut one = [0.0];
    let alt = [vr("position.altitude")];
    group.bench_function("get_one_output_default_case", |b| {
        b.iter(|| i.get(fmi_glue::BaseType::Real, black_box(&alt), &mut one))
    });
    let mut v = initialized(true);
    let two = [vr("position.altitude"), vr("velocity.airspeed")];
    let h = 1e-5;
    let mut k = 0u64;
    let mut out2 = [0.0; 2];
    group.bench_function("vacuum_do_step_1e-5_get_2", |b| {
        b.iter(|| {
            assert_eq!(v.do_step(k as f64 * h, h), Status::Ok);
            k += 1;
            v.get(fmi_glue::BaseType::Real, &two, &mut out2)
        })
    });
    group.finish();
}

fn heating(c: &mut Criterion) {
    use hyperspin::thermal::{evaluate, ThermalCondition, ThermalOptions};
    let cond = ThermalCondition {
        speed_m_s: 10_000.0,
        density_kg_m3: 1.225,
        pressure_pa: 101_325.0,
        temperature_k: 288.15,
        nose_radius_m: 0.04225,
        cone_half_angle_rad: 10f64.to_radians(),
    };
    let opts = ThermalOptions::default();
    c.bench_function("heating_evaluate_launch", |b| {
        b.iter(|| evaluate(black_box(&cond), &opts))
    });
}

criterion_group!(benches, rhs, do_step, aero, heating, fmi_overhead);
criterion_main!(benches);
