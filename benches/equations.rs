//! The cost of a model written as equations against the built-in it transcribes: nanoseconds
//! per right-hand side, per Jacobian-vector product (one direction, and two as the sensitivity
//! stages ask), per state Jacobian and per transposed product, for problems/ex4.toml
//! (`dc_motor_drive`) and problems/ex4-equations.toml (models/dc_motor_drive.toml), and for
//! the 200-state nozzle as built in and as generated equations (benches/README.md, section 4).
//! Each call moves t and x a little, so no call repeats the previous one's time.
//!
//! Run with `cargo bench --bench equations`.

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use ident::model::Model;
use ident::problem::Problem;

const CALLS: usize = 200_000;
const REPS: usize = 9;

/// The least over `REPS` runs of the nanoseconds per call of `f(k)`: on a shared machine the
/// other load only ever adds time, so the minimum is the figure that repeats.
fn per_call(calls: usize, mut f: impl FnMut(usize)) -> f64 {
    let mut times: Vec<f64> = (0..REPS)
        .map(|_| {
            let clock = Instant::now();
            for k in 0..calls {
                f(k);
            }
            clock.elapsed().as_secs_f64() * 1e9 / calls as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[0]
}

/// [rhs, jvp (1 direction), jvp_many (2 directions), jacobian_x, rhs_vjp] in ns per call.
fn costs(model: &dyn Model, x0: &[f64], p: &[f64], calls: usize) -> [f64; 5] {
    let n = x0.len();
    let np = p.len();
    let mut x = x0.to_vec();
    let (mut f, mut df) = (vec![0.0; n], vec![0.0; 2 * n]);
    let vx: Vec<f64> = (0..2 * n).map(|i| 0.1 * (i as f64 + 1.0)).collect();
    let vp: Vec<f64> = (0..2 * np).map(|i| if i % (np + 1) == 0 { 1.0 } else { 0.0 }).collect();
    let (mut gx, mut gp) = (vec![0.0; n], vec![0.0; np]);
    let lambda: Vec<f64> = (0..n).map(|i| 1.0 / (i as f64 + 1.0)).collect();
    let mut at = |k: usize, x: &mut Vec<f64>| {
        for (i, v) in x.iter_mut().enumerate() {
            *v = x0[i] + 1e-3 * ((k + i) % 7) as f64;
        }
        1e-3 * (k % 1000) as f64
    };
    let rhs = per_call(calls, |k| {
        let t = at(k, &mut x);
        model.rhs(t, black_box(&x), p, &mut f);
        black_box(&f);
    });
    let jvp = per_call(calls, |k| {
        let t = at(k, &mut x);
        model.rhs_jvp(t, black_box(&x), p, &vx[..n], &vp[..np], &mut f, &mut df[..n]);
        black_box(&df);
    });
    let jvp2 = per_call(calls, |k| {
        let t = at(k, &mut x);
        model.rhs_jvp_many(t, black_box(&x), p, &vx, &vp, &mut f, &mut df);
        black_box(&df);
    });
    let jac = per_call(calls / 10, |k| {
        let t = at(k, &mut x);
        let mut sum = 0.0;
        model.jacobian_x(t, black_box(&x), p, &mut |_, _, v| sum += v);
        black_box(sum);
    });
    let vjp = per_call(calls, |k| {
        let t = at(k, &mut x);
        model.rhs_vjp(t, black_box(&x), p, &lambda, &mut gx, &mut gp);
        black_box(&gx);
    });
    [rhs, jvp, jvp2, jac, vjp]
}

fn load(path: &str) -> Problem {
    Problem::load(Path::new(path)).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    })
}

fn row(label: &str, c: [f64; 5]) {
    println!("| {label} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} |", c[0], c[1], c[2], c[3], c[4]);
}

fn ratio(a: [f64; 5], b: [f64; 5]) -> [f64; 5] {
    std::array::from_fn(|i| a[i] / b[i])
}

fn main() {
    println!("| model | rhs (ns) | JVP, 1 direction (ns) | JVP, 2 directions (ns) | jacobian_x (ns) | rhs_vjp (ns) |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: |");
    let mut pairs = vec![("problems/ex4.toml", "problems/ex4-equations.toml", CALLS)];
    if Path::new("benches/nozzle200-equations.toml").exists() {
        pairs.push(("benches/nozzle200.toml", "benches/nozzle200-equations.toml", CALLS / 50));
    }
    for (built_in, equations, calls) in pairs {
        let (a, b) = (load(built_in), load(equations));
        let measure = |p: &Problem| {
            let e = &p.experiments[0];
            costs(e.model.as_ref(), &e.x0, &p.parameter_values(), calls)
        };
        let (ca, cb) = (measure(&a), measure(&b));
        row(&format!("{} (built-in {})", a.name, a.model_kind), ca);
        row(&format!("{} (equations)", b.name), cb);
        let r = ratio(cb, ca);
        println!("| ratio equations / built-in | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |", r[0], r[1], r[2], r[3], r[4]);
    }
}
