//! The warm-up phase (src/estimate/mod.rs, src/objective/mod.rs): each start's first iterations
//! integrate at rtol 1e-5 instead of the problem's 1e-8. On every shipped problem the fit with the
//! warm-up must end where the fit without it ends, to a small fraction of a standard error, and
//! must spend fewer integrator steps; `[fit] warm_up = false` turns it off.

mod common;

use common::{fit_with, load, shipped_problems};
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
        assert!(problem.fit.warm_up, "{}: the warm-up is on by default", problem.name);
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
