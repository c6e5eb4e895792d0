//! Classification of a formula's conjuncts into the fragment: paper eq. 2 for tasks,
//! eq. 3 plus the transition forms for environment assumptions.
//!
//! Each conjunct is first reduced to a [`Shape`]: the temporal operators in front of a
//! Boolean formula (`GF b` is `"GF"` over `b`), or in front of a triggered implication
//! (`G(q -> X p)` is `"G"`, `q`, `"X"`, `p`). The task and assumption tables then map
//! shapes to parts. Every rejection names the subformula and lists the accepted shapes.

use std::ops::Range;

use super::parser::{parse, too_deep, Ast, Node, NodeId};
use super::{
    AssumptionPart, BoolExpr, Conjunct, FormulaError, Prop, Symbols, TaskPart, ASSUMPTION_SHAPES,
    TASK_SHAPES,
};
use crate::error::ErrorKind;
use crate::limits::MAX_FORMULA_DEPTH;

/// Parse and classify a task formula.
pub fn parse_task(text: &str, symbols: &Symbols) -> Result<Vec<Conjunct<TaskPart>>, FormulaError> {
    Classifier::new(text, symbols, TASK_SHAPES)?.each(Classifier::task)
}

/// Parse and classify an assumption formula.
pub fn parse_assumptions(
    text: &str,
    symbols: &Symbols,
) -> Result<Vec<Conjunct<AssumptionPart>>, FormulaError> {
    Classifier::new(text, symbols, ASSUMPTION_SHAPES)?.each(Classifier::assumption)
}

/// Advice for `G b` with an environment proposition in `b`.
const SPLIT_CONDITION: &str =
    "; to act on an environment condition write G(q -> p), with the condition in q";

/// A conjunct's structure; the strings are runs of `G`/`F`/`X`.
enum Shape {
    /// `ops b` with `b` Boolean, e.g. `("GF", b)`; `ops` may be empty.
    Plain(String, NodeId),
    /// `ops(q -> inner p)` with `q`, `p` Boolean and `ops`, `inner` non-empty.
    Triggered(String, NodeId, String, NodeId),
}

struct Classifier<'a> {
    text: &'a str,
    ast: Ast,
    /// `TASK_SHAPES` or `ASSUMPTION_SHAPES`.
    shapes: &'static str,
}

impl<'a> Classifier<'a> {
    fn new(
        text: &'a str,
        symbols: &'a Symbols,
        shapes: &'static str,
    ) -> Result<Self, FormulaError> {
        Ok(Classifier {
            text,
            ast: parse(text, symbols)?,
            shapes,
        })
    }

    /// Split the top-level conjunction (through parentheses) and classify each part;
    /// `true` parts are dropped, so `true` alone is the empty conjunction.
    fn each<K>(
        &self,
        classify: impl Fn(&Self, NodeId) -> Result<K, FormulaError>,
    ) -> Result<Vec<Conjunct<K>>, FormulaError> {
        let mut out = Vec::new();
        let mut stack = vec![self.ast.root];
        while let Some(id) = stack.pop() {
            match self.ast.node(id) {
                Node::And(items) => stack.extend(items.iter().rev()),
                Node::Const(true) => {}
                _ => {
                    let span = self.ast.span(id);
                    out.push(Conjunct {
                        kind: classify(self, id)?,
                        text: self.text[span.clone()].to_string(),
                        span,
                    });
                }
            }
        }
        Ok(out)
    }

