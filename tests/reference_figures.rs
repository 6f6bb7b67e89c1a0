//! The reference figures of MODELS.md section 7 (an independent numpy/scipy implementation at
//! rtol 1e-10) reproduced by integrating the built-in models.
//!
//! Tolerances: we integrate at rtol 1e-10 / atol 1e-10 (global error a few 1e-10 relative), so
//! what limits agreement is the number of digits MODELS.md quotes; each check allows half a unit
//! in the last quoted digit plus a small margin.

use ident::model::{self, Constants, Model, OptionValue, Options};
use ident::ode::{self, Method, OdeProblem, SolverOptions};
use ident::stiffness;

fn options(pairs: &[(&str, OptionValue)]) -> Options {
    pairs.iter().map(|(k, v)| (k.to_string(), v.clone())).collect()
}

fn text(s: &str) -> OptionValue {
    OptionValue::Text(s.to_string())
}

fn tight() -> SolverOptions {
    SolverOptions { rtol: 1e-10, atol: 1e-10, ..SolverOptions::default() }
}

/// Outputs (all of them, states first) at the given times.
fn outputs_at(m: &dyn Model, times: &[f64], method: Method, opts: &SolverOptions) -> Vec<Vec<f64>> {
    let info = m.info();
    let p = info.default_parameters();
    let x0 = info.default_x0();
    let traj = ode::simulate(&OdeProblem { model: m, p: &p, t0: 0.0, x0: &x0, t_out: times, sensitivities: None }, method, opts)
        .expect("integration succeeds");
    times
        .iter()
        .enumerate()
        .map(|(k, &t)| {
            let mut y = vec![0.0; info.n_outputs()];
            m.outputs(t, traj.state(k), &p, &mut y);
            y
        })
        .collect()
}

fn output(m: &dyn Model, y: &[f64], name: &str) -> f64 {
    y[m.info().output_index(name).unwrap_or_else(|| panic!("no output {name}"))]
}

fn close(got: f64, want: f64, tol: f64, what: &str) {
    assert!((got - want).abs() <= tol, "{what}: got {got}, want {want} +- {tol}");
}

#[test]
fn nozzle_at_60_s_one_and_fifty_nodes() {
    // Figures quoted to 1e-3 K.
    for (nodes, want) in [
        (1, [1192.326, 927.165, 874.342, 515.900, 306.101]),
        (50, [1197.152, 981.571, 877.531, 569.210, 307.325]),
    ] {
        let m = model::build("nozzle", &options(&[("nodes", OptionValue::Integer(nodes))]), &Constants::new()).unwrap();
        let y = &outputs_at(m.as_ref(), &[60.0], Method::Esdirk5, &tight())[0];
        for (name, w) in ["T1", "T2", "T3", "T4", "T5"].iter().zip(want) {
            close(output(m.as_ref(), y, name), w, 6e-4, &format!("nodes {nodes} {name}"));
        }
    }
}

#[test]
fn nozzle_radiation_at_60_s() {
    // Figures quoted to 1e-4 K (and 1e-4 W).
    for (nodes, want) in [
        (1, [1193.5410, 932.3676, 890.1454, 603.6378, 592.4911, 591.8031, 522.9287]),
        (10, [1197.5748, 984.4013, 886.3017, 663.2880, 551.0637, 550.5594, 383.2897]),
    ] {
        let opts = options(&[("nodes", OptionValue::Integer(nodes)), ("outer", text("radiation"))]);
        let m = model::build("nozzle", &opts, &Constants::new()).unwrap();
        let y = &outputs_at(m.as_ref(), &[60.0], Method::Esdirk5, &tight())[0];
        for (name, w) in ["T1", "T2", "T3", "T4", "T5", "Ts", "q_out"].iter().zip(want) {
            close(output(m.as_ref(), y, name), w, 1e-4, &format!("radiation nodes {nodes} {name}"));
        }
    }
}

