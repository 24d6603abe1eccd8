//! Criterion benchmarks: the right-hand side of the equations of motion, and one FMI DoStep of the
//! default case (through the instance state machine that `fmi2DoStep` calls).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hyperspin::dynamics::StateVector;
use hyperspin::fmi::instance::{Instance, Status};
use hyperspin::fmi::model_description::guid;
use hyperspin::integrator::OdeSystem;
use hyperspin::sim::{Parameters, Simulator};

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

criterion_group!(benches, rhs, do_step);
criterion_main!(benches);
