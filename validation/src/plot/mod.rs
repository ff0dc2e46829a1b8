//! The figures of the entries: each [`Plot`] drawn by plotters as SVG, in panels as the
//! dissertation's figures (a grid, up to two columns unless [`Plot::columns`] says), line
//! plots or grouped bars, the dissertation's printed values in the colour of the computed
//! series they go with, nice ticks ([`ticks()`]), titles wrapped and legends laid out below
//! each panel (never over the data, never clipped); and the same SVG as PNG ([`png`]).
//! Text is measured with DejaVu Sans (embedded by the `dejavu` crate), the font the PNG is
//! rendered with.

mod raster;
pub mod ticks;

pub use raster::png;

use crate::report::{Plot, Series};
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::sync::Once;
use ticks::{label, padded, ticks, Ticks};

/// Drawing units per display pixel: plotters draws on an integer grid, so the figure is
/// drawn at twice its display size (the SVG's `viewBox`) and lines do not show the grid.
pub const S: u32 = 2;
/// Width of a panel (display px).
const PANEL_W: u32 = 600 * S;
/// Height of a panel's chart, axes included.
const CHART_H: u32 = 360 * S;
/// Height of a legend line.
const LEGEND_LINE: u32 = 18 * S;
/// Height of a title line of a panel.
const TITLE_LINE: u32 = 18 * S;
const FONT: &str = "sans-serif";
const COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // a valid font by construction: the embedded DejaVu Sans
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

/// `v` display pixels in drawing units.
const fn px(v: u32) -> u32 {
    v * S
}

/// `v` display pixels in signed drawing units.
const fn ipx(v: i32) -> i32 {
    v * S as i32
}

/// Width of `text` at `size` (drawing units).
fn text_width(text: &str, size: u32) -> u32 {
    (FONT, size)
        .into_font()
        .box_size(text)
        .map(|(w, _)| w)
        .unwrap_or(text.chars().count() as u32 * size * 6 / 10)
}

