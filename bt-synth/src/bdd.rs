//! Reduced ordered binary decision diagrams (ROBDDs) over at most 128 variables.
//!
//! The symbolic game solver represents sets of positions and transition relations as
//! Boolean functions and calls `and`, `or`, `imp_forall` and `compose` millions of times
//! on small diagrams, so the manager is built for that: nodes live in one flat vector
//! and are hash-consed through an open-addressing unique table, which makes every
//! function canonical (equal functions have equal handles, so equality is `==`), and
//! every recursive operation memoizes through a fixed-size direct-mapped computed
//! table that is never consulted for correctness, only for speed. Hashing is a
//! multiply-shift written inline: std's SipHash would dominate these inner loops.
//!
//! There are no complement edges (negation is a cached recursive operation) and no
//! garbage collection: nodes live as long as the manager. A caller that builds much
//! garbage starts a new manager.
//!
//! Node ids depend only on the sequence of calls: no table is ever iterated in hash
//! order, and a cache miss recomputes a result whose nodes all exist already, so even
//! the state of the caches does not change which ids new nodes get.

// A general-purpose manager: the symbolic solver uses part of its API so far, the tests
// all of it.
#![allow(dead_code)]

use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

/// A variable index, 0 = top of the order (smaller index = closer to the root).
pub(crate) type Var = u32;

/// Most variables a manager may have (a [`VarSet`] is one `u128`).
pub(crate) const MAX_VARS: u32 = 128;

/// A set of variables (at most 128 variables in a manager).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub(crate) struct VarSet(pub u128);

impl VarSet {
    /// The empty set.
    pub(crate) const EMPTY: VarSet = VarSet(0);

    /// The set `{v}`.
    #[inline]
    pub(crate) fn single(v: Var) -> VarSet {
        debug_assert!(v < MAX_VARS, "variable {v} out of range");
        VarSet(1u128 << v)
    }

    /// Whether `v` is in the set.
    #[inline]
    pub(crate) fn contains(self, v: Var) -> bool {
        v < MAX_VARS && (self.0 >> v) & 1 == 1
    }

    /// The set with `v` added.
    #[inline]
    pub(crate) fn with(self, v: Var) -> VarSet {
        debug_assert!(v < MAX_VARS, "variable {v} out of range");
        VarSet(self.0 | 1u128 << v)
    }

    /// The set with `v` removed.
    #[inline]
    pub(crate) fn without(self, v: Var) -> VarSet {
        debug_assert!(v < MAX_VARS, "variable {v} out of range");
        VarSet(self.0 & !(1u128 << v))
    }

    /// The variables in either set.
    #[inline]
    pub(crate) fn union(self, other: VarSet) -> VarSet {
        VarSet(self.0 | other.0)
    }

    /// The variables in both sets.
    #[inline]
    pub(crate) fn intersection(self, other: VarSet) -> VarSet {
        VarSet(self.0 & other.0)
    }

    /// The variables of `self` not in `other`.
    #[inline]
    pub(crate) fn difference(self, other: VarSet) -> VarSet {
        VarSet(self.0 & !other.0)
    }

    /// Whether the set has no variable.
    #[inline]
    pub(crate) fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Number of variables in the set.
    #[inline]
    pub(crate) fn len(self) -> u32 {
        self.0.count_ones()
    }

    /// The variables, ascending.
    #[inline]
    pub(crate) fn iter(self) -> VarSetIter {
        VarSetIter(self.0)
    }
}

impl FromIterator<Var> for VarSet {
    fn from_iter<I: IntoIterator<Item = Var>>(iter: I) -> VarSet {
        iter.into_iter().fold(VarSet::EMPTY, VarSet::with)
    }
}

impl IntoIterator for VarSet {
    type Item = Var;
    type IntoIter = VarSetIter;
    fn into_iter(self) -> VarSetIter {
        self.iter()
    }
}

/// The variables of a [`VarSet`], ascending.
#[derive(Clone, Debug)]
pub(crate) struct VarSetIter(u128);

impl Iterator for VarSetIter {
    type Item = Var;
    #[inline]
    fn next(&mut self) -> Option<Var> {
        if self.0 == 0 {
            return None;
        }
        let v = self.0.trailing_zeros();
        self.0 &= self.0 - 1;
        Some(v)
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = self.0.count_ones() as usize;
        (n, Some(n))
    }
}

impl ExactSizeIterator for VarSetIter {}

/// A function, as a node of its manager (canonical: equal functions have equal handles).
///
/// A handle means something only in the manager that made it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct Bdd(u32);

impl Bdd {
    /// The constant false.
    pub(crate) const FALSE: Bdd = Bdd(0);
    /// The constant true.
    pub(crate) const TRUE: Bdd = Bdd(1);

    /// Whether this is one of the two constants.
    #[inline]
    pub(crate) fn is_const(self) -> bool {
        self.0 < 2
    }

    /// Whether this is the constant false.
    #[inline]
    pub(crate) fn is_false(self) -> bool {
        self.0 == 0
    }

    /// Whether this is the constant true.
    #[inline]
    pub(crate) fn is_true(self) -> bool {
        self.0 == 1
    }

    /// The node's index in its manager (0 and 1 are the constants, others are below
    /// [`Bdds::len`]), for callers that keep side tables per node.
    #[inline]
    pub(crate) fn index(self) -> u32 {
        self.0
    }
}

/// The variable of the terminals: below every real variable, so that the top variable
/// of several operands is a plain `min`.
const TERMINAL_VAR: u32 = u32::MAX;

#[derive(Clone, Copy, Debug)]
struct Node {
    var: u32,
    lo: Bdd,
    hi: Bdd,
}

const K1: u64 = 0x9E37_79B9_7F4A_7C15;
const K2: u64 = 0xC2B2_AE3D_27D4_EB4F;

/// A multiply-shift hash of a triple: the caller takes the *top* bits, which depend on
/// every input bit.
#[inline]
fn hash3(a: u32, b: u32, c: u32) -> u64 {
    let x = (u64::from(a) | u64::from(b) << 32).wrapping_mul(K1);
    (x ^ u64::from(c)).wrapping_mul(K2)
}

/// An Fx-style hasher for maps keyed by node ids and small integers (SipHash would
/// dominate the solvers' inner loops; the keys are not attacker-chosen).
#[derive(Default, Clone, Copy)]
pub(crate) struct FxHasher(u64);

