//! The adjoint gradient against forward sensitivities and finite differences (`ident::gradcheck`)
//! on every shipped problem with both integrators, and on the variants the adjoint must handle:
//! estimated initial states and noise levels, l1 and huber losses, several experiments sharing
//! parameters, the radiating nozzle (an implicitly defined surface temperature), the nozzle's
//! ramp kink (a breakpoint the sweep must cross), and L-BFGS on the adjoint reaching LM's
//! optimum.
//!
//! Tolerances are gradcheck's own, derived from rtol (see `gradcheck`): forward and adjoint are
//! each exact derivatives of solves at rtol, so they agree to about the integration error, and
//! the extrapolated differences to about rtol^(4/5).

mod common;

use common::{root, shipped, shipped_problems, Scratch};
use ident::fit::{self, Overrides};
use ident::gradcheck;
use ident::ode::Method;
use ident::problem::{GradientKind, IntegratorChoice, Problem};

fn check_problem(problem: &Problem, what: &str) -> gradcheck::GradientCheck {
    let c = gradcheck::check(problem, 1).unwrap_or_else(|e| panic!("{what}: {e}"));
    eprintln!(
        "{what}: forward-adjoint {:.2e}, forward-fd {:.2e}, adjoint-fd {:.2e} (tolerances {:.1e}, {:.1e}); {} backward steps",
        c.forward_adjoint, c.forward_fd, c.adjoint_fd, c.tol_exact, c.tol_fd, c.adjoint_work.steps
    );
    assert!(c.ok(), "{what}: {:?} disagree: {c:?}", c.disagreeing());
    c
}

/// Whether the stiffness analysis at the initial values calls any experiment stiff.
fn stiff(problem: &Problem) -> bool {
    let layout = ident::objective::Layout::new(problem);
    let theta: Vec<f64> = problem.estimated().iter().map(|q| q.initial).collect();
    problem.experiments.iter().any(|exp| {
        let (p, x0) = layout.apply(exp, &theta);
        ident::objective::analyse(problem, exp, &p, &x0).is_ok_and(|a| a.stiff)
    })
}

/// Every shipped problem with each integrator, the explicit method on the stiff ones included:
/// ex4's electrical pole at -1e5 1/s takes dopri5 about 9e5 steps at its stability limit, where
/// the discrete adjoint (the step propagators' product, transposed, with the steps frozen)
/// overflows; the continuous adjoint with its own error control replaces it there, and must
/// agree to the same tolerances.
#[test]
fn adjoint_matches_forward_and_finite_differences_on_every_shipped_problem() {
    let mut continuous = Vec::new();
    for path in shipped_problems() {
        for method in Method::ALL {
            let mut problem = common::load(&path);
            problem.solver.integrator = IntegratorChoice::Method(method);
            let c = check_problem(&problem, &format!("{} with {}", problem.name, method.name()));
            assert!(c.adjoint_work.steps > c.solve_work.steps);
            if c.adjoint_continuous {
                // Only the explicit method on a stiff problem needs the continuous adjoint.
                assert!(method == Method::Dopri5 && stiff(&problem), "{} with {}", problem.name, method.name());
                continuous.push(problem.name.clone());
            }
        }
    }
    // ex4 and its written twin, at dopri5's stability limit, did need it.
    assert_eq!(continuous, ["ex4-equations", "ex4"], "continuous adjoint used on {continuous:?}");
}

/// A shipped problem's text with its data path made absolute, so that a variant can live in a
/// scratch folder.
fn variant(name: &str, edit: impl Fn(String) -> String) -> String {
    let text = std::fs::read_to_string(root().join("problems").join(format!("{name}.toml"))).unwrap();
    let datasets = root().join("datasets");
    edit(text.replace("\"../datasets/", &format!("\"{}/", datasets.display())))
}

/// Drops a problem's `[expect]` table (a variant estimates other things).
fn without_expect(text: String) -> String {
    match text.find("[expect]") {
        Some(i) => text[..i].to_string(),
        None => text,
    }
}

fn check_variant(scratch: &Scratch, name: &str, text: &str) -> gradcheck::GradientCheck {
    for method in Method::ALL {
        let mut problem = scratch.problem(&format!("{name}.toml"), text);
        problem.solver.integrator = IntegratorChoice::Method(method);
        check_problem(&problem, &format!("{name} with {}", method.name()));
    }
    check_problem(&scratch.problem(&format!("{name}.toml"), text), name)
}

