//! How far the Wald intervals can be trusted, measured against things known independently: the
//! binomial band of a 95% interval's coverage over noise realisations of a known truth, the
//! Wald standard errors of a nearly linear problem (ex4), and the skew that a reciprocal
//! transformation gives a rate's estimate.

mod common;

use common::{Scratch, SOURCE};
use ident::estimate::bootstrap::Settings;
use ident::fit::{self, Overrides};
use ident::report::bootstrap::asymmetry;

/// `rc_circuit` charging from Vc(0) to V0 = 1 V: Vc(t) = 1 + (x0 - 1) exp(-t / (R C)), C fixed
/// at 1 mF, R and the initial voltage estimated. Nonlinear in R.
fn rc_template(sigma: f64, r_scale: &str) -> String {
    format!(
        r#"name = "rc-coverage"
[model]
kind = "rc_circuit"
[[parameters]]
name = "R"
initial = 800.0
lower = 50.0
upper = 2e4
scale = "{r_scale}"
[[parameters]]
name = "x0.Vc"
initial = 0.0
lower = -1.0
upper = 1.0
[[experiments]]
name = "charge"
{SOURCE}
  [[experiments.observables]]
  output = "Vc"
  sigma = {sigma}
[fit]
starts = 1
"#
    )
}

/// 200 noise realisations (seeds 1..=200) of the rc charge curve at R = 1000 ohm, x0.Vc = 0.2 V,
/// sigma 0.01 V on 31 samples: the fraction of 95% Wald intervals holding the truth, pooled over
/// R and x0.Vc (400 trials), must lie within 92-98%, about 2.7 binomial standard errors
/// (sqrt(0.95 0.05 / 400) = 1.1 points) either side of the nominal 95%. Measured: 96.0% (384
/// of 400; R 193, x0.Vc 191 of 200), standard error 1.0 point.
#[test]
fn wald_intervals_hold_the_truth_95_percent_of_the_time() {
    let scratch = Scratch::new("coverage");
    let template = rc_template(0.01, "log");
    let truth = [("R", 1000.0), ("x0.Vc", 0.2)];
    let mut held = [0usize; 2];
    let realisations = 200;
    for seed in 1..=realisations {
        let problem = common::synthesize(&scratch, "rc", &template, "times = { stop = 3.0, step = 0.1 }", &truth, &[], seed);
        let run = common::fit_with(&problem, 1);
        for (k, (name, value)) in truth.iter().enumerate() {
            let u = common::parameter(&run, name);
            held[k] += (u.ci95[0] <= *value && *value <= u.ci95[1]) as usize;
        }
    }
    let coverage = (held[0] + held[1]) as f64 / (2 * realisations) as f64;
    eprintln!("Wald coverage of the truth: {coverage} (R {}, x0.Vc {} of {realisations})", held[0], held[1]);
    assert!((0.92..=0.98).contains(&coverage), "coverage {coverage}, held {held:?}");
}

