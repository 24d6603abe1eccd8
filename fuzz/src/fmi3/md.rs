//! A small reader of FMI 3.0 `modelDescription.xml` on the version-neutral tag reader of
//! [`crate::md`]: the instantiation token, the Co-Simulation capability flags, the log
//! categories, the enumeration types (`<TypeDefinitions><EnumerationType><Item>`) and every
//! variable of `<ModelVariables>` (`<Float64>`, `<Int32>`, `<Boolean>`, `<String>`,
//! `<Enumeration>`, … with name, valueReference, causality, variability, min/max/start, the
//! `<Start value>` children of Strings and the `<Dimension start="N"/>` children of arrays).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::md::{tags, TagKind};

/// The variable types of FMI 3.0 (the element names in `<ModelVariables>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum VarType {
    Float32,
    Float64,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
    Enumeration,
    Clock,
}

impl VarType {
    pub const ALL: [VarType; 15] = [
        VarType::Float32,
        VarType::Float64,
        VarType::Int8,
        VarType::UInt8,
        VarType::Int16,
        VarType::UInt16,
        VarType::Int32,
        VarType::UInt32,
        VarType::Int64,
        VarType::UInt64,
        VarType::Boolean,
        VarType::String,
        VarType::Binary,
        VarType::Enumeration,
        VarType::Clock,
    ];

    pub fn element(self) -> &'static str {
        match self {
            VarType::Float32 => "Float32",
            VarType::Float64 => "Float64",
            VarType::Int8 => "Int8",
            VarType::UInt8 => "UInt8",
            VarType::Int16 => "Int16",
            VarType::UInt16 => "UInt16",
            VarType::Int32 => "Int32",
            VarType::UInt32 => "UInt32",
            VarType::Int64 => "Int64",
            VarType::UInt64 => "UInt64",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Binary => "Binary",
            VarType::Enumeration => "Enumeration",
            VarType::Clock => "Clock",
        }
    }

    pub fn from_element(s: &str) -> Option<VarType> {
        VarType::ALL.iter().copied().find(|t| t.element() == s)
    }
}

/// One variable.
#[derive(Debug, Clone)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    /// `declaredType` (the EnumerationType of an Enumeration).
    pub declared_type: Option<String>,
    pub causality: String,
    pub variability: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The start attribute, or the first `<Start value>` child (Strings, Binaries).
    pub start: Option<String>,
    /// `<Dimension start="N"/>` of an array, in order (None: a dimension given by a structural
    /// parameter, whose size this reader does not know).
    pub dims: Vec<Option<usize>>,
}

impl Var {
    /// The number of values the variable holds (1 for a scalar); None if a dimension is not
    /// known.
    pub fn n_elements(&self) -> Option<usize> {
        self.dims.iter().try_fold(1usize, |n, d| d.map(|d| n * d))
    }

    pub fn is_array(&self) -> bool {
        !self.dims.is_empty()
    }

    /// Whether `fmi3Set*` may set this variable at all (parameter, structural parameter or
    /// input).
    pub fn settable(&self) -> bool {
        matches!(
            self.causality.as_str(),
            "parameter" | "structuralParameter" | "input"
        )
    }

    /// Settable in Step Mode (a tunable parameter or an input).
    pub fn settable_in_step_mode(&self) -> bool {
        self.causality == "input"
            || (matches!(self.causality.as_str(), "parameter" | "structuralParameter")
                && self.variability == "tunable")
    }

    pub fn start_f64(&self) -> Option<f64> {
        match self.start.as_deref()? {
            "true" => Some(1.0),
            "false" => Some(0.0),
            s => s.split_whitespace().next()?.parse().ok(),
        }
    }
}

/// What the FMI 3.0 fuzzer reads from `modelDescription.xml`.
#[derive(Debug, Clone, Default)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub instantiation_token: String,
    pub model_identifier: String,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub has_event_mode: bool,
    pub provides_evaluate_discrete_states: bool,
    pub can_return_early_after_intermediate_update: bool,
    pub might_return_early_from_do_step: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub provides_directional_derivatives: bool,
    pub provides_adjoint_derivatives: bool,
    pub max_output_derivative_order: u32,
    pub log_categories: Vec<String>,
    /// EnumerationType name -> item values.
    pub enumerations: BTreeMap<String, Vec<i64>>,
    pub vars: Vec<Var>,
    pub default_step_size: Option<f64>,
    pub default_stop_time: Option<f64>,
}

