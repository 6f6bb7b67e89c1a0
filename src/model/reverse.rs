//! Reverse-mode differentiation of the built-in models: a number type, [`Rev`], that records
//! every operation on a tape as the model's equations run over it (they are generic over
//! num-dual's `DualNum`, so they run over this type unchanged), then one backward sweep gives
//! `lambda^T f_x` and `lambda^T f_p` together, for the cost of a few evaluations of f whatever
//! the number of states and parameters (Griewank & Walther, "Evaluating Derivatives", 2nd ed.,
//! chapter 3). The adjoint gradient needs these transposed products at every stage of every
//! step; forward mode would need one evaluation per parameter.
//!
//! The tape is thread-local, a node per operation holding its (at most two) arguments and the
//! partial derivatives with respect to them. Constants (numbers that depend on no input) are
//! not recorded.

use std::cell::{Cell, RefCell, UnsafeCell};
use std::fmt;
use std::iter::{Product, Sum};
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign};

use num_dual::{DualNum, DualStruct, Mappable};
use num_traits::{FromPrimitive, Inv, Num, One, Signed, Zero};

/// The id of a number that depends on no input.
const CONSTANT: u32 = u32::MAX;

/// A value and its place on the tape.
#[derive(Clone, Copy, Debug)]
pub struct Rev {
    value: f64,
    id: u32,
}

#[derive(Clone, Copy)]
struct Node {
    a: u32,
    b: u32,
    da: f64,
    db: f64,
}

thread_local! {
    /// The tape of the current sweep. An `UnsafeCell`, not a `RefCell`: a push runs in every
    /// arithmetic operation of a taped evaluation, and a borrow flag checked there cost a quarter
    /// of the adjoint's time on the nozzle.
    static TAPE: UnsafeCell<Vec<Node>> = const { UnsafeCell::new(Vec::new()) };
    /// The adjoints of the last sweep, kept to reuse their allocation.
    static ADJOINT: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
    /// The inputs and outputs of the last sweep, likewise.
    static NUMBERS: Cell<Vec<Rev>> = const { Cell::new(Vec::new()) };
}

#[inline]
fn push(node: Node) -> u32 {
    TAPE.with(|t| {
        // SAFETY: the only references to the tape are these short-lived ones in `push`, `clear`
        // and `with_tape`, none of which calls out while it holds one, and the tape is
        // thread-local: no two of them exist at once.
        let t = unsafe { &mut *t.get() };
        t.push(node);
        (t.len() - 1) as u32
    })
}

fn clear() {
    // SAFETY: as in `push`.
    TAPE.with(|t| unsafe { &mut *t.get() }.clear());
}

/// Runs `f` on the tape (read only).
fn with_tape<R>(f: impl FnOnce(&[Node]) -> R) -> R {
    TAPE.with(|t| {
        // SAFETY: as in `push`; `f` is the sweep, which records nothing.
        let t = unsafe { &*t.get() };
        f(t)
    })
}

impl Rev {
    pub fn constant(value: f64) -> Rev {
        Rev { value, id: CONSTANT }
    }

    /// A function of one argument with derivative `d` there.
    fn unary(self, value: f64, d: f64) -> Rev {
        if self.id == CONSTANT {
            return Rev::constant(value);
        }
        Rev { value, id: push(Node { a: self.id, b: CONSTANT, da: d, db: 0.0 }) }
    }

    /// A function of two arguments with partial derivatives `da`, `db` there.
    fn binary(self, other: Rev, value: f64, da: f64, db: f64) -> Rev {
        match (self.id, other.id) {
            (CONSTANT, CONSTANT) => Rev::constant(value),
            (a, CONSTANT) => Rev { value, id: push(Node { a, b: CONSTANT, da, db: 0.0 }) },
            (CONSTANT, b) => Rev { value, id: push(Node { a: b, b: CONSTANT, da: db, db: 0.0 }) },
            (a, b) => Rev { value, id: push(Node { a, b, da, db }) },
        }
    }
}

