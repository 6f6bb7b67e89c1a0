//! From parameters to weighted residuals: run every experiment of a problem, compare its
//! observables with the data, and differentiate the residuals with respect to the estimated
//! parameters (forward sensitivities, or central finite differences).
//!
//! r_i = (y_i - data_i) / sigma_i for every finite data cell, experiments and observables in file
//! order, samples in time order; sigma_i = 1 where sigma is estimated (the estimator scales those
//! groups by its own noise estimate). The estimator never sees which model it fits: it gets this
//! as a [`crate::estimate::ResidualModel`].

pub mod inner;
pub mod likelihood;

use crate::model::Model;
use crate::ode::{self, IntegrationError, Method, OdeProblem, SensitivitySeeds, SolverOptions, Stats};
use crate::problem::{Binding, Experiment, Problem, Sigma, Target};
use crate::stiffness::{self, StiffnessAnalysis, StiffnessError};

/// One experiment's observables at its sample times, with their sensitivities when asked.
#[derive(Debug, Clone)]
pub struct Prediction {
    /// `values[o][k]`: observable o at sample k.
    pub values: Vec<Vec<f64>>,
    /// `sensitivities[o][j][k]`: d(observable o at sample k) / d(direction j).
    pub sensitivities: Vec<Vec<Vec<f64>>>,
    /// `sigmas[o][k]`: the noise output of observable o at sample k, where its sigma is a
    /// model output ([`Sigma::Output`]); empty otherwise.
    pub sigmas: Vec<Vec<f64>>,
    /// `sigma_sensitivities[o][j][k]`, as `sensitivities`, where `sigmas[o]` is not empty.
    pub sigma_sensitivities: Vec<Vec<Vec<f64>>>,
    pub stats: Stats,
}

/// The model output giving observable `obs`'s sigma, when it is one.
fn sigma_output(obs: &crate::problem::Observable) -> Option<usize> {
    match obs.sigma {
        Sigma::Output(i) => Some(i),
        _ => None,
    }
}

/// Runs experiment `exp` at model parameters `p` and initial state `x0`, and evaluates its
/// observables (and, with `seeds`, their sensitivities h_x S + h_p dp) at the sample times.
pub fn predict(
    exp: &Experiment,
    p: &[f64],
    x0: &[f64],
    method: Method,
    options: &SolverOptions,
    seeds: Option<&SensitivitySeeds>,
) -> Result<Prediction, IntegrationError> {
    let model: &dyn Model = exp.model.as_ref();
    let problem = OdeProblem { model, p, t0: exp.t0, x0, t_out: &exp.times, sensitivities: seeds };
    let trajectory = ode::simulate(&problem, method, options)?;
    let n_out = model.info().n_outputs();
    let n_dir = seeds.map_or(0, |s| s.len());
    let n_t = exp.times.len();
    let mut values = vec![vec![0.0; n_t]; exp.observables.len()];
    let mut sensitivities = vec![vec![vec![0.0; n_t]; n_dir]; exp.observables.len()];
    let with_sigma = |o: &crate::problem::Observable, n: usize| if sigma_output(o).is_some() { n } else { 0 };
    let mut sigmas: Vec<Vec<f64>> = exp.observables.iter().map(|o| vec![0.0; with_sigma(o, n_t)]).collect();
    let mut sigma_sensitivities: Vec<Vec<Vec<f64>>> =
        exp.observables.iter().map(|o| vec![vec![0.0; n_t]; with_sigma(o, n_dir)]).collect();
    let mut y = vec![0.0; n_out];
    let mut dy = vec![0.0; n_out];
    for (k, &t) in exp.times.iter().enumerate() {
        let x = trajectory.state(k);
        model.outputs(t, x, p, &mut y);
        for (o, obs) in exp.observables.iter().enumerate() {
            values[o][k] = y[obs.output_index];
            if let Some(i) = sigma_output(obs) {
                sigmas[o][k] = y[i];
            }
        }
        for (j, dp) in seeds.iter().flat_map(|s| s.dp.iter()).enumerate() {
            model.outputs_jvp(t, x, p, trajectory.sensitivity(k, j), dp, &mut y, &mut dy);
            for (o, obs) in exp.observables.iter().enumerate() {
                sensitivities[o][j][k] = dy[obs.output_index];
                if let Some(i) = sigma_output(obs) {
                    sigma_sensitivities[o][j][k] = dy[i];
                }
            }
        }
    }
    Ok(Prediction { values, sensitivities, sigmas, sigma_sensitivities, stats: trajectory.stats })
}

/// The integrator for an experiment: the problem's choice, or by stiffness analysis for "auto".
pub fn choose_method(
    problem: &Problem,
    exp: &Experiment,
    p: &[f64],
    x0: &[f64],
) -> Result<(Method, Option<StiffnessAnalysis>), StiffnessError> {
    match problem.solver.integrator {
        crate::problem::IntegratorChoice::Method(m) => Ok((m, None)),
        crate::problem::IntegratorChoice::Auto => {
            let analysis = analyse(problem, exp, p, x0)?;
            Ok((analysis.integrator, Some(analysis)))
        }
    }
}

