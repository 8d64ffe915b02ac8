//! The one chart helper every figure is drawn with: a [`Figure`] is a grid of [`Panel`]s, a
//! panel a set of [`Series`] on labelled axes; [`render`] turns it into an SVG file.
//!
//! The figure modules only compute data (from the library) and describe it here, so the
//! plotting code (ranges, margins, axes, legends, equal aspect, log scale) exists once.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::Result;

/// Font family of every text (the SVG backend writes it; no font is needed to render).
const FONT: &str = "sans-serif";
/// Size of a figure's overall title, px.
const FIGURE_TITLE_SIZE: u32 = 22;
/// Size of a panel's title, px.
const PANEL_TITLE_SIZE: u32 = 17;
/// Size of tick labels and axis descriptions, px.
const LABEL_SIZE: u32 = 14;
/// Size of legend entries, px.
const LEGEND_SIZE: u32 = 13;
/// Margin around each panel's chart, px.
const MARGIN: u32 = 12;
/// Height of the x label area (tick labels and the axis description), px.
const X_LABEL_AREA: u32 = 48;
/// Width of the y label area (tick labels and the axis description), px.
const Y_LABEL_AREA: u32 = 78;
/// Fraction of the data span added on each side of an automatic range.
const PAD: f64 = 0.05;

/// The colours of the series, in the order figures use them (a colour-blind safe palette).
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// Grey, for reference geometry (obstacles, drawn arms, straight lines).
pub const GREY: RGBColor = RGBColor(130, 130, 130);

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A polyline through the points.
    Line,
    /// A dashed polyline through the points.
    Dashed,
    /// A filled circle of this radius (px) at each point.
    Points(u32),
    /// An open circle of this radius (px) at each point.
    Rings(u32),
    /// A cross of this half-size (px) at each point.
    Crosses(u32),
}

/// One data series of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text; `None` keeps the series out of the legend.
    pub label: Option<String>,
    /// The points, in data coordinates.
    pub points: Vec<(f64, f64)>,
    /// The colour.
    pub colour: RGBColor,
    /// Opacity in [0, 1].
    pub opacity: f64,
    /// Line width, px.
    pub width: u32,
    /// How it is drawn.
    pub kind: Kind,
}

impl Series {
    /// A solid line of width 2 through `points`.
    pub fn line(label: &str, points: Vec<(f64, f64)>, colour: RGBColor) -> Self {
        Self {
            label: (!label.is_empty()).then(|| label.to_owned()),
            points,
            colour,
            opacity: 1.0,
            width: 2,
            kind: Kind::Line,
        }
    }

    /// Filled circles of radius 3 px at `points`.
    pub fn points(label: &str, points: Vec<(f64, f64)>, colour: RGBColor) -> Self {
        Self {
            kind: Kind::Points(3),
            ..Self::line(label, points, colour)
        }
    }

    /// The same series drawn as `kind`.
    pub fn kind(mut self, kind: Kind) -> Self {
        self.kind = kind;
        self
    }

    /// The same series with line width `width` px.
    pub fn width(mut self, width: u32) -> Self {
        self.width = width;
        self
    }

    /// The same series at opacity `opacity`.
    pub fn opacity(mut self, opacity: f64) -> Self {
        self.opacity = opacity;
        self
    }

    /// The style of its lines and marks.
    fn style(&self) -> ShapeStyle {
        let filled = matches!(self.kind, Kind::Points(_));
        let style = ShapeStyle {
            color: self.colour.mix(self.opacity),
            filled,
            stroke_width: self.width,
        };
        if matches!(self.kind, Kind::Rings(_) | Kind::Crosses(_)) {
            style.stroke_width(self.width.max(2))
        } else {
            style
        }
    }
}

