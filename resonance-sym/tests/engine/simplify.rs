//! The automatic canonical form: identities, exact arithmetic, order independence.

use crate::common::{random_expr_with, scope, Rng};
use resonance_sym::{Expr, Scope};

fn s() -> Scope {
    let mut s = Scope::new();
    s.constants(["a", "b", "c", "m", "l1", "l2", "k"]).unwrap();
    s.coordinates(["x", "y", "q1", "q2", "q3"]).unwrap();
    s
}

fn p(text: &str) -> String {
    s().parse(text).unwrap().to_string()
}

#[test]
fn identities_applied_automatically() {
    let cases = [
        // flattening, like terms, exact arithmetic
        ("x + (y + x) + 2*(x - y)", "4*x - y"),
        ("a*x*a/x", "a^2"),
        ("1/3 + 1/6", "1/2"),
        ("2^10 - 1000", "24"),
        ("(2/3)^-2", "9/4"),
        ("8^(1/3) + 4^(3/2) + (4/9)^(1/2)", "32/3"),
        ("sqrt(2)*sqrt(2)", "2"),
        ("sqrt(8)", "sqrt(8)"),
        ("x^2*x^3/x^5", "1"),
        ("(x^2)^3", "x^6"),
        ("(a*x)^2", "a^2*x^2"),
        ("0.5*x + x/2", "1.0*x"),
        ("x - x + 0.0", "0"),
        ("2.5*4", "10.0"),
        // symmetry and special values
        ("sin(-x) + cos(-x)", "-sin(x) + cos(x)"),
        ("sin(pi) + cos(pi) + sin(pi/2) + cos(3*pi/2)", "0"),
        ("tan(-x)", "-tan(x)"),
        ("exp(ln(x)) + ln(exp(y))", "x + y"),
        ("abs(-2*x) + abs(abs(y))", "2*abs(x) + abs(y)"),
        ("abs(x)^2 + sign(-3)", "x^2 - 1"),
        ("exp(x)^2", "exp(2*x)"),
        // sin² + cos² = 1, in any context, with any common factor
        ("sin(x)^2 + cos(x)^2", "1"),
        (
            "m*l1^2*x'^2*sin(q1)^2 + m*l1^2*x'^2*cos(q1)^2",
            "l1^2*m*x'^2",
        ),
        // ... and the other ways of writing a group's value, to its shortest form
        ("3*sin(x)^2 + 5*cos(x)^2", "5 - 2*sin(x)^2"),
        ("5 + sin(x)^2", "5 + sin(x)^2"),
        ("6 - cos(x)^2", "5 + sin(x)^2"),
        ("3*sin(x)^2 + 5*cos(x)^2 - 3", "2*cos(x)^2"),
        ("1 - cos(x)^2", "sin(x)^2"),
        ("m - m*sin(q1)^2", "m*cos(q1)^2"),
        ("a*sin(x + y)^2 + a*cos(x + y)^2 + b", "a + b"),
        // angle sums and differences
        ("sin(q1)*sin(q2) + cos(q1)*cos(q2)", "cos(q1 - q2)"),
        ("cos(q1)*cos(q2) - sin(q1)*sin(q2)", "cos(q1 + q2)"),
        ("sin(q1)*cos(q2) + cos(q1)*sin(q2)", "sin(q1 + q2)"),
        ("sin(q1)*cos(q2) - cos(q1)*sin(q2)", "sin(q1 - q2)"),
        ("cos(q2)*sin(q1) - sin(q2)*cos(q1)", "sin(q1 - q2)"),
        ("sin(q2)*cos(q1) - cos(q2)*sin(q1)", "-sin(q1 - q2)"),
        (
            "2*l1*l2*m*(cos(q1)*cos(q2) + sin(q1)*sin(q2))",
            "2*l1*l2*m*cos(q1 - q2)",
        ),
        (
            "k*x'*y'*sin(q1)*sin(q2) + k*x'*y'*cos(q1)*cos(q2) + a",
            "k*x'*y'*cos(q1 - q2) + a",
        ),
        ("cos(q2 - q1)", "cos(q1 - q2)"),
        // a group's value decides its form, however it was written
        (
            "cos(q1 - q2) - 3*cos(q1)*cos(q2)",
            "sin(q1)*sin(q2) - 2*cos(q1)*cos(q2)",
        ),
        ("cos(q1 - q2) - sin(q1)*sin(q2)", "cos(q1)*cos(q2)"),
        ("cos(q1 + q2) + cos(q1 - q2)", "2*cos(q1)*cos(q2)"),
        ("sin(q1 + q2) - sin(q1)*cos(q2)", "sin(q2)*cos(q1)"),
        ("sin(q1 - q2) + sin(q2 - q1)", "0"),
        (
            "cos(q1)*cos(q2) + cos(q1 + q2)",
            "-sin(q1)*sin(q2) + 2*cos(q1)*cos(q2)",
        ),
        ("sin(q2 - q1)", "-sin(q1 - q2)"),
        // mismatched coefficients are left alone
        (
            "2*sin(q1)*sin(q2) + cos(q1)*cos(q2)",
            "2*sin(q1)*sin(q2) + cos(q1)*cos(q2)",
        ),
        // a sum factor never reads negative
        ("-(m + k)*x", "-x*(k + m)"),
        ("(-m - k)^2", "(k + m)^2"),
    ];
    for (input, expected) in cases {
        assert_eq!(p(input), expected, "{input}");
    }
}

