//! Behaviour of `simulate` against closed forms, finite differences and an independent method.

use super::test_problems::{blow_up, heat, lotka_volterra, logistic, pulse, ramp, van_der_pol, Heat, Pulse, Ramp};
use super::*;
use crate::model::{rc_circuit, Constants, Options};

fn problem<'a>(model: &'a dyn Model, p: &'a [f64], x0: &'a [f64], t_out: &'a [f64]) -> OdeProblem<'a> {
    OdeProblem { model, p, t0: 0.0, x0, t_out, sensitivities: None }
}

fn options(rtol: f64, atol: f64) -> SolverOptions {
    SolverOptions { rtol, atol, ..SolverOptions::default() }
}

fn linspace(a: f64, b: f64, k: usize) -> Vec<f64> {
    (1..=k).map(|i| a + (b - a) * i as f64 / k as f64).collect()
}

/// RC circuit, Vc(t) = V0 + (Vc0 - V0) e^(-t/RC), and its derivatives:
/// dVc/dR = (Vc0 - V0) e^(-t/RC) t C / (RC)^2, dVc/dC likewise with R, dVc/dVc0 = e^(-t/RC).
/// Both methods carry the 5th-order solution (local extrapolation) under an error estimate of
/// order 4, and the problem is contractive, so the global error stays within a few local
/// tolerances: 10 rtol relative is the bound asked of them. atol is tiny so the control is
/// purely relative (Vc starts at 0, so the samples begin at t = 0.1 where Vc = 0.095).
#[test]
fn rc_circuit_matches_its_closed_form_with_sensitivities() {
    let model = rc_circuit::build(&Options::new(), &Constants::new()).unwrap();
    let (r, c, v0, vc0) = (50.0, 2e-2, 1.0, 0.0);
    let tau = r * c;
    let p = [r, c];
    let x0 = [vc0];
    let t_out = linspace(0.0, 5.0, 50);
    let seeds = SensitivitySeeds {
        s0: vec![vec![0.0], vec![0.0], vec![1.0]],
        dp: vec![vec![1.0, 0.0], vec![0.0, 1.0], vec![0.0, 0.0]],
    };
    for method in Method::ALL {
        for rtol in [1e-6, 1e-9] {
            let prob = OdeProblem { sensitivities: Some(&seeds), ..problem(model.as_ref(), &p, &x0, &t_out) };
            let traj = simulate(&prob, method, &options(rtol, 1e-16)).unwrap();
            let mut worst = [0.0f64; 4];
            for (k, &t) in t_out.iter().enumerate() {
                let e = (-t / tau).exp();
                let exact = [
                    v0 + (vc0 - v0) * e,
                    (vc0 - v0) * e * t * c / (tau * tau),
                    (vc0 - v0) * e * t * r / (tau * tau),
                    e,
                ];
                let got = [traj.state(k)[0], traj.sensitivity(k, 0)[0], traj.sensitivity(k, 1)[0], traj.sensitivity(k, 2)[0]];
                for q in 0..4 {
                    worst[q] = worst[q].max((got[q] - exact[q]).abs() / exact[q].abs());
                }
            }
            println!("{method:?} rtol {rtol:e}: rel errors Vc {:.2e} dR {:.2e} dC {:.2e} dVc0 {:.2e}; {:?}", worst[0], worst[1], worst[2], worst[3], traj.stats);
            for q in 0..4 {
                assert!(worst[q] <= 10.0 * rtol, "{method:?} rtol {rtol}: quantity {q} error {}", worst[q]);
            }
        }
    }
}

/// A sample at t0 gets x0 and s0 exactly, also when it is the only one.
#[test]
fn a_sample_at_t0_gets_the_initial_values() {
    let model = lotka_volterra();
    let p = [1.5, 1.0, 1.0, 3.0];
    let x0 = [1.0, 0.5];
    let seeds = SensitivitySeeds { s0: vec![vec![0.25, -1.0]], dp: vec![vec![0.0; 4]] };
    for t_out in [vec![0.0], vec![0.0, 0.0, 1.0]] {
        for method in Method::ALL {
            let prob = OdeProblem { sensitivities: Some(&seeds), ..problem(model.as_ref(), &p, &x0, &t_out) };
            let traj = simulate(&prob, method, &SolverOptions::default()).unwrap();
            assert_eq!(traj.state(0), &x0);
            assert_eq!(traj.sensitivity(0, 0), &[0.25, -1.0]);
            if t_out.len() > 1 {
                assert_eq!(traj.state(1), &x0);
            }
        }
    }
}

