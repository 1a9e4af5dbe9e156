//! Expressions: hash-consed nodes, their canonical order, and the atoms.
//!
//! Every [`Expr`] is interned: two structurally equal expressions are the same allocation.
//! That makes equality and hashing O(1), lets memo tables key on node identity (so a
//! derivative of a DAG costs its number of distinct nodes, not its tree size), and gives
//! common-subexpression sharing to the evaluator for free. Unused nodes are freed: the
//! intern table holds weak references and is swept as it grows.
//!
//! The canonical order ([`Ord`] on `Expr`) is structural, never based on addresses, so a
//! result prints the same whatever order it was built in and on every run.

use std::cmp::Ordering;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hash, Hasher};
use std::sync::{Arc, Mutex, OnceLock, Weak};

use crate::names::check_name;
use crate::number::Number;
use crate::Error;

/// The elementary functions. `sqrt` is the power `1/2`, as in SymPy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func {
    /// Sine.
    Sin,
    /// Cosine.
    Cos,
    /// Tangent.
    Tan,
    /// Exponential.
    Exp,
    /// Natural logarithm.
    Ln,
    /// Absolute value.
    Abs,
    /// Sign: -1, 0 or 1.
    Sign,
    /// Hyperbolic sine.
    Sinh,
    /// Hyperbolic cosine.
    Cosh,
    /// Hyperbolic tangent.
    Tanh,
    /// Inverse sine, in [-π/2, π/2].
    Asin,
    /// Inverse cosine, in [0, π].
    Acos,
    /// Inverse tangent, in (-π/2, π/2). The two-argument form is [`Node::Atan2`].
    Atan,
}

impl Func {
    /// All functions, in canonical order.
    pub const ALL: [Func; 13] = [
        Func::Sin,
        Func::Cos,
        Func::Tan,
        Func::Exp,
        Func::Ln,
        Func::Abs,
        Func::Sign,
        Func::Sinh,
        Func::Cosh,
        Func::Tanh,
        Func::Asin,
        Func::Acos,
        Func::Atan,
    ];

    /// The name the parser reads and the text printer writes.
    pub fn name(self) -> &'static str {
        match self {
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Exp => "exp",
            Func::Ln => "ln",
            Func::Abs => "abs",
            Func::Sign => "sign",
            Func::Sinh => "sinh",
            Func::Cosh => "cosh",
            Func::Tanh => "tanh",
            Func::Asin => "asin",
            Func::Acos => "acos",
            Func::Atan => "atan",
        }
    }

    /// The f64 value of the function (the evaluator and the tree walk share it).
    pub fn apply(self, x: f64) -> f64 {
        match self {
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Tan => x.tan(),
            Func::Exp => x.exp(),
            Func::Ln => x.ln(),
            Func::Abs => x.abs(),
            Func::Sign => {
                if x > 0.0 {
                    1.0
                } else if x < 0.0 {
                    -1.0
                } else {
                    x // 0, -0 or NaN
                }
            }
            Func::Sinh => x.sinh(),
            Func::Cosh => x.cosh(),
            Func::Tanh => x.tanh(),
            Func::Asin => x.asin(),
            Func::Acos => x.acos(),
            Func::Atan => x.atan(),
        }
    }
}

/// One node of an expression. Read it with [`Expr::node`]; build expressions with the
/// constructors and operators of [`Expr`], which keep every node canonical.
#[derive(Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// An exact rational or a float.
    Number(Number),
    /// The constant π.
    Pi,
    /// A named constant (a parameter such as `m` or `g`).
    Constant(Arc<str>),
    /// The time variable, written `time`.
    Time,
    /// The `order`-th time derivative of the generalized coordinate `name`
    /// (0: the coordinate, 1: its speed, 2: its acceleration).
    Coordinate {
        /// The coordinate's name.
        name: Arc<str>,
        /// The speed's own name, when it has one (`omega` for `theta`).
        speed: Option<Arc<str>>,
        /// How many times the coordinate is differentiated with respect to time.
        order: u8,
    },
    /// A sum of at least two terms, flattened, like terms collected, sorted, with at most
    /// one number, first.
    Add(Vec<Expr>),
    /// A product of at least two factors, flattened, powers of equal bases merged, sorted,
    /// with at most one number (the coefficient), first.
    Mul(Vec<Expr>),
    /// `base ^ exponent`.
    Pow(Expr, Expr),
    /// A function applied to its argument.
    Function(Func, Expr),
    /// `atan2(y, x)`: the angle of the point (x, y), in (-π, π] (the argument order of
    /// C, NumPy and SymPy).
    Atan2(Expr, Expr),
}

