"""Work-precision diagrams: the error of the observables at the sample times against the work
that bought it, for ident's integrators, CVODES (through CasADi 3.8, or AMICI 1.0.1 for the PEtab
problems) and scipy's Radau, BDF and LSODA, in one run.

Problems (each at its problem file's initial values, the point a fit starts from):
- nozzle20, nozzle200: benches/nozzle200.toml (the built-in nozzle, per-layer conductivities,
  R3 and k4 estimated) at 10 and 100 nodes per layer: T2 and T4 at the 601 samples of
  datasets/ex3_firing.csv; breakpoint at t1 = 1 s (end of the inner wall's ramp).
- ex4: problems/ex4.toml (dc_motor_drive, Km and R): omega2 at 301 samples over 30 s.
- ex5: problems/ex5.toml (hydraulic_loop, h and kf): Tf and P2 at 251 samples over 25 s;
  breakpoint at dt_open = 2 s (the distributor stops opening).
- boehm, brannmark: problems/petab-boehm.toml and problems/petab-brannmark.toml (PEtab benchmark
  collection; Brannmark pre-equilibrates). CVODES is AMICI's (its own venv, see --amici-python);
  scipy does not run them (their right-hand sides live in SBML).

For the first four, the right-hand sides are written once in CasADi symbols (MODELS.md sections
3-5, transcribed here; the nozzle's chain as in gradient_scaling.py with R3 and k4 symbolic) and
serve CVODES (`integrator(..., 'cvodes', ...)`, exact Jacobian from CasADi's AD, split at the
breakpoints) and scipy (`solve_ivp` on CasADi-compiled f and exact Jacobian, split the same way).

Tolerances: rtol = 1e-4, 1e-5, ..., 1e-10, and atol = rtol * (the problem file's atol / rtol),
i.e. the absolute floor keeps the ratio the shipped problem chose for its states' magnitudes
(nozzle 1 K per unit rtol; ex4, ex5, Boehm, Brannmark 1e-2), the same scalar on every solver.

Error measure: the maximum over observables o, samples k (and, with sensitivities, estimated
parameters j) of |y_ok - ref_ok| / max_k |ref_ok| (for sensitivities: of dy_ok/dp_j against the
reference's, scaled by max_k |dref_ok/dp_j|; pairs whose reference is identically zero, such as
a PEtab noise parameter, are left out). Reference: ident's esdirk5 at rtol 1e-12 (atol scaled
the same way), cross-checked by CVODES at rtol 1e-12 (CasADi, AMICI for PEtab); their
difference, in the same measure, is printed and drawn as the floor below which an error figure
says nothing.

Work: wall time and CPU time of the solve alone (ident: `ident simulate --work --repeat N`,
timed inside the program, median of N; CasADi/AMICI/scipy: the call, median of up to REPEAT
calls in about BUDGET_S; CPU time by time.process_time, which counts all of the process's
threads), and "f evaluations": RHS + JVP evaluations for ident (a JVP f_x v + f_p w also
yields f), CVODES's f calls (its sensitivity right-hand sides are counted separately by
CasADi and summed here), scipy's nfev; each Jacobian evaluation counts as well, and the tables
list Jacobians and LU factorisations apart.

Run from the repository root (after `cargo build --release`):

    python3 benches/work_precision.py [--problems nozzle20,ex4,...]
        [--ident target/release/ident] [--amici-python $AMICI_VENV/bin/python]
        [--out benches/work_precision] [--json target/bench/work_precision.json]
        [--rtols 1e-4,1e-6,...] [--replot]

The run prints every point as it goes, then the tables (also written beside the JSON as
work_precision.md); --replot redraws the SVGs from an earlier run's JSON.

Needs numpy, scipy, matplotlib and casadi 3.8 (`pip install numpy scipy matplotlib
"casadi==3.8.*"`); the PEtab rows need AMICI 1.0.1 and petab in --amici-python's environment
(models compiled once into target/bench/amici/).
"""

import argparse
import json
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benches"))

RTOLS = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10]
REFERENCE_RTOL = 1e-12
REPEAT = 5
BUDGET_S = 3.0  # timing budget per point (Python side); a point above it is run once
GIVE_UP_S = 20.0  # a solver whose call takes longer skips its tighter tolerances
ERROR_LEVELS = [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8]


# --------------------------------------------------------------------------------------------
# Models in CasADi symbols


def nozzle_model(ca, nodes):
    """MODELS.md section 3, per-layer conductivities, outer wall fixed; p = (R3, k4)."""
    import gradient_scaling as gs

    n = nodes
    x = ca.SX.sym("x", 2 * n)
    p = ca.SX.sym("p", 2)
    t = ca.SX.sym("t")
    r3, k4 = p[0], p[1]
    k2 = 57.0
    r2 = (gs.L2 / (2 * n)) / (k2 * gs.AREA)
    r4 = (gs.L4 / (2 * n)) / (k4 * gs.AREA)
    inner = gs.T_START + (gs.T_FIRE - gs.T_START) * ca.fmin(t / gs.T1, 1.0)
    resistance = (
        [gs.L1 / (gs.K1 * gs.AREA) + r2]
        + [2 * r2] * (n - 1)
        + [r2 + r3 + r4]
        + [2 * r4] * (n - 1)
        + [r4 + gs.L5 / (gs.K5 * gs.AREA)]
    )
    c2 = gs.RHO2 * gs.C2 * gs.AREA * gs.L2 / n
    c4 = gs.RHO4 * gs.C4 * gs.AREA * gs.L4 / n
    hotter = [inner] + [x[i] for i in range(2 * n)]
    colder = [x[i] for i in range(2 * n)] + [gs.T_OUT]
    flow = [(hotter[i] - colder[i]) / resistance[i] for i in range(2 * n + 1)]
    rhs = ca.vertcat(*[(flow[i] - flow[i + 1]) / (c2 if i < n else c4) for i in range(2 * n)])
    out = ca.vertcat(ca.sum1(x[:n]) / n, ca.sum1(x[n:]) / n)
    return {"x": x, "p": p, "t": t, "rhs": rhs, "out": out, "x0": np.full(2 * n, gs.T_START),
            "breaks": [gs.T1]}


