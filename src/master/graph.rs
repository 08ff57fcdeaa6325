//! The evaluation order: Tarjan's strongly connected components over the variable graph
//! (connections plus each FMU's direct feedthrough from `ModelStructure`), giving the order in
//! which outputs are propagated at a communication point and the algebraic loops; and the
//! component order for Gauss-Seidel stepping.

use super::system::{VarRef, Wiring};
use std::collections::HashMap;

/// Tarjan's algorithm over `adj` (node -> successors). Returns the SCCs in topological
/// order (an SCC comes before every SCC it has an edge to).
pub fn tarjan(adj: &[Vec<usize>]) -> Vec<Vec<usize>> {
    struct T<'a> {
        adj: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        out: Vec<Vec<usize>>,
    }
    fn visit(t: &mut T<'_>, v: usize) {
        t.index[v] = Some(t.next);
        t.low[v] = t.next;
        t.next += 1;
        t.stack.push(v);
        t.on[v] = true;
        for &w in &t.adj[v] {
            match t.index[w] {
                None => {
                    visit(t, w);
                    t.low[v] = t.low[v].min(t.low[w]);
                }
                Some(iw) if t.on[w] => t.low[v] = t.low[v].min(iw),
                _ => {}
            }
        }
        if Some(t.low[v]) == t.index[v] {
            let mut scc = Vec::new();
            while let Some(w) = t.stack.pop() {
                t.on[w] = false;
                scc.push(w);
                if w == v {
                    break;
                }
            }
            scc.sort_unstable();
            t.out.push(scc);
        }
    }
    let n = adj.len();
    let mut t = T {
        adj,
        index: vec![None; n],
        low: vec![0; n],
        on: vec![false; n],
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in 0..n {
        if t.index[v].is_none() {
            visit(&mut t, v);
        }
    }
    // Tarjan emits an SCC after every SCC reachable from it: reverse for topological order.
    t.out.reverse();
    t.out
}

/// One block of the propagation order.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// Set the component's inputs, then read its outputs.
    Update(usize),
    /// An algebraic loop: iterate on the inputs of these links until they are consistent.
    Loop {
        /// The components in the loop.
        components: Vec<usize>,
        /// Indices into `Wiring::links` of the links that close the loop (the iterates).
        links: Vec<usize>,
        /// The loop's variables, for messages.
        names: Vec<String>,
    },
}

/// The order of a system.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Propagation at a communication point (feedthrough outputs and loops only).
    pub propagation: Vec<Block>,
    /// Gauss-Seidel stepping order of the components.
    pub gauss_seidel: Vec<usize>,
    /// The propagation blocks still needed after a Gauss-Seidel sweep: a component whose
    /// sources all stepped before it (and were not updated afterwards) is already consistent.
    pub propagation_after_gs: Vec<Block>,
}