struct Inner {
    node: Node,
    hash: u64,
    /// For a sum: whether it is primitive (no numeric content, does not read negative),
    /// computed once so that products need not rescan their sum factors.
    primitive: bool,
}

impl Drop for Inner {
    /// Frees a deep expression with a loop instead of one nested call per level, so that
    /// dropping `sin(sin(...(x)))` a million levels deep does not exhaust the stack.
    fn drop(&mut self) {
        let mut stack: Vec<Expr> = Vec::new();
        take_children(&mut self.node, &mut stack);
        while let Some(e) = stack.pop() {
            // The last handle to a node: take its children before it is freed.
            if let Ok(mut inner) = Arc::try_unwrap(e.0) {
                take_children(&mut inner.node, &mut stack);
            }
        }
    }
}

/// Moves the children that this node alone holds onto `stack` (the shared ones are
/// released at once: they are not freed, so they cannot recurse).
fn take_children(node: &mut Node, stack: &mut Vec<Expr>) {
    let mut keep = |e: Expr| {
        if Arc::strong_count(&e.0) == 1 {
            stack.push(e);
        }
    };
    if matches!(
        node,
        Node::Add(_) | Node::Mul(_) | Node::Pow(..) | Node::Function(..) | Node::Atan2(..)
    ) {
        match std::mem::replace(node, Node::Pi) {
            Node::Add(v) | Node::Mul(v) => v.into_iter().for_each(&mut keep),
            Node::Pow(b, e) | Node::Atan2(b, e) => {
                keep(b);
                keep(e);
            }
            Node::Function(_, x) => keep(x),
            _ => {}
        }
    }
}

/// A symbolic expression: a cheap, thread-safe handle to an interned, canonical node.
///
/// Build one with the constructors ([`Expr::constant`], [`Expr::coordinate`], ...), the
/// operators `+ - * /` (also with `i64` on either side), the methods [`Expr::pow`],
/// [`Expr::sin`], ..., or a [`Scope`](crate::Scope) that parses text.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::Expr;
/// let m = Expr::constant("m")?;
/// let x = Expr::coordinate("x")?;
/// let e1 = &m * &x + 2 * &x;
/// let e2 = Expr::int(2) * &x + &x * &m;
/// assert_eq!(e1, e2); // same canonical node
/// assert_eq!(e1.to_string(), "2*x + m*x");
/// # Ok::<(), resonance::sym::Error>(())
/// ```
#[derive(Clone)]
pub struct Expr(Arc<Inner>);

impl PartialEq for Expr {
    fn eq(&self, other: &Expr) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Eq for Expr {}

impl Hash for Expr {
    fn hash<H: Hasher>(&self, state: &mut H) {
        state.write_u64(self.0.hash);
    }
}

impl std::fmt::Debug for Expr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Expr({self})")
    }
}

/// A fast, deterministic hasher (the multiply-rotate hash of rustc's FxHash): node hashes
/// and memo tables hash small keys, where SipHash's protection is not needed.
#[derive(Default, Clone, Copy)]
pub(crate) struct FxHasher(u64);

const FX_SEED: u64 = 0x51_7c_c1_b7_27_22_0a_95;

