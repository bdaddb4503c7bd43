//! Expressions in one canonical form.
//!
//! An [`Expr`] is an immutable tree behind an `Rc`: cloning shares the subtree. Every
//! constructor returns the canonical form, so two equal expressions are equal trees:
//! sums and products are flattened, like terms and like factors are merged, numbers are folded,
//! children are sorted, and `sin`/`cos` take the canonical sign of their argument.
//!
//! Nodes are hash-consed: a per-thread table holds every live node once, so that equal trees are
//! one allocation. Equality and hashing are then O(1) (by identity and by a structural hash
//! stored in the node), the shared subtrees of a comparison are skipped by identity, and each
//! node memoises what the engine derives from it alone (its expansion, its simplification), so
//! that a subtree shared by many expressions is expanded and simplified once. The order of the
//! children of sums and products stays the structural one of [`Node`]'s fields, independent of
//! the table: the printed equations and the emitted code do not depend on allocation or hashing.

use std::cell::{Cell, OnceCell, RefCell};
use std::hash::{Hash, Hasher};
use std::rc::{Rc, Weak};

/// A link parameter of the declaration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Param {
    /// Young's modulus `E`.
    E,
    /// Mass density `rho`.
    Rho,
    /// Cross-section `A`.
    A,
    /// Length `l`.
    L,
    /// Loss factor `eta`.
    Eta,
    /// Second moment of area `I` of bending in the chain's plane (0: rigid in bending).
    I,
}

/// Which axial field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Field {
    /// The axial displacement `u_i(s, t)` along the link.
    Axial,
    /// Its projection on the global X axis, `u_iX = u_i cos(theta_i)`.
    GlobalX,
    /// Its projection on the global Y axis, `u_iY = u_i sin(theta_i)`.
    GlobalY,
    /// The transverse displacement `v_i(s, t)` across the link, in its plane (a link with `I`).
    Transverse,
}

/// Where along its link a field is taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum At {
    /// At the running coordinate `s`.
    S,
    /// At the base, `s = 0`.
    Base,
    /// At the tip, `s = l_i`.
    Tip,
}

/// A symbol. Links and joints are numbered from 1, as in the equations.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Sym {
    /// A parameter of link `i`.
    Param(Param, usize),
    /// `M_j = sum_{k>j} rho_k A_k l_k`: the mass of the links outside link `j`, which all move
    /// with the tip of link `j` (ordered beside the parameters: printed, it leads a term as they do).
    OuterMass(usize),
    /// The payload at the tip of the last link: its mass `m_p` (`inertia` false) or its rotary
    /// inertia `J_p` (true). Kept a symbol: its values are the chain value's, set at run time.
    Payload { inertia: bool },
    /// The hub at the joint at the tip of link `joint`: its mass `m_h,joint` (`inertia` false) or
    /// its rotary inertia.
    Hub { joint: usize, inertia: bool },
    /// The square `w^2` of the excitation frequency.
    FreqSq,
    /// `i w`: the factor each time derivative becomes for `u = U e^{iwt}`.
    ImagFreq,
    /// `int_0^{l_i} U_i(s) ds` of the frequency-domain field of link `i`.
    Integral(usize),
    /// The axial tip force `F_i` on link `i` (the chain's load when `i = N`).
    TipForce(usize),
    /// The unknown's wave-number square `z = k^2` of the frequency-domain field equation.
    WaveNumberSq(usize),
    /// The static centrifugal load coefficient `g_i` of `u'' + k^2(0) u = -g s`.
    StaticLoad(usize),
    /// The running coordinate `s` along the link, from its base.
    Coord,
    /// The `order`-th time derivative of the relative joint angle: `phi_j`, `omega_j`, `eps_j`, ...
    Joint { joint: usize, order: u8 },
    /// The `order`-th time derivative of the absolute angle `theta_i = phi_1 + ... + phi_i`:
    /// `theta_i`, `Omega_i`, `dOmega_i/dt`, ...
    Absolute { link: usize, order: u8 },
    /// `d^dt/dt^dt d^ds/ds^ds` of a field of link `i`, at the running point `s` or at the tip `l_i`.
    Field { field: Field, link: usize, ds: u8, dt: u8, at: At },
    /// The distributed axial load `f_i(s, t)` per unit length.
    Load(usize),
    /// `d^ds/ds^ds` of the steady axial force `N0_i(s)` of link `i` (constant in time: it is the
    /// frozen pose's), whose geometric stiffness `(N0 v')'` a bending link feels.
    SteadyForce { link: usize, ds: u8 },
    /// The velocity `dp_i/dt` of the base of link `i` (the tip of link `i - 1`) in link `i`'s
    /// frame, along the link or across it, and its component's `dt`-th time derivative.
    BaseVelocity { link: usize, across: bool, dt: u8 },
    /// A free symbol (tests and rule patterns).
    Named(String),
}

/// A real number, ordered and hashed by value (`-0.0` is stored as `0.0`).
#[derive(Clone, Copy, Debug)]
pub struct Num(f64);

impl Num {
    /// The value.
    pub fn value(self) -> f64 {
        self.0
    }
}
impl PartialEq for Num {
    fn eq(&self, other: &Self) -> bool {
        self.0.to_bits() == other.0.to_bits()
    }
}
impl Eq for Num {}
impl PartialOrd for Num {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Num {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}
impl std::hash::Hash for Num {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        self.0.to_bits().hash(h)
    }
}

/// One node of an expression tree.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Node {
    /// A number.
    Num(Num),
    /// A symbol.
    Sym(Sym),
    /// A sum of two or more terms.
    Add(Vec<Expr>),
    /// A product of two or more factors, the numeric coefficient (if not 1) first.
    Mul(Vec<Expr>),
    /// An integer power (exponent not 0 or 1).
    Pow(Expr, i32),
    /// Sine.
    Sin(Expr),
    /// Cosine.
    Cos(Expr),
}

