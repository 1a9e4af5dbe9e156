#!/usr/bin/env python3
"""The 5-link pendulum's 10 s simulation: PyDy's Cython route against the crate that
`resonance generate` writes, side by side in one run.

The system on both sides: five massless links of 1 m with a 1 kg point mass at each
joint, absolute angles q1..q5 from the downward vertical, g = 9.81 m/s^2 (the model file
`resonance derive --n-link 5` prints), released from q_i = 0.5 rad at rest; 10 s sampled
at 100 Hz (1001 samples) by DOP853 with rtol = 1e-10 and atol = 1e-12.

- PyDy: the equations by Kane's method (sympy.physics.mechanics), the right-hand side
  generated with `generate_ode_function(..., generator='cython')` (timed: that is code
  generation plus a C compile), integrated by scipy's `solve_ivp(method='DOP853')`.
- Rust: `resonance generate` (the test-profile binary, `cargo build --bin resonance`) writes
  the crate, an example added to it runs `free_response(10.0)` (the core's DOP853 on the
  emitted right-hand side), built and run with `cargo run --release`.

Each side's simulation is timed as the best of --repeats runs; the final angles of the
two are compared, so both solved the same problem.

Usage: python3 scripts/pydy_bench.py [--repeats 20] [--target-dir DIR]
(pip install 'pydy>=0.9,<0.10' cython scipy; gcc for the Cython build)
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
import sympy as sm
import sympy.physics.mechanics as me
from scipy.integrate import solve_ivp

N_LINKS = 5
Q0 = 0.5
DURATION = 10.0
RATE = 100.0
RTOL, ATOL = 1e-10, 1e-12
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

TIMING_EXAMPLE = r"""
//! The timing run of scripts/pydy_bench.py: the best of N 10 s simulations.
use resonance_core::prelude::*;
use model_5_link_pendulum::Model5LinkPendulum;

fn main() -> Result<(), Error> {
    let repeats: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(20);
    let mut sys = Model5LinkPendulum::new()?;
    for i in 1..=5 {
        sys.set_coordinate(&format!("q{i}"), Q0)?;
    }
    sys.set_solver(Solver::new(Method::Dop853).tolerances(RTOL, ATOL))?;
    let mut best = f64::INFINITY;
    let mut last = Vec::new();
    for _ in 0..repeats {
        let start = std::time::Instant::now();
        let t = sys.free_response(Sampling::until(10.0).at_rate(100.0))?;
        best = best.min(start.elapsed().as_secs_f64());
        last = (1..=5).map(|i| *t.column(&format!("q{i}")).unwrap().last().unwrap()).collect();
    }
    let stats = sys.run_stats().unwrap();
    println!("{{\"seconds\": {best:e}, \"final\": {last:?}, \"evaluations\": {}, \"samples\": 1001}}", stats.evaluations);
    Ok(())
}
"""


def pydy_side(repeats):
    """Kane's method, the Cython right-hand side, solve_ivp DOP853."""
    from pydy.codegen.ode_function_generators import generate_ode_function

    q = me.dynamicsymbols(f"q1:{N_LINKS + 1}")
    u = me.dynamicsymbols(f"u1:{N_LINKS + 1}")
    m = sm.symbols(f"m1:{N_LINKS + 1}")
    l = sm.symbols(f"l1:{N_LINKS + 1}")
    g = sm.symbols("g")
    frame = me.ReferenceFrame("N")
    pivot = me.Point("O")
    pivot.set_vel(frame, 0)
    particles, loads, kinematics = [], [], []
    previous = pivot
    for i in range(N_LINKS):
        link = frame.orientnew(f"A{i}", "Axis", [q[i], frame.z])
        link.set_ang_vel(frame, u[i] * frame.z)
        bob = previous.locatenew(f"P{i}", -l[i] * link.y)
        bob.v2pt_theory(previous, frame, link)
        particles.append(me.Particle(f"bob{i}", bob, m[i]))
        loads.append((bob, -m[i] * g * frame.y))
        kinematics.append(q[i].diff() - u[i])
        previous = bob
    kane = me.KanesMethod(frame, q_ind=q, u_ind=u, kd_eqs=kinematics)
    kane.kanes_equations(particles, loads)
    constants = list(m) + list(l) + [g]
    start = time.perf_counter()
    rhs = generate_ode_function(
        kane.forcing_full,
        q,
        u,
        constants,
        mass_matrix=kane.mass_matrix_full,
        generator="cython",
    )
    generation = time.perf_counter() - start
    p = np.array([1.0] * N_LINKS + [1.0] * N_LINKS + [9.81])
    x0 = np.array([Q0] * N_LINKS + [0.0] * N_LINKS)
    times = np.linspace(0.0, DURATION, int(DURATION * RATE) + 1)
    best, solution = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        solution = solve_ivp(
            lambda t, x: rhs(x, t, p),
            (0.0, DURATION),
            x0,
            method="DOP853",
            rtol=RTOL,
            atol=ATOL,
            t_eval=times,
        )
        best = min(best, time.perf_counter() - start)
    assert solution.success, solution.message
    return {
        "seconds": best,
        "generation": generation,
        "final": list(solution.y[:N_LINKS, -1]),
        "evaluations": int(solution.nfev),
        "samples": len(solution.t),
    }


