//! The fit of problems/ex4.toml (DC motor drive: Km and R from the disk-2 speed) with 20 starts,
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

fn bench() -> Result<(), String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let path = root.join("problems/ex4.toml");
    let problem = Problem::load(&path).map_err(|e| e.to_string())?;

    let (first, first_s) = run(&problem)?;
    let reps = ((BUDGET_S / first_s.max(1e-9)) as usize).clamp(MIN_REPS, MAX_REPS);
    let mut times = vec![first_s];
    for _ in 1..reps {
        let (again, s) = run(&problem)?;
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

    println!("## Fit of problems/ex4.toml, {STARTS} starts (rayon threads: {})\n", rayon::current_num_threads());
    println!("| quantity | value |");
    println!("| --- | ---: |");
    println!("| wall time, median of {reps} fits (s) | {median_s:.3} |");
    println!("| wall times of the fits (s) | {} |", times.iter().map(|t| format!("{t:.3}")).collect::<Vec<_>>().join(", "));
    println!("| LM iterations (all starts) | {} |", e.counters.iterations);
    println!("| residual evaluations | {} |", e.counters.residual_evaluations);
    println!("| Jacobian evaluations | {} |", e.counters.jacobian_evaluations);
    println!("| integrator steps | {} |", first.work.steps);
    println!("| rejected steps | {} |", first.work.rejected_steps);
    println!("| RHS evaluations | {} |", first.work.rhs_evals);
    println!("| JVP evaluations | {} |", first.work.jvp_evals);
    println!("| state Jacobian evaluations | {} |", first.work.jac_evals);
    println!("| LU factorisations | {} |", first.work.factorizations);
    println!("| integrator | {} |", first.methods.iter().map(|m| m.name()).collect::<Vec<_>>().join(", "));
    println!("| best objective (chi-square, sum r^2) | {:.6} |", e.best.objective);
    println!(
        "| best estimate | {} |",
        names.iter().zip(&e.best.p).map(|(n, v)| format!("{n} = {v:.6}")).collect::<Vec<_>>().join(", ")
    );
    println!("| starts within {:.2e} of the best | {} of {} |", e.multistart.best_tolerance, e.multistart.best_hits, e.multistart.starts);

    println!("\n| start | {} | final objective | LM iterations | termination |", names.join(" | "));
    println!("| ---: |{} ---: | ---: | --- |", " ---: |".repeat(names.len()));
    for s in &e.starts {
        let start = s.start.iter().map(|v| format!("{v:.6}")).collect::<Vec<_>>().join(" | ");
        match &s.outcome {
            Ok(f) => println!("| {} | {start} | {:.6} | {} | {} |", s.index, f.objective, f.iterations, f.termination),
            Err(msg) => println!("| {} | {start} | failed | | {msg} |", s.index),
        }
    }

    let sigma: Vec<f64> = problem.experiments[0]
        .observables
        .iter()
        .map(|o| match o.sigma {
            Sigma::Fixed(s) => s,
            Sigma::Estimate => f64::NAN,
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