/// A shared, canonical expression. Its `Debug` (the Unicode notation) is implemented in the
/// printing module, so that printing depends on expressions and not the other way round.
#[derive(Clone)]
pub struct Expr(Rc<Inner>);

/// A node with its structural hash and the memoised results of the engine's functions of it.
struct Inner {
    node: Node,
    hash: u64,
    /// [`Expr::expand`]; `None` when the node is its own expansion.
    expanded: OnceCell<Option<Expr>>,
    /// [`super::simplify`]; `None` when the node is its own simplification.
    simplified: OnceCell<Option<Expr>>,
    /// One bottom-up pass of the trigonometric rules (the simplifier's step).
    joined: OnceCell<Option<Expr>>,
    /// Whether `-x` comes before `x` in the canonical order.
    negation_first: OnceCell<bool>,
    /// A fact about the node that the simplifier records (that its rules join no two of a sum's
    /// terms).
    marked: Cell<bool>,
}

/// A deterministic 64-bit hash (FxHash's multiply-rotate step, with a final mix): the node
/// hashes, and hence the table, are the same in every run.
#[derive(Default)]
struct StructuralHasher(u64);

impl Hasher for StructuralHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }
    fn write_u8(&mut self, x: u8) {
        self.write_u64(u64::from(x));
    }
    fn write_u32(&mut self, x: u32) {
        self.write_u64(u64::from(x));
    }
    fn write_i32(&mut self, x: i32) {
        self.write_u64(x as u32 as u64);
    }
    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }
    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn finish(&self) -> u64 {
        let z = self.0 ^ (self.0 >> 29);
        z.wrapping_mul(0xbf58_476d_1ce4_e5b9) ^ (z >> 32)
    }
}

/// A map keyed by expressions: open addressing on their stored structural hash, probed
/// linearly, keys compared by identity (a lookup is a few loads and comparisons, which matters
/// in an unoptimised build). It cannot be iterated: nothing leaks its order into output.
pub(crate) struct ExprMap<V> {
    slots: Vec<Option<(Expr, V)>>,
    len: usize,
}

impl<V> Default for ExprMap<V> {
    fn default() -> Self {
        ExprMap { slots: Vec::new(), len: 0 }
    }
}

impl<V> ExprMap<V> {
    /// The slot of `e`, or the empty slot where it would go (the table is never full).
    fn slot(&self, e: &Expr) -> usize {
        let mask = self.slots.len() - 1;
        let mut i = e.0.hash as usize & mask;
        while let Some((k, _)) = &self.slots[i] {
            if k == e {
                break;
            }
            i = (i + 1) & mask;
        }
        i
    }

    pub(crate) fn get(&self, e: &Expr) -> Option<&V> {
        if self.len == 0 {
            return None;
        }
        self.slots[self.slot(e)].as_ref().map(|(_, v)| v)
    }

    pub(crate) fn get_mut(&mut self, e: &Expr) -> Option<&mut V> {
        if self.len == 0 {
            return None;
        }
        let i = self.slot(e);
        self.slots[i].as_mut().map(|(_, v)| v)
    }

    pub(crate) fn contains_key(&self, e: &Expr) -> bool {
        self.get(e).is_some()
    }

    /// Sets the value of `e`.
    pub(crate) fn insert(&mut self, e: Expr, v: V) {
        if 2 * (self.len + 1) > self.slots.len() {
            let size = (4 * (self.len + 1)).next_power_of_two().max(16);
            let old = std::mem::replace(&mut self.slots, (0..size).map(|_| None).collect());
            for (k, v) in old.into_iter().flatten() {
                let i = self.slot(&k);
                self.slots[i] = Some((k, v));
            }
        }
        let i = self.slot(&e);
        if self.slots[i].is_none() {
            self.len += 1;
        }
        self.slots[i] = Some((e, v));
    }
}

impl<V> FromIterator<(Expr, V)> for ExprMap<V> {
    fn from_iter<I: IntoIterator<Item = (Expr, V)>>(items: I) -> Self {
        let mut map = ExprMap::default();
        for (k, v) in items {
            map.insert(k, v);
        }
        map
    }
}

/// The live nodes: an open-addressing table of weak references by structural hash, probed
/// linearly. A node that dies leaves its entry behind (dropping a node costs nothing here); dead
/// entries are skipped by lookups, reused by insertions and removed when the table is rebuilt,
/// which it is when half of it is in use, at a size for the live nodes alone.
struct Table {
    /// `None`: never used; a dead reference: a node that was.
    slots: Vec<(u64, Option<Weak<Inner>>)>,
    /// Slots that are not `None`.
    used: usize,
}

impl Default for Table {
    fn default() -> Self {
        Table { slots: vec![(0, None); 1 << 10], used: 0 }
    }
}

impl Table {
    fn find(&self, hash: u64, node: &Node) -> Option<Rc<Inner>> {
        let mask = self.slots.len() - 1;
        let mut i = hash as usize & mask;
        loop {
            let (h, entry) = &self.slots[i];
            let weak = entry.as_ref()?;
            if *h == hash
                && let Some(e) = weak.upgrade()
                && e.node == *node
            {
                return Some(e);
            }
            i = (i + 1) & mask;
        }
    }

    /// Adds a node known to be absent.
    fn insert(&mut self, hash: u64, e: &Rc<Inner>) {
        if 2 * (self.used + 1) > self.slots.len() {
            self.rebuild();
        }
        let mask = self.slots.len() - 1;
        let mut i = hash as usize & mask;
        loop {
            match &self.slots[i].1 {
                None => {
                    self.used += 1;
                    break;
                }
                Some(w) if w.strong_count() == 0 => break,
                Some(_) => i = (i + 1) & mask,
            }
        }
        self.slots[i] = (hash, Some(Rc::downgrade(e)));
    }