#[test]
fn three_link_angles_contract_pairwise() {
    let e = s()
        .parse("(cos(q1) + cos(q2) + cos(q3))^2 + (sin(q1) + sin(q2) + sin(q3))^2")
        .unwrap()
        .expand();
    assert_eq!(
        e.to_string(),
        "3 + 2*cos(q1 - q2) + 2*cos(q1 - q3) + 2*cos(q2 - q3)"
    );
}

#[test]
fn opt_in_rewrites() {
    let scope = s();
    let e = scope.parse("(x + 1)^3").unwrap();
    assert_eq!(e.to_string(), "(x + 1)^3");
    assert_eq!(e.expand().to_string(), "x^3 + 3*x^2 + 3*x + 1");
    assert_eq!(
        scope.parse("1/(x + y)^2").unwrap().expand().to_string(),
        "1/(x^2 + 2*x*y + y^2)"
    );
    assert_eq!(
        scope
            .parse("a*x^2*y + 2*a*x*y^3")
            .unwrap()
            .factor_terms()
            .to_string(),
        "a*x*y*(2*y^2 + x)"
    );
    assert_eq!(
        scope.parse("6*x + 9*y").unwrap().factor_terms().to_string(),
        "6*x + 9*y",
        "a lone number is distributed over a sum in canonical form"
    );
    assert_eq!(
        scope
            .parse("6*a*x + 9*a*y")
            .unwrap()
            .factor_terms()
            .to_string(),
        "3*a*(2*x + 3*y)"
    );
    let x = scope.get("x").unwrap();
    assert_eq!(
        scope
            .parse("a*x^2 + b*x^2 + c*x + k")
            .unwrap()
            .collect(x)
            .to_string(),
        "x^2*(a + b) + c*x + k"
    );
}

/// Equal expressions built in different orders are the same node and print the same.
/// Exact numbers only: float addition is not associative, so float coefficients can differ
/// in the last bit with the order of construction (as they would in any CAS).
#[test]
fn order_independent_printing() {
    let (_, vars) = scope();
    let mut rng = Rng::new(99);
    for _ in 0..200 {
        let terms: Vec<Expr> = (0..5)
            .map(|_| random_expr_with(&mut rng, &vars, 3, false, false))
            .collect();
        let forward = Expr::sum(terms.iter().cloned());
        let backward = Expr::sum(terms.iter().rev().cloned());
        let nested = terms[4].clone()
            + (terms[2].clone() + terms[0].clone())
            + (terms[3].clone() + terms[1].clone());
        assert_eq!(forward, backward);
        assert_eq!(forward, nested);
        assert_eq!(forward.to_string(), nested.to_string());
        assert_eq!(forward.to_latex(), backward.to_latex());
        let prod_a = Expr::product(terms.iter().cloned());
        let prod_b = terms[3].clone()
            * terms[1].clone()
            * (terms[4].clone() * terms[0].clone())
            * terms[2].clone();
        assert_eq!(prod_a, prod_b);
        assert_eq!(prod_a.to_unicode(), prod_b.to_unicode());
    }
    // The double pendulum's kinetic energy, written two ways.
    let sc = s();
    let t1 = sc
        .parse("m*((l1*cos(q1)*q1' + l2*cos(q2)*q2')^2 + (l1*sin(q1)*q1' + l2*sin(q2)*q2')^2)/2")
        .unwrap()
        .expand();
    let t2 = sc
        .parse("(q2'*sin(q2)*l2 + q1'*l1*sin(q1))^2*m/2 + m*(l2*q2'*cos(q2) + cos(q1)*q1'*l1)^2/2")
        .unwrap()
        .expand();
    assert_eq!(t1, t2);
    assert_eq!(
        t1.to_string(),
        "l1^2*m*q1'^2/2 + l2^2*m*q2'^2/2 + l1*l2*m*q1'*q2'*cos(q1 - q2)"
    );
}

#[test]
fn exact_overflow_falls_back_to_float() {
    // 3^40 does not fit in i64: the result is the float 3^40 (documented rule).
    assert_eq!(p("3^40"), "1.2157665459056929e19");
    assert_eq!(p("9223372036854775807 + 1"), "9.223372036854776e18");
    assert_eq!(p("99999999999999999999"), "1e20");
}

