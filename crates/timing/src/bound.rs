//! [`Bound`]: which constraint limits the path speed or acceleration at a stage.

use std::fmt;

/// A constraint of a time-scaling problem: what is active where.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case", tag = "kind")
)]
pub enum Bound {
    /// A joint's velocity limit |q̇ⱼ| ≤ vⱼ.
    Velocity {
        /// The joint, from 0.
        joint: usize,
    },
    /// A joint's acceleration limit |q̈ⱼ| ≤ aⱼ.
    Acceleration {
        /// The joint, from 0.
        joint: usize,
    },
    /// One of the extra speed limits ([`SpeedLimit`](crate::SpeedLimit)), by its index.
    Speed {
        /// The index in the order given, from 0.
        index: usize,
    },
    /// The end speed asked for: the motion brakes towards it.
    EndSpeed,
}

impl fmt::Display for Bound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Velocity { joint } => write!(f, "joint {}'s velocity limit", joint + 1),
            Self::Acceleration { joint } => {
                write!(f, "joint {}'s acceleration limit", joint + 1)
            }
            Self::Speed { index } => write!(f, "speed limit {}", index + 1),
            Self::EndSpeed => f.write_str("the end speed"),
        }
    }
}
