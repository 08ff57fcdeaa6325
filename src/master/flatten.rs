//! Flattening nested systems' connections: every connection from a component is followed
//! through the system connectors it reaches to every component input at the far end, and
//! the linear transformations along the way are composed. The walk keeps its own stack.

use super::error::Result;
use super::ssp::{bad, Connection};
use std::path::Path;

/// One end of a connection before flattening: a component's variable, or a system's
/// connector (the system named by its path, `""` for the root).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) enum End {
    Component(String, String),
    System(String, String),
}

impl std::fmt::Display for End {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            End::Component(c, v) => write!(f, "{c}.{v}"),
            End::System(s, c) if s.is_empty() => write!(f, "system connector {c}"),
            End::System(s, c) => write!(f, "system connector {s}.{c}"),
        }
    }
}

/// A connection as written, with its ends resolved to flat names.
pub(crate) struct RawConnection {
    pub(crate) from: End,
    pub(crate) to: End,
    pub(crate) transformation: Option<(f64, f64)>,
}

/// `x -> f2 (f1 x + o1) + o2`: the transformation `second` applied after `first`.
fn compose(first: Option<(f64, f64)>, second: Option<(f64, f64)>) -> Option<(f64, f64)> {
    match (first, second) {
        (None, t) | (t, None) => t,
        (Some((f1, o1)), Some((f2, o2))) => Some((f2 * f1, f2 * o1 + o2)),
    }
}

/// Follows every connection that starts at a component through the system connectors it
/// reaches, to every component input at the far end. A path that ends at a system connector
/// with nothing behind it (an output of the whole system, say) gives no connection.
pub(crate) fn flatten(shown: &Path, raw: &[RawConnection]) -> Result<Vec<Connection>> {
    let mut out = Vec::new();
    for r in raw {
        let End::Component(se, sc) = &r.from else {
            continue;
        };
        let mut stack = vec![(r.to.clone(), r.transformation, vec![])];
        while let Some((to, t, seen)) = stack.pop() {
            match &to {
                End::Component(ee, ec) => out.push(Connection {
                    start_element: se.clone(),
                    start_connector: sc.clone(),
                    end_element: ee.clone(),
                    end_connector: ec.clone(),
                    transformation: t,
                }),
                End::System(..) => {
                    if seen.contains(&to) {
                        return Err(bad(
                            shown,
                            format!("the connections from {se}.{sc} run in a cycle through {to}"),
                        ));
                    }
                    let mut seen = seen.clone();
                    seen.push(to.clone());
                    for next in raw.iter().filter(|n| n.from == to).rev() {
                        stack.push((
                            next.to.clone(),
                            compose(t, next.transformation),
                            seen.clone(),
                        ));
                    }
                }
            }
        }
    }
    Ok(out)
}
