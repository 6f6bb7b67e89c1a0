//! From a finished fit to the plain [`FitSummary`] the writers read.

use crate::fit::FitRun;
use crate::model::equations::ModelText;
use crate::model::Quantity;
use crate::problem::{self, Problem, Sigma, Target};

use super::{
    ConstraintRow, Counters, EquationsRow, InputRow, WarmUpCounters, ExperimentFit, FitSummary, FixedParameter, Goodness, IntegratorRow, MultistartRow,
    ObservableFit, ParameterRow, RegularizationRow, SampleSigma, Scale, StiffnessRow,
};

/// The summary of `run`, a fit of `problem`; `command` reproduces it.
pub fn summarise(problem: &Problem, run: &FitRun, command: &str) -> FitSummary {
    let mut summary = summarise_fit(problem, run, command);
    if problem.petab.is_some() {
        in_petab_terms(problem, run, &mut summary);
    }
    summary
}

/// A PEtab problem's figures in PEtab's terms (SPEC.md, "PEtab problems"): the objective is
/// -ln L - ln prior, AIC and BIC are of -2 ln L with every constant over the measurement rows,
/// and the starts' final values are on the same scale. The estimator minimised the squares
/// form (`objective::likelihood::SquaresForm`), which is 2 (-ln L - ln prior) plus a constant
/// K; K is read off the best start and taken from every start's value.
fn in_petab_terms(problem: &Problem, run: &FitRun, s: &mut FitSummary) {
    let layout = crate::objective::Layout::new(problem);
    let l = crate::objective::likelihood::evaluate(problem, &layout, &run.predictions, &run.estimate.best.p);
    let g = &mut s.goodness;
    let offset = g.objective - 2.0 * l.objective();
    let n = problem.n_data();
    let k = g.n_params as f64;
    let m2ll = 2.0 * l.nllh;
    g.loss = "petab".to_string();
    g.objective = l.objective();
    g.minus2_log_likelihood = m2ll;
    g.n_data = n;
    g.aic = m2ll + 2.0 * k;
    g.aicc = if n as f64 > k + 1.0 { g.aic + 2.0 * k * (k + 1.0) / (n as f64 - k - 1.0) } else { f64::INFINITY };
    g.bic = m2ll + k * (n as f64).ln();
    g.petab = Some(l);
    let m = &mut s.multistart;
    for v in m.final_values.iter_mut() {
        *v = (*v - offset) / 2.0;
    }
    // The estimator's relative tolerance applied to the offset values would be far too lax:
    // a start reaches the best when its -ln L - ln prior is within 1e-3 (absolute, a
    // likelihood ratio of 1.001) of the best.
    let best = m.final_values.iter().copied().filter(|v| v.is_finite()).fold(f64::INFINITY, f64::min);
    m.tolerance = 1e-3;
    m.best_hits = m.final_values.iter().filter(|v| (**v - best).abs() <= 1e-3).count();
}