/// A start at rest, f0 at rounding level (y0 = 1 + 1e-15, so ||f0|| is 1e-7 of the error
/// scale), followed by a pulse 0.02 wide that begins with t, sampled only at 1, 5 and 10 when
/// the pulse is long over but its effect is not (y(1) = 1.383): the first step must be
/// short enough to see it. Both methods at rtol 1e-8 on a contractive problem: a few
/// tolerances of global error, 1e-6 relative asked. Stepping over the pulse leaves y at 1,
/// off by a quarter.
#[test]
fn a_pulse_from_rest_is_not_stepped_over() {
    let model = pulse();
    let (a, tau) = (1.0, 0.02);
    let p = [a, tau];
    let x0 = [1.0 + 1e-15];
    let t_out = [1.0, 5.0, 10.0];
    for method in Method::ALL {
        let traj = simulate(&problem(model.as_ref(), &p, &x0, &t_out), method, &options(1e-8, 1e-10)).unwrap();
        for (k, &t) in t_out.iter().enumerate() {
            let exact = Pulse::exact(t, x0[0], a, tau);
            let got = traj.state(k)[0];
            assert!((got - exact).abs() <= 1e-6 * exact, "{method:?} at t = {t}: {got} against {exact}; {:?}", traj.stats);
        }
    }
}

/// Van der Pol with mu = 1000 on [0, 0.5] from (2, 0): a fast transient of time scale 1/3000
/// onto the slow manifold, then slow motion with a stiff eigenvalue near -3000.
/// Reference: Dopri5 at rtol 1e-12, an independent explicit method (stable for h below about
/// 3.3/3000, so it needs some thousands of steps but gets there).
/// Esdirk5 at rtol 1e-6: the slow component y1 must agree to 1e-6 relative at every sample
/// (global error of a few tolerances on a dissipative problem), and both components at the
/// end time to 1e-5 (y2 is the stiff component; its global error is a few tolerances as
/// well). On stiff steps the samples come from the stage extension, which passes y2's step-end
/// error on bounded and has no h^3 order reduction on a component following the slow manifold
/// (`esdirk5::stiff_dense_weights`): y2 to 1e-5, ten tolerances, at every sample. The quintic
/// Hermite on the same steps (`interpolate_stiff`) carries y2's error times the stiffness
/// (3000 x) times h through its slopes f(y): at least ten times worse.
/// Work: Dopri5's step count is bounded below by stability, about
/// 0.5 * 3000 / 3.3 = 450 steps whatever the tolerance, while the implicit method's count
/// follows the accuracy of the slow motion alone; a factor 10 is asserted.
#[test]
fn stiff_van_der_pol_esdirk_matches_reference_with_far_fewer_steps() {
    let model = van_der_pol();
    let p = [1000.0];
    let x0 = [2.0, 0.0];
    let t_out = linspace(0.0, 0.5, 10);
    let prob = problem(model.as_ref(), &p, &x0, &t_out);
    let reference = simulate(&prob, Method::Dopri5, &options(1e-12, 1e-12)).unwrap();
    let esdirk = simulate(&prob, Method::Esdirk5, &options(1e-6, 1e-9)).unwrap();
    let hermite = simulate(&prob, Method::Esdirk5, &SolverOptions { interpolate_stiff: true, ..options(1e-6, 1e-9) }).unwrap();
    let hermite_stiff = (0..t_out.len()).map(|k| (hermite.state(k)[1] - reference.state(k)[1]).abs() / reference.state(k)[1].abs()).fold(0.0, f64::max);
    println!("quintic Hermite on the same steps: y2 {hermite_stiff:.2e}");
    let dopri = simulate(&prob, Method::Dopri5, &options(1e-6, 1e-9)).unwrap();
    println!("reference dopri5 1e-12: {:?}", reference.stats);
    println!("esdirk5 1e-6: {:?}", esdirk.stats);
    println!("dopri5 1e-6: {:?}", dopri.stats);
    let rel = |k: usize, i: usize| {
        let r = reference.state(k)[i];
        (esdirk.state(k)[i] - r).abs() / r.abs()
    };
    let slow = (0..t_out.len()).map(|k| rel(k, 0)).fold(0.0, f64::max);
    let stiff = (0..t_out.len()).map(|k| rel(k, 1)).fold(0.0, f64::max);
    let last = t_out.len() - 1;
    println!("esdirk5 vs reference: y1 {slow:.2e}, y2 {stiff:.2e}, at t = 0.5: {:.2e} {:.2e}", rel(last, 0), rel(last, 1));
    assert!(slow < 1e-6, "{slow}");
    assert!(rel(last, 0) < 1e-5 && rel(last, 1) < 1e-5);
    assert!(stiff < 1e-5, "{stiff}");
    assert!(10.0 * stiff < hermite_stiff, "stage extension {stiff:e}, Hermite {hermite_stiff:e}");
    assert!(10 * esdirk.stats.steps < dopri.stats.steps, "{} vs {}", esdirk.stats.steps, dopri.stats.steps);
}