    fn task(&self, c: NodeId) -> Result<TaskPart, FormulaError> {
        let t = BoolExpr::Const(true);
        Ok(match self.shape(c)? {
            Shape::Plain(ops, b) => match (ops.as_str(), self.ast.node(b)) {
                ("G", Node::Implies(q, p)) => TaskPart::ConditionalSafety {
                    q: self.boolean(*q)?,
                    p: self.agent(*p, c)?,
                },
                ("G", _) => {
                    if let Some(env) = self.first_env(b) {
                        return Err(self.env_in_p(env, c, SPLIT_CONDITION));
                    }
                    TaskPart::Safety {
                        p: self.boolean(b)?,
                    }
                }
                ("F", _) => TaskPart::Reach {
                    p: self.agent(b, c)?,
                },
                ("GF", _) => TaskPart::Recurrence {
                    q: t,
                    p: self.agent(b, c)?,
                },
                ("FG", _) => TaskPart::Persistence {
                    q: t,
                    p: self.agent(b, c)?,
                },
                ("", _) => {
                    return Err(self.bare_boolean(c, "write G p (always) or F p (eventually)"))
                }
                _ => return Err(self.wrong_shape(c, "G(q -> X p)")),
            },
            Shape::Triggered(ops, q, inner, p) => {
                type Make = fn(BoolExpr, BoolExpr) -> TaskPart;
                let make: Make = match (ops.as_str(), inner.as_str()) {
                    ("G", "F") => |q, p| TaskPart::Response { q, p },
                    ("G", "GF") => |q, p| TaskPart::Recurrence { q, p },
                    ("G", "FG") => |q, p| TaskPart::Persistence { q, p },
                    ("G", "X") => |q, p| TaskPart::NextResponse { q, p },
                    ("G", "G") => |q, p| TaskPart::Invariance { q, p },
                    _ => return Err(self.wrong_shape(c, "G(q -> X p)")),
                };
                make(self.boolean(q)?, self.agent(p, c)?)
            }
        })
    }

    fn assumption(&self, c: NodeId) -> Result<AssumptionPart, FormulaError> {
        Ok(match self.shape(c)? {
            Shape::Plain(ops, b) => {
                let convert = || self.boolean(b);
                match ops.as_str() {
                    "G" => AssumptionPart::Always { b: convert()? },
                    "GF" => AssumptionPart::Recurrent { b: convert()? },
                    "FG" => AssumptionPart::Persistent { b: convert()? },
                    "" => return Err(self.bare_boolean(c, "write G b (always)")),
                    _ => return Err(self.wrong_shape(c, "G(b -> X c) and FG(b -> X c)")),
                }
            }
            Shape::Triggered(ops, b, inner, next) => {
                let eventually = match (ops.as_str(), inner.as_str()) {
                    ("G", "X") => false,
                    ("FG", "X") => true,
                    _ => return Err(self.wrong_shape(c, "G(b -> X c) and FG(b -> X c)")),
                };
                let (b, c) = (self.boolean(b)?, self.boolean(next)?);
                if eventually {
                    AssumptionPart::EventualTransition { b, c }
                } else {
                    AssumptionPart::Transition { b, c }
                }
            }
        })
    }

    /// Reduce conjunct `c` to its shape, rejecting until, temporal operators inside a
    /// trigger, and Boolean connectives over temporal formulas.
    fn shape(&self, c: NodeId) -> Result<Shape, FormulaError> {
        if let Some(until) = self.smallest_until(c) {
            return Err(self.fragment(
                self.ast.span(until),
                format!(
                    "{} is outside the fragment: the until operator is not supported",
                    self.quote(until)
                ),
            ));
        }
        let (ops, body) = self.peel(c);
        if self.first_temporal(body).is_none() {
            return Ok(Shape::Plain(ops, body));
        }
        match self.ast.node(body) {
            Node::Implies(q, r) if !ops.is_empty() => {
                if let Some(t) = self.first_temporal(*q) {
                    return Err(self.fragment(
                        self.ast.span(t),
                        format!(
                            "{} in the condition of {}: the condition must be a Boolean \
                             formula, without temporal operators",
                            self.quote(t),
                            self.quote(c)
                        ),
                    ));
                }
                let (inner, p) = self.peel(*r);
                if self.first_temporal(p).is_some() {
                    return Err(self.connective(p));
                }
                Ok(Shape::Triggered(ops, *q, inner, p))
            }
            _ => Err(self.connective(body)),
        }
    }

