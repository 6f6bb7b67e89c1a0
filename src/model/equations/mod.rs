//! Models written in the problem file (SPEC.md, "Models written in the problem file"): states,
//! parameters, constants, measured inputs, variables, equations, outputs and breakpoints as
//! text, compiled by `ident` itself into a [`Model`] with exact derivatives.
//!
//! The text is read once into a [`Definition`] (every expression parsed, every name resolved,
//! every structural rule checked, so that a faulty model is rejected with its key and column
//! before anything runs). [`Definition::compile`] then builds one model instance per
//! experiment, with that experiment's constants folded in and its measured inputs attached:
//! expressions -> hash-consed graph (`graph`) -> register tapes (`tape`), whose forward and
//! reverse passes give the Jacobian-vector products, the Jacobians and the transposed products
//! from the derivative rules of `derivatives`. Nothing downstream knows the model was written
//! as text.

pub mod colouring;
pub mod derivatives;
pub mod graph;
pub mod inputs;
pub mod lexer;
pub mod parser;
pub mod tape;

use std::cell::RefCell;
use std::collections::{BTreeSet, HashMap};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use colouring::Colouring;
use graph::{Graph, Kind, Names, NodeId};
pub use inputs::{Interpolation, Signal};
use lexer::Fault;
use parser::Expr;
use tape::Tape;

use super::{Constants, JacobianCost, Model, ModelInfo, Quantity, Sparsity};
use derivatives::Op;

/// Variables whose definitions refer to each other more deeply than this are refused: each level
/// is a recursion of the lowering (10 000 chained variables overflowed the stack).
const MAX_VARIABLE_DEPTH: usize = 1_000;

/// A model as written: the keys of SPEC.md, in the file's order.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelText {
    pub name: String,
    pub description: String,
    pub states: Vec<Quantity>,
    pub parameters: Vec<Quantity>,
    pub constants: Vec<Quantity>,
    pub inputs: Vec<(String, Interpolation)>,
    pub variables: Vec<(String, String)>,
    /// (state, expression of its derivative), in the order written.
    pub equations: Vec<(String, String)>,
    pub outputs: Vec<(String, String)>,
    /// (state, expression of its initial value), for the states whose initial value depends
    /// on the parameters; the others start at the number of `states`.
    pub initial: Vec<(String, String)>,
    pub breakpoints: Vec<String>,
    /// The reactions of a model read from a reaction network (SBML): what a reader of its
    /// report wants to see. The equations already hold each reaction's terms; nothing
    /// compiled reads this.
    pub reactions: Vec<Reaction>,
    /// How the tables are named in messages: "model." for a `[model]` table of a problem
    /// file, "" for a model file, whose keys stand at the top level.
    pub prefix: String,
}

/// One reaction of a reaction network, in the model text's names.
#[derive(Debug, Clone, PartialEq)]
pub struct Reaction {
    /// The variable that is the reaction's rate (substance per time).
    pub rate: String,
    /// (name, stoichiometry): reactants negative, products positive, as written (a species on
    /// both sides appears twice).
    pub changes: Vec<(String, f64)>,
}

/// A fault of a model's text: the key (`[model.equations] v`) and what is wrong there,
/// starting with the column of the expression when the fault is inside one.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{key}: {message}")]
pub struct DefinitionError {
    pub key: String,
    pub message: String,
}

/// A parsed and checked model text, ready to compile per experiment.
#[derive(Debug, Clone)]
pub struct Definition {
    text: ModelText,
    variables: Vec<Expr>,
    /// In the order of the states.
    equations: Vec<Expr>,
    outputs: Vec<Expr>,
    /// In the order of the states: the expression of the initial value, if written.
    initial: Vec<Option<Expr>>,
    breakpoints: Vec<Expr>,
    symbols: HashMap<String, Symbol>,
    /// The initial state at the default parameters and constants (what `info` shows).
    x0_defaults: Vec<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Symbol {
    State(usize),
    Parameter(usize),
    Constant(usize),
    Input(usize),
    Variable(usize),
}

impl Symbol {
    fn what(self) -> &'static str {
        match self {
            Symbol::State(_) => "a state",
            Symbol::Parameter(_) => "a parameter",
            Symbol::Constant(_) => "a constant",
            Symbol::Input(_) => "an input",
            Symbol::Variable(_) => "a variable",
        }
    }
}

/// Names every expression may use besides the model's own.
const RESERVED: &[&str] = &["t", "pi"];

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_alphabetic() || c == '_') && chars.all(|c| c.is_alphanumeric() || c == '_')
}

/// `ModelInfo` names are `&'static str` (the built-in models' names are literals); the names of
/// models written at run time are kept once per distinct text, so loading a problem many times
/// does not grow memory.
fn intern(s: &str) -> &'static str {
    static NAMES: Mutex<BTreeSet<&'static str>> = Mutex::new(BTreeSet::new());
    let mut names = NAMES.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(&n) = names.get(s) {
        return n;
    }
    let leaked: &'static str = Box::leak(s.to_string().into_boxed_str());
    names.insert(leaked);
    leaked
}