/// Heat equation on n = 10, 100, 1000 points (stiffest eigenvalue about -4 (n+1)^2, -4e6 for
/// n = 1000), started on its first eigenmode, which decays as exp(lambda t). Accuracy: within
/// 1e-5 of the amplitude 1 at rtol 1e-6 (10 rtol, a dissipative linear problem). Work: the
/// problem is linear, so Newton with the exact J converges in one iteration and J is never
/// refreshed; the number of steps, Jacobians and factorisations must not grow with n (the cost
/// per step grows linearly through the band LU).
#[test]
fn heat_equation_is_accurate_and_its_work_does_not_grow_with_n() {
    let t_out = linspace(0.0, 0.5, 20);
    let mut counts = Vec::new();
    for n in [10, 100, 1000] {
        let model = heat(n);
        let p = [1.0];
        let x0: Vec<f64> = (0..n).map(|i| Heat::mode(n, i)).collect();
        let prob = problem(model.as_ref(), &p, &x0, &t_out);
        let start = std::time::Instant::now();
        let traj = simulate(&prob, Method::Esdirk5, &options(1e-6, 1e-9)).unwrap();
        let elapsed = start.elapsed();
        let lambda = Heat::eigenvalue(n, 1.0);
        let mut worst: f64 = 0.0;
        for (k, &t) in t_out.iter().enumerate() {
            for i in 0..n {
                worst = worst.max((traj.state(k)[i] - (lambda * t).exp() * Heat::mode(n, i)).abs());
            }
        }
        println!("heat n = {n}: max error {worst:.2e}, {:?}, {elapsed:?}", traj.stats);
        assert!(worst < 1e-5, "n = {n}: {worst}");
        counts.push(traj.stats);
    }
    for s in &counts {
        assert!(s.jac_evals <= 2, "{s:?}");
        assert!(s.factorizations <= counts[0].factorizations * 3 / 2 + 2, "{s:?} vs {:?}", counts[0]);
        assert!(s.steps <= counts[0].steps * 3 / 2 + 2, "{s:?} vs {:?}", counts[0]);
    }
}