#[test]
fn estimated_initial_state_and_noise_level() {
    let scratch = Scratch::new("adjoint-x0");
    let text = variant("ex2", |t| {
        without_expect(t).replace(
            "[[experiments]]",
            "[[parameters]]\nname = \"x0.Vc\"\ninitial = 0.9\nlower = 0.5\nupper = 1.5\n\n[[experiments]]",
        )
    });
    let c = check_variant(&scratch, "ex2-x0", &text);
    assert_eq!(c.parameters, ["R1", "L", "x0.Vc"]);
    // The initial state's gradient is the adjoint state at t0: far from zero at x0.Vc = 0.9
    // against data that start at 1 V.
    assert!(c.adjoint.values[2].abs() > 1e-3 * c.adjoint.values.iter().fold(0.0f64, |m, v| m.max(v.abs())));

    let text = variant("ex1", |t| without_expect(t).replacen("sigma = 0.002", "sigma = \"estimate\"", 1));
    check_variant(&scratch, "ex1-sigma", &text);
}

#[test]
fn l1_and_huber_losses() {
    let scratch = Scratch::new("adjoint-loss");
    for loss in ["l1", "huber"] {
        let text = variant("ex3", |t| t.replace("[fit]\n", &format!("[fit]\nloss = \"{loss}\"\n")));
        check_variant(&scratch, &format!("ex3-{loss}"), &text);
    }
}

/// Two experiments share the estimated parameters (the second with a hotter firing): the
/// gradient is the sum of both sweeps.
#[test]
fn several_experiments() {
    let scratch = Scratch::new("adjoint-experiments");
    let text = variant("ex3", |t| {
        let start = t.find("[[experiments]]").unwrap();
        let end = t.find("[solver]").unwrap();
        let second = t[start..end].replace("name = \"firing\"", "name = \"hotter\"\nconstants = { T_fire = 1400.0 }");
        format!("{}{}{}", &t[..end], second, &t[end..])
    });
    let problem = scratch.problem("ex3-two.toml", &text);
    assert_eq!(problem.experiments.len(), 2);
    check_variant(&scratch, "ex3-two", &text);
}

/// The radiating outer surface (Ts the root of a quartic balance, differentiated implicitly),
/// its emissivity estimated, with the ramp's kink at t1 = 1 s inside the span.
#[test]
fn radiating_nozzle_across_the_ramp_kink() {
    let scratch = Scratch::new("adjoint-radiation");
    let text = variant("ex3-2node", |t| {
        without_expect(t).replace("outer = \"fixed\"", "outer = \"radiation\"").replace(
            "[[experiments]]",
            "[[parameters]]\nname = \"eps\"\ninitial = 0.6\nlower = 0.05\nupper = 1.0\n\n[[experiments]]",
        )
    });
    let problem = scratch.problem("ex3-radiation.toml", &text);
    let p = problem.parameter_values();
    assert!(problem.experiments[0].model.breakpoints(&p).iter().any(|&b| b > 0.0 && b < 60.0));
    check_variant(&scratch, "ex3-radiation", &text);
}

/// L-BFGS on the adjoint gradient ends where LM on forward sensitivities does, on ex2 (2
/// parameters; LM's minimum is reached to its 1e-10 objective tolerance, L-BFGS stops at a
/// relative reduction of 1e-10 too, so the objectives agree to about 1e-8 and the estimates to
/// a small fraction of their standard errors).
#[test]
fn lbfgs_on_the_adjoint_reaches_the_lm_optimum() {
    let problem = shipped("ex2");
    let lm = fit::fit(&problem, Overrides { starts: Some(4), ..Overrides::default() }, &common::quiet).unwrap();
    let adjoint = fit::fit(&problem, Overrides { starts: Some(4), gradient: Some(GradientKind::Adjoint), ..Overrides::default() }, &common::quiet)
        .unwrap();
    assert_eq!(adjoint.optimiser.method, ident::estimate::Method::Lbfgs);
    let (a, b) = (lm.estimate.best.objective, adjoint.estimate.best.objective);
    assert!((a - b).abs() <= 1e-8 * a, "objectives {a} and {b}");
    for (q, (x, y)) in lm.estimate.uncertainty.parameters.iter().zip(lm.estimate.best.p.iter().zip(&adjoint.estimate.best.p)) {
        assert!((x - y).abs() <= 1e-3 * q.std_error, "{}: {x} vs {y} (SE {})", q.name, q.std_error);
    }
    // The uncertainty at the L-BFGS estimate comes from the Jacobian formed there.
    for (x, y) in lm.estimate.uncertainty.parameters.iter().zip(&adjoint.estimate.uncertainty.parameters) {
        assert!((x.std_error - y.std_error).abs() <= 1e-3 * x.std_error, "{}: SE {} vs {}", x.name, x.std_error, y.std_error);
    }
}

#[test]
fn method_lm_with_the_adjoint_is_refused_naming_the_key() {
    let scratch = Scratch::new("adjoint-lm");
    let text = variant("ex2", |t| t.replace("[fit]\n", "[fit]\nmethod = \"lm\"\ngradient = \"adjoint\"\n"));
    let path = scratch.write("ex2-lm.toml", &text);
    let e = Problem::load(&path).expect_err("lm with the adjoint");
    let message = e.to_string();
    assert!(message.contains("fit.gradient") && message.contains("lbfgs"), "{message}");
}
