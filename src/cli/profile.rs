//! `ident profile P.toml [--out DIR] [--starts N] [--seed S] [--quiet]`: the fit, then the
//! profile likelihood of every estimated parameter; writes profile.json, profile.md and a plot
//! per parameter (the fit's own report is `ident fit`'s).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;

use crate::fit::{self, Overrides};
use crate::problem::Problem;
use crate::report;

#[derive(clap::Args)]
pub struct Args {
    /// The problem file
    problem: PathBuf,
    /// Output folder (default: the problem's [report] out, else reports/<name>)
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Number of multistart runs of the fit (default: the problem's [fit] starts)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    starts: Option<u64>,
    /// Seed of the multistart design (default: the problem's [fit] seed)
    #[arg(long, value_name = "S")]
    seed: Option<u64>,
    /// No progress bar and no summary on standard output
    #[arg(long)]
    quiet: bool,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let problem = Problem::load(&args.problem)?;
    let overrides = Overrides { starts: args.starts.map(|n| n as usize), seed: args.seed, gradient: None };
    let starts = overrides.starts.unwrap_or(problem.fit.starts);
    let n_params = problem.estimated().len();
    let bar = super::show_progress(args.quiet).then(|| {
        let bar = indicatif::ProgressBar::new(starts as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len}, {elapsed}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar.set_message(format!("fitting {} (starts)", problem.name));
        bar
    });
    let fitting = |done: usize| {
        if let Some(bar) = &bar {
            bar.set_position(done as u64);
        }
    };
    let profiling = |done: usize| {
        if let Some(bar) = &bar {
            if bar.length() != Some(n_params as u64) {
                bar.set_message(format!("profiling {} (parameters)", problem.name));
                bar.set_length(n_params as u64);
            }
            bar.set_position(done as u64);
        }
    };
    let (run, profiles) = fit::profile(&problem, overrides, &fitting, &profiling).map_err(|e| match e {
        fit::FitError::Problem(e) => anyhow::Error::new(e),
        other => anyhow::Error::new(other).context(super::shown(&args.problem)),
    })?;
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let out = args.out.clone().unwrap_or_else(|| super::default_out_dir(&problem));
    let summary = report::summary::summarise(&problem, &run, &command(&args));
    report::profile::write(&summary, &run.estimate.uncertainty, &profiles, &out)?;
    if !args.quiet {
        println!("{}: profile likelihood, 95% likelihood-ratio intervals (Wald in brackets)", problem.name);
        let end = |v: Option<f64>| v.map_or_else(|| "open".to_string(), sig);
        for (pr, row) in profiles.iter().zip(&summary.estimated) {
            println!(
                "  {:<12} {:>14}  [{}, {}]  (Wald [{}, {}]){}",
                pr.name,
                sig(pr.estimate),
                end(pr.ci95[0]),
                end(pr.ci95[1]),
                sig(row.ci95.0),
                sig(row.ci95.1),
                if pr.identifiable { "" } else { "  not identifiable" }
            );
        }
        println!("  report in {}", out.join("profile.md").display());
    }
    Ok(ExitCode::SUCCESS)
}

/// The command line that reproduces the outputs (paths as the user gave them).
fn command(args: &Args) -> String {
    let mut c = format!("ident profile {}", args.problem.display());
    if let Some(o) = &args.out {
        c.push_str(&format!(" --out {}", o.display()));
    }
    if let Some(n) = args.starts {
        c.push_str(&format!(" --starts {n}"));
    }
    if let Some(s) = args.seed {
        c.push_str(&format!(" --seed {s}"));
    }
    c
}

fn sig(v: f64) -> String {
    crate::report::numbers::sig(v, 6)
}