    /// Keeps the live nodes only, in a table a quarter full of them.
    fn rebuild(&mut self) {
        let live: Vec<(u64, Weak<Inner>)> = std::mem::take(&mut self.slots)
            .into_iter()
            .filter_map(|(h, w)| w.filter(|w| w.strong_count() > 0).map(|w| (h, w)))
            .collect();
        let size = (4 * live.len()).next_power_of_two().max(1 << 10);
        self.slots = vec![(0, None); size];
        self.used = live.len();
        let mask = size - 1;
        for (h, w) in live {
            let mut i = h as usize & mask;
            while self.slots[i].1.is_some() {
                i = (i + 1) & mask;
            }
            self.slots[i] = (h, Some(w));
        }
    }
}

/// Frees what the nodes that died left in this thread's table (a proc macro calls it when an
/// expansion is done, so that the compiler's thread keeps nothing of it).
pub fn release_dead_nodes() {
    TABLE.with(|table| table.borrow_mut().rebuild());
}

/// How many nodes of this thread's table are alive.
#[cfg(test)]
pub(crate) fn live_nodes() -> usize {
    TABLE.with(|table| {
        table.borrow().slots.iter().filter(|(_, w)| w.as_ref().is_some_and(|w| w.strong_count() > 0)).count()
    })
}

thread_local! {
    static TABLE: RefCell<Table> = RefCell::new(Table::default());
    static ZERO: Expr = Expr::from_node(Node::Num(Num(0.0)));
    static ONE: Expr = Expr::from_node(Node::Num(Num(1.0)));
}

impl PartialEq for Expr {
    /// Equal trees are one node.
    fn eq(&self, other: &Self) -> bool {
        Rc::ptr_eq(&self.0, &other.0)
    }
}
impl Eq for Expr {}

impl std::hash::Hash for Expr {
    fn hash<H: Hasher>(&self, h: &mut H) {
        h.write_u64(self.0.hash)
    }
}

impl PartialOrd for Expr {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Expr {
    /// The structural order of the nodes (variant, then fields, children lexicographically);
    /// shared subtrees compare equal at once.
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        if Rc::ptr_eq(&self.0, &other.0) {
            return std::cmp::Ordering::Equal;
        }
        self.0.node.cmp(&other.0.node)
    }
}

impl Default for Expr {
    /// Zero.
    fn default() -> Self {
        Expr::zero()
    }
}

impl Expr {
    /// The node.
    pub fn node(&self) -> &Node {
        &self.0.node
    }
    /// The one live node equal to `n`.
    fn from_node(n: Node) -> Self {
        let hash = node_hash(&n);
        let found = TABLE.with(|table| table.borrow().find(hash, &n));
        if let Some(existing) = found {
            // `n` (whose children the existing node shares) is dropped out of the table's borrow.
            return Expr(existing);
        }
        let e = Rc::new(Inner {
            node: n,
            hash,
            expanded: OnceCell::new(),
            simplified: OnceCell::new(),
            joined: OnceCell::new(),
            negation_first: OnceCell::new(),
            marked: Cell::new(false),
        });
        TABLE.with(|table| table.borrow_mut().insert(hash, &e));
        Expr(e)
    }

    /// `f(self)`, computed once per node and kept in `cell` of it.
    fn memoized(&self, cell: fn(&Inner) -> &OnceCell<Option<Expr>>, f: impl FnOnce(&Expr) -> Expr) -> Expr {
        if let Some(known) = cell(&self.0).get() {
            return known.clone().unwrap_or_else(|| self.clone());
        }
        let value = f(self);
        let _ = cell(&self.0).set((value != *self).then(|| value.clone()));
        value
    }

    /// Records that `self` is its own image under the function memoised in `cell` (for the
    /// results of idempotent functions).
    fn mark_fixed(&self, cell: fn(&Inner) -> &OnceCell<Option<Expr>>) {
        let _ = cell(&self.0).set(None);
    }

    /// [`super::simplify`] of this node, memoised: `f` computes it where it is not known yet.
    /// Simplification is idempotent, so its result is marked as its own.
    pub(crate) fn simplified_by(&self, f: impl FnOnce(&Expr) -> Expr) -> Expr {
        let value = self.memoized(|i| &i.simplified, f);
        value.mark_fixed(|i| &i.simplified);
        value
    }

    /// Records the simplifier's fact about this node.
    pub(crate) fn mark(&self) {
        self.0.marked.set(true);
    }

    /// Whether the simplifier recorded its fact about this node.
    pub(crate) fn is_marked(&self) -> bool {
        self.0.marked.get()
    }

    /// One pass of the simplifier's rules over this node, memoised.
    pub(crate) fn joined_by(&self, f: impl FnOnce(&Expr) -> Expr) -> Expr {
        self.memoized(|i| &i.joined, f)
    }

    /// The children of this node, borrowed.
    pub fn child_slice(&self) -> &[Expr] {
        match self.node() {
            Node::Num(_) | Node::Sym(_) => &[],
            Node::Add(v) | Node::Mul(v) => v,
            Node::Pow(b, _) => std::slice::from_ref(b),
            Node::Sin(x) | Node::Cos(x) => std::slice::from_ref(x),
        }
    }

    /// `true` for the number 1.
    pub fn is_one(&self) -> bool {
        self.as_num() == Some(1.0)
    }

    /// The number `x`.
    pub fn num(x: f64) -> Self {
        Expr::from_node(Node::Num(Num(if x == 0.0 { 0.0 } else { x })))
    }
    /// A symbol.
    pub fn sym(s: Sym) -> Self {
        Expr::from_node(Node::Sym(s))
    }
    /// A free symbol by name.
    pub fn named(name: &str) -> Self {
        Expr::sym(Sym::Named(name.to_string()))
    }
    /// `0`.
    pub fn zero() -> Self {
        ZERO.with(Expr::clone)
    }
    /// `1`.
    pub fn one() -> Self {
        ONE.with(Expr::clone)
    }
    /// The value if this is a number.
    pub fn as_num(&self) -> Option<f64> {
        match self.node() {
            Node::Num(n) => Some(n.0),
            _ => None,
        }
    }
    /// `true` for the number 0.
    pub fn is_zero(&self) -> bool {
        self.as_num() == Some(0.0)
    }