/// The stiffness analysis of an experiment at model parameters `p` and initial state `x0`.
pub fn analyse(problem: &Problem, exp: &Experiment, p: &[f64], x0: &[f64]) -> Result<StiffnessAnalysis, StiffnessError> {
    let t_end = exp.times.last().copied().unwrap_or(exp.t0).max(exp.t0);
    stiffness::analyse(exp.model.as_ref(), p, exp.t0, x0, t_end, &solver_options(problem))
}

/// Whether every observable of `exp` reads only slow states: states whose Jacobian row sum at
/// (t0, x0) times the typical step `h` is at most one, so that the interpolant's slope error in
/// them (that row times the states' admissible errors) adds at most about one tolerance. Then
/// the implicit method may interpolate the stiff states between step ends
/// (`SolverOptions::interpolate_stiff`): the observables never see that interpolation error.
/// Dependence is read off the output Jacobian by dual numbers, so structural zeros are exact.
pub fn observes_only_slow_states(exp: &Experiment, p: &[f64], x0: &[f64], h: f64) -> bool {
    let model = exp.model.as_ref();
    let n = x0.len();
    let mut row_sum = vec![0.0; n];
    model.jacobian_x(exp.t0, x0, p, &mut |i, _, v| row_sum[i] += v.abs());
    let no = model.info().n_outputs();
    let (mut y, mut dy) = (vec![0.0; no], vec![0.0; no]);
    let vp = vec![0.0; p.len()];
    let mut vx = vec![0.0; n];
    (0..n).filter(|&i| !(h * row_sum[i] <= 1.0)).all(|j| {
        vx.iter_mut().for_each(|v| *v = 0.0);
        vx[j] = 1.0;
        model.outputs_jvp(exp.t0, x0, p, &vx, &vp, &mut y, &mut dy);
        exp.observables.iter().all(|o| dy[o.output_index] == 0.0)
    })
}

pub fn solver_options(problem: &Problem) -> SolverOptions {
    SolverOptions { rtol: problem.solver.rtol, atol: problem.solver.atol, ..SolverOptions::default() }
}

/// Where the estimated parameters go: each is a model parameter or an initial state.
#[derive(Debug, Clone)]
pub struct Layout {
    /// Model parameter values with every listed parameter at its `initial`.
    pub base: Vec<f64>,
    pub targets: Vec<Target>,
    pub names: Vec<String>,
    /// The initial states that listed parameters set (`x0.<state>`, estimated or fixed).
    pub x0_targets: Vec<Target>,
}

impl Layout {
    pub fn new(problem: &Problem) -> Layout {
        let estimated = problem.estimated();
        Layout {
            base: problem.parameter_values(),
            targets: estimated.iter().map(|p| p.target).collect(),
            names: estimated.iter().map(|p| p.name.clone()).collect(),
            x0_targets: problem.parameters.iter().map(|p| p.target).filter(|t| matches!(t, Target::InitialState(_))).collect(),
        }
    }

    /// Model parameters and initial state of `exp` at estimated values `theta` (natural units).
    /// An estimated `x0.<state>` applies to every experiment that does not fix it in its own x0.
    /// The experiment's own `mapping` comes last, reading the problem's values. A model whose
    /// initial state is an expression of its parameters (an SBML initial assignment) starts
    /// every state nothing else sets at that expression of the final parameters.
    pub fn apply(&self, exp: &Experiment, theta: &[f64]) -> (Vec<f64>, Vec<f64>) {
        self.apply_mapping(exp, &exp.mapping, theta)
    }

    /// As [`Layout::apply`] with `mapping` in place of the experiment's (its pre-equilibration's).
    fn apply_mapping(&self, exp: &Experiment, mapping: &[(Target, Binding)], theta: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let mut p = self.base.clone();
        let mut x0 = exp.x0.clone();
        for (target, &v) in self.targets.iter().zip(theta) {
            match *target {
                Target::Parameter(i) => p[i] = v,
                Target::InitialState(i) if !exp.x0_own[i] => x0[i] = v,
                Target::InitialState(_) => {}
            }
        }
        let mut mapped_x0 = Vec::new();
        if !mapping.is_empty() {
            let problem_values = p.clone();
            for &(target, binding) in mapping {
                let v = match binding {
                    Binding::Value(v) => v,
                    Binding::Parameter(k) => problem_values[k],
                };
                match target {
                    Target::Parameter(i) => p[i] = v,
                    Target::InitialState(i) => mapped_x0.push((i, v)),
                }
            }
        }
        let model = exp.model.as_ref();
        if model.initial_state_depends_on_parameters() {
            let mut fresh = vec![0.0; x0.len()];
            model.initial_state(exp.t0, &p, &mut fresh);
            let set = self.initial_states_set(exp, mapping);
            for (i, v) in fresh.into_iter().enumerate() {
                if !set[i] {
                    x0[i] = v;
                }
            }
        }
        for (i, v) in mapped_x0 {
            x0[i] = v;
        }
        (p, x0)
    }

    /// The states whose initial value the problem or the experiment sets (its own x0, an
    /// `x0.<state>` parameter, a condition's value), rather than the model's expression.
    fn initial_states_set(&self, exp: &Experiment, mapping: &[(Target, Binding)]) -> Vec<bool> {
        let mut set = exp.x0_own.clone();
        for t in self.x0_targets.iter().chain(&self.targets) {
            if let Target::InitialState(i) = *t {
                set[i] = true;
            }
        }
        for (t, _) in mapping {
            if let Target::InitialState(i) = *t {
                set[i] = true;
            }
        }
        set
    }

