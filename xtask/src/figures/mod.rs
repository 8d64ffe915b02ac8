//! `cargo xtask figures`: the documents' figures redrawn from the library's own data, as SVG
//! files in `target/figures/`, with an index (`index.md` and `index.html`) that sets each
//! beside the document figure it reproduces.
//!
//! The figures are listed once, in [`CATALOGUE`] (file, document, figure, caption, what ours
//! shows); each document's module ([`slides`], [`thesis`], [`sir1`]) computes its figures'
//! data through the `knotpath` facade and describes them for the one chart helper, [`plot`].

/// The one chart helper.
mod plot;
/// The SIR-1 paper's Figures 4 to 7.
mod sir1;
/// The slides' figures.
mod slides;
/// The thesis's figures.
mod thesis;

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

pub use plot::Figure;

/// Any error of the figures: the library's, the plotting backend's or I/O.
pub type Error = Box<dyn std::error::Error>;

/// The figures' result type.
pub type Result<T> = std::result::Result<T, Error>;

/// The slides (seed 000).
const SLIDES: &str = "Robotics 13: Path Planning (lecture slides, after Jazar)";
/// The thesis (seed 001).
const THESIS: &str = "Srinivasan, Algorithm for Cartesian Trajectory Planning for a PUMA 560 Robot (MS thesis, Lehigh, 1994)";
/// The SIR-1 paper (seed 002).
const SIR1: &str = "Obstacle-avoidance path planning for the SIR-1 arm (paper)";

/// One figure of the index: the file we draw and the document figure it reproduces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Entry {
    /// The SVG file's name in the figures folder.
    pub file: &'static str,
    /// The document.
    pub document: &'static str,
    /// The figure or slide in the document.
    pub reference: &'static str,
    /// The caption (or, for the slides, the heading) as the document gives it; empty where
    /// the document has no figure.
    pub caption: &'static str,
    /// What our figure shows, and the choices made.
    pub note: &'static str,
}