/// `text` in lines no wider than `width` at `size` (words are not broken).
fn wrap(text: &str, size: u32, width: u32) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if !line.is_empty() && text_width(&candidate, size) > width {
            lines.push(std::mem::replace(&mut line, word.to_string()));
        } else {
            line = candidate;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// Colour of each series: the k-th computed series gets the k-th colour, the k-th printed
/// series the colour of the k-th computed one.
fn colours(series: &[Series]) -> Vec<RGBColor> {
    let (mut ours, mut printed) = (0, 0);
    series
        .iter()
        .map(|s| {
            let k = if s.printed { &mut printed } else { &mut ours };
            *k += 1;
            COLOURS[(*k - 1) % COLOURS.len()]
        })
        .collect()
}

/// Legend items laid out in lines: `(series index, x offset)` per item.
fn legend_lines(p: &Plot, width: u32) -> Vec<Vec<(usize, u32)>> {
    let mut lines: Vec<Vec<(usize, u32)>> = Vec::new();
    let mut x = 0;
    for (i, s) in p.series.iter().enumerate() {
        let w = px(28) + text_width(&s.label, px(12)) + px(16);
        if lines.is_empty() || (x + w > width && x > 0) {
            lines.push(Vec::new());
            x = 0;
        }
        if let Some(l) = lines.last_mut() {
            l.push((i, x));
        }
        x += w;
    }
    lines
}

fn legend_height(p: &Plot) -> u32 {
    let n = legend_lines(p, PANEL_W - px(20)).len() as u32;
    if n == 0 {
        0
    } else {
        n * LEGEND_LINE + px(8)
    }
}

fn caption_height(p: &Plot) -> u32 {
    wrap(&p.title, px(14), PANEL_W - px(20)).len() as u32 * TITLE_LINE + px(6)
}

/// A linear axis over `lo..hi` whose ticks are exactly the given values ([`ticks`]).
struct Axis {
    lo: f64,
    hi: f64,
    ticks: Vec<f64>,
}

impl Ranged for Axis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let f = (v - self.lo) / (self.hi - self.lo);
        limit.0 + (f * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

type DrawResult<T, DB> = Result<T, DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Renders a plot (all its panels) as SVG text.
pub fn to_svg(plot: &Plot) -> Result<String, String> {
    register_font();
    let panels = plot.all_panels();
    let n = panels.len();
    let cols = if plot.columns > 0 {
        plot.columns.min(n)
    } else {
        n.min(2)
    }
    .max(1);
    let rows = n.div_ceil(cols);
    let width = cols as u32 * PANEL_W;
    let suptitle = if plot.series.is_empty() && !plot.panels.is_empty() {
        wrap(&plot.title, px(16), width - px(40))
    } else {
        Vec::new()
    };
    let title_h = if suptitle.is_empty() {
        0
    } else {
        suptitle.len() as u32 * px(22) + px(10)
    };
    let row_of = |r: usize| &panels[r * cols..((r + 1) * cols).min(n)];
    let caps: Vec<u32> = (0..rows)
        .map(|r| {
            row_of(r)
                .iter()
                .map(|p| caption_height(p))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let legs: Vec<u32> = (0..rows)
        .map(|r| {
            row_of(r)
                .iter()
                .map(|p| legend_height(p))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let row_h: Vec<u32> = (0..rows).map(|r| caps[r] + CHART_H + legs[r]).collect();
    let height = title_h + row_h.iter().sum::<u32>();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        let draw = || -> DrawResult<(), SVGBackend<'_>> {
            root.fill(&WHITE)?;
            for (k, line) in suptitle.iter().enumerate() {
                root.draw(&Text::new(
                    line.clone(),
                    (width as i32 / 2, ipx(8) + ipx(22) * k as i32),
                    (FONT, px(16))
                        .into_font()
                        .style(FontStyle::Bold)
                        .into_text_style(&root)
                        .pos(Pos::new(HPos::Center, VPos::Top)),
                ))?;
            }
            for (i, p) in panels.iter().enumerate() {
                let (r, c) = (i / cols, i % cols);
                let y0 = title_h + row_h[..r].iter().sum::<u32>();
                let area = root
                    .clone()
                    .shrink((c as u32 * PANEL_W, y0), (PANEL_W, row_h[r]));
                draw_panel(&area, p, caps[r], legs[r])?;
            }
            root.present()
        };
        draw().map_err(|e| format!("drawing the figure: {e}"))?;
    }
    // display size: the drawing units over S
    let head = format!(r#"width="{width}" height="{height}" viewBox="0 0 {width} {height}""#);
    let display = format!(
        r#"width="{}" height="{}" viewBox="0 0 {width} {height}""#,
        width / S,
        height / S
    );
    Ok(svg.replacen(&head, &display, 1))
}

/// Data range of the finite points of a panel.
fn data_range(p: &Plot) -> (f64, f64, f64, f64) {
    let mut r = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in p.series.iter().flat_map(|s| s.points.iter()) {
        if x.is_finite() && y.is_finite() {
            r = (r.0.min(x), r.1.max(x), r.2.min(y), r.3.max(y));
        }
    }
    r
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &Plot,
    cap_h: u32,
    leg_h: u32,
) -> DrawResult<(), DB> {
    let (w, _) = area.dim_in_pixel();
    for (k, line) in wrap(&p.title, px(14), w - px(20)).iter().enumerate() {
        area.draw(&Text::new(
            line.clone(),
            (w as i32 / 2, ipx(4) + (TITLE_LINE * k as u32) as i32),
            (FONT, px(14))
                .into_font()
                .into_text_style(area)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))?;
    }
    let chart_area = area.clone().shrink((0, cap_h), (w, CHART_H));
    let legend_area = area.clone().shrink((0, cap_h + CHART_H), (w, leg_h.max(1)));
    let bars = !p.categories.is_empty();
    let (x_lo, x_hi, mut y_lo, mut y_hi) = data_range(p);
    let (x0, x1) = if bars {
        (-0.5, p.categories.len() as f64 - 0.5)
    } else {
        let pad = if p.series.iter().all(|s| !s.markers) {
            0.0
        } else {
            0.03
        };
        padded(x_lo, x_hi, pad)
    };
    if bars {
        y_lo = y_lo.min(0.0);
        y_hi = y_hi.max(0.0);
    }
    if let Some((a, b)) = p.y_range {
        y_lo = y_lo.min(a);
        y_hi = y_hi.max(b);
    }
    let (mut y0, y1) = padded(y_lo, y_hi, 0.05);
    if bars && y_lo >= 0.0 {
        y0 = 0.0;
    }
    let xt = if bars {
        Ticks {
            step: 1.0,
            values: (0..p.categories.len()).map(|i| i as f64).collect(),
        }
    } else {
        ticks(x0, x1, 6)
    };
    let yt = ticks(y0, y1, 6);
    let y_label_w = yt
        .values
        .iter()
        .map(|&v| text_width(&label(v, yt.step), px(12)))
        .max()
        .unwrap_or(px(10))
        + px(36);
    let cat_w = (w.saturating_sub(y_label_w + px(20))) / p.categories.len().max(1) as u32;
    let cat_lines: Vec<Vec<String>> = p
        .categories
        .iter()
        .map(|c| wrap(c, px(11), cat_w.saturating_sub(px(4)).max(px(20))))
        .collect();
    let x_label_h = if bars {
        let desc = if p.x_label.is_empty() { 0 } else { px(20) };
        cat_lines.iter().map(Vec::len).max().unwrap_or(1) as u32 * px(14) + px(10) + desc
    } else {
        px(44)
    };
    let mut chart = ChartBuilder::on(&chart_area)
        .margin_top(px(6))
        .margin_right(px(18))
        .margin_left(px(4))
        .x_label_area_size(x_label_h)
        .y_label_area_size(y_label_w)
        .build_cartesian_2d(
            Axis {
                lo: x0,
                hi: x1,
                ticks: xt.values.clone(),
            },
            Axis {
                lo: y0,
                hi: y1,
                ticks: yt.values.clone(),
            },
        )?;
    let fx = |v: &f64| {
        if bars {
            String::new()
        } else {
            label(*v, xt.step)
        }
    };
    let fy = |v: &f64| label(*v, yt.step);
    let mut mesh = chart.configure_mesh();
    mesh.bold_line_style(RGBColor(225, 225, 225).stroke_width(px(1)))
        .light_line_style(TRANSPARENT)
        .axis_style(BLACK.stroke_width(px(1)))
        .label_style((FONT, px(12)))
        .axis_desc_style((FONT, px(13)))
        .set_all_tick_mark_size(px(5))
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .y_desc(p.y_label.as_str());
    mesh.x_desc(p.x_label.as_str());
    if bars {
        mesh.disable_x_mesh();
    }
    mesh.draw()?;
    if bars {
        let base = chart_area.get_base_pixel();
        for (i, lines) in cat_lines.iter().enumerate() {
            let (x, y) = chart.backend_coord(&(i as f64, y0));
            for (k, line) in lines.iter().enumerate() {
                chart_area.draw(&Text::new(
                    line.clone(),
                    (x - base.0, y - base.1 + ipx(6) + ipx(14) * k as i32),
                    (FONT, px(11))
                        .into_font()
                        .into_text_style(&chart_area)
                        .pos(Pos::new(HPos::Center, VPos::Top)),
                ))?;
            }
        }
        if y0 < 0.0 {
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(x0, 0.0), (x1, 0.0)],
                BLACK.stroke_width(px(1)),
            )))?;
        }
    }
    let colours = colours(&p.series);
    let n_bars = p.series.len().max(1) as f64;
    for (g, (s, &c)) in p.series.iter().zip(&colours).enumerate() {
        let finite = |q: &&(f64, f64)| q.0.is_finite() && q.1.is_finite();
        if bars {
            let bw = 0.8 / n_bars;
            let fill = if s.printed {
                c.mix(0.3).filled()
            } else {
                c.filled()
            };
            for &(i, v) in s.points.iter().filter(finite) {
                let xa = i - 0.4 + g as f64 * bw;
                chart.draw_series([Rectangle::new([(xa, 0.0), (xa + bw, v)], fill)])?;
                if s.printed {
                    chart.draw_series([Rectangle::new(
                        [(xa, 0.0), (xa + bw, v)],
                        c.stroke_width(px(1)),
                    )])?;
                }
            }
        } else if s.printed {
            chart.draw_series(s.points.iter().filter(finite).map(|&q| {
                EmptyElement::at(q)
                    + Rectangle::new(
                        [(-ipx(4), -ipx(4)), (ipx(4), ipx(4))],
                        c.stroke_width(px(2)),
                    )
            }))?;
        } else if s.markers {
            chart.draw_series(
                s.points
                    .iter()
                    .filter(finite)
                    .map(|&q| Circle::new(q, px(3), c.stroke_width(px(1)))),
            )?;
        } else {
            // a line, broken where a point is not finite
            let width = if s.points.len() > 1500 {
                px(1)
            } else {
                px(3) / 2
            };
            for seg in s.points.split(|q| !(q.0.is_finite() && q.1.is_finite())) {
                if seg.len() > 1 {
                    chart
                        .draw_series(LineSeries::new(seg.iter().copied(), c.stroke_width(width)))?;
                }
            }
        }
    }
    draw_legend(&legend_area, p, &colours)
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &Plot,
    colours: &[RGBColor],
) -> DrawResult<(), DB> {
    let (w, _) = area.dim_in_pixel();
    for (k, line) in legend_lines(p, w - px(20)).iter().enumerate() {
        let y = ipx(4) + (LEGEND_LINE * k as u32) as i32;
        for &(i, dx) in line {
            let (s, c) = (&p.series[i], colours[i]);
            let x = ipx(10) + dx as i32;
            let mid = (x + ipx(11), y + ipx(7));
            if !p.categories.is_empty() {
                let fill = if s.printed {
                    c.mix(0.3).filled()
                } else {
                    c.filled()
                };
                area.draw(&Rectangle::new(
                    [(x + ipx(3), y + ipx(2)), (x + ipx(19), y + ipx(13))],
                    fill,
                ))?;
                if s.printed {
                    area.draw(&Rectangle::new(
                        [(x + ipx(3), y + ipx(2)), (x + ipx(19), y + ipx(13))],
                        c.stroke_width(px(1)),
                    ))?;
                }
            } else if s.printed {
                area.draw(&Rectangle::new(
                    [
                        (mid.0 - ipx(4), mid.1 - ipx(4)),
                        (mid.0 + ipx(4), mid.1 + ipx(4)),
                    ],
                    c.stroke_width(px(2)),
                ))?;
            } else if s.markers {
                area.draw(&Circle::new(mid, px(3), c.stroke_width(px(1))))?;
            } else {
                area.draw(&PathElement::new(
                    vec![(x, y + ipx(7)), (x + ipx(22), y + ipx(7))],
                    c.stroke_width(px(2)),
                ))?;
            }
            area.draw(&Text::new(
                s.label.clone(),
                (x + ipx(28), y),
                (FONT, px(12))
                    .into_font()
                    .into_text_style(area)
                    .pos(Pos::new(HPos::Left, VPos::Top)),
            ))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_figure_of_panels_renders_to_svg_and_png() {
        let fig = Plot::figure("Two panels")
            .panel(
                Plot::new("histories", "time (s)", "drift (m)")
                    .line("ours", vec![(0.0, 0.0), (1.0, 1e-17), (2.0, -0.3)])
                    .printed("dissertation", vec![(1.0, 0.1)]),
            )
            .panel(
                Plot::bars("a table", "ratio", &["West end", "Pier top"])
                    .group("seisfe", &[0.4, 0.5])
                    .printed_group("dissertation", &[0.47, f64::NAN]),
            );
        let svg = to_svg(&fig).unwrap();
        assert!(svg.contains("Two panels") && svg.contains("Pier top"));
        assert!(!svg.contains("e-17"), "a near-zero tick label");
        assert_eq!(svg.matches("viewBox").count(), 1);
        let png = png(&svg).unwrap();
        assert_eq!(&png[1..4], b"PNG");
    }
}