impl Definition {
    /// Parses and checks `text`: names, one equation per state, every expression's syntax,
    /// names, argument counts and kinds, and the absence of cycles among variables.
    pub fn new(text: ModelText) -> Result<Definition, DefinitionError> {
        let p = text.prefix.clone();
        let fail = |key: String, message: String| DefinitionError { key, message };
        if text.states.is_empty() {
            return Err(fail(format!("[{p}states]"), "at least one state is needed".into()));
        }
        let mut symbols: HashMap<String, Symbol> = HashMap::new();
        type Group<'t> = (&'static str, Vec<&'t str>, fn(usize) -> Symbol);
        let groups: [Group; 5] = [
            ("states", text.states.iter().map(|q| q.name.as_str()).collect(), Symbol::State),
            ("parameters", text.parameters.iter().map(|q| q.name.as_str()).collect(), Symbol::Parameter),
            ("constants", text.constants.iter().map(|q| q.name.as_str()).collect(), Symbol::Constant),
            ("inputs", text.inputs.iter().map(|(n, _)| n.as_str()).collect(), Symbol::Input),
            ("variables", text.variables.iter().map(|(n, _)| n.as_str()).collect(), Symbol::Variable),
        ];
        for (table, names, symbol) in groups {
            for (i, name) in names.into_iter().enumerate() {
                let key = format!("[{p}{table}] {name}");
                if !is_identifier(name) {
                    return Err(fail(key, "a name must be letters, digits and _, not starting with a digit".into()));
                }
                if RESERVED.contains(&name) {
                    return Err(fail(key, format!("'{name}' is reserved (t is the time, pi the number)")));
                }
                if let Some(other) = symbols.get(name) {
                    return Err(fail(key, format!("'{name}' is already {}", other.what())));
                }
                symbols.insert(name.to_string(), symbol(i));
            }
        }
        let parse = |key: &str, source: &str| -> Result<Expr, DefinitionError> {
            parser::parse(source).map_err(|f| fail(key.to_string(), format!("column {}: {}", f.column, f.message)))
        };
        let mut equations: Vec<Option<Expr>> = vec![None; text.states.len()];
        for (state, source) in &text.equations {
            let key = format!("[{p}equations] {state}");
            let i = match symbols.get(state) {
                Some(Symbol::State(i)) => *i,
                _ => {
                    let states: Vec<&str> = text.states.iter().map(|q| q.name.as_str()).collect();
                    return Err(fail(key, format!("there is no state '{state}' (states: {})", states.join(", "))));
                }
            };
            equations[i] = Some(parse(&key, source)?);
        }
        let mut equations_in_order = Vec::with_capacity(equations.len());
        for (q, e) in text.states.iter().zip(equations) {
            match e {
                Some(e) => equations_in_order.push(e),
                None => return Err(fail(format!("[{p}states] {}", q.name), format!("has no equation in [{p}equations]"))),
            }
        }
        let variables =
            text.variables.iter().map(|(n, s)| parse(&format!("[{p}variables] {n}"), s)).collect::<Result<Vec<_>, _>>()?;
        let mut output_names: BTreeSet<&str> = BTreeSet::new();
        for (name, _) in &text.outputs {
            let key = format!("[{p}outputs] {name}");
            if !is_identifier(name) {
                return Err(fail(key, "a name must be letters, digits and _, not starting with a digit".into()));
            }
            if text.states.iter().any(|q| &q.name == name) {
                return Err(fail(key, format!("'{name}' is a state, and every state is an output already")));
            }
            output_names.insert(name);
        }
        let outputs = text.outputs.iter().map(|(n, s)| parse(&format!("[{p}outputs] {n}"), s)).collect::<Result<Vec<_>, _>>()?;
        let mut initial: Vec<Option<Expr>> = vec![None; text.states.len()];
        for (state, source) in &text.initial {
            let key = format!("[{p}initial] {state}");
            let i = match symbols.get(state) {
                Some(Symbol::State(i)) => *i,
                _ => {
                    let states: Vec<&str> = text.states.iter().map(|q| q.name.as_str()).collect();
                    return Err(fail(key, format!("there is no state '{state}' (states: {})", states.join(", "))));
                }
            };
            if initial[i].is_some() {
                return Err(fail(key, "is given twice".into()));
            }
            initial[i] = Some(parse(&key, source)?);
        }
        let breakpoints = text
            .breakpoints
            .iter()
            .enumerate()
            .map(|(k, s)| parse(&format!("{p}breakpoints[{}]", k + 1), s))
            .collect::<Result<Vec<_>, _>>()?;
        let mut definition = Definition {
            text,
            variables,
            equations: equations_in_order,
            outputs,
            initial,
            breakpoints,
            symbols,
            x0_defaults: Vec::new(),
        };
        // Every name, kind and cycle is checked by compiling once with the defaults.
        let constants: Vec<f64> = definition.text.constants.iter().map(|q| q.default).collect();
        let signals: Vec<Signal> = definition.text.inputs.iter().map(|(_, i)| Signal::constant(*i, 0.0)).collect();
        let model = definition.build(&constants, signals)?;
        definition.x0_defaults = model.info.default_x0();
        Ok(definition)
    }

    pub fn text(&self) -> &ModelText {
        &self.text
    }

