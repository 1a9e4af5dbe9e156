//! Lagrange's method: from the kinetic energy T, the potential energy V, Rayleigh's
//! dissipation function R and the generalized forces Q to the equations of motion
//!
//! ```text
//! d/dt ∂L/∂q̇ₖ − ∂L/∂qₖ + ∂R/∂q̇ₖ = Qₖ,   L = T − V,
//! ```
//!
//! in mass-matrix form `M(q) q̈ = f(q, q̇, t)`, and their linearization about an operating
//! point to `M δq̈ + C δq̇ + K δq = F(t)`.
//!
//! Why this route is fast: T is read off its structure as the quadratic form
//! `½ q̇ᵀ M q̇ + bᵀ q̇ + T₀` (no expansion), so M comes without differentiating, and the
//! velocity terms of f come from the Christoffel symbols of M, whose entries are small
//! products: the accelerations are never created, and the three parts of each symbol
//! cancel before anything is multiplied by the speeds. A kinetic energy that is not
//! quadratic in the speeds is differentiated as it is. The linearization differentiates f
//! with the other half of the operating point put in first (at rest the velocity terms
//! vanish), each variable over all the equations with one shared memo table. M is never
//! inverted symbolically.
//!
//! ```
//! use resonance_sym::{Lagrange, Scope};
//! let mut s = Scope::new();
//! s.constants(["m", "g", "l"])?;
//! s.coordinate_with_speed("theta", "omega")?;
//! let mut pendulum = Lagrange::new(&s)?;
//! pendulum
//!     .kinetic_energy("m*l^2*omega^2/2")?
//!     .potential_energy("-m*g*l*cos(theta)")?;
//! let eom = pendulum.equations_of_motion()?;
//! assert_eq!(eom.mass_matrix()[0][0].to_string(), "l^2*m");
//! assert_eq!(eom.forcing()[0].to_string(), "-g*l*m*sin(theta)");
//! let lin = eom.linearize(&[("theta", 0.into())])?;
//! assert_eq!(lin.stiffness()[0][0].to_string(), "g*l*m");
//! # Ok::<(), resonance_sym::Error>(())
//! ```

use std::fmt;

use crate::calculus::{derive, subs};
use crate::expr::{Expr, FastMap, Node};
use crate::names::{closest, list};
use crate::number::Number;
use crate::parse::Scope;
use crate::simplify::{add, mul};
use crate::Error;

/// Something that becomes an expression of a scope: text (parsed with the scope) or an
/// [`Expr`] (checked against it).
pub trait Term {
    /// The expression, or the parse error.
    fn to_expr(self, scope: &Scope) -> Result<Expr, Error>;
}

impl Term for &str {
    fn to_expr(self, scope: &Scope) -> Result<Expr, Error> {
        scope.parse(self)
    }
}

impl Term for &String {
    fn to_expr(self, scope: &Scope) -> Result<Expr, Error> {
        scope.parse(self)
    }
}

impl Term for String {
    fn to_expr(self, scope: &Scope) -> Result<Expr, Error> {
        scope.parse(&self)
    }
}

impl Term for Expr {
    fn to_expr(self, _: &Scope) -> Result<Expr, Error> {
        Ok(self)
    }
}

impl Term for &Expr {
    fn to_expr(self, _: &Scope) -> Result<Expr, Error> {
        Ok(self.clone())
    }
}

/// Lagrange's method for the generalized coordinates of a [`Scope`]: give the energies,
/// the dissipation function and the generalized forces, then ask for the
/// [equations of motion](Lagrange::equations_of_motion).
///
/// Every name an input uses must be declared in the scope: a constant, one of the
/// generalized coordinates or its speed, or `time`. Accelerations may not appear (they
/// belong to the equations, not to the energies).
#[derive(Clone, Debug)]
pub struct Lagrange {
    scope: Scope,
    coordinates: Vec<Expr>,
    speeds: Vec<Expr>,
    constants: Vec<Expr>,
    kinetic: Expr,
    potential: Expr,
    dissipation: Expr,
    forces: Vec<Expr>,
}

fn wrap(place: &str) -> impl Fn(Error) -> Error + '_ {
    move |error| match error {
        e @ Error::In { .. } => e,
        e => Error::In {
            place: place.to_string(),
            error: Box::new(e),
        },
    }
}

impl Lagrange {
    /// Lagrange's method with every coordinate declared in `scope` as a generalized
    /// coordinate, in declaration order.
    pub fn new(scope: &Scope) -> Result<Lagrange, Error> {
        let names: Vec<String> = scope
            .names()
            .filter(|n| {
                scope
                    .get(n)
                    .is_some_and(|e| e.derivative_order() == Some(0))
            })
            .map(str::to_string)
            .collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        Lagrange::with_coordinates(scope, &names)
    }

