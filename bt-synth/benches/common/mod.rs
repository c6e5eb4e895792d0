//! Generated gridworld specs for the benchmarks.

/// A `size` x `size` map of 9 x 9 rooms separated by walls, with a door in the middle
/// of each wall segment. Rooms are labelled `A`..`H` in turn, row by row; the start is
/// the free cell (1, 1) of the first room, which carries no label.
pub fn rooms_spec(size: usize, task: &str, environment: &[&str]) -> String {
    let blocks = size.div_ceil(10);
    let mut map = String::with_capacity(size * (size + 1));
    for r in 0..size {
        for c in 0..size {
            let wall_row = r % 10 == 0 || r == size - 1;
            let wall_col = c % 10 == 0 || c == size - 1;
            let door = (wall_row && c % 10 == 5 && r != 0 && r != size - 1)
                || (wall_col && r % 10 == 5 && c != 0 && c != size - 1);
            let ch = if (r, c) == (1, 1) {
                'S'
            } else if (wall_row || wall_col) && !door {
                '#'
            } else if door {
                '.'
            } else {
                b"ABCDEFGH"[(r / 10 * blocks + c / 10) % 8] as char
            };
            map.push(ch);
        }
        map.push('\n');
    }
    let env: Vec<String> = environment.iter().map(|e| format!("\"{e}\"")).collect();
    let mut legend = String::from("\"#\" = [\"obstacle\"]\n\".\" = []\n");
    for l in "ABCDEFGH".chars() {
        legend.push_str(&format!("\"{l}\" = [\"{l}\"]\n"));
    }
    format!(
        "task = \"{task}\"\nenvironment = [{}]\n[world]\nkind = \"grid\"\nstart = \"S\"\nmap = \"\"\"\n{map}\"\"\"\n\
         [world.legend]\n{legend}",
        env.join(", ")
    )
}