    /// The inputs' names and interpolations, in the order of the signals `compile` takes.
    pub fn inputs(&self) -> &[(String, Interpolation)] {
        &self.text.inputs
    }

    /// What `ident models` and reports show: names, defaults, units.
    pub fn info(&self) -> ModelInfo {
        let title = if self.text.description.is_empty() { &self.text.name } else { &self.text.description };
        let mut states = self.text.states.clone();
        for (q, &x0) in states.iter_mut().zip(&self.x0_defaults) {
            q.default = x0;
        }
        ModelInfo {
            kind: intern(&self.text.name),
            title: intern(title),
            states,
            parameters: self.text.parameters.clone(),
            constants: self.text.constants.clone(),
            options: vec![],
            option_values: vec![],
            outputs: self.text.outputs.iter().map(|(n, _)| Quantity::new(n.clone(), 0.0, "", "")).collect(),
        }
    }

    /// One model instance: the constants overridden by `constants` (each must be a constant
    /// of the model, finite), the inputs read from `signals` (one per input, in order).
    pub fn compile(&self, constants: &Constants, signals: Vec<Signal>) -> Result<EquationModel, DefinitionError> {
        let p = &self.text.prefix;
        let mut values: Vec<f64> = self.text.constants.iter().map(|q| q.default).collect();
        for (name, &v) in constants {
            match self.symbols.get(name) {
                Some(Symbol::Constant(c)) if v.is_finite() => values[*c] = v,
                Some(Symbol::Constant(_)) => {
                    return Err(DefinitionError { key: format!("[{p}constants] {name}"), message: format!("must be finite, got {v}") })
                }
                _ => {
                    let known: Vec<&str> = self.text.constants.iter().map(|q| q.name.as_str()).collect();
                    return Err(DefinitionError {
                        key: "constants".into(),
                        message: format!(
                            "model '{}' has no constant '{name}' (constants: {})",
                            self.text.name,
                            if known.is_empty() { "none".to_string() } else { known.join(", ") }
                        ),
                    });
                }
            }
        }
        if signals.len() != self.text.inputs.len() {
            return Err(DefinitionError {
                key: format!("[{p}inputs]"),
                message: format!("{} signals for {} inputs", signals.len(), self.text.inputs.len()),
            });
        }
        self.build(&values, signals)
    }

