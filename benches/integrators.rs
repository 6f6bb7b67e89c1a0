//! Integrator work: every shipped problem with both methods, with and without forward
//! sensitivities, and the nozzle wall as the scaling workload (MODELS.md section 3: its
//! eigenvalue spread grows like nodes^2, while its Jacobian stays tridiagonal, so a band LU keeps
//! the implicit method's cost per step linear in the number of nodes).
//!
//! Counters come from `Trajectory::stats`; wall time is the median of repeated runs of the same
//! integration (the counters are identical from run to run, the integrators being deterministic).
//! Prints Markdown tables. Run with `cargo bench --bench integrators`.

use std::path::{Path, PathBuf};
use std::time::Instant;

use ident::model::{self, Constants, Model, OptionValue, Options};
use ident::objective::{self, Layout};
use ident::ode::{self, IntegrationError, Method, OdeProblem, SensitivitySeeds, SolverOptions, Stats};
use ident::problem::Problem;

/// The tolerance every row is run at (the shipped problems' own rtol, and the one the scipy
/// comparison uses).
const RTOL: f64 = 1e-8;

/// Repetitions: enough for a stable median of a short run, few for a long one, so that the whole
/// benchmark stays within a few minutes on two shared cores.
const MIN_REPS: usize = 3;
const MAX_REPS: usize = 11;
/// Total time budget of the repetitions of one row, seconds.
const ROW_BUDGET_S: f64 = 3.0;
/// A first run longer than this is not repeated (its time is that single run).
const SINGLE_RUN_S: f64 = 3.0;

/// The nozzle scaling workload: t in [0, 60] s sampled every 0.1 s. The temperatures are of
/// order 1e3 K, so atol = 1e-8 K (the shipped nozzle problems' value) leaves rtol in control.
const NOZZLE_NODES: [usize; 3] = [10, 100, 1000];
const NOZZLE_ATOL: f64 = 1e-8;
const NOZZLE_T_END: f64 = 60.0;
const NOZZLE_DT: f64 = 0.1;
/// Dopri5's step cap on the nozzle: its stable step shrinks like 1/nodes^2 (about 4e-5 s at
/// 1000 nodes, i.e. over a million steps for 60 s), so it is stopped here and the time reached
/// is reported.
const DOPRI5_NOZZLE_MAX_STEPS: usize = 100_000;

/// One integration, timed.
struct Measured {
    outcome: Result<Stats, IntegrationError>,
    median_s: f64,
    reps: usize,
}

fn measure(run: &dyn Fn() -> Result<ode::Trajectory, IntegrationError>) -> Measured {
    let clock = Instant::now();
    let first = run();
    let first_s = clock.elapsed().as_secs_f64();
    let outcome = first.map(|t| t.stats);
    let reps = if first_s > SINGLE_RUN_S {
        1
    } else {
        ((ROW_BUDGET_S / first_s.max(1e-9)) as usize).clamp(MIN_REPS, MAX_REPS)
    };
    let mut times = vec![first_s];
    for _ in 1..reps {
        let clock = Instant::now();
        // The result is the same as the first run's: only the time is kept.
        let _ = std::hint::black_box(run());
        times.push(clock.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    Measured { outcome, median_s: times[times.len() / 2], reps }
}

struct Row {
    case: String,
    states: usize,
    method: Method,
    sensitivities: usize,
    measured: Measured,
    /// For the scaling table: nodes per capacitive layer.
    nodes: Option<usize>,
    max_steps: usize,
}

fn print_header() {
    println!("| case | states | method | sens. dirs | steps | rejected | RHS | JVP | Jacobians | LU | Newton its | median wall (ms) | reps | outcome |");
    println!("| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |");
}

fn print_row(r: &Row) {
    let (s, outcome) = match &r.measured.outcome {
        Ok(s) => (*s, "ok".to_string()),
        Err(e) => (e.stats, format!("stopped at t = {:.4} s: {}", e.t, e.reason)),
    };
    println!(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.3} | {} | {} |",
        r.case,
        r.states,
        r.method.name(),
        r.sensitivities,
        s.steps,
        s.rejected_steps,
        s.rhs_evals,
        s.jvp_evals,
        s.jac_evals,
        s.factorizations,
        s.newton_iterations,
        r.measured.median_s * 1e3,
        r.measured.reps,
        outcome
    );
}

/// Every problem file under problems/, with the estimated parameters at their [expect] values
/// (the truth the datasets were generated from), else at their initial values.
fn shipped_problems(root: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = match std::fs::read_dir(root.join("problems")) {
        Ok(dir) => dir.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.extension().is_some_and(|x| x == "toml")).collect(),
        Err(e) => {
            eprintln!("cannot list {}: {e}", root.join("problems").display());
            Vec::new()
        }
    };
    files.sort();
    files
}

