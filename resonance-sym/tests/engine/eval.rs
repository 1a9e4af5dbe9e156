//! The compiled evaluator against the tree walk, sharing, batches and errors.

use crate::common::{random_expr, scope, Rng};
use resonance_sym::{Expr, Program, Scope};

/// Relative agreement (NaN matches NaN, as both compute the same undefined value).
fn same(x: f64, y: f64) -> bool {
    (x.is_nan() && y.is_nan()) || x == y || (x - y).abs() <= 1e-14 * x.abs().max(y.abs())
}

#[test]
fn compiled_equals_tree_walk_on_random_expressions() {
    let (_, vars) = scope();
    let mut rng = Rng::new(4242);
    let mut finite = 0;
    for round in 0..100 {
        // Several outputs at once, so that sharing across outputs is exercised.
        let exprs: Vec<Expr> = (0..8)
            .map(|_| random_expr(&mut rng, &vars, 5, round % 2 == 0))
            .collect();
        let mut program = Program::compile(&exprs, &vars).unwrap();
        let mut out = vec![0.0; exprs.len()];
        for _ in 0..5 {
            let point: Vec<f64> = (0..vars.len()).map(|_| rng.uniform(-2.0, 2.0)).collect();
            program.eval(&point, &mut out).unwrap();
            for (e, &got) in exprs.iter().zip(&out) {
                let want = e.eval(&vars, &point).unwrap();
                assert!(
                    same(got, want),
                    "{e} at {point:?}: compiled {got}, tree {want}"
                );
                finite += usize::from(want.is_finite());
            }
        }
    }
    assert!(finite > 3000, "{finite}");
}

#[test]
fn shared_subexpressions_are_computed_once() {
    let mut s = Scope::new();
    s.constants(["l1", "l2"]).unwrap();
    let q1 = s.coordinate("q1").unwrap();
    let q2 = s.coordinate("q2").unwrap();
    let a = s.parse("l1*cos(q1 - q2)*sin(q1 - q2)").unwrap();
    let b = s.parse("l2*cos(q1 - q2)^2 + sin(q1 - q2)").unwrap();
    let inputs = [
        s.get("l1").unwrap().clone(),
        s.get("l2").unwrap().clone(),
        q1,
        q2,
    ];
    let together = Program::compile(&[a.clone(), b.clone()], &inputs).unwrap();
    let alone = Program::compile(&[a], &inputs).unwrap().n_instructions()
        + Program::compile(&[b], &inputs).unwrap().n_instructions();
    // q1 - q2, its cos and its sin are computed once for both outputs.
    // a: q1 - q2, cos, sin, two products (5); b adds cos^2 and l2*cos^2 + sin, fused (2).
    assert_eq!(together.n_instructions(), 7);
    assert_eq!(alone, 10);
}

#[test]
fn batch_equals_point_by_point() {
    let (_, vars) = scope();
    let mut rng = Rng::new(5);
    let exprs: Vec<Expr> = (0..3)
        .map(|_| random_expr(&mut rng, &vars, 4, true))
        .collect();
    let mut p = Program::compile(&exprs, &vars).unwrap();
    let points = 17;
    let inputs: Vec<f64> = (0..points * vars.len())
        .map(|_| rng.uniform(-1.0, 1.0))
        .collect();
    let mut batch = vec![0.0; points * exprs.len()];
    p.eval_batch(&inputs, &mut batch).unwrap();
    let mut one = vec![0.0; exprs.len()];
    for i in 0..points {
        p.eval(&inputs[i * vars.len()..(i + 1) * vars.len()], &mut one)
            .unwrap();
        assert_eq!(&batch[i * exprs.len()..(i + 1) * exprs.len()], &one[..]);
    }
}

#[test]
fn evaluator_errors() {
    let mut s = Scope::new();
    let m = s.constant("mass").unwrap();
    let x = s.coordinate("x").unwrap();
    let e = s.parse("mass*x'^2/2").unwrap();
    assert_eq!(
        Program::compile(std::slice::from_ref(&e), &[m.clone(), x.clone()])
            .unwrap_err()
            .to_string(),
        "the expressions use 'x'', which is not among the inputs; inputs: mass, x"
    );
    assert_eq!(
        Program::compile(std::slice::from_ref(&e), &[m.clone(), m.clone()])
            .unwrap_err()
            .to_string(),
        "input 'mass' of the program is given twice; inputs are distinct variables \
         (constants, time, coordinates and their derivatives)"
    );
    assert_eq!(
        Program::compile(std::slice::from_ref(&e), std::slice::from_ref(&e))
            .unwrap_err()
            .to_string(),
        "input 'mass*x'^2/2' of the program is not a variable; inputs are distinct variables \
         (constants, time, coordinates and their derivatives)"
    );
    let mut p = Program::compile(std::slice::from_ref(&e), &[m.clone(), x.dt().unwrap()]).unwrap();
    let mut out = [0.0; 1];
    assert_eq!(
        p.eval(&[1.0], &mut out).unwrap_err().to_string(),
        "inputs has length 1, expected 2"
    );
    assert_eq!(
        p.eval_batch(&[1.0, 2.0, 3.0, 4.0], &mut out)
            .unwrap_err()
            .to_string(),
        "out has length 1, expected 2"
    );
    p.eval(&[3.0, 2.0], &mut out).unwrap();
    assert_eq!(out, [6.0]);
    assert_eq!(
        e.eval(&[m], &[1.0]).unwrap_err().to_string(),
        "the expressions use 'x'', which is not among the inputs; inputs: mass"
    );
}

#[test]
fn constants_pi_and_time() {
    let s = Scope::new();
    let e = s.parse("sin(pi*time/3) + 1/3").unwrap();
    let mut p = Program::compile(std::slice::from_ref(&e), &[Expr::time()]).unwrap();
    let mut out = [0.0];
    p.eval(&[0.5], &mut out).unwrap();
    let want = (std::f64::consts::PI * 0.5 / 3.0).sin() + 1.0 / 3.0;
    assert!((out[0] - want).abs() <= 1e-15, "{}", out[0]);
    assert_eq!(e.eval(&[Expr::time()], &[0.5]).unwrap(), out[0]);
}
