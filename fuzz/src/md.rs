//! A small reader of FMI 2.0 `modelDescription.xml`: the GUID, the Co-Simulation capability
//! flags, the log categories, the enumeration types and every ScalarVariable with what the
//! oracle needs (type, value reference, causality, variability, min/max/start).
//!
//! The files this reads are machine-written (fmi-glue); the reader handles elements, attributes
//! with the five predefined entities and numeric character references, comments and the XML
//! declaration, which is all FMI 2.0 model descriptions use.

use std::collections::BTreeMap;

/// The base type of a variable as the C API sees it (Enumerations go through
/// fmi2Get/SetInteger).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

/// One ScalarVariable.
#[derive(Debug, Clone)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub base: BaseType,
    /// Declared as an Enumeration (base Integer).
    pub enumeration: Option<String>,
    pub causality: String,
    pub variability: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub start: Option<String>,
}

impl Var {
    /// Whether `fmi2Set*` may set this variable at all (parameter or input).
    pub fn settable(&self) -> bool {
        matches!(self.causality.as_str(), "parameter" | "input")
    }

    /// Settable after initialization (tunable parameter or input).
    pub fn settable_at_communication_points(&self) -> bool {
        self.causality == "input"
            || (self.causality == "parameter" && self.variability == "tunable")
    }

    pub fn start_f64(&self) -> Option<f64> {
        let s = self.start.as_deref()?;
        match s {
            "true" => Some(1.0),
            "false" => Some(0.0),
            _ => s.parse().ok(),
        }
    }
}

/// What the fuzzer and the driver read from `modelDescription.xml`.
#[derive(Debug, Clone, Default)]
pub struct ModelDescription {
    pub model_name: String,
    pub guid: String,
    pub model_identifier: String,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub provides_directional_derivative: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub log_categories: Vec<String>,
    /// Enumeration type name -> item values.
    pub enumerations: BTreeMap<String, Vec<i32>>,
    pub vars: Vec<Var>,
    pub default_step_size: Option<f64>,
}

impl ModelDescription {
    pub fn var_by_vr(&self, base: BaseType, vr: u32) -> Option<&Var> {
        self.vars.iter().find(|v| v.base == base && v.vr == vr)
    }

    pub fn by_name(&self, name: &str) -> Option<&Var> {
        self.vars.iter().find(|v| v.name == name)
    }