impl FxHasher {
    #[inline]
    fn add(&mut self, w: u64) {
        self.0 = (self.0.rotate_left(5) ^ w).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

impl Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.add(u64::from(b));
        }
    }
    fn write_u32(&mut self, i: u32) {
        self.add(u64::from(i));
    }
    fn write_u64(&mut self, i: u64) {
        self.add(i);
    }
    fn write_u128(&mut self, i: u128) {
        self.add(i as u64);
        self.add((i >> 64) as u64);
    }
    fn write_usize(&mut self, i: usize) {
        self.add(i as u64);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

type FxBuild = BuildHasherDefault<FxHasher>;
/// A map with [`FxHasher`].
pub(crate) type FxMap<K, V> = HashMap<K, V, FxBuild>;
type FxSet<K> = HashSet<K, FxBuild>;

/// Smallest and largest computed tables (entries); between them a table has about one
/// entry per node.
const MIN_CACHE_BITS: u32 = 10;
const MAX_CACHE_BITS: u32 = 20;
/// The unique table starts with this many slots (it grows at half load).
const MIN_UNIQUE_BITS: u32 = 10;
/// Interned variable sets before the quantifier cache is reset (its keys are their ids).
const MAX_VARSETS: usize = 1 << 16;

/// A lossy direct-mapped computed table from key triples to results.
///
/// Slot `[a, b, c, r]`; all-zero slots are empty, which no lookup can match since every
/// lookup has a non-constant first key (`a >= 2`): constants are terminal cases.
struct Cache {
    slots: Vec<[u32; 4]>,
    shift: u32,
}

impl Cache {
    fn new(bits: u32) -> Cache {
        Cache {
            // All zeros: allocated zeroed, so untouched pages cost nothing.
            slots: vec![[0; 4]; 1 << bits],
            shift: 64 - bits,
        }
    }

    #[inline]
    fn index(&self, a: u32, b: u32, c: u32) -> usize {
        (hash3(a, b, c) >> self.shift) as usize
    }

    #[inline]
    fn get(&self, a: u32, b: u32, c: u32) -> Option<Bdd> {
        debug_assert!(a >= 2);
        let s = self.slots[self.index(a, b, c)];
        if s[0] == a && s[1] == b && s[2] == c {
            Some(Bdd(s[3]))
        } else {
            None
        }
    }

    #[inline]
    fn put(&mut self, a: u32, b: u32, c: u32, r: Bdd) {
        let i = self.index(a, b, c);
        self.slots[i] = [a, b, c, r.0];
    }

    /// Doubles the table, keeping the entries (they stay valid: nodes are never freed).
    #[cold]
    fn grow(&mut self) {
        let bits = 64 - self.shift + 1;
        let old = std::mem::replace(self, Cache::new(bits));
        for s in old.slots {
            if s[0] != 0 {
                self.put(s[0], s[1], s[2], Bdd(s[3]));
            }
        }
    }
}

/// Operation codes of the apply cache (its third key).
const OP_AND: u32 = 0;
const OP_OR: u32 = 1;
const OP_XOR: u32 = 2;
const OP_AND_NOT: u32 = 3;
const OP_IMP: u32 = 4;
const OP_NOT: u32 = 5;

/// Operation codes of the quantifier cache: its third key is `param << 3 | op`, the
/// parameter being an interned variable set's id (or `2 * var + value` for restrict).
const Q_EXISTS: u32 = 0;
const Q_FORALL: u32 = 1;
const Q_AND_EXISTS: u32 = 2;
const Q_IMP_FORALL: u32 = 3;
const Q_RESTRICT: u32 = 4;

/// A variable set prepared for a quantifier: its bits, its last variable (nodes below
/// it are unchanged) and its id in the quantifier cache.
#[derive(Clone, Copy)]
struct Quant {
    vs: u128,
    last: u32,
    id: u32,
}

impl Quant {
    #[inline]
    fn key(self, op: u32) -> u32 {
        self.id << 3 | op
    }
}

/// A cube as (care mask, values): variable `v` is a literal iff bit `v` of the mask is
/// set, positive iff bit `v` of the values is set too.
pub(crate) type Cube = (u128, u128);

/// The manager: owns the nodes of all its functions, and the caches.
pub(crate) struct Bdds {
    nvars: u32,
    /// Index 0 is FALSE, 1 is TRUE; every other node has `lo != hi` and a variable
    /// smaller than its children's.
    nodes: Vec<Node>,
    /// Open addressing, linear probing: `[var, lo, hi, id]`, `id == 0` empty. The key
    /// is stored in the slot so that a probe touches no other memory.
    unique: Vec<[u32; 4]>,
    unique_shift: u32,
    /// Node count at which the computed tables double next.
    cache_limit: usize,
    apply_cache: Cache,
    ite_cache: Cache,
    quant_cache: Cache,
    /// Memo of the current `compose` call, keyed `(node, epoch, 0)`: bumping the epoch
    /// empties it without touching memory.
    compose_cache: Cache,
    compose_epoch: u32,
    varset_ids: FxMap<u128, u32>,
    /// The node of each variable once made (FALSE before): `compose` asks for them
    /// at every node, and a probe of the unique table costs more than this lookup.
    var_nodes: Vec<Bdd>,
    /// The last interned set, as solvers quantify the same set over and over.
    last_varset: Option<(u128, u32)>,
}

impl std::fmt::Debug for Bdds {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Bdds")
            .field("nvars", &self.nvars)
            .field("nodes", &self.nodes.len())
            .finish_non_exhaustive()
    }
}

#[allow(clippy::len_without_is_empty)] // A manager always has its two terminals.
impl Bdds {
    /// A manager for variables `0..nvars`. Panics in debug builds if `nvars > 128`:
    /// callers check.
    pub(crate) fn new(nvars: u32) -> Bdds {
        debug_assert!(nvars <= MAX_VARS, "{nvars} variables, at most {MAX_VARS}");
        let terminal = |b| Node {
            var: TERMINAL_VAR,
            lo: b,
            hi: b,
        };
        Bdds {
            nvars,
            nodes: vec![terminal(Bdd::FALSE), terminal(Bdd::TRUE)],
            unique: vec![[0; 4]; 1 << MIN_UNIQUE_BITS],
            unique_shift: 64 - MIN_UNIQUE_BITS,
            cache_limit: 1 << MIN_CACHE_BITS,
            apply_cache: Cache::new(MIN_CACHE_BITS),
            ite_cache: Cache::new(MIN_CACHE_BITS),
            quant_cache: Cache::new(MIN_CACHE_BITS),
            compose_cache: Cache::new(MIN_CACHE_BITS),
            compose_epoch: 1,
            varset_ids: FxMap::default(),
            var_nodes: vec![Bdd::FALSE; nvars.min(MAX_VARS) as usize],
            last_varset: None,
        }
    }

    /// Number of variables of the manager.
    pub(crate) fn num_vars(&self) -> u32 {
        self.nvars
    }

    /// Total nodes allocated in the manager, the two terminals included.
    pub(crate) fn len(&self) -> usize {
        self.nodes.len()
    }

    /// The top variable and the low (variable false) and high (variable true)
    /// cofactors of `a`, or `None` for a constant.
    pub(crate) fn node(&self, a: Bdd) -> Option<(Var, Bdd, Bdd)> {
        if a.is_const() {
            None
        } else {
            let n = self.nodes[a.0 as usize];
            Some((n.var, n.lo, n.hi))
        }
    }

    #[inline]
    fn at(&self, a: Bdd) -> Node {
        self.nodes[a.0 as usize]
    }

    /// The node `if var then hi else lo`, made unique; `lo` and `hi` must have
    /// variables below `var`.
    #[inline]
    fn mk(&mut self, var: u32, lo: Bdd, hi: Bdd) -> Bdd {
        if lo == hi {
            return lo;
        }
        debug_assert!(var < self.at(lo).var && var < self.at(hi).var);
        let mask = self.unique.len() - 1;
        let mut i = (hash3(var, lo.0, hi.0) >> self.unique_shift) as usize;
        loop {
            let s = self.unique[i];
            if s[3] == 0 {
                break;
            }
            if s[0] == var && s[1] == lo.0 && s[2] == hi.0 {
                return Bdd(s[3]);
            }
            i = (i + 1) & mask;
        }
        let id = u32::try_from(self.nodes.len())
            .ok()
            .filter(|&id| id < u32::MAX)
            .expect("BDD manager: more than 2^32 - 1 nodes");
        self.nodes.push(Node { var, lo, hi });
        self.unique[i] = [var, lo.0, hi.0, id];
        if self.nodes.len() * 2 > self.unique.len() {
            self.grow_unique();
        }
        if self.nodes.len() > self.cache_limit {
            self.grow_caches();
        }
        Bdd(id)
    }

    #[cold]
    #[inline(never)]
    fn grow_unique(&mut self) {
        let bits = 64 - self.unique_shift + 1;
        self.unique = vec![[0; 4]; 1 << bits];
        self.unique_shift = 64 - bits;
        let mask = self.unique.len() - 1;
        for (id, n) in self.nodes.iter().enumerate().skip(2) {
            let mut i = (hash3(n.var, n.lo.0, n.hi.0) >> self.unique_shift) as usize;
            while self.unique[i][3] != 0 {
                i = (i + 1) & mask;
            }
            self.unique[i] = [n.var, n.lo.0, n.hi.0, id as u32];
        }
    }

    #[cold]
    #[inline(never)]
    fn grow_caches(&mut self) {
        if self.apply_cache.shift > 64 - MAX_CACHE_BITS {
            self.apply_cache.grow();
            self.ite_cache.grow();
            self.quant_cache.grow();
            self.compose_cache.grow();
            self.cache_limit *= 2;
        } else {
            self.cache_limit = usize::MAX;
        }
    }

    /// Drop all operation caches (keeps nodes), for memory control: the tables are
    /// reallocated zeroed, which gives their pages back until they are used again.
    pub(crate) fn clear_caches(&mut self) {
        let bits = 64 - self.apply_cache.shift;
        self.apply_cache = Cache::new(bits);
        self.ite_cache = Cache::new(bits);
        self.quant_cache = Cache::new(bits);
        self.compose_cache = Cache::new(bits);
        self.compose_epoch = 1;
        self.varset_ids = FxMap::default();
        self.last_varset = None;
    }

    /// The function "v".
    #[inline]
    pub(crate) fn var(&mut self, v: Var) -> Bdd {
        debug_assert!(v < self.nvars, "variable {v} of {}", self.nvars);
        match self.var_nodes.get(v as usize) {
            Some(&x) if !x.is_false() => x,
            _ => {
                let x = self.mk(v, Bdd::FALSE, Bdd::TRUE);
                if let Some(slot) = self.var_nodes.get_mut(v as usize) {
                    *slot = x;
                }
                x
            }
        }
    }

