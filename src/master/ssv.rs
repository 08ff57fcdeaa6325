//! Parameter bindings of an SSP system: inline `ssv:ParameterSet`s and external `.ssv` files,
//! at system level (`component.variable`, with an optional `prefix`) or component level.

use super::error::{MasterError, Result};
use super::ssp::{bad, read_text, required, resolve, type_of, Component, Parameter, System, Value};
use super::xml::{self, Element};
use std::path::Path;

/// Applies the `ParameterBinding`s under `b`; `component` is set for component-level bindings.
pub(crate) fn bindings(
    system: &mut System,
    b: &Element,
    component: Option<&str>,
    scope: &str,
    dir: &Path,
    shown: &Path,
) -> Result<()> {
    for binding in b.children_named("ParameterBinding") {
        let prefix = binding.attr("prefix").unwrap_or("");
        let (set, origin) = if let Some(src) = binding.attr("source") {
            let file = resolve(dir, src);
            let text = read_text(&file)?;
            (xml::parse(&text, &file)?, file)
        } else {
            let values = binding
                .child("ParameterValues")
                .and_then(|v| v.child("ParameterSet"))
                .ok_or_else(|| {
                    bad(
                        shown,
                        "a <ParameterBinding> has neither a source nor an inline <ParameterSet>",
                    )
                })?;
            (values.clone(), shown.to_path_buf())
        };
        if set.name != "ParameterSet" {
            return Err(bad(
                &origin,
                format!("expected <ParameterSet>, found <{}>", set.name),
            ));
        }
        for p in set
            .child("Parameters")
            .map(|p| p.children.as_slice())
            .unwrap_or(&[])
        {
            let full = format!("{prefix}{}", required(&origin, p, "name")?);
            let Some(v) = p.children.iter().find(|c| type_of(&c.name).is_some()) else {
                return Err(bad(
                    &origin,
                    format!("parameter `{full}` has no value element"),
                ));
            };
            let text = required(&origin, v, "value")?;
            let value = match v.name.as_str() {
                "Real" => Value::Real(text.trim().parse().map_err(|_| {
                    bad(
                        &origin,
                        format!("parameter `{full}`: `{text}` is not a number"),
                    )
                })?),
                "Integer" | "Enumeration" => Value::Integer(text.trim().parse().map_err(|_| {
                    bad(
                        &origin,
                        format!("parameter `{full}`: `{text}` is not an integer"),
                    )
                })?),
                "Boolean" => Value::Boolean(match text.trim() {
                    "true" | "1" => true,
                    "false" | "0" => false,
                    _ => {
                        return Err(bad(
                            &origin,
                            format!("parameter `{full}`: `{text}` is not a boolean"),
                        ))
                    }
                }),
                _ => Value::String(text.to_string()),
            };
            let (comp, var) = match component {
                Some(c) => (c.to_string(), full),
                None => {
                    // A binding on a nested system names its parameters relative to it.
                    let scoped = if scope.is_empty() {
                        full.clone()
                    } else {
                        format!("{scope}.{full}")
                    };
                    split_system_name(&system.components, &scoped).ok_or_else(|| {
                        MasterError::System {
                            path: origin.clone(),
                            reason: format!(
                                "parameter `{scoped}` names no component of the system (expected component.variable)"
                            ),
                        }
                    })?
                }
            };
            system.parameters.push(Parameter {
                component: comp,
                variable: var,
                value,
                origin: origin.clone(),
            });
        }
    }
    Ok(())
}

/// Splits `comp.var` at the longest component name that prefixes it.
pub fn split_system_name(components: &[Component], full: &str) -> Option<(String, String)> {
    components
        .iter()
        .filter(|c| {
            full.len() > c.name.len() + 1
                && full.starts_with(&c.name)
                && full.as_bytes()[c.name.len()] == b'.'
        })
        .max_by_key(|c| c.name.len())
        .map(|c| (c.name.clone(), full[c.name.len() + 1..].to_string()))
}
