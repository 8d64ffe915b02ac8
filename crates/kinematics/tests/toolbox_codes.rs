//! The PUMA 560's three-letter configuration codes against the usual Python robotics
//! toolbox: for each code, knotpath's solution in `Puma560Configuration::from_code(code)`
//! equals the toolbox's `ikine_a(T, config=code)` on its DH PUMA 560 (the same classic
//! parameters), to 1e-9 rad modulo 2π. The toolbox's figures are in
//! `tests/data/toolbox_configurations.txt`, made once by the script beside it.

use std::f64::consts::TAU;

use knotpath_kinematics::{Puma560Configuration, Puma560Dh, Wrist};

const DATA: &str = include_str!("data/toolbox_configurations.txt");

fn numbers(words: &[&str]) -> [f64; 6] {
    let mut q = [0.0; 6];
    for (slot, w) in q.iter_mut().zip(words) {
        *slot = w.parse().expect("a number");
    }
    q
}

/// |a − b| modulo 2π.
fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

#[test]
fn every_code_picks_the_toolbox_solution() {
    let puma = Puma560Dh::classic();
    let mut compared = 0;
    for line in DATA.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(words[0], "pose");
        let pose = puma.forward(&numbers(&words[1..7]));
        let solutions = puma.inverse_all(&pose);
        let mut rest = &words[7..];
        while let [code, tail @ ..] = rest {
            let configuration = Puma560Configuration::from_code(code).expect("a code");
            assert_eq!(configuration.code(), *code);
            if tail.first() == Some(&"none") {
                rest = &tail[1..];
                continue;
            }
            let expected = numbers(&tail[..6]);
            let ours = solutions.find(configuration).expect("a solution");
            for (j, (a, b)) in ours.iter().zip(&expected).enumerate() {
                assert!(
                    angle_gap(*a, *b) < 1e-9,
                    "{code}: joint {} is {a}, the toolbox's {b}",
                    j + 1
                );
            }
            // The toolbox's "f" is knotpath's no-flip: θ5 ≥ 0.
            assert_eq!(expected[4] >= 0.0, configuration.wrist == Wrist::NoFlip);
            compared += 1;
            rest = &tail[6..];
        }
    }
    assert_eq!(compared, 32, "four poses, eight codes each");
}
