//! The command line: a thin layer that parses arguments, calls the library, and turns every
//! failure into one line on stderr with exit status 1 (2 for wrong usage, from clap).

mod bootstrap;
mod check;
mod compare;
mod fit;
mod gradcheck;
mod merge;
mod models;
mod profile;
mod simulate;
mod slurm;
mod stiffness;
mod work;

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "ident", version, about = "System identification of grey-box ODE models")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Estimate the parameters; writes fit.json, report.md, SVG plots and residuals.csv
    Fit(fit::Args),
    /// Run the model at the problem's parameter values and write the observables as CSV
    Simulate(simulate::Args),
    /// Jacobian eigenvalues, stiffness ratio and the integrator it would pick, with the reason
    Stiffness(stiffness::Args),
    /// The objective's gradient by forward sensitivities, the adjoint and finite differences
    Gradcheck(gradcheck::Args),
    /// Fit every problem with [expect] (or those named) and compare the estimates
    Check(check::Args),
    /// Profile likelihood of each estimated parameter, with its 95% likelihood-ratio interval
    Profile(profile::Args),
    /// Fit several problems (different models of the same data) and rank them by AICc
    Compare(compare::Args),
    /// Parametric bootstrap: refits of datasets simulated at the estimate, against the Wald intervals
    Bootstrap(bootstrap::Args),
    /// List the built-in models, or describe one
    Models(models::Args),
    /// Merge the shards in DIR/shards into the outputs of the unsharded command
    Merge(merge::Args),
    /// Write (and with --submit, submit) a Slurm job array of shards and the job that merges them
    Slurm(slurm::Args),
}

pub fn main() -> ExitCode {
    restore_default_sigpipe();
    crate::interrupt::install();
    std::panic::set_hook(Box::new(|info| {
        // A panic is a bug in ident, never the user's fault: say so in one line, no backtrace.
        let what = info.payload().downcast_ref::<&str>().map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let at = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
        eprintln!("error: internal error{at}: {what} (this is a bug in ident)");
    }));
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(e.exit_code().clamp(0, 255) as u8);
        }
    };
    let result = match cli.command {
        Command::Fit(a) => fit::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Stiffness(a) => stiffness::run(a),
        Command::Gradcheck(a) => gradcheck::run(a),
        Command::Check(a) => check::run(a),
        Command::Profile(a) => profile::run(a),
        Command::Compare(a) => compare::run(a),
        Command::Bootstrap(a) => bootstrap::run(a),
        Command::Models(a) => models::run(a),
        Command::Merge(a) => merge::run(a),
        Command::Slurm(a) => slurm::run(a),
    };
    match result {
        Ok(code) => code,
        // Whatever failed after an interruption failed because of it (no start finished, say):
        // the status says interrupted, as the shell expects of a Ctrl-C.
        Err(e) if crate::interrupt::requested() => {
            eprintln!("error: interrupted: {}", one_line(&cause_chain(&e)));
            ExitCode::from(crate::interrupt::EXIT_STATUS)
        }
        Err(e) => {
            eprintln!("error: {}", one_line(&cause_chain(&e)));
            ExitCode::from(1)
        }
    }
}

/// The error and its causes joined by ": ", leaving out a cause that the message before it
/// already quotes (an error type that prints its source would otherwise say it twice).
fn cause_chain(e: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if !parts.last().is_some_and(|p| p.contains(&text)) {
            parts.push(text);
        }
    }
    parts.join(": ")
}

/// Joins a message onto one line: the contract promises a one-line cause.
fn one_line(message: &str) -> String {
    message.split('\n').map(str::trim).filter(|s| !s.is_empty()).collect::<Vec<_>>().join(" ")
}

/// The exit status of a command whose outputs are written: 130 when SIGINT cut its work short.
fn finished(interrupted: bool) -> ExitCode {
    if interrupted {
        ExitCode::from(crate::interrupt::EXIT_STATUS)
    } else {
        ExitCode::SUCCESS
    }
}

