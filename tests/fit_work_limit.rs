//! A start whose integrations would take millions of steps is cut by the fit's step limit and
//! recorded as failed; it does not hold the fit.

mod common;

use common::Scratch;

/// x' = -k x with dopri5 forced: explicit steps are bounded by stability, h <= 3.3 / k, so
/// k = 1e9 over t in [0, 5] needs about 1.5e9 steps, far beyond the fit's 10000, while k = 1
/// needs a few dozen. Start 0 begins at k = 1e9: its first evaluation fails and the start is
/// recorded as failed with the step limit as its reason; the drawn starts that land where
/// integration is cheap reach the truth k = 1 of the noise-free data.
#[test]
fn a_start_that_would_integrate_forever_fails_and_the_fit_goes_on() {
    let scratch = Scratch::new("work-limit");
    scratch.write(
        "decay.toml",
        "name = \"decay\"\ndescription = \"first-order decay\"\n[states]\nx = { value = 1.0 }\n[parameters]\nk = { value = 1.0 }\n[equations]\nx = \"-k*x\"\n",
    );
    let data: String = (0..=10).map(|i| 0.5 * i as f64).map(|t| format!("{t},{}\n", (-t).exp())).collect();
    scratch.write("decay.csv", &format!("t,x\n{data}"));
    let problem = scratch.problem(
        "p.toml",
        r#"name = "work-limit"
[model]
file = "decay.toml"
[[parameters]]
name = "k"
initial = 1e9
lower = 0.1
upper = 1e10
scale = "log"
[[experiments]]
name = "decay"
data = "decay.csv"
  [[experiments.observables]]
  output = "x"
  sigma = 0.01
[solver]
integrator = "dopri5"
[fit]
starts = 8
seed = 1
"#,
    );
    let started = std::time::Instant::now();
    let run = common::fit_with(&problem, 8);
    let ms = &run.estimate.multistart;
    assert!(ms.final_values[0].is_none(), "start 0 should fail: {:?}", ms.final_values);
    let reason = match &run.estimate.starts[0].outcome {
        Err(e) => e.clone(),
        Ok(f) => panic!("start 0 ended at {}", f.objective),
    };
    assert!(reason.contains("10000"), "{reason}");
    let k = run.estimate.best.p[0];
    assert!((k - 1.0).abs() < 1e-6, "k = {k}");
    // Each failed evaluation stops at 10000 steps of a one-state model: milliseconds.
    eprintln!("{} of 8 starts failed; {:.2} s", ms.failed, started.elapsed().as_secs_f64());
}