/// Derives the plan of `w`.
pub fn plan(w: &Wiring) -> Plan {
    // Nodes: every linked input and every output of a component with a linked input.
    let mut nodes: Vec<VarRef> = Vec::new();
    let mut id: HashMap<VarRef, usize> = HashMap::new();
    let mut node = |r: VarRef, nodes: &mut Vec<VarRef>| -> usize {
        *id.entry(r).or_insert_with(|| {
            nodes.push(r);
            nodes.len() - 1
        })
    };
    for l in &w.links {
        node(l.from, &mut nodes);
        node(l.to, &mut nodes);
    }
    for o in w.outputs() {
        node(o, &mut nodes);
    }
    let mut adj = vec![Vec::new(); nodes.len()];
    let index: HashMap<VarRef, usize> = nodes.iter().enumerate().map(|(i, r)| (*r, i)).collect();
    for l in &w.links {
        adj[index[&l.from]].push(index[&l.to]);
    }
    let linked_inputs: Vec<VarRef> = w.links.iter().map(|l| l.to).collect();
    let mut feedthrough = vec![false; nodes.len()];
    for (i, &r) in nodes.iter().enumerate() {
        if w.variable(r).causality != super::description::Causality::Output {
            continue;
        }
        for &u in linked_inputs.iter().filter(|u| u.comp == r.comp) {
            if w.depends(r, u) {
                adj[index[&u]].push(i);
                feedthrough[i] = true;
            }
        }
    }
    let mut propagation: Vec<Block> = Vec::new();
    for scc in tarjan(&adj) {
        if scc.len() > 1 {
            let mut components: Vec<usize> = scc.iter().map(|&i| nodes[i].comp).collect();
            components.sort_unstable();
            components.dedup();
            let links: Vec<usize> = w
                .links
                .iter()
                .enumerate()
                .filter(|(_, l)| scc.contains(&index[&l.to]))
                .map(|(k, _)| k)
                .collect();
            let names = links.iter().map(|&k| w.name(w.links[k].to)).collect();
            propagation.push(Block::Loop {
                components,
                links,
                names,
            });
        } else if feedthrough[scc[0]] {
            let c = nodes[scc[0]].comp;
            if propagation.last() != Some(&Block::Update(c)) {
                propagation.push(Block::Update(c));
            }
        }
    }
    let gauss_seidel = gauss_seidel_order(w);
    let propagation_after_gs = after_gauss_seidel(w, &propagation, &gauss_seidel);
    Plan {
        propagation,
        gauss_seidel,
        propagation_after_gs,
    }
}

/// Components in connection order: SCCs of the component graph topologically, and inside a
/// cycle the components without feedthrough first (they break it).
fn gauss_seidel_order(w: &Wiring) -> Vec<usize> {
    let n = w.components.len();
    let mut adj = vec![Vec::new(); n];
    for l in &w.links {
        if l.from.comp != l.to.comp && !adj[l.from.comp].contains(&l.to.comp) {
            adj[l.from.comp].push(l.to.comp);
        }
    }
    let has_feedthrough = |c: usize| {
        w.links.iter().filter(|l| l.to.comp == c).any(|l| {
            w.outputs()
                .into_iter()
                .filter(|o| o.comp == c)
                .any(|o| w.depends(o, l.to))
        })
    };
    let mut order = Vec::new();
    for mut scc in tarjan(&adj) {
        scc.sort_by_key(|&c| (has_feedthrough(c), c));
        order.extend(scc);
    }
    order
}

/// The blocks of `propagation` still needed after a Gauss-Seidel sweep in `order`.
fn after_gauss_seidel(w: &Wiring, propagation: &[Block], order: &[usize]) -> Vec<Block> {
    let mut pos = vec![0; w.components.len()];
    for (k, &c) in order.iter().enumerate() {
        pos[c] = k;
    }
    let mut updated = vec![false; w.components.len()];
    let mut out = Vec::new();
    for b in propagation {
        match b {
            Block::Update(c) => {
                let stale = w
                    .links
                    .iter()
                    .filter(|l| l.to.comp == *c)
                    .any(|l| pos[l.from.comp] >= pos[*c] || updated[l.from.comp]);
                if stale {
                    updated[*c] = true;
                    out.push(b.clone());
                }
            }
            Block::Loop { components, .. } => {
                for &c in components {
                    updated[c] = true;
                }
                out.push(b.clone());
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::tarjan;

    #[test]
    fn tarjan_finds_cycles_in_topological_order() {
        // 0 -> 1 -> 2 -> 1, 2 -> 3; 4 alone.
        let adj = vec![vec![1], vec![2], vec![1, 3], vec![], vec![]];
        let sccs = tarjan(&adj);
        let pos = |n: usize| sccs.iter().position(|s| s.contains(&n)).unwrap();
        assert!(sccs.contains(&vec![1, 2]));
        assert_eq!(sccs.len(), 4);
        assert!(pos(0) < pos(1) && pos(1) < pos(3));
    }
}