fn summarise_fit(problem: &Problem, run: &FitRun, command: &str) -> FitSummary {
    let info = &problem.info;
    let est = &run.estimate;
    let estimated = problem.estimated();
    let unit_of = |target: &Target| -> String {
        let q: &Quantity = match *target {
            Target::Parameter(i) => &info.parameters[i],
            Target::InitialState(i) => &info.states[i],
        };
        q.unit.clone()
    };
    let rows: Vec<ParameterRow> = estimated
        .iter()
        .zip(&est.uncertainty.parameters)
        .map(|(p, u)| ParameterRow {
            name: p.name.clone(),
            unit: unit_of(&p.target),
            initial: p.initial,
            estimate: u.estimate,
            std_error: u.std_error,
            ci95: (u.ci95[0], u.ci95[1]),
            lower: p.lower.unwrap_or(f64::NEG_INFINITY),
            upper: p.upper.unwrap_or(f64::INFINITY),
            scale: match p.scale {
                problem::Scale::Lin => Scale::Lin,
                problem::Scale::Log => Scale::Log,
            },
            at_bound: u.at_bound,
        })
        .collect();

    // Noise levels estimated by maximum likelihood: a Wald interval from their standard error.
    let noise: Vec<ParameterRow> = est
        .noise
        .iter()
        .filter(|n| n.name.starts_with("sigma."))
        .map(|n| ParameterRow {
            name: n.name.clone(),
            unit: output_unit(problem, n.name.trim_start_matches("sigma.")),
            initial: f64::NAN,
            estimate: n.scale,
            std_error: n.std_error,
            ci95: ((n.scale - 1.96 * n.std_error).max(0.0), n.scale + 1.96 * n.std_error),
            lower: 0.0,
            upper: f64::INFINITY,
            scale: Scale::Lin,
            at_bound: false,
        })
        .collect();
    let sigma_of = |output: &str, sigma: &Sigma| match sigma {
        Sigma::Fixed(s) => *s,
        // A model output varies from sample to sample: no single number to show.
        Sigma::Output(_) => f64::NAN,
        Sigma::Estimate => {
            noise.iter().find(|n| n.name == format!("sigma.{output}")).map_or(f64::NAN, |n| n.estimate)
        }
    };

    let values = problem.parameter_values();
    let fixed: Vec<FixedParameter> = info
        .parameters
        .iter()
        .enumerate()
        .filter(|(i, _)| !estimated.iter().any(|p| p.target == Target::Parameter(*i)))
        .map(|(i, q)| FixedParameter { name: q.name.clone(), value: values[i], unit: q.unit.clone() })
        .collect();

    let experiments: Vec<ExperimentFit> = problem
        .experiments
        .iter()
        .zip(&run.predictions)
        .map(|(exp, prediction)| ExperimentFit {
            name: exp.name.clone(),
            data_file: exp.data_file.as_ref().map(|f| f.display().to_string()).unwrap_or_default(),
            samples: exp.times.len(),
            skipped: exp.observables.iter().map(|o| o.skipped).sum(),
            t0: exp.t0,
            observables: exp
                .observables
                .iter()
                .zip(&prediction.values)
                .enumerate()
                .map(|(k, (obs, model))| {
                    let sigma = sigma_of(&obs.output, &obs.sigma);
                    let sample_sigmas = prediction.sigmas.get(k).map_or(&[][..], |s| s.as_slice());
                    let residuals = weighted_residuals(obs, model, sigma, sample_sigmas);
                    ObservableFit {
                        output: obs.output.clone(),
                        column: obs.column.clone(),
                        unit: output_unit(problem, &obs.output),
                        sigma,
                        sigma_estimated: matches!(obs.sigma, Sigma::Estimate),
                        sigma_output: sample_sigma(problem, &obs.sigma, sample_sigmas),
                        times: exp.times.clone(),
                        data: obs.values.clone(),
                        model: model.clone(),
                        rmse: super::rmse(&obs.values, model),
                        fit_percent: super::fit_percent(&obs.values, model),
                        whiteness: super::ljung_box(&residuals),
                        residuals,
                    }
                })
                .collect(),
        })
        .collect();

    // RMSE per output over every experiment observing it.
    let mut rmse: Vec<(String, f64)> = Vec::new();
    for exp in &experiments {
        for o in &exp.observables {
            if rmse.iter().any(|(n, _)| *n == o.output) {
                continue;
            }
            let (data, model): (Vec<f64>, Vec<f64>) = experiments
                .iter()
                .flat_map(|e| e.observables.iter().filter(|p| p.output == o.output))
                .flat_map(|p| p.data.iter().copied().zip(p.model.iter().copied()))
                .unzip();
            rmse.push((o.output.clone(), super::rmse(&data, &model)));
        }
    }

    let stiffness = problem
        .experiments
        .iter()
        .zip(&run.analyses)
        .zip(&run.methods)
        .map(|((exp, a), method)| StiffnessRow {
            experiment: exp.name.clone(),
            eigenvalues_t0: a.eigenvalues_t0.clone(),
            ratio: a.ratio,
            stiff: a.stiff,
            integrator: method.name().to_string(),
            reason: if *method == a.integrator {
                a.reason.clone()
            } else {
                format!("{}; the problem file asks for {} instead", a.reason, method.name())
            },
        })
        .collect();

    let mut methods: Vec<&str> = run.methods.iter().map(|m| m.name()).collect();
    methods.dedup();
    let g = &est.goodness;
    FitSummary {
        problem: problem.name.clone(),
        title: problem.title.clone(),
        model: problem.model_kind.clone(),
        ident_version: env!("CARGO_PKG_VERSION").to_string(),
        command: command.to_string(),
        time_unit: "s".to_string(),
        states: info.states.iter().map(|q| q.name.clone()).collect(),
        options: info.option_values.iter().map(|(k, v)| (k.clone(), v.to_string())).collect(),
        estimated: rows,
        fixed,
        noise,
        correlation: (0..est.uncertainty.correlation.nrows())
            .map(|i| est.uncertainty.correlation.row(i).iter().copied().collect())
            .collect(),
        condition_number: est.uncertainty.condition_number,
        warnings: est.uncertainty.warnings.clone(),
        covariance_note: est.uncertainty.covariance_kind.clone(),
        constraints: est
            .constraints
            .iter()
            .map(|c| ConstraintRow { expr: c.label.clone(), value: constraint_lhs(problem, c, &est.best.p), active: c.active })
            .collect(),
        experiments,
        stiffness,
        multistart: MultistartRow {
            starts: est.multistart.starts,
            converged: est.multistart.converged,
            best_hits: est.multistart.best_hits,
            final_values: est.multistart.final_values.iter().map(|v| v.unwrap_or(f64::NAN)).collect(),
            failures: est
                .starts
                .iter()
                .filter_map(|s| s.outcome.as_ref().err().map(|e| (s.index, e.clone())))
                .collect(),
            tolerance: est.multistart.best_tolerance,
        },
        interrupted: est.multistart.interrupted.then(|| {
            let finished = run.starts - est.multistart.unfinished.len();
            if finished == 0 {
                format!(
                    "stopped by a stop request (SIGINT or SIGTERM) before any of the {} starts finished; the estimate is the best point a stopped start had reached",
                    run.starts
                )
            } else {
                format!(
                    "stopped by a stop request (SIGINT or SIGTERM) after {finished} of {} starts; the estimate is the best of the starts that finished",
                    run.starts
                )
            }
        }),
        unfinished: est.multistart.unfinished.clone(),
        incomplete: None,
        goodness: Goodness {
            loss: problem.fit.loss.name().to_string(),
            objective: g.objective,
            minus2_log_likelihood: g.minus_two_log_likelihood,
            n_data: g.n,
            n_params: g.k,
            aic: g.aic,
            aicc: g.aicc.unwrap_or(f64::INFINITY),
            bic: g.bic,
            rmse,
            petab: None,
        },
        integrator: IntegratorRow {
            method: methods.join(", "),
            rtol: problem.solver.rtol,
            atol: problem.solver.atol,
            rhs_evals: run.work.rhs_evals,
            jac_evals: run.work.jac_evals,
            steps: run.work.steps,
            rejected_steps: run.work.rejected_steps,
            factorizations: run.work.factorizations,
        },
        counters: Counters {
            lm_iterations: est.counters.iterations as usize,
            residual_evals: est.counters.residual_evaluations as usize,
            jacobian_evals: est.counters.jacobian_evaluations as usize,
            wall_s: run.wall_s,
            warm_up: run.warm_up.map(|w| WarmUpCounters {
                rtol: w.rtol,
                atol: w.atol,
                lm_iterations: est.warm_up_counters.iterations as usize,
                residual_evals: est.warm_up_counters.residual_evaluations as usize,
                jacobian_evals: est.warm_up_counters.jacobian_evaluations as usize,
                steps: w.work.steps,
            }),
        },
        gradient: run.gradient.name().to_string(),
        method: run.optimiser.method.name().to_string(),
        method_reason: run.optimiser.reason.clone(),
        regularization: est.regularization.as_ref().map(|r| {
            let choice = r.choice.as_ref();
            RegularizationRow {
                kind: r.kind.name().to_string(),
                weight: r.weight,
                auto: choice.is_some(),
                rule: choice.map(|c| c.rule.name().to_string()).unwrap_or_default(),
                groups: r.groups.iter().map(|g| estimated[g.clone()].iter().map(|p| p.name.clone()).collect()).collect(),
                penalty: r.penalty,
                data_misfit: r.data_objective,
                effective_parameters: r.effective_parameters,
                target: choice.map_or(f64::NAN, |c| c.target),
                tolerance: choice.map_or(f64::NAN, |c| c.tolerance),
                bracketed: choice.is_some_and(|c| c.bracketed),
                trials: choice.map(|c| c.trials.iter().map(|t| (t.weight, t.chi2)).collect()).unwrap_or_default(),
                note: choice.and_then(|c| c.note.clone()),
            }
        }),
        truth: problem.expect.iter().map(|e| (e.name.clone(), e.value)).collect(),
        equations: equations(problem),
        design: super::design::describe(problem),
    }
}

