//! `report.md`: the fit for a person, in GitHub Markdown (tables, relative images), in the order
//! of SPEC.md "The report": problem, stiffness, estimates with their correlation, constraints,
//! multistart, fits and residuals per observable, residual distributions, goodness of fit,
//! counters, and the command that reproduces it.

use std::fmt::{self, Write};

use super::numbers::{read_together, sig};
use super::plots::{self, Kind, Plots};
use super::{FitSummary, ReportError};

/// Correlations at least this strong are printed bold: the two parameters are then close to
/// interchangeable in the data's eyes.
const STRONG_CORRELATION: f64 = 0.95;

pub fn render(s: &FitSummary, plots: &Plots) -> Result<String, ReportError> {
    let mut out = String::new();
    summary(&mut out, s)?;
    super::design::render(&mut out, &s.design)?;
    equations(&mut out, s, plots)?;
    stiffness(&mut out, s)?;
    estimates(&mut out, s)?;
    regularization(&mut out, s, plots)?;
    constraints(&mut out, s)?;
    multistart(&mut out, s, plots)?;
    fits(&mut out, s, plots)?;
    distributions(&mut out, s, plots)?;
    goodness(&mut out, s, plots)?;
    counters(&mut out, s)?;
    reproduce(&mut out, s)?;
    Ok(out)
}

/// A table cell: '|' would end the cell and a newline the row.
fn cell(text: &str) -> String {
    text.replace('|', "\\|").replace(['\n', '\r'], " ")
}

/// A name as inline code, safe inside a table cell.
pub(super) fn code(name: &str) -> String {
    let fence = if name.contains('`') { "``" } else { "`" };
    cell(&format!("{fence}{name}{fence}"))
}

pub(super) fn table(out: &mut String, header: &[&str], rows: &[Vec<String>]) -> fmt::Result {
    writeln!(out, "| {} |", header.iter().map(|h| cell(h)).collect::<Vec<_>>().join(" | "))?;
    writeln!(out, "|{}", " --- |".repeat(header.len()))?;
    for row in rows {
        writeln!(out, "| {} |", row.iter().map(|c| cell(c)).collect::<Vec<_>>().join(" | "))?;
    }
    writeln!(out)
}

pub(super) fn image(out: &mut String, alt: &str, file: &str) -> fmt::Result {
    let alt = alt.replace(['[', ']'], "");
    writeln!(out, "![{alt}]({file})\n")
}

fn yes_no(b: bool) -> String {
    if b { "yes" } else { "no" }.to_string()
}

fn or_none(text: String) -> String {
    if text.is_empty() {
        "none".into()
    } else {
        text
    }
}

