//! Modal analysis and receptance: closed forms, the original's numbers, the published
//! bicycle benchmark, independent solves, and modal superposition against the
//! matrix-exponential free response.

use nalgebra::Complex;
use resonance::linear::{DampedModes, Receptance, Stability};
use resonance::prelude::*;
use resonance::systems::{
    benchmark_par_to_canonical, bicycle, four_story_building, mass_spring_damper,
    BenchmarkParameters,
};

/// A fixed-free chain of `n` equal masses and springs, optionally with dampers.
fn chain(n: usize, m: f64, k: f64, c: f64) -> MultiDoFLinearSystem {
    let mut sys = MultiDoFLinearSystem::new();
    sys.add_constant("m", m).unwrap();
    sys.add_constant("k", k).unwrap();
    sys.add_constant("c", c).unwrap();
    for i in 1..=n {
        sys.add_coordinate_with_speed(
            &format!("x{i}"),
            0.01 * i as f64,
            &format!("v{i}"),
            if i == 1 { 0.1 } else { 0.0 },
        )
        .unwrap();
    }
    sys.set_canonical_matrices(by_name(["m", "k", "c"], move |[m, k, c]| {
        let tri = |a: f64| {
            DMatrix::from_fn(n, n, |i, j| {
                if i == j {
                    if i == n - 1 {
                        a
                    } else {
                        2.0 * a
                    }
                } else if i.abs_diff(j) == 1 {
                    -a
                } else {
                    0.0
                }
            })
        };
        // Damping only in the first story: not proportional to M or K.
        let mut damping = DMatrix::zeros(n, n);
        damping[(0, 0)] = c;
        (DMatrix::from_diagonal_element(n, n, m), damping, tri(k))
    }))
    .unwrap();
    sys
}

#[test]
fn chain_frequencies_match_the_closed_form() {
    let (m, k) = (2.0, 50.0);
    for n in [1, 2, 5, 12] {
        let modes = chain(n, m, k, 0.0).undamped_modes().unwrap();
        for j in 1..=n {
            let exact =
                2.0 * (k / m).sqrt() * ((2 * j - 1) as f64 * PI / (2.0 * (2 * n + 1) as f64)).sin();
            let w = modes.frequencies()[j - 1];
            assert!(
                (w - exact).abs() < 1e-12 * exact,
                "n = {n}, mode {j}: {w} vs {exact}"
            );
        }
    }
}

#[test]
fn building_modes_match_the_spec_and_are_orthogonal() {
    let building = four_story_building();
    let modes = building.undamped_modes().unwrap();
    let spec = [
        0.38828912943221683,
        1.1180339887498947,
        1.7129274486000057,
        2.101216578032223,
    ];
    for (w, s) in modes.frequencies().iter().zip(spec) {
        assert!((w - s).abs() < 1e-13, "{w} vs {s}");
    }
    let mk = building.canonical_matrices().unwrap();
    let u = modes.shapes();
    let modal_mass = u.transpose() * &mk.mass * u;
    let modal_stiffness = u.transpose() * &mk.stiffness * u;
    for i in 0..4 {
        for j in 0..4 {
            let identity = if i == j { 1.0 } else { 0.0 };
            assert!((modal_mass[(i, j)] - identity).abs() < 1e-12);
            let diag = if i == j { spec[i] * spec[i] } else { 0.0 };
            assert!((modal_stiffness[(i, j)] - diag).abs() < 1e-10);
        }
    }
    // Chain closed form: mode j is sin(i (2j - 1) pi / 9) on floor i, mass-normalized
    // (the sum of the squared sines is 9/4), largest entry positive.
    for j in 0..4 {
        let theta = (2 * j + 1) as f64 * PI / 9.0;
        let exact: Vec<f64> = (1..=4)
            .map(|i| (i as f64 * theta).sin() / (4000.0f64 * 2.25).sqrt())
            .collect();
        let big = exact
            .iter()
            .fold(0.0f64, |a, &x| if x.abs() > a.abs() { x } else { a });
        for (u, e) in modes.shape(j).expect("mode j exists").iter().zip(&exact) {
            assert!((u - e * big.signum()).abs() < 1e-14, "mode {j}");
        }
    }
    assert!((modes.frequencies_hz()[0] - spec[0] / (2.0 * PI)).abs() < 1e-15);
    assert!((modes.periods()[0] - 2.0 * PI / spec[0]).abs() < 1e-12);
}