impl Hasher for FxHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }
    fn write_u8(&mut self, n: u8) {
        self.write_u64(n.into());
    }
    fn write_u32(&mut self, n: u32) {
        self.write_u64(n.into());
    }
    fn write_usize(&mut self, n: usize) {
        self.write_u64(n as u64);
    }
    fn write_u64(&mut self, n: u64) {
        self.0 = (self.0.rotate_left(5) ^ n).wrapping_mul(FX_SEED);
    }
}

/// A hash map with the fast hasher, for memo tables keyed by node identity.
pub(crate) type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FxHasher>>;

/// Identity hasher for keys that are already hashes.
#[derive(Default)]
struct IdHasher(u64);

impl Hasher for IdHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 << 8) ^ u64::from(b) ^ (self.0 >> 56);
        }
    }
    fn write_u64(&mut self, n: u64) {
        self.0 = n;
    }
}

struct Table {
    buckets: HashMap<u64, Vec<Weak<Inner>>, BuildHasherDefault<IdHasher>>,
    entries: usize,
    sweep_at: usize,
}

fn table() -> &'static Mutex<Table> {
    static TABLE: OnceLock<Mutex<Table>> = OnceLock::new();
    TABLE.get_or_init(|| {
        Mutex::new(Table {
            buckets: HashMap::default(),
            entries: 0,
            sweep_at: 4096,
        })
    })
}

impl Expr {
    /// Interns a node that is already canonical.
    pub(crate) fn intern(node: Node) -> Expr {
        let mut hasher = FxHasher::default();
        node.hash(&mut hasher);
        // Final mix, so that nearby keys spread over the table.
        let hash = {
            let h = hasher.finish();
            (h ^ (h >> 29)).wrapping_mul(0xBF58_476D_1CE4_E5B9) ^ (h >> 32)
        };
        let mut table = table().lock().unwrap_or_else(|e| e.into_inner());
        let mut dead = 0;
        if let Some(bucket) = table.buckets.get_mut(&hash) {
            let before = bucket.len();
            // Drop the entries of freed nodes as we pass (a node freed and built again
            // would otherwise pile up dead entries under its hash).
            bucket.retain(|w| w.strong_count() > 0);
            dead = before - bucket.len();
            for weak in bucket.iter() {
                if let Some(inner) = weak.upgrade()
                    && inner.node == node
                {
                    table.entries -= dead;
                    return Expr(inner);
                }
            }
        }
        table.entries -= dead;
        let primitive = match &node {
            Node::Add(terms) => crate::simplify::is_primitive(terms),
            _ => false,
        };
        let inner = Arc::new(Inner {
            node,
            hash,
            primitive,
        });
        table
            .buckets
            .entry(hash)
            .or_default()
            .push(Arc::downgrade(&inner));
        table.entries += 1;
        if table.entries >= table.sweep_at {
            let mut live = 0;
            table.buckets.retain(|_, bucket| {
                bucket.retain(|w| w.strong_count() > 0);
                live += bucket.len();
                !bucket.is_empty()
            });
            table.entries = live;
            table.sweep_at = (2 * live).max(4096);
        }
        Expr(inner)
    }

    /// Whether this is a primitive sum (see [`crate::simplify`]).
    pub(crate) fn is_primitive_sum(&self) -> bool {
        self.0.primitive
    }

    /// The node this expression is.
    pub fn node(&self) -> &Node {
        &self.0.node
    }

    /// A stable identity of the node while it is alive (for memo tables).
    pub(crate) fn id(&self) -> usize {
        Arc::as_ptr(&self.0) as usize
    }

    /// A number (normalized: `Number::Rational(2, 4)` is `1/2`).
    pub fn number(n: Number) -> Expr {
        Expr::intern(Node::Number(n.normalized()))
    }

    /// The name of a variable: a constant's, a coordinate's (also for its derivatives, see
    /// [`derivative_order`](Expr::derivative_order)), or `time`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// let theta = Expr::coordinate_with_speed("theta", "omega")?;
    /// assert_eq!(theta.dt()?.name(), Some("theta"));
    /// assert_eq!(Expr::time().name(), Some("time"));
    /// assert_eq!(Expr::int(2).name(), None);
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn name(&self) -> Option<&str> {
        match self.node() {
            Node::Constant(n) | Node::Coordinate { name: n, .. } => Some(n),
            Node::Time => Some("time"),
            _ => None,
        }
    }

