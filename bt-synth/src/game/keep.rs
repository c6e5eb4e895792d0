//! Whether the environment can keep its assumptions whatever the agent does: from every
//! position the agent can lead the play to, every move leaves the environment a legal
//! answer (the `G b` and `G(b -> X c)` can be kept), and the environment can force each
//! `GF b` to hold again (it can keep them all by serving them in turn).

use super::arena::Arena;

/// Whether the assumptions of `g` can be kept by the environment against any agent.
pub fn keepable(g: &Arena<'_>) -> bool {
    if g.initial.is_empty() {
        return false;
    }
    let np = g.num_positions();
    let mut reach = vec![false; np];
    let mut stack = g.initial.clone();
    for &p in &stack {
        reach[p] = true;
    }
    while let Some(p) = stack.pop() {
        let (m, s, e) = g.decode(p);
        for (_, t) in g.world.moves(s) {
            let c = g.class(s);
            let tr = g.trig_of[c * g.nv + e] as usize;
            if g.allowed[g.class(t) * g.ntrig + tr] == 0 {
                // The agent can leave the environment no legal answer.
                return false;
            }
            let Some(n) = g.node_after(m, s, e, t) else {
                continue;
            };
            g.answers(n, |q| {
                if !reach[q] {
                    reach[q] = true;
                    stack.push(q);
                }
            });
        }
    }
    g.fair.iter().all(|(_, ce)| {
        let target: Vec<bool> = (0..np)
            .map(|p| {
                let (_, s, e) = g.decode(p);
                ce[g.class(s)] >> e & 1 == 1
            })
            .collect();
        let forced = env_attractor(g, &target);
        (0..np).all(|p| !reach[p] || forced[p])
    })
}

/// The positions from which the environment can force a visit to `target` whatever the
/// agent does.
fn env_attractor(g: &Arena<'_>, target: &[bool]) -> Vec<bool> {
    let np = g.num_positions();
    let mut left = vec![0u32; np];
    for (p, l) in left.iter_mut().enumerate() {
        g.actions(p, |_, _| *l += 1);
    }
    let mut node_in = vec![false; g.num_nodes()];
    // A position with no legal move ends the play: nothing more is asked of the environment.
    let mut inside: Vec<bool> = target
        .iter()
        .zip(&left)
        .map(|(&t, &l)| t || l == 0)
        .collect();
    let mut queue: Vec<usize> = (0..np).filter(|&p| inside[p]).collect();
    while let Some(q) = queue.pop() {
        let mut nodes = Vec::new();
        g.position_preds(q, |n| {
            if !node_in[n] {
                node_in[n] = true;
                nodes.push(n);
            }
        });
        for n in nodes {
            g.node_preds(n, |p, _| {
                if !inside[p] {
                    left[p] -= 1;
                    if left[p] == 0 {
                        inside[p] = true;
                        queue.push(p);
                    }
                }
            });
        }
    }
    inside
}