    /// One sensitivity direction per estimated parameter: the model parameters and initial
    /// states it sets in `exp`, through the experiment's mapping. Where the model's initial
    /// state is an expression of its parameters, use [`Layout::seeds_at`].
    pub fn seeds(&self, exp: &Experiment) -> SensitivitySeeds {
        self.seeds_for(exp, &exp.mapping)
    }

    fn seeds_for(&self, exp: &Experiment, mapping: &[(Target, Binding)]) -> SensitivitySeeds {
        let n = exp.x0.len();
        let np = self.base.len();
        let mut seeds = SensitivitySeeds::default();
        for target in &self.targets {
            let (s0, dp) = self.direction(exp, mapping, *target, n, np);
            seeds.s0.push(s0);
            seeds.dp.push(dp);
        }
        seeds
    }

    /// As [`Layout::seeds`] at estimated values `theta`: where the model's initial state is an
    /// expression of its parameters, each direction's initial sensitivity is (dx0/dp) dp for
    /// the states that follow that expression.
    pub fn seeds_at(&self, exp: &Experiment, theta: &[f64]) -> SensitivitySeeds {
        self.seeds_at_for(exp, &exp.mapping, theta)
    }

    fn seeds_at_for(&self, exp: &Experiment, mapping: &[(Target, Binding)], theta: &[f64]) -> SensitivitySeeds {
        let mut seeds = self.seeds_for(exp, mapping);
        let model = exp.model.as_ref();
        if !model.initial_state_depends_on_parameters() {
            return seeds;
        }
        let (p, _) = self.apply_mapping(exp, mapping, theta);
        let set = self.initial_states_set(exp, mapping);
        let n = exp.x0.len();
        let (mut x0, mut dx0) = (vec![0.0; n], vec![0.0; n]);
        for (s0, dp) in seeds.s0.iter_mut().zip(&seeds.dp) {
            model.initial_state_jvp(exp.t0, &p, dp, &mut x0, &mut dx0);
            for i in 0..n {
                if !set[i] {
                    s0[i] = dx0[i];
                }
            }
        }
        seeds
    }

    /// Where `exp` starts at estimated values `theta`: its model parameters, initial state and
    /// (with `sensitivities`) the seeds of its sensitivities. A pre-equilibrated experiment
    /// starts from the steady state of its pre-equilibration condition (found by
    /// [`ode::steady_state`], with its sensitivities by the implicit-function theorem or the
    /// integration), except for the states its own condition sets.
    pub fn start(
        &self,
        exp: &Experiment,
        theta: &[f64],
        options: &SolverOptions,
        sensitivities: bool,
    ) -> Result<Start, IntegrationError> {
        self.start_sharing(exp, theta, options, sensitivities, &mut SteadyStates::default())
    }

    /// As [`Layout::start`], taking the steady state from `found` where an experiment before
    /// this one reached it from the same start with the same equations, parameters and seeds
    /// (experiments pre-equilibrated in one condition), and keeping it there otherwise. A
    /// shared steady state adds no work to the `Start`.
    pub fn start_sharing(
        &self,
        exp: &Experiment,
        theta: &[f64],
        options: &SolverOptions,
        sensitivities: bool,
        found: &mut SteadyStates,
    ) -> Result<Start, IntegrationError> {
        let (p, mut x0) = self.apply(exp, theta);
        let mut seeds = sensitivities.then(|| self.seeds_at(exp, theta));
        let Some(pre) = &exp.preequilibration else {
            return Ok(Start { p, x0, seeds, stats: Stats::default() });
        };
        let (p_pre, x_pre) = self.apply_mapping(exp, pre, theta);
        let pre_seeds = sensitivities.then(|| self.seeds_at_for(exp, pre, theta));
        let steady_options = ode::steady_state::SteadyStateOptions {
            rtol: options.rtol,
            atol: options.atol,
            t0: exp.t0,
            max_steps: options.max_steps,
            ..Default::default()
        };
        let key = exp.model.rhs_fingerprint().map(|model| SteadyStateKey { model, t0: exp.t0, p: p_pre.clone(), x: x_pre.clone(), seeds: pre_seeds.clone() });
        let (steady, stats) = match found.0.iter().find(|(k, _)| key.is_some() && k.as_ref() == key.as_ref()) {
            Some((_, steady)) => (steady, Stats::default()),
            None => {
                let steady = ode::steady_state::steady_state(exp.model.as_ref(), &p_pre, &x_pre, pre_seeds.as_ref(), &steady_options)?;
                let stats = steady.stats;
                found.0.push((key, steady));
                (&found.0.last().expect("just pushed").1, stats)
            }
        };
        // The simulation condition's own initial values win over the steady state.
        let mut own = vec![false; x0.len()];
        for (t, _) in &exp.mapping {
            if let Target::InitialState(i) = *t {
                own[i] = true;
            }
        }
        for (i, x) in x0.iter_mut().enumerate() {
            if !own[i] {
                *x = steady.x[i];
            }
        }
        if let Some(seeds) = seeds.as_mut() {
            for (s0, ds) in seeds.s0.iter_mut().zip(&steady.sensitivities) {
                for (i, s) in s0.iter_mut().enumerate() {
                    if !own[i] {
                        *s = ds[i];
                    }
                }
            }
        }
        Ok(Start { p, x0, seeds, stats })
    }

