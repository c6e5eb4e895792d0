//! Fair cycles: strongly connected components (iterative Tarjan, so depth is not bounded
//! by the stack) of a graph restricted to allowed nodes and edges, and which of them a
//! run can stay in forever while visiting every required set (generalized Büchi).
//!
//! A run that eventually stays inside the allowed subgraph and visits each required set
//! infinitely often exists exactly when some component is non-trivial (has an internal
//! edge) and meets every required set: inside a component a cycle can thread them all.
//! Linear in the size of the graph.

/// A directed graph in CSR form: the successors of `v` are
/// `succ[start[v] as usize..start[v + 1] as usize]`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Graph<'a> {
    /// Offsets into `succ`; one more entry than there are nodes.
    pub start: &'a [u32],
    /// Successor lists, concatenated.
    pub succ: &'a [u32],
}

impl Graph<'_> {
    /// Number of nodes.
    pub(super) fn len(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    /// The successors of `v`.
    pub(super) fn succ(&self, v: u32) -> &[u32] {
        let v = v as usize;
        &self.succ[self.start[v] as usize..self.start[v + 1] as usize]
    }
}

const UNVISITED: u32 = u32::MAX;

/// The components of `graph` restricted to nodes with `node_ok` and edges with `edge_ok`
/// (both ends allowed) that are non-trivial and contain, for each predicate of
/// `required`, a node satisfying it. Each is returned as its member list.
pub(super) fn fair_sccs(
    graph: Graph<'_>,
    node_ok: impl Fn(u32) -> bool,
    edge_ok: impl Fn(u32, u32) -> bool,
    required: &[&dyn Fn(u32) -> bool],
) -> Vec<Vec<u32>> {
    let n = graph.len();
    let mut t = Tarjan {
        index: vec![UNVISITED; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        calls: Vec::new(),
        counter: 0,
    };
    let mut found = Vec::new();
    for root in 0..n as u32 {
        if t.index[root as usize] != UNVISITED || !node_ok(root) {
            continue;
        }
        t.enter(root, graph);
        while let Some(top) = t.calls.len().checked_sub(1) {
            let (v, pos) = t.calls[top];
            if pos < graph.start[v as usize + 1] {
                t.calls[top].1 += 1;
                let w = graph.succ[pos as usize];
                if !node_ok(w) || !edge_ok(v, w) {
                    continue;
                }
                if t.index[w as usize] == UNVISITED {
                    t.enter(w, graph);
                } else if t.on_stack[w as usize] {
                    t.low[v as usize] = t.low[v as usize].min(t.index[w as usize]);
                }
                continue;
            }
            t.calls.pop();
            if let Some(&(u, _)) = t.calls.last() {
                t.low[u as usize] = t.low[u as usize].min(t.low[v as usize]);
            }
            if t.low[v as usize] != t.index[v as usize] {
                continue;
            }
            let mut members = Vec::new();
            while let Some(x) = t.stack.pop() {
                t.on_stack[x as usize] = false;
                members.push(x);
                if x == v {
                    break;
                }
            }
            let nontrivial =
                members.len() > 1 || graph.succ(v).iter().any(|&w| w == v && edge_ok(v, v));
            if nontrivial && required.iter().all(|r| members.iter().any(|&x| r(x))) {
                found.push(members);
            }
        }
    }
    found
}

/// Tarjan's bookkeeping.
struct Tarjan {
    index: Vec<u32>,
    low: Vec<u32>,
    on_stack: Vec<bool>,
    /// The component stack.
    stack: Vec<u32>,
    /// The DFS call stack: a node and the position of its next edge to try.
    calls: Vec<(u32, u32)>,
    counter: u32,
}

impl Tarjan {
    fn enter(&mut self, v: u32, graph: Graph<'_>) {
        self.index[v as usize] = self.counter;
        self.low[v as usize] = self.counter;
        self.counter += 1;
        self.on_stack[v as usize] = true;
        self.stack.push(v);
        self.calls.push((v, graph.start[v as usize]));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A CSR graph from an edge list over `n` nodes.
    fn csr(n: usize, edges: &[(u32, u32)]) -> (Vec<u32>, Vec<u32>) {
        let mut start = vec![0u32; n + 1];
        for &(u, _) in edges {
            start[u as usize + 1] += 1;
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut succ = vec![0u32; edges.len()];
        for &(u, v) in edges {
            succ[fill[u as usize] as usize] = v;
            fill[u as usize] += 1;
        }
        (start, succ)
    }

    fn sorted(mut sccs: Vec<Vec<u32>>) -> Vec<Vec<u32>> {
        for s in &mut sccs {
            s.sort_unstable();
        }
        sccs.sort();
        sccs
    }

    fn all(n: usize, edges: &[(u32, u32)]) -> Vec<Vec<u32>> {
        let (start, succ) = csr(n, edges);
        let g = Graph {
            start: &start,
            succ: &succ,
        };
        sorted(fair_sccs(g, |_| true, |_, _| true, &[]))
    }

    #[test]
    fn a_chain_has_no_cycle() {
        assert!(all(3, &[(0, 1), (1, 2)]).is_empty());
        assert!(all(0, &[]).is_empty());
        assert!(all(1, &[]).is_empty());
    }

    #[test]
    fn a_self_loop_is_a_cycle() {
        assert_eq!(all(2, &[(0, 1), (1, 1)]), vec![vec![1]]);
    }

    #[test]
    fn components_are_found_separately() {
        // 0 <-> 1 -> 2 -> 3 -> 2, 4 alone.
        let sccs = all(5, &[(0, 1), (1, 0), (1, 2), (2, 3), (3, 2), (3, 4)]);
        assert_eq!(sccs, vec![vec![0, 1], vec![2, 3]]);
    }

    #[test]
    fn required_sets_must_all_be_met() {
        // Two cycles: {0,1} and {2,3}; 1 is "a", 2 is "b", 3 is "a".
        let (start, succ) = csr(4, &[(0, 1), (1, 0), (1, 2), (2, 3), (3, 2)]);
        let g = Graph {
            start: &start,
            succ: &succ,
        };
        let a = |v: u32| v == 1 || v == 3;
        let b = |v: u32| v == 2;
        let only_a = sorted(fair_sccs(g, |_| true, |_, _| true, &[&a]));
        assert_eq!(only_a, vec![vec![0, 1], vec![2, 3]]);
        let both = sorted(fair_sccs(g, |_| true, |_, _| true, &[&a, &b]));
        assert_eq!(both, vec![vec![2, 3]]);
        let never = |_: u32| false;
        assert!(fair_sccs(g, |_| true, |_, _| true, &[&never]).is_empty());
    }

    #[test]
    fn restrictions_cut_cycles() {
        // 0 -> 1 -> 2 -> 0: removing node 2 or edge 2->0 leaves no cycle.
        let (start, succ) = csr(3, &[(0, 1), (1, 2), (2, 0)]);
        let g = Graph {
            start: &start,
            succ: &succ,
        };
        assert_eq!(fair_sccs(g, |_| true, |_, _| true, &[]).len(), 1);
        assert!(fair_sccs(g, |v| v != 2, |_, _| true, &[]).is_empty());
        assert!(fair_sccs(g, |_| true, |u, v| (u, v) != (2, 0), &[]).is_empty());
        // A forbidden self-loop does not make a component non-trivial.
        let (start, succ) = csr(1, &[(0, 0)]);
        let g = Graph {
            start: &start,
            succ: &succ,
        };
        assert!(fair_sccs(g, |_| true, |_, _| false, &[]).is_empty());
    }

    #[test]
    fn restriction_splits_a_component() {
        // One big cycle 0->1->2->3->0 with a chord 1->0; forbidding 3 leaves {0,1}.
        let (start, succ) = csr(4, &[(0, 1), (1, 2), (2, 3), (3, 0), (1, 0)]);
        let g = Graph {
            start: &start,
            succ: &succ,
        };
        let sccs = sorted(fair_sccs(g, |v| v != 3, |_, _| true, &[]));
        assert_eq!(sccs, vec![vec![0, 1]]);
    }

    #[test]
    fn a_long_chain_does_not_overflow_the_stack() {
        let n = 1_000_000u32;
        let mut edges: Vec<(u32, u32)> = (0..n - 1).map(|i| (i, i + 1)).collect();
        edges.push((n - 1, 0));
        let (start, succ) = csr(n as usize, &edges);
        let g = Graph {
            start: &start,
            succ: &succ,
        };
        let sccs = fair_sccs(g, |_| true, |_, _| true, &[]);
        assert_eq!(sccs.len(), 1);
        assert_eq!(sccs[0].len(), n as usize);
    }
}