def rust_side(repeats, target_dir):
    """`resonance generate` the crate, add the timing example, run it in release."""
    cargo = os.environ.get("CARGO", "cargo")
    work = tempfile.mkdtemp(prefix="pydy-bench-")
    model = os.path.join(work, "5-link-pendulum.toml")
    env = dict(os.environ, CARGO_TARGET_DIR=target_dir)
    run = lambda args, **kw: subprocess.run(args, check=True, env=env, **kw)
    run([cargo, "build", "--quiet", "--bin", "resonance"], cwd=ROOT)
    resonance = os.path.join(target_dir, "debug", "resonance")
    text = run([resonance, "derive", "--n-link", str(N_LINKS)], capture_output=True, text=True).stdout
    with open(model, "w") as f:
        f.write(text)
    crate = os.path.join(work, "crate")
    start = time.perf_counter()
    run([resonance, "generate", model, "--out", crate], capture_output=True)
    generation = time.perf_counter() - start
    shutil.copy(os.path.join(ROOT, "Cargo.lock"), os.path.join(crate, "Cargo.lock"))
    example = TIMING_EXAMPLE.replace("Q0", repr(Q0)).replace("RTOL", repr(RTOL)).replace("ATOL", repr(ATOL))
    with open(os.path.join(crate, "examples", "timing.rs"), "w") as f:
        f.write(example)
    out = run(
        [cargo, "run", "--quiet", "--release", "--example", "timing", "--", str(repeats)],
        cwd=crate,
        capture_output=True,
        text=True,
    ).stdout
    result = json.loads(out.strip().splitlines()[-1])
    result["generation"] = generation
    shutil.rmtree(work, ignore_errors=True)
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--target-dir", default=os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")))
    args = parser.parse_args()
    rust = rust_side(args.repeats, args.target_dir)
    pydy = pydy_side(args.repeats)
    difference = max(abs(a - b) for a, b in zip(rust["final"], pydy["final"]))
    print(f"5-link pendulum, {DURATION:g} s at {RATE:g} Hz from q = {Q0} rad, DOP853 rtol {RTOL:g} atol {ATOL:g}; best of {args.repeats}")
    print(f"{'':34}{'simulation':>14}{'rhs evaluations':>18}{'code generation':>18}")
    print(f"{'resonance generate (Rust, release)':34}{rust['seconds'] * 1e3:>11.2f} ms{rust['evaluations']:>18}{rust['generation']:>16.2f} s")
    print(f"{'PyDy Cython + solve_ivp':34}{pydy['seconds'] * 1e3:>11.2f} ms{pydy['evaluations']:>18}{pydy['generation']:>16.2f} s")
    print(f"ratio PyDy / Rust: {pydy['seconds'] / rust['seconds']:.1f}x; final angles agree to {difference:.1e} rad")
    print("(code generation: one run of the test-profile `resonance generate` binary, the crate's release build not counted; PyDy's generate_ode_function including its Cython compile)")
    if difference > 1e-6:
        print("the two final states differ: the runs did not solve the same problem", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
