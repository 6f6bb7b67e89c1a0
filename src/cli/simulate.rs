//! `ident simulate P.toml [--set NAME=VALUE ...] [--noise] [--noise-seed S] [--out FILE.csv]`
//! `ident simulate P.toml --work [--sensitivities] [--repeat N]`

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, bail, Context, Result};
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

use crate::objective::{self, Layout};
use crate::problem::{Problem, Sigma};
use crate::report::table::{write_csv, Column};

#[derive(clap::Args)]
pub struct Args {
    /// The problem file
    problem: PathBuf,
    /// Override a parameter (or x0.<state>) value; repeatable
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Add Gaussian noise with each observable's sigma
    #[arg(long)]
    noise: bool,
    /// Seed of the noise generator
    #[arg(long, value_name = "S", default_value_t = 1)]
    noise_seed: u64,
    /// Output CSV (default: standard output); several experiments get their name as a suffix.
    /// For a PEtab problem: the simulation table (TSV)
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// PEtab problems: print {"llh", "chi2", "nllh", "log_prior"} on standard output
    #[arg(long)]
    json: bool,
    /// Print a JSON object instead: each experiment's observables at its sample times, as the fit
    /// computes them, with the integrator, its work counters and the wall and CPU time of the solve
    #[arg(long, conflicts_with_all = ["noise", "out", "json"])]
    work: bool,
    /// With --work: the observables' derivatives by each estimated parameter (forward sensitivities)
    #[arg(long, requires = "work")]
    sensitivities: bool,
    /// With --work: time the solve as the median of N runs
    #[arg(long, value_name = "N", default_value_t = 1, requires = "work",
          value_parser = clap::value_parser!(u64).range(1..=1000))]
    repeat: u64,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let mut problem = Problem::load(&args.problem)?;
    for assignment in &args.set {
        let (name, value) = parse_assignment(assignment)?;
        problem.set_value(name, value)?;
    }
    let layout = Layout::new(&problem);
    let theta: Vec<f64> = problem.estimated().iter().map(|p| p.initial).collect();
    if args.work {
        let report = super::work::report(&problem, &theta, args.sensitivities, args.repeat as usize)
            .map_err(|e| e.context(super::shown(&args.problem)))?;
        println!("{}", serde_json::to_string(&report)?);
        return Ok(ExitCode::SUCCESS);
    }
    let options = objective::solver_options(&problem);
    if problem.petab.is_some() {
        if args.noise {
            bail!("{}: --noise is for TOML problems (a PEtab problem's noise model is its own)", args.problem.display());
        }
        return petab(&problem, &layout, &theta, &options, args.out.as_deref(), args.json);
    }
    if args.json {
        bail!("{}: --json is for PEtab problems", args.problem.display());
    }
    let mut rng = StdRng::seed_from_u64(args.noise_seed);
    let several = problem.experiments.len() > 1;
    for exp in &problem.experiments {
        let (p, x0) = layout.apply(exp, &theta);
        let (method, _) = objective::choose_method(&problem, exp, &p, &x0)
            .with_context(|| format!("experiment \"{}\"", exp.name))?;
        let prediction = objective::predict(exp, &p, &x0, method, &options, None)
            .with_context(|| format!("experiment \"{}\"", exp.name))?;
        let mut columns = vec![Column { name: exp.time_column.clone(), values: exp.times.clone() }];
        for (obs, values) in exp.observables.iter().zip(prediction.values) {
            let mut values = values;
            if args.noise {
                let sigma = match obs.sigma {
                    Sigma::Fixed(s) => s,
                    Sigma::Estimate | Sigma::Output(_) => bail!(
                        "{}: observable \"{}\" has sigma = \"estimate\": --noise needs a number",
                        args.problem.display(),
                        obs.output
                    ),
                };
                let normal = Normal::new(0.0, sigma).map_err(|e| anyhow!("sigma {sigma}: {e}"))?;
                values.iter_mut().for_each(|v| *v += normal.sample(&mut rng));
            }
            columns.push(Column { name: obs.column.clone(), values });
        }
        match &args.out {
            Some(out) => {
                let path = if several { with_suffix(out, &exp.name) } else { out.clone() };
                write_csv(&path, &columns)?;
            }
            None => {
                if several {
                    println!("# experiment {}", exp.name);
                }
                print!("{}", crate::report::table::csv_text(&columns)?);
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn parse_assignment(s: &str) -> Result<(&str, f64)> {
    let (name, value) = s.split_once('=').ok_or_else(|| anyhow!("--set {s}: expected NAME=VALUE"))?;
    let value: f64 = value.trim().parse().map_err(|_| anyhow!("--set {s}: \"{value}\" is not a number"))?;
    if !value.is_finite() {
        bail!("--set {s}: the value must be finite");
    }
    Ok((name.trim(), value))
}

/// `out.csv` with experiment `a` becomes `out_a.csv`.
fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let ext = path.extension().map(|e| format!(".{}", e.to_string_lossy())).unwrap_or_default();
    path.with_file_name(format!("{stem}_{suffix}{ext}"))
}

/// A PEtab problem at its nominal values: the simulation table (the measurement table with
/// `simulation` in place of `measurement`) and the PEtab figures.
fn petab(
    problem: &Problem,
    layout: &Layout,
    theta: &[f64],
    options: &crate::ode::SolverOptions,
    out: Option<&Path>,
    json: bool,
) -> Result<ExitCode> {
    let tables = problem.petab.as_ref().expect("a PEtab problem");
    let mut predictions = Vec::with_capacity(problem.experiments.len());
    for exp in &problem.experiments {
        let start = layout.start(exp, theta, options, false).with_context(|| format!("experiment \"{}\": pre-equilibration", exp.name))?;
        let (p, x0) = (start.p, start.x0);
        let (method, _) =
            objective::choose_method(problem, exp, &p, &x0).with_context(|| format!("experiment \"{}\"", exp.name))?;
        let prediction = objective::predict(exp, &p, &x0, method, options, None)
            .with_context(|| format!("experiment \"{}\"", exp.name))?;
        predictions.push(prediction);
    }
    let mut table = String::new();
    let columns: Vec<&str> =
        tables.measurement_columns.iter().map(|c| if c == "measurement" { "simulation" } else { c.as_str() }).collect();
    table.push_str(&columns.join("\t"));
    table.push('\n');
    for m in &tables.measurements {
        let simulated = predictions[m.experiment].values[m.observable][m.sample];
        let cells: Vec<String> = tables
            .measurement_columns
            .iter()
            .map(|c| if c == "measurement" { format!("{simulated:?}") } else { m.row.get(c).unwrap_or("").to_string() })
            .collect();
        table.push_str(&cells.join("\t"));
        table.push('\n');
    }
    match out {
        Some(path) => std::fs::write(path, &table).with_context(|| format!("cannot write {}", path.display()))?,
        None if !json => print!("{table}"),
        None => {}
    }
    if json {
        let l = objective::likelihood::evaluate(problem, layout, &predictions, theta);
        let number = |v: f64| if v.is_finite() { serde_json::json!(v) } else { serde_json::Value::Null };
        let value = serde_json::json!({
            "llh": number(l.llh), "chi2": number(l.chi2), "nllh": number(l.nllh), "log_prior": number(l.log_prior),
        });
        println!("{value}");
    }
    Ok(ExitCode::SUCCESS)
}