    /// The canonical sum of `terms`.
    ///
    /// Like terms are found by their monomials' factors (hashed from the factors' stored hashes,
    /// compared by identity), without building the monomials; a term without a like term is kept
    /// as it is. Coefficients are added in the order the terms come.
    pub fn add(terms: impl IntoIterator<Item = Expr>) -> Self {
        let mut flat: Vec<Expr> = Vec::new();
        for t in terms {
            match t.node() {
                Node::Add(inner) => flat.extend(inner.iter().cloned()),
                _ => flat.push(t),
            }
        }
        let mut constant = 0.0;
        let mut keyed: Vec<(u64, usize)> = Vec::with_capacity(flat.len());
        for (i, t) in flat.iter().enumerate() {
            match t.node() {
                Node::Num(n) => constant += n.0,
                _ => keyed.push((monomial_hash(t.monomial_factors()), i)),
            }
        }
        // Stable: like terms stay in the order they came.
        keyed.sort_by_key(|k| k.0);
        let mut out: Vec<Expr> = Vec::with_capacity(keyed.len() + 1);
        let mut start = 0;
        while start < keyed.len() {
            let mut end = start + 1;
            while end < keyed.len() && keyed[end].0 == keyed[start].0 {
                end += 1;
            }
            if end == start + 1 {
                out.push(flat[keyed[start].1].clone());
            } else {
                let mut merged = vec![false; end - start];
                for k in start..end {
                    if merged[k - start] {
                        continue;
                    }
                    let first = &flat[keyed[k].1];
                    let factors = first.monomial_factors();
                    let mut c = first.coefficient();
                    let mut alone = true;
                    for l in k + 1..end {
                        let other = &flat[keyed[l].1];
                        if !merged[l - start] && same_factors(other.monomial_factors(), factors) {
                            merged[l - start] = true;
                            c += other.coefficient();
                            alone = false;
                        }
                    }
                    if alone {
                        out.push(first.clone());
                    } else if c != 0.0 {
                        out.push(Expr::scaled_factors(c, factors));
                    }
                }
            }
            start = end;
        }
        if constant != 0.0 {
            out.push(Expr::num(constant));
        }
        sort_exprs(&mut out);
        match out.len() {
            0 => Expr::zero(),
            1 => out.pop().unwrap_or_else(Expr::zero),
            _ => Expr::from_node(Node::Add(out)),
        }
    }

    /// The factors of this term's monomial: all but a leading number.
    fn monomial_factors(&self) -> &[Expr] {
        match self.node() {
            Node::Mul(f) if matches!(f[0].node(), Node::Num(_)) => &f[1..],
            Node::Mul(f) => f,
            _ => std::slice::from_ref(self),
        }
    }

    /// The numeric coefficient of this term (`1` if it has none).
    pub(crate) fn coefficient(&self) -> f64 {
        match self.node() {
            Node::Num(n) => n.0,
            Node::Mul(f) => f[0].as_num().unwrap_or(1.0),
            _ => 1.0,
        }
    }

    /// `c` times the monomial of `factors` (canonical, without a numeric factor).
    fn scaled_factors(c: f64, factors: &[Expr]) -> Expr {
        match (c == 1.0, factors) {
            (true, [single]) => single.clone(),
            (true, _) => Expr::from_node(Node::Mul(factors.to_vec())),
            (false, _) => {
                let mut all = Vec::with_capacity(factors.len() + 1);
                all.push(Expr::num(c));
                all.extend(factors.iter().cloned());
                Expr::from_node(Node::Mul(all))
            }
        }
    }

    /// The canonical product of `factors`.
    pub fn mul(factors: impl IntoIterator<Item = Expr>) -> Self {
        let mut coefficient = 1.0;
        let mut powers = Powers::default();
        for f in factors {
            let inner = match f.node() {
                Node::Mul(inner) => inner.as_slice(),
                _ => std::slice::from_ref(&f),
            };
            for g in inner {
                match g.node() {
                    Node::Num(n) => coefficient *= n.0,
                    Node::Pow(b, e) => powers.push(b, *e),
                    _ => powers.push(g, 1),
                }
            }
        }
        if coefficient == 0.0 {
            return Expr::zero();
        }
        let mut out: Vec<Expr> = Vec::with_capacity(powers.entries.len() + 1);
        for (b, e) in powers.entries {
            match e {
                0 => {}
                1 => out.push(b),
                _ => out.push(b.pow(e)),
            }
        }
        sort_exprs(&mut out);
        // A number times one sum is that sum scaled: `-(a - b)` and `b - a` are one tree.
        if let [single] = out.as_slice()
            && let Node::Add(terms) = single.node()
            && coefficient != 1.0
        {
            return Expr::add(terms.iter().map(|t| Expr::mul([Expr::num(coefficient), t.clone()])));
        }
        if coefficient != 1.0 {
            out.insert(0, Expr::num(coefficient));
        }
        match out.len() {
            0 => Expr::one(),
            1 => out.pop().unwrap_or_else(Expr::one),
            _ => Expr::from_node(Node::Mul(out)),
        }
    }

    /// `(c, m)` with `self = c * m` and `m` free of a numeric factor.
    pub fn split_coefficient(&self) -> (f64, Expr) {
        match self.node() {
            Node::Num(n) => (n.0, Expr::one()),
            Node::Mul(f) => match f[0].node() {
                Node::Num(n) => {
                    let rest = &f[1..];
                    let m = if rest.len() == 1 {
                        rest[0].clone()
                    } else {
                        Expr::from_node(Node::Mul(rest.to_vec()))
                    };
                    (n.0, m)
                }
                _ => (1.0, self.clone()),
            },
            _ => (1.0, self.clone()),
        }
    }

