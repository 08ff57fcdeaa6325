//! The FMI 3.0 reader of `modelDescription.xml`, over the element tree of [`super::xml`]
//! (FMI 3.0 interleaves its variable elements, `<Float64>`, `<Int32>`, ..., in one list, whose
//! order a tree keeps).
//!
//! Supported: `<CoSimulation>`, Float64, Int32 and Boolean scalars, units from
//! `<UnitDefinitions>` (on the variable or its `<Float64Type>`), `<ModelStructure><Output
//! dependencies>` (value references, mapped to variable indices), `<DefaultExperiment>`. Any
//! other variable (Float32, Int8 to UInt64, String, Binary, Clock, Enumeration, arrays with
//! `<Dimension>`, structural parameters) is listed in
//! [`ModelDescription::unsupported`] with its reason instead of failing the load.

use super::description::*;
use super::error::{MasterError, Result};
use super::xml::Element;
use std::collections::HashMap;
use std::path::Path;

/// The FMI 3.0 variable elements (FMI 3.0, section 2.4.7).
const VARIABLE_ELEMENTS: &[&str] = &[
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Clock",
    "Enumeration",
];

fn owned(e: &Element, name: &str) -> Option<String> {
    e.attr(name).map(str::to_string)
}

fn base_unit(path: &Path, unit: &Element, name: &str) -> Result<crate::units::BaseUnit> {
    let Some(b) = unit.child("BaseUnit") else {
        return super::schema::RawBaseUnit::default().to_base(path, name);
    };
    let raw = super::schema::RawBaseUnit {
        kg: owned(b, "kg"),
        m: owned(b, "m"),
        s: owned(b, "s"),
        a: owned(b, "A"),
        k: owned(b, "K"),
        mol: owned(b, "mol"),
        cd: owned(b, "cd"),
        rad: owned(b, "rad"),
        factor: owned(b, "factor"),
        offset: owned(b, "offset"),
    };
    raw.to_base(path, name)
}

/// `a` or `an` before a type name (`an Int64`, `a UInt64`: "you-int").
fn article(name: &str) -> &'static str {
    if name.starts_with(['A', 'E', 'I', 'O']) {
        "an"
    } else {
        "a"
    }
}

/// Why an FMI 3.0 variable element is not supported, or `None` with its kind when it is.
fn support(e: &Element, causality: Option<&str>) -> std::result::Result<VarKind, String> {
    if e.child("Dimension").is_some() {
        return Err(format!(
            "it is {} {} array (FMI 3.0 <Dimension>), and this master supports scalars only",
            article(&e.name),
            e.name
        ));
    }
    if causality == Some("structuralParameter") {
        return Err(
            "it is a structural parameter, which needs FMI 3.0 Configuration Mode \
             (not supported by this master)"
                .into(),
        );
    }
    match e.name.as_str() {
        "Float64" => Ok(VarKind::Real),
        "Int32" => Ok(VarKind::Integer),
        "Boolean" => Ok(VarKind::Boolean),
        other => Err(format!(
            "it is {} {other} (FMI 3.0), and this master supports Float64, Int32 and Boolean only",
            article(other)
        )),
    }
}

fn type_name(kind: VarKind) -> &'static str {
    match kind {
        VarKind::Real => "Float64",
        VarKind::Integer => "Int32",
        VarKind::Boolean => "Boolean",
        VarKind::String => "String",
        VarKind::Enumeration => "Enumeration",
    }
}

