//! `ident simulate P.toml [--set NAME=VALUE ...] [--noise] [--noise-seed S] [--out FILE.csv]`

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
    /// Output CSV (default: standard output); several experiments get their name as a suffix
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let mut problem = Problem::load(&args.problem)?;
    for assignment in &args.set {
        let (name, value) = parse_assignment(assignment)?;
        problem.set_value(name, value)?;
    }
    let layout = Layout::new(&problem);
    let theta: Vec<f64> = problem.estimated().iter().map(|p| p.initial).collect();
    let options = objective::solver_options(&problem);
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
                    Sigma::Estimate => bail!(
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