    /// The function "!v".
    #[inline]
    pub(crate) fn nvar(&mut self, v: Var) -> Bdd {
        debug_assert!(v < self.nvars, "variable {v} of {}", self.nvars);
        self.mk(v, Bdd::TRUE, Bdd::FALSE)
    }

    /// The literal `v` if `value`, else `!v`.
    #[inline]
    pub(crate) fn lit(&mut self, v: Var, value: bool) -> Bdd {
        if value {
            self.var(v)
        } else {
            self.nvar(v)
        }
    }

    /// Negation.
    pub(crate) fn not(&mut self, a: Bdd) -> Bdd {
        if a.is_const() {
            return Bdd(a.0 ^ 1);
        }
        if let Some(r) = self.apply_cache.get(a.0, 0, OP_NOT) {
            return r;
        }
        let n = self.at(a);
        let lo = self.not(n.lo);
        let hi = self.not(n.hi);
        let r = self.mk(n.var, lo, hi);
        self.apply_cache.put(a.0, 0, OP_NOT, r);
        r
    }

    /// Conjunction.
    #[inline]
    pub(crate) fn and(&mut self, a: Bdd, b: Bdd) -> Bdd {
        self.apply::<OP_AND>(a, b)
    }

    /// Disjunction.
    #[inline]
    pub(crate) fn or(&mut self, a: Bdd, b: Bdd) -> Bdd {
        self.apply::<OP_OR>(a, b)
    }

    /// Exclusive or.
    #[inline]
    pub(crate) fn xor(&mut self, a: Bdd, b: Bdd) -> Bdd {
        self.apply::<OP_XOR>(a, b)
    }

    /// Implication `a -> b`.
    #[inline]
    pub(crate) fn imp(&mut self, a: Bdd, b: Bdd) -> Bdd {
        self.apply::<OP_IMP>(a, b)
    }

    /// Equivalence `a <-> b`.
    #[inline]
    pub(crate) fn iff(&mut self, a: Bdd, b: Bdd) -> Bdd {
        let x = self.xor(a, b);
        self.not(x)
    }

    /// `a & !b`.
    #[inline]
    pub(crate) fn and_not(&mut self, a: Bdd, b: Bdd) -> Bdd {
        self.apply::<OP_AND_NOT>(a, b)
    }

    /// Whether `a` implies `b` (`a <= b` as sets); builds `a & !b`.
    pub(crate) fn implies(&mut self, a: Bdd, b: Bdd) -> bool {
        self.and_not(a, b).is_false()
    }

    /// The result of a binary operation when an operand is a constant or both are the
    /// same node.
    #[inline]
    fn terminal<const OP: u32>(&mut self, a: Bdd, b: Bdd) -> Option<Bdd> {
        let (f, t) = (Bdd::FALSE, Bdd::TRUE);
        match OP {
            OP_AND => {
                if a == f || b == f {
                    Some(f)
                } else if a == t || a == b {
                    Some(b)
                } else if b == t {
                    Some(a)
                } else {
                    None
                }
            }
            OP_OR => {
                if a == t || b == t {
                    Some(t)
                } else if a == f || a == b {
                    Some(b)
                } else if b == f {
                    Some(a)
                } else {
                    None
                }
            }
            OP_XOR => {
                if a == b {
                    Some(f)
                } else if a == f {
                    Some(b)
                } else if b == f {
                    Some(a)
                } else if a == t {
                    Some(self.not(b))
                } else if b == t {
                    Some(self.not(a))
                } else {
                    None
                }
            }
            OP_AND_NOT => {
                if a == f || b == t || a == b {
                    Some(f)
                } else if b == f {
                    Some(a)
                } else if a == t {
                    Some(self.not(b))
                } else {
                    None
                }
            }
            OP_IMP => {
                if a == f || b == t || a == b {
                    Some(t)
                } else if a == t {
                    Some(b)
                } else if b == f {
                    Some(self.not(a))
                } else {
                    None
                }
            }
            _ => unreachable!(),
        }
    }

    /// A binary operation by Shannon expansion on the top variable (one copy per
    /// operation, so that the terminal cases compile to straight-line code).
    fn apply<const OP: u32>(&mut self, a: Bdd, b: Bdd) -> Bdd {
        if let Some(r) = self.terminal::<OP>(a, b) {
            return r;
        }
        // Commutative operations share one cache entry for both operand orders.
        let (a, b) = if matches!(OP, OP_AND | OP_OR | OP_XOR) && a > b {
            (b, a)
        } else {
            (a, b)
        };
        if let Some(r) = self.apply_cache.get(a.0, b.0, OP) {
            return r;
        }
        let (na, nb) = (self.at(a), self.at(b));
        let v = na.var.min(nb.var);
        let (a0, a1) = if na.var == v { (na.lo, na.hi) } else { (a, a) };
        let (b0, b1) = if nb.var == v { (nb.lo, nb.hi) } else { (b, b) };
        let lo = self.apply::<OP>(a0, b0);
        let hi = self.apply::<OP>(a1, b1);
        let r = self.mk(v, lo, hi);
        self.apply_cache.put(a.0, b.0, OP, r);
        r
    }

    /// If-then-else: `(f & g) | (!f & h)`.
    pub(crate) fn ite(&mut self, f: Bdd, g: Bdd, h: Bdd) -> Bdd {
        if f.is_true() {
            return g;
        }
        if f.is_false() {
            return h;
        }
        // Where f holds, g's value at f is true; where it does not, h's is false.
        let g = if g == f { Bdd::TRUE } else { g };
        let h = if h == f { Bdd::FALSE } else { h };
        if g == h {
            return g;
        }
        // Two-operand cases go to the (better shared) apply cache.
        if g.is_true() {
            return if h.is_false() { f } else { self.or(f, h) };
        }
        if g.is_false() {
            return if h.is_true() {
                self.not(f)
            } else {
                self.and_not(h, f)
            };
        }
        if h.is_false() {
            return self.and(f, g);
        }
        if h.is_true() {
            return self.imp(f, g);
        }
        let (nf, ng, nh) = (self.at(f), self.at(g), self.at(h));
        // `compose` mostly asks for ite(v, g, h) with g and h below v: one node.
        if nf.lo.is_false() && nf.hi.is_true() && nf.var < ng.var && nf.var < nh.var {
            return self.mk(nf.var, h, g);
        }
        if let Some(r) = self.ite_cache.get(f.0, g.0, h.0) {
            return r;
        }
        let v = nf.var.min(ng.var).min(nh.var);
        let cof = |n: Node, x: Bdd| if n.var == v { (n.lo, n.hi) } else { (x, x) };
        let (f0, f1) = cof(nf, f);
        let (g0, g1) = cof(ng, g);
        let (h0, h1) = cof(nh, h);
        let lo = self.ite(f0, g0, h0);
        let hi = self.ite(f1, g1, h1);
        let r = self.mk(v, lo, hi);
        self.ite_cache.put(f.0, g.0, h.0, r);
        r
    }

    /// The conjunction of the literals `(v, value)`; FALSE if a variable appears with
    /// both values.
    pub(crate) fn cube(&mut self, lits: &[(Var, bool)]) -> Bdd {
        let (mut pos, mut neg) = (0u128, 0u128);
        for &(v, value) in lits {
            debug_assert!(v < self.nvars, "variable {v} of {}", self.nvars);
            if value {
                pos |= 1 << v;
            } else {
                neg |= 1 << v;
            }
        }
        if pos & neg != 0 {
            return Bdd::FALSE;
        }
        self.cube_of(pos | neg, pos)
    }

    /// The conjunction of the literals of a cube given as (care mask, values).
    pub(crate) fn cube_of(&mut self, care: u128, values: u128) -> Bdd {
        // Bottom-up, from the last variable, so that each step is one node.
        let mut r = Bdd::TRUE;
        let mut rest = care;
        while rest != 0 {
            let v = 127 - rest.leading_zeros();
            rest &= !(1u128 << v);
            r = if (values >> v) & 1 == 1 {
                self.mk(v, Bdd::FALSE, r)
            } else {
                self.mk(v, r, Bdd::FALSE)
            };
        }
        r
    }

    /// Prepares `vars` for a quantifier, or `None` if it is empty.
    fn quant(&mut self, vars: VarSet) -> Option<Quant> {
        let vs = vars.0;
        if vs == 0 {
            return None;
        }
        let last = 127 - vs.leading_zeros();
        let id = match self.last_varset {
            Some((s, id)) if s == vs => id,
            _ => {
                let id = match self.varset_ids.get(&vs) {
                    Some(&id) => id,
                    None => {
                        if self.varset_ids.len() >= MAX_VARSETS {
                            // The ids are quantifier cache keys: reset both together.
                            self.clear_caches();
                        }
                        let id = self.varset_ids.len() as u32;
                        self.varset_ids.insert(vs, id);
                        id
                    }
                };
                self.last_varset = Some((vs, id));
                id
            }
        };
        Some(Quant { vs, last, id })
    }

