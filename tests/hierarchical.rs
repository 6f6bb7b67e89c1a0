//! Noise sigmas with a closed-form optimum (hierarchical optimisation): which parameters of the
//! shipped benchmark problems qualify, that the closed form is the likelihood's minimum in
//! each of them (against finite differences of the objective), and that a fit with them taken
//! out of the optimiser's vector reaches the joint fit's optimum in fewer iterations.

use std::path::Path;

use ident::estimate::{self, Evaluation, EvaluationError, ResidualModel};
use ident::objective::{Differentiation, ProblemResiduals};
use ident::problem::Problem;

fn load(name: &str) -> Problem {
    let yaml = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("problems/petab/{name}/{name}.yaml"));
    Problem::load(&yaml).unwrap()
}

fn inner_names(problem: &Problem, model: &ProblemResiduals) -> Vec<String> {
    let estimated = problem.estimated();
    model.inner_parameters().into_iter().map(|j| estimated[j].name.clone()).collect()
}

/// Boehm's three sd_* are each an observable's whole sigma; Elowitz's `sigma` is, while its
/// `background` and `scale` are observable parameters (in the log10-transformed observable,
/// no closed form) and so stay with the optimiser; Brannmark's four sigma* are, its scaling
/// factors (observable parameters) are not.
#[test]
fn the_sigmas_of_the_benchmark_problems_are_inner_parameters() {
    let cases: [(&str, &[&str]); 3] = [
        ("Boehm_JProteomeRes2014", &["sd_pSTAT5A_rel", "sd_pSTAT5B_rel", "sd_rSTAT5A_rel"]),
        ("Elowitz_Nature2000", &["sigma"]),
        ("Brannmark_JBC2010", &["sigmaY1TimR", "sigmaY2Step", "sigmaY2TimR", "sigmaYDosR"]),
    ];
    for (name, expected) in cases {
        let problem = load(name);
        let (model, _, _) = ident::fit::residuals(&problem, Differentiation::Forward).unwrap();
        let mut found = inner_names(&problem, &model);
        found.sort();
        assert_eq!(found, expected.iter().map(|s| s.to_string()).collect::<Vec<_>>(), "{name}");
    }
}

/// From Boehm's nominal point with each sigma three times too large, the evaluation sets each
/// sigma where the objective (its sum of squares, 2 (-ln L) + const) is stationary in it: the
/// central difference of the objective in that sigma, relative step 1e-4, is zero up to its
/// truncation error (a third derivative times h^2, about 1e-8 of the curvature term), and both
/// neighbours lie above. The outer parameters are left where they were.
#[test]
fn the_closed_form_sigma_is_the_objectives_minimum() {
    let problem = load("Boehm_JProteomeRes2014");
    let (model, _, _) = ident::fit::residuals(&problem, Differentiation::Forward).unwrap();
    let estimated = problem.estimated();
    let inner = model.inner_parameters();
    let mut theta: Vec<f64> = estimated.iter().map(|q| q.initial).collect();
    for &j in &inner {
        theta[j] *= 3.0;
    }
    let bounds: Vec<(f64, f64)> = inner.iter().map(|&j| (estimated[j].lower.unwrap(), estimated[j].upper.unwrap())).collect();
    let (at, e) = model.evaluate_inner_optimal(&theta, &bounds, false).unwrap();
    let objective = |p: &[f64]| model.evaluate(p, false).unwrap().residuals.norm_squared();
    assert!((e.residuals.norm_squared() - objective(&at)).abs() <= 1e-9 * objective(&at));
    for (j, (&a, &t)) in at.iter().zip(&theta).enumerate() {
        if !inner.contains(&j) {
            assert_eq!(a, t, "{}", estimated[j].name);
        }
    }
    for &j in &inner {
        let s = at[j];
        let h = 1e-4 * s;
        let (mut up, mut down) = (at.clone(), at.clone());
        up[j] += h;
        down[j] -= h;
        let (f0, fu, fd) = (objective(&at), objective(&up), objective(&down));
        // The curvature term: F(s +- h) - F(s) = F'' h^2 / 2, F'' = 4 n / s^2 at the optimum.
        let curvature = (fu + fd - 2.0 * f0) / (h * h);
        assert!(curvature > 0.0 && fu > f0 && fd > f0, "{}: {fd} {f0} {fu}", estimated[j].name);
        let slope = (fu - fd) / (2.0 * h);
        assert!(slope.abs() <= 1e-6 * curvature * s, "{}: slope {slope}, curvature {curvature}", estimated[j].name);
    }
}

/// The model with its inner parameters hidden: the estimator iterates on every parameter.
struct Joint<'a>(&'a ProblemResiduals<'a>);

impl ResidualModel for Joint<'_> {
    fn n_params(&self) -> usize {
        self.0.n_params()
    }
    fn n_residuals(&self) -> usize {
        self.0.n_residuals()
    }
    fn jacobian_with_residuals(&self) -> bool {
        self.0.jacobian_with_residuals()
    }
    fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError> {
        self.0.evaluate(p, jacobian)
    }
}

