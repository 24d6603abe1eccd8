//! The interface of a model: its variables, enumeration types and capabilities ([`ModelInfo`]),
//! and what is generated from it — the FMI 2.0 `modelDescription.xml`, the GUID and the HTML
//! variable table.
//!
//! A model builds its [`ModelInfo`] once from its own variable table; [`ModelInfo::check`]
//! rejects an inconsistent interface (duplicate names or value references, unknown units or
//! enumeration types, start values outside their range) when the table is built, so a mistake
//! fails the model's first test rather than reaching an importer.

use std::collections::HashMap;
use std::fmt::Write;

use crate::core::Category;
use crate::units;

/// The FMI base type through which a variable is read and written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BaseType {
    Real,
    /// Integer and Enumeration variables (both use fmi2Get/SetInteger).
    Integer,
    Boolean,
    /// Text (fmi2Get/SetString): UTF-8 without NUL bytes.
    String,
}

/// Type and type attributes of a variable.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    Real {
        /// Unit name from [`units::CATALOGUE`] ("" for none).
        unit: &'static str,
        /// Display unit ("" for none): one of the unit's display units.
        display_unit: &'static str,
        /// Inclusive range; `None` for unbounded.
        min: Option<f64>,
        max: Option<f64>,
    },
    Integer {
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean,
    /// A named choice: the value is the `value` of one item of the declared type.
    Enumeration {
        /// Name of an [`EnumerationType`] of the model.
        declared_type: &'static str,
    },
    /// Text, read and written with fmi2GetString/fmi2SetString (UTF-8, no NUL bytes, at most
    /// [`MAX_STRING_BYTES`] bytes). Its start value is here (the numeric
    /// [`Variable::start`] is `None`).
    String {
        /// Start value (required for parameters and inputs, forbidden otherwise).
        start: Option<String>,
    },
}

/// The longest String value an instance accepts or returns, in bytes (without the NUL): 64 KiB,
/// far above any file name, and a bound on what fmi2SetString reads from an argument.
pub const MAX_STRING_BYTES: usize = 65_536;

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    /// Computed from parameters (initial = calculated).
    CalculatedParameter,
    Input,
    Output,
    Independent,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Causality {
    /// The attribute value in the model description.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Independent => "independent",
        }
    }
}

impl Variability {
    /// The attribute value in the model description.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// One interface variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    /// Value reference: explicit, stable, unique across all base types.
    pub value_reference: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    /// Start value (parameters and inputs); Booleans are 0/1, Integers and Enumerations exact.
    /// `None` for String variables, whose start is in [`Kind::String`].
    pub start: Option<f64>,
    pub description: &'static str,
}

impl Variable {
    /// The base type used to read and write it.
    pub fn base_type(&self) -> BaseType {
        match self.kind {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } | Kind::Enumeration { .. } => BaseType::Integer,
            Kind::Boolean => BaseType::Boolean,
            Kind::String { .. } => BaseType::String,
        }
    }

    /// Whether a start value is declared (numeric, or the text of a String variable).
    pub fn has_start(&self) -> bool {
        match &self.kind {
            Kind::String { start } => start.is_some(),
            _ => self.start.is_some(),
        }
    }

    /// Unit ("" for none and for non-Real variables).
    pub fn unit(&self) -> &'static str {
        match self.kind {
            Kind::Real { unit, .. } => unit,
            _ => "",
        }
    }
}

/// An FMI 3.0 array output: a vector of Real outputs that the variable table declares as
/// scalars (the FMI 2.0 interface has only those), exposed in FMI 3.0 also as one `Float64`
/// variable with a `<Dimension>`. Reading it reads its elements, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrayVariable {
    pub name: &'static str,
    /// Value reference: explicit, stable, unique among the scalars and the arrays.
    pub value_reference: u32,
    pub description: &'static str,
    /// The scalar variables it holds, in order: Real outputs of one unit and variability.
    pub elements: &'static [&'static str],
}

/// One item of an enumeration type.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnumerationItem {
    /// Item name (an identifier: lower case, digits and underscores).
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

/// A `SimpleType` with an `Enumeration`: a closed set of named choices.
#[derive(Debug, Clone, PartialEq)]
pub struct EnumerationType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: Vec<EnumerationItem>,
}

impl EnumerationType {
    /// The item with this value.
    pub fn item(&self, value: i32) -> Option<&EnumerationItem> {
        self.items.iter().find(|i| i.value == value)
    }

    /// The items as text for messages: `{1 us1976 (US Standard Atmosphere 1976), 2 …}`.
    pub fn items_text(&self) -> String {
        let items: Vec<String> = self
            .items
            .iter()
            .map(|i| format!("{} {} ({})", i.value, i.name, i.description))
            .collect();
        format!("{{{}}}", items.join(", "))
    }
}

/// The `DefaultExperiment` element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start_time_s: f64,
    pub stop_time_s: f64,
    pub step_size_s: f64,
}

/// Everything that defines a model's interface.
#[derive(Debug, Clone)]
pub struct ModelInfo {
    pub model_name: &'static str,
    /// Name of the shared library inside the FMU.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub generation_tool: &'static str,
    pub variables: Vec<Variable>,
    pub types: Vec<EnumerationType>,
    /// Descriptions of the log categories, in the order of [`Category::ALL`].
    pub category_descriptions: [&'static str; 4],
    pub default_experiment: Option<DefaultExperiment>,
    /// HTML placed before the generated variable table in `documentation/index.html` (a
    /// complete document head and introduction, without `</body></html>`).
    pub documentation_html: &'static str,
    /// FMI 3.0 array outputs (see [`ArrayVariable`]; set with [`ModelInfo::with_arrays`]).
    pub arrays: Vec<ArrayVariable>,
    /// The value references of each array's elements, parallel to `arrays`.
    array_elements: Vec<Vec<u32>>,
    index: VrIndex,
    /// Base type and "is the independent variable" of `variables[i]`, compact (what a get or set
    /// checks for every value it resolves).
    kinds: Vec<(BaseType, bool)>,
    guid: String,
}

/// Value reference → index into [`ModelInfo::variables`]: a dense table when the value
/// references are small numbers (the usual case: one load per lookup, no hashing), a hash map
/// when they are not.
#[derive(Debug, Clone)]
enum VrIndex {
    /// `table[vr]` is the index, or [`VrIndex::NONE`].
    Dense(Vec<u32>),
    Sparse(HashMap<u32, usize>),
}

impl VrIndex {
    const NONE: u32 = u32::MAX;
    /// Largest value reference of a dense table (4 MiB of table at most).
    const DENSE_MAX_VR: u32 = 1 << 20;

