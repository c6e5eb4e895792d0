/// Behavior tree synthesized by bt-synth from `tests/specs/explicit.toml`.
///
/// World: an explicit transition system of 3 states starting in `home`; actions `stay`, `forward`, `back`. Agent propositions: `home`, `goal`. Environment propositions: `busy`.
///
/// # Task
///
/// `F goal & GF home & G(busy -> X !goal)`
///
/// # Guarantee
///
/// On every run in which the environment keeps all the assumptions below, starting in `State::INITIAL` with `Tree::new()`, ticking the tree once per step and moving by `tau(state, action)`:
///
/// - `F goal`: `goal` holds at some step.
/// - `GF home`: `home` holds infinitely often.
/// - `G(busy -> X !goal)`: whenever `busy` holds, `!goal` holds at the next step.
///
/// # Assumptions
///
/// Declared in the spec:
///
/// - `GF !busy`
///
/// Derived by synthesis: none (the declared ones suffice).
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
pub mod explicit {
    /// The status a tick returns, and the spec's conjuncts as data (the runtime's
    /// types, shared by every generated module).
    pub use ::bt_synth_runtime::{Conjunct, ConjunctKind, Origin, Status};
    /// The task, its conjuncts as the spec writes them.
    pub const TASK: &str = "F goal & GF home & G(busy -> X !goal)";
    /// Every conjunct as data: the task's ([`Origin::Task`]), then the
    /// assumptions as in [`ASSUMPTIONS`] (declared, then derived), each with its
    /// form in the fragment and its line in the spec.
    pub const CONJUNCTS: &[Conjunct] = &[
        Conjunct {
            text: "F goal",
            kind: ConjunctKind::Reach,
            origin: Origin::Task,
            line: Some(3),
        },
        Conjunct {
            text: "GF home",
            kind: ConjunctKind::Recurrence,
            origin: Origin::Task,
            line: Some(3),
        },
        Conjunct {
            text: "G(busy -> X !goal)",
            kind: ConjunctKind::NextResponse,
            origin: Origin::Task,
            line: Some(3),
        },
        Conjunct {
            text: "GF !busy",
            kind: ConjunctKind::Recurrent,
            origin: Origin::Declared,
            line: Some(5),
        },
    ];
    /// Every environment assumption the guarantee rests on: the declared ones
    /// ([`DECLARED_ASSUMPTIONS`]), then those synthesis derived
    /// ([`DERIVED_ASSUMPTIONS`]).
    pub const ASSUMPTIONS: &[&str] = &["GF !busy"];
    /// The assumptions the spec declares.
    pub const DECLARED_ASSUMPTIONS: &[&str] = &["GF !busy"];
    /// The assumptions synthesis derived: what the environment must also do.
    pub const DERIVED_ASSUMPTIONS: &[&str] = &[];
    /// A state of the world: one of [`State::COUNT`], numbered densely from 0.
    ///
    /// A newtype over the smallest integer that holds every index, so it is only ever a valid state: make one with [`State::INITIAL`], [`State::from_index`], [`StateName::state`] or [`tau`]. It displays as its name ([`State::name`]).
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
    pub struct State(u8);
    impl State {
        /// The number of states.
        pub const COUNT: usize = 3;
        /// The start state, `home`.
        pub const INITIAL: State = State(0);
        /// State number `index`, if `index < State::COUNT`.
        pub const fn from_index(index: usize) -> Option<State> {
            if index < Self::COUNT { Some(State(index as u8)) } else { None }
        }
        /// The state's number, below [`State::COUNT`].
        pub const fn index(self) -> usize {
            self.0 as usize
        }
        /// The state's labels, in [`Label::ALL`]'s order.
        pub fn labels(self) -> impl Iterator<Item = Label> {
            Label::ALL.into_iter().filter(move |&label| self.has(label))
        }
        /// The state's name, which displays as the spec writes it.
        pub const fn name(self) -> StateName {
            StateName::ALL[self.index()]
        }
        /// Whether the state is labelled `label`.
        #[inline]
        pub const fn has(self, label: Label) -> bool {
            table_entry(LABELS, self.index(), 1) >> label.index() & 1 != 0
        }
        /// Whether the state is labelled `home`.
        #[inline]
        pub const fn is_home(self) -> bool {
            self.has(Label::Home)
        }
        /// Whether the state is labelled `goal`.
        #[inline]
        pub const fn is_goal(self) -> bool {
            self.has(Label::Goal)
        }
    }
    impl core::fmt::Display for State {
        /// The state's name: `(row, col)` on a grid, the spec's name otherwise.
        fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
            core::fmt::Display::fmt(&self.name(), f)
        }
    }
    /// The states by name, as the spec lists them; displayed as the spec writes them.
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
    pub enum StateName {
        /// `home` (state 0).
        Home,
        /// `hall` (state 1).
        Hall,
        /// `lab` (state 2).
        Lab,
    }
    impl StateName {
        /// Every state name, in state order.
        pub const ALL: [StateName; 3] = [
            StateName::Home,
            StateName::Hall,
            StateName::Lab,
        ];
        /// The state.
        pub const fn state(self) -> State {
            State(self as u8)
        }
        /// The name as the spec writes it.
        pub const fn as_str(self) -> &'static str {
            ["home", "hall", "lab"][self as usize]
        }
    }
    impl core::fmt::Display for StateName {
        fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
            f.write_str(self.as_str())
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
        /// `home` (bit 0 of the state's labels).
        Home,
        /// `goal` (bit 1 of the state's labels).
        Goal,
    }
    impl Label {
        /// The number of labels.
        pub const COUNT: usize = 2;
        /// Every label, in the spec's order.
        pub const ALL: [Label; 2] = [Label::Home, Label::Goal];
        /// The label's number, below [`Label::COUNT`].
        pub const fn index(self) -> usize {
            self as usize
        }
        /// The proposition's name as the spec writes it.
        pub const fn name(self) -> &'static str {
            ["home", "goal"][self as usize]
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
        /// `forward`.
        Forward = 1,
        /// `back`.
        Back = 2,
    }
    impl Action {
        /// The number of actions, `stay` included.
        pub const COUNT: usize = 3;
        /// Every action, in index order.
        pub const ALL: [Action; 3] = [Action::Stay, Action::Forward, Action::Back];
        /// Action number `index`, if `index < Action::COUNT`.
        pub const fn from_index(index: usize) -> Option<Action> {
            match index {
                0 => Some(Action::Stay),
                1 => Some(Action::Forward),
                2 => Some(Action::Back),
                _ => None,
            }
        }
        /// The action's number, below [`Action::COUNT`].
        pub const fn index(self) -> usize {
            self as usize
        }
        /// The action's name as the spec writes it.
        pub const fn name(self) -> &'static str {
            ["stay", "forward", "back"][self as usize]
        }
    }
    /// The world's transition function: where `action` leads from `state`.
    ///
    /// An action that `state` has no transition for leaves the agent where it is (the tree never chooses one).
    #[inline]
    pub fn tau(state: State, action: Action) -> State {
        State(table_entry(NEXT, state.index() * 3 + action.index(), 1) as u8)
    }
    /// What the agent observes of the environment at a tick: one `bool` per environment proposition.
    ///
    /// Bit `i` of [`Env::bits`] is the `i`-th, in the spec's order: `busy`.
    #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug, Default)]
    pub struct Env {
        /// `busy`: bit 0 of [`Env::bits`].
        pub busy: bool,
    }
    impl Env {
        /// The number of environment propositions.
        pub const BITS: u32 = 1;
        /// The environment propositions' names as the spec writes them, in bit order:
        /// `NAMES[i]` is bit `i` of [`Env::bits`].
        pub const NAMES: [&'static str; 1] = ["busy"];
        /// The number of valuations: `Env::from_bits(b)` for `b` in `0..COUNT` are all
        /// of them.
        pub const COUNT: usize = 2;
        /// The valuation whose proposition `i` is bit `i` of `bits` (higher bits are
        /// ignored).
        pub const fn from_bits(bits: u8) -> Env {
            Env { busy: bits & 1 != 0 }
        }
        /// The valuation as bits: proposition `i` is bit `i`.
        pub const fn bits(self) -> u8 {
            self.busy as u8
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
    /// │  └─ ? monitor F goal
    /// │     ├─ → met
    /// │     │  ├─ (goal)
    /// │     │  └─ [set goal*]
    /// │     └─ (true)
    /// ├─ → BT2: reach
    /// │  └─ ? BT2: F goal
    /// │     ├─ (goal*)
    /// │     └─ [Move to goal: 2 guarded actions by value]
    /// ├─ →* BT4: steady cycle
    /// │  └─ ? BT4: GF home
    /// │     ├─ (home)
    /// │     └─ [Move to home: 1 guarded actions by value]
    /// └─ [BT6: Hold safe: 1 guarded actions by value]
    /// ```
    #[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
    pub struct Tree {
        /// Memory of `→* BT4: steady cycle` (node 22): the child to start at on its next tick, 0 to start over.
        mem_bt4_steady_cycle: u8,
        /// The memory flag `goal*`: `F goal` has been met.
        goal_star: bool,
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
                goal_star: false,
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
                self.sequence_27_root(state, env, action, obs),
                27,
                obs,
            );
            (status, chosen)
        }
        /// `→ met` (node 2). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(goal)`, `[set goal*]`.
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
            let child = O::ticked(Status::from_bool(state.is_goal()), 0, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(set_flag(&mut self.goal_star, true), 1, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? monitor F goal` (node 4). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ met`, `(true)`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn fallback_4_monitor_f_goal<O: Observer>(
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
        /// Children: `? monitor F goal`.
        fn sequence_5_monitors<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                self.fallback_4_monitor_f_goal(state, env, action, obs),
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
        /// Children: `(guard 0 of Move to goal)`, `[step 0 of Move to goal]`.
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
                        MOVE_TO_GOAL[table_entry(MOVE_TO_GOAL_ROW, state.index(), 1)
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
                    MOVE_TO_GOAL[table_entry(MOVE_TO_GOAL_ROW, state.index(), 1)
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
        /// Children: `(guard 1 of Move to goal)`, `[step 1 of Move to goal]`.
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
                        MOVE_TO_GOAL[table_entry(MOVE_TO_GOAL_ROW, state.index(), 1)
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
                    MOVE_TO_GOAL[table_entry(MOVE_TO_GOAL_ROW, state.index(), 1)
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
        /// `? Move to goal` (node 13). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`, `→ guarded action`.
        fn fallback_13_move_to_goal<O: Observer>(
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
        /// `? BT2: F goal` (node 14). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `(goal*)`, `? Move to goal`.
        fn fallback_14_bt2_f_goal<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(Status::from_bool(self.goal_star), 6, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_13_move_to_goal(state, env, action, obs),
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
        /// Children: `? BT2: F goal`.
        fn sequence_15_bt2_reach<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let child = O::ticked(
                self.fallback_14_bt2_f_goal(state, env, action, obs),
                14,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ guarded action` (node 19). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Move to home)`, `[step 0 of Move to home]`.
        fn sequence_19_guarded_action<O: Observer>(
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
                        MOVE_TO_HOME[table_entry(MOVE_TO_HOME_ROW, state.index(), 1)
                            as usize][0],
                        state,
                        env,
                    ),
                ),
                17,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                step(
                    MOVE_TO_HOME[table_entry(MOVE_TO_HOME_ROW, state.index(), 1)
                        as usize][0],
                    action,
                ),
                18,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? Move to home` (node 20). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`.
        fn fallback_20_move_to_home<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_19_guarded_action(state, env, action, obs),
                19,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT4: GF home` (node 21). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `(home)`, `? Move to home`.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op
        )]
        fn fallback_21_bt4_gf_home<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(Status::from_bool(state.is_home()), 16, obs);
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_20_move_to_home(state, env, action, obs),
                20,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→* BT4: steady cycle` (node 22). A sequence with memory: like a sequence, but it starts at the child that was running when it last returned, kept in its slot (0 after it returns `Success` or `Failure`).
        ///
        /// Children: `? BT4: GF home`.
        fn sequence_22_bt4_steady_cycle<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Sequence;
            let from = start_index(u16::from(self.mem_bt4_steady_cycle), 1);
            if from == 0 {
                let child = O::ticked(
                    self.fallback_21_bt4_gf_home(state, env, action, obs),
                    21,
                    obs,
                );
                if let Some(status) = NODE.step(child) {
                    self.mem_bt4_steady_cycle = resume_index(0, status) as u8;
                    return status;
                }
            }
            self.mem_bt4_steady_cycle = 0;
            NODE.exhausted()
        }
        /// `→ guarded action` (node 25). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `(guard 0 of Hold safe)`, `[step 0 of Hold safe]`.
        fn sequence_25_guarded_action<O: Observer>(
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
                23,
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
                24,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `? BT6: Hold safe` (node 26). A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.
        ///
        /// Children: `→ guarded action`.
        fn fallback_26_bt6_hold_safe<O: Observer>(
            &mut self,
            state: State,
            env: &Env,
            action: &mut Action,
            obs: &mut O,
        ) -> Status {
            const NODE: Control = Control::Fallback;
            let child = O::ticked(
                self.sequence_25_guarded_action(state, env, action, obs),
                25,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            NODE.exhausted()
        }
        /// `→ root` (node 27). A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.
        ///
        /// Children: `→ monitors`, `→ BT2: reach`, `→* BT4: steady cycle`, `? BT6: Hold safe`.
        fn sequence_27_root<O: Observer>(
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
                self.sequence_22_bt4_steady_cycle(state, env, action, obs),
                22,
                obs,
            );
            if let Some(status) = NODE.step(child) {
                return status;
            }
            let child = O::ticked(
                self.fallback_26_bt6_hold_safe(state, env, action, obs),
                26,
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
        str; 28] = ["(goal)", "[set goal*]", "→ met", "(true)", "? monitor F goal",
        "→ monitors", "(goal*)", "(guard 0 of Move to goal)",
        "[step 0 of Move to goal]", "→ guarded action", "(guard 1 of Move to goal)",
        "[step 1 of Move to goal]", "→ guarded action", "? Move to goal",
        "? BT2: F goal", "→ BT2: reach", "(home)", "(guard 0 of Move to home)",
        "[step 0 of Move to home]", "→ guarded action", "? Move to home",
        "? BT4: GF home", "→* BT4: steady cycle", "(guard 0 of Hold safe)",
        "[step 0 of Hold safe]", "→ guarded action", "? BT6: Hold safe", "→ root"];
        #[doc =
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
    /// The labels of each state (1-byte `u8`s), bit `i` for agent proposition `i`: bit 0 `home`, bit 1 `goal`.
    static LABELS: &[u8; 3] = b"\x01\0\x02";
    /// The state action `a` leads to from state `s` (itself where the action is not available): entry `s * 3 + a`, 1-byte integers.
    static NEXT: &[u8; 9] = b"\0\x01\0\x01\x02\0\x02\x02\x01";
    /// `Move to goal`: the distinct rows of the move, each its 2 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 2 bits and the guard's number above them.
    static MOVE_TO_GOAL: [[u8; 2]; 3] = [[2, 0], [6, 9], [0, 0]];
    /// `Move to goal`: per state, the index of its row of [`MOVE_TO_GOAL`] (1-byte integers).
    static MOVE_TO_GOAL_ROW: &[u8; 3] = b"\0\x01\x02";
    /// `Move to home`: the distinct rows of the move, each its 1 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 2 bits and the guard's number above them.
    static MOVE_TO_HOME: [[u8; 1]; 2] = [[1], [3]];
    /// `Move to home`: per state, the index of its row of [`MOVE_TO_HOME`] (1-byte integers).
    static MOVE_TO_HOME_ROW: &[u8; 3] = b"\0\x01\x01";
    /// `Hold safe`: the distinct rows of the move, each its 1 guarded actions in the order the move tries them (best value first). An entry is 0 when the slot is empty, else the action's index plus one in the low 2 bits and the guard's number above them.
    static HOLD_SAFE: [[u8; 1]; 2] = [[1], [3]];
    /// `Hold safe`: per state, the index of its row of [`HOLD_SAFE`] (1-byte integers).
    static HOLD_SAFE_ROW: &[u8; 3] = b"\0\x01\x01";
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
        match Action::from_index(((entry & 3) as usize).wrapping_sub(1)) {
            Some(chosen) => {
                *action = chosen;
                Status::Running
            }
            None => Status::Failure,
        }
    }
    /// A move's guard leaf: whether the slot is filled and its guard holds now. Guards: 0: `true`, 1: `!busy`, 2: `busy`.
    #[inline]
    #[allow(
        clippy::nonminimal_bool,
        clippy::overly_complex_bool_expr,
        clippy::eq_op,
        clippy::match_like_matches_macro
    )]
    fn guard(entry: u8, _state: State, env: &Env) -> bool {
        if entry & 3 == 0 {
            return false;
        }
        match entry >> 2 {
            0 => true,
            1 => !env.busy,
            2 => env.busy,
            _ => false,
        }
    }
}
