//! The named branches of inverse kinematics shared by the arms: shoulder, elbow and wrist.

use crate::error::KinematicsError;

/// Which side of the shoulder–wrist line the elbow is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Elbow {
    /// The elbow above the line from shoulder to wrist (thesis k2 = +1).
    #[default]
    Up,
    /// The elbow below it (thesis k2 = −1).
    Down,
}

/// Which side of the arm the shoulder offset is on, as for a human arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Shoulder {
    /// Looking down along the reach, the offset is on the left (thesis k1 = +1, "lefty").
    Left,
    /// The offset on the right (thesis k1 = −1, "righty"; the classic DH zero pose).
    #[default]
    Right,
}

/// The two wrist solutions of a spherical wrist.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Wrist {
    /// θ5 ≥ 0 (thesis k3 = +1).
    #[default]
    NoFlip,
    /// θ5 < 0 (thesis k3 = −1): (θ4 + π, −θ5, θ6 + π) of the no-flip solution.
    Flip,
}

/// ±1 as a configuration parameter.
fn parameter(name: &'static str, value: i32) -> Result<bool, KinematicsError> {
    match value {
        1 => Ok(true),
        -1 => Ok(false),
        _ => Err(KinematicsError::InvalidConfiguration { name, value }),
    }
}

fn sign(positive: bool) -> i32 {
    if positive { 1 } else { -1 }
}

/// The PUMA 560 arm configuration: the thesis's (k1, k2, k3) as a typed value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Puma560Configuration {
    /// k1: lefty or righty.
    pub shoulder: Shoulder,
    /// k2: elbow up or down.
    pub elbow: Elbow,
    /// k3: no-flip or flip wrist.
    pub wrist: Wrist,
}

impl Puma560Configuration {
    /// All eight, in the order k1 = +1 first, then k2 = +1, then k3 = +1.
    pub const ALL: [Self; 8] = {
        let mut all = [Self {
            shoulder: Shoulder::Left,
            elbow: Elbow::Up,
            wrist: Wrist::NoFlip,
        }; 8];
        let mut i = 0;
        while i < 8 {
            all[i] = Self {
                shoulder: if i < 4 {
                    Shoulder::Left
                } else {
                    Shoulder::Right
                },
                elbow: if i % 4 < 2 { Elbow::Up } else { Elbow::Down },
                wrist: if i % 2 == 0 {
                    Wrist::NoFlip
                } else {
                    Wrist::Flip
                },
            };
            i += 1;
        }
        all
    };

    /// A configuration from its parts.
    #[must_use]
    pub const fn new(shoulder: Shoulder, elbow: Elbow, wrist: Wrist) -> Self {
        Self {
            shoulder,
            elbow,
            wrist,
        }
    }

    /// From the thesis's parameters, each +1 or −1.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidConfiguration`] for a parameter that is neither.
    pub fn from_k(k1: i32, k2: i32, k3: i32) -> Result<Self, KinematicsError> {
        Ok(Self {
            shoulder: if parameter("k1", k1)? {
                Shoulder::Left
            } else {
                Shoulder::Right
            },
            elbow: if parameter("k2", k2)? {
                Elbow::Up
            } else {
                Elbow::Down
            },
            wrist: if parameter("k3", k3)? {
                Wrist::NoFlip
            } else {
                Wrist::Flip
            },
        })
    }

    /// k1: +1 lefty, −1 righty.
    #[must_use]
    pub fn k1(&self) -> i32 {
        sign(self.shoulder == Shoulder::Left)
    }

    /// k2: +1 elbow up, −1 elbow down.
    #[must_use]
    pub fn k2(&self) -> i32 {
        sign(self.elbow == Elbow::Up)
    }

    /// k3: +1 no-flip, −1 flip.
    #[must_use]
    pub fn k3(&self) -> i32 {
        sign(self.wrist == Wrist::NoFlip)
    }

    /// (k1, k2, k3).
    #[must_use]
    pub fn k(&self) -> (i32, i32, i32) {
        (self.k1(), self.k2(), self.k3())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn k_round_trip_and_all_distinct() {
        for (i, c) in Puma560Configuration::ALL.iter().enumerate() {
            let (k1, k2, k3) = c.k();
            assert_eq!(Puma560Configuration::from_k(k1, k2, k3), Ok(*c));
            for other in &Puma560Configuration::ALL[i + 1..] {
                assert_ne!(c, other);
            }
        }
        assert_eq!(
            Puma560Configuration::from_k(1, 0, 1),
            Err(KinematicsError::InvalidConfiguration {
                name: "k2",
                value: 0
            })
        );
    }
}
