//! Rewriting the `ssd:Connectors` of an `.ssd` in place, as text: every other byte of the
//! file (comments, layout, the order of attributes) stays as it is. The components are found
//! with quick-xml's byte positions; only the span of each component's `Connectors` element
//! (or the point where one belongs) is replaced.

use super::connectors::{ComponentConnectors, Declaration};
use super::description::VarKind;
use super::error::{MasterError, Result};
use quick_xml::events::{BytesStart, Event};
use std::path::Path;

/// The SSP common namespace, which holds the connector type elements (`ssc:Real`).
const SSC_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";

/// Where one component is in the text.
#[derive(Clone, Debug)]
struct Span {
    /// Its scoped name (`sub.g` inside system `sub`).
    name: String,
    /// The qualified element name (`ssd:Component`).
    qname: String,
    /// The byte offsets of the element: start, end of the start tag, end.
    start: usize,
    open_end: usize,
    end: usize,
    self_closing: bool,
    /// The span of its `Connectors` child, if it has one.
    connectors: Option<(usize, usize)>,
}

struct Open {
    local: String,
    qname: String,
    name: Option<String>,
    start: usize,
    open_end: usize,
    connectors: Option<(usize, usize)>,
}

fn local(q: &str) -> &str {
    q.rsplit(':').next().unwrap_or(q)
}

fn bad(path: &Path, reason: String) -> MasterError {
    MasterError::MalformedXml {
        path: path.to_path_buf(),
        reason,
    }
}

fn name_attr(e: &BytesStart<'_>, path: &Path) -> Result<Option<String>> {
    for a in e.attributes() {
        let a = a.map_err(|err| bad(path, err.to_string()))?;
        if a.key.as_ref() == "name" {
            let v = a
                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .map_err(|err| bad(path, err.to_string()))?;
            return Ok(Some(v.into_owned()));
        }
    }
    Ok(None)
}

/// The prefix the document binds to the SSP common namespace, if any.
fn ssc_prefix(e: &BytesStart<'_>) -> Option<String> {
    e.attributes().flatten().find_map(|a| {
        let key: &str = a.key.as_ref();
        let prefix = key.strip_prefix("xmlns:")?;
        (&*a.value == SSC_NAMESPACE).then(|| prefix.to_string())
    })
}

/// The components of `text` and the prefix bound to the SSC namespace on the root element.
fn spans(text: &str, path: &Path) -> Result<(Vec<Span>, Option<String>)> {
    let mut reader = quick_xml::Reader::from_str(text);
    let mut stack: Vec<Open> = Vec::new();
    let mut out = Vec::new();
    let mut ssc = None;
    // The scope: the names of the System elements open below the root system.
    let scope = |stack: &[Open]| -> String {
        let names: Vec<&str> = stack
            .iter()
            .filter(|o| o.local == "System")
            .skip(1)
            .filter_map(|o| o.name.as_deref())
            .collect();
        names.join(".")
    };
    loop {
        let start = reader.buffer_position() as usize;
        let event = reader
            .read_event()
            .map_err(|e| bad(path, format!("at byte {start}: {e}")))?;
        let after = reader.buffer_position() as usize;
        match event {
            Event::Start(e) => {
                if stack.len() >= super::limits::MAX_XML_DEPTH {
                    return Err(bad(
                        path,
                        format!("at byte {start}: elements nested deeper than the limit"),
                    ));
                }
                if stack.is_empty() {
                    ssc = ssc_prefix(&e);
                }
                let qname = e.name().as_ref().to_string();
                stack.push(Open {
                    local: local(&qname).to_string(),
                    name: name_attr(&e, path)?,
                    qname,
                    start,
                    open_end: after,
                    connectors: None,
                });
            }
            Event::Empty(e) => {
                let qname = e.name().as_ref().to_string();
                match local(&qname) {
                    "Component" => {
                        let s = scope(&stack);
                        let n = name_attr(&e, path)?.unwrap_or_default();
                        out.push(Span {
                            name: join(&s, &n),
                            qname,
                            start,
                            open_end: after,
                            end: after,
                            self_closing: true,
                            connectors: None,
                        });
                    }
                    "Connectors" => {
                        if let Some(p) = stack.last_mut().filter(|p| p.local == "Component") {
                            p.connectors = Some((start, after));
                        }
                    }
                    _ => {}
                }
            }
            Event::End(_) => {
                let o = stack
                    .pop()
                    .ok_or_else(|| bad(path, "unbalanced end tag".into()))?;
                match o.local.as_str() {
                    "Connectors" => {
                        if let Some(p) = stack.last_mut().filter(|p| p.local == "Component") {
                            p.connectors = Some((o.start, after));
                        }
                    }
                    "Component" => out.push(Span {
                        name: join(&scope(&stack), o.name.as_deref().unwrap_or("")),
                        qname: o.qname,
                        start: o.start,
                        open_end: o.open_end,
                        end: after,
                        self_closing: false,
                        connectors: o.connectors,
                    }),
                    _ => {}
                }
            }
            Event::Eof => return Ok((out, ssc)),
            _ => {}
        }
    }
}

