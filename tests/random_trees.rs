//! Random tree IR, for the differential test of shapes synthesis never produces:
//! fallbacks with memory, empty and one-child memory nodes, cleared flags, regions,
//! arbitrary formulas and guards, steps under any parent. Used by `build.rs`.

use bt_synth::ltl::{BoolExpr, Prop};
use bt_synth::tree::{Action, Condition, Entry, Flag, MoveTable, Node, NodeId, Region};
use bt_synth::Spec;
use bt_synth::Tree;

use bt_synth::simulate::Rng;

/// True with probability `percent` / 100.
fn chance(rng: &mut Rng, percent: u64) -> bool {
    rng.next_u64() % 100 < percent
}

/// The world the random trees run in: a small grid with three labels and two
/// environment propositions.
pub const WORLD: &str = r##"task = "G !obstacle & F A"
environment = ["alarm", "door"]
[world]
kind = "grid"
start = "S"
map = """
#######
#S.A.B#
#.#^#.#
#C..>.#
#######
"""
[world.legend]
"#" = ["obstacle"]
"." = []
"A" = ["A"]
"B" = ["B"]
"C" = ["C"]
"^" = { labels = [], enter = ["north"] }
">" = { labels = [], enter = ["east"] }
"##;

/// The world of the wide random trees: the same grid with 64 environment propositions,
/// the most a spec may have, for generated modules whose `Env` is a full `u64` (and
/// whose trees have 64 flags).
pub fn wide_world() -> String {
    let names: Vec<String> = (0..64).map(|i| format!("\"e{i}\"")).collect();
    WORLD.replace(
        "environment = [\"alarm\", \"door\"]",
        &format!("environment = [{}]", names.join(", ")),
    )
}

fn formula(rng: &mut Rng, spec: &Spec, depth: u32, agent: bool) -> BoolExpr {
    let leaf = depth == 0 || chance(rng, 35);
    if leaf {
        return match rng.below(10) {
            0 => BoolExpr::Const(chance(rng, 50)),
            1..=4 if agent => {
                BoolExpr::Prop(Prop::Agent(rng.below(spec.symbols.agent.len()) as u16))
            }
            _ => BoolExpr::Prop(Prop::Env(rng.below(spec.symbols.env.len()) as u16)),
        };
    }
    let op = rng.below(5);
    let mut sub = || Box::new(formula(rng, spec, depth - 1, agent));
    match op {
        0 => BoolExpr::Not(sub()),
        1 => BoolExpr::And(sub(), sub()),
        2 => BoolExpr::Or(sub(), sub()),
        3 => BoolExpr::Implies(sub(), sub()),
        _ => BoolExpr::Iff(sub(), sub()),
    }
}

struct Gen<'a> {
    rng: &'a mut Rng,
    spec: &'a Spec,
    nodes: Vec<Node>,
    moves: Vec<MoveTable>,
    flags: usize,
}

impl Gen<'_> {
    fn push(&mut self, node: Node) -> NodeId {
        self.nodes.push(node);
        (self.nodes.len() - 1) as NodeId
    }

    fn leaf(&mut self) -> Node {
        let mov = self.rng.below(self.moves.len()) as u16;
        let rank = self.rng.below(self.moves[mov as usize].ranks as usize) as u8;
        match self.rng.below(9) {
            0 | 1 => Node::Condition(Condition::Formula(formula(self.rng, self.spec, 3, true))),
            2 => Node::Condition(Condition::Flag(self.rng.below(self.flags) as u16)),
            3 => Node::Condition(Condition::InRegion(self.rng.below(2) as u16)),
            4 => Node::Condition(Condition::Guard { mov, rank }),
            5 => Node::Action(Action::SetFlag(self.rng.below(self.flags) as u16)),
            6 => Node::Action(Action::ClearFlag(self.rng.below(self.flags) as u16)),
            _ => Node::Action(Action::Step { mov, rank }),
        }
    }

    /// A subtree; the root (`top`) is always a control node with children.
    fn node(&mut self, depth: u32, top: bool) -> NodeId {
        if !top && (depth == 0 || chance(self.rng, 30)) {
            let leaf = self.leaf();
            return self.push(leaf);
        }
        let n = if top {
            2 + self.rng.below(3)
        } else {
            self.rng.below(5)
        };
        let children: Vec<NodeId> = (0..n).map(|_| self.node(depth - 1, false)).collect();
        let memory = chance(self.rng, 50);
        let label = format!("random {}", self.nodes.len());
        let node = if chance(self.rng, 50) {
            Node::Sequence {
                children,
                memory,
                label,
            }
        } else {
            Node::Fallback {
                children,
                memory,
                label,
            }
        };
        self.push(node)
    }
}

/// A random tree over `spec`'s world, with `flags` flags, two regions, two move tables
/// and three guards; with more than two environment propositions, the first guard reads
/// every one.
pub fn random_tree(rng: &mut Rng, spec: &Spec, flags: usize) -> Tree {
    let n = spec.world.num_states();
    let mut guards: Vec<BoolExpr> = (0..3).map(|_| formula(rng, spec, 2, false)).collect();
    let props = spec.symbols.env.len();
    if props > 2 {
        // `(e0 & !e1) | (e2 & !e3) | ...`: a change of any one proposition can change it.
        let env = |i: usize| BoolExpr::Prop(Prop::Env(i as u16));
        guards[0] = (0..props / 2)
            .map(|j| env(2 * j).and(env(2 * j + 1).not()))
            .fold(BoolExpr::Const(false), BoolExpr::or);
    }
    let moves: Vec<MoveTable> = (0..2)
        .map(|m| {
            let ranks = 1 + rng.below(3) as u8;
            let entries = (0..n * ranks as usize)
                .map(|_| {
                    if chance(rng, 25) {
                        Entry::EMPTY
                    } else {
                        Entry {
                            action: rng.below(spec.world.num_actions()) as u8,
                            guard: rng.below(guards.len()) as u16,
                        }
                    }
                })
                .collect();
            MoveTable {
                name: format!("Move {m}"),
                ranks,
                entries,
                value: vec![u32::MAX; n],
            }
        })
        .collect();
    let regions = (0..2)
        .map(|r| {
            let mut bits = vec![0u64; n.div_ceil(64)];
            for s in 0..n {
                if chance(rng, 40) {
                    bits[s / 64] |= 1 << (s % 64);
                }
            }
            Region {
                name: format!("R{r}"),
                doc: "random states".to_string(),
                bits,
            }
        })
        .collect();
    let mut gen = Gen {
        rng,
        spec,
        nodes: Vec::new(),
        moves,
        flags,
    };
    let root = gen.node(5, true);
    Tree {
        nodes: gen.nodes,
        root,
        flags: (0..flags)
            .map(|i| Flag {
                name: format!("p{i}*"),
                doc: "a random flag".to_string(),
            })
            .collect(),
        moves: gen.moves,
        regions,
        guards,
    }
}
