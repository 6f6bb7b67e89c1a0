//! Hierarchical optimisation (Loos, Krause and Hasenauer, Bioinformatics 2018): the model's
//! inner parameters ([`ResidualModel::inner_parameters`], noise sigmas whose optimum given the
//! others is closed-form) leave the local optimiser's vector. The optimiser moves the outer
//! parameters and every evaluation sets the inner ones to their optimum there, so it minimises
//! the objective's minimum over the inner parameters. That function's gradient in the outer
//! parameters is the partial one at the inner optimum (the inner gradient is zero there, or
//! the inner parameter sits at a bound), so its Jacobian is the model's with the inner columns
//! left out. Gauss-Newton, which gives a sigma only half its curvature, then never iterates on
//! the sigmas. What the profiling adds to the outer parameters' curvature (a rank-one term per
//! sigma, the sigma's Schur complement) is not in that Jacobian's J'J: each evaluation names the
//! rows of the sigmas it set inside their bounds ([`Evaluation::profiled`]) and LM's model
//! takes the term (`levenberg_marquardt`, "Profiled noise scales").
//!
//! A start's fit is stated in every parameter again at its end point, from the evaluation
//! there: nothing after a local fit (the merge of starts, the statistics, a shard file) knows
//! the split happened. Used only where the closed form is the optimum of what the optimiser
//! minimises: LM on the l2 loss with no estimated noise group, no penalty and no linear
//! constraint on an inner parameter.

use std::collections::VecDeque;
use std::sync::Mutex;

use nalgebra::DMatrix;

use super::{scale, EstimationConfig, Evaluation, EvaluationError, LinearInequality, LocalFit, Loss, Method, ResidualModel};

/// How many of the latest evaluations with a Jacobian each model keeps: the optimiser's end
/// point is one of them (LM ends on its last accepted point, after at most a few rejected
/// trials at the damping limit).
const KEPT: usize = 64;

/// The inner and outer parameter indices of a fit.
pub(super) struct Split {
    inner: Vec<usize>,
    outer: Vec<usize>,
}

impl Split {
    /// The split of `model`'s parameters under `config`, when it has inner parameters and
    /// `config` minimises what their closed form assumes.
    pub fn new(model: &dyn ResidualModel, config: &EstimationConfig) -> Option<Split> {
        let inner = model.inner_parameters();
        let plain = config.method == Method::Lm
            && config.loss == Loss::L2
            && config.regularization.is_none()
            && !super::local_fit::noise_estimated(config)
            && config.constraints.iter().all(|c| inner.iter().all(|&j| c.coefficients[j] == 0.0));
        let outer: Vec<usize> = (0..config.parameters.len()).filter(|j| !inner.contains(j)).collect();
        // With nothing outer the closed form alone is the fit; the joint iteration finds it too.
        if inner.is_empty() || outer.is_empty() || !plain {
            return None;
        }
        Some(Split { inner, outer })
    }

    /// The configuration of the outer parameters alone.
    pub fn outer_config(&self, config: &EstimationConfig) -> EstimationConfig {
        let pick = |v: &[f64]| self.outer.iter().map(|&j| v[j]).collect::<Vec<_>>();
        EstimationConfig {
            parameters: self.outer.iter().map(|&j| config.parameters[j].clone()).collect(),
            constraints: config
                .constraints
                .iter()
                .map(|c| LinearInequality { coefficients: pick(&c.coefficients), ..c.clone() })
                .collect(),
            start_distributions: if config.start_distributions.is_empty() {
                Vec::new()
            } else {
                self.outer.iter().map(|&j| config.start_distributions[j].clone()).collect()
            },
            ..config.clone()
        }
    }

    /// `model` seen in the outer parameters, the inner ones replaced by their optimum at every
    /// evaluation; `start` (natural units, every parameter) fills the inner entries the model
    /// then overwrites.
    pub fn outer_model<'a>(&'a self, model: &'a dyn ResidualModel, config: &EstimationConfig, start: &[f64]) -> OuterModel<'a> {
        let bounds: Vec<(f64, f64)> = self.inner.iter().map(|&j| (config.parameters[j].lower, config.parameters[j].upper)).collect();
        OuterModel::new(model, self, bounds, start.to_vec())
    }

