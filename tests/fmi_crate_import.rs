//! Import the packaged FMU with the Rust `fmi` crate (an importer independent of the Python ones).
//!
//! The FMU is taken from the environment variable `HYPERSPIN_FMU` (`./fmu-build test` always sets it).
//! Without it every test prints a note and returns; with it set to a missing file every test fails.
//!
//! * `import_run_writes_csv`: the importer-comparison scenarios (the thesis's §7.3 stable
//!   configuration, and the same with `initial.angle_of_attack = 0.05 rad`), 0 to 2 s with communication step 0.01 s, all Real outputs
//!   written to `target/validation/rust_fmi.csv` / `rust_fmi_aoa.csv` for `validation/tests/interface/test_importers.py`.
//! * `fmu_state_rollback_is_exact`: `fmi2GetFMUstate` / `fmi2SetFMUstate` rewind bit-identically,
//!   also for a state overwritten in place.
//! * `serialized_state_round_trip_is_bit_identical`: a state serialised in one instance and
//!   deserialised into another continues bit-identically, and re-serialises to the same bytes.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;

mod common;
use common::{real_outputs, vr_of};

const STEP: f64 = 0.01;
const N_STEPS: usize = 200; // 0 .. 2 s

/// The FMU under test, or `None` (after a note on stderr) when `HYPERSPIN_FMU` is not set.
fn fmu_path() -> Option<PathBuf> {
    let Some(p) = std::env::var_os("HYPERSPIN_FMU").filter(|p| !p.is_empty()) else {
        eprintln!(
            "note: HYPERSPIN_FMU is not set, skipping the fmi-crate import test \
             (`./fmu-build test` sets it)"
        );
        return None;
    };
    let p = PathBuf::from(p);
    if !p.is_file() {
        eprintln!("error: HYPERSPIN_FMU={} does not exist", p.display());
        panic!(
            "HYPERSPIN_FMU={} is set but the file does not exist; build it with `./fmu-build build`",
            p.display()
        );
    }
    Some(p)
}

fn import(path: &Path) -> Fmi2Import {
    fmi::import::from_path(path).unwrap_or_else(|e| panic!("cannot import {}: {e}", path.display()))
}

fn instantiate(import: &Fmi2Import, name: &str) -> InstanceCS {
    import
        .instantiate_cs(name, false, true)
        .unwrap_or_else(|e| panic!("fmi2Instantiate({name}) failed: {e}"))
}

/// setupExperiment(0, no stop time), set Real start values, enter and exit initialisation.
fn initialize(inst: &mut InstanceCS, params: &[(u32, f64)]) {
    Common::setup_experiment(inst, None, 0.0, None).expect("fmi2SetupExperiment");
    if !params.is_empty() {
        let (vrs, vals): (Vec<u32>, Vec<f64>) = params.iter().copied().unzip();
        Common::set_real(inst, &vrs, &vals).expect("fmi2SetReal of the start values");
    }
    Common::enter_initialization_mode(inst).expect("fmi2EnterInitializationMode");
    Common::exit_initialization_mode(inst).expect("fmi2ExitInitializationMode");
}

fn outputs_now(inst: &mut InstanceCS, vrs: &[u32]) -> Vec<f64> {
    let mut values = vec![0.0; vrs.len()];
    Common::get_real(inst, vrs, &mut values).expect("fmi2GetReal");
    values
}

/// Step from communication point `from` to `to` (t = k * STEP); one row of outputs per point reached.
fn run(inst: &mut InstanceCS, vrs: &[u32], from: usize, to: usize) -> Vec<Vec<f64>> {
    (from..to)
        .map(|k| {
            let t = k as f64 * STEP;
            inst.do_step(t, STEP, true)
                .unwrap_or_else(|e| panic!("fmi2DoStep(t={t}, h={STEP}) failed: {e}"));
            outputs_now(inst, vrs)
        })
        .collect()
}

fn assert_bit_identical(a: &[Vec<f64>], b: &[Vec<f64>], names: &[String], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: different number of rows");
    for (k, (ra, rb)) in a.iter().zip(b).enumerate() {
        for (i, (x, y)) in ra.iter().zip(rb).enumerate() {
            assert!(
                x.to_bits() == y.to_bits(),
                "{what}: row {k}, {}: {x:e} != {y:e}",
                names[i]
            );
        }
    }
}