    /// `self^n` for an integer `n`.
    pub fn pow(&self, n: i32) -> Self {
        match (n, self.node()) {
            (0, _) => Expr::one(),
            (1, _) => self.clone(),
            (_, Node::Num(x)) => Expr::num(x.0.powi(n)),
            (_, Node::Pow(b, e)) => b.pow(e * n),
            (_, Node::Mul(f)) => Expr::mul(f.iter().map(|g| g.pow(n))),
            _ => Expr::from_node(Node::Pow(self.clone(), n)),
        }
    }

    /// `sin(self)`, with `sin(-x) = -sin(x)` and `sin(0) = 0`.
    pub fn sin(&self) -> Self {
        if self.is_zero() {
            return Expr::zero();
        }
        match self.negated_if_first() {
            Some(negated) => -Expr::from_node(Node::Sin(negated)),
            None => Expr::from_node(Node::Sin(self.clone())),
        }
    }

    /// `cos(self)`, with `cos(-x) = cos(x)` and `cos(0) = 1`.
    pub fn cos(&self) -> Self {
        if self.is_zero() {
            return Expr::one();
        }
        match self.negated_if_first() {
            Some(negated) => Expr::from_node(Node::Cos(negated)),
            None => Expr::from_node(Node::Cos(self.clone())),
        }
    }

    /// `-self` if it comes first in the canonical order (the sign `sin`/`cos` take off their
    /// argument), else `None`. Which of the two comes first is kept in the node: the arguments
    /// of the trigonometric factors met again and again are not negated again to be compared.
    fn negated_if_first(&self) -> Option<Expr> {
        if let Some(false) = self.0.negation_first.get() {
            return None;
        }
        let negated = -self;
        let first = negated < *self;
        let _ = self.0.negation_first.set(first);
        first.then_some(negated)
    }

    /// Children of this node, in order.
    pub fn children(&self) -> Vec<Expr> {
        self.child_slice().to_vec()
    }

    /// The same node with new children (rebuilt canonically).
    pub fn with_children(&self, c: Vec<Expr>) -> Self {
        match self.node() {
            Node::Num(_) | Node::Sym(_) => self.clone(),
            Node::Add(_) => Expr::add(c),
            Node::Mul(_) => Expr::mul(c),
            Node::Pow(_, e) => c[0].pow(*e),
            Node::Sin(_) => c[0].sin(),
            Node::Cos(_) => c[0].cos(),
        }
    }

    /// Bottom-up rewrite: `f` sees every node after its children were rewritten. `f` must be a
    /// function of the node: each distinct subtree is rewritten once, however often it occurs.
    pub fn map_bottom_up(&self, f: &mut impl FnMut(Expr) -> Expr) -> Self {
        self.map_bottom_up_with(f, &mut ExprMap::default())
    }

    /// [`Expr::map_bottom_up`] with the rewrites of subtrees kept in `done` (shared by calls of
    /// one `f` on many expressions).
    pub(crate) fn map_bottom_up_with(
        &self,
        f: &mut impl FnMut(Expr) -> Expr,
        done: &mut ExprMap<Expr>,
    ) -> Self {
        fn walk(e: &Expr, f: &mut impl FnMut(Expr) -> Expr, done: &mut ExprMap<Expr>) -> Expr {
            if let Some(known) = done.get(e) {
                return known.clone();
            }
            let children = e.child_slice();
            let rebuilt = if children.is_empty() {
                e.clone()
            } else {
                let new: Vec<Expr> = children.iter().map(|c| walk(c, f, done)).collect();
                if new.iter().zip(children).all(|(a, b)| a == b) { e.clone() } else { e.with_children(new) }
            };
            let out = f(rebuilt);
            done.insert(e.clone(), out.clone());
            out
        }
        walk(self, f, done)
    }

    /// [`Expr::substitute`] with the substituted subtrees kept in `done`, for one `f`.
    pub(crate) fn substitute_with(
        &self,
        f: &impl Fn(&Sym) -> Option<Expr>,
        done: &mut ExprMap<Expr>,
    ) -> Self {
        self.map_bottom_up_with(
            &mut |e| match e.node() {
                Node::Sym(s) => f(s).unwrap_or(e),
                _ => e,
            },
            done,
        )
    }

    /// Replaces symbols for which `f` returns an expression.
    pub fn substitute(&self, f: &impl Fn(&Sym) -> Option<Expr>) -> Self {
        self.map_bottom_up(&mut |e| match e.node() {
            Node::Sym(s) => f(s).unwrap_or(e),
            _ => e,
        })
    }

    /// `true` if some symbol of the tree satisfies `pred`.
    pub fn contains(&self, pred: &impl Fn(&Sym) -> bool) -> bool {
        match self.node() {
            Node::Sym(s) => pred(s),
            _ => self.child_slice().iter().any(|c| c.contains(pred)),
        }
    }

    /// The numeric value, with `value` giving each symbol's.
    pub fn eval(&self, value: &impl Fn(&Sym) -> f64) -> f64 {
        match self.node() {
            Node::Num(n) => n.0,
            Node::Sym(s) => value(s),
            Node::Add(t) => t.iter().map(|e| e.eval(value)).sum(),
            Node::Mul(f) => f.iter().map(|e| e.eval(value)).product(),
            Node::Pow(b, n) => b.eval(value).powi(*n),
            Node::Sin(x) => x.eval(value).sin(),
            Node::Cos(x) => x.eval(value).cos(),
        }
    }

    /// [`Expr::eval`] with the values of subtrees kept in `known` (for one `value`), so that a
    /// subtree shared by many expressions is evaluated once.
    pub(crate) fn eval_with(&self, value: &impl Fn(&Sym) -> f64, known: &mut ExprMap<f64>) -> f64 {
        // Leaves are not worth keeping.
        let leaf = matches!(self.node(), Node::Num(_) | Node::Sym(_));
        if !leaf && let Some(&v) = known.get(self) {
            return v;
        }
        let v = match self.node() {
            Node::Num(n) => n.0,
            Node::Sym(s) => value(s),
            Node::Add(t) => t.iter().map(|e| e.eval_with(value, known)).sum(),
            Node::Mul(f) => f.iter().map(|e| e.eval_with(value, known)).product(),
            Node::Pow(b, n) => b.eval_with(value, known).powi(*n),
            Node::Sin(x) => x.eval_with(value, known).sin(),
            Node::Cos(x) => x.eval_with(value, known).cos(),
        };
        if !leaf {
            known.insert(self.clone(), v);
        }
        known.insert(self.clone(), v);
        v
    }

