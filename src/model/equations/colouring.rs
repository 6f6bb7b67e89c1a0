//! Curtis-Powell-Reid colouring of a Jacobian's columns (Curtis, Powell & Reid, "On the
//! estimation of sparse Jacobian matrices", J. Inst. Maths Applics 13, 1974): columns that share
//! no row are seeded together in one forward sweep, and every row of the result still holds the
//! derivative of one column of that colour alone, so the entries come out exact and unmixed. A
//! Jacobian then costs one sweep per colour instead of one per column.
//!
//! The colouring is the greedy one of the column intersection graph (columns adjacent when they
//! share a row) in largest-first order, degree the number of other columns a column meets
//! (Coleman & Moré, "Estimation of sparse Jacobian matrices and graph coloring problems", SIAM J.
//! Numer. Anal. 20, 1983, their LFO ordering): a column that meets many is placed while many
//! colours are still free. Every greedy order gives a valid colouring; the order only decides
//! how few colours it takes.

/// A colouring of the columns of a sparsity pattern, with each column's rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Colouring {
    colour: Vec<usize>,
    colours: usize,
    /// Per column, the rows where it may be nonzero, ascending.
    rows: Vec<Vec<usize>>,
}

impl Colouring {
    /// The greedy largest-first colouring of `n_columns` columns whose nonzeros in row i are
    /// `pattern[i]` (column indices below `n_columns`). A column with no nonzero gets colour 0
    /// and counts for nothing: seeding it changes no row.
    pub fn greedy(pattern: &[Vec<usize>], n_columns: usize) -> Colouring {
        let mut rows = vec![Vec::new(); n_columns];
        for (i, row) in pattern.iter().enumerate() {
            for &j in row {
                rows[j].push(i);
            }
        }
        for r in &mut rows {
            r.dedup();
        }
        // Degree: the other columns met in any of the column's rows, each once.
        let mut seen = vec![usize::MAX; n_columns];
        let degree: Vec<usize> = (0..n_columns)
            .map(|j| {
                let mut d = 0;
                for &i in &rows[j] {
                    for &other in &pattern[i] {
                        if other != j && seen[other] != j {
                            seen[other] = j;
                            d += 1;
                        }
                    }
                }
                d
            })
            .collect();
        let mut order: Vec<usize> = (0..n_columns).filter(|&j| !rows[j].is_empty()).collect();
        order.sort_by(|&a, &b| degree[b].cmp(&degree[a]).then(a.cmp(&b)));
        let mut colour = vec![0; n_columns];
        let mut coloured = vec![false; n_columns];
        // forbidden[c] == j: colour c is taken by a neighbour of column j.
        let mut forbidden: Vec<usize> = Vec::new();
        let mut colours = 0;
        for &j in &order {
            for &i in &rows[j] {
                for &other in &pattern[i] {
                    if coloured[other] {
                        forbidden[colour[other]] = j;
                    }
                }
            }
            let c = (0..colours).find(|&c| forbidden[c] != j).unwrap_or(colours);
            if c == colours {
                colours += 1;
                forbidden.push(usize::MAX);
            }
            colour[j] = c;
            coloured[j] = true;
        }
        Colouring { colour, colours, rows }
    }

    /// The number of colours: the forward sweeps a Jacobian of this pattern costs.
    pub fn colours(&self) -> usize {
        self.colours
    }

    /// The colour (the sweep) of column j.
    #[inline]
    pub fn colour(&self, j: usize) -> usize {
        self.colour[j]
    }

    /// The rows where column j may be nonzero, ascending.
    #[inline]
    pub fn rows(&self, j: usize) -> &[usize] {
        &self.rows[j]
    }

    /// The number of columns.
    pub fn len(&self) -> usize {
        self.colour.len()
    }

    pub fn is_empty(&self) -> bool {
        self.colour.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::sequence;

    /// Whether no two columns of one colour share a row, every colour is below `colours`, and
    /// every column's rows are those of the pattern.
    fn is_valid(c: &Colouring, pattern: &[Vec<usize>]) -> bool {
        for row in pattern {
            let mut used = vec![false; c.colours()];
            for &j in row {
                if c.colour(j) >= c.colours() || std::mem::replace(&mut used[c.colour(j)], true) {
                    return false;
                }
            }
        }
        (0..c.len()).all(|j| c.rows(j).iter().all(|&i| pattern[i].contains(&j)))
            && pattern.iter().enumerate().all(|(i, row)| row.iter().all(|&j| c.rows(j).contains(&i)))
    }

    /// Random patterns from empty to full, square and wide (a Jacobian beside its parameter
    /// columns): the colouring is valid, needs no more colours than columns, and no fewer than
    /// the densest row (a lower bound of every valid colouring).
    #[test]
    fn greedy_colourings_of_random_patterns_are_valid() {
        let mut next = sequence(5);
        for case in 0..400 {
            let rows = 1 + case % 17;
            let columns = 1 + (case * 7) % 23;
            let density = (case % 10) as f64 / 9.0;
            let pattern: Vec<Vec<usize>> =
                (0..rows).map(|_| (0..columns).filter(|_| 0.5 * (next() + 1.0) < density).collect()).collect();
            let c = Colouring::greedy(&pattern, columns);
            assert!(is_valid(&c, &pattern), "case {case}: {pattern:?} -> {c:?}");
            let widest = pattern.iter().map(Vec::len).max().unwrap_or(0);
            assert!(c.colours() >= widest && c.colours() <= columns, "case {case}: {} colours", c.colours());
            if density == 1.0 {
                assert_eq!(c.colours(), columns);
            }
            if density == 0.0 {
                assert_eq!(c.colours(), 0);
            }
        }
    }

    /// Patterns whose smallest colouring is known: a tridiagonal matrix takes 3 colours whatever
    /// its size, a diagonal 1, an arrowhead (full first row and column) its order, and the
    /// reaction-network shape of a chain A -> B -> C .. with one rate constant per reaction
    /// (parameter k reaches rows k and k + 1) 2.
    #[test]
    fn known_patterns_take_their_fewest_colours() {
        let n: usize = 12;
        let tridiagonal: Vec<Vec<usize>> = (0..n).map(|i| (i.saturating_sub(1)..(i + 2).min(n)).collect()).collect();
        assert_eq!(Colouring::greedy(&tridiagonal, n).colours(), 3);
        let diagonal: Vec<Vec<usize>> = (0..n).map(|i| vec![i]).collect();
        assert_eq!(Colouring::greedy(&diagonal, n).colours(), 1);
        let arrow: Vec<Vec<usize>> = (0..n).map(|i| if i == 0 { (0..n).collect() } else { vec![0, i] }).collect();
        assert_eq!(Colouring::greedy(&arrow, n).colours(), n);
        let chain: Vec<Vec<usize>> = (0..n).map(|i| (i.saturating_sub(1)..i.min(n - 2) + 1).collect()).collect();
        let c = Colouring::greedy(&chain, n - 1);
        assert_eq!(c.colours(), 2);
        assert!(is_valid(&c, &chain));
    }
}
