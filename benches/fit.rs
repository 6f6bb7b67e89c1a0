//! The fit of problems/ex4.toml (DC motor drive: Km and R from the disk-2 speed) with 20 starts,
//! as shipped (with the warm-up phase) and with `warm_up = false`,
//! through the library as `ident fit` runs it: wall time (median of repeated fits), the
//! estimator's counters and the integrator work, the best objective; and the 20 start points in
//! natural units written to target/bench/ex4_fit_starts.json, so that benches/scipy_fit.py runs
//! scipy from the very same starts.
//!
//! Run with `cargo bench --bench fit` (RAYON_NUM_THREADS=1 for a single-threaded figure: the
//! starts run in parallel on rayon's pool).

use std::path::Path;
use std::time::Instant;

use ident::fit::{self, FitRun, Overrides};
use ident::problem::{Problem, Sigma};

const STARTS: usize = 20;
/// Repetitions of the whole fit: the first plus at least two more for a median, up to
/// `MAX_REPS` within `BUDGET_S` seconds.
const MIN_REPS: usize = 3;
const MAX_REPS: usize = 7;
const BUDGET_S: f64 = 20.0;

fn run(problem: &Problem) -> Result<(FitRun, f64), String> {
    let clock = Instant::now();
    let overrides = Overrides { starts: Some(STARTS), ..Overrides::default() };
    let run = fit::fit(problem, overrides, &|_| {}).map_err(|e| e.to_string())?;
    Ok((run, clock.elapsed().as_secs_f64()))
}

fn main() {
    if let Err(e) = bench() {
        eprintln!("fit benchmark failed: {e}");
        std::process::exit(1);
    }
}

/// Repeated fits of `problem`: the first run, every wall time and their median.
fn measure(problem: &Problem) -> Result<(FitRun, Vec<f64>, f64), String> {
    let (first, first_s) = run(problem)?;
    let reps = ((BUDGET_S / first_s.max(1e-9)) as usize).clamp(MIN_REPS, MAX_REPS);
    let mut times = vec![first_s];
    for _ in 1..reps {
        let (again, s) = run(problem)?;
        // The multistart is deterministic for any number of threads (estimate/multistart.rs):
        // a different best objective would mean the runs are not the same work.
        if again.estimate.best.objective != first.estimate.best.objective {
            return Err(format!(
                "repeated fit reached objective {} instead of {}",
                again.estimate.best.objective, first.estimate.best.objective
            ));
        }
        times.push(s);
    }
    let mut sorted = times.clone();
    sorted.sort_by(f64::total_cmp);
    let median_s = sorted[sorted.len() / 2];
    Ok((first, times, median_s))
}

