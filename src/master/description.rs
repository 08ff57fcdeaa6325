//! Reading `modelDescription.xml` (FMI 2.0) with quick-xml and serde, tolerantly: unknown
//! elements and attributes (`xmlns:xsi`, vendor annotations, tool-specific extras) are
//! ignored, and only what the master needs is required.

use super::error::{MasterError, Result};
use super::schema::*;
use std::path::Path;

/// The base type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarKind {
    /// `Real`.
    Real,
    /// `Integer`.
    Integer,
    /// `Boolean`.
    Boolean,
    /// `String` (not connectable by this master).
    String,
    /// `Enumeration` (carried as an integer).
    Enumeration,
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// `parameter`.
    Parameter,
    /// `calculatedParameter`.
    CalculatedParameter,
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// `local` (the default).
    Local,
    /// `independent`.
    Independent,
}

/// One `ScalarVariable`.
#[derive(Clone, Debug)]
pub struct ScalarVariable {
    /// Its name.
    pub name: String,
    /// Its value reference.
    pub vr: u32,
    /// Base type.
    pub kind: VarKind,
    /// Causality.
    pub causality: Causality,
    /// The `variability` attribute (default `continuous`).
    pub variability: String,
    /// The `initial` attribute, if given.
    pub initial: Option<String>,
    /// The start value as written.
    pub start: Option<String>,
    /// The unit (from the variable or its declared type).
    pub unit: Option<String>,
    /// The `declaredType` attribute (an Enumeration's type name), if given.
    pub declared_type: Option<String>,
    /// The description.
    pub description: String,
}

/// A `Unit` of `UnitDefinitions` with its `BaseUnit`.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitDefinition {
    /// The unit name.
    pub name: String,
    /// The base unit (exponents of kg, m, s, A, K, mol, cd, rad; factor; offset).
    pub base: crate::units::BaseUnit,
}

/// The `DefaultExperiment`, where given.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    /// Start time (s).
    pub start_time_s: Option<f64>,
    /// Stop time (s).
    pub stop_time_s: Option<f64>,
    /// Tolerance.
    pub tolerance: Option<f64>,
    /// Step size (s).
    pub step_size_s: Option<f64>,
}

/// An output and the variables (0-based indices into `variables`) it depends on directly.
#[derive(Clone, Debug)]
pub struct OutputDependencies {
    /// 0-based index of the output in `variables`.
    pub output: usize,
    /// 0-based indices of its direct dependencies; `None` means "all inputs" (FMI 2.0 default).
    pub dependencies: Option<Vec<usize>>,
}

