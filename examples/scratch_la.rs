use nalgebra::DMatrix;
use std::time::Instant;
fn main() {
    let n: usize = std::env::args().nth(1).unwrap().parse().unwrap();
    let s = 2 * n;
    let k = DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) { 0 if i + 1 < n => 2000.0, 0 => 1000.0, 1 => -1000.0, _ => 0.0 });
    let mut a = DMatrix::zeros(s, s);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-&k));
    a.view_mut((n, n), (n, n)).copy_from(&(-&k * 0.01));
    let t = Instant::now();
    let b = &a * &a;
    println!("gemm {s}: {:.3} s {}", t.elapsed().as_secs_f64(), b[(0,0)]);
    let t = Instant::now();
    let e = (&a * 0.01).exp();
    println!("expm {s}: {:.3} s {}", t.elapsed().as_secs_f64(), e[(0,0)]);
    let t = Instant::now();
    let eig = nalgebra::SymmetricEigen::new(k.clone());
    println!("symeig {n}: {:.3} s {}", t.elapsed().as_secs_f64(), eig.eigenvalues[0]);
    let t = Instant::now();
    let sv = k.clone().singular_values();
    println!("svd {n}: {:.3} s {}", t.elapsed().as_secs_f64(), sv[0]);
    let t = Instant::now();
    let lu = k.clone().lu().solve(&k).unwrap();
    println!("lu solve {n}: {:.3} s {}", t.elapsed().as_secs_f64(), lu[(0,0)]);
    let x = nalgebra::DVector::from_element(s, 1.0);
    let t = Instant::now();
    let mut y = x.clone();
    for _ in 0..100 { y = &e * &y; }
    println!("100 matvec {s}: {:.3} s {}", t.elapsed().as_secs_f64(), y[0]);
}
