//! The tolerances and settings of the approximation.

use std::f64::consts::PI;

use crate::error::{CartesianError, positive};
use crate::path::CartesianPath;
use crate::polygon::min_polygon_sides;

/// What the approximation must achieve: how far the arm may stray from the path. Both depend
/// on the task (the thesis states none); the algorithm's own knobs are in [`Settings`]
/// ([`Segmentation`]).
///
/// ```
/// use knotpath_cartesian::Tolerances;
/// const TOLERANCES: Tolerances = Tolerances::new(1e-4, 1e-3); // 0.1 mm, 1 mrad
/// assert!(TOLERANCES.check().is_ok());
/// assert!(Tolerances::new(0.0, 1e-3).check().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct Tolerances {
    /// δp_max: the largest position deviation of the joint-space interpolation from the
    /// path, metres.
    pub position: f64,
    /// δr_max: the largest orientation deviation (the angle of the rotation between the two
    /// orientations), rad. Ignored for arms that do not control orientation.
    pub orientation: f64,
}

impl Tolerances {
    /// The position tolerance δp_max (m) and the orientation tolerance δr_max (rad).
    #[must_use]
    pub const fn new(position: f64, orientation: f64) -> Self {
        Self {
            position,
            orientation,
        }
    }

    /// Checks both tolerances: positive and finite.
    ///
    /// # Errors
    /// The first tolerance that is not.
    pub fn check(&self) -> Result<(), CartesianError> {
        positive("position tolerance", self.position)?;
        positive("orientation tolerance", self.orientation)?;
        Ok(())
    }
}

/// The three knobs of the thesis's segmentation and line search (sections 3.2 and 3.3), each
/// either given or, when `None` (the default), derived from the path itself by
/// [`resolve`](Self::resolve):
///
/// | knob | default | why |
/// |---|---|---|
/// | ε1 (`curvature`), 1/m | [`CURVATURE_TURN`](Self::CURVATURE_TURN) / L, L the path's length ([`path_length`](crate::path_length)) | ε1·L is the extra turn of the tangent over the whole path that a curvature change of ε1 makes: fixing it (0.4 rad, the thesis case's own 50 m⁻¹ × 8 mm) makes the segmentation the same at every scale |
/// | E (`polygon_area`) | [`POLYGON_AREA`](Self::POLYGON_AREA) = 0.01 (N* = 26) | a ratio of areas: it has no scale |
/// | ε2 (`angle`), rad | θ* · [`ANGLE_RATIO`](Self::ANGLE_RATIO) = θ*/12, θ* = π/N*(E) | an angle has no scale, but the band must stay well inside θ* whatever E is (the thesis case's 0.01 rad around π/26 is θ*/12) |
///
/// The duration does not enter: the three are properties of the curve (the segmentation's
/// time grid is already a fraction of the path's interval), so re-timing a path leaves them
/// as they are. A path scaled by s has curvatures 1/s times its own and the same angles, so
/// with the position tolerance scaled by s too, the derived values give the same segments,
/// lines and knots.
///
/// ```
/// use knotpath_cartesian::{LinePath, Segmentation};
/// use knotpath_profiles::Polynomial;
/// use nalgebra::Isometry3;
///
/// // A 0.5 m line: ε1 = 0.4 / 0.5 m = 0.8 1/m, E = 0.01, ε2 = (π/26)/12.
/// let law = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0)?;
/// let line = LinePath::new(Isometry3::translation(0.0, 0.0, 0.0),
///                          Isometry3::translation(0.3, 0.4, 0.0), law)?;
/// let derived = Segmentation::default().resolve(&line)?;
/// assert!((derived.curvature - 0.8).abs() < 1e-12);
/// assert_eq!(derived.polygon_area, 0.01);
/// assert!((derived.angle - std::f64::consts::PI / 26.0 / 12.0).abs() < 1e-15);
/// // Given values override.
/// let given = Segmentation { curvature: Some(50.0), ..Segmentation::default() }.resolve(&line)?;
/// assert_eq!(given.curvature, 50.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(default, deny_unknown_fields)
)]
pub struct Segmentation {
    /// ε1 of the segmentation (eq 18): the largest change of curvature within a segment,
    /// 1/m; positive. `None`: [`CURVATURE_TURN`](Self::CURVATURE_TURN) / the path's length.
    pub curvature: Option<f64>,
    /// E of eq (17): the relative area error 1 − A(polygon)/A(circle) the polygon of each
    /// segment may have; in (0, 1). Gives N* and θ* = π/N*. `None`:
    /// [`POLYGON_AREA`](Self::POLYGON_AREA).
    pub polygon_area: Option<f64>,
    /// ε2 of the line search: a line is accepted when |θ* − θ| < ε2, rad; positive. `None`:
    /// θ* · [`ANGLE_RATIO`](Self::ANGLE_RATIO).
    pub angle: Option<f64>,
}

