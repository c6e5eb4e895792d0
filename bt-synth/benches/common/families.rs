//! The formula benchmark's instances: three families of specs whose
//! cost grows with the formula (reach goals, environment propositions) rather than with
//! the world. `benches/formula.rs` times them and dumps them (`BT_FORMULA_DUMP`) for
//! `bench/slugs.py`, so both tools read exactly these texts.

/// One benchmark instance: a whole spec file's text and the name it is known by.
pub struct Instance {
    /// `reach`, `env` or `warehouse`.
    pub family: &'static str,
    /// The size as the family counts it: `k`, `m`, or `pickups x humans`.
    pub size: String,
    /// `strict`, or `derive` for the default mode (the spec then has no `mode` line).
    pub mode: &'static str,
    /// The spec (TOML).
    pub text: String,
}

impl Instance {
    /// `family-size-mode`: the criterion id and the dumped file's stem.
    pub fn name(&self) -> String {
        format!("{}-{}-{}", self.family, self.size, self.mode)
    }
}

/// Reach goals `k`, up to 32.
pub const REACH_GOALS: [usize; 6] = [4, 8, 12, 16, 24, 32];
/// Environment propositions `m`, up to 32.
pub const ENV_PROPS: [usize; 8] = [2, 4, 6, 8, 12, 16, 24, 32];
/// Warehouse sizes, pickups x humans, up to 16 x 12 (6 x 3 shows the growth between
/// 4 x 2 and 8 x 4).
pub const WAREHOUSE: [(usize, usize); 6] = [(2, 1), (4, 2), (6, 3), (8, 4), (12, 8), (16, 12)];

/// Every instance, family by family, sizes ascending: the order the bench runs them in.
pub fn all() -> Vec<Instance> {
    let mut out = Vec::new();
    for k in REACH_GOALS {
        out.push(Instance {
            family: "reach",
            size: k.to_string(),
            mode: "derive",
            text: reach_spec(k),
        });
    }
    // Derive mode after strict: the declared `GF !ej` already suffice, so derive mode
    // answers as strict does and the difference is what its extra work costs.
    for mode in ["strict", "derive"] {
        for m in ENV_PROPS {
            out.push(Instance {
                family: "env",
                size: m.to_string(),
                mode,
                text: env_spec(m, mode == "strict"),
            });
        }
    }
    // Nothing is declared, so strict mode has no solution (a human may step into an
    // aisle holding a pickup at any time); it is there for the verdict slugs can check.
    // Derive mode is the instance that answers the task; strict mode checks the verdict.
    for mode in ["derive", "strict"] {
        for (pickups, humans) in WAREHOUSE {
            out.push(Instance {
                family: "warehouse",
                size: format!("{pickups}x{humans}"),
                mode,
                text: warehouse_spec(pickups, humans, mode == "strict"),
            });
        }
    }
    out
}

/// Map characters for labelled cells. `S` (the start), `#` and `.` are not among them,
/// nor `C` and `D`, which the warehouse uses for its charger and dock.
const CELL_CHARS: &str = "abcdefghijklmnopqrstuvwxyzABEFGHIJKLMNOPQRTUVWXYZ0123456789";

fn cell_char(i: usize) -> char {
    CELL_CHARS
        .chars()
        .nth(i)
        .expect("more labelled cells than map characters")
}

/// An 8-row corridor: walls on rows 0 and 7 and at both ends, rows 1 to 6 free, and one
/// one-cell room `R{i}` cut into a wall every other column (`R0` top, `R1` bottom, ...),
/// so that visiting every room means crossing the corridor each time. The start is on
/// row 4 at the west end.
fn corridor(rooms: usize) -> String {
    let width = 2 * rooms + 1;
    let mut map = String::new();
    for r in 0..8 {
        for c in 0..width {
            let room = (c % 2 == 1).then_some(c / 2).filter(|i| *i < rooms);
            let ch = match (r, room) {
                (0, Some(i)) if i % 2 == 0 => cell_char(i),
                (7, Some(i)) if i % 2 == 1 => cell_char(i),
                (0 | 7, _) => '#',
                _ if c == 0 || c == width - 1 => '#',
                (4, _) if c == 1 => 'S',
                _ => '.',
            };
            map.push(ch);
        }
        map.push('\n');
    }
    let mut legend = String::from("\"#\" = [\"obstacle\"]\n\".\" = []\n");
    for i in 0..rooms {
        legend.push_str(&format!("\"{}\" = [\"R{i}\"]\n", cell_char(i)));
    }
    format!("[world]\nkind = \"grid\"\nstart = \"S\"\nmap = \"\"\"\n{map}\"\"\"\n[world.legend]\n{legend}")
}

