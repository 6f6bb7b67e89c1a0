//! A compiled model against finite differences and against its own Jacobians, and the faults a
//! model text can have, each with its key and column.

use super::*;
use crate::model::fd::max_rel_error;

fn q(name: &str, value: f64) -> Quantity {
    Quantity::new(name, value, "", "")
}

fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
    list.iter().map(|(a, b)| (a.to_string(), b.to_string())).collect()
}

/// SPEC.md's cart on a spring with quadratic drag, pushed by a measured force, and an output
/// that exercises most functions.
fn mass_spring() -> ModelText {
    ModelText {
        name: "mass_spring".into(),
        description: "cart on a spring".into(),
        states: vec![q("x", 0.0), q("v", 0.0)],
        parameters: vec![q("k", 2.0), q("c", 0.3), q("m", 1.5)],
        constants: vec![q("g", 9.81)],
        inputs: vec![("F".into(), Interpolation::Linear)],
        variables: pairs(&[("drag", "c*v*abs(v)")]),
        equations: pairs(&[("x", "v"), ("v", "(F - k*x - drag) / m + 0*g")]),
        outputs: pairs(&[
            ("energy", "0.5*m*v^2 + 0.5*k*x^2"),
            ("mix", "hypot(x, v) + atan2(v, k) + sqrt(m)*exp(-c) + log(k) + log10(m) + sinh(x)*cosh(v) + tanh(c*x)"),
            ("trig", "sin(x)*cos(v) + tan(0.1*x) + asin(0.1*c) + acos(0.2*c) + atan(v) + pow(m, c) + pow(k, x) + x^3"),
            ("kinks", "min(x, v) + max(x, k*v) + if(x > 0 && !(v < -1) || x == 2, x*v, -x) + sign(v)*v"),
        ]),
        initial: vec![],
        breakpoints: vec!["2*k".into()],
        prefix: "model.".into(),
        reactions: vec![],
    }
}

fn compile(text: ModelText) -> EquationModel {
    let force = Signal { interpolation: Interpolation::Linear, times: vec![0.0, 1.0, 3.0], values: vec![0.0, 2.0, -1.0] };
    let signals = vec![force; text.inputs.len()];
    Definition::new(text).unwrap().compile(&Constants::new(), signals).unwrap()
}

fn fault(text: ModelText) -> String {
    Definition::new(text).map(|_| ()).unwrap_err().to_string()
}

#[test]
fn derivatives_match_central_differences() {
    let m = compile(mass_spring());
    for x in [[0.3, -0.7], [1.2, 0.4], [-0.5, 2.0]] {
        for p in [[2.0, 0.3, 1.5], [0.7, 1.1, 3.0]] {
            for t in [0.5, 2.0] {
                let e = max_rel_error(&m, t, &x, &p);
                assert!(e < 1e-6, "x = {x:?}, p = {p:?}, t = {t}: {e}");
            }
        }
    }
}

#[test]
fn values_follow_the_equations() {
    let m = compile(mass_spring());
    let (x, p) = ([0.3, -0.7], [2.0, 0.3, 1.5]);
    let mut dx = [0.0; 2];
    // F(0.5) = 1 on the linear ramp from (0, 0) to (1, 2).
    m.rhs(0.5, &x, &p, &mut dx);
    let drag = 0.3 * -0.7 * 0.7;
    assert_eq!(dx[0], -0.7);
    assert!((dx[1] - (1.0 - 2.0 * 0.3 - drag) / 1.5).abs() < 1e-15);
    let mut y = [0.0; 6];
    m.outputs(0.5, &x, &p, &mut y);
    assert_eq!(&y[..2], &x);
    assert!((y[2] - (0.5 * 1.5 * 0.49 + 0.5 * 2.0 * 0.09)).abs() < 1e-15);
    assert_eq!(m.breakpoints(&p), vec![0.0, 1.0, 3.0, 4.0]);
}

