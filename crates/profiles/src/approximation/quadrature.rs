//! Composite Gauss–Legendre quadrature, for the Fourier coefficients of a function.

use std::f64::consts::PI;

/// Points per panel. An 8-point rule integrates polynomials up to degree 15 exactly.
const POINTS: usize = 8;

/// Nodes and weights of the `POINTS`-point Gauss–Legendre rule on [−1, 1], by Newton's method
/// on the Legendre polynomial (three-term recurrence), to machine precision.
fn gauss_legendre() -> [(f64, f64); POINTS] {
    let n = POINTS as f64;
    let mut rule = [(0.0, 0.0); POINTS];
    for (i, slot) in rule.iter_mut().enumerate() {
        // Tricomi's initial guess for the i-th root.
        let mut x = (PI * (i as f64 + 0.75) / (n + 0.5)).cos();
        let mut derivative = 1.0;
        for _ in 0..100 {
            let (mut p, mut p_prev) = (1.0, 0.0);
            for k in 1..=POINTS {
                let k = k as f64;
                (p, p_prev) = (((2.0 * k - 1.0) * x * p - (k - 1.0) * p_prev) / k, p);
            }
            derivative = n * (x * p - p_prev) / (x * x - 1.0);
            let step = p / derivative;
            x -= step;
            if step.abs() <= 1e-16 {
                break;
            }
        }
        *slot = (x, 2.0 / ((1.0 - x * x) * derivative * derivative));
    }
    rule
}

/// The nodes and weights of the composite rule on [a, b] with `panels` equal panels.
pub(crate) fn composite(a: f64, b: f64, panels: usize) -> Vec<(f64, f64)> {
    let rule = gauss_legendre();
    let width = (b - a) / panels as f64;
    (0..panels)
        .flat_map(|p| {
            let centre = a + (p as f64 + 0.5) * width;
            rule.iter()
                .map(move |&(x, w)| (centre + 0.5 * width * x, 0.5 * width * w))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rule_is_exact_for_degree_15() {
        // ∫_{-1}^{1} x^k dx = 2/(k+1) for even k, 0 for odd k.
        let rule = gauss_legendre();
        for k in 0..16 {
            let sum: f64 = rule.iter().map(|&(x, w)| w * x.powi(k)).sum();
            let exact = if k % 2 == 0 {
                2.0 / (k as f64 + 1.0)
            } else {
                0.0
            };
            assert!((sum - exact).abs() < 1e-14, "degree {k}: {sum} vs {exact}");
        }
    }

    #[test]
    fn composite_integrates_a_sine() {
        // ∫_0^π sin x dx = 2.
        let sum: f64 = composite(0.0, PI, 4)
            .iter()
            .map(|&(x, w)| w * x.sin())
            .sum();
        assert!((sum - 2.0).abs() < 1e-14);
    }
}