    fn build(&self, constants: &[f64], signals: Vec<Signal>) -> Result<EquationModel, DefinitionError> {
        let p = self.text.prefix.clone();
        let mut graph = Graph::default();
        let mut scope = Scope {
            definition: self,
            constants,
            variables: vec![None; self.variables.len()],
            stack: Vec::new(),
            breakpoint: false,
            fault_in: None,
            initial: None,
        };
        let top = |graph: &mut Graph, scope: &mut Scope, key: String, e: &Expr| -> Result<NodeId, DefinitionError> {
            scope.fault_in = None;
            let result = graph.lower(scope, e).and_then(|(id, kind)| match kind {
                Kind::Number => Ok(id),
                Kind::Condition => Err(Fault::new(e.column, "this is a condition; a number is needed here (use if(condition, a, b))")),
            });
            result.map_err(|f| {
                let key = match scope.fault_in {
                    Some(v) => format!("[{p}variables] {}", self.text.variables[v].0),
                    None => key,
                };
                DefinitionError { key, message: format!("column {}: {}", f.column, f.message) }
            })
        };
        // Variables first, in the file's order, so that a fault inside one is reported there
        // even when no equation uses it.
        for (v, (name, _)) in self.text.variables.iter().enumerate() {
            scope.fault_in = None;
            if let Err(f) = scope.resolve(&mut graph, name, 1) {
                let at = scope.fault_in.unwrap_or(v);
                return Err(DefinitionError {
                    key: format!("[{p}variables] {}", self.text.variables[at].0),
                    message: format!("column {}: {}", f.column, f.message),
                });
            }
        }
        let mut rhs_roots = Vec::with_capacity(self.equations.len());
        for (q, e) in self.text.states.iter().zip(&self.equations) {
            rhs_roots.push(top(&mut graph, &mut scope, format!("[{p}equations] {}", q.name), e)?);
        }
        let mut output_roots = Vec::with_capacity(self.outputs.len());
        for ((name, _), e) in self.text.outputs.iter().zip(&self.outputs) {
            output_roots.push(top(&mut graph, &mut scope, format!("[{p}outputs] {name}"), e)?);
        }
        scope.breakpoint = true;
        let mut breakpoint_roots = Vec::with_capacity(self.breakpoints.len());
        for (k, e) in self.breakpoints.iter().enumerate() {
            breakpoint_roots.push(top(&mut graph, &mut scope, format!("{p}breakpoints[{}]", k + 1), e)?);
        }
        for e in switching_times(&graph, &rhs_roots) {
            if !breakpoint_roots.contains(&e) {
                breakpoint_roots.push(e);
            }
        }
        // The initial state: states resolve to their own initial values, variables are lowered
        // afresh over those (their nodes in the right-hand side are over the states).
        let n = self.text.states.len();
        let mut initial_scope = Scope {
            definition: self,
            constants,
            variables: vec![None; self.variables.len()],
            stack: Vec::new(),
            breakpoint: false,
            fault_in: None,
            initial: Some(InitialStates { nodes: vec![None; n], stack: Vec::new(), fault_in: None }),
        };
        let mut initial_roots = Vec::with_capacity(n);
        for (i, q) in self.text.states.iter().enumerate() {
            initial_scope.fault_in = None;
            let result = initial_scope.resolve(&mut graph, &q.name, 1);
            let id = result.map_err(|f| {
                let states = initial_scope.initial.as_ref().map(|s| s.fault_in.unwrap_or(i)).unwrap_or(i);
                let key = match initial_scope.fault_in {
                    Some(v) => format!("[{p}variables] {}", self.text.variables[v].0),
                    None => format!("[{p}initial] {}", self.text.states[states].name),
                };
                DefinitionError { key, message: format!("column {}: {}", f.column, f.message) }
            })?;
            initial_roots.push(id);
        }
        let rhs = Tape::new(&graph, &rhs_roots);
        let colourings = Colourings::of(&rhs.pattern(n, self.text.parameters.len()), n, self.text.parameters.len());
        let sparsity = sparsity_of(&colourings.state_pattern, n);
        let mut input_times: Vec<f64> = signals.iter().flat_map(|s| s.times.iter().copied()).collect();
        input_times.sort_by(f64::total_cmp);
        input_times.dedup();
        let initial = Tape::new(&graph, &initial_roots);
        let mut info = self.info();
        // Shown as the states' initial values: those at the default parameters.
        let p0 = info.default_parameters();
        let mut regs = vec![0.0; graph.len()];
        initial.values(&mut regs, 0.0, &[], &p0, &signals, false);
        let mut x0 = vec![0.0; n];
        initial.root_values(&regs, &mut x0);
        for (q, v) in info.states.iter_mut().zip(x0) {
            q.default = v;
        }
        // The tape's and the inputs' full text (Debug prints every number so that it reads back
        // to the same bits), hashed: equal for the same equations compiled twice.
        let rhs_fingerprint = {
            use std::hash::{Hash, Hasher};
            let mut hasher = std::hash::DefaultHasher::new();
            format!("{rhs:?} {signals:?} {n}").hash(&mut hasher);
            hasher.finish()
        };
        let mut rhs_parameters = vec![false; info.n_parameters()];
        let breakpoints = Tape::new(&graph, &breakpoint_roots);
        for k in rhs.parameters().chain(breakpoints.parameters()) {
            rhs_parameters[k] = true;
        }
        Ok(EquationModel {
            info,
            rhs_fingerprint,
            rhs_parameters,
            initial_depends_on_parameters: initial.n_params() > 0,
            initial,
            outputs: Tape::new(&graph, &output_roots),
            breakpoints,
            rhs,
            signals,
            sparsity,
            colourings,
            input_times,
            n_regs: graph.len(),
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
            jumps: !breakpoint_roots.is_empty() || self.text.inputs.iter().any(|(_, i)| *i == Interpolation::Previous),
        })
    }
}

/// The switching times of the right-hand side: every comparison of the time with an expression
/// free of the states, the inputs and the time (`t < t_on`, `t_off >= t`, ...) that the roots
/// reach, as the node of that expression. Where such a condition changes, an `if` (or an SBML
/// `piecewise`) makes f jump; the integrators restart there as at a written breakpoint, so no
/// step straddles it, and its gradient in the parameters gives the sensitivities' jump.
fn switching_times(graph: &Graph, roots: &[NodeId]) -> Vec<NodeId> {
    let n = graph.len();
    let mut reached = vec![false; n];
    for &r in roots {
        reached[r as usize] = true;
    }
    for id in (0..n).rev() {
        if reached[id] {
            let node = graph.nodes[id];
            for &a in &node.args[..node.op.arity()] {
                reached[a as usize] = true;
            }
        }
    }
    // Nodes that vary within an integration other than through the parameters.
    let mut moving = vec![false; n];
    for id in 0..n {
        let node = graph.nodes[id];
        moving[id] = matches!(node.op, Op::State | Op::Input | Op::Time) || node.args[..node.op.arity()].iter().any(|&a| moving[a as usize]);
    }
    let mut times = Vec::new();
    for id in (0..n).filter(|&i| reached[i]) {
        let node = graph.nodes[id];
        if !matches!(node.op, Op::Lt | Op::Le | Op::Gt | Op::Ge) {
            continue;
        }
        let [a, b, _] = node.args;
        let is_time = |x: NodeId| graph.node(x).op == Op::Time;
        let other = match (is_time(a), is_time(b)) {
            (true, false) => b,
            (false, true) => a,
            _ => continue,
        };
        if !moving[other as usize] && !times.contains(&other) {
            times.push(other);
        }
    }
    times
}

/// Curtis-Powell-Reid colourings of the right-hand side's Jacobians (`colouring`), from the
/// graph's pattern: f_x's columns, f_p's, and both side by side (states first), for
/// `jacobian_x`, `jacobian_p` and `jacobians`. Independent of [`Sparsity`], which decides only
/// the linear solver's storage: an SBML model is dense for the LU but a reaction network's
/// columns meet few rows.
#[derive(Debug)]
struct Colourings {
    x: Colouring,
    p: Colouring,
    joint: Colouring,
    /// Each row's states.
    state_pattern: Vec<Vec<usize>>,
}