#[test]
fn modal_superposition_reproduces_the_direct_response() {
    // Undamped building: the undamped superposition equals the matrix exponential.
    let mut building = four_story_building();
    let direct = building.free_response(30.0).unwrap();
    let modes = building.undamped_modes().unwrap();
    let (x0, v0) = (vec![0.001, 0.010, 0.020, 0.025], vec![0.0; 4]);
    for k in (0..direct.len()).step_by(97) {
        let (q, u) = modes.superpose(&x0, &v0, direct.time()[k]).unwrap();
        for i in 0..4 {
            let x = direct.column(&format!("x{}", i + 1)).unwrap()[k];
            let v = direct.column(&format!("v{}", i + 1)).unwrap()[k];
            assert!((q[i] - x).abs() < 1e-13 && (u[i] - v).abs() < 1e-13);
        }
    }
    // Damped modes, non-proportional damping, the bicycle: the whole trajectory.
    let mut bike = bicycle();
    bike.set_constant("v", 5.0).unwrap();
    for mut sys in [chain(5, 2.0, 50.0, 3.0), bike, four_story_building()] {
        let s = Sampling::until(8.0).starting_at(1.0).at_rate(50.0);
        let direct = sys.free_response(s).unwrap();
        let modal = sys.modal_free_response(s).unwrap();
        assert_eq!(direct.column_names(), modal.column_names());
        for (a, b) in direct.columns().iter().zip(modal.columns()) {
            let scale = a.values.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for (x, y) in a.values.iter().zip(&b.values) {
                assert!((x - y).abs() <= 1e-10 * scale, "{}: {x} vs {y}", a.name);
            }
        }
    }
}

/// Every eigenpair satisfies (lambda² M + lambda C + K) q = 0 and v = lambda q.
fn assert_eigenpairs(sys: &MultiDoFLinearSystem, modes: &DampedModes) {
    let m = sys.canonical_matrices().unwrap();
    let c = |a: &DMatrix<f64>| a.map(|x| Complex::new(x, 0.0));
    let (mass, damping, stiffness) = (c(&m.mass), c(&m.damping), c(&m.stiffness));
    let n = m.dof();
    for mode in modes.modes() {
        let l = mode.eigenvalue;
        let q = mode.shape();
        let residual = (&mass * (l * l) + &damping * l + &stiffness) * &q;
        let scale =
            (mass.norm() * l.norm_sqr() + damping.norm() * l.norm() + stiffness.norm()) * q.norm();
        assert!(residual.norm() < 1e-12 * scale, "residual for {l}");
        for i in 0..n {
            assert!((mode.eigenvector[n + i] - l * q[i]).norm() < 1e-12 * (1.0 + l.norm()));
        }
        let big = q.iter().map(|z| z.norm()).fold(0.0, f64::max);
        assert!((big - 1.0).abs() < 1e-14);
    }
}

