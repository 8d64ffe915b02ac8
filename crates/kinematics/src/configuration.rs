//! The named branches of inverse kinematics shared by the arms: shoulder, elbow and wrist.

use crate::error::KinematicsError;

/// Which side of the shoulder–wrist line the elbow is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Elbow {
    /// The elbow above the line from shoulder to wrist (thesis k2 = +1).
    #[default]
    Up,
    /// The elbow below it (thesis k2 = −1).
    Down,
}

/// Which side of the arm the shoulder offset is on, as for a human arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Shoulder {
    /// Looking down along the reach, the offset is on the left (thesis k1 = +1, "lefty").
    Left,
    /// The offset on the right (thesis k1 = −1, "righty"; the classic DH zero pose).
    #[default]
    Right,
}

/// The two wrist solutions of a spherical wrist.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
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

    /// The configuration as the usual Python robotics toolbox writes it for `ikine_a`: three
    /// letters, shoulder `l`/`r`, elbow `u`/`d`, wrist `n`/`f`. The wrist letters are the
    /// toolbox's, measured on its analytic inverse of the same PUMA 560 (`tests/toolbox_codes.rs`):
    /// knotpath's [`Wrist::NoFlip`] (θ5 ≥ 0) is its `f`, [`Wrist::Flip`] its `n`.
    ///
    /// ```
    /// use knotpath_kinematics::{Elbow, Puma560Configuration, Shoulder, Wrist};
    /// let c = Puma560Configuration::new(Shoulder::Right, Elbow::Up, Wrist::NoFlip);
    /// assert_eq!(c.code(), "ruf");
    /// assert_eq!("ruf".parse::<Puma560Configuration>(), Ok(c));
    /// assert_eq!(Puma560Configuration::from_code("FUR"), Ok(c)); // any order, any case
    /// ```
    #[must_use]
    pub fn code(&self) -> &'static str {
        const CODES: [&str; 8] = ["luf", "lun", "ldf", "ldn", "ruf", "run", "rdf", "rdn"];
        let index = usize::from(self.shoulder == Shoulder::Right) * 4
            + usize::from(self.elbow == Elbow::Down) * 2
            + usize::from(self.wrist == Wrist::Flip);
        CODES[index]
    }

    /// From the toolbox's three letters ([`Puma560Configuration::code`]): one of `l`/`r`, one
    /// of `u`/`d` and one of `n`/`f`, in any order and either case.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidConfigurationCode`] for anything else, saying what.
    pub fn from_code(code: &str) -> Result<Self, KinematicsError> {
        let refuse = |problem| KinematicsError::InvalidConfigurationCode {
            code: ConfigurationCode::new(code),
            problem,
        };
        let (mut shoulder, mut elbow, mut wrist) = (None, None, None);
        let mut letters = 0;
        for c in code.chars() {
            letters += 1;
            let (slot, given) = match c.to_ascii_lowercase() {
                'l' => (&mut shoulder, 0),
                'r' => (&mut shoulder, 1),
                'u' => (&mut elbow, 0),
                'd' => (&mut elbow, 1),
                'f' => (&mut wrist, 0),
                'n' => (&mut wrist, 1),
                _ => {
                    return Err(refuse(
                        "letters are l or r (shoulder), u or d (elbow), n or f (wrist)",
                    ));
                }
            };
            if slot.replace(given).is_some() {
                return Err(refuse("names the shoulder, the elbow or the wrist twice"));
            }
        }
        match (shoulder, elbow, wrist) {
            (Some(s), Some(e), Some(w)) if letters == 3 => Ok(Self {
                shoulder: if s == 0 {
                    Shoulder::Left
                } else {
                    Shoulder::Right
                },
                elbow: if e == 0 { Elbow::Up } else { Elbow::Down },
                wrist: if w == 0 { Wrist::NoFlip } else { Wrist::Flip },
            }),
            _ => Err(refuse("needs three letters: l or r, u or d, n or f")),
        }
    }
}

impl std::str::FromStr for Puma560Configuration {
    type Err = KinematicsError;

    fn from_str(code: &str) -> Result<Self, KinematicsError> {
        Self::from_code(code)
    }
}

impl std::fmt::Display for Puma560Configuration {
    /// The three-letter code ([`Puma560Configuration::code`]).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.code())
    }
}

/// The start of a configuration code that was refused, kept in the (copyable) error: up to
/// [`ConfigurationCode::MAX`] bytes, cut at a character boundary.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct ConfigurationCode {
    bytes: [u8; ConfigurationCode::MAX],
    len: u8,
}

impl ConfigurationCode {
    /// The most bytes kept.
    pub const MAX: usize = 16;

    fn new(code: &str) -> Self {
        let mut len = code.len().min(Self::MAX);
        while !code.is_char_boundary(len) {
            len -= 1;
        }
        let mut bytes = [0; Self::MAX];
        bytes[..len].copy_from_slice(&code.as_bytes()[..len]);
        Self {
            bytes,
            // len ≤ MAX = 16 fits a byte.
            len: u8::try_from(len).unwrap_or(0),
        }
    }

    /// The code as given (its first [`ConfigurationCode::MAX`] bytes).
    #[must_use]
    pub fn as_str(&self) -> &str {
        std::str::from_utf8(&self.bytes[..usize::from(self.len)]).unwrap_or("")
    }
}

impl std::fmt::Debug for ConfigurationCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Debug::fmt(self.as_str(), f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_name_each_configuration_once() {
        let expected = [
            ((Shoulder::Left, Elbow::Up, Wrist::NoFlip), "luf"),
            ((Shoulder::Left, Elbow::Up, Wrist::Flip), "lun"),
            ((Shoulder::Left, Elbow::Down, Wrist::NoFlip), "ldf"),
            ((Shoulder::Left, Elbow::Down, Wrist::Flip), "ldn"),
            ((Shoulder::Right, Elbow::Up, Wrist::NoFlip), "ruf"),
            ((Shoulder::Right, Elbow::Up, Wrist::Flip), "run"),
            ((Shoulder::Right, Elbow::Down, Wrist::NoFlip), "rdf"),
            ((Shoulder::Right, Elbow::Down, Wrist::Flip), "rdn"),
        ];
        for ((s, e, w), code) in expected {
            let c = Puma560Configuration::new(s, e, w);
            assert_eq!(c.code(), code);
            assert_eq!(c.to_string(), code);
            assert_eq!(Puma560Configuration::from_code(code), Ok(c));
            let reversed: String = code.chars().rev().collect::<String>().to_uppercase();
            assert_eq!(Puma560Configuration::from_code(&reversed), Ok(c));
        }
        for bad in ["", "ru", "rufx", "rlf", "ruu", "xyz", "ru\u{e9}", "ruff"] {
            let e = Puma560Configuration::from_code(bad).expect_err(bad);
            assert!(
                matches!(e, KinematicsError::InvalidConfigurationCode { code, .. } if code.as_str() == bad),
                "{bad}: {e}"
            );
        }
        let long = "r".repeat(40);
        let Err(KinematicsError::InvalidConfigurationCode { code, .. }) =
            Puma560Configuration::from_code(&long)
        else {
            panic!("refused");
        };
        assert_eq!(code.as_str().len(), ConfigurationCode::MAX);
    }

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