/// The transposed products against the transposes of the Jacobians, and the JVPs of several
/// directions against one at a time: the same rules in another order, equal to rounding.
#[test]
fn transposed_products_match_the_transposed_jacobians() {
    let m = compile(mass_spring());
    let (x, p) = ([0.3, -0.7], [2.0, 0.3, 1.5]);
    let (n, np, no) = (2, 3, 6);
    let t = 0.7;
    let mut jx = [[0.0; 2]; 2];
    let mut jp = [[0.0; 3]; 2];
    m.jacobian_x(t, &x, &p, &mut |i, j, v| jx[i][j] = v);
    m.jacobian_p(t, &x, &p, &mut |i, k, v| jp[i][k] = v);
    let lambda = [0.8, -1.3];
    let (mut gx, mut gp) = (vec![0.5; n], vec![0.25; np]);
    m.rhs_vjp(t, &x, &p, &lambda, &mut gx, &mut gp);
    for j in 0..n {
        let want = 0.5 + (0..n).map(|i| jx[i][j] * lambda[i]).sum::<f64>();
        assert!((gx[j] - want).abs() < 1e-14 * want.abs().max(1.0), "gx[{j}]");
    }
    for k in 0..np {
        let want = 0.25 + (0..n).map(|i| jp[i][k] * lambda[i]).sum::<f64>();
        assert!((gp[k] - want).abs() < 1e-14 * want.abs().max(1.0), "gp[{k}]");
    }
    // h_x and h_p column by column from outputs_jvp.
    let mu = [0.3, -0.2, 1.0, 0.5, -0.7, 0.9];
    let (mut gx, mut gp) = (vec![0.0; n], vec![0.0; np]);
    m.outputs_vjp(t, &x, &p, &mu, &mut gx, &mut gp);
    let (mut y, mut dy) = (vec![0.0; no], vec![0.0; no]);
    for k in 0..n + np {
        let (mut vx, mut vp) = (vec![0.0; n], vec![0.0; np]);
        if k < n { vx[k] = 1.0 } else { vp[k - n] = 1.0 }
        m.outputs_jvp(t, &x, &p, &vx, &vp, &mut y, &mut dy);
        let want: f64 = dy.iter().zip(&mu).map(|(d, w)| d * w).sum();
        let got = if k < n { gx[k] } else { gp[k - n] };
        assert!((got - want).abs() < 1e-13 * want.abs().max(1.0), "direction {k}: {got} vs {want}");
    }
    // Several directions at once.
    let vx = [0.3, -1.0, 0.2, 0.5, 1.0, 0.0];
    let vp = [0.1, 0.0, -0.3, 0.0, 1.0, 0.0, 0.4, 0.4, 0.4];
    let (mut f, mut df) = ([0.0; 2], [0.0; 6]);
    m.rhs_jvp_many(t, &x, &p, &vx, &vp, &mut f, &mut df);
    for j in 0..3 {
        let (mut f1, mut d1) = ([0.0; 2], [0.0; 2]);
        m.rhs_jvp(t, &x, &p, &vx[j * 2..j * 2 + 2], &vp[j * 3..j * 3 + 3], &mut f1, &mut d1);
        assert_eq!(f, f1);
        assert_eq!(&df[j * 2..j * 2 + 2], &d1);
    }
}

/// A chain x_i' = x_(i-1) - 2 x_i + x_(i+1): tridiagonal, found from the graph.
#[test]
fn a_chain_is_banded_and_its_jacobian_exact() {
    let n = 9;
    let name = |i: usize| format!("x{i}");
    let equations: Vec<(String, String)> = (0..n)
        .map(|i| {
            let left = if i > 0 { name(i - 1) } else { "0".into() };
            let right = if i + 1 < n { name(i + 1) } else { "0".into() };
            (name(i), format!("a*({left} - 2*{} + {right}) + sin({})", name(i), name(i)))
        })
        .collect();
    let text = ModelText {
        name: "chain".into(),
        description: String::new(),
        states: (0..n).map(|i| q(&name(i), i as f64)).collect(),
        parameters: vec![q("a", 1.5)],
        constants: vec![],
        inputs: vec![],
        variables: vec![],
        equations,
        outputs: vec![],
        initial: vec![],
        breakpoints: vec![],
        prefix: "model.".into(),
        reactions: vec![],
    };
    let m = compile(text);
    assert_eq!(m.sparsity(), Sparsity::Banded { lower: 1, upper: 1 });
    let x: Vec<f64> = (0..n).map(|i| 0.1 * i as f64).collect();
    let mut j = vec![vec![f64::NAN; n]; n];
    m.jacobian_x(0.0, &x, &[1.5], &mut |r, c, v| j[r][c] = v);
    for (r, row) in j.iter().enumerate() {
        for (c, &v) in row.iter().enumerate().take((r + 2).min(n)).skip(r.saturating_sub(1)) {
            let want = if r == c { -3.0 + x[r].cos() } else { 1.5 };
            assert!((v - want).abs() < 1e-15, "J[{r}][{c}] = {v}");
        }
    }
    assert!(max_rel_error(&m, 0.0, &x, &[1.5]) < 1e-6);
}

