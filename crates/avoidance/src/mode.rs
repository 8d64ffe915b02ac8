//! The paper's two modes ([`Mode`]) and the choice between them ([`ModeChoice`]), used by the
//! planner and named by its errors.

use std::fmt;

/// The paper's two modes.
///
/// With the `serde` feature: `"around"`, `"over"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum Mode {
    /// Mode 1: change θ1, going around the sphere beside it.
    Around,
    /// Mode 0: change θ2 and θ3, going over the sphere.
    Over,
}

impl fmt::Display for Mode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Around => "1 (around, by θ1)",
            Self::Over => "0 (over, by θ2 and θ3)",
        })
    }
}

/// Which mode to use (the paper's step 2).
///
/// With the `serde` feature one word, as the job file spells it: `"auto"`, `"around"`
/// (`Only(Mode::Around)`), `"over"` (`Only(Mode::Over)`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ModeChoice {
    /// Decide from the straight path: if, while the arm cuts the sphere, θ1 crosses the
    /// centre's azimuth (the arm sweeps through the obstacle), go over (mode 0), since no
    /// change of θ1 alone can pass; otherwise go around (mode 1). If that mode fails, try the
    /// other.
    #[default]
    Auto,
    /// Only this mode.
    Only(Mode),
}

/// The one-word form of a [`ModeChoice`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
enum ModeWord {
    Auto,
    Around,
    Over,
}

#[cfg(feature = "serde")]
impl serde::Serialize for ModeChoice {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::Auto => ModeWord::Auto,
            Self::Only(Mode::Around) => ModeWord::Around,
            Self::Only(Mode::Over) => ModeWord::Over,
        }
        .serialize(serializer)
    }
}

#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for ModeChoice {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        Ok(match ModeWord::deserialize(deserializer)? {
            ModeWord::Auto => Self::Auto,
            ModeWord::Around => Self::Only(Mode::Around),
            ModeWord::Over => Self::Only(Mode::Over),
        })
    }
}
