//! The cost of a model written as equations against the built-in it transcribes: nanoseconds
//! per right-hand side, per Jacobian-vector product (one direction, and two as the sensitivity
//! stages ask), per state Jacobian and per transposed product, for problems/ex4.toml
//! (`dc_motor_drive`) and problems/ex4-equations.toml (models/dc_motor_drive.toml), and for
//! the 200-state nozzle as built in and as generated equations (benches/README.md, section 4).
//! Each call moves t and x a little, so no call repeats the previous one's time.
//!
//! Run with `cargo bench --bench equations`; with `-- --fits` (and RAYON_NUM_THREADS=1 for one
//! thread) it fits ex4 and ex4-equations in turn, FIT_REPS times each (default 15), instead.

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use ident::fit::{self, Overrides};
use ident::model::Model;
use ident::problem::Problem;

const CALLS: usize = 200_000;
const REPS: usize = 9;

/// Nanoseconds per call of `f(k)` over `calls` calls.
fn per_call(calls: usize, mut f: impl FnMut(usize)) -> f64 {
    let clock = Instant::now();
    for k in 0..calls {
        f(k);
    }
    clock.elapsed().as_secs_f64() * 1e9 / calls as f64
}

/// One model at one point, with the buffers of every method.
struct Bench<'a> {
    model: &'a dyn Model,
    x0: Vec<f64>,
    p: Vec<f64>,
    x: Vec<f64>,
    f: Vec<f64>,
    df: Vec<f64>,
    vx: Vec<f64>,
    vp: Vec<f64>,
    gx: Vec<f64>,
    gp: Vec<f64>,
    lambda: Vec<f64>,
}

impl<'a> Bench<'a> {
    fn new(model: &'a dyn Model, x0: &[f64], p: &[f64]) -> Self {
        let (n, np) = (x0.len(), p.len());
        Bench {
            model,
            x0: x0.to_vec(),
            p: p.to_vec(),
            x: x0.to_vec(),
            f: vec![0.0; n],
            df: vec![0.0; 2 * n],
            vx: (0..2 * n).map(|i| 0.1 * (i as f64 + 1.0)).collect(),
            vp: (0..2 * np).map(|i| if i % (np + 1) == 0 { 1.0 } else { 0.0 }).collect(),
            gx: vec![0.0; n],
            gp: vec![0.0; np],
            lambda: (0..n).map(|i| 1.0 / (i as f64 + 1.0)).collect(),
        }
    }

    /// Moves x and t with the call number, so that no call repeats the previous one's point.
    fn at(&mut self, k: usize) -> f64 {
        for (i, v) in self.x.iter_mut().enumerate() {
            *v = self.x0[i] + 1e-3 * ((k + i) % 7) as f64;
        }
        1e-3 * (k % 1000) as f64
    }

    /// ns per call of method `which`: rhs, JVP (1 direction), JVP (2), jacobian_x, rhs_vjp.
    fn method(&mut self, which: usize, calls: usize) -> f64 {
        let (n, np) = (self.x0.len(), self.p.len());
        let m = self.model;
        match which {
            0 => per_call(calls, |k| {
                let t = self.at(k);
                m.rhs(t, black_box(&self.x), &self.p, &mut self.f);
                black_box(&self.f);
            }),
            1 => per_call(calls, |k| {
                let t = self.at(k);
                m.rhs_jvp(t, black_box(&self.x), &self.p, &self.vx[..n], &self.vp[..np], &mut self.f, &mut self.df[..n]);
                black_box(&self.df);
            }),
            2 => per_call(calls, |k| {
                let t = self.at(k);
                m.rhs_jvp_many(t, black_box(&self.x), &self.p, &self.vx, &self.vp, &mut self.f, &mut self.df);
                black_box(&self.df);
            }),
            3 => per_call(calls / 10, |k| {
                let t = self.at(k);
                let mut sum = 0.0;
                m.jacobian_x(t, black_box(&self.x), &self.p, &mut |_, _, v| sum += v);
                black_box(sum);
            }),
            _ => per_call(calls, |k| {
                let t = self.at(k);
                m.rhs_vjp(t, black_box(&self.x), &self.p, &self.lambda, &mut self.gx, &mut self.gp);
                black_box(&self.gx);
            }),
        }
    }
}

