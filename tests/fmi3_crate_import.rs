//! Import the packaged FMI 3.0 FMU with the Rust `fmi` crate (its `fmi3` feature) and fly the
//! importer-comparison scenarios against the FMI 2.0 FMU imported by the same crate (issue 14,
//! item 2: same core, so the results must agree to 1e-12; they are expected bit-identical).
//!
//! The FMUs: `HYPERSPIN_FMU` (FMI 2.0; `./fmu-build test` sets it) and `HYPERSPIN_FMU3`, else
//! `HyperSpin-fmi3.fmu` beside it. Without `HYPERSPIN_FMU` every test prints a note and returns;
//! with a path to a missing file every test fails.
//!
//! **Workaround for a bug of the importer, not of the FMU.** fmi-schema 0.8.0 (the model
//! description reader of `fmi` 0.8.0, the newest release) declares the FMI 3.0 `<BaseUnit>`
//! exponents of the ampere and the kelvin as the attributes `a` and `k` and rejects unknown
//! attributes, so it refuses every FMI 3.0 model description with a temperature or current unit
//! (`UnknownField { name: "BaseUnit", field: "K" }`; `fmi3Unit.xsd` of FMI 3.0 names them `A`
//! and `K`, as fmpy and FMI 2.0 do), and its `Float64` variable declares neither `unit` nor
//! `displayUnit`, `quantity`, `relativeQuantity`, `nominal`, `unbounded` (all attributes of
//! FMI 3.0's `fmi3Variable.xsd`), which it rejects the same way (`unknown field "unit" in
//! element "FmiFloat64"`). This test extracts the FMU and hands the crate a copy of the model
//! description with those attributes renamed (`<BaseUnit>`) or dropped (`<Float64>`);
//! [`patched_for_fmi_schema`] is tested to touch nothing else. The binary, the instantiation
//! token and every call are the FMU's own; the units play no part in the comparison.

use std::io::Read as _;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as Common2, InstanceCS as Instance2};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS as Instance3;
use fmi::fmi3::{CoSimulation as _, Common as Common3, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport;

mod common;
use common::{real_outputs, vr_of};

const STEP: f64 = 0.01;
const N_STEPS: usize = 200; // 0 .. 2 s
/// Issue 14, item 2: the FMI 3.0 results agree with the FMI 2.0 ones to 1e-12 relative (the
/// same core; measured bit-identical).
const RTOL: f64 = 1e-12;

/// (FMI 2.0 FMU, FMI 3.0 FMU), or `None` after a note when `HYPERSPIN_FMU` is not set.
fn fmu_paths() -> Option<(PathBuf, PathBuf)> {
    let Some(p) = std::env::var_os("HYPERSPIN_FMU").filter(|p| !p.is_empty()) else {
        eprintln!(
            "note: HYPERSPIN_FMU is not set, skipping the FMI 3.0 fmi-crate import test \
             (`./fmu-build test` sets it)"
        );
        return None;
    };
    let fmu2 = PathBuf::from(p);
    let fmu3 = std::env::var_os("HYPERSPIN_FMU3")
        .filter(|p| !p.is_empty())
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            let stem = fmu2
                .file_stem()
                .and_then(|s| s.to_str())
                .unwrap_or("HyperSpin");
            fmu2.with_file_name(format!("{stem}-fmi3.fmu"))
        });
    for p in [&fmu2, &fmu3] {
        assert!(
            p.is_file(),
            "{} does not exist; build it with `./fmu-build build`",
            p.display()
        );
    }
    Some((fmu2, fmu3))
}

/// Float64 attributes of FMI 3.0 (`fmi3Variable.xsd`, RealVariableAttributes) that
/// fmi-schema 0.8.0 does not declare and therefore rejects.
const FLOAT_ATTRIBUTES_UNKNOWN_TO_FMI_SCHEMA: [&str; 6] = [
    "quantity",
    "unit",
    "displayUnit",
    "relativeQuantity",
    "nominal",
    "unbounded",
];