    /// Lagrange's method with the named coordinates of `scope` as the generalized
    /// coordinates, in this order (the order of the rows of the mass matrix).
    ///
    /// ```
    /// use resonance_sym::{Lagrange, Scope};
    /// let mut s = Scope::new();
    /// s.coordinate_with_speed("x", "v")?;
    /// let err = Lagrange::with_coordinates(&s, &["v"]).unwrap_err();
    /// assert_eq!(err.to_string(), "'v' is the speed of the coordinate 'x', but the list \
    ///     of generalized coordinates needs a coordinate; use 'x'");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn with_coordinates(scope: &Scope, names: &[&str]) -> Result<Lagrange, Error> {
        if names.is_empty() {
            return Err(Error::NoCoordinates);
        }
        let mut coordinates: Vec<Expr> = Vec::with_capacity(names.len());
        for &name in names {
            let q = coordinate_named(scope, name, "the list of generalized coordinates")?;
            if coordinates.contains(&q) {
                return Err(Error::Redeclared {
                    name: name.to_string(),
                });
            }
            coordinates.push(q);
        }
        let speeds = coordinates
            .iter()
            .map(Expr::dt)
            .collect::<Result<Vec<_>, _>>()?;
        let constants = scope
            .names()
            .filter_map(|n| scope.get(n))
            .filter(|e| matches!(e.node(), Node::Constant(_)))
            .cloned()
            .collect();
        let n = coordinates.len();
        Ok(Lagrange {
            scope: scope.clone(),
            coordinates,
            speeds,
            constants,
            kinetic: Expr::int(0),
            potential: Expr::int(0),
            dissipation: Expr::int(0),
            forces: vec![Expr::int(0); n],
        })
    }

    /// The generalized coordinates, in order.
    pub fn coordinates(&self) -> &[Expr] {
        &self.coordinates
    }

    /// Checks that `e` uses only declared names and no acceleration (nor a speed, when
    /// `speeds` is false), naming `place` in the message.
    fn check(&self, e: &Expr, place: &str, speeds: bool) -> Result<(), Error> {
        for v in e.variables() {
            match v.node() {
                Node::Time => {}
                Node::Constant(_) if self.constants.contains(&v) => {}
                Node::Coordinate { order: 0, .. } if self.coordinates.contains(&v) => {}
                Node::Coordinate { order: 1, .. } if self.speeds.contains(&v) => {
                    if !speeds {
                        return Err(Error::SpeedInPotential {
                            name: v.to_string(),
                        });
                    }
                }
                Node::Coordinate { order, .. }
                    if *order >= 2
                        && v.coordinate_base()
                            .is_some_and(|b| self.coordinates.contains(&b)) =>
                {
                    return Err(Error::AccelerationInInput {
                        name: v.to_string(),
                        place: place.to_string(),
                    });
                }
                _ => {
                    let name = v.to_string();
                    let declared: Vec<String> = self.declared();
                    return Err(Error::Undeclared {
                        suggestion: closest(&name, declared.iter().map(String::as_str))
                            .map(Into::into),
                        declared: list(&declared).into(),
                        place: place.into(),
                        name,
                    });
                }
            }
        }
        Ok(())
    }

    /// The names inputs may use, for messages.
    fn declared(&self) -> Vec<String> {
        let mut out: Vec<String> = self.constants.iter().map(Expr::to_string).collect();
        for (q, u) in self.coordinates.iter().zip(&self.speeds) {
            out.push(q.to_string());
            out.push(u.to_string());
        }
        out.push("time".to_string());
        out
    }

    fn input(&self, term: impl Term, place: &str, speeds: bool) -> Result<Expr, Error> {
        let e = term.to_expr(&self.scope).map_err(wrap(place))?;
        self.check(&e, place, speeds)?;
        Ok(e)
    }

    /// Adds to the kinetic energy T (a function of the coordinates, speeds, constants and
    /// time; usually quadratic in the speeds).
    pub fn kinetic_energy(&mut self, t: impl Term) -> Result<&mut Lagrange, Error> {
        let t = self.input(t, "kinetic energy", true)?;
        self.kinetic = &self.kinetic + t;
        Ok(self)
    }

    /// Adds to the potential energy V (a function of the coordinates, constants and time,
    /// not of the speeds).
    pub fn potential_energy(&mut self, v: impl Term) -> Result<&mut Lagrange, Error> {
        let v = self.input(v, "potential energy", false)?;
        self.potential = &self.potential + v;
        Ok(self)
    }

    /// Adds to Rayleigh's dissipation function R, whose derivative by a speed is the
    /// damping force on that coordinate (`c v²/2` gives the force `c v`).
    pub fn dissipation(&mut self, r: impl Term) -> Result<&mut Lagrange, Error> {
        let r = self.input(r, "dissipation function", true)?;
        self.dissipation = &self.dissipation + r;
        Ok(self)
    }

    /// Adds the generalized force `q` on the named coordinate (the virtual work of the
    /// applied forces per unit virtual displacement of it). It may depend on time, the
    /// constants, the coordinates and the speeds.
    ///
    /// ```
    /// use resonance_sym::{Lagrange, Scope};
    /// let mut s = Scope::new();
    /// s.constants(["m", "k", "F", "w"])?;
    /// s.coordinate_with_speed("x", "v")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*v^2/2")?.potential_energy("k*x^2/2")?;
    /// lm.generalized_force("x", "F*cos(w*time)")?;
    /// assert_eq!(lm.equations_of_motion()?.forcing()[0].to_string(), "-k*x + F*cos(w*time)");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn generalized_force(
        &mut self,
        coordinate: &str,
        q: impl Term,
    ) -> Result<&mut Lagrange, Error> {
        let place = format!("generalized force on '{coordinate}'");
        let c = coordinate_named(&self.scope, coordinate, &format!("the {place}"))?;
        let k = match self.coordinates.iter().position(|x| *x == c) {
            Some(k) => k,
            None => {
                let declared: Vec<String> = self.coordinates.iter().map(Expr::to_string).collect();
                return Err(Error::Undeclared {
                    name: coordinate.to_string(),
                    place: place.into(),
                    suggestion: None,
                    declared: list(&declared).into(),
                });
            }
        };
        let q = self.input(q, &place, true)?;
        self.forces[k] = &self.forces[k] + q;
        Ok(self)
    }

    /// The equations of motion in mass-matrix form `M(q, t) q̈ = f(q, q̇, t)`.
    ///
    /// `M` is the Hessian of T by the speeds; it must be invertible, which is checked at
    /// two generic points (a speed T does not depend on, or two coordinates describing one
    /// motion, are refused).
    pub fn equations_of_motion(&self) -> Result<EquationsOfMotion, Error> {
        // T is read as a quadratic form in the speeds (the usual case), else
        // differentiated as it is.
        let (mass, inertia) = match self.polynomial(&self.kinetic) {
            Some(parts) => self.inertia_quadratic(parts),
            // Expanded, T is a sum of monomials, which the canonical form contracts.
            None => self.inertia_general(&self.kinetic.expand())?,
        };
        for (k, row) in mass.iter().enumerate() {
            if row.iter().all(Expr::is_zero) {
                return Err(Error::MassMatrixZeroRow {
                    speed: self.speeds[k].to_string(),
                });
            }
        }
        let dv = diff_all(std::slice::from_ref(&self.potential), &self.coordinates);
        let dr = diff_all(std::slice::from_ref(&self.dissipation), &self.speeds);
        let forcing: Vec<Expr> = (0..self.coordinates.len())
            .map(|k| {
                add(vec![
                    inertia[k].clone(),
                    mul(vec![Expr::int(-1), dv[k][0].clone()]),
                    mul(vec![Expr::int(-1), dr[k][0].clone()]),
                    self.forces[k].clone(),
                ])
            })
            .collect();
        let eom = EquationsOfMotion {
            coordinates: self.coordinates.clone(),
            speeds: self.speeds.clone(),
            constants: self.constants.clone(),
            mass,
            forcing,
        };
        eom.check_mass_matrix()?;
        Ok(eom)
    }

    /// The time derivative along a motion with the accelerations zero: q → q̇, q̇ → 0,
    /// time → 1 (what d/dt ∂T/∂q̇ contributes to f).
    fn velocity_derivative(&self) -> impl Fn(&Expr) -> Result<Expr, Error> + '_ {
        move |a: &Expr| {
            Ok(match a.node() {
                Node::Time => Expr::int(1),
                Node::Coordinate { order: 0, .. } => {
                    match self.coordinates.iter().position(|q| q == a) {
                        Some(i) => self.speeds[i].clone(),
                        None => Expr::int(0),
                    }
                }
                _ => Expr::int(0),
            })
        }
    }

    /// T as `½ q̇ᵀ M q̇ + bᵀ q̇ + T₀` read off its structure, without expanding it:
    /// every node becomes a polynomial of degree ≤ 2 in the speeds whose coefficients are
    /// speed-free expressions (`None` when a speed sits inside a function, a division or
    /// a power other than a square, or the degree passes 2). Coefficients are summed
    /// before they are multiplied, so `cos a cos b + sin a sin b` meet in one sum and
    /// contract, as in the expanded form, at a fraction of the cost.
    fn polynomial(&self, kinetic: &Expr) -> Option<Quadratic> {
        let n = self.coordinates.len();
        let mut memo: FastMap<usize, Poly> = FastMap::default();
        let p = self.poly(kinetic, &mut memo)?;
        let mut mass = vec![vec![Expr::int(0); n]; n];
        for ((i, j), parts) in p.c2 {
            let c = add(parts);
            if i == j {
                mass[i][i] = mul(vec![Expr::int(2), c]).factor_terms();
            } else {
                let c = c.factor_terms();
                mass[i][j] = c.clone();
                mass[j][i] = c;
            }
        }
        let mut linear = vec![Expr::int(0); n];
        for (j, parts) in p.c1 {
            linear[j] = add(parts);
        }
        Some(Quadratic {
            mass,
            linear,
            rest: add(p.c0),
        })
    }

    fn poly(&self, e: &Expr, memo: &mut FastMap<usize, Poly>) -> Option<Poly> {
        if let Some(p) = memo.get(&e.id()) {
            return Some(p.clone());
        }
        let constant = || Poly {
            c0: vec![e.clone()],
            ..Poly::default()
        };
        let p = match e.node() {
            Node::Coordinate { order: 1, .. } => match self.speeds.iter().position(|u| u == e) {
                Some(j) => Poly {
                    c1: vec![(j, vec![Expr::int(1)])],
                    ..Poly::default()
                },
                None => constant(),
            },
            Node::Coordinate { order, .. } if *order >= 2 => return None,
            Node::Add(terms) => {
                let mut out = Poly::default();
                let mut all_constant = true;
                for t in terms {
                    let p = self.poly(t, memo)?;
                    all_constant &= p.is_constant();
                    out.absorb(p);
                }
                if all_constant {
                    constant()
                } else {
                    out
                }
            }
            Node::Mul(factors) => {
                let polys = factors
                    .iter()
                    .map(|f| self.poly(f, memo))
                    .collect::<Option<Vec<Poly>>>()?;
                if polys.iter().all(Poly::is_constant) {
                    constant()
                } else {
                    // The speed-free factors as one coefficient, then the others.
                    let mut fixed = Vec::new();
                    let mut varying = Vec::new();
                    for (p, f) in polys.into_iter().zip(factors) {
                        if p.is_constant() {
                            fixed.push(f.clone());
                        } else {
                            varying.push(p);
                        }
                    }
                    let mut acc = Poly {
                        c0: vec![mul(fixed)],
                        ..Poly::default()
                    };
                    for p in &varying {
                        acc = acc.times(p)?;
                    }
                    acc
                }
            }
            Node::Pow(b, x) => {
                let pb = self.poly(b, memo)?;
                if pb.is_constant() {
                    if self.poly(x, memo)?.is_constant() {
                        constant()
                    } else {
                        return None;
                    }
                } else if x.as_number() == Some(Number::int(2)) {
                    pb.times(&pb)?
                } else {
                    return None;
                }
            }
            Node::Function(_, x) => {
                if self.poly(x, memo)?.is_constant() {
                    constant()
                } else {
                    return None;
                }
            }
            _ => constant(),
        };
        memo.insert(e.id(), p.clone());
        Some(p)
    }

    /// M and the inertia part of f, `∂T/∂q − (d/dt ∂T/∂q̇ without the accelerations)`,
    /// from the quadratic form, through the Christoffel symbols
    /// `Γₖᵢⱼ = ½(∂Mₖᵢ/∂qⱼ + ∂Mₖⱼ/∂qᵢ − ∂Mᵢⱼ/∂qₖ)`: `−Σ Γₖᵢⱼ q̇ᵢ q̇ⱼ`, plus the gyroscopic
    /// terms of b and the explicit time derivatives. Only the small entries of M and b
    /// are differentiated, and the three parts of each symbol cancel before anything is
    /// multiplied by the speeds, so nothing needs expanding.
    fn inertia_quadratic(&self, t: Quadratic) -> (Vec<Vec<Expr>>, Vec<Expr>) {
        let n = self.coordinates.len();
        let half = Expr::rational(1, 2).unwrap_or_else(|_| Expr::int(0));
        let time = Expr::time();
        let partial = |e: &Expr, var: &Expr| -> Expr {
            let atom = |a: &Expr| Ok(Expr::int(i64::from(a == var)));
            derive(e, &atom, &mut FastMap::default()).unwrap_or_else(|_| Expr::int(0))
        };
        // The coordinates an entry depends on, and whether it depends on time.
        let depends = |e: &Expr| -> (Vec<usize>, bool) {
            let vars = e.variables();
            let qs = vars
                .iter()
                .filter_map(|v| self.coordinates.iter().position(|q| q == v))
                .collect();
            (qs, vars.contains(&time))
        };
        // symbols[(k, i, j)] with i <= j collects the parts of Γₖᵢⱼ + Γₖⱼᵢ (i < j) or Γₖᵢᵢ.
        let mut symbols: std::collections::BTreeMap<(usize, usize, usize), Vec<Expr>> =
            std::collections::BTreeMap::new();
        let mut key = |k: usize, i: usize, j: usize, e: Expr| {
            symbols.entry((k, i.min(j), i.max(j))).or_default().push(e)
        };
        let mut inertia: Vec<Vec<Expr>> = vec![Vec::new(); n];
        for (a, row) in t.mass.iter().enumerate() {
            for (b, m) in row.iter().enumerate() {
                if m.is_zero() {
                    continue;
                }
                let (qs, timed) = depends(m);
                for c in qs {
                    let d = mul(vec![half.clone(), partial(m, &self.coordinates[c])]);
                    key(a, b, c, d.clone()); // ∂Mₖᵢ/∂qⱼ with k = a, i = b, j = c
                    key(a, c, b, d.clone()); // ∂Mₖⱼ/∂qᵢ with k = a, j = b, i = c
                    key(c, a, b, -d); // −∂Mᵢⱼ/∂qₖ with i = a, j = b, k = c
                }
                if timed {
                    // d/dt ∂T/∂q̇ₐ ⊃ ∂Mₐᵦ/∂t q̇ᵦ.
                    let d = partial(m, &time);
                    inertia[a].push(mul(vec![Expr::int(-1), d, self.speeds[b].clone()]));
                }
            }
        }
        for ((k, i, j), parts) in symbols {
            let gamma = add(parts);
            if !gamma.is_zero() {
                inertia[k].push(mul(vec![
                    Expr::int(-1),
                    gamma,
                    self.speeds[i].clone(),
                    self.speeds[j].clone(),
                ]));
            }
        }
        // Linear terms b: Σᵢ (∂bᵢ/∂qₖ − ∂bₖ/∂qᵢ) q̇ᵢ − ∂bₖ/∂t.
        let mut gyroscopic: Vec<Vec<Vec<Expr>>> = vec![vec![Vec::new(); n]; n];
        for (i, b) in t.linear.iter().enumerate() {
            if b.is_zero() {
                continue;
            }
            let (qs, timed) = depends(b);
            for k in qs {
                let d = partial(b, &self.coordinates[k]);
                gyroscopic[k][i].push(d.clone());
                gyroscopic[i][k].push(-d);
            }
            if timed {
                inertia[i].push(-partial(b, &time));
            }
        }
        for (k, row) in gyroscopic.into_iter().enumerate() {
            for (i, parts) in row.into_iter().enumerate() {
                let g = add(parts);
                if !g.is_zero() {
                    inertia[k].push(mul(vec![g, self.speeds[i].clone()]));
                }
            }
        }
        let (qs, _) = depends(&t.rest);
        for k in qs {
            inertia[k].push(partial(&t.rest, &self.coordinates[k]));
        }
        (t.mass, inertia.into_iter().map(add).collect())
    }

    /// M and the inertia part of f for any T, by differentiation.
    fn inertia_general(&self, kinetic: &Expr) -> Result<(Vec<Vec<Expr>>, Vec<Expr>), Error> {
        let n = self.coordinates.len();
        // Momenta p_k = ∂T/∂q̇_k, then M[k][j] = ∂p_k/∂q̇_j, one pass per speed.
        let momenta = diff_all(std::slice::from_ref(kinetic), &self.speeds);
        let momenta: Vec<Expr> = momenta.into_iter().map(|mut v| v.remove(0)).collect();
        let columns = diff_all(&momenta, &self.speeds);
        let mut mass = vec![vec![Expr::int(0); n]; n];
        for (j, column) in columns.into_iter().enumerate() {
            for (k, e) in column.into_iter().enumerate() {
                mass[k][j] = e;
            }
        }
        let velocity = self.velocity_derivative();
        let mut memo = FastMap::default();
        let dt = diff_all(std::slice::from_ref(kinetic), &self.coordinates);
        let mut inertia = Vec::with_capacity(n);
        for (k, p) in momenta.iter().enumerate() {
            let dp = derive(p, &velocity, &mut memo)?;
            // Expanded so the products of the chain rule contract.
            inertia.push(add(vec![
                dt[k][0].clone(),
                mul(vec![Expr::int(-1), dp.expand()]),
            ]));
        }
        Ok((mass, inertia))
    }
}