/// One chart: a title, axis descriptions (with units), the series and how to scale them.
#[derive(Debug, Clone)]
pub struct Panel {
    /// The panel's title (drawn above its chart).
    pub title: String,
    /// x axis description, with its unit.
    pub x_label: String,
    /// y axis description, with its unit.
    pub y_label: String,
    /// The series, drawn in order (later on top).
    pub series: Vec<Series>,
    /// A fixed x range; `None` fits the data with a small pad.
    pub x_range: Option<(f64, f64)>,
    /// A fixed y range; `None` fits the data with a small pad (whole decades for log).
    pub y_range: Option<(f64, f64)>,
    /// A logarithmic y axis (non-positive values must be clamped by the caller).
    pub log_y: bool,
    /// One data unit is as long in x as in y (the ranges grow to fit the chart's shape).
    pub equal_aspect: bool,
    /// Where the legend goes; `None` for no legend.
    pub legend: Option<SeriesLabelPosition>,
    /// Draw only a key of the labelled series (no axes): the legend of a figure's other
    /// panels, in a panel of its own.
    pub key: bool,
}

impl Panel {
    /// A panel with linear axes fitted to its data and the legend at the upper right.
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Self {
            title: title.to_owned(),
            x_label: x_label.to_owned(),
            y_label: y_label.to_owned(),
            series: Vec::new(),
            x_range: None,
            y_range: None,
            log_y: false,
            equal_aspect: false,
            legend: Some(SeriesLabelPosition::UpperRight),
            key: false,
        }
    }

    /// A panel that draws only the key of `series`' labelled entries.
    pub fn key(title: &str, series: &[Series]) -> Self {
        Self {
            key: true,
            legend: None,
            series: series
                .iter()
                .filter(|s| s.label.is_some())
                .cloned()
                .collect(),
            ..Self::new(title, "", "")
        }
    }

    /// Adds a series.
    pub fn with(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Adds several series.
    pub fn with_all(mut self, series: impl IntoIterator<Item = Series>) -> Self {
        self.series.extend(series);
        self
    }

    /// Makes the y axis logarithmic.
    pub fn log_y(mut self) -> Self {
        self.log_y = true;
        self
    }

    /// Makes one unit as long on both axes.
    pub fn equal_aspect(mut self) -> Self {
        self.equal_aspect = true;
        self
    }

    /// Fixes the y range.
    pub fn y_range(mut self, low: f64, high: f64) -> Self {
        self.y_range = Some((low, high));
        self
    }

    /// Fixes the x range.
    pub fn x_range(mut self, low: f64, high: f64) -> Self {
        self.x_range = Some((low, high));
        self
    }

    /// Puts the legend at `position`.
    pub fn legend(mut self, position: SeriesLabelPosition) -> Self {
        self.legend = Some(position);
        self
    }

    /// Draws no legend (a [`Panel::key`] elsewhere in the figure holds it).
    pub fn no_legend(mut self) -> Self {
        self.legend = None;
        self
    }
}

/// One SVG file: an optional overall title over a grid of panels.
#[derive(Debug, Clone)]
pub struct Figure {
    /// File name inside the figures folder (listed in the catalogue of `mod.rs`).
    pub file: &'static str,
    /// The overall title (the panels have their own); empty for none.
    pub title: String,
    /// Width and height, px.
    pub size: (u32, u32),
    /// Rows and columns of the panel grid.
    pub grid: (usize, usize),
    /// The panels, row by row.
    pub panels: Vec<Panel>,
}

impl Figure {
    /// A figure of one panel, 900 × 560 px, titled by the panel.
    pub fn single(file: &'static str, panel: Panel) -> Self {
        Self {
            file,
            title: String::new(),
            size: (900, 560),
            grid: (1, 1),
            panels: vec![panel],
        }
    }

    /// The same figure at `size` (width, height) px.
    pub fn sized(mut self, size: (u32, u32)) -> Self {
        self.size = size;
        self
    }

    /// A figure of several panels in a `rows` × `cols` grid under an overall title.
    pub fn grid(
        file: &'static str,
        title: &str,
        size: (u32, u32),
        grid: (usize, usize),
        panels: Vec<Panel>,
    ) -> Self {
        Self {
            file,
            title: title.to_owned(),
            size,
            grid,
            panels,
        }
    }
}

