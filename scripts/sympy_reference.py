#!/usr/bin/env python3
"""Reference values for resonance's Lagrange's method, from SymPy.

Writes tests/fixtures/lagrange_sympy.json: for each system (the five course systems, and three
that exercise gyroscopic terms, a time-dependent mass matrix and a kinetic energy part
without speeds), its energies as text (the
same text the Rust tests parse), and at several random states and constants the mass
matrix and forcing of sympy.physics.mechanics.LagrangesMethod, and at random operating
points the M, C, K of LagrangesMethod.linearize. Numbers have 17 significant digits.

Generalized forces Q_k and Rayleigh's dissipation R enter LagrangesMethod as forces on
points P_k whose velocity is q_k' N.x: the generalized force of (Q_k - dR/du_k) N.x on
P_k is exactly Q_k - dR/du_k on coordinate k.

It also writes tests/fixtures/models_sympy.json: for each shipped model file (models/*.toml),
at random states the mass matrix and forcing at the file's constants, and at the file's
operating point (the coordinates' values, every speed 0) the linearized M, C, K, the constant
forces left there (zero at an equilibrium) and the time-dependent forcing F(t) at a few
times: what `resonance derive --json` gives.

Run from the repository root: python3 scripts/sympy_reference.py  (SymPy 1.14 used)
"""

import glob
import tomllib

import json
import random

import sympy as sp
from sympy.physics.mechanics import LagrangesMethod, Point, ReferenceFrame, dynamicsymbols

t = sp.Symbol("t")


def pendulum_chain(n):
    """Energies of the n-link planar pendulum, absolute angles, point masses at joints."""
    x, y, kinetic, potential = [], [], [], []
    for i in range(1, n + 1):
        x.append(f"l{i}*sin(q{i})")
        y.append(f"l{i}*cos(q{i})")
    for i in range(1, n + 1):
        vx = " + ".join(f"l{j}*cos(q{j})*u{j}" for j in range(1, i + 1))
        vy = " + ".join(f"l{j}*sin(q{j})*u{j}" for j in range(1, i + 1))
        kinetic.append(f"m{i}*(({vx})**2 + ({vy})**2)/2")
        potential.append(f"-m{i}*g*(" + " + ".join(y[:i]) + ")")
    return " + ".join(kinetic), " + ".join(potential)


DOUBLE_T, DOUBLE_V = pendulum_chain(2)
TRIPLE_T, TRIPLE_V = pendulum_chain(3)

SYSTEMS = [
    {
        "name": "double pendulum",
        "constants": ["m1", "m2", "l1", "l2", "g", "c1", "c2", "F", "w"],
        "coordinates": ["q1", "q2"],
        "speeds": ["u1", "u2"],
        "kinetic": DOUBLE_T,
        "potential": DOUBLE_V,
        "dissipation": "c1*u1**2/2 + c2*(u2 - u1)**2/2",
        "forces": {"q1": "F*cos(w*time)"},
    },
    {
        "name": "ball-channel pendulum",
        "constants": ["mp", "mb", "r", "l", "g"],
        "coordinates": ["theta", "phi"],
        "speeds": ["alpha", "beta"],
        "kinetic": "mp*(l*alpha)**2/2 + mb/2*((-r*alpha*cos(theta) + r*beta*cos(theta + phi))**2"
        " + (-r*alpha*sin(theta) + r*beta*sin(theta + phi))**2)",
        "potential": "mp*g*(l - l*cos(theta)) + mb*g*(l + r*cos(theta) - r*cos(theta + phi))",
        "dissipation": "0",
        "forces": {},
    },
    {
        "name": "pendulum on a cart",
        "constants": ["M", "m", "l", "g", "k", "c", "F", "w"],
        "coordinates": ["x", "theta"],
        "speeds": ["v", "omega"],
        "kinetic": "M*v**2/2 + m*((v + l*cos(theta)*omega)**2 + (l*sin(theta)*omega)**2)/2",
        "potential": "k*x**2/2 - m*g*l*cos(theta)",
        "dissipation": "c*v**2/2",
        "forces": {"x": "F*sin(w*time)"},
    },
    {
        "name": "spring pendulum",
        "constants": ["m", "k", "l0", "g"],
        "coordinates": ["r", "theta"],
        "speeds": ["rd", "omega"],
        "kinetic": "m*(rd**2 + r**2*omega**2)/2",
        "potential": "k*(r - l0)**2/2 - m*g*r*cos(theta)",
        "dissipation": "0",
        "forces": {},
    },
    {
        "name": "particle in a rotating frame",
        "constants": ["m", "k", "W", "c"],
        "coordinates": ["x", "y"],
        "speeds": ["vx", "vy"],
        "kinetic": "m*((vx - W*y)**2 + (vy + W*x)**2)/2",
        "potential": "k*(x**2 + y**2)/2",
        "dissipation": "c*(vx**2 + vy**2)/2",
        "forces": {},
    },
    {
        "name": "pendulum of varying length",
        "constants": ["m", "g", "l0", "a", "w"],
        "coordinates": ["theta"],
        "speeds": ["omega"],
        "kinetic": "m*((l0 + a*sin(w*time))**2*omega**2 + (a*w*cos(w*time))**2)/2",
        "potential": "-m*g*(l0 + a*sin(w*time))*cos(theta)",
        "dissipation": "0",
        "forces": {},
    },
    {
        "name": "bead on a rotating hoop",
        "constants": ["m", "R", "W", "g"],
        "coordinates": ["theta"],
        "speeds": ["omega"],
        "kinetic": "m*R**2*(omega**2 + W**2*sin(theta)**2)/2",
        "potential": "-m*g*R*cos(theta)",
        "dissipation": "0",
        "forces": {"theta": "-m*R**2*omega**3/10"},
    },
    {
        "name": "3-link pendulum",
        "constants": ["m1", "m2", "m3", "l1", "l2", "l3", "g"],
        "coordinates": ["q1", "q2", "q3"],
        "speeds": ["u1", "u2", "u3"],
        "kinetic": TRIPLE_T,
        "potential": TRIPLE_V,
        "dissipation": "0",
        "forces": {},
    },
]