    fn new(variables: &[Variable]) -> Self {
        let max_vr = variables
            .iter()
            .map(|v| v.value_reference)
            .max()
            .unwrap_or(0);
        if max_vr <= Self::DENSE_MAX_VR && variables.len() < Self::NONE as usize {
            let mut table = vec![Self::NONE; max_vr as usize + 1];
            for (i, v) in variables.iter().enumerate() {
                table[v.value_reference as usize] = i as u32;
            }
            Self::Dense(table)
        } else {
            Self::Sparse(
                variables
                    .iter()
                    .enumerate()
                    .map(|(i, v)| (v.value_reference, i))
                    .collect(),
            )
        }
    }

    fn get(&self, vr: u32) -> Option<usize> {
        match self {
            Self::Dense(table) => table
                .get(vr as usize)
                .copied()
                .filter(|&i| i != Self::NONE)
                .map(|i| i as usize),
            Self::Sparse(map) => map.get(&vr).copied(),
        }
    }
}

/// An inconsistency in a [`ModelInfo`].
#[derive(Debug, Clone, PartialEq)]
pub struct InterfaceError(pub String);

impl std::fmt::Display for InterfaceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InterfaceError {}

impl ModelInfo {
    /// Assemble and check an interface (see [`ModelInfo::check`]).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        model_name: &'static str,
        model_identifier: &'static str,
        description: &'static str,
        version: &'static str,
        variables: Vec<Variable>,
        types: Vec<EnumerationType>,
        category_descriptions: [&'static str; 4],
        default_experiment: Option<DefaultExperiment>,
        documentation_html: &'static str,
    ) -> Result<Self, InterfaceError> {
        let mut info = Self {
            model_name,
            model_identifier,
            description,
            author: "HyperSpin developers",
            version,
            generation_tool: "fmi-glue",
            variables,
            types,
            category_descriptions,
            default_experiment,
            documentation_html,
            arrays: Vec::new(),
            array_elements: Vec::new(),
            index: VrIndex::Sparse(HashMap::new()),
            kinds: Vec::new(),
            guid: String::new(),
        };
        info.check()?;
        info.index = VrIndex::new(&info.variables);
        info.kinds = info
            .variables
            .iter()
            .map(|v| (v.base_type(), v.causality == Causality::Independent))
            .collect();
        info.guid = guid_of(&info.fingerprint());
        Ok(info)
    }

    /// Checks: names and value references unique (value references across all base types);
    /// every unit in the catalogue and every display unit one of its unit's; every declared
    /// enumeration type defined, with unique item names and values; start values present
    /// exactly for parameters and inputs and inside the range or item set; ranges ordered.
    pub fn check(&self) -> Result<(), InterfaceError> {
        let e = |m: String| Err(InterfaceError(m));
        let mut names = HashMap::new();
        let mut vrs = HashMap::new();
        for v in &self.variables {
            if let Some(other) = names.insert(v.name, v.value_reference) {
                return e(format!("duplicate variable name {} (vr {other})", v.name));
            }
            if let Some(other) = vrs.insert(v.value_reference, v.name) {
                return e(format!(
                    "value reference {} used by both {other} and {}",
                    v.value_reference, v.name
                ));
            }
            if v.description.is_empty() {
                return e(format!("{} has no description", v.name));
            }
            let wants_start = matches!(v.causality, Causality::Parameter | Causality::Input);
            if wants_start != v.has_start() {
                return e(format!(
                    "{}: a start value is required for parameters and inputs only",
                    v.name
                ));
            }
            match &v.kind {
                Kind::Real {
                    unit,
                    display_unit,
                    min,
                    max,
                } => {
                    if !unit.is_empty() {
                        let Some(u) = units::unit(unit) else {
                            return e(format!("{}: unit {unit} is not in the catalogue", v.name));
                        };
                        if !display_unit.is_empty()
                            && !u.display.iter().any(|d| d.name == *display_unit)
                        {
                            return e(format!(
                                "{}: {display_unit} is not a display unit of {unit}",
                                v.name
                            ));
                        }
                    } else if !display_unit.is_empty() {
                        return e(format!("{}: display unit without a unit", v.name));
                    }
                    if let (Some(a), Some(b)) = (min, max) {
                        if a > b {
                            return e(format!("{}: min {a} > max {b}", v.name));
                        }
                    }
                    if let Some(s) = v.start {
                        if min.is_some_and(|m| s < m)
                            || max.is_some_and(|m| s > m)
                            || !s.is_finite()
                        {
                            return e(format!("{}: start {s} outside its range", v.name));
                        }
                    }
                }
                Kind::Integer { min, max } => {
                    if let Some(s) = v.start {
                        if s.fract() != 0.0
                            || min.is_some_and(|m| s < f64::from(m))
                            || max.is_some_and(|m| s > f64::from(m))
                        {
                            return e(format!("{}: start {s} outside its range", v.name));
                        }
                    }
                }
                Kind::Boolean => {
                    if v.start.is_some_and(|s| s != 0.0 && s != 1.0) {
                        return e(format!("{}: Boolean start must be 0 or 1", v.name));
                    }
                }
                Kind::String { start } => {
                    if v.start.is_some() {
                        return e(format!(
                            "{}: a String variable declares its start in Kind::String",
                            v.name
                        ));
                    }
                    if v.variability == Variability::Continuous {
                        return e(format!("{}: only Real variables can be continuous", v.name));
                    }
                    if let Some(s) = start {
                        if s.contains('\0') || s.len() > MAX_STRING_BYTES {
                            return e(format!(
                                "{}: start holds a NUL byte or is longer than {MAX_STRING_BYTES} bytes",
                                v.name
                            ));
                        }
                    }
                }
                Kind::Enumeration { declared_type } => {
                    let Some(t) = self.enumeration(declared_type) else {
                        return e(format!("{}: unknown type {declared_type}", v.name));
                    };
                    if let Some(s) = v.start {
                        if s.fract() != 0.0 || t.item(s as i32).is_none() {
                            return e(format!(
                                "{}: start {s} is not an item of {}",
                                v.name, t.name
                            ));
                        }
                    }
                }
            }
        }
        for (i, t) in self.types.iter().enumerate() {
            if self.types[i + 1..].iter().any(|o| o.name == t.name) {
                return e(format!("duplicate type {}", t.name));
            }
            if t.items.is_empty() {
                return e(format!("type {} has no items", t.name));
            }
            for (j, it) in t.items.iter().enumerate() {
                let ident = !it.name.is_empty()
                    && it
                        .name
                        .chars()
                        .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
                if !ident {
                    return e(format!(
                        "type {}: item name {:?} is not an identifier",
                        t.name, it.name
                    ));
                }
                if t.items[j + 1..]
                    .iter()
                    .any(|o| o.name == it.name || o.value == it.value)
                {
                    return e(format!("type {}: duplicate item {}", t.name, it.name));
                }
            }
        }
        Ok(())
    }