    pub fn vars_of(&self, base: BaseType) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(move |v| v.base == base)
    }

    /// Items of a variable's Enumeration type.
    pub fn items_of(&self, v: &Var) -> Option<&[i32]> {
        v.enumeration
            .as_ref()
            .and_then(|t| self.enumerations.get(t))
            .map(|v| v.as_slice())
    }

    /// The value reference of the independent variable, if declared.
    pub fn time_vr(&self) -> Option<u32> {
        self.vars
            .iter()
            .find(|v| v.causality == "independent" && v.base == BaseType::Real)
            .map(|v| v.vr)
    }

    /// A value reference used by no variable of any type.
    pub fn unknown_vrs(&self) -> Vec<u32> {
        unknown_vrs(self.vars.iter().map(|v| v.vr))
    }

    pub fn parse(xml: &str) -> Result<Self, String> {
        let mut md = ModelDescription::default();
        let mut current_type: Option<String> = None;
        let mut in_var: Option<Var> = None;
        for tag in tags(xml)? {
            match (tag.name.as_str(), tag.kind) {
                ("fmiModelDescription", TagKind::Open | TagKind::Empty) => {
                    md.model_name = tag.attr("modelName").unwrap_or_default();
                    md.guid = tag.attr("guid").ok_or("fmiModelDescription has no guid")?;
                }
                ("CoSimulation", TagKind::Open | TagKind::Empty) => {
                    let b = |k: &str| tag.attr(k).as_deref() == Some("true");
                    md.model_identifier = tag
                        .attr("modelIdentifier")
                        .ok_or("CoSimulation has no modelIdentifier")?;
                    md.can_get_and_set_fmu_state = b("canGetAndSetFMUstate");
                    md.can_serialize_fmu_state = b("canSerializeFMUstate");
                    md.can_handle_variable_communication_step_size =
                        b("canHandleVariableCommunicationStepSize");
                    md.provides_directional_derivative = b("providesDirectionalDerivative");
                    md.can_interpolate_inputs = b("canInterpolateInputs");
                    md.max_output_derivative_order = tag
                        .attr("maxOutputDerivativeOrder")
                        .and_then(|s| s.parse().ok())
                        .unwrap_or(0);
                }
                ("SimpleType", TagKind::Open) => {
                    current_type = tag.attr("name");
                }
                ("SimpleType", TagKind::Close) => current_type = None,
                ("Item", TagKind::Open | TagKind::Empty) => {
                    if let (Some(t), Some(v)) = (
                        current_type.clone(),
                        tag.attr("value").and_then(|s| s.parse::<i32>().ok()),
                    ) {
                        md.enumerations.entry(t).or_default().push(v);
                    }
                }
                ("Category", TagKind::Open | TagKind::Empty) => {
                    if let Some(n) = tag.attr("name") {
                        md.log_categories.push(n);
                    }
                }
                ("DefaultExperiment", TagKind::Open | TagKind::Empty) => {
                    md.default_step_size = tag.attr("stepSize").and_then(|s| s.parse().ok());
                }
                ("ScalarVariable", TagKind::Open | TagKind::Empty) => {
                    let vr = tag
                        .attr("valueReference")
                        .and_then(|s| s.parse().ok())
                        .ok_or("ScalarVariable without a valid valueReference")?;
                    in_var = Some(Var {
                        name: tag.attr("name").unwrap_or_default(),
                        vr,
                        base: BaseType::Real,
                        enumeration: None,
                        causality: tag.attr("causality").unwrap_or_else(|| "local".into()),
                        variability: tag
                            .attr("variability")
                            .unwrap_or_else(|| "continuous".into()),
                        min: None,
                        max: None,
                        start: None,
                    });
                }
                (
                    "Real" | "Integer" | "Boolean" | "String" | "Enumeration",
                    TagKind::Open | TagKind::Empty,
                ) => {
                    if let Some(v) = in_var.as_mut() {
                        v.base = match tag.name.as_str() {
                            "Real" => BaseType::Real,
                            "Boolean" => BaseType::Boolean,
                            "String" => BaseType::String,
                            _ => BaseType::Integer,
                        };
                        if tag.name == "Enumeration" {
                            v.enumeration = tag.attr("declaredType");
                        }
                        v.min = tag.attr("min").and_then(|s| s.parse().ok());
                        v.max = tag.attr("max").and_then(|s| s.parse().ok());
                        v.start = tag.attr("start");
                    }
                }
                ("ScalarVariable", TagKind::Close) => {
                    if let Some(v) = in_var.take() {
                        md.vars.push(v);
                    }
                }
                _ => {}
            }
        }
        if md.model_identifier.is_empty() {
            return Err("no <CoSimulation> element: not a Co-Simulation FMU".into());
        }
        Ok(md)
    }
}

/// Value references used by none of `used` (shared with [`crate::fmi3::md`]): the largest
/// ones, the next after the largest used, 999 999 and the smallest unused one from 1.
pub fn unknown_vrs(used: impl Iterator<Item = u32>) -> Vec<u32> {
    let used: std::collections::BTreeSet<u32> = used.collect();
    let max = used.iter().next_back().copied().unwrap_or(0);
    let mut out = vec![u32::MAX, u32::MAX - 1, max.saturating_add(1), 999_999];
    if let Some(k) = (1..4000u32).find(|k| !used.contains(k)) {
        out.push(k);
    }
    out.retain(|v| !used.contains(v));
    out
}

/// What kind of tag the reader found (shared with the FMI 3.0 reader, [`crate::fmi3::md`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TagKind {
    Open,
    Close,
    Empty,
}

/// One XML tag with its attributes (entities decoded).
#[derive(Debug)]
pub struct Tag {
    pub name: String,
    pub kind: TagKind,
    pub attrs: Vec<(String, String)>,
}

impl Tag {
    pub fn attr(&self, k: &str) -> Option<String> {
        self.attrs
            .iter()
            .find(|(n, _)| n == k)
            .map(|(_, v)| v.clone())
    }
}

