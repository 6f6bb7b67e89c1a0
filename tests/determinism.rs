//! Determinism: the same problem and seed give bit-for-bit the same fit with rayon pools of one
//! and two threads, and across runs. The start design is drawn before any run from one seeded
//! generator, each local run depends only on its start, and results are collected in start
//! order (src/estimate/multistart.rs), so nothing may depend on how the starts were scheduled.
//!
//! Compared as f64 bits: every start's start point, final parameters and objective, the best
//! estimate, its standard errors, intervals and correlation, the noise estimates and the
//! residuals at the estimate. ex1 (dopri5, 8 starts), ex4 (esdirk5 on a stiff model, 4 starts)
//! and a nozzle problem with an estimated noise level (the alternation of LM and the noise
//! update, 4 starts).

mod common;

use common::{Scratch, SOURCE};
use ident::fit::FitRun;
use ident::problem::Problem;

/// Every number of a fit that must not depend on the schedule, as bits, with a label.
fn fingerprint(run: &FitRun) -> Vec<(String, u64)> {
    let mut out = Vec::new();
    let mut push = |label: String, v: f64| out.push((label, v.to_bits()));
    let e = &run.estimate;
    for s in &e.starts {
        for (k, v) in s.start.iter().enumerate() {
            push(format!("start {} point[{k}]", s.index), *v);
        }
        match &s.outcome {
            Ok(f) => {
                push(format!("start {} objective", s.index), f.objective);
                for (k, v) in f.p.iter().enumerate() {
                    push(format!("start {} p[{k}]", s.index), *v);
                }
                push(format!("start {} iterations", s.index), f.counters.iterations as f64);
            }
            Err(_) => push(format!("start {} failed", s.index), f64::NAN),
        }
    }
    push("best index".into(), e.multistart.best_index as f64);
    push("best objective".into(), e.best.objective);
    for q in &e.uncertainty.parameters {
        push(format!("{} estimate", q.name), q.estimate);
        push(format!("{} std_error", q.name), q.std_error);
        push(format!("{} ci95 low", q.name), q.ci95[0]);
        push(format!("{} ci95 high", q.name), q.ci95[1]);
    }
    for (i, v) in e.uncertainty.correlation.iter().enumerate() {
        push(format!("correlation[{i}]"), *v);
    }
    for n in &e.noise {
        push(format!("{} scale", n.name), n.scale);
        push(format!("{} std_error", n.name), n.std_error);
    }
    for (i, r) in run.residuals.iter().enumerate() {
        push(format!("residual {i}"), *r);
    }
    out
}

fn fit_in_pool(problem: &Problem, starts: usize, threads: usize) -> Vec<(String, u64)> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap_or_else(|e| panic!("pool: {e}"));
    pool.install(|| {
        assert_eq!(rayon::current_num_threads(), threads);
        fingerprint(&common::fit_with(problem, starts))
    })
}

fn assert_identical(what: &str, a: &[(String, u64)], b: &[(String, u64)]) {
    assert_eq!(a.len(), b.len(), "{what}: different shapes");
    for ((label, x), (_, y)) in a.iter().zip(b) {
        assert!(x == y, "{what}: {label} differs: {} against {}", f64::from_bits(*x), f64::from_bits(*y));
    }
}

fn check(problem: &Problem, starts: usize) {
    let one = fit_in_pool(problem, starts, 1);
    let two = fit_in_pool(problem, starts, 2);
    let again = fit_in_pool(problem, starts, 2);
    eprintln!("{}: {} numbers compared, identical across 1 and 2 threads and two runs", problem.name, one.len());
    assert_identical(&format!("{} 1 thread vs 2 threads", problem.name), &one, &two);
    assert_identical(&format!("{} two runs of 2 threads", problem.name), &two, &again);
}

#[test]
fn ex1_is_bit_for_bit_reproducible() {
    check(&common::shipped("ex1"), 8);
}

#[test]
fn ex4_is_bit_for_bit_reproducible() {
    check(&common::shipped("ex4"), 4);
}

#[test]
fn a_fit_with_an_estimated_noise_level_is_bit_for_bit_reproducible() {
    let scratch = Scratch::new("determinism");
    let template = format!(
        r#"name = "nozzle-sigma"
[model]
kind = "nozzle"
options = {{ nodes = 1 }}
[[parameters]]
name = "k4"
initial = 5.0
lower = 0.1
upper = 50.0
scale = "log"
[[parameters]]
name = "R3"
initial = 2e-3
lower = 1e-5
upper = 1e-1
scale = "log"
[[experiments]]
name = "firing"
{SOURCE}
  [[experiments.observables]]
  output = "T2"
  sigma = "estimate"
  [[experiments.observables]]
  output = "T4"
  sigma = 0.5
[solver]
rtol = 1e-8
atol = 1e-8
"#
    );
    let problem = common::synthesize(
        &scratch,
        "nozzle-sigma",
        &template,
        "times = { stop = 60.0, step = 0.5 }",
        &[("k4", 2.0), ("R3", 7.4074e-4)],
        &[("T2", 0.3)],
        61,
    );
    check(&problem, 4);
}