fn summary(out: &mut String, s: &FitSummary) -> fmt::Result {
    let title = if s.title.is_empty() { &s.problem } else { &s.title };
    writeln!(out, "# {}\n", title.replace('\n', " "))?;
    if let Some(what) = &s.interrupted {
        writeln!(out, "**Interrupted:** {}.\n", cell(what))?;
    }
    if let Some(missing) = &s.incomplete {
        writeln!(
            out,
            "**Incomplete:** merged from the shards that finished; {} start(s) missing ({}): the estimate is the best of the others.\n",
            missing.len(),
            crate::report::numbers::index_list(missing)
        )?;
    }
    let n_obs: usize = s.experiments.iter().map(|e| e.observables.len()).sum();
    writeln!(
        out,
        "Fit of problem {} by `ident` {}: model {}, {} experiment(s), {} observable(s), {} data points, {} estimated parameter(s).\n",
        code(&s.problem),
        cell(&s.ident_version),
        code(&s.model),
        s.experiments.len(),
        n_obs,
        s.goodness.n_data,
        s.goodness.n_params
    )?;
    writeln!(out, "## Problem\n")?;
    let options = s.options.iter().map(|(k, v)| format!("{} = {}", code(k), code(v))).collect::<Vec<_>>().join(", ");
    let states = s.states.iter().map(|x| code(x)).collect::<Vec<_>>().join(", ");
    table(
        out,
        &["", ""],
        &[
            vec!["model".into(), code(&s.model)],
            vec!["options".into(), or_none(options)],
            vec!["states".into(), or_none(states)],
            vec!["loss".into(), s.goodness.loss.clone()],
            vec!["gradient".into(), s.gradient.clone()],
            vec!["optimiser".into(), format!("{} ({})", s.method, s.method_reason)],
        ],
    )?;

    writeln!(out, "### Estimated parameters\n")?;
    if s.estimated.is_empty() && s.noise.is_empty() {
        writeln!(out, "None.\n")?;
    } else {
        let rows: Vec<Vec<String>> = s
            .all_parameters()
            .map(|p| {
                vec![
                    code(&p.name),
                    p.unit.clone(),
                    sig(p.initial, 6),
                    sig(p.lower, 4),
                    sig(p.upper, 4),
                    p.scale.name().into(),
                ]
            })
            .collect();
        table(out, &["parameter", "unit", "initial", "lower", "upper", "scale"], &rows)?;
    }
    writeln!(out, "### Fixed parameters\n")?;
    if s.fixed.is_empty() {
        writeln!(out, "None.\n")?;
    } else {
        let rows: Vec<Vec<String>> =
            s.fixed.iter().map(|f| vec![code(&f.name), sig(f.value, 6), f.unit.clone()]).collect();
        table(out, &["parameter", "value", "unit"], &rows)?;
    }

    writeln!(out, "### Experiments\n")?;
    let rows: Vec<Vec<String>> = s
        .experiments
        .iter()
        .map(|e| {
            let observed = e
                .observables
                .iter()
                .map(|o| {
                    let sigma = match &o.sigma_output {
                        Some(s) if s.min < s.max => format!("output {}, {} to {}", code(&s.output), sig(s.min, 3), sig(s.max, 3)),
                        Some(s) => format!("output {}, {}", code(&s.output), sig(s.min, 3)),
                        None if o.sigma_estimated => format!("estimated, {}", sig(o.sigma, 3)),
                        None => sig(o.sigma, 3),
                    };
                    let unit = if o.unit.is_empty() { String::new() } else { format!(" {}", o.unit) };
                    format!("{} from column {} (sigma {sigma}{unit})", code(&o.output), code(&o.column))
                })
                .collect::<Vec<_>>()
                .join("; ");
            vec![
                code(&e.name),
                code(&e.data_file),
                sig(e.t0, 6),
                e.samples.to_string(),
                e.skipped.to_string(),
                observed,
            ]
        })
        .collect();
    table(out, &["experiment", "data", "t0", "samples", "skipped cells", "observables"], &rows)?;
    let skipped: usize = s.experiments.iter().map(|e| e.skipped).sum();
    if skipped > 0 {
        writeln!(out, "{skipped} empty or NaN data cell(s) were skipped by the fit.\n")?;
    }
    Ok(())
}

/// The equations as written and a plot of every measured input, for a model written as text.
fn equations(out: &mut String, s: &FitSummary, plots: &Plots) -> fmt::Result {
    let Some(eq) = &s.equations else { return Ok(()) };
    writeln!(out, "## Model equations\n")?;
    let place = if eq.file.is_empty() { "in the problem file".to_string() } else { format!("in {}", code(&eq.file)) };
    let description = if eq.description.is_empty() { String::new() } else { format!(": {}", cell(&eq.description)) };
    writeln!(out, "The model is written as equations {place}{description}. Its derivatives are exact, derived by `ident` from the text.\n")?;
    let text = format!("```toml\n{}```\n", eq.text.replace("```", "'''"));
    if s.design.network.is_some() {
        // The network above is what a modeller reads; the model text is for checking it.
        writeln!(out, "<details><summary>The model text compiled from the reaction network</summary>\n\n{text}\n</details>\n")?;
    } else {
        writeln!(out, "{text}")?;
    }
    if eq.inputs.is_empty() {
        return Ok(());
    }
    writeln!(out, "### Measured inputs\n")?;
    let rows: Vec<Vec<String>> = eq
        .inputs
        .iter()
        .map(|i| {
            vec![
                code(&i.experiment),
                code(&i.input),
                i.interpolation.clone(),
                format!("{} of {}", code(&i.column), code(&i.data_file)),
                i.times.len().to_string(),
            ]
        })
        .collect();
    table(out, &["experiment", "input", "between samples", "from", "samples"], &rows)?;
    for (index, i) in eq.inputs.iter().enumerate() {
        if let Some(file) = plots.file(&Kind::Input { index }) {
            image(out, &format!("{}: input {}", i.experiment, i.input), file)?;
        }
    }
    Ok(())
}