/// (model - data) / sigma on the observable's transformed scale, with each sample's own sigma
/// where the noise is a model output (`sample_sigmas`, else empty).
fn weighted_residuals(obs: &problem::Observable, model: &[f64], sigma: f64, sample_sigmas: &[f64]) -> Vec<f64> {
    let scale = |v: f64| match obs.transformation {
        problem::Transformation::Lin => v,
        problem::Transformation::Log => v.ln(),
        problem::Transformation::Log10 => v.log10(),
    };
    obs.values
        .iter()
        .zip(model)
        .enumerate()
        .map(|(i, (d, m))| (scale(*m) - scale(*d)) / sample_sigmas.get(i).copied().unwrap_or(sigma))
        .collect()
}

/// The text and inputs of a model written as equations.
fn equations(problem: &Problem) -> Option<EquationsRow> {
    let definition = problem.definition.as_ref()?;
    let inputs = problem
        .experiments
        .iter()
        .flat_map(|e| {
            e.inputs.iter().map(|i| InputRow {
                experiment: e.name.clone(),
                input: i.input.clone(),
                interpolation: i.signal.interpolation.name().to_string(),
                column: i.column.clone(),
                data_file: i.data_file.display().to_string(),
                times: i.signal.times.clone(),
                values: i.signal.values.clone(),
            })
        })
        .collect();
    Some(EquationsRow {
        file: problem.model_file.as_ref().map(|f| f.display().to_string()).unwrap_or_default(),
        description: definition.text().description.clone(),
        text: written(definition.text()),
        inputs,
    })
}