/// Sensitivities of a nonlinear model against central finite differences of the simulated
/// states. The differences are taken at rtol 1e-12 with a relative step 1e-4: truncation error
/// ~ (1e-4)^2 relative, integration noise ~ 1e-12 / 1e-4 = 1e-8. The sensitivities at rtol
/// 1e-8 carry errors ~ 1e-7. Agreement to 1e-5 of each component's scale (its largest value
/// over the samples) leaves a factor 100.
#[test]
fn sensitivities_match_finite_differences_on_lotka_volterra() {
    let model = lotka_volterra();
    let p = [1.5, 1.0, 1.0, 3.0];
    let x0 = [1.0, 0.5];
    let t_out = linspace(0.0, 6.0, 30);
    // Each parameter, each initial state, and a mixed direction.
    let mut s0 = vec![vec![0.0; 2]; 4];
    let mut dp: Vec<Vec<f64>> = (0..4).map(|k| (0..4).map(|i| if i == k { 1.0 } else { 0.0 }).collect()).collect();
    s0.push(vec![1.0, 0.0]);
    dp.push(vec![0.0; 4]);
    s0.push(vec![0.0, 1.0]);
    dp.push(vec![0.0; 4]);
    s0.push(vec![0.3, -0.2]);
    dp.push(vec![0.5, 0.0, -1.0, 0.25]);
    let seeds = SensitivitySeeds { s0: s0.clone(), dp: dp.clone() };
    for method in Method::ALL {
        let prob = OdeProblem { sensitivities: Some(&seeds), ..problem(model.as_ref(), &p, &x0, &t_out) };
        let traj = simulate(&prob, method, &options(1e-8, 1e-12)).unwrap();
        let mut worst: f64 = 0.0;
        for j in 0..seeds.len() {
            // A step relative to the size of the perturbed quantities.
            let size = p.iter().chain(&x0).fold(0.0f64, |a, v| a.max(v.abs()));
            let eps = 1e-4 * size;
            let shifted = |sign: f64| {
                let pj: Vec<f64> = p.iter().zip(&dp[j]).map(|(a, d)| a + sign * eps * d).collect();
                let xj: Vec<f64> = x0.iter().zip(&s0[j]).map(|(a, d)| a + sign * eps * d).collect();
                let prob = problem(model.as_ref(), &pj, &xj, &t_out);
                simulate(&prob, Method::Dopri5, &options(1e-12, 1e-14)).unwrap()
            };
            let (plus, minus) = (shifted(1.0), shifted(-1.0));
            for i in 0..2 {
                let fd: Vec<f64> = (0..t_out.len()).map(|k| (plus.state(k)[i] - minus.state(k)[i]) / (2.0 * eps)).collect();
                let scale = fd.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                for (k, fdk) in fd.iter().enumerate() {
                    worst = worst.max((traj.sensitivity(k, j)[i] - fdk).abs() / scale);
                }
            }
        }
        println!("{method:?}: sensitivities vs FD, max error {worst:.2e} of scale; {:?}", traj.stats);
        assert!(worst < 1e-5, "{method:?}: {worst}");
    }
}

/// The ramp input's kink at t = 1 is declared as a breakpoint: a step ends exactly on it, the
/// next starts there, and the solution is accurate on both sides (10 rtol relative, as for the
/// RC circuit: the problem is contractive).
#[test]
fn a_breakpoint_is_stepped_onto_exactly() {
    let model = ramp();
    let p = [2.0];
    let x0 = [1.0];
    let t_out = linspace(0.0, 3.0, 30);
    for method in Method::ALL {
        let rtol = 1e-7;
        let opts = SolverOptions { keep_dense: true, ..options(rtol, 1e-14) };
        let traj = simulate(&problem(model.as_ref(), &p, &x0, &t_out), method, &opts).unwrap();
        let mut worst: f64 = 0.0;
        for (k, &t) in t_out.iter().enumerate() {
            let exact = Ramp::exact(t, x0[0], p[0]);
            worst = worst.max((traj.state(k)[0] - exact).abs() / exact.abs());
        }
        println!("{method:?} ramp: max rel error {worst:.2e}, {:?}", traj.stats);
        assert!(worst <= 10.0 * rtol, "{method:?}: {worst}");
        let dense = traj.dense.as_ref().unwrap();
        assert_eq!(dense.pieces.len(), traj.stats.steps);
        let ends_at_kink = dense.pieces.iter().position(|piece| piece.t0 + piece.h == 1.0);
        let k = ends_at_kink.expect("a step ends exactly at the breakpoint");
        assert_eq!(dense.pieces[k + 1].t0, 1.0);
        // No piece straddles the kink.
        assert!(dense.pieces.iter().all(|piece| !(piece.t0 < 1.0 && piece.t0 + piece.h > 1.0)));
        // The kept dense output reproduces the samples (same interpolants).
        let mut x = [0.0];
        dense.eval(1.45, &mut x);
        assert!((x[0] - Ramp::exact(1.45, x0[0], p[0])).abs() <= 10.0 * rtol * x[0].abs());
    }
}

/// x' = x^2 from x(0) = 1 blows up at t = 1: asking for t = 2 is an error value, not a panic.
#[test]
fn a_blow_up_is_an_error_value() {
    let model = blow_up();
    let x0 = [1.0];
    let t_out = [0.5, 2.0];
    for method in Method::ALL {
        let err = simulate(&problem(model.as_ref(), &[], &x0, &t_out), method, &SolverOptions::default()).unwrap_err();
        println!("{method:?}: {err} ({:?})", err.stats);
        // It fails near the singularity, after real work.
        assert!(err.t > 0.9 && err.t < 1.01, "{err}");
        assert!(err.stats.steps > 10);
        assert!(!matches!(err.reason, FailureReason::BadProblem(_)));
    }
}