/// Draws `figure` into `dir`, returning the file's path.
///
/// # Errors
/// A panel without any data, a grid too small for the panels, or the backend's I/O error.
pub fn render(figure: &Figure, dir: &Path) -> Result<PathBuf> {
    let path = dir.join(figure.file);
    let (rows, cols) = figure.grid;
    if rows * cols < figure.panels.len() {
        return Err(format!(
            "{}: {} panels in a {rows}×{cols} grid",
            figure.file,
            figure.panels.len()
        )
        .into());
    }
    draw_figure(figure, &path)?;
    Ok(path)
}

/// Draws `figure` into the SVG file `path`.
fn draw_figure(figure: &Figure, path: &Path) -> Result<()> {
    let (rows, cols) = figure.grid;
    let root = SVGBackend::new(path, figure.size).into_drawing_area();
    root.fill(&WHITE)?;
    let body = if figure.title.is_empty() {
        root.clone()
    } else {
        root.titled(
            &figure.title,
            (FONT, FIGURE_TITLE_SIZE).into_font().style(FontStyle::Bold),
        )?
    };
    for (area, panel) in body.split_evenly((rows, cols)).iter().zip(&figure.panels) {
        draw_panel(area, panel)
            .map_err(|e| format!("{}: panel `{}`: {e}", figure.file, panel.title))?;
    }
    root.present()?;
    Ok(())
}

/// The smallest and largest finite value of one coordinate over every point of `panel`.
fn data_bounds(panel: &Panel, coordinate: impl Fn(&(f64, f64)) -> f64) -> Option<(f64, f64)> {
    panel
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .map(coordinate)
        .filter(|v| v.is_finite() && (!panel.log_y || *v > 0.0))
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((f64::min(lo, v), f64::max(hi, v))),
        })
}

/// A linear range around [`lo`, `hi`] with [`PAD`] on each side (a unit span if empty).
fn padded(lo: f64, hi: f64) -> (f64, f64) {
    let span = hi - lo;
    if span > 0.0 {
        (lo - PAD * span, hi + PAD * span)
    } else {
        let half = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        (lo - half, hi + half)
    }
}

/// Grows the ranges so that one unit has the same length in pixels on both axes of a plot
/// area of `pixels` (width, height).
fn equalise(x: (f64, f64), y: (f64, f64), pixels: (u32, u32)) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (f64::from(pixels.0.max(1)), f64::from(pixels.1.max(1)));
    let scale = ((x.1 - x.0) / w).max((y.1 - y.0) / h);
    let grow = |(lo, hi): (f64, f64), px: f64| {
        let mid = 0.5 * (lo + hi);
        (mid - 0.5 * scale * px, mid + 0.5 * scale * px)
    };
    (grow(x, w), grow(y, h))
}

/// The chart builder every panel starts from: title, margins and label areas.
fn builder<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    panel: &Panel,
) -> ChartBuilder<'a, 'b, SVGBackend<'b>> {
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(&panel.title, (FONT, PANEL_TITLE_SIZE))
        .margin(MARGIN)
        .margin_right(MARGIN + 10)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA);
    builder
}

/// Draws one panel into `area`.
fn draw_panel(area: &DrawingArea<SVGBackend<'_>, Shift>, panel: &Panel) -> Result<()> {
    if panel.key {
        return draw_key(area, panel);
    }
    let x_data = data_bounds(panel, |p| p.0).ok_or("no data")?;
    let y_data = data_bounds(panel, |p| p.1).ok_or("no data")?;
    let mut x = panel.x_range.unwrap_or_else(|| padded(x_data.0, x_data.1));
    if panel.log_y {
        let (lo, hi) = panel.y_range.unwrap_or_else(|| {
            (
                10f64.powf(y_data.0.log10().floor()),
                10f64.powf(y_data.1.log10().ceil()),
            )
        });
        let mut chart = builder(area, panel).build_cartesian_2d(x.0..x.1, (lo..hi).log_scale())?;
        let formatter = |v: &f64| format!("{v:.0e}");
        fill(&mut chart, panel, (x, (lo, hi)), Some(&formatter))
    } else {
        let mut y = panel.y_range.unwrap_or_else(|| padded(y_data.0, y_data.1));
        if panel.equal_aspect {
            let pixels = plot_pixels(area);
            (x, y) = equalise(x, y, pixels);
        }
        let mut chart = builder(area, panel).build_cartesian_2d(x.0..x.1, y.0..y.1)?;
        fill(&mut chart, panel, (x, y), None)
    }
}

