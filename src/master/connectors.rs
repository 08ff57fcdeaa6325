//! The `ssd:Connectors` a portable system file declares, derived from the FMUs' model
//! descriptions (`arcc ssd-connectors`).
//!
//! Our master infers a component's connectors from its FMU, so a system without
//! `ssd:Connectors` runs here; other masters need them declared. libcosim refuses a connection
//! to an undeclared connector ("No connector named: ..."), and fmpy's SSP runner exchanges
//! values only between declared connectors (silently nothing otherwise). The declaration
//! written for each component is:
//!
//! - every output of the FMU except String ones (fmpy's runner records exactly the declared
//!   connectors, and it raises "Unsupported type: String" on a String connector), and
//! - every input that a connection drives. An input nothing drives is left out: fmpy's runner
//!   sets every declared input before each step, to 0.0 when nothing drives it, which would
//!   overwrite the FMU's start value.
//!
//! Each with its `kind`, its type and the FMU's unit, in the model description's order.

use super::description::{Causality, ModelDescription, VarKind};
use super::error::{MasterError, Result};
use super::fmu;
use super::ssp::{self, System};
use std::path::Path;

/// One connector as a portable `.ssd` declares it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Declaration {
    /// The FMU variable.
    pub name: String,
    /// `input` or `output`.
    pub kind: String,
    /// The type.
    pub kind_of_value: Option<VarKind>,
    /// The unit, if the FMU declares one.
    pub unit: Option<String>,
    /// An Enumeration's declared type name (`ssc:Enumeration name`).
    pub enumeration: Option<String>,
}

/// The connectors one component of a system should declare.
#[derive(Clone, Debug)]
pub struct ComponentConnectors {
    /// The component's name (`sub.g` inside system `sub`).
    pub component: String,
    /// The connectors, in the model description's order.
    pub connectors: Vec<Declaration>,
}

/// The connectors of every component of `system`, read from the model descriptions of its
/// FMUs (no FMU code runs).
pub fn expected(system: &System) -> Result<Vec<ComponentConnectors>> {
    let mut all = Vec::new();
    for c in &system.components {
        let md = fmu::read_model_description(&c.source).map_err(|e| match e {
            MasterError::Io { path, cause } if cause.kind() == std::io::ErrorKind::NotFound => {
                MasterError::System {
                    path,
                    reason: format!("component `{}`: its FMU file does not exist", c.name),
                }
            }
            e => e,
        })?;
        all.push(ComponentConnectors {
            component: c.name.clone(),
            connectors: of_component(system, &c.name, &md),
        });
    }
    Ok(all)
}

fn of_component(system: &System, name: &str, md: &ModelDescription) -> Vec<Declaration> {
    let driven = |var: &str| {
        system
            .connections
            .iter()
            .any(|k| k.end_element == name && k.end_connector == var)
    };
    md.variables
        .iter()
        .filter(|v| match v.causality {
            Causality::Output => v.kind != VarKind::String,
            Causality::Input => driven(&v.name),
            _ => false,
        })
        .map(|v| Declaration {
            name: v.name.clone(),
            kind: if v.causality == Causality::Output {
                "output"
            } else {
                "input"
            }
            .to_string(),
            kind_of_value: Some(v.kind),
            unit: v.unit.clone().filter(|u| !u.is_empty()),
            enumeration: v
                .declared_type
                .clone()
                .filter(|_| v.kind == VarKind::Enumeration),
        })
        .collect()
}

/// What the `.ssd` declares for component `c`, in the form of [`Declaration`].
fn declared(c: &ssp::Component) -> Vec<Declaration> {
    c.connectors
        .iter()
        .map(|k| Declaration {
            name: k.name.clone(),
            kind: k.kind.clone(),
            kind_of_value: k.kind_of_value,
            unit: k.unit.clone(),
            enumeration: None,
        })
        .collect()
}

fn type_name(k: Option<VarKind>) -> &'static str {
    match k {
        Some(VarKind::Real) => "Real",
        Some(VarKind::Integer) => "Integer",
        Some(VarKind::Boolean) => "Boolean",
        Some(VarKind::String) => "String",
        Some(VarKind::Enumeration) => "Enumeration",
        None => "no type",
    }
}

fn show(d: &Declaration) -> String {
    format!(
        "{} {}{}",
        d.kind,
        type_name(d.kind_of_value),
        d.unit
            .as_deref()
            .map(|u| format!(" [{u}]"))
            .unwrap_or_default()
    )
}

/// Where the `.ssd`'s declared connectors differ from `expected`: one line per connector
/// missing, extra or different, naming the component and the variable. Empty when they agree
/// (the order is not compared).
pub fn differences(system: &System, expected: &[ComponentConnectors]) -> Vec<String> {
    let mut out = Vec::new();
    for e in expected {
        let Some(c) = system.components.iter().find(|c| c.name == e.component) else {
            continue;
        };
        let have = declared(c);
        for want in &e.connectors {
            match have.iter().find(|h| h.name == want.name) {
                None => out.push(format!(
                    "{}.{}: not declared (the FMU's {})",
                    e.component,
                    want.name,
                    show(want)
                )),
                Some(h) => {
                    let same = h.kind == want.kind
                        && h.kind_of_value == want.kind_of_value
                        && h.unit == want.unit;
                    if !same {
                        out.push(format!(
                            "{}.{}: declared {}, the FMU's is {}",
                            e.component,
                            want.name,
                            show(h),
                            show(want)
                        ));
                    }
                }
            }
        }
        for h in &have {
            if !e.connectors.iter().any(|w| w.name == h.name) {
                out.push(format!(
                    "{}.{}: declared ({}) but neither an output nor a connected input of the FMU",
                    e.component,
                    h.name,
                    show(h)
                ));
            }
        }
    }
    out
}

/// Reads the system at `path` and returns its connectors' differences from its FMUs (see
/// [`differences`]).
pub fn check(path: &Path) -> Result<Vec<String>> {
    let system = ssp::read(path)?;
    let want = expected(&system)?;
    Ok(differences(&system, &want))
}

/// The text of the `.ssd` at `path` with every component's `ssd:Connectors` set to what its
/// FMU gives (see the module doc), and the lines of [`differences`] it fixes. Only a loose
/// `.ssd` can be rewritten (an `.ssp` is an archive).
pub fn refresh(path: &Path) -> Result<(String, Vec<String>)> {
    let is_ssd = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ssd"));
    if !is_ssd {
        return Err(MasterError::System {
            path: path.to_path_buf(),
            reason: "only a loose .ssd file can be rewritten (unpack an .ssp first)".into(),
        });
    }
    let system = ssp::read(path)?;
    let want = expected(&system)?;
    let diffs = differences(&system, &want);
    let text = super::limits::read_text(path)?;
    Ok((super::ssd_text::with_connectors(&text, path, &want)?, diffs))
}