#[test]
fn max_steps_is_honoured() {
    let model = van_der_pol();
    let p = [1000.0];
    let x0 = [2.0, 0.0];
    let t_out = [0.5];
    for method in Method::ALL {
        let opts = SolverOptions { max_steps: 7, ..options(1e-8, 1e-10) };
        let err = simulate(&problem(model.as_ref(), &p, &x0, &t_out), method, &opts).unwrap_err();
        assert_eq!(err.reason, FailureReason::TooManySteps(7));
        assert_eq!(err.stats.steps + err.stats.rejected_steps, 7);
    }
}

/// Malformed problems are `BadProblem` values, found before any model call.
#[test]
fn bad_problems_are_rejected() {
    let model = lotka_volterra();
    let p = [1.5, 1.0, 1.0, 3.0];
    let x0 = [1.0, 0.5];
    let t_out = [1.0, 2.0];
    let good = problem(model.as_ref(), &p, &x0, &t_out);
    let seeds_short = SensitivitySeeds { s0: vec![vec![0.0]], dp: vec![vec![0.0; 4]] };
    let seeds_unpaired = SensitivitySeeds { s0: vec![vec![0.0; 2]], dp: vec![] };
    let seeds_nan = SensitivitySeeds { s0: vec![vec![0.0; 2]], dp: vec![vec![f64::NAN, 0.0, 0.0, 0.0]] };
    let cases: Vec<(OdeProblem, SolverOptions)> = vec![
        (OdeProblem { x0: &[1.0], ..good }, SolverOptions::default()),
        (OdeProblem { p: &[1.0, 2.0], ..good }, SolverOptions::default()),
        (OdeProblem { x0: &[f64::NAN, 0.5], ..good }, SolverOptions::default()),
        (OdeProblem { p: &[1.5, f64::INFINITY, 1.0, 3.0], ..good }, SolverOptions::default()),
        (OdeProblem { t0: f64::NAN, ..good }, SolverOptions::default()),
        (OdeProblem { t_out: &[2.0, 1.0], ..good }, SolverOptions::default()),
        (OdeProblem { t_out: &[-1.0, 1.0], ..good }, SolverOptions::default()),
        (OdeProblem { t_out: &[1.0, f64::NAN], ..good }, SolverOptions::default()),
        (OdeProblem { sensitivities: Some(&seeds_short), ..good }, SolverOptions::default()),
        (OdeProblem { sensitivities: Some(&seeds_unpaired), ..good }, SolverOptions::default()),
        (OdeProblem { sensitivities: Some(&seeds_nan), ..good }, SolverOptions::default()),
        (good, options(0.0, 1e-10)),
        (good, options(f64::NAN, 1e-10)),
        (good, options(1e-6, -1.0)),
    ];
    for (prob, opts) in &cases {
        for method in Method::ALL {
            let err = simulate(prob, method, opts).unwrap_err();
            assert!(matches!(err.reason, FailureReason::BadProblem(_)), "{err}");
            assert_eq!(err.stats, Stats::default());
        }
    }
    // An empty sample list is not an error: nothing to compute.
    let traj = simulate(&OdeProblem { t_out: &[], ..good }, Method::Esdirk5, &SolverOptions::default()).unwrap();
    assert!(traj.states.is_empty());
}

/// The counters are exact: for Dopri5 without sensitivities, f is evaluated once at the start,
/// once for the starting-step probe, and 6 times per attempted step (FSAL); with m directions
/// every evaluation is m products instead.
#[test]
fn dopri5_counters_are_exact() {
    let model = lotka_volterra();
    let p = [1.5, 1.0, 1.0, 3.0];
    let x0 = [1.0, 0.5];
    let t_out = [1.0, 3.0];
    let prob = problem(model.as_ref(), &p, &x0, &t_out);
    let s = simulate(&prob, Method::Dopri5, &options(1e-8, 1e-10)).unwrap().stats;
    assert_eq!(s.rhs_evals, 2 + 6 * (s.steps + s.rejected_steps));
    assert_eq!(s.jvp_evals, 0);
    let seeds = SensitivitySeeds { s0: vec![vec![1.0, 0.0], vec![0.0; 2]], dp: vec![vec![0.0; 4], vec![1.0, 0.0, 0.0, 0.0]] };
    let s = simulate(&OdeProblem { sensitivities: Some(&seeds), ..prob }, Method::Dopri5, &options(1e-8, 1e-10)).unwrap().stats;
    assert_eq!(s.rhs_evals, 0);
    assert_eq!(s.jvp_evals, 2 * (2 + 6 * (s.steps + s.rejected_steps)));
}