def dc_motor_model(ca):
    """MODELS.md section 4; p = (Km, R)."""
    L, J1, J2, B, K, V0, OMEGA, BETA = 2e-3, 0.5, 0.3, 0.1, 0.5, 2.0, 5.0, 0.2
    x = ca.SX.sym("x", 5)
    p = ca.SX.sym("p", 2)
    t = ca.SX.sym("t")
    km, r = p[0], p[1]
    i, theta1, omega1, theta2, omega2 = (x[k] for k in range(5))
    v = V0 * ca.cos(OMEGA * t) * ca.exp(-BETA * t)
    shaft = K * (theta2 - theta1) + B * (omega2 - omega1)
    rhs = ca.vertcat((v - r * i - km * omega1) / L, omega1, (km * i + shaft) / J1, omega2, -shaft / J2)
    return {"x": x, "p": p, "t": t, "rhs": rhs, "out": ca.vertcat(omega2), "x0": np.zeros(5), "breaks": []}


def hydraulic_model(ca):
    """MODELS.md section 5, cooler on; p = (h, kf), the other parameters at their defaults."""
    x = ca.SX.sym("x", 5)
    p = ca.SX.sym("p", 2)
    t = ca.SX.sym("t")
    h, kf = p[0], p[1]
    kl, kd, kcv, kp, rk, f0, kappa, qc = 0.025, 15.0, 2.0, 2.5, 1.0, 5.0, 1000.0, 100.0
    rho, cw, D, PT = 1000.0, 4186.0, 0.02, 1e5
    lines = {"T1": (0.5, 0.032), "34": (1.5, 0.032), "56": (2.7, 0.040), "78": (2.5, 0.028), "9T": (1.0, 0.032)}
    Np, Dp, dp, Pnom, n_rpm = 9, 0.007, 0.015, 506625.0, 4000.0
    Dk, lc, theta_max, mk, dk = 0.01, 0.1, math.radians(20.0), 2.0, 0.001
    d0, dt_open = 0.01, 2.0
    Le, Ae, k1, l1, k2, rho2, c2, l2, k3, l3 = 0.5, 0.1, 395.0, 0.01, 310.0, 8620.0, 100.0, 0.025, 125.0, 0.01
    T0, kT, w = 350.0, 20.0, 5.0
    A, Ap, Ak, Akp = (math.pi * d * d / 4 for d in (D, Dp, Dk, dk))
    n = n_rpm / 60.0
    c_max = lc * math.tan(theta_max)
    Ksp = (Pnom * Ak - f0) / c_max
    r_ = d0 / 2
    req1 = l1 / (k1 * Ae) + l2 / (2 * k2 * Ae)
    req2 = 1 / (h * Ae) + l3 / (k3 * Ae) + l2 / (2 * k2 * Ae)
    C2 = rho2 * Ae * l2 * c2
    Cf = rho * cw * (A * Le)
    t2, tf, xk, vk = x[0], x[1], x[2], x[3]
    # acos's derivative is infinite at 1: AD multiplies it by the zero seed of t and gets NaN, so
    # the argument stops one ulp short of 1 (the area then differs from pi r^2 by about 1e-23 m^2).
    a = 2 * ca.acos(ca.fmin(t / dt_open, 1.0 - 2.0**-52))
    ad = math.pi * r_ * r_ - (r_ * r_ / 2) * (a - ca.sin(a))

    def loss(kk, q, area):
        return 0.5 * kk * rho * q * ca.fabs(q) / area**2

    def line(key, q):
        length, f = lines[key]
        return loss(f * length / D, q, A)

    s = (dp / lc) * (c_max - xk)
    q1 = n * Np * Ap * s
    q7 = (1 - kl) * q1
    qh = (t2 - tf) / req2
    p9 = PT + line("9T", q7)
    p8 = p9 / ca.exp(qh / kappa)
    p7 = p8 + line("78", q7)
    p6 = p7 + loss(kf, q1, A)
    p5 = p6 + line("56", q1)
    p4 = p5 + loss(kd, q1, ad)
    p3 = p4 + line("34", q1)
    p2 = p3 + loss(kcv, q1, A)
    u = vk * Ak / Akp
    pk = p2 - 0.5 * kp * rho * u * ca.fabs(u)
    t_ext = T0 + kT * ca.cos(w * t)
    rhs = ca.vertcat(
        ((t_ext - t2) / req1 - qh) / C2,
        (qh - qc) / Cf,
        vk,
        (pk * Ak - f0 - Ksp * xk - rk * vk) / mk,
        -(q1 - q7),
    )
    return {"x": x, "p": p, "t": t, "rhs": rhs, "out": ca.vertcat(tf, p2),
            "x0": np.array([320.0, 293.15, 0.0, 0.0, 0.01]), "breaks": [dt_open]}