fn stiffness(out: &mut String, s: &FitSummary) -> fmt::Result {
    writeln!(out, "## Stiffness analysis\n")?;
    writeln!(
        out,
        "Eigenvalues of the state Jacobian at t0; the stiffness ratio is max |Re| / min |Re| over the decaying modes.\n"
    )?;
    if s.stiffness.is_empty() {
        writeln!(out, "Not analysed.\n")?;
    }
    for row in &s.stiffness {
        writeln!(out, "### Experiment {}\n", code(&row.experiment))?;
        let rows: Vec<Vec<String>> = row
            .eigenvalues_t0
            .iter()
            .enumerate()
            .map(|(i, &(re, im))| vec![(i + 1).to_string(), sig(re, 4), sig(im, 4), sig(re.hypot(im), 4)])
            .collect();
        table(out, &["#", "Re", "Im", "modulus"], &rows)?;
        writeln!(
            out,
            "Stiffness ratio {} ({}). Integrator {}: {}.\n",
            sig(row.ratio, 3),
            if row.stiff { "stiff" } else { "not stiff" },
            code(&row.integrator),
            row.reason.trim_end_matches('.')
        )?;
    }
    Ok(())
}

fn estimates(out: &mut String, s: &FitSummary) -> fmt::Result {
    writeln!(out, "## Estimates\n")?;
    let rows: Vec<Vec<String>> = s
        .all_parameters()
        .map(|p| {
            let [value, lo, hi] = read_together([p.estimate, p.ci95.0, p.ci95.1], p.std_error);
            vec![
                code(&p.name),
                p.unit.clone(),
                sig(p.initial, 6),
                value,
                sig(p.std_error, 3),
                format!("[{lo}, {hi}]"),
                sig(p.lower, 4),
                sig(p.upper, 4),
                p.scale.name().into(),
                if p.at_bound { "**yes**".into() } else { "no".into() },
            ]
        })
        .collect();
    table(
        out,
        &[
            "parameter",
            "unit",
            "initial",
            "estimate",
            "std. error",
            "95% interval",
            "lower",
            "upper",
            "scale",
            "at bound",
        ],
        &rows,
    )?;
    writeln!(
        out,
        "95% Wald intervals: estimate ± 1.96 standard errors in the optimiser's scale, mapped to natural units \
         (asymmetric for log-scale parameters). Standard errors are in natural units.\n"
    )?;

    writeln!(out, "### Correlation\n")?;
    let names: Vec<String> = s.all_parameters().take(s.correlation.len()).map(|p| code(&p.name)).collect();
    if s.correlation.is_empty() {
        writeln!(out, "Not available (see the covariance note below).\n")?;
    } else {
        let mut header = vec![""];
        header.extend(names.iter().map(String::as_str));
        let rows: Vec<Vec<String>> = s
            .correlation
            .iter()
            .zip(&names)
            .enumerate()
            .map(|(i, (row, name))| {
                let mut cells = vec![name.clone()];
                cells.extend(row.iter().enumerate().map(|(j, &r)| {
                    let text = sig(r, 3);
                    if i != j && r.abs() >= STRONG_CORRELATION {
                        format!("**{text}**")
                    } else {
                        text
                    }
                }));
                cells
            })
            .collect();
        table(out, &header, &rows)?;
        writeln!(out, "Bold: |correlation| >= {STRONG_CORRELATION}.\n")?;
    }
    writeln!(out, "Condition number: {}.\n", sig(s.condition_number, 3))?;
    if !s.covariance_note.is_empty() {
        writeln!(out, "Covariance: {}.\n", s.covariance_note.trim_end_matches('.'))?;
    }
    writeln!(out, "### Warnings\n")?;
    if s.warnings.is_empty() {
        writeln!(out, "None.\n")?;
    } else {
        for w in &s.warnings {
            writeln!(out, "- {}", w.replace('\n', " "))?;
        }
        writeln!(out)?;
    }
    Ok(())
}

fn constraints(out: &mut String, s: &FitSummary) -> fmt::Result {
    writeln!(out, "## Constraints\n")?;
    if s.constraints.is_empty() {
        return writeln!(out, "The problem has no constraints.\n");
    }
    let rows: Vec<Vec<String>> =
        s.constraints.iter().map(|c| vec![code(&c.expr), sig(c.value, 6), yes_no(c.active)]).collect();
    table(out, &["constraint", "left-hand side at the estimate", "active"], &rows)
}