fn write_csv(path: &Path, names: &[String], rows: &[(f64, Vec<f64>)]) {
    let mut s = String::from("time");
    for n in names {
        s.push(',');
        s.push_str(n);
    }
    s.push('\n');
    for (t, row) in rows {
        // `{:e}` prints the shortest representation that round-trips exactly.
        write!(s, "{t:e}").unwrap();
        for v in row {
            write!(s, ",{v:e}").unwrap();
        }
        s.push('\n');
    }
    std::fs::create_dir_all(path.parent().unwrap()).expect("create target/validation");
    let tmp = path.with_extension("csv.tmp");
    std::fs::write(&tmp, s).expect("write csv");
    std::fs::rename(&tmp, path).expect("rename csv");
}

#[test]
fn import_run_writes_csv() {
    let Some(path) = fmu_path() else { return };
    let import = import(&path);
    let outputs = real_outputs(&import);
    assert!(
        !outputs.is_empty(),
        "no Real outputs in modelDescription.xml"
    );
    let names: Vec<String> = outputs.iter().map(|(n, _)| n.clone()).collect();
    let vrs: Vec<u32> = outputs.iter().map(|(_, vr)| *vr).collect();
    let out_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/validation");

    // The thesis's §7.3 configuration (L/d 6.5, x_cg/L 0.6, r_n/r_b 0.2) spun at 10 000 rad/s, which
    // HyperSpin's aerodynamics make dynamically stable: a well-conditioned flight, so that the
    // importers' last-digit time arithmetic is not amplified as it is by a tumbling body. Must
    // match STABLE in validation/tests/interface/test_importers.py.
    let stable = vec![
        (vr_of(&import, "vehicle.length_to_diameter"), 6.5),
        (vr_of(&import, "vehicle.cg_to_length"), 0.6),
        (vr_of(&import, "vehicle.nose_radius_ratio"), 0.2),
        (vr_of(&import, "initial.roll_rate"), 10_000.0),
    ];
    let mut stable_aoa = stable.clone();
    stable_aoa.push((vr_of(&import, "initial.angle_of_attack"), 0.05));
    let scenarios: [(&str, Vec<(u32, f64)>); 2] =
        [("rust_fmi.csv", stable), ("rust_fmi_aoa.csv", stable_aoa)];
    for (file, params) in &scenarios {
        let mut inst = instantiate(&import, "hyperspin");
        initialize(&mut inst, params);
        let mut rows = vec![(0.0, outputs_now(&mut inst, &vrs))];
        for (k, row) in run(&mut inst, &vrs, 0, N_STEPS).into_iter().enumerate() {
            for (name, v) in names.iter().zip(&row) {
                assert!(v.is_finite(), "{file}: {name} = {v} at step {k}");
            }
            rows.push(((k + 1) as f64 * STEP, row));
        }
        Common::terminate(&mut inst).expect("fmi2Terminate");
        write_csv(&out_dir.join(file), &names, &rows);
        eprintln!("wrote {}", out_dir.join(file).display());
    }
}

#[test]
fn fmu_state_rollback_is_exact() {
    let Some(path) = fmu_path() else { return };
    let import = import(&path);
    let outputs = real_outputs(&import);
    let names: Vec<String> = outputs.iter().map(|(n, _)| n.clone()).collect();
    let vrs: Vec<u32> = outputs.iter().map(|(_, vr)| *vr).collect();

    let mut inst = instantiate(&import, "rollback");
    initialize(&mut inst, &[]);
    run(&mut inst, &vrs, 0, 50);
    let state = inst.get_fmu_state().expect("fmi2GetFMUstate");
    let at_half = outputs_now(&mut inst, &vrs);
    let first = run(&mut inst, &vrs, 50, 150);

    inst.set_fmu_state(&state).ok().expect("fmi2SetFMUstate");
    assert_bit_identical(
        &[outputs_now(&mut inst, &vrs)],
        &[at_half],
        &names,
        "outputs right after fmi2SetFMUstate",
    );
    let second = run(&mut inst, &vrs, 50, 150);
    assert_bit_identical(&first, &second, &names, "continuation after rollback");

    // Overwrite the same state in place (fmi2GetFMUstate with *state != NULL) at t = 1.5 s,
    // continue to 2 s, roll back and compare again.
    inst.update_fmu_state(&state)
        .ok()
        .expect("fmi2GetFMUstate (overwrite)");
    let third = run(&mut inst, &vrs, 150, N_STEPS);
    inst.set_fmu_state(&state).ok().expect("fmi2SetFMUstate");
    let fourth = run(&mut inst, &vrs, 150, N_STEPS);
    assert_bit_identical(
        &third,
        &fourth,
        &names,
        "continuation after in-place update",
    );
}