/// A polynomial of degree ≤ 2 in the speeds: each coefficient is a list of speed-free
/// parts to be summed; `c1` is keyed by speed, `c2` by speed pairs `(i, j)` with `i ≤ j`.
#[derive(Clone, Default)]
struct Poly {
    c0: Vec<Expr>,
    c1: Vec<(usize, Vec<Expr>)>,
    c2: std::collections::BTreeMap<(usize, usize), Vec<Expr>>,
}

impl Poly {
    fn is_constant(&self) -> bool {
        self.c1.is_empty() && self.c2.is_empty()
    }

    fn degree(&self) -> usize {
        if !self.c2.is_empty() {
            2
        } else if !self.c1.is_empty() {
            1
        } else {
            0
        }
    }

    fn absorb(&mut self, other: Poly) {
        self.c0.extend(other.c0);
        for (j, parts) in other.c1 {
            match self.c1.iter_mut().find(|(i, _)| *i == j) {
                Some((_, mine)) => mine.extend(parts),
                None => self.c1.push((j, parts)),
            }
        }
        for (key, parts) in other.c2 {
            self.c2.entry(key).or_default().extend(parts);
        }
    }

    /// The product, or `None` past degree 2. Each coefficient is summed first.
    fn times(&self, other: &Poly) -> Option<Poly> {
        if self.degree() + other.degree() > 2 {
            return None;
        }
        let sum = |parts: &[Expr]| add(parts.to_vec());
        let (a0, b0) = (sum(&self.c0), sum(&other.c0));
        let mut out = Poly::default();
        if !a0.is_zero() && !b0.is_zero() {
            out.c0.push(mul(vec![a0.clone(), b0.clone()]));
        }
        for (x0, x1) in [(&a0, &other.c1), (&b0, &self.c1)] {
            if x0.is_zero() {
                continue;
            }
            for (j, parts) in x1 {
                let term = mul(vec![x0.clone(), sum(parts)]);
                match out.c1.iter_mut().find(|(i, _)| i == j) {
                    Some((_, mine)) => mine.push(term),
                    None => out.c1.push((*j, vec![term])),
                }
            }
        }
        for (i, pi) in &self.c1 {
            let ci = sum(pi);
            for (j, pj) in &other.c1 {
                let key = ((*i).min(*j), (*i).max(*j));
                out.c2
                    .entry(key)
                    .or_default()
                    .push(mul(vec![ci.clone(), sum(pj)]));
            }
        }
        for (x0, x2) in [(&a0, &other.c2), (&b0, &self.c2)] {
            if x0.is_zero() {
                continue;
            }
            for (key, parts) in x2 {
                out.c2
                    .entry(*key)
                    .or_default()
                    .push(mul(vec![x0.clone(), sum(parts)]));
            }
        }
        Some(out)
    }
}