#[test]
fn a_non_symmetric_system_matches_the_hand_computation() {
    // M = I, C and K upper triangular, so det(lambda² I + lambda C + K) =
    // (lambda² + lambda + 2)(lambda² + 2 lambda + 3): lambda = (-1 ± i sqrt 7)/2, -1 ± i sqrt 2.
    let mut sys = MultiDoFLinearSystem::new();
    for (x, v) in [("q1", "u1"), ("q2", "u2")] {
        sys.add_coordinate_with_speed(x, 0.0, v, 0.0).unwrap();
    }
    sys.set_canonical_matrices(by_name([], |[]| {
        (
            DMatrix::identity(2, 2),
            dmatrix![1.0, 0.5; 0.0, 2.0],
            dmatrix![2.0, 1.0; 0.0, 3.0],
        )
    }))
    .unwrap();
    let modes = sys.damped_modes().unwrap();
    let expected = [
        Complex::new(-0.5, 7f64.sqrt() / 2.0),
        Complex::new(-0.5, -(7f64.sqrt()) / 2.0),
        Complex::new(-1.0, 2f64.sqrt()),
        Complex::new(-1.0, -(2f64.sqrt())),
    ];
    for (l, e) in modes.eigenvalues().iter().zip(expected) {
        assert!((l - e).norm() < 1e-13, "{l} vs {e}");
    }
    assert_eigenpairs(&sys, &modes);
    let first = &modes.modes()[0];
    assert!((first.natural_frequency() - 2f64.sqrt()).abs() < 1e-13);
    assert!((first.damping_ratio().unwrap() - 0.5 / 2f64.sqrt()).abs() < 1e-13);
    assert!((first.damped_frequency() - 7f64.sqrt() / 2.0).abs() < 1e-13);
    assert!(first.is_oscillatory());
    assert_eq!(modes.stability(), Stability::Stable);
    // The undamped route refuses a non-symmetric K and says where to go.
    assert_eq!(
        sys.undamped_modes().unwrap_err().to_string(),
        "the stiffness matrix is not symmetric (entry (0, 1) is 1 but entry (1, 0) is 0), so the undamped modes of the symmetric eigenproblem K u = w^2 M u do not exist; use damped_modes(), which handles any M, C and K"
    );
}

#[test]
fn bicycle_benchmark_matrices_and_eigenvalues() {
    let close = |a: &DMatrix<f64>, b: &[f64], tol: f64| {
        for (x, y) in a.transpose().iter().zip(b) {
            assert!((x - y).abs() < tol, "{a} vs {b:?}");
        }
    };
    // The original's benchmark_par_to_canonical, row by row.
    let b = benchmark_par_to_canonical(&BenchmarkParameters::default());
    close(
        &b.m,
        &[
            80.81722,
            2.31941332208709,
            2.31941332208709,
            0.29784188199686,
        ],
        1e-13,
    );
    close(
        &b.c1,
        &[0.0, 33.86641391492494, -0.85035641456978, 1.68540397397560],
        1e-13,
    );
    close(
        &b.k0,
        &[
            -80.95,
            -2.59951685249872,
            -2.59951685249872,
            -0.80329488458618,
        ],
        1e-13,
    );
    close(
        &b.k2,
        &[0.0, 76.59734589573222, 0.0, 2.65431523794604],
        1e-13,
    );

    // The original's canonical matrices at the default v = 4.6 m/s.
    let mut bike = bicycle();
    assert_eq!(
        bike.model().parameters().count(resonance::Group::Constant),
        27
    );
    let m = bike.canonical_matrices().unwrap();
    close(
        &m.damping,
        &[
            0.0,
            155.78550400865473,
            -3.9116395070210084,
            7.7528582802877395,
        ],
        1e-11,
    );
    close(
        &m.stiffness,
        &[
            -794.1195,
            1595.298578830681,
            -25.501260323012406,
            48.2849876171478,
        ],
        1e-10,
    );
    assert_eq!(
        bike.model().parameters().count(resonance::Group::Constant),
        27,
        "no IRzz, IFzz"
    );
    let stable = bike.damped_modes().unwrap();
    assert_eq!(stable.stability(), Stability::Stable);
    let weave = &stable.modes()[1];
    assert!((weave.eigenvalue - Complex::new(-0.3780, 3.8728)).norm() < 1e-4);

    // The original's numbers and Meijaard et al. (2007), table 2: v = 5 m/s.
    bike.set_constant("v", 5.0).unwrap();
    let modes = bike.damped_modes().unwrap();
    let l = modes.eigenvalues();
    let published = [
        Complex::new(-0.322866429004087, 0.0),
        Complex::new(-0.775341882195845, 4.464867713788553),
        Complex::new(-0.775341882195845, -4.464867713788553),
        Complex::new(-14.078389692798248, 0.0),
    ];
    for (x, y) in l.iter().zip(published) {
        assert!((x - y).norm() < 1e-9, "{x} vs {y}");
    }
    let capsize = &modes.modes()[0];
    assert!(!capsize.is_oscillatory());
    assert_eq!(capsize.damping_ratio(), Some(1.0));
    assert_eigenpairs(&bike, &modes);
    // Too slow: the weave grows.
    bike.set_constant("v", 2.0).unwrap();
    assert_eq!(
        bike.damped_modes().unwrap().stability(),
        Stability::Unstable
    );
    assert_eq!(
        bike.undamped_modes().unwrap_err().to_string(),
        "the stiffness matrix is not symmetric (entry (0, 1) is 280.8881232599165 but entry (1, 0) is -25.501260323012406), so the undamped modes of the symmetric eigenproblem K u = w^2 M u do not exist; use damped_modes(), which handles any M, C and K"
    );
}