#[test]
fn nozzle_converges_to_the_heat_equation_at_second_order() {
    let times: Vec<f64> = (0..=600).map(|k| k as f64 * 0.1).collect();
    let run = |nodes: i64| {
        let m = model::build("nozzle", &options(&[("nodes", OptionValue::Integer(nodes))]), &Constants::new()).unwrap();
        let ys = outputs_at(m.as_ref(), &times, Method::Esdirk5, &SolverOptions { rtol: 1e-9, atol: 1e-9, ..Default::default() });
        let idx: Vec<usize> = ["T1", "T2", "T3", "T4", "T5"].iter().map(|n| m.info().output_index(n).unwrap()).collect();
        ys.into_iter().map(|y| idx.iter().map(|&i| y[i]).collect::<Vec<f64>>()).collect::<Vec<_>>()
    };
    let fine = run(128);
    let mut previous = f64::INFINITY;
    // MODELS.md: largest difference to n = 128 over T1..T5 and t. Quoted to 3 digits; our time grid
    // (0.1 s) may miss the exact peak, so allow 3%.
    for (nodes, quoted) in [(1, 168.0), (2, 91.0), (4, 35.9), (8, 10.4), (16, 2.63)] {
        let coarse = run(nodes);
        let diff = coarse
            .iter()
            .zip(&fine)
            .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
            .fold(0.0, f64::max);
        assert!((diff - quoted).abs() <= 0.03 * quoted, "nodes {nodes}: max difference {diff} K, MODELS.md {quoted} K");
        assert!(diff < previous, "not converging at nodes {nodes}");
        previous = diff;
    }
}

#[test]
fn nonlinear_rlc_with_source_oscillates_at_the_source_period() {
    let m = model::build("nonlinear_rlc", &options(&[("source", text("sin_atan"))]), &Constants::new()).unwrap();
    let times: Vec<f64> = (0..=10_000).map(|k| 20.0 + k as f64 * 1e-3).collect();
    let ys = outputs_at(m.as_ref(), &times, Method::Dopri5, &SolverOptions { rtol: 1e-9, atol: 1e-12, ..Default::default() });
    let vc: Vec<f64> = ys.iter().map(|y| y[0]).collect();
    let hi = vc.iter().copied().fold(f64::MIN, f64::max);
    let lo = vc.iter().copied().fold(f64::MAX, f64::min);
    // Sampled every 1 ms, the peak of a 0.2 s sinusoid is missed by at most 1 - cos(pi/200) ~ 1e-4
    // relative; MODELS.md quotes 0.5379 (4 digits).
    close((hi - lo) / 2.0, 0.5379, 2e-4, "amplitude of Vc");
    // Period from upward crossings of the mean, interpolated linearly.
    let mean = vc.iter().sum::<f64>() / vc.len() as f64;
    let crossings: Vec<f64> = (1..vc.len())
        .filter(|&k| vc[k - 1] < mean && vc[k] >= mean)
        .map(|k| times[k - 1] + 1e-3 * (mean - vc[k - 1]) / (vc[k] - vc[k - 1]))
        .collect();
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    close(period, 0.2, 1e-5, "period of Vc");
}

#[test]
fn hydraulic_loop_trajectory_table() {
    let m = model::build("hydraulic_loop", &Options::new(), &Constants::new()).unwrap();
    let ys = outputs_at(m.as_ref(), &[0.0, 5.0, 25.0], Method::Dopri5, &tight());
    // Columns of MODELS.md's table, with the half-unit of the last quoted digit.
    let rows = [
        (0, [293.15000, 0.0, 1.260649e-4, 176065.95, 320.0000, 53.571]),
        (1, [293.12540, 3.657298e-3, 1.133975e-4, 108297.29, 349.0676, 111.616]),
        (2, [293.51530, 3.680248e-3, 1.133180e-4, 108437.14, 348.5274, 109.760]),
    ];
    let tols = [6e-6, 6e-10, 6e-11, 6e-3, 6e-5, 6e-4];
    for (k, want) in rows {
        for ((name, w), tol) in ["Tf", "xk", "Q1", "P2", "T2", "Qh"].iter().zip(want).zip(tols) {
            close(output(m.as_ref(), &ys[k], name), w, tol, &format!("row {k} {name}"));
        }
    }
    let off = model::build("hydraulic_loop", &options(&[("cooler", text("off"))]), &Constants::new()).unwrap();
    let ys = outputs_at(off.as_ref(), &[5.0, 25.0], Method::Dopri5, &tight());
    close(output(off.as_ref(), &ys[0], "Tf"), 293.88008, 6e-6, "cooler off Tf(5)");
    close(output(off.as_ref(), &ys[1], "Tf"), 297.17691, 6e-6, "cooler off Tf(25)");
}