    /// Strip leading temporal operators: `G F p` gives `("GF", p)`.
    fn peel(&self, mut id: NodeId) -> (String, NodeId) {
        let mut ops = String::new();
        loop {
            let (letter, inner) = match self.ast.node(id) {
                Node::Always(a) => ('G', *a),
                Node::Eventually(a) => ('F', *a),
                Node::Next(a) => ('X', *a),
                _ => return (ops, id),
            };
            ops.push(letter);
            id = inner;
        }
    }

    /// The leftmost outermost temporal subformula of `id`.
    fn first_temporal(&self, id: NodeId) -> Option<NodeId> {
        self.ast.subtree(id).into_iter().find(|&n| {
            matches!(
                self.ast.node(n),
                Node::Always(_) | Node::Eventually(_) | Node::Next(_) | Node::Until(..)
            )
        })
    }

    /// The innermost (shortest) `U` subformula, the smallest piece to blame.
    fn smallest_until(&self, id: NodeId) -> Option<NodeId> {
        self.ast
            .subtree(id)
            .into_iter()
            .filter(|&n| matches!(self.ast.node(n), Node::Until(..)))
            .min_by_key(|&n| (self.ast.span(n).len(), self.ast.span(n).start))
    }

    /// The first environment proposition occurring in `id`.
    fn first_env(&self, id: NodeId) -> Option<NodeId> {
        self.ast
            .subtree(id)
            .into_iter()
            .find(|&n| matches!(self.ast.node(n), Node::Prop(Prop::Env(_))))
    }

    /// Boolean `p` of conjunct `c`, which must name agent propositions only.
    fn agent(&self, p: NodeId, c: NodeId) -> Result<BoolExpr, FormulaError> {
        match self.first_env(p) {
            Some(env) => Err(self.env_in_p(env, c, "")),
            None => self.boolean(p),
        }
    }

    /// Convert a Boolean subformula.
    fn boolean(&self, id: NodeId) -> Result<BoolExpr, FormulaError> {
        self.to_bool(id, 1).map(|(e, _)| e)
    }

    /// `BoolExpr` of `id` placed at `level` (the root is 1), with its depth. The tree
    /// is at most `MAX_FORMULA_DEPTH` deep, so this recursion is bounded; chains are folded to
    /// the left like the parse, or balanced when that would be too deep.
    fn to_bool(&self, id: NodeId, level: usize) -> Result<(BoolExpr, usize), FormulaError> {
        if level > MAX_FORMULA_DEPTH {
            return Err(too_deep(self.ast.span(id)));
        }
        let sub = |n: NodeId| self.to_bool(n, level + 1);
        let pair = |a: NodeId, b: NodeId| -> Result<_, FormulaError> {
            let ((a, da), (b, db)) = (sub(a)?, sub(b)?);
            Ok((Box::new(a), Box::new(b), 1 + da.max(db)))
        };
        let (expr, depth) = match self.ast.node(id) {
            Node::Const(v) => (BoolExpr::Const(*v), 1),
            Node::Prop(p) => (BoolExpr::Prop(*p), 1),
            Node::Not(a) => {
                let (a, d) = sub(*a)?;
                (BoolExpr::Not(Box::new(a)), d + 1)
            }
            Node::Implies(a, b) => {
                let (a, b, d) = pair(*a, *b)?;
                (BoolExpr::Implies(a, b), d)
            }
            Node::Iff(a, b) => {
                let (a, b, d) = pair(*a, *b)?;
                (BoolExpr::Iff(a, b), d)
            }
            Node::And(items) | Node::Or(items) => {
                let and = matches!(self.ast.node(id), Node::And(_));
                let items = items
                    .iter()
                    .map(|&n| sub(n))
                    .collect::<Result<Vec<_>, _>>()?;
                fold_chain(and, items, MAX_FORMULA_DEPTH + 1 - level)
            }
            _ => return Err(self.connective(id)),
        };
        if level + depth - 1 > MAX_FORMULA_DEPTH {
            return Err(too_deep(self.ast.span(id)));
        }
        Ok((expr, depth))
    }