/// One reverse sweep: starts a fresh tape, gives `eval` independent numbers with the values of
/// `x` and of `p`, and with the `weights.len()` numbers it writes, accumulates
/// `d(sum w_j out_j)/dx_i` into `gx[i]` and `d(..)/dp_k` into `gp[k]` (an empty `gx` or `gp`:
/// not wanted). The numbers live in a thread-local buffer reused across calls: for a small model
/// an allocation costs more than its whole right-hand side.
pub fn gradient(x: &[f64], p: &[f64], weights: &[f64], eval: impl FnOnce(&[Rev], &[Rev], &mut [Rev]), gx: &mut [f64], gp: &mut [f64]) {
    clear();
    let (n, np) = (x.len(), p.len());
    // Taken out of its cell, not borrowed, so that a nested sweep would only allocate anew.
    let mut numbers = NUMBERS.take();
    numbers.clear();
    numbers.extend(x.iter().chain(p).map(|&v| Rev { value: v, id: push(Node { a: CONSTANT, b: CONSTANT, da: 0.0, db: 0.0 }) }));
    numbers.resize(n + np + weights.len(), Rev::constant(0.0));
    let (inputs, outputs) = numbers.split_at_mut(n + np);
    let (xr, pr) = inputs.split_at(n);
    eval(xr, pr, outputs);
    ADJOINT.with_borrow_mut(|adjoint| {
        with_tape(|tape| {
            adjoint.clear();
            adjoint.resize(tape.len(), 0.0);
            for (out, &w) in outputs.iter().zip(weights) {
                if out.id != CONSTANT {
                    adjoint[out.id as usize] += w;
                }
            }
            for i in (n + np..tape.len()).rev() {
                let g = adjoint[i];
                if g == 0.0 {
                    continue;
                }
                let node = tape[i];
                if node.a != CONSTANT {
                    adjoint[node.a as usize] += g * node.da;
                }
                if node.b != CONSTANT {
                    adjoint[node.b as usize] += g * node.db;
                }
            }
            for (g, a) in gx.iter_mut().zip(&adjoint[..n]) {
                *g += a;
            }
            for (g, a) in gp.iter_mut().zip(&adjoint[n..n + np]) {
                *g += a;
            }
        })
    });
    NUMBERS.set(numbers);
}

impl Rev {
    pub fn value(self) -> f64 {
        self.value
    }
}

impl From<f64> for Rev {
    fn from(v: f64) -> Rev {
        Rev::constant(v)
    }
}

impl PartialEq for Rev {
    fn eq(&self, o: &Rev) -> bool {
        self.value == o.value
    }
}
impl PartialEq<f64> for Rev {
    fn eq(&self, o: &f64) -> bool {
        self.value == *o
    }
}
impl PartialOrd for Rev {
    fn partial_cmp(&self, o: &Rev) -> Option<std::cmp::Ordering> {
        self.value.partial_cmp(&o.value)
    }
}
impl PartialOrd<f64> for Rev {
    fn partial_cmp(&self, o: &f64) -> Option<std::cmp::Ordering> {
        self.value.partial_cmp(o)
    }
}
impl fmt::Display for Rev {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.value)
    }
}

impl Add for Rev {
    type Output = Rev;
    fn add(self, o: Rev) -> Rev {
        self.binary(o, self.value + o.value, 1.0, 1.0)
    }
}
impl Sub for Rev {
    type Output = Rev;
    fn sub(self, o: Rev) -> Rev {
        self.binary(o, self.value - o.value, 1.0, -1.0)
    }
}
impl Mul for Rev {
    type Output = Rev;
    fn mul(self, o: Rev) -> Rev {
        self.binary(o, self.value * o.value, o.value, self.value)
    }
}
impl Div for Rev {
    type Output = Rev;
    fn div(self, o: Rev) -> Rev {
        let q = self.value / o.value;
        self.binary(o, q, 1.0 / o.value, -q / o.value)
    }
}
impl Rem for Rev {
    type Output = Rev;
    fn rem(self, o: Rev) -> Rev {
        // a - b trunc(a / b): derivative 1 in a, -trunc(a / b) in b (away from the jumps).
        let t = (self.value / o.value).trunc();
        self.binary(o, self.value % o.value, 1.0, -t)
    }
}
impl Neg for Rev {
    type Output = Rev;
    fn neg(self) -> Rev {
        self.unary(-self.value, -1.0)
    }
}

/// The operators with a plain number or a reference on the right, and the assignments, from the
/// ones above.
macro_rules! forward_ops {
    ($($trait:ident $method:ident $assign:ident $assign_method:ident),*) => {$(
        impl $trait<f64> for Rev {
            type Output = Rev;
            fn $method(self, o: f64) -> Rev {
                self.$method(Rev::constant(o))
            }
        }
        impl<'r> $trait<&'r Rev> for Rev {
            type Output = Rev;
            fn $method(self, o: &'r Rev) -> Rev {
                self.$method(*o)
            }
        }
        impl $assign for Rev {
            fn $assign_method(&mut self, o: Rev) {
                *self = (*self).$method(o);
            }
        }
        impl $assign<f64> for Rev {
            fn $assign_method(&mut self, o: f64) {
                *self = (*self).$method(o);
            }
        }
    )*};
}
forward_ops!(Add add AddAssign add_assign, Sub sub SubAssign sub_assign, Mul mul MulAssign mul_assign,
             Div div DivAssign div_assign, Rem rem RemAssign rem_assign);