# --------------------------------------------------------------------------------------------
# The problems


def read_times(csv):
    return np.loadtxt(ROOT / csv, delimiter=",", skiprows=1, ndmin=2)[:, 0]


def nozzle_toml(nodes):
    text = (ROOT / "benches/nozzle200.toml").read_text()
    return text.replace("nodes = 100", f"nodes = {nodes}"), ROOT / "benches"


CASES = {
    "nozzle20": {"title": "nozzle, 20 states (10 nodes per layer)", "toml": lambda: nozzle_toml(10),
                 "model": lambda ca: nozzle_model(ca, 10), "p": [2e-3, 5.0], "times": "datasets/ex3_firing.csv",
                 "atol_ratio": 1.0, "dopri5": True},
    "nozzle200": {"title": "nozzle, 200 states (100 nodes per layer)", "toml": lambda: nozzle_toml(100),
                  "model": lambda ca: nozzle_model(ca, 100), "p": [2e-3, 5.0], "times": "datasets/ex3_firing.csv",
                  "atol_ratio": 1.0, "dopri5": True},
    "ex4": {"title": "ex4, DC drive (5 states, stiff)", "toml": lambda: ((ROOT / "problems/ex4.toml").read_text(), ROOT / "problems"),
            "model": dc_motor_model, "p": [20.0, 200.0], "times": "datasets/ex4_profile.csv",
            "atol_ratio": 1e-2, "dopri5": False},
    "ex5": {"title": "ex5, hydraulic loop (5 states)", "toml": lambda: ((ROOT / "problems/ex5.toml").read_text(), ROOT / "problems"),
            "model": hydraulic_model, "p": [10.0, 20.0], "times": "datasets/ex5_warmup.csv",
            "atol_ratio": 1e-2, "dopri5": True},
    "boehm": {"title": "Boehm_JProteomeRes2014 (PEtab, 8 states)",
              "toml": lambda: ((ROOT / "problems/petab-boehm.toml").read_text(), ROOT / "problems"),
              "petab": "Boehm_JProteomeRes2014", "atol_ratio": 1e-2, "dopri5": False},
    "brannmark": {"title": "Brannmark_JBC2010 (PEtab, pre-equilibrated)",
                  "toml": lambda: ((ROOT / "problems/petab-brannmark.toml").read_text(), ROOT / "problems"),
                  "petab": "Brannmark_JBC2010", "atol_ratio": 1e-2, "dopri5": False},
}


def with_solver(text, folder, integrator, rtol, atol):
    """The problem file's text with its [solver] table replaced and its paths made absolute."""
    text = re.sub(r"(?ms)^\[solver\]\n.*?(?=^\[|\Z)", "", text)
    text = re.sub(r'(?m)^(\s*(?:data|problem)\s*=\s*")([^"]+)"',
                  lambda m: f'{m.group(1)}{(folder / m.group(2)).resolve()}"', text)
    text = re.sub(r"(?ms)^\[report\]\n.*?(?=^\[|\Z)", "", text)
    return text.rstrip() + f'\n\n[solver]\nintegrator = "{integrator}"\nrtol = {rtol:g}\natol = {atol:g}\n'


# --------------------------------------------------------------------------------------------
# ident


def ident_run(ident, case, integrator, rtol, atol, sens, scratch, repeat=REPEAT):
    text, folder = case["toml"]()
    path = Path(scratch) / f"{case['key']}-{integrator}-{rtol:g}.toml"
    path.write_text(with_solver(text, folder, integrator, rtol, atol))
    args = [str(ident), "simulate", str(path), "--work", "--repeat", str(repeat)] + (["--sensitivities"] if sens else [])
    proc = subprocess.run(args, capture_output=True, text=True)
    if proc.returncode != 0:
        return {"failed": proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else f"exit {proc.returncode}"}
    report = json.loads(proc.stdout)
    y, s, times = [], [], []
    for exp in report["experiments"]:
        for obs in exp["observables"]:
            y.append(np.array(obs["values"], float))
            if sens:
                s.append(np.array(obs["sensitivities"], float))
        times.append(exp["times"])
    st = report["stats"]
    return {
        "y": y, "s": s, "times": times, "method": "/".join(sorted({e["method"] for e in report["experiments"]})),
        "wall_s": report["wall_s"], "cpu_s": report["cpu_s"], "parameters": report["parameters"],
        "steps": st["steps"], "rejected": st["rejected_steps"], "f": st["rhs_evals"] + st["jvp_evals"],
        "jac": st["jac_evals"], "lu": st["factorizations"], "newton": st["newton_iterations"],
        "rhs": st["rhs_evals"], "jvp": st["jvp_evals"],
        "observables": [o["name"] for e in report["experiments"] for o in e["observables"]],
        "experiments": [(e["name"], len(e["observables"])) for e in report["experiments"]],
    }


# --------------------------------------------------------------------------------------------
# Python-side timing


def timed(call, repeat=REPEAT, budget=BUDGET_S):
    walls, cpus, result = [], [], None
    while len(walls) < repeat:
        w, c = time.perf_counter(), time.process_time()
        result = call()
        walls.append(time.perf_counter() - w)
        cpus.append(time.process_time() - c)
        if sum(walls) > budget:
            break
    return statistics.median(walls), statistics.median(cpus), result


# --------------------------------------------------------------------------------------------
# CVODES through CasADi