fn multistart(out: &mut String, s: &FitSummary, plots: &Plots) -> fmt::Result {
    writeln!(out, "## Multistart\n")?;
    let ms = &s.multistart;
    // NaN (printed "n/a") when no start finished.
    let best = ms.final_values.iter().copied().filter(|v| v.is_finite()).reduce(f64::min).unwrap_or(f64::NAN);
    writeln!(
        out,
        "{} local runs, {} converged, {} failed; {} reached the best objective {} (within {} of it).\n",
        ms.starts,
        ms.converged,
        ms.failures.len(),
        ms.best_hits,
        sig(best, 8),
        sig(ms.tolerance, 2)
    )?;
    match plots.file(&Kind::Waterfall) {
        Some(file) => {
            let axis = if plots::waterfall_log_axis(&ms.final_values) { " (log axis)" } else { "" };
            writeln!(out, "Final objective of every finished start, best first{axis}:\n")?;
            image(out, "multistart waterfall", file)?;
        }
        None => writeln!(out, "No start finished, so there is no waterfall plot.\n")?,
    }
    if !ms.failures.is_empty() {
        writeln!(out, "Failed starts:\n")?;
        let rows: Vec<Vec<String>> =
            ms.failures.iter().map(|(k, why)| vec![(k + 1).to_string(), why.clone()]).collect();
        table(out, &["start no.", "reason"], &rows)?;
    }
    Ok(())
}

fn fits(out: &mut String, s: &FitSummary, plots: &Plots) -> fmt::Result {
    writeln!(out, "## Fits\n")?;
    writeln!(
        out,
        "Data (points) against the fitted model (line), and the weighted residuals (model - data) / sigma.\n"
    )?;
    let panels = plots::panels(s);
    let in_panel = |output: &str| panels.iter().any(|(p, _)| p == output);
    for (e, exp) in s.experiments.iter().enumerate() {
        if exp.observables.iter().all(|o| in_panel(&o.output)) {
            continue;
        }
        writeln!(out, "### Experiment {}\n", code(&exp.name))?;
        for (o, obs) in exp.observables.iter().enumerate().filter(|(_, o)| !in_panel(&o.output)) {
            writeln!(
                out,
                "#### {}: RMSE {} {}, fit {} %\n",
                code(&obs.output),
                sig(obs.rmse, 3),
                obs.unit,
                sig(obs.fit_percent, 4)
            )?;
            if let Some(file) = plots.file(&Kind::Fit { experiment: e, observable: o }) {
                image(out, &format!("{}: {} data and model", exp.name, obs.output), file)?;
            }
            if let Some(file) = plots.file(&Kind::Residuals { experiment: e, observable: o }) {
                image(out, &format!("{}: {} residuals", exp.name, obs.output), file)?;
            }
        }
    }
    for (output, list) in &panels {
        let members: Vec<(usize, usize)> = list.iter().flatten().copied().collect();
        writeln!(out, "### {} in {} experiments\n", code(output), members.len())?;
        writeln!(
            out,
            "Drawn in panels of up to {} experiments, one colour each (a cross marks the model at each sample).\n",
            plots::EXPERIMENTS_PER_PANEL
        )?;
        let rows: Vec<Vec<String>> = members
            .iter()
            .enumerate()
            .map(|(k, &(e, o))| {
                let (exp, obs) = (&s.experiments[e], &s.experiments[e].observables[o]);
                let used = obs.data.iter().filter(|v| v.is_finite()).count();
                vec![
                    code(&exp.name),
                    (k / plots::EXPERIMENTS_PER_PANEL + 1).to_string(),
                    used.to_string(),
                    format!("{} {}", sig(obs.rmse, 3), obs.unit),
                    sig(obs.fit_percent, 4),
                ]
            })
            .collect();
        table(out, &["experiment", "panel", "samples", "RMSE", "fit %"], &rows)?;
        for panel in 0..list.len() {
            if let Some(file) = plots.file(&Kind::FitPanel { output: output.clone(), panel }) {
                image(out, &format!("{output}, panel {}: data and model", panel + 1), file)?;
            }
            if let Some(file) = plots.file(&Kind::ResidualPanel { output: output.clone(), panel }) {
                image(out, &format!("{output}, panel {}: residuals", panel + 1), file)?;
            }
        }
    }
    Ok(())
}

