#!/usr/bin/env python3
"""The chain of examples/chain.rs computed with SciPy, for a side-by-side timing.

n masses (1 kg, 1000 N/m springs, fixed-free), C = 0.01 K (case a) plus a 10 N s/m
damper at the tip (case b), released from rest with the tip displaced by 1 cm; 10 s at
100 Hz: E = scipy.linalg.expm(A h) once, then x_{k+1} = E x_k, every state stored.

Usage: python3 scripts/scipy_chain.py N CASE   (pip install numpy scipy)
OpenBLAS threading is left as installed.
"""

import sys
import time

import numpy as np
import scipy.linalg


def chain_state_matrix(n, beta, c_tip, m=1.0, k=1000.0):
    """A = [[0, I], [-M^-1 K, -M^-1 C]] of the fixed-free chain."""
    stiffness = np.diag(np.full(n, 2.0 * k)) - k * (np.eye(n, k=1) + np.eye(n, k=-1))
    stiffness[n - 1, n - 1] = k
    damping = beta * stiffness
    damping[n - 1, n - 1] += c_tip
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.eye(n)
    a[n:, :n] = -stiffness / m
    a[n:, n:] = -damping / m
    return a


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    case = sys.argv[2] if len(sys.argv) > 2 else "a"
    c_tip = {"a": 0.0, "b": 10.0}[case]
    h, samples = 0.01, 1001

    start = time.perf_counter()
    a = chain_state_matrix(n, 0.01, c_tip)
    e = scipy.linalg.expm(a * h)
    expm_done = time.perf_counter()
    states = np.empty((samples, 2 * n))
    states[0] = 0.0
    states[0, n - 1] = 0.01
    for j in range(samples - 1):
        states[j + 1] = e @ states[j]
    end = time.perf_counter()

    print(
        f"n = {n}, case {case}: {end - start:.3f} s "
        f"(expm {expm_done - start:.3f} s, {samples - 1} steps {end - expm_done:.3f} s); "
        f"at 10 s x1 = {states[-1, 0]:.12e} m, tip = {states[-1, n - 1]:.12e} m"
    )


if __name__ == "__main__":
    main()
