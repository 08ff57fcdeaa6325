//! A small element tree read with quick-xml, by local name: SSP files may spell their
//! namespace prefixes any way (`ssd:`, `ssc:`, a default namespace), so prefixes are dropped
//! and `xmlns` declarations ignored.
//!
//! Nothing here recurses: the reader keeps its own stack, refused beyond
//! [`MAX_XML_DEPTH`] before it grows, and an [`Element`] is dropped with a loop.

use super::error::{MasterError, Result};
use super::limits::MAX_XML_DEPTH;
use quick_xml::events::{BytesStart, Event};
use std::path::Path;

/// An element: local name, attributes by local name, child elements.
#[derive(Clone, Debug, Default)]
pub struct Element {
    /// Local name (`Component` for `ssd:Component`).
    pub name: String,
    /// Attributes (local names, unescaped values), without `xmlns` declarations.
    pub attrs: Vec<(String, String)>,
    /// Child elements in order.
    pub children: Vec<Element>,
}

fn local(s: &str) -> String {
    match s.rfind(':') {
        Some(i) => s[i + 1..].to_string(),
        None => s.to_string(),
    }
}

fn element(e: &BytesStart<'_>, path: &Path) -> Result<Element> {
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| MasterError::MalformedXml {
            path: path.to_path_buf(),
            reason: err.to_string(),
        })?;
        let key: &str = a.key.as_ref();
        if key == "xmlns" || key.starts_with("xmlns:") {
            continue;
        }
        let value = a
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|err| MasterError::MalformedXml {
                path: path.to_path_buf(),
                reason: err.to_string(),
            })?
            .into_owned();
        attrs.push((local(key), value));
    }
    Ok(Element {
        name: local(e.name().as_ref()),
        attrs,
        children: Vec::new(),
    })
}

fn too_deep(path: &Path, pos: u64) -> MasterError {
    MasterError::MalformedXml {
        path: path.to_path_buf(),
        reason: format!(
            "at byte {pos}: elements nested deeper than {MAX_XML_DEPTH} levels, the limit"
        ),
    }
}

/// Refuses `text` if its elements nest deeper than [`MAX_XML_DEPTH`] (a scan with no tree
/// built, before a reader that recurses, such as serde's, sees it). Syntax errors are left
/// to that reader.
pub fn check_depth(text: &str, path: &Path) -> Result<()> {
    let mut reader = quick_xml::Reader::from_str(text);
    let mut depth = 0usize;
    loop {
        let pos = reader.buffer_position();
        match reader.read_event() {
            Ok(Event::Start(_)) => {
                depth += 1;
                if depth > MAX_XML_DEPTH {
                    return Err(too_deep(path, pos));
                }
            }
            Ok(Event::End(_)) => depth = depth.saturating_sub(1),
            Ok(Event::Eof) | Err(_) => return Ok(()),
            Ok(_) => {}
        }
    }
}

/// Parses `text`; `path` names the file in errors.
pub fn parse(text: &str, path: &Path) -> Result<Element> {
    let bad = |reason: String| MasterError::MalformedXml {
        path: path.to_path_buf(),
        reason,
    };
    let mut reader = quick_xml::Reader::from_str(text);
    let mut stack: Vec<Element> = Vec::new();
    loop {
        let pos = reader.buffer_position();
        match reader.read_event() {
            Err(e) => return Err(bad(format!("at byte {pos}: {e}"))),
            Ok(Event::Start(e)) => {
                if stack.len() >= MAX_XML_DEPTH {
                    return Err(too_deep(path, pos));
                }
                stack.push(element(&e, path)?)
            }
            Ok(Event::Empty(e)) => {
                let el = element(&e, path)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => return Ok(el),
                }
            }
            Ok(Event::End(_)) => {
                let el = stack
                    .pop()
                    .ok_or_else(|| bad("unbalanced end tag".into()))?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => return Ok(el),
                }
            }
            Ok(Event::Eof) => {
                return Err(bad(format!(
                    "at byte {pos}: unexpected end of file (no root element or an unclosed element)"
                )))
            }
            Ok(_) => {}
        }
    }
}

impl Drop for Element {
    /// Drops the subtree with a loop, so that no depth of nesting can overflow the stack.
    fn drop(&mut self) {
        let mut pending = std::mem::take(&mut self.children);
        while let Some(mut el) = pending.pop() {
            pending.append(&mut el.children);
        }
    }
}

impl Element {
    /// The attribute `name`, if present.
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// The first child called `name`.
    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }

    /// Every child called `name`.
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }
}