/// The width and height of the plot area a [`builder`] chart leaves inside `area`: the area
/// less the margins, the label areas and the title's band.
fn plot_pixels(area: &DrawingArea<SVGBackend<'_>, Shift>) -> (u32, u32) {
    let (w, h) = area.dim_in_pixel();
    // The caption's band: its text height and a padding (measured: 24 px at 17 px).
    let title_band = PANEL_TITLE_SIZE + 7;
    (
        w.saturating_sub(2 * MARGIN + 10 + Y_LABEL_AREA),
        h.saturating_sub(2 * MARGIN + X_LABEL_AREA + title_band),
    )
}

/// Draws the mesh, every series (clipped to `ranges`, x then y) and the legend of `panel`
/// on a built chart.
fn fill<'a, 'b: 'a, Y>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, Y>>,
    panel: &Panel,
    ranges: ((f64, f64), (f64, f64)),
    y_formatter: Option<&dyn Fn(&f64) -> String>,
) -> Result<()>
where
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .axis_desc_style((FONT, LABEL_SIZE))
        .label_style((FONT, LABEL_SIZE - 1))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(205, 205, 205))
        .x_labels(8)
        .y_labels(8);
    if let Some(formatter) = y_formatter {
        mesh.y_label_formatter(formatter);
    }
    mesh.draw()?;

    let mut legend = false;
    for series in &panel.series {
        let style = series.style();
        let (x, y) = ranges;
        let inside = |p: &&(f64, f64)| x.0 <= p.0 && p.0 <= x.1 && y.0 <= p.1 && p.1 <= y.1;
        let annotation = match series.kind {
            Kind::Line | Kind::Dashed => {
                // Plotters pins points outside the ranges to the border, so lines are clipped
                // here; the first run is drawn last, to carry the legend entry.
                let mut runs = clip_polyline(&series.points, x, y);
                if runs.is_empty() {
                    runs.push(Vec::new());
                }
                for run in runs.iter().skip(1).chain(runs.iter().take(1)) {
                    if series.kind == Kind::Line {
                        chart.draw_series(LineSeries::new(run.iter().copied(), style))?;
                    } else {
                        chart.draw_series(DashedLineSeries::new(
                            run.iter().copied(),
                            8,
                            5,
                            style,
                        ))?;
                    }
                }
                // An empty series, for the annotation alone.
                chart.draw_series(LineSeries::new(std::iter::empty(), style))?
            }
            Kind::Points(r) | Kind::Rings(r) => chart.draw_series(
                series
                    .points
                    .iter()
                    .filter(inside)
                    .map(|&p| Circle::new(p, r, style)),
            )?,
            Kind::Crosses(r) => chart.draw_series(
                series
                    .points
                    .iter()
                    .filter(inside)
                    .map(|&p| Cross::new(p, r, style)),
            )?,
        };
        if let Some(label) = &series.label {
            legend = true;
            let entry = annotation.label(label);
            // The legend's sample of the series, at pixel (x, y): one closure per kind, since
            // each returns its own element type.
            match series.kind {
                Kind::Line => {
                    entry.legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style))
                }
                Kind::Dashed => entry.legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new([(0, 0), (7, 0)], style)
                        + PathElement::new([(12, 0), (20, 0)], style)
                }),
                Kind::Points(r) | Kind::Rings(r) => {
                    entry.legend(move |(x, y)| Circle::new((x + 10, y), r, style))
                }
                Kind::Crosses(r) => entry.legend(move |(x, y)| Cross::new((x + 10, y), r, style)),
            };
        }
    }
    if let (true, Some(position)) = (legend, panel.legend.clone()) {
        chart
            .configure_series_labels()
            .position(position)
            .label_font((FONT, LEGEND_SIZE))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(170, 170, 170))
            .margin(8)
            .draw()?;
    }
    Ok(())
}

