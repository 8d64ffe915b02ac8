//! A symmetric positive definite block-tridiagonal system with 2 × 2 blocks, solved by block
//! Cholesky (the block Thomas sweep): A = R Rᵀ with R lower block bidiagonal, diagonal blocks
//! Cᵢ lower triangular and Bᵢ below them,
//!
//! Bᵢ = Aᵢ,ᵢ₋₁ Cᵢ₋₁⁻ᵀ,  Cᵢ Cᵢᵀ = Aᵢᵢ − Bᵢ Bᵢᵀ,
//!
//! then R w = b forward and Rᵀ x = w backward. O(n), in place in the rows, no pivoting (for a
//! positive definite matrix Cholesky is backward stable without it) and no symbolic work.

/// Block row i of the system: Aᵢ,ᵢ₋₁ xᵢ₋₁ + Aᵢᵢ xᵢ + Aᵢ₊₁,ᵢᵀ xᵢ₊₁ = bᵢ (the block right of
/// the diagonal is the transpose of the next row's `lower`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct BlockRow {
    /// The diagonal block Aᵢᵢ, symmetric: only `[0][0]`, `[1][0]` and `[1][1]` are read.
    /// After [`solve`] it holds Cᵢ.
    pub(crate) diag: [[f64; 2]; 2],
    /// The block Aᵢ,ᵢ₋₁ left of the diagonal (unread in row 0). After [`solve`], Bᵢ.
    pub(crate) lower: [[f64; 2]; 2],
    /// The right-hand side bᵢ. After [`solve`], the solution xᵢ.
    pub(crate) rhs: [f64; 2],
}

/// A pivot that is not positive (or not finite): the matrix is not positive definite to
/// working precision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct NotPositiveDefinite {
    /// The block row whose pivot block failed.
    pub(crate) block: usize,
    /// The failed pivot: the (0, 0) entry of the reduced block, or its Schur complement.
    pub(crate) pivot: f64,
}

/// Solves the system in place: on success each row's `rhs` holds its xᵢ.
///
/// # Errors
/// [`NotPositiveDefinite`] for the first reduced diagonal block Aᵢᵢ − BᵢBᵢᵀ whose Cholesky
/// factorization meets a pivot that is not positive and finite (NaN included).
pub(crate) fn solve(rows: &mut [BlockRow]) -> Result<(), NotPositiveDefinite> {
    for i in 0..rows.len() {
        let [[mut s00, _], [mut s10, mut s11]] = rows[i].diag;
        let [mut r0, mut r1] = rows[i].rhs;
        if i > 0 {
            let [[l00, _], [l10, l11]] = rows[i - 1].diag;
            let w = rows[i - 1].rhs;
            // B = A C⁻ᵀ row by row: C bᵀ = aᵀ by forward substitution.
            let b = rows[i].lower.map(|[a0, a1]| {
                let b0 = a0 / l00;
                [b0, (a1 - l10 * b0) / l11]
            });
            s00 -= b[0][0] * b[0][0] + b[0][1] * b[0][1];
            s10 -= b[1][0] * b[0][0] + b[1][1] * b[0][1];
            s11 -= b[1][0] * b[1][0] + b[1][1] * b[1][1];
            r0 -= b[0][0] * w[0] + b[0][1] * w[1];
            r1 -= b[1][0] * w[0] + b[1][1] * w[1];
            rows[i].lower = b;
        }
        let positive = |pivot: f64| {
            if pivot > 0.0 && pivot.is_finite() {
                Ok(pivot.sqrt())
            } else {
                Err(NotPositiveDefinite { block: i, pivot })
            }
        };
        let l00 = positive(s00)?;
        let l10 = s10 / l00;
        let l11 = positive(s11 - l10 * l10)?;
        let w0 = r0 / l00;
        rows[i].diag = [[l00, 0.0], [l10, l11]];
        rows[i].rhs = [w0, (r1 - l10 * w0) / l11];
    }
    for i in (0..rows.len()).rev() {
        let [mut y0, mut y1] = rows[i].rhs;
        if let Some(next) = rows.get(i + 1) {
            let ([[b00, b01], [b10, b11]], [x0, x1]) = (next.lower, next.rhs);
            y0 -= b00 * x0 + b10 * x1;
            y1 -= b01 * x0 + b11 * x1;
        }
        let [[l00, _], [l10, l11]] = rows[i].diag;
        let x1 = y1 / l11;
        rows[i].rhs = [(y0 - l10 * x1) / l00, x1];
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x = ((1, −2), (0.5, 3), (−1, 0.25)) through a matrix made positive definite by
    /// diagonal dominance; b by hand from the rows.
    #[test]
    fn solves_a_system_with_a_known_answer() {
        let x = [[1.0, -2.0], [0.5, 3.0], [-1.0, 0.25]];
        let diag = [
            [[6.0, 1.0], [1.0, 5.0]],
            [[7.0, -1.0], [-1.0, 6.0]],
            [[5.0, 0.5], [0.5, 4.0]],
        ];
        let lower = [
            [[0.0; 2]; 2],
            [[1.0, 0.5], [-1.0, 2.0]],
            [[0.5, -1.0], [1.0, 0.25]],
        ];
        let mut rows: Vec<BlockRow> = (0..3)
            .map(|i| BlockRow {
                diag: diag[i],
                lower: lower[i],
                rhs: [0.0; 2],
            })
            .collect();
        // b_i = L_i x_{i−1} + D_i x_i + L_{i+1}ᵀ x_{i+1}
        for i in 0..3 {
            for r in 0..2 {
                let mut b = diag[i][r][0] * x[i][0] + diag[i][r][1] * x[i][1];
                if i > 0 {
                    b += lower[i][r][0] * x[i - 1][0] + lower[i][r][1] * x[i - 1][1];
                }
                if i < 2 {
                    b += lower[i + 1][0][r] * x[i + 1][0] + lower[i + 1][1][r] * x[i + 1][1];
                }
                rows[i].rhs[r] = b;
            }
        }
        solve(&mut rows).expect("positive definite");
        for (row, expected) in rows.iter().zip(x) {
            for (a, b) in row.rhs.iter().zip(expected) {
                assert!((a - b).abs() < 1e-14, "{a} vs {b}");
            }
        }
    }

    #[test]
    fn an_indefinite_or_non_finite_pivot_is_refused() {
        // [[1, 2], [2, 1]] has eigenvalues 3 and −1: the second pivot 1 − 4 < 0.
        let mut rows = [BlockRow {
            diag: [[1.0, 2.0], [2.0, 1.0]],
            ..BlockRow::default()
        }];
        assert_eq!(
            solve(&mut rows),
            Err(NotPositiveDefinite {
                block: 0,
                pivot: -3.0
            })
        );
        let mut rows = [BlockRow::default(); 2];
        rows[0].diag = [[1.0, 0.0], [0.0, 1.0]];
        rows[1].diag = [[f64::NAN, 0.0], [0.0, 1.0]];
        let err = solve(&mut rows).expect_err("NaN pivot");
        assert_eq!(err.block, 1);
        assert!(err.pivot.is_nan());
    }
}