impl Zero for Rev {
    fn zero() -> Rev {
        Rev::constant(0.0)
    }
    fn is_zero(&self) -> bool {
        self.value == 0.0
    }
}
impl One for Rev {
    fn one() -> Rev {
        Rev::constant(1.0)
    }
}
impl Num for Rev {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;
    fn from_str_radix(s: &str, radix: u32) -> Result<Rev, Self::FromStrRadixErr> {
        f64::from_str_radix(s, radix).map(Rev::constant)
    }
}
impl Signed for Rev {
    fn abs(&self) -> Rev {
        // abs'(x) = sign(x), 0 at 0 as num-dual takes it.
        self.unary(self.value.abs(), if self.value == 0.0 { 0.0 } else { self.value.signum() })
    }
    fn abs_sub(&self, o: &Rev) -> Rev {
        if self.value <= o.value { Rev::constant(0.0) } else { *self - *o }
    }
    fn signum(&self) -> Rev {
        Rev::constant(if self.value == 0.0 { 0.0 } else { self.value.signum() })
    }
    fn is_positive(&self) -> bool {
        self.value > 0.0
    }
    fn is_negative(&self) -> bool {
        self.value < 0.0
    }
}
impl Inv for Rev {
    type Output = Rev;
    fn inv(self) -> Rev {
        self.recip()
    }
}
impl Sum for Rev {
    fn sum<I: Iterator<Item = Rev>>(iter: I) -> Rev {
        iter.fold(Rev::constant(0.0), |a, b| a + b)
    }
}
impl Product for Rev {
    fn product<I: Iterator<Item = Rev>>(iter: I) -> Rev {
        iter.fold(Rev::constant(1.0), |a, b| a * b)
    }
}
impl FromPrimitive for Rev {
    fn from_i64(n: i64) -> Option<Rev> {
        Some(Rev::constant(n as f64))
    }
    fn from_u64(n: u64) -> Option<Rev> {
        Some(Rev::constant(n as f64))
    }
    fn from_f64(n: f64) -> Option<Rev> {
        Some(Rev::constant(n))
    }
}
impl DualStruct<Rev, f64> for Rev {
    type Real = f64;
    type Inner = f64;
    fn re(&self) -> f64 {
        self.value
    }
    fn from_inner(inner: &f64) -> Rev {
        Rev::constant(*inner)
    }
}
impl Mappable<Rev> for Rev {
    type Output<O> = O;
    fn map_dual<M: FnOnce(Rev) -> O, O>(self, f: M) -> O {
        f(self)
    }
}

impl DualNum<f64> for Rev {
    const NDERIV: usize = 1;

