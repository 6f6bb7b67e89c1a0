//! `ident stiffness P.toml [--out DIR] [--json]`

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use serde_json::json;

use crate::objective::{self, Layout};
use crate::problem::Problem;
use crate::report::stiffness as write;

#[derive(clap::Args)]
pub struct Args {
    /// The problem file
    problem: PathBuf,
    /// Write DIR/stiffness.json and DIR/stiffness.md
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print the JSON object on standard output instead of the readable report
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let problem = Problem::load(&args.problem)?;
    let layout = Layout::new(&problem);
    let theta: Vec<f64> = problem.estimated().iter().map(|p| p.initial).collect();
    let mut entries = Vec::new();
    let mut markdown = format!("# Stiffness analysis: {}\n\n{}\n\n", problem.name, problem.title);
    markdown.push_str(&format!(
        "Model `{}`, tolerances rtol = {:e}, atol = {:e}, parameters at their initial values.\n\n",
        problem.model_kind, problem.solver.rtol, problem.solver.atol
    ));
    for exp in &problem.experiments {
        let (p, x0) = layout.apply(exp, &theta);
        let analysis = objective::analyse(&problem, exp, &p, &x0).with_context(|| format!("experiment \"{}\"", exp.name))?;
        entries.push(write::experiment_json(&exp.name, &analysis));
        markdown.push_str(&write::experiment_markdown(&exp.name, &analysis));
    }
    markdown.push_str(&format!("Reproduce with `ident stiffness {}`.\n", args.problem.display()));
    let doc = json!({"problem": problem.name, "experiments": entries});
    match (&args.out, args.json) {
        (Some(dir), _) => {
            std::fs::create_dir_all(dir).with_context(|| format!("{}", dir.display()))?;
            let j = dir.join("stiffness.json");
            crate::report::write_atomically(&j, (serde_json::to_string_pretty(&doc)? + "\n").as_bytes()).with_context(|| format!("{}", j.display()))?;
            let m = dir.join("stiffness.md");
            crate::report::write_atomically(&m, markdown.as_bytes()).with_context(|| format!("{}", m.display()))?;
            if args.json {
                println!("{}", serde_json::to_string_pretty(&doc)?);
            }
        }
        (None, true) => println!("{}", serde_json::to_string_pretty(&doc)?),
        (None, false) => print!("{markdown}"),
    }
    Ok(ExitCode::SUCCESS)
}