    /// Existential quantification of `vars`.
    pub(crate) fn exists(&mut self, a: Bdd, vars: VarSet) -> Bdd {
        match self.quant(vars) {
            None => a,
            Some(q) => self.quant_rec::<true>(a, q),
        }
    }

    /// Universal quantification of `vars`.
    pub(crate) fn forall(&mut self, a: Bdd, vars: VarSet) -> Bdd {
        match self.quant(vars) {
            None => a,
            Some(q) => self.quant_rec::<false>(a, q),
        }
    }

    /// Exists if `EX`, else forall.
    fn quant_rec<const EX: bool>(&mut self, a: Bdd, q: Quant) -> Bdd {
        if a.is_const() {
            return a;
        }
        let n = self.at(a);
        if n.var > q.last {
            return a;
        }
        let key = q.key(if EX { Q_EXISTS } else { Q_FORALL });
        if let Some(r) = self.quant_cache.get(a.0, 0, key) {
            return r;
        }
        let lo = self.quant_rec::<EX>(n.lo, q);
        let r = if (q.vs >> n.var) & 1 == 1 {
            let absorbing = if EX { Bdd::TRUE } else { Bdd::FALSE };
            if lo == absorbing {
                lo
            } else {
                let hi = self.quant_rec::<EX>(n.hi, q);
                if EX {
                    self.or(lo, hi)
                } else {
                    self.and(lo, hi)
                }
            }
        } else {
            let hi = self.quant_rec::<EX>(n.hi, q);
            self.mk(n.var, lo, hi)
        };
        self.quant_cache.put(a.0, 0, key, r);
        r
    }

    /// `exists vars. (a & b)`, without building `a & b` (relational product).
    pub(crate) fn and_exists(&mut self, a: Bdd, b: Bdd, vars: VarSet) -> Bdd {
        match self.quant(vars) {
            None => self.and(a, b),
            Some(q) => self.and_exists_rec(a, b, q),
        }
    }

    fn and_exists_rec(&mut self, a: Bdd, b: Bdd, q: Quant) -> Bdd {
        if a.is_false() || b.is_false() {
            return Bdd::FALSE;
        }
        if a.is_true() {
            return self.quant_rec::<true>(b, q);
        }
        if b.is_true() || a == b {
            return self.quant_rec::<true>(a, q);
        }
        let (a, b) = if a > b { (b, a) } else { (a, b) };
        let (na, nb) = (self.at(a), self.at(b));
        let v = na.var.min(nb.var);
        if v > q.last {
            return self.and(a, b);
        }
        let key = q.key(Q_AND_EXISTS);
        if let Some(r) = self.quant_cache.get(a.0, b.0, key) {
            return r;
        }
        let (a0, a1) = if na.var == v { (na.lo, na.hi) } else { (a, a) };
        let (b0, b1) = if nb.var == v { (nb.lo, nb.hi) } else { (b, b) };
        let lo = self.and_exists_rec(a0, b0, q);
        let r = if (q.vs >> v) & 1 == 1 {
            if lo.is_true() {
                lo
            } else {
                let hi = self.and_exists_rec(a1, b1, q);
                self.or(lo, hi)
            }
        } else {
            let hi = self.and_exists_rec(a1, b1, q);
            self.mk(v, lo, hi)
        };
        self.quant_cache.put(a.0, b.0, key, r);
        r
    }

    /// `forall vars. (a -> b)` (i.e. `!exists vars. (a & !b)`), without building the
    /// implication.
    pub(crate) fn imp_forall(&mut self, a: Bdd, b: Bdd, vars: VarSet) -> Bdd {
        match self.quant(vars) {
            None => self.imp(a, b),
            Some(q) => self.imp_forall_rec(a, b, q),
        }
    }

    fn imp_forall_rec(&mut self, a: Bdd, b: Bdd, q: Quant) -> Bdd {
        if a.is_false() || b.is_true() || a == b {
            return Bdd::TRUE;
        }
        if a.is_true() {
            return self.quant_rec::<false>(b, q);
        }
        if b.is_false() {
            let e = self.quant_rec::<true>(a, q);
            return self.not(e);
        }
        let (na, nb) = (self.at(a), self.at(b));
        let v = na.var.min(nb.var);
        if v > q.last {
            return self.imp(a, b);
        }
        let key = q.key(Q_IMP_FORALL);
        if let Some(r) = self.quant_cache.get(a.0, b.0, key) {
            return r;
        }
        let (a0, a1) = if na.var == v { (na.lo, na.hi) } else { (a, a) };
        let (b0, b1) = if nb.var == v { (nb.lo, nb.hi) } else { (b, b) };
        let lo = self.imp_forall_rec(a0, b0, q);
        let r = if (q.vs >> v) & 1 == 1 {
            if lo.is_false() {
                lo
            } else {
                let hi = self.imp_forall_rec(a1, b1, q);
                self.and(lo, hi)
            }
        } else {
            let hi = self.imp_forall_rec(a1, b1, q);
            self.mk(v, lo, hi)
        };
        self.quant_cache.put(a.0, b.0, key, r);
        r
    }

    /// The cofactor of `a` with variable `v` fixed to `value`.
    pub(crate) fn restrict(&mut self, a: Bdd, v: Var, value: bool) -> Bdd {
        debug_assert!(v < MAX_VARS, "variable {v} out of range");
        let key = (v * 2 + u32::from(value)) << 3 | Q_RESTRICT;
        self.restrict_rec(a, v, value, key)
    }

    fn restrict_rec(&mut self, a: Bdd, v: Var, value: bool, key: u32) -> Bdd {
        if a.is_const() {
            return a;
        }
        let n = self.at(a);
        if n.var > v {
            return a;
        }
        if n.var == v {
            return if value { n.hi } else { n.lo };
        }
        if let Some(r) = self.quant_cache.get(a.0, 0, key) {
            return r;
        }
        let lo = self.restrict_rec(n.lo, v, value, key);
        let hi = self.restrict_rec(n.hi, v, value, key);
        let r = self.mk(n.var, lo, hi);
        self.quant_cache.put(a.0, 0, key, r);
        r
    }

    /// Simultaneous substitution: every variable v with `subst[v] = Some(f)` replaced by
    /// f (all at once, not one after another). `subst.len()` may be shorter than
    /// `num_vars` (missing = unchanged).
    pub(crate) fn compose(&mut self, a: Bdd, subst: &[Option<Bdd>]) -> Bdd {
        // Nodes below the last variable really substituted are unchanged.
        let mut last = None;
        for (v, s) in subst.iter().enumerate() {
            if let Some(f) = *s {
                let n = self.at(f);
                let identity = n.var == v as u32 && n.lo.is_false() && n.hi.is_true();
                if !identity {
                    last = Some(v as u32);
                }
            }
        }
        let Some(last) = last else {
            return a;
        };
        if self.compose_epoch == u32::MAX {
            let bits = 64 - self.compose_cache.shift;
            self.compose_cache = Cache::new(bits);
            self.compose_epoch = 1;
        }
        self.compose_epoch += 1;
        self.compose_rec(a, subst, last)
    }

    fn compose_rec(&mut self, a: Bdd, subst: &[Option<Bdd>], last: u32) -> Bdd {
        if a.is_const() {
            return a;
        }
        let n = self.at(a);
        if n.var > last {
            return a;
        }
        let epoch = self.compose_epoch;
        if let Some(r) = self.compose_cache.get(a.0, epoch, 0) {
            return r;
        }
        let lo = self.compose_rec(n.lo, subst, last);
        let hi = self.compose_rec(n.hi, subst, last);
        let f = match subst.get(n.var as usize) {
            Some(&Some(f)) => f,
            _ => self.var(n.var),
        };
        let r = self.ite(f, hi, lo);
        self.compose_cache.put(a.0, epoch, 0, r);
        r
    }

    /// The variables `a` depends on.
    pub(crate) fn support(&self, a: Bdd) -> VarSet {
        let mut vs = 0u128;
        self.visit(a, |n| vs |= 1u128 << n.var);
        VarSet(vs)
    }

    /// Calls `f` once on each node reachable from `a`, terminals excluded.
    fn visit(&self, a: Bdd, mut f: impl FnMut(Node)) {
        if a.is_const() {
            return;
        }
        let mut seen: FxSet<u32> = FxSet::default();
        let mut stack = vec![a];
        seen.insert(a.0);
        while let Some(x) = stack.pop() {
            let n = self.at(x);
            f(n);
            for c in [n.lo, n.hi] {
                if !c.is_const() && seen.insert(c.0) {
                    stack.push(c);
                }
            }
        }
    }

