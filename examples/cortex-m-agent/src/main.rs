//! A `no_std` agent on a Cortex-M3: the tree `synthesize!` makes from the paper's
//! Example 1, ticked in a simulated world (`tau`) against a deterministic environment,
//! printing its first 200 ticks through semihosting, then exiting.
//!
//! Run it with `cargo run --release` (QEMU's `lm3s6965evb`). `bt-tests` replays the same
//! run on the host through the interpreter and checks it against `expected-output.txt`,
//! which CI compares with what QEMU prints. With `--features trace` the first tick also
//! prints its trace (not part of the expected output).
#![no_std]
#![no_main]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

use core::panic::PanicInfo;

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};

bt_synth_runtime::synthesize!(mod mission from "../specs/paper-example-1.toml");

/// Ticks to run.
const TICKS: u32 = 200;

/// The environment: a linear congruential generator (Numerical Recipes constants)
/// raising the alarm about one tick in eight, kept to the derived assumptions: the alarm
/// does not rise while the agent is in B or C.
struct Environment {
    seed: u32,
    alarm: bool,
}

impl Environment {
    fn next(&mut self, state: mission::State) -> mission::Env {
        self.seed = self
            .seed
            .wrapping_mul(1_664_525)
            .wrapping_add(1_013_904_223);
        let wants = self.seed >> 29 == 0;
        let rise_forbidden = !self.alarm && (state.is_b() || state.is_c());
        self.alarm = wants && !rise_forbidden;
        mission::Env { alarm: self.alarm }
    }
}

#[entry]
fn main() -> ! {
    let mut tree = mission::Tree::new();
    let mut state = mission::State::INITIAL;
    let mut environment = Environment {
        seed: 1,
        alarm: false,
    };
    for t in 0..TICKS {
        let env = environment.next(state);
        let (status, action) = tick(&mut tree, state, &env, t);
        hprintln!(
            "t={} cell={} alarm={} status={:?} action={}",
            t,
            state,
            u8::from(env.alarm),
            status,
            action.name()
        );
        state = mission::tau(state, action);
    }
    debug::exit(debug::EXIT_SUCCESS);
    #[allow(clippy::empty_loop)]
    loop {}
}

/// One tick of the tree.
#[cfg(not(feature = "trace"))]
fn tick(
    tree: &mut mission::Tree,
    state: mission::State,
    env: &mission::Env,
    _t: u32,
) -> (mission::Status, mission::Action) {
    tree.tick(state, env)
}

/// One tick of the tree; with the `trace` feature, the first tick also prints which node
/// returned what (a fixed buffer: no allocation on the target).
#[cfg(feature = "trace")]
fn tick(
    tree: &mut mission::Tree,
    state: mission::State,
    env: &mission::Env,
    t: u32,
) -> (mission::Status, mission::Action) {
    if t != 0 {
        return tree.tick(state, env);
    }
    let mut trace = bt_synth_runtime::TraceBuffer::<64>::new();
    let result = tree.tick_traced(state, env, &mut trace);
    for event in trace.iter() {
        let name = mission::Tree::NODE_NAMES[usize::from(event.node)];
        hprintln!("trace node={} {:?} {}", event.node, event.status, name);
    }
    result
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    debug::exit(debug::EXIT_FAILURE);
    #[allow(clippy::empty_loop)]
    loop {}
}