/// The segmentation's three values as the approximation uses them: given or derived (see
/// [`Segmentation`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct SegmentationTolerances {
    /// ε1, 1/m (infinite, derived, for a path whose position does not move: one segment).
    pub curvature: f64,
    /// E, in (0, 1).
    pub polygon_area: f64,
    /// ε2, rad.
    pub angle: f64,
}

impl From<SegmentationTolerances> for Segmentation {
    /// Every value given.
    fn from(values: SegmentationTolerances) -> Self {
        Self::given(values)
    }
}

impl Segmentation {
    /// ε1 · L of the derived curvature tolerance, rad: the thesis case's 50 m⁻¹ on its 8 mm
    /// arch.
    pub const CURVATURE_TURN: f64 = 0.4;

    /// The derived area tolerance E (N* = 26, the thesis case's).
    pub const POLYGON_AREA: f64 = 0.01;

    /// ε2 / θ* of the derived angle band.
    pub const ANGLE_RATIO: f64 = 1.0 / 12.0;

    /// Every value derived from the path (the default).
    pub const DERIVED: Self = Self {
        curvature: None,
        polygon_area: None,
        angle: None,
    };

    /// Every value given (checked when used).
    #[must_use]
    pub const fn given(values: SegmentationTolerances) -> Self {
        Self {
            curvature: Some(values.curvature),
            polygon_area: Some(values.polygon_area),
            angle: Some(values.angle),
        }
    }

    /// Checks the values given: positive and finite, the area tolerance below 1.
    ///
    /// # Errors
    /// The first one that is not.
    pub fn check(&self) -> Result<(), CartesianError> {
        if let Some(curvature) = self.curvature {
            positive("curvature tolerance", curvature)?;
        }
        if let Some(area) = self.polygon_area {
            check_area(area)?;
        }
        if let Some(angle) = self.angle {
            positive("angle tolerance", angle)?;
        }
        Ok(())
    }

    /// The values for `path`: each given one as it is, each other derived (see the table
    /// above).
    ///
    /// # Errors
    /// A given value that fails [`check`](Self::check); for a derived curvature tolerance, a
    /// path with an empty interval or whose position is not finite where its length is
    /// sampled ([`path_length`](crate::path_length)).
    pub fn resolve<P: CartesianPath + ?Sized>(
        &self,
        path: &P,
    ) -> Result<SegmentationTolerances, CartesianError> {
        self.check()?;
        let polygon_area = self.polygon_area.unwrap_or(Self::POLYGON_AREA);
        let angle = match self.angle {
            Some(angle) => angle,
            None => PI / min_polygon_sides(polygon_area)? as f64 * Self::ANGLE_RATIO,
        };
        let curvature = match self.curvature {
            Some(curvature) => curvature,
            None => derived_curvature(path)?,
        };
        Ok(SegmentationTolerances {
            curvature,
            polygon_area,
            angle,
        })
    }
}

/// [`Segmentation::CURVATURE_TURN`] / the path's length (infinite for a path that does not
/// move).
pub(crate) fn derived_curvature<P: CartesianPath + ?Sized>(
    path: &P,
) -> Result<f64, CartesianError> {
    let length = crate::segmentation::path_length(path)?;
    Ok(if length > 0.0 {
        Segmentation::CURVATURE_TURN / length
    } else {
        f64::INFINITY
    })
}

/// An area tolerance: positive, finite and below 1.
fn check_area(area: f64) -> Result<(), CartesianError> {
    positive("polygon area tolerance", area)?;
    if area >= 1.0 {
        return Err(CartesianError::OutOfRange {
            name: "polygon area tolerance",
            requirement: "below 1",
            value: area,
        });
    }
    Ok(())
}