    /// The exact integer `n`.
    pub fn int(n: i64) -> Expr {
        Expr::number(Number::int(n))
    }

    /// The exact rational `num / den`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// assert_eq!(Expr::rational(6, -4)?.to_string(), "-3/2");
    /// assert_eq!(Expr::rational(1, 0).unwrap_err().to_string(),
    ///     "the rational 1/0 has a zero denominator");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn rational(num: i64, den: i64) -> Result<Expr, Error> {
        Number::rational(num, den)
            .map(Expr::number)
            .ok_or(Error::ZeroDenominator { num })
    }

    /// A float; NaN and infinities are refused because no expression can use them.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// assert_eq!(Expr::float(0.25)?.to_string(), "0.25");
    /// assert!(Expr::float(f64::NAN).is_err());
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn float(x: f64) -> Result<Expr, Error> {
        if x.is_finite() {
            Ok(Expr::number(Number::float(x)))
        } else {
            Err(Error::NotFinite {
                value: x.to_string(),
            })
        }
    }

    /// The undefined value (a NaN float), the result of dividing by an exact zero.
    pub(crate) fn undefined() -> Expr {
        Expr::number(Number::Float(f64::NAN))
    }

    /// The constant π.
    pub fn pi() -> Expr {
        Expr::intern(Node::Pi)
    }

    /// The time variable.
    pub fn time() -> Expr {
        Expr::intern(Node::Time)
    }

    /// A named constant; the name must obey the [naming rules](crate::names::check_name)
    /// and must not be `pi`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// assert_eq!(Expr::constant("k1")?.to_string(), "k1");
    /// assert!(Expr::constant("2k").is_err());
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn constant(name: &str) -> Result<Expr, Error> {
        check_declared_name(name, "constant")?;
        Ok(Expr::intern(Node::Constant(name.into())))
    }

    /// A generalized coordinate, a function of time: its speed is `q.dt()?`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// let q = Expr::coordinate("q1")?;
    /// assert_eq!(q.dt()?.dt()?.to_string(), "q1''");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn coordinate(name: &str) -> Result<Expr, Error> {
        check_declared_name(name, "coordinate")?;
        Ok(Expr::intern(Node::Coordinate {
            name: name.into(),
            speed: None,
            order: 0,
        }))
    }

    /// A generalized coordinate whose speed has its own name, as the course writes
    /// `omega` for the speed of `theta`. The speed prints as `omega`, the acceleration as
    /// `omega'`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// let theta = Expr::coordinate_with_speed("theta", "omega")?;
    /// assert_eq!(theta.dt()?.to_string(), "omega");
    /// assert_eq!(theta.dt()?.dt()?.to_string(), "omega'");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn coordinate_with_speed(name: &str, speed: &str) -> Result<Expr, Error> {
        check_declared_name(name, "coordinate")?;
        check_declared_name(speed, "speed")?;
        if name == speed {
            return Err(Error::Redeclared {
                name: name.to_string(),
            });
        }
        Ok(Expr::intern(Node::Coordinate {
            name: name.into(),
            speed: Some(speed.into()),
            order: 0,
        }))
    }

    /// The number, when this is one.
    pub fn as_number(&self) -> Option<Number> {
        match self.node() {
            Node::Number(n) => Some(*n),
            _ => None,
        }
    }

    /// Whether this is exactly zero.
    pub fn is_zero(&self) -> bool {
        self.as_number().is_some_and(Number::is_zero)
    }

    /// Whether this is exactly one.
    pub fn is_one(&self) -> bool {
        self.as_number().is_some_and(Number::is_one)
    }

    /// Whether this is a variable: a constant, `time`, or a coordinate or one of its
    /// derivatives (what [`diff`](Expr::diff) differentiates by and
    /// [`Program`](crate::Program) takes as input).
    pub fn is_variable(&self) -> bool {
        matches!(
            self.node(),
            Node::Constant(_) | Node::Time | Node::Coordinate { .. }
        )
    }

    /// The coordinate itself when this is a coordinate or one of its time derivatives.
    pub fn coordinate_base(&self) -> Option<Expr> {
        match self.node() {
            Node::Coordinate { name, speed, .. } => Some(Expr::intern(Node::Coordinate {
                name: name.clone(),
                speed: speed.clone(),
                order: 0,
            })),
            _ => None,
        }
    }

    /// The time-derivative order of a coordinate (0 for the coordinate, 1 for its speed).
    pub fn derivative_order(&self) -> Option<u8> {
        match self.node() {
            Node::Coordinate { order, .. } => Some(*order),
            _ => None,
        }
    }

    /// The children of this node, in canonical order.
    pub fn children(&self) -> Vec<Expr> {
        match self.node() {
            Node::Add(v) | Node::Mul(v) => v.clone(),
            Node::Pow(b, e) | Node::Atan2(b, e) => vec![b.clone(), e.clone()],
            Node::Function(_, a) => vec![a.clone()],
            _ => Vec::new(),
        }
    }

    /// The number of distinct nodes of the DAG (what memory and derivative cost scale with).
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// let x = Expr::constant("x")?;
    /// let s = x.sin();
    /// assert_eq!((&s * &x.cos() + s.pow(3)).dag_size(), 7);
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn dag_size(&self) -> usize {
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![self.clone()];
        while let Some(e) = stack.pop() {
            if seen.insert(e.id()) {
                stack.extend(e.children());
            }
        }
        seen.len()
    }

    /// The variables this expression depends on, in canonical order.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Expr, Scope};
    /// let mut s = Scope::new();
    /// s.constants(["m", "g"])?;
    /// s.coordinate("x")?;
    /// let names: Vec<String> = s.parse("m*x'^2/2 + m*g*x")?
    ///     .variables().iter().map(|v| v.to_string()).collect();
    /// assert_eq!(names, ["g", "m", "x", "x'"]);
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn variables(&self) -> Vec<Expr> {
        let mut seen = std::collections::HashSet::new();
        let mut out = Vec::new();
        let mut stack = vec![self.clone()];
        while let Some(e) = stack.pop() {
            if seen.insert(e.id()) {
                if e.is_variable() {
                    out.push(e.clone());
                }
                stack.extend(e.children());
            }
        }
        out.sort();
        out
    }

    /// Whether `var` occurs in this expression.
    pub fn depends_on(&self, var: &Expr) -> bool {
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![self.clone()];
        while let Some(e) = stack.pop() {
            if e == *var {
                return true;
            }
            if seen.insert(e.id()) {
                stack.extend(e.children());
            }
        }
        false
    }
}