    fn recip(&self) -> Rev {
        let r = 1.0 / self.value;
        self.unary(r, -r * r)
    }
    fn powi(&self, n: i32) -> Rev {
        match n {
            0 => Rev::constant(1.0),
            1 => *self,
            _ => self.unary(self.value.powi(n), n as f64 * self.value.powi(n - 1)),
        }
    }
    fn powf(&self, n: f64) -> Rev {
        if n == 0.0 {
            return Rev::constant(1.0);
        }
        self.unary(self.value.powf(n), n * self.value.powf(n - 1.0))
    }
    fn sqrt(&self) -> Rev {
        let s = self.value.sqrt();
        self.unary(s, 0.5 / s)
    }
    fn cbrt(&self) -> Rev {
        let c = self.value.cbrt();
        self.unary(c, 1.0 / (3.0 * c * c))
    }
    fn exp(&self) -> Rev {
        let e = self.value.exp();
        self.unary(e, e)
    }
    fn exp2(&self) -> Rev {
        let e = self.value.exp2();
        self.unary(e, e * std::f64::consts::LN_2)
    }
    fn exp_m1(&self) -> Rev {
        self.unary(self.value.exp_m1(), self.value.exp())
    }
    fn ln(&self) -> Rev {
        self.unary(self.value.ln(), 1.0 / self.value)
    }
    fn log(&self, base: f64) -> Rev {
        self.unary(self.value.log(base), 1.0 / (self.value * base.ln()))
    }
    fn log2(&self) -> Rev {
        self.unary(self.value.log2(), 1.0 / (self.value * std::f64::consts::LN_2))
    }
    fn log10(&self) -> Rev {
        self.unary(self.value.log10(), 1.0 / (self.value * std::f64::consts::LN_10))
    }
    fn ln_1p(&self) -> Rev {
        self.unary(self.value.ln_1p(), 1.0 / (1.0 + self.value))
    }
    fn sin(&self) -> Rev {
        self.unary(self.value.sin(), self.value.cos())
    }
    fn cos(&self) -> Rev {
        self.unary(self.value.cos(), -self.value.sin())
    }
    fn tan(&self) -> Rev {
        let t = self.value.tan();
        self.unary(t, 1.0 + t * t)
    }
    fn sin_cos(&self) -> (Rev, Rev) {
        (self.sin(), self.cos())
    }
    fn asin(&self) -> Rev {
        self.unary(self.value.asin(), 1.0 / (1.0 - self.value * self.value).sqrt())
    }
    fn acos(&self) -> Rev {
        self.unary(self.value.acos(), -1.0 / (1.0 - self.value * self.value).sqrt())
    }
    fn atan(&self) -> Rev {
        self.unary(self.value.atan(), 1.0 / (1.0 + self.value * self.value))
    }
    fn atan2(&self, other: Rev) -> Rev {
        let (y, x) = (self.value, other.value);
        let d = x * x + y * y;
        self.binary(other, y.atan2(x), x / d, -y / d)
    }
    fn sinh(&self) -> Rev {
        self.unary(self.value.sinh(), self.value.cosh())
    }
    fn cosh(&self) -> Rev {
        self.unary(self.value.cosh(), self.value.sinh())
    }
    fn tanh(&self) -> Rev {
        let t = self.value.tanh();
        self.unary(t, 1.0 - t * t)
    }
    fn asinh(&self) -> Rev {
        self.unary(self.value.asinh(), 1.0 / (self.value * self.value + 1.0).sqrt())
    }
    fn acosh(&self) -> Rev {
        self.unary(self.value.acosh(), 1.0 / (self.value * self.value - 1.0).sqrt())
    }
    fn atanh(&self) -> Rev {
        self.unary(self.value.atanh(), 1.0 / (1.0 - self.value * self.value))
    }
    fn sph_j0(&self) -> Rev {
        // sin(x) / x, 1 at 0.
        if self.value.abs() < f64::EPSILON { Rev::constant(1.0) - *self * *self / 6.0 } else { self.sin() / *self }
    }
    fn sph_j1(&self) -> Rev {
        if self.value.abs() < f64::EPSILON {
            *self / 3.0
        } else {
            let (s, c) = self.sin_cos();
            (s - *self * c) / (*self * *self)
        }
    }
    fn sph_j2(&self) -> Rev {
        if self.value.abs() < f64::EPSILON {
            *self * *self / 15.0
        } else {
            let (s, c) = self.sin_cos();
            let x2 = *self * *self;
            ((Rev::constant(3.0) - x2) * s - *self * c * 3.0) / (x2 * *self)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// d/dx, d/dy of a function of two variables over Rev against the derivative by hand.
    fn grad2(x: f64, y: f64, f: impl Fn(Rev, Rev) -> Rev) -> [f64; 2] {
        let mut g = [0.0; 2];
        gradient(&[x, y], &[], &[1.0], |v, _, out| out[0] = f(v[0], v[1]), &mut g, &mut []);
        g
    }

    #[test]
    fn elementary_rules_match_their_derivatives() {
        let (x, y) = (0.7, -1.3);
        let g = grad2(x, y, |a, b| a * b + a / b - b.powi(3));
        assert!((g[0] - (y + 1.0 / y)).abs() < 1e-15);
        assert!((g[1] - (x - x / (y * y) - 3.0 * y * y)).abs() < 1e-14);
        let g = grad2(x, y, |a, b| a.sin() * b.exp() + a.sqrt().ln() + b.atan2(a));
        let d = x * x + y * y;
        assert!((g[0] - (x.cos() * y.exp() + 0.5 / x - y / d)).abs() < 1e-14);
        assert!((g[1] - (x.sin() * y.exp() + x / d)).abs() < 1e-14);
        let g = grad2(x, y, |a, b| b.abs() * a.recip() + (a * 2.0 - 1.0).tanh());
        let t = (2.0 * x - 1.0f64).tanh();
        assert!((g[0] - (-y.abs() / (x * x) + 2.0 * (1.0 - t * t))).abs() < 1e-14);
        assert!((g[1] - (y.signum() / x)).abs() < 1e-15);
    }

    /// A variable used several times gets the sum of its uses; constants are not taped and a
    /// weighted sum of outputs gives the weighted gradients.
    #[test]
    fn repeated_uses_and_weighted_outputs_accumulate() {
        let (mut gx, mut gp) = ([0.0; 1], [0.0; 1]);
        let eval = |x: &[Rev], p: &[Rev], out: &mut [Rev]| {
            out[0] = x[0] * x[0] * p[0];
            out[1] = p[0] + 5.0;
        };
        gradient(&[2.0], &[3.0], &[2.0, -1.0], eval, &mut gx, &mut gp);
        // 2 * (2 x y, x^2) - (0, 1) at (x, y) = (2, 3).
        assert_eq!((gx, gp), ([24.0], [7.0]));
        // Either part may be left out.
        let mut only_p = [0.0; 1];
        gradient(&[2.0], &[3.0], &[2.0, -1.0], eval, &mut [], &mut only_p);
        assert_eq!(only_p, [7.0]);
    }
}
