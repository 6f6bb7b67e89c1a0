//! `ident simulate P.toml --work`: the observables a fit computes at the initial values, with
//! what computing them cost, as one JSON object (for benchmarks that set the integrator's work
//! against its accuracy).

use std::time::Instant;

use anyhow::{anyhow, bail, Result};
use serde_json::json;

use crate::gradcheck::median;
use crate::objective::{Differentiation, Prediction};
use crate::problem::Problem;

/// Solves every experiment of `problem` at estimated values `theta` `repeat` times, as the fit
/// does (its integrators, pre-equilibrations and interpolation of stiff states), and reports the
/// observables (with `sensitivities`, their derivatives by each estimated parameter, natural
/// units), the integrator's counters of one run and the median wall and CPU time of a run.
pub fn report(problem: &Problem, theta: &[f64], sensitivities: bool, repeat: usize) -> Result<serde_json::Value> {
    if problem.estimated().is_empty() {
        bail!("--work reports the solve a fit makes: the problem needs at least one estimated parameter");
    }
    let clock = Instant::now();
    let (model, methods, _) = crate::fit::residuals(problem, Differentiation::Forward).map_err(anyhow::Error::new)?;
    // The stiffness analysis behind "auto" (and the problem's compilation into residuals).
    let setup_s = clock.elapsed().as_secs_f64();
    let mut walls = Vec::with_capacity(repeat);
    let mut cpus = Vec::with_capacity(repeat);
    let mut first: Option<Vec<Prediction>> = None;
    for _ in 0..repeat.max(1) {
        let (wall, cpu) = (Instant::now(), cpu_seconds());
        let predictions = model.predictions(theta, sensitivities).map_err(|e| anyhow!(e))?;
        walls.push(wall.elapsed().as_secs_f64());
        cpus.push(cpu_seconds() - cpu);
        first.get_or_insert(predictions);
    }
    let runs = walls.len();
    // Every run repeats the same work to the step, so one run's share is the total over runs.
    let per_run = model.work() / runs;
    let predictions = first.expect("at least one run");
    let experiments: Vec<serde_json::Value> = problem
        .experiments
        .iter()
        .zip(&predictions)
        .zip(&methods)
        .map(|((exp, prediction), method)| {
            let observables: Vec<serde_json::Value> = exp
                .observables
                .iter()
                .enumerate()
                .map(|(o, obs)| {
                    let mut entry = json!({"name": obs.column, "output": obs.output, "values": prediction.values[o]});
                    if sensitivities {
                        entry["sensitivities"] = json!(prediction.sensitivities[o]);
                    }
                    entry
                })
                .collect();
            json!({"name": exp.name, "method": method.name(), "times": exp.times, "observables": observables})
        })
        .collect();
    Ok(json!({
        "parameters": crate::objective::Layout::new(problem).names,
        "values": theta,
        "sensitivities": sensitivities,
        "experiments": experiments,
        "stats": per_run,
        "runs": runs,
        "wall_s": median(walls),
        "cpu_s": median(cpus),
        "setup_s": setup_s,
    }))
}

/// CPU time of the whole process (all threads), seconds.
fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    if rc != 0 {
        return f64::NAN;
    }
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}