/// A reaction network A -> B -> C, C + D <-> E -> F with Michaelis-Menten, mass-action and a
/// reversible step, F inhibiting the first: dense for the LU (F reaches A's row, so the band
/// would be as wide as the matrix) but each column of f_x meets at most four rows and each
/// parameter two or three. Its coloured
/// Jacobians (f_x, f_p, and both in one set of sweeps) against one forward sweep per column
/// (`rhs_jvp` along each unit direction), which must agree bit for bit: a column outside a
/// row's pattern adds exactly nothing to that row's tangent. And against central differences.
#[test]
fn coloured_jacobians_equal_one_sweep_per_column() {
    let text = ModelText {
        name: "network".into(),
        description: String::new(),
        states: ["A", "B", "C", "D", "E", "F"].iter().map(|s| q(s, 1.0)).collect(),
        parameters: ["k1", "Km", "k2", "k3", "k4", "k5"].iter().map(|s| q(s, 0.5)).collect(),
        constants: vec![],
        inputs: vec![],
        variables: pairs(&[("v1", "k1*A/(Km + A)/(1 + F)"), ("v2", "k2*B"), ("v3", "k3*C*D - k4*E"), ("v4", "k5*E")]),
        equations: pairs(&[("A", "-v1"), ("B", "v1 - v2"), ("C", "v2 - v3"), ("D", "-v3"), ("E", "v3 - v4"), ("F", "v4")]),
        outputs: vec![],
        initial: vec![],
        breakpoints: vec![],
        prefix: "model.".into(),
        reactions: vec![],
    };
    let m = compile(text);
    let (n, np) = (6, 6);
    assert_eq!(m.sparsity(), Sparsity::Dense);
    let cost = m.jacobian_cost();
    // Row C meets four states (B, C, D, E): at least 4 colours for f_x; at least 3 for f_p (row
    // C meets k2, k3, k4); both fewer than the columns, the point of colouring.
    assert!(cost.x >= 4 && cost.x < n, "{cost:?}");
    assert!(cost.p >= 3 && cost.p < np, "{cost:?}");
    assert!(cost.joint < n + np && cost.joint >= cost.x.max(cost.p), "{cost:?}");
    let mut next = crate::test_support::sequence(17);
    for _ in 0..5 {
        let x: Vec<f64> = (0..n).map(|_| 1.0 + 0.5 * next()).collect();
        let p: Vec<f64> = (0..np).map(|_| 0.7 + 0.3 * next()).collect();
        assert_coloured_jacobians_exact(&m, 0.3, &x, &p);
        assert!(max_rel_error(&m, 0.3, &x, &p) < 1e-6);
    }
}

