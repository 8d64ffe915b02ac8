//! Exact distances from a segment (a link) to a point (the sphere's centre) and to a cube.

use nalgebra::{Point3, Vector3};

/// The distance from the segment [a, b] to the point p: the distance to the nearest point
/// a + s (b − a), s = clamp((p − a)·(b − a) / |b − a|², 0, 1). A segment of zero length is
/// the point a.
#[must_use]
pub fn segment_point_distance(a: &Point3<f64>, b: &Point3<f64>, p: &Point3<f64>) -> f64 {
    let ab = b - a;
    let length_squared = ab.norm_squared();
    let s = if length_squared > 0.0 {
        ((p - a).dot(&ab) / length_squared).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + ab * s - p).norm()
}

/// The signed distance from the segment [a, b] to the axis-aligned cube [−h, h]³ centred at
/// the origin (a and b in the cube's frame): the Euclidean distance when the segment misses
/// the cube, else minus the depth of its deepest point (the distance from that point to the
/// nearest face), so 0 is contact. NaN if an end is not finite.
///
/// Both parts are exact. Inside, the depth at a + s(b − a) is h − max_i |a_i + s (b_i − a_i)|,
/// whose maximum over s ∈ [0, 1] is at an end or where two of the six lines ±(a_i + s d_i)
/// cross. Outside, the squared distance Σ_i (|a_i + s d_i| − h)₊² is a quadratic between the
/// parameters where a coordinate crosses ±h; each piece's minimum is closed form.
#[must_use]
pub fn segment_cube_signed_distance(a: &Vector3<f64>, b: &Vector3<f64>, h: f64) -> f64 {
    if !a.iter().chain(b.iter()).all(|x| x.is_finite()) {
        return f64::NAN;
    }
    let d = b - a;
    // A segment farther from the centre than the corners (√3 h) misses the cube.
    let origin = Point3::origin();
    let corner = 3_f64.sqrt() * h;
    if segment_point_distance(&Point3::from(*a), &Point3::from(*b), &origin) <= corner {
        let deepest = min_max_abs(a, &d);
        if deepest <= h {
            return deepest - h;
        }
    }
    outside_distance(a, &d, h)
}

/// The signed distance from the point p (in the cube's frame) to the cube [−h, h]³.
#[must_use]
pub fn point_cube_signed_distance(p: &Vector3<f64>, h: f64) -> f64 {
    let excess = p.map(|x| x.abs() - h);
    let outside = excess.map(|e| e.max(0.0)).norm();
    if outside > 0.0 { outside } else { excess.max() }
}

/// min over s ∈ [0, 1] of max_i |a_i + s d_i|: a convex piecewise-linear function, so its
/// minimum is at an end or at a crossing of two of the lines σ (a_i + s d_i), σ = ±1.
fn min_max_abs(a: &Vector3<f64>, d: &Vector3<f64>) -> f64 {
    let g = |s: f64| (a + d * s).abs().max();
    let mut best = g(0.0).min(g(1.0));
    for i in 0..3 {
        for j in 0..3 {
            for (si, sj) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                if i == j && si == sj {
                    continue;
                }
                // si (a_i + s d_i) = sj (a_j + s d_j)
                let slope = si * d[i] - sj * d[j];
                if slope != 0.0 {
                    let s = (sj * a[j] - si * a[i]) / slope;
                    if s > 0.0 && s < 1.0 {
                        best = best.min(g(s));
                    }
                }
            }
        }
    }
    best
}