fn bench() -> Result<(), String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let path = root.join("problems/ex4.toml");
    let problem = Problem::load(&path).map_err(|e| e.to_string())?;
    let mut without = Problem::load(&path).map_err(|e| e.to_string())?;
    without.fit.warm_up = false;

    // The default (each start's first iterations at the warm-up tolerance), then every
    // evaluation at the problem's rtol.
    let (first, times, median_s) = measure(&problem)?;
    let (plain, plain_times, plain_median_s) = measure(&without)?;

    let e = &first.estimate;
    let names: Vec<String> = problem.estimated().iter().map(|q| q.name.clone()).collect();
    let lower: Vec<f64> = problem.estimated().iter().map(|q| q.lower.unwrap_or(f64::NEG_INFINITY)).collect();
    let upper: Vec<f64> = problem.estimated().iter().map(|q| q.upper.unwrap_or(f64::INFINITY)).collect();

    // `StartRecord::start` is documented as natural units; a log10-scale value of Km in [1, 100]
    // would be in [0, 2] and R's in [1, 3.3], outside R's natural bounds [10, 2000]: check.
    for s in &e.starts {
        let inside = s.start.iter().zip(lower.iter().zip(&upper)).all(|(v, (lo, hi))| v >= lo && v <= hi);
        if !inside {
            return Err(format!("start {} = {:?} is outside the natural bounds: not natural units", s.index, s.start));
        }
    }

    let warm_up = first.warm_up.ok_or("the default fit of ex4 has no warm-up phase")?;
    println!("## Fit of problems/ex4.toml, {STARTS} starts (rayon threads: {})\n", rayon::current_num_threads());
    println!(
        "| quantity | default (warm-up at rtol {:.1e}, atol {:.1e}) | warm_up = false (all at rtol {:.1e}) |",
        warm_up.rtol, warm_up.atol, problem.solver.rtol
    );
    println!("| --- | ---: | ---: |");
    let both = |label: &str, a: String, b: String| println!("| {label} | {a} | {b} |");
    let list = |t: &[f64]| t.iter().map(|t| format!("{t:.3}")).collect::<Vec<_>>().join(", ");
    both(&format!("wall time, median of {} / {} fits (s)", times.len(), plain_times.len()), format!("{median_s:.3}"), format!("{plain_median_s:.3}"));
    both("wall times of the fits (s)", list(&times), list(&plain_times));
    let (w, p) = (&first.estimate, &plain.estimate);
    let with_warm = |total: u64, warm: u64| format!("{total} ({warm} warm-up)");
    both("LM iterations (all starts)", with_warm(w.counters.iterations, w.warm_up_counters.iterations), p.counters.iterations.to_string());
    both(
        "residual evaluations (the Jacobian comes with each)",
        with_warm(w.counters.residual_evaluations, w.warm_up_counters.residual_evaluations),
        p.counters.residual_evaluations.to_string(),
    );
    both(
        "Jacobian evaluations",
        with_warm(w.counters.jacobian_evaluations, w.warm_up_counters.jacobian_evaluations),
        p.counters.jacobian_evaluations.to_string(),
    );
    let work = |run: &FitRun, f: fn(&ident::ode::Stats) -> usize| match run.warm_up {
        Some(wu) => format!("{} ({} warm-up)", f(&run.work), f(&wu.work)),
        None => f(&run.work).to_string(),
    };
    both("integrator steps", work(&first, |s| s.steps), work(&plain, |s| s.steps));
    both("rejected steps", work(&first, |s| s.rejected_steps), work(&plain, |s| s.rejected_steps));
    both("RHS evaluations", work(&first, |s| s.rhs_evals), work(&plain, |s| s.rhs_evals));
    both("JVP evaluations", work(&first, |s| s.jvp_evals), work(&plain, |s| s.jvp_evals));
    both("state Jacobian evaluations", work(&first, |s| s.jac_evals), work(&plain, |s| s.jac_evals));
    both("LU factorisations", work(&first, |s| s.factorizations), work(&plain, |s| s.factorizations));
    let methods = |run: &FitRun| run.methods.iter().map(|m| m.name()).collect::<Vec<_>>().join(", ");
    both("integrator", methods(&first), methods(&plain));
    both("best objective (chi-square, sum r^2)", format!("{:.9}", w.best.objective), format!("{:.9}", p.best.objective));
    let estimate = |e: &ident::estimate::Estimate| {
        names.iter().zip(&e.best.p).map(|(n, v)| format!("{n} = {v:.9}")).collect::<Vec<_>>().join(", ")
    };
    both("best estimate", estimate(w), estimate(p));
    let hits = |e: &ident::estimate::Estimate| {
        format!("{} of {} (within {:.2e})", e.multistart.best_hits, e.multistart.starts, e.multistart.best_tolerance)
    };
    both("starts reaching the best", hits(w), hits(p));

    println!("\n| start | {} | final objective | LM iterations (warm-up) | termination |", names.join(" | "));
    println!("| ---: |{} ---: | ---: | --- |", " ---: |".repeat(names.len()));
    for s in &e.starts {
        let start = s.start.iter().map(|v| format!("{v:.6}")).collect::<Vec<_>>().join(" | ");
        match &s.outcome {
            Ok(f) => println!(
                "| {} | {start} | {:.6} | {} ({}) | {} |",
                s.index, f.objective, f.counters.iterations, f.warm_up.iterations, f.termination
            ),
            Err(msg) => println!("| {} | {start} | failed | | {msg} |", s.index),
        }
    }

    let sigma: Vec<f64> = problem.experiments[0]
        .observables
        .iter()
        .map(|o| match o.sigma {
            Sigma::Fixed(s) => s,
            // Not a fixed number: the starts file has no sigma to give.
            Sigma::Estimate | Sigma::Output(_) => f64::NAN,
        })
        .collect();
    let json = serde_json::json!({
        "problem": "problems/ex4.toml",
        "data": "datasets/ex4_profile.csv",
        "parameters": names,
        "lower": lower,
        "upper": upper,
        "sigma": sigma,
        "units": "natural",
        "starts": e.starts.iter().map(|s| s.start.clone()).collect::<Vec<_>>(),
        "ident": {
            "threads": rayon::current_num_threads(),
            "median_wall_s": median_s,
            "wall_s": times,
            "best_objective": e.best.objective,
            "best_p": e.best.p,
            "final_objectives": e.starts.iter().map(|s| s.outcome.as_ref().ok().map(|f| f.objective)).collect::<Vec<_>>(),
            "without_warm_up": {
                "median_wall_s": plain_median_s,
                "wall_s": plain_times,
                "best_objective": plain.estimate.best.objective,
                "best_p": plain.estimate.best.p,
            },
        },
    });
    let out_dir = root.join("target/bench");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let out = out_dir.join("ex4_fit_starts.json");
    let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
    std::fs::write(&out, text).map_err(|e| format!("{}: {e}", out.display()))?;
    println!("\nstarts written to {}", out.display());
    Ok(())
}