    /// The expression as a sum of monomials: products distributed over sums, positive integer
    /// powers of sums multiplied out, recursively (inside `sin`/`cos` too).
    ///
    /// A monomial is `c f1^k1 ... fn^kn` with each base `fi` a symbol, a `sin`/`cos`, or a sum
    /// raised to a negative power: `(a + b)^-1` has no finite expansion into monomials, so it stays
    /// an opaque factor, with its base expanded. Products of monomials are monomials again (their
    /// sums only meet with negative exponents), hence no sum is left inside a product or a positive
    /// power, and `expand` is idempotent. Two spellings of one rational function may stay distinct:
    /// `(a + b)^-2` is not `(a^2 + 2ab + b^2)^-1`.
    pub fn expand(&self) -> Self {
        let expanded = self.memoized(
            |i| &i.expanded,
            |e| match e.node() {
                Node::Num(_) | Node::Sym(_) => e.clone(),
                Node::Add(t) => {
                    let terms: Vec<Expr> = t.iter().map(Expr::expand).collect();
                    // A sum of its own terms' expansions is itself.
                    if same_factors(&terms, t) { e.clone() } else { Expr::add(terms) }
                }
                Node::Mul(f) => {
                    let factors: Vec<Expr> = f.iter().map(Expr::expand).collect();
                    // A product of expanded factors none of which is a sum or a positive power
                    // of one multiplies out to itself.
                    if same_factors(&factors, f) && !factors.iter().any(Expr::multiplies_out) {
                        return e.clone();
                    }
                    // Rebuilding the product first merges equal bases, so `(a + b)^-1 (a + b (c+1) - b c)`
                    // cancels to 1 instead of splitting into `a/(a + b) + b/(a + b)`.
                    multiply_out(&Expr::mul(factors))
                }
                // A monomial base spreads the power over its factors, which may turn its own
                // `(a + b)^-k` into a positive power to multiply out: `(x/(a+b))^-1 = a/x + b/x`.
                Node::Pow(b, n) => {
                    let base = b.expand();
                    if base == *b && !e.multiplies_out() {
                        return e.clone();
                    }
                    multiply_out(&base.pow(*n))
                }
                Node::Sin(x) => {
                    let arg = x.expand();
                    if arg == *x { e.clone() } else { arg.sin() }
                }
                Node::Cos(x) => {
                    let arg = x.expand();
                    if arg == *x { e.clone() } else { arg.cos() }
                }
            },
        );
        // Expansion is idempotent: the result is its own expansion.
        expanded.mark_fixed(|i| &i.expanded);
        expanded
    }

    /// A sum, or a positive power of a sum: a factor that a product multiplies out.
    fn multiplies_out(&self) -> bool {
        match self.node() {
            Node::Add(_) => true,
            Node::Pow(b, n) => *n > 0 && matches!(b.node(), Node::Add(_)),
            _ => false,
        }
    }

    /// The exponent of `base` among the factors of this term (`x^3 y` has `3` of `x`).
    ///
    /// Only direct factors count: for a term of an [`expand`](Expr::expand)ed sum that is every
    /// occurrence of a symbol `base`, except inside `sin`/`cos` or a negative power of a sum
    /// (`x/(1 + x)` has `1` of `x`). [`Expr::split_power`] rejects those.
    pub fn power_of(&self, base: &Expr) -> i32 {
        let one = |f: &Expr| match f.node() {
            Node::Pow(b, n) if b == base => *n,
            _ if f == base => 1,
            _ => 0,
        };
        match self.node() {
            Node::Mul(f) => f.iter().map(one).sum(),
            _ => one(self),
        }
    }

    /// `(p, c)` with `self = c x^p` and `c` free of the symbol `x`, for a term of an expanded sum;
    /// `None` if `x` also occurs inside a factor (`sin(x)`, `(1 + x)^-1`), where no power of it
    /// splits off.
    pub fn split_power(&self, x: &Sym) -> Option<(i32, Expr)> {
        let base = Expr::sym(x.clone());
        let p = self.power_of(&base);
        let cofactor = self * base.pow(-p);
        (!cofactor.contains(&|s| s == x)).then_some((p, cofactor))
    }

    /// The terms of the expanded sum (a single term if it is no sum).
    pub fn terms(&self) -> Vec<Expr> {
        match self.node() {
            Node::Add(t) => t.clone(),
            _ if self.is_zero() => vec![],
            _ => vec![self.clone()],
        }
    }

    /// Splits the expanded expression, linear in each of `xs`, into the coefficient of each
    /// and the rest, in one pass over its terms: a term goes to the first of `xs` among its
    /// factors. The same as collecting `xs[0]`, then `xs[1]` from the rest, and so on.
    pub fn collect_linear_many(&self, xs: &[Expr]) -> (Vec<Expr>, Expr) {
        let mut coefficients: Vec<Vec<Expr>> = vec![Vec::new(); xs.len()];
        let mut rest = Vec::new();
        for t in self.expand().terms() {
            let factors = match t.node() {
                Node::Mul(f) => f.as_slice(),
                _ => std::slice::from_ref(&t),
            };
            let found =
                xs.iter().enumerate().find_map(|(k, x)| factors.iter().position(|f| f == x).map(|i| (k, i)));
            match found {
                Some((k, i)) => {
                    let mut others = factors.to_vec();
                    others.remove(i);
                    coefficients[k].push(Expr::mul(others));
                }
                None => rest.push(t),
            }
        }
        (coefficients.into_iter().map(Expr::add).collect(), Expr::add(rest))
    }

