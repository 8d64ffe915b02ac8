//! # knotpath-kinematics
//!
//! Forward and inverse kinematics, exact to floating-point precision, of the arms the
//! knotpath documents use:
//!
//! - [`Planar2R`]: the slides' two-link planar arm, with its Jacobian and singularities;
//! - [`Puma560`]: the PUMA 560 as the thesis formulates it (after Featherstone and Elgazzar),
//!   with the arm configuration k1, k2, k3 ([`Puma560Configuration`]) and the Cartesian
//!   vector (rx, ry, rz, r_φ, r_θ, r_ψ) ([`CartesianVector`]);
//! - [`Puma560Dh`]: the PUMA 560 as a standard Denavit–Hartenberg chain with the classic
//!   parameter set, all eight closed-form inverse solutions, joint limits reported per
//!   solution; [`mapping`] converts between the two PUMA models;
//! - [`Sir1`]: the three-joint SIR-1 of the obstacle-avoidance paper, with the positions of all
//!   its joints for collision checks.
//! - [`Opw`]: industrial arms with an ortho-parallel basis and a spherical wrist (Brandstötter,
//!   Angerer and Hofbaur 2014), all eight closed-form solutions, with presets ([`OpwPreset`]).
//!
//! Every arm implements [`Arm`], which the Cartesian approximation is generic over, with its
//! geometric Jacobian and that Jacobian's time derivative in closed form
//! ([`Arm::jacobian`], [`Arm::jacobian_derivative`]), and
//! through it [`DynArm`], the object-safe face (joint slices, the tool frame as an
//! `Isometry3`) for code that holds one arm value whatever its kind. Units are
//! SI: metres and radians. Bad input is a [`KinematicsError`], never a panic: non-finite
//! numbers, unreachable targets (with by how much), singular targets, joint limits.
//!
//! Any other serial arm is a [`SerialChain`], built from a joint list or a
//! Denavit–Hartenberg table; [`chain::presets`] has the UR5 and the Franka Emika Panda with
//! their published limits.
//!
//! # Features
//! - `serde`: `Serialize` and `Deserialize` for the plain data (dimensions, configurations,
//!   joint limits, DH rows).
//! - `urdf`: `chain::urdf`, serial chains read from URDF files or strings between two named
//!   links (`UrdfChain`, its errors `UrdfError`), through the `urdf-rs` crate. URDF files of
//!   the UR5 and the Panda are in `crates/kinematics/data/urdf/`; docs/kinematics.md
//!   describes what is supported.
//!
//! ```
//! use knotpath_kinematics::{Arm, Puma560Configuration, Puma560Dh};
//!
//! let puma = Puma560Dh::classic();
//! let q = [0.3, 0.9, -2.1, 0.4, 0.7, -0.2];
//! let pose = puma.forward(&q);
//! // All eight solutions reproduce the pose; one of them is q itself.
//! let solutions = puma.inverse_all(&pose);
//! assert_eq!(solutions.len(), 8);
//! for s in &solutions {
//!     let back = puma.forward(s);
//!     assert!((back.translation.vector - pose.translation.vector).norm() < 1e-12);
//! }
//! let again = puma.inverse(&pose, puma.configuration(&q))?;
//! assert!(again.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-10));
//! # Ok::<(), knotpath_kinematics::KinematicsError>(())
//! ```

mod arm;
pub mod chain;
mod configuration;
mod dyn_arm;
mod error;
mod jacobian;
pub mod opw;
mod planar_2r;
mod pose;
pub mod puma560;
#[cfg(feature = "serde")]
mod serde_impls;
mod sir1;
pub mod trig;
mod two_link;
mod wrist;

pub use arm::{
    Arm, JointLimits, MAX_SOLUTIONS, SingularityMargins, Solution, Solutions, exceeds, wrap_angle,
};
#[cfg(feature = "urdf")]
pub use chain::urdf::{UrdfChain, UrdfChainInfo, UrdfError};
pub use chain::{
    ChainJoint, DhConvention, DhRow, IkOptions, IkReport, JointKind, JointSeed, SerialChain,
};
pub use configuration::{ConfigurationCode, Elbow, Puma560Configuration, Shoulder, Wrist};
pub use dyn_arm::{DynArm, joint_vector};
pub use error::{Boundary, KinematicsError, Singularity};
pub use opw::{Opw, OpwConfiguration, OpwParameters, OpwPreset, UnknownOpwPreset};
pub use planar_2r::Planar2R;
pub use pose::{rotation_angle, rotation_vector};
pub use puma560::{
    CartesianVector, DhLink, PUMA560_ACCELERATION_LIMITS, PUMA560_VELOCITY_LIMITS, Puma560,
    Puma560Dh, Puma560DhDimensions, Puma560Dimensions, dh_chain, mapping,
};
pub use sir1::{Facing, Sir1, Sir1Configuration, Sir1Joints};
pub use two_link::REACH_TOLERANCE;
pub use wrist::WRIST_SINGULAR_SINE;