impl ModelDescription {
    pub fn var(&self, ty: VarType, vr: u32) -> Option<&Var> {
        self.vars.iter().find(|v| v.ty == ty && v.vr == vr)
    }

    pub fn by_name(&self, name: &str) -> Option<&Var> {
        self.vars.iter().find(|v| v.name == name)
    }

    pub fn vars_of(&self, ty: VarType) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(move |v| v.ty == ty)
    }

    /// The items of an Enumeration variable's type.
    pub fn items_of(&self, v: &Var) -> Option<&[i64]> {
        v.declared_type
            .as_ref()
            .and_then(|t| self.enumerations.get(t))
            .map(|v| v.as_slice())
    }

    /// Value references used by no variable of any type.
    pub fn unknown_vrs(&self) -> Vec<u32> {
        crate::md::unknown_vrs(self.vars.iter().map(|v| v.vr))
    }

    pub fn parse(xml: &str) -> Result<Self, String> {
        let mut md = ModelDescription::default();
        let mut current_enum: Option<String> = None;
        let mut in_vars = false;
        let mut open_var: Option<Var> = None;
        for tag in tags(xml)? {
            let open = matches!(tag.kind, TagKind::Open | TagKind::Empty);
            match (tag.name.as_str(), tag.kind) {
                ("fmiModelDescription", TagKind::Open | TagKind::Empty) => {
                    md.fmi_version = tag.attr("fmiVersion").unwrap_or_default();
                    md.model_name = tag.attr("modelName").unwrap_or_default();
                    md.instantiation_token = tag
                        .attr("instantiationToken")
                        .ok_or("fmiModelDescription has no instantiationToken (not FMI 3.0)")?;
                }
                ("CoSimulation", TagKind::Open | TagKind::Empty) => {
                    let b = |k: &str| tag.attr(k).as_deref() == Some("true");
                    md.model_identifier = tag
                        .attr("modelIdentifier")
                        .ok_or("CoSimulation has no modelIdentifier")?;
                    md.can_get_and_set_fmu_state = b("canGetAndSetFMUState");
                    md.can_serialize_fmu_state = b("canSerializeFMUState");
                    md.has_event_mode = b("hasEventMode");
                    md.provides_evaluate_discrete_states = b("providesEvaluateDiscreteStates");
                    md.can_return_early_after_intermediate_update =
                        b("canReturnEarlyAfterIntermediateUpdate");
                    md.might_return_early_from_do_step = b("mightReturnEarlyFromDoStep");
                    md.can_handle_variable_communication_step_size =
                        b("canHandleVariableCommunicationStepSize");
                    md.provides_directional_derivatives = b("providesDirectionalDerivatives");
                    md.provides_adjoint_derivatives = b("providesAdjointDerivatives");
                    md.max_output_derivative_order = tag
                        .attr("maxOutputDerivativeOrder")
                        .and_then(|s| s.parse().ok())
                        .unwrap_or(0);
                }
                ("EnumerationType", TagKind::Open) => current_enum = tag.attr("name"),
                ("EnumerationType", TagKind::Close) => current_enum = None,
                ("Item", TagKind::Open | TagKind::Empty) => {
                    if let (Some(t), Some(v)) = (
                        current_enum.clone(),
                        tag.attr("value").and_then(|s| s.parse::<i64>().ok()),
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
                    md.default_stop_time = tag.attr("stopTime").and_then(|s| s.parse().ok());
                }
                ("ModelVariables", TagKind::Open) => in_vars = true,
                ("ModelVariables", TagKind::Close) => in_vars = false,
                ("Dimension", TagKind::Open | TagKind::Empty) => {
                    if let Some(v) = open_var.as_mut() {
                        v.dims.push(tag.attr("start").and_then(|s| s.parse().ok()));
                    }
                }
                ("Start", TagKind::Open | TagKind::Empty) => {
                    if let Some(v) = open_var.as_mut() {
                        if v.start.is_none() {
                            v.start = tag.attr("value");
                        }
                    }
                }
                (name, kind) if in_vars => {
                    let Some(ty) = VarType::from_element(name) else {
                        continue;
                    };
                    if kind == TagKind::Close {
                        if let Some(v) = open_var.take() {
                            md.vars.push(v);
                        }
                        continue;
                    }
                    if !open {
                        continue;
                    }
                    let vr = tag
                        .attr("valueReference")
                        .and_then(|s| s.parse().ok())
                        .ok_or_else(|| format!("<{name}> without a valid valueReference"))?;
                    let var = Var {
                        name: tag.attr("name").unwrap_or_default(),
                        vr,
                        ty,
                        declared_type: tag.attr("declaredType"),
                        causality: tag.attr("causality").unwrap_or_else(|| "local".into()),
                        variability: tag.attr("variability").unwrap_or_else(|| {
                            if matches!(ty, VarType::Float32 | VarType::Float64) {
                                "continuous".into()
                            } else {
                                "discrete".into()
                            }
                        }),
                        min: tag.attr("min").and_then(|s| s.parse().ok()),
                        max: tag.attr("max").and_then(|s| s.parse().ok()),
                        start: tag.attr("start"),
                        dims: Vec::new(),
                    };
                    if kind == TagKind::Empty {
                        md.vars.push(var);
                    } else {
                        open_var = Some(var);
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

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{tok}">
  <CoSimulation modelIdentifier="M" canGetAndSetFMUState="true" canSerializeFMUState="true"
      mightReturnEarlyFromDoStep="true" hasEventMode="false"/>
  <TypeDefinitions>
    <Float64Type name="Len" unit="m"/>
    <EnumerationType name="E"><Item name="a" value="1"/><Item name="b" value="3"/></EnumerationType>
  </TypeDefinitions>
  <LogCategories><Category name="logA" description="x &amp; y"/><Category name="logB"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- a comment <Float64 name="no" valueReference="9"/> -->
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="p" valueReference="7" causality="parameter" variability="fixed" min="-1E-6" max="2.5" start="1"/>
    <Enumeration name="e" valueReference="8" causality="parameter" variability="tunable" declaredType="E" start="3"/>
    <String name="s" valueReference="9" causality="parameter" variability="fixed"><Start value="a&lt;b"/></String>
    <Boolean name="b" valueReference="10" causality="input" start="true"/>
    <Float64 name="x" valueReference="11" causality="output"><Dimension start="3"/></Float64>
    <Float64 name="m" valueReference="12" causality="output"><Dimension start="2"/><Dimension valueReference="7"/></Float64>
  </ModelVariables>
  <ModelStructure><Output valueReference="11"/></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn reads_an_fmi3_model_description() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.fmi_version, "3.0");
        assert_eq!(md.instantiation_token, "{tok}");
        assert_eq!(md.model_identifier, "M");
        assert!(md.can_get_and_set_fmu_state && md.can_serialize_fmu_state);
        assert!(md.might_return_early_from_do_step && !md.has_event_mode);
        assert!(!md.provides_evaluate_discrete_states);
        assert_eq!(md.log_categories, vec!["logA", "logB"]);
        assert_eq!(md.enumerations["E"], vec![1, 3]);
        assert_eq!(md.default_step_size, Some(0.01));
        assert_eq!(md.vars.len(), 7);
        let p = md.var(VarType::Float64, 7).unwrap();
        assert_eq!(
            (p.min, p.max, p.start_f64()),
            (Some(-1e-6), Some(2.5), Some(1.0))
        );
        assert!(p.settable() && !p.settable_in_step_mode());
        let e = md.var(VarType::Enumeration, 8).unwrap();
        assert_eq!(md.items_of(e), Some(&[1, 3][..]));
        assert!(e.settable_in_step_mode());
        assert_eq!(md.by_name("s").unwrap().start.as_deref(), Some("a<b"));
        let b = md.by_name("b").unwrap();
        assert_eq!(
            (b.ty, b.variability.as_str()),
            (VarType::Boolean, "discrete")
        );
        let x = md.by_name("x").unwrap();
        assert!(x.is_array());
        assert_eq!(x.n_elements(), Some(3));
        assert_eq!(md.by_name("m").unwrap().n_elements(), None);
        assert_eq!(md.by_name("time").unwrap().n_elements(), Some(1));
        let used: Vec<u32> = md.vars.iter().map(|v| v.vr).collect();
        assert!(md.unknown_vrs().iter().all(|v| !used.contains(v)));
    }

    #[test]
    fn an_fmi2_description_is_refused() {
        let xml = r#"<fmiModelDescription fmiVersion="2.0" guid="{g}"><CoSimulation modelIdentifier="M"/></fmiModelDescription>"#;
        assert!(ModelDescription::parse(xml).is_err());
    }
}