    /// The direction of one estimated parameter with target `target` in `exp`.
    fn direction(&self, exp: &Experiment, mapping: &[(Target, Binding)], target: Target, n: usize, np: usize) -> (Vec<f64>, Vec<f64>) {
        let mut s0 = vec![0.0; n];
        let mut dp = vec![0.0; np];
        match target {
            Target::Parameter(i) => dp[i] = 1.0,
            Target::InitialState(i) if !exp.x0_own[i] => s0[i] = 1.0,
            Target::InitialState(_) => {}
        }
        if !mapping.is_empty() {
            // A mapped target no longer follows the problem's value; one bound to this
            // direction's model parameter does.
            let own = match target {
                Target::Parameter(k) => Some(k),
                Target::InitialState(_) => None,
            };
            for &(mapped, _) in mapping {
                match mapped {
                    Target::Parameter(i) => dp[i] = 0.0,
                    Target::InitialState(i) => s0[i] = 0.0,
                }
            }
            for &(mapped, binding) in mapping {
                if matches!((binding, own), (Binding::Parameter(k), Some(j)) if k == j) {
                    match mapped {
                        Target::Parameter(i) => dp[i] = 1.0,
                        Target::InitialState(i) => s0[i] = 1.0,
                    }
                }
            }
        }
        (s0, dp)
    }
}

/// What determines a steady state: the equations (`Model::rhs_fingerprint`), the parameters,
/// the start, its time and the sensitivities' seeds (the tolerances are the evaluation's).
#[derive(Debug, Clone, PartialEq)]
struct SteadyStateKey {
    model: u64,
    t0: f64,
    p: Vec<f64>,
    x: Vec<f64>,
    seeds: Option<SensitivitySeeds>,
}

/// The steady states one evaluation has found (see [`Layout::start_sharing`]); a model without
/// a fingerprint keeps its own.
#[derive(Debug, Default)]
pub struct SteadyStates(Vec<(Option<SteadyStateKey>, ode::steady_state::SteadyState)>);

/// Where an experiment's simulation starts (see [`Layout::start`]).
#[derive(Debug, Clone)]
pub struct Start {
    pub p: Vec<f64>,
    pub x0: Vec<f64>,
    pub seeds: Option<SensitivitySeeds>,
    /// The pre-equilibration's work.
    pub stats: Stats,
}

/// The observed data as residual slots: which experiment, observable and sample each residual is.
#[derive(Debug, Clone, PartialEq)]
pub struct Slot {
    pub experiment: usize,
    pub observable: usize,
    pub sample: usize,
}

/// Every finite data cell of the problem, in residual order.
pub fn slots(problem: &Problem) -> Vec<Slot> {
    let mut slots = Vec::new();
    for (e, exp) in problem.experiments.iter().enumerate() {
        for (o, obs) in exp.observables.iter().enumerate() {
            for (k, v) in obs.values.iter().enumerate() {
                if v.is_finite() {
                    slots.push(Slot { experiment: e, observable: o, sample: k });
                }
            }
        }
    }
    slots
}

/// The sigma dividing a residual (1 where sigma is estimated).
pub fn fixed_sigma(sigma: &Sigma) -> f64 {
    match sigma {
        Sigma::Fixed(s) => *s,
        Sigma::Estimate | Sigma::Output(_) => 1.0,
    }
}

/// How the residuals' Jacobian is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Differentiation {
    /// Forward sensitivities integrated with the states (exact up to the integrator's tolerance).
    Forward,
    /// Central differences of whole simulations, relative step cbrt(rtol): the integration
    /// error (about rtol) divided by the step balances the truncation error (step squared).
    FiniteDifferences,
}

/// The weighted residuals of a problem as a function of its estimated parameters (natural
/// units): what the estimator fits.
pub struct ProblemResiduals<'a> {
    problem: &'a Problem,
    layout: Layout,
    methods: Vec<Method>,
    options: SolverOptions,
    slots: Vec<Slot>,
    differentiation: Differentiation,
    /// Per experiment: whether its stiff states may be interpolated (see
    /// [`observes_only_slow_states`]).
    interpolate_stiff: Vec<bool>,
    work: std::sync::Mutex<Stats>,
    /// Adjoint gradients that needed the continuous adjoint (`AdjointGradient::continuous`).
    continuous_adjoints: std::sync::atomic::AtomicUsize,
    /// Whether the estimator gets the objective's gradient by the adjoint
    /// (`ResidualModel::transposed_product`).
    adjoint: bool,
    /// The same residuals at the looser warm-up tolerance (see [`ProblemResiduals::with_warm_up`]).
    warm_up: Option<Box<ProblemResiduals<'a>>>,
    /// For a likelihood beyond plain weighted residuals (transformed observables, laplace
    /// noise, sigmas that are model outputs, priors): its form as a sum of squares.
    squares: Option<likelihood::SquaresForm>,
    /// The estimated sigmas with a closed-form optimum given the other parameters.
    inner: Vec<inner::InnerSigma>,
}

