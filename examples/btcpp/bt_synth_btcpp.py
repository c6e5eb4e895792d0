"""Run a tree that `bt-synth export --format btcpp` wrote in the real BehaviorTree.CPP v4
engine (the `behaviortreepy` bindings), closed loop in the spec's world.

As a library: `Agent(sidecar)` holds the world state and the environment, and
`register(factory, agent)` registers the four custom leaves against it (each leaf finds
its parameters in the sidecar by its `name`, so no ports are needed).

As a program:

    python bt_synth_btcpp.py run TREE.xml TREE.sidecar.json [TICKS [SEED]]

runs the tree closed loop against a random environment and prints one line per tick;

    python bt_synth_btcpp.py CASES.json OUT.json

is what the closed-loop test runs: CASES.json is a list of `{"name", "xml", "sidecar",
"envs"}` (`envs`: one environment bit set per tick, bit i = the sidecar's
`environment[i]`); OUT.json gets, per case name, one `[state, status, action]` per tick.
"""

import json
import random
import sys

import behaviortreepy as bt

STATUS = {
    bt.NodeStatus.SUCCESS: "success",
    bt.NodeStatus.FAILURE: "failure",
    bt.NodeStatus.RUNNING: "running",
}


class Agent:
    """The world of a sidecar, the current state and environment, the action chosen."""

    def __init__(self, sidecar):
        if sidecar.get("schema") != 1:
            raise ValueError("unsupported sidecar schema %r" % sidecar.get("schema"))
        self.sidecar = sidecar
        world = sidecar["world"]
        self.actions = world["actions"]
        self.action_index = {a: i for i, a in enumerate(self.actions)}
        self.next = world["next"]
        self.labels = [set(l) for l in world["labels"]]
        self.env_names = sidecar["environment"]
        self.state = world["initial"]
        self.env = set()
        self.chosen = None

    def set_env(self, bits):
        self.env = {n for i, n in enumerate(self.env_names) if bits >> i & 1}

    def holds(self, e):
        """Evaluates a sidecar formula in the current state and environment."""
        if isinstance(e, bool):
            return e
        (op, arg), = e.items()
        if op == "label":
            return arg in self.labels[self.state]
        if op == "env":
            return arg in self.env
        if op == "not":
            return not self.holds(arg)
        a, b = arg
        if op == "and":
            return self.holds(a) and self.holds(b)
        if op == "or":
            return self.holds(a) or self.holds(b)
        if op == "implies":
            return not self.holds(a) or self.holds(b)
        if op == "iff":
            return self.holds(a) == self.holds(b)
        raise ValueError("unknown operator %r" % op)

    def entry(self, params):
        """The move table entry of a MoveGuard/MoveStep leaf in the current state."""
        table = self.sidecar["moves"][params["move"]]["table"]
        return table[self.state][params["rank"]]

    def step(self):
        """Applies the chosen action (none: stay) and returns it."""
        action = self.chosen if self.chosen is not None else 0
        nxt = self.next[self.state][action]
        if nxt is not None:
            self.state = nxt
        self.chosen = None
        return action


def register(factory, agent):
    """Registers the custom leaves of the sidecar's tree against `agent`."""
    leaves = agent.sidecar["leaves"]
    guards = agent.sidecar["guards"]
    regions = [set(r["states"]) for r in agent.sidecar["regions"]]

    def result(ok):
        return bt.NodeStatus.SUCCESS if ok else bt.NodeStatus.FAILURE

    def holds(node):
        return result(agent.holds(leaves["Holds"][node.name()]["formula"]))

    def in_region(node):
        return result(agent.state in regions[leaves["InRegion"][node.name()]["region"]])

    def guard(node):
        e = agent.entry(leaves["MoveGuard"][node.name()])
        return result(e is not None and agent.holds(guards[e["guard"]]))

    def step(node):
        e = agent.entry(leaves["MoveStep"][node.name()])
        if e is None:
            return bt.NodeStatus.FAILURE
        agent.chosen = agent.action_index[e["action"]]
        return bt.NodeStatus.RUNNING

    factory.register_simple_condition("Holds", holds)
    factory.register_simple_condition("InRegion", in_region)
    factory.register_simple_condition("MoveGuard", guard)
    # A step is one tick of motion: the same on its first tick and while running.
    factory.register_simple_stateful_action("MoveStep", step, step, None)


def run(xml, sidecar, envs):
    """Ticks the tree once per environment bit set; returns [state, status, action]s."""
    agent = Agent(sidecar)
    factory = bt.BehaviorTreeFactory()
    register(factory, agent)
    tree = factory.create_tree_from_text(xml)
    trace = []
    for bits in envs:
        agent.set_env(bits)
        state = agent.state
        status = tree.tick_exactly_once()
        trace.append([state, STATUS[status], agent.step()])
    return trace


def demo(xml_file, sidecar_file, ticks, seed):
    """Prints a run against a uniformly random environment."""
    with open(xml_file) as f:
        xml = f.read()
    with open(sidecar_file) as f:
        sidecar = json.load(f)
    rng = random.Random(seed)
    env_names = sidecar["environment"]
    envs = [rng.getrandbits(len(env_names)) if env_names else 0 for _ in range(ticks)]
    world = sidecar["world"]
    for t, (bits, (state, status, action)) in enumerate(zip(envs, run(xml, sidecar, envs))):
        held = [n for i, n in enumerate(env_names) if bits >> i & 1]
        print("t=%-4d %-10s env {%s} %s -> %s" % (
            t, world["states"][state], ",".join(held), status, world["actions"][action]))


def main(argv):
    if len(argv) >= 4 and argv[1] == "run":
        ticks = int(argv[4]) if len(argv) > 4 else 20
        seed = int(argv[5]) if len(argv) > 5 else 0
        return demo(argv[2], argv[3], ticks, seed)
    if len(argv) != 3:
        sys.exit("usage: bt_synth_btcpp.py run TREE.xml TREE.sidecar.json [TICKS [SEED]]\n"
                 "       bt_synth_btcpp.py CASES.json OUT.json")
    with open(argv[1]) as f:
        cases = json.load(f)
    out = {}
    for case in cases:
        with open(case["xml"]) as f:
            xml = f.read()
        with open(case["sidecar"]) as f:
            sidecar = json.load(f)
        out[case["name"]] = run(xml, sidecar, case["envs"])
    with open(argv[2], "w") as f:
        json.dump(out, f)


if __name__ == "__main__":
    main(sys.argv)