/// A kinetic energy split as `½ q̇ᵀ M q̇ + bᵀ q̇ + T₀`.
struct Quadratic {
    mass: Vec<Vec<Expr>>,
    linear: Vec<Expr>,
    rest: Expr,
}

/// The coordinate a name stands for in `scope`, or why it is not one.
fn coordinate_named(scope: &Scope, name: &str, place: &str) -> Result<Expr, Error> {
    match scope.get(name) {
        Some(e) => match e.node() {
            Node::Coordinate { order: 0, .. } => Ok(e.clone()),
            Node::Coordinate { .. } if e.derivative_order() == Some(1) => {
                Err(Error::SpeedAsCoordinate {
                    name: name.to_string(),
                    coordinate: e
                        .coordinate_base()
                        .map(|b| b.to_string())
                        .unwrap_or_default(),
                    place: place.to_string(),
                })
            }
            _ => Err(Error::WrongKind {
                name: name.to_string(),
                kind: "a constant",
                place: place.into(),
                needed: "a coordinate",
            }),
        },
        None => {
            let coordinates: Vec<String> = scope
                .names()
                .filter(|n| {
                    scope
                        .get(n)
                        .is_some_and(|e| e.derivative_order() == Some(0))
                })
                .map(str::to_string)
                .collect();
            Err(Error::Undeclared {
                name: name.to_string(),
                place: place.trim_start_matches("the ").into(),
                suggestion: closest(name, coordinates.iter().map(String::as_str)).map(Into::into),
                declared: list(&coordinates).into(),
            })
        }
    }
}