#[test]
fn undamped_and_rigid_modes_are_marginal() {
    let building = four_story_building();
    let modes = building.damped_modes().unwrap();
    assert_eq!(modes.stability(), Stability::MarginallyStable);
    let undamped = building.undamped_modes().unwrap();
    for (j, pair) in modes.modes().chunks(2).enumerate() {
        assert!((pair[0].natural_frequency() - undamped.frequencies()[j]).abs() < 1e-12);
        assert!(pair[0].eigenvalue.im > 0.0 && pair[1].eigenvalue.im < 0.0);
        assert!(pair[0].damping_ratio().unwrap().abs() < 1e-9);
    }
    assert_eigenpairs(&building, &modes);
    // A free-free pair of masses: a rigid-body mode with lambda = 0 has no damping ratio.
    let mut sys = MultiDoFLinearSystem::new();
    for (x, v) in [("a", "va"), ("b", "vb")] {
        sys.add_coordinate_with_speed(x, 0.0, v, 0.0).unwrap();
    }
    sys.set_canonical_matrices(by_name([], |[]| {
        (
            DMatrix::identity(2, 2),
            DMatrix::zeros(2, 2),
            dmatrix![1.0, -1.0; -1.0, 1.0],
        )
    }))
    .unwrap();
    let undamped = sys.undamped_modes().unwrap();
    assert!(undamped.frequencies()[0].abs() < 1e-7);
    assert!((undamped.frequencies()[1] - 2f64.sqrt()).abs() < 1e-13);
    let modes = sys.damped_modes().unwrap();
    assert!(modes.modes()[0].eigenvalue.norm() < 1e-7);
    assert_eq!(modes.stability(), Stability::MarginallyStable);
    // An inverted-pendulum-like negative stiffness is refused by the undamped route.
    sys.set_canonical_matrices(by_name([], |[]| {
        (
            DMatrix::identity(2, 2),
            DMatrix::zeros(2, 2),
            dmatrix![-1.0, 0.0; 0.0, 4.0],
        )
    }))
    .unwrap();
    assert_eq!(
        sys.undamped_modes().unwrap_err().to_string(),
        "the undamped natural frequencies is undefined: mode 1 has w^2 = -1 (rad/s)^2, which is negative, so the system diverges from this configuration instead of oscillating (an unstable equilibrium); damped_modes() gives its eigenvalues"
    );
    assert_eq!(sys.damped_modes().unwrap().stability(), Stability::Unstable);
}