/// The warm-up twin integrates at `WARM_UP_FACTOR` times the problem's rtol and atol, but no
/// looser than rtol `WARM_UP_RTOL`. For the shipped problems (rtol 1e-8) that is rtol 1e-5: the
/// global error is then a small fraction of a noise sigma on every shipped dataset (ex4: about
/// 1e-7 of omega2's peak against sigma = 2e-2 of it), so the warm-up heads for the same minimum
/// with about a fifth of the integrator steps.
const WARM_UP_FACTOR: f64 = 1e3;
const WARM_UP_RTOL: f64 = 1e-5;

impl<'a> ProblemResiduals<'a> {
    /// `methods`: the integrator of each experiment.
    pub fn new(problem: &'a Problem, methods: Vec<Method>, differentiation: Differentiation) -> Self {
        Self::with_inner(problem, methods, differentiation, None)
    }

    /// As [`ProblemResiduals::new`], with the inner sigmas when already found for `problem`.
    fn with_inner(problem: &'a Problem, methods: Vec<Method>, differentiation: Differentiation, inner: Option<Vec<inner::InnerSigma>>) -> Self {
        let layout = Layout::new(problem);
        let slots = slots(problem);
        let squares = likelihood::SquaresForm::new(problem, &slots);
        let inner = inner.unwrap_or_else(|| if squares.is_some() { inner::find(problem, &layout, &slots) } else { Vec::new() });
        ProblemResiduals {
            problem,
            layout,
            methods,
            options: solver_options(problem),
            slots,
            differentiation,
            interpolate_stiff: vec![false; problem.experiments.len()],
            work: std::sync::Mutex::new(Stats::default()),
            continuous_adjoints: std::sync::atomic::AtomicUsize::new(0),
            adjoint: false,
            warm_up: None,
            squares,
            inner,
        }
    }

    /// Gives up an integration (and the steady state of a pre-equilibration) after `steps`
    /// steps, a failed evaluation. Call before `with_warm_up`: the twin copies it.
    pub fn with_max_steps(mut self, steps: usize) -> Self {
        self.options.max_steps = steps;
        self
    }

    /// Offers the estimator the objective's gradient by the adjoint (one backward sweep per
    /// experiment) instead of forming the Jacobian. Call before `with_warm_up`: the twin copies it.
    pub fn with_adjoint(mut self, adjoint: bool) -> Self {
        self.adjoint = adjoint;
        self
    }

    /// Gives the residuals a warm-up twin for the estimator (`ResidualModel::warm_up`): the same
    /// experiments, integrators and interpolation flags at a looser tolerance. None is added
    /// when the problem's own tolerance is already as loose.
    pub fn with_warm_up(mut self) -> Self {
        let rtol = (WARM_UP_FACTOR * self.options.rtol).min(WARM_UP_RTOL);
        if rtol > self.options.rtol {
            let factor = rtol / self.options.rtol;
            let mut twin = ProblemResiduals::with_inner(self.problem, self.methods.clone(), self.differentiation, Some(self.inner.clone()))
                .interpolating_stiff(self.interpolate_stiff.clone())
                .with_adjoint(self.adjoint);
            twin.options = SolverOptions { rtol, atol: self.options.atol * factor, ..self.options };
            self.warm_up = Some(Box::new(twin));
        }
        self
    }

    /// The solver options of the warm-up twin, if there is one.
    pub fn warm_up_options(&self) -> Option<SolverOptions> {
        self.warm_up.as_ref().map(|w| w.options)
    }

    /// Lets the experiments flagged true interpolate their stiff states.
    pub fn interpolating_stiff(mut self, flags: Vec<bool>) -> Self {
        self.interpolate_stiff = flags;
        self
    }

    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    pub fn slots(&self) -> &[Slot] {
        &self.slots
    }

    /// The fixed sigma of each residual (1 where estimated).
    pub fn sigmas(&self) -> Vec<f64> {
        match &self.squares {
            // Every residual of the squares form is already divided by its sigma.
            Some(sq) => vec![1.0; self.slots.len() + sq.n_extra()],
            None => self.slots.iter().map(|s| fixed_sigma(&self.observable(s).sigma)).collect(),
        }
    }

    /// A data cell in the squares form, with the model output giving its sigma (if any).
    fn cell(&self, predictions: &[Prediction], s: &Slot) -> (likelihood::CellSquares, Option<usize>) {
        let obs = self.observable(s);
        let prediction = &predictions[s.experiment];
        let (sigma, output) = match obs.sigma {
            Sigma::Fixed(v) => (v, None),
            Sigma::Estimate => (1.0, None),
            Sigma::Output(i) => (prediction.sigmas[s.observable][s.sample], Some(i)),
        };
        let model = prediction.values[s.observable][s.sample];
        (likelihood::cell_squares(obs.transformation, obs.distribution, model, obs.values[s.sample], sigma), output)
    }

    /// Every residual the estimator sees at `theta`: the cells', then (in the squares form)
    /// the error model's and the priors'.
    pub fn residuals_at(&self, predictions: &[Prediction], theta: &[f64]) -> Vec<f64> {
        let mut r = self.residuals(predictions);
        if let Some(sq) = &self.squares {
            for &i in &sq.error_model {
                r.push(self.cell(predictions, &self.slots[i]).0.e);
            }
            r.extend(sq.prior_residuals(theta).into_iter().map(|(_, res, _)| res));
        }
        r
    }

    /// Integrator work of every evaluation so far, the warm-up twin's included.
    pub fn work(&self) -> Stats {
        let mut total = *self.work.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(twin) = &self.warm_up {
            total += twin.work();
        }
        total
    }