/// ex4 (DC motor drive, Km and R from 301 samples): nearly linear in its parameters at its noise
/// level, so the bootstrap SDs are the Wald SEs up to the Monte Carlo error of an SD from 200
/// refits (relative SE 1/sqrt(2 * 199) = 5%): within 15%, three of those. The pooled coverage
/// of the refits' Wald intervals must be inside its binomial band, and the run reproducible for a
/// given seed. Measured (seed 1): SD/SE 0.984 (Km), 0.993 (R); coverage 95.0% +- 1.1.
#[test]
fn bootstrap_of_ex4_agrees_with_the_wald_standard_errors() {
    let problem = common::shipped("ex4");
    let settings = Settings::new(200, 1).expect("valid");
    let clock = std::time::Instant::now();
    let (run, b, wall_s) = fit::bootstrap(&problem, Overrides::default(), settings, &common::quiet, &common::quiet).expect("bootstraps");
    eprintln!("ex4 bootstrap: fit {:.2} s, 200 refits {wall_s:.2} s, total {:.2} s", run.wall_s, clock.elapsed().as_secs_f64());
    assert_eq!((b.finished, b.failed, b.interrupted), (200, 0, false));
    for p in &b.parameters {
        let ratio = p.sd / p.std_error;
        eprintln!("  {}: SD/SE {ratio:.3}, bias {:.3e} ({:.3} SE), Wald coverage {}", p.name, p.bias, p.bias / p.std_error, p.coverage);
        assert!((ratio - 1.0).abs() < 0.15, "{}: bootstrap SD {} against Wald SE {}", p.name, p.sd, p.std_error);
        // The bias of a nearly linear fit is far below its SE; 4 SE/sqrt(200) is the Monte Carlo
        // error of the mean.
        assert!(p.bias.abs() < 4.0 * p.std_error / 200f64.sqrt(), "{}: bias {}", p.name, p.bias);
    }
    let c = b.coverage;
    eprintln!("  coverage {} +- {} over {} trials, band {:?}", c.fraction, c.std_error, c.trials, c.band);
    assert!(c.inside_band(), "{c:?}");
    // The same seed on one thread gives the same refits, bit for bit.
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a pool");
    let again = pool.install(|| fit::bootstrap(&problem, Overrides::default(), settings, &common::quiet, &common::quiet)).expect("bootstraps").1;
    let estimates = |b: &ident::estimate::bootstrap::Bootstrap| b.refits.iter().map(|(_, r)| r.p.clone()).collect::<Vec<_>>();
    assert_eq!(estimates(&b), estimates(&again), "the same seed gives the same refits whatever the thread count");
}

/// A problem nonlinear in its parameter: the start of the charge curve, Vc = 1 - exp(-t/(R C))
/// for t up to 0.2 R C (21 samples, sigma 0.07 V, R = 1000 ohm on a linear scale, x0.Vc fixed
/// at 0). There Vc is close to k t with the rate k = 1/(R C) (the quadratic term is at most 10%
/// of it), so the data fix k about linearly and symmetrically, and R = 1/(k C) inherits the
/// reciprocal's skew: a longer upper tail. With relative half-width h = 1.96 SE/R (the same for
/// k and R to first order), k's symmetric interval maps to an R interval of asymmetry
/// (1 + h)/(1 - h), while the Wald interval on the linear scale is symmetric (asymmetry 1). The
/// bootstrap percentile interval must show the skew: its excess over 1 between half and 1.5
/// times the reciprocal's. Measured (data seed 4, 400 refits, seed 2): R = 918 ohm, h = 0.278,
/// predicted 1.77, bootstrap 1.88.
#[test]
fn bootstrap_interval_is_skewed_where_wald_is_symmetric() {
    let scratch = Scratch::new("skew");
    let template = rc_template(0.07, "lin").replace(
        "[[parameters]]\nname = \"x0.Vc\"\ninitial = 0.0\nlower = -1.0\nupper = 1.0\n",
        "",
    );
    let problem = common::synthesize(&scratch, "rc", &template, "times = { stop = 0.2, step = 0.01 }", &[("R", 1000.0)], &[], 4);
    let settings = Settings::new(400, 2).expect("valid");
    let (_, b, _) = fit::bootstrap(&problem, Overrides::default(), settings, &common::quiet, &common::quiet).expect("bootstraps");
    let p = &b.parameters[0];
    let wald = asymmetry(p.estimate, p.ci95);
    let boot = asymmetry(p.estimate, p.percentile95);
    let h = 1.959964 * p.std_error / p.estimate;
    let predicted = (1.0 + h) / (1.0 - h);
    eprintln!("R = {}: h {h:.3}, Wald asymmetry {wald:.3}, bootstrap {boot:.3}, reciprocal predicts {predicted:.3}", p.estimate);
    assert!((wald - 1.0).abs() < 1e-9, "a linear-scale Wald interval is symmetric: {wald}");
    assert!(boot - 1.0 > 0.5 * (predicted - 1.0) && boot - 1.0 < 1.5 * (predicted - 1.0), "bootstrap asymmetry {boot}, predicted {predicted}");
}