/// Whether long work may draw a progress bar: only on a terminal and without --quiet.
fn show_progress(quiet: bool) -> bool {
    !quiet && std::io::stdout().is_terminal() && std::io::stderr().is_terminal()
}

/// The options of every command that fits.
#[derive(clap::Args)]
struct FitOptions {
    /// Output folder (default: the problem's [report] out, else reports/<name>; compare: reports/compare)
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Number of multistart runs (default: the problem's [fit] starts)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=crate::problem::MAX_STARTS))]
    starts: Option<u64>,
    /// Seed of the multistart design (default: the problem's [fit] seed)
    #[arg(long, value_name = "S")]
    seed: Option<u64>,
    /// No progress bar and no summary on standard output
    #[arg(long)]
    quiet: bool,
}

impl FitOptions {
    /// The options as the reproduce line writes them (paths as the user gave them).
    fn options(&self) -> String {
        let mut c = String::new();
        if let Some(o) = &self.out {
            c.push_str(&format!(" --out {}", o.display()));
        }
        if let Some(n) = self.starts {
            c.push_str(&format!(" --starts {n}"));
        }
        if let Some(s) = self.seed {
            c.push_str(&format!(" --seed {s}"));
        }
        c
    }
}

/// The options of every command whose work is made of independent units (SPEC.md "Runs spread
/// over a cluster").
#[derive(clap::Args, Clone, Default)]
struct ShardOptions {
    /// Do only the units u with u mod N = K, writing DIR/shards/K-of-N.json (merge with `ident
    /// merge DIR`); "auto": K and N from SLURM_ARRAY_TASK_ID/_MIN/_COUNT, else JOB_COMPLETION_INDEX and --shards
    #[arg(long, value_name = "K/N|auto")]
    shard: Option<String>,
    /// The number of shards, for --shard auto under an indexed job (JOB_COMPLETION_INDEX)
    #[arg(long, value_name = "N", requires = "shard", value_parser = clap::value_parser!(u64).range(1..=crate::shards::MAX_SHARDS as u64))]
    shards: Option<u64>,
    /// Worker threads (default: RAYON_NUM_THREADS when set, else one per core)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=4096))]
    threads: Option<u64>,
}

impl ShardOptions {
    /// Sets the number of threads (once, before any parallel work) and reads the shard asked
    /// for, if any.
    fn apply(&self) -> anyhow::Result<Option<crate::shards::Shard>> {
        if let Some(n) = self.threads {
            // Fails only when the pool already exists, i.e. never here: main has run nothing
            // parallel yet.
            let _ = rayon::ThreadPoolBuilder::new().num_threads(n as usize).build_global();
        }
        let env = |name: &str| std::env::var(name).ok();
        Ok(match &self.shard {
            None => None,
            Some(text) => Some(crate::shards::Shard::parse(text, self.shards.map(|n| n as usize), &env)?),
        })
    }
}

/// The identity of a run that shards must share: `command`, its problem files (as given) and
/// what they read, by content, and the settings that change results.
fn run_identity(
    command: &str,
    given: &[&std::path::Path],
    problems: &[&crate::problem::Problem],
    settings: std::collections::BTreeMap<String, serde_json::Value>,
    units_total: usize,
) -> anyhow::Result<crate::shards::RunIdentity> {
    let files: Vec<PathBuf> = problems.iter().flat_map(|p| crate::shards::problem_files(p)).collect();
    Ok(crate::shards::RunIdentity {
        ident_version: env!("CARGO_PKG_VERSION").to_string(),
        command: command.to_string(),
        problem: problems.first().map_or_else(String::new, |p| p.name.clone()),
        problem_files: given.iter().map(|p| shown(p)).collect(),
        digest: crate::shards::digest(&files, &settings)?,
        settings,
        units_total,
    })
}

/// The fit a shard of a profile or a bootstrap runs before its own units: every start, as the
/// unsharded command runs them (so the same fit in every shard), the problem as prepared for the
/// units, and the fit as the shard file keeps it (null when a stop request cut it short: a merge
/// takes it from a shard that finished it). None when a stop request came before any start had
/// a point.
#[allow(clippy::type_complexity)]
fn fit_before_units<'p>(
    problem: &'p crate::problem::Problem,
    overrides: crate::fit::Overrides,
    progress: &(dyn Fn(usize) + Sync),
    given: &std::path::Path,
) -> anyhow::Result<Option<(crate::fit::Prepared<'p>, crate::fit::FitRun, serde_json::Value)>> {
    let fitted = crate::fit::fit_units(problem, overrides, progress).map_err(|e| fit_error(e, given))?;
    let starts = overrides.starts.unwrap_or(problem.fit.starts);
    let record = if fitted.interrupted(starts) { serde_json::Value::Null } else { serde_json::to_value(&fitted)? };
    match crate::fit::finish_prepared(problem, overrides, &fitted) {
        Ok((prepared, run)) => Ok(Some((prepared, run, record))),
        Err(_) if crate::interrupt::requested() => Ok(None),
        Err(e) => Err(fit_error(e, given)),
    }
}