    /// How many adjoint gradients so far fell back on the continuous adjoint (an explicit
    /// method on a stiff experiment).
    pub fn continuous_adjoints(&self) -> usize {
        self.continuous_adjoints.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// The part of [`ProblemResiduals::work`] done by the warm-up twin.
    pub fn warm_up_work(&self) -> Stats {
        self.warm_up.as_ref().map_or_else(Stats::default, |w| w.work())
    }

    fn observable(&self, s: &Slot) -> &crate::problem::Observable {
        &self.problem.experiments[s.experiment].observables[s.observable]
    }

    /// Every experiment's prediction at estimated values `theta`, with sensitivities if asked.
    pub fn predictions(&self, theta: &[f64], sensitivities: bool) -> Result<Vec<Prediction>, String> {
        let mut out = Vec::with_capacity(self.problem.experiments.len());
        let mut steady_states = SteadyStates::default();
        for ((exp, &method), &interpolate_stiff) in self.problem.experiments.iter().zip(&self.methods).zip(&self.interpolate_stiff) {
            let options = SolverOptions { interpolate_stiff, ..self.options };
            let start = match self.layout.start_sharing(exp, theta, &options, sensitivities, &mut steady_states) {
                Ok(s) => s,
                Err(e) => {
                    *self.work.lock().unwrap_or_else(|e| e.into_inner()) += e.stats;
                    return Err(format!("experiment \"{}\": pre-equilibration: {e}", exp.name));
                }
            };
            let result = predict(exp, &start.p, &start.x0, method, &options, start.seeds.as_ref());
            let mut work = self.work.lock().unwrap_or_else(|e| e.into_inner());
            *work += start.stats;
            match result {
                Ok(prediction) => {
                    *work += prediction.stats;
                    out.push(prediction);
                }
                Err(e) => {
                    *work += e.stats;
                    return Err(format!("experiment \"{}\": {e}", exp.name));
                }
            }
        }
        Ok(out)
    }

    /// r_i = (y_i - data_i) / sigma_i in slot order (in the squares form, each cell's residual).
    pub fn residuals(&self, predictions: &[Prediction]) -> Vec<f64> {
        if self.squares.is_some() {
            return self.slots.iter().map(|s| self.cell(predictions, s).0.res).collect();
        }
        self.slots
            .iter()
            .map(|s| {
                let obs = self.observable(s);
                (predictions[s.experiment].values[s.observable][s.sample] - obs.values[s.sample]) / fixed_sigma(&obs.sigma)
            })
            .collect()
    }
}

impl ProblemResiduals<'_> {
    /// The residuals at `theta` and the transposed product `J^T w`, where the weights
    /// `w = weights(r)` (one per residual: dPhi/dr_i of the caller's objective Phi) are chosen
    /// from the residuals themselves. One plain forward solve per experiment, keeping its steps,
    /// and one adjoint sweep back (`ode::adjoint`): the cost does not grow with the number of
    /// parameters.
    pub fn residuals_and_adjoint(&self, theta: &[f64], weights: &mut dyn FnMut(&[f64]) -> Vec<f64>) -> Result<(Vec<f64>, Vec<f64>), String> {
        let mut runs = Vec::with_capacity(self.problem.experiments.len());
        let mut predictions = Vec::with_capacity(self.problem.experiments.len());
        let mut steady_states = SteadyStates::default();
        for ((exp, &method), &interpolate_stiff) in self.problem.experiments.iter().zip(&self.methods).zip(&self.interpolate_stiff) {
            let options = SolverOptions { interpolate_stiff, ..self.options };
            // A pre-equilibrated start depends on the parameters through the steady state: its
            // sensitivities (cheap, by the implicit-function theorem) carry the adjoint's
            // dPhi/dx0 back to them.
            let start = match self.layout.start_sharing(exp, theta, &options, exp.preequilibration.is_some(), &mut steady_states) {
                Ok(s) => s,
                Err(e) => {
                    *self.work.lock().unwrap_or_else(|e| e.into_inner()) += e.stats;
                    return Err(format!("experiment \"{}\": pre-equilibration: {e}", exp.name));
                }
            };
            let Start { p, x0, seeds: start_seeds, stats } = start;
            let problem = OdeProblem { model: exp.model.as_ref(), p: &p, t0: exp.t0, x0: &x0, t_out: &exp.times, sensitivities: None };
            let result = ode::simulate_for_adjoint(&problem, method, &options);
            let mut work = self.work.lock().unwrap_or_else(|e| e.into_inner());
            *work += stats;
            let (trajectory, tape) = match result {
                Ok(run) => run,
                Err(e) => {
                    *work += e.stats;
                    return Err(format!("experiment \"{}\": {e}", exp.name));
                }
            };
            *work += trajectory.stats;
            predictions.push(observe(exp, &p, &trajectory));
            runs.push((p, trajectory, tape, start_seeds));
        }
        let r = self.residuals_at(&predictions, theta);
        let w = weights(&r);
        // mu[e][k * n_out + output]: dPhi/dy of each experiment's outputs at its samples.
        let mut mu: Vec<Vec<f64>> =
            self.problem.experiments.iter().map(|e| vec![0.0; e.times.len() * e.model.info().n_outputs()]).collect();
        let mut gradient = vec![0.0; theta.len()];
        match &self.squares {
            None => {
                for (s, wi) in self.slots.iter().zip(&w) {
                    let exp = &self.problem.experiments[s.experiment];
                    let obs = &exp.observables[s.observable];
                    let n_out = exp.model.info().n_outputs();
                    mu[s.experiment][s.sample * n_out + obs.output_index] += wi / fixed_sigma(&obs.sigma);
                }
            }
            Some(sq) => {
                let n = self.slots.len();
                let mut error_weight = vec![0.0; n];
                for (k, &i) in sq.error_model.iter().enumerate() {
                    error_weight[i] = w[n + k];
                }
                for (i, s) in self.slots.iter().enumerate() {
                    let exp = &self.problem.experiments[s.experiment];
                    let obs = &exp.observables[s.observable];
                    let n_out = exp.model.info().n_outputs();
                    let (c, sigma_output) = self.cell(&predictions, s);
                    mu[s.experiment][s.sample * n_out + obs.output_index] += w[i] * c.dres_dm;
                    if let Some(o) = sigma_output {
                        mu[s.experiment][s.sample * n_out + o] += w[i] * c.dres_ds + error_weight[i] * c.de_ds;
                    }
                }
                let offset = n + sq.error_model.len();
                for (k, (j, _, d)) in sq.prior_residuals(theta).into_iter().enumerate() {
                    gradient[j] += w[offset + k] * d;
                }
            }
        }
        for ((exp, (p, trajectory, tape, start_seeds)), mu) in self.problem.experiments.iter().zip(&runs).zip(&mu) {
            let back = ode::adjoint::gradient(tape, exp.model.as_ref(), p, &exp.times, &trajectory.states, mu);
            let mut work = self.work.lock().unwrap_or_else(|e| e.into_inner());
            let back = match back {
                Ok(b) => b,
                Err(e) => {
                    *work += e.stats;
                    return Err(format!("experiment \"{}\": adjoint: {e}", exp.name));
                }
            };
            *work += back.stats;
            if back.continuous {
                self.continuous_adjoints.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            // Through the same seeds as the forward sensitivities, so that an experiment's
            // mapping reaches the gradient as it reaches the Jacobian.
            let seeds = start_seeds.clone().unwrap_or_else(|| self.layout.seeds_at(exp, theta));
            for (g, (s0, dp)) in gradient.iter_mut().zip(seeds.s0.iter().zip(&seeds.dp)) {
                let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
                *g += dot(dp, &back.p) + dot(s0, &back.x0);
            }
        }
        Ok((r, gradient))
    }
}

impl ProblemResiduals<'_> {
    /// The Jacobian of the squares form from the forward sensitivities of the observables and
    /// of the sigmas that are model outputs.
    fn squares_jacobian(&self, predictions: &[Prediction], theta: &[f64]) -> nalgebra::DMatrix<f64> {
        let sq = self.squares.as_ref().expect("the squares form");
        let n = self.slots.len();
        let m = theta.len();
        let mut j = nalgebra::DMatrix::zeros(n + sq.n_extra(), m);
        let mut row_of_error = vec![None; n];
        for (k, &i) in sq.error_model.iter().enumerate() {
            row_of_error[i] = Some(n + k);
        }
        for (i, s) in self.slots.iter().enumerate() {
            let prediction = &predictions[s.experiment];
            let (c, sigma_output) = self.cell(predictions, s);
            for k in 0..m {
                let dm = prediction.sensitivities[s.observable][k][s.sample];
                let ds = if sigma_output.is_some() { prediction.sigma_sensitivities[s.observable][k][s.sample] } else { 0.0 };
                j[(i, k)] = c.dres_dm * dm + c.dres_ds * ds;
                if let Some(row) = row_of_error[i] {
                    j[(row, k)] = c.de_ds * ds;
                }
            }
        }
        let offset = n + sq.error_model.len();
        for (k, (col, _, d)) in sq.prior_residuals(theta).into_iter().enumerate() {
            j[(offset + k, col)] = d;
        }
        j
    }
}