#[test]
fn serialized_state_round_trip_is_bit_identical() {
    let Some(path) = fmu_path() else { return };
    let import = import(&path);
    let outputs = real_outputs(&import);
    let names: Vec<String> = outputs.iter().map(|(n, _)| n.clone()).collect();
    let vrs: Vec<u32> = outputs.iter().map(|(_, vr)| *vr).collect();
    // A non-trivial state: spinning, at an angle of attack.
    let params = [
        (vr_of(&import, "initial.angle_of_attack"), 0.05),
        (vr_of(&import, "initial.roll_rate"), 30.0),
    ];

    let mut a = instantiate(&import, "original");
    initialize(&mut a, &params);
    run(&mut a, &vrs, 0, 100);
    let state = a.get_fmu_state().expect("fmi2GetFMUstate");
    let bytes = a
        .serialize_fmu_state(&state)
        .expect("fmi2SerializeFMUstate");
    assert!(!bytes.is_empty(), "empty serialized state");
    let at_1 = outputs_now(&mut a, &vrs);
    let cont_a = run(&mut a, &vrs, 100, N_STEPS);

    // Another instance, initialised differently and moved elsewhere first.
    let mut b = instantiate(&import, "restored");
    initialize(&mut b, &[]);
    run(&mut b, &vrs, 0, 30);
    let restored = b
        .deserialize_fmu_state(&bytes)
        .expect("fmi2DeSerializeFMUstate");
    b.set_fmu_state(&restored).ok().expect("fmi2SetFMUstate");
    let again = b
        .serialize_fmu_state(&restored)
        .expect("fmi2SerializeFMUstate of the restored state");
    assert!(
        again == bytes,
        "re-serialising a deserialised state gives different bytes"
    );
    assert_bit_identical(
        &[outputs_now(&mut b, &vrs)],
        &[at_1],
        &names,
        "outputs right after restoring",
    );
    let cont_b = run(&mut b, &vrs, 100, N_STEPS);
    assert_bit_identical(
        &cont_a,
        &cont_b,
        &names,
        "continuation after deserialisation",
    );

    // A corrupted buffer is refused, not trusted.
    let mut bad = bytes.clone();
    bad.truncate(bytes.len() / 2);
    assert!(
        b.deserialize_fmu_state(&bad).is_err(),
        "a truncated serialized state was accepted"
    );
}

/// A String parameter through another importer's C calls: `aero.table_file` set with
/// fmi2SetString to the name of the example table (found in the FMU's resources directory the
/// `fmi` crate passes as fmuResourceLocation), read back with fmi2GetString, and flown.
#[test]
fn string_parameter_names_a_table_in_the_resources() {
    use std::ffi::CString;
    let Some(path) = fmu_path() else { return };
    let import = import(&path);
    let file = vr_of(&import, "aero.table_file");
    let model = vr_of(&import, "aero.model");
    let airspeed = vr_of(&import, "velocity.airspeed");
    let mut inst = instantiate(&import, "table");
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("fmi2SetupExperiment");
    Common::set_integer(&mut inst, &[model], &[4]).expect("aero.model = table");
    let name = CString::new("thesis_vehicle_newtonian.csv").unwrap();
    Common::set_string(&mut inst, &[file], std::slice::from_ref(&name))
        .expect("fmi2SetString(aero.table_file)");
    Common::enter_initialization_mode(&mut inst).expect("fmi2EnterInitializationMode");
    let mut back = [CString::default()];
    Common::get_string(&mut inst, &[file], &mut back).expect("fmi2GetString");
    assert_eq!(back[0], name);
    Common::exit_initialization_mode(&mut inst).expect("fmi2ExitInitializationMode");
    let rows = run(&mut inst, &[airspeed], 0, 10);
    // Drag only slows the vehicle (C_A > 0 over these 0.1 s).
    assert!(rows.iter().all(|r| r[0].is_finite() && r[0] < 10_000.0));
    assert!(rows.windows(2).all(|w| w[1][0] < w[0][0]), "{rows:?}");
    // A name that is no file is refused (fmi2Error).
    let mut other = instantiate(&import, "missing");
    let missing = CString::new("no_such_table.csv").unwrap();
    assert!(Common::set_string(&mut other, &[file], &[missing]).is_err());
}
