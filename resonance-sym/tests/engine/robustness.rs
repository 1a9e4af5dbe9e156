//! No public entry point panics on odd input: random expressions with divisions by zero,
//! huge powers and domain errors go through every operation of the crate.

use crate::common::{random_expr, scope, Rng};
use resonance_sym::{jacobian, Expr, Program};

#[test]
fn every_operation_on_random_expressions() {
    let (sc, vars) = scope();
    let mut rng = Rng::new(123_456);
    let huge = [
        Expr::int(i64::MAX),
        Expr::int(i64::MIN),
        Expr::rational(1, i64::MAX).unwrap(),
        Expr::float(1e300).unwrap(),
        Expr::float(-1e-300).unwrap(),
        Expr::int(0),
        Expr::pi(),
    ];
    let mut values = vec![0.0; vars.len()];
    for round in 0..300 {
        let mut e = random_expr(&mut rng, &vars, 4, false);
        let h = &huge[rng.below(huge.len() as u64) as usize];
        e = match round % 6 {
            0 => &e / h,
            1 => e.pow(h),
            2 => h.pow(&e),
            3 => &e * h + h,
            4 => (&e - h).ln().sqrt(),
            _ => e.abs().sign().tan(),
        };
        let _ = e.expand();
        let _ = e.factor_terms();
        let _ = e.collect(&vars[3]);
        for v in &vars {
            let _ = e.diff(v).unwrap();
        }
        let _ = e.dt().unwrap();
        let _ = e.linearize(&[(vars[3].clone(), Expr::int(0))]).unwrap();
        let _ = jacobian(&[e.clone()], &vars).unwrap();
        let _ = e.subs(&[(vars[0].clone(), h.clone())]);
        let (text, uni, tex) = (e.to_string(), e.to_unicode(), e.to_latex());
        assert!(!text.is_empty() && !uni.is_empty() && !tex.is_empty());
        let _ = sc.parse(&text);
        let _ = sc.parse(&uni);
        for x in values.iter_mut() {
            *x = rng.uniform(-3.0, 3.0);
        }
        let mut p = Program::compile(&[e.clone()], &vars).unwrap();
        let mut out = [0.0];
        p.eval(&values, &mut out).unwrap();
        let tree = e.eval(&vars, &values).unwrap();
        assert!(
            (out[0].is_nan() && tree.is_nan()) || out[0] == tree,
            "{e}: {} vs {tree}",
            out[0]
        );
        // A batch of 9 points (8 side by side, 1 alone) gives the same bits.
        let rows: Vec<f64> = (0..9 * vars.len())
            .map(|_| rng.uniform(-3.0, 3.0))
            .collect();
        let mut batch = [0.0; 9];
        p.eval_batch(&rows, &mut batch).unwrap();
        for (k, &b) in batch.iter().enumerate() {
            p.eval(&rows[k * vars.len()..(k + 1) * vars.len()], &mut out)
                .unwrap();
            assert!(b.to_bits() == out[0].to_bits() || (b.is_nan() && out[0].is_nan()));
        }
    }
}

/// Deep expressions built by hand (the parser stops at its nesting limit) can be built,
/// measured, compiled... and freed without exhausting the stack.
#[test]
fn deep_expressions_are_freed_without_recursion() {
    let x = Expr::coordinate("x").unwrap();
    let mut e = x.clone();
    for _ in 0..300_000 {
        e = e.sin();
    }
    assert_eq!(e.dag_size(), 300_001);
    assert_eq!(e.variables(), [x]);
    drop(e);
}
