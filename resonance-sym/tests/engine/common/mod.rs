//! Shared helpers: a deterministic PRNG (so CI reruns the same cases) and a random
//! expression generator.
#![allow(dead_code)]

use resonance_sym::{Expr, Scope};

/// SplitMix64: tiny, deterministic, good enough for test inputs.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, n).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A scope with constants a, b, c, coordinates q (speed q') and theta (speed omega).
pub fn scope() -> (Scope, Vec<Expr>) {
    let mut s = Scope::new();
    let mut vars = s.constants(["a", "b", "c"]).unwrap();
    let q = s.coordinate("q").unwrap();
    let theta = s.coordinate_with_speed("theta", "omega").unwrap();
    vars.push(q.clone());
    vars.push(q.dt().unwrap());
    vars.push(theta.clone());
    vars.push(theta.dt().unwrap());
    (s, vars)
}

/// A random expression over `vars`, at most `depth` levels deep. With `safe`, every
/// function stays in its domain for real inputs (ln and sqrt of `1 + x^2`, no division
/// by something that can vanish), so values are finite and smooth.
pub fn random_expr(rng: &mut Rng, vars: &[Expr], depth: u32, safe: bool) -> Expr {
    random_expr_with(rng, vars, depth, safe, true)
}

/// As [`random_expr`]; without `floats` every number is an exact rational.
pub fn random_expr_with(
    rng: &mut Rng,
    vars: &[Expr],
    depth: u32,
    safe: bool,
    floats: bool,
) -> Expr {
    if depth == 0 || rng.below(4) == 0 {
        return match rng.below(5) {
            1 if !floats => Expr::rational(rng.below(7) as i64 + 1, 4).unwrap(),
            0 => {
                let n = rng.below(9) as i64 - 4;
                let d = rng.below(3) as i64 + 1;
                Expr::rational(n, d).unwrap()
            }
            1 => Expr::float((rng.uniform(-3.0, 3.0) * 8.0).round() / 8.0 + 0.1).unwrap(),
            _ => vars[rng.below(vars.len() as u64) as usize].clone(),
        };
    }
    let sub = |rng: &mut Rng| random_expr_with(rng, vars, depth - 1, safe, floats);
    let positive = |e: Expr| Expr::int(1) + e.pow(2);
    match rng.below(13) {
        0 | 1 => sub(rng) + sub(rng),
        2 => sub(rng) - sub(rng),
        3 | 4 => sub(rng) * sub(rng),
        5 => {
            let d = sub(rng);
            if safe {
                sub(rng) / positive(d)
            } else if d.is_zero() {
                sub(rng) / (d + 1)
            } else {
                sub(rng) / d
            }
        }
        6 => sub(rng).pow(rng.below(4) as i64 + 1),
        7 => sub(rng).sin(),
        8 => sub(rng).cos(),
        9 => {
            let x = sub(rng);
            if safe {
                // tan near its poles is too steep for finite differences
                (x.sin() / 2).tan()
            } else {
                x.tan()
            }
        }
        10 => {
            let x = sub(rng);
            if safe {
                (x.sin()).exp()
            } else {
                x.exp()
            }
        }
        11 => {
            let x = sub(rng);
            if safe {
                positive(x).ln()
            } else {
                x.ln()
            }
        }
        _ => {
            let x = sub(rng);
            if safe {
                positive(x).sqrt()
            } else {
                x.sqrt()
            }
        }
    }
}

/// |x - y| <= tol * max(1, |x|, |y|); NaN equals NaN.
pub fn close(x: f64, y: f64, tol: f64) -> bool {
    if x.is_nan() && y.is_nan() {
        return true;
    }
    if x == y {
        return true;
    }
    (x - y).abs() <= tol * x.abs().max(y.abs()).max(1.0)
}