    /// Number of nodes reachable from a (excluding terminals).
    pub(crate) fn node_count(&self, a: Bdd) -> usize {
        let mut count = 0;
        self.visit(a, |_| count += 1);
        count
    }

    /// The value of `a` where bit v of `assignment` is the value of variable v.
    pub(crate) fn eval(&self, a: Bdd, assignment: u128) -> bool {
        let mut x = a;
        while !x.is_const() {
            let n = self.at(x);
            x = if (assignment >> n.var) & 1 == 1 {
                n.hi
            } else {
                n.lo
            };
        }
        x.is_true()
    }

    /// Number of satisfying assignments over the variables `over` (a must depend only on
    /// them), as f64 (may be up to 2^128).
    pub(crate) fn sat_count(&self, a: Bdd, over: VarSet) -> f64 {
        debug_assert!(
            self.support(a).difference(over).is_empty(),
            "sat_count: the function depends on variables outside `over`"
        );
        let mut memo: FxMap<u32, f64> = FxMap::default();
        let c = self.sat_rec(a, over.0, &mut memo);
        c * pow2(over.len() as i32 - below(over.0, self.at(a).var))
    }

    /// Satisfying assignments of `a` over the variables of `over` at or below its top.
    fn sat_rec(&self, a: Bdd, over: u128, memo: &mut FxMap<u32, f64>) -> f64 {
        if a.is_const() {
            return if a.is_true() { 1.0 } else { 0.0 };
        }
        if let Some(&c) = memo.get(&a.0) {
            return c;
        }
        let n = self.at(a);
        // The variables of `over` strictly between this node and a child are free.
        let here = below(over, n.var) - 1;
        let lo = self.sat_rec(n.lo, over, memo) * pow2(here - below(over, self.at(n.lo).var));
        let hi = self.sat_rec(n.hi, over, memo) * pow2(here - below(over, self.at(n.hi).var));
        memo.insert(a.0, lo + hi);
        lo + hi
    }

    /// One satisfying assignment (variables not on the path are false), or None for
    /// FALSE. It follows low branches where it can, so it is the least in a sense.
    pub(crate) fn any_sat(&self, a: Bdd) -> Option<u128> {
        if a.is_false() {
            return None;
        }
        let mut x = a;
        let mut assignment = 0u128;
        // Every non-FALSE node is satisfiable (the diagram is reduced), so a walk never
        // has to backtrack.
        while !x.is_const() {
            let n = self.at(x);
            if n.lo.is_false() {
                assignment |= 1u128 << n.var;
                x = n.hi;
            } else {
                x = n.lo;
            }
        }
        Some(assignment)
    }

    /// A cover of `a` by disjoint cubes (paths to TRUE): each cube as (care mask,
    /// values) over variables. Deterministic order (low branch first).
    pub(crate) fn cubes(&self, a: Bdd) -> Vec<Cube> {
        let mut out = Vec::new();
        self.cubes_rec(a, 0, 0, &mut out);
        out
    }

    fn cubes_rec(&self, a: Bdd, care: u128, values: u128, out: &mut Vec<Cube>) {
        if a.is_false() {
            return;
        }
        if a.is_true() {
            out.push((care, values));
            return;
        }
        let n = self.at(a);
        let bit = 1u128 << n.var;
        self.cubes_rec(n.lo, care | bit, values, out);
        self.cubes_rec(n.hi, care | bit, values | bit, out);
    }

    /// An irredundant sum-of-products cover of any function f with lower <= f <= upper
    /// (Minato-Morreale ISOP), as cubes (care mask, values). Used to print guards as
    /// short formulas where some assignments do not matter (upper = lower | dont_care).
    /// A `lower` not below `upper` is taken as `lower & upper`.
    pub(crate) fn isop(&mut self, lower: Bdd, upper: Bdd) -> Vec<Cube> {
        self.isop_with_cover(lower, upper).1
    }

    /// [`Bdds::isop`], with the function the cubes cover.
    pub(crate) fn isop_with_cover(&mut self, lower: Bdd, upper: Bdd) -> (Bdd, Vec<Cube>) {
        let lower = self.and(lower, upper);
        let mut memo = FxMap::default();
        self.isop_rec(lower, upper, &mut memo)
    }

    fn isop_rec(
        &mut self,
        l: Bdd,
        u: Bdd,
        memo: &mut FxMap<(u32, u32), (Bdd, Vec<Cube>)>,
    ) -> (Bdd, Vec<Cube>) {
        if l.is_false() {
            return (Bdd::FALSE, Vec::new());
        }
        if u.is_true() {
            return (Bdd::TRUE, vec![(0, 0)]);
        }
        if let Some(r) = memo.get(&(l.0, u.0)) {
            return r.clone();
        }
        // Here FALSE < l <= u < TRUE: both are nodes.
        let (nl, nu) = (self.at(l), self.at(u));
        let v = nl.var.min(nu.var);
        let (l0, l1) = if nl.var == v { (nl.lo, nl.hi) } else { (l, l) };
        let (u0, u1) = if nu.var == v { (nu.lo, nu.hi) } else { (u, u) };
        // Minterms that need the literal !v (resp. v): those not allowed when v flips.
        let t = self.and_not(l0, u1);
        let (c0, r0) = self.isop_rec(t, u0, memo);
        let t = self.and_not(l1, u0);
        let (c1, r1) = self.isop_rec(t, u1, memo);
        // The rest is covered by cubes without v, inside both cofactors of u.
        let a = self.and_not(l0, c0);
        let b = self.and_not(l1, c1);
        let ls = self.or(a, b);
        let us = self.and(u0, u1);
        let (cs, rs) = self.isop_rec(ls, us, memo);
        let lo = self.or(c0, cs);
        let hi = self.or(c1, cs);
        let cover = self.mk(v, lo, hi);
        let bit = 1u128 << v;
        let mut cubes = Vec::with_capacity(r0.len() + r1.len() + rs.len());
        cubes.extend(r0.iter().map(|&(c, x)| (c | bit, x)));
        cubes.extend(r1.iter().map(|&(c, x)| (c | bit, x | bit)));
        cubes.extend(rs);
        memo.insert((l.0, u.0), (cover, cubes.clone()));
        (cover, cubes)
    }
}

/// Number of variables of `over` at index `var` or after (0 for the terminals).
#[inline]
fn below(over: u128, var: u32) -> i32 {
    if var >= MAX_VARS {
        0
    } else {
        (over >> var).count_ones() as i32
    }
}

