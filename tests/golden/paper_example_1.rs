/// Behavior tree synthesized by bt-synth from `examples/specs/paper-example-1.toml`.
///
/// World: a 15 x 26 grid of 390 states starting in `(7,1)`; actions `stay`, `north`, `south`, `east`, `west`. Agent propositions: `obstacle`, `A`, `B`, `C`, `D`, `E`, `F`, `G`, `H`. Environment propositions: `alarm`.
///
/// # Task
///
/// `G !obstacle & F A & F B & GF C & GF E & GF F & G(alarm -> !B) & G(alarm -> !C)`
///
/// # Guarantee
///
/// On every run in which the environment keeps all the assumptions below, starting in `State::INITIAL` with `Tree::new()`, ticking the tree once per step and moving by `tau(state, action)`:
///
/// - `G !obstacle`: `!obstacle` holds at every step.
/// - `F A`: `A` holds at some step.
/// - `F B`: `B` holds at some step.
/// - `GF C`: `C` holds infinitely often.
/// - `GF E`: `E` holds infinitely often.
/// - `GF F`: `F` holds infinitely often.
/// - `G(alarm -> !B)`: at every step where `alarm` holds, `!B` holds.
/// - `G(alarm -> !C)`: at every step where `alarm` holds, `!C` holds.
///
/// # Assumptions
///
/// Declared in the spec: none.
///
/// Derived by synthesis (needed beyond the declared ones):
///
/// - `G(!alarm & !B -> X(B -> !alarm))`: `G(alarm -> !B)` is a race the agent cannot win alone: it enters `B` only while `alarm` does not hold, and the environment must not raise `alarm` before the agent can leave
/// - `G(!alarm & !C -> X(C -> !alarm))`: `G(alarm -> !C)` is a race the agent cannot win alone: it enters `C` only while `alarm` does not hold, and the environment must not raise `alarm` before the agent can leave
/// - `GF !alarm`: the agent may have to wait for it before it can move on toward a goal
///
/// All of them, declared first, are `ASSUMPTIONS`.
///
/// # Use
///
/// ```text
/// let mut tree = Tree::new();
/// let mut state = State::INITIAL;
/// loop {
///     let env = Env::from_bits(sensors());
///     let (_status, action) = tree.tick(state, &env);
///     state = tau(state, action); // or: perform `action`, observe the new state
/// }
/// ```
#[allow(dead_code)]
pub mod paper_example_1 {
    /// The status a tick returns, and the spec's conjuncts as data (the runtime's
    /// types, shared by every generated module).
    pub use ::bt_synth_runtime::{Conjunct, ConjunctKind, Origin, Status};
    /// The task, its conjuncts as the spec writes them.
    pub const TASK: &str = "G !obstacle & F A & F B & GF C & GF E & GF F & G(alarm -> !B) & G(alarm -> !C)";
    /// Every conjunct as data: the task's ([`Origin::Task`]), then the
    /// assumptions as in [`ASSUMPTIONS`] (declared, then derived), each with its
    /// form in the fragment and its line in the spec.
    pub const CONJUNCTS: &[Conjunct] = &[
        Conjunct {
            text: "G !obstacle",
            kind: ConjunctKind::Safety,
            origin: Origin::Task,
            line: Some(9),
        },
        Conjunct {
            text: "F A",
            kind: ConjunctKind::Reach,
            origin: Origin::Task,
            line: Some(9),
        },
        Conjunct {
            text: "F B",
            kind: ConjunctKind::Reach,
            origin: Origin::Task,
            line: Some(9),
        },
        Conjunct {
            text: "GF C",
            kind: ConjunctKind::Recurrence,
            origin: Origin::Task,
            line: Some(9),
        },
        Conjunct {
            text: "GF E",
            kind: ConjunctKind::Recurrence,
            origin: Origin::Task,
            line: Some(9),
        },
        Conjunct {
            text: "GF F",
            kind: ConjunctKind::Recurrence,
            origin: Origin::Task,
            line: Some(9),
        },
        Conjunct {
            text: "G(alarm -> !B)",
            kind: ConjunctKind::ConditionalSafety,
            origin: Origin::Task,
            line: Some(9),
        },
        Conjunct {
            text: "G(alarm -> !C)",
            kind: ConjunctKind::ConditionalSafety,
            origin: Origin::Task,
            line: Some(9),
        },
        Conjunct {
            text: "G(!alarm & !B -> X(B -> !alarm))",
            kind: ConjunctKind::Transition,
            origin: Origin::Derived,
            line: None,
        },
        Conjunct {
            text: "G(!alarm & !C -> X(C -> !alarm))",
            kind: ConjunctKind::Transition,
            origin: Origin::Derived,
            line: None,
        },
        Conjunct {
            text: "GF !alarm",
            kind: ConjunctKind::Recurrent,
            origin: Origin::Derived,
            line: None,
        },
    ];
    /// Every environment assumption the guarantee rests on: the declared ones
    /// ([`DECLARED_ASSUMPTIONS`]), then those synthesis derived
    /// ([`DERIVED_ASSUMPTIONS`]).
    pub const ASSUMPTIONS: &[&str] = &[
        "G(!alarm & !B -> X(B -> !alarm))",
        "G(!alarm & !C -> X(C -> !alarm))",
        "GF !alarm",
    ];
    /// The assumptions the spec declares.
    pub const DECLARED_ASSUMPTIONS: &[&str] = &[];
    /// The assumptions synthesis derived: what the environment must also do.
    pub const DERIVED_ASSUMPTIONS: &[&str] = &[
        "G(!alarm & !B -> X(B -> !alarm))",
        "G(!alarm & !C -> X(C -> !alarm))",
        "GF !alarm",
    ];
    /// A state of the world: one of [`State::COUNT`], numbered densely from 0.
    ///
    /// A newtype over the smallest integer that holds every index, so it is only ever a valid state: make one with [`State::INITIAL`], [`State::from_index`], [`State::at`] or [`tau`]. It displays as its name ([`State::name`]).
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
    pub struct State(u16);
    impl State {
        /// The number of states.
        pub const COUNT: usize = 390;
        /// The start state, `(7,1)`.
        pub const INITIAL: State = State(183);
        /// State number `index`, if `index < State::COUNT`.
        pub const fn from_index(index: usize) -> Option<State> {
            if index < Self::COUNT { Some(State(index as u16)) } else { None }
        }
        /// The state's number, below [`State::COUNT`].
        pub const fn index(self) -> usize {
            self.0 as usize
        }
        /// The state's labels, in [`Label::ALL`]'s order.
        pub fn labels(self) -> impl Iterator<Item = Label> {
            Label::ALL.into_iter().filter(move |&label| self.has(label))
        }
        /// Rows of the grid (row 0 is the top row).
        pub const ROWS: usize = 15;
        /// Columns of the grid.
        pub const COLS: usize = 26;
        /// The cell in row `row`, column `col`, if on the map (state
        /// `row * COLS + col`).
        pub const fn at(row: usize, col: usize) -> Option<State> {
            if row < Self::ROWS && col < Self::COLS {
                State::from_index(row * Self::COLS + col)
            } else {
                None
            }
        }
        /// The row of the cell (0 is the top row).
        pub const fn row(self) -> usize {
            self.index() / Self::COLS
        }
        /// The column of the cell.
        pub const fn col(self) -> usize {
            self.index() % Self::COLS
        }
        /// The state's name: its cell, which displays as `(row, col)`.
        pub const fn name(self) -> StateName {
            StateName(self)
        }
        /// Whether the state is labelled `label`.
        #[inline]
        pub const fn has(self, label: Label) -> bool {
            table_entry(LABELS, self.index(), 2) >> label.index() & 1 != 0
        }
        /// Whether the state is labelled `obstacle`.
        #[inline]
        pub const fn is_obstacle(self) -> bool {
            self.has(Label::Obstacle)
        }
        /// Whether the state is labelled `A`.
        #[inline]
        pub const fn is_a(self) -> bool {
            self.has(Label::A)
        }
        /// Whether the state is labelled `B`.
        #[inline]
        pub const fn is_b(self) -> bool {
            self.has(Label::B)
        }
        /// Whether the state is labelled `C`.
        #[inline]
        pub const fn is_c(self) -> bool {
            self.has(Label::C)
        }
        /// Whether the state is labelled `D`.
        #[inline]
        pub const fn is_d(self) -> bool {
            self.has(Label::D)
        }
        /// Whether the state is labelled `E`.
        #[inline]
        pub const fn is_e(self) -> bool {
            self.has(Label::E)
        }
        /// Whether the state is labelled `F`.
        #[inline]
        pub const fn is_f(self) -> bool {
            self.has(Label::F)
        }
        /// Whether the state is labelled `G`.
        #[inline]
        pub const fn is_g(self) -> bool {
            self.has(Label::G)
        }
        /// Whether the state is labelled `H`.
        #[inline]
        pub const fn is_h(self) -> bool {
            self.has(Label::H)
        }
    }
    impl core::fmt::Display for State {
        /// The state's name: `(row, col)` on a grid, the spec's name otherwise.
        fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
            core::fmt::Display::fmt(&self.name(), f)
        }
    }
    /// A cell's name: its row and column (the spec's `[row, col]`), displayed as
    /// `(row, col)`.
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
    pub struct StateName(State);
    impl StateName {
        /// The state.
        pub const fn state(self) -> State {
            self.0
        }
        /// The row (0 is the top row).
        pub const fn row(self) -> usize {
            self.0.row()
        }
        /// The column.
        pub const fn col(self) -> usize {
            self.0.col()
        }
    }
    impl core::fmt::Display for StateName {
        fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
            ::bt_synth_runtime::fmt_cell(self.row(), self.col(), f)
        }
    }
    impl From<StateName> for State {
        fn from(name: StateName) -> State {
            name.state()
        }
    }
    /// A label of the world's states: one of the spec's agent propositions, in the
    /// spec's order. [`State::has`] and [`State::labels`] query a state's.
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
    pub enum Label {
        /// `obstacle` (bit 0 of the state's labels).
        Obstacle,
        /// `A` (bit 1 of the state's labels).
        A,
        /// `B` (bit 2 of the state's labels).
        B,
        /// `C` (bit 3 of the state's labels).
        C,
        /// `D` (bit 4 of the state's labels).
        D,
        /// `E` (bit 5 of the state's labels).
        E,
        /// `F` (bit 6 of the state's labels).
        F,
        /// `G` (bit 7 of the state's labels).
        G,
        /// `H` (bit 8 of the state's labels).
        H,
    }
    impl Label {
        /// The number of labels.
        pub const COUNT: usize = 9;
        /// Every label, in the spec's order.
        pub const ALL: [Label; 9] = [
            Label::Obstacle,
            Label::A,
            Label::B,
            Label::C,
            Label::D,
            Label::E,
            Label::F,
            Label::G,
            Label::H,
        ];
        /// The label's number, below [`Label::COUNT`].
        pub const fn index(self) -> usize {
            self as usize
        }
        /// The proposition's name as the spec writes it.
        pub const fn name(self) -> &'static str {
            ["obstacle", "A", "B", "C", "D", "E", "F", "G", "H"][self as usize]
        }
    }
    impl core::fmt::Display for Label {
        fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
            f.write_str(self.name())
        }
    }
    /// An action of the world. `tau` says where each leads.
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug, Default)]
    #[repr(u8)]
    pub enum Action {
        /// `stay`: the null action, available in every state (the default).
        #[default]
        Stay = 0,
        /// `north`.
        North = 1,
        /// `south`.
        South = 2,
        /// `east`.
        East = 3,
        /// `west`.
        West = 4,
    }
    impl Action {
        /// The number of actions, `stay` included.
        pub const COUNT: usize = 5;
        /// Every action, in index order.
        pub const ALL: [Action; 5] = [
            Action::Stay,
            Action::North,
            Action::South,
            Action::East,
            Action::West,
        ];
        /// Action number `index`, if `index < Action::COUNT`.
        pub const fn from_index(index: usize) -> Option<Action> {
            match index {
                0 => Some(Action::Stay),
                1 => Some(Action::North),
                2 => Some(Action::South),
                3 => Some(Action::East),
                4 => Some(Action::West),
                _ => None,
            }
        }
        /// The action's number, below [`Action::COUNT`].
        pub const fn index(self) -> usize {
            self as usize
        }
        /// The action's name as the spec writes it.
        pub const fn name(self) -> &'static str {
            ["stay", "north", "south", "east", "west"][self as usize]
        }
    }
    /// The world's transition function: where `action` leads from `state`.
    ///
    /// A move off the map or into a cell that may not be entered that way leaves the agent where it is.
    #[inline]
    pub fn tau(state: State, action: Action) -> State {
        const STEP: [isize; 5] = [0, -26, 26, 1, -1];
        let (i, a) = (state.index(), action.index());
        if MOVES[i] >> a & 1 == 0 {
            return state;
        }
        State(i.wrapping_add_signed(STEP[a]) as u16)
    }
    /// What the agent observes of the environment at a tick: one `bool` per environment proposition.
    ///
    /// Bit `i` of [`Env::bits`] is the `i`-th, in the spec's order: `alarm`.
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug, Default)]
    pub struct Env {
        /// `alarm`: bit 0 of [`Env::bits`].
        pub alarm: bool,
    }
    impl Env {
        /// The number of environment propositions.
        pub const BITS: u32 = 1;
        /// The environment propositions' names as the spec writes them, in bit order:
        /// `NAMES[i]` is bit `i` of [`Env::bits`].
        pub const NAMES: [&'static str; 1] = ["alarm"];
        /// The number of valuations: `Env::from_bits(b)` for `b` in `0..COUNT` are all
        /// of them.
        pub const COUNT: usize = 2;
        /// The valuation whose proposition `i` is bit `i` of `bits` (higher bits are
        /// ignored).
        pub const fn from_bits(bits: u8) -> Env {
            Env { alarm: bits & 1 != 0 }
        }
        /// The valuation as bits: proposition `i` is bit `i`.
        pub const fn bits(self) -> u8 {
            self.alarm as u8
        }
    }
    use ::bt_synth_runtime::{resume_index, start_index, Control};
    /// The synthesized behavior tree and its memory (memory nodes' positions and the auxiliary flags, private: their layout follows synthesis, not the spec).
    ///
    /// Tick it once per step with the current state and environment; apply the action it returns with [`tau`]. `Tree::new()` is the initial memory, [`Tree::reset`] returns to it. It is `Copy`, `Eq` and `Hash`, so its memory can be snapshot, compared and explored. With the runtime's `trace` feature, `Tree::tick_traced` also reports which node returned what.
    ///
    /// ```text
    /// → root
    /// ├─ → monitors
    /// │  ├─ ? monitor F A
    /// │  │  ├─ → met
    /// │  │  │  ├─ (A)
    /// │  │  │  └─ [set A*]
    /// │  │  └─ (true)
    /// │  └─ ? monitor F B
    /// │     ├─ → met
    /// │     │  ├─ (B)
    /// │     │  └─ [set B*]
    /// │     └─ (true)
    /// ├─ → BT2: reach
    /// │  ├─ ? BT2: F A
    /// │  │  ├─ (A*)
    /// │  │  └─ [Move to A: 1 guarded actions by value]
    /// │  └─ ? BT2: F B
    /// │     ├─ (B*)
    /// │     └─ [Move to B: 2 guarded actions by value]
    /// ├─ →* BT4: steady cycle
    /// │  ├─ ? BT4: GF C
    /// │  │  ├─ (C)
    /// │  │  └─ [Move to C: 2 guarded actions by value]
    /// │  ├─ ? BT4: GF E
    /// │  │  ├─ (E)
    /// │  │  └─ [Move to E: 1 guarded actions by value]
    /// │  └─ ? BT4: GF F
    /// │     ├─ (F)
    /// │     └─ [Move to F: 1 guarded actions by value]
    /// └─ [BT6: Hold safe: 2 guarded actions by value]
    /// ```
    #[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
    pub struct Tree {
        /// Memory of `→* BT4: steady cycle` (node 48): the child to start at on its next tick, 0 to start over.
        mem_bt4_steady_cycle: u8,
        /// The memory flag `A*`: `F A` has been met.
        a_star: bool,
        /// The memory flag `B*`: `F B` has been met.
        b_star: bool,
    }
    impl Default for Tree {
        fn default() -> Tree {
            Tree::new()
        }
    }
    impl Tree {
        /// The initial memory: every memory node at its first child, every flag clear.
        pub const fn new() -> Tree {
            Tree {
                mem_bt4_steady_cycle: 0,
                a_star: false,
                b_star: false,
            }
        }
        /// Forgets what the tree remembers (which goals it has met, where its memory
        /// nodes were): back to [`Tree::new`], as at the start of a run.
        pub fn reset(&mut self) {
            *self = Tree::new();
        }
        /// Ticks the tree once in `state` with the environment `env`: the root's status
        /// and the action chosen (`Action::Stay` when no action ran). The next state
        /// is `tau(state, action)`.
        pub fn tick(&mut self, state: State, env: &Env) -> (Status, Action) {
            self.tick_with(state, env, &mut ())
        }
        /// [`Tree::tick`], reporting each node to `obs`.
        fn tick_with<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            obs: &mut O,
        ) -> (Status, Action) {
            let mut chosen = Action::Stay;
            let action = &mut chosen;
            let status = O::ticked(
                self.sequence_56_root(state, env, action, obs),
                56,
                obs,
            );
            (status, chosen)
        }
        /// `→ met` (node 2). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(A)`, `[set A*]`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn sequence_2_met<O: Observer>(
            &mut self,
            state: State,
            _env: &Env,
            _action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(Status::from_bool(state.is_a()), 0, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(set_flag(&mut self.a_star, true), 1, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? monitor F A` (node 4). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ met`, `(true)`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn fallback_4_monitor_f_a<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(self.sequence_2_met(state, env, action, obs), 2, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(Status::from_bool(true), 3, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ met` (node 7). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(B)`, `[set B*]`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn sequence_7_met<O: Observer>(
            &mut self,
            state: State,
            _env: &Env,
            _action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(Status::from_bool(state.is_b()), 5, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(set_flag(&mut self.b_star, true), 6, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? monitor F B` (node 9). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ met`, `(true)`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn fallback_9_monitor_f_b<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(self.sequence_7_met(state, env, action, obs), 7, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(Status::from_bool(true), 8, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ monitors` (node 10). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `? monitor F A`, `? monitor F B`.
        fn sequence_10_monitors<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                self.fallback_4_monitor_f_a(state, env, action, obs),
                4,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_9_monitor_f_b(state, env, action, obs),
                9,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 14). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Move to A)`, `[step 0 of Move to A]`.
        fn sequence_14_guarded_action<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                Status::from_bool(
                    guard(
                        MOVE_TO_A[table_entry(MOVE_TO_A_ROW, state.index(), 1)
                            as usize][0],
                        state,
                        env,
                    ),
                ),
                12,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_A[table_entry(MOVE_TO_A_ROW, state.index(), 1) as usize][0],
                    action,
                ),
                13,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? Move to A` (node 15). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`.
        fn fallback_15_move_to_a<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_14_guarded_action(state, env, action, obs),
                14,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT2: F A` (node 16). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `(A*)`, `? Move to A`.
        fn fallback_16_bt2_f_a<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(Status::from_bool(self.a_star), 11, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_15_move_to_a(state, env, action, obs),
                15,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 20). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Move to B)`, `[step 0 of Move to B]`.
        fn sequence_20_guarded_action<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                Status::from_bool(
                    guard(
                        MOVE_TO_B[table_entry(MOVE_TO_B_ROW, state.index(), 1)
                            as usize][0],
                        state,
                        env,
                    ),
                ),
                18,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_B[table_entry(MOVE_TO_B_ROW, state.index(), 1) as usize][0],
                    action,
                ),
                19,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 23). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 1 of Move to B)`, `[step 1 of Move to B]`.
        fn sequence_23_guarded_action<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                Status::from_bool(
                    guard(
                        MOVE_TO_B[table_entry(MOVE_TO_B_ROW, state.index(), 1)
                            as usize][1],
                        state,
                        env,
                    ),
                ),
                21,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_B[table_entry(MOVE_TO_B_ROW, state.index(), 1) as usize][1],
                    action,
                ),
                22,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? Move to B` (node 24). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`, `→ guarded action`.
        fn fallback_24_move_to_b<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_20_guarded_action(state, env, action, obs),
                20,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.sequence_23_guarded_action(state, env, action, obs),
                23,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT2: F B` (node 25). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `(B*)`, `? Move to B`.
        fn fallback_25_bt2_f_b<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(Status::from_bool(self.b_star), 17, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_24_move_to_b(state, env, action, obs),
                24,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ BT2: reach` (node 26). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `? BT2: F A`, `? BT2: F B`.
        fn sequence_26_bt2_reach<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                self.fallback_16_bt2_f_a(state, env, action, obs),
                16,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_25_bt2_f_b(state, env, action, obs),
                25,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 30). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Move to C)`, `[step 0 of Move to C]`.
        fn sequence_30_guarded_action<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                Status::from_bool(
                    guard(
                        MOVE_TO_C[table_entry(MOVE_TO_C_ROW, state.index(), 1)
                            as usize][0],
                        state,
                        env,
                    ),
                ),
                28,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_C[table_entry(MOVE_TO_C_ROW, state.index(), 1) as usize][0],
                    action,
                ),
                29,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 33). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 1 of Move to C)`, `[step 1 of Move to C]`.
        fn sequence_33_guarded_action<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                Status::from_bool(
                    guard(
                        MOVE_TO_C[table_entry(MOVE_TO_C_ROW, state.index(), 1)
                            as usize][1],
                        state,
                        env,
                    ),
                ),
                31,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_C[table_entry(MOVE_TO_C_ROW, state.index(), 1) as usize][1],
                    action,
                ),
                32,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? Move to C` (node 34). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`, `→ guarded action`.
        fn fallback_34_move_to_c<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_30_guarded_action(state, env, action, obs),
                30,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.sequence_33_guarded_action(state, env, action, obs),
                33,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT4: GF C` (node 35). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `(C)`, `? Move to C`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn fallback_35_bt4_gf_c<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(Status::from_bool(state.is_c()), 27, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_34_move_to_c(state, env, action, obs),
                34,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 39). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Move to E)`, `[step 0 of Move to E]`.
        fn sequence_39_guarded_action<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                Status::from_bool(
                    guard(
                        MOVE_TO_E[table_entry(MOVE_TO_E_ROW, state.index(), 1)
                            as usize][0],
                        state,
                        env,
                    ),
                ),
                37,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_E[table_entry(MOVE_TO_E_ROW, state.index(), 1) as usize][0],
                    action,
                ),
                38,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? Move to E` (node 40). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`.
        fn fallback_40_move_to_e<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_39_guarded_action(state, env, action, obs),
                39,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT4: GF E` (node 41). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `(E)`, `? Move to E`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn fallback_41_bt4_gf_e<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(Status::from_bool(state.is_e()), 36, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_40_move_to_e(state, env, action, obs),
                40,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 45). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Move to F)`, `[step 0 of Move to F]`.
        fn sequence_45_guarded_action<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                Status::from_bool(
                    guard(
                        MOVE_TO_F[table_entry(MOVE_TO_F_ROW, state.index(), 1)
                            as usize][0],
                        state,
                        env,
                    ),
                ),
                43,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_F[table_entry(MOVE_TO_F_ROW, state.index(), 1) as usize][0],
                    action,
                ),
                44,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? Move to F` (node 46). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`.
        fn fallback_46_move_to_f<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_45_guarded_action(state, env, action, obs),
                45,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT4: GF F` (node 47). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `(F)`, `? Move to F`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn fallback_47_bt4_gf_f<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(Status::from_bool(state.is_f()), 42, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_46_move_to_f(state, env, action, obs),
                46,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→* BT4: steady cycle` (node 48). A sequence with memory: like a sequence, but it starts at the child that was running when it last returned, kept in its slot (0 after it returns `Success` or `Failure`).
        ///
        /// Children: `? BT4: GF C`, `? BT4: GF E`, `? BT4: GF F`.
        fn sequence_48_bt4_steady_cycle<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let from = start_index(u16::from(self.mem_bt4_steady_cycle), 3);
            if from == 0 {
                let child = O::ticked(
                    self.fallback_35_bt4_gf_c(state, env, action, obs),
                    35,
                    obs,
                );
                if let Some(status) = NODE.step(child) {
                    self.mem_bt4_steady_cycle = resume_index(0, status) as u8;
                    return status;
                }
            }
            if from <= 1 {
                let child = O::ticked(
                    self.fallback_41_bt4_gf_e(state, env, action, obs),
                    41,
                    obs,
                );
                if let Some(status) = NODE.step(child) {
                    self.mem_bt4_steady_cycle = resume_index(1, status) as u8;
                    return status;
                }
            }
            if from <= 2 {
                let child = O::ticked(
                    self.fallback_47_bt4_gf_f(state, env, action, obs),
                    47,
                    obs,
                );
                if let Some(status) = NODE.step(child) {
                    self.mem_bt4_steady_cycle = resume_index(2, status) as u8;
                    return status;
                }
            }
            self.mem_bt4_steady_cycle = 0;
            NODE.exhausted()
        }
        /// `→ guarded action` (node 51). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Hold safe)`, `[step 0 of Hold safe]`.
        fn sequence_51_guarded_action<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                Status::from_bool(
                    guard(
                        HOLD_SAFE[table_entry(HOLD_SAFE_ROW, state.index(), 1)
                            as usize][0],
                        state,
                        env,
                    ),
                ),
                49,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    HOLD_SAFE[table_entry(HOLD_SAFE_ROW, state.index(), 1) as usize][0],
                    action,
                ),
                50,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 54). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 1 of Hold safe)`, `[step 1 of Hold safe]`.
        fn sequence_54_guarded_action<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                Status::from_bool(
                    guard(
                        HOLD_SAFE[table_entry(HOLD_SAFE_ROW, state.index(), 1)
                            as usize][1],
                        state,
                        env,
                    ),
                ),
                52,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    HOLD_SAFE[table_entry(HOLD_SAFE_ROW, state.index(), 1) as usize][1],
                    action,
                ),
                53,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT6: Hold safe` (node 55). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`, `→ guarded action`.
        fn fallback_55_bt6_hold_safe<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_51_guarded_action(state, env, action, obs),
                51,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.sequence_54_guarded_action(state, env, action, obs),
                54,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ root` (node 56). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `→ monitors`, `→ BT2: reach`, `→* BT4: steady cycle`, `? BT6: Hold safe`.
        fn sequence_56_root<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                self.sequence_10_monitors(state, env, action, obs),
                10,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.sequence_26_bt2_reach(state, env, action, obs),
                26,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.sequence_48_bt4_steady_cycle(state, env, action, obs),
                48,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_55_bt6_hold_safe(state, env, action, obs),
                55,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
    }
    /// Where a tick reports each node's status: nowhere (`()`, for [`Tree::tick`]),
    /// or to a trace (`Tree::tick_traced`).
    trait Observer {
        /// Node `node` returned `status`; returns `status`.
        fn ticked(status: Status, node: u16, obs: &mut Self) -> Status;
    }
    impl Observer for () {
        #[inline(always)]
        fn ticked(status: Status, _node: u16, _obs: &mut ()) -> Status {
            status
        }
    }
    ::bt_synth_runtime::__if_trace! {
        impl Observer for & mut dyn ::bt_synth_runtime::Trace { #[inline] fn
        ticked(status : Status, node : u16, obs : & mut Self) -> Status { obs.node(node,
        status); status } } impl Tree { #[doc =
        r" Each node's description, indexed by the node numbers a trace reports"] #[doc =
        r" (`→` sequence, `?` fallback, `*` with memory, `(...)` a condition,"] #[doc =
        r" `[...]` an action). For reading traces: the numbering and the texts"] #[doc =
        r" follow synthesis and may change with it."] pub const NODE_NAMES : [& 'static
        str; 57] = ["(A)", "[set A*]", "→ met", "(true)", "? monitor F A", "(B)",
        "[set B*]", "→ met", "(true)", "? monitor F B", "→ monitors", "(A*)",
        "(guard 0 of Move to A)", "[step 0 of Move to A]", "→ guarded action",
        "? Move to A", "? BT2: F A", "(B*)", "(guard 0 of Move to B)",
        "[step 0 of Move to B]", "→ guarded action", "(guard 1 of Move to B)",
        "[step 1 of Move to B]", "→ guarded action", "? Move to B", "? BT2: F B",
        "→ BT2: reach", "(C)", "(guard 0 of Move to C)", "[step 0 of Move to C]",
        "→ guarded action", "(guard 1 of Move to C)", "[step 1 of Move to C]",
        "→ guarded action", "? Move to C", "? BT4: GF C", "(E)",
        "(guard 0 of Move to E)", "[step 0 of Move to E]", "→ guarded action",
        "? Move to E", "? BT4: GF E", "(F)", "(guard 0 of Move to F)",
        "[step 0 of Move to F]", "→ guarded action", "? Move to F", "? BT4: GF F",
        "→* BT4: steady cycle", "(guard 0 of Hold safe)", "[step 0 of Hold safe]",
        "→ guarded action", "(guard 1 of Hold safe)", "[step 1 of Hold safe]",
        "→ guarded action", "? BT6: Hold safe", "→ root"]; #[doc =
        r" [`Tree::tick`], reporting to `trace` each node that returns, children"] #[doc
        = r" before parents (the root last), by its number in"] #[doc =
        r" [`Tree::NODE_NAMES`]."] pub fn tick_traced(& mut self, state : State, env : &
        Env, mut trace : & mut dyn ::bt_synth_runtime::Trace,) -> (Status, Action) { self
        .tick_with(state, env, & mut trace) } }
    }
    /// A flag-setting leaf: set `flag` to `value`; always succeeds.
    #[inline]
    fn set_flag(flag: &mut bool, value: bool) -> Status {
        *flag = value;
        Status::Success
    }
    /// The labels of each state (2-byte `u16`s), bit `i` for agent proposition `i`: bit 0 `obstacle`, bit 1 `A`, bit 2 `B`, bit 3 `C`, bit 4 `D`, bit 5 `E`, bit 6 `F`, bit 7 `G`, bit 8 `H`.
    static LABELS: &[u8; 780] = b"\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x02\0\x02\0\x02\0\x02\0\x02\0\x01\0\x04\0\x04\0\x04\0\x04\0\x04\0\x01\0\x08\0\x08\0\x08\0\x08\0\x08\0\x01\0\x10\0\x10\0\x10\0\x10\0\x10\0\x10\0\x01\0\x01\0\x02\0\x02\0\x02\0\x02\0\x02\0\x01\0\x04\0\x04\0\x04\0\x04\0\x04\0\x01\0\x08\0\x08\0\x08\0\x08\0\x08\0\x01\0\x10\0\x10\0\x10\0\x10\0\x10\0\x10\0\x01\0\x01\0\x02\0\x02\0\x02\0\x02\0\x02\0\x01\0\x04\0\x04\0\x04\0\x04\0\x04\0\x01\0\x08\0\x08\0\x08\0\x08\0\x08\0\x01\0\x10\0\x10\0\x10\0\x10\0\x10\0\x10\0\x01\0\x01\0\x02\0\x02\0\x02\0\x02\0\x02\0\x01\0\x04\0\x04\0\x04\0\x04\0\x04\0\x01\0\x08\0\x08\0\x08\0\x08\0\x08\0\x01\0\x10\0\x10\0\x10\0\x10\0\x10\0\x10\0\x01\0\x01\0\x01\0\x01\0\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\x01\0\x01\0\x01\0\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\0\0\x01\0\x01\0\x01\0\x01\0\x01\0 \0 \0 \0 \0 \0\x01\0@\0@\0@\0@\0@\0\x01\0\x80\0\x80\0\x80\0\x80\0\x80\0\x01\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\x01\0\x01\0 \0 \0 \0 \0 \0\x01\0@\0@\0@\0@\0@\0\x01\0\x80\0\x80\0\x80\0\x80\0\x80\0\x01\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\x01\0\x01\0 \0 \0 \0 \0 \0\x01\0@\0@\0@\0@\0@\0\x01\0\x80\0\x80\0\x80\0\x80\0\x80\0\x01\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\x01\0\x01\0 \0 \0 \0 \0 \0\x01\0@\0@\0@\0@\0@\0\x01\0\x80\0\x80\0\x80\0\x80\0\x80\0\x01\0\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0\x01\0";
    /// Per state, bit `a` set when action `a` moves the agent to the neighbouring
    /// cell (clear: the move is blocked and leaves it where it is).
    static MOVES: &[u8; 390] = b"\x0C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x14\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\n\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x12";
    /// `Move to A`: the distinct rows of the move, each its 1 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 3 bits and the guard's number above them.
    static MOVE_TO_A: [[u8; 1]; 3] = [[0], [2], [4]];
    /// `Move to A`: per state, the index of its row of [`MOVE_TO_A`] (1-byte integers).
    static MOVE_TO_A_ROW: &[u8; 390] = b"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\x02\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0";
    /// `Move to B`: the distinct rows of the move, each its 2 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 3 bits and the guard's number above them.
    static MOVE_TO_B: [[u8; 2]; 5] = [[0, 0], [3, 0], [10, 17], [4, 0], [2, 0]];
    /// `Move to B`: per state, the index of its row of [`MOVE_TO_B`] (1-byte integers).
    static MOVE_TO_B_ROW: &[u8; 390] = b"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x03\x03\x03\x03\x03\x03\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0";
    /// `Move to C`: the distinct rows of the move, each its 2 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 3 bits and the guard's number above them.
    static MOVE_TO_C: [[u8; 2]; 5] = [[0, 0], [3, 0], [10, 17], [4, 0], [2, 0]];
    /// `Move to C`: per state, the index of its row of [`MOVE_TO_C`] (1-byte integers).
    static MOVE_TO_C_ROW: &[u8; 390] = b"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\x03\x03\x03\x03\x03\x03\x03\x03\x03\x03\x03\x03\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\x04\x04\x04\x04\x04\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\x04\x04\x04\x04\x04\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\0\0\0\0\0\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\0\0\0\0\0\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0";
    /// `Move to E`: the distinct rows of the move, each its 1 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 3 bits and the guard's number above them.
    static MOVE_TO_E: [[u8; 1]; 5] = [[0], [3], [5], [2], [1]];
    /// `Move to E`: per state, the index of its row of [`MOVE_TO_E`] (1-byte integers).
    static MOVE_TO_E_ROW: &[u8; 390] = b"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\x02\x02\x02\x02\x02\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\x02\x02\x02\x02\x02\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x03\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\0\0\0\0\0\x03\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0";
    /// `Move to F`: the distinct rows of the move, each its 1 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 3 bits and the guard's number above them.
    static MOVE_TO_F: [[u8; 1]; 6] = [[0], [3], [4], [5], [2], [1]];
    /// `Move to F`: per state, the index of its row of [`MOVE_TO_F`] (1-byte integers).
    static MOVE_TO_F_ROW: &[u8; 390] = b"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\x02\x02\x02\x02\x02\x01\x03\x03\x03\x03\x03\x03\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\x02\x02\x02\x02\x02\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\x02\x02\x02\x02\x02\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\0\0\0\0\0\x05\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0";
    /// `Hold safe`: the distinct rows of the move, each its 2 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 3 bits and the guard's number above them.
    static HOLD_SAFE: [[u8; 2]; 5] = [[0, 0], [3, 0], [10, 17], [4, 0], [2, 0]];
    /// `Hold safe`: per state, the index of its row of [`HOLD_SAFE`] (1-byte integers).
    static HOLD_SAFE_ROW: &[u8; 390] = b"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\x03\x03\x03\x03\x03\x03\x03\x03\x03\x03\x03\x03\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\x04\x04\x04\x04\x04\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\x04\x04\x04\x04\x04\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\0\0\0\0\0\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x04\0\0\0\0\0\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0";
    /// Entry `i` of a table of `width`-byte little-endian integers.
    #[inline]
    const fn table_entry(table: &[u8], i: usize, width: usize) -> u64 {
        let mut value = 0;
        let mut k = 0;
        while k < width {
            value |= (table[i * width + k] as u64) << (8 * k);
            k += 1;
        }
        value
    }
    /// A move's step leaf: choose the slot's action and return `Running`, or return
    /// `Failure` for an empty slot.
    #[inline]
    fn step(entry: u8, action: &mut Action) -> Status {
        match Action::from_index(((entry & 7) as usize).wrapping_sub(1)) {
            Some(chosen) => {
                *action = chosen;
                Status::Running
            }
            None => Status::Failure,
        }
    }
    /// A move's guard leaf: whether the slot is filled and its guard holds now. Guards: 0: `true`, 1: `!alarm`, 2: `alarm`.
    #[inline]
    #[allow(
        clippy::nonminimal_bool,
        clippy::overly_complex_bool_expr,
        clippy::eq_op,
        clippy::match_like_matches_macro
    )]
    fn guard(entry: u8, _state: State, env: &Env) -> bool {
        if entry & 7 == 0 {
            return false;
        }
        match entry >> 3 {
            0 => true,
            1 => !env.alarm,
            2 => env.alarm,
            _ => false,
        }
    }
}
