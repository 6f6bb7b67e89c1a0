//! A flat register tape: the nodes a set of roots needs, in topological order, as instructions
//! over a register file indexed by node. One pass computes the values; a second over the
//! instructions that depend on the states or parameters carries tangents (forward mode, any
//! number of directions at once); a backward pass over the same instructions carries adjoints
//! (reverse mode, one pass whatever the number of parameters). The register files belong to
//! the caller, so a call allocates nothing.

use super::derivatives::{partials, value, Op};
use super::graph::{Graph, NodeId};
use super::inputs::Signal;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Load {
    State(u32),
    Param(u32),
    Time,
    Input(u32),
    Const(f64),
}

#[derive(Debug, Clone, Copy)]
struct Instr {
    op: Op,
    dst: u32,
    args: [u32; 3],
    imm: u64,
}

/// An instruction whose value depends on the states or parameters, with the arguments that do
/// (bit k for argument k): only those carry a tangent or receive an adjoint.
#[derive(Debug, Clone, Copy)]
struct Active {
    instr: u32,
    mask: u8,
}

#[derive(Debug, Clone)]
pub struct Tape {
    loads: Vec<(u32, Load)>,
    code: Vec<Instr>,
    roots: Vec<u32>,
    active: Vec<Active>,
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
        let mut tape = Tape {
            loads: Vec::new(),
            code: Vec::new(),
            roots: roots.to_vec(),
            active: Vec::new(),
            root_active: Vec::new(),
            states: Vec::new(),
            params: Vec::new(),
            active_regs: Vec::new(),
            n_regs: n,
        };
        for id in (0..n).filter(|&i| needed[i]) {
            let node = graph.nodes[id];
            let reg = id as u32;
            let load = match node.op {
                Op::Const => Some(Load::Const(f64::from_bits(node.imm))),
                Op::State => Some(Load::State(node.imm as u32)),
                Op::Param => Some(Load::Param(node.imm as u32)),
                Op::Time => Some(Load::Time),
                Op::Input => Some(Load::Input(node.imm as u32)),
                _ => None,
            };
            if let Some(load) = load {
                tape.loads.push((reg, load));
                match load {
                    Load::State(i) => tape.states.push((reg, i)),
                    Load::Param(k) => tape.params.push((reg, k)),
                    _ => continue,
                }
                active[id] = true;
                tape.active_regs.push(reg);
                continue;
            }
            let instr = tape.code.len() as u32;
            tape.code.push(Instr { op: node.op, dst: reg, args: node.args, imm: node.imm });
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
                tape.active.push(Active { instr, mask });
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

    /// Fills the registers: the leaves, then every instruction.
    #[inline]
    pub fn values(&self, regs: &mut [f64], t: f64, x: &[f64], p: &[f64], inputs: &[Signal]) {
        for &(reg, load) in &self.loads {
            regs[reg as usize] = match load {
                Load::State(i) => x[i as usize],
                Load::Param(k) => p[k as usize],
                Load::Time => t,
                Load::Input(i) => inputs[i as usize].at(t),
                Load::Const(v) => v,
            };
        }
        for ins in &self.code {
            let [a, b, c] = ins.args;
            regs[ins.dst as usize] = value(ins.op, regs[a as usize], regs[b as usize], regs[c as usize], ins.imm);
        }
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
    /// `dt` holds m tangents per register; `out` gets m blocks of n_roots.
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
        for &(reg, i) in &self.states {
            let lane = &mut dt[reg as usize * m..(reg as usize + 1) * m];
            for (j, d) in lane.iter_mut().enumerate() {
                *d = seed_x(i as usize, j);
            }
        }
        for &(reg, k) in &self.params {
            let lane = &mut dt[reg as usize * m..(reg as usize + 1) * m];
            for (j, d) in lane.iter_mut().enumerate() {
                *d = seed_p(k as usize, j);
            }
        }
        for act in &self.active {
            let ins = self.code[act.instr as usize];
            let [a, b, c] = ins.args;
            let d = partials(ins.op, regs[a as usize], regs[b as usize], regs[c as usize], regs[ins.dst as usize], ins.imm);
            // Arguments precede the result, so they lie in the lower part of the split.
            let (before, after) = dt.split_at_mut(ins.dst as usize * m);
            let lane = &mut after[..m];
            let mut first = true;
            for k in 0..3 {
                if act.mask & (1 << k) == 0 {
                    continue;
                }
                let src = &before[ins.args[k] as usize * m..(ins.args[k] as usize + 1) * m];
                let dk = d[k];
                if first {
                    for (l, s) in lane.iter_mut().zip(src) {
                        *l = dk * s;
                    }
                    first = false;
                } else {
                    for (l, s) in lane.iter_mut().zip(src) {
                        *l += dk * s;
                    }
                }
            }
        }
        let nr = self.roots.len();
        for (i, (&r, &act)) in self.roots.iter().zip(&self.root_active).enumerate() {
            for j in 0..m {
                out[j * nr + i] = if act { dt[r as usize * m + j] } else { 0.0 };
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
        for act in self.active.iter().rev() {
            let ins = self.code[act.instr as usize];
            let g = adj[ins.dst as usize];
            if g == 0.0 {
                continue;
            }
            let [a, b, c] = ins.args;
            let d = partials(ins.op, regs[a as usize], regs[b as usize], regs[c as usize], regs[ins.dst as usize], ins.imm);
            for k in 0..3 {
                if act.mask & (1 << k) != 0 {
                    adj[ins.args[k] as usize] += d[k] * g;
                }
            }
        }
        for &(reg, i) in &self.states {
            gx[i as usize] += adj[reg as usize];
        }
        for &(reg, k) in &self.params {
            gp[k as usize] += adj[reg as usize];
        }
    }

    /// For each root, the states its value depends on through a derivative (sorted): the
    /// nonzero pattern of its row of the state Jacobian, as far as the graph can tell.
    pub fn state_pattern(&self, n_states: usize) -> Vec<Vec<usize>> {
        let words = n_states.div_ceil(64).max(1);
        let mut sets = vec![0u64; self.n_regs * words];
        for &(reg, i) in &self.states {
            sets[reg as usize * words + i as usize / 64] |= 1 << (i % 64);
        }
        for act in &self.active {
            let ins = self.code[act.instr as usize];
            for k in 0..3 {
                if act.mask & (1 << k) != 0 {
                    let (src, dst) = (ins.args[k] as usize * words, ins.dst as usize * words);
                    for w in 0..words {
                        sets[dst + w] |= sets[src + w];
                    }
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
                (0..n_states).filter(|&j| set[j / 64] & (1 << (j % 64)) != 0).collect()
            })
            .collect()
    }

    /// Number of instructions (leaves excluded), for the record of a model's size.
    pub fn len(&self) -> usize {
        self.code.len()
    }
}
