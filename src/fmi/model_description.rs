//! `modelDescription.xml`, the HTML documentation and the GUID, all generated from the variable
//! table. The committed `modelDescription.xml` is checked equal to [`model_description_xml`] by a
//! test; `./fmu-build xml` regenerates it.

use std::fmt::Write;
use std::sync::OnceLock;

use super::variables::{table, Access, Causality, VarType, Variability, Variable};

/// Model identifier (the shared-library name inside the FMU).
pub const MODEL_IDENTIFIER: &str = "HyperSpin";
/// Model name.
pub const MODEL_NAME: &str = "HyperSpin";
/// Declared log categories: (name, description). The first is the default for errors.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Calls that return fmi2Error or fmi2Fatal, with the reason",
    ),
    (
        "logStatusWarning",
        "Calls that return fmi2Warning or fmi2Discard",
    ),
    (
        "logEvents",
        "Events: ground impact, tumbling onset, initialization",
    ),
    (
        "logVerbose",
        "Details of the FMI calls (experiment setup, state save/restore)",
    ),
];
/// Default experiment: start, stop, step (s).
pub const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 60.0, 0.01);

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn fmt_real(x: f64) -> String {
    // Shortest round-trip representation.
    let s = format!("{x:?}");
    s.replace("e", "E")
}

fn causality(v: &Variable) -> &'static str {
    match v.causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Independent => "independent",
    }
}

fn variability(v: &Variable) -> &'static str {
    match v.variability {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The interface-defining text of the table: what the GUID is a hash of.
fn interface_fingerprint() -> String {
    let mut s = String::new();
    for v in table() {
        let _ = writeln!(
            s,
            "{}|{}|{:?}|{}|{}|{}|{:?}|{:?}|{:?}",
            v.name,
            v.value_reference,
            v.var_type,
            causality(v),
            variability(v),
            v.unit,
            v.start(),
            v.min,
            v.max
        );
    }
    s
}

/// 128-bit FNV-1a hash.
fn fnv1a_128(data: &[u8]) -> u128 {
    let mut h: u128 = 0x6c62272e07bb014262b821756295c58d;
    let prime: u128 = 0x0000000001000000000000000000013B;
    for &b in data {
        h ^= u128::from(b);
        h = h.wrapping_mul(prime);
    }
    h
}

/// The GUID: a hash of the variable table, formatted as a UUID in braces.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        let h = fnv1a_128(interface_fingerprint().as_bytes());
        let x = format!("{h:032x}");
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &x[0..8],
            &x[8..12],
            &x[12..16],
            &x[16..20],
            &x[20..32]
        )
    })
}