    /// The error for an environment proposition `env` in the `p` of conjunct `c`.
    fn env_in_p(&self, env: NodeId, c: NodeId, advice: &str) -> FormulaError {
        self.fragment(
            self.ast.span(env),
            format!(
                "{}: p must be a Boolean formula over agent propositions, but {} is an \
                 environment proposition{advice}",
                self.quote(c),
                self.quote(env)
            ),
        )
    }

    fn bare_boolean(&self, c: NodeId, advice: &str) -> FormulaError {
        self.fragment(
            self.ast.span(c),
            format!(
                "{} is outside the fragment: a Boolean formula on its own constrains only \
                 the first state; {advice}",
                self.quote(c)
            ),
        )
    }

    /// A conjunct whose temporal operators form no accepted shape.
    fn wrong_shape(&self, c: NodeId, next_forms: &str) -> FormulaError {
        let (ops, _) = self.peel(c);
        let why = if ops.contains('X') {
            format!("X is supported only in {next_forms}")
        } else {
            "this combination of temporal operators is not supported".to_string()
        };
        self.fragment(
            self.ast.span(c),
            format!("{} is outside the fragment: {why}", self.quote(c)),
        )
    }

    /// A Boolean connective applied to temporal formulas, named by its connective.
    fn connective(&self, id: NodeId) -> FormulaError {
        let what = match self.ast.node(id) {
            Node::Or(_) => "a disjunction of temporal formulas",
            Node::And(_) => "a conjunction of temporal formulas below a temporal operator",
            Node::Not(_) => "a negated temporal formula",
            Node::Iff(..) => "an equivalence of temporal formulas",
            Node::Implies(..) => {
                "an implication between temporal formulas, other than G(q -> ...),"
            }
            _ => "this nesting of temporal operators",
        };
        self.fragment(
            self.ast.span(id),
            format!("{}: {what} is outside the fragment", self.quote(id)),
        )
    }

    fn fragment(&self, span: Range<usize>, message: String) -> FormulaError {
        FormulaError {
            kind: ErrorKind::Fragment,
            span,
            message,
            help: Some(self.shapes.to_string()),
        }
    }

    /// A subformula's text in backticks, on one line and cut short if long.
    fn quote(&self, id: NodeId) -> String {
        let text = self.text[self.ast.span(id)]
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ");
        if text.chars().count() <= 60 {
            format!("`{text}`")
        } else {
            format!("`{}...`", text.chars().take(57).collect::<String>())
        }
    }
}

/// Join `items` (expression, depth) with `&` or `|`: left-nested as written when that
/// fits in `budget` levels, else balanced (same meaning, logarithmic depth).
fn fold_chain(and: bool, items: Vec<(BoolExpr, usize)>, budget: usize) -> (BoolExpr, usize) {
    let join = |a: (BoolExpr, usize), b: (BoolExpr, usize)| {
        let depth = 1 + a.1.max(b.1);
        let (a, b) = (Box::new(a.0), Box::new(b.0));
        (
            if and {
                BoolExpr::And(a, b)
            } else {
                BoolExpr::Or(a, b)
            },
            depth,
        )
    };
    let left_depth = items
        .iter()
        .skip(1)
        .fold(items[0].1, |d, item| 1 + d.max(item.1));
    if left_depth <= budget {
        let mut items = items.into_iter();
        let first = items.next().expect("chains have two or more items");
        return items.fold(first, join);
    }
    // Pairwise rounds halve the count, keeping operand order.
    let mut level = items;
    while level.len() > 1 {
        let mut next = Vec::with_capacity(level.len() / 2 + 1);
        let mut it = level.into_iter();
        while let Some(a) = it.next() {
            next.push(match it.next() {
                Some(b) => join(a, b),
                None => a,
            });
        }
        level = next;
    }
    level.pop().expect("chains have two or more items")
}

#[cfg(test)]
mod tests {
    use super::*;
    use BoolExpr::Const;

