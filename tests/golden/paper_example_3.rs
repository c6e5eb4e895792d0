/// Behavior tree synthesized by bt-synth from `examples/specs/paper-example-3.toml`.
///
/// World: a 15 x 26 grid of 390 states starting in `(13,12)`; actions `stay`, `north`, `south`, `east`, `west`. Agent propositions: `obstacle`, `p3`, `trap1`, `trap2`, `sb1`, `sb2`. Environment propositions: `warning1`, `warning2`.
///
/// # Task
///
/// `G !obstacle & F p3 & G(warning1 -> X !trap1) & G(warning2 -> X !trap2)`
///
/// # Guarantee
///
/// On every run in which the environment keeps all the assumptions below, starting in `State::INITIAL` with `Tree::new()`, ticking the tree once per step and moving by `tau(state, action)`:
///
/// - `G !obstacle`: `!obstacle` holds at every step.
/// - `F p3`: `p3` holds at some step.
/// - `G(warning1 -> X !trap1)`: whenever `warning1` holds, `!trap1` holds at the next step.
/// - `G(warning2 -> X !trap2)`: whenever `warning2` holds, `!trap2` holds at the next step.
///
/// # Assumptions
///
/// Declared in the spec: none.
///
/// Derived by synthesis (needed beyond the declared ones):
///
/// - `GF !warning1`: the agent may have to wait for it before it can move on toward a goal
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
pub mod paper_example_3 {
    /// The status a tick returns, and the spec's conjuncts as data (the runtime's
    /// types, shared by every generated module).
    pub use ::bt_synth_runtime::{Conjunct, ConjunctKind, Origin, Status};
    /// The task, its conjuncts as the spec writes them.
    pub const TASK: &str = "G !obstacle & F p3 & G(warning1 -> X !trap1) & G(warning2 -> X !trap2)";
    /// Every conjunct as data: the task's ([`Origin::Task`]), then the
    /// assumptions as in [`ASSUMPTIONS`] (declared, then derived), each with its
    /// form in the fragment and its line in the spec.
    pub const CONJUNCTS: &[Conjunct] = &[
        Conjunct {
            text: "G !obstacle",
            kind: ConjunctKind::Safety,
            origin: Origin::Task,
            line: Some(11),
        },
        Conjunct {
            text: "F p3",
            kind: ConjunctKind::Reach,
            origin: Origin::Task,
            line: Some(11),
        },
        Conjunct {
            text: "G(warning1 -> X !trap1)",
            kind: ConjunctKind::NextResponse,
            origin: Origin::Task,
            line: Some(11),
        },
        Conjunct {
            text: "G(warning2 -> X !trap2)",
            kind: ConjunctKind::NextResponse,
            origin: Origin::Task,
            line: Some(11),
        },
        Conjunct {
            text: "GF !warning1",
            kind: ConjunctKind::Recurrent,
            origin: Origin::Derived,
            line: None,
        },
    ];
    /// Every environment assumption the guarantee rests on: the declared ones
    /// ([`DECLARED_ASSUMPTIONS`]), then those synthesis derived
    /// ([`DERIVED_ASSUMPTIONS`]).
    pub const ASSUMPTIONS: &[&str] = &["GF !warning1"];
    /// The assumptions the spec declares.
    pub const DECLARED_ASSUMPTIONS: &[&str] = &[];
    /// The assumptions synthesis derived: what the environment must also do.
    pub const DERIVED_ASSUMPTIONS: &[&str] = &["GF !warning1"];
    /// A state of the world: one of [`State::COUNT`], numbered densely from 0.
    ///
    /// A newtype over the smallest integer that holds every index, so it is only ever a valid state: make one with [`State::INITIAL`], [`State::from_index`], [`State::at`] or [`tau`]. It displays as its name ([`State::name`]).
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
    pub struct State(u16);
    impl State {
        /// The number of states.
        pub const COUNT: usize = 390;
        /// The start state, `(13,12)`.
        pub const INITIAL: State = State(350);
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
            table_entry(LABELS, self.index(), 1) >> label.index() & 1 != 0
        }
        /// Whether the state is labelled `obstacle`.
        #[inline]
        pub const fn is_obstacle(self) -> bool {
            self.has(Label::Obstacle)
        }
        /// Whether the state is labelled `p3`.
        #[inline]
        pub const fn is_p3(self) -> bool {
            self.has(Label::P3)
        }
        /// Whether the state is labelled `trap1`.
        #[inline]
        pub const fn is_trap1(self) -> bool {
            self.has(Label::Trap1)
        }
        /// Whether the state is labelled `trap2`.
        #[inline]
        pub const fn is_trap2(self) -> bool {
            self.has(Label::Trap2)
        }
        /// Whether the state is labelled `sb1`.
        #[inline]
        pub const fn is_sb1(self) -> bool {
            self.has(Label::Sb1)
        }
        /// Whether the state is labelled `sb2`.
        #[inline]
        pub const fn is_sb2(self) -> bool {
            self.has(Label::Sb2)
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
        /// `p3` (bit 1 of the state's labels).
        P3,
        /// `trap1` (bit 2 of the state's labels).
        Trap1,
        /// `trap2` (bit 3 of the state's labels).
        Trap2,
        /// `sb1` (bit 4 of the state's labels).
        Sb1,
        /// `sb2` (bit 5 of the state's labels).
        Sb2,
    }
    impl Label {
        /// The number of labels.
        pub const COUNT: usize = 6;
        /// Every label, in the spec's order.
        pub const ALL: [Label; 6] = [
            Label::Obstacle,
            Label::P3,
            Label::Trap1,
            Label::Trap2,
            Label::Sb1,
            Label::Sb2,
        ];
        /// The label's number, below [`Label::COUNT`].
        pub const fn index(self) -> usize {
            self as usize
        }
        /// The proposition's name as the spec writes it.
        pub const fn name(self) -> &'static str {
            ["obstacle", "p3", "trap1", "trap2", "sb1", "sb2"][self as usize]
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
    /// Bit `i` of [`Env::bits`] is the `i`-th, in the spec's order: `warning1`, `warning2`.
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug, Default)]
    pub struct Env {
        /// `warning1`: bit 0 of [`Env::bits`].
        pub warning1: bool,
        /// `warning2`: bit 1 of [`Env::bits`].
        pub warning2: bool,
    }
    impl Env {
        /// The number of environment propositions.
        pub const BITS: u32 = 2;
        /// The environment propositions' names as the spec writes them, in bit order:
        /// `NAMES[i]` is bit `i` of [`Env::bits`].
        pub const NAMES: [&'static str; 2] = ["warning1", "warning2"];
        /// The number of valuations: `Env::from_bits(b)` for `b` in `0..COUNT` are all
        /// of them.
        pub const COUNT: usize = 4;
        /// The valuation whose proposition `i` is bit `i` of `bits` (higher bits are
        /// ignored).
        pub const fn from_bits(bits: u8) -> Env {
            Env {
                warning1: bits & 1 != 0,
                warning2: bits & 2 != 0,
            }
        }
        /// The valuation as bits: proposition `i` is bit `i`.
        pub const fn bits(self) -> u8 {
            self.warning1 as u8 | (self.warning2 as u8) << 1
        }
    }
    use ::bt_synth_runtime::Control;
    /// The synthesized behavior tree and its memory (memory nodes' positions and the auxiliary flags, private: their layout follows synthesis, not the spec).
    ///
    /// Tick it once per step with the current state and environment; apply the action it returns with [`tau`]. `Tree::new()` is the initial memory, [`Tree::reset`] returns to it. It is `Copy`, `Eq` and `Hash`, so its memory can be snapshot, compared and explored. With the runtime's `trace` feature, `Tree::tick_traced` also reports which node returned what.
    ///
    /// ```text
    /// → root
    /// ├─ → monitors
    /// │  └─ ? monitor F p3
    /// │     ├─ → met
    /// │     │  ├─ (p3)
    /// │     │  └─ [set p3*]
    /// │     └─ (true)
    /// ├─ → BT2: reach
    /// │  └─ ? BT2: F p3
    /// │     ├─ (p3*)
    /// │     └─ [Move to p3: 2 guarded actions by value]
    /// └─ [BT6: Hold safe: 1 guarded actions by value]
    /// ```
    #[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
    pub struct Tree {
        /// The memory flag `p3*`: `F p3` has been met.
        p3_star: bool,
    }
    impl Default for Tree {
        fn default() -> Tree {
            Tree::new()
        }
    }
    impl Tree {
        /// The initial memory: every memory node at its first child, every flag clear.
        pub const fn new() -> Tree {
            Tree { p3_star: false }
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
                self.sequence_20_root(state, env, action, obs),
                20,
                obs,
            );
            (status, chosen)
        }
        /// `→ met` (node 2). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(p3)`, `[set p3*]`.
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
            let child = O::ticked(Status::from_bool(state.is_p3()), 0, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(set_flag(&mut self.p3_star, true), 1, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? monitor F p3` (node 4). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ met`, `(true)`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn fallback_4_monitor_f_p3<O: Observer>(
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
        /// `→ monitors` (node 5). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `? monitor F p3`.
        fn sequence_5_monitors<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                self.fallback_4_monitor_f_p3(state, env, action, obs),
                4,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 9). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Move to p3)`, `[step 0 of Move to p3]`.
        fn sequence_9_guarded_action<O: Observer>(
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
                        MOVE_TO_P3[table_entry(MOVE_TO_P3_ROW, state.index(), 1)
                            as usize][0],
                        state,
                        env,
                    ),
                ),
                7,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_P3[table_entry(MOVE_TO_P3_ROW, state.index(), 1)
                        as usize][0],
                    action,
                ),
                8,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 12). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 1 of Move to p3)`, `[step 1 of Move to p3]`.
        fn sequence_12_guarded_action<O: Observer>(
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
                        MOVE_TO_P3[table_entry(MOVE_TO_P3_ROW, state.index(), 1)
                            as usize][1],
                        state,
                        env,
                    ),
                ),
                10,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_P3[table_entry(MOVE_TO_P3_ROW, state.index(), 1)
                        as usize][1],
                    action,
                ),
                11,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? Move to p3` (node 13). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`, `→ guarded action`.
        fn fallback_13_move_to_p3<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_9_guarded_action(state, env, action, obs),
                9,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.sequence_12_guarded_action(state, env, action, obs),
                12,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT2: F p3` (node 14). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `(p3*)`, `? Move to p3`.
        fn fallback_14_bt2_f_p3<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(Status::from_bool(self.p3_star), 6, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_13_move_to_p3(state, env, action, obs),
                13,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ BT2: reach` (node 15). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `? BT2: F p3`.
        fn sequence_15_bt2_reach<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                self.fallback_14_bt2_f_p3(state, env, action, obs),
                14,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 18). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Hold safe)`, `[step 0 of Hold safe]`.
        fn sequence_18_guarded_action<O: Observer>(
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
                16,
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
                17,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT6: Hold safe` (node 19). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`.
        fn fallback_19_bt6_hold_safe<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_18_guarded_action(state, env, action, obs),
                18,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ root` (node 20). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `→ monitors`, `→ BT2: reach`, `? BT6: Hold safe`.
        fn sequence_20_root<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                self.sequence_5_monitors(state, env, action, obs),
                5,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.sequence_15_bt2_reach(state, env, action, obs),
                15,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_19_bt6_hold_safe(state, env, action, obs),
                19,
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
        str; 21] = ["(p3)", "[set p3*]", "→ met", "(true)", "? monitor F p3",
        "→ monitors", "(p3*)", "(guard 0 of Move to p3)", "[step 0 of Move to p3]",
        "→ guarded action", "(guard 1 of Move to p3)", "[step 1 of Move to p3]",
        "→ guarded action", "? Move to p3", "? BT2: F p3", "→ BT2: reach",
        "(guard 0 of Hold safe)", "[step 0 of Hold safe]", "→ guarded action",
        "? BT6: Hold safe", "→ root"]; #[doc =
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
    /// The labels of each state (1-byte `u8`s), bit `i` for agent proposition `i`: bit 0 `obstacle`, bit 1 `p3`, bit 2 `trap1`, bit 3 `trap2`, bit 4 `sb1`, bit 5 `sb2`.
    static LABELS: &[u8; 390] = b"\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\0\0\0\0\0\0\0\0\0\x02\x02\x02\x02\x02\x02\0\0\0\0\0\0\0\0\0\x01\x01\0\0\0\0\0\0\0\0\0\x02\x02\x02\x02\x02\x02\0\0\0\0\0\0\0\0\0\x01\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\x01\0\0\0\0\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\0\0\0\0\x01\x01\0\0\0\0\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\0\0\0\0\x01\x01\0\0\0\0\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\0\0\0\0\x01\x01\0\0\0\0\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\0\0\0\0\x01\x01\x01\x04\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x08\x01\x01\x01\0\x10\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0 \0\x01\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01\x01";
    /// Per state, bit `a` set when action `a` moves the agent to the neighbouring
    /// cell (clear: the move is blocked and leaves it where it is).
    static MOVES: &[u8; 390] = b"\x0C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x1C\x14\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\x0E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x1E\x16\n\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x1A\x12";
    /// `Move to p3`: the distinct rows of the move, each its 2 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 3 bits and the guard's number above them.
    static MOVE_TO_P3: [[u8; 2]; 5] = [[0, 0], [4, 0], [2, 0], [10, 17], [5, 0]];
    /// `Move to p3`: per state, the index of its row of [`MOVE_TO_P3`] (1-byte integers).
    static MOVE_TO_P3_ROW: &[u8; 390] = b"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\x01\x01\x01\x01\x01\x01\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x03\x04\x04\x04\x04\x04\x04\x04\x04\x04\x04\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x02\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0";
    /// `Hold safe`: the distinct rows of the move, each its 1 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 3 bits and the guard's number above them.
    static HOLD_SAFE: [[u8; 1]; 2] = [[0], [1]];
    /// `Hold safe`: per state, the index of its row of [`HOLD_SAFE`] (1-byte integers).
    static HOLD_SAFE_ROW: &[u8; 390] = b"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0";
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
    /// A move's guard leaf: whether the slot is filled and its guard holds now. Guards: 0: `true`, 1: `!warning1`, 2: `warning1`.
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
            1 => !env.warning1,
            2 => env.warning1,
            _ => false,
        }
    }
}