/// The noise models of the other losses: with sigma "estimate" (l2) the datasets get the
/// estimated noise level, and with l1 Laplace noise of scale sigma. The rc charge curve of the
/// coverage test, 400 refits each. With an estimated sigma the bootstrap SDs (of sigma.Vc too)
/// match the Wald SEs within 20%: the Monte Carlo error of an SD from 400 refits is 3.5%, and the estimated noise
/// level's own spread (relative SE 1/sqrt(2 * 31) = 13% from 31 samples) enters the refits but
/// not the Wald SE at the one estimate. With l1 the Wald SE is the asymptotic least-absolute-
/// deviation covariance, which finite samples approach from above: on 31 samples the refits
/// spread wider than it (SD/SE above 1, below 1.5), on 301 samples within 20% of it, and closer
/// than on 31. Measured: estimated sigma SD/SE 0.997 (R), 0.986 (x0.Vc), 1.035 (sigma.Vc), pooled
/// coverage 94.1% +- 0.8 (sigma.Vc's own 91%);
/// l1 on 31 samples 1.21, 1.29, coverage 87.8% +- 1.2 (the Wald intervals under-cover); l1 on
/// 301 samples 1.09, 1.08, coverage 92.4% +- 0.9.
#[test]
fn bootstrap_with_an_estimated_sigma_and_with_the_laplace_loss() {
    let scratch = Scratch::new("noise-models");
    let truth = [("R", 1000.0), ("x0.Vc", 0.2)];
    let grid = "times = { stop = 3.0, step = 0.1 }";
    let estimated = rc_template(0.01, "log").replace("sigma = 0.01", "sigma = \"estimate\"");
    let l1 = rc_template(0.01, "log").replace("[fit]\n", "[fit]\nloss = \"l1\"\n");
    let mut l1_ratios = Vec::new();
    for (name, template, grid) in [("estimated-sigma", estimated, grid), ("l1", l1.clone(), grid), ("l1-301", l1, "times = { stop = 3.0, step = 0.01 }")] {
        let problem = common::synthesize(&scratch, name, &template, grid, &truth, &[("Vc", 0.01)], 3);
        let (_, b, _) = fit::bootstrap(&problem, Overrides::default(), Settings::new(400, 7).expect("valid"), &common::quiet, &common::quiet)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(b.noise.name(), if name.starts_with("l1") { "Laplace" } else { "Gaussian" });
        assert_eq!(b.failed, 0, "{name}: {:?}", b.failures.first());
        // The estimated noise level has its row after the model parameters.
        let names: Vec<&str> = b.parameters.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, if name == "estimated-sigma" { vec!["R", "x0.Vc", "sigma.Vc"] } else { vec!["R", "x0.Vc"] });
        assert_eq!(b.coverage.trials, 2 * b.refits.len(), "the pooled coverage is over the model parameters");
        for p in &b.parameters {
            let ratio = p.sd / p.std_error;
            eprintln!("{name} {}: SD/SE {ratio:.3}, coverage {}", p.name, p.coverage);
            if name == "l1" {
                assert!(ratio > 1.0 && ratio < 1.5, "{name} {}: SD/SE {ratio}", p.name);
                l1_ratios.push(ratio);
            } else {
                assert!((ratio - 1.0).abs() < 0.2, "{name} {}: bootstrap SD {} against Wald SE {}", p.name, p.sd, p.std_error);
            }
            if name == "l1-301" {
                let k = b.parameters.iter().position(|q| q.name == p.name).unwrap_or(0);
                assert!(ratio < l1_ratios[k], "{}: SD/SE {ratio} on 301 samples against {} on 31", p.name, l1_ratios[k]);
            }
        }
        eprintln!("{name}: pooled coverage {} +- {}", b.coverage.fraction, b.coverage.std_error);
    }
}