    /// Example 1's names: rooms A..H are agent propositions, alarm the environment's.
    fn rooms() -> Symbols {
        let agent = ["obstacle", "A", "B", "C", "D", "E", "F", "G", "H"];
        Symbols {
            agent: agent.map(String::from).to_vec(),
            env: vec!["alarm".to_string()],
        }
    }

    /// Example 3's names.
    fn traps() -> Symbols {
        let agent = ["obstacle", "p3", "trap1", "trap2", "sb1", "sb2"];
        Symbols {
            agent: agent.map(String::from).to_vec(),
            env: vec!["warning1".to_string(), "warning2".to_string()],
        }
    }

    fn prop(symbols: &Symbols, name: &str) -> BoolExpr {
        BoolExpr::Prop(symbols.lookup(name).unwrap())
    }

    fn not(e: BoolExpr) -> BoolExpr {
        BoolExpr::Not(Box::new(e))
    }

    fn task(text: &str) -> Vec<TaskPart> {
        let parts = parse_task(text, &rooms()).unwrap_or_else(|e| panic!("{text}: {e:?}"));
        parts.into_iter().map(|c| c.kind).collect()
    }

    fn task_err(text: &str) -> FormulaError {
        let e = parse_task(text, &rooms()).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Fragment, "{e:?}");
        assert_eq!(e.help.as_deref(), Some(TASK_SHAPES));
        e
    }

    fn assumption_err(text: &str) -> FormulaError {
        let e = parse_assumptions(text, &traps()).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Fragment, "{e:?}");
        assert_eq!(e.help.as_deref(), Some(ASSUMPTION_SHAPES));
        e
    }

    /// The text an error's span covers.
    fn blamed(text: &str, e: &FormulaError) -> String {
        text[e.span.clone()].to_string()
    }

    #[test]
    fn example_1_task() {
        let s = rooms();
        let text = "G !obstacle & F A & F B & GF C & GF E & GF F & G(alarm -> !B) & G(alarm -> !C)";
        let conjuncts = parse_task(text, &s).unwrap();
        let names: Vec<_> = conjuncts.iter().map(|c| c.kind.part_name()).collect();
        assert_eq!(
            names,
            [
                "safety",
                "reach",
                "reach",
                "recurrence",
                "recurrence",
                "recurrence",
                "conditional-safety",
                "conditional-safety"
            ]
        );
        assert_eq!(
            conjuncts[0].kind,
            TaskPart::Safety {
                p: not(prop(&s, "obstacle"))
            }
        );
        // `GF F`: the operators, then room F.
        assert_eq!(conjuncts[5].text, "GF F");
        assert_eq!(
            conjuncts[5].kind,
            TaskPart::Recurrence {
                q: Const(true),
                p: prop(&s, "F")
            }
        );
        assert_eq!(conjuncts[7].text, "G(alarm -> !C)");
        assert_eq!(&text[conjuncts[7].span.clone()], "G(alarm -> !C)");
        assert_eq!(
            conjuncts[7].kind,
            TaskPart::ConditionalSafety {
                q: prop(&s, "alarm"),
                p: not(prop(&s, "C"))
            }
        );
    }

    #[test]
    fn unicode_task() {
        let s = rooms();
        let text = "□¬obstacle ∧ ◇A";
        let conjuncts = parse_task(text, &s).unwrap();
        assert_eq!(conjuncts.len(), 2);
        assert_eq!(
            (conjuncts[0].text.as_str(), conjuncts[0].span.clone()),
            ("□¬obstacle", 0..13)
        );
        assert_eq!(
            (conjuncts[1].text.as_str(), conjuncts[1].span.clone()),
            ("◇A", 18..22)
        );
        assert_eq!(conjuncts[1].kind, TaskPart::Reach { p: prop(&s, "A") });
        assert_eq!(task("[](alarm ⇒ ○¬B)"), task("G(alarm -> X !B)"));
    }

    #[test]
    fn example_3_task_and_assumption() {
        let s = traps();
        let text = "G !obstacle & F p3 & G(warning1 -> X !trap1) & G(warning2 -> X !trap2)";
        let kinds: Vec<_> = parse_task(text, &s)
            .unwrap()
            .into_iter()
            .map(|c| c.kind)
            .collect();
        assert_eq!(kinds.len(), 4);
        assert_eq!(kinds[1], TaskPart::Reach { p: prop(&s, "p3") });
        assert_eq!(
            kinds[2],
            TaskPart::NextResponse {
                q: prop(&s, "warning1"),
                p: not(prop(&s, "trap1"))
            }
        );
        let assumptions = parse_assumptions("FG(sb1 -> X !warning1)", &s).unwrap();
        assert_eq!(assumptions.len(), 1);
        assert_eq!(
            assumptions[0].kind,
            AssumptionPart::EventualTransition {
                b: prop(&s, "sb1"),
                c: not(prop(&s, "warning1"))
            }
        );
    }

    #[test]
    fn every_task_shape() {
        let s = rooms();
        let (a, b) = (prop(&s, "alarm"), prop(&s, "B"));
        let expect = [
            ("G B", TaskPart::Safety { p: b.clone() }),
            ("F B", TaskPart::Reach { p: b.clone() }),
            (
                "G(alarm -> F B)",
                TaskPart::Response {
                    q: a.clone(),
                    p: b.clone(),
                },
            ),
            (
                "G(alarm -> GF B)",
                TaskPart::Recurrence {
                    q: a.clone(),
                    p: b.clone(),
                },
            ),
            (
                "G F B",
                TaskPart::Recurrence {
                    q: Const(true),
                    p: b.clone(),
                },
            ),
            (
                "G(alarm -> FG B)",
                TaskPart::Persistence {
                    q: a.clone(),
                    p: b.clone(),
                },
            ),
            (
                "FG B",
                TaskPart::Persistence {
                    q: Const(true),
                    p: b.clone(),
                },
            ),
            (
                "G(alarm -> X B)",
                TaskPart::NextResponse {
                    q: a.clone(),
                    p: b.clone(),
                },
            ),
            (
                "G(alarm -> B)",
                TaskPart::ConditionalSafety {
                    q: a.clone(),
                    p: b.clone(),
                },
            ),
            (
                "G(alarm -> G B)",
                TaskPart::Invariance {
                    q: a.clone(),
                    p: b.clone(),
                },
            ),
        ];
        for (text, part) in expect {
            assert_eq!(task(text), vec![part], "{text}");
        }
        // All-agent implications are conditional safety too, not safety.
        let (c, d) = (prop(&s, "C"), prop(&s, "D"));
        assert_eq!(
            task("G(C -> D)"),
            vec![TaskPart::ConditionalSafety { q: c, p: d }]
        );
    }

    #[test]
    fn operator_letters_and_room_names() {
        let s = rooms();
        let (e, f, g) = (prop(&s, "E"), prop(&s, "F"), prop(&s, "G"));
        assert_eq!(
            task("GF F"),
            vec![TaskPart::Recurrence {
                q: Const(true),
                p: f.clone()
            }]
        );
        assert_eq!(task("G F"), vec![TaskPart::Safety { p: f.clone() }]);
        assert_eq!(task("F G"), vec![TaskPart::Reach { p: g }]);
        assert_eq!(
            task("G F & F E"),
            vec![TaskPart::Safety { p: f }, TaskPart::Reach { p: e }]
        );
    }

    #[test]
    fn true_and_conjunct_text() {
        assert!(task("true").is_empty());
        assert!(task(" ( true ) ").is_empty());
        let conjuncts = parse_task("  (F A  &  true) & ( G !obstacle ) ", &rooms()).unwrap();
        let texts: Vec<_> = conjuncts.iter().map(|c| c.text.as_str()).collect();
        assert_eq!(texts, ["F A", "G !obstacle"]);
        assert_eq!(conjuncts[1].span, 21..32);
        assert!(parse_assumptions("true", &traps()).unwrap().is_empty());
    }

    #[test]
    fn chains_nest_left_and_long_ones_stay_shallow() {
        let s = rooms();
        let (a, b, c) = (prop(&s, "A"), prop(&s, "B"), prop(&s, "C"));
        let and = |x, y| BoolExpr::And(Box::new(x), Box::new(y));
        assert_eq!(
            task("F(A & B & C)"),
            vec![TaskPart::Reach {
                p: and(and(a, b), c)
            }]
        );

        fn depth(e: &BoolExpr) -> usize {
            match e {
                BoolExpr::Const(_) | BoolExpr::Prop(_) => 1,
                BoolExpr::Not(a) => 1 + depth(a),
                BoolExpr::And(a, b)
                | BoolExpr::Or(a, b)
                | BoolExpr::Implies(a, b)
                | BoolExpr::Iff(a, b) => 1 + depth(a).max(depth(b)),
            }
        }
        let long = format!("F({})", vec!["A"; 10_000].join(" | "));
        let [TaskPart::Reach { p }] = &task(&long)[..] else {
            panic!()
        };
        assert!(depth(p) <= MAX_FORMULA_DEPTH);
        assert!(p.eval(1 << 1, 0) && !p.eval(0, 0));
    }

    #[test]
    fn deep_inputs() {
        let n = 100_000;
        let text = format!("F {}A{}", "(".repeat(n), ")".repeat(n));
        assert_eq!(
            task(&text),
            vec![TaskPart::Reach {
                p: prop(&rooms(), "A")
            }]
        );
        let text = format!("{}G !obstacle{}", "(".repeat(n), ")".repeat(n));
        let conjuncts = parse_task(&text, &rooms()).unwrap();
        assert_eq!(conjuncts[0].text, "G !obstacle");

        let text = format!("F {}A", "!".repeat(n));
        let e = parse_task(&text, &rooms()).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Limit);
        assert_eq!(
            e.message,
            "formula nested too deeply (more than 256 levels)"
        );
    }

    #[test]
    fn until_is_blamed_on_the_smallest_until() {
        let text = "F A & G((A U B) U C)";
        let e = task_err(text);
        assert_eq!(blamed(text, &e), "A U B");
        assert_eq!(
            e.message,
            "`A U B` is outside the fragment: the until operator is not supported"
        );
        let e = assumption_err("G warning1 & sb1 U sb2");
        assert_eq!(e.span, 13..22);
    }

    #[test]
    fn wrong_shapes_are_blamed_on_the_conjunct() {
        for (text, blame) in [
            ("F A & F G F B", "F G F B"),
            ("X X A", "X X A"),
            ("G !obstacle & X A", "X A"),
            ("GF(alarm -> F A)", "GF(alarm -> F A)"),
            ("G(alarm -> X X A)", "G(alarm -> X X A)"),
        ] {
            let e = task_err(text);
            assert_eq!(blamed(text, &e), blame, "{text}: {}", e.message);
            assert!(
                e.message.contains("is outside the fragment"),
                "{}",
                e.message
            );
        }
        assert_eq!(
            task_err("X A").message,
            "`X A` is outside the fragment: X is supported only in G(q -> X p)"
        );
    }

    #[test]
    fn connectives_over_temporal_formulas() {
        let text = "G !obstacle & (F A | F B)";
        let e = task_err(text);
        assert_eq!(blamed(text, &e), "F A | F B");
        assert_eq!(
            e.message,
            "`F A | F B`: a disjunction of temporal formulas is outside the fragment"
        );
        let e = task_err("!F A");
        assert_eq!(e.span, 0..4);
        assert!(
            e.message.contains("negated temporal formula"),
            "{}",
            e.message
        );
        let text = "G(A | F B)";
        assert_eq!(blamed(text, &task_err(text)), "A | F B");
        let text = "F A -> F B";
        assert_eq!(blamed(text, &task_err(text)), text);
        let text = "G(alarm -> F(A & G B))";
        assert_eq!(blamed(text, &task_err(text)), "A & G B");
    }

    #[test]
    fn temporal_operators_in_the_condition() {
        let text = "G((alarm & F A) -> F B)";
        let e = task_err(text);
        assert_eq!(blamed(text, &e), "F A");
        assert!(
            e.message.contains("must be a Boolean formula"),
            "{}",
            e.message
        );
        let text = "G(X warning1 -> X sb1)";
        assert_eq!(blamed(text, &assumption_err(text)), "X warning1");
    }

    #[test]
    fn environment_propositions_in_p() {
        let text = "F A & G(A -> F alarm)";
        let e = task_err(text);
        assert_eq!(blamed(text, &e), "alarm");
        assert_eq!(
            e.message,
            "`G(A -> F alarm)`: p must be a Boolean formula over agent propositions, but \
             `alarm` is an environment proposition"
        );
        let text = "G !alarm";
        let e = task_err(text);
        assert_eq!(e.span, 3..8);
        assert!(e.message.contains("write G(q -> p)"), "{}", e.message);
        // Not an implication, so the condition cannot be split off.
        assert_eq!(blamed("G(!alarm | B)", &task_err("G(!alarm | B)")), "alarm");
        assert_eq!(blamed("G(A -> alarm)", &task_err("G(A -> alarm)")), "alarm");
        assert_eq!(blamed("GF alarm", &task_err("GF alarm")), "alarm");
    }

    #[test]
    fn bare_boolean_formulas() {
        let text = "G !obstacle & A";
        let e = task_err(text);
        assert_eq!(blamed(text, &e), "A");
        assert!(e.message.contains("only the first state"), "{}", e.message);
        let e = assumption_err("warning1");
        assert_eq!(e.span, 0..8);
    }

    #[test]
    fn unknown_proposition() {
        let text = "G(alrm -> !B)";
        let e = parse_task(text, &rooms()).unwrap_err();
        assert_eq!(e.kind, ErrorKind::UnknownProposition);
        assert_eq!(e.span, 2..6);
        assert_eq!(e.message, "unknown proposition `alrm`");
        assert_eq!(e.help.as_deref(), Some("did you mean `alarm`?"));
    }

    #[test]
    fn syntax_errors_come_through() {
        for (text, span) in [
            ("", 0..0),
            ("F A &", 5..5),
            ("(F A", 0..1),
            ("F A)", 3..4),
            ("F A B", 4..5),
            ("F é", 2..4),
        ] {
            let e = parse_task(text, &rooms()).unwrap_err();
            assert_eq!((e.kind, e.span), (ErrorKind::Formula, span), "{text}");
            assert!(e.message.contains("expected"), "{}", e.message);
        }
    }

    #[test]
    fn assumption_shapes() {
        let s = traps();
        let (w, sb) = (prop(&s, "warning1"), prop(&s, "sb1"));
        let text =
            "G warning1 & GF !warning1 & FG sb1 & G(sb1 -> X !warning1) & G(sb1 -> warning1)";
        let kinds: Vec<_> = parse_assumptions(text, &s)
            .unwrap()
            .into_iter()
            .map(|c| c.kind)
            .collect();
        assert_eq!(
            kinds,
            [
                AssumptionPart::Always { b: w.clone() },
                AssumptionPart::Recurrent { b: not(w.clone()) },
                AssumptionPart::Persistent { b: sb.clone() },
                AssumptionPart::Transition {
                    b: sb.clone(),
                    c: not(w.clone())
                },
                AssumptionPart::Always {
                    b: BoolExpr::Implies(Box::new(sb), Box::new(w))
                },
            ]
        );
        for text in [
            "F warning1",
            "G X warning1",
            "GF(sb1 -> X warning1)",
            "G(sb1 -> F warning1)",
        ] {
            assert_eq!(assumption_err(text).span, 0..text.len(), "{text}");
        }
        let text = "FG(sb1 -> X !warning1) | FG(sb2 -> X !warning2)";
        assert!(assumption_err(text).message.contains("disjunction"));
    }
}