/// `jacobian_x`, `jacobian_p` and `jacobians` at (t, x, p) equal to one `rhs_jvp` per unit
/// direction, bit for bit, with nothing set outside what those make nonzero.
fn assert_coloured_jacobians_exact(m: &EquationModel, t: f64, x: &[f64], p: &[f64]) {
    let (n, np) = (x.len(), p.len());
    let mut want_x = vec![vec![0.0; n]; n];
    let mut want_p = vec![vec![0.0; np]; n];
    let (mut f, mut df) = (vec![0.0; n], vec![0.0; n]);
    for k in 0..n + np {
        let (mut vx, mut vp) = (vec![0.0; n], vec![0.0; np]);
        if k < n { vx[k] = 1.0 } else { vp[k - n] = 1.0 }
        m.rhs_jvp(t, x, p, &vx, &vp, &mut f, &mut df);
        for i in 0..n {
            if k < n { want_x[i][k] = df[i] } else { want_p[i][k - n] = df[i] }
        }
    }
    // NaN where nothing is set, then zero: an entry outside the pattern must be zero in the
    // sweeps, and NaN-safe comparison needs the same values (a NaN entry would fail it).
    let unset = |rows: usize, cols: usize| vec![vec![f64::NAN; cols]; rows];
    let settle = |j: &mut Vec<Vec<f64>>| j.iter_mut().flatten().filter(|v| v.is_nan()).for_each(|v| *v = 0.0);
    let name = &m.info().kind;
    let (mut jx, mut jp) = (unset(n, n), unset(n, np));
    m.jacobian_x(t, x, p, &mut |i, j, v| jx[i][j] = v);
    m.jacobian_p(t, x, p, &mut |i, k, v| jp[i][k] = v);
    settle(&mut jx);
    settle(&mut jp);
    assert_eq!(jx, want_x, "{name}: f_x");
    assert_eq!(jp, want_p, "{name}: f_p");
    let (mut jx, mut jp, mut f_joint) = (unset(n, n), unset(n, np), vec![0.0; n]);
    m.jacobians(t, x, p, &mut f_joint, &mut |i, j, v| jx[i][j] = v, &mut |i, k, v| jp[i][k] = v);
    settle(&mut jx);
    settle(&mut jp);
    assert_eq!(jx, want_x, "{name}: f_x with f_p");
    assert_eq!(jp, want_p, "{name}: f_p with f_x");
    let mut f_plain = vec![0.0; n];
    m.rhs(t, x, p, &mut f_plain);
    assert_eq!(f_joint, f_plain, "{name}: f");
}

/// Every SBML model shipped under problems/petab: its coloured Jacobians exact at its initial
/// state and default parameters (each moved by up to 10%, the state by 0.01 more so that zero
/// species move too), and what colouring saves, printed: sweeps for f_x, f_p and both against
/// their columns.
#[test]
fn coloured_jacobians_of_the_shipped_sbml_models_are_exact() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/petab");
    let mut models: Vec<_> = std::fs::read_dir(&root)
        .unwrap()
        .filter_map(|e| e.ok())
        .flat_map(|dir| std::fs::read_dir(dir.path()).into_iter().flatten().filter_map(|e| e.ok()))
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml") && p.file_name().is_some_and(|f| f.to_string_lossy().starts_with("model_")))
        .collect();
    models.sort();
    assert!(models.len() >= 3, "{models:?}");
    let mut next = crate::test_support::sequence(29);
    for path in &models {
        let sbml = crate::model::sbml::read(path).unwrap();
        let m = sbml.definition().unwrap().compile(&Constants::new(), Vec::new()).unwrap();
        let info = m.info().clone();
        let x: Vec<f64> = info.default_x0().iter().map(|v| v * (1.0 + 0.1 * next()) + 0.01 * next()).collect();
        let p: Vec<f64> = info.default_parameters().iter().map(|v| v * (1.0 + 0.1 * next())).collect();
        assert_coloured_jacobians_exact(&m, 0.5, &x, &p);
        let c = m.jacobian_cost();
        println!("{}: {} states, {} parameters: sweeps f_x {}, f_p {}, both {}", info.kind, x.len(), p.len(), c.x, c.p, c.joint);
        assert!(c.x <= x.len() && c.p <= p.len() && c.joint <= c.x + c.p);
    }
}

#[test]
fn a_zero_order_hold_input_is_right_continuous_in_the_model() {
    let mut text = mass_spring();
    text.inputs = vec![("F".into(), Interpolation::Previous)];
    let hold = Signal { interpolation: Interpolation::Previous, times: vec![0.0, 1.0, 3.0], values: vec![0.0, 2.0, -1.0] };
    let m = Definition::new(text).unwrap().compile(&Constants::new(), vec![hold]).unwrap();
    let p = [2.0, 0.3, 1.5];
    let force = |t: f64| {
        let mut dx = [0.0; 2];
        m.rhs(t, &[0.0, 0.0], &p, &mut dx);
        dx[1] * 1.5
    };
    assert_eq!(force(0.999), 0.0);
    assert_eq!(force(1.0), 2.0);
    assert_eq!(force(2.999), 2.0);
    assert_eq!(force(3.0), -1.0);
    assert_eq!(force(10.0), -1.0);
    assert_eq!(force(-1.0), 0.0);
}