/// Parses an FMI 3.0 description from its element tree; `path` names it in errors.
pub(crate) fn parse(root: &Element, path: &Path) -> Result<ModelDescription> {
    let fmi_version = root.attr("fmiVersion").unwrap_or("3.0").trim().to_string();
    let cs = root
        .child("CoSimulation")
        .ok_or_else(|| MasterError::Unsupported {
            path: path.to_path_buf(),
            reason: "not a co-simulation FMU (no <CoSimulation> element)".into(),
        })?;
    let model_identifier = owned(cs, "modelIdentifier")
        .ok_or_else(|| bad(path, "<CoSimulation> has no modelIdentifier"))?;
    let token = owned(root, "instantiationToken")
        .ok_or_else(|| bad(path, "no instantiationToken attribute"))?;
    let mut units = Vec::new();
    for u in root
        .child("UnitDefinitions")
        .into_iter()
        .flat_map(|d| d.children_named("Unit"))
    {
        let name = owned(u, "name").ok_or_else(|| bad(path, "a <Unit> has no name"))?;
        let base = base_unit(path, u, &name)?;
        units.push(UnitDefinition { name, base });
    }
    let type_units: HashMap<&str, &str> = root
        .child("TypeDefinitions")
        .into_iter()
        .flat_map(|t| t.children.iter())
        .filter(|t| t.name == "Float64Type")
        .filter_map(|t| Some((t.attr("name")?, t.attr("unit")?)))
        .collect();
    let (variables, unsupported, vr_index) = variables(root, path, &type_units)?;
    let mut outputs = Vec::new();
    for o in root
        .child("ModelStructure")
        .into_iter()
        .flat_map(|s| s.children_named("Output"))
    {
        let vr = value_reference(path, "an <Output>", o.attr("valueReference"))?;
        let Some(&output) = vr_index.get(&vr) else {
            // An output of an unsupported type (or an unknown reference): not connectable.
            continue;
        };
        let dependencies = match o.attr("dependencies") {
            None => None,
            Some(d) => {
                let mut deps = Vec::new();
                for s in d.split_whitespace() {
                    let vr = value_reference(path, "an <Output>'s dependencies", Some(s))?;
                    // Dependencies on unsupported variables cannot be connected: dropped.
                    deps.extend(vr_index.get(&vr));
                }
                Some(deps)
            }
        };
        outputs.push(OutputDependencies {
            output,
            dependencies,
        });
    }
    let de = root.child("DefaultExperiment");
    let field = |what: &str| -> Result<Option<f64>> {
        number(
            path,
            &format!("DefaultExperiment {what}"),
            &de.and_then(|e| owned(e, what)),
        )
    };
    let default_experiment = DefaultExperiment {
        start_time_s: field("startTime")?,
        stop_time_s: field("stopTime")?,
        tolerance: field("tolerance")?,
        step_size_s: field("stepSize")?,
    };
    Ok(ModelDescription {
        fmi_version,
        version: FmiVersion::V3,
        model_name: owned(root, "modelName").unwrap_or_default(),
        guid: token,
        generation_tool: owned(root, "generationTool").unwrap_or_default(),
        description: owned(root, "description").unwrap_or_default(),
        model_identifier,
        can_get_and_set_fmu_state: flag(&owned(cs, "canGetAndSetFMUState")),
        can_handle_variable_step: flag(&owned(cs, "canHandleVariableCommunicationStepSize")),
        needs_execution_tool: flag(&owned(cs, "needsExecutionTool")),
        once_per_process: flag(&owned(cs, "canBeInstantiatedOnlyOncePerProcess")),
        units,
        default_experiment,
        variables,
        outputs,
        unsupported,
        warnings: Vec::new(),
    })
}

fn value_reference(path: &Path, what: &str, s: Option<&str>) -> Result<u32> {
    let s = s.ok_or_else(|| bad(path, format!("{what} has no valueReference")))?;
    s.trim().parse::<u32>().map_err(|_| {
        bad(
            path,
            format!("{what}: valueReference `{s}` is not an unsigned integer"),
        )
    })
}

type Variables = (
    Vec<ScalarVariable>,
    Vec<UnsupportedVariable>,
    HashMap<u32, usize>,
);

/// The supported variables, the unsupported ones, and the index of each supported value
/// reference.
fn variables(root: &Element, path: &Path, type_units: &HashMap<&str, &str>) -> Result<Variables> {
    let mut variables = Vec::new();
    let mut unsupported = Vec::new();
    let mut vr_index = HashMap::new();
    let elements = root
        .child("ModelVariables")
        .into_iter()
        .flat_map(|m| m.children.iter())
        .filter(|e| VARIABLE_ELEMENTS.contains(&e.name.as_str()));
    for (i, e) in elements.enumerate() {
        let name = owned(e, "name")
            .ok_or_else(|| bad(path, format!("variable {} ({}) has no name", i + 1, e.name)))?;
        let vr = value_reference(
            path,
            &format!("variable `{name}`"),
            e.attr("valueReference"),
        )?;
        let kind = match support(e, e.attr("causality")) {
            Ok(k) => k,
            Err(reason) => {
                unsupported.push(UnsupportedVariable { name, reason });
                continue;
            }
        };
        let declared_type = owned(e, "declaredType");
        let unit = owned(e, "unit").or_else(|| {
            let dt = declared_type.as_deref()?;
            type_units.get(dt).map(|u| u.to_string())
        });
        let default_variability = if kind == VarKind::Real {
            "continuous"
        } else {
            "discrete"
        };
        vr_index.insert(vr, variables.len());
        variables.push(ScalarVariable {
            causality: causality(path, &name, e.attr("causality"))?,
            type_name: type_name(kind),
            vr,
            kind,
            variability: owned(e, "variability").unwrap_or_else(|| default_variability.into()),
            initial: owned(e, "initial"),
            start: owned(e, "start"),
            unit,
            declared_type,
            description: owned(e, "description").unwrap_or_default(),
            name,
        });
    }
    Ok((variables, unsupported, vr_index))
}

#[cfg(test)]
mod tests;