    /// The outer entries of `v`.
    pub fn outer_part(&self, v: &[f64]) -> Vec<f64> {
        self.outer.iter().map(|&j| v[j]).collect()
    }
}

/// A model in the outer parameters of a [`Split`].
pub(super) struct OuterModel<'a> {
    full: &'a dyn ResidualModel,
    split: &'a Split,
    bounds: Vec<(f64, f64)>,
    template: Vec<f64>,
    twin: Option<Box<OuterModel<'a>>>,
    /// (outer point, the full point used, its evaluation), latest last.
    recent: Mutex<VecDeque<(Vec<f64>, Vec<f64>, Evaluation)>>,
}

impl<'a> OuterModel<'a> {
    fn new(full: &'a dyn ResidualModel, split: &'a Split, bounds: Vec<(f64, f64)>, template: Vec<f64>) -> Self {
        let twin = full.warm_up().map(|t| Box::new(OuterModel::new(t, split, bounds.clone(), template.clone())));
        OuterModel { full, split, bounds, template, twin, recent: Mutex::new(VecDeque::new()) }
    }

    fn full_point(&self, outer: &[f64]) -> Vec<f64> {
        let mut p = self.template.clone();
        for (&j, &v) in self.split.outer.iter().zip(outer) {
            p[j] = v;
        }
        p
    }

    /// The full point and its evaluation with the Jacobian (natural units) at outer point
    /// `outer`: kept from the fit when this model or its twin evaluated it, else evaluated.
    fn full_evaluation(&self, outer: &[f64]) -> Result<(Vec<f64>, Evaluation), EvaluationError> {
        let kept = |m: &OuterModel| {
            let recent = m.recent.lock().unwrap_or_else(|e| e.into_inner());
            recent.iter().rev().find(|(at, _, _)| at.as_slice() == outer).map(|(_, p, e)| (p.clone(), e.clone()))
        };
        if let Some(found) = kept(self).or_else(|| self.twin.as_deref().and_then(kept)) {
            return Ok(found);
        }
        self.full.evaluate_inner_optimal(&self.full_point(outer), &self.bounds, true)
    }

    /// `fit`, a local fit of this model, stated in every parameter at its end point (see the
    /// module documentation).
    pub fn restate(&self, config: &EstimationConfig, fit: LocalFit) -> Result<LocalFit, String> {
        let (p, e) = self.full_evaluation(&fit.p).map_err(|e| e.message)?;
        let j = e.jacobian.ok_or("the model returned no Jacobian")?;
        Ok(super::local_fit::restated(config, &p, e.residuals, j, fit))
    }
}

impl ResidualModel for OuterModel<'_> {
    fn n_params(&self) -> usize {
        self.split.outer.len()
    }

    fn n_residuals(&self) -> usize {
        self.full.n_residuals()
    }

    fn jacobian_with_residuals(&self) -> bool {
        self.full.jacobian_with_residuals()
    }

    fn warm_up(&self) -> Option<&dyn ResidualModel> {
        self.twin.as_deref().map(|t| t as &dyn ResidualModel)
    }

    fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError> {
        let (at, e) = self.full.evaluate_inner_optimal(&self.full_point(p), &self.bounds, jacobian)?;
        let outer_jacobian = e.jacobian.as_ref().map(|j| j.select_columns(&self.split.outer));
        let (residuals, profiled) = (e.residuals.clone(), e.profiled.clone());
        if e.jacobian.is_some() {
            let mut recent = self.recent.lock().unwrap_or_else(|e| e.into_inner());
            if recent.len() == KEPT {
                recent.pop_front();
            }
            recent.push_back((p.to_vec(), at, e));
        }
        Ok(Evaluation { residuals, jacobian: outer_jacobian, profiled })
    }
}

/// J (natural units) scaled to the optimiser's scale at `theta`.
pub(super) fn in_optimiser_scale(config: &EstimationConfig, theta: &[f64], j: DMatrix<f64>) -> DMatrix<f64> {
    let scales: Vec<_> = config.parameters.iter().map(|q| q.scale).collect();
    let dp = scale::derivatives(&scales, theta);
    let mut j = j;
    for (k, d) in dp.iter().enumerate() {
        j.column_mut(k).scale_mut(*d);
    }
    j
}