#[test]
fn receptance_matches_a_direct_complex_solve_and_the_closed_form() {
    let sys = chain(5, 2.0, 50.0, 3.0);
    let w: Vec<f64> = (0..400).map(|i| 0.05 * i as f64).collect();
    // Damped (complex route) and undamped (real route) systems.
    for sys in [chain(5, 2.0, 50.0, 3.0), chain(5, 2.0, 50.0, 0.0)] {
        let h = sys.receptance(&w).unwrap();
        let m = sys.canonical_matrices().unwrap();
        for (k, &wk) in w.iter().enumerate() {
            let z = DMatrix::from_fn(5, 5, |i, j| {
                Complex::new(
                    m.stiffness[(i, j)] - wk * wk * m.mass[(i, j)],
                    wk * m.damping[(i, j)],
                )
            });
            let direct = z.lu().try_inverse().unwrap();
            let scale = direct.norm();
            assert!(
                (h.matrix(k).unwrap() - &direct).norm() < 1e-12 * scale,
                "w = {wk}"
            );
        }
    }
    let h = sys.receptance(&w).unwrap();
    let top = h.entry("x5", "x1").unwrap();
    assert_eq!(Some(top[17]), h.get(17, 4, 0));
    assert_eq!(h.get(17, 5, 0), None);
    assert_eq!(h.get(17, 0, 5), None);
    assert_eq!(h.get(h.frequencies().len(), 0, 0), None);
    assert!(h.matrix(h.frequencies().len()).is_none());
    // One DoF: H = 1/(k - m w² + i c w); lag = atan2(c w, k - m w²) in [0, pi].
    let mut msd = mass_spring_damper();
    msd.set_constant("damping", 4.0).unwrap();
    let h = Receptance::of(&msd, &w).unwrap();
    let (amp, lag) = (
        h.amplitude("position", "position").unwrap(),
        h.phase("position", "position").unwrap(),
    );
    for (k, &wk) in w.iter().enumerate() {
        let (re, im) = (100.0 - wk * wk, 4.0 * wk);
        assert!((amp[k] - 1.0 / re.hypot(im)).abs() < 1e-15);
        assert!((lag[k] - im.atan2(re)).abs() < 1e-14);
    }
    // Undamped, above resonance: H is real and negative, a lag of +pi (not -pi).
    let undamped = Receptance::of(&mass_spring_damper(), &[20.0]).unwrap();
    assert_eq!(undamped.phase("position", "position").unwrap()[0], PI);
    assert_eq!(
        Receptance::of(&mass_spring_damper(), &[1.0, 10.0]).unwrap_err().to_string(),
        "at w = 10 rad/s the dynamic stiffness K - w^2 M + i w C is singular, so the receptance is infinite there (w is an undamped natural frequency, or 0 for a system that can drift away); add damping or leave that frequency out"
    );
    assert_eq!(
        sys.receptance(&[1.0]).unwrap().amplitude("x6", "x1").unwrap_err().to_string(),
        "unknown name 'x6' in the receptance (output coordinate) (did you mean 'x1'?); the system has: x1, x2, x3, x4, x5"
    );
}

#[test]
fn superposition_refuses_defective_modes() {
    // Critically damped: lambda = -1 twice with a single eigenvector.
    let mut sys = MultiDoFLinearSystem::new();
    sys.add_coordinate_with_speed("x", 1.0, "v", 0.0).unwrap();
    sys.set_canonical_matrices(by_name([], |[]| {
        (dmatrix![1.0], dmatrix![2.0], dmatrix![1.0])
    }))
    .unwrap();
    assert_eq!(
        sys.modal_free_response(1.0).unwrap_err().to_string(),
        "the modes do not form a basis (a repeated eigenvalue without enough independent eigenvectors, e.g. critical damping), so modal superposition cannot represent every motion; use free_response, which handles every case exactly"
    );
}

#[test]
fn modes_print_as_tables() {
    // Fixed point with 6 significant digits for the largest entry of each column, the
    // frequencies in rad/s and Hz, rounding noise as 0 (the building's mode 2 has a node
    // at the third floor).
    let mut bike = bicycle();
    bike.set_constant("v", 5.0).unwrap();
    assert_eq!(
        bike.damped_modes().unwrap().to_string(),
        "\
mode   eigenvalue [1/s]  |λ| [rad/s]   f [Hz]         ζ  stability
   1       -0.3229 + 0i       0.3229  0.05139  1.000000     stable
   2  -0.7753 + 4.4649i       4.5317  0.72124  0.171093     stable
   3  -0.7753 - 4.4649i       4.5317  0.72124  0.171093     stable
   4      -14.0784 + 0i      14.0784  2.24065  1.000000     stable
"
    );
    assert_eq!(
        four_story_building().undamped_modes().unwrap().to_string(),
        "\
mode  ω [rad/s]    f [Hz]          x1          x2          x3          x4
   1    0.38829  0.061798   0.0036052   0.0067756   0.0091287   0.0103808
   2    1.11803  0.177941   0.0091287   0.0091287           0  -0.0091287
   3    1.71293  0.272621   0.0103808  -0.0036052  -0.0091287   0.0067756
   4    2.10122  0.334419  -0.0067756   0.0103808  -0.0091287   0.0036052
"
    );
}