/// A model text in the form of a model file: the tables in SPEC.md's order, quantities with
/// their units and descriptions as comments.
fn written(text: &ModelText) -> String {
    let mut out = format!("name = {:?}\n", text.name);
    let quantities = |out: &mut String, table: &str, rows: &[Quantity]| {
        if rows.is_empty() {
            return;
        }
        out.push_str(&format!("\n[{table}]\n"));
        for q in rows {
            let note = match (q.unit.is_empty(), q.description.is_empty()) {
                (true, true) => String::new(),
                (false, true) => format!("  # [{}]", q.unit),
                (true, false) => format!("  # {}", q.description),
                (false, false) => format!("  # [{}] {}", q.unit, q.description),
            };
            out.push_str(&format!("{} = {}{note}\n", q.name, q.default));
        }
    };
    let expressions = |out: &mut String, table: &str, rows: &[(String, String)]| {
        if rows.is_empty() {
            return;
        }
        out.push_str(&format!("\n[{table}]\n"));
        for (name, expr) in rows {
            out.push_str(&format!("{name} = {expr:?}\n"));
        }
    };
    quantities(&mut out, "states", &text.states);
    quantities(&mut out, "parameters", &text.parameters);
    quantities(&mut out, "constants", &text.constants);
    if !text.inputs.is_empty() {
        out.push_str("\n[inputs]\n");
        for (name, interpolation) in &text.inputs {
            out.push_str(&format!("{name} = {:?}\n", interpolation.name()));
        }
    }
    expressions(&mut out, "variables", &text.variables);
    expressions(&mut out, "equations", &text.equations);
    expressions(&mut out, "outputs", &text.outputs);
    expressions(&mut out, "initial", &text.initial);
    if !text.breakpoints.is_empty() {
        let list: Vec<String> = text.breakpoints.iter().map(|b| format!("{b:?}")).collect();
        out.push_str(&format!("\nbreakpoints = [{}]\n", list.join(", ")));
    }
    out
}

/// The constraint's left-hand side sum c_i p_i in natural units, as written in the problem.
fn constraint_lhs(problem: &Problem, c: &crate::estimate::ConstraintValue, estimate: &[f64]) -> f64 {
    let Some(constraint) = problem.constraints.iter().find(|k| k.expr == c.label) else { return c.value };
    let estimated = problem.estimated();
    constraint
        .terms
        .iter()
        .map(|(name, coeff)| {
            let value = match estimated.iter().position(|p| &p.name == name) {
                Some(k) => estimate[k],
                None => problem.parameters.iter().find(|p| &p.name == name).map_or(0.0, |p| p.initial),
            };
            coeff * value
        })
        .sum()
}

/// The noise output of an observable whose sigma is one, with its range over the samples.
fn sample_sigma(problem: &Problem, sigma: &Sigma, sample_sigmas: &[f64]) -> Option<SampleSigma> {
    let Sigma::Output(index) = sigma else { return None };
    let info = &problem.info;
    let output = info.states.iter().chain(&info.outputs).nth(*index).map(|q| q.name.clone())?;
    let finite = sample_sigmas.iter().copied().filter(|s| s.is_finite());
    let (min, max) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| (lo.min(s), hi.max(s)));
    Some(SampleSigma { output, min, max })
}

fn output_unit(problem: &Problem, output: &str) -> String {
    let info = &problem.info;
    info.states.iter().chain(&info.outputs).find(|q| q.name == output).map(|q| q.unit.clone()).unwrap_or_default()
}