/// Most interior samples per knot interval the dense measure takes.
pub const MAX_DENSE_SAMPLES: usize = 1_000_000;

/// Most knots any table may have (also the cap of [`uniform_knots`](crate::uniform_knots)).
pub const MAX_KNOTS: usize = 100_000_000;

/// How the knots are checked against the tolerances.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum KnotCheck {
    /// The thesis's section 3.4: only the joint-space midpoint of each interval is checked.
    /// The dense deviation is still measured and reported, so an underestimate shows.
    Midpoint,
    /// The thesis's procedure, then every interval whose densely sampled deviation exceeds a
    /// bound is halved until none does: the tolerance holds at every sampled instant.
    #[default]
    Dense,
}

/// Where the knot search of section 3.4 moves the right end of an interval whose midpoint
/// test fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum KnotSearch {
    /// To the middle: the thesis's bisection.
    #[default]
    Bisection,
    /// By the step the deviation's growth predicts: the midpoint deviation grows as the
    /// square of the interval, so the interval is scaled by 0.9·√(bound/deviation) (within
    /// [0.1, 0.95]). Intervals end up just inside the bound instead of anywhere from a
    /// quarter of it, so fewer knots meet the same tolerance.
    Scaled,
}

/// How the algorithm runs. [`Settings::default`] is the thesis's df = 2 with caps that no
/// reasonable input reaches, and the segmentation's knobs derived from the path
/// ([`Segmentation`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(default, deny_unknown_fields)
)]
pub struct Settings {
    /// ε1, E and ε2 of the segmentation and line search: given, or derived from the path
    /// (the default).
    pub segmentation: Segmentation,
    /// df: the segmentation steps forward by (tg − ts)/df and back by a df-th of that; the
    /// line search steps forward by (Tf − T0)/df and back to T0 + (Tf − T0)/df. At least 2
    /// (the thesis: "usually 2").
    pub divisor: u32,
    /// Cap on the line search's iterations per line; when hit, the longest line found whose
    /// angle is below θ* is kept and the line is flagged in the report.
    pub max_line_iterations: usize,
    /// Where the knot search moves a failed interval's right end.
    pub search: KnotSearch,
    /// Cap on the halvings of one knot interval; when hit, the interval is kept and reported
    /// as unmet.
    pub max_bisections: u32,
    /// Interior samples per knot interval of the dense deviation measure (odd numbers include
    /// the midpoint).
    pub dense_samples: usize,
    /// Midpoint only (the thesis) or dense (guaranteed at the samples).
    pub check: KnotCheck,
    /// Cap on the number of knots.
    pub max_knots: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            segmentation: Segmentation::DERIVED,
            divisor: 2,
            max_line_iterations: 64,
            search: KnotSearch::Bisection,
            max_bisections: 30,
            dense_samples: 7,
            check: KnotCheck::Dense,
            max_knots: 100_000,
        }
    }
}

impl Settings {
    /// Checks the settings.
    ///
    /// # Errors
    /// A given segmentation value that fails [`Segmentation::check`], a divisor below 2, a
    /// zero cap, more than [`MAX_DENSE_SAMPLES`] samples or a knot cap above [`MAX_KNOTS`].
    pub fn check(&self) -> Result<(), CartesianError> {
        self.segmentation.check()?;
        let checks = [
            ("divisor df", self.divisor as usize, 2),
            ("max_line_iterations", self.max_line_iterations, 1),
            ("max_bisections", self.max_bisections as usize, 1),
            ("dense_samples", self.dense_samples, 1),
            ("max_knots", self.max_knots, 2),
        ];
        if self.dense_samples > MAX_DENSE_SAMPLES {
            return Err(CartesianError::OutOfRange {
                name: "dense_samples",
                requirement: "at most MAX_DENSE_SAMPLES (1e6)",
                value: self.dense_samples as f64,
            });
        }
        if self.max_knots > MAX_KNOTS {
            return Err(CartesianError::OutOfRange {
                name: "max_knots",
                requirement: "at most MAX_KNOTS (1e8)",
                value: self.max_knots as f64,
            });
        }
        for (name, value, least) in checks {
            if value < least {
                return Err(CartesianError::OutOfRange {
                    name,
                    requirement: if least == 1 {
                        "at least 1"
                    } else {
                        "at least 2"
                    },
                    value: value as f64,
                });
            }
        }
        Ok(())
    }
}