#[test]
fn constants_are_overridden_per_instance_and_checked() {
    let d = Definition::new(mass_spring()).unwrap();
    let signal = || vec![Signal::constant(Interpolation::Linear, 0.0)];
    let c = Constants::from([("g".to_string(), 1.0)]);
    assert!(d.compile(&c, signal()).is_ok());
    let e = d.compile(&Constants::from([("h".to_string(), 1.0)]), signal()).unwrap_err();
    assert!(e.message.contains("no constant 'h'"), "{e}");
    let e = d.compile(&Constants::from([("g".to_string(), f64::NAN)]), signal()).unwrap_err();
    assert!(e.to_string().contains("must be finite"), "{e}");
}

#[test]
fn each_fault_names_its_key_and_column() {
    let with = |f: &dyn Fn(&mut ModelText)| {
        let mut t = mass_spring();
        f(&mut t);
        fault(t)
    };
    let cases: Vec<(String, &str)> = vec![
        (with(&|t| t.equations[1].1 = "k*kk".into()), "[model.equations] v: column 3: unknown name 'kk'"),
        (with(&|t| t.equations[1].1 = "atan2(x)".into()), "[model.equations] v: column 1: 'atan2' takes 2 arguments, got 1"),
        (with(&|t| t.equations[1].1 = "foo(x)".into()), "[model.equations] v: column 1: unknown function 'foo'"),
        (with(&|t| t.equations[1].1 = "(x + ".into()), "[model.equations] v: column 6: unexpected end"),
        (with(&|t| {
            t.equations.pop();
        }), "[model.states] v: has no equation in [model.equations]"),
        (with(&|t| t.equations.push(("w".into(), "1".into()))), "[model.equations] w: there is no state 'w'"),
        (
            with(&|t| {
                t.variables = pairs(&[("a", "2*b"), ("b", "1 + c*a"), ("drag", "a")]);
            }),
            "[model.variables] b: column 7: cycle among variables: a -> b -> a",
        ),
        (with(&|t| t.variables = pairs(&[("drag", "drag + 1")])), "[model.variables] drag: column 1: cycle among variables: drag -> drag"),
        (with(&|t| t.variables = pairs(&[("drag", "q"), ("q", "v*zz")])), "[model.variables] q: column 3: unknown name 'zz'"),
        (
            with(&|t| {
                // drag -> v1 -> v2 -> ... -> v1500: each level a recursion of the lowering.
                let mut chain: Vec<(String, String)> = (1..1500).map(|i| (format!("v{i}"), format!("v{} + 1", i + 1))).collect();
                chain.push(("v1500".into(), "v".into()));
                chain.push(("drag".into(), "v1".into()));
                t.variables = chain;
            }),
            "[model.variables] v1000: column 1: variables refer through more than 1000 levels",
        ),
        (with(&|t| t.outputs[0].1 = "x < 1".into()), "[model.outputs] energy: column 3: this is a condition"),
        (with(&|t| t.breakpoints = vec!["x + 1".into()]), "model.breakpoints[1]: column 1: 'x' is a state"),
        (with(&|t| t.parameters.push(q("x", 1.0))), "[model.parameters] x: 'x' is already a state"),
        (with(&|t| t.constants.push(q("t", 1.0))), "[model.constants] t: 't' is reserved"),
        (with(&|t| t.outputs.push(("v".into(), "1".into()))), "[model.outputs] v: 'v' is a state"),
        (with(&|t| t.states.clear()), "[model.states]: at least one state is needed"),
    ];
    for (got, want) in cases {
        assert!(got.starts_with(want), "got {got:?}, want {want:?}");
    }
}

/// Non-finite values are values, not panics: the integrators see them and fail the step.
#[test]
fn non_finite_values_do_not_panic() {
    let mut text = mass_spring();
    text.equations[1].1 = "log(x) + sqrt(x) + 1/x".into();
    let m = compile(text);
    let mut dx = [0.0; 2];
    m.rhs(0.0, &[-1.0, 0.0], &[2.0, 0.3, 1.5], &mut dx);
    assert!(dx[1].is_nan());
    m.rhs(0.0, &[0.0, 0.0], &[2.0, 0.3, 1.5], &mut dx);
    assert!(!dx[1].is_finite());
}