/// The directional derivatives `Σⱼ ∂e/∂xⱼ tⱼ` of several expressions along the
/// `tangents` (any expressions, usually fresh constants), in one pass with a shared memo
/// table: what forward-mode automatic differentiation (dual numbers) of the compiled
/// expressions computes, as expressions.
///
/// ```
/// use resonance_sym::{lagrange::directional_derivatives, Expr, Scope};
/// let mut s = Scope::new();
/// let x = s.coordinate("x")?;
/// let t = Expr::constant("t_x")?;
/// let d = directional_derivatives(&[s.parse("x^3")?], &[x], &[t])?;
/// assert_eq!(d[0].to_string(), "3*t_x*x^2");
/// # Ok::<(), resonance_sym::Error>(())
/// ```
pub fn directional_derivatives(
    exprs: &[Expr],
    vars: &[Expr],
    tangents: &[Expr],
) -> Result<Vec<Expr>, Error> {
    if vars.len() != tangents.len() {
        return Err(Error::Length {
            what: "tangents",
            expected: vars.len(),
            found: tangents.len(),
        });
    }
    let atom = |a: &Expr| {
        Ok(match vars.iter().position(|v| v == a) {
            Some(j) => tangents[j].clone(),
            None => Expr::int(0),
        })
    };
    let mut memo = FastMap::default();
    exprs.iter().map(|e| derive(e, &atom, &mut memo)).collect()
}

/// `out[j][k] = ∂exprs[k]/∂vars[j]`, one pass per variable over all the expressions with
/// a shared memo table.
fn diff_all(exprs: &[Expr], vars: &[Expr]) -> Vec<Vec<Expr>> {
    vars.iter()
        .map(|var| {
            let atom = |a: &Expr| Ok(Expr::int(i64::from(a == var)));
            let mut memo = FastMap::default();
            exprs
                .iter()
                .map(|e| derive(e, &atom, &mut memo).unwrap_or_else(|_| Expr::int(0)))
                .collect()
        })
        .collect()
}

/// Substitutes `pairs` into every expression, sharing the work.
fn subs_all<'a>(
    exprs: impl IntoIterator<Item = &'a Expr>,
    pairs: &[(Expr, Expr)],
    memo: &mut FastMap<usize, Expr>,
) -> Vec<Expr> {
    let map: FastMap<usize, Expr> = pairs.iter().map(|(f, t)| (f.id(), t.clone())).collect();
    exprs.into_iter().map(|e| subs(e, &map, memo)).collect()
}

