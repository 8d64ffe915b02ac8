//! The Thomas sweep: a tridiagonal system solved by forward elimination and back
//! substitution, without pivoting (the systems of the crate that use it are strictly
//! diagonally dominant, so every pivot stays at least the row's surplus of dominance).

/// One tridiagonal system: row i reads `sub[i]·x[i−1] + diag[i]·x[i] + sup[i]·x[i+1] = rhs[i]`
/// (`sub[0]` and `sup[n−1]` are not used). All four have the same length n ≥ 1.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Tridiagonal {
    /// The sub-diagonal, `sub[i]` the coefficient of x[i−1] in row i.
    pub(crate) sub: Vec<f64>,
    /// The diagonal.
    pub(crate) diag: Vec<f64>,
    /// The super-diagonal, `sup[i]` the coefficient of x[i+1] in row i.
    pub(crate) sup: Vec<f64>,
    /// The right-hand side.
    pub(crate) rhs: Vec<f64>,
}

impl Tridiagonal {
    /// n rows of zeros.
    pub(crate) fn zeros(n: usize) -> Self {
        Self {
            sub: vec![0.0; n],
            diag: vec![0.0; n],
            sup: vec![0.0; n],
            rhs: vec![0.0; n],
        }
    }

    /// The solution x, by the Thomas sweep (O(n), one allocation reused: the system's own
    /// storage). For a strictly diagonally dominant matrix no pivot vanishes and the sweep is
    /// backward stable.
    pub(crate) fn solve(self) -> Vec<f64> {
        let Self {
            sub,
            mut diag,
            sup,
            mut rhs,
        } = self;
        let n = diag.len();
        for i in 1..n {
            let w = sub[i] / diag[i - 1];
            diag[i] -= w * sup[i - 1];
            rhs[i] -= w * rhs[i - 1];
        }
        for i in (0..n).rev() {
            let next = if i + 1 < n { sup[i] * rhs[i + 1] } else { 0.0 };
            rhs[i] = (rhs[i] - next) / diag[i];
        }
        rhs
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_with_a_known_answer() {
        // x = (1, −2, 3, 0.5): the right-hand side by hand from the rows.
        let system = Tridiagonal {
            sub: vec![0.0, 1.0, 2.0, 0.5],
            diag: vec![4.0, 5.0, 6.0, 3.0],
            sup: vec![1.0, 2.0, 1.0, 0.0],
            rhs: vec![
                4.0 * 1.0 + 1.0 * -2.0,
                1.0 * 1.0 + 5.0 * -2.0 + 2.0 * 3.0,
                2.0 * -2.0 + 6.0 * 3.0 + 1.0 * 0.5,
                0.5 * 3.0 + 3.0 * 0.5,
            ],
        };
        let x = system.solve();
        for (a, b) in x.iter().zip([1.0, -2.0, 3.0, 0.5]) {
            assert!((a - b).abs() < 1e-15, "{a} vs {b}");
        }
    }

    #[test]
    fn one_row_is_a_division() {
        let mut system = Tridiagonal::zeros(1);
        system.diag[0] = 4.0;
        system.rhs[0] = 2.0;
        assert_eq!(system.solve(), [0.5]);
    }
}