#[test]
fn proportional_damping_ratios_agree_between_the_two_routes() {
    // Rayleigh damping C = a M + b K: zeta_j = a/(2 w_j) + b w_j/2, and the damped modes
    // of the state matrix must give the same ratios and |lambda| = w_j.
    let mut building = MultiDoFLinearSystem::new();
    let base = four_story_building();
    let m = base.canonical_matrices().unwrap();
    for i in 1..=4 {
        building
            .add_coordinate_with_speed(&format!("x{i}"), 0.0, &format!("v{i}"), 0.0)
            .unwrap();
    }
    let (mass, stiffness) = (m.mass.clone(), m.stiffness.clone());
    building
        .set_canonical_matrices(by_name([], move |[]| {
            let damping = &mass * 0.03 + &stiffness * 0.05;
            (mass.clone(), damping, stiffness.clone())
        }))
        .unwrap();
    let undamped = building.undamped_modes().unwrap();
    let c = building.canonical_matrices().unwrap().damping;
    let zeta = undamped.modal_damping_ratios(&c);
    let damped = building.damped_modes().unwrap();
    for (j, &w) in undamped.frequencies().iter().enumerate() {
        let exact = 0.03 / (2.0 * w) + 0.05 * w / 2.0;
        assert!((zeta[j].unwrap() - exact).abs() < 1e-13);
        let mode = &damped.modes()[2 * j];
        assert!((mode.natural_frequency() - w).abs() < 1e-12);
        assert!((mode.damping_ratio().unwrap() - exact).abs() < 1e-12);
    }
}

#[test]
fn superposition_checks_the_state_length() {
    let building = four_story_building();
    let message = "the initial state has 3 coordinates and 4 speeds, but the modes belong to a system of 4 coordinates; give 4 of each, in the system's order";
    let undamped = building.undamped_modes().unwrap();
    assert_eq!(
        undamped
            .superpose(&[0.0; 3], &[0.0; 4], 1.0)
            .unwrap_err()
            .to_string(),
        message
    );
    let damped = building.damped_modes().unwrap();
    assert_eq!(
        damped
            .modal_coordinates(&[0.0; 3], &[0.0; 4])
            .unwrap_err()
            .to_string(),
        message
    );
    assert_eq!(
        MultiDoFLinearSystem::new()
            .damped_modes()
            .unwrap_err()
            .to_string(),
        "the system has no coordinates; add one, with its speed, using add_coordinate_with_speed"
    );
}

/// With the marginal band set to zero, bisection on the forward speed finds the
/// bicycle's weave and capsize speeds of Meijaard et al. (2007), section 5:
/// v_w = 4.2923825363418488 m/s and v_c = 6.0242620153883737 m/s.
#[test]
fn bisection_on_stability_finds_the_weave_and_capsize_speeds() {
    let mut bike = bicycle();
    let mut stable_at = |v: f64| {
        bike.set_constant("v", v).unwrap();
        bike.damped_modes().unwrap().stability_within(0.0) == Stability::Stable
    };
    let mut bisect = |mut lo: f64, mut hi: f64, stable_above: bool| {
        while hi - lo > 1e-12 {
            let mid = 0.5 * (lo + hi);
            if stable_at(mid) == stable_above {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let weave = bisect(4.0, 5.0, true);
    let capsize = bisect(5.0, 7.0, false);
    assert!(
        (weave - 4.292_382_536_341_849).abs() < 1e-9,
        "weave speed {weave}"
    );
    assert!(
        (capsize - 6.024_262_015_388_374).abs() < 1e-9,
        "capsize speed {capsize}"
    );
    // The default band (1e-9 of the spectral radius) agrees away from the boundaries.
    bike.set_constant("v", 5.0).unwrap();
    let modes = bike.damped_modes().unwrap();
    assert_eq!(modes.stability(), Stability::Stable);
    assert_eq!(modes.stability(), modes.stability_within(0.0));
}
