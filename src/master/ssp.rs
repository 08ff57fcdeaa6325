//! Reading an SSP system: `SystemStructure.ssd`, loose or inside an `.ssp` archive (SSP 1.0
//! and 2.0; elements are matched by local name, so both namespaces read the same). Components,
//! connectors, connections with `LinearTransformation`, parameter bindings (inline
//! `ssv:ParameterSet` and external `.ssv` files), units and `DefaultExperiment` with the
//! master's own annotation. Nested systems are flattened: a component `g` inside system `sub`
//! becomes component `sub.g`, and connections through system connectors become direct
//! component-to-component connections, their linear transformations composed.

use super::archive::Archive;
use super::description::{UnitDefinition, VarKind};
use super::error::{MasterError, Result};
use super::flatten::{flatten, End, RawConnection};
use super::limits;
pub use super::ssp_model::*;
use super::ssv;
pub use super::ssv::split_system_name;
use super::tempdirs::TempTree;
use super::xml::{self, Element};
use std::path::{Path, PathBuf};

pub(crate) fn bad(path: &Path, reason: impl Into<String>) -> MasterError {
    MasterError::MalformedXml {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

fn num(path: &Path, el: &Element, attr: &str) -> Result<Option<f64>> {
    match el.attr(attr) {
        None => Ok(None),
        Some(s) => match s.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Some(v)),
            _ => Err(bad(
                path,
                format!("<{}> {attr} = `{s}` is not a finite number", el.name),
            )),
        },
    }
}

/// The `(factor, offset)` of a `LinearTransformation` element (defaults 1 and 0).
pub(crate) fn linear_transformation(path: &Path, t: &Element) -> Result<(f64, f64)> {
    Ok((
        num(path, t, "factor")?.unwrap_or(1.0),
        num(path, t, "offset")?.unwrap_or(0.0),
    ))
}

pub(crate) fn required<'a>(path: &Path, el: &'a Element, attr: &str) -> Result<&'a str> {
    el.attr(attr)
        .ok_or_else(|| bad(path, format!("<{}> has no {attr} attribute", el.name)))
}

pub(crate) fn type_of(name: &str) -> Option<VarKind> {
    Some(match name {
        "Real" => VarKind::Real,
        "Integer" => VarKind::Integer,
        "Boolean" => VarKind::Boolean,
        "String" => VarKind::String,
        "Enumeration" => VarKind::Enumeration,
        _ => return None,
    })
}

/// Resolves an SSP `source` URI against `dir`.
pub(crate) fn resolve(dir: &Path, source: &str) -> PathBuf {
    let s = source
        .strip_prefix("file://")
        .or_else(|| source.strip_prefix("file:"))
        .unwrap_or(source);
    let p = Path::new(s);
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        dir.join(p)
    }
}

pub(crate) fn read_text(path: &Path) -> Result<String> {
    limits::read_text(path)
}

/// Refuses a component of an `.ssp` whose source resolves outside the unpacked archive.
fn inside_archive(system: &System, dir: &Path, ssp: &Path) -> Result<()> {
    let root = std::fs::canonicalize(dir).map_err(|e| MasterError::io(dir, e))?;
    for c in &system.components {
        let inside = std::fs::canonicalize(&c.source).is_ok_and(|p| p.starts_with(&root));
        if !inside && c.source.exists() {
            return Err(MasterError::System {
                path: ssp.to_path_buf(),
                reason: format!(
                    "component `{}`: its source is outside the archive, which is refused",
                    c.name
                ),
            });
        }
    }
    Ok(())
}

/// The system of one FMU alone: the component is named by the file's stem, nothing is
/// connected, and the FMU's own `DefaultExperiment` applies (`arcc run vehicle_dynamics.fmu`).
fn single_fmu(path: &Path) -> System {
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "fmu".to_string());
    let mut system = System::empty(path, &name);
    system.components.push(Component {
        name,
        source: path.to_path_buf(),
        connectors: Vec::new(),
    });
    system
}

/// Reads the system at `path`: a `.ssp` archive, a loose `.ssd` file, or one `.fmu` to run
/// alone.
pub fn read(path: &Path) -> Result<System> {
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("fmu"))
    {
        return Ok(single_fmu(path));
    }
    let is_archive = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ssp"));
    let (ssd, dir, unpacked) = if is_archive {
        let mut zip = Archive::open(path)?;
        let tmp = TempTree::new("arcc-ssp-")?;
        zip.unpack(tmp.path(), |_| true)?;
        (
            tmp.path().join("SystemStructure.ssd"),
            tmp.path().to_path_buf(),
            Some(tmp),
        )
    } else {
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        (path.to_path_buf(), dir, None)
    };
    let shown = if is_archive {
        path.join("SystemStructure.ssd")
    } else {
        ssd.clone()
    };
    if is_archive && !ssd.exists() {
        return Err(bad(&shown, "the archive has no SystemStructure.ssd"));
    }
    let text = limits::read_text(&ssd).map_err(|e| match e {
        MasterError::MalformedXml { .. } => bad(
            &shown,
            "not a UTF-8 text file: a system is an .ssd (XML) or an .ssp archive; \
             an .fmu runs alone when its name ends in .fmu",
        ),
        e => e,
    })?;
    let root = xml::parse(&text, &shown)?;
    if root.name != "SystemStructureDescription" {
        return Err(bad(
            &shown,
            format!(
                "root element is <{}>, not <SystemStructureDescription>",
                root.name
            ),
        ));
    }
    let sys = root
        .child("System")
        .ok_or_else(|| bad(&shown, "no <System> element"))?;
    let mut system = System::empty(path, sys.attr("name").unwrap_or(""));
    let mut raw = Vec::new();
    read_system(&mut system, &mut raw, sys, "", 1, &dir, &shown)?;
    if is_archive {
        inside_archive(&system, &dir, path)?;
    }
    system.connections = flatten(&shown, &raw)?;
    if let Some(units) = root.child("Units") {
        for u in units.children_named("Unit") {
            let name = required(&shown, u, "name")?.to_string();
            let base = base_unit(&shown, u.child("BaseUnit"), &name)?;
            system.units.push(UnitDefinition { name, base });
        }
    }
    if let Some(de) = root.child("DefaultExperiment") {
        system.default_experiment.start_time_s = num(&shown, de, "startTime")?;
        system.default_experiment.stop_time_s = num(&shown, de, "stopTime")?;
        let ann = de
            .child("Annotations")
            .into_iter()
            .flat_map(|a| a.children_named("Annotation"))
            .find(|a| a.attr("type") == Some(ANNOTATION_TYPE));
        if let Some(m) = ann.and_then(|a| a.children.first()) {
            system.settings = MasterSettings {
                step_size_s: num(&shown, m, "stepSize")?,
                algorithm: m.attr("algorithm").map(str::to_string),
                variable_step_tolerance: num(&shown, m, "variableStepTolerance")?,
                tolerance: num(&shown, m, "tolerance")?,
            };
        }
    }
    system._unpacked = unpacked;
    Ok(system)
}

