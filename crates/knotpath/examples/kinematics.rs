//! The kinematics stage: the seeds' worked examples through the arms' forward and inverse
//! kinematics. The slides' 2R arm along the lines of Examples 363 and 366, the SIR-1 paper's
//! end points, and the thesis's PUMA 560 (direct kinematics with k1, k2, k3, then all eight
//! inverse solutions with their joint limits).
//!
//! `cargo run -p knotpath --example kinematics`

use knotpath::avoidance::paper;
use knotpath::kinematics::{
    Arm, Elbow, Facing, Planar2R, Puma560, Puma560Dh, Sir1Configuration, mapping,
};
use knotpath::slides::{EXAMPLE_363_LENGTHS, EXAMPLE_366_LENGTHS};
use nalgebra::Point2;

fn deg<const N: usize>(q: &[f64; N]) -> String {
    let parts: Vec<String> = q
        .iter()
        .map(|a| format!("{:9.4}", a.to_degrees()))
        .collect();
    parts.join(" ")
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("Example 363: 2R with l1 = l2 = 0.25 on Y = -0.25988 X + 0.3705");
    let arm = Planar2R::new(EXAMPLE_363_LENGTHS.0, EXAMPLE_363_LENGTHS.1)?;
    for x in [0.41122, 0.2, -0.028188] {
        let target = Point2::new(x, -0.25988 * x + 0.3705);
        let down = arm.inverse(&target, Elbow::Down)?;
        let up = arm.inverse(&target, Elbow::Up)?;
        println!(
            "  X = {x:9.6}: down {} deg, up {} deg",
            deg(&down),
            deg(&up)
        );
    }

    println!("Example 366: 2R with l1 = l2 = 1 (chosen) on Y = 1.5, X = 1 - 6t^2 + 4t^3");
    let arm = Planar2R::new(EXAMPLE_366_LENGTHS.0, EXAMPLE_366_LENGTHS.1)?;
    for t in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let target = Point2::new(1.0 - 6.0 * t * t + 4.0 * t * t * t, 1.5);
        let down = arm.inverse(&target, Elbow::Down)?;
        let up = arm.inverse(&target, Elbow::Up)?;
        println!(
            "  t = {t:4.2}: down {} deg, up {} deg",
            deg(&down),
            deg(&up)
        );
    }

    println!("SIR-1 (d1 = 1, a2 = 3, a3 = 2): the examples' end points, facing front");
    let sir1 = paper::arm();
    for example in [paper::EXAMPLE_1, paper::EXAMPLE_2] {
        let (p0, pf) = paper::end_points(example);
        for target in [p0, pf] {
            let down = sir1.inverse(&target, Sir1Configuration::new(Facing::Front, Elbow::Down))?;
            let up = sir1.inverse(&target, Sir1Configuration::new(Facing::Front, Elbow::Up))?;
            println!(
                "  {:?}: down {} deg, up {} deg",
                target.coords.as_slice(),
                deg(&down),
                deg(&up)
            );
        }
    }

    println!("PUMA 560, the thesis's formulation with the standard dimensions");
    let puma = Puma560::standard();
    let q = [1.2, 0.4, 0.8, 0.4, 0.7, -0.2];
    let (vector, config) = puma.direct(&q);
    println!("  θ = {} deg", deg(&q));
    println!(
        "  R = ({:.6}, {:.6}, {:.6}) m, (r_φ, r_θ, r_ψ) = ({:.4}, {:.4}, {:.4}) deg; (k1, k2, k3) = {:?}",
        vector.position.x,
        vector.position.y,
        vector.position.z,
        vector.r_phi.to_degrees(),
        vector.r_theta.to_degrees(),
        vector.r_psi.to_degrees(),
        config.k()
    );
    let pose = puma.forward(&q);
    for s in puma.inverse_all(&pose).detailed() {
        let limits = if s.within_limits {
            "inside limits"
        } else {
            "OUTSIDE limits"
        };
        let (k1, k2, k3) = s.configuration.k();
        println!(
            "  k = ({k1:+}, {k2:+}, {k3:+}): {} deg, {limits}",
            deg(&s.joints)
        );
    }
    let dh = Puma560Dh::from_thesis(puma.dimensions())?;
    let same = dh.forward(&mapping::thesis_to_dh(&q));
    println!(
        "  the DH model of the same arm at θᴰᴴ = θ + (-90, 90, -90, 0, 0, 90) deg: {:.3e} m apart",
        (same.translation.vector - pose.translation.vector).norm()
    );
    Ok(())
}