/// The Euclidean distance from a segment that misses the cube to it.
fn outside_distance(a: &Vector3<f64>, d: &Vector3<f64>, h: f64) -> f64 {
    let squared = |s: f64| {
        (a + d * s)
            .map(|x| {
                let e = x.abs() - h;
                if e > 0.0 { e * e } else { 0.0 }
            })
            .sum()
    };
    // Breakpoints: where a coordinate crosses ±h.
    let mut breaks = [0.0; 8];
    let mut count = 0;
    breaks[count] = 0.0;
    count += 1;
    for i in 0..3 {
        if d[i] != 0.0 {
            for face in [-h, h] {
                let s = (face - a[i]) / d[i];
                if s > 0.0 && s < 1.0 {
                    breaks[count] = s;
                    count += 1;
                }
            }
        }
    }
    breaks[count] = 1.0;
    count += 1;
    let breaks = &mut breaks[..count];
    breaks.sort_by(f64::total_cmp);
    let mut best = squared(0.0).min(squared(1.0));
    for w in breaks.windows(2) {
        let (lo, hi) = (w[0], w[1]);
        if hi <= lo {
            continue;
        }
        // On (lo, hi) each coordinate is either inside its slab or beyond one face: the
        // squared distance is Σ over the outside coordinates of (a_i + s d_i − face_i)².
        let mid = a + d * (0.5 * (lo + hi));
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..3 {
            if mid[i].abs() > h {
                let offset = a[i] - h.copysign(mid[i]);
                num -= d[i] * offset;
                den += d[i] * d[i];
            }
        }
        if den > 0.0 {
            let s = (num / den).clamp(lo, hi);
            best = best.min(squared(s));
        }
    }
    best.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force: the minimum over many points of the segment.
    fn sampled(a: &Vector3<f64>, b: &Vector3<f64>, h: f64, n: usize) -> f64 {
        (0..=n)
            .map(|k| {
                let s = k as f64 / n as f64;
                point_cube_signed_distance(&(a + (b - a) * s), h)
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn segment_cube_distance_matches_brute_force() {
        let mut state = 7_u64;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1_u64 << 53) as f64 * 6.0 - 3.0
        };
        for _ in 0..2000 {
            let a = Vector3::new(next(), next(), next());
            let b = Vector3::new(next(), next(), next());
            let exact = segment_cube_signed_distance(&a, &b, 1.0);
            let brute = sampled(&a, &b, 1.0, 20_000);
            // The brute force samples points 1/20 000 of the segment apart (at most 5.2e-4
            // of its length apart): it can only overestimate, by at most that spacing.
            let spacing = (b - a).norm() / 20_000.0;
            assert!(exact <= brute + 1e-12, "{a:?} {b:?}: {exact} > {brute}");
            assert!(exact >= brute - spacing, "{a:?} {b:?}: {exact} < {brute}");
        }
    }

    #[test]
    fn segment_cube_named_cases() {
        let h = 1.0;
        // Parallel to a face at distance 1.
        let a = Vector3::new(-5.0, 2.0, 0.0);
        let b = Vector3::new(5.0, 2.0, 0.0);
        assert_eq!(segment_cube_signed_distance(&a, &b, h), 1.0);
        // Towards an edge: the closest point of the cube is the edge (1, 1, z).
        let a = Vector3::new(3.0, 3.0, 0.0);
        let b = Vector3::new(2.0, 2.0, 0.0);
        assert!((segment_cube_signed_distance(&a, &b, h) - 2_f64.sqrt()).abs() < 1e-15);
        // Through the centre: deepest point is the centre, depth h.
        let a = Vector3::new(-3.0, 0.0, 0.0);
        let b = Vector3::new(3.0, 0.0, 0.0);
        assert_eq!(segment_cube_signed_distance(&a, &b, h), -1.0);
        // Along the diagonal, ending inside at (0.5, 0.5, 0.5): depth 0.5.
        let a = Vector3::new(4.0, 4.0, 4.0);
        let b = Vector3::new(0.5, 0.5, 0.5);
        assert_eq!(segment_cube_signed_distance(&a, &b, h), -0.5);
        // Touching a corner.
        let a = Vector3::new(1.0, 1.0, 1.0);
        let b = Vector3::new(2.0, 3.0, 4.0);
        assert_eq!(segment_cube_signed_distance(&a, &b, h), 0.0);
    }

    #[test]
    fn segment_point_distance_cases() {
        let a = Point3::new(0.0, 0.0, 0.0);
        let b = Point3::new(2.0, 0.0, 0.0);
        assert_eq!(
            segment_point_distance(&a, &b, &Point3::new(1.0, 3.0, 0.0)),
            3.0
        );
        assert_eq!(
            segment_point_distance(&a, &b, &Point3::new(5.0, 4.0, 0.0)),
            5.0
        );
        assert_eq!(
            segment_point_distance(&a, &b, &Point3::new(-3.0, 0.0, 4.0)),
            5.0
        );
        assert_eq!(
            segment_point_distance(&a, &a, &Point3::new(0.0, 0.0, 2.0)),
            2.0
        );
    }
}
