//! `ident profile P.toml [--out DIR] [--starts N] [--seed S] [--quiet]`: the fit, then the
//! profile likelihood of every estimated parameter; writes profile.json, profile.md and a plot
//! per parameter (the fit's own report is `ident fit`'s).

use std::process::ExitCode;

use anyhow::Result;

use crate::fit::{self, Overrides};
use crate::problem::Problem;
use crate::report;

#[derive(clap::Args)]
pub struct Args {
    /// The problem file
    problem: std::path::PathBuf,
    #[command(flatten)]
    fit: super::FitOptions,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let problem = Problem::load(&args.problem)?;
    let overrides = Overrides { starts: args.fit.starts.map(|n| n as usize), seed: args.fit.seed, gradient: None };
    let starts = overrides.starts.unwrap_or(problem.fit.starts);
    let n_params = problem.estimated().len();
    let bar = super::progress_bar(args.fit.quiet, starts, "done", format!("fitting {} (starts)", problem.name));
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
    let (run, profiles) = fit::profile(&problem, overrides, &fitting, &profiling).map_err(|e| super::fit_error(e, &args.problem))?;
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let out = args.fit.out.clone().unwrap_or_else(|| super::default_out_dir(&problem));
    let summary = report::summary::summarise(&problem, &run, &command(&args));
    let interrupted = crate::interrupt::requested();
    report::profile::write(&summary, &run.estimate.uncertainty, &profiles, interrupted, &out)?;
    if !args.fit.quiet {
        println!("{}: profile likelihood, 95% likelihood-ratio intervals (Wald in brackets)", problem.name);
        let end = |v: Option<f64>| v.map_or_else(|| "open".to_string(), super::sig);
        for (pr, row) in profiles.iter().zip(&summary.estimated) {
            println!(
                "  {:<12} {:>14}  [{}, {}]  (Wald [{}, {}]){}",
                pr.name,
                super::sig(pr.estimate),
                end(pr.ci95[0]),
                end(pr.ci95[1]),
                super::sig(row.ci95.0),
                super::sig(row.ci95.1),
                if pr.identifiable { "" } else { "  not identifiable" }
            );
        }
        println!("  report in {}", out.join("profile.md").display());
    }
    Ok(super::finished(interrupted))
}

/// The command line that reproduces the outputs (paths as the user gave them).
fn command(args: &Args) -> String {
    format!("ident profile {}{}", args.problem.display(), args.fit.options())
}
