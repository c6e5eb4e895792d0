//! Whether the environment can keep its assumptions: the positions from which it can
//! meet every `GF b` and `FG b` / `FG(b -> X c)` whatever the agent does.
//!
//! The agent must never lead the play out of this region (else a tree would meet its
//! task only because no run keeps the assumptions), and derived assumptions must leave
//! the environment some start in it from which it keeps them against every move of the
//! world ([`keepable`]).
//!
//! For `FG` assumptions the region is computed from below: the environment first gets
//! into a part where it can keep `C` for ever, then serves every `GF b` there. That is
//! exact without `FG` assumptions and never claims a position the environment cannot win.

use super::arena::Arena;

/// The game as the environment's side sees it. Moves, answers and the liveness
/// assumptions do not depend on the monitor bits unless an `FG` assumption keeps its
/// broken steps in them; then one monitor value stands for all of them (`folded`) and
/// every pass is `2^bits` times smaller.
struct View<'g, 'a> {
    g: &'g Arena<'a>,
    folded: bool,
    /// Against every move of the world, not only the legal ones.
    any: bool,
}

impl<'g, 'a> View<'g, 'a> {
    fn new(g: &'g Arena<'a>, any: bool) -> Self {
        View {
            g,
            folded: g.persist.is_none(),
            any,
        }
    }

    fn num_positions(&self) -> usize {
        if self.folded {
            self.g.ns * self.g.nv
        } else {
            self.g.num_positions()
        }
    }

    fn fold(&self, q: usize) -> usize {
        if self.folded {
            q % (self.g.ns * self.g.nv)
        } else {
            q
        }
    }

    /// The whole game's positions, from the view's.
    fn lift(&self, w: Vec<bool>) -> Vec<bool> {
        if self.folded {
            (0..self.g.num_positions())
                .map(|p| w[self.fold(p)])
                .collect()
        } else {
            w
        }
    }

    fn answers(&self, n: usize, mut f: impl FnMut(usize)) {
        self.g.answers(n, |q| f(self.fold(q)));
    }

    fn actions(&self, p: usize, f: impl FnMut(u8, usize)) {
        if self.any {
            self.g.any_actions(p, f);
        } else {
            self.g.actions(p, f);
        }
    }

    fn node_preds(&self, n: usize, f: impl FnMut(usize, u8)) {
        if self.any {
            self.g.any_node_preds(n, f);
        } else {
            self.g.node_preds(n, f);
        }
    }

    fn position_preds(&self, q: usize, mut f: impl FnMut(usize)) {
        let g = self.g;
        if !self.folded {
            return g.position_preds(q, |n, _| f(n));
        }
        let (t, e) = (q / g.nv, q % g.nv);
        let ct = g.class(t as u32);
        for tr in 0..g.ntrig {
            if g.allowed_at(ct, tr) >> e & 1 == 1 {
                f(g.node_of(0, t as u32, tr));
            }
        }
    }

    /// Whether every action at `p` lets the environment answer inside `x`.
    fn pre(&self, p: usize, x: &[bool]) -> bool {
        let mut all = true;
        self.actions(p, |_, n| {
            let mut some = false;
            self.answers(n, |q| some |= x[q]);
            all &= some;
        });
        all
    }
}

/// The positions from which the environment can keep its liveness assumptions against
/// every strategy the game allows the agent.
pub(crate) fn env_wins(g: &Arena<'_>) -> Vec<bool> {
    let v = View::new(g, false);
    let w = env_wins_in(&v);
    v.lift(w)
}

/// Against every move of the world (`v.any`), the positions where some move leaves the
/// environment no answer (its assumptions allow no valuation after it): it cannot keep
/// them there. Elsewhere every position.
fn answerable(v: &View<'_, '_>) -> Vec<bool> {
    let g = v.g;
    (0..v.num_positions())
        .map(|p| {
            if !v.any {
                return true;
            }
            let (_, s, e) = g.decode(p);
            let tr = g.trig_at(g.class(s), e);
            g.world
                .moves(s)
                .all(|(_, t)| g.allowed_at(g.class(t), tr) != 0)
        })
        .collect()
}

/// [`env_wins`] in the view's positions.
fn env_wins_in(v: &View<'_, '_>) -> Vec<bool> {
    let g = v.g;
    let np = v.num_positions();
    let ok = answerable(v);
    let inside_c: Vec<bool> = match &g.persist {
        None => ok.clone(),
        Some((ce, broke)) => (0..np)
            .map(|p| {
                let (m, s, e) = g.decode(p);
                ok[p] && ce[g.class(s)] >> e & 1 == 1 && m & broke == 0
            })
            .collect(),
    };
    // Against every move, the environment must also keep the play where each move
    // leaves it an answer.
    let stay = if g.persist.is_some() || v.any {
        env_safe(v, &inside_c)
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
                    z[p] && ce[g.class(s)] >> e & 1 == 1 && v.pre(p, &z)
                })
                .collect();
            let a = env_attr(v, &target, &z);
            for p in 0..np {
                next[p] &= a[p];
            }
        }
        if next == z {
            break;
        }
        z = next;
    }
    env_attr(v, &z, &ok)
}

/// Whether the environment can keep the assumptions of `g` against every agent: from
/// some initial valuation (the start's valuation is the environment's to pick), it has
/// a strategy that keeps them whatever moves of the world the agent makes. Where it
/// answers into a position it cannot keep them from, that is its own doing.
pub(crate) fn keepable(g: &Arena<'_>) -> bool {
    if g.initial.is_empty() {
        return false;
    }
    if steady_valuation(g) {
        return true;
    }
    let v = View::new(g, true);
    let win = env_wins_in(&v);
    g.initial.iter().any(|&p| win[v.fold(p)])
}