fn decode_entities(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(i) = rest.find('&') {
        out.push_str(&rest[..i]);
        rest = &rest[i..];
        let Some(end) = rest.find(';') else { break };
        let ent = &rest[1..end];
        let rep = match ent {
            "amp" => Some('&'),
            "lt" => Some('<'),
            "gt" => Some('>'),
            "quot" => Some('"'),
            "apos" => Some('\''),
            _ if ent.starts_with("#x") => u32::from_str_radix(&ent[2..], 16)
                .ok()
                .and_then(char::from_u32),
            _ if ent.starts_with('#') => ent[1..].parse().ok().and_then(char::from_u32),
            _ => None,
        };
        match rep {
            Some(c) => {
                out.push(c);
                rest = &rest[end + 1..];
            }
            None => {
                out.push('&');
                rest = &rest[1..];
            }
        }
    }
    out.push_str(rest);
    out
}

/// The tags of an XML document in order (comments and declarations skipped).
pub fn tags(xml: &str) -> Result<Vec<Tag>, String> {
    let mut out = Vec::new();
    let mut rest = xml;
    while let Some(i) = rest.find('<') {
        rest = &rest[i..];
        if let Some(r) = rest.strip_prefix("<!--") {
            let end = r.find("-->").ok_or("unterminated comment")?;
            rest = &r[end + 3..];
            continue;
        }
        if rest.starts_with("<?") || rest.starts_with("<!") {
            let end = rest.find('>').ok_or("unterminated declaration")?;
            rest = &rest[end + 1..];
            continue;
        }
        // Find the end of the tag, honouring quoted attribute values.
        let bytes = rest.as_bytes();
        let mut j = 1;
        let mut quote: Option<u8> = None;
        while j < bytes.len() {
            let c = bytes[j];
            match quote {
                Some(q) if c == q => quote = None,
                Some(_) => {}
                None if c == b'"' || c == b'\'' => quote = Some(c),
                None if c == b'>' => break,
                None => {}
            }
            j += 1;
        }
        if j >= bytes.len() {
            return Err("unterminated tag".into());
        }
        let inner = &rest[1..j];
        rest = &rest[j + 1..];
        let (kind, inner) = if let Some(n) = inner.strip_prefix('/') {
            (TagKind::Close, n)
        } else if let Some(n) = inner.strip_suffix('/') {
            (TagKind::Empty, n)
        } else {
            (TagKind::Open, inner)
        };
        let inner = inner.trim();
        let name_end = inner
            .find(|c: char| c.is_whitespace())
            .unwrap_or(inner.len());
        let name = inner[..name_end].to_string();
        let mut attrs = Vec::new();
        let mut a = inner[name_end..].trim_start();
        while !a.is_empty() {
            let Some(eq) = a.find('=') else { break };
            let key = a[..eq].trim().to_string();
            let after = a[eq + 1..].trim_start();
            let q = after.chars().next().ok_or("attribute without value")?;
            if q != '"' && q != '\'' {
                return Err(format!("unquoted attribute {key}"));
            }
            let close = after[1..].find(q).ok_or("unterminated attribute")?;
            attrs.push((key, decode_entities(&after[1..1 + close])));
            a = after[close + 2..].trim_start();
        }
        out.push(Tag { name, kind, attrs });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_variables_enumerations_and_categories() {
        let xml = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="M" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <TypeDefinitions>
    <SimpleType name="E"><Enumeration><Item name="a" value="1"/><Item name="b" value="3"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories><Category name="logA" description="x &amp; y"/></LogCategories>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="p" valueReference="7" causality="parameter" variability="fixed" initial="exact"><Real min="-1E-6" max="2.5" start="1"/></ScalarVariable>
    <ScalarVariable name="e" valueReference="8" causality="parameter" variability="tunable"><Enumeration declaredType="E" start="3"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;
        let md = ModelDescription::parse(xml).unwrap();
        assert_eq!(md.guid, "{g}");
        assert!(md.can_serialize_fmu_state);
        assert_eq!(md.log_categories, vec!["logA"]);
        assert_eq!(md.enumerations["E"], vec![1, 3]);
        assert_eq!(md.vars.len(), 3);
        let p = md.var_by_vr(BaseType::Real, 7).unwrap();
        assert_eq!((p.min, p.max), (Some(-1e-6), Some(2.5)));
        let e = md.var_by_vr(BaseType::Integer, 8).unwrap();
        assert_eq!(md.items_of(e), Some(&[1, 3][..]));
        assert!(e.settable_at_communication_points());
        assert_eq!(md.time_vr(), Some(0));
        assert!(md.unknown_vrs().iter().all(|v| ![0, 7, 8].contains(v)));
    }
}