/// `xml` as fmi-schema 0.8.0 reads it (see the module documentation): in every `<BaseUnit …>`
/// the attributes `A`/`K` renamed `a`/`k`, and in every `<Float64 …>` the attributes of
/// [`FLOAT_ATTRIBUTES_UNKNOWN_TO_FMI_SCHEMA`] dropped. Nothing else changes (tested below).
fn patched_for_fmi_schema(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    while let Some(i) = rest.find('<') {
        out.push_str(&rest[..i]);
        let end = rest[i..].find('>').map_or(rest.len(), |e| i + e + 1);
        let tag = &rest[i..end];
        if tag.starts_with("<BaseUnit ") {
            out.push_str(&tag.replace(" A=\"", " a=\"").replace(" K=\"", " k=\""));
        } else if tag.starts_with("<Float64 ") {
            out.push_str(&without_attributes(
                tag,
                &FLOAT_ATTRIBUTES_UNKNOWN_TO_FMI_SCHEMA,
            ));
        } else {
            out.push_str(tag);
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

/// `tag` (one start tag, attribute values in double quotes) without the attributes `names`.
fn without_attributes(tag: &str, names: &[&str]) -> String {
    let mut out = tag.to_string();
    for name in names {
        let key = format!(" {name}=\"");
        while let Some(i) = out.find(&key) {
            let value_start = i + key.len();
            let Some(len) = out[value_start..].find('"') else {
                break;
            };
            out.replace_range(i..value_start + len + 1, "");
        }
    }
    out
}

fn import3(path: &Path) -> Fmi3Import {
    let dir = tempfile::Builder::new()
        .prefix("hyperspin-fmi3-crate")
        .tempdir()
        .expect("temporary directory");
    let file = std::fs::File::open(path).expect("open the FMI 3.0 FMU");
    let mut zip = zip::ZipArchive::new(file).expect("the FMU is a zip archive");
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .expect("modelDescription.xml in the FMU")
        .read_to_string(&mut xml)
        .expect("read modelDescription.xml");
    zip.extract(dir.path()).expect("extract the FMU");
    Fmi3Import::new(dir, &patched_for_fmi_schema(&xml))
        .unwrap_or_else(|e| panic!("the fmi crate cannot import {}: {e}", path.display()))
}

fn run2(import: &Fmi2Import, params: &[(u32, f64)], vrs: &[u32]) -> Vec<Vec<f64>> {
    let mut inst: Instance2 = import
        .instantiate_cs("fmi2", false, true)
        .expect("fmi2Instantiate");
    Common2::setup_experiment(&mut inst, None, 0.0, None).expect("fmi2SetupExperiment");
    let (pv, vals): (Vec<u32>, Vec<f64>) = params.iter().copied().unzip();
    Common2::set_real(&mut inst, &pv, &vals).expect("fmi2SetReal");
    Common2::enter_initialization_mode(&mut inst).expect("fmi2EnterInitializationMode");
    Common2::exit_initialization_mode(&mut inst).expect("fmi2ExitInitializationMode");
    let mut rows = Vec::with_capacity(N_STEPS + 1);
    let mut values = vec![0.0; vrs.len()];
    Common2::get_real(&mut inst, vrs, &mut values).expect("fmi2GetReal");
    rows.push(values.clone());
    for k in 0..N_STEPS {
        inst.do_step(k as f64 * STEP, STEP, true)
            .expect("fmi2DoStep");
        Common2::get_real(&mut inst, vrs, &mut values).expect("fmi2GetReal");
        rows.push(values.clone());
    }
    Common2::terminate(&mut inst).expect("fmi2Terminate");
    rows
}

fn run3(import: &Fmi3Import, params: &[(u32, f64)], vrs: &[u32]) -> Vec<Vec<f64>> {
    let mut inst: Instance3 = import
        .instantiate_cs("fmi3", false, true, false, false, &[])
        .expect("fmi3InstantiateCoSimulation");
    let (pv, vals): (Vec<u32>, Vec<f64>) = params.iter().copied().unzip();
    inst.set_float64(&pv, &vals).expect("fmi3SetFloat64");
    Common3::enter_initialization_mode(&mut inst, None, 0.0, None)
        .expect("fmi3EnterInitializationMode");
    Common3::exit_initialization_mode(&mut inst).expect("fmi3ExitInitializationMode");
    let mut rows = Vec::with_capacity(N_STEPS + 1);
    let mut values = vec![0.0; vrs.len()];
    inst.get_float64(vrs, &mut values).expect("fmi3GetFloat64");
    rows.push(values.clone());
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    for k in 0..N_STEPS {
        let t = k as f64 * STEP;
        inst.do_step(
            t,
            STEP,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
        .expect("fmi3DoStep");
        assert!(
            !event && !terminate && !early,
            "step at t = {t}: no event, no early return"
        );
        assert_eq!(last.to_bits(), (t + STEP).to_bits(), "lastSuccessfulTime");
        inst.get_float64(vrs, &mut values).expect("fmi3GetFloat64");
        rows.push(values.clone());
    }
    Common3::terminate(&mut inst).expect("fmi3Terminate");
    rows
}

#[test]
fn fmi3_results_equal_fmi2_results() {
    let Some((fmu2, fmu3)) = fmu_paths() else {
        return;
    };
    let import2: Fmi2Import = fmi::import::from_path(&fmu2)
        .unwrap_or_else(|e| panic!("cannot import {}: {e}", fmu2.display()));
    let import3 = import3(&fmu3);
    assert_eq!(
        import3.model_description().model_name,
        import2.model_description().model_name
    );
    let outputs = real_outputs(&import2);
    let vrs: Vec<u32> = outputs.iter().map(|(_, vr)| *vr).collect();
    // The importer-comparison scenarios of tests/fmi_crate_import.rs (the §7.3 configuration at
    // 10 000 rad/s, and with an initial angle of attack of 0.05 rad).
    let stable = vec![
        (vr_of(&import2, "vehicle.length_to_diameter"), 6.5),
        (vr_of(&import2, "vehicle.cg_to_length"), 0.6),
        (vr_of(&import2, "vehicle.nose_radius_ratio"), 0.2),
        (vr_of(&import2, "initial.roll_rate"), 10_000.0),
    ];
    let mut stable_aoa = stable.clone();
    stable_aoa.push((vr_of(&import2, "initial.angle_of_attack"), 0.05));
    for (label, params) in [
        ("§7.3 at 10 000 rad/s", stable),
        ("with α₀ = 0.05", stable_aoa),
    ] {
        let a = run2(&import2, &params, &vrs);
        let b = run3(&import3, &params, &vrs);
        assert_eq!(a.len(), b.len());
        let mut identical = 0usize;
        for (k, (ra, rb)) in a.iter().zip(&b).enumerate() {
            for ((x, y), (name, _)) in ra.iter().zip(rb).zip(&outputs) {
                assert!(x.is_finite() && y.is_finite(), "{label}: {name} at row {k}");
                let tol = RTOL * x.abs().max(y.abs()).max(f64::MIN_POSITIVE);
                assert!(
                    (x - y).abs() <= tol,
                    "{label}: row {k}, {name}: FMI 2.0 {x:e} vs FMI 3.0 {y:e}"
                );
                identical += usize::from(x.to_bits() == y.to_bits());
            }
        }
        eprintln!(
            "{label}: {} rows × {} outputs, {identical} values bit-identical",
            a.len(),
            vrs.len()
        );
    }
}

/// The fmi-schema workaround touches exactly the attributes it names, in the elements it names.
#[test]
fn patch_touches_only_what_fmi_schema_rejects() {
    let xml = r#"<Unit name="K"><BaseUnit K="1"/></Unit><Unit name="A s"><BaseUnit A="1" s="1" factor="2"/></Unit><Float64 name="x" valueReference="1" unit="m" displayUnit="km" nominal="3" start="1"/><Float64 name="y" valueReference="2" quantity="Angle" unit="rad"><Dimension start="3"/></Float64><Int32 name="n" unit="m" K="1"/>"#;
    assert_eq!(
        patched_for_fmi_schema(xml),
        r#"<Unit name="K"><BaseUnit k="1"/></Unit><Unit name="A s"><BaseUnit a="1" s="1" factor="2"/></Unit><Float64 name="x" valueReference="1" start="1"/><Float64 name="y" valueReference="2"><Dimension start="3"/></Float64><Int32 name="n" unit="m" K="1"/>"#
    );
}
