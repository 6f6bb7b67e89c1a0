"""scipy's stiff integrators on ex4 (dc_motor_drive, MODELS.md section 4), for comparison with
`cargo bench --bench integrators`.

Km = 16.70678, R = 227.92970 (the values ex4's data were generated from), the other parameters at
their defaults; t in [0, 30] s; v(t) = 2 cos(5t) exp(-0.2t); rtol = 1e-8, atol = 1e-10 (ex4's
solver settings). Prints steps, nfev, njev, nlu and the median wall time for solve_ivp's Radau and
LSODA, with dense_output off, once with t_eval=None (steps = len(sol.t) - 1, since every accepted
step is then an output point) and once with t_eval at the 301 samples of the data.

The model is linear, x' = A x + B v(t), and v is the real part of 2 exp(s t) with s = -0.2 + 5i,
so its solution has a closed form: x(t) = Re(c exp(s t)) + expm(A t) (x0 - Re(c)), with
c = 2 (s I - A)^-1 B. Each solver's error at the 301 samples is measured against it, and so are
ident's trajectories when target/bench/ex4_{dopri5,esdirk5}.csv exist (written by the Rust
benchmark): step counts at equal rtol mean little without the error they buy.

Run from the project root:  python3 benches/scipy_integrators.py
"""

import os
import statistics
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp
from scipy.linalg import expm

KM, R, L, J1, J2, B, K = 16.70678, 227.92970, 2e-3, 0.5, 0.3, 0.1, 0.5
V0, OMEGA, BETA = 2.0, 5.0, 0.2
T_END = 30.0
T_SAMPLES = np.linspace(0.0, T_END, 301)
RTOL, ATOL = 1e-8, 1e-10
# Repetitions of each timed run: the median of 7 is stable to a few per cent for runs of tens of
# milliseconds, and the whole script stays under a minute.
REPS = 7

STATES = ["i", "theta1", "omega1", "theta2", "omega2"]

# x = (i, theta1, omega1, theta2, omega2), MODELS.md section 4.
A = np.array(
    [
        [-R / L, 0.0, -KM / L, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0, 0.0],
        [KM / J1, -K / J1, -B / J1, K / J1, B / J1],
        [0.0, 0.0, 0.0, 0.0, 1.0],
        [0.0, K / J2, B / J2, -K / J2, -B / J2],
    ]
)
B_IN = np.array([1.0 / L, 0.0, 0.0, 0.0, 0.0])


def supply(t):
    return V0 * np.cos(OMEGA * t) * np.exp(-BETA * t)


def rhs(t, x):
    i, theta1, omega1, theta2, omega2 = x
    shaft = K * (theta2 - theta1) + B * (omega2 - omega1)
    return [
        (supply(t) - R * i - KM * omega1) / L,
        omega1,
        (KM * i + shaft) / J1,
        omega2,
        -shaft / J2,
    ]


def jac(t, x):
    return A


def exact(ts):
    """x(t) at the times ts (rows), from the closed form in the module's doc comment."""
    s = complex(-BETA, OMEGA)
    c = np.linalg.solve(s * np.eye(5) - A, V0 * B_IN.astype(complex))
    x0 = np.zeros(5)
    homogeneous0 = x0 - c.real
    return np.array([(c * np.exp(s * t)).real + expm(A * t) @ homogeneous0 for t in ts])


def run(method, t_eval, with_jac):
    kwargs = dict(method=method, rtol=RTOL, atol=ATOL, dense_output=False, t_eval=t_eval)
    if with_jac:
        kwargs["jac"] = jac
    times = []
    sol = None
    for _ in range(REPS):
        clock = time.perf_counter()
        sol = solve_ivp(rhs, (0.0, T_END), np.zeros(5), **kwargs)
        times.append(time.perf_counter() - clock)
    return sol, statistics.median(times)


def max_error(x, reference):
    """Largest error in omega2 (the observable) relative to its peak, and in every state
    relative to that state's peak."""
    scale = np.max(np.abs(reference), axis=0)
    omega2 = np.max(np.abs(x[:, 4] - reference[:, 4])) / scale[4]
    worst = np.max(np.abs(x - reference) / scale)
    return omega2, worst


def main():
    print(f"## scipy {scipy.__version__} (numpy {np.__version__}, Python {sys.version.split()[0]}) on ex4, "
          f"rtol = {RTOL:g}, atol = {ATOL:g}, t in [0, {T_END:g}] s\n")
    reference = exact(T_SAMPLES)
    # The closed form itself, checked against Radau at a far tighter tolerance (independent code
    # paths: matrix exponential vs. a step-by-step integration).
    tight = solve_ivp(rhs, (0.0, T_END), np.zeros(5), method="Radau", rtol=1e-12, atol=1e-16,
                      t_eval=T_SAMPLES, jac=jac)
    check, _ = max_error(tight.y.T, reference)
    print(f"closed form vs. Radau at rtol 1e-12: max |omega2 error| / peak = {check:.2e}\n")

    print("| solver | jac | t_eval | steps | nfev | njev | nlu | median wall (ms) | max omega2 error / peak | max state error / peak |")
    print("| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for method in ["Radau", "LSODA"]:
        for with_jac in [False, True]:
            for label, t_eval in [("None", None), ("301 samples", T_SAMPLES)]:
                sol, wall = run(method, t_eval, with_jac)
                if not sol.success:
                    print(f"| {method} | {'exact' if with_jac else 'fd'} | {label} | failed: {sol.message} |")
                    continue
                steps = str(len(sol.t) - 1) if t_eval is None else "(n/a)"
                if t_eval is None:
                    err = ("", "")
                else:
                    e2, ew = max_error(sol.y.T, reference)
                    err = (f"{e2:.2e}", f"{ew:.2e}")
                print(f"| {method} | {'exact' if with_jac else 'fd'} | {label} | {steps} | {sol.nfev} | "
                      f"{sol.njev} | {sol.nlu} | {wall * 1e3:.2f} | {err[0]} | {err[1]} |")

    print("\n| ident (target/bench) | max omega2 error / peak | max state error / peak |")
    print("| --- | ---: | ---: |")
    for name in ["esdirk5", "dopri5"]:
        path = os.path.join("target", "bench", f"ex4_{name}.csv")
        if not os.path.exists(path):
            print(f"| {name} | not found: run `cargo bench --bench integrators` first | |")
            continue
        data = np.loadtxt(path, delimiter=",", skiprows=1)
        if data.shape != (len(T_SAMPLES), 6) or np.max(np.abs(data[:, 0] - T_SAMPLES)) > 1e-9:
            print(f"| {name} | {path} does not have ex4's 301 samples | |")
            continue
        e2, ew = max_error(data[:, 1:], reference)
        print(f"| {name} | {e2:.2e} | {ew:.2e} |")


if __name__ == "__main__":
    main()
