//! Calculus: partial derivatives, the total time derivative, substitution, first-order
//! Taylor expansion, Jacobians and Hessians.
//!
//! Every walk is memoized on node identity, so its cost is the number of distinct nodes of
//! the DAG, not the size of the printed tree.

use crate::expr::{Expr, FastMap, Func, Node};
use crate::simplify::{add, atan2, function, mul, pow};
use crate::Error;

/// The derivative of one atom with respect to what is being differentiated by.
pub(crate) type AtomRule<'a> = dyn Fn(&Expr) -> Result<Expr, Error> + 'a;

pub(crate) fn derive(
    e: &Expr,
    atom: &AtomRule<'_>,
    memo: &mut FastMap<usize, Expr>,
) -> Result<Expr, Error> {
    if let Some(d) = memo.get(&e.id()) {
        return Ok(d.clone());
    }
    let zero = Expr::int(0);
    let d = match e.node() {
        Node::Number(_) | Node::Pi => zero,
        Node::Constant(_) | Node::Time | Node::Coordinate { .. } => atom(e)?,
        Node::Add(terms) => {
            let mut out = Vec::with_capacity(terms.len());
            for t in terms {
                out.push(derive(t, atom, memo)?);
            }
            add(out)
        }
        Node::Mul(factors) => {
            let mut out = Vec::new();
            for (i, f) in factors.iter().enumerate() {
                let df = derive(f, atom, memo)?;
                if df.is_zero() {
                    continue;
                }
                let mut term: Vec<Expr> = Vec::with_capacity(factors.len());
                term.extend(factors[..i].iter().cloned());
                term.push(df);
                term.extend(factors[i + 1..].iter().cloned());
                out.push(mul(term));
            }
            add(out)
        }
        Node::Pow(b, x) => {
            let db = derive(b, atom, memo)?;
            let dx = derive(x, atom, memo)?;
            if dx.is_zero() {
                // x * b^(x-1) * b'
                if db.is_zero() {
                    zero
                } else {
                    let x_minus_1 = add(vec![x.clone(), Expr::int(-1)]);
                    mul(vec![x.clone(), pow(b, &x_minus_1), db])
                }
            } else {
                // b^x * (x' ln b + x b' / b)
                let ln_b = function(Func::Ln, b);
                let inner = add(vec![
                    mul(vec![dx, ln_b]),
                    mul(vec![x.clone(), db, pow(b, &Expr::int(-1))]),
                ]);
                mul(vec![e.clone(), inner])
            }
        }
        Node::Function(f, x) => {
            let dx = derive(x, atom, memo)?;
            if dx.is_zero() {
                zero
            } else {
                let outer = match f {
                    Func::Sin => function(Func::Cos, x),
                    Func::Cos => mul(vec![Expr::int(-1), function(Func::Sin, x)]),
                    Func::Tan => add(vec![Expr::int(1), pow(e, &Expr::int(2))]),
                    Func::Exp => e.clone(),
                    Func::Ln => pow(x, &Expr::int(-1)),
                    Func::Abs => function(Func::Sign, x),
                    // Zero almost everywhere (the jump at 0 has no derivative).
                    Func::Sign => Expr::int(0),
                    Func::Sinh => function(Func::Cosh, x),
                    Func::Cosh => function(Func::Sinh, x),
                    Func::Tanh => add(vec![
                        Expr::int(1),
                        mul(vec![Expr::int(-1), pow(e, &Expr::int(2))]),
                    ]),
                    // ±1/sqrt(1 - x²) and 1/(1 + x²), as SymPy writes them.
                    Func::Asin | Func::Acos => {
                        let root = pow(
                            &add(vec![
                                Expr::int(1),
                                mul(vec![Expr::int(-1), pow(x, &Expr::int(2))]),
                            ]),
                            &Expr::rational(-1, 2)?,
                        );
                        if *f == Func::Asin {
                            root
                        } else {
                            mul(vec![Expr::int(-1), root])
                        }
                    }
                    Func::Atan => pow(
                        &add(vec![Expr::int(1), pow(x, &Expr::int(2))]),
                        &Expr::int(-1),
                    ),
                };
                mul(vec![outer, dx])
            }
        }
        Node::Atan2(y, x) => {
            // (x y' − y x') / (x² + y²)
            let dy = derive(y, atom, memo)?;
            let dx = derive(x, atom, memo)?;
            if dy.is_zero() && dx.is_zero() {
                zero
            } else {
                let r2 = add(vec![pow(x, &Expr::int(2)), pow(y, &Expr::int(2))]);
                mul(vec![
                    add(vec![
                        mul(vec![x.clone(), dy]),
                        mul(vec![Expr::int(-1), y.clone(), dx]),
                    ]),
                    pow(&r2, &Expr::int(-1)),
                ])
            }
        }
    };
    memo.insert(e.id(), d.clone());
    Ok(d)
}

