//! Whether the environment can keep its assumptions: the positions from which it can
//! meet every `GF b` and `FG b` / `FG(b -> X c)` whatever the agent does.
//!
//! The agent must never lead the play out of this region (else a tree would meet its
//! task only because no run keeps the assumptions), and derived assumptions must leave
//! every position the agent can reach inside it.
//!
//! For `FG` assumptions the region is computed from below: the environment first gets
//! into a part where it can keep `C` for ever, then serves every `GF b` there. That is
//! exact without `FG` assumptions and never claims a position the environment cannot win.

use super::arena::Arena;

/// The positions from which the environment can keep its liveness assumptions.
pub fn env_wins(g: &Arena<'_>) -> Vec<bool> {
    let np = g.num_positions();
    let inside_c: Vec<bool> = match &g.persist {
        None => vec![true; np],
        Some((ce, broke)) => (0..np)
            .map(|p| {
                let (m, s, e) = g.decode(p);
                ce[g.class(s)] >> e & 1 == 1 && m & broke == 0
            })
            .collect(),
    };
    let stay = if g.persist.is_some() {
        env_safe(g, &inside_c)
    } else {
        inside_c
    };
    // Generalized Büchi inside `stay`: nu Z. AND_i attr_stay(b_i & stay & pre(Z)).
    let mut z = stay.clone();
    loop {
        let mut next = z.clone();
        for (_, ce) in &g.fair {
            let target: Vec<bool> = (0..np)
                .map(|p| {
                    let (_, s, e) = g.decode(p);
                    z[p] && ce[g.class(s)] >> e & 1 == 1 && env_pre(g, p, &z)
                })
                .collect();
            let a = env_attr(g, &target, &z);
            for p in 0..np {
                next[p] &= a[p];
            }
        }
        if next == z {
            break;
        }
        z = next;
    }
    let all = vec![true; np];
    env_attr(g, &z, &all)
}

/// Whether the assumptions of `g` can be kept by the environment from every position
/// the agent can lead the play to.
pub fn keepable(g: &Arena<'_>) -> bool {
    if g.initial.is_empty() {
        return false;
    }
    let win = env_wins(g);
    let np = g.num_positions();
    let mut reach = vec![false; np];
    let mut stack = g.initial.clone();
    for &p in &stack {
        reach[p] = true;
    }
    while let Some(p) = stack.pop() {
        if !win[p] {
            return false;
        }
        // Any move, even one the task forbids, must leave the environment an answer.
        let (_, s, e) = g.decode(p);
        let tr = g.trig_of[g.class(s) * g.nv + e] as usize;
        if g.world
            .moves(s)
            .any(|(_, t)| g.allowed[g.class(t) * g.ntrig + tr] == 0)
        {
            return false;
        }
        g.actions(p, |_, n| {
            g.answers(n, |q| {
                if !reach[q] {
                    reach[q] = true;
                    stack.push(q);
                }
            })
        });
    }
    true
}

/// Whether every legal action at `p` lets the environment answer inside `x`.
fn env_pre(g: &Arena<'_>, p: usize, x: &[bool]) -> bool {
    let mut all = true;
    g.actions(p, |_, n| {
        let mut some = false;
        g.answers(n, |q| some |= x[q]);
        all &= some;
    });
    all
}

/// The positions of `within` from which the environment can force a visit to `target`.
fn env_attr(g: &Arena<'_>, target: &[bool], within: &[bool]) -> Vec<bool> {
    let np = g.num_positions();
    let mut left = vec![0u32; np];
    for (p, l) in left.iter_mut().enumerate() {
        g.actions(p, |_, _| *l += 1);
    }
    let mut node_in = vec![false; g.num_nodes()];
    // With no legal action the play ends there: nothing more is asked of the environment.
    let mut inside: Vec<bool> = (0..np)
        .map(|p| target[p] || (within[p] && left[p] == 0))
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
                if !inside[p] && within[p] {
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

/// `nu X. cand & pre(X)`: where the environment can stay inside `cand` for ever.
fn env_safe(g: &Arena<'_>, cand: &[bool]) -> Vec<bool> {
    let mut x = cand.to_vec();
    loop {
        let next: Vec<bool> = (0..x.len()).map(|p| x[p] && env_pre(g, p, &x)).collect();
        if next == x {
            return x;
        }
        x = next;
    }
}
