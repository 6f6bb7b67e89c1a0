//! A flat register tape: the nodes a set of roots needs, in topological order, as instructions
//! over a register file indexed by node. One pass computes the values; a second over the
//! instructions that depend on the states or parameters carries tangents (forward mode, any
//! number of directions at once); a backward pass over the same instructions carries adjoints
//! (reverse mode, one pass whatever the number of parameters). The register files belong to
//! the caller, so a call allocates nothing.

use super::derivatives::{partials, value, Op};
use super::graph::{Graph, NodeId};
use super::inputs::Signal;

/// Tangents per register in the forward pass: directions are carried in groups of this many.
pub const LANES: usize = 4;

#[inline(always)]
fn lane<const M: usize>(buf: &[f64], reg: u32) -> [f64; M] {
    let start = reg as usize * M;
    let mut out = [0.0; M];
    out.copy_from_slice(&buf[start..start + M]);
    out
}

#[inline(always)]
fn set_lane<const M: usize>(buf: &mut [f64], reg: u32, value: [f64; M]) {
    let start = reg as usize * M;
    buf[start..start + M].copy_from_slice(&value);
}

#[derive(Debug, Clone, Copy)]
struct Instr {
    op: Op,
    dst: u32,
    args: [u32; 3],
    imm: u64,
}

/// How an instruction that depends on the states or parameters forms its tangent from its
/// arguments' tangents (and, read backwards, passes its adjoint on). The common arithmetic has
/// its own rule, so the derivative passes do no dispatch on the operation and no multiplication
/// by one; everything else goes through the local partials of `derivatives`.
#[derive(Debug, Clone, Copy)]
enum Rule {
    /// d = da
    Copy(u32),
    /// d = -da
    Negate(u32),
    /// d = da + db
    Sum(u32, u32),
    /// d = da - db
    Difference(u32, u32),
    /// d = value(c) da
    Scale(u32, u32),
    /// d = value(b) da + value(a) db
    Product(u32, u32),
    /// d = da / value(b)
    DivideBy(u32, u32),
    /// The partials of instruction `instr`, over the arguments in `mask` (bit k: argument k).
    General { instr: u32, mask: u8 },
}

#[derive(Debug, Clone)]
pub struct Tape {
    constants: Vec<(u32, f64)>,
    /// Registers of the time, and (register, input) of the measured inputs.
    times: Vec<u32>,
    inputs: Vec<(u32, u32)>,
    /// Instructions that depend on neither the states nor the parameters: constant for a
    /// given t, so a caller may skip them when it evaluates the same tape at the same t again.
    time_code: Vec<Instr>,
    /// The instructions that depend on the states or parameters.
    code: Vec<Instr>,
    roots: Vec<u32>,
    /// (destination register, rule) of every instruction that depends on the states or
    /// parameters, in order: only those carry a tangent or receive an adjoint.
    rules: Vec<(u32, Rule)>,
    root_active: Vec<bool>,
    /// (register, index) of the states and parameters the roots use.
    states: Vec<(u32, u32)>,
    params: Vec<(u32, u32)>,
    /// Every register that can hold a tangent or an adjoint.
    active_regs: Vec<u32>,
    n_regs: usize,
}

