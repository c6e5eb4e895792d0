//! Formula parser: tokens to a syntax tree held in an arena.
//!
//! The parser is an operator-precedence (shunting-yard) loop with explicit stacks, and
//! the tree lives in a `Vec` indexed by [`NodeId`], so neither parsing nor dropping a
//! tree recurses: 100,000 nested parentheses are fine. Nesting of *operators* is capped
//! at [`MAX_FORMULA_DEPTH`], which bounds every later recursion over the tree (and the depth of
//! the [`BoolExpr`](super::BoolExpr)s built from it).
//!
//! Precedence, tightest first: unary (`!` `G` `F` `X`), `U` (right), `&`, `|`,
//! `->` (right), `<->`. A flat `a & b & c` becomes one n-ary node, so long
//! conjunctions do not count as deep nesting.

use std::ops::Range;

use super::lexer::{tokenize, Tok, Token};
use super::{FormulaError, Prop, Symbols};
use crate::error::ErrorKind;
use crate::limits::MAX_FORMULA_DEPTH;

/// Index of a node in [`Ast::nodes`].
pub(super) type NodeId = usize;

/// A subformula. Parentheses leave no node behind.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Node {
    Const(bool),
    Prop(Prop),
    Not(NodeId),
    Always(NodeId),
    Eventually(NodeId),
    Next(NodeId),
    /// Two or more conjuncts.
    And(Vec<NodeId>),
    /// Two or more disjuncts.
    Or(Vec<NodeId>),
    Implies(NodeId, NodeId),
    Iff(NodeId, NodeId),
    Until(NodeId, NodeId),
}

/// A parsed formula.
#[derive(Debug)]
pub(super) struct Ast {
    nodes: Vec<Node>,
    /// Byte range of each node's text, without parentheses around the whole node.
    spans: Vec<Range<usize>>,
    pub root: NodeId,
}

impl Ast {
    pub(super) fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id]
    }

    pub(super) fn span(&self, id: NodeId) -> Range<usize> {
        self.spans[id].clone()
    }

    /// The direct subformulas of `id`, left to right.
    pub(super) fn children(&self, id: NodeId) -> Vec<NodeId> {
        match &self.nodes[id] {
            Node::Const(_) | Node::Prop(_) => Vec::new(),
            Node::Not(a) | Node::Always(a) | Node::Eventually(a) | Node::Next(a) => vec![*a],
            Node::And(items) | Node::Or(items) => items.clone(),
            Node::Implies(a, b) | Node::Iff(a, b) | Node::Until(a, b) => vec![*a, *b],
        }
    }

    /// `id` and all nodes below it in source (pre-)order, without recursion.
    pub(super) fn subtree(&self, id: NodeId) -> Vec<NodeId> {
        let mut out = Vec::new();
        let mut stack = vec![id];
        while let Some(n) = stack.pop() {
            out.push(n);
            stack.extend(self.children(n).into_iter().rev());
        }
        out
    }
}