impl Colourings {
    /// From the rows of `[f_x f_p]` (parameter k in column n + k).
    fn of(pattern: &[Vec<usize>], n: usize, np: usize) -> Colourings {
        let state_pattern: Vec<Vec<usize>> = pattern.iter().map(|row| row.iter().copied().filter(|&j| j < n).collect()).collect();
        let parameter_pattern: Vec<Vec<usize>> =
            pattern.iter().map(|row| row.iter().filter(|&&j| j >= n).map(|j| j - n).collect()).collect();
        Colourings {
            x: Colouring::greedy(&state_pattern, n),
            p: Colouring::greedy(&parameter_pattern, np),
            joint: Colouring::greedy(pattern, n + np),
            state_pattern,
        }
    }
}

/// Banded when the pattern leaves some band of entries out (the linear solver then works on
/// the band only), else dense.
fn sparsity_of(pattern: &[Vec<usize>], n: usize) -> Sparsity {
    let (mut lower, mut upper) = (0, 0);
    for (i, row) in pattern.iter().enumerate() {
        for &j in row {
            if j < i {
                lower = lower.max(i - j);
            } else {
                upper = upper.max(j - i);
            }
        }
    }
    if lower + upper + 1 < n {
        Sparsity::Banded { lower, upper }
    } else {
        Sparsity::Dense
    }
}

/// Name resolution while a definition is compiled: variables are compiled on first use (and
/// remembered), with the chain of variables in progress to catch a cycle.
struct Scope<'a> {
    definition: &'a Definition,
    constants: &'a [f64],
    variables: Vec<Option<NodeId>>,
    stack: Vec<usize>,
    /// Breakpoints are times fixed before the integration: parameters and constants only.
    breakpoint: bool,
    /// The variable whose expression holds the fault, when it is not the one being compiled.
    fault_in: Option<usize>,
    /// When compiling the initial state: what the states are then.
    initial: Option<InitialStates>,
}

/// The initial values of the states as nodes (compiled on first use), with the chain in
/// progress to catch a cycle (`x0 = y`, `y0 = x`).
struct InitialStates {
    nodes: Vec<Option<NodeId>>,
    stack: Vec<usize>,
    /// The state whose initial expression holds the fault.
    fault_in: Option<usize>,
}

impl Names for Scope<'_> {
    fn resolve(&mut self, graph: &mut Graph, name: &str, column: usize) -> Result<NodeId, Fault> {
        let symbol = self.definition.symbols.get(name).copied();
        if self.breakpoint && !matches!(symbol, Some(Symbol::Parameter(_) | Symbol::Constant(_))) && name != "pi" {
            let what = match symbol {
                Some(s) => format!("'{name}' is {}", s.what()),
                None if name == "t" => "'t' is the time".to_string(),
                None => format!("unknown name '{name}'"),
            };
            return Err(Fault::new(column, format!("{what}; a breakpoint may use only parameters and constants")));
        }
        match symbol {
            Some(Symbol::State(i)) if self.initial.is_some() => self.initial_value(graph, i, name, column),
            Some(Symbol::State(i)) => Ok(graph.leaf(Op::State, i)),
            Some(Symbol::Parameter(k)) => Ok(graph.leaf(Op::Param, k)),
            Some(Symbol::Constant(c)) => Ok(graph.constant(self.constants[c])),
            Some(Symbol::Input(i)) => Ok(graph.leaf(Op::Input, i)),
            Some(Symbol::Variable(v)) => {
                if let Some(id) = self.variables[v] {
                    return Ok(id);
                }
                let definition = self.definition;
                let names = &definition.text.variables;
                if let Some(start) = self.stack.iter().position(|&s| s == v) {
                    let mut chain: Vec<&str> = self.stack[start..].iter().map(|&s| names[s].0.as_str()).collect();
                    chain.push(name);
                    if self.fault_in.is_none() {
                        self.fault_in = self.stack.last().copied();
                    }
                    return Err(Fault::new(column, format!("cycle among variables: {}", chain.join(" -> "))));
                }
                if self.stack.len() >= MAX_VARIABLE_DEPTH {
                    // The fault is in the text that makes the reference, as for a cycle.
                    if self.fault_in.is_none() {
                        self.fault_in = self.stack.last().copied();
                    }
                    return Err(Fault::new(column, format!("variables refer through more than {MAX_VARIABLE_DEPTH} levels")));
                }
                // The variable being compiled at the top is on the stack too, so that a cycle
                // through it is seen.
                self.stack.push(v);
                let e = &definition.variables[v];
                let result = graph.lower(self, e);
                self.stack.pop();
                match result {
                    Ok((id, Kind::Number)) => {
                        self.variables[v] = Some(id);
                        Ok(id)
                    }
                    Ok((_, Kind::Condition)) => {
                        self.fault_in.get_or_insert(v);
                        Err(Fault::new(e.column, "a variable must be a number, not a condition"))
                    }
                    Err(f) => {
                        self.fault_in.get_or_insert(v);
                        Err(f)
                    }
                }
            }
            None => match name {
                "t" => Ok(graph.leaf(Op::Time, 0)),
                "pi" => Ok(graph.constant(std::f64::consts::PI)),
                _ => Err(Fault::new(column, format!("unknown name '{name}'"))),
            },
        }
    }
}

