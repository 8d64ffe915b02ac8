//! The chord deviation of a spline, which the thesis calls its tracking error (section 3.5):
//! TEᵢ = ∫ₜᵢ^ₜᵢ₊₁ (Q(t) − Lᵢ(t))² dt, Lᵢ the chord from (tᵢ, yᵢ) to (tᵢ₊₁, yᵢ₊₁), integrated
//! exactly (the integrand is a polynomial). Nothing to do with a motor's tracking: the
//! tracking crate's errors are about that.

use crate::piecewise::PiecewisePolynomial;

/// How far a spline strays from the chords between its knots: ∫ (Q − L)² dt per knot interval
/// and in total (units: position² · time, e.g. rad² s). The thesis's "tracking error" TEᵢ
/// (section 3.5), the measure the quartics' pseudo knots minimize.
#[derive(Debug, Clone, PartialEq)]
pub struct ChordDeviation {
    /// TEᵢ for each knot interval [tᵢ, tᵢ₊₁] of the user's knots (pseudo knots are inside
    /// intervals and do not start one).
    pub per_interval: Vec<f64>,
    /// Σ TEᵢ.
    pub total: f64,
}

/// 1 / (m + 1) for the powers m = j + k of a product of two pieces of up to 8 coefficients.
const RECIPROCALS: [f64; 15] = {
    let mut table = [0.0; 15];
    let mut m = 0;
    while m < 15 {
        table[m] = 1.0 / (m + 1) as f64;
        m += 1;
    }
    table
};

/// ∫₀ʰ (p(s) − (y + m s))² ds for a polynomial piece p in ascending coefficients, exactly:
/// with r = p − line and r̃ⱼ = rⱼ hʲ, the integral is h Σⱼₖ r̃ⱼ r̃ₖ / (j + k + 1).
pub(crate) fn squared_deviation<const K: usize>(p: &[f64; K], h: f64, y: f64, m: f64) -> f64 {
    const { assert!(K >= 1 && K <= 8, "pieces of 1 to 8 coefficients") };
    let mut r = *p;
    r[0] -= y;
    if K > 1 {
        r[1] -= m;
    }
    let mut power = 1.0;
    for rj in &mut r {
        *rj *= power;
        power *= h;
    }
    // Diagonal terms once, off-diagonal twice; fixed bounds, so the loops unroll.
    let mut sum = 0.0;
    for j in 0..K {
        let mut row = 0.5 * r[j] * RECIPROCALS[2 * j];
        for k in j + 1..K {
            row += r[k] * RECIPROCALS[j + k];
        }
        sum += r[j] * row;
    }
    2.0 * h * sum
}

/// The chord deviation of `spline` against the chords through (`times`, `values`), whose
/// times are a subset of the spline's breakpoints containing its first and last.
pub(crate) fn chord_deviation<const K: usize>(
    spline: &PiecewisePolynomial<K>,
    times: &[f64],
    values: &[f64],
) -> ChordDeviation {
    let breaks = spline.times();
    let mut per_interval = vec![0.0; times.len().saturating_sub(1)];
    let mut interval = 0;
    // Each piece adds to its interval's sum: no chain of dependent additions across pieces.
    for (i, piece) in spline.coefficients().iter().enumerate() {
        let start = breaks[i];
        while interval + 2 < times.len() && start >= times[interval + 1] {
            interval += 1;
        }
        let (t0, t1) = (times[interval], times[interval + 1]);
        let (y0, y1) = (values[interval], values[interval + 1]);
        let slope = (y1 - y0) / (t1 - t0);
        per_interval[interval] += squared_deviation(
            piece,
            breaks[i + 1] - start,
            y0 + slope * (start - t0),
            slope,
        );
    }
    let total = per_interval.iter().sum();
    ChordDeviation {
        per_interval,
        total,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_a_hand_integral() {
        // p = s², line 0: ∫₀² s⁴ ds = 32/5.
        assert!((squared_deviation(&[0.0, 0.0, 1.0], 2.0, 0.0, 0.0) - 6.4).abs() < 1e-14);
        // p = 1 + 3s against 1 + s: ∫₀¹ (2s)² = 4/3.
        assert!((squared_deviation(&[1.0, 3.0], 1.0, 1.0, 1.0) - 4.0 / 3.0).abs() < 1e-15);
        // p = s⁴ − s against −s over [0, 1]: ∫ s⁸ = 1/9.
        let p = [0.0, -1.0, 0.0, 0.0, 1.0];
        assert!((squared_deviation(&p, 1.0, 0.0, -1.0) - 1.0 / 9.0).abs() < 1e-15);
    }
}