def num(x):
    return float("%.17g" % float(sp.N(x, 30)))


def matrix(m):
    return [[num(m[i, j]) for j in range(m.shape[1])] for i in range(m.shape[0])]


def reference(system, rng):
    q = [dynamicsymbols(n) for n in system["coordinates"]]
    u = [qi.diff(t) for qi in q]
    consts = [sp.Symbol(n) for n in system["constants"]]
    names = {n: c for n, c in zip(system["constants"], consts)}
    names.update({n: qi for n, qi in zip(system["coordinates"], q)})
    names.update({n: ui for n, ui in zip(system["speeds"], u)})
    names["time"] = t
    parse = lambda text: sp.sympify(text, locals=names)
    kinetic, potential = parse(system["kinetic"]), parse(system["potential"])
    dissipation = parse(system["dissipation"])
    frame = ReferenceFrame("N")
    forcelist = []
    for k, (qk, uk) in enumerate(zip(q, u)):
        force = -dissipation.diff(uk)
        name = system["coordinates"][k]
        if name in system["forces"]:
            force += parse(system["forces"][name])
        if force != 0:
            point = Point(f"P{k}")
            point.set_vel(frame, uk * frame.x)
            forcelist.append((point, force * frame.x))
    lm = LagrangesMethod(kinetic - potential, q, forcelist=forcelist or None, frame=frame)
    lm.form_lagranges_equations()
    mass, forcing = lm.mass_matrix, lm.forcing
    n = len(q)
    cases = []
    for _ in range(4):
        c = [rng.uniform(0.5, 2.0) for _ in consts]
        qv = [rng.uniform(-1.5, 1.5) for _ in q]
        uv = [rng.uniform(-2.0, 2.0) for _ in q]
        tv = rng.uniform(0.0, 3.0)
        # Speeds first: subs of q(t) would also hit Derivative(q(t), t).
        values = dict(zip(u, uv))
        values.update(zip(consts, c))
        values.update(zip(q, qv))
        values[t] = tv
        cases.append(
            {
                "constants": c,
                "coordinates": qv,
                "speeds": uv,
                "time": tv,
                "mass_matrix": matrix(mass.subs(values)),
                "forcing": [num(f) for f in forcing.subs(values)],
            }
        )
    linearizations = []
    for _ in range(3):
        c = [rng.uniform(0.5, 2.0) for _ in consts]
        qv = [rng.uniform(-1.5, 1.5) for _ in q]
        uv = [rng.uniform(-2.0, 2.0) for _ in q]
        op = dict(zip([ui.diff(t) for ui in u], [0] * n))
        op.update(zip(u, uv))
        op.update(zip(q, qv))
        m_lin, a_lin, _, _ = lm.linearize(q_ind=q, qd_ind=u, op_point=op, A_and_B=False)
        # Time enters only the forcing (which the linearization keeps out); t = 0.
        cv = dict(zip(consts, c))
        cv[t] = 0
        m_lin, a_lin = m_lin.subs(cv), a_lin.subs(cv)
        # The implicit form is [[I, 0], [0, M]] [q', u']' = [[0, I], [-K, -C]] [q, u].
        assert m_lin[:n, :n] == sp.eye(n) and m_lin[:n, n:] == sp.zeros(n, n)
        assert m_lin[n:, :n] == sp.zeros(n, n)
        assert a_lin[:n, :n] == sp.zeros(n, n) and a_lin[:n, n:] == sp.eye(n)
        linearizations.append(
            {
                "constants": c,
                "coordinates": qv,
                "speeds": uv,
                "mass": matrix(m_lin[n:, n:]),
                "damping": matrix(-a_lin[n:, n:]),
                "stiffness": matrix(-a_lin[n:, :n]),
            }
        )
    out = {k: system[k] for k in system}
    out["cases"] = cases
    out["linearizations"] = linearizations
    return out