/// The observables of `exp` at its sample times from a trajectory without sensitivities.
fn observe(exp: &Experiment, p: &[f64], trajectory: &ode::Trajectory) -> Prediction {
    let model = exp.model.as_ref();
    let mut y = vec![0.0; model.info().n_outputs()];
    let mut values = vec![vec![0.0; exp.times.len()]; exp.observables.len()];
    let mut sigmas: Vec<Vec<f64>> =
        exp.observables.iter().map(|o| vec![0.0; if sigma_output(o).is_some() { exp.times.len() } else { 0 }]).collect();
    for (k, &t) in exp.times.iter().enumerate() {
        model.outputs(t, trajectory.state(k), p, &mut y);
        for (o, obs) in exp.observables.iter().enumerate() {
            values[o][k] = y[obs.output_index];
            if let Some(i) = sigma_output(obs) {
                sigmas[o][k] = y[i];
            }
        }
    }
    Prediction { values, sensitivities: Vec::new(), sigmas, sigma_sensitivities: Vec::new(), stats: trajectory.stats }
}

impl crate::estimate::ResidualModel for ProblemResiduals<'_> {
    fn n_params(&self) -> usize {
        self.layout.targets.len()
    }

    fn n_residuals(&self) -> usize {
        self.slots.len() + self.squares.as_ref().map_or(0, |sq| sq.n_extra())
    }

    fn jacobian_with_residuals(&self) -> bool {
        self.differentiation == Differentiation::Forward
    }

    fn warm_up(&self) -> Option<&dyn crate::estimate::ResidualModel> {
        self.warm_up.as_deref().map(|w| w as &dyn crate::estimate::ResidualModel)
    }

    fn transposed_product(
        &self,
        theta: &[f64],
        weights: &mut dyn FnMut(&[f64]) -> Vec<f64>,
    ) -> Option<Result<(nalgebra::DVector<f64>, nalgebra::DVector<f64>), crate::estimate::EvaluationError>> {
        if !self.adjoint {
            return None;
        }
        Some(
            self.residuals_and_adjoint(theta, weights)
                .map(|(r, g)| (nalgebra::DVector::from_vec(r), nalgebra::DVector::from_vec(g)))
                .map_err(|message| crate::estimate::EvaluationError { message }),
        )
    }

    fn inner_parameters(&self) -> Vec<usize> {
        self.inner.iter().map(|s| s.param).collect()
    }

    fn evaluate_inner_optimal(
        &self,
        theta: &[f64],
        bounds: &[(f64, f64)],
        jacobian: bool,
    ) -> Result<(Vec<f64>, crate::estimate::Evaluation), crate::estimate::EvaluationError> {
        let forward = jacobian && self.differentiation == Differentiation::Forward;
        let mut predictions = self.predictions(theta, forward).map_err(|message| crate::estimate::EvaluationError { message })?;
        // The inner sigmas move neither states nor observables: the predictions at theta are
        // those at the optimum but for those sigmas, which are the parameters themselves.
        let mut at = theta.to_vec();
        let mut profiled = Vec::new();
        for (sigma, &(lower, upper)) in self.inner.iter().zip(bounds) {
            let s = inner::optimum(self.problem, &self.slots, &predictions, sigma, lower, upper);
            at[sigma.param] = s;
            for &i in &sigma.slots {
                let slot = &self.slots[i];
                predictions[slot.experiment].sigmas[slot.observable][slot.sample] = s;
            }
            // The residuals of normal cells are then u / sqrt(sum u^2 / n) (laplace cells' and a
            // sigma held at a bound are not of that form).
            if s > lower && s < upper && inner::all_normal(self.problem, &self.slots, sigma) {
                profiled.push(sigma.slots.clone());
            }
        }
        let mut e = self.evaluate_predictions(&at, predictions, jacobian)?;
        e.profiled = profiled;
        Ok((at, e))
    }

    fn evaluate(&self, theta: &[f64], jacobian: bool) -> Result<crate::estimate::Evaluation, crate::estimate::EvaluationError> {
        let forward = jacobian && self.differentiation == Differentiation::Forward;
        let predictions = self.predictions(theta, forward).map_err(|message| crate::estimate::EvaluationError { message })?;
        self.evaluate_predictions(theta, predictions, jacobian)
    }
}