impl Expr {
    /// The partial derivative with respect to a variable: a constant, `time`, or a
    /// coordinate or one of its derivatives, each taken as independent of the others
    /// (`∂/∂q` of `q'` is 0). For the derivative along a motion use [`Expr::dt`].
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["m", "l", "g"])?;
    /// let theta = s.coordinate_with_speed("theta", "omega")?;
    /// let energy = s.parse("m*l^2*omega^2/2 - m*g*l*(1 - cos(theta))")?;
    /// assert_eq!(energy.diff(&theta.dt()?)?.to_string(), "l^2*m*omega");
    /// assert_eq!(energy.diff(&theta)?.to_string(), "-g*l*m*sin(theta)");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn diff(&self, var: &Expr) -> Result<Expr, Error> {
        if !var.is_variable() {
            return Err(Error::NotAVariable {
                what: var.to_string(),
            });
        }
        let atom = |a: &Expr| Ok(Expr::int(i64::from(a == var)));
        derive(self, &atom, &mut FastMap::default())
    }

    /// The total time derivative, by the chain rule: `d/dt q = q'`, `d/dt q' = q''`,
    /// `d/dt time = 1`, constants are constant. This is what turns `∂L/∂q'` into the
    /// `d/dt (∂L/∂q')` of Lagrange's equations.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// s.constant("l")?;
    /// s.coordinate("q")?;
    /// let x = s.parse("l*sin(q)")?;
    /// assert_eq!(x.dt()?.to_string(), "l*q'*cos(q)");
    /// assert_eq!(x.dt()?.dt()?.to_string(), "l*q''*cos(q) - l*q'^2*sin(q)");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn dt(&self) -> Result<Expr, Error> {
        dt_all(std::slice::from_ref(self)).map(|mut v| v.remove(0))
    }

    /// Replaces every occurrence of each `from` (any subexpression, usually a variable)
    /// by its `to`, all at once, and brings the result to canonical form. A coordinate and
    /// its derivatives are distinct variables: substitute each one you mean.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Expr, Scope};
    /// let mut s = Scope::new();
    /// s.constant("l")?;
    /// let q = s.coordinate("q")?;
    /// let e = s.parse("l*cos(q) + q'")?;
    /// let at_rest = e.subs(&[(q.clone(), Expr::int(0)), (q.dt()?, Expr::int(0))]);
    /// assert_eq!(at_rest.to_string(), "l");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn subs(&self, pairs: &[(Expr, Expr)]) -> Expr {
        let map: FastMap<usize, Expr> = pairs.iter().map(|(f, t)| (f.id(), t.clone())).collect();
        subs(self, &map, &mut FastMap::default())
    }

    /// The first-order Taylor expansion about an operating point, given as
    /// `(variable, value)` pairs: `f(p) + Σ ∂f/∂x_i(p) (x_i − p_i)`. Variables not listed
    /// are kept symbolic (they enter the coefficients).
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Expr, Scope};
    /// let mut s = Scope::new();
    /// s.constants(["m", "g", "l"])?;
    /// let theta = s.coordinate("theta")?;
    /// let torque = s.parse("-m*g*l*sin(theta)")?;
    /// let linear = torque.linearize(&[(theta.clone(), Expr::int(0))])?;
    /// assert_eq!(linear.to_string(), "-g*l*m*theta");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn linearize(&self, point: &[(Expr, Expr)]) -> Result<Expr, Error> {
        let mut terms = vec![self.subs(point)];
        for (var, value) in point {
            let slope = self.diff(var)?.subs(point);
            terms.push(mul(vec![
                slope,
                add(vec![var.clone(), mul(vec![Expr::int(-1), value.clone()])]),
            ]));
        }
        Ok(add(terms))
    }

    /// The gradient: the partial derivatives with respect to each variable.
    pub fn gradient(&self, vars: &[Expr]) -> Result<Vec<Expr>, Error> {
        vars.iter().map(|v| self.diff(v)).collect()
    }

    /// The Hessian: `H[i][j] = ∂²f/∂x_i∂x_j` (symmetric; each entry computed once).
    ///
    /// With the speeds as variables, the Hessian of a kinetic energy is the mass matrix:
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["m1", "m2", "l1", "l2"])?;
    /// let q1 = s.coordinate("q1")?;
    /// let q2 = s.coordinate("q2")?;
    /// let t = s.parse("m1*l1^2*q1'^2/2 + m2*((l1*cos(q1)*q1' + l2*cos(q2)*q2')^2 \
    ///                  + (l1*sin(q1)*q1' + l2*sin(q2)*q2')^2)/2")?;
    /// let mass = t.hessian(&[q1.dt()?, q2.dt()?])?;
    /// assert_eq!(mass[0][1].to_string(), "l1*l2*m2*cos(q1 - q2)");
    /// assert_eq!(mass[0][0].to_string(), "l1^2*m1 + l1^2*m2");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn hessian(&self, vars: &[Expr]) -> Result<Vec<Vec<Expr>>, Error> {
        let grad = self.gradient(vars)?;
        let n = vars.len();
        let mut h = vec![vec![Expr::int(0); n]; n];
        for i in 0..n {
            for j in i..n {
                let d = grad[i].diff(&vars[j])?;
                h[j][i] = d.clone();
                h[i][j] = d;
            }
        }
        Ok(h)
    }
}

