//! Random specs from the whole fragment, for property tests: small grids with walls,
//! one-way cells and room labels, small explicit transition systems, random tasks and
//! declared assumptions over 0 to 3 environment propositions.
//!
//! A case is built from a string of choice bytes, each choice reading the next byte (0
//! once they run out, which always picks the simplest option). `proptest` generates the
//! bytes and shrinks them, so a failure shrinks to a small spec; [`case`] draws the
//! bytes from a seed for plain loops.

use bt_synth::simulate::Rng;

/// The source of choices: the bytes, then zeros.
pub struct Choices<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Choices<'_> {
    /// A choice among `n` options (`1 <= n <= 256`).
    pub fn below(&mut self, n: usize) -> usize {
        let b = self.bytes.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b as usize % n.max(1)
    }
}

/// Agent propositions every generated world declares.
const ROOMS: [&str; 3] = ["r1", "r2", "r3"];

/// One generated spec: its TOML text and what went into it.
#[derive(Clone, Debug)]
pub struct Case {
    /// The seed it was built from (0 when built from bytes).
    pub seed: u64,
    /// The spec's TOML text.
    pub text: String,
}

/// The spec for `seed`.
pub fn case(seed: u64) -> Case {
    let mut rng = Rng::new(seed);
    let bytes: Vec<u8> = (0..256).map(|_| rng.next_u64() as u8).collect();
    Case {
        seed,
        ..case_from(&bytes)
    }
}

/// The spec the choice `bytes` make.
pub fn case_from(bytes: &[u8]) -> Case {
    let seed = 0;
    let mut rng = Choices { bytes, at: 0 };
    let env: Vec<String> = (0..rng.below(4)).map(|i| format!("e{i}")).collect();
    let world = if rng.below(3) == 0 {
        explicit(&mut rng)
    } else {
        grid(&mut rng)
    };
    let n = 1 + rng.below(4);
    let task: Vec<String> = std::iter::once("G !obstacle".to_string())
        .chain((0..n).map(|_| task_conjunct(&mut rng, &env)))
        .collect();
    // At most one assumption per environment proposition, none contradicting another:
    // synthesis is tested, not the user's ability to declare the impossible.
    let assumptions: Vec<String> = env.iter().filter_map(|e| assumption(&mut rng, e)).collect();
    let env_list: Vec<String> = env.iter().map(|e| format!("\"{e}\"")).collect();
    let assumptions = if assumptions.is_empty() {
        String::new()
    } else {
        format!("assumptions = \"{}\"\n", assumptions.join(" & "))
    };
    let text = format!(
        "task = \"{}\"\nenvironment = [{}]\n{assumptions}{world}",
        task.join(" & "),
        env_list.join(", ")
    );
    Case { seed, text }
}