/// Parse `text`, resolving proposition names against `symbols`.
pub(super) fn parse(text: &str, symbols: &Symbols) -> Result<Ast, FormulaError> {
    let tokens = tokenize(text)?;
    if tokens.is_empty() {
        return Err(formula_error(
            0..text.len(),
            "empty formula: expected a formula such as `G p`".to_string(),
        ));
    }
    Parser {
        text,
        symbols,
        tokens,
        pos: 0,
        nodes: Vec::new(),
        spans: Vec::new(),
        depths: Vec::new(),
        operands: Vec::new(),
        ops: Vec::new(),
    }
    .run()
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Unary {
    Not,
    Always,
    Eventually,
    Next,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Binary {
    Iff,
    Implies,
    Or,
    And,
    Until,
}

impl Binary {
    fn precedence(self) -> u8 {
        match self {
            Binary::Iff => 1,
            Binary::Implies => 2,
            Binary::Or => 3,
            Binary::And => 4,
            Binary::Until => 5,
        }
    }

    fn right_assoc(self) -> bool {
        matches!(self, Binary::Implies | Binary::Until)
    }
}

/// An entry of the operator stack, with the byte range of its token.
#[derive(Clone, Debug)]
enum Op {
    Paren(Range<usize>),
    Unary(Unary, Range<usize>),
    Binary(Binary, Range<usize>),
}

/// A finished subformula on the operand stack.
#[derive(Clone, Debug)]
struct Operand {
    id: NodeId,
    /// Its text including any parentheses around it.
    outer: Range<usize>,
    /// Whether it was written in parentheses (then `(a & b) & c` keeps two nodes).
    parens: bool,
}

struct Parser<'a> {
    text: &'a str,
    symbols: &'a Symbols,
    tokens: Vec<Token>,
    pos: usize,
    nodes: Vec<Node>,
    spans: Vec<Range<usize>>,
    /// Levels of nesting of each node, a leaf being 1.
    depths: Vec<usize>,
    operands: Vec<Operand>,
    ops: Vec<Op>,
}

impl Parser<'_> {
    fn run(mut self) -> Result<Ast, FormulaError> {
        // Alternates between wanting an operand and wanting an operator.
        let mut want_operand = true;
        loop {
            let Some(token) = self.tokens.get(self.pos).cloned() else {
                if want_operand {
                    let end = self.text.len();
                    return Err(self.expected_operand(end..end, "the end of the formula"));
                }
                return self.finish();
            };
            let span = token.span.clone();
            if want_operand {
                match token.tok {
                    Tok::LParen => self.ops.push(Op::Paren(span)),
                    Tok::Not => self.ops.push(Op::Unary(Unary::Not, span)),
                    Tok::Always => self.ops.push(Op::Unary(Unary::Always, span)),
                    Tok::Eventually => self.ops.push(Op::Unary(Unary::Eventually, span)),
                    Tok::Next => self.ops.push(Op::Unary(Unary::Next, span)),
                    Tok::Ident => want_operand = self.name(span)?,
                    _ => {
                        let found = format!("`{}`", &self.text[span.clone()]);
                        return Err(self.expected_operand(span, &found));
                    }
                }
            } else {
                match token.tok {
                    Tok::And => self.binary(Binary::And, span)?,
                    Tok::Or => self.binary(Binary::Or, span)?,
                    Tok::Implies => self.binary(Binary::Implies, span)?,
                    Tok::Iff => self.binary(Binary::Iff, span)?,
                    Tok::Ident if &self.text[span.clone()] == "U" => {
                        self.binary(Binary::Until, span)?
                    }
                    Tok::RParen => self.close(span)?,
                    _ => return Err(self.expected_operator(span)),
                }
                want_operand = token.tok != Tok::RParen;
            }
            self.pos += 1;
        }
    }

    /// A name in operand position. A run of `G`/`F`/`X` letters followed by the start
    /// of an operand is that many unary operators (`GF p`); any other name is a
    /// constant or a proposition. Returns whether an operand is still wanted.
    fn name(&mut self, span: Range<usize>) -> Result<bool, FormulaError> {
        let name = &self.text[span.clone()];
        if is_operator_run(name) && self.next_starts_operand() {
            for (k, letter) in name.bytes().enumerate() {
                let op = match letter {
                    b'G' => Unary::Always,
                    b'F' => Unary::Eventually,
                    _ => Unary::Next,
                };
                let at = span.start + k;
                self.ops.push(Op::Unary(op, at..at + 1));
            }
            return Ok(true);
        }
        let node = match name {
            "true" => Node::Const(true),
            "false" => Node::Const(false),
            _ => match self.symbols.lookup(name) {
                Some(prop) => Node::Prop(prop),
                None => return Err(unknown_proposition(name, span, self.symbols)),
            },
        };
        let id = self.add(node, span.clone(), 1);
        self.operands.push(Operand {
            id,
            outer: span,
            parens: false,
        });
        Ok(false)
    }

    /// Whether the token after the current one can begin an operand. `U` does not: in
    /// `F U q` it reads as until.
    fn next_starts_operand(&self) -> bool {
        let Some(next) = self.tokens.get(self.pos + 1) else {
            return false;
        };
        match next.tok {
            Tok::Ident => &self.text[next.span.clone()] != "U",
            Tok::LParen | Tok::Not | Tok::Always | Tok::Eventually | Tok::Next => true,
            _ => false,
        }
    }

    /// Push binary `op`, first reducing what binds at least as tightly.
    fn binary(&mut self, op: Binary, span: Range<usize>) -> Result<(), FormulaError> {
        while let Some(top) = self.ops.last() {
            let reduce = match top {
                Op::Paren(_) => false,
                Op::Unary(..) => true,
                Op::Binary(prev, _) => {
                    prev.precedence() > op.precedence()
                        || (prev.precedence() == op.precedence() && !op.right_assoc())
                }
            };
            if !reduce {
                break;
            }
            self.reduce()?;
        }
        self.ops.push(Op::Binary(op, span));
        Ok(())
    }

    /// A `)`: reduce back to its `(` and mark the operand as parenthesised.
    fn close(&mut self, span: Range<usize>) -> Result<(), FormulaError> {
        loop {
            match self.ops.last() {
                None => {
                    return Err(formula_error(
                        span,
                        "unmatched `)`; expected a binary operator or the end of the formula"
                            .to_string(),
                    ))
                }
                Some(Op::Paren(open)) => {
                    let start = open.start;
                    self.ops.pop();
                    let top = self.operands.last_mut().expect("an operand precedes `)`");
                    top.outer = start..span.end;
                    top.parens = true;
                    return Ok(());
                }
                Some(_) => self.reduce()?,
            }
        }
    }

    fn finish(mut self) -> Result<Ast, FormulaError> {
        while let Some(op) = self.ops.last() {
            if let Op::Paren(open) = op {
                return Err(formula_error(
                    open.clone(),
                    "unclosed `(`; expected `)` before the end of the formula".to_string(),
                ));
            }
            self.reduce()?;
        }
        let root = self.operands.pop().expect("a complete formula").id;
        Ok(Ast {
            nodes: self.nodes,
            spans: self.spans,
            root,
        })
    }

    /// Apply the operator on top of the stack to the operands it takes.
    fn reduce(&mut self) -> Result<(), FormulaError> {
        let op = self.ops.pop().expect("an operator to reduce");
        let right = self.operands.pop().expect("the operator's operand");
        let operand = match op {
            Op::Paren(_) => unreachable!("parentheses are removed by `close`"),
            Op::Unary(op, token) => {
                let node = match op {
                    Unary::Not => Node::Not(right.id),
                    Unary::Always => Node::Always(right.id),
                    Unary::Eventually => Node::Eventually(right.id),
                    Unary::Next => Node::Next(right.id),
                };
                let span = token.start..right.outer.end;
                let depth = self.depth_above(&[right.id], token)?;
                self.leaf_operand(node, span, depth)
            }
            Op::Binary(op, token) => {
                let left = self.operands.pop().expect("the operator's left operand");
                let span = left.outer.start..right.outer.end;
                let extends_chain = !left.parens
                    && matches!(
                        (op, &self.nodes[left.id]),
                        (Binary::And, Node::And(_)) | (Binary::Or, Node::Or(_))
                    );
                if extends_chain {
                    // `a & b & c`: add `c` to the node for `a & b`.
                    let depth = self
                        .depth_above(&[right.id], token)?
                        .max(self.depths[left.id]);
                    if let Node::And(items) | Node::Or(items) = &mut self.nodes[left.id] {
                        items.push(right.id);
                    }
                    self.spans[left.id] = span.clone();
                    self.depths[left.id] = depth;
                    Operand {
                        id: left.id,
                        outer: span,
                        parens: false,
                    }
                } else {
                    let (l, r) = (left.id, right.id);
                    let node = match op {
                        Binary::And => Node::And(vec![l, r]),
                        Binary::Or => Node::Or(vec![l, r]),
                        Binary::Implies => Node::Implies(l, r),
                        Binary::Iff => Node::Iff(l, r),
                        Binary::Until => Node::Until(l, r),
                    };
                    let depth = self.depth_above(&[l, r], token)?;
                    self.leaf_operand(node, span, depth)
                }
            }
        };
        self.operands.push(operand);
        Ok(())
    }

    /// Depth of a node over `children`, or the too-deep error at operator `token`.
    fn depth_above(&self, children: &[NodeId], token: Range<usize>) -> Result<usize, FormulaError> {
        let depth = 1 + children.iter().map(|&c| self.depths[c]).max().unwrap_or(0);
        if depth > MAX_FORMULA_DEPTH {
            return Err(too_deep(token));
        }
        Ok(depth)
    }

    fn add(&mut self, node: Node, span: Range<usize>, depth: usize) -> NodeId {
        self.nodes.push(node);
        self.spans.push(span);
        self.depths.push(depth);
        self.nodes.len() - 1
    }

    fn leaf_operand(&mut self, node: Node, span: Range<usize>, depth: usize) -> Operand {
        let id = self.add(node, span.clone(), depth);
        Operand {
            id,
            outer: span,
            parens: false,
        }
    }

    fn expected_operand(&self, span: Range<usize>, found: &str) -> FormulaError {
        formula_error(
            span,
            format!("expected a proposition, `(` or a unary operator, found {found}"),
        )
    }

    fn expected_operator(&self, span: Range<usize>) -> FormulaError {
        let inside = self.ops.iter().any(|op| matches!(op, Op::Paren(_)));
        let wanted = if inside {
            "`)`"
        } else {
            "the end of the formula"
        };
        let mut err = formula_error(
            span.clone(),
            format!(
                "expected a binary operator or {wanted}, found `{}`",
                &self.text[span]
            ),
        );
        err.help = Some("join formulas with &, |, ->, <-> or U".to_string());
        err
    }
}