/// The total time derivatives of several expressions at once, sharing the work on their
/// common subexpressions (what `d/dt ∂L/∂q̇_k` for every `k` needs: the point velocities
/// appear in all of them).
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::{dt_all, Scope};
/// let mut s = Scope::new();
/// s.coordinates(["x", "y"])?;
/// let d = dt_all(&[s.parse("x*y")?, s.parse("sin(x*y)")?])?;
/// assert_eq!(d[1].to_string(), "cos(x*y)*(x'*y + x*y')");
/// # Ok::<(), resonance::sym::Error>(())
/// ```
pub fn dt_all(exprs: &[Expr]) -> Result<Vec<Expr>, Error> {
    let atom = |a: &Expr| match a.node() {
        Node::Time => Ok(Expr::int(1)),
        Node::Coordinate { name, speed, order } => {
            let order = order.checked_add(1).ok_or_else(|| Error::DerivativeOrder {
                name: name.to_string(),
            })?;
            Ok(Expr::intern(Node::Coordinate {
                name: name.clone(),
                speed: speed.clone(),
                order,
            }))
        }
        _ => Ok(Expr::int(0)),
    };
    let mut memo = FastMap::default();
    exprs.iter().map(|e| derive(e, &atom, &mut memo)).collect()
}

/// The Jacobian of an expression vector: `J[i][j] = ∂f_i/∂x_j`.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::{jacobian, Scope};
/// let mut s = Scope::new();
/// let x = s.coordinate("x")?;
/// let y = s.coordinate("y")?;
/// let f = [s.parse("x*y")?, s.parse("sin(x) + y^2")?];
/// let j = jacobian(&f, &[x, y])?;
/// let text: Vec<Vec<String>> =
///     j.iter().map(|row| row.iter().map(|e| e.to_string()).collect()).collect();
/// assert_eq!(text, [["y", "x"], ["cos(x)", "2*y"]]);
/// # Ok::<(), resonance::sym::Error>(())
/// ```
pub fn jacobian(exprs: &[Expr], vars: &[Expr]) -> Result<Vec<Vec<Expr>>, Error> {
    exprs.iter().map(|e| e.gradient(vars)).collect()
}

/// The Hessian of each expression of a vector: `H[k][i][j] = ∂²f_k/∂x_i∂x_j`.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::{hessians, Scope};
/// let mut s = Scope::new();
/// let x = s.coordinate("x")?;
/// let y = s.coordinate("y")?;
/// let h = hessians(&[s.parse("x^2*y")?, s.parse("x*y")?], &[x, y])?;
/// assert_eq!(h[0][0][1].to_string(), "2*x");
/// assert_eq!(h[1][1][0].to_string(), "1");
/// # Ok::<(), resonance::sym::Error>(())
/// ```
pub fn hessians(exprs: &[Expr], vars: &[Expr]) -> Result<Vec<Vec<Vec<Expr>>>, Error> {
    exprs.iter().map(|e| e.hessian(vars)).collect()
}

pub(crate) fn subs(e: &Expr, map: &FastMap<usize, Expr>, memo: &mut FastMap<usize, Expr>) -> Expr {
    if let Some(to) = map.get(&e.id()) {
        return to.clone();
    }
    if let Some(done) = memo.get(&e.id()) {
        return done.clone();
    }
    let out = match e.node() {
        Node::Add(v) => add(v.iter().map(|t| subs(t, map, memo)).collect()),
        Node::Mul(v) => mul(v.iter().map(|t| subs(t, map, memo)).collect()),
        Node::Pow(b, x) => pow(&subs(b, map, memo), &subs(x, map, memo)),
        Node::Function(f, x) => function(*f, &subs(x, map, memo)),
        Node::Atan2(y, x) => atan2(&subs(y, map, memo), &subs(x, map, memo)),
        _ => e.clone(),
    };
    memo.insert(e.id(), out.clone());
    out
}
