//! Random small grid specs for the differential test, from a fixed seed so every build
//! generates the same ones. Used by `build.rs`, which keeps those that synthesize.

/// SplitMix64: small, fast, and good enough to vary maps and tasks.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n`.
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    /// True with probability `percent` / 100.
    pub fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }
}

/// Task conjuncts to draw from; `{e}` is an environment proposition.
const PARTS: [&str; 10] = [
    "F A",
    "F B",
    "GF A",
    "GF B",
    "GF C",
    "FG (A | C)",
    "G(alarm -> !B)",
    "G(door -> X !C)",
    "G(alarm -> F A)",
    "G(door -> GF C)",
];

/// One random spec as TOML text: a walled grid of 3 to 6 rows and 3 to 7 columns with
/// obstacles, one-way cells and labelled cells, and a task of 1 to 4 random parts.
pub fn random_spec(rng: &mut Rng) -> String {
    let rows = 3 + rng.below(4);
    let cols = 3 + rng.below(5);
    let mut cells = vec![vec!['.'; cols + 2]; rows + 2];
    for (r, row) in cells.iter_mut().enumerate() {
        for (c, cell) in row.iter_mut().enumerate() {
            if r == 0 || c == 0 || r == rows + 1 || c == cols + 1 {
                *cell = '#';
                continue;
            }
            let roll = rng.below(100);
            *cell = match roll {
                0..=14 => '#',
                15..=19 => 'A',
                20..=24 => 'B',
                25..=29 => 'C',
                30..=32 => '^',
                33..=35 => '>',
                _ => '.',
            };
        }
    }
    let (sr, sc) = (1 + rng.below(rows), 1 + rng.below(cols));
    cells[sr][sc] = 'S';
    let map: Vec<String> = cells.iter().map(|r| r.iter().collect()).collect();

    let mut task = vec!["G !obstacle".to_string()];
    for _ in 0..1 + rng.below(4) {
        let part = PARTS[rng.below(PARTS.len())].to_string();
        if !task.contains(&part) {
            task.push(part);
        }
    }
    let text = task.join(" & ");
    let env: Vec<&str> = ["alarm", "door"]
        .into_iter()
        .filter(|e| text.contains(e) || rng.chance(20))
        .collect();
    let assumptions = if text.contains("alarm") && rng.chance(50) {
        "assumptions = \"GF !alarm\"\n"
    } else {
        ""
    };
    format!(
        "task = \"{text}\"\nenvironment = [{}]\n{assumptions}\n[world]\nkind = \"grid\"\nstart = \"S\"\n\
         propositions = [\"A\", \"B\", \"C\"]\nmap = \"\"\"\n{}\n\"\"\"\n\n[world.legend]\n\
         \"#\" = [\"obstacle\"]\n\".\" = []\n\"A\" = [\"A\"]\n\"B\" = [\"B\"]\n\"C\" = [\"C\"]\n\
         \"^\" = {{ labels = [], enter = [\"north\"] }}\n\">\" = {{ labels = [], enter = [\"east\"] }}\n",
        env.iter()
            .map(|e| format!("\"{e}\""))
            .collect::<Vec<_>>()
            .join(", "),
        map.join("\n")
    )
}