#[inline]
fn pow2(e: i32) -> f64 {
    2f64.powi(e)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// splitmix64: deterministic test randomness without a crate.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        fn below(&mut self, n: usize) -> usize {
            (self.next() % n as u64) as usize
        }
        fn coin(&mut self) -> bool {
            self.next() & 1 == 1
        }
    }

    /// Truth tables have rows over this many variables (bit v of a row index = var v).
    const TV: u32 = 8;
    const ROWS: usize = 1 << TV;

    /// A truth table over `TV` variables.
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
    struct Tt([u64; ROWS / 64]);

    impl Tt {
        const F: Tt = Tt([0; ROWS / 64]);
        const T: Tt = Tt([u64::MAX; ROWS / 64]);
        fn from_fn(f: impl Fn(usize) -> bool) -> Tt {
            let mut t = Tt::F;
            for x in 0..ROWS {
                if f(x) {
                    t.0[x / 64] |= 1 << (x % 64);
                }
            }
            t
        }
        fn get(&self, x: usize) -> bool {
            (self.0[x / 64] >> (x % 64)) & 1 == 1
        }
        fn var(v: u32) -> Tt {
            Tt::from_fn(|x| (x >> v) & 1 == 1)
        }
        fn zip(self, o: Tt, f: impl Fn(u64, u64) -> u64) -> Tt {
            let mut r = Tt::F;
            for i in 0..ROWS / 64 {
                r.0[i] = f(self.0[i], o.0[i]);
            }
            r
        }
        fn and(self, o: Tt) -> Tt {
            self.zip(o, |a, b| a & b)
        }
        fn or(self, o: Tt) -> Tt {
            self.zip(o, |a, b| a | b)
        }
        fn xor(self, o: Tt) -> Tt {
            self.zip(o, |a, b| a ^ b)
        }
        fn not(self) -> Tt {
            self.zip(self, |a, _| !a)
        }
        fn imp(self, o: Tt) -> Tt {
            self.not().or(o)
        }
        fn and_not(self, o: Tt) -> Tt {
            self.and(o.not())
        }
        fn ite(self, g: Tt, h: Tt) -> Tt {
            self.and(g).or(self.not().and(h))
        }
        fn le(self, o: Tt) -> bool {
            self.and_not(o) == Tt::F
        }
        fn count(self) -> u32 {
            self.0.iter().map(|w| w.count_ones()).sum()
        }
        fn exists(self, vs: u128) -> Tt {
            let vs = vs as usize & (ROWS - 1);
            Tt::from_fn(|x| {
                // Every row that agrees with x outside vs.
                let mut sub = vs;
                loop {
                    if self.get((x & !vs) | sub) {
                        return true;
                    }
                    if sub == 0 {
                        return false;
                    }
                    sub = (sub - 1) & vs;
                }
            })
        }
        fn forall(self, vs: u128) -> Tt {
            self.not().exists(vs).not()
        }
        fn cube(care: u128, values: u128) -> Tt {
            Tt::from_fn(|x| (x as u128 ^ values) & care == 0)
        }
        fn support(self) -> u128 {
            (0..TV)
                .filter(|&v| (0..ROWS).any(|x| self.get(x) != self.get(x ^ (1 << v))))
                .fold(0, |s, v| s | 1 << v)
        }
    }

    fn tt(m: &Bdds, a: Bdd) -> Tt {
        Tt::from_fn(|x| m.eval(a, x as u128))
    }

    /// A pool of random functions over `n` variables with their truth tables, checking
    /// every result and canonicity (equal tables iff equal handles) as it goes.
    struct Pool {
        m: Bdds,
        n: u32,
        fs: Vec<(Bdd, Tt)>,
        canon: HashMap<Tt, Bdd>,
    }

    impl Pool {
        fn new(n: u32) -> Pool {
            let mut p = Pool {
                m: Bdds::new(n),
                n,
                fs: Vec::new(),
                canon: HashMap::new(),
            };
            p.add(Bdd::FALSE, Tt::F);
            p.add(Bdd::TRUE, Tt::T);
            for v in 0..n {
                let (a, b) = (p.m.var(v), p.m.nvar(v));
                p.add(a, Tt::var(v));
                p.add(b, Tt::var(v).not());
            }
            p
        }

        fn add(&mut self, a: Bdd, t: Tt) {
            assert_eq!(tt(&self.m, a), t, "wrong function");
            let prev = *self.canon.entry(t).or_insert(a);
            assert_eq!(prev, a, "two handles for one function");
            self.fs.push((a, t));
        }

        fn pick(&self, rng: &mut Rng) -> (Bdd, Tt) {
            // Favor recent (bigger) functions.
            let len = self.fs.len();
            if rng.coin() {
                self.fs[len - 1 - rng.below(len.min(8))]
            } else {
                self.fs[rng.below(len)]
            }
        }

        fn var_set(&self, rng: &mut Rng) -> u128 {
            (rng.next() as u128) & ((1u128 << self.n) - 1)
        }

        /// One random step of the basic operations.
        fn step(&mut self, rng: &mut Rng) {
            let (a, ta) = self.pick(rng);
            let (b, tb) = self.pick(rng);
            let (c, tc) = self.pick(rng);
            let m = &mut self.m;
            let (r, t) = match rng.below(7) {
                0 => (m.and(a, b), ta.and(tb)),
                1 => (m.or(a, b), ta.or(tb)),
                2 => (m.xor(a, b), ta.xor(tb)),
                3 => (m.imp(a, b), ta.imp(tb)),
                4 => (m.and_not(a, b), ta.and_not(tb)),
                5 => (m.not(a), ta.not()),
                _ => (m.ite(a, b, c), ta.ite(tb, tc)),
            };
            self.add(r, t);
        }

        fn grown(n: u32, rng: &mut Rng, steps: usize) -> Pool {
            let mut p = Pool::new(n);
            for _ in 0..steps {
                p.step(rng);
            }
            p
        }
    }

    /// Structural invariants: ordered, reduced, no duplicate node.
    fn check_invariants(m: &Bdds) {
        let mut seen = HashSet::new();
        for n in &m.nodes[2..] {
            assert_ne!(n.lo, n.hi);
            assert!(n.var < m.nvars);
            assert!(n.var < m.at(n.lo).var && n.var < m.at(n.hi).var);
            assert!(seen.insert((n.var, n.lo, n.hi)), "duplicate node");
        }
    }

    #[test]
    fn varset_basics() {
        let s = VarSet::EMPTY.with(3).with(0).with(127).with(64);
        assert!(s.contains(0) && s.contains(3) && s.contains(64) && s.contains(127));
        assert!(!s.contains(1) && !s.contains(128) && !s.contains(u32::MAX));
        assert_eq!(s.iter().collect::<Vec<_>>(), vec![0, 3, 64, 127]);
        assert_eq!(s.iter().len(), 4);
        assert_eq!(s.len(), 4);
        assert!(VarSet::EMPTY.is_empty() && !s.is_empty());
        assert_eq!(s.without(3).without(5), VarSet::from_iter([0, 64, 127]));
        let t = VarSet::single(3).with(9);
        assert_eq!(s.union(t), s.with(9));
        assert_eq!(s.intersection(t), VarSet::single(3));
        assert_eq!(s.difference(t), s.without(3));
        assert_eq!(VarSet::default(), VarSet::EMPTY);
        assert_eq!(s.into_iter().count(), 4);
    }

    #[test]
    fn constants_and_literals() {
        let mut m = Bdds::new(4);
        assert_eq!(m.num_vars(), 4);
        assert!(Bdd::FALSE.is_const() && Bdd::FALSE.is_false() && !Bdd::FALSE.is_true());
        assert!(Bdd::TRUE.is_const() && Bdd::TRUE.is_true() && !Bdd::TRUE.is_false());
        assert_eq!(m.len(), 2);
        let x = m.var(2);
        assert!(!x.is_const());
        assert_eq!(m.var(2), x);
        assert_eq!(m.lit(2, true), x);
        let nx = m.nvar(2);
        assert_eq!(m.lit(2, false), nx);
        assert_eq!(m.not(x), nx);
        assert_eq!(m.not(nx), x);
        assert_eq!(m.not(Bdd::TRUE), Bdd::FALSE);
        assert_eq!(m.node(x), Some((2, Bdd::FALSE, Bdd::TRUE)));
        assert_eq!(m.node(Bdd::TRUE), None);
        assert_eq!((Bdd::FALSE.index(), Bdd::TRUE.index()), (0, 1));
        assert!(x.index() >= 2 && (x.index() as usize) < m.len());
        assert_eq!(m.len(), 4);
        assert_eq!(m.node_count(x), 1);
        assert_eq!(m.node_count(Bdd::TRUE), 0);
        assert_eq!(m.support(x), VarSet::single(2));
        assert_eq!(m.support(Bdd::FALSE), VarSet::EMPTY);
        assert_eq!(m.and(x, nx), Bdd::FALSE);
        assert_eq!(m.or(x, nx), Bdd::TRUE);
        assert_eq!(m.xor(x, x), Bdd::FALSE);
        assert_eq!(m.iff(x, x), Bdd::TRUE);
        assert!(m.implies(Bdd::FALSE, x) && !m.implies(x, nx));
        assert_eq!(m.cube(&[]), Bdd::TRUE);
        assert_eq!(m.cube(&[(1, true), (1, false)]), Bdd::FALSE);
        assert_eq!(m.cube(&[(1, true), (1, true)]), m.var(1));
        assert_eq!(m.any_sat(Bdd::FALSE), None);
        assert_eq!(m.any_sat(Bdd::TRUE), Some(0));
        assert_eq!(m.cubes(Bdd::FALSE), vec![]);
        assert_eq!(m.cubes(Bdd::TRUE), vec![(0, 0)]);
        assert_eq!(m.sat_count(Bdd::TRUE, VarSet(0b1111)), 16.0);
        assert_eq!(m.sat_count(Bdd::FALSE, VarSet(0b1111)), 0.0);
        assert_eq!(m.sat_count(Bdd::TRUE, VarSet::EMPTY), 1.0);
        assert_eq!(format!("{m:?}"), "Bdds { nvars: 4, nodes: 5, .. }");
    }

    #[test]
    fn operations_match_truth_tables() {
        let mut rng = Rng(1);
        for round in 0..300 {
            let n = 1 + round % TV;
            let p = Pool::grown(n, &mut rng, 60);
            check_invariants(&p.m);
        }
    }

    #[test]
    fn canonical_by_different_constructions() {
        let mut rng = Rng(2);
        for _ in 0..100 {
            let mut p = Pool::grown(6, &mut rng, 30);
            for _ in 0..30 {
                let (a, ta) = p.pick(&mut rng);
                let (b, tb) = p.pick(&mut rng);
                let m = &mut p.m;
                // De Morgan, double negation, ite against and/or, xor by its definition,
                // Shannon expansion on a variable.
                let na = m.not(a);
                let nb = m.not(b);
                let x = m.or(na, nb);
                let y = m.and(a, b);
                assert_eq!(m.not(x), y);
                assert_eq!(m.not(na), a);
                assert_eq!(m.ite(a, b, Bdd::FALSE), y);
                assert_eq!(m.ite(a, Bdd::TRUE, b), m.or(a, b));
                assert_eq!(m.ite(a, nb, b), m.xor(a, b));
                let l = m.and_not(a, b);
                let r = m.and_not(b, a);
                assert_eq!(m.or(l, r), m.xor(a, b));
                assert_eq!(m.imp(a, b), m.or(na, b));
                let v = rng.below(6) as u32;
                let (a1, a0) = (m.restrict(a, v, true), m.restrict(a, v, false));
                let xv = m.var(v);
                assert_eq!(m.ite(xv, a1, a0), a);
                assert_eq!(m.and(b, a), y);
                let x = m.xor(a, b);
                assert_eq!(m.iff(a, b), m.not(x));
                p.add(y, ta.and(tb));
            }
            check_invariants(&p.m);
        }
    }

    #[test]
    fn quantifiers_match_truth_tables() {
        let mut rng = Rng(3);
        for round in 0..300 {
            let n = 1 + round % TV;
            let mut p = Pool::grown(n, &mut rng, 40);
            for _ in 0..20 {
                let (a, ta) = p.pick(&mut rng);
                let (b, tb) = p.pick(&mut rng);
                let vs = p.var_set(&mut rng);
                let m = &mut p.m;
                let e = m.exists(a, VarSet(vs));
                let f = m.forall(a, VarSet(vs));
                let ae = m.and_exists(a, b, VarSet(vs));
                let af = m.imp_forall(a, b, VarSet(vs));
                // Also against the operations they avoid building.
                let ab = m.and(a, b);
                assert_eq!(ae, m.exists(ab, VarSet(vs)));
                let imp = m.imp(a, b);
                assert_eq!(af, m.forall(imp, VarSet(vs)));
                let anb = m.and_not(a, b);
                let ex = m.exists(anb, VarSet(vs));
                assert_eq!(af, m.not(ex));
                p.add(e, ta.exists(vs));
                p.add(f, ta.forall(vs));
                p.add(ae, ta.and(tb).exists(vs));
                p.add(af, ta.imp(tb).forall(vs));
                assert_eq!(p.m.support(e).intersection(VarSet(vs)), VarSet::EMPTY);
            }
            check_invariants(&p.m);
        }
    }

    #[test]
    fn compose_matches_truth_tables() {
        let mut rng = Rng(4);
        for round in 0..300 {
            let n = 1 + round % TV;
            let mut p = Pool::grown(n, &mut rng, 40);
            for _ in 0..20 {
                let (a, ta) = p.pick(&mut rng);
                // Shorter than n sometimes; some entries the variable itself.
                let len = rng.below(n as usize + 1);
                let mut subst = vec![None; len];
                let mut tts: Vec<Option<Tt>> = vec![None; TV as usize];
                for (v, s) in subst.iter_mut().enumerate() {
                    match rng.below(4) {
                        0 => {}
                        1 => {
                            *s = Some(p.m.var(v as u32));
                            tts[v] = Some(Tt::var(v as u32));
                        }
                        _ => {
                            let (f, tf) = p.pick(&mut rng);
                            *s = Some(f);
                            tts[v] = Some(tf);
                        }
                    }
                }
                let r = p.m.compose(a, &subst);
                let t = Tt::from_fn(|x| {
                    let mut y = x;
                    for (v, s) in tts.iter().enumerate() {
                        if let Some(s) = s {
                            y = (y & !(1 << v)) | (usize::from(s.get(x)) << v);
                        }
                    }
                    ta.get(y)
                });
                p.add(r, t);
                // Against one-variable substitutions by ite and cofactors.
                if let Some((v, Some(f))) = subst.iter().enumerate().find(|s| s.1.is_some()) {
                    let mut one = vec![None; v + 1];
                    one[v] = Some(*f);
                    let c = p.m.compose(a, &one);
                    let hi = p.m.restrict(a, v as u32, true);
                    let lo = p.m.restrict(a, v as u32, false);
                    assert_eq!(c, p.m.ite(*f, hi, lo));
                }
            }
            // The swap x0 <-> x1, applied twice, is the identity.
            if n >= 2 {
                let (a, _) = p.pick(&mut rng);
                let (x0, x1) = (p.m.var(0), p.m.var(1));
                let s = [Some(x1), Some(x0)];
                let once = p.m.compose(a, &s);
                assert_eq!(p.m.compose(once, &s), a);
            }
            check_invariants(&p.m);
        }
    }

    #[test]
    fn restrict_matches_truth_tables() {
        let mut rng = Rng(5);
        for round in 0..200 {
            let n = 1 + round % TV;
            let mut p = Pool::grown(n, &mut rng, 40);
            for _ in 0..20 {
                let (a, ta) = p.pick(&mut rng);
                let v = rng.below(n as usize) as u32;
                let value = rng.coin();
                let r = p.m.restrict(a, v, value);
                let t = Tt::from_fn(|x| ta.get((x & !(1 << v)) | (usize::from(value) << v)));
                p.add(r, t);
                assert!(!p.m.support(r).contains(v));
                let subst: Vec<_> = (0..=v)
                    .map(|u| (u == v).then_some(if value { Bdd::TRUE } else { Bdd::FALSE }))
                    .collect();
                assert_eq!(p.m.compose(a, &subst), r);
            }
        }
    }

    #[test]
    fn support_eval_sat_count_any_sat_match() {
        let mut rng = Rng(6);
        for round in 0..300 {
            let n = 1 + round % TV;
            let p = Pool::grown(n, &mut rng, 40);
            let all = (1u128 << n) - 1;
            for &(a, ta) in &p.fs {
                let sup = p.m.support(a).0;
                assert_eq!(sup, ta.support());
                // `tt` checked eval on all rows already; rows past n are the same.
                assert_eq!(
                    p.m.sat_count(a, VarSet(all)),
                    f64::from(ta.count() >> (TV - n))
                );
                // Over more variables (unused ones double the count), and over exactly
                // the support.
                let more = VarSet(all).with(n + 5).with(100);
                assert_eq!(
                    p.m.sat_count(a, more),
                    f64::from(ta.count() >> (TV - n)) * 4.0
                );
                assert_eq!(
                    p.m.sat_count(a, VarSet(sup)),
                    f64::from(ta.count() >> (TV - sup.count_ones()))
                );
                match p.m.any_sat(a) {
                    None => assert_eq!(ta, Tt::F),
                    Some(x) => {
                        assert!(p.m.eval(a, x));
                        assert_eq!(x & !sup, 0, "a variable off the path is set");
                    }
                }
                assert!(p.m.node_count(a) <= p.m.len() - 2);
                assert!(p.m.node_count(a) >= sup.count_ones() as usize);
            }
        }
    }

    #[test]
    fn cubes_are_a_disjoint_cover() {
        let mut rng = Rng(7);
        for round in 0..300 {
            let n = 1 + round % TV;
            let mut p = Pool::grown(n, &mut rng, 40);
            for i in 0..p.fs.len() {
                let (a, ta) = p.fs[i];
                let cubes = p.m.cubes(a);
                let mut cover = Tt::F;
                for &(care, values) in &cubes {
                    assert_eq!(values & !care, 0);
                    assert_eq!(care & !((1u128 << n) - 1), 0);
                    let c = Tt::cube(care, values);
                    assert_eq!(cover.and(c), Tt::F, "cubes overlap");
                    cover = cover.or(c);
                    assert_eq!(p.m.cube_of(care, values), {
                        let lits: Vec<_> = VarSet(care)
                            .iter()
                            .map(|v| (v, (values >> v) & 1 == 1))
                            .collect();
                        p.m.cube(&lits)
                    });
                }
                assert_eq!(cover, ta);
                // Low branch first: the first cube holds the any_sat assignment.
                if let (Some(&(care, values)), Some(x)) = (cubes.first(), p.m.any_sat(a)) {
                    assert_eq!(x & care, values);
                }
            }
        }
    }

    #[test]
    fn isop_is_an_irredundant_cover_between_bounds() {
        let mut rng = Rng(8);
        for round in 0..300 {
            let n = 1 + round % TV;
            let mut p = Pool::grown(n, &mut rng, 40);
            for _ in 0..20 {
                let (a, ta) = p.pick(&mut rng);
                let (dc, tdc) = p.pick(&mut rng);
                // Sometimes exact (no don't-care), sometimes a lower not under upper.
                let (lower, upper, tl, tu) = match rng.below(3) {
                    0 => (a, a, ta, ta),
                    1 => {
                        let u = p.m.or(a, dc);
                        (a, u, ta, ta.or(tdc))
                    }
                    _ => (a, dc, ta.and(tdc), tdc),
                };
                let (cover, cubes) = p.m.isop_with_cover(lower, upper);
                assert_eq!(p.m.isop(lower, upper), cubes);
                let tts: Vec<Tt> = cubes.iter().map(|&(c, v)| Tt::cube(c, v)).collect();
                for &(care, values) in &cubes {
                    assert_eq!(values & !care, 0);
                }
                let tc = tts.iter().fold(Tt::F, |s, &c| s.or(c));
                assert_eq!(tt(&p.m, cover), tc);
                assert!(tl.le(tc), "the cover misses part of lower");
                assert!(tc.le(tu), "the cover leaves upper");
                for i in 0..tts.len() {
                    let rest = tts
                        .iter()
                        .enumerate()
                        .filter(|&(j, _)| j != i)
                        .fold(Tt::F, |s, (_, &c)| s.or(c));
                    assert!(!tl.le(rest), "cube {i} of {cubes:?} is redundant");
                }
                if tl == Tt::F {
                    assert!(cubes.is_empty());
                }
            }
        }
    }

    /// The same calls give the same ids, whatever the caches hold.
    #[test]
    fn deterministic_whatever_the_caches() {
        let run = |clear: bool| {
            let mut rng = Rng(9);
            let mut m = Bdds::new(8);
            let mut fs: Vec<Bdd> = (0..8).map(|v| m.var(v)).collect();
            let mut out = Vec::new();
            for _ in 0..2000 {
                let a = fs[rng.below(fs.len())];
                let b = fs[rng.below(fs.len())];
                let vs = VarSet(rng.next() as u128 & 0xff);
                let r = match rng.below(6) {
                    0 => m.and(a, b),
                    1 => m.or(a, b),
                    2 => m.xor(a, b),
                    3 => m.and_exists(a, b, vs),
                    4 => m.imp_forall(a, b, vs),
                    _ => {
                        let s: Vec<_> = (0..8).map(|_| Some(fs[rng.below(fs.len())])).collect();
                        m.compose(a, &s)
                    }
                };
                if clear {
                    m.clear_caches();
                }
                fs.push(r);
                out.push(r);
            }
            (out, m.len())
        };
        assert_eq!(run(false), run(true));
    }

    #[test]
    fn vars_128() {
        let mut m = Bdds::new(128);
        let all = VarSet(u128::MAX);
        let lits: Vec<(Var, bool)> = (0..128).map(|v| (v, v % 3 == 0)).collect();
        let c = m.cube(&lits);
        let expected: u128 = (0..128).filter(|v| v % 3 == 0).fold(0, |s, v| s | 1 << v);
        assert_eq!(m.node_count(c), 128);
        assert_eq!(m.sat_count(c, all), 1.0);
        assert_eq!(m.any_sat(c), Some(expected));
        assert_eq!(m.cubes(c), vec![(u128::MAX, expected)]);
        assert_eq!(m.isop(c, c), vec![(u128::MAX, expected)]);
        assert!(m.eval(c, expected) && !m.eval(c, expected ^ 1 << 127));
        assert_eq!(m.support(c), all);
        // Built by `and` from the other end, the same handle.
        let mut d = Bdd::TRUE;
        for &(v, value) in &lits {
            let l = m.lit(v, value);
            d = m.and(d, l);
        }
        assert_eq!(d, c);
        assert_eq!(m.exists(c, all), Bdd::TRUE);
        assert_eq!(m.forall(c, VarSet::single(127)), Bdd::FALSE);
        let top = m.exists(c, VarSet::single(0));
        assert_eq!(m.sat_count(top, all), 2.0);

        // Parity of 64 variables: 2 * 64 - 1 nodes.
        let mut par = Bdd::FALSE;
        for v in 0..64 {
            let x = m.var(v);
            par = m.xor(par, x);
        }
        assert_eq!(m.node_count(par), 127);
        assert_eq!(m.sat_count(par, VarSet(u64::MAX as u128)), 2f64.powi(63));
        assert_eq!(m.sat_count(par, all), 2f64.powi(127));
        // Of all 128, built the other way round.
        let mut par128 = Bdd::FALSE;
        for v in (0..128).rev() {
            let x = m.var(v);
            par128 = m.xor(x, par128);
        }
        assert_eq!(m.node_count(par128), 255);
        assert_eq!(m.sat_count(par128, all), 2f64.powi(127));
        assert_eq!(m.exists(par128, VarSet::single(127)), Bdd::TRUE);
        assert!(m.eval(par128, 1 << 127) && !m.eval(par128, 3 << 126));
        // Swapping the halves of the parity keeps it; negating variable 127 negates it.
        let subst: Vec<_> = (0..128).map(|v| Some(m.var((v + 64) % 128))).collect();
        assert_eq!(m.compose(par128, &subst), par128);
        let n127 = m.nvar(127);
        let mut s = vec![None; 128];
        s[127] = Some(n127);
        let flipped = m.compose(par128, &s);
        assert_eq!(flipped, m.not(par128));
        let upper = m.and_not(par, par128);
        assert_eq!(m.and_exists(par, par128, all), Bdd::TRUE);
        assert_eq!(m.imp_forall(par, par128, all), Bdd::FALSE);
        assert_eq!(m.sat_count(upper, all), 2f64.powi(126));
        assert_eq!(m.sat_count(Bdd::TRUE, all), 2f64.powi(128));
        assert_eq!(m.any_sat(par128), Some(1 << 127));
        check_invariants(&m);
    }

    /// Eight queens on 64 variables: enough nodes to grow every table.
    #[test]
    fn eight_queens() {
        let n = 8u32;
        let mut m = Bdds::new(n * n);
        let q = |r: u32, c: u32| r * n + c;
        let mut all = Bdd::TRUE;
        for r in 0..n {
            let mut row = Bdd::FALSE;
            for c in 0..n {
                let x = m.var(q(r, c));
                row = m.or(row, x);
            }
            all = m.and(all, row);
        }
        for r in 0..n {
            for c in 0..n {
                // A queen at (r, c) attacks nothing else.
                let mut safe = Bdd::TRUE;
                for r2 in 0..n {
                    for c2 in 0..n {
                        let (dr, dc) = (r.abs_diff(r2), c.abs_diff(c2));
                        if (r2, c2) != (r, c) && (dr == 0 || dc == 0 || dr == dc) {
                            let y = m.nvar(q(r2, c2));
                            safe = m.and(safe, y);
                        }
                    }
                }
                let x = m.var(q(r, c));
                let cond = m.imp(x, safe);
                all = m.and(all, cond);
            }
        }
        let vars = VarSet(u64::MAX as u128);
        assert_eq!(m.sat_count(all, vars), 92.0);
        assert_eq!(m.cubes(all).len(), 92);
        let sol = m.any_sat(all).unwrap();
        assert_eq!(sol.count_ones(), 8);
        assert!(m.eval(all, sol));
        // Columns of row 0 that have a solution: all 8.
        let rest = VarSet((u64::MAX as u128) & !0xff);
        let first = m.exists(all, rest);
        assert_eq!(m.sat_count(first, VarSet(0xff)), 8.0);
        assert!(m.len() > 1 << MIN_CACHE_BITS, "the caches did not grow");
        check_invariants(&m);
        let before = m.len();
        m.clear_caches();
        let again = m.exists(all, rest);
        assert_eq!(again, first);
        assert_eq!(
            m.len(),
            before,
            "a cleared cache recomputes existing nodes only"
        );
    }

    /// Many distinct variable sets: the interning table resets with the caches.
    #[test]
    fn many_variable_sets() {
        let mut p = Pool::grown(8, &mut Rng(10), 200);
        let (a, ta) = *p.fs.last().unwrap();
        for i in 0..(MAX_VARSETS as u128 + 300) {
            let vs = VarSet(i << 8 | (i & 0xff));
            let e = p.m.exists(a, vs);
            if i % 997 == 0 {
                assert_eq!(tt(&p.m, e), ta.exists(vs.0));
            }
        }
        assert!(p.m.varset_ids.len() <= MAX_VARSETS);
    }
}