/// Every figure, in the order of the index.
pub const CATALOGUE: &[Entry] = &[
    Entry {
        file: "thesis_figure_8_procedure1.svg",
        document: THESIS,
        reference: "Figure 8 (p. 48)",
        caption: "Spline obtained from procedure 1.",
        note: "Joint 1's Procedure 1 spline (rest at both ends) through the knots of the cycloid case, q1 in rad against t in seconds (the thesis plots against step counts of 4.95×10⁻⁵ s, 0 to 20000, i.e. about 0 to 1 s), the knots as dots; ours spans −3.007 to −2.963 rad, inside the thesis's axis of −3.06 to −2.92 rad (the 1 mm reading of the cycloid's scale, docs/cartesian.md).",
    },
    Entry {
        file: "thesis_figure_9_procedure2.svg",
        document: THESIS,
        reference: "Figure 9 (p. 49)",
        caption: "Spline obtained from procedure 2.",
        note: "The same with Procedure 2, its two pseudo knots (breakpoints that are not knots) as rings and Procedure 1 as a light dashed line for the comparison the thesis makes (Procedure 2 swings by about ±0.013 rad over its last two intervals, where the pseudo knots sit); seconds on the time axis as for Figure 8.",
    },
    Entry {
        file: "thesis_cycloid_path.svg",
        document: THESIS,
        reference: "section 4.3.1 (no figure)",
        caption: "",
        note: "The cycloid in the base X–Y plane (it is flat at Z = 600 mm), in mm at equal aspect: the path, the knots, and the forward kinematics of the six Procedure 1 splines dashed over it (they differ by micrometres, invisible at this scale: see the deviation figure).",
    },
    Entry {
        file: "thesis_deviation.svg",
        document: THESIS,
        reference: "section 3.4 (no figure)",
        caption: "",
        note: "Position deviation (m, log scale, values below 1e-10 clamped to it) of the forward kinematics from the path at equal times, for the joint-space lines between knots and for the Procedure 1 spline, 20000 samples each, with the position tolerance (10 µm) as a horizontal line.",
    },
    Entry {
        file: "slides_13_15_harmonic.svg",
        document: SLIDES,
        reference: "Example 358, slide 13.15",
        caption: "A plot of the solution is depicted for following numerical values t0 = 0, tf = 1, q0 = 10 deg, qf = 45 deg, q0′ = qf′ = 0",
        note: "The rest-to-rest harmonic path in three stacked panels: position (deg), velocity (deg/s) and acceleration (deg/s²) against t (s); degrees because the slide states them.",
    },
    Entry {
        file: "slides_example_360_2r_tip.svg",
        document: SLIDES,
        reference: "Example 360, slides 13.17–13.18",
        caption: "Example 360: (2R manipulator motion based on joints' path)",
        note: "The tip path X–Y (m, equal aspect) of the 2R with unit links (the slides state no lengths) under the cubic θ1 and quintic θ2, start and end marked, the arm drawn in grey at t = 0, 0.25, 0.5, 0.75 and 1 s.",
    },
    Entry {
        file: "slides_example_362_corner.svg",
        document: SLIDES,
        reference: "Example 362, slides 13.23–13.24",
        caption: "Example 362: (A path in 2D Cartesian space)",
        note: "The path Y against X (m, equal aspect) for t in [0, 2] s, the two straight lines through (1, 0), (1, 1), (0, 1) dashed, the control points as rings and the parabolic transition's ends at t = 0.9 and 1.1 s as dots; a second panel magnifies the corner (0.85 to 1.03 m).",
    },
    Entry {
        file: "slides_example_363_line.svg",
        document: SLIDES,
        reference: "Example 363, slides 13.25–13.26",
        caption: "Example 363: (A 2R manipulator following a line)",
        note: "The tip's line X–Y (m, equal aspect), the pipeline's knots (elbow down, 0.5 mm tolerance) as dots, the forward kinematics of the joint splines dashed over the line, and the arm (l1 = l2 = 0.25 m) drawn in grey at t = 0, 2, …, 10 s; the base is at the origin.",
    },
    Entry {
        file: "slides_example_363_joints.svg",
        document: SLIDES,
        reference: "Example 363, slides 13.25–13.26",
        caption: "Example 363: (A 2R manipulator following a line)",
        note: "The joint angles θ1 and θ2 (rad) against t (s): the pipeline's Procedure 1 splines with the knots as dots (the slides give no joint plot; this is the joint side of the same motion).",
    },
    Entry {
        file: "sir1_figure_4_path1_straight.svg",
        document: SIR1,
        reference: "Figure 4",
        caption: "Figure 4: Path 1 without obstacle",
        note: "Example 1's straight joint path: the paper's path without the obstacle is the straight cubic joint path, which passes through the obstacle (sphere and cube outlines drawn lightly, for reference). Top (X–Y), side (X–Z) and front (Y–Z) views in m at equal aspect, the arm in grey at five instants and in red at its least clearance (−0.586 m, link 3, t = 0.5 s), the joint angles (rad) and the links' least clearance to the sphere and to the cube (m, from the library's pose_clearance) against t (s).",
    },
    Entry {
        file: "sir1_figure_5_path1_planned.svg",
        document: SIR1,
        reference: "Figure 5",
        caption: "Figure 5: Path 1 with obstacle",
        note: "Example 1's planned path, over the sphere (mode 0; in this plan only θ3 is changed), in the same three views with the straight path dashed, the tip at the adjusted via points as rings, the arm in grey at five instants and in red at its least clearance; both paths' joint angles (rad) and least link clearances (m) against t (s).",
    },
    Entry {
        file: "sir1_figure_6_path2_straight.svg",
        document: SIR1,
        reference: "Figure 6",
        caption: "Figure 6: Path 2 without obstacle",
        note: "Example 2's straight joint path (again the straight cubic joint path, through the obstacle: least clearance −1.999 m, link 3, t = 0.487 s; the elbow changes from down to up), in the three views, with the joint angles and the least link clearances against t (s).",
    },
    Entry {
        file: "sir1_figure_7_path2_planned.svg",
        document: SIR1,
        reference: "Figure 7",
        caption: "Figure 7: Path 2 with obstacle",
        note: "Example 2's planned path, around the sphere by θ1 (mode 1: the top and front views show the swing to Y ≈ 2.5 m), in the three views with the straight path dashed, the adjusted via points as rings, and both paths' joint angles (rad) and least link clearances (m) against t (s).",
    },
];

/// What a run wrote.
#[derive(Debug, Clone)]
pub struct Written {
    /// The figures folder.
    pub dir: PathBuf,
    /// The SVG files, in catalogue order.
    pub files: Vec<PathBuf>,
    /// `index.md`.
    pub markdown: PathBuf,
    /// `index.html`.
    pub html: PathBuf,
}

/// The workspace root: the parent of xtask's manifest folder.
fn workspace_root() -> Result<PathBuf> {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .ok_or_else(|| "xtask's manifest folder has no parent".into())
}

/// Every figure's description, computed from the library.
fn all_figures() -> Result<Vec<Figure>> {
    let mut figures = thesis::figures()?;
    figures.extend(slides::figures()?);
    figures.extend(sir1::figures()?);
    Ok(figures)
}