impl Scope<'_> {
    /// The node of state i's initial value: its expression, or its number.
    fn initial_value(&mut self, graph: &mut Graph, i: usize, name: &str, column: usize) -> Result<NodeId, Fault> {
        let definition = self.definition;
        let Some(states) = self.initial.as_mut() else { return Ok(graph.leaf(Op::State, i)) };
        if let Some(id) = states.nodes[i] {
            return Ok(id);
        }
        let Some(e) = &definition.initial[i] else {
            let id = graph.constant(definition.text.states[i].default);
            states.nodes[i] = Some(id);
            return Ok(id);
        };
        if let Some(start) = states.stack.iter().position(|&s| s == i) {
            let names = &definition.text.states;
            let mut chain: Vec<&str> = states.stack[start..].iter().map(|&s| names[s].name.as_str()).collect();
            chain.push(name);
            if states.fault_in.is_none() {
                states.fault_in = states.stack.last().copied();
            }
            return Err(Fault::new(column, format!("cycle among initial values: {}", chain.join(" -> "))));
        }
        if states.stack.len() >= MAX_VARIABLE_DEPTH {
            return Err(Fault::new(column, format!("initial values refer through more than {MAX_VARIABLE_DEPTH} levels")));
        }
        states.stack.push(i);
        let result = graph.lower(self, e);
        let states = self.initial.as_mut().expect("set above");
        states.stack.pop();
        let fault = |states: &mut InitialStates, f: Fault| {
            states.fault_in.get_or_insert(i);
            Err(f)
        };
        match result {
            Ok((id, Kind::Number)) => {
                states.nodes[i] = Some(id);
                Ok(id)
            }
            Ok((_, Kind::Condition)) => fault(states, Fault::new(e.column, "an initial value must be a number, not a condition")),
            Err(f) if self.fault_in.is_some() => Err(f),
            Err(f) => fault(states, f),
        }
    }
}

/// A compiled model: tapes for the right-hand side, the outputs beyond the states and the
/// breakpoints, over one register file, with the experiment's measured inputs.
#[derive(Debug)]
pub struct EquationModel {
    info: ModelInfo,
    rhs: Tape,
    outputs: Tape,
    breakpoints: Tape,
    /// The initial state, over the parameters (and the time t0).
    initial: Tape,
    initial_depends_on_parameters: bool,
    signals: Vec<Signal>,
    sparsity: Sparsity,
    colourings: Colourings,
    /// Every input's sample times, sorted, once each: kinks (linear) or jumps (previous).
    input_times: Vec<f64>,
    n_regs: usize,
    id: u64,
    /// See [`Model::rhs_fingerprint`].
    rhs_fingerprint: u64,
    /// See [`Model::rhs_parameters`].
    rhs_parameters: Vec<bool>,
    /// Whether f may jump at a breakpoint: a `previous` input, or breakpoints in the text or in
    /// its conditions on time.
    jumps: bool,
}

thread_local! {
    /// Register files of the equation models, reused across calls on a thread: values, and
    /// tangents or adjoints, grown to the largest model seen; and which model's tape at which
    /// time the values hold (see `Tape::values`).
    static REGISTERS: RefCell<Registers> =
        const { RefCell::new(Registers { values: Vec::new(), derivatives: Vec::new(), holds: None, x: Vec::new(), p: Vec::new() }) };
}

/// Each compiled model has its own number, so that registers filled by one are never taken for
/// another's (an address could be reused by a later model).
static NEXT_ID: AtomicU64 = AtomicU64::new(0);

struct Registers {
    values: Vec<f64>,
    derivatives: Vec<f64>,
    /// (model id, tape, bits of t) of the values, when they are a complete evaluation.
    holds: Option<(u64, u8, u64)>,
    /// The states and parameters of that evaluation.
    x: Vec<f64>,
    p: Vec<f64>,
}

/// Equal bit for bit (0.0 and -0.0 differ, a NaN equals itself): then every register is the same.
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(u, v)| u.to_bits() == v.to_bits())
}

/// The tapes of a model, numbered for `Registers::holds`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Which {
    Rhs = 0,
    Outputs = 1,
    Breakpoints = 2,
    Initial = 3,
}

impl EquationModel {
    fn tape(&self, which: Which) -> &Tape {
        match which {
            Which::Rhs => &self.rhs,
            Which::Outputs => &self.outputs,
            Which::Breakpoints => &self.breakpoints,
            Which::Initial => &self.initial,
        }
    }

