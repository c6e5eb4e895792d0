//! Boolean formulas over agent and environment propositions.

use serde::{Deserialize, Serialize};

use crate::bdd::{Bdd, Bdds, Var};
use crate::limits::MAX_SUGGEST_LEN;

/// A proposition: an agent (world label) proposition or an environment one, by index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Prop {
    /// Index into [`Symbols::agent`]: a label of world states.
    Agent(u16),
    /// Index into [`Symbols::env`]: a proposition the environment drives.
    Env(u16),
}

/// The declared proposition names. At most 64 of each kind (labels are `u64` bitsets).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Symbols {
    /// Agent propositions (world labels), in declaration order.
    pub agent: Vec<String>,
    /// Environment propositions, in declaration order.
    pub env: Vec<String>,
}

impl Symbols {
    /// The proposition called `name`, if declared.
    #[must_use]
    pub fn lookup(&self, name: &str) -> Option<Prop> {
        if let Some(i) = self.agent.iter().position(|n| n == name) {
            return Some(Prop::Agent(i as u16));
        }
        self.env
            .iter()
            .position(|n| n == name)
            .map(|i| Prop::Env(i as u16))
    }

    /// The name of `prop`.
    #[must_use]
    pub fn name(&self, prop: Prop) -> &str {
        match prop {
            Prop::Agent(i) => &self.agent[i as usize],
            Prop::Env(i) => &self.env[i as usize],
        }
    }

    /// The declared name nearest to `name` (edit distance), for "did you mean". The
    /// distance is at least the difference in length, so only names close in length are
    /// compared, and none longer than [`MAX_SUGGEST_LEN`]: the cost stays bounded.
    #[must_use]
    pub fn nearest(&self, name: &str) -> Option<&str> {
        let len = name.chars().count();
        if len > MAX_SUGGEST_LEN {
            return None;
        }
        let allowed = |other: usize| (other.max(len) / 2).max(1) + 1;
        self.agent
            .iter()
            .chain(self.env.iter())
            .filter_map(|n| {
                let other = n.chars().count();
                (other <= MAX_SUGGEST_LEN && other.abs_diff(len) <= allowed(other))
                    .then(|| (edit_distance(name, n), n))
                    .filter(|(d, _)| *d <= allowed(other))
            })
            .min_by_key(|(d, _)| *d)
            .map(|(_, n)| n.as_str())
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(!ca.eq_ignore_ascii_case(cb));
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// A Boolean formula. Its nesting depth is bounded by the parser, so recursion over it
/// is safe.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum BoolExpr {
    /// `true` or `false`.
    Const(bool),
    /// A proposition.
    Prop(Prop),
    /// `!a`.
    Not(Box<BoolExpr>),
    /// `a & b`.
    And(Box<BoolExpr>, Box<BoolExpr>),
    /// `a | b`.
    Or(Box<BoolExpr>, Box<BoolExpr>),
    /// `a -> b`.
    Implies(Box<BoolExpr>, Box<BoolExpr>),
    /// `a <-> b`.
    Iff(Box<BoolExpr>, Box<BoolExpr>),
}

impl BoolExpr {
    /// Its value where the agent propositions in bitset `agent` and the environment
    /// propositions in bitset `env` hold.
    #[must_use]
    pub fn eval(&self, agent: u64, env: u64) -> bool {
        match self {
            BoolExpr::Const(v) => *v,
            BoolExpr::Prop(Prop::Agent(i)) => agent >> i & 1 == 1,
            BoolExpr::Prop(Prop::Env(i)) => env >> i & 1 == 1,
            BoolExpr::Not(a) => !a.eval(agent, env),
            BoolExpr::And(a, b) => a.eval(agent, env) && b.eval(agent, env),
            BoolExpr::Or(a, b) => a.eval(agent, env) || b.eval(agent, env),
            BoolExpr::Implies(a, b) => !a.eval(agent, env) || b.eval(agent, env),
            BoolExpr::Iff(a, b) => a.eval(agent, env) == b.eval(agent, env),
        }
    }

    /// Whether it names any environment proposition.
    #[must_use]
    pub fn mentions_env(&self) -> bool {
        self.any_prop(&mut |p| matches!(p, Prop::Env(_)))
    }

    /// Whether it names any agent proposition.
    #[must_use]
    pub fn mentions_agent(&self) -> bool {
        self.any_prop(&mut |p| matches!(p, Prop::Agent(_)))
    }

    /// Whether `f` holds for some proposition it names.
    pub fn any_prop(&self, f: &mut impl FnMut(Prop) -> bool) -> bool {
        match self {
            BoolExpr::Const(_) => false,
            BoolExpr::Prop(p) => f(*p),
            BoolExpr::Not(a) => a.any_prop(f),
            BoolExpr::And(a, b)
            | BoolExpr::Or(a, b)
            | BoolExpr::Implies(a, b)
            | BoolExpr::Iff(a, b) => a.any_prop(f) || b.any_prop(f),
        }
    }