def pieces(times, breaks):
    """[(start, end, sample indices in (start, end]])]: the sample grid cut at the breakpoints."""
    edges = [times[0]] + [b for b in breaks if times[0] < b < times[-1]] + [times[-1]]
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        idx = [k for k, t in enumerate(times) if a < t <= b]
        out.append((a, b, idx))
    return out


class CasadiCase:
    def __init__(self, ca, model, times, p_values):
        self.ca, self.m, self.times, self.p_values = ca, model, np.asarray(times, float), np.asarray(p_values, float)
        m = model
        self.h = ca.Function("h", [m["t"], m["x"], m["p"]], [m["out"]])
        self.n_out = int(m["out"].shape[0])
        self.n_x = int(m["x"].shape[0])
        self.n_p = int(m["p"].shape[0])

    def functions(self, rtol, atol, sens, print_stats=False):
        ca, m = self.ca, self.m
        dae = {"x": m["x"], "p": m["p"], "t": m["t"], "ode": m["rhs"]}
        opts = {"abstol": atol, "reltol": rtol, "print_stats": print_stats, "max_num_steps": 10**7}
        p = ca.MX.sym("p", self.n_p)
        x = ca.DM(m["x0"])
        if self.times[0] != 0.0:
            raise ValueError("the samples must start at t0 = 0")
        columns = [x] + [None] * (len(self.times) - 1)
        for j, (a, b, idx) in enumerate(pieces(self.times, m["breaks"])):
            grid = [self.times[k] for k in idx]
            if not grid or grid[-1] != b:
                grid.append(b)
            F = ca.integrator(f"F{j}", "cvodes", dae, float(a), grid, opts)
            xf = F(x0=x, p=p)["xf"]
            for c, k in enumerate(idx):
                columns[k] = xf[:, c]
            x = xf[:, len(grid) - 1]
        states = ca.horzcat(*columns)
        hm = self.h.map(len(self.times))
        y = hm(ca.DM(self.times).T, states, ca.repmat(p, 1, len(self.times)))  # n_out x n_t
        Y = ca.Function("Y", [p], [y], {"ad_weight": 0, "ad_weight_sp": 0})
        if not sens:
            return lambda: (np.array(Y(self.p_values)), None)
        J = Y.jacobian()

        def both():
            yv = np.array(Y(self.p_values))
            jv = np.array(J(self.p_values, yv))  # (n_out*n_t) x n_p, column-major vec of y
            s = jv.reshape(len(self.times), self.n_out, self.n_p)  # [k, o, j]
            return yv, np.transpose(s, (1, 2, 0))  # [o, j, k]

        return both

    def run(self, rtol, atol, sens):
        call = self.functions(rtol, atol, sens)
        wall, cpu, (y, s) = timed(call)
        c = cvodes_counters(self.functions(rtol, atol, sens, print_stats=True))
        # CasADi's print_stats has no Jacobian count: CVODES evaluates it at most once per
        # linear setup (the LU column).
        return {"y": list(y), "s": list(s) if s is not None else [], "wall_s": wall, "cpu_s": cpu, "jac": None, **c}


def cvodes_counters(call):
    """CVODES's counters summed over the integrations of one call (every piece, and with
    sensitivities CasADi's forward-sensitivity integrations), from the blocks its integrators
    print with `print_stats` (as gradient_scaling.py reads them)."""
    import contextlib
    import io

    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        call()
    blocks = printed.getvalue().split("FORWARD INTEGRATION:")[1:]
    counters = {"integrations": len(blocks)}
    for key, label in (("steps", "Number of steps taken by SUNDIALS"), ("f", "Number of calls to the user's f function"),
                       ("lu", "Number of calls made to the linear solver setup function"),
                       ("rejected", "Number of error test failures"), ("newton", "Number of nonlinear iterations performed")):
        counters[key] = sum(int(re.search(re.escape(label) + r":\s*(\d+)", b).group(1)) for b in blocks)
    return counters


# --------------------------------------------------------------------------------------------
# scipy