impl Tape {
    /// The tape of `roots` (in their order) over `graph`: only the nodes they reach.
    pub fn new(graph: &Graph, roots: &[NodeId]) -> Tape {
        let n = graph.len();
        let mut needed = vec![false; n];
        for &r in roots {
            needed[r as usize] = true;
        }
        // Arguments precede their nodes, so one sweep downwards marks everything reachable.
        for id in (0..n).rev() {
            if needed[id] {
                let node = graph.nodes[id];
                for &a in &node.args[..node.op.arity()] {
                    needed[a as usize] = true;
                }
            }
        }
        let mut active = vec![false; n];
        let mut varies = vec![false; n];
        let mut tape = Tape {
            constants: Vec::new(),
            times: Vec::new(),
            inputs: Vec::new(),
            time_code: Vec::new(),
            code: Vec::new(),
            roots: roots.to_vec(),
            rules: Vec::new(),
            root_active: Vec::new(),
            states: Vec::new(),
            params: Vec::new(),
            active_regs: Vec::new(),
            n_regs: n,
        };
        for id in (0..n).filter(|&i| needed[i]) {
            let node = graph.nodes[id];
            let reg = id as u32;
            match node.op {
                Op::Const => tape.constants.push((reg, f64::from_bits(node.imm))),
                Op::Time => tape.times.push(reg),
                Op::Input => tape.inputs.push((reg, node.imm as u32)),
                Op::State | Op::Param => {
                    if node.op == Op::State {
                        tape.states.push((reg, node.imm as u32));
                    } else {
                        tape.params.push((reg, node.imm as u32));
                    }
                    active[id] = true;
                    varies[id] = true;
                    tape.active_regs.push(reg);
                }
                _ => {}
            }
            if node.op.is_leaf() {
                continue;
            }
            let ins = Instr { op: node.op, dst: reg, args: node.args, imm: node.imm };
            if !node.args[..node.op.arity()].iter().any(|&a| varies[a as usize]) {
                tape.time_code.push(ins);
                continue;
            }
            varies[id] = true;
            let instr = tape.code.len() as u32;
            tape.code.push(ins);
            if !node.op.differentiable() {
                continue;
            }
            let mut mask = 0u8;
            for (k, &a) in node.args[..node.op.arity()].iter().enumerate() {
                // The condition of `if` chooses a branch; it carries no derivative.
                if active[a as usize] && !(node.op == Op::Select && k == 0) {
                    mask |= 1 << k;
                }
            }
            if mask != 0 {
                active[id] = true;
                let [a, b, _] = node.args;
                let rule = match (node.op, mask) {
                    (Op::Add, 3) => Rule::Sum(a, b),
                    (Op::Add, 1) | (Op::Sub, 1) => Rule::Copy(a),
                    (Op::Add, 2) => Rule::Copy(b),
                    (Op::Sub, 3) => Rule::Difference(a, b),
                    (Op::Sub, 2) => Rule::Negate(b),
                    (Op::Neg, _) => Rule::Negate(a),
                    (Op::Mul, 3) => Rule::Product(a, b),
                    (Op::Mul, 1) => Rule::Scale(a, b),
                    (Op::Mul, 2) => Rule::Scale(b, a),
                    (Op::Div, 1) => Rule::DivideBy(a, b),
                    _ => Rule::General { instr, mask },
                };
                tape.rules.push((reg, rule));
                tape.active_regs.push(reg);
            }
        }
        tape.root_active = roots.iter().map(|&r| active[r as usize]).collect();
        tape
    }

    /// The size of the register file the passes need (values, adjoints; times m for tangents).
    pub fn n_regs(&self) -> usize {
        self.n_regs
    }

    pub fn n_roots(&self) -> usize {
        self.roots.len()
    }

    /// How many parameters the roots depend on.
    pub fn n_params(&self) -> usize {
        self.params.len()
    }