impl ProblemResiduals<'_> {
    /// The residuals (and Jacobian) at `theta` from its `predictions` (with sensitivities
    /// where the Jacobian is asked of forward differentiation).
    fn evaluate_predictions(
        &self,
        theta: &[f64],
        predictions: Vec<Prediction>,
        jacobian: bool,
    ) -> Result<crate::estimate::Evaluation, crate::estimate::EvaluationError> {
        use nalgebra::{DMatrix, DVector};
        let fail = |message: String| crate::estimate::EvaluationError { message };
        let r = self.residuals_at(&predictions, theta);
        if self.squares.is_some() {
            if let Some(i) = r.iter().position(|v| !v.is_finite()) {
                return Err(fail(format!("residual {i} is not finite (a log-transformed observable at or below zero, or a sigma that is not positive)")));
            }
        }
        let n = crate::estimate::ResidualModel::n_residuals(self);
        let m = theta.len();
        let j = match (jacobian, self.differentiation) {
            (false, _) => None,
            (true, Differentiation::Forward) if self.squares.is_some() => Some(self.squares_jacobian(&predictions, theta)),
            (true, Differentiation::Forward) => Some(DMatrix::from_fn(n, m, |i, k| {
                let s = &self.slots[i];
                predictions[s.experiment].sensitivities[s.observable][k][s.sample] / fixed_sigma(&self.observable(s).sigma)
            })),
            (true, Differentiation::FiniteDifferences) => {
                let mut j = DMatrix::zeros(n, m);
                let rel = self.options.rtol.cbrt();
                for k in 0..m {
                    let h = rel * theta[k].abs().max(f64::MIN_POSITIVE.sqrt());
                    let shifted = |sign: f64| -> Result<Vec<f64>, crate::estimate::EvaluationError> {
                        let mut t = theta.to_vec();
                        t[k] += sign * h;
                        Ok(self.residuals_at(&self.predictions(&t, false).map_err(fail)?, &t))
                    };
                    let (plus, minus) = (shifted(1.0)?, shifted(-1.0)?);
                    for i in 0..n {
                        j[(i, k)] = (plus[i] - minus[i]) / (2.0 * h);
                    }
                }
                Some(j)
            }
        };
        Ok(crate::estimate::Evaluation { residuals: DVector::from_vec(r), jacobian: j, profiled: Vec::new() })
    }
}
