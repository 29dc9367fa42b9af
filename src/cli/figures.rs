//! Figures (PNG) with plotters: the bitmap backend and the DejaVu Sans font embedded in the binary
//! (the `dejavu` crate), so that no system font library is needed.
//!
//! Every figure keeps its legend in a panel right of the plot, so that no trace is covered; the
//! first curve is drawn solid, the next dashed on top of it, so that two curves that coincide both
//! stay visible; a run that ended early is marked by a cross and its label.

use std::path::Path;
use std::sync::Once;

use anyhow::Context;
use plotters::coord::Shift;
use plotters::prelude::*;

static FONTS: Once = Once::new();

fn register_fonts() {
    FONTS.call_once(|| {
        // The embedded font is valid TTF; a failure here would only drop the text.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

/// One curve: legend label, x values, y values, and where it ended early.
pub struct Curve<'a> {
    /// Legend label.
    pub label: &'a str,
    /// x (e.g. time in s).
    pub x: &'a [f64],
    /// y.
    pub y: &'a [f64],
    /// Why the curve stops before the end of the axis (e.g. "lost synchronism at t = 2.32 s"):
    /// a cross marks its last point, with this text.
    pub ended: Option<String>,
}

/// Size of every figure (px) and the width of its legend panel.
const SIZE: (u32, u32) = (1100, 560);
const LEGEND_WIDTH: u32 = 230;
const COLOURS: [RGBColor; 8] = [
    BLUE,
    RED,
    BLACK,
    GREEN,
    MAGENTA,
    RGBColor(230, 120, 0),
    RGBColor(0, 150, 150),
    RGBColor(120, 80, 30),
];
/// The colour of limit lines.
const LIMIT_COLOUR: RGBColor = RGBColor(130, 130, 130);

/// A horizontal line at `value` (a limit), drawn thin and grey; entries with the same label share
/// one legend line.
pub struct Limit<'a> {
    /// Legend label.
    pub label: &'a str,
    /// Where (y).
    pub value: f64,
}

/// The style of curve `k`: solid for the first, dashed above it for the others, so that the first
/// shows through the gaps where they coincide. (Strokes wider than 2 px come out hollow on
/// plotters' bitmap backend where a trace zigzags.)
fn stroke(k: usize) -> (ShapeStyle, bool) {
    (COLOURS[k % COLOURS.len()].stroke_width(2), k > 0)
}

/// The plot's frame: title, margins (room on the right for the last tick label), label areas.
fn chart_builder<'a, 'b, 'c>(
    plot: &'a DrawingArea<BitMapBackend<'c>, Shift>,
    title: &'b str,
) -> ChartBuilder<'a, 'b, BitMapBackend<'c>> {
    let mut b = ChartBuilder::on(plot);
    b.caption(title, ("sans-serif", 22))
        .margin(12)
        .margin_right(28)
        .x_label_area_size(45)
        .y_label_area_size(75);
    b
}

/// A tick label with no more digits than the axis needs.
fn tick(v: f64, span: f64) -> String {
    let digits = if span >= 5.0 {
        0
    } else {
        (-(span / 5.0).log10().floor()).clamp(0.0, 6.0) as usize
    };
    let t = format!("{v:.digits$}");
    // A value that rounds to zero is written 0, not −0.
    match t.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => t,
    }
}

/// The legend panel: one entry per label with its line style, then the notes (wrapped).
fn draw_legend(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    entries: &[(String, usize)],
    limits: &[&str],
    notes: &[String],
) -> Result<(), Box<dyn std::error::Error>> {
    let font = ("sans-serif", 16).into_font();
    let mut y = 60;
    for (label, k) in entries {
        let (style, dashed) = stroke(*k);
        let from = (10, y + 8);
        let to = (50, y + 8);
        if dashed {
            area.draw(&PathElement::new(vec![from, (22, y + 8)], style))?;
            area.draw(&PathElement::new(vec![(30, y + 8), to], style))?;
        } else {
            area.draw(&PathElement::new(vec![from, to], style))?;
        }
        area.draw(&Text::new(label.clone(), (58, y), font.clone()))?;
        y += 26;
    }
    for label in limits {
        area.draw(&PathElement::new(
            vec![(10, y + 8), (50, y + 8)],
            LIMIT_COLOUR.stroke_width(1),
        ))?;
        area.draw(&Text::new(label.to_string(), (58, y), font.clone()))?;
        y += 26;
    }
    draw_notes(area, y, notes)
}

/// The notes of a legend panel, wrapped, from height `y` (px) down.
fn draw_notes(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    mut y: i32,
    notes: &[String],
) -> Result<(), Box<dyn std::error::Error>> {
    let small = ("sans-serif", 14).into_font();
    for note in notes {
        y += 8;
        for line in wrap(note, 28) {
            area.draw(&Text::new(line, (10, y), small.clone()))?;
            y += 18;
        }
    }
    Ok(())
}

