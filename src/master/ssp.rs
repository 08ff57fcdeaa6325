//! Reading an SSP system: `SystemStructure.ssd`, loose or inside an `.ssp` archive (SSP 1.0
//! and 2.0; elements are matched by local name, so both namespaces read the same). Components,
//! connectors, connections with `LinearTransformation`, parameter bindings (inline
//! `ssv:ParameterSet` and external `.ssv` files), units and `DefaultExperiment` with the
//! master's own annotation. Nested systems are flattened: a component `g` inside system `sub`
//! becomes component `sub.g`, and connections through system connectors become direct
//! component-to-component connections, their linear transformations composed.

use super::archive::Archive;
use super::description::{DefaultExperiment, UnitDefinition, VarKind};
use super::error::{MasterError, Result};
use super::flatten::{flatten, End, RawConnection};
use super::limits;
use super::ssv;
pub use super::ssv::split_system_name;
use super::tempdirs::TempTree;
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
    /// The unit the value is given in (`unit` on `ssv:Real`), converted to the variable's.
    pub unit: Option<String>,
    /// The file that set it.
    pub origin: PathBuf,
    /// How the binding relies on this master's reading of SSP beyond what other masters
    /// apply (a binding on a system, a `prefix`, a parameter mapping), if it does.
    pub leniency: Option<&'static str>,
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
    /// The relative tolerance passed to the FMUs' `fmi2SetupExperiment`.
    pub tolerance: Option<f64>,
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
    _unpacked: Option<TempTree>,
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

impl System {
    /// A system named `name` read from `path`, with nothing in it yet.
    fn empty(path: &Path, name: &str) -> Self {
        System {
            path: path.to_path_buf(),
            name: name.to_string(),
            components: Vec::new(),
            connections: Vec::new(),
            parameters: Vec::new(),
            units: Vec::new(),
            default_experiment: DefaultExperiment::default(),
            settings: MasterSettings::default(),
            _unpacked: None,
        }
    }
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