/// Checks a name for a constant, coordinate or speed: the naming rules, not `pi`, and
/// not `t` (which the parser reads as time).
pub(crate) fn check_declared_name(name: &str, what: &'static str) -> Result<(), Error> {
    check_name(name, what)?;
    if name == "t" {
        return Err(Error::TimeAlias { what });
    }
    if name == "pi" {
        return Err(Error::BuiltinName {
            name: name.to_string(),
            what,
        });
    }
    Ok(())
}

pub(crate) fn one() -> &'static Expr {
    static ONE: OnceLock<Expr> = OnceLock::new();
    ONE.get_or_init(|| Expr::int(1))
}

/// The numeric coefficient and the other factors of a term.
pub(crate) fn split_coeff(e: &Expr) -> (Number, &[Expr]) {
    match e.node() {
        Node::Number(n) => (*n, &[]),
        Node::Mul(v) => match v[0].node() {
            Node::Number(n) => (*n, &v[1..]),
            _ => (Number::ONE, &v[..]),
        },
        _ => (Number::ONE, std::slice::from_ref(e)),
    }
}

/// Base and exponent of a factor (`x` is `x^1`).
pub(crate) fn base_exp(e: &Expr) -> (&Expr, &Expr) {
    match e.node() {
        Node::Pow(b, x) => (b, x),
        _ => (e, one()),
    }
}