/// `s` in lines of at most about `width` characters, broken at spaces.
fn wrap(s: &str, width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    // Broken at plain spaces only: a no-break space (e.g. in "t = 2.32 s") holds.
    for word in s.split(' ').filter(|w| !w.is_empty()) {
        let last = lines.last_mut().expect("one line");
        if !last.is_empty() && last.chars().count() + 1 + word.chars().count() > width {
            lines.push(word.to_string());
        } else {
            if !last.is_empty() {
                last.push(' ');
            }
            last.push_str(word);
        }
    }
    lines
}

/// A line plot of `curves` with a title, axis labels, the legend beside the plot and `notes`
/// under the legend (e.g. that two curves coincide), 1100 × 560 px.
pub fn line_figure(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    curves: &[Curve<'_>],
    notes: &[String],
) -> anyhow::Result<()> {
    line_figure_with_limits(path, title, x_label, y_label, curves, &[], notes)
}

/// [`line_figure`] with horizontal limit lines (thin, grey).
pub fn line_figure_with_limits(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    curves: &[Curve<'_>],
    limits: &[Limit<'_>],
    notes: &[String],
) -> anyhow::Result<()> {
    register_fonts();
    let finite = |v: &&f64| v.is_finite();
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for c in curves {
        for x in c.x.iter().filter(finite) {
            x0 = x0.min(*x);
            x1 = x1.max(*x);
        }
        for y in c.y.iter().filter(finite) {
            y0 = y0.min(*y);
            y1 = y1.max(*y);
        }
    }
    for l in limits.iter().filter(|l| l.value.is_finite()) {
        y0 = y0.min(l.value);
        y1 = y1.max(l.value);
    }
    if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less) {
        x1 = x0 + 1.0;
    }
    let pad = ((y1 - y0) * 0.05).max(1e-6);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let mut notes = notes.to_vec();
    for c in curves {
        if let Some(e) = &c.ended {
            notes.push(format!("× {}: {e}", c.label));
        }
    }
    let draw = || -> Result<(), Box<dyn std::error::Error>> {
        let root = BitMapBackend::new(path, SIZE).into_drawing_area();
        root.fill(&WHITE)?;
        let (plot, legend) = root.split_horizontally(SIZE.0 - LEGEND_WIDTH);
        let mut chart = chart_builder(&plot, title).build_cartesian_2d(x0..x1, y0..y1)?;
        let (xs, ys) = (x1 - x0, y1 - y0);
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_label_formatter(&|v| tick(*v, xs))
            .y_label_formatter(&|v| tick(*v, ys))
            .label_style(("sans-serif", 15))
            .draw()?;
        for (k, c) in curves.iter().enumerate() {
            let points = c.x.iter().zip(c.y).map(|(x, y)| (*x, *y));
            let (style, dashed) = stroke(k);
            if dashed {
                chart.draw_series(DashedLineSeries::new(points, 12, 7, style))?;
            } else {
                chart.draw_series(LineSeries::new(points, style))?;
            }
            if c.ended.is_some()
                && let (Some(&x), Some(&y)) = (c.x.last(), c.y.last())
            {
                let colour = COLOURS[k % COLOURS.len()];
                chart.draw_series(std::iter::once(Cross::new(
                    (x, y),
                    9,
                    colour.stroke_width(3),
                )))?;
                let label = format!("{}: {}", c.label, c.ended.as_deref().unwrap_or_default());
                chart.draw_series(std::iter::once(
                    EmptyElement::at((x, y))
                        + Text::new(label, (12, -22), ("sans-serif", 15).into_font()),
                ))?;
            }
        }
        let limit_style = LIMIT_COLOUR.stroke_width(1);
        for l in limits {
            chart.draw_series(DashedLineSeries::new(
                [(x0, l.value), (x1, l.value)],
                4,
                4,
                limit_style,
            ))?;
        }
        let entries: Vec<(String, usize)> = curves
            .iter()
            .enumerate()
            .map(|(k, c)| (c.label.to_string(), k))
            .collect();
        let mut limit_labels: Vec<&str> = Vec::new();
        for l in limits {
            if !limit_labels.contains(&l.label) {
                limit_labels.push(l.label);
            }
        }
        draw_legend(&legend, &entries, &limit_labels, &notes)?;
        root.present()?;
        Ok(())
    };
    draw()
        .map_err(|e| anyhow::anyhow!("{e}"))
        .with_context(|| format!("drawing {}", path.display()))
}

/// One series of [`log_figure`]: label and (x, y) points (y > 0).
pub struct Points<'a> {
    /// Legend label.
    pub label: &'a str,
    /// The points.
    pub points: Vec<(f64, f64)>,
}

/// Points joined by lines on a logarithmic y axis (x linear), with markers at the points, the
/// legend beside the plot and `notes` under it, 1100 × 560 px. Points with y ≤ 0 are left out.
pub fn log_figure(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Points<'_>],
    notes: &[String],
) -> anyhow::Result<()> {
    register_fonts();
    let pts = || {
        series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|(x, y)| x.is_finite() && y.is_finite() && *y > 0.0)
    };
    let x0 = pts().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let x1 = pts().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
    let y0 = pts().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let y1 = pts().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    anyhow::ensure!(
        x0.is_finite() && y0.is_finite(),
        "{}: no positive point to plot",
        path.display()
    );
    let xpad = ((x1 - x0) * 0.04).max(0.5);
    let (x0, x1) = (x0 - xpad, x1 + xpad);
    let (y0, y1) = (y0 / 2.0, y1 * 2.0);
    let draw = || -> Result<(), Box<dyn std::error::Error>> {
        let root = BitMapBackend::new(path, SIZE).into_drawing_area();
        root.fill(&WHITE)?;
        let (plot, legend) = root.split_horizontally(SIZE.0 - LEGEND_WIDTH);
        let mut chart =
            chart_builder(&plot, title).build_cartesian_2d(x0..x1, (y0..y1).log_scale())?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .label_style(("sans-serif", 15))
            .draw()?;
        for (k, s) in series.iter().enumerate() {
            let colour = COLOURS[(k / 2) % COLOURS.len()];
            let p: Vec<(f64, f64)> = s.points.iter().copied().filter(|(_, y)| *y > 0.0).collect();
            if k % 2 == 0 {
                chart.draw_series(LineSeries::new(p.clone(), colour.stroke_width(2)))?;
                chart.draw_series(p.iter().map(|&q| Circle::new(q, 5, colour.filled())))?;
            } else {
                chart.draw_series(DashedLineSeries::new(
                    p.clone(),
                    10,
                    6,
                    colour.stroke_width(2),
                ))?;
                chart.draw_series(
                    p.iter()
                        .map(|&q| TriangleMarker::new(q, 7, colour.stroke_width(2))),
                )?;
            }
        }
        let font = ("sans-serif", 15).into_font();
        let mut y = 60;
        for (k, s) in series.iter().enumerate() {
            let colour = COLOURS[(k / 2) % COLOURS.len()];
            if k % 2 == 0 {
                legend.draw(&PathElement::new(
                    vec![(10, y + 8), (50, y + 8)],
                    colour.stroke_width(2),
                ))?;
                legend.draw(&Circle::new((30, y + 8), 5, colour.filled()))?;
            } else {
                legend.draw(&PathElement::new(
                    vec![(10, y + 8), (22, y + 8)],
                    colour.stroke_width(2),
                ))?;
                legend.draw(&PathElement::new(
                    vec![(38, y + 8), (50, y + 8)],
                    colour.stroke_width(2),
                ))?;
                legend.draw(&TriangleMarker::new((30, y + 8), 7, colour.stroke_width(2)))?;
            }
            legend.draw(&Text::new(s.label.to_string(), (58, y), font.clone()))?;
            y += 24;
        }
        draw_notes(&legend, y, notes)?;
        root.present()?;
        Ok(())
    };
    draw()
        .map_err(|e| anyhow::anyhow!("{e}"))
        .with_context(|| format!("drawing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_carry_the_digits_the_span_needs() {
        assert_eq!(tick(10.0, 10.0), "10");
        assert_eq!(tick(0.97, 0.03), "0.970");
        assert_eq!(tick(250.0, 900.0), "250");
    }

    /// A figure with a run that ends early and two coincident curves draws (the PNG is for a
    /// look: GRIDFMU_KEEP_FIGURE=path keeps it there).
    #[test]
    fn a_run_that_ends_early_is_marked() {
        let t: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
        let a: Vec<f64> = t
            .iter()
            .map(|x| (x * 3.0).sin() * (-x / 4.0).exp())
            .collect();
        let b = a.clone();
        let lost: Vec<f64> = t[..400].iter().map(|x| (x * 3.0).sin() * x / 2.0).collect();
        let curves = [
            Curve {
                label: "designed",
                x: &t,
                y: &a,
                ended: None,
            },
            Curve {
                label: "design-b",
                x: &t,
                y: &b,
                ended: None,
            },
            Curve {
                label: "vc",
                x: &t[..400],
                y: &lost,
                ended: Some("lost synchronism at t\u{a0}=\u{a0}3.99\u{a0}s".into()),
            },
        ];
        let path = std::env::var_os("GRIDFMU_KEEP_FIGURE")
            .map(std::path::PathBuf::from)
            .unwrap_or_else(|| {
                std::env::temp_dir().join(format!("gridfmu-fig-{}.png", std::process::id()))
            });
        line_figure(
            &path,
            "test",
            "time (s)",
            "y (pu)",
            &curves,
            &["designed and design-b coincide".into()],
        )
        .unwrap();
        let size = std::fs::metadata(&path).unwrap().len();
        assert!(size > 10_000, "{size} bytes");
        if std::env::var_os("GRIDFMU_KEEP_FIGURE").is_none() {
            let _ = std::fs::remove_file(&path);
        }
    }

    #[test]
    fn notes_wrap_at_spaces() {
        let w = wrap("designed and design-b coincide to 1.2e-5 pu", 20);
        assert!(w.iter().all(|l| l.chars().count() <= 20), "{w:?}");
        assert_eq!(w.join(" "), "designed and design-b coincide to 1.2e-5 pu");
    }
}