fn pick<'a>(rng: &mut Choices<'_>, items: &[&'a str]) -> &'a str {
    items[rng.below(items.len())]
}

fn grid(rng: &mut Choices<'_>) -> String {
    let (rows, cols) = (2 + rng.below(4), 2 + rng.below(5));
    let start = (rng.below(rows), rng.below(cols));
    let mut map = String::new();
    for r in 0..rows {
        for c in 0..cols {
            let ch = if (r, c) == start {
                'S'
            } else {
                match rng.below(10) {
                    0 | 1 => '#',
                    2 => '1',
                    3 => '2',
                    4 => '3',
                    5 => ['>', '<', '^', 'v'][rng.below(4)],
                    _ => '.',
                }
            };
            map.push(ch);
        }
        map.push('\n');
    }
    format!(
        "[world]\nkind = \"grid\"\nstart = \"S\"\npropositions = [\"obstacle\", \"r1\", \"r2\", \"r3\"]\nmap = \"\"\"\n{map}\"\"\"\n\
         [world.legend]\n\"#\" = [\"obstacle\"]\n\".\" = []\n\"1\" = [\"r1\"]\n\"2\" = [\"r2\"]\n\"3\" = [\"r1\", \"r3\"]\n\
         \">\" = {{ labels = [], enter = [\"east\"] }}\n\"<\" = {{ labels = [\"r2\"], enter = [\"west\"] }}\n\
         \"^\" = {{ labels = [], enter = [\"north\"] }}\n\"v\" = {{ labels = [], enter = [\"south\"] }}\n"
    )
}

fn explicit(rng: &mut Choices<'_>) -> String {
    let n = 2 + rng.below(5);
    let actions = ["go", "back", "jump"];
    let na = 1 + rng.below(3);
    let states: Vec<String> = (0..n).map(|i| format!("\"s{i}\"")).collect();
    let mut transitions = Vec::new();
    for s in 0..n {
        for a in &actions[..na] {
            if rng.below(3) != 0 {
                transitions.push(format!(
                    "{{ from = \"s{s}\", action = \"{a}\", to = \"s{}\" }}",
                    rng.below(n)
                ));
            }
        }
    }
    let mut labels = String::new();
    for s in 0..n {
        let mine: Vec<String> = ["obstacle", "r1", "r2", "r3"]
            .iter()
            .filter(|_| rng.below(4) == 0)
            .filter(|p| s != 0 || **p != "obstacle")
            .map(|p| format!("\"{p}\""))
            .collect();
        if !mine.is_empty() {
            labels.push_str(&format!("s{s} = [{}]\n", mine.join(", ")));
        }
    }
    let acts: Vec<String> = actions[..na].iter().map(|a| format!("\"{a}\"")).collect();
    format!(
        "[world]\nkind = \"explicit\"\nstates = [{}]\nactions = [{}]\ninitial = \"s0\"\npropositions = [\"obstacle\", \"r1\", \"r2\", \"r3\"]\n\
         transitions = [{}]\n[world.labels]\n{labels}",
        states.join(", "),
        acts.join(", "),
        transitions.join(", ")
    )
}

/// A Boolean formula over agent propositions.
fn agent_formula(rng: &mut Choices<'_>) -> String {
    let lit = |rng: &mut Choices<'_>| {
        let p = ROOMS[rng.below(ROOMS.len())];
        if rng.below(4) == 0 {
            format!("!{p}")
        } else {
            p.to_string()
        }
    };
    match rng.below(5) {
        0 => format!("({} | {})", lit(rng), lit(rng)),
        1 => format!("({} & {})", lit(rng), lit(rng)),
        _ => lit(rng),
    }
}

/// A Boolean formula over any propositions.
fn any_formula(rng: &mut Choices<'_>, env: &[String]) -> String {
    if env.is_empty() || rng.below(3) == 0 {
        return agent_formula(rng);
    }
    let e = &env[rng.below(env.len())];
    match rng.below(4) {
        0 => format!("!{e}"),
        1 => format!("({e} & {})", agent_formula(rng)),
        _ => e.clone(),
    }
}

fn task_conjunct(rng: &mut Choices<'_>, env: &[String]) -> String {
    let p = agent_formula(rng);
    let q = any_formula(rng, env);
    match rng.below(10) {
        0 => format!("G {p}"),
        1 | 2 => format!("F {p}"),
        3 | 4 => format!("GF {p}"),
        5 => format!("FG {p}"),
        6 => format!("G({q} -> F {p})"),
        7 => format!("G({q} -> X {p})"),
        8 => format!("G({q} -> {p})"),
        _ => format!("G({q} -> {})", pick(rng, &["GF r1", "FG r2", "G r3"])),
    }
}

fn assumption(rng: &mut Choices<'_>, e: &str) -> Option<String> {
    let b = agent_formula(rng);
    match rng.below(7) {
        0 => Some(format!("GF !{e}")),
        1 => Some(format!("GF {e}")),
        2 => Some(format!("FG !{e}")),
        3 => Some(format!("G({b} -> X !{e})")),
        4 => Some(format!("FG({b} -> X !{e})")),
        _ => None,
    }
}
