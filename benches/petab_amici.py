"""ident against AMICI 1.0.1 on the shipped PEtab benchmark problems, side by side in one run.

For each of problems/petab/{Boehm_JProteomeRes2014, Brannmark_JBC2010, Elowitz_Nature2000}:

- nominal llh: `ident simulate problem.yaml --json` and AMICI's `simulate_petab` at the
  parameter table's nominal values, both against AMICI's reference value (its test table
  tests/benchmark_models/benchmark_models.yaml, as tests/petab_benchmarks.rs quotes it);
- time from the problem file to the first objective value: ident's whole `simulate` process
  (YAML, SBML, tape, one simulation); AMICI's import with code generation and C++ compilation
  plus the first `simulate_petab`;
- time per objective and per gradient (forward sensitivities, adjoint) at the nominal values:
  ident's `gradcheck --json --repeat N` medians (solve, forward, adjoint); AMICI's through
  `simulate_petab` (what a user's fit calls) and through its raw solver `run_simulations` over
  ExpData prepared once (the floor, without the PEtab bookkeeping in Python);
- a 20-start fit: `ident fit problem.yaml --starts 20 --seed 1` on one thread
  (RAYON_NUM_THREADS=1) against pyPESTO's `minimize` with fides over AMICI on one core, its
  starts drawn by pyPESTO (numpy seeded with 1); best -ln L, starts within 0.1 of the best
  known optimum, CPU and wall time (AMICI's compile not included). Each side's fit runs
  --fit-repeat times (default 3) while one run takes under --fit-budget seconds (default 60),
  and the table gives the median times with the number of runs: a one-second fit moves by half
  its time with the machine within an hour, a twenty-minute one hardly.

Both integrate at rtol 1e-8 and atol 1e-10 (ident's defaults for a bare YAML problem, set on
AMICI's solver); AMICI uses CVODES (BDF) with its default settings otherwise. Medians of
--repeat calls, after one warm-up call.

Setup (Debian): apt-get install libopenblas-dev libhdf5-dev; python3 -m venv $VENV;
PATH=$VENV/bin:$PATH pip install amici==1.0.1 scipy petab pypesto fides
(AMICI builds from its source distribution in about 2.5 min and calls ninja and cmake from the
venv's bin/, which must be on PATH). Then, from the project root, after cargo build --release:

    PATH=$VENV/bin:$PATH python benches/petab_amici.py [--repeat 5] [--starts 20]
        [--problems Boehm_JProteomeRes2014 ...] [--no-fit | --fit PROBLEM ...]
        [--fit-repeat 3] [--fit-budget 60] [--build DIR]

It prints one Markdown table per measure (the tables of benches/README.md, section 11), and
each problem's figures as one JSON line on stderr (with pyPESTO's best start's parameters,
`fit_best_x`, in PEtab's parameterScale).
"""

import argparse
import json
import logging
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
IDENT = ROOT / "target" / "release" / "ident"
PROBLEMS = ["Boehm_JProteomeRes2014", "Brannmark_JBC2010", "Elowitz_Nature2000"]
# AMICI's references (tests/benchmark_models/benchmark_models.yaml in AMICI-dev/AMICI).
REFERENCE_LLH = {
    "Boehm_JProteomeRes2014": -138.22199693517703,
    "Brannmark_JBC2010": -141.889113770537,
    "Elowitz_Nature2000": 63.20279991419332,
}
RTOL, ATOL = 1e-8, 1e-10


def median_time(call, repeat):
    """Median wall time of `repeat` calls after one warm-up call, and the last result."""
    result = call()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = call()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def repeated(run, fit):
    """`run()` -> (cpu, wall, result), `fit.repeat` times while one run takes under
    `fit.budget` seconds of wall time (at least once): the fits of a second or two move by half
    their time with the machine within an hour, those of many minutes hardly."""
    runs = [run()]
    while len(runs) < fit.repeat and runs[0][1] < fit.budget:
        runs.append(run())
    return runs


def yaml_of(name):
    return ROOT / "problems" / "petab" / name / f"{name}.yaml"


