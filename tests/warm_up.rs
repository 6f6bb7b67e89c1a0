//! The warm-up phase (src/estimate/mod.rs, src/objective/mod.rs): each start's first iterations
//! integrate at rtol 1e-5 instead of the problem's 1e-8. On every shipped problem that keeps it on, the fit with the
//! warm-up must end where the fit without it ends, to a small fraction of a standard error, and
//! must spend fewer integrator steps; `[fit] warm_up = false` turns it off; and the twin's
//! tolerance follows the problem's.

mod common;

use common::{fit_with, load, shipped_problems, Scratch, CHARGE_CSV, RC_BASE};
use ident::fit::FitRun;

/// Starts per fit: the problem's first start plus three from the design, enough to leave the
/// neighbourhood of the initial values on every problem.
const STARTS: usize = 4;

fn steps(run: &FitRun) -> usize {
    run.work.steps
}

#[test]
fn warm_up_reaches_the_same_estimates_with_fewer_steps_on_every_shipped_problem() {
    for path in shipped_problems() {
        let mut problem = load(&path);
        // A problem may turn the warm-up off where it does not pay (ex3-field, whose file says why).
        if !problem.fit.warm_up {
            continue;
        }
        let warm = fit_with(&problem, STARTS);
        problem.fit.warm_up = false;
        let full = fit_with(&problem, STARTS);

        // The warm-up's tolerance: 1e3 times the problem's rtol and atol, capped at rtol 1e-5.
        let w = warm.warm_up.unwrap_or_else(|| panic!("{}: no warm-up", problem.name));
        assert_eq!(w.rtol, (1e3 * problem.solver.rtol).min(1e-5), "{}", problem.name);
        assert!((w.atol / problem.solver.atol - w.rtol / problem.solver.rtol).abs() < 1e-9 * w.rtol / problem.solver.rtol);
        assert!(full.warm_up.is_none());
        assert_eq!(full.estimate.warm_up_counters.iterations, 0);

        // Both end on the full model's minimum, where LM stops at a relative objective change of
        // 1e-10: a thousandth of a standard error is far above that agreement and far below any
        // shift the warm-up's 1e-5 integrations would cause if they were reported.
        for (a, b) in warm.estimate.uncertainty.parameters.iter().zip(&full.estimate.uncertainty.parameters) {
            assert!(
                (a.estimate - b.estimate).abs() <= 1e-3 * b.std_error,
                "{} {}: {} with the warm-up, {} without (SE {})",
                problem.name,
                a.name,
                a.estimate,
                b.estimate,
                b.std_error
            );
        }
        let (fw, ff) = (warm.estimate.best.objective, full.estimate.best.objective);
        assert!((fw - ff).abs() <= 1e-8 * ff.abs().max(1.0), "{}: objective {fw} vs {ff}", problem.name);
        assert_eq!(warm.estimate.multistart.best_hits, full.estimate.multistart.best_hits, "{}", problem.name);

        // Fewer steps in all; most of the iterations on the cheap twin.
        assert!(steps(&warm) < steps(&full), "{}: {} steps with the warm-up, {} without", problem.name, steps(&warm), steps(&full));
        let wc = warm.estimate.warm_up_counters;
        assert!(wc.iterations > 0 && wc.iterations <= warm.estimate.counters.iterations, "{}", problem.name);
        assert!(w.work.steps > 0 && w.work.steps < steps(&warm), "{}", problem.name);
    }
}

/// The twin's tolerance for other problem tolerances: 1e3 times looser, capped at rtol 1e-5, and
/// none at all when the problem's rtol is already 1e-5 or looser. The fit is the same either way.
#[test]
fn warm_up_tolerance_follows_the_problems_and_is_skipped_when_already_loose() {
    let scratch = Scratch::new("warm-up");
    scratch.write("charge.csv", CHARGE_CSV);
    for (rtol, atol, twin) in [(1e-10, 1e-12, Some((1e-7, 1e-9))), (1e-7, 1e-9, Some((1e-5, 1e-7))), (1e-5, 1e-7, None), (1e-4, 1e-6, None)] {
        let text = format!("{RC_BASE}\n[solver]\nrtol = {rtol:e}\natol = {atol:e}\n");
        let problem = scratch.problem("rc.toml", &text);
        let run = fit_with(&problem, 2);
        match (run.warm_up, twin) {
            (Some(w), Some((r, a))) => {
                assert!((w.rtol - r).abs() <= 1e-9 * r && (w.atol - a).abs() <= 1e-9 * a, "rtol {rtol}: twin at {} / {}", w.rtol, w.atol);
                assert!(run.estimate.warm_up_counters.iterations > 0, "rtol {rtol}");
            }
            (None, None) => assert_eq!(run.estimate.warm_up_counters.iterations, 0, "rtol {rtol}"),
            (got, want) => panic!("rtol {rtol}: twin {:?}, expected {want:?}", got.map(|w| (w.rtol, w.atol))),
        }
        assert!(run.estimate.best.converged, "rtol {rtol}");
    }
}