    /// The enumeration type named `name`.
    pub fn enumeration(&self, name: &str) -> Option<&EnumerationType> {
        self.types.iter().find(|t| t.name == name)
    }

    /// The same interface with FMI 3.0 array outputs. Each array has a name and a value
    /// reference of its own (unique among the variables and the arrays) and at least one
    /// element; its elements are distinct Real outputs of one unit and one variability. The GUID
    /// covers the arrays.
    pub fn with_arrays(mut self, arrays: Vec<ArrayVariable>) -> Result<Self, InterfaceError> {
        let e = |m: String| Err(InterfaceError(m));
        let mut elements = Vec::with_capacity(arrays.len());
        for (k, a) in arrays.iter().enumerate() {
            let earlier = &arrays[..k];
            if self.by_name(a.name).is_some() || earlier.iter().any(|b| b.name == a.name) {
                return e(format!("array {}: its name is taken", a.name));
            }
            if self.index_of(a.value_reference).is_some()
                || earlier
                    .iter()
                    .any(|b| b.value_reference == a.value_reference)
            {
                return e(format!(
                    "array {}: value reference {} is taken",
                    a.name, a.value_reference
                ));
            }
            if a.elements.is_empty() {
                return e(format!("array {}: no elements", a.name));
            }
            let mut vrs = Vec::with_capacity(a.elements.len());
            for (j, n) in a.elements.iter().enumerate() {
                let Some(v) = self.by_name(n) else {
                    return e(format!("array {}: unknown element {n}", a.name));
                };
                let first = self.by_name(a.elements[0]).expect("checked first");
                if !matches!(v.kind, Kind::Real { .. })
                    || v.causality != Causality::Output
                    || v.unit() != first.unit()
                    || v.variability != first.variability
                {
                    return e(format!(
                        "array {}: element {n} is not a Real output with the unit and variability of {}",
                        a.name, first.name
                    ));
                }
                if a.elements[..j].contains(n) {
                    return e(format!("array {}: element {n} listed twice", a.name));
                }
                vrs.push(v.value_reference);
            }
            elements.push(vrs);
        }
        self.arrays = arrays;
        self.array_elements = elements;
        self.guid = guid_of(&self.fingerprint());
        Ok(self)
    }

    /// The array output with this value reference and the value references of its elements.
    pub fn array(&self, value_reference: u32) -> Option<(&ArrayVariable, &[u32])> {
        self.arrays
            .iter()
            .position(|a| a.value_reference == value_reference)
            .map(|k| (&self.arrays[k], self.array_elements[k].as_slice()))
    }

    /// Index into `variables` of the variable with this value reference.
    pub fn index_of(&self, value_reference: u32) -> Option<usize> {
        self.index.get(value_reference)
    }

    /// `variables[i].base_type()`, from a compact table.
    #[inline]
    pub fn base_type_of(&self, i: usize) -> BaseType {
        self.kinds[i].0
    }

    /// Whether `variables[i]` is the independent variable (time), from a compact table.
    #[inline]
    pub fn is_independent(&self, i: usize) -> bool {
        self.kinds[i].1
    }

    /// The variable named `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The GUID: a hash of the interface, formatted as a braced UUID. It changes exactly when
    /// something an importer relies on changes (see [`ModelInfo::fingerprint`]).
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The interface-defining text the GUID is a hash of: the model identifier, every
    /// variable's name, value reference, type and type attributes, causality, variability and
    /// start, and every enumeration type's items. Descriptions are not part of it.
    pub fn fingerprint(&self) -> String {
        let mut s = format!("{}\n", self.model_identifier);
        for v in &self.variables {
            let _ = writeln!(
                s,
                "{}|{}|{:?}|{}|{}|{:?}",
                v.name,
                v.value_reference,
                v.kind,
                v.causality.as_str(),
                v.variability.as_str(),
                v.start
            );
        }
        for t in &self.types {
            let items: Vec<String> = t
                .items
                .iter()
                .map(|i| format!("{}={}", i.name, i.value))
                .collect();
            let _ = writeln!(s, "type {}: {}", t.name, items.join(","));
        }
        for a in &self.arrays {
            let _ = writeln!(
                s,
                "array {}|{}|{}",
                a.name,
                a.value_reference,
                a.elements.join(",")
            );
        }
        s
    }