def ident_side(name, repeat, starts, fit, env):
    out = {}
    start = time.perf_counter()
    run = subprocess.run([str(IDENT), "simulate", str(yaml_of(name)), "--json"], capture_output=True, text=True, env=env)
    out["first_s"] = time.perf_counter() - start
    if run.returncode != 0:
        raise RuntimeError(f"ident simulate {name}: {run.stderr.strip()}")
    out["llh"] = json.loads(run.stdout)["llh"]
    run = subprocess.run(
        [str(IDENT), "gradcheck", str(yaml_of(name)), "--json", "--repeat", str(repeat)], capture_output=True, text=True, env=env
    )
    if run.returncode not in (0, 1):
        raise RuntimeError(f"ident gradcheck {name}: {run.stderr.strip()}")
    g = json.loads(run.stdout)
    out.update(
        solve_s=g["solve"]["wall_s"], forward_s=g["forward"]["wall_s"], adjoint_s=g["adjoint"]["wall_s"],
        gradcheck_ok=g["ok"], max_rel_diff=g["max_rel_diff"],
    )
    if fit:
        def one_fit():
            with tempfile.TemporaryDirectory() as d:
                one = dict(env, RAYON_NUM_THREADS="1")
                before = resource.getrusage(resource.RUSAGE_CHILDREN)
                start = time.perf_counter()
                run = subprocess.run(
                    [str(IDENT), "fit", str(yaml_of(name)), "--starts", str(starts), "--seed", "1", "--out", d, "--quiet"],
                    capture_output=True, text=True, env=one,
                )
                wall = time.perf_counter() - start
                after = resource.getrusage(resource.RUSAGE_CHILDREN)
                cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
                if run.returncode != 0:
                    raise RuntimeError(f"ident fit {name}: {run.stderr.strip()}")
                return cpu, wall, json.load(open(Path(d) / "fit.json"))

        runs = repeated(one_fit, fit)
        f = runs[0][2]
        values = f["multistart"]["final_values"]
        finals = [v for v in values if v is not None]
        # Start 0 is the parameter table's nominal point, the collection's best fit; the others
        # are drawn like pyPESTO's, so they are what compares with its starts.
        drawn = [v for v in values[1:] if v is not None]
        # ident's fit is deterministic: every repetition ends where the first did.
        same = all(r[2]["multistart"]["final_values"] == values for r in runs)
        out.update(fit_s=statistics.median(r[1] for r in runs), fit_cpu_s=statistics.median(r[0] for r in runs),
                   fit_cpu_runs=[r[0] for r in runs], fit_repeated_same=same,
                   fit_best=min(finals), fit_finals=finals, fit_drawn=drawn,
                   fit_failed=len(values) - len(finals), lm_iterations=f["counters"]["lm_iterations"])
    return out