/// The equations of motion `M(q, t) q̈ = f(q, q̇, t)` from [`Lagrange`].
///
/// Row k is Lagrange's equation of coordinate k. `f` is what SymPy calls the forcing:
/// everything but the inertia terms, moved to the right-hand side.
#[derive(Clone, Debug, PartialEq)]
pub struct EquationsOfMotion {
    coordinates: Vec<Expr>,
    speeds: Vec<Expr>,
    constants: Vec<Expr>,
    mass: Vec<Vec<Expr>>,
    forcing: Vec<Expr>,
}

impl EquationsOfMotion {
    /// The generalized coordinates, in order.
    pub fn coordinates(&self) -> &[Expr] {
        &self.coordinates
    }

    /// Their speeds, in order.
    pub fn speeds(&self) -> &[Expr] {
        &self.speeds
    }

    /// The constants of the scope, in declaration order.
    pub fn constants(&self) -> &[Expr] {
        &self.constants
    }

    /// The mass matrix M(q, t), symmetric.
    pub fn mass_matrix(&self) -> &[Vec<Expr>] {
        &self.mass
    }

    /// The right-hand side f(q, q̇, t): the generalized forces, less the velocity terms of
    /// the inertia (centripetal and Coriolis), the damping and the conservative forces.
    pub fn forcing(&self) -> &[Expr] {
        &self.forcing
    }

    /// The equations as expressions that vanish along a motion: `M q̈ − f`.
    pub fn equations(&self) -> Vec<Expr> {
        let accelerations: Vec<Expr> = self.speeds.iter().filter_map(|u| u.dt().ok()).collect();
        self.mass
            .iter()
            .zip(&self.forcing)
            .map(|(row, f)| {
                let mut terms: Vec<Expr> =
                    row.iter().zip(&accelerations).map(|(m, a)| m * a).collect();
                terms.push(-f);
                add(terms)
            })
            .collect()
    }