fn rank(e: &Expr) -> u8 {
    match e.node() {
        Node::Number(_) => 0,
        Node::Pi => 1,
        Node::Constant(_) => 2,
        Node::Time => 3,
        Node::Coordinate { .. } => 4,
        Node::Function(..) | Node::Atan2(..) => 5,
        Node::Pow(..) => 6,
        Node::Add(_) => 7,
        Node::Mul(_) => 8,
    }
}

fn cmp_lists(a: &[Expr], b: &[Expr]) -> Ordering {
    for (x, y) in a.iter().zip(b) {
        let c = x.cmp(y);
        if c != Ordering::Equal {
            return c;
        }
    }
    a.len().cmp(&b.len())
}

fn cmp_factor(a: &Expr, b: &Expr) -> Ordering {
    let (ba, ea) = base_exp(a);
    let (bb, eb) = base_exp(b);
    cmp_atom(ba, bb).then_with(|| ea.cmp(eb))
}

fn cmp_atom(a: &Expr, b: &Expr) -> Ordering {
    if a == b {
        return Ordering::Equal;
    }
    rank(a)
        .cmp(&rank(b))
        .then_with(|| match (a.node(), b.node()) {
            (Node::Number(x), Node::Number(y)) => x.total_cmp(*y),
            (Node::Constant(x), Node::Constant(y)) => x.cmp(y),
            (
                Node::Coordinate {
                    name: n1,
                    speed: s1,
                    order: o1,
                },
                Node::Coordinate {
                    name: n2,
                    speed: s2,
                    order: o2,
                },
            ) => n1.cmp(n2).then_with(|| o1.cmp(o2)).then_with(|| s1.cmp(s2)),
            (Node::Function(f, x), Node::Function(g, y)) => f.cmp(g).then_with(|| x.cmp(y)),
            // Two-argument functions after the one-argument ones.
            (Node::Function(..), Node::Atan2(..)) => Ordering::Less,
            (Node::Atan2(..), Node::Function(..)) => Ordering::Greater,
            (Node::Atan2(y1, x1), Node::Atan2(y2, x2)) => y1.cmp(y2).then_with(|| x1.cmp(x2)),
            (Node::Pow(..), Node::Pow(..)) => cmp_factor(a, b),
            (Node::Add(x), Node::Add(y)) => cmp_lists(x, y),
            (Node::Mul(_), Node::Mul(_)) => a.cmp(b),
            _ => Ordering::Equal,
        })
}

impl Ord for Expr {
    /// The canonical order: by the non-numeric factors, compared from the most significant
    /// one down (factors rank constants < time < coordinates and their derivatives <
    /// functions < sums, each by name), then by the numeric coefficient; a number comes
    /// before everything else (`1 - cos(theta)`). Products sort their factors by it; sums
    /// first put the terms with the highest time derivatives and degree first (accelerations
    /// lead an equation of motion) and break ties by it.
    fn cmp(&self, other: &Expr) -> Ordering {
        if self == other {
            return Ordering::Equal;
        }
        let (ca, ra) = split_coeff(self);
        let (cb, rb) = split_coeff(other);
        // From the most significant factor down (functions, then coordinates, then
        // constants), so terms group by what varies: `l^2*m*omega' + g*l*m*sin(theta)`.
        for (x, y) in ra.iter().rev().zip(rb.iter().rev()) {
            let c = cmp_factor(x, y);
            if c != Ordering::Equal {
                return c;
            }
        }
        ra.len().cmp(&rb.len()).then_with(|| ca.total_cmp(cb))
    }
}

impl PartialOrd for Expr {
    fn partial_cmp(&self, other: &Expr) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