    /// Runs `f` on the registers after evaluating tape `which` at (t, x, p), with a second
    /// register file of `n2` (tangents or adjoints), from the thread's scratch (fresh buffers
    /// if a call re-enters, which only a model calling a model would do).
    fn evaluated<R>(&self, which: Which, t: f64, x: &[f64], p: &[f64], n2: usize, f: impl FnOnce(&Tape, &mut [f64], &mut [f64]) -> R) -> R {
        let tape = self.tape(which);
        let n = self.n_regs;
        REGISTERS.with(|cell| match cell.try_borrow_mut() {
            Ok(mut bufs) => {
                let Registers { values, derivatives, holds, x: last_x, p: last_p } = &mut *bufs;
                if values.len() < n {
                    values.resize(n, 0.0);
                }
                if derivatives.len() < n2 {
                    derivatives.resize(n2, 0.0);
                }
                let key = (self.id, which as u8, t.to_bits());
                let same_time = *holds == Some(key);
                // The sensitivities' corrector iterations evaluate the same point with new
                // directions: then the values stand as they are. Only calls that go on to
                // derivatives (n2 > 0) look for that: a bare right-hand side is the Newton
                // iteration's, at a new state every time, and only forgets the point.
                let derivatives_follow = n2 > 0;
                let repeated = derivatives_follow && same_time && same_bits(last_x, x) && same_bits(last_p, p);
                if !repeated {
                    // Cleared while evaluating: a panic in between must not leave a false claim.
                    *holds = None;
                    tape.values(&mut values[..n], t, x, p, &self.signals, same_time);
                    last_x.clear();
                    last_p.clear();
                    if derivatives_follow {
                        last_x.extend_from_slice(x);
                        last_p.extend_from_slice(p);
                    }
                    *holds = Some(key);
                }
                f(tape, &mut values[..n], &mut derivatives[..n2])
            }
            Err(_) => {
                let (mut values, mut derivatives) = (vec![0.0; n], vec![0.0; n2]);
                tape.values(&mut values, t, x, p, &self.signals, false);
                f(tape, &mut values, &mut derivatives)
            }
        })
    }
}

impl EquationModel {
    /// Instructions of the right-hand side and output tapes.
    pub fn tape_lengths(&self) -> (usize, usize) {
        (self.rhs.instructions(), self.outputs.instructions())
    }

    /// The columns of a Jacobian of the right-hand side by `colouring`, one forward sweep per
    /// colour: over the states (`states`), the parameters (`parameters`), or both (states first).
    /// Calls `set(column, row, value)` for every entry of the pattern; writes f into `f` if given.
    #[allow(clippy::too_many_arguments)]
    fn coloured(
        &self,
        t: f64,
        x: &[f64],
        p: &[f64],
        colouring: &Colouring,
        states: bool,
        parameters: bool,
        f: Option<&mut [f64]>,
        set: &mut dyn FnMut(usize, usize, f64),
    ) {
        let n = x.len();
        let colours = colouring.colours();
        let offset = if states { n } else { 0 };
        let lanes = self.n_regs * tape::LANES;
        self.evaluated(Which::Rhs, t, x, p, lanes + n * colours, |tape, regs, rest| {
            if let Some(f) = f {
                tape.root_values(regs, f);
            }
            let (dt, out) = rest.split_at_mut(lanes);
            let seed = |column: usize, sweep: usize| if colouring.colour(column) == sweep { 1.0 } else { 0.0 };
            tape.tangents(
                regs,
                dt,
                colours,
                |i, sweep| if states { seed(i, sweep) } else { 0.0 },
                |k, sweep| if parameters { seed(offset + k, sweep) } else { 0.0 },
                out,
            );
            for j in 0..colouring.len() {
                let c = colouring.colour(j);
                for &i in colouring.rows(j) {
                    set(j, i, out[c * n + i]);
                }
            }
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn jvp(&self, which: Which, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], m: usize, f: &mut [f64], df: &mut [f64]) {
        let (n, np) = (x.len(), p.len());
        self.evaluated(which, t, x, p, self.n_regs * tape::LANES, |tape, regs, dt| {
            tape.root_values(regs, f);
            tape.tangents(regs, dt, m, |i, j| vx[j * n + i], |k, j| vp[j * np + k], df);
        })
    }
}

impl Model for EquationModel {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn rhs(&self, t: f64, x: &[f64], p: &[f64], dx: &mut [f64]) {
        self.evaluated(Which::Rhs, t, x, p, 0, |tape, regs, _| tape.root_values(regs, dx))
    }

    fn rhs_jvp(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], f: &mut [f64], df: &mut [f64]) {
        self.jvp(Which::Rhs, t, x, p, vx, vp, 1, f, df)
    }

    fn rhs_jvp_many(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], f: &mut [f64], df: &mut [f64]) {
        let n = x.len();
        if n == 0 {
            return;
        }
        self.jvp(Which::Rhs, t, x, p, vx, vp, vx.len() / n, f, df)
    }

    fn jacobian_x(&self, t: f64, x: &[f64], p: &[f64], set: &mut dyn FnMut(usize, usize, f64)) {
        let c = &self.colourings.x;
        self.coloured(t, x, p, c, true, false, None, &mut |j, i, v| set(i, j, v));
    }

    fn jacobian_p(&self, t: f64, x: &[f64], p: &[f64], set: &mut dyn FnMut(usize, usize, f64)) {
        let c = &self.colourings.p;
        self.coloured(t, x, p, c, false, true, None, &mut |k, i, v| set(i, k, v));
    }

