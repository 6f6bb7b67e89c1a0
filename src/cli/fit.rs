//! `ident fit P.toml [--out DIR] [--starts N] [--seed S] [--gradient forward|adjoint|fd] [--quiet]`

use std::process::ExitCode;

use anyhow::Result;

use crate::fit::{self, Overrides};
use crate::problem::{GradientKind, Problem};
use crate::report;

#[derive(clap::Args)]
pub struct Args {
    /// The problem file
    problem: std::path::PathBuf,
    #[command(flatten)]
    fit: super::FitOptions,
    /// How the residuals are differentiated
    #[arg(long, value_parser = ["forward", "adjoint", "fd", "auto"])]
    gradient: Option<String>,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let problem = Problem::load(&args.problem)?;
    let overrides = Overrides {
        starts: args.fit.starts.map(|n| n as usize),
        seed: args.fit.seed,
        gradient: args.gradient.as_deref().and_then(GradientKind::from_name),
    };
    let starts = overrides.starts.unwrap_or(problem.fit.starts);
    let bar = super::progress_bar(args.fit.quiet, starts, "starts", format!("fitting {}", problem.name));
    let progress = |done: usize| {
        if let Some(bar) = &bar {
            bar.set_position(done as u64);
        }
    };
    let run = fit::fit(&problem, overrides, &progress).map_err(|e| super::fit_error(e, &args.problem))?;
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let out = args.fit.out.clone().unwrap_or_else(|| super::default_out_dir(&problem));
    let summary = report::summary::summarise(&problem, &run, &command(&args));
    report::write_fit(&summary, &out)?;
    if !args.fit.quiet {
        println!("{}: {} ({} starts, {} reached the best, {:.2} s)", problem.name, problem.title, run.starts, summary.multistart.best_hits, run.wall_s);
        for p in summary.estimated.iter().chain(&summary.noise) {
            println!(
                "  {:<12} {:>14}  +- {:<11} 95% [{}, {}]{}",
                p.name,
                super::sig(p.estimate),
                super::sig(p.std_error),
                super::sig(p.ci95.0),
                super::sig(p.ci95.1),
                if p.at_bound { "  at bound" } else { "" }
            );
        }
        println!("  objective {} ({}), report in {}", super::sig(summary.goodness.objective), summary.goodness.loss, out.join("report.md").display());
    }
    Ok(super::finished(summary.interrupted.is_some()))
}

/// The command line that reproduces the report (paths as the user gave them).
fn command(args: &Args) -> String {
    let mut c = format!("ident fit {}", args.problem.display());
    c.push_str(&args.fit.options());
    if let Some(g) = &args.gradient {
        c.push_str(&format!(" --gradient {g}"));
    }
    c
}