def lagranges_method(model):
    """LagrangesMethod of a model file's energies, with its symbols."""
    q = [dynamicsymbols(c["name"]) for c in model["coordinates"]]
    u = [qi.diff(t) for qi in q]
    consts = [sp.Symbol(c["name"]) for c in model["constants"]]
    names = {c["name"]: s for c, s in zip(model["constants"], consts)}
    names.update({c["name"]: qi for c, qi in zip(model["coordinates"], q)})
    names.update({c["speed"]: ui for c, ui in zip(model["coordinates"], u)})
    names.update({"time": t, "t": t, "ln": sp.log, "abs": sp.Abs, "sign": sp.sign})
    parse = lambda text: sp.sympify(text.replace("^", "**"), locals=names)
    kinetic, potential = parse(model["kinetic"]), parse(model["potential"])
    dissipation = parse(model.get("dissipation", "0"))
    forces = model.get("forces", {})
    frame = ReferenceFrame("N")
    forcelist = []
    for k, (c, uk) in enumerate(zip(model["coordinates"], u)):
        force = -dissipation.diff(uk)
        if c["name"] in forces:
            force += parse(forces[c["name"]])
        if force != 0:
            point = Point(f"P{k}")
            point.set_vel(frame, uk * frame.x)
            forcelist.append((point, force * frame.x))
    lm = LagrangesMethod(kinetic - potential, q, forcelist=forcelist or None, frame=frame)
    lm.form_lagranges_equations()
    return lm, q, u, consts


def model_reference(path, rng):
    with open(path, "rb") as f:
        model = tomllib.load(f)
    lm, q, u, consts = lagranges_method(model)
    values = dict(zip(consts, [c["value"] for c in model["constants"]]))
    mass, forcing = lm.mass_matrix.subs(values), lm.forcing.subs(values)
    n = len(q)
    cases = []
    for _ in range(3):
        qv = [rng.uniform(-1.0, 1.0) for _ in q]
        uv = [rng.uniform(-1.5, 1.5) for _ in q]
        tv = rng.uniform(0.0, 3.0)
        state = dict(zip(u, uv))
        state.update(zip(q, qv))
        state[t] = tv
        cases.append(
            {
                "coordinates": qv,
                "speeds": uv,
                "time": tv,
                "mass_matrix": matrix(mass.subs(state)),
                "forcing": [num(f) for f in forcing.subs(state)],
            }
        )
    q0 = [c["value"] for c in model["coordinates"]]
    op = dict(zip([ui.diff(t) for ui in u], [0] * n))
    op.update(zip(u, [0] * n))
    op.update(zip(q, q0))
    m_lin, a_lin, _, _ = lm.linearize(q_ind=q, qd_ind=u, op_point=op, A_and_B=False)
    m_lin, a_lin = m_lin.subs(values).subs(t, 0), a_lin.subs(values).subs(t, 0)
    f_op = forcing.subs(op)
    residual = [sum(a for a in sp.Add.make_args(sp.expand(f)) if not a.has(t)) for f in f_op]
    times = [0.0, 0.37, 1.3]
    return {
        "file": path,
        "constants": [c["name"] for c in model["constants"]],
        "coordinates": [c["name"] for c in model["coordinates"]],
        "speeds": [c["speed"] for c in model["coordinates"]],
        "cases": cases,
        "about": q0,
        "M": matrix(m_lin[n:, n:]),
        "C": matrix(-a_lin[n:, n:]),
        "K": matrix(-a_lin[n:, :n]),
        "residual": [num(r) for r in residual],
        "F": [
            {"time": tv, "values": [num((f - r).subs(t, tv)) for f, r in zip(f_op, residual)]}
            for tv in times
        ],
    }


def main():
    rng = random.Random(20261213)
    fixtures = {"sympy": sp.__version__, "systems": [reference(s, rng) for s in SYSTEMS]}
    with open("tests/fixtures/lagrange_sympy.json", "w") as f:
        json.dump(fixtures, f, indent=1)
        f.write("\n")
    rng = random.Random(20260721)
    models = [model_reference(p, rng) for p in sorted(glob.glob("models/*.toml"))]
    with open("tests/fixtures/models_sympy.json", "w") as f:
        json.dump({"sympy": sp.__version__, "models": models}, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