/// Empirical order with fixed steps on the logistic equation: halving h divides the global
/// error at t = 2 by 2^5 = 32 for the method and by 2^4 = 16 for its embedded weights. The
/// observed exponents must lie within 0.3 of 5 and 4 (the asymptotic regime is reached at
/// these step sizes; roundoff is far below the errors, about 1e-9 .. 1e-12).
#[test]
fn esdirk5_converges_with_orders_five_and_four() {
    use super::augmented_system::AugmentedSystem;
    use super::esdirk5::{Attempt, Stepper};
    let model = logistic();
    let x0 = 0.1;
    let t_end = 2.0;
    let exact = 1.0 / (1.0 + (1.0 / x0 - 1.0) * (-t_end as f64).exp());
    // rtol only sets Newton's stopping test here: 1e-14 makes it converge to roundoff.
    let opts = options(1e-14, 1e-16);
    let mut errors = [[0.0; 3]; 2];
    for (q, steps) in [10usize, 20, 40].into_iter().enumerate() {
        for embedded in [false, true] {
            let mut sys = AugmentedSystem::new(model.as_ref(), &[], None, 1);
            let mut st = Stepper::new(1, 0, crate::model::Sparsity::Dense, model.jacobian_cost(), &opts);
            let h = t_end / steps as f64;
            let mut y = [x0];
            for s in 0..steps {
                let t = s as f64 * h;
                assert!(sys.derivative(t, &y, &mut st.k[..1]));
                assert!(st.load_jacobian(&mut sys, t, &y));
                st.newton.factor(h * 23.0 / 125.0).unwrap();
                st.set_scale(&y);
                assert_eq!(st.attempt(&mut sys, t, t + h, h, &y), Attempt::Done);
                // err = h sum (b - d) K = y_new - y_embedded.
                y[0] = if embedded { st.y_new[0] - st.err[0] } else { st.y_new[0] };
            }
            errors[embedded as usize][q] = (y[0] - exact).abs();
        }
    }
    for (which, order) in [(0, 5.0), (1, 4.0)] {
        for q in 0..2 {
            let observed = (errors[which][q] / errors[which][q + 1]).log2();
            println!("order {order}: errors {:?}, observed {observed:.3}", errors[which]);
            assert!((observed - order).abs() < 0.3, "expected {order}, observed {observed}");
        }
    }
}

/// The heat equation started on its slowest mode (`Heat`), sampled 500 times over [0, 0.5]: every
/// component is stiff (row sums 4 D / dx^2 = 1764 at n = 20) while the solution, e^(lambda t)
/// phi, is slow, so esdirk5's steps are stiff (h |J| > 1) and its samples come from the stage
/// extension (`esdirk5::stiff_dense_weights`).
/// - No step stops at a sample: the run with 500 samples takes exactly the steps of the one
///   sampled only at its end.
/// - The samples are about as accurate as the step ends: those carry a global error of a few
///   local tolerances on this contractive problem (see the RC circuit above), the extension
///   passes it on bounded (|R(theta, z)| <= 1) and adds an order-4 interpolation error of the
///   size of the embedded estimate that controls the step: 10 rtol of the mode's amplitude.
#[test]
fn stiff_samples_come_from_the_stage_extension_without_extra_steps() {
    let (n, d, rtol) = (20, 1.0, 1e-8);
    let model = heat(n);
    let lambda = Heat::eigenvalue(n, d);
    let x0: Vec<f64> = (0..n).map(|i| Heat::mode(n, i)).collect();
    let dense = linspace(0.0, 0.5, 500);
    let sparse = [0.5];
    let opts = options(rtol, 1e-14);
    let run = |t_out: &[f64], opts: &SolverOptions| simulate(&problem(model.as_ref(), &[d], &x0, t_out), Method::Esdirk5, opts).unwrap();
    let error = |traj: &Trajectory| {
        let mut worst = 0.0f64;
        for (k, &t) in traj.t.iter().enumerate() {
            let amplitude = (lambda * t).exp();
            for (i, &u) in traj.state(k).iter().enumerate() {
                worst = worst.max((u - amplitude * x0[i]).abs() / amplitude);
            }
        }
        worst
    };
    let (with_samples, at_end) = (run(&dense, &opts), run(&sparse, &opts));
    let hermite = run(&dense, &SolverOptions { interpolate_stiff: true, ..opts });
    let (e_extension, e_end, e_hermite) = (error(&with_samples), error(&at_end), error(&hermite));
    println!(
        "steps: {} with 500 samples, {} with one; errors: stage extension {e_extension:.2e}, final step end {e_end:.2e}, quintic Hermite {e_hermite:.2e}",
        with_samples.stats.steps, at_end.stats.steps
    );
    assert_eq!(with_samples.stats, at_end.stats);
    assert!(e_extension <= 10.0 * rtol, "sample error {e_extension:e}");
}

