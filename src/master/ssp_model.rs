//! The data of an SSP system as the master reads it (`ssp.rs` reads it): components with
//! their declared connectors, connections, bound parameters, the master's settings from the
//! annotation, and the system itself.

use super::description::{DefaultExperiment, UnitDefinition, VarKind};
use super::tempdirs::TempTree;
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
    /// The unpacked `.ssp`, kept until the system is dropped.
    pub(super) _unpacked: Option<TempTree>,
}

impl System {
    /// A system named `name` read from `path`, with nothing in it yet.
    pub(super) fn empty(path: &Path, name: &str) -> Self {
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