    /// `!self`.
    // Named like `and`/`or`, which have no operator trait; simplifies, unlike `ops::Not`.
    #[allow(clippy::should_implement_trait)]
    #[must_use]
    pub fn not(self) -> BoolExpr {
        match self {
            BoolExpr::Const(v) => BoolExpr::Const(!v),
            BoolExpr::Not(a) => *a,
            e => BoolExpr::Not(Box::new(e)),
        }
    }

    /// `self & other`, simplifying constants.
    #[must_use]
    pub fn and(self, other: BoolExpr) -> BoolExpr {
        match (self, other) {
            (BoolExpr::Const(true), e) | (e, BoolExpr::Const(true)) => e,
            (BoolExpr::Const(false), _) | (_, BoolExpr::Const(false)) => BoolExpr::Const(false),
            (a, b) => BoolExpr::And(Box::new(a), Box::new(b)),
        }
    }

    /// `self | other`, simplifying constants.
    #[must_use]
    pub fn or(self, other: BoolExpr) -> BoolExpr {
        match (self, other) {
            (BoolExpr::Const(false), e) | (e, BoolExpr::Const(false)) => e,
            (BoolExpr::Const(true), _) | (_, BoolExpr::Const(true)) => BoolExpr::Const(true),
            (a, b) => BoolExpr::Or(Box::new(a), Box::new(b)),
        }
    }

    /// The formula at a state labelled `label` (its agent propositions are constants
    /// there), as a decision diagram of `bdds` over the variables `var` gives the
    /// environment propositions; one without a variable counts as false.
    pub(crate) fn to_bdd(
        &self,
        bdds: &mut Bdds,
        label: u64,
        var: &impl Fn(u16) -> Option<Var>,
    ) -> Bdd {
        let constant = |v: bool| if v { Bdd::TRUE } else { Bdd::FALSE };
        match self {
            BoolExpr::Const(v) => constant(*v),
            BoolExpr::Prop(Prop::Agent(i)) => {
                constant(label.checked_shr(u32::from(*i)).unwrap_or(0) & 1 == 1)
            }
            BoolExpr::Prop(Prop::Env(i)) => var(*i).map_or(Bdd::FALSE, |v| bdds.var(v)),
            BoolExpr::Not(a) => {
                let a = a.to_bdd(bdds, label, var);
                bdds.not(a)
            }
            BoolExpr::And(a, b) => {
                let a = a.to_bdd(bdds, label, var);
                if a.is_false() {
                    return a;
                }
                let b = b.to_bdd(bdds, label, var);
                bdds.and(a, b)
            }
            BoolExpr::Or(a, b) => {
                let a = a.to_bdd(bdds, label, var);
                if a.is_true() {
                    return a;
                }
                let b = b.to_bdd(bdds, label, var);
                bdds.or(a, b)
            }
            BoolExpr::Implies(a, b) => {
                let a = a.to_bdd(bdds, label, var);
                if a.is_false() {
                    return Bdd::TRUE;
                }
                let b = b.to_bdd(bdds, label, var);
                bdds.imp(a, b)
            }
            BoolExpr::Iff(a, b) => {
                let a = a.to_bdd(bdds, label, var);
                let b = b.to_bdd(bdds, label, var);
                bdds.iff(a, b)
            }
        }
    }

    /// The formula in the spec's ASCII syntax, fully parenthesised where needed.
    #[must_use]
    pub fn display(&self, symbols: &Symbols) -> String {
        let mut out = String::new();
        self.write(symbols, 0, &mut out);
        out
    }

    fn precedence(&self) -> u8 {
        match self {
            BoolExpr::Iff(..) => 1,
            BoolExpr::Implies(..) => 2,
            BoolExpr::Or(..) => 3,
            BoolExpr::And(..) => 4,
            BoolExpr::Not(_) => 5,
            BoolExpr::Const(_) | BoolExpr::Prop(_) => 6,
        }
    }

    fn write(&self, symbols: &Symbols, outer: u8, out: &mut String) {
        let prec = self.precedence();
        let paren = prec < outer || (prec <= 2 && outer == prec);
        if paren {
            out.push('(');
        }
        match self {
            BoolExpr::Const(v) => out.push_str(if *v { "true" } else { "false" }),
            BoolExpr::Prop(p) => out.push_str(symbols.name(*p)),
            BoolExpr::Not(a) => {
                out.push('!');
                a.write(symbols, 5, out);
            }
            BoolExpr::And(a, b) => {
                a.write(symbols, 4, out);
                out.push_str(" & ");
                b.write(symbols, 4, out);
            }
            BoolExpr::Or(a, b) => {
                a.write(symbols, 3, out);
                out.push_str(" | ");
                b.write(symbols, 3, out);
            }
            BoolExpr::Implies(a, b) => {
                a.write(symbols, 3, out);
                out.push_str(" -> ");
                b.write(symbols, 2, out);
            }
            BoolExpr::Iff(a, b) => {
                a.write(symbols, 2, out);
                out.push_str(" <-> ");
                b.write(symbols, 2, out);
            }
        }
        if paren {
            out.push(')');
        }
    }
}