def amici_side(name, repeat, starts, fit, build):
    import amici
    import petab.v1 as petab
    from amici.importers.petab.v1 import import_petab_problem
    from amici.sim.sundials.petab.v1 import create_edatas, fill_in_parameters
    from amici.sim.sundials.petab.v1._simulations import simulate_petab

    out = {}
    problem = petab.Problem.from_yaml(str(yaml_of(name)))
    start = time.perf_counter()
    model = import_petab_problem(problem, output_dir=str(Path(build) / name), compile_=True)
    solver = model.create_solver()
    solver.set_relative_tolerance(RTOL)
    solver.set_absolute_tolerance(ATOL)
    first = simulate_petab(problem, amici_model=model, solver=solver, log_level=logging.ERROR)
    out["first_s"] = time.perf_counter() - start
    out["llh"] = float(first["llh"])

    def through_petab(order, method):
        solver.set_sensitivity_order(order)
        solver.set_sensitivity_method(method)
        return lambda: simulate_petab(problem, amici_model=model, solver=solver, log_level=logging.ERROR)

    so, sm = amici.sim.sundials.SensitivityOrder, amici.sim.sundials.SensitivityMethod
    out["petab_solve_s"], _ = median_time(through_petab(so.none, sm.none), repeat)
    out["petab_forward_s"], r = median_time(through_petab(so.first, sm.forward), repeat)
    out["petab_adjoint_s"], _ = median_time(through_petab(so.first, sm.adjoint), repeat)
    out["forward_ok"] = r["status"] if "status" in r else None

    # The raw solver over ExpData filled once at the nominal values: AMICI's floor.
    edatas = create_edatas(model, problem)
    from amici.sim.sundials.petab.v1._parameter_mapping import create_parameter_mapping

    mapping = create_parameter_mapping(problem, problem.get_simulation_conditions_from_measurement_df(), problem.get_x_ids(), model)
    nominal = dict(zip(problem.x_ids, problem.x_nominal))
    fill_in_parameters(edatas, nominal, scaled_parameters=False, parameter_mapping=mapping, amici_model=model)

    def raw(order, method):
        solver.set_sensitivity_order(order)
        solver.set_sensitivity_method(method)
        return lambda: amici.sim.sundials.run_simulations(model, solver, edatas)

    out["raw_solve_s"], _ = median_time(raw(so.none, sm.none), repeat)
    out["raw_forward_s"], _ = median_time(raw(so.first, sm.forward), repeat)
    out["raw_adjoint_s"], _ = median_time(raw(so.first, sm.adjoint), repeat)

    if fit:
        import pypesto
        import pypesto.optimize
        import pypesto.petab

        np.random.seed(1)
        importer = pypesto.petab.PetabImporter(problem, output_folder=str(Path(build) / name), model_name=model.get_name())
        objective = importer.create_objective_creator().create_objective(model=model, verbose=False)
        objective.amici_solver.set_relative_tolerance(RTOL)
        objective.amici_solver.set_absolute_tolerance(ATOL)
        pproblem = importer.create_problem(objective)
        optimizer = pypesto.optimize.FidesOptimizer(verbose=logging.ERROR)

        def one_fit():
            np.random.seed(1)
            cpu_start = time.process_time()
            start = time.perf_counter()
            result = pypesto.optimize.minimize(
                pproblem, optimizer, n_starts=starts, engine=pypesto.engine.SingleCoreEngine(), progress_bar=False
            )
            return time.process_time() - cpu_start, time.perf_counter() - start, result

        runs = repeated(one_fit, fit)
        result = runs[0][2]
        out["fit_s"] = statistics.median(r[1] for r in runs)
        out["fit_cpu_s"] = statistics.median(r[0] for r in runs)
        out["fit_cpu_runs"] = [r[0] for r in runs]
        # pyPESTO's optima vary between runs with the same seed: each repetition's best.
        out["fit_best_runs"] = [min(float(x.fval) for x in r[2].optimize_result.list if np.isfinite(x.fval)) for r in runs]
        finals = [float(r.fval) for r in result.optimize_result.list if np.isfinite(r.fval)]
        # The best start's parameters (PEtab's parameterScale), to start ident from pyPESTO's optimum.
        best = min(result.optimize_result.list, key=lambda r: r.fval if np.isfinite(r.fval) else np.inf)
        out["fit_best_x"] = {k: float(v) for k, v in zip(pproblem.x_names, best.x)}
        out.update(fit_best=min(finals), fit_finals=finals, fit_failed=starts - len(finals),
                   gradients=sum(int(getattr(r, "n_grad", 0) or 0) for r in result.optimize_result.list))
    return out