/// Whether the environment keeps every assumption by holding one valuation for ever,
/// wherever the agent goes: the `G b` and `G(b -> X c)` allow it in every state after
/// every step, and every `GF b` holds at it in every state (no `FG` assumption). Then
/// [`keepable`]'s search would find every position won, and is not needed: derived
/// races and `GF` literals are mostly of this kind.
fn steady_valuation(g: &Arena<'_>) -> bool {
    g.persist.is_none()
        && (0..g.nv).any(|e| {
            g.allowed.iter().all(|&ok| ok >> e & 1 == 1)
                && g.fair
                    .iter()
                    .all(|(_, ce)| ce.iter().all(|&b| b >> e & 1 == 1))
        })
}

/// The positions of `within` from which the environment can force a visit to `target`.
fn env_attr(v: &View<'_, '_>, target: &[bool], within: &[bool]) -> Vec<bool> {
    let np = v.num_positions();
    let mut left = vec![0u32; np];
    for (p, l) in left.iter_mut().enumerate() {
        v.actions(p, |_, _| *l += 1);
    }
    let mut node_in = vec![false; v.g.num_nodes()];
    // With no legal action the play ends there: nothing more is asked of the environment.
    let mut inside: Vec<bool> = (0..np)
        .map(|p| target[p] || (within[p] && left[p] == 0))
        .collect();
    let mut queue: Vec<usize> = (0..np).filter(|&p| inside[p]).collect();
    let mut nodes = Vec::new();
    while let Some(q) = queue.pop() {
        v.position_preds(q, |n| {
            if !node_in[n] {
                node_in[n] = true;
                nodes.push(n);
            }
        });
        for n in nodes.drain(..) {
            v.node_preds(n, |p, _| {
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
fn env_safe(v: &View<'_, '_>, cand: &[bool]) -> Vec<bool> {
    let mut x = cand.to_vec();
    loop {
        let next: Vec<bool> = (0..x.len()).map(|p| x[p] && v.pre(p, &x)).collect();
        if next == x {
            return x;
        }
        x = next;
    }
}

/// Per `s * V + e`: whether the environment has doomed itself there: no run, whatever
/// the agent does, keeps the `G b`, `G(b -> X c)`, `GF b` and `FG b` assumptions for ever
/// (an `FG(b -> X c)`'s broken steps live in the monitor bits and are left to the game's
/// winning condition).
pub(crate) fn doomed(g: &Arena<'_>) -> Vec<bool> {
    let nv = g.nv;
    let n = g.ns * nv;
    let any_dead = g.allowed.contains(&0);
    // Where every reachable answer can serve every `GF b`, nothing is doomed.
    let every_node_serves = g.fair.iter().all(|(_, ce)| {
        (0..g.class_label.len()).all(|c| g.allowed_row(c).iter().all(|&ok| ok & ce[c] != 0))
    });
    if !any_dead && every_node_serves && g.persist.is_none() {
        return vec![false; n];
    }
    let succ = |i: usize, f: &mut dyn FnMut(usize)| {
        let (s, e) = ((i / nv) as u32, i % nv);
        let tr = g.trig_at(g.class(s), e);
        for t in g.world.post(s) {
            let mut ok = g.allowed_at(g.class(t), tr);
            while ok != 0 {
                let e2 = ok.trailing_zeros() as usize;
                ok &= ok - 1;
                f(t as usize * nv + e2);
            }
        }
    };
    let mut pred: Vec<Vec<u32>> = vec![Vec::new(); n];
    for i in 0..n {
        succ(i, &mut |j| pred[j].push(i as u32));
    }
    // `set` grown backward by the steps from `within`.
    let grow = |mut set: Vec<bool>, within: &[bool]| -> Vec<bool> {
        let mut stack: Vec<usize> = (0..n).filter(|&i| set[i]).collect();
        while let Some(j) = stack.pop() {
            for &i in &pred[j] {
                if within[i as usize] && !set[i as usize] {
                    set[i as usize] = true;
                    stack.push(i as usize);
                }
            }
        }
        set
    };
    // `nu Z. start & (some step into Z) & AND_b (mu R. Z & (b | some step into R))`:
    // where some run stays in `start` for ever meeting every `GF b`.
    let fair_core = |start: Vec<bool>| -> Vec<bool> {
        let mut z = start;
        loop {
            let mut next: Vec<bool> = (0..n)
                .map(|i| {
                    let mut any = false;
                    succ(i, &mut |j| any |= z[j]);
                    z[i] && any
                })
                .collect();
            for (_, ce) in &g.fair {
                let meets: Vec<bool> = (0..n)
                    .map(|i| next[i] && ce[g.class((i / nv) as u32)] >> (i % nv) & 1 == 1)
                    .collect();
                let reach = grow(meets, &next);
                for i in 0..n {
                    next[i] &= reach[i];
                }
            }
            if next == z {
                return z;
            }
            z = next;
        }
    };
    let z = fair_core(vec![true; n]);
    let kept = match &g.persist {
        None => z,
        Some((ce, _)) => {
            // Some run gets where `b` holds and stays there for ever, meeting every `GF b`.
            let calm: Vec<bool> = (0..n)
                .map(|i| z[i] && ce[g.class((i / nv) as u32)] >> (i % nv) & 1 == 1)
                .collect();
            grow(fair_core(calm), &z)
        }
    };
    kept.iter().map(|&k| !k).collect()
}