/// `G !obstacle & F R0 & ... & F R{k-1}`: one monitor bit per goal, no environment.
pub fn reach_spec(k: usize) -> String {
    let goals: Vec<String> = (0..k).map(|i| format!("F R{i}")).collect();
    format!(
        "# formula bench: {k} reach goals\ntask = \"G !obstacle & {}\"\n{}",
        goals.join(" & "),
        corridor(k)
    )
}

/// `m` rooms, `F Rj & G(ej -> X !Rj)` for each, with `GF !ej` declared: the agent waits
/// next to a room until `ej` is low, so each `ej` is one more environment proposition
/// the game must track (and one more reach goal).
pub fn env_spec(m: usize, strict: bool) -> String {
    let task: Vec<String> = (0..m)
        .map(|j| format!("F R{j} & G(e{j} -> X !R{j})"))
        .collect();
    let env: Vec<String> = (0..m).map(|j| format!("\"e{j}\"")).collect();
    let assumptions: Vec<String> = (0..m).map(|j| format!("\"GF !e{j}\"")).collect();
    let mode = if strict { "mode = \"strict\"\n" } else { "" };
    format!(
        "# formula bench: {m} environment propositions\ntask = \"G !obstacle & {}\"\n\
         environment = [{}]\nassumptions = [{}]\n{mode}{}",
        task.join(" & "),
        env.join(", "),
        assumptions.join(", "),
        corridor(m)
    )
}

/// Warehouse side (walls included).
const SIDE: usize = 40;
/// Vertical aisles: the even columns 2, 4, ..., 38, between one-column shelves.
const AISLES: usize = 19;

/// A 40 x 40 warehouse: cross aisles on rows 1-2 (the dock) and 37-38 (the charger),
/// joined by 19 vertical aisles between shelves. Human `j` bars aisle `j`
/// (`G(human_j -> !aisle_j)`); pickup `i` lies in aisle `i`, so the first
/// `min(pickups, humans)` pickups are in barred aisles and the agent must enter them
/// while their human is away. Task: every pickup once, then dock and charger for ever.
pub fn warehouse_spec(pickups: usize, humans: usize, strict: bool) -> String {
    assert!(
        pickups <= 16 && humans <= AISLES,
        "warehouse size out of range"
    );
    let aisle_char = |a: usize| cell_char(a);
    // After the aisles' characters, one per pickup (it carries its aisle's label too).
    let pick_char = |i: usize| cell_char(AISLES + i);
    // Pickups spread along their aisles (rows 3 to 36), not all at one height.
    let pick_row = |i: usize| 3 + (10 + 7 * i) % 34;
    let mut map = String::with_capacity(SIDE * (SIDE + 1));
    for r in 0..SIDE {
        for c in 0..SIDE {
            let border = r == 0 || r == SIDE - 1 || c == 0 || c == SIDE - 1;
            let cross = matches!(r, 1 | 2 | 37 | 38);
            let aisle = (c % 2 == 0).then(|| c / 2 - 1);
            let ch = match ((r, c), aisle) {
                _ if border => '#',
                ((1, 1), _) => 'S',
                ((1, 20), _) => 'D',
                ((38, 19), _) => 'C',
                _ if cross => '.',
                (_, None) => '#',
                (_, Some(a)) if a < pickups && r == pick_row(a) => pick_char(a),
                (_, Some(a)) if a < humans => aisle_char(a),
                _ => '.',
            };
            map.push(ch);
        }
        map.push('\n');
    }
    let mut legend = String::from(
        "\"#\" = [\"obstacle\"]\n\".\" = []\n\"D\" = [\"dock\"]\n\"C\" = [\"charger\"]\n",
    );
    for a in 0..humans {
        legend.push_str(&format!("\"{}\" = [\"aisle_{a}\"]\n", aisle_char(a)));
    }
    for i in 0..pickups {
        let aisle = if i < humans {
            format!(", \"aisle_{i}\"")
        } else {
            String::new()
        };
        legend.push_str(&format!("\"{}\" = [\"pick_{i}\"{aisle}]\n", pick_char(i)));
    }
    let mut task = vec!["G !obstacle".to_string()];
    task.extend((0..pickups).map(|i| format!("F pick_{i}")));
    task.push("GF dock & GF charger".into());
    task.extend((0..humans).map(|j| format!("G(human_{j} -> !aisle_{j})")));
    let env: Vec<String> = (0..humans).map(|j| format!("\"human_{j}\"")).collect();
    let mode = if strict { "mode = \"strict\"\n" } else { "" };
    format!(
        "# formula bench: warehouse, pickups x humans = {pickups} x {humans}\n\
         task = \"{}\"\nenvironment = [{}]\n{mode}[world]\nkind = \"grid\"\nstart = \"S\"\n\
         map = \"\"\"\n{map}\"\"\"\n[world.legend]\n{legend}",
        task.join(" & "),
        env.join(", ")
    )
}