fn base_unit(path: &Path, el: Option<&Element>, unit: &str) -> Result<crate::units::BaseUnit> {
    let mut b = crate::units::BaseUnit {
        exponents: [0; 8],
        factor: 1.0,
        offset: 0.0,
    };
    let Some(el) = el else { return Ok(b) };
    for (e, name) in b.exponents.iter_mut().zip(crate::units::EXPONENT_NAMES) {
        if let Some(s) = el.attr(name) {
            *e = s.trim().parse().map_err(|_| {
                bad(
                    path,
                    format!("unit `{unit}`: exponent {name} = `{s}` is not an integer"),
                )
            })?;
        }
    }
    b.factor = num(path, el, "factor")?.unwrap_or(1.0);
    b.offset = num(path, el, "offset")?.unwrap_or(0.0);
    Ok(b)
}

fn join(scope: &str, name: &str) -> String {
    if scope.is_empty() {
        name.to_string()
    } else {
        format!("{scope}.{name}")
    }
}

/// Reads the elements, bindings and connections of the system element `sys` at path
/// `scope` into `system` (components) and `raw` (connections), recursing into nested systems.
fn read_system(
    system: &mut System,
    raw: &mut Vec<RawConnection>,
    sys: &Element,
    scope: &str,
    depth: usize,
    dir: &Path,
    shown: &Path,
) -> Result<()> {
    if depth > limits::MAX_SYSTEM_DEPTH {
        return Err(bad(
            shown,
            format!(
                "system `{scope}`: systems nested deeper than {} levels, the limit",
                limits::MAX_SYSTEM_DEPTH
            ),
        ));
    }
    let elements = sys
        .child("Elements")
        .map(|e| e.children.as_slice())
        .unwrap_or(&[]);
    let mut subsystems = Vec::new();
    for el in elements {
        match el.name.as_str() {
            "Component" => {}
            "System" => {
                let name = required(shown, el, "name")?;
                subsystems.push(name.to_string());
                read_system(system, raw, el, &join(scope, name), depth + 1, dir, shown)?;
                continue;
            }
            _ => continue,
        }
        let name = join(scope, required(shown, el, "name")?);
        let source = resolve(dir, required(shown, el, "source")?);
        let mut connectors = Vec::new();
        for c in el
            .child("Connectors")
            .map(|c| c.children.as_slice())
            .unwrap_or(&[])
        {
            let ty = c
                .children
                .iter()
                .find_map(|t| type_of(&t.name).map(|k| (k, t)));
            connectors.push(Connector {
                name: required(shown, c, "name")?.to_string(),
                kind: c.attr("kind").unwrap_or("").to_string(),
                kind_of_value: ty.map(|(k, _)| k),
                unit: ty.and_then(|(_, t)| t.attr("unit")).map(str::to_string),
            });
        }
        system.components.push(Component {
            name: name.clone(),
            source,
            connectors,
        });
        if let Some(b) = el.child("ParameterBindings") {
            ssv::bindings(system, b, Some(&name), scope, dir, shown)?;
        }
    }
    if let Some(b) = sys.child("ParameterBindings") {
        ssv::bindings(system, b, None, scope, dir, shown)?;
    }
    for c in sys
        .child("Connections")
        .map(|c| c.children.as_slice())
        .unwrap_or(&[])
    {
        if c.name != "Connection" {
            continue;
        }
        let transformation = c
            .child("LinearTransformation")
            .map(|t| linear_transformation(shown, t))
            .transpose()?;
        let end = |element: Option<&str>, connector: &str| match element {
            None => End::System(scope.to_string(), connector.to_string()),
            Some(e) if subsystems.iter().any(|s| s == e) => {
                End::System(join(scope, e), connector.to_string())
            }
            Some(e) => End::Component(join(scope, e), connector.to_string()),
        };
        raw.push(RawConnection {
            from: end(
                c.attr("startElement"),
                required(shown, c, "startConnector")?,
            ),
            to: end(c.attr("endElement"), required(shown, c, "endConnector")?),
            transformation,
        });
    }
    Ok(())
}