/// Draws a key: the panel's title, then one row per labelled series (its mark, its label).
fn draw_key(area: &DrawingArea<SVGBackend<'_>, Shift>, panel: &Panel) -> Result<()> {
    let area = area.titled(&panel.title, (FONT, PANEL_TITLE_SIZE))?;
    let row = i32::try_from(2 * LEGEND_SIZE)?;
    let (x, mut y) = (i32::try_from(3 * MARGIN)?, i32::try_from(2 * MARGIN)?);
    for series in &panel.series {
        let Some(label) = &series.label else {
            continue;
        };
        let style = series.style();
        match series.kind {
            Kind::Line => area.draw(&PathElement::new([(x, y), (x + 30, y)], style))?,
            Kind::Dashed => {
                area.draw(&PathElement::new([(x, y), (x + 11, y)], style))?;
                area.draw(&PathElement::new([(x + 19, y), (x + 30, y)], style))?;
            }
            Kind::Points(r) | Kind::Rings(r) => area.draw(&Circle::new((x + 15, y), r, style))?,
            Kind::Crosses(r) => area.draw(&Cross::new((x + 15, y), r, style))?,
        }
        let text =
            TextStyle::from((FONT, LABEL_SIZE).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
        area.draw(&Text::new(label.as_str(), (x + 42, y), text))?;
        y += row;
    }
    Ok(())
}

/// The parts of the polyline `points` inside the box `x` × `y`, each a polyline of its own.
fn clip_polyline(points: &[(f64, f64)], x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut run: Vec<(f64, f64)> = Vec::new();
    for pair in points.windows(2) {
        match clip_segment(pair[0], pair[1], x, y) {
            Some(Clipped {
                start: a,
                end: b,
                from_start,
                to_end,
            }) => {
                if !from_start || run.is_empty() {
                    if run.len() > 1 {
                        runs.push(std::mem::take(&mut run));
                    }
                    run.clear();
                    run.push(a);
                }
                run.push(b);
                if !to_end {
                    runs.push(std::mem::take(&mut run));
                }
            }
            None => {
                if run.len() > 1 {
                    runs.push(std::mem::take(&mut run));
                }
                run.clear();
            }
        }
    }
    if run.len() > 1 {
        runs.push(run);
    }
    runs
}

/// The part of a segment inside a box.
struct Clipped {
    /// Where it starts.
    start: (f64, f64),
    /// Where it ends.
    end: (f64, f64),
    /// It starts at the segment's start (and `start` is exactly that point).
    from_start: bool,
    /// It ends at the segment's end (and `end` is exactly that point).
    to_end: bool,
}

/// The part of the segment `a`–`b` inside the box `x` × `y` (Liang–Barsky).
fn clip_segment(a: (f64, f64), b: (f64, f64), x: (f64, f64), y: (f64, f64)) -> Option<Clipped> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-dx, a.0 - x.0),
        (dx, x.1 - a.0),
        (-dy, a.1 - y.0),
        (dy, y.1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
    let (from_start, to_end) = (t0 <= 0.0, t1 >= 1.0);
    Some(Clipped {
        start: if from_start { a } else { at(t0) },
        end: if to_end { b } else { at(t1) },
        from_start,
        to_end,
    })
}

/// Samples `f` at `n` + 1 evenly spaced instants of [`t0`, `t1`].
pub fn sample<T>(t0: f64, t1: f64, n: usize, f: impl FnMut(f64) -> T) -> Vec<T> {
    let n = n.max(1);
    let step = (t1 - t0) / n as f64;
    (0..=n)
        .map(|k| if k == n { t1 } else { t0 + step * k as f64 })
        .map(f)
        .collect()
}

/// The closed polygon (first point repeated) of a circle of `radius` about `centre`.
pub fn circle(centre: (f64, f64), radius: f64) -> Vec<(f64, f64)> {
    sample(0.0, std::f64::consts::TAU, 180, |a| {
        (centre.0 + radius * a.cos(), centre.1 + radius * a.sin())
    })
}

/// The closed convex hull (first point repeated) of `points` (Andrew's monotone chain).
pub fn convex_hull(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut p: Vec<(f64, f64)> = points.to_vec();
    p.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(2 * p.len());
    for pass in [p.clone(), p.iter().rev().copied().collect()] {
        let start = hull.len();
        for q in pass {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull.push(hull[0]);
    hull
}