class ScipyCase(CasadiCase):
    def prepare(self, sens):
        ca, m = self.ca, self.m
        p = ca.DM(self.p_values)
        if not sens:
            f = ca.Function("f", [m["t"], m["x"], m["p"]], [m["rhs"]])
            jx = ca.Function("J", [m["t"], m["x"], m["p"]], [ca.jacobian(m["rhs"], m["x"])])
            self.fun = lambda t, z: np.asarray(f(t, z, p)).ravel()
            self.jac = lambda t, z: np.asarray(jx(t, z, p))
            self.z0 = m["x0"].copy()
            return
        # Forward sensitivities as an augmented system z = (x, S[:, 0], ..., S[:, n_p - 1]).
        S = ca.SX.sym("S", self.n_x, self.n_p)
        fx, fp = ca.jacobian(m["rhs"], m["x"]), ca.jacobian(m["rhs"], m["p"])
        z = ca.vertcat(m["x"], ca.vec(S))
        rhs = ca.vertcat(m["rhs"], ca.vec(ca.mtimes(fx, S) + fp))
        f = ca.Function("f", [m["t"], z, m["p"]], [rhs])
        jz = ca.Function("J", [m["t"], z, m["p"]], [ca.jacobian(rhs, z)])
        hx, hp = ca.jacobian(m["out"], m["x"]), ca.jacobian(m["out"], m["p"])
        self.hs = ca.Function("hs", [m["t"], m["x"], S, m["p"]], [ca.mtimes(hx, S) + hp])
        self.fun = lambda t, zz: np.asarray(f(t, zz, p)).ravel()
        self.jac = lambda t, zz: np.asarray(jz(t, zz, p))
        # The initial states do not depend on the parameters here: S(0) = 0.
        self.z0 = np.r_[m["x0"], np.zeros(self.n_x * self.n_p)]

    def solve(self, method, rtol, atol, sens):
        from scipy.integrate import solve_ivp

        nx, counts = self.n_x, {"nfev": 0, "njev": 0, "nlu": 0}
        z = self.z0.copy()
        cols = [None] * len(self.times)
        cols[0] = z.copy()
        for a, b, idx in pieces(self.times, self.m["breaks"]):
            t_eval = [self.times[k] for k in idx]
            if not t_eval or t_eval[-1] != b:
                t_eval.append(b)
            sol = solve_ivp(self.fun, (a, b), z, method=method, t_eval=t_eval, rtol=rtol, atol=atol, jac=self.jac)
            if sol.status != 0:
                raise RuntimeError(sol.message)
            for key in counts:
                counts[key] += int(getattr(sol, key))
            for c, k in enumerate(idx):
                cols[k] = sol.y[:, c]
            z = sol.y[:, len(t_eval) - 1]
        zz = np.array(cols).T
        p = self.ca.DM(self.p_values)
        y = np.array([np.asarray(self.h(t, zz[:nx, k], p)).ravel() for k, t in enumerate(self.times)]).T
        if not sens:
            return y, None, counts
        s = np.array([np.asarray(self.hs(t, zz[:nx, k], zz[nx:, k].reshape(self.n_p, nx).T, p))
                      for k, t in enumerate(self.times)])  # [k, o, j]
        return y, np.transpose(s, (1, 2, 0)), counts

    def run(self, method, rtol, atol, sens):
        self.prepare(sens)
        wall, cpu, (y, s, counts) = timed(lambda: self.solve(method, rtol, atol, sens))
        return {"y": list(y), "s": list(s) if s is not None else [], "wall_s": wall, "cpu_s": cpu, "steps": None,
                "rejected": None, "f": counts["nfev"], "jac": counts["njev"], "lu": counts["nlu"]}


# --------------------------------------------------------------------------------------------
# AMICI (a worker in AMICI's own environment, driven by the main process)


AMICI_WORKER = r'''
import json, statistics, sys, time
import numpy as np
import petab.v1 as petab
import amici.sim.sundials as sun
from amici.importers.petab.v1 import import_petab_problem
from amici.sim.sundials.petab.v1 import create_edatas, fill_in_parameters
from amici.sim.sundials.petab.v1._parameter_mapping import create_parameter_mapping

req = json.loads(sys.argv[1])
problem = petab.Problem.from_yaml(req["yaml"])
# compile_=None: reuse the module compiled into the build folder by an earlier run.
model = import_petab_problem(problem, output_dir=req["build"], compile_=None)
solver = model.create_solver()
edatas = create_edatas(model, problem)
mapping = create_parameter_mapping(problem, problem.get_simulation_conditions_from_measurement_df(), problem.get_x_ids(), model)
fill_in_parameters(edatas, dict(zip(problem.x_ids, problem.x_nominal)), scaled_parameters=False,
                   parameter_mapping=mapping, amici_model=model)
ids = list(model.get_free_parameter_ids())
# Sensitivities by the natural parameters, as ident's: unscale each condition's parameters.
for e in edatas:
    scales = list(e.pscale)
    values = [sun.unscale_parameter(v, sc) for v, sc in zip(e.free_parameters, scales)]
    e.pscale = sun.parameter_scaling_from_int_vector([int(sun.ParameterScaling_none)] * len(ids))
    e.free_parameters = values
# Each condition maps the model's parameters (the SBML's, and AMICI's placeholders for observable
# and noise parameters such as observableParameter1_X) to PEtab parameters or numbers: a PEtab
# parameter's sensitivity is the sum over the model parameters it is mapped to.
targets = [[m.map_sim_var.get(name) for name in ids] for m in mapping]
out = {"parameter_ids": ids, "observable_ids": list(model.get_observable_ids()), "points": []}
for rtol, atol, sens in req["points"]:
    solver.set_relative_tolerance(rtol)
    solver.set_absolute_tolerance(atol)
    solver.set_max_steps(10**7)
    solver.set_sensitivity_order(sun.SensitivityOrder_first if sens else sun.SensitivityOrder_none)
    solver.set_sensitivity_method(sun.SensitivityMethod_forward if sens else sun.SensitivityMethod_none)
    wanted = [[i for i, t in enumerate(tg) if isinstance(t, str) and t in req["parameters"]] for tg in targets]
    for e, w in zip(edatas, wanted):
        e.plist = w if sens else list(range(len(ids)))
    walls, cpus = [], []
    while len(walls) < req["repeat"]:
        w, c = time.perf_counter(), time.process_time()
        rdatas = sun.run_simulations(model, solver, edatas)
        walls.append(time.perf_counter() - w)
        cpus.append(time.process_time() - c)
        if sum(walls) > req["budget"]:
            break
    point = {"wall_s": statistics.median(walls), "cpu_s": statistics.median(cpus), "conditions": [],
             "status": [int(r.status) for r in rdatas]}
    for key in ("steps", "f", "rejected"):
        point[key] = 0
    point["jac"] = point["lu"] = None  # AMICI's ReturnData does not count them
    for e, r, w, tg in zip(edatas, rdatas, wanted, targets):
        point["conditions"].append({"id": e.id, "t": np.asarray(r.ts).tolist(), "y": np.asarray(r.y).tolist(),
                                    "sy": np.asarray(r.sy).tolist() if sens else None,
                                    "plist": [tg[i] for i in w] if sens else []})
        # The counters are running totals at each output time: the last one is the solve's.
        for key, name in (("steps", "numsteps"), ("f", "num_rhs_evals"), ("rejected", "num_err_test_fails")):
            v = np.asarray(getattr(r, name))
            point[key] += int(v[-1]) if v.size else 0
        pre = np.asarray(r.preeq_numsteps)
        point["steps"] += int(pre[pre > 0].sum()) if pre.size else 0
    out["points"].append(point)
print(json.dumps(out))
'''