    fn jacobians(
        &self,
        t: f64,
        x: &[f64],
        p: &[f64],
        f: &mut [f64],
        set_x: &mut dyn FnMut(usize, usize, f64),
        set_p: &mut dyn FnMut(usize, usize, f64),
    ) {
        let n = x.len();
        let mut set = |j: usize, i: usize, v: f64| if j < n { set_x(i, j, v) } else { set_p(i, j - n, v) };
        self.coloured(t, x, p, &self.colourings.joint, true, true, Some(f), &mut set);
    }

    fn jacobian_cost(&self) -> JacobianCost {
        let c = &self.colourings;
        JacobianCost { x: c.x.colours(), p: c.p.colours(), joint: c.joint.colours() }
    }

    fn outputs(&self, t: f64, x: &[f64], p: &[f64], y: &mut [f64]) {
        let n = x.len();
        y[..n].copy_from_slice(x);
        if self.outputs.n_roots() == 0 {
            return;
        }
        self.evaluated(Which::Outputs, t, x, p, 0, |tape, regs, _| tape.root_values(regs, &mut y[n..]))
    }

    fn outputs_jvp(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], y: &mut [f64], dy: &mut [f64]) {
        let n = x.len();
        y[..n].copy_from_slice(x);
        dy[..n].copy_from_slice(vx);
        if self.outputs.n_roots() == 0 {
            return;
        }
        self.jvp(Which::Outputs, t, x, p, vx, vp, 1, &mut y[n..], &mut dy[n..])
    }

    fn rhs_vjp(&self, t: f64, x: &[f64], p: &[f64], lambda: &[f64], gx: &mut [f64], gp: &mut [f64]) {
        self.evaluated(Which::Rhs, t, x, p, self.n_regs, |tape, regs, adj| tape.adjoints(regs, adj, lambda, gx, gp))
    }

    fn outputs_vjp(&self, t: f64, x: &[f64], p: &[f64], mu: &[f64], gx: &mut [f64], gp: &mut [f64]) {
        let n = x.len();
        for (g, m) in gx.iter_mut().zip(&mu[..n]) {
            *g += m;
        }
        if mu[n..].iter().all(|&m| m == 0.0) {
            return;
        }
        self.evaluated(Which::Outputs, t, x, p, self.n_regs, |tape, regs, adj| tape.adjoints(regs, adj, &mu[n..], gx, gp))
    }

    fn sparsity(&self) -> Sparsity {
        self.sparsity
    }

    fn rhs_fingerprint(&self) -> Option<u64> {
        Some(self.rhs_fingerprint)
    }

    fn rhs_parameters(&self) -> Option<&[bool]> {
        Some(&self.rhs_parameters)
    }

    fn breakpoints_are_jumps(&self) -> bool {
        // A held input jumps at its samples; a breakpoint of the text may mark a jump (an `if`
        // on t). Treating a kink as a possible jump costs nothing but a float's width.
        self.jumps
    }

    fn initial_state(&self, t0: f64, p: &[f64], x0: &mut [f64]) {
        self.evaluated(Which::Initial, t0, &[], p, 0, |tape, regs, _| tape.root_values(regs, x0))
    }

    fn initial_state_jvp(&self, t0: f64, p: &[f64], vp: &[f64], x0: &mut [f64], dx0: &mut [f64]) {
        self.jvp(Which::Initial, t0, &[], p, &[], vp, 1, x0, dx0)
    }

    fn initial_state_vjp(&self, t0: f64, p: &[f64], lambda: &[f64], gp: &mut [f64]) {
        if !self.initial_depends_on_parameters {
            return;
        }
        self.evaluated(Which::Initial, t0, &[], p, self.n_regs, |tape, regs, adj| tape.adjoints(regs, adj, lambda, &mut [], gp))
    }

    fn initial_state_depends_on_parameters(&self) -> bool {
        self.initial_depends_on_parameters
    }

    fn breakpoints(&self, p: &[f64]) -> Vec<f64> {
        let mut out = self.input_times.clone();
        if self.breakpoints.n_roots() > 0 {
            let mut times = vec![0.0; self.breakpoints.n_roots()];
            self.evaluated(Which::Breakpoints, 0.0, &[], p, 0, |tape, regs, _| tape.root_values(regs, &mut times));
            out.extend(times);
        }
        out
    }

    fn breakpoint_gradients(&self, p: &[f64]) -> Vec<(f64, Vec<f64>)> {
        let (nb, np) = (self.breakpoints.n_roots(), p.len());
        if nb == 0 || np == 0 {
            return Vec::new();
        }
        let lanes = self.n_regs * tape::LANES;
        let mut times = vec![0.0; nb];
        let mut gradients = vec![0.0; nb * np];
        self.evaluated(Which::Breakpoints, 0.0, &[], p, lanes, |tape, regs, dt| {
            tape.root_values(regs, &mut times);
            tape.tangents(regs, dt, np, |_, _| 0.0, |k, j| if k == j { 1.0 } else { 0.0 }, &mut gradients);
        });
        (0..nb)
            .map(|b| (times[b], (0..np).map(|k| gradients[k * nb + b]).collect::<Vec<f64>>()))
            .filter(|(_, g)| g.iter().any(|&v| v != 0.0))
            .collect()
    }
}

#[cfg(test)]
mod tests;