fn problem_rows(path: &Path) -> Result<Vec<Row>, String> {
    let problem = Problem::load(path).map_err(|e| e.to_string())?;
    let layout = Layout::new(&problem);
    let theta: Vec<f64> = problem
        .estimated()
        .iter()
        .map(|q| problem.expect.iter().find(|e| e.name == q.name).map_or(q.initial, |e| e.value))
        .collect();
    let options = SolverOptions { rtol: RTOL, atol: problem.solver.atol, ..SolverOptions::default() };
    let mut rows = Vec::new();
    for exp in &problem.experiments {
        let (p, x0) = layout.apply(exp, &theta);
        let seeds = layout.seeds(exp);
        let auto = objective::analyse(&problem, exp, &p, &x0).map(|a| a.integrator.name()).unwrap_or("(analysis failed)");
        let case = format!("{} / {} ({}; auto: {auto})", problem.name, exp.name, problem.model_kind);
        for method in Method::ALL {
            for with_sens in [false, true] {
                let sens: Option<&SensitivitySeeds> = with_sens.then_some(&seeds);
                let ode_problem = OdeProblem {
                    model: exp.model.as_ref(),
                    p: &p,
                    t0: exp.t0,
                    x0: &x0,
                    t_out: &exp.times,
                    sensitivities: sens,
                };
                let measured = measure(&|| ode::simulate(&ode_problem, method, &options));
                rows.push(Row {
                    case: case.clone(),
                    states: x0.len(),
                    method,
                    sensitivities: sens.map_or(0, |s| s.len()),
                    measured,
                    nodes: None,
                    max_steps: options.max_steps,
                });
            }
        }
    }
    Ok(rows)
}

fn nozzle_rows() -> Result<Vec<Row>, String> {
    let samples = (NOZZLE_T_END / NOZZLE_DT).round() as usize;
    let t_out: Vec<f64> = (0..=samples).map(|k| k as f64 * NOZZLE_DT).collect();
    let mut rows = Vec::new();
    for nodes in NOZZLE_NODES {
        let mut options = Options::new();
        options.insert("nodes".to_string(), OptionValue::Integer(nodes as i64));
        let nozzle: Box<dyn Model> = model::build("nozzle", &options, &Constants::new()).map_err(|e| e.to_string())?;
        let p = nozzle.info().default_parameters();
        let x0 = nozzle.info().default_x0();
        let ode_problem = OdeProblem { model: nozzle.as_ref(), p: &p, t0: 0.0, x0: &x0, t_out: &t_out, sensitivities: None };
        for method in [Method::Esdirk5, Method::Dopri5] {
            let max_steps = match method {
                Method::Dopri5 => DOPRI5_NOZZLE_MAX_STEPS,
                Method::Esdirk5 => SolverOptions::default().max_steps,
            };
            let solver = SolverOptions { rtol: RTOL, atol: NOZZLE_ATOL, max_steps, ..SolverOptions::default() };
            let measured = measure(&|| ode::simulate(&ode_problem, method, &solver));
            rows.push(Row {
                case: format!("nozzle, nodes = {nodes}"),
                states: x0.len(),
                method,
                sensitivities: 0,
                measured,
                nodes: Some(nodes),
                max_steps,
            });
        }
    }
    Ok(rows)
}