# --------------------------------------------------------------------------------------------
# Errors


def observable_error(y, ref):
    worst = 0.0
    for a, b in zip(y, ref):
        a, b = np.asarray(a, float), np.asarray(b, float)
        scale = np.max(np.abs(b))
        if scale > 0 and np.all(np.isfinite(a)):
            worst = max(worst, float(np.max(np.abs(a - b)) / scale))
        elif not np.all(np.isfinite(a)):
            return math.inf
    return worst


def sensitivity_error(s, ref, keep=None):
    """s[o][j][k] against ref[o][j][k]; `keep` the parameter indices to compare."""
    worst = 0.0
    for a, b in zip(s, ref):
        for j, (aj, bj) in enumerate(zip(a, b)):
            if keep is not None and j not in keep:
                continue
            aj, bj = np.asarray(aj, float), np.asarray(bj, float)
            scale = np.max(np.abs(bj))
            if scale > 0:
                worst = max(worst, float(np.max(np.abs(aj - bj)) / scale))
    return worst


def work_needed(points, level, key="wall_s"):
    """Least work at which a curve reaches error <= level: log-log interpolation between the
    cheapest point at or below the level and the cheaper points above it (None if never)."""
    pts = sorted((p[key], p["error"]) for p in points if p.get("error") is not None and p.get(key))
    below = [(w, e) for w, e in pts if e <= level]
    if not below:
        return None
    w1, e1 = min(below)
    above = [(w, e) for w, e in pts if e > level and w < w1]
    if not above or e1 <= 0:
        return w1
    w0, e0 = max(above)
    if e0 <= e1:
        return w1
    f = (math.log(level) - math.log(e0)) / (math.log(e1) - math.log(e0)) if e1 > 0 else 1.0
    return math.exp(math.log(w0) + f * (math.log(w1) - math.log(w0)))


# --------------------------------------------------------------------------------------------
# One problem


def run_case(key, case, args, ca, scratch, log):
    case = dict(case, key=key)
    ratio = case["atol_ratio"]
    result = {"key": key, "title": case["title"], "atol_ratio": ratio, "curves": {}}
    ident_solvers = ["esdirk5", "auto"] + (["dopri5"] if case["dopri5"] else [])
    log(f"== {key}: {case['title']}")
    refs = {}
    for sens in (False, True):
        ref = ident_run(args.ident, case, "esdirk5", REFERENCE_RTOL, REFERENCE_RTOL * ratio, sens, scratch, repeat=1)
        if "failed" in ref:
            raise RuntimeError(f"{key}: reference failed: {ref['failed']}")
        refs[sens] = ref
    times = refs[False]["times"]
    parameters = refs[True]["parameters"]
    result["parameters"] = parameters
    result["observables"] = refs[False]["observables"]
    result["samples"] = sum(len(t) for t in times)

    # The Python side: CasADi/scipy from the symbolic model, or AMICI for PEtab problems.
    python_side = {}
    if "model" in case:
        model = case["model"](ca)
        sample_times = read_times(case["times"])
        if len(times) != 1 or not np.allclose(times[0], sample_times):
            raise RuntimeError(f"{key}: ident's sample times differ from {case['times']}")
        cas = CasadiCase(ca, model, sample_times, case["p"])
        sp = ScipyCase(ca, model, sample_times, case["p"])

        def cvodes(rtol, atol, sens):
            return cas.run(rtol, atol, sens)

        python_side["CVODES"] = cvodes
        for method in ("Radau", "BDF", "LSODA"):
            python_side[f"scipy {method}"] = (lambda m: lambda rtol, atol, sens: sp.run(m, rtol, atol, sens))(method)
    else:
        python_side["CVODES"] = amici_runner(case, args, parameters, refs)

    # Cross-check of the reference.
    check = {}
    for sens in (False, True):
        other = python_side["CVODES"](REFERENCE_RTOL, REFERENCE_RTOL * ratio, sens)
        check["plain" if not sens else "sens"] = {
            "observables": observable_error(other["y"], refs[sens]["y"]),
            "sensitivities": sensitivity_error(other["s"], refs[sens]["s"], other.get("keep")) if sens else None,
        }
    result["reference_check"] = check
    log(f"   reference (ident esdirk5 at rtol {REFERENCE_RTOL:g}) against CVODES at the same: "
        f"observables {check['plain']['observables']:.2e}, with sensitivities {check['sens']['observables']:.2e} / "
        f"sensitivities {check['sens']['sensitivities']:.2e}")

    for sens in (False, True):
        mode = "sens" if sens else "plain"
        ref = refs[sens]
        for name in [f"ident {s}" for s in ident_solvers] + list(python_side):
            points = []
            for rtol in RTOLS:
                atol = rtol * ratio
                try:
                    if name.startswith("ident "):
                        r = ident_run(args.ident, case, name.split()[1], rtol, atol, sens, scratch)
                        if "failed" in r:
                            raise RuntimeError(r["failed"])
                    else:
                        r = python_side[name](rtol, atol, sens)
                except Exception as e:  # a failed point is reported, not fatal
                    log(f"   {mode:5} {name:14} rtol {rtol:.0e}: failed: {str(e).splitlines()[0][:160]}")
                    points.append({"rtol": rtol, "failed": str(e)[:300]})
                    continue
                err = observable_error(r["y"], ref["y"])
                serr = sensitivity_error(r["s"], ref["s"], r.get("keep")) if sens else None
                point = {k: v for k, v in r.items() if k not in ("y", "s", "times", "parameters", "observables", "experiments", "keep")}
                point.update(rtol=rtol, atol=atol, observable_error=err, sensitivity_error=serr,
                             error=max(err, serr) if sens else err)
                points.append(point)
                log(f"   {mode:5} {name:14} rtol {rtol:.0e}: error {point['error']:.2e}"
                    f"{'' if not sens else f' (obs {err:.1e}, sens {serr:.1e})'}  wall {r['wall_s'] * 1e3:9.3f} ms"
                    f"  cpu {r['cpu_s'] * 1e3:9.3f} ms  steps {r.get('steps')}  f {r.get('f')}  jac {r.get('jac')}  lu {r.get('lu')}"
                    f"{'  (' + r['method'] + ')' if r.get('method') and name.endswith('auto') else ''}")
                if r["wall_s"] > GIVE_UP_S:
                    log(f"   {name}: above {GIVE_UP_S} s, tighter tolerances skipped")
                    break
            result["curves"][f"{mode}|{name}"] = points
    return result