/// The five methods' least ns per call over `REPS` runs, for two models measured in turn (so
/// that a slow spell of the shared machine hits both alike).
fn costs(a: &mut Bench, b: &mut Bench, calls: usize) -> ([f64; 5], [f64; 5]) {
    let (mut ca, mut cb) = ([f64::INFINITY; 5], [f64::INFINITY; 5]);
    for _ in 0..REPS {
        for which in 0..5 {
            ca[which] = ca[which].min(a.method(which, calls));
            cb[which] = cb[which].min(b.method(which, calls));
        }
    }
    (ca, cb)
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

/// Fits of the two problems taken in turn, `reps` each: (least, median) wall seconds of each.
fn fit_times(a: &Problem, b: &Problem, reps: usize) -> [(f64, f64); 2] {
    let time = |p: &Problem| {
        let clock = Instant::now();
        let run = fit::fit(p, Overrides::default(), &|_| {}).unwrap_or_else(|e| {
            eprintln!("{e}");
            std::process::exit(1)
        });
        black_box(run.estimate.best.objective);
        clock.elapsed().as_secs_f64()
    };
    let (mut ta, mut tb) = (Vec::new(), Vec::new());
    for k in 0..reps {
        // Alternate which goes first, so that a slow spell of the machine hits both alike.
        if k % 2 == 0 {
            ta.push(time(a));
            tb.push(time(b));
        } else {
            tb.push(time(b));
            ta.push(time(a));
        }
    }
    [ta, tb].map(|mut t| {
        t.sort_by(f64::total_cmp);
        (t[0], t[t.len() / 2])
    })
}

fn main() {
    if std::env::args().any(|a| a == "--fits") {
        let reps: usize = std::env::var("FIT_REPS").ok().and_then(|v| v.parse().ok()).unwrap_or(15);
        println!("| problem | least wall (s) | median wall (s) |");
        println!("| --- | ---: | ---: |");
        for (x, y) in [("problems/ex4.toml", "problems/ex4-equations.toml")] {
            let (a, b) = (load(x), load(y));
            let [ra, rb] = fit_times(&a, &b, reps);
            println!("| {} | {:.3} | {:.3} |", a.name, ra.0, ra.1);
            println!("| {} | {:.3} | {:.3} |", b.name, rb.0, rb.1);
            println!("| ratio | {:.3} | {:.3} |", rb.0 / ra.0, rb.1 / ra.1);
        }
        return;
    }
    if Path::new("models/nozzle200.toml").exists() {
        // Reading the file, parsing and checking every expression (which compiles once), then
        // one more compile as each experiment does: the least of REPS.
        let (mut read, mut compile) = (f64::INFINITY, f64::INFINITY);
        let mut sizes = (0, 0, 0);
        for _ in 0..REPS {
            let clock = Instant::now();
            let d = ident::problem::load_model_file(Path::new("models/nozzle200.toml"), "nozzle200").unwrap_or_else(|e| {
                eprintln!("{e}");
                std::process::exit(1)
            });
            read = read.min(clock.elapsed().as_secs_f64());
            let clock = Instant::now();
            let m = d.compile(&Default::default(), Vec::new()).unwrap_or_else(|e| {
                eprintln!("{e}");
                std::process::exit(1)
            });
            compile = compile.min(clock.elapsed().as_secs_f64());
            let (rhs, outputs) = m.tape_lengths();
            sizes = (d.text().states.len(), rhs, outputs);
        }
        println!(
            "models/nozzle200.toml: {} states; read, parsed and checked in {:.2} ms, compiled in {:.2} ms; {} instructions for the right-hand side, {} for the outputs\n",
            sizes.0,
            read * 1e3,
            compile * 1e3,
            sizes.1,
            sizes.2
        );
    }
    println!("| model | rhs (ns) | JVP, 1 direction (ns) | JVP, 2 directions (ns) | jacobian_x (ns) | rhs_vjp (ns) |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: |");
    let mut pairs = vec![("problems/ex4.toml", "problems/ex4-equations.toml", CALLS)];
    if Path::new("benches/nozzle200-equations.toml").exists() {
        pairs.push(("benches/nozzle200.toml", "benches/nozzle200-equations.toml", CALLS / 50));
    }
    for (built_in, equations, calls) in pairs {
        let (a, b) = (load(built_in), load(equations));
        let (ea, eb) = (&a.experiments[0], &b.experiments[0]);
        let mut ba = Bench::new(ea.model.as_ref(), &ea.x0, &a.parameter_values());
        let mut bb = Bench::new(eb.model.as_ref(), &eb.x0, &b.parameter_values());
        let (ca, cb) = costs(&mut ba, &mut bb, calls);
        row(&format!("{} (built-in {})", a.name, a.model_kind), ca);
        row(&format!("{} (equations)", b.name), cb);
        let r = ratio(cb, ca);
        println!("| ratio equations / built-in | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |", r[0], r[1], r[2], r[3], r[4]);
    }
}