/// Mean and standard deviation (n - 1) of the values; NaN when undefined.
fn mean_sd(r: &[f64]) -> (f64, f64) {
    let n = r.len() as f64;
    let mean = r.iter().sum::<f64>() / n;
    let var = r.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0);
    (mean, if r.len() > 1 { var.sqrt() } else { f64::NAN })
}

fn distributions(out: &mut String, s: &FitSummary, plots: &Plots) -> fmt::Result {
    writeln!(out, "## Residual distributions\n")?;
    let model = if s.goodness.loss == "l1" { "standard Laplace" } else { "standard normal" };
    writeln!(
        out,
        "Weighted residuals of each output over every experiment, with the {model} density of a correct noise model \
         (mean 0; standard deviation 1 for the normal, sqrt(2) for the Laplace).\n"
    )?;
    let mut rows = Vec::new();
    for output in plots::outputs(s) {
        let r = plots::pooled_residuals(s, &output);
        let (mean, sd) = if r.is_empty() { (f64::NAN, f64::NAN) } else { mean_sd(&r) };
        rows.push(vec![code(&output), r.len().to_string(), sig(mean, 3), sig(sd, 3)]);
        if let Some(file) = plots.file(&Kind::Histogram { output: output.clone() }) {
            image(out, &format!("{output}: residual histogram"), file)?;
        }
    }
    table(out, &["output", "residuals", "mean", "standard deviation"], &rows)
}

