//! `ident fit P.toml [--out DIR] [--starts N] [--seed S] [--gradient forward|adjoint|fd] [--quiet]`

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;

use crate::fit::{self, Overrides};
use crate::problem::{GradientKind, Problem};
use crate::report;

#[derive(clap::Args)]
pub struct Args {
    /// The problem file
    problem: PathBuf,
    /// Output folder (default: the problem's [report] out, else reports/<name>)
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Number of multistart runs (default: the problem's [fit] starts)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    starts: Option<u64>,
    /// Seed of the multistart design (default: the problem's [fit] seed)
    #[arg(long, value_name = "S")]
    seed: Option<u64>,
    /// How the residuals are differentiated
    #[arg(long, value_parser = ["forward", "adjoint", "fd"])]
    gradient: Option<String>,
    /// No progress bar and no summary on standard output
    #[arg(long)]
    quiet: bool,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let problem = Problem::load(&args.problem)?;
    let overrides = Overrides {
        starts: args.starts.map(|n| n as usize),
        seed: args.seed,
        gradient: args.gradient.as_deref().and_then(GradientKind::from_name),
    };
    let starts = overrides.starts.unwrap_or(problem.fit.starts);
    let bar = super::show_progress(args.quiet).then(|| {
        let bar = indicatif::ProgressBar::new(starts as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} starts, {elapsed}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar.set_message(format!("fitting {}", problem.name));
        bar
    });
    let progress = |done: usize| {
        if let Some(bar) = &bar {
            bar.set_position(done as u64);
        }
    };
    let run = fit::fit(&problem, overrides, &progress).map_err(|e| match e {
        // Problem errors name the file already.
        fit::FitError::Problem(e) => anyhow::Error::new(e),
        other => anyhow::Error::new(other).context(super::shown(&args.problem)),
    })?;
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let out = args.out.clone().unwrap_or_else(|| super::default_out_dir(&problem));
    let summary = report::summary::summarise(&problem, &run, &command(&args));
    report::write_fit(&summary, &out)?;
    if !args.quiet {
        println!("{}: {} ({} starts, {} reached the best, {:.2} s)", problem.name, problem.title, run.starts, summary.multistart.best_hits, run.wall_s);
        for p in summary.estimated.iter().chain(&summary.noise) {
            println!(
                "  {:<12} {:>14}  +- {:<11} 95% [{}, {}]{}",
                p.name,
                sig(p.estimate),
                sig(p.std_error),
                sig(p.ci95.0),
                sig(p.ci95.1),
                if p.at_bound { "  at bound" } else { "" }
            );
        }
        println!("  objective {} ({}), report in {}", sig(summary.goodness.objective), summary.goodness.loss, out.join("report.md").display());
    }
    Ok(ExitCode::SUCCESS)
}

/// The command line that reproduces the report (paths as the user gave them).
fn command(args: &Args) -> String {
    let mut c = format!("ident fit {}", args.problem.display());
    if let Some(o) = &args.out {
        c.push_str(&format!(" --out {}", o.display()));
    }
    if let Some(n) = args.starts {
        c.push_str(&format!(" --starts {n}"));
    }
    if let Some(s) = args.seed {
        c.push_str(&format!(" --seed {s}"));
    }
    if let Some(g) = &args.gradient {
        c.push_str(&format!(" --gradient {g}"));
    }
    c
}

fn sig(v: f64) -> String {
    crate::report::numbers::sig(v, 6)
}
