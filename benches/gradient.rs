//! One way of computing the objective's gradient, alone in its process, so that its wall time,
//! its work counters and the process's peak resident memory belong to it: `solve` (a plain
//! solve, the unit of cost), `adjoint`, `forward` or `fd`. The side-by-side comparison with
//! CasADi is `benches/gradient_scaling.py`, which runs `ident gradcheck`; this bench gives the
//! memory figures and the adjoint's checkpoint size.
//!
//!     cargo bench --bench gradient -- PROBLEM.toml adjoint [REPEAT]
//!
//! prints one JSON line: the median wall time, the integrator counters of one gradient, the
//! checkpoints' size and the peak resident set (getrusage's ru_maxrss).

use std::time::Instant;

use ident::estimate::ResidualModel;
use ident::fit;
use ident::objective::Differentiation;
use ident::problem::Problem;

fn main() {
    if let Err(e) = bench() {
        eprintln!("gradient benchmark failed: {e}");
        std::process::exit(1);
    }
}

fn peak_rss_kib() -> i64 {
    // SAFETY: getrusage fills the struct it is given; RUSAGE_SELF is a valid target.
    unsafe {
        let mut usage: libc::rusage = std::mem::zeroed();
        libc::getrusage(libc::RUSAGE_SELF, &mut usage);
        usage.ru_maxrss
    }
}

fn bench() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    let (Some(path), Some(mode)) = (args.first(), args.get(1)) else {
        return Err("usage: gradient PROBLEM.toml solve|adjoint|forward|fd [REPEAT]".into());
    };
    let repeat: usize = args.get(2).map_or(Ok(5), |r| r.parse().map_err(|e| format!("REPEAT: {e}")))?;
    let problem = Problem::load(std::path::Path::new(path)).map_err(|e| e.to_string())?;
    let differentiation = if mode == "fd" { Differentiation::FiniteDifferences } else { Differentiation::Forward };
    let (model, _, _) = fit::residuals(&problem, differentiation).map_err(|e| e.to_string())?;
    let p: Vec<f64> = problem.estimated().iter().map(|q| q.initial).collect();
    let rss_before = peak_rss_kib();
    let mut times = Vec::new();
    let mut last = ident::ode::Stats::default();
    for _ in 0..repeat.max(1) {
        let before = model.work();
        let clock = Instant::now();
        match mode.as_str() {
            "solve" => {
                model.evaluate(&p, false).map_err(|e| e.message)?;
            }
            "forward" | "fd" => {
                let e = model.evaluate(&p, true).map_err(|e| e.message)?;
                let j = e.jacobian.ok_or("no Jacobian")?;
                std::hint::black_box(j.tr_mul(&(e.residuals * 2.0)));
            }
            "adjoint" => {
                let (_, g) = model.residuals_and_adjoint(&p, &mut |r| r.iter().map(|v| 2.0 * v).collect())?;
                std::hint::black_box(g);
            }
            other => return Err(format!("unknown mode {other}")),
        }
        times.push(clock.elapsed().as_secs_f64());
        last = model.work() - before;
    }
    times.sort_by(f64::total_cmp);
    let tape_bytes = if mode == "adjoint" {
        // 8 n numbers per forward step (ode::adjoint): `steps` counts the forward steps and as
        // many backward.
        let n = problem.experiments.iter().map(|e| e.x0.len()).max().unwrap_or(0);
        8 * n * (last.steps / 2) * 8
    } else {
        0
    };
    println!(
        "{{\"problem\": \"{}\", \"mode\": \"{mode}\", \"parameters\": {}, \"wall_s\": {:.6e}, \"steps\": {}, \"rhs_evals\": {}, \"jvp_evals\": {}, \"jac_evals\": {}, \"factorizations\": {}, \"checkpoint_bytes\": {tape_bytes}, \"peak_rss_kib\": {}, \"rss_at_start_kib\": {rss_before}}}",
        problem.name,
        p.len(),
        times[times.len() / 2],
        last.steps,
        last.rhs_evals,
        last.jvp_evals,
        last.jac_evals,
        last.factorizations,
        peak_rss_kib()
    );
    Ok(())
}
