//! Parameter bindings of an SSP system: inline `ssv:ParameterSet`s and external `.ssv` files,
//! at system level (`component.variable`, with an optional `prefix`) or component level, each
//! with an optional `ssm:ParameterMapping` (inline or an external `.ssm` file) that renames
//! parameters and applies a `LinearTransformation` to Real values.

use super::error::{MasterError, Result};
use super::ssp::{
    bad, linear_transformation, read_text, required, resolve, type_of, Component, Parameter,
    System, Value,
};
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
        let inline = binding
            .child("ParameterValues")
            .and_then(|v| v.child("ParameterSet"));
        let (set, origin) = source_or_inline(binding, inline, "ParameterSet", dir, shown)?;
        let mapping = mapping(binding, dir, shown)?;
        for p in set
            .child("Parameters")
            .map(|p| p.children.as_slice())
            .unwrap_or(&[])
        {
            let own = required(&origin, p, "name")?;
            // A mapped parameter goes to the entry's target, which names the parameter in the
            // system or component as it is; the others keep their names, after the prefix.
            let entry = mapping.iter().find(|e| e.source == own);
            let full = match entry {
                Some(e) => e.target.clone(),
                None => format!("{prefix}{own}"),
            };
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
            let value = match (entry.and_then(|e| e.linear), value) {
                (None, v) => v,
                (Some((f, o)), Value::Real(x)) => Value::Real(f * x + o),
                (Some(_), _) => {
                    return Err(bad(
                        &origin,
                        format!(
                            "parameter `{own}`: a LinearTransformation in its mapping applies to Real values only"
                        ),
                    ))
                }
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
                unit: v.attr("unit").map(str::to_string).filter(|u| !u.is_empty()),
                origin: origin.clone(),
                leniency: if component.is_none() {
                    Some("bound on a system (libcosim applies component-level bindings only)")
                } else if entry.is_some() || !mapping.is_empty() {
                    Some("renamed by a parameter mapping (libcosim ignores mappings)")
                } else if !prefix.is_empty() {
                    Some("bound with a prefix (libcosim ignores prefix)")
                } else {
                    None
                },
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

/// One `ssm:MappingEntry`: the parameter's name in the set, its name in the system or
/// component, and an optional `(factor, offset)`.
struct MappingEntry {
    source: String,
    target: String,
    linear: Option<(f64, f64)>,
}

/// The `ParameterMapping` of a binding, inline or from its `source` file; empty when there is
/// none. Transformations other than `LinearTransformation` are refused by name.
fn mapping(binding: &Element, dir: &Path, shown: &Path) -> Result<Vec<MappingEntry>> {
    let Some(m) = binding.child("ParameterMapping") else {
        return Ok(Vec::new());
    };
    let inline = m.child("ParameterMapping");
    let (map, origin) = source_or_inline(m, inline, "ParameterMapping", dir, shown)?;
    let mut entries = Vec::new();
    for e in map.children_named("MappingEntry") {
        let source = required(&origin, e, "source")?.to_string();
        let target = required(&origin, e, "target")?.to_string();
        let mut linear = None;
        for t in &e.children {
            match t.name.as_str() {
                "LinearTransformation" => linear = Some(linear_transformation(&origin, t)?),
                "Annotations" => {}
                other => {
                    return Err(MasterError::Unsupported {
                        path: origin.clone(),
                        reason: format!(
                            "mapping of `{source}`: {other} is not supported (only LinearTransformation)"
                        ),
                    })
                }
            }
        }
        entries.push(MappingEntry {
            source,
            target,
            linear,
        });
    }
    Ok(entries)
}

/// The document an SSP reference element points to: the file named by its `source`
/// attribute, else its `inline` child; either must be a `<root>` element. Returns the element
/// and the file it came from, for messages.
fn source_or_inline(
    el: &Element,
    inline: Option<&Element>,
    root: &str,
    dir: &Path,
    shown: &Path,
) -> Result<(Element, std::path::PathBuf)> {
    let (doc, origin) = match el.attr("source") {
        Some(src) => {
            let file = resolve(dir, src);
            let text = read_text(&file)?;
            (xml::parse(&text, &file)?, file)
        }
        None => {
            let doc = inline.ok_or_else(|| {
                bad(
                    shown,
                    format!(
                        "a <{}> has neither a source nor an inline <{root}>",
                        el.name
                    ),
                )
            })?;
            (doc.clone(), shown.to_path_buf())
        }
    };
    if doc.name != root {
        return Err(bad(
            &origin,
            format!("expected <{root}>, found <{}>", doc.name),
        ));
    }
    Ok((doc, origin))
}