def ms(s):
    return f"{1e3 * s:.2f}"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--starts", type=int, default=20)
    parser.add_argument("--problems", nargs="*", default=PROBLEMS)
    parser.add_argument("--no-fit", action="store_true")
    parser.add_argument("--fit", nargs="*", default=None, help="fit only these problems (default: every one measured)")
    parser.add_argument("--fit-repeat", type=int, default=3, help="fits per side, medians reported (default 3)")
    parser.add_argument("--fit-budget", type=float, default=60.0,
                        help="repeat a side's fit only while one takes fewer seconds than this (default 60)")
    parser.add_argument("--build", default=None, help="folder for AMICI's generated models (default: a temporary one)")
    args = parser.parse_args()
    if not IDENT.exists():
        sys.exit(f"{IDENT} is missing: run cargo build --release first")
    build = args.build or tempfile.mkdtemp(prefix="amici-models-")
    env = dict(os.environ)
    results = {}
    for name in args.problems:
        print(f"{name}: ident ...", file=sys.stderr, flush=True)
        wanted = not args.no_fit and (args.fit is None or name in args.fit)
        fit = SimpleNamespace(repeat=args.fit_repeat, budget=args.fit_budget) if wanted else None
        i = ident_side(name, args.repeat, args.starts, fit, env)
        print(f"{name}: AMICI ...", file=sys.stderr, flush=True)
        a = amici_side(name, args.repeat, args.starts, fit, build)
        results[name] = (i, a)
        print(json.dumps({name: {"ident": i, "amici": a}}, default=float), file=sys.stderr, flush=True)

    print("Nominal llh against AMICI's reference, and time from problem file to first objective value\n")
    rows = []
    for name, (i, a) in results.items():
        ref = REFERENCE_LLH[name]
        rows.append([name, f"{ref:.6f}", f"{i['llh']:.6f}", f"{i['llh'] - ref:.1e}", f"{a['llh']:.6f}", f"{a['llh'] - ref:.1e}",
                     f"{i['first_s']:.3f}", f"{a['first_s']:.1f}"])
    print(table(["problem", "reference llh", "ident llh", "ident - ref", "AMICI llh", "AMICI - ref", "ident first (s)", "AMICI import+compile+first (s)"], rows))
    print("\nMedian wall time per evaluation at the nominal values (ms)\n")
    rows = []
    for name, (i, a) in results.items():
        rows.append([name, "objective", ms(i["solve_s"]), ms(a["petab_solve_s"]), ms(a["raw_solve_s"])])
        rows.append([name, "gradient, forward", ms(i["forward_s"]), ms(a["petab_forward_s"]), ms(a["raw_forward_s"])])
        rows.append([name, "gradient, adjoint", ms(i["adjoint_s"]), ms(a["petab_adjoint_s"]), ms(a["raw_adjoint_s"])])
    print(table(["problem", "what", "ident", "AMICI simulate_petab", "AMICI raw solver"], rows))
    if any("fit_s" in i for i, _ in results.values()):
        print(f"\n{args.starts}-start fit, one core: best -ln L, starts within 0.1 of -(reference llh) (ident: all, and"
              " of the drawn starts 1.., start 0 being the nominal point), failed starts, CPU and wall time (medians)\n")
        rows = []
        for name, (i, a) in results.items():
            if "fit_s" not in i:
                continue
            best = -REFERENCE_LLH[name]
            hits = lambda finals: sum(1 for v in finals if v <= best + 0.1)
            # The median CPU time, and of how many runs when more than one.
            cpu = lambda side: f"{side['fit_cpu_s']:.2f}" + (f" (median of {len(side['fit_cpu_runs'])})" if len(side["fit_cpu_runs"]) > 1 else "")
            rows.append([name, f"{best:.4f}", f"{i['fit_best']:.4f}", f"{hits(i['fit_finals'])} ({hits(i['fit_drawn'])})",
                         i["fit_failed"], cpu(i), f"{i['fit_s']:.2f}",
                         f"{a['fit_best']:.4f}", hits(a["fit_finals"]), a["fit_failed"], cpu(a), f"{a['fit_s']:.2f}",
                         f"{a['fit_cpu_s'] / i['fit_cpu_s']:.1f}"])
        print(table(["problem", "-ln L at nominal", "ident best", "ident hits (drawn)", "ident failed", "ident CPU (s)",
                     "ident wall (s)", "pyPESTO+fides best", "pyPESTO hits", "pyPESTO failed", "pyPESTO CPU (s)",
                     "pyPESTO wall (s)", "CPU ratio"], rows))


if __name__ == "__main__":
    main()
