//! The opt-in regroupings: common factors pulled out of every sum (`factor_terms`), and
//! the terms of a sum grouped by the powers of one variable (`collect`).

use super::content::rational_content;
use super::functions::{atan2, function};
use super::powers::pow;
use super::products::mul;
use super::sums::add;
use crate::expr::{base_exp, split_coeff, Expr, FastMap, Node};
use crate::number::Number;

impl Expr {
    /// Pulls the common numeric content and common factors out of every sum, as SymPy's
    /// `factor_terms` does: `m*g*l - m*g*l*cos(theta)` becomes `g*l*m*(1 - cos(theta))`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["m", "g", "l"])?;
    /// s.coordinate("theta")?;
    /// let e = s.parse("m*g*l - m*g*l*cos(theta)")?;
    /// assert_eq!(e.factor_terms().to_string(), "g*l*m*(1 - cos(theta))");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn factor_terms(&self) -> Expr {
        let mut memo = FastMap::default();
        factor_terms(self, &mut memo)
    }

    /// Groups the terms of a sum by the powers of `var`: `a*x + b*x + c` becomes
    /// `c + (a + b)*x`. Useful to read the coefficients of the accelerations.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["a", "b", "c"])?;
    /// let x = s.coordinate("x")?;
    /// let e = s.parse("a*x'' + b*x'' + c*x''^2 + c")?;
    /// assert_eq!(e.collect(&x.dt()?.dt()?).to_string(), "c*x''^2 + x''*(a + b) + c");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn collect(&self, var: &Expr) -> Expr {
        let Node::Add(terms) = self.node() else {
            return self.clone();
        };
        let mut groups: Vec<(Expr, Vec<Expr>)> = Vec::new();
        let mut other = Vec::new();
        for t in terms {
            let (c, factors) = split_coeff(t);
            let found = factors.iter().position(|f| base_exp(f).0 == var);
            match found {
                Some(i) => {
                    let exp = base_exp(&factors[i]).1.clone();
                    let mut rest: Vec<Expr> = vec![Expr::number(c)];
                    rest.extend(
                        factors
                            .iter()
                            .enumerate()
                            .filter(|(j, _)| *j != i)
                            .map(|(_, f)| f.clone()),
                    );
                    let coeff = mul(rest);
                    match groups.iter_mut().find(|(e, _)| *e == exp) {
                        Some(g) => g.1.push(coeff),
                        None => groups.push((exp, vec![coeff])),
                    }
                }
                None => other.push(t.clone()),
            }
        }
        for (exp, coeffs) in groups {
            let c = add(coeffs);
            // Keep the sum as a factor: a Mul holding a sum and a non-number is canonical.
            other.push(mul(vec![c, pow(var, &exp)]));
        }
        add(other)
    }
}

fn factor_terms(e: &Expr, memo: &mut FastMap<usize, Expr>) -> Expr {
    if let Some(v) = memo.get(&e.id()) {
        return v.clone();
    }
    let out = match e.node() {
        Node::Add(v) => {
            let terms: Vec<Expr> = v.iter().map(|t| factor_terms(t, memo)).collect();
            pull_common(&terms)
        }
        Node::Mul(v) => mul(v.iter().map(|f| factor_terms(f, memo)).collect()),
        Node::Pow(b, x) => pow(&factor_terms(b, memo), &factor_terms(x, memo)),
        Node::Function(f, x) => function(*f, &factor_terms(x, memo)),
        Node::Atan2(y, x) => atan2(&factor_terms(y, memo), &factor_terms(x, memo)),
        _ => e.clone(),
    };
    memo.insert(e.id(), out.clone());
    out
}

fn pull_common(terms: &[Expr]) -> Expr {
    let content = rational_content(terms).unwrap_or(Number::ONE);
    // Common bases with rational exponents: the smallest exponent of each.
    let (_, first) = split_coeff(&terms[0]);
    let mut common: Vec<(Expr, Number)> = Vec::new();
    for f in first {
        let (b, x) = base_exp(f);
        let Some(mut lowest) = x.as_number().filter(|n| !n.is_float()) else {
            continue;
        };
        let mut everywhere = true;
        for t in &terms[1..] {
            let found = split_coeff(t).1.iter().find_map(|g| {
                let (c, y) = base_exp(g);
                (c == b).then(|| y.as_number()).flatten()
            });
            match found {
                Some(y) if !y.is_float() => {
                    if y.total_cmp(lowest).is_lt() {
                        lowest = y;
                    }
                }
                _ => {
                    everywhere = false;
                    break;
                }
            }
        }
        if everywhere {
            common.push((b.clone(), lowest));
        }
    }
    if content.is_one() && common.is_empty() {
        return add(terms.to_vec());
    }
    let mut divisor = vec![Expr::number(content)];
    divisor.extend(common.iter().map(|(b, x)| pow(b, &Expr::number(*x))));
    let divisor = mul(divisor);
    let inv = pow(&divisor, &Expr::int(-1));
    let inner = add(terms
        .iter()
        .map(|t| mul(vec![t.clone(), inv.clone()]))
        .collect());
    let mut out = vec![inner];
    out.extend(common.iter().map(|(b, x)| pow(b, &Expr::number(*x))));
    // The numeric content stays outside the sum only beside other factors (canonical form
    // distributes a lone number over a sum).
    out.push(Expr::number(content));
    mul(out)
}