/// Cost per attempted step (accepted + rejected) and per node: flat across nodes when the work
/// per step is linear in the size of the system.
fn print_scaling(rows: &[Row]) {
    println!("| method | nodes | states | max_steps | steps + rejected | t reached (s) | median wall (ms) | us per step | ns per step per node | RHS per step | LU per step |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    for r in rows {
        let Some(nodes) = r.nodes else { continue };
        let (s, reached) = match &r.measured.outcome {
            Ok(s) => (*s, NOZZLE_T_END),
            Err(e) => (e.stats, e.t),
        };
        let attempted = (s.steps + s.rejected_steps).max(1) as f64;
        let per_step_s = r.measured.median_s / attempted;
        println!(
            "| {} | {} | {} | {} | {} | {:.4} | {:.3} | {:.2} | {:.2} | {:.2} | {:.3} |",
            r.method.name(),
            nodes,
            r.states,
            r.max_steps,
            s.steps + s.rejected_steps,
            reached,
            r.measured.median_s * 1e3,
            per_step_s * 1e6,
            per_step_s * 1e9 / nodes as f64,
            s.rhs_evals as f64 / attempted,
            s.factorizations as f64 / attempted,
        );
    }
}

/// ex4's states at its samples from both methods, for benches/scipy_integrators.py, which
/// compares them (and scipy's) with the closed-form solution of this linear model: the step
/// counts are only comparable together with the errors they buy.
fn write_ex4_trajectories(root: &Path) -> Result<Vec<PathBuf>, String> {
    let problem = Problem::load(&root.join("problems/ex4.toml")).map_err(|e| e.to_string())?;
    let layout = Layout::new(&problem);
    let theta: Vec<f64> = problem
        .estimated()
        .iter()
        .map(|q| problem.expect.iter().find(|e| e.name == q.name).map_or(q.initial, |e| e.value))
        .collect();
    let exp = problem.experiments.first().ok_or("ex4 has no experiment")?;
    let (p, x0) = layout.apply(exp, &theta);
    let options = SolverOptions { rtol: RTOL, atol: problem.solver.atol, ..SolverOptions::default() };
    let ode_problem = OdeProblem { model: exp.model.as_ref(), p: &p, t0: exp.t0, x0: &x0, t_out: &exp.times, sensitivities: None };
    let dir = root.join("target/bench");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut written = Vec::new();
    for method in Method::ALL {
        let trajectory = ode::simulate(&ode_problem, method, &options).map_err(|e| e.to_string())?;
        let names: Vec<&str> = exp.model.info().states.iter().map(|q| q.name.as_str()).collect();
        let mut text = format!("t,{}\n", names.join(","));
        for (k, t) in trajectory.t.iter().enumerate() {
            let row: Vec<String> = trajectory.state(k).iter().map(|v| format!("{v:e}")).collect();
            text.push_str(&format!("{t},{}\n", row.join(",")));
        }
        let path = dir.join(format!("ex4_{}.csv", method.name()));
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    println!("## Integrators on the shipped problems (rtol = {RTOL:e}, atol from each problem)\n");
    println!("Parameters at the [expect] values; sensitivity directions = the estimated parameters.");
    println!("Wall time: median of `reps` runs (up to {MAX_REPS} within about {ROW_BUDGET_S} s per row, at least {MIN_REPS}; one run when a run exceeds {SINGLE_RUN_S} s).\n");
    print_header();
    for path in shipped_problems(root) {
        match problem_rows(&path) {
            Ok(rows) => rows.iter().for_each(print_row),
            Err(e) => println!("| {} | | | | | | | | | | | | | error: {e} |", path.display()),
        }
    }
    match write_ex4_trajectories(root) {
        Ok(paths) => println!("\nex4 states at the samples written to {}", paths.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")),
        Err(e) => println!("\nex4 trajectories not written: {e}"),
    }

    println!("\n## Nozzle scaling (nodes per capacitive layer; states = 2 nodes; t in [0, {NOZZLE_T_END}] s every {NOZZLE_DT} s; rtol = {RTOL:e}, atol = {NOZZLE_ATOL:e})\n");
    match nozzle_rows() {
        Ok(rows) => {
            print_header();
            rows.iter().for_each(print_row);
            println!();
            print_scaling(&rows);
        }
        Err(e) => println!("nozzle: {e}"),
    }
}
