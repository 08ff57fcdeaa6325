//! Reading an SSP system: `SystemStructure.ssd`, loose or inside an `.ssp` archive (SSP 1.0
//! and 2.0; elements are matched by local name, so both namespaces read the same). Components,
//! connectors, connections with `LinearTransformation`, parameter bindings (inline
//! `ssv:ParameterSet` and external `.ssv` files), units and `DefaultExperiment` with the
//! master's own annotation.

use super::description::{DefaultExperiment, UnitDefinition, VarKind};
use super::error::{MasterError, Result};
use super::ssv;
pub use super::ssv::split_system_name;
use super::xml::{self, Element};
use std::path::{Path, PathBuf};

/// The annotation type under which the master's settings live in `DefaultExperiment`.
pub const ANNOTATION_TYPE: &str = "org.arcc-cosim.master";

/// A connector declared on a component in the `.ssd`.
#[derive(Clone, Debug)]
pub struct Connector {
    /// Name (the FMU variable).
    pub name: String,
    /// `kind` (input, output, parameter, ...).
    pub kind: String,
    /// The declared type, if any.
    pub kind_of_value: Option<VarKind>,
    /// The declared unit, if any.
    pub unit: Option<String>,
}

/// A component (one FMU instance).
#[derive(Clone, Debug)]
pub struct Component {
    /// The instance name.
    pub name: String,
    /// The `.fmu` path, resolved against the `.ssd`'s directory.
    pub source: PathBuf,
    /// Connectors declared in the `.ssd`.
    pub connectors: Vec<Connector>,
}

/// A connection, with its optional linear transformation `target = factor * source + offset`.
#[derive(Clone, Debug)]
pub struct Connection {
    /// Source component.
    pub start_element: String,
    /// Source variable.
    pub start_connector: String,
    /// Target component.
    pub end_element: String,
    /// Target variable.
    pub end_connector: String,
    /// `(factor, offset)` of a `LinearTransformation`.
    pub transformation: Option<(f64, f64)>,
}

/// A parameter value from a binding.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// `ssv:Real`.
    Real(f64),
    /// `ssv:Integer` or `ssv:Enumeration`.
    Integer(i64),
    /// `ssv:Boolean`.
    Boolean(bool),
    /// `ssv:String`.
    String(String),
}

/// A bound parameter: component, variable, value, and where it came from.
#[derive(Clone, Debug)]
pub struct Parameter {
    /// Component name.
    pub component: String,
    /// Variable name.
    pub variable: String,
    /// Value.
    pub value: Value,
    /// The file that set it.
    pub origin: PathBuf,
}

/// Master settings from the annotation (command-line options override them).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MasterSettings {
    /// Macro step (s).
    pub step_size_s: Option<f64>,
    /// `gauss-seidel` or `jacobi`.
    pub algorithm: Option<String>,
    /// Error tolerance for variable steps.
    pub variable_step_tolerance: Option<f64>,
}

/// A system read from an SSP file.
#[derive(Debug)]
pub struct System {
    /// The `.ssd` or `.ssp` file.
    pub path: PathBuf,
    /// The system's name.
    pub name: String,
    /// Components in file order.
    pub components: Vec<Component>,
    /// Connections in file order.
    pub connections: Vec<Connection>,
    /// Parameter bindings in application order (later ones win).
    pub parameters: Vec<Parameter>,
    /// `Units`.
    pub units: Vec<UnitDefinition>,
    /// `DefaultExperiment`.
    pub default_experiment: DefaultExperiment,
    /// The master's annotation.
    pub settings: MasterSettings,
    _unpacked: Option<tempfile::TempDir>,
}

pub(crate) fn bad(path: &Path, reason: impl Into<String>) -> MasterError {
    MasterError::MalformedXml {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

fn num(path: &Path, el: &Element, attr: &str) -> Result<Option<f64>> {
    match el.attr(attr) {
        None => Ok(None),
        Some(s) => s.trim().parse().map(Some).map_err(|_| {
            bad(
                path,
                format!("<{}> {attr} = `{s}` is not a number", el.name),
            )
        }),
    }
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
    std::fs::read_to_string(path).map_err(|e| MasterError::io(path, e))
}

/// Reads the system at `path`: a `.ssp` archive or a loose `.ssd` file.
pub fn read(path: &Path) -> Result<System> {
    let is_archive = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ssp"));
    let (ssd, dir, unpacked) = if is_archive {
        let file = std::fs::File::open(path).map_err(|e| MasterError::io(path, e))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| MasterError::CorruptZip {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?;
        let tmp = tempfile::Builder::new()
            .prefix("arcc-ssp-")
            .tempdir()
            .map_err(|e| MasterError::io(std::env::temp_dir(), e))?;
        zip.extract(tmp.path())
            .map_err(|e| MasterError::CorruptZip {
                path: path.to_path_buf(),
                reason: e.to_string(),
            })?;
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
    let text = std::fs::read_to_string(&ssd).map_err(|e| {
        if is_archive {
            bad(&shown, "the archive has no SystemStructure.ssd")
        } else {
            MasterError::io(&ssd, e)
        }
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
    let mut system = System {
        path: path.to_path_buf(),
        name: sys.attr("name").unwrap_or("").to_string(),
        components: Vec::new(),
        connections: Vec::new(),
        parameters: Vec::new(),
        units: Vec::new(),
        default_experiment: DefaultExperiment::default(),
        settings: MasterSettings::default(),
        _unpacked: None,
    };
    let elements = sys
        .child("Elements")
        .map(|e| e.children.as_slice())
        .unwrap_or(&[]);
    for el in elements {
        match el.name.as_str() {
            "Component" => {}
            "System" => {
                return Err(MasterError::Unsupported {
                    path: shown.clone(),
                    reason: format!(
                        "nested system `{}`: only flat systems are supported",
                        el.attr("name").unwrap_or("?")
                    ),
                })
            }
            _ => continue,
        }
        let name = required(&shown, el, "name")?.to_string();
        let source = resolve(&dir, required(&shown, el, "source")?);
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
                name: required(&shown, c, "name")?.to_string(),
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
            ssv::bindings(&mut system, b, Some(&name), &dir, &shown)?;
        }
    }
    if let Some(b) = sys.child("ParameterBindings") {
        ssv::bindings(&mut system, b, None, &dir, &shown)?;
    }
    for c in sys
        .child("Connections")
        .map(|c| c.children.as_slice())
        .unwrap_or(&[])
    {
        if c.name != "Connection" {
            continue;
        }
        let transformation = match c.child("LinearTransformation") {
            None => None,
            Some(t) => Some((
                num(&shown, t, "factor")?.unwrap_or(1.0),
                num(&shown, t, "offset")?.unwrap_or(0.0),
            )),
        };
        let (Some(se), Some(ee)) = (c.attr("startElement"), c.attr("endElement")) else {
            return Err(MasterError::Unsupported {
                path: shown.clone(),
                reason: format!(
                    "connection {}->{} uses a system connector: only component-to-component connections are supported",
                    c.attr("startConnector").unwrap_or("?"),
                    c.attr("endConnector").unwrap_or("?")
                ),
            });
        };
        system.connections.push(Connection {
            start_element: se.to_string(),
            start_connector: required(&shown, c, "startConnector")?.to_string(),
            end_element: ee.to_string(),
            end_connector: required(&shown, c, "endConnector")?.to_string(),
            transformation,
        });
    }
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