def amici_runner(case, args, parameters, refs):
    """CVODES through AMICI at each requested point, in one worker process per call batch."""
    yaml = None
    text, folder = case["toml"]()
    m = re.search(r'problem\s*=\s*"([^"]+)"', text)
    yaml = (folder / m.group(1)).resolve()
    build = ROOT / "target/bench/amici" / case["petab"]
    build.parent.mkdir(parents=True, exist_ok=True)
    observables = refs[False]["observables"]
    experiments = refs[False]["experiments"]
    times = refs[False]["times"]

    def runner(rtol, atol, sens):
        request = {"yaml": str(yaml), "build": str(build), "parameters": parameters, "repeat": REPEAT,
                   "budget": BUDGET_S, "points": [[rtol, atol, sens]]}
        proc = subprocess.run([args.amici_python, "-c", AMICI_WORKER, json.dumps(request)], capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError("AMICI worker: " + (proc.stderr.strip().splitlines() or ["?"])[-1])
        out = json.loads(proc.stdout.strip().splitlines()[-1])
        point = out["points"][0]
        # ident names an experiment by its simulation condition, "PREEQ+COND" when it is
        # pre-equilibrated; AMICI's ExpData ids are "COND" or "COND+PREEQ", in their own order.
        y, s = [], []
        by_id = {c["id"]: c for c in point["conditions"]}
        if len(by_id) != len(experiments):
            raise RuntimeError(f"AMICI has {len(by_id)} conditions, ident {len(experiments)} experiments")
        keep = set()

        def condition(name):
            if name in by_id:
                return by_id[name]
            swapped = "+".join(reversed(name.split("+")))
            if swapped in by_id:
                return by_id[swapped]
            raise RuntimeError(f"no AMICI condition for ident's experiment {name}")

        for (exp_name, n_obs), ts in zip(experiments, times):
            cond = condition(exp_name)
            at = [int(np.argmin(np.abs(np.asarray(cond["t"]) - t))) for t in ts]
            offset = sum(n for _, n in experiments[: experiments.index((exp_name, n_obs))])
            for o in range(n_obs):
                oid = observables[offset + o]
                col = out["observable_ids"].index(oid)
                y.append(np.array([cond["y"][k][col] for k in at]))
                if sens:
                    rows = []
                    for j, pname in enumerate(parameters):
                        qs = [q for q, name in enumerate(cond["plist"]) if name == pname]
                        rows.append([sum(cond["sy"][k][q][col] for q in qs) for k in at])
                        keep.add(j)
                    s.append(np.array(rows))
        point.update(y=y, s=s, keep=keep)
        if any(st != 0 for st in point["status"]):
            raise RuntimeError(f"AMICI status {point['status']}")
        return point

    return runner


# --------------------------------------------------------------------------------------------
# Output


STYLE = {
    "ident esdirk5": ("tab:blue", "o", "-"), "ident auto": ("black", "*", "-"), "ident dopri5": ("tab:cyan", "s", "-"),
    "CVODES": ("tab:red", "D", "-"), "scipy Radau": ("tab:green", "^", "--"), "scipy BDF": ("tab:olive", "v", "--"),
    "scipy LSODA": ("tab:purple", "x", "--"),
}


def plot(result, folder):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
    floor = {m: result["reference_check"][m] for m in ("plain", "sens")}
    for row, mode in enumerate(("plain", "sens")):
        for col, (key, label) in enumerate((("wall_s", "wall time of the solve (s)"), ("cpu_s", "CPU time of the solve (s)"),
                                            ("work", "f evaluations + Jacobians"))):
            ax = axes[row][col]
            for curve, points in result["curves"].items():
                m, name = curve.split("|")
                if m != mode:
                    continue
                good = [p for p in points if "error" in p]
                if key == "work":
                    xs = [p["f"] + (p["jac"] or 0) for p in good]
                else:
                    xs = [p[key] for p in good]
                es = [max(p["error"], 1e-16) for p in good]
                colour, marker, line = STYLE.get(name, ("grey", ".", ":"))
                ax.loglog(xs, es, marker=marker, linestyle=line, color=colour, label=name, markersize=5)
            f = floor[mode]["observables"] if mode == "plain" else max(floor[mode]["observables"], floor[mode]["sensitivities"])
            ax.axhline(max(f, 1e-16), color="grey", linestyle=":", linewidth=1, label="reference cross-check")
            ax.set_xlabel(label)
            ax.set_ylabel("max error / observable scale" + (" (incl. sensitivities)" if mode == "sens" else ""))
            ax.set_title(f"{'plain solve' if mode == 'plain' else 'with forward sensitivities'}", fontsize=10)
            ax.grid(True, which="major", alpha=0.3)
            if row == 0 and col == 0:
                ax.legend(fontsize=8)
    fig.suptitle(f"{result['title']}: rtol 1e-4 ... 1e-10, atol = {result['atol_ratio']:g} rtol", fontsize=11)
    fig.tight_layout()
    folder.mkdir(parents=True, exist_ok=True)
    fig.savefig(folder / f"{result['key']}.svg", metadata={"Date": None})
    plt.close(fig)


def summary(results):
    lines = ["| problem | mode | solver | rtol | error | wall (ms) | CPU (ms) | steps | f evals | Jacobians | LU |",
             "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in results:
        for curve, points in r["curves"].items():
            mode, name = curve.split("|")
            for p in points:
                if "error" not in p:
                    lines.append(f"| {r['key']} | {mode} | {name} | {p['rtol']:.0e} | failed | | | | | | |")
                    continue
                lines.append(
                    f"| {r['key']} | {mode} | {name}{' (' + p['method'] + ')' if name == 'ident auto' else ''} | {p['rtol']:.0e} | {p['error']:.2e} | "
                    f"{p['wall_s'] * 1e3:.3f} | {p['cpu_s'] * 1e3:.3f} | {p.get('steps') if p.get('steps') is not None else ''} | "
                    f"{p['f']} | {p['jac'] if p.get('jac') is not None else ''} | {p['lu'] if p.get('lu') is not None else ''} |")
    return "\n".join(lines)


def comparison(results, key="wall_s"):
    lines = ["| problem | mode | " + " | ".join(f"{e:.0e}" for e in ERROR_LEVELS) + " |",
             "| --- | --- | " + " | ".join("---:" for _ in ERROR_LEVELS) + " |"]
    for r in results:
        for mode in ("plain", "sens"):
            auto = r["curves"].get(f"{mode}|ident auto", [])
            cv = r["curves"].get(f"{mode}|CVODES", [])
            cells = []
            for level in ERROR_LEVELS:
                a, c = work_needed(auto, level, key), work_needed(cv, level, key)
                if a is None and c is None:
                    cells.append("-")
                elif a is None:
                    cells.append(f"ident n/r, CVODES {c * 1e3:.3g}")
                elif c is None:
                    cells.append(f"{a * 1e3:.3g} / CVODES n/r")
                else:
                    cells.append(f"{a * 1e3:.3g} / {c * 1e3:.3g} = {a / c:.2f}")
            lines.append(f"| {r['key']} | {mode} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--problems", default="ex4,nozzle20,ex5,boehm,nozzle200,brannmark")
    parser.add_argument("--ident", default=str(ROOT / "target/release/ident"))
    parser.add_argument("--amici-python", default=os.environ.get("AMICI_PYTHON", sys.executable),
                        help="a Python with AMICI 1.0.1 (default: $AMICI_PYTHON, else this one)")
    parser.add_argument("--out", default=str(ROOT / "benches/work_precision"))
    parser.add_argument("--json", default=str(ROOT / "target/bench/work_precision.json"))
    parser.add_argument("--rtols", default=",".join(f"{r:g}" for r in RTOLS), help="the tolerances of the curves")
    parser.add_argument("--replot", action="store_true", help="only redraw the plots from --json")
    args = parser.parse_args()
    if args.replot:
        for r in json.loads(Path(args.json).read_text()):
            plot(r, Path(args.out))
        return
    RTOLS[:] = [float(r) for r in args.rtols.split(",")]
    import casadi as ca

    log_lines = []

    def log(s):
        print(s, flush=True)
        log_lines.append(s)

    log(f"load average before: {os.getloadavg()}; casadi {ca.__version__}")
    results = []
    with tempfile.TemporaryDirectory(prefix="work-precision-") as scratch:
        for key in args.problems.split(","):
            started = time.perf_counter()
            r = run_case(key, CASES[key], args, ca, scratch, log)
            r["load_after"] = os.getloadavg()
            r["seconds"] = time.perf_counter() - started
            results.append(r)
            plot(r, Path(args.out))
            Path(args.json).parent.mkdir(parents=True, exist_ok=True)
            Path(args.json).write_text(json.dumps(results, indent=1, default=float))
            log(f"   {key}: {r['seconds']:.0f} s, load average after {r['load_after']}")
    for key, what in (("wall_s", "Wall"), ("cpu_s", "CPU")):
        log(f"\n{what} time (ms) ident auto / CVODES to reach each error level (log-log interpolation):\n")
        log(comparison(results, key))
    log("\nAll points:\n")
    log(summary(results))
    Path(args.json).with_suffix(".md").write_text("\n".join(log_lines) + "\n")


if __name__ == "__main__":
    main()