/// Draws every figure into `<workspace root>/target/figures/` and writes the index.
///
/// # Errors
/// The library's (a plan that fails), the backend's, I/O, or a figure missing from (or
/// absent but listed in) [`CATALOGUE`].
pub fn run() -> Result<Written> {
    let dir = workspace_root()?.join("target").join("figures");
    fs::create_dir_all(&dir)?;
    let figures = all_figures()?;
    let mut files = Vec::with_capacity(CATALOGUE.len());
    for entry in CATALOGUE {
        let figure = figures
            .iter()
            .find(|f| f.file == entry.file)
            .ok_or_else(|| format!("{} is listed but not drawn", entry.file))?;
        files.push(plot::render(figure, &dir)?);
    }
    if let Some(extra) = figures
        .iter()
        .find(|f| CATALOGUE.iter().all(|e| e.file != f.file))
    {
        return Err(format!("{} is drawn but not listed in the catalogue", extra.file).into());
    }
    let markdown = dir.join("index.md");
    fs::write(&markdown, index_markdown())?;
    let html = dir.join("index.html");
    fs::write(&html, index_html())?;
    Ok(Written {
        dir,
        files,
        markdown,
        html,
    })
}

/// The index as Markdown: one section per figure, the image then the document's figure.
fn index_markdown() -> String {
    let mut out = String::from(
        "# knotpath figures\n\nThe documents' figures redrawn from the library (`cargo xtask figures`). \
         Each is beside the figure of the document it reproduces.\n",
    );
    for e in CATALOGUE {
        let _ = write!(
            out,
            "\n## {file}\n\n![{alt}]({file})\n\n- **Document:** {doc}\n- **Figure:** {reference}\n\
             - **Caption in the document:** {caption}\n- **Ours:** {note}\n",
            file = e.file,
            alt = alt_text(e),
            caption = quoted_caption(e),
            doc = e.document,
            reference = e.reference,
            note = e.note,
        );
    }
    out
}

/// The caption in quotes, or a word that the document has none.
fn quoted_caption(e: &Entry) -> String {
    if e.caption.is_empty() {
        "none (the document has no figure here)".to_owned()
    } else {
        format!("“{}”", e.caption)
    }
}

/// An image's alternative text: the caption, or the reference where there is none.
fn alt_text(e: &Entry) -> String {
    if e.caption.is_empty() {
        format!("{}, {}", e.file, e.reference)
    } else {
        e.caption.to_owned()
    }
}

/// `text` with the HTML special characters escaped.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The index as an HTML page: a table row per figure, the image beside the document's figure.
fn index_html() -> String {
    let mut out = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>knotpath figures</title>\n\
         <style>body{font-family:sans-serif;margin:2em;}table{border-collapse:collapse;}\
         td,th{border:1px solid #ccc;padding:.6em;vertical-align:top;text-align:left;}\
         img{max-width:720px;width:100%;}td.doc{max-width:28em;}</style>\n</head>\n<body>\n\
         <h1>knotpath figures</h1>\n<p>The documents' figures redrawn from the library \
         (<code>cargo xtask figures</code>), each beside the figure of the document it reproduces.</p>\n\
         <table>\n<tr><th>our figure</th><th>the document's figure</th></tr>\n",
    );
    for e in CATALOGUE {
        let _ = writeln!(
            out,
            "<tr><td><a href=\"{file}\"><img src=\"{file}\" alt=\"{alt}\"></a><br><code>{file}</code></td>\
             <td class=\"doc\"><p><b>Document:</b> {doc}</p><p><b>Figure:</b> {reference}</p>\
             <p><b>Caption in the document:</b> {caption}</p><p><b>Ours:</b> {note}</p></td></tr>",
            file = escape(e.file),
            alt = escape(&alt_text(e)),
            caption = escape(&quoted_caption(e)),
            doc = escape(e.document),
            reference = escape(e.reference),
            note = escape(e.note),
        );
    }
    out.push_str("</table>\n</body>\n</html>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::{CATALOGUE, plot, slides};

    /// Every catalogue entry names its own SVG file, and every text is filled in.
    #[test]
    fn catalogue_names_unique_svg_files() {
        for (i, e) in CATALOGUE.iter().enumerate() {
            assert!(e.file.ends_with(".svg"), "{} is not an SVG name", e.file);
            assert!(
                !e.document.is_empty() && !e.reference.is_empty() && !e.note.is_empty(),
                "{} lacks its document, figure or note",
                e.file
            );
            assert!(
                !e.caption.is_empty() || e.reference.contains("no figure"),
                "{} has no caption but its reference does not say there is no figure",
                e.file
            );
            assert!(
                CATALOGUE[..i].iter().all(|o| o.file != e.file),
                "{} is listed twice",
                e.file
            );
        }
    }

    /// The cheapest figure renders to an SVG with its title.
    #[test]
    fn harmonic_figure_renders() -> super::Result<()> {
        let dir = std::env::temp_dir().join(format!("xtask-figures-{}", std::process::id()));
        std::fs::create_dir_all(&dir)?;
        let figure = slides::harmonic()?;
        let path = plot::render(&figure, &dir)?;
        let svg = std::fs::read_to_string(&path)?;
        std::fs::remove_dir_all(&dir)?;
        assert!(svg.contains("<svg"));
        assert!(svg.contains(&figure.title), "the title is missing");
        assert!(CATALOGUE.iter().any(|e| e.file == figure.file));
        Ok(())
    }
}