/// What the master needs from a `modelDescription.xml`.
#[derive(Clone, Debug)]
pub struct ModelDescription {
    /// `fmiVersion`.
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`.
    pub guid: String,
    /// `generationTool`, if any.
    pub generation_tool: String,
    /// `description`, if any.
    pub description: String,
    /// The co-simulation `modelIdentifier`.
    pub model_identifier: String,
    /// `canGetAndSetFMUstate`.
    pub can_get_and_set_fmu_state: bool,
    /// `canHandleVariableCommunicationStepSize`.
    pub can_handle_variable_step: bool,
    /// `needsExecutionTool`.
    pub needs_execution_tool: bool,
    /// `UnitDefinitions`.
    pub units: Vec<UnitDefinition>,
    /// `DefaultExperiment`.
    pub default_experiment: DefaultExperiment,
    /// `ModelVariables`, in order.
    pub variables: Vec<ScalarVariable>,
    /// `ModelStructure/Outputs`.
    pub outputs: Vec<OutputDependencies>,
    /// Attributes FMI 2.0 does not define, which the parse ignored (one line each).
    pub warnings: Vec<String>,
}

fn bad(path: &Path, reason: impl Into<String>) -> MasterError {
    MasterError::MalformedXml {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

fn flag(v: &Option<String>) -> bool {
    matches!(v.as_deref().map(str::trim), Some("true") | Some("1"))
}

fn number(path: &Path, what: &str, v: &Option<String>) -> Result<Option<f64>> {
    match v {
        None => Ok(None),
        Some(s) => s
            .trim()
            .parse::<f64>()
            .map(Some)
            .map_err(|_| bad(path, format!("{what} = `{s}` is not a number"))),
    }
}

impl RawBaseUnit {
    /// The base unit, with `path` and `unit` for the error message.
    pub(crate) fn to_base(&self, path: &Path, unit: &str) -> Result<crate::units::BaseUnit> {
        let mut exponents = [0i32; 8];
        let fields = [
            &self.kg, &self.m, &self.s, &self.a, &self.k, &self.mol, &self.cd, &self.rad,
        ];
        for (e, f) in exponents.iter_mut().zip(fields) {
            if let Some(s) = f {
                *e = s.trim().parse().map_err(|_| {
                    bad(
                        path,
                        format!("unit `{unit}`: exponent `{s}` is not an integer"),
                    )
                })?;
            }
        }
        Ok(crate::units::BaseUnit {
            exponents,
            factor: number(path, &format!("unit `{unit}` factor"), &self.factor)?.unwrap_or(1.0),
            offset: number(path, &format!("unit `{unit}` offset"), &self.offset)?.unwrap_or(0.0),
        })
    }
}

fn causality(path: &Path, name: &str, c: Option<&str>) -> Result<Causality> {
    Ok(match c.unwrap_or("local") {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        "independent" => Causality::Independent,
        other => {
            return Err(bad(
                path,
                format!("variable `{name}`: unknown causality `{other}`"),
            ))
        }
    })
}

/// Parses the text of a `modelDescription.xml`; `path` names it in errors.
pub fn parse(text: &str, path: &Path) -> Result<ModelDescription> {
    super::xml::check_depth(text, path)?;
    let raw: RawMd = quick_xml::de::from_str(text).map_err(|e| bad(path, e.to_string()))?;
    let fmi_version = raw
        .fmi_version
        .ok_or_else(|| bad(path, "no fmiVersion attribute"))?;
    if !fmi_version.trim().starts_with("2.") {
        return Err(MasterError::Unsupported {
            path: path.to_path_buf(),
            reason: format!("fmiVersion {fmi_version}: only FMI 2.0 is supported"),
        });
    }
    let cs = raw.co_simulation.ok_or_else(|| MasterError::Unsupported {
        path: path.to_path_buf(),
        reason: "not a co-simulation FMU (no <CoSimulation> element)".into(),
    })?;
    let model_identifier = cs
        .model_identifier
        .ok_or_else(|| bad(path, "<CoSimulation> has no modelIdentifier"))?;
    let mut units = Vec::new();
    for u in raw.unit_definitions.map(|u| u.units).unwrap_or_default() {
        let name = u.name.ok_or_else(|| bad(path, "a <Unit> has no name"))?;
        let base = u.base.unwrap_or_default().to_base(path, &name)?;
        units.push(UnitDefinition { name, base });
    }
    let type_units: Vec<(String, String)> = raw
        .type_definitions
        .map(|t| t.types)
        .unwrap_or_default()
        .into_iter()
        .filter_map(|t| Some((t.name?, t.real?.unit?)))
        .collect();
    let mut variables = Vec::new();
    for (i, v) in raw
        .model_variables
        .map(|m| m.vars)
        .unwrap_or_default()
        .into_iter()
        .enumerate()
    {
        let name = v
            .name
            .ok_or_else(|| bad(path, format!("ScalarVariable {} has no name", i + 1)))?;
        let vr_text =
            v.vr.ok_or_else(|| bad(path, format!("variable `{name}` has no valueReference")))?;
        let vr = vr_text.trim().parse::<u32>().map_err(|_| {
            bad(
                path,
                format!("variable `{name}`: valueReference `{vr_text}` is not an unsigned integer"),
            )
        })?;
        let (kind, attrs) = if let Some(a) = v.real {
            (VarKind::Real, a)
        } else if let Some(a) = v.integer {
            (VarKind::Integer, a)
        } else if let Some(a) = v.boolean {
            (VarKind::Boolean, a)
        } else if let Some(a) = v.string {
            (VarKind::String, a)
        } else if let Some(a) = v.enumeration {
            (VarKind::Enumeration, a)
        } else {
            return Err(bad(
                path,
                format!("variable `{name}` has no type element (Real, Integer, ...)"),
            ));
        };
        let unit = attrs.unit.clone().or_else(|| {
            let dt = attrs.declared_type.as_deref()?;
            type_units
                .iter()
                .find(|(n, _)| n == dt)
                .map(|(_, u)| u.clone())
        });
        variables.push(ScalarVariable {
            causality: causality(path, &name, v.causality.as_deref())?,
            name,
            vr,
            kind,
            variability: v.variability.unwrap_or_else(|| "continuous".into()),
            initial: v.initial,
            start: attrs.start,
            unit,
            declared_type: attrs.declared_type.clone(),
            description: v.description.unwrap_or_default(),
        });
    }
    let mut outputs = Vec::new();
    let unknowns = raw
        .model_structure
        .and_then(|s| s.outputs)
        .map(|o| o.unknowns)
        .unwrap_or_default();
    for u in unknowns {
        let output = index(path, u.index.as_deref().unwrap_or(""), variables.len())?;
        let dependencies = match u.dependencies {
            None => None,
            Some(d) => Some(
                d.split_whitespace()
                    .map(|s| index(path, s, variables.len()))
                    .collect::<Result<Vec<_>>>()?,
            ),
        };
        outputs.push(OutputDependencies {
            output,
            dependencies,
        });
    }
    let de = raw.default_experiment;
    let field = |f: fn(&RawExperiment) -> &Option<String>, what: &str| -> Result<Option<f64>> {
        match &de {
            Some(e) => number(path, &format!("DefaultExperiment {what}"), f(e)),
            None => Ok(None),
        }
    };
    let default_experiment = DefaultExperiment {
        start_time_s: field(|e| &e.start, "startTime")?,
        stop_time_s: field(|e| &e.stop, "stopTime")?,
        tolerance: field(|e| &e.tolerance, "tolerance")?,
        step_size_s: field(|e| &e.step, "stepSize")?,
    };
    Ok(ModelDescription {
        fmi_version,
        model_name: raw.model_name.unwrap_or_default(),
        guid: raw.guid.ok_or_else(|| bad(path, "no guid attribute"))?,
        generation_tool: raw.generation_tool.unwrap_or_default(),
        description: raw.description.unwrap_or_default(),
        model_identifier,
        can_get_and_set_fmu_state: flag(&cs.can_get_and_set_fmu_state),
        can_handle_variable_step: flag(&cs.can_handle_variable_step),
        needs_execution_tool: flag(&cs.needs_execution_tool),
        units,
        default_experiment,
        variables,
        outputs,
        warnings: super::attributes::unknown_attributes(text),
    })
}

fn index(path: &Path, s: &str, n: usize) -> Result<usize> {
    match s.trim().parse::<usize>() {
        Ok(i) if i >= 1 && i <= n => Ok(i - 1),
        _ => Err(bad(
            path,
            format!("ModelStructure index `{s}` is not in 1..={n}"),
        )),
    }
}

impl ModelDescription {
    /// The variable called `name`, with its index.
    pub fn variable(&self, name: &str) -> Option<(usize, &ScalarVariable)> {
        self.variables
            .iter()
            .enumerate()
            .find(|(_, v)| v.name == name)
    }

    /// The base unit of `unit`: this FMU's `UnitDefinitions` first, then the project table.
    pub fn base_unit(&self, unit: &str) -> Option<crate::units::BaseUnit> {
        self.units
            .iter()
            .find(|u| u.name == unit)
            .map(|u| u.base)
            .or_else(|| crate::units::base_unit(unit))
    }

    /// The direct dependencies of the output at `index` (`None`: every input).
    pub fn output_dependencies(&self, index: usize) -> Option<Option<&[usize]>> {
        self.outputs
            .iter()
            .find(|o| o.output == index)
            .map(|o| o.dependencies.as_deref())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0"?>
<fmiModelDescription xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" fmiVersion="2.0"
  modelName="m" guid="{g}" odd="1">
  <CoSimulation modelIdentifier="m" canGetAndSetFMUstate="true" extra="x"/>
  <TypeDefinitions><SimpleType name="Force"><Real quantity="Force" unit="N"/></SimpleType></TypeDefinitions>
  <VendorAnnotations><Tool name="t"><x/></Tool></VendorAnnotations>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="u" valueReference="0" causality="input"><Real declaredType="Force" start="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real/><Annotations/></ScalarVariable>
    <ScalarVariable name="z" valueReference="2" causality="output"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies="1"/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn tolerant_parse_reads_what_the_master_needs() {
        let md = parse(XML, Path::new("m.xml")).unwrap();
        assert_eq!(md.model_identifier, "m");
        assert!(md.can_get_and_set_fmu_state);
        assert_eq!(md.variables[0].unit.as_deref(), Some("N"));
        assert_eq!(md.variables[2].kind, VarKind::Integer);
        assert_eq!(md.output_dependencies(1), Some(Some(&[0][..])));
        assert_eq!(md.output_dependencies(2), Some(Some(&[][..])));
    }

    #[test]
    fn bad_index_and_missing_guid_are_malformed() {
        let e = parse(
            &XML.replace(r#"index="2""#, r#"index="9""#),
            Path::new("m.xml"),
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .contains("ModelStructure index `9` is not in 1..=3"),
            "{e}"
        );
        let e = parse(&XML.replace(r#"guid="{g}""#, ""), Path::new("m.xml")).unwrap_err();
        assert!(
            e.to_string()
                .contains("m.xml: malformed XML: no guid attribute"),
            "{e}"
        );
    }
}