    /// Splits the expanded expression, linear in `x`, as `(coefficient of x, rest)`.
    pub fn collect_linear(&self, x: &Expr) -> (Expr, Expr) {
        let mut coefficient = Vec::new();
        let mut rest = Vec::new();
        for t in self.expand().terms() {
            let factors = match t.node() {
                Node::Mul(f) => f.clone(),
                _ => vec![t.clone()],
            };
            match factors.iter().position(|f| f == x) {
                Some(i) => {
                    let mut others = factors.clone();
                    others.remove(i);
                    coefficient.push(Expr::mul(others));
                }
                None => rest.push(t),
            }
        }
        (Expr::add(coefficient), Expr::add(rest))
    }
}

/// The structural hash of a node: its variant and payload, and its children's stored hashes.
fn node_hash(n: &Node) -> u64 {
    let mut h = StructuralHasher::default();
    let children = match n {
        Node::Num(x) => {
            h.write_u64(0);
            h.write_u64(x.0.to_bits());
            &[]
        }
        Node::Sym(s) => {
            h.write_u64(1);
            s.hash(&mut h);
            &[]
        }
        Node::Add(v) => {
            h.write_u64(2);
            v.as_slice()
        }
        Node::Mul(v) => {
            h.write_u64(3);
            v.as_slice()
        }
        Node::Pow(b, e) => {
            h.write_u64(4);
            h.write_u64(u64::from(*e as u32));
            std::slice::from_ref(b)
        }
        Node::Sin(x) => {
            h.write_u64(5);
            std::slice::from_ref(x)
        }
        Node::Cos(x) => {
            h.write_u64(6);
            std::slice::from_ref(x)
        }
    };
    for c in children {
        h.write_u64(c.0.hash);
    }
    h.finish()
}

/// Sorts in the canonical order, stably: by insertion where there are few (the common case,
/// cheaper than the general sort in an unoptimised build).
fn sort_exprs(v: &mut [Expr]) {
    if v.len() > 16 {
        v.sort();
        return;
    }
    for i in 1..v.len() {
        let mut j = i;
        while j > 0 && v[j - 1] > v[j] {
            v.swap(j - 1, j);
            j -= 1;
        }
    }
}

/// Like factors merged: each distinct base with its accumulated exponent, in order of first
/// appearance. Few entries are searched in place, many through an index.
#[derive(Default)]
struct Powers {
    entries: Vec<(Expr, i32)>,
    index: Option<ExprMap<usize>>,
}

impl Powers {
    /// Up to this many entries a linear search is cheaper than hashing.
    const SCAN: usize = 8;

    fn push(&mut self, e: &Expr, amount: i32) {
        let found = match &self.index {
            Some(index) => index.get(e).copied(),
            None => {
                let mut i = 0;
                while i < self.entries.len() && self.entries[i].0 != *e {
                    i += 1;
                }
                (i < self.entries.len()).then_some(i)
            }
        };
        match found {
            Some(i) => self.entries[i].1 += amount,
            None => {
                self.entries.push((e.clone(), amount));
                let n = self.entries.len();
                match &mut self.index {
                    Some(index) => {
                        index.insert(e.clone(), n - 1);
                    }
                    None if n > Self::SCAN => {
                        self.index =
                            Some(self.entries.iter().enumerate().map(|(i, (x, _))| (x.clone(), i)).collect());
                    }
                    None => {}
                }
            }
        }
    }
}

/// A hash of a monomial by its factors (the monomial's own when it is a single factor).
fn monomial_hash(factors: &[Expr]) -> u64 {
    match factors {
        [single] => single.0.hash,
        _ => {
            let mut h = StructuralHasher::default();
            for f in factors {
                h.write_u64(f.0.hash);
            }
            h.finish()
        }
    }
}

/// Whether two monomials' factors are the same (canonical monomials: elementwise identity).
fn same_factors(a: &[Expr], b: &[Expr]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x == y)
}

/// A canonical product multiplied out. Its factors are expanded sums, monomials, or powers of
/// expanded sums, which [`Expr::mul`] forms when it merges equal sums (`(a + b)(a + b)` is
/// `(a + b)^2`): positive ones are multiplied out, negative ones kept.
fn multiply_out(product: &Expr) -> Expr {
    match product.node() {
        Node::Mul(f) => distribute(f),
        _ => distribute(std::slice::from_ref(product)),
    }
}

/// `prod(factors)`, every sum and positive power of a sum among them multiplied out.
fn distribute(factors: &[Expr]) -> Expr {
    let mut acc: Vec<Expr> = vec![Expr::one()];
    let times = |acc: &[Expr], terms: &[Expr]| -> Vec<Expr> {
        acc.iter().flat_map(|a| terms.iter().map(move |t| Expr::mul([a.clone(), t.clone()]))).collect()
    };
    for f in factors {
        match f.node() {
            Node::Add(t) => acc = times(&acc, t),
            Node::Pow(b, n) if *n > 0 && matches!(b.node(), Node::Add(_)) => {
                for _ in 0..*n {
                    acc = times(&acc, b.child_slice());
                }
            }
            _ => acc = times(&acc, std::slice::from_ref(f)),
        }
    }
    Expr::add(acc)
}

macro_rules! binary {
    ($trait:ident, $method:ident, $body:expr) => {
        impl std::ops::$trait<Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                let f: fn(Expr, Expr) -> Expr = $body;
                f(self, rhs)
            }
        }
        impl std::ops::$trait<&Expr> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                let f: fn(Expr, Expr) -> Expr = $body;
                f(self.clone(), rhs.clone())
            }
        }
        impl std::ops::$trait<Expr> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                let f: fn(Expr, Expr) -> Expr = $body;
                f(self.clone(), rhs)
            }
        }
        impl std::ops::$trait<&Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                let f: fn(Expr, Expr) -> Expr = $body;
                f(self, rhs.clone())
            }
        }
    };
}
binary!(Add, add, |a, b| Expr::add([a, b]));
binary!(Sub, sub, |a, b| Expr::add([a, -b]));
binary!(Mul, mul, |a, b| Expr::mul([a, b]));
binary!(Div, div, |a, b| Expr::mul([a, b.pow(-1)]));