/// Units: (name, SI base-unit exponents as XML attributes, display units [(name, factor)] with
/// display value = factor × value).
/// A display unit: (name, factor).
type DisplayUnit = (&'static str, f64);

const UNITS: &[(&str, &str, &[DisplayUnit])] = &[
    ("1", "", &[]),
    ("s", r#"s="1""#, &[]),
    ("m", r#"m="1""#, &[("km", 0.001)]),
    ("kg", r#"kg="1""#, &[]),
    ("K", r#"K="1""#, &[]),
    ("Pa", r#"kg="1" m="-1" s="-2""#, &[]),
    ("N", r#"kg="1" m="1" s="-2""#, &[]),
    ("N.m", r#"kg="1" m="2" s="-2""#, &[]),
    ("kg.m2", r#"kg="1" m="2""#, &[]),
    ("kg/m3", r#"kg="1" m="-3""#, &[]),
    ("m/s", r#"m="1" s="-1""#, &[("km/s", 0.001)]),
    ("rad", r#"rad="1""#, &[("deg", 57.29577951308232)]),
    (
        "rad/s",
        r#"rad="1" s="-1""#,
        &[("deg/s", 57.29577951308232)],
    ),
    ("W/m2", r#"kg="1" s="-3""#, &[("kW/cm2", 1e-7)]),
    ("J/kg", r#"m="2" s="-2""#, &[("MJ/kg", 1e-6)]),
    ("J", r#"kg="1" m="2" s="-2""#, &[("MJ", 1e-6)]),
    ("kg/s", r#"kg="1" s="-1""#, &[]),
    ("1/m", r#"m="-1""#, &[("1/cm", 0.01)]),
    ("1/s", r#"s="-1""#, &[]),
];

/// The complete `modelDescription.xml`.
pub fn model_description_xml() -> String {
    let mut x = String::new();
    let (t0, t1, dt) = DEFAULT_EXPERIMENT;
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{MODEL_NAME}" guid="{}" description="6-DOF atmospheric transit of a hypersonic, axisymmetric, spin-stabilized vehicle over a rotating Earth (after Kaloupis)" author="HyperSpin developers" version="{}" generationTool="hyperspin-md" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        guid(),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>"#
    );
    let used: Vec<&str> = table()
        .iter()
        .map(|v| v.unit)
        .filter(|u| !u.is_empty())
        .collect();
    let _ = writeln!(x, "  <UnitDefinitions>");
    for (name, base, display) in UNITS {
        if !used.contains(name) {
            continue;
        }
        let _ = writeln!(x, r#"    <Unit name="{}">"#, xml_escape(name));
        if base.is_empty() {
            let _ = writeln!(x, "      <BaseUnit/>");
        } else {
            let _ = writeln!(x, "      <BaseUnit {base}/>");
        }
        for (d, f) in display.iter() {
            let _ = writeln!(
                x,
                r#"      <DisplayUnit name="{}" factor="{}"/>"#,
                xml_escape(d),
                fmt_real(*f)
            );
        }
        let _ = writeln!(x, "    </Unit>");
    }
    let _ = writeln!(x, "  </UnitDefinitions>");
    let _ = writeln!(x, "  <LogCategories>");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            r#"    <Category name="{name}" description="{}"/>"#,
            xml_escape(desc)
        );
    }
    let _ = writeln!(x, "  </LogCategories>");
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
        fmt_real(t0),
        fmt_real(t1),
        fmt_real(dt)
    );
    let _ = writeln!(x, "  <ModelVariables>");
    let mut outputs = Vec::new();
    let mut calculated = Vec::new();
    for (i, v) in table().iter().enumerate() {
        let index = i + 1;
        let mut attrs = format!(
            r#"name="{}" valueReference="{}" description="{}" causality="{}" variability="{}""#,
            xml_escape(v.name),
            v.value_reference,
            xml_escape(v.description),
            causality(v),
            variability(v)
        );
        match v.causality {
            Causality::Parameter => attrs.push_str(r#" initial="exact""#),
            Causality::CalculatedParameter => {
                attrs.push_str(r#" initial="calculated""#);
                calculated.push(index);
            }
            Causality::Output => outputs.push(index),
            _ => {}
        }
        let start = v.start();
        let mut type_attrs = String::new();
        match v.var_type {
            VarType::Real => {
                if !v.unit.is_empty() {
                    let _ = write!(type_attrs, r#" unit="{}""#, xml_escape(v.unit));
                }
                if !v.display_unit.is_empty() {
                    let _ = write!(
                        type_attrs,
                        r#" displayUnit="{}""#,
                        xml_escape(v.display_unit)
                    );
                }
                if let Some(m) = v.min {
                    let _ = write!(type_attrs, r#" min="{}""#, fmt_real(m));
                }
                if let Some(m) = v.max {
                    let _ = write!(type_attrs, r#" max="{}""#, fmt_real(m));
                }
                if let Some(s) = start {
                    let _ = write!(type_attrs, r#" start="{}""#, fmt_real(s));
                }
            }
            VarType::Integer => {
                if let Some(m) = v.min {
                    let _ = write!(type_attrs, r#" min="{}""#, m as i64);
                }
                if let Some(m) = v.max {
                    let _ = write!(type_attrs, r#" max="{}""#, m as i64);
                }
                if let Some(s) = start {
                    let _ = write!(type_attrs, r#" start="{}""#, s as i64);
                }
            }
            VarType::Boolean => {
                if let Some(s) = start {
                    let _ = write!(type_attrs, r#" start="{}""#, s != 0.0);
                }
            }
        }
        let tag = match v.var_type {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        };
        let _ = writeln!(x, "    <!-- index {index} -->");
        let _ = writeln!(x, "    <ScalarVariable {attrs}>");
        let _ = writeln!(x, "      <{tag}{type_attrs}/>");
        let _ = writeln!(x, "    </ScalarVariable>");
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    let _ = writeln!(x, "    <Outputs>");
    for i in &outputs {
        let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
    }
    let _ = writeln!(x, "    </Outputs>");
    let _ = writeln!(x, "    <InitialUnknowns>");
    let mut initial: Vec<usize> = outputs.iter().chain(calculated.iter()).copied().collect();
    initial.sort_unstable();
    for i in &initial {
        let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
    }
    let _ = writeln!(x, "    </InitialUnknowns>");
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

/// `documentation/index.html`: the model documentation, with the variable table generated from
/// the same source.
pub fn documentation_html() -> String {
    let mut h = String::new();
    h.push_str(include_str!("../../docs/model.html"));
    h.push_str("<h2 id=\"variables\">Variables</h2>\n<p>Generated from the variable table; GUID ");
    h.push_str(guid());
    h.push_str(".</p>\n<table>\n<tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th><th>unit (display)</th><th>start</th><th>range</th><th>description</th></tr>\n");
    for v in table() {
        let start = v
            .start()
            .map(|s| match v.var_type {
                VarType::Boolean => (s != 0.0).to_string(),
                VarType::Integer => format!("{}", s as i64),
                VarType::Real => format!("{s}"),
            })
            .unwrap_or_default();
        let unit = if v.display_unit.is_empty() {
            v.unit.to_string()
        } else {
            format!("{} ({})", v.unit, v.display_unit)
        };
        let range = match v.access {
            Access::Param { .. } => xml_escape(&v.range_text()),
            _ => String::new(),
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            v.name,
            v.value_reference,
            v.var_type,
            causality(v),
            variability(v),
            xml_escape(&unit),
            start,
            range,
            xml_escape(v.description)
        );
    }
    h.push_str("</table>\n</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn guid_is_a_braced_uuid() {
        let g = guid();
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
    }

    #[test]
    fn every_unit_used_is_defined() {
        let xml = model_description_xml();
        for v in table() {
            if !v.unit.is_empty() {
                assert!(
                    xml.contains(&format!("<Unit name=\"{}\">", v.unit)),
                    "{}",
                    v.unit
                );
            }
        }
    }
}
