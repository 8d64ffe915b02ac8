//! Dense solves with a conditioning check, on faer.

use faer::Mat;
use faer::linalg::solvers::{Solve, SolveLstsq};

use crate::ProfileError;

/// Largest 2-norm condition number of a row-equilibrated system that a constructor accepts.
///
/// At this condition number the computed coefficients may carry a relative error of about
/// `1e13 * 2.2e-16 ≈ 2e-3` in their worst direction while still meeting the conditions to
/// rounding (LU with partial pivoting is backward stable); beyond it the answer is not to be
/// trusted and the constructor refuses.
pub const CONDITION_LIMIT: f64 = 1e13;

/// Solves `a x = b` (square: LU with partial pivoting; tall: least squares by QR) after
/// equilibrating the rows of `a`, or returns [`ProfileError::IllConditioned`] when the scaled
/// matrix is singular or its condition number exceeds [`CONDITION_LIMIT`].
pub(crate) fn solve_checked(mut a: Mat<f64>, mut b: Vec<f64>) -> Result<Vec<f64>, ProfileError> {
    let (rows, cols) = (a.nrows(), a.ncols());
    debug_assert!(rows >= cols && b.len() == rows);
    for (i, bi) in b.iter_mut().enumerate() {
        let scale = (0..cols).map(|j| a[(i, j)].abs()).fold(0.0, f64::max);
        if scale > 0.0 {
            for j in 0..cols {
                a[(i, j)] /= scale;
            }
            *bi /= scale;
        }
    }
    let singular = |condition_number| ProfileError::IllConditioned {
        condition_number,
        limit: CONDITION_LIMIT,
    };
    let sigma = a.singular_values().map_err(|_| singular(f64::INFINITY))?;
    let largest = sigma.first().copied().unwrap_or(0.0);
    let smallest = sigma.last().copied().unwrap_or(0.0);
    let condition_number = if smallest > 0.0 {
        largest / smallest
    } else {
        f64::INFINITY
    };
    // Written so that a NaN condition number is refused too.
    if condition_number.is_nan() || condition_number > CONDITION_LIMIT {
        return Err(singular(condition_number));
    }
    let rhs = Mat::from_fn(rows, 1, |i, _| b[i]);
    let x = if rows == cols {
        a.partial_piv_lu().solve(&rhs)
    } else {
        a.qr().solve_lstsq(&rhs)
    };
    Ok((0..cols).map(|j| x[(j, 0)]).collect())
}