    /// The FMI 2.0 `modelDescription.xml` (Co-Simulation).
    pub fn fmi2_model_description(&self) -> String {
        let mut x = String::new();
        let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
        let _ = writeln!(
            x,
            r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" author="{}" version="{}" generationTool="{}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
            xml_escape(self.model_name),
            self.guid,
            xml_escape(self.description),
            xml_escape(self.author),
            xml_escape(self.version),
            xml_escape(self.generation_tool),
        );
        let _ = writeln!(
            x,
            r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>"#,
            xml_escape(self.model_identifier)
        );
        self.write_units(&mut x);
        if !self.types.is_empty() {
            let _ = writeln!(x, "  <TypeDefinitions>");
            for t in &self.types {
                let _ = writeln!(
                    x,
                    r#"    <SimpleType name="{}" description="{}">"#,
                    xml_escape(t.name),
                    xml_escape(t.description)
                );
                let _ = writeln!(x, "      <Enumeration>");
                for it in &t.items {
                    let _ = writeln!(
                        x,
                        r#"        <Item name="{}" value="{}" description="{}"/>"#,
                        xml_escape(it.name),
                        it.value,
                        xml_escape(it.description)
                    );
                }
                let _ = writeln!(x, "      </Enumeration>");
                let _ = writeln!(x, "    </SimpleType>");
            }
            let _ = writeln!(x, "  </TypeDefinitions>");
        }
        let _ = writeln!(x, "  <LogCategories>");
        for (c, d) in Category::ALL.iter().zip(self.category_descriptions) {
            let _ = writeln!(
                x,
                r#"    <Category name="{}" description="{}"/>"#,
                c.name(),
                xml_escape(d)
            );
        }
        let _ = writeln!(x, "  </LogCategories>");
        if let Some(d) = self.default_experiment {
            let _ = writeln!(
                x,
                r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
                fmt_real(d.start_time_s),
                fmt_real(d.stop_time_s),
                fmt_real(d.step_size_s)
            );
        }
        let _ = writeln!(x, "  <ModelVariables>");
        let mut outputs = Vec::new();
        let mut calculated = Vec::new();
        for (i, v) in self.variables.iter().enumerate() {
            let index = i + 1;
            let mut attrs = format!(
                r#"name="{}" valueReference="{}" description="{}" causality="{}" variability="{}""#,
                xml_escape(v.name),
                v.value_reference,
                xml_escape(v.description),
                v.causality.as_str(),
                v.variability.as_str()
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
            let (tag, type_attrs) = type_element(v);
            let _ = writeln!(x, "    <!-- index {index} -->");
            let _ = writeln!(x, "    <ScalarVariable {attrs}>");
            let _ = writeln!(x, "      <{tag}{type_attrs}/>");
            let _ = writeln!(x, "    </ScalarVariable>");
        }
        let _ = writeln!(x, "  </ModelVariables>");
        let _ = writeln!(x, "  <ModelStructure>");
        if !outputs.is_empty() {
            let _ = writeln!(x, "    <Outputs>");
            for i in &outputs {
                let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
            }
            let _ = writeln!(x, "    </Outputs>");
        }
        let mut initial: Vec<usize> = outputs.iter().chain(calculated.iter()).copied().collect();
        initial.sort_unstable();
        if !initial.is_empty() {
            let _ = writeln!(x, "    <InitialUnknowns>");
            for i in &initial {
                let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
            }
            let _ = writeln!(x, "    </InitialUnknowns>");
        }
        let _ = writeln!(x, "  </ModelStructure>");
        let _ = writeln!(x, "</fmiModelDescription>");
        x
    }

    /// The FMI 3.0 `modelDescription.xml` (Co-Simulation) from the same variable table: the
    /// same names, value references, units, display units, ranges, start values and log
    /// categories as [`ModelInfo::fmi2_model_description`]; Real variables are `Float64`,
    /// Integer ones `Int32`, Enumerations refer to an `EnumerationType`; the instantiation
    /// token is the GUID. `mightReturnEarlyFromDoStep`: a step that reaches the end of the
    /// model's run (a [`crate::StepOutcome::Terminated`]) returns early when the importer
    /// allows it (see [`crate::fmi3`]).
    pub fn fmi3_model_description(&self) -> String {
        let mut x = String::new();
        let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
        let _ = writeln!(
            x,
            r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" instantiationToken="{}" description="{}" author="{}" version="{}" generationTool="{}" variableNamingConvention="structured">"#,
            xml_escape(self.model_name),
            self.guid,
            xml_escape(self.description),
            xml_escape(self.author),
            xml_escape(self.version),
            xml_escape(self.generation_tool),
        );
        let _ = writeln!(
            x,
            r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" mightReturnEarlyFromDoStep="true" hasEventMode="false"/>"#,
            xml_escape(self.model_identifier)
        );
        self.write_units(&mut x);
        if !self.types.is_empty() {
            let _ = writeln!(x, "  <TypeDefinitions>");
            for t in &self.types {
                let _ = writeln!(
                    x,
                    r#"    <EnumerationType name="{}" description="{}">"#,
                    xml_escape(t.name),
                    xml_escape(t.description)
                );
                for it in &t.items {
                    let _ = writeln!(
                        x,
                        r#"      <Item name="{}" value="{}" description="{}"/>"#,
                        xml_escape(it.name),
                        it.value,
                        xml_escape(it.description)
                    );
                }
                let _ = writeln!(x, "    </EnumerationType>");
            }
            let _ = writeln!(x, "  </TypeDefinitions>");
        }
        let _ = writeln!(x, "  <LogCategories>");
        for (c, d) in Category::ALL.iter().zip(self.category_descriptions) {
            let _ = writeln!(
                x,
                r#"    <Category name="{}" description="{}"/>"#,
                c.name(),
                xml_escape(&crate::fmi3::fmi3_wording("", d))
            );
        }
        let _ = writeln!(x, "  </LogCategories>");
        if let Some(d) = self.default_experiment {
            let _ = writeln!(
                x,
                r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
                fmt_real(d.start_time_s),
                fmt_real(d.stop_time_s),
                fmt_real(d.step_size_s)
            );
        }
        let _ = writeln!(x, "  <ModelVariables>");
        let mut outputs = Vec::new();
        let mut initial = Vec::new();
        for v in &self.variables {
            let mut attrs = format!(
                r#"name="{}" valueReference="{}" description="{}" causality="{}" variability="{}""#,
                xml_escape(v.name),
                v.value_reference,
                xml_escape(&crate::fmi3::fmi3_wording("", v.description)),
                v.causality.as_str(),
                v.variability.as_str()
            );
            match v.causality {
                Causality::Parameter => attrs.push_str(r#" initial="exact""#),
                Causality::CalculatedParameter => {
                    attrs.push_str(r#" initial="calculated""#);
                    initial.push(v.value_reference);
                }
                Causality::Output => {
                    outputs.push(v.value_reference);
                    initial.push(v.value_reference);
                }
                _ => {}
            }
            let (tag, type_attrs) = type_element(v);
            let tag = match tag {
                "Real" => "Float64",
                "Integer" => "Int32",
                t => t,
            };
            match &v.kind {
                Kind::String { start } => {
                    let _ = writeln!(x, "    <{tag} {attrs}>");
                    if let Some(s) = start {
                        let _ = writeln!(x, r#"      <Start value="{}"/>"#, xml_escape(s));
                    }
                    let _ = writeln!(x, "    </{tag}>");
                }
                _ => {
                    let _ = writeln!(x, "    <{tag} {attrs}{type_attrs}/>");
                }
            }
        }
        for (a, vrs) in self.arrays.iter().zip(&self.array_elements) {
            let first = &self.variables[self.index_of(vrs[0]).expect("checked")];
            let unit = first.unit();
            let unit_attr = if unit.is_empty() {
                String::new()
            } else {
                format!(r#" unit="{}""#, xml_escape(unit))
            };
            let _ = writeln!(
                x,
                r#"    <Float64 name="{}" valueReference="{}" description="{}" causality="output" variability="{}"{unit_attr}>"#,
                xml_escape(a.name),
                a.value_reference,
                xml_escape(&crate::fmi3::fmi3_wording("", a.description)),
                first.variability.as_str()
            );
            let _ = writeln!(x, r#"      <Dimension start="{}"/>"#, vrs.len());
            let _ = writeln!(x, "    </Float64>");
            outputs.push(a.value_reference);
            initial.push(a.value_reference);
        }
        let _ = writeln!(x, "  </ModelVariables>");
        let _ = writeln!(x, "  <ModelStructure>");
        for vr in &outputs {
            let _ = writeln!(x, r#"    <Output valueReference="{vr}"/>"#);
        }
        for vr in &initial {
            let _ = writeln!(x, r#"    <InitialUnknown valueReference="{vr}"/>"#);
        }
        let _ = writeln!(x, "  </ModelStructure>");
        let _ = writeln!(x, "</fmiModelDescription>");
        x
    }

    fn write_units(&self, x: &mut String) {
        let used: Vec<&str> = units::CATALOGUE
            .iter()
            .map(|u| u.name)
            .filter(|n| self.variables.iter().any(|v| v.unit() == *n))
            .collect();
        if used.is_empty() {
            return;
        }
        let _ = writeln!(x, "  <UnitDefinitions>");
        for name in used {
            let u = units::unit(name).expect("from the catalogue");
            let _ = writeln!(x, r#"    <Unit name="{}">"#, xml_escape(u.name));
            let base: Vec<String> = u
                .base
                .iter()
                .map(|(b, e)| format!(r#"{b}="{e}""#))
                .collect();
            if base.is_empty() {
                let _ = writeln!(x, "      <BaseUnit/>");
            } else {
                let _ = writeln!(x, "      <BaseUnit {}/>", base.join(" "));
            }
            for d in u.display {
                let _ = writeln!(
                    x,
                    r#"      <DisplayUnit name="{}" factor="{}"/>"#,
                    xml_escape(d.name),
                    fmt_real(d.factor)
                );
            }
            let _ = writeln!(x, "    </Unit>");
        }
        let _ = writeln!(x, "  </UnitDefinitions>");
    }

    /// `documentation/index.html`: the model's own introduction followed by the variable and
    /// type tables generated from the interface.
    pub fn documentation_html(&self) -> String {
        let mut h = String::from(self.documentation_html);
        let _ = writeln!(
            h,
            "<h2 id=\"types\">Named choices</h2>\n<p>Every switch is an Enumeration: tools show the item names; the value is what fmi2SetInteger takes.</p>\n<table>\n<tr><th>type</th><th>value</th><th>item</th><th>meaning</th></tr>"
        );
        for t in &self.types {
            for (k, it) in t.items.iter().enumerate() {
                let first = if k == 0 {
                    format!(
                        "<td rowspan=\"{}\"><code>{}</code><br>{}</td>",
                        t.items.len(),
                        t.name,
                        xml_escape(t.description)
                    )
                } else {
                    String::new()
                };
                let _ = writeln!(
                    h,
                    "<tr>{first}<td>{}</td><td><code>{}</code></td><td>{}</td></tr>",
                    it.value,
                    it.name,
                    xml_escape(it.description)
                );
            }
        }
        h.push_str("</table>\n");
        let _ = write!(
            h,
            "<h2 id=\"variables\">Variables</h2>\n<p>Generated from the variable table; GUID {}.</p>\n<table>\n<tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th><th>unit (display)</th><th>start</th><th>range</th><th>description</th></tr>\n",
            self.guid
        );
        for v in &self.variables {
            let _ = writeln!(
                h,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                v.name,
                v.value_reference,
                self.type_text(v),
                v.causality.as_str(),
                v.variability.as_str(),
                xml_escape(&unit_text(v)),
                xml_escape(&self.start_text(v)),
                xml_escape(&self.range_text(v)),
                xml_escape(v.description)
            );
        }
        h.push_str("</table>\n");
        if !self.arrays.is_empty() {
            h.push_str("<h2 id=\"arrays\">FMI 3.0 array outputs</h2>\n<p>In the FMI 3.0 FMU these outputs are also arrays: one Float64 variable with a Dimension, read with fmi3GetFloat64 (one value per element, in order). The FMI 2.0 FMU has the scalars only.</p>\n<table>\n<tr><th>name</th><th>vr</th><th>elements</th><th>unit</th><th>description</th></tr>\n");
            for (a, vrs) in self.arrays.iter().zip(&self.array_elements) {
                let first = &self.variables[self.index_of(vrs[0]).expect("checked")];
                let _ = writeln!(
                    h,
                    "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                    a.name,
                    a.value_reference,
                    a.elements
                        .iter()
                        .map(|n| format!("<code>{n}</code>"))
                        .collect::<Vec<_>>()
                        .join(", "),
                    xml_escape(&unit_text(first)),
                    xml_escape(a.description)
                );
            }
            h.push_str("</table>\n");
        }
        h.push_str("</body>\n</html>\n");
        h
    }

    fn type_text(&self, v: &Variable) -> String {
        match v.kind {
            Kind::Real { .. } => "Real".into(),
            Kind::Integer { .. } => "Integer".into(),
            Kind::Boolean => "Boolean".into(),
            Kind::Enumeration { declared_type } => format!("Enumeration {declared_type}"),
            Kind::String { .. } => "String".into(),
        }
    }

    /// The start value as text (item name for enumerations, true/false for Booleans, the text in
    /// double quotes for Strings).
    pub fn start_text(&self, v: &Variable) -> String {
        if let Kind::String { start } = &v.kind {
            return start
                .as_ref()
                .map_or_else(String::new, |s| format!("\"{s}\""));
        }
        let Some(s) = v.start else {
            return String::new();
        };
        match v.kind {
            Kind::Real { .. } => fmt_number(s),
            Kind::Integer { .. } => format!("{}", s as i64),
            Kind::Boolean => (s != 0.0).to_string(),
            Kind::Enumeration { declared_type } => self
                .enumeration(declared_type)
                .and_then(|t| t.item(s as i32))
                .map_or_else(|| format!("{s}"), |i| format!("{} ({})", i.value, i.name)),
            Kind::String { .. } => unreachable!("answered above"),
        }
    }

    /// The allowed values as text, for messages and documentation.
    pub fn range_text(&self, v: &Variable) -> String {
        match v.kind {
            Kind::Real { unit, min, max, .. } => {
                if min.is_none() && max.is_none() {
                    return String::new();
                }
                let lo = min.map_or("-inf".to_string(), fmt_number);
                let hi = max.map_or("inf".to_string(), fmt_number);
                if unit.is_empty() || unit == "1" {
                    format!("[{lo}, {hi}]")
                } else {
                    format!("[{lo}, {hi}] {unit}")
                }
            }
            Kind::Integer { min, max } => {
                let lo = min.map_or("-inf".to_string(), |x| x.to_string());
                let hi = max.map_or("inf".to_string(), |x| x.to_string());
                format!("[{lo}, {hi}]")
            }
            Kind::Boolean => "{false, true}".into(),
            Kind::Enumeration { declared_type } => self
                .enumeration(declared_type)
                .map(EnumerationType::items_text)
                .unwrap_or_default(),
            Kind::String { .. } => format!("text, at most {MAX_STRING_BYTES} bytes"),
        }
    }
}

fn unit_text(v: &Variable) -> String {
    match v.kind {
        Kind::Real {
            unit, display_unit, ..
        } => {
            if display_unit.is_empty() {
                unit.to_string()
            } else {
                format!("{unit} ({display_unit})")
            }
        }
        _ => String::new(),
    }
}

/// The type element of a ScalarVariable: (tag, attributes).
fn type_element(v: &Variable) -> (&'static str, String) {
    let mut a = String::new();
    let int = |x: f64| x as i64;
    match &v.kind {
        Kind::Real {
            unit,
            display_unit,
            min,
            max,
        } => {
            if !unit.is_empty() {
                let _ = write!(a, r#" unit="{}""#, xml_escape(unit));
            }
            if !display_unit.is_empty() {
                let _ = write!(a, r#" displayUnit="{}""#, xml_escape(display_unit));
            }
            if let Some(m) = min {
                let _ = write!(a, r#" min="{}""#, fmt_real(*m));
            }
            if let Some(m) = max {
                let _ = write!(a, r#" max="{}""#, fmt_real(*m));
            }
            if let Some(s) = v.start {
                let _ = write!(a, r#" start="{}""#, fmt_real(s));
            }
            ("Real", a)
        }
        Kind::Integer { min, max } => {
            if let Some(m) = min {
                let _ = write!(a, r#" min="{m}""#);
            }
            if let Some(m) = max {
                let _ = write!(a, r#" max="{m}""#);
            }
            if let Some(s) = v.start {
                let _ = write!(a, r#" start="{}""#, int(s));
            }
            ("Integer", a)
        }
        Kind::Boolean => {
            if let Some(s) = v.start {
                let _ = write!(a, r#" start="{}""#, s != 0.0);
            }
            ("Boolean", a)
        }
        Kind::Enumeration { declared_type } => {
            let _ = write!(a, r#" declaredType="{}""#, xml_escape(declared_type));
            if let Some(s) = v.start {
                let _ = write!(a, r#" start="{}""#, int(s));
            }
            ("Enumeration", a)
        }
        Kind::String { start } => {
            if let Some(s) = start {
                let _ = write!(a, r#" start="{}""#, xml_escape(s));
            }
            ("String", a)
        }
    }
}

/// A named group of variables for OSP tools: a `<Generic>` group of an OSP-IS 1.0
/// OspModelDescription (the typed groups of the OSP ontology, `Force`, `LinearVelocity`, …, fix
/// the count and causality of their members; HyperSpin's groups are generic collections).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VariableGroup {
    pub name: &'static str,
    pub variables: &'static [&'static str],
}

impl ModelInfo {
    /// The `<model>_OspModelDescription.xml` of the Open Simulation Platform interface
    /// specification (OSP-IS 1.0, read by libcosim next to the FMU), grouping `groups`; each
    /// variable's unit is declared. Fails when a group names an unknown variable.
    pub fn osp_model_description(
        &self,
        groups: &[VariableGroup],
    ) -> Result<String, InterfaceError> {
        let mut used_units: Vec<&'static str> = Vec::new();
        for g in groups {
            for n in g.variables {
                let v = self.by_name(n).ok_or_else(|| {
                    InterfaceError(format!("OSP group {}: unknown variable {n}", g.name))
                })?;
                let u = v.unit();
                if !u.is_empty() && !used_units.contains(&u) {
                    used_units.push(u);
                }
            }
        }
        let mut x = String::new();
        let _ = writeln!(x, r#"<?xml version="1.0" encoding="utf-8"?>"#);
        let _ = writeln!(
            x,
            r#"<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.0" version="1.0">"#
        );
        let _ = writeln!(x, "    <UnitDefinitions>");
        for name in &used_units {
            let u = units::unit(name).expect("checked by ModelInfo::check");
            let exp = |b: &str| u.base.iter().find(|(k, _)| *k == b).map_or(0, |(_, e)| *e);
            let _ = writeln!(x, r#"        <Unit name="{}">"#, xml_escape(u.name));
            let _ = writeln!(
                x,
                r#"            <BaseUnit kg="{}" m="{}" s="{}" A="{}" K="{}" mol="{}" cd="{}" rad="{}" factor="1.0" offset="0.0"/>"#,
                exp("kg"),
                exp("m"),
                exp("s"),
                exp("A"),
                exp("K"),
                exp("mol"),
                exp("cd"),
                exp("rad")
            );
            let _ = writeln!(x, "        </Unit>");
        }
        let _ = writeln!(x, "    </UnitDefinitions>");
        let _ = writeln!(x, "    <VariableGroups>");
        for g in groups {
            let _ = writeln!(x, r#"        <Generic name="{}">"#, xml_escape(g.name));
            for n in g.variables {
                let u = self.by_name(n).expect("checked above").unit();
                if u.is_empty() {
                    let _ = writeln!(x, r#"            <Variable ref="{}"/>"#, xml_escape(n));
                } else {
                    let _ = writeln!(
                        x,
                        r#"            <Variable ref="{}" unit="{}"/>"#,
                        xml_escape(n),
                        xml_escape(u)
                    );
                }
            }
            let _ = writeln!(x, "        </Generic>");
        }
        let _ = writeln!(x, "    </VariableGroups>");
        let _ = writeln!(x, "</OspModelDescription>");
        Ok(x)
    }
}

/// A number for messages: plain between 1e-3 and 1e6, else in scientific notation (`1e-6`,
/// `2.5e7`); zero as `0`.
pub fn fmt_number(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 {
        "0".into()
    } else if (1e-3..1e6).contains(&a) || !a.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Escape text for an XML attribute (the markup characters, and the white space that an XML
/// parser would otherwise normalise to a space: tab, line feed, carriage return).
pub fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\t', "&#9;")
        .replace('\n', "&#10;")
        .replace('\r', "&#13;")
}

/// Shortest round-trip representation of a real, with an upper-case exponent.
pub fn fmt_real(x: f64) -> String {
    format!("{x:?}").replace('e', "E")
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

/// A braced UUID-formatted hash of `fingerprint`.
fn guid_of(fingerprint: &str) -> String {
    let x = format!("{:032x}", fnv1a_128(fingerprint.as_bytes()));
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[0..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn real(name: &'static str, vr: u32, causality: Causality, start: Option<f64>) -> Variable {
        Variable {
            name,
            value_reference: vr,
            kind: Kind::Real {
                unit: "m",
                display_unit: "km",
                min: Some(0.0),
                max: Some(10.0),
            },
            causality,
            variability: if causality == Causality::Output {
                Variability::Continuous
            } else {
                Variability::Fixed
            },
            start,
            description: "d",
        }
    }

    fn info(vars: Vec<Variable>, types: Vec<EnumerationType>) -> Result<ModelInfo, InterfaceError> {
        ModelInfo::new(
            "M",
            "M",
            "m",
            "0",
            vars,
            types,
            ["a", "b", "c", "d"],
            None,
            "<html><body>",
        )
    }

    #[test]
    fn array_outputs_are_checked_in_the_fmi3_description_and_in_the_guid() {
        let vars = || {
            vec![
                real("p", 1, Causality::Parameter, Some(1.0)),
                real("x", 2, Causality::Output, None),
                real("y", 3, Causality::Output, None),
            ]
        };
        let array = |vr, elements| ArrayVariable {
            name: "v",
            value_reference: vr,
            description: "vector",
            elements,
        };
        let plain = info(vars(), vec![]).unwrap();
        let with = info(vars(), vec![])
            .unwrap()
            .with_arrays(vec![array(10, &["x", "y"])])
            .unwrap();
        assert_ne!(plain.guid(), with.guid(), "the GUID covers the arrays");
        let (a, vrs) = with.array(10).expect("array by value reference");
        assert_eq!((a.name, vrs), ("v", &[2, 3][..]));
        assert!(with.array(2).is_none());
        let xml = with.fmi3_model_description();
        assert!(xml.contains(
            r#"<Float64 name="v" valueReference="10" description="vector" causality="output" variability="continuous" unit="m">"#
        ));
        assert!(xml.contains(r#"<Dimension start="2"/>"#));
        assert!(xml.contains(r#"<Output valueReference="10"/>"#));
        assert!(!with.fmi2_model_description().contains(r#"name="v""#));
        for (bad, why) in [
            (array(2, &["x", "y"]), "value reference 2 is taken"),
            (array(10, &["x", "z"]), "unknown element z"),
            (array(10, &["x", "p"]), "element p is not a Real output"),
            (array(10, &["x", "x"]), "element x listed twice"),
            (array(10, &[]), "no elements"),
        ] {
            let e = info(vars(), vec![])
                .unwrap()
                .with_arrays(vec![bad])
                .unwrap_err();
            assert!(e.0.contains(why), "{e}");
        }
    }

    #[test]
    fn value_reference_lookup_dense_and_sparse_agree() {
        let small = [0, 5, 7];
        let large = [0, 5, VrIndex::DENSE_MAX_VR + 1];
        for vrs in [small, large] {
            let vars: Vec<Variable> = vrs
                .iter()
                .map(|&vr| real("x", vr, Causality::Output, None))
                .collect();
            let index = VrIndex::new(&vars);
            assert_eq!(
                matches!(index, VrIndex::Dense(_)),
                vrs == small,
                "dense only for small value references"
            );
            for (i, &vr) in vrs.iter().enumerate() {
                assert_eq!(index.get(vr), Some(i));
            }
            for vr in [1, 6, 8, VrIndex::DENSE_MAX_VR, u32::MAX] {
                assert_eq!(index.get(vr), None, "value reference {vr}");
            }
        }
    }

    fn choice() -> EnumerationType {
        EnumerationType {
            name: "Choice",
            description: "c",
            items: vec![
                EnumerationItem {
                    name: "one",
                    value: 1,
                    description: "first",
                },
                EnumerationItem {
                    name: "two",
                    value: 2,
                    description: "second",
                },
            ],
        }
    }

    #[test]
    fn value_references_must_be_unique_across_base_types() {
        let mut b = real("b", 7, Causality::Parameter, Some(1.0));
        b.kind = Kind::Boolean;
        let r = info(
            vec![real("a", 7, Causality::Parameter, Some(1.0)), b],
            vec![],
        );
        assert!(r.unwrap_err().0.contains("value reference 7"));
    }

    #[test]
    fn start_outside_range_and_unknown_units_are_rejected() {
        let r = info(vec![real("a", 1, Causality::Parameter, Some(11.0))], vec![]);
        assert!(r.unwrap_err().0.contains("outside"));
        let mut v = real("a", 1, Causality::Parameter, Some(1.0));
        v.kind = Kind::Real {
            unit: "furlong",
            display_unit: "",
            min: None,
            max: None,
        };
        assert!(info(vec![v], vec![]).unwrap_err().0.contains("furlong"));
    }

    #[test]
    fn enumeration_variables_refer_to_a_simple_type() {
        let v = Variable {
            name: "c",
            value_reference: 3,
            kind: Kind::Enumeration {
                declared_type: "Choice",
            },
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            start: Some(2.0),
            description: "a choice",
        };
        let m = info(vec![v.clone()], vec![choice()]).unwrap();
        let xml = m.fmi2_model_description();
        assert!(xml.contains(r#"<SimpleType name="Choice" description="c">"#));
        assert!(xml.contains(r#"<Item name="two" value="2" description="second"/>"#));
        assert!(xml.contains(r#"<Enumeration declaredType="Choice" start="2"/>"#));
        assert_eq!(
            m.range_text(&m.variables[0]),
            "{1 one (first), 2 two (second)}"
        );
        let mut bad = v;
        bad.start = Some(3.0);
        assert!(info(vec![bad.clone()], vec![choice()]).is_err());
        assert!(info(vec![bad], vec![]).is_err());
    }

    #[test]
    fn guid_follows_the_interface_not_the_descriptions() {
        let a = info(vec![real("a", 1, Causality::Parameter, Some(1.0))], vec![]).unwrap();
        let mut v = real("a", 1, Causality::Parameter, Some(1.0));
        v.description = "another text";
        let b = info(vec![v], vec![]).unwrap();
        assert_eq!(a.guid(), b.guid());
        let c = info(vec![real("a", 2, Causality::Parameter, Some(1.0))], vec![]).unwrap();
        assert_ne!(a.guid(), c.guid());
        assert_eq!(a.guid().len(), 38);
    }

    #[test]
    fn string_variables_have_their_start_in_the_xml_and_the_tables() {
        let m = crate::testmodel::info();
        let xml = m.fmi2_model_description();
        assert!(
            xml.contains(r#"<String start="a&lt;b &amp; &quot;c&quot;"/>"#),
            "{xml}"
        );
        assert!(xml.contains(r#"<String start=""/>"#));
        let label = m.by_name("label").unwrap();
        assert_eq!(label.base_type(), BaseType::String);
        assert_eq!(m.start_text(label), "\"a<b & \"c\"\"");
        let html = m.documentation_html();
        assert!(html.contains("<td>String</td>"), "{html}");
        // A String parameter needs its start, a String output must not have one, and a String
        // cannot be continuous.
        let mut v = label.clone();
        v.kind = Kind::String { start: None };
        assert!(info(vec![v.clone()], vec![])
            .unwrap_err()
            .0
            .contains("start"));
        v.causality = Causality::Output;
        v.variability = Variability::Continuous;
        assert!(info(vec![v], vec![]).unwrap_err().0.contains("continuous"));
        assert_eq!(xml_escape("a\nb\tc"), "a&#10;b&#9;c");
    }
}
