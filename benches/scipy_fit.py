"""The ex4 fit as a Python user would write it, for comparison with `cargo bench --bench fit`.

scipy.optimize.least_squares(method='trf') with its finite-difference Jacobian ('2-point') over
solve_ivp(method='LSODA', rtol=1e-8, atol=1e-10), on datasets/ex4_profile.csv; residuals
(omega2_model - data)/sigma with sigma = 2e-4; bounds Km in [1, 100], R in [10, 2000]; from the
starts the Rust benchmark wrote to target/bench/ex4_fit_starts.json (natural units). Two runs:
scipy's default diff_step (forward differences with relative step sqrt(machine eps) = 1.5e-8) and
diff_step = 1e-5. A forward difference of an integration at rtol 1e-8 carries an error of about
rtol/step relative: about 1 with the default step (the Jacobian is mostly integration noise), about
1e-3 with 1e-5 (against a truncation error of about the step, 1e-5), which LM tolerates.

scipy's `cost` is 0.5 sum r^2; ident's objective with the L2 loss is the chi-square sum r^2
(SPEC.md), so the tables show chi2 = 2 cost to compare like with like. Prints the chi2 reached
and the work per start, the total wall time, and the ratio to ident's fit time (read from the
JSON; run both on the same machine, one after the other).

Run from the project root:  python3 benches/scipy_fit.py [--starts N]
(--starts N runs only the first N starts and scales the total time by 20/N, saying so.)
"""

import argparse
import json
import statistics
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp
from scipy.optimize import least_squares

STARTS_JSON = "target/bench/ex4_fit_starts.json"
DATA = "datasets/ex4_profile.csv"
L, J1, J2, B, K = 2e-3, 0.5, 0.3, 0.1, 0.5
V0, OMEGA, BETA = 2.0, 5.0, 0.2


def rhs(t, x, km, r):
    i, theta1, omega1, theta2, omega2 = x
    shaft = K * (theta2 - theta1) + B * (omega2 - omega1)
    v = V0 * np.cos(OMEGA * t) * np.exp(-BETA * t)
    return [(v - r * i - km * omega1) / L, omega1, (km * i + shaft) / J1, omega2, -shaft / J2]


class Residuals:
    """(omega2(t_k; Km, R) - data_k) / sigma, counting the integrations."""

    def __init__(self, t, data, sigma):
        self.t, self.data, self.sigma = t, data, sigma
        self.integrations = 0
        self.failures = 0

    def __call__(self, theta):
        km, r = theta
        self.integrations += 1
        sol = solve_ivp(rhs, (self.t[0], self.t[-1]), np.zeros(5), method="LSODA", rtol=1e-8, atol=1e-10,
                        t_eval=self.t, args=(km, r))
        if not sol.success or sol.y.shape[1] != len(self.t):
            # least_squares needs finite residuals; a failed integration is reported, not hidden.
            self.failures += 1
            return np.full(len(self.t), 1e6)
        return (sol.y[4] - self.data) / self.sigma


def fit_all(starts, lower, upper, t, data, sigma, diff_step):
    rows = []
    clock = time.perf_counter()
    for index, x0 in enumerate(starts):
        fun = Residuals(t, data, sigma)
        start_clock = time.perf_counter()
        res = least_squares(fun, x0, method="trf", bounds=(lower, upper), diff_step=diff_step)
        rows.append({
            "index": index,
            "start": list(x0),
            "x": list(res.x),
            "chi2": 2.0 * float(res.cost),
            "nfev": int(res.nfev),
            "njev": int(res.njev),
            "integrations": fun.integrations,
            "failures": fun.failures,
            "status": int(res.status),
            "wall_s": time.perf_counter() - start_clock,
        })
    return rows, time.perf_counter() - clock


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--starts", type=int, default=None, help="run only the first N starts")
    args = parser.parse_args()

    with open(STARTS_JSON) as f:
        spec = json.load(f)
    if spec.get("units") != "natural" or spec.get("parameters") != ["Km", "R"]:
        sys.exit(f"{STARTS_JSON}: expected natural-unit starts of Km, R, got {spec.get('parameters')}")
    all_starts = spec["starts"]
    starts = all_starts[: args.starts] if args.starts else all_starts
    scale = len(all_starts) / len(starts)
    lower, upper = spec["lower"], spec["upper"]
    sigma = spec["sigma"][0]
    table = np.loadtxt(DATA, delimiter=",", skiprows=1)
    t, data = table[:, 0], table[:, 1]

    ident = spec["ident"]
    best_ident = ident["best_objective"]
    at_ident = float(np.sum(Residuals(t, data, sigma)(ident["best_p"]) ** 2))
    print(f"## scipy {scipy.__version__} least_squares(trf) + solve_ivp(LSODA) on ex4, "
          f"{len(starts)} of {len(all_starts)} starts\n")
    print(f"ident's best: chi2 = {best_ident:.6f} at Km = {ident['best_p'][0]:.6f}, R = {ident['best_p'][1]:.6f}; "
          f"the same point through this script's residuals (LSODA): chi2 = {at_ident:.6f}\n")

    summary = []
    for label, diff_step in [("default diff_step", None), ("diff_step = 1e-5", 1e-5)]:
        rows, wall = fit_all(starts, lower, upper, t, data, sigma, diff_step)
        print(f"### {label}\n")
        print("| start | Km0 | R0 | Km | R | chi2 = 2 cost | nfev | njev | integrations | status | wall (s) |")
        print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        for r in rows:
            print(f"| {r['index']} | {r['start'][0]:.4f} | {r['start'][1]:.3f} | {r['x'][0]:.6f} | {r['x'][1]:.4f} | "
                  f"{r['chi2']:.6f} | {r['nfev']} | {r['njev']} | {r['integrations']} | {r['status']} | {r['wall_s']:.2f} |")
        # Reaching the optimum: within 1e-6 relative of ident's best point evaluated by these
        # same residuals, the tolerance ident's own multistart counts as the same minimum
        # (estimate::BEST_TOLERANCE); the two integrators' values there differ by ~1e-8 relative.
        hits = sum(1 for r in rows if r["chi2"] <= at_ident * (1 + 1e-6))
        near = sum(1 for r in rows if r["chi2"] <= at_ident * (1 + 1e-3))
        best = min(r["chi2"] for r in rows)
        total = wall * scale
        integrations = sum(r["integrations"] for r in rows)
        print(f"\nwall {wall:.2f} s for {len(rows)} starts" + (f" (scaled to {len(all_starts)}: {total:.1f} s)" if scale != 1 else "")
              + f"; {integrations} integrations; best chi2 {best:.6f}; "
              f"{hits} of {len(rows)} within 1e-6 (rel.) of ident's best, {near} within 1e-3; "
              f"median chi2 {statistics.median(r['chi2'] for r in rows):.6g}\n")
        summary.append((label, total, best, hits, near, len(rows)))

    print("### Ratio to ident\n")
    print(f"ident: median {ident['median_wall_s']:.3f} s for {len(all_starts)} starts on {ident['threads']} rayon thread(s)\n")
    print("| scipy run | scipy wall for 20 starts (s) | best chi2 | starts at ident's optimum | scipy / ident |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for label, total, best, hits, near, n in summary:
        print(f"| {label} | {total:.1f} | {best:.6f} | {hits} of {n} | {total / ident['median_wall_s']:.0f} |")


if __name__ == "__main__":
    main()