#[test]
fn structural_sharing_keeps_dags_small() {
    let sc = s();
    let mut e = sc.parse("sin(x)").unwrap();
    for _ in 0..30 {
        e = &e * &e + &e; // tree size doubles each time, the DAG grows by a few nodes
    }
    assert!(e.dag_size() < 200, "{}", e.dag_size());
    let d = e.diff(sc.get("x").unwrap()).unwrap();
    assert!(d.dag_size() < 2000, "{}", d.dag_size());
}

/// Expressions are shared across threads: the intern table is global and locked, so the
/// same expression built on several threads at once is one node.
#[test]
fn threads_build_the_same_nodes() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Expr>();
    assert_send_sync::<resonance_sym::Program>();
    let build = || {
        let sc = s();
        (0..200)
            .map(|i| {
                sc.parse(&format!(
                    "(l1*cos(q1) + {i}*l2*cos(q2))^2 + (l1*sin(q1) + {i}*l2*sin(q2))^2"
                ))
                .unwrap()
                .expand()
            })
            .collect::<Vec<_>>()
    };
    let handles: Vec<_> = (0..4).map(|_| std::thread::spawn(build)).collect();
    let results: Vec<Vec<Expr>> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    for r in &results[1..] {
        assert_eq!(r, &results[0]);
    }
    assert_eq!(
        results[0][3].to_string(),
        "l1^2 + 9*l2^2 + 6*l1*l2*cos(q1 - q2)"
    );
}

/// The automatic contractions and the opt-in rewrites never change a value: random sums of
/// trigonometric products (built term by term, so the contractions fire) evaluate as the
/// plain sum of their terms, and expand / factor_terms / collect keep every value.
#[test]
fn rewrites_preserve_values() {
    use crate::common::{close, random_expr};
    let sc = s();
    let names = ["a", "b", "q1", "q2", "q3", "x"];
    let vars: Vec<Expr> = names.iter().map(|n| sc.get(n).unwrap().clone()).collect();
    let angles = [&vars[2], &vars[3], &vars[4]];
    let mut rng = Rng::new(2718);
    let mut contracted = 0;
    for _ in 0..1000 {
        let mut terms = Vec::new();
        for _ in 0..1 + rng.below(6) {
            let mut factors = vec![Expr::int(rng.below(3) as i64 + 1)];
            if rng.below(2) == 0 {
                factors[0] = -&factors[0];
            }
            if rng.below(2) == 0 {
                factors.push(vars[rng.below(2) as usize].clone());
            }
            // At most one squared factor per term: a term in two square groups at once
            // (cos²q1 cos²q3 beside both bare rests) is the documented case where the
            // result can depend on the building order.
            for k in 0..1 + rng.below(2) {
                let angle = angles[rng.below(3) as usize];
                let f = if rng.below(2) == 0 {
                    angle.sin()
                } else {
                    angle.cos()
                };
                factors.push(if k == 0 && rng.below(4) == 0 {
                    f.pow(2)
                } else {
                    f
                });
            }
            terms.push(Expr::product(factors));
        }
        // A pair that must contract, so that every round exercises the rules.
        let (i, j) = (rng.below(3) as usize, rng.below(3) as usize);
        if i != j {
            terms.push(angles[i].cos() * angles[j].cos());
            terms.push(angles[i].sin() * angles[j].sin());
        }
        let sum = terms
            .iter()
            .skip(1)
            .fold(terms[0].clone(), |acc, t| acc + t);
        // The same terms in another order give the same node.
        let reversed = terms
            .iter()
            .rev()
            .skip(1)
            .fold(terms[terms.len() - 1].clone(), |acc, t| t + acc);
        assert_eq!(sum, reversed, "{terms:?}");
        assert_eq!(sum, Expr::sum(terms.iter().cloned()), "{terms:?}");
        let flat_size: usize = terms.iter().map(Expr::dag_size).sum();
        if sum.dag_size() < flat_size {
            contracted += 1;
        }
        for _ in 0..3 {
            let point: Vec<f64> = (0..vars.len()).map(|_| rng.uniform(-3.0, 3.0)).collect();
            let want: f64 = terms.iter().map(|t| t.eval(&vars, &point).unwrap()).sum();
            let got = sum.eval(&vars, &point).unwrap();
            assert!(
                close(got, want, 1e-12),
                "{terms:?} summed to {sum}: {got} vs {want}"
            );
        }
    }
    assert!(contracted > 100, "{contracted}");
    for _ in 0..300 {
        let e = random_expr(&mut rng, &vars, 4, true);
        let point: Vec<f64> = (0..vars.len()).map(|_| rng.uniform(-2.0, 2.0)).collect();
        let want = e.eval(&vars, &point).unwrap();
        for (what, r) in [
            ("expand", e.expand()),
            ("factor_terms", e.factor_terms()),
            ("collect", e.collect(&vars[5])),
        ] {
            let got = r.eval(&vars, &point).unwrap();
            assert!(
                close(got, want, 1e-9),
                "{what} of {e} = {r}: {got} vs {want}"
            );
        }
    }
}