    /// M and f in Unicode, as aligned rows (`M = [ … ]`, then `f = [ … ]`).
    ///
    /// ```
    /// use resonance_sym::{Lagrange, Scope};
    /// let mut s = Scope::new();
    /// s.constants(["m", "k"])?;
    /// s.coordinate_with_speed("x", "v")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*v^2/2")?.potential_energy("k*x^2/2")?;
    /// assert_eq!(lm.equations_of_motion()?.to_unicode(), "M = [ m ]\nf = [ −k·x ]\n");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn to_unicode(&self) -> String {
        struct Text<'a>(&'a EquationsOfMotion);
        impl fmt::Display for Text<'_> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write_matrix(f, "M", &self.0.mass)?;
                let forcing: Vec<Vec<Expr>> =
                    self.0.forcing.iter().map(|e| vec![e.clone()]).collect();
                write_matrix(f, "f", &forcing)
            }
        }
        Text(self).to_string()
    }

    /// M and f as LaTeX, `M q̈ = f`.
    pub fn to_latex(&self) -> String {
        let accelerations: Vec<Vec<Expr>> = self
            .speeds
            .iter()
            .filter_map(|u| u.dt().ok())
            .map(|a| vec![a])
            .collect();
        let f: Vec<Vec<Expr>> = self.forcing.iter().map(|e| vec![e.clone()]).collect();
        format!(
            "{} {} = {}",
            crate::latex_matrix(&self.mass),
            crate::latex_matrix(&accelerations),
            crate::latex_matrix(&f)
        )
    }

    /// Checks M at two generic points (made-up positive constants, coordinates and speeds
    /// away from special angles): singular at both means singular everywhere that matters.
    fn check_mass_matrix(&self) -> Result<(), Error> {
        let n = self.coordinates.len();
        let mut vars: Vec<Expr> = self.constants.clone();
        vars.extend(self.coordinates.iter().cloned());
        vars.extend(self.speeds.iter().cloned());
        vars.push(Expr::time());
        let flat: Vec<Expr> = self.mass.iter().flatten().cloned().collect();
        let Ok(mut program) = crate::Program::compile(&flat, &vars) else {
            return Ok(());
        };
        let mut best: f64 = 0.0;
        for seed in [0.37_f64, 0.71] {
            let values: Vec<f64> = (0..vars.len())
                .map(|i| 0.8 + ((i as f64 + 1.0) * seed * 7.3).sin().abs())
                .collect();
            let mut m = vec![0.0; n * n];
            if program.eval(&values, &mut m).is_err() {
                return Ok(());
            }
            best = best.max(pivot_ratio(&mut m, n));
        }
        if best.is_finite() && best < 1e-12 {
            return Err(Error::SingularMassMatrix {
                ratio: format!("{best:e}"),
            });
        }
        Ok(())
    }

    /// The operating point as substitution pairs: named coordinates and speeds take their
    /// values, the others zero; accelerations are zero.
    fn operating_point(&self, point: &[(&str, Expr)]) -> Result<Vec<(Expr, Expr)>, Error> {
        let mut values: Vec<Option<Expr>> = vec![None; 2 * self.coordinates.len()];
        for (name, value) in point {
            let found = self
                .coordinates
                .iter()
                .chain(&self.speeds)
                .position(|v| v.to_string() == *name);
            let Some(i) = found else {
                if name.ends_with('\'') {
                    return Err(Error::WrongKind {
                        name: name.to_string(),
                        kind: "an acceleration",
                        place: "the operating point".into(),
                        needed: "coordinates and speeds (its accelerations are zero)",
                    });
                }
                let declared: Vec<String> = self
                    .coordinates
                    .iter()
                    .chain(&self.speeds)
                    .map(Expr::to_string)
                    .collect();
                return Err(Error::Undeclared {
                    name: name.to_string(),
                    place: "operating point".into(),
                    suggestion: closest(name, declared.iter().map(String::as_str)).map(Into::into),
                    declared: list(&declared).into(),
                });
            };
            if values[i].is_some() {
                return Err(Error::Redeclared {
                    name: name.to_string(),
                });
            }
            for v in value.variables() {
                if !matches!(v.node(), Node::Constant(_)) || !self.constants.contains(&v) {
                    return Err(Error::Undeclared {
                        name: v.to_string(),
                        place: format!("value of '{name}' in the operating point").into(),
                        suggestion: None,
                        declared: list(self.constants.iter().map(Expr::to_string)).into(),
                    });
                }
            }
            values[i] = Some(value.clone());
        }
        let mut pairs: Vec<(Expr, Expr)> = self
            .coordinates
            .iter()
            .chain(&self.speeds)
            .zip(values)
            .map(|(v, x)| (v.clone(), x.unwrap_or_else(|| Expr::int(0))))
            .collect();
        for u in &self.speeds {
            pairs.push((u.dt()?, Expr::int(0)));
        }
        Ok(pairs)
    }

    /// What keeps the operating point from being an equilibrium: the time-independent part
    /// of f there (zero at an equilibrium), one entry per coordinate. Coordinates and speeds
    /// not named are zero; values may use the constants (`("x", m*g/k)`).
    pub fn equilibrium_residual(&self, point: &[(&str, Expr)]) -> Result<Vec<Expr>, Error> {
        let pairs = self.operating_point(point)?;
        let f0 = subs_all(&self.forcing, &pairs, &mut FastMap::default());
        Ok(f0.iter().map(|f| split_time(f).0).collect())
    }

    /// Linearizes about an equilibrium: `M δq̈ + C δq̇ + K δq = F(t)` with
    /// `K = −∂f/∂q`, `C = −∂f/∂q̇` and M at the operating point, and F(t) the
    /// time-dependent part of f there. Coordinates and speeds not named in `point` are
    /// zero. An operating point that is not an equilibrium is refused, naming the forces
    /// that remain; [`linearize_anyway`](Self::linearize_anyway) linearizes about it all
    /// the same.
    ///
    /// ```
    /// use resonance_sym::{Expr, Lagrange, Scope};
    /// let mut s = Scope::new();
    /// s.constants(["m", "g", "l"])?;
    /// s.coordinate_with_speed("theta", "omega")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*l^2*omega^2/2")?.potential_energy("-m*g*l*cos(theta)")?;
    /// let eom = lm.equations_of_motion()?;
    /// // Upside down is an (unstable) equilibrium: K < 0.
    /// assert_eq!(eom.linearize(&[("theta", Expr::pi())])?.stiffness()[0][0].to_string(),
    ///     "-g*l*m");
    /// let err = eom.linearize(&[("theta", Expr::rational(1, 2)?)]).unwrap_err();
    /// assert_eq!(err.to_string(), "the operating point theta = 1/2, omega = 0 is not an \
    ///     equilibrium: the generalized forces there do not vanish (on theta: \
    ///     -g*l*m*sin(1/2)); choose an equilibrium, or call linearize_anyway to \
    ///     linearize about it all the same");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn linearize(&self, point: &[(&str, Expr)]) -> Result<Linearization, Error> {
        let lin = self.linearize_anyway(point)?;
        if !lin.is_equilibrium() {
            let forces: Vec<String> = self
                .coordinates
                .iter()
                .zip(&lin.residual)
                .filter(|(_, r)| !r.is_zero())
                .map(|(q, r)| format!("on {q}: {r}"))
                .collect();
            return Err(Error::NotAnEquilibrium {
                point: lin.describe_point(),
                residual: forces.join(", "),
            });
        }
        Ok(lin)
    }

    /// Linearizes about any operating point (accelerations taken zero there): as
    /// [`linearize`](Self::linearize), with the constant remaining forces (the
    /// [residual](Linearization::residual)) added to the forcing.
    pub fn linearize_anyway(&self, point: &[(&str, Expr)]) -> Result<Linearization, Error> {
        let pairs = self.operating_point(point)?;
        let n = self.coordinates.len();
        // ∂/∂q commutes with setting the speeds (and ∂/∂q̇ with setting the coordinates),
        // so each Jacobian differentiates f with the other half of the point put in
        // first: far smaller expressions (the velocity terms vanish at rest).
        let (at_coordinates, at_speeds) = pairs.split_at(n); // speeds, then accelerations
        let f_u = subs_all(&self.forcing, at_speeds, &mut FastMap::default());
        let f_q = subs_all(&self.forcing, at_coordinates, &mut FastMap::default());
        let dq = diff_all(&f_u, &self.coordinates);
        let du = diff_all(&f_q, &self.speeds);
        let mut memo = FastMap::default();
        let neg = |rows: Vec<Vec<Expr>>, memo: &mut FastMap<usize, Expr>| {
            // rows[j][k] = ∂f_k/∂x_j; the matrix entry (k, j) is −that at the point.
            let mut out = vec![vec![Expr::int(0); n]; n];
            for (j, column) in rows.iter().enumerate() {
                for (k, e) in subs_all(column, &pairs, memo).into_iter().enumerate() {
                    out[k][j] = (-e).factor_terms();
                }
            }
            out
        };
        let stiffness = neg(dq, &mut memo);
        let damping = neg(du, &mut memo);
        let mass: Vec<Vec<Expr>> = self
            .mass
            .iter()
            .map(|row| subs_all(row, &pairs, &mut memo))
            .collect();
        let f0 = subs_all(&self.forcing, &pairs, &mut memo);
        let (residual, varying): (Vec<Expr>, Vec<Expr>) = f0.iter().map(split_time).unzip();
        Ok(Linearization {
            coordinates: self.coordinates.clone(),
            speeds: self.speeds.clone(),
            point: pairs[..2 * n].to_vec(),
            mass,
            damping,
            stiffness,
            forcing: f0,
            time_forcing: varying,
            residual,
        })
    }
}