/// x0 = k * g (a parameter times a constant), v0 = 2 x0 + drag0 through a variable over the
/// states (drag = c v |v|, at the initial state): v0 = 2 x0 + c v0 |v0| would be a cycle, so
/// v0 = x0 + c: each value and derivative in p worked out by hand.
#[test]
fn initial_values_are_expressions_of_the_parameters_with_exact_derivatives() {
    let mut text = mass_spring();
    text.initial = pairs(&[("x", "k * g"), ("v", "x + c + 0*t")]);
    let m = compile(text);
    assert!(m.initial_state_depends_on_parameters());
    let p = [2.0, 0.3, 1.5];
    let mut x0 = [0.0; 2];
    m.initial_state(0.0, &p, &mut x0);
    assert_eq!(x0, [2.0 * 9.81, 2.0 * 9.81 + 0.3]);
    // The defaults shown are the values at the default parameters.
    assert_eq!(m.info().default_x0(), x0.to_vec());
    // dx0/dk = (g, g), dx0/dc = (0, 1), dx0/dm = 0.
    let (mut x, mut dx) = ([0.0; 2], [0.0; 2]);
    m.initial_state_jvp(0.0, &p, &[1.0, 10.0, 100.0], &mut x, &mut dx);
    assert_eq!(x, x0);
    assert_eq!(dx, [9.81, 9.81 + 10.0]);
    let mut gp = [1.0; 3];
    m.initial_state_vjp(0.0, &p, &[0.5, 2.0], &mut gp);
    assert_eq!(gp, [1.0 + 0.5 * 9.81 + 2.0 * 9.81, 1.0 + 2.0, 1.0]);
    // A constant overridden per instance reaches the initial values too.
    let d = Definition::new({
        let mut t = mass_spring();
        t.initial = pairs(&[("x", "k * g")]);
        t
    })
    .unwrap();
    let m = d.compile(&Constants::from([("g".to_string(), 1.0)]), vec![Signal::constant(Interpolation::Linear, 0.0)]).unwrap();
    m.initial_state(0.0, &p, &mut x0);
    assert_eq!(x0, [2.0, 0.0]);
    // Without expressions x0 is the states' numbers, independent of p.
    let plain = compile(mass_spring());
    assert!(!plain.initial_state_depends_on_parameters());
    plain.initial_state(0.0, &p, &mut x0);
    assert_eq!(x0, [0.0, 0.0]);
}

#[test]
fn faults_of_initial_values_name_their_key() {
    let with = |initial: &[(&str, &str)]| {
        let mut t = mass_spring();
        t.initial = pairs(initial);
        fault(t)
    };
    let cases = [
        (with(&[("x", "k * kk")]), "[model.initial] x: column 5: unknown name 'kk'"),
        (with(&[("w", "1")]), "[model.initial] w: there is no state 'w'"),
        (with(&[("x", "1"), ("x", "2")]), "[model.initial] x: is given twice"),
        (with(&[("x", "v + 1"), ("v", "2 * x")]), "[model.initial] v: column 5: cycle among initial values: x -> v -> x"),
        (with(&[("x", "k < 1")]), "[model.initial] x: column 3: an initial value must be a number"),
    ];
    for (got, want) in &cases {
        assert!(got.starts_with(want), "got {got:?}, want {want:?}");
    }
    // A fault inside a variable used by an initial value is reported at the variable.
    let mut t = mass_spring();
    t.variables = pairs(&[("drag", "c*v*abs(v)"), ("w0", "k*zz")]);
    t.initial = pairs(&[("x", "w0")]);
    let got = fault(t);
    assert!(got.starts_with("[model.variables] w0: column 3: unknown name 'zz'"), "{got}");
}

/// `[model.initial]` in a model file reaches the definition.
#[test]
fn a_model_file_gives_initial_values_as_expressions() {
    let dir = std::env::temp_dir().join(format!("ident-initial-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("decay.toml");
    std::fs::write(&path, "[states]\nx = 0.0\n[parameters]\nk = 0.5\ntotal = 4.0\n[equations]\nx = \"-k*x\"\n[initial]\nx = \"total / 2\"\n").unwrap();
    let d = crate::problem::load_model_file(&path, "decay").unwrap();
    assert_eq!(d.info().default_x0(), vec![2.0]);
    std::fs::write(&path, "[states]\nx = 0.0\n[parameters]\nk = 0.5\n[equations]\nx = \"-k*x\"\n[initial]\nx = \"total\"\n").unwrap();
    let e = crate::problem::load_model_file(&path, "decay").map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("[initial] x: column 1: unknown name 'total'"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