    /// The indices of the parameters the roots read.
    pub fn parameters(&self) -> impl Iterator<Item = usize> + '_ {
        self.params.iter().map(|&(_, i)| i as usize)
    }

    /// Fills the registers: the leaves, then every instruction. With `same_time`, the caller
    /// vouches that the registers hold this tape's values at this t already (for other states
    /// or parameters), and the part that depends on t alone is not computed again: the
    /// integrators evaluate f at one time for several states (Newton iterations, the
    /// sensitivities after them), and a supply voltage's cos and exp are then paid once.
    #[inline]
    pub fn values(&self, regs: &mut [f64], t: f64, x: &[f64], p: &[f64], inputs: &[Signal], same_time: bool) {
        // Every register of the tape is a node of its graph, below n_regs: with this one check
        // the stores below need none of their own.
        assert!(regs.len() >= self.n_regs);
        let set = |regs: &mut [f64], reg: u32, v: f64| {
            debug_assert!((reg as usize) < self.n_regs);
            // SAFETY: reg < n_regs <= regs.len(), asserted above.
            unsafe { *regs.get_unchecked_mut(reg as usize) = v }
        };
        if !same_time {
            for &(reg, v) in &self.constants {
                set(regs, reg, v);
            }
            for &reg in &self.times {
                set(regs, reg, t);
            }
            for &(reg, i) in &self.inputs {
                set(regs, reg, inputs[i as usize].at(t));
            }
            // SAFETY: the tape's registers are below n_regs <= regs.len(), asserted above.
            unsafe { run(&self.time_code, regs) };
        }
        for &(reg, i) in &self.states {
            set(regs, reg, x[i as usize]);
        }
        for &(reg, k) in &self.params {
            set(regs, reg, p[k as usize]);
        }
        // SAFETY: as above.
        unsafe { run(&self.code, regs) };
    }

    /// The roots' values after [`Tape::values`].
    #[inline]
    pub fn root_values(&self, regs: &[f64], out: &mut [f64]) {
        for (o, &r) in out.iter_mut().zip(&self.roots) {
            *o = regs[r as usize];
        }
    }

    /// Forward mode after [`Tape::values`]: the roots' derivatives along m directions, the
    /// direction j seeding state i with `seed_x(i, j)` and parameter k with `seed_p(k, j)`.
    /// `dt` holds [`LANES`] tangents per register; `out` gets m blocks of n_roots. Directions
    /// go through in groups of up to four, so that the inner loops have a length fixed at
    /// compile time.
    #[inline]
    pub fn tangents(
        &self,
        regs: &[f64],
        dt: &mut [f64],
        m: usize,
        seed_x: impl Fn(usize, usize) -> f64,
        seed_p: impl Fn(usize, usize) -> f64,
        out: &mut [f64],
    ) {
        match m {
            0 => {}
            1 => self.tangent_group::<1>(regs, dt, 0, m, &seed_x, &seed_p, out),
            2 => self.tangent_group::<2>(regs, dt, 0, m, &seed_x, &seed_p, out),
            _ => {
                for j0 in (0..m).step_by(LANES) {
                    self.tangent_group::<LANES>(regs, dt, j0, m, &seed_x, &seed_p, out);
                }
            }
        }
    }

    /// Directions j0 .. j0 + M (those below m) in one pass.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn tangent_group<const M: usize>(
        &self,
        regs: &[f64],
        dt: &mut [f64],
        j0: usize,
        m: usize,
        seed_x: &impl Fn(usize, usize) -> f64,
        seed_p: &impl Fn(usize, usize) -> f64,
        out: &mut [f64],
    ) {
        let lanes = M.min(m - j0);
        for &(reg, i) in &self.states {
            let mut d = [0.0; M];
            for (j, v) in d.iter_mut().enumerate().take(lanes) {
                *v = seed_x(i as usize, j0 + j);
            }
            set_lane(dt, reg, d);
        }
        for &(reg, k) in &self.params {
            let mut d = [0.0; M];
            for (j, v) in d.iter_mut().enumerate().take(lanes) {
                *v = seed_p(k as usize, j0 + j);
            }
            set_lane(dt, reg, d);
        }
        // Every register of the tape is a node of its graph, below n_regs, and an instruction's
        // arguments precede it: with the two buffers checked once here, the accesses in the loop
        // need no checks of their own (they are the cost of a forward pass on a small model).
        assert!(regs.len() >= self.n_regs && dt.len() >= self.n_regs * M);
        let value_of = |r: usize| {
            debug_assert!(r < self.n_regs);
            // SAFETY: r < n_regs <= regs.len(), asserted above.
            unsafe { *regs.get_unchecked(r) }
        };
        let get = |dt: &[f64], r: u32| -> [f64; M] {
            debug_assert!((r as usize) < self.n_regs);
            let mut out = [0.0; M];
            for (j, o) in out.iter_mut().enumerate() {
                // SAFETY: r < n_regs, so r * M + j < n_regs * M <= dt.len(), asserted above.
                *o = unsafe { *dt.get_unchecked(r as usize * M + j) };
            }
            out
        };
        for &(dst, rule) in &self.rules {
            let d: [f64; M] = match rule {
                Rule::Copy(a) => get(dt, a),
                Rule::Negate(a) => get(dt, a).map(|v| -v),
                Rule::Sum(a, b) => {
                    let (x, y) = (get(dt, a), get(dt, b));
                    std::array::from_fn(|j| x[j] + y[j])
                }
                Rule::Difference(a, b) => {
                    let (x, y) = (get(dt, a), get(dt, b));
                    std::array::from_fn(|j| x[j] - y[j])
                }
                Rule::Scale(a, c) => {
                    let s = value_of(c as usize);
                    get(dt, a).map(|v| s * v)
                }
                Rule::Product(a, b) => {
                    let (va, vb) = (value_of(a as usize), value_of(b as usize));
                    let (x, y) = (get(dt, a), get(dt, b));
                    std::array::from_fn(|j| vb * x[j] + va * y[j])
                }
                Rule::DivideBy(a, b) => {
                    let s = 1.0 / value_of(b as usize);
                    get(dt, a).map(|v| s * v)
                }
                Rule::General { instr, mask } => {
                    let ins = self.code[instr as usize];
                    let [a, b, c] = ins.args;
                    let p = partials(ins.op, value_of(a as usize), value_of(b as usize), value_of(c as usize), value_of(dst as usize), ins.imm);
                    let mut d = [0.0; M];
                    for (k, (&pk, &arg)) in p.iter().zip(&ins.args).enumerate() {
                        if mask & (1 << k) != 0 {
                            let x = get(dt, arg);
                            for (dj, xj) in d.iter_mut().zip(x) {
                                *dj += pk * xj;
                            }
                        }
                    }
                    d
                }
            };
            debug_assert!((dst as usize) < self.n_regs);
            for (j, v) in d.into_iter().enumerate() {
                // SAFETY: dst < n_regs, as for `get`.
                unsafe { *dt.get_unchecked_mut(dst as usize * M + j) = v };
            }
        }
        let nr = self.roots.len();
        for (i, (&r, &act)) in self.roots.iter().zip(&self.root_active).enumerate() {
            let d: [f64; M] = if act { lane(dt, r) } else { [0.0; M] };
            for (j, v) in d.iter().enumerate().take(m.saturating_sub(j0)) {
                out[(j0 + j) * nr + i] = *v;
            }
        }
    }

    /// Reverse mode after [`Tape::values`]: accumulates `gx += (d roots/dx)^T w` and
    /// `gp += (d roots/dp)^T w`, w one weight per root. `adj` is a register file.
    #[inline]
    pub fn adjoints(&self, regs: &[f64], adj: &mut [f64], w: &[f64], gx: &mut [f64], gp: &mut [f64]) {
        for &r in &self.active_regs {
            adj[r as usize] = 0.0;
        }
        for ((&r, &act), &wi) in self.roots.iter().zip(&self.root_active).zip(w) {
            if act {
                adj[r as usize] += wi;
            }
        }
        for &(dst, rule) in self.rules.iter().rev() {
            let g = adj[dst as usize];
            if g == 0.0 {
                continue;
            }
            match rule {
                Rule::Copy(a) => adj[a as usize] += g,
                Rule::Negate(a) => adj[a as usize] -= g,
                Rule::Sum(a, b) => {
                    adj[a as usize] += g;
                    adj[b as usize] += g;
                }
                Rule::Difference(a, b) => {
                    adj[a as usize] += g;
                    adj[b as usize] -= g;
                }
                Rule::Scale(a, c) => adj[a as usize] += regs[c as usize] * g,
                Rule::Product(a, b) => {
                    adj[a as usize] += regs[b as usize] * g;
                    adj[b as usize] += regs[a as usize] * g;
                }
                Rule::DivideBy(a, b) => adj[a as usize] += g / regs[b as usize],
                Rule::General { instr, mask } => {
                    let ins = self.code[instr as usize];
                    let [a, b, c] = ins.args;
                    let d = partials(ins.op, regs[a as usize], regs[b as usize], regs[c as usize], regs[dst as usize], ins.imm);
                    for k in 0..3 {
                        if mask & (1 << k) != 0 {
                            adj[ins.args[k] as usize] += d[k] * g;
                        }
                    }
                }
            }
        }
        // An empty slice asks for the other product alone (`Model::rhs_vjp`).
        if !gx.is_empty() {
            for &(reg, i) in &self.states {
                gx[i as usize] += adj[reg as usize];
            }
        }
        if !gp.is_empty() {
            for &(reg, k) in &self.params {
                gp[k as usize] += adj[reg as usize];
            }
        }
    }

    /// For each root, the states its value depends on through a derivative (sorted): the
    /// nonzero pattern of its row of the state Jacobian, as far as the graph can tell.
    pub fn state_pattern(&self, n_states: usize) -> Vec<Vec<usize>> {
        self.pattern(n_states, 0)
    }

    /// For each root, the states (columns `0..n_states`) and parameters (columns `n_states + k`)
    /// its value depends on through a derivative, sorted: the nonzero pattern of its row of
    /// `[f_x f_p]`. It follows the tangent rules themselves, so a column outside a row's pattern
    /// contributes exactly nothing to that row's tangent (what a colouring relies on). With
    /// `n_params` 0 the parameters are left out.
    pub fn pattern(&self, n_states: usize, n_params: usize) -> Vec<Vec<usize>> {
        let columns = n_states + n_params;
        let words = columns.div_ceil(64).max(1);
        let mut sets = vec![0u64; self.n_regs * words];
        let mut seed = |reg: u32, column: usize| sets[reg as usize * words + column / 64] |= 1 << (column % 64);
        for &(reg, i) in &self.states {
            seed(reg, i as usize);
        }
        if n_params > 0 {
            for &(reg, k) in &self.params {
                seed(reg, n_states + k as usize);
            }
        }
        for &(dst, rule) in &self.rules {
            let sources = match rule {
                Rule::Copy(a) | Rule::Negate(a) | Rule::Scale(a, _) | Rule::DivideBy(a, _) => [Some(a), None, None],
                Rule::Sum(a, b) | Rule::Difference(a, b) | Rule::Product(a, b) => [Some(a), Some(b), None],
                Rule::General { instr, mask } => {
                    let args = self.code[instr as usize].args;
                    std::array::from_fn(|k| (mask & (1 << k) != 0).then_some(args[k]))
                }
            };
            for src in sources.into_iter().flatten() {
                let (src, dst) = (src as usize * words, dst as usize * words);
                for w in 0..words {
                    sets[dst + w] |= sets[src + w];
                }
            }
        }
        self.roots
            .iter()
            .zip(&self.root_active)
            .map(|(&r, &act)| {
                if !act {
                    return Vec::new();
                }
                let set = &sets[r as usize * words..(r as usize + 1) * words];
                (0..columns).filter(|&j| set[j / 64] & (1 << (j % 64)) != 0).collect()
            })
            .collect()
    }

    /// Number of instructions (leaves excluded), for the record of a model's size.
    pub fn instructions(&self) -> usize {
        self.code.len() + self.time_code.len()
    }
}

/// Executes instructions over the register file; the commonest operations are spelt out so
/// that they read only the registers they use.
///
/// # Safety
/// Every register an instruction names (its destination and arguments) must be below
/// `regs.len()`; a tape's are below its `n_regs`.
#[inline(always)]
unsafe fn run(code: &[Instr], regs: &mut [f64]) {
    for ins in code {
        let [a, b, c] = ins.args;
        let dst = ins.dst as usize;
        debug_assert!(dst < regs.len() && a as usize <= dst && b as usize <= dst && c as usize <= dst);
        // SAFETY: the caller's promise: every register of `code` is below regs.len().
        let r = |k: u32| unsafe { *regs.get_unchecked(k as usize) };
        let v = match ins.op {
            Op::Add => r(a) + r(b),
            Op::Sub => r(a) - r(b),
            Op::Mul => r(a) * r(b),
            Op::Div => r(a) / r(b),
            Op::Neg => -r(a),
            op => value(op, r(a), r(b), r(c), ins.imm),
        };
        // SAFETY: as above.
        unsafe { *regs.get_unchecked_mut(dst) = v };
    }
}