/// Whether `name` is a run of temporal operator letters, like `GF`.
fn is_operator_run(name: &str) -> bool {
    name.bytes().all(|b| matches!(b, b'G' | b'F' | b'X'))
}

fn formula_error(span: Range<usize>, message: String) -> FormulaError {
    FormulaError {
        kind: ErrorKind::Formula,
        span,
        message,
        help: None,
    }
}

/// The error for more than [`MAX_FORMULA_DEPTH`] levels; shared with the conversion to
/// `BoolExpr`, which enforces the same bound.
pub(super) fn too_deep(span: Range<usize>) -> FormulaError {
    let mut err = formula_error(
        span,
        format!("formula nested too deeply (more than {MAX_FORMULA_DEPTH} levels)"),
    );
    err.kind = ErrorKind::Limit;
    err.help = Some("simplify the formula, e.g. drop double negations".to_string());
    err
}

fn unknown_proposition(name: &str, span: Range<usize>, symbols: &Symbols) -> FormulaError {
    // `Fp3` for `F p3`: operator letters glued to a declared name.
    let glued = (1..name.len())
        .find(|&k| is_operator_run(&name[..k]) && symbols.lookup(&name[k..]).is_some());
    let help = if let Some(k) = glued {
        format!(
            "did you mean `{} {}`? separate temporal operators from the proposition",
            &name[..k],
            &name[k..]
        )
    } else if let Some(near) = symbols.nearest(name) {
        format!("did you mean `{near}`?")
    } else if symbols.agent.is_empty() && symbols.env.is_empty() {
        "no propositions are declared".to_string()
    } else {
        format!(
            "declared propositions: agent [{}], environment [{}]",
            symbols.agent.join(", "),
            symbols.env.join(", ")
        )
    };
    FormulaError {
        kind: ErrorKind::UnknownProposition,
        span,
        message: format!("unknown proposition `{name}`"),
        help: Some(help),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn symbols() -> Symbols {
        Symbols {
            agent: ["p", "q", "E", "F", "G", "U", "alpha"]
                .map(String::from)
                .to_vec(),
            env: vec!["alarm".to_string()],
        }
    }

    /// The tree in prefix form, e.g. `(& (G p) q)`, to compare shapes.
    fn sexp(text: &str) -> String {
        let ast = parse(text, &symbols()).unwrap();
        show(&ast, ast.root)
    }

    fn show(ast: &Ast, id: NodeId) -> String {
        let s = &symbols();
        let kids = |ids: Vec<NodeId>| {
            ids.into_iter()
                .map(|c| show(ast, c))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let (op, kids) = match ast.node(id) {
            Node::Const(v) => return v.to_string(),
            Node::Prop(p) => return s.name(*p).to_string(),
            Node::Not(_) => ("!", kids(ast.children(id))),
            Node::Always(_) => ("G", kids(ast.children(id))),
            Node::Eventually(_) => ("F", kids(ast.children(id))),
            Node::Next(_) => ("X", kids(ast.children(id))),
            Node::And(_) => ("&", kids(ast.children(id))),
            Node::Or(_) => ("|", kids(ast.children(id))),
            Node::Implies(..) => ("->", kids(ast.children(id))),
            Node::Iff(..) => ("<->", kids(ast.children(id))),
            Node::Until(..) => ("U", kids(ast.children(id))),
        };
        format!("({op} {kids})")
    }

    fn err(text: &str) -> FormulaError {
        parse(text, &symbols()).unwrap_err()
    }

    #[test]
    fn precedence_and_associativity() {
        assert_eq!(sexp("!p & q"), "(& (! p) q)");
        assert_eq!(sexp("p | q & alarm"), "(| p (& q alarm))");
        assert_eq!(sexp("p -> q -> alarm"), "(-> p (-> q alarm))");
        assert_eq!(sexp("p <-> q -> alarm"), "(<-> p (-> q alarm))");
        assert_eq!(sexp("p U q U alarm"), "(U p (U q alarm))");
        assert_eq!(sexp("!p U q & alarm"), "(& (U (! p) q) alarm)");
        assert_eq!(sexp("G p -> F q"), "(-> (G p) (F q))");
        assert_eq!(sexp("p & q & alarm | p"), "(| (& p q alarm) p)");
        // Parentheses keep their own node; flat chains are one node.
        assert_eq!(sexp("(p & q) & alarm"), "(& (& p q) alarm)");
        assert_eq!(sexp("p & (q & alarm)"), "(& p (& q alarm))");
        assert_eq!(sexp("true | false"), "(| true false)");
    }

    #[test]
    fn operator_letters_versus_propositions() {
        assert_eq!(sexp("GF F"), "(G (F F))");
        assert_eq!(sexp("G F"), "(G F)");
        assert_eq!(sexp("F G"), "(F G)");
        assert_eq!(sexp("G F & F E"), "(& (G F) (F E))");
        assert_eq!(sexp("GFX(p)"), "(G (F (X p)))");
        assert_eq!(sexp("FG !p"), "(F (G (! p)))");
        assert_eq!(sexp("G | F"), "(| G F)");
        assert_eq!(sexp("F U p"), "(U F p)");
        assert_eq!(sexp("!U"), "(! U)");
        assert_eq!(sexp("[]<>p"), "(G (F p))");
    }

    #[test]
    fn spans_cover_the_subformula_without_outer_parentheses() {
        let text = "G (p & q) & ( F alarm )";
        let ast = parse(text, &symbols()).unwrap();
        let Node::And(items) = ast.node(ast.root) else {
            panic!("{:?}", ast.node(ast.root))
        };
        assert_eq!(ast.span(ast.root), 0..text.len());
        assert_eq!(&text[ast.span(items[0])], "G (p & q)");
        assert_eq!(&text[ast.span(items[1])], "F alarm");
        let Node::Always(inner) = ast.node(items[0]) else {
            panic!()
        };
        assert_eq!(&text[ast.span(*inner)], "p & q");
    }

    #[test]
    fn syntax_errors_point_at_the_problem() {
        let e = err("");
        assert_eq!((e.kind.clone(), e.span.clone()), (ErrorKind::Formula, 0..0));
        assert!(e.message.contains("expected a formula"), "{}", e.message);
        assert_eq!(err("   ").span, 0..3);

        let e = err("p &");
        assert_eq!(e.span, 3..3);
        assert_eq!(
            e.message,
            "expected a proposition, `(` or a unary operator, found the end of the formula"
        );
        let e = err("(p & q");
        assert_eq!(e.span, 0..1);
        assert!(e.message.starts_with("unclosed `(`"), "{}", e.message);
        let e = err("p & q)");
        assert_eq!(e.span, 5..6);
        assert!(e.message.starts_with("unmatched `)`"), "{}", e.message);
        let e = err("p q");
        assert_eq!(e.span, 2..3);
        assert_eq!(
            e.message,
            "expected a binary operator or the end of the formula, found `q`"
        );
        let e = err("(p q)");
        assert!(e.message.contains("or `)`"), "{}", e.message);
        assert_eq!(err("p & & q").span, 4..5);
        assert_eq!(err("()").span, 1..2);
        assert_eq!(err("G p ★").span, 4..7);
        assert_eq!(err("p &\u{0}").span, 3..4);
    }

    #[test]
    fn unknown_propositions_suggest_a_name() {
        let e = err("G !alpa");
        assert_eq!(e.kind, ErrorKind::UnknownProposition);
        assert_eq!(e.span, 3..7);
        assert_eq!(e.message, "unknown proposition `alpa`");
        assert_eq!(e.help.as_deref(), Some("did you mean `alpha`?"));

        let e = err("Falarm");
        assert_eq!(e.span, 0..6);
        assert!(e.help.unwrap().contains("`F alarm`"));

        let e = err("p & zzzzzzzz");
        assert_eq!(e.span, 4..12);
        assert_eq!(
            e.help.as_deref(),
            Some("declared propositions: agent [p, q, E, F, G, U, alpha], environment [alarm]")
        );
    }

    #[test]
    fn deep_parentheses_parse_without_recursion() {
        let n = 100_000;
        let text = format!("{}p{}", "(".repeat(n), ")".repeat(n));
        let ast = parse(&text, &symbols()).unwrap();
        assert_eq!(ast.node(ast.root), &Node::Prop(Prop::Agent(0)));
        assert_eq!(ast.span(ast.root), n..n + 1);
    }

    #[test]
    fn deep_operators_are_rejected() {
        let text = format!("{}p", "!".repeat(100_000));
        let e = err(&text);
        assert_eq!(e.kind, ErrorKind::Limit);
        assert_eq!(
            e.message,
            "formula nested too deeply (more than 256 levels)"
        );
        // The 257th operator counting from the proposition.
        assert_eq!(e.span, 100_000 - 256..100_000 - 255);

        let nested = format!("{}p{}", "(p & ".repeat(10_000), ")".repeat(10_000));
        assert_eq!(err(&nested).message, e.message);
        // Exactly at the limit is fine; a long flat chain is not deep.
        assert!(parse(&format!("{}p", "!".repeat(255)), &symbols()).is_ok());
        assert!(parse(&vec!["p"; 100_000].join(" | "), &symbols()).is_ok());
    }

    #[test]
    fn arbitrary_token_soup_never_panics() {
        let pieces = [
            "p", "q", "G", "F", "X", "GF", "U", "(", ")", "!", "&", "|", "->", "<->", "true", "□",
            "◇", "¬", "zz", " ",
        ];
        let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..20_000 {
            let mut text = String::new();
            for _ in 0..(seed % 12) {
                seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
                text.push_str(pieces[(seed >> 33) as usize % pieces.len()]);
                text.push(' ');
            }
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            if let Err(e) = parse(&text, &symbols()) {
                assert!(e.span.end <= text.len() && text.is_char_boundary(e.span.start));
            }
        }
    }
}