/// Boehm from its nominal point, one start: the hierarchical fit ends where the joint one does.
/// Both stop at a relative objective change of 1e-10 of F (about 5e3, so 5e-7 in F = 2 (-ln L)
/// + const), which leaves a parameter within sqrt(5e-7) ~ 1e-3 standard errors of the
/// minimum; 0.01 standard errors allows a few such steps. The hierarchical fit needs no more LM
/// iterations: J'J gives the joint iteration's sigmas half their curvature (the error-model
/// residual's own curvature supplies the rest), which LM's secant term now recovers, so that
/// both take 8 here.
#[test]
fn hierarchical_and_joint_fits_reach_the_same_optimum() {
    let problem = load("Boehm_JProteomeRes2014");
    let (model, _, _) = ident::fit::residuals(&problem, Differentiation::Forward).unwrap();
    let config = ident::fit::configuration(&problem, &model, 1, 1).unwrap();
    let quiet = |_: usize| {};
    let hierarchical = estimate::estimate(&model, &config, &quiet).unwrap();
    let joint = estimate::estimate(&Joint(&model), &config, &quiet).unwrap();
    for (i, q) in hierarchical.uncertainty.parameters.iter().enumerate() {
        let (a, b) = (hierarchical.best.p[i], joint.best.p[i]);
        let (ta, tb) = (hierarchical.best.theta[i], joint.best.theta[i]);
        assert!((ta - tb).abs() <= 0.01 * q.std_error_theta || a == b, "{}: {a} vs {b} (se {})", q.name, q.std_error);
    }
    assert!((hierarchical.best.objective - joint.best.objective).abs() <= 1e-9 * joint.best.objective);
    assert!(
        hierarchical.counters.iterations <= joint.counters.iterations,
        "{} vs {} iterations",
        hierarchical.counters.iterations,
        joint.counters.iterations
    );
}

/// Boehm with only its sigmas estimated: nothing is left for LM to iterate on once they are
/// taken out, so the fit iterates on them jointly and ends at their closed form. LM stops at a
/// relative objective change of 1e-10 of F (about 5e3), so F ends within about 1e-6 of its
/// minimum; with F'' = 4 n / s^2 in each sigma (n = 16 cells) that is sqrt(1e-6 / 64) ~ 1.3e-4
/// of s, and 1e-3 allows several such steps.
#[test]
fn a_fit_of_the_sigmas_alone_ends_at_their_closed_form() {
    let mut problem = load("Boehm_JProteomeRes2014");
    for q in problem.parameters.iter_mut().filter(|q| q.estimate && !q.name.starts_with("sd_")) {
        q.estimate = false;
    }
    let (model, _, _) = ident::fit::residuals(&problem, Differentiation::Forward).unwrap();
    assert_eq!(model.inner_parameters(), vec![0, 1, 2]);
    let config = ident::fit::configuration(&problem, &model, 1, 1).unwrap();
    let fit = estimate::estimate(&model, &config, &|_: usize| {}).unwrap();
    let estimated = problem.estimated();
    let bounds: Vec<(f64, f64)> = estimated.iter().map(|q| (q.lower.unwrap(), q.upper.unwrap())).collect();
    let start: Vec<f64> = estimated.iter().map(|q| q.initial).collect();
    let (closed, _) = model.evaluate_inner_optimal(&start, &bounds, false).unwrap();
    for (j, (&a, &b)) in fit.best.p.iter().zip(&closed).enumerate() {
        assert!((a - b).abs() <= 1e-3 * b, "{}: {a} vs {b}", estimated[j].name);
    }
}

/// An evaluation at the inner optimum names, for LM's model of the profiled curvature, the rows
/// of every sigma it set inside its bounds: Boehm's three sigmas, 16 normal cells each, the
/// rows of one observable apiece. A sigma held at a bound (here a box of one value, far from
/// its optimum) is a fixed sigma there, and its rows are not named.
#[test]
fn evaluations_name_the_rows_of_the_sigmas_set_inside_their_bounds() {
    let problem = load("Boehm_JProteomeRes2014");
    let (model, _, _) = ident::fit::residuals(&problem, Differentiation::Forward).unwrap();
    let estimated = problem.estimated();
    let start: Vec<f64> = estimated.iter().map(|q| q.initial).collect();
    let mut bounds: Vec<(f64, f64)> =
        model.inner_parameters().iter().map(|&j| (estimated[j].lower.unwrap(), estimated[j].upper.unwrap())).collect();
    let (_, e) = model.evaluate_inner_optimal(&start, &bounds, true).unwrap();
    assert_eq!(e.profiled.len(), 3);
    let mut rows: Vec<usize> = e.profiled.concat();
    rows.sort_unstable();
    rows.dedup();
    assert_eq!(rows.len(), 48, "the groups are disjoint and cover every cell");
    assert!(e.profiled.iter().all(|g| g.len() == 16));
    bounds[1] = (1e3, 1e3);
    let (at, e) = model.evaluate_inner_optimal(&start, &bounds, false).unwrap();
    assert_eq!(at[model.inner_parameters()[1]], 1e3);
    assert_eq!(e.profiled.len(), 2);
}
