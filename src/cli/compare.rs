//! `ident compare A.toml B.toml ... [--out DIR] [--starts N] [--seed S] [--quiet]`: fits each
//! problem and writes one comparison (compare.json, report.md, overlay plots).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;

use crate::fit::{self, Overrides};
use crate::problem::Problem;
use crate::report;

#[derive(clap::Args)]
pub struct Args {
    /// The problem files, fitted to the same data by different models or settings
    #[arg(required = true, num_args = 1..)]
    problems: Vec<PathBuf>,
    /// --out, --starts, --seed and --quiet, as for `fit`
    #[command(flatten)]
    fit: super::FitOptions,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let problems: Vec<Problem> = args.problems.iter().map(|p| Problem::load(p)).collect::<Result<_, _>>()?;
    let command = command(&args);
    let bar = super::progress_bar(args.fit.quiet, problems.len(), "problems", "comparing".to_string());
    let overrides = Overrides { starts: args.fit.starts.map(|n| n as usize), seed: args.fit.seed, gradient: None };
    let mut fits = Vec::new();
    for (i, (problem, path)) in problems.iter().zip(&args.problems).enumerate() {
        if crate::interrupt::requested() {
            break;
        }
        let run = match fit::fit(problem, overrides, &|_| {}) {
            Ok(run) => run,
            // A fit that an interruption left without a finished start is left out.
            Err(_) if crate::interrupt::requested() => break,
            Err(e) => return Err(super::fit_error(e, path)),
        };
        fits.push(report::summary::summarise(problem, &run, &command));
        if let Some(bar) = &bar {
            bar.set_position(i as u64 + 1);
        }
    }
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let interrupted = crate::interrupt::requested().then(|| {
        let cut = fits.iter().filter(|f| f.interrupted.is_some()).count();
        format!(
            "stopped by SIGINT: {} of {} problems fitted ({} of them with part of their starts); the ranking is over those",
            fits.len(),
            problems.len(),
            cut
        )
    });
    if fits.is_empty() {
        anyhow::bail!("no problem was fitted before the interruption");
    }
    let comparison = report::compare::rank(&fits);
    let out = args.fit.out.clone().unwrap_or_else(|| PathBuf::from("reports").join("compare"));
    report::compare::write(&fits, &comparison, &command, interrupted.as_deref(), &out)?;
    if !args.fit.quiet {
        for w in &comparison.warnings {
            eprintln!("warning: {w}");
        }
        for (i, f) in fits.iter().enumerate() {
            let g = &f.goodness;
            println!(
                "  {:<14} objective {:>12}  k {}  {} {:>12}  delta {:>8}  weight {:>6}{}",
                f.problem,
                super::sig(g.objective),
                g.n_params,
                comparison.criterion,
                super::sig(if comparison.criterion == "AICc" { g.aicc } else { g.aic }),
                super::sig(comparison.delta[i]),
                super::sig(comparison.weight[i]),
                if comparison.white[i] { "" } else { "  residuals not white" }
            );
        }
        let preferred = &fits[comparison.preferred].problem;
        let report = out.join("report.md");
        match (comparison.evidence_ratio, comparison.log10_evidence_ratio) {
            (Some(e), _) if e.is_finite() => println!("preferred: {preferred}, {} times as likely as the runner-up; report in {}", super::sig(e), report.display()),
            (_, Some(l)) => println!("preferred: {preferred}, 10^{} times as likely as the runner-up; report in {}", super::sig(l), report.display()),
            _ => println!("preferred: {preferred} (the only fit); report in {}", report.display()),
        }
    }
    Ok(super::finished(interrupted.is_some()))
}

/// The command line that reproduces the comparison (paths as the user gave them).
fn command(args: &Args) -> String {
    let mut c = String::from("ident compare");
    for p in &args.problems {
        c.push_str(&format!(" {}", p.display()));
    }
    c.push_str(&args.fit.options());
    c
}