fn regularization(out: &mut String, s: &FitSummary, plots: &Plots) -> fmt::Result {
    let Some(r) = &s.regularization else { return Ok(()) };
    writeln!(out, "## Regularisation
")?;
    let groups = r
        .groups
        .iter()
        .map(|g| format!("{} .. {} ({} parameters)", code(&g[0]), code(g.last().map_or("", |m| m.as_str())), g.len()))
        .collect::<Vec<_>>()
        .join("; ");
    let what = match r.kind.as_str() {
        "smoothness" => "squared first differences of neighbouring parameters in each group",
        _ => "squared distance to the initial values",
    };
    let mut rows = vec![
        vec!["kind".into(), format!("{} ({what}, in the optimiser's scale: log10 for log parameters)", r.kind)],
        vec!["weight".into(), sig(r.weight, 6)],
        vec!["chosen".into(), if r.auto { format!("automatically, {}", r.rule) } else { "as given".into() }],
    ];
    if !groups.is_empty() {
        rows.push(vec!["groups".into(), groups]);
    }
    rows.extend([
        vec!["data misfit (chi-square of the data)".into(), sig(r.data_misfit, 8)],
        vec!["penalty".into(), sig(r.penalty, 6)],
        vec!["minimised objective (misfit + penalty)".into(), sig(r.data_misfit + r.penalty, 8)],
        vec!["data misfit per data point".into(), sig(r.data_misfit / s.goodness.n_data as f64, 5)],
        vec!["effective number of parameters tr((J'J + w L'L)^-1 J'J)".into(), sig(r.effective_parameters, 4)],
    ]);
    table(out, &["", ""], &rows)?;
    writeln!(
        out,
        "The standard errors and 95% intervals above are from the posterior covariance (J'J + w L'L)^-1 (the \
         penalty read as a Gaussian prior on the parameters): they hold the smoothing's own uncertainty, unlike \
         the sandwich form, which would describe only the noise's spread around a biased estimate. AIC, AICc and BIC \
         below are those of the data misfit, with k the number of estimated parameters.\n"
    )?;
    if r.auto {
        if r.rule.starts_with("largest evidence") {
            let inside = (r.data_misfit - r.target).abs() <= r.tolerance;
            writeln!(
                out,
                "Weight: the largest evidence (marginal likelihood) of the data under the penalty read as a Gaussian \
                 prior, the reading the standard errors above rest on: MacKay's fixed point w' = w (gamma - (k - r)) / P, \
                 gamma the effective number of parameters, k - r the directions the penalty leaves free, P the penalty, \
                 {} trial fits, each warm-started from the previous; the chosen weight then got the full multistart. The \
                 data misfit {} is {} the discrepancy band n_data +- 1.96 sqrt(2 n) = {} +- {} that a fit within the noise \
                 falls in.\n",
                r.trials.len(),
                sig(r.data_misfit, 6),
                if inside { "inside" } else { "outside" },
                sig(r.target, 6),
                sig(r.tolerance, 3)
            )?;
        } else {
            writeln!(
                out,
                "Weight search: target chi-square {} (n_data), accepted within {} (a tenth of its standard deviation \
                 sqrt(2 n)), {} trial fits, each warm-started from the previous; the chosen weight then got the full multistart.\n",
                sig(r.target, 6),
                sig(r.tolerance, 3),
                r.trials.len()
            )?;
        }
        let rows: Vec<Vec<String>> =
            r.trials.iter().enumerate().map(|(i, (w, c))| vec![(i + 1).to_string(), sig(*w, 5), sig(*c, 8)]).collect();
        table(out, &["trial", "weight", "chi-square of the data"], &rows)?;
        if let Some(note) = &r.note {
            writeln!(out, "Note: {}\n", cell(note))?;
        }
        if !r.bracketed {
            writeln!(out, "The rule did not converge: the weight is the last one tried.\n")?;
        }
        if let Some(file) = plots.file(&Kind::Discrepancy) {
            image(out, "chi-square of the data against the trial weights, with the discrepancy band", file)?;
        }
    }
    for (g, members) in r.groups.iter().enumerate() {
        if let Some(file) = plots.file(&Kind::FieldProfile { group: g }) {
            let with_truth = members.iter().filter(|m| s.truth.iter().any(|t| &t.0 == *m)).count();
            writeln!(
                out,
                "Profile of {} .. {}: estimates with their 95% Wald band{}.\n",
                code(&members[0]),
                code(members.last().map_or("", |m| m.as_str())),
                if with_truth > 0 {
                    let inside = members
                        .iter()
                        .filter(|m| {
                            let (Some(p), Some(t)) = (s.estimated.iter().find(|p| &p.name == *m), s.truth.iter().find(|t| &t.0 == *m)) else {
                                return false;
                            };
                            t.1 >= p.ci95.0 && t.1 <= p.ci95.1
                        })
                        .count();
                    format!(
                        ", and the truth taken from the problem's `[expect]` values (the values the data were generated from): \
                         {inside} of {with_truth} true values inside the band"
                    )
                } else {
                    String::new()
                }
            )?;
            image(out, &format!("profile of group {}", g + 1), file)?;
        }
    }
    Ok(())
}

fn goodness(out: &mut String, s: &FitSummary, plots: &Plots) -> fmt::Result {
    writeln!(out, "## Goodness of fit\n")?;
    let g = &s.goodness;
    table(
        out,
        &["measure", "value"],
        &[
            vec!["loss".into(), g.loss.clone()],
            vec![
                if s.regularization.is_some() { "objective (data misfit, without the penalty)" } else { "objective" }.into(),
                sig(g.objective, 8),
            ],
            vec!["-2 ln L".into(), sig(g.minus2_log_likelihood, 8)],
            vec!["data points n".into(), g.n_data.to_string()],
            vec!["estimated parameters k".into(), g.n_params.to_string()],
            vec!["AIC".into(), sig(g.aic, 8)],
            vec!["AICc".into(), sig(g.aicc, 8)],
            vec!["BIC".into(), sig(g.bic, 8)],
        ],
    )?;
    let unit_of = |output: &str| {
        s.experiments
            .iter()
            .flat_map(|e| &e.observables)
            .find(|o| o.output == output)
            .map(|o| o.unit.clone())
            .unwrap_or_default()
    };
    let rows: Vec<Vec<String>> = g.rmse.iter().map(|(o, v)| vec![code(o), sig(*v, 4), unit_of(o)]).collect();
    table(out, &["output", "RMSE (all experiments)", "unit"], &rows)?;
    writeln!(
        out,
        "Normalised fit, as MATLAB's `compare`: 100 (1 - |y - yhat| / |y - mean(y)|); 100 % is a perfect fit.\n"
    )?;
    let rows: Vec<Vec<String>> = s
        .experiments
        .iter()
        .flat_map(|e| {
            e.observables.iter().map(move |o| {
                let (q, p, white) = match o.whiteness {
                    Some(w) => (format!("{} ({} lags)", sig(w.q, 4), w.lags), sig(w.p_value, 3), if w.white { "yes" } else { "no" }.to_string()),
                    None => ("n/a".into(), "n/a".into(), "n/a".into()),
                };
                vec![code(&e.name), code(&o.output), sig(o.rmse, 4), o.unit.clone(), sig(o.fit_percent, 4), q, p, white]
            })
        })
        .collect();
    table(out, &["experiment", "output", "RMSE", "unit", "fit %", "Ljung-Box Q", "p", "white"], &rows)?;
    writeln!(
        out,
        "Ljung-Box: the residuals' autocorrelation up to min(20, n/5) lags against chi-square; \
         p < 0.05 says the residuals are correlated in time (structure the model misses), and then \
         the standard errors above, which assume independent noise, are too small.\n"
    )?;
    residual_correlation(out, s, plots)
}

/// The autocorrelation plots, one per observable, after the Ljung-Box table that sums them up.
fn residual_correlation(out: &mut String, s: &FitSummary, plots: &Plots) -> fmt::Result {
    let mut files = Vec::new();
    for (e, exp) in s.experiments.iter().enumerate() {
        for (o, obs) in exp.observables.iter().enumerate() {
            if let Some(file) = plots.file(&Kind::Autocorrelation { experiment: e, observable: o }) {
                files.push((format!("{}: {} residual autocorrelation", exp.name, obs.output), file));
            }
        }
    }
    if files.is_empty() {
        return Ok(());
    }
    writeln!(out, "### Residual autocorrelation
")?;
    writeln!(
        out,
        "The weighted residuals' sample autocorrelation at lags 0 to {} (in samples), with the band \
         ±2.576/√n that white residuals stay inside at each lag 99% of the time, as MATLAB's `resid`; \
         stems outside it (red) are correlation the model leaves in the residuals.\n",
        super::goodness::ACF_LAGS
    )?;
    for (alt, file) in files {
        image(out, &alt, file)?;
    }
    let mut cross = Vec::new();
    for (e, exp) in s.experiments.iter().enumerate() {
        for (o, obs) in exp.observables.iter().enumerate() {
            for (i, input) in s.equations.iter().flat_map(|eq| eq.inputs.iter().enumerate()) {
                if let Some(file) = plots.file(&Kind::CrossCorrelation { experiment: e, observable: o, input: i }) {
                    cross.push((format!("{}: {} residuals against input {}", exp.name, obs.output, input.input), file));
                }
            }
        }
    }
    if !cross.is_empty() {
        writeln!(
            out,
            "### Residual cross-correlation with the measured inputs\n\nThe weighted residuals' sample \
             cross-correlation with each measured input (at the observation times, interpolated as the model \
             sees it) at lags -{lags} to {lags}, with the same 99% band, as `resid`'s second panel: stems \
             outside it at positive lags (the input leading) are an effect of the input the model misses; at \
             negative lags, feedback from the output to the input.\n",
            lags = super::goodness::ACF_LAGS
        )?;
        for (alt, file) in cross {
            image(out, &alt, file)?;
        }
    }
    Ok(())
}

fn counters(out: &mut String, s: &FitSummary) -> fmt::Result {
    writeln!(out, "## Counters\n")?;
    let (c, i) = (&s.counters, &s.integrator);
    table(
        out,
        &["counter", "value"],
        &[
            vec![
                if s.method == "lbfgs" { "L-BFGS iterations" } else { "Levenberg-Marquardt iterations" }.into(),
                c.lm_iterations.to_string(),
            ],
            vec!["residual evaluations".into(), c.residual_evals.to_string()],
            vec!["Jacobian evaluations (objective)".into(), c.jacobian_evals.to_string()],
            vec!["gradient".into(), s.gradient.clone()],
            vec![
                "integrator".into(),
                format!("{} (rtol {}, atol {})", code(&i.method), sig(i.rtol, 2), sig(i.atol, 2)),
            ],
            vec!["right-hand side evaluations".into(), i.rhs_evals.to_string()],
            vec!["state Jacobian evaluations".into(), i.jac_evals.to_string()],
            vec!["accepted steps".into(), i.steps.to_string()],
            vec!["rejected steps".into(), i.rejected_steps.to_string()],
            vec!["LU factorisations".into(), i.factorizations.to_string()],
            vec!["wall time".into(), format!("{} s", sig(c.wall_s, 3))],
        ],
    )?;
    if let Some(w) = &c.warm_up {
        writeln!(
            out,
            "\nOf these, the warm-up phase (each start's first iterations, integrated at rtol {}, atol {}) \
             took {} iterations, {} residual evaluations and {} integrator steps.",
            sig(w.rtol, 2),
            sig(w.atol, 2),
            w.lm_iterations,
            w.residual_evals,
            w.steps
        )?;
    }
    Ok(())
}

fn reproduce(out: &mut String, s: &FitSummary) -> fmt::Result {
    writeln!(out, "## Reproduce\n")?;
    // A fence longer than any run of backticks in the command keeps it verbatim.
    let longest = s.command.split(|c| c != '`').map(str::len).max().unwrap_or(0);
    let fence = "`".repeat(longest.max(2) + 1);
    writeln!(out, "{fence}sh\n{}\n{fence}", s.command)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::report::plots::plan;
    use crate::report::tests::example;

    /// The targets of `![alt](target)` image links, in order.
    pub(crate) fn image_links(md: &str) -> Vec<String> {
        md.match_indices("](")
            .filter(|(i, _)| md[..*i].rfind("![").is_some_and(|open| !md[open..*i].contains('\n')))
            .filter_map(|(i, _)| md[i + 2..].split_once(')').map(|(target, _)| target.to_string()))
            .collect()
    }

    fn rendered() -> String {
        let s = example();
        render(&s, &plan(&s)).expect("renders")
    }

    #[test]
    fn sections_come_in_the_order_of_the_spec() {
        let md = rendered();
        assert!(md.starts_with("# RC circuit: R and C from a step and a ramp\n"));
        let headings = [
            "## Problem",
            "### Estimated parameters",
            "### Fixed parameters",
            "### Experiments",
            "## Stiffness analysis",
            "## Estimates",
            "### Correlation",
            "### Warnings",
            "## Constraints",
            "## Multistart",
            "## Fits",
            "## Residual distributions",
            "## Goodness of fit",
            "## Counters",
            "## Reproduce",
        ];
        let mut at = 0;
        for h in headings {
            let found = md[at..].find(&format!("\n{h}\n")).unwrap_or_else(|| panic!("'{h}' missing or out of order"));
            at += found + 1;
        }
    }

    #[test]
    fn links_every_plot_once_and_nothing_else() {
        let s = example();
        let plots = plan(&s);
        let links = image_links(&render(&s, &plots).expect("renders"));
        let files: Vec<String> = plots.all().iter().map(|p| p.file.clone()).collect();
        assert_eq!(links, files);
    }

    #[test]
    fn shows_the_numbers_a_reader_needs() {
        let md = rendered();
        // The estimate with the digits its standard error supports, and n/a where it has none.
        assert!(md.contains("| `R` | ohm | 800 | 1003.2 | 4.1 | [995.2, 1011.2] | 10 | 10000 | lin | no |"), "{md}");
        assert!(md.contains("| `x0.Vc` | V | 0.1 | 0 | n/a | [n/a, n/a] | 0 | 5 | lin | **yes** |"));
        assert!(md.contains("| `C` | F | 0.001 | 1.02e-3 | 2.35e-5 | [9.75e-4, 1.067e-3] | 1e-6 | 1 | log | no |"));
        assert!(md.contains("**-0.97**"));
        assert!(md.contains("| 3 | integration failed at t = 0.7: more than 5000000 steps |"));
        assert!(md.contains("| `ramp 2` | `../datasets/ramp.csv` | 0 | 5 | 1 |"));
        assert!(md.contains("| `R - 1000*C >= 0` | 1002.18 | no |"));
        assert!(md.contains("```sh\nident fit problems/rc_two.toml --out reports/rc_two\n```"));
        // fit % of step / v, by hand: data mean 0.534, |y - yhat| = sqrt(0.0007),
        // |y - mean| = sqrt(0.47332): 100 (1 - 0.038457) = 96.15.
        assert!(md.contains("| `step` | `v` | 0.01183 | V | 96.15 |"), "{md}");
    }

    #[test]
    fn table_cells_are_escaped() {
        assert_eq!(cell("a|b\nc"), "a\\|b c");
        assert_eq!(code("x`y"), "``x`y``");
        let mut s = example();
        s.command = "ident fit `odd` name".into();
        let md = render(&s, &plan(&s)).expect("renders");
        assert!(md.contains("```sh\nident fit `odd` name\n```"));
    }
}