#[test]
fn hydraulic_loop_eigenvalues_at_25_s() {
    let m = model::build("hydraulic_loop", &Options::new(), &Constants::new()).unwrap();
    let info = m.info();
    let p = info.default_parameters();
    let x0 = info.default_x0();
    let traj = ode::simulate(&OdeProblem { model: m.as_ref(), p: &p, t0: 0.0, x0: &x0, t_out: &[25.0], sensitivities: None }, Method::Dopri5, &tight()).unwrap();
    let ev = stiffness::eigenvalues(stiffness::jacobian(m.as_ref(), &p, 25.0, traj.state(0))).unwrap();
    let want = [(-0.707883, 0.0), (-0.333619, -22.8697), (-0.333619, 22.8697), (-0.00303037, 0.0), (0.0, 0.0)];
    for (w_re, w_im) in want {
        let best = ev.iter().map(|&(re, im)| (re - w_re).hypot(im - w_im)).fold(f64::INFINITY, f64::min);
        assert!(best < 1e-4 * (1.0 + w_re.hypot(w_im)), "no eigenvalue near {w_re} {w_im}i in {ev:?}");
    }
}

#[test]
fn dc_motor_closed_form() {
    let m = model::build("dc_motor", &Options::new(), &Constants::new()).unwrap();
    let opts = SolverOptions { rtol: 1e-10, atol: 1e-14, ..Default::default() };
    for method in Method::ALL {
        let ys = outputs_at(m.as_ref(), &[0.5, 1.0, 2.0], method, &opts);
        let want_i = [0.631925747, 0.864130155, 0.980793804];
        let want_w = [0.054170100, 0.083037111, 0.097623489];
        for k in 0..3 {
            // Quoted to 9 decimals.
            close(output(m.as_ref(), &ys[k], "i"), want_i[k], 1e-9, &format!("{} i", method.name()));
            close(output(m.as_ref(), &ys[k], "omega"), want_w[k], 1e-9, &format!("{} omega", method.name()));
        }
    }
}

#[test]
fn reaction_wheel_terminal_speed() {
    // Quadratic damper on disk 2: omega2 -> sqrt(T0/b); linear: T0/b. After 200 s with b = 1 the
    // transient (time constants of a few seconds) is gone to far below 1e-6.
    for (damper, want) in [("quadratic", 0.1f64.sqrt()), ("linear", 0.1)] {
        let m = model::build("reaction_wheel", &options(&[("damper", text(damper))]), &Constants::new()).unwrap();
        let ys = outputs_at(m.as_ref(), &[200.0], Method::Dopri5, &SolverOptions { rtol: 1e-9, atol: 1e-12, ..Default::default() });
        close(output(m.as_ref(), &ys[0], "omega2"), want, 1e-6, damper);
    }
}

fn verdict(kind: &str, opts: Options, t_end: f64) -> stiffness::StiffnessAnalysis {
    let m = model::build(kind, &opts, &Constants::new()).unwrap();
    let info = m.info();
    stiffness::analyse(m.as_ref(), &info.default_parameters(), 0.0, &info.default_x0(), t_end, &SolverOptions::default()).unwrap()
}

#[test]
fn stiffness_verdicts_of_models_md() {
    let dc = verdict("dc_motor_drive", Options::new(), 30.0);
    assert!(dc.stiff, "{}", dc.reason);
    assert_eq!(dc.integrator, Method::Esdirk5);
    let fastest = dc.eigenvalues_t0.iter().map(|e| e.0).fold(0.0, f64::min);
    close(fastest, -99996.0, 1.0, "dc_motor_drive fastest eigenvalue");

    let hyd = verdict("hydraulic_loop", Options::new(), 25.0);
    assert!(!hyd.stiff, "{}", hyd.reason);
    assert_eq!(hyd.integrator, Method::Dopri5);

    let n1 = verdict("nozzle", options(&[("nodes", OptionValue::Integer(1))]), 60.0);
    assert!(!n1.stiff, "{}", n1.reason);
    close(n1.ratio, 2.26, 0.005, "nozzle n = 1 stiffness ratio");
    let n50 = verdict("nozzle", options(&[("nodes", OptionValue::Integer(50))]), 60.0);
    assert!(n50.stiff, "{}", n50.reason);

    let rw = verdict("reaction_wheel", Options::new(), 10.0);
    assert!(!rw.stiff, "{}", rw.reason);
    // At rest with k = 1: 0, 0, +-3.872983i.
    let im = rw.eigenvalues_t0.iter().map(|e| e.1.abs()).fold(0.0, f64::max);
    close(im, 3.872983, 1e-6, "reaction wheel frequency");
}
