//! The n-link pendulum as text, for the benchmarks and the count guard of Lagrange's method.

use resonance_sym::Scope;

/// The n-link pendulum's scope (g, m1, l1, ..., coordinates q1.. with speeds u1..) and its
/// kinetic and potential energies, absolute angles from the downward vertical.
pub fn n_link_pendulum(n: usize) -> (Scope, String, String) {
    let mut s = Scope::new();
    s.constant("g").unwrap();
    for i in 1..=n {
        s.constants([format!("m{i}").as_str(), format!("l{i}").as_str()])
            .unwrap();
        s.coordinate_with_speed(&format!("q{i}"), &format!("u{i}"))
            .unwrap();
    }
    let (mut t, mut v) = (Vec::new(), Vec::new());
    for i in 1..=n {
        let vx: Vec<String> = (1..=i).map(|j| format!("l{j}*cos(q{j})*u{j}")).collect();
        let vy: Vec<String> = (1..=i).map(|j| format!("l{j}*sin(q{j})*u{j}")).collect();
        t.push(format!(
            "m{i}*(({})^2 + ({})^2)/2",
            vx.join(" + "),
            vy.join(" + ")
        ));
        let y: Vec<String> = (1..=i).map(|j| format!("l{j}*cos(q{j})")).collect();
        v.push(format!("-m{i}*g*({})", y.join(" + ")));
    }
    (s, t.join(" + "), v.join(" + "))
}