fn join(scope: &str, name: &str) -> String {
    if scope.is_empty() {
        name.to_string()
    } else {
        format!("{scope}.{name}")
    }
}

fn escape(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

fn type_element(ssc: &str, d: &Declaration) -> String {
    let unit = d
        .unit
        .as_deref()
        .map(|u| format!(" unit=\"{}\"", escape(u)))
        .unwrap_or_default();
    match d.kind_of_value {
        Some(VarKind::Real) | None => format!("<{ssc}Real{unit}/>"),
        Some(VarKind::Integer) => format!("<{ssc}Integer/>"),
        Some(VarKind::Boolean) => format!("<{ssc}Boolean/>"),
        Some(VarKind::String) => format!("<{ssc}String/>"),
        Some(VarKind::Enumeration) => match &d.enumeration {
            Some(n) => format!("<{ssc}Enumeration name=\"{}\"/>", escape(n)),
            // SSP requires the enumeration's name; without one the values travel as Integer.
            None => format!("<{ssc}Integer/>"),
        },
    }
}

/// The text of one `Connectors` element, its lines indented by `indent` (the first too).
fn block(prefix: &str, ssc: &(String, bool), indent: &str, list: &[Declaration]) -> String {
    let (ssc_prefix, declare) = ssc;
    let xmlns = if *declare {
        format!(" xmlns:{ssc_prefix}=\"{SSC_NAMESPACE}\"")
    } else {
        String::new()
    };
    let p = format!("{ssc_prefix}:");
    let mut s = format!("{indent}<{prefix}Connectors{xmlns}>\n");
    for d in list {
        s.push_str(&format!(
            "{indent}  <{prefix}Connector name=\"{}\" kind=\"{}\">{}</{prefix}Connector>\n",
            escape(&d.name),
            escape(&d.kind),
            type_element(&p, d)
        ));
    }
    s.push_str(&format!("{indent}</{prefix}Connectors>"));
    s
}

fn indent_at(text: &str, pos: usize) -> String {
    let line = &text[text[..pos].rfind('\n').map_or(0, |i| i + 1)..pos];
    if line.chars().all(char::is_whitespace) {
        line.to_string()
    } else {
        String::new()
    }
}

/// `text` with the `Connectors` of each component in `wanted` replaced by the declarations
/// given there (inserted as the component's first child when it has none; removed when the
/// list is empty). `path` names the file in errors.
pub fn with_connectors(text: &str, path: &Path, wanted: &[ComponentConnectors]) -> Result<String> {
    let (spans, ssc) = spans(text, path)?;
    let ssc = match ssc {
        Some(p) => (p, false),
        None => ("ssc".to_string(), true),
    };
    let mut edits: Vec<(usize, usize, String)> = Vec::new();
    for w in wanted {
        let Some(s) = spans.iter().find(|s| s.name == w.component) else {
            return Err(bad(
                path,
                format!("component `{}` not found in the text", w.component),
            ));
        };
        let prefix = s.qname.strip_suffix("Component").unwrap_or("");
        let indent = indent_at(text, s.start);
        let inner = format!("{indent}  ");
        match (s.connectors, s.self_closing, w.connectors.is_empty()) {
            (Some((a, b)), _, true) => {
                // Remove the element with the indentation before it.
                let from = text[..a]
                    .rfind('\n')
                    .filter(|&i| text[i..a].trim().is_empty())
                    .unwrap_or(a);
                edits.push((from, b, String::new()));
            }
            (Some((a, b)), _, false) => {
                let body = block(prefix, &ssc, &indent_at(text, a), &w.connectors);
                edits.push((a, b, body.trim_start().to_string()));
            }
            (None, _, true) => {}
            (None, true, false) => {
                let open = text[s.start..s.end].trim_end_matches("/>").trim_end();
                let body = block(prefix, &ssc, &inner, &w.connectors);
                edits.push((
                    s.start,
                    s.end,
                    format!("{open}>\n{body}\n{indent}</{}>", s.qname),
                ));
            }
            (None, false, false) => {
                let body = block(prefix, &ssc, &inner, &w.connectors);
                edits.push((s.open_end, s.open_end, format!("\n{body}")));
            }
        }
    }
    edits.sort_by_key(|e| std::cmp::Reverse(e.0));
    let mut out = text.to_string();
    for (a, b, t) in edits {
        out.replace_range(a..b, &t);
    }
    Ok(out)
}