/// The shard file of a profile or a bootstrap that a stop request stopped before its fit had a
/// start: its units unfinished (those a previous run of the shard finished are kept), no fit.
fn stopped_before_units(
    out: &std::path::Path,
    shard: crate::shards::Shard,
    identity: crate::shards::RunIdentity,
    reproduce: String,
    quiet: bool,
) -> anyhow::Result<ExitCode> {
    let context = || serde_json::json!({ "fit": serde_json::Value::Null, "reproduce": reproduce });
    let (file, path) = crate::shards::run_shard(out, shard, identity, context, |_| Vec::new())?;
    report_shard(&file, &path, quiet);
    Ok(finished(true))
}

/// The summary line of a shard: how many of its units finished, and where it was written.
fn report_shard(file: &crate::shards::ShardFile, path: &std::path::Path, quiet: bool) {
    if !quiet {
        let done = file.finished().count();
        println!(
            "shard {}/{} of {}: {done} of {} units finished, written to {}",
            file.shard[0],
            file.shard[1],
            file.identity.problem,
            file.units.len(),
            path.display()
        );
    }
}

/// A bar over `len` items, labelled `message`, when long work may show one (`show_progress`).
fn progress_bar(quiet: bool, len: usize, unit: &str, message: String) -> Option<indicatif::ProgressBar> {
    show_progress(quiet).then(|| {
        let bar = indicatif::ProgressBar::new(len as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(&format!("{{msg}} [{{bar:30}}] {{pos}}/{{len}} {unit}, {{elapsed}}"))
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar.set_message(message);
        bar
    })
}

/// A fit's failure as one line: problem errors name the file already, the others get it.
fn fit_error(e: crate::fit::FitError, problem: &std::path::Path) -> anyhow::Error {
    match e {
        crate::fit::FitError::Problem(e) => anyhow::Error::new(e),
        other => anyhow::Error::new(other).context(shown(problem)),
    }
}

/// A number for the terminal summaries: six significant figures.
fn sig(v: f64) -> String {
    crate::report::numbers::sig(v, 6)
}

/// A path as the user wrote it relative to the current directory, for messages and reports.
fn shown(path: &std::path::Path) -> String {
    path.display().to_string()
}

fn default_out_dir(problem: &crate::problem::Problem) -> PathBuf {
    problem.report_out.clone().unwrap_or_else(|| PathBuf::from("reports").join(&problem.name))
}

/// Rust ignores SIGPIPE, so writing to a closed pipe (`ident models | head -1`) would fail every
/// later print. A command-line tool should just stop, as cat and grep do: restore the default
/// action, under which the system ends the process quietly.
fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any other thread exists; SIG_DFL is a valid
    // disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