/// The gradient of `Phi = sum_k (y1(t_k) + y2(t_k))` with respect to mu on stiff Van der Pol
/// (mu = 1000, 40 samples over [0, 0.5], most inside stiff steps, through the stage extension),
/// three ways: the discrete adjoint of a plain solve, forward sensitivities, and central
/// differences. Each is within its integration error of the exact derivative: at rtol 1e-10 a
/// few tens of rtol of the scale sum_k |S_k| for the first two, and for the differences (rtol
/// 1e-12, step 1e-4 relative) a truncation of (1e-4)^2 plus 1e-12 |Phi| / 0.1 of noise, both
/// about 1e-8 relative. 1e-6 of the scale leaves two orders of margin and still fails a sample
/// spread over the wrong stages (an error of order h |f|, 1e-3 here).
#[test]
fn adjoint_forward_and_differences_agree_through_the_stage_extension() {
    let model = van_der_pol();
    let mu_p = 1000.0;
    let x0 = [2.0, -0.66];
    let t_out = linspace(0.0, 0.5, 40);
    let weights: Vec<f64> = t_out.iter().flat_map(|_| [1.0, 1.0]).collect();
    let opts = options(1e-10, 1e-12);
    let objective = |mu: f64, opts: &SolverOptions| {
        let p = [mu];
        let traj = simulate(&problem(model.as_ref(), &p, &x0, &t_out), Method::Esdirk5, opts).unwrap();
        traj.states.iter().sum::<f64>()
    };
    let p = [mu_p];
    let (trajectory, tape) = simulate_for_adjoint(&problem(model.as_ref(), &p, &x0, &t_out), Method::Esdirk5, &opts).unwrap();
    let extended = tape.samples.iter().filter(|r| matches!(r.at, record::SampleAt::Inside { .. }) && r.step.is_some_and(|s| tape.steps[s].stage_extension)).count();
    let adjoint = adjoint::gradient(&tape, model.as_ref(), &p, &t_out, &trajectory.states, &weights).unwrap().p[0];
    let seeds = SensitivitySeeds { s0: vec![vec![0.0, 0.0]], dp: vec![vec![1.0]] };
    let forward_run = simulate(&OdeProblem { sensitivities: Some(&seeds), ..problem(model.as_ref(), &p, &x0, &t_out) }, Method::Esdirk5, &opts).unwrap();
    let forward: f64 = forward_run.sensitivities.iter().sum();
    let scale: f64 = forward_run.sensitivities.iter().map(|v| v.abs()).sum();
    let delta = 1e-4 * mu_p;
    let fine = options(1e-12, 1e-14);
    let differences = (objective(mu_p + delta, &fine) - objective(mu_p - delta, &fine)) / (2.0 * delta);
    println!("{extended} of {} samples through the stage extension; dPhi/dmu adjoint {adjoint:.10e}, forward {forward:.10e}, differences {differences:.10e}, scale {scale:.3e}", t_out.len());
    assert!(extended > t_out.len() / 2, "{extended} samples through the stage extension");
    for (what, a, b) in [("adjoint-forward", adjoint, forward), ("adjoint-differences", adjoint, differences), ("forward-differences", forward, differences)] {
        assert!((a - b).abs() <= 1e-6 * scale, "{what}: {a:e} vs {b:e} (scale {scale:e})");
    }
}