/// Splits a sum into its terms that do not depend on time and those that do.
fn split_time(e: &Expr) -> (Expr, Expr) {
    let time = Expr::time();
    match e.node() {
        Node::Add(terms) => {
            let (varying, fixed): (Vec<Expr>, Vec<Expr>) =
                terms.iter().cloned().partition(|t| t.depends_on(&time));
            (add(fixed), add(varying))
        }
        _ if e.depends_on(&time) => (Expr::int(0), e.clone()),
        _ => (e.clone(), Expr::int(0)),
    }
}

/// Gaussian elimination with partial pivoting: the smallest over the largest pivot (0 for
/// a singular matrix). `m` is overwritten.
fn pivot_ratio(m: &mut [f64], n: usize) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for c in 0..n {
        let p = (c..n)
            .max_by(|&a, &b| m[a * n + c].abs().total_cmp(&m[b * n + c].abs()))
            .unwrap_or(c);
        for j in 0..n {
            m.swap(c * n + j, p * n + j);
        }
        let pivot = m[c * n + c];
        lo = lo.min(pivot.abs());
        hi = hi.max(pivot.abs());
        if pivot == 0.0 {
            return 0.0;
        }
        for r in c + 1..n {
            let factor = m[r * n + c] / pivot;
            for j in c..n {
                m[r * n + j] -= factor * m[c * n + j];
            }
        }
    }
    if hi == 0.0 {
        0.0
    } else {
        lo / hi
    }
}

impl fmt::Display for EquationsOfMotion {
    /// One line per equation: `row of M · q̈ = f`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, e) in self.equations().iter().enumerate() {
            if k > 0 {
                writeln!(f)?;
            }
            write!(f, "{e} = 0")?;
        }
        Ok(())
    }
}

/// The linearized equations `M δq̈ + C δq̇ + K δq = F(t)` about an operating point, from
/// [`EquationsOfMotion::linearize`]. The matrices are expressions of the constants.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearization {
    coordinates: Vec<Expr>,
    speeds: Vec<Expr>,
    point: Vec<(Expr, Expr)>,
    mass: Vec<Vec<Expr>>,
    damping: Vec<Vec<Expr>>,
    stiffness: Vec<Vec<Expr>>,
    forcing: Vec<Expr>,
    time_forcing: Vec<Expr>,
    residual: Vec<Expr>,
}

impl Linearization {
    /// The generalized coordinates, in order (δq are their deviations).
    pub fn coordinates(&self) -> &[Expr] {
        &self.coordinates
    }

    /// Their speeds.
    pub fn speeds(&self) -> &[Expr] {
        &self.speeds
    }

    /// The operating point: each coordinate and speed with its value.
    pub fn operating_point(&self) -> &[(Expr, Expr)] {
        &self.point
    }

    /// The mass matrix M at the operating point.
    pub fn mass(&self) -> &[Vec<Expr>] {
        &self.mass
    }

    /// The damping matrix C = −∂f/∂q̇ at the operating point (it also holds gyroscopic
    /// terms when the operating point moves).
    pub fn damping(&self) -> &[Vec<Expr>] {
        &self.damping
    }

    /// The stiffness matrix K = −∂f/∂q at the operating point.
    pub fn stiffness(&self) -> &[Vec<Expr>] {
        &self.stiffness
    }

    /// The forcing F(t) of the linear equations: f at the operating point (its
    /// time-dependent part, plus the residual when linearized anyway).
    pub fn forcing(&self) -> &[Expr] {
        &self.forcing
    }

    /// The time-dependent part of the forcing.
    pub fn time_forcing(&self) -> &[Expr] {
        &self.time_forcing
    }

    /// The constant forces that remain at the operating point: all zero at an equilibrium.
    pub fn residual(&self) -> &[Expr] {
        &self.residual
    }

    /// Whether the operating point is an equilibrium (the residual is identically zero).
    pub fn is_equilibrium(&self) -> bool {
        self.residual.iter().all(Expr::is_zero)
    }

    /// Whether M, C or K depend on time (a parametrically excited system).
    pub fn is_time_varying(&self) -> bool {
        let time = Expr::time();
        [&self.mass, &self.damping, &self.stiffness]
            .iter()
            .any(|m| m.iter().flatten().any(|e| e.depends_on(&time)))
    }

    fn describe_point(&self) -> String {
        self.point
            .iter()
            .map(|(v, x)| format!("{v} = {x}"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// `M`, `C`, `K` and `F` as LaTeX, one `name = matrix` per line.
    pub fn to_latex(&self) -> String {
        let f: Vec<Vec<Expr>> = self.forcing.iter().map(|e| vec![e.clone()]).collect();
        format!(
            "M = {}\nC = {}\nK = {}\nF = {}",
            crate::latex_matrix(&self.mass),
            crate::latex_matrix(&self.damping),
            crate::latex_matrix(&self.stiffness),
            crate::latex_matrix(&f)
        )
    }
}

fn write_matrix(f: &mut fmt::Formatter<'_>, name: &str, m: &[Vec<Expr>]) -> fmt::Result {
    let cells: Vec<Vec<String>> = m
        .iter()
        .map(|row| row.iter().map(Expr::to_unicode).collect())
        .collect();
    let width = cells
        .iter()
        .flatten()
        .map(|c| c.chars().count())
        .max()
        .unwrap_or(0);
    for (i, row) in cells.iter().enumerate() {
        let label = if i == 0 {
            format!("{name} = ")
        } else {
            " ".repeat(name.chars().count() + 3)
        };
        let body: Vec<String> = row.iter().map(|c| format!("{c:>width$}")).collect();
        writeln!(f, "{label}[ {} ]", body.join("  "))?;
    }
    Ok(())
}

impl fmt::Display for Linearization {
    /// M, C, K and F in Unicode, as aligned rows.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_matrix(f, "M", &self.mass)?;
        write_matrix(f, "C", &self.damping)?;
        write_matrix(f, "K", &self.stiffness)?;
        let forcing: Vec<Vec<Expr>> = self.forcing.iter().map(|e| vec![e.clone()]).collect();
        write_matrix(f, "F", &forcing)
    }
}