impl std::ops::Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr::mul([Expr::num(-1.0), self])
    }
}
impl std::ops::Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        -self.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The memoised results refer to other nodes, never back (an expansion to itself is kept as
    /// `None`, results of idempotent functions are their own): once an expansion is dropped, none
    /// of its nodes is left alive in a compiler's long-lived thread.
    #[test]
    fn an_expansion_leaves_no_node_alive() {
        let src = "pub struct T { base: free, link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.01), \
                   link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6), link(E = 2e11, rho = 7800.0, A = 1e-5, l = 0.3) }";
        // The thread's constants 0 and 1 live on.
        drop((Expr::zero(), Expr::one()));
        let before = live_nodes();
        let tokens: proc_macro2::TokenStream = src.parse().unwrap();
        let out = crate::expand(tokens);
        assert!(!out.is_empty());
        assert_eq!(live_nodes(), before);
    }

    fn x() -> Expr {
        Expr::named("x")
    }
    fn y() -> Expr {
        Expr::named("y")
    }

    #[test]
    fn sums_merge_like_terms_and_fold_constants() {
        assert_eq!(x() + y() + x() + Expr::num(2.0) + Expr::num(-2.0), Expr::num(2.0) * x() + y());
        assert_eq!(x() - x(), Expr::zero());
        assert_eq!(y() + x(), x() + y());
    }

    #[test]
    fn products_merge_powers_and_fold_numbers() {
        assert_eq!(x() * x() * Expr::num(3.0) * Expr::num(0.5), Expr::num(1.5) * x().pow(2));
        assert_eq!(x() / x(), Expr::one());
        assert_eq!((Expr::num(2.0) * x()).pow(2), Expr::num(4.0) * x().pow(2));
        assert_eq!(Expr::num(2700.0) / Expr::num(70e9), Expr::num(2700.0 * (1.0 / 70e9)));
    }

    #[test]
    fn trigonometric_functions_take_a_canonical_sign() {
        assert_eq!((-x()).cos(), x().cos());
        assert_eq!((-x()).sin(), -x().sin());
        assert_eq!((y() - x()).sin(), -(x() - y()).sin());
        assert_eq!(Expr::zero().cos(), Expr::one());
    }

    /// A value for each named symbol, for checks by evaluation.
    fn at(s: &Sym) -> f64 {
        match s {
            Sym::Named(n) => match n.as_str() {
                "a" => 0.7,
                "b" => -1.3,
                "c" => 2.1,
                "x" => 0.4,
                _ => 1.9,
            },
            _ => 0.0,
        }
    }

    /// `x (a+b) (a + b (c+1) - b c)`: the last factor cancels to `a + b` only once expanded, and
    /// the rebuilt product merges it with its twin into `(a+b)²`, which must be multiplied out too.
    #[test]
    fn expansion_multiplies_out_powers_of_sums_that_appear_while_rebuilding() {
        use crate::symbolic::parse_test_expr as p;
        let e = p("x*(a + b)*(a + b*(c + 1) - b*c)");
        let expanded = e.expand();
        assert_eq!(expanded, p("x*a^2 + 2*x*a*b + x*b^2"));
        let (coefficient, rest) = expanded.collect_linear(&x());
        assert_eq!(coefficient, p("a^2 + 2*a*b + b^2"));
        assert!(rest.is_zero(), "{rest:?}");
        let (a, b) = (0.7, -1.3);
        assert!((coefficient.eval(&at) - (a + b) * (a + b)).abs() < 1e-12);
        assert_eq!(e.collect_linear(&x()).0, coefficient);
        assert!((expanded.eval(&at) - e.eval(&at)).abs() < 1e-12);
    }

    /// Negative powers of sums stay opaque factors, their bases expanded; a positive power that a
    /// negative power of a monomial uncovers is multiplied out.
    #[test]
    fn expansion_keeps_negative_powers_of_sums_as_factors() {
        use crate::symbolic::parse_test_expr as p;
        let e = p("(a + b*(c + 1) - b*c)^-2*(x + 1)");
        assert_eq!(e.expand(), p("x*(a + b)^-2 + (a + b)^-2"));
        let f = p("(x*(a + b)^-1*(c + 1) - x*c*(a + b)^-1)^-1");
        assert_eq!(f.expand(), p("a/x + b/x"));
        assert_eq!(p("(a + b)^-1*(a + b*(c + 1) - b*c)").expand(), Expr::one());
        for g in [e, f] {
            assert_eq!(g.expand().expand(), g.expand());
            assert!((g.expand().eval(&at) - g.eval(&at)).abs() < 1e-12);
        }
    }

    #[test]
    fn powers_split_off_only_where_the_symbol_is_a_direct_factor() {
        use crate::symbolic::parse_test_expr as p;
        let x = Sym::Named("x".into());
        assert_eq!(p("3*x^2*y").split_power(&x), Some((2, p("3*y"))));
        assert_eq!(p("y/x").split_power(&x), Some((-1, y())));
        assert_eq!(y().split_power(&x), Some((0, y())));
        let hidden = p("x*(a + b*(c + 1) - b*c + x)^-1").expand();
        assert_eq!(hidden.power_of(&Expr::named("x")), 1);
        assert_eq!(hidden.split_power(&x), None);
        assert_eq!(p("x*sin(x)").split_power(&x), None);
    }

    #[test]
    fn expansion_distributes_and_collects() {
        let e = ((x() + y()).pow(2) - x().pow(2) - y().pow(2)).expand();
        assert_eq!(e, Expr::num(2.0) * x() * y());
        let (c, rest) = (Expr::num(3.0) * x() * y() + y() + Expr::num(1.0)).collect_linear(&x());
        assert_eq!(c, Expr::num(3.0) * y());
        assert_eq!(rest, y() + Expr::one());
    }
}
