"""The shipped ex4 fit against CasADi: ident's 20-start fit on one thread beside CVODES (CasADi
3.8) with exact forward sensitivities driving scipy's trust-region least squares from the same
20 starts, both sides measured in one run.

ident: `RAYON_NUM_THREADS=1 target/release/ident fit problems/ex4.toml --quiet --out DIR` as
shipped (20 starts, seed 1, LM on forward sensitivities through esdirk5, the warm-up phase), the
whole process timed: wall time by time.perf_counter and CPU time by getrusage of the finished
child (user + system), best objective and estimates from DIR/fit.json.

CasADi: the dc_motor_drive right-hand side in SX symbols (MODELS.md section 4, as in
work_precision.py), `integrator('F', 'cvodes', ...)` over the 301 sample times of
datasets/ex4_profile.csv at ex4's tolerances (rtol 1e-8, atol 1e-10), the residuals
r(Km, R) = (omega2 - data) / 2e-4 as an MX Function and their Jacobian by CasADi's forward mode
(`ad_weight = 0`: CVODES integrates the forward sensitivity system, two directions), built once
(construction timed apart). scipy.optimize.least_squares(method='trf', jac=exact,
bounds = ex4's bounds) from each of the 20 starts `cargo bench --bench fit` writes to
target/bench/ex4_fit_starts.json (the ident design's starts in natural units); the same
parametrisation as scipy_fit.py (natural units; ident works on log scale, as the problem file
says). Default tolerances of least_squares (ftol = xtol = gtol = 1e-8). One thread (CasADi's
integrator is serial; numpy's BLAS is not involved at this size). Timed: the 20 fits, wall and
process CPU time.

The two sides alternate, --rounds times (default 3), and the medians are compared. "Same
optimum": the best chi2 of both within 1e-6 relative of each other, and how many starts of each
reach it (within 1e-6 relative), as scipy_fit.py counts.

Run from the repository root, after `cargo build --release` and `cargo bench --bench fit`:

    python3 benches/casadi_fit.py [--rounds 3] [--ident target/release/ident]
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
STARTS_JSON = ROOT / "target/bench/ex4_fit_starts.json"
DATA = ROOT / "datasets/ex4_profile.csv"
PROBLEM = ROOT / "problems/ex4.toml"
RTOL, ATOL, SIGMA = 1e-8, 1e-10, 2e-4
SAME = 1e-6  # relative difference in chi2 counted as the same minimum


def casadi_residuals(t, data):
    import casadi as ca

    sys.path.insert(0, str(ROOT / "benches"))
    from work_precision import dc_motor_model

    m = dc_motor_model(ca)
    dae = {"x": m["x"], "p": m["p"], "t": m["t"], "ode": m["rhs"]}
    if t[0] != 0.0:
        raise ValueError("the data must start at t = 0")
    clock = time.perf_counter()
    F = ca.integrator("F", "cvodes", dae, 0.0, list(t[1:]), {"abstol": ATOL, "reltol": RTOL})
    p = ca.MX.sym("p", 2)
    xf = F(x0=ca.DM(m["x0"]), p=p)["xf"]
    omega2 = ca.horzcat(ca.DM(m["x0"][4]), xf[4, :]).T
    r = (omega2 - ca.DM(data)) / SIGMA
    R = ca.Function("r", [p], [r], {"ad_weight": 0, "ad_weight_sp": 0})
    J = R.jacobian()
    build_s = time.perf_counter() - clock
    counts = {"residuals": 0, "jacobians": 0}

    def fun(theta):
        counts["residuals"] += 1
        return np.array(R(theta)).ravel()

    def jac(theta):
        counts["jacobians"] += 1
        return np.array(J(theta, 0))

    return fun, jac, counts, build_s


def casadi_side(starts, lower, upper, fun, jac, counts):
    from scipy.optimize import least_squares

    rows = []
    wall, cpu = time.perf_counter(), time.process_time()
    for x0 in starts:
        before = dict(counts)
        res = least_squares(fun, x0, jac=jac, method="trf", bounds=(lower, upper))
        rows.append({"x": list(res.x), "chi2": 2.0 * float(res.cost), "status": int(res.status),
                     "residuals": counts["residuals"] - before["residuals"],
                     "jacobians": counts["jacobians"] - before["jacobians"]})
    return {"wall_s": time.perf_counter() - wall, "cpu_s": time.process_time() - cpu, "starts": rows}


def ident_side(ident):
    with tempfile.TemporaryDirectory(prefix="ex4-fit-") as out:
        env = dict(os.environ, RAYON_NUM_THREADS="1")
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        clock = time.perf_counter()
        proc = subprocess.run([str(ident), "fit", str(PROBLEM), "--quiet", "--out", out], env=env,
                              capture_output=True, text=True)
        wall = time.perf_counter() - clock
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        if proc.returncode != 0:
            sys.exit(f"ident fit failed ({proc.returncode}): {proc.stderr.strip()}")
        fit = json.loads((Path(out) / "fit.json").read_text())
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall_s": wall, "cpu_s": cpu, "fit": fit}


def ident_summary(fit):
    """The best objective, the estimates and each start's final objective, from fit.json."""
    estimates = ", ".join(f"{p['name']} = {p['estimate']:.9f}" for p in fit["parameters"])
    return fit["objective"]["value"], estimates, fit["multistart"]["final_values"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--ident", default=str(ROOT / "target/release/ident"))
    args = parser.parse_args()
    import casadi as ca
    import scipy

    spec = json.loads(STARTS_JSON.read_text())
    if spec.get("units") != "natural" or spec.get("parameters") != ["Km", "R"]:
        sys.exit(f"{STARTS_JSON}: expected natural-unit starts of Km, R, got {spec.get('parameters')}")
    starts, lower, upper = spec["starts"], spec["lower"], spec["upper"]
    table = np.loadtxt(DATA, delimiter=",", skiprows=1)
    t, data = table[:, 0], table[:, 1]
    fun, jac, counts, build_s = casadi_residuals(t, data)

    print(f"## ex4, {len(starts)} starts, one thread: ident against CasADi {ca.__version__} cvodes + "
          f"scipy {scipy.__version__} least_squares(trf)\n")
    print(f"load average before: {os.getloadavg()}; CasADi functions built in {build_s:.3f} s (not counted)\n")
    ident_runs, casadi_runs = [], []
    for k in range(args.rounds):
        ident_runs.append(ident_side(args.ident))
        casadi_runs.append(casadi_side(starts, lower, upper, fun, jac, counts))
        print(f"round {k + 1}: ident wall {ident_runs[-1]['wall_s']:.3f} s (CPU {ident_runs[-1]['cpu_s']:.3f} s), "
              f"CasADi+scipy wall {casadi_runs[-1]['wall_s']:.3f} s (CPU {casadi_runs[-1]['cpu_s']:.3f} s); "
              f"load average {os.getloadavg()[0]:.2f}", flush=True)

    best_ident, estimates, ident_values = ident_summary(ident_runs[0]["fit"])
    rows = casadi_runs[0]["starts"]
    best_casadi = min(r["chi2"] for r in rows)
    best = min(best_ident, best_casadi)
    hits_casadi = sum(1 for r in rows if r["chi2"] <= best * (1 + SAME))
    hits_ident = sum(1 for v in ident_values if v <= best * (1 + SAME))
    at = min(rows, key=lambda r: r["chi2"])["x"]
    print("\n| start | Km0 | R0 | Km | R | chi2 | residuals | Jacobians | status |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for i, (x0, r) in enumerate(zip(starts, rows)):
        print(f"| {i} | {x0[0]:.4f} | {x0[1]:.3f} | {r['x'][0]:.6f} | {r['x'][1]:.4f} | {r['chi2']:.6f} | "
              f"{r['residuals']} | {r['jacobians']} | {r['status']} |")
    med = lambda runs, key: statistics.median(r[key] for r in runs)
    each = lambda runs: ", ".join(f"{r['wall_s']:.3f}" for r in runs)
    iw, ic, cw, cc = med(ident_runs, "wall_s"), med(ident_runs, "cpu_s"), med(casadi_runs, "wall_s"), med(casadi_runs, "cpu_s")
    print("\n| side | wall, median (s) | CPU, median (s) | wall of each round (s) | best chi2 | at | starts at the best |")
    print("| --- | ---: | ---: | --- | ---: | --- | ---: |")
    print(f"| ident fit, 1 thread | {iw:.3f} | {ic:.3f} | {each(ident_runs)} | "
          f"{best_ident:.9f} | {estimates} | {hits_ident} of {len(starts)} |")
    print(f"| CasADi cvodes + least_squares(trf) | {cw:.3f} | {cc:.3f} | {each(casadi_runs)} | "
          f"{best_casadi:.9f} | Km = {at[0]:.9f}, R = {at[1]:.9f} | {hits_casadi} of {len(starts)} |")
    fit = ident_runs[0]["fit"]["parameters"]
    theta = [p["estimate"] for p in fit]
    at_ident = float(np.sum(fun(theta) ** 2))
    apart = ", ".join(f"{p['name']} {abs(a - p['estimate']) / p['std_error']:.1e}" for p, a in zip(fit, at))
    print(f"\nident's estimate through CVODES's residuals: chi2 {at_ident:.9f} (CVODES's integration error "
          f"at rtol {RTOL:g} moves chi2 by {abs(at_ident - best_ident) / best_ident:.1e} relative); the two "
          f"estimates apart by (standard errors of ident's fit): {apart}")
    print(f"\nCasADi / ident: {cw / iw:.1f} (wall), {cc / ic:.1f} (CPU); best chi2 relative difference "
          f"{abs(best_ident - best_casadi) / best:.1e}; CasADi's work for the 20 starts: "
          f"{sum(r['residuals'] for r in rows)} residual and {sum(r['jacobians'] for r in rows)} Jacobian evaluations; "
          f"load average after {os.getloadavg()}")


if __name__ == "__main__":
    main()
