//! Test support: the Runge-Kutta order conditions by rooted trees (Butcher; Hairer, Norsett &
//! Wanner, "Solving ODEs I", section II.2). A method (A, b) has order p iff
//! `b^T Phi(t) = 1 / gamma(t)` for every rooted tree t with at most p vertices, where the
//! elementary weight vector is `Phi(t)_i = prod over the subtrees u of the root (A Phi(u))_i`
//! and `gamma(t) = |t| * prod gamma(u)`.

use std::collections::BTreeSet;

/// A rooted tree as the sorted list of the subtrees of its root (the canonical form).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct Tree(Vec<Tree>);

impl Tree {
    pub fn order(&self) -> usize {
        1 + self.0.iter().map(Tree::order).sum::<usize>()
    }

    pub fn gamma(&self) -> f64 {
        self.order() as f64 * self.0.iter().map(Tree::gamma).product::<f64>()
    }

    /// The elementary weight vector Phi(t) of the stages.
    pub fn weights(&self, a: &[Vec<f64>]) -> Vec<f64> {
        let s = a.len();
        let mut v = vec![1.0; s];
        for child in &self.0 {
            let g = child.weights(a);
            for i in 0..s {
                v[i] *= (0..s).map(|j| a[i][j] * g[j]).sum::<f64>();
            }
        }
        v
    }

    /// Every tree obtained by attaching one new leaf to some vertex, in canonical form.
    fn grown(&self) -> Vec<Tree> {
        let mut out = Vec::new();
        let mut with_leaf = self.0.clone();
        with_leaf.push(Tree(Vec::new()));
        with_leaf.sort();
        out.push(Tree(with_leaf));
        for (k, child) in self.0.iter().enumerate() {
            for g in child.grown() {
                let mut children = self.0.clone();
                children[k] = g;
                children.sort();
                out.push(Tree(children));
            }
        }
        out
    }
}

/// All rooted trees with 1..=max_order vertices, grouped by order.
pub fn trees_up_to(max_order: usize) -> Vec<Vec<Tree>> {
    let mut by_order = vec![vec![Tree(Vec::new())]];
    while by_order.len() < max_order {
        let next: BTreeSet<Tree> = by_order.last().into_iter().flatten().flat_map(Tree::grown).collect();
        by_order.push(next.into_iter().collect());
    }
    by_order
}

/// Largest |b^T Phi(t) - 1/gamma(t)| over the trees of order <= p.
pub fn check_order_conditions(a: &[Vec<f64>], b: &[f64], p: usize) -> f64 {
    trees_up_to(p)
        .iter()
        .flatten()
        .map(|t| {
            let phi = t.weights(a);
            (b.iter().zip(&phi).map(|(x, y)| x * y).sum::<f64>() - 1.0 / t.gamma()).abs()
        })
        .fold(0.0, f64::max)
}

/// For continuous weights `b(theta) = sum_k theta^k w[k-1]`, the conditions of order p at
/// every theta read `w[k-1]^T Phi(t) = [k == |t|] / gamma(t)` for every tree with |t| <= p and
/// every power k. Returns the largest residual.
pub fn check_continuous_weights<W: AsRef<[f64]>>(a: &[Vec<f64>], w: &[W], p: usize) -> f64 {
    let mut worst: f64 = 0.0;
    for t in trees_up_to(p).iter().flatten() {
        let phi = t.weights(a);
        for (k, wk) in w.iter().enumerate() {
            let target = if k + 1 == t.order() { 1.0 / t.gamma() } else { 0.0 };
            let got: f64 = wk.as_ref().iter().zip(&phi).map(|(x, y)| x * y).sum();
            worst = worst.max((got - target).abs());
        }
    }
    worst
}

#[test]
fn there_are_1_1_2_4_9_trees_of_orders_1_to_5() {
    let counts: Vec<usize> = trees_up_to(5).iter().map(Vec::len).collect();
    assert_eq!(counts, vec![1, 1, 2, 4, 9]);
}

/// The classical RK4 satisfies the conditions of order 4 and not of order 5: the checker can
/// tell the two apart.
#[test]
fn classical_runge_kutta_has_order_four() {
    let a = vec![
        vec![0.0, 0.0, 0.0, 0.0],
        vec![0.5, 0.0, 0.0, 0.0],
        vec![0.0, 0.5, 0.0, 0.0],
        vec![0.0, 0.0, 1.0, 0.0],
    ];
    let b = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];
    assert!(check_order_conditions(&a, &b, 4) < 1e-15);
    assert!(check_order_conditions(&a, &b, 5) > 1e-3);
}
