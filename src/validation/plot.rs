//! SVG plots for the reports (plotters, SVG backend: text is left to the viewer's fonts).

use plotters::prelude::*;
use std::path::Path;

/// One scatter panel: points (x, y, filled?) on [0, max]^2 with the identity line.
pub struct Panel<'a> {
    pub title: String,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub points: Vec<(f64, f64, bool)>,
    pub max: f64,
}

/// A grid of scatter panels in one SVG file; `legend` names the filled (true) and open (false) points.
pub fn scatter_grid(path: &Path, panels: &[Panel], cols: usize, caption: &str, legend: &[(&str, bool)]) -> Result<(), String> {
    let rows = panels.len().div_ceil(cols);
    let (w, h) = (300 * cols as u32, 280 * rows as u32 + 40);
    let root = SVGBackend::new(path, (w, h)).into_drawing_area();
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (top, body) = root.split_vertically(40);
    top.draw(&Text::new(caption.to_string(), (10, 12), ("sans-serif", 18).into_font())).map_err(|e| err(&e))?;
    let mut x = w as i32 - 170 * legend.len() as i32;
    for (label, filled) in legend {
        top.draw(&Circle::new((x, 20), 4, point_style(*filled))).map_err(|e| err(&e))?;
        top.draw(&Text::new(label.to_string(), (x + 10, 12), ("sans-serif", 15).into_font())).map_err(|e| err(&e))?;
        x += 170;
    }
    for (area, p) in body.split_evenly((rows, cols)).iter().zip(panels) {
        let mut chart = ChartBuilder::on(area)
            .caption(&p.title, ("sans-serif", 15))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(36)
            .build_cartesian_2d(0.0..p.max, 0.0..p.max)
            .map_err(|e| err(&e))?;
        chart.configure_mesh().x_desc(p.x_label).y_desc(p.y_label).x_labels(5).y_labels(5).draw().map_err(|e| err(&e))?;
        chart.draw_series(LineSeries::new([(0.0, 0.0), (p.max, p.max)], BLACK.mix(0.3))).map_err(|e| err(&e))?;
        chart
            .draw_series(p.points.iter().map(|&(x, y, filled)| Circle::new((x.min(p.max), y.min(p.max)), 3, point_style(filled))))
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))
}

fn point_style(filled: bool) -> ShapeStyle {
    if filled {
        BLACK.filled()
    } else {
        RGBColor(150, 150, 150).filled()
    }
}

/// Lines y(x), one per series (name, points), on explicit axis ranges.
pub fn lines(path: &Path, title: &str, x_label: &str, y_label: &str, x: (f64, f64), y: (f64, f64), series: &[(String, Vec<(f64, f64)>)]) -> Result<(), String> {
    let root = SVGBackend::new(path, (640, 420)).into_drawing_area();
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(48)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(|e| err(&e))?;
    chart.configure_mesh().x_desc(x_label).y_desc(y_label).draw().map_err(|e| err(&e))?;
    let palette = [BLACK, RED, BLUE, GREEN, MAGENTA, CYAN];
    for (i, (name, pts)) in series.iter().enumerate() {
        let color = palette[i % palette.len()];
        chart
            .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(name.clone())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}

/// One panel of grouped bars: a value per category and series (NaN draws no bar).
pub struct Bars<'a> {
    pub y_label: &'a str,
    pub y: (f64, f64),
    pub categories: &'a [String],
    pub series: Vec<(String, Vec<f64>)>,
}

/// Panels of grouped bars stacked in one SVG, one legend for the series.
pub fn grouped_bars(path: &Path, title: &str, panels: &[Bars]) -> Result<(), String> {
    let (w, h) = (960u32, 60 + 320 * panels.len() as u32);
    let root = SVGBackend::new(path, (w, h)).into_drawing_area();
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (top, body) = root.split_vertically(60);
    top.draw(&Text::new(title.to_string(), (10, 8), ("sans-serif", 18).into_font())).map_err(|e| err(&e))?;
    let palette = [RGBColor(60, 60, 60), RGBColor(200, 60, 40), RGBColor(70, 120, 200), RGBColor(120, 180, 90)];
    if let Some(first) = panels.first() {
        let mut x = 10;
        for (i, (name, _)) in first.series.iter().enumerate() {
            top.draw(&Rectangle::new([(x, 36), (x + 14, 50)], palette[i % palette.len()].filled())).map_err(|e| err(&e))?;
            top.draw(&Text::new(name.clone(), (x + 20, 36), ("sans-serif", 14).into_font())).map_err(|e| err(&e))?;
            x += 30 + 8 * name.len() as i32;
        }
    }
    for (area, p) in body.split_evenly((panels.len(), 1)).iter().zip(panels) {
        let n = p.categories.len();
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..n as f64, p.y.0..p.y.1)
            .map_err(|e| err(&e))?;
        let cats = p.categories;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(n * 2 + 1)
            .x_label_formatter(&|x| {
                let k = x.floor() as usize;
                if (x - k as f64 - 0.5).abs() < 1e-6 && k < n { cats[k].clone() } else { String::new() }
            })
            .y_desc(p.y_label)
            .draw()
            .map_err(|e| err(&e))?;
        chart.draw_series(LineSeries::new([(0.0, 0.0), (n as f64, 0.0)], BLACK.mix(0.5))).map_err(|e| err(&e))?;
        let width = 0.8 / p.series.len().max(1) as f64;
        for (s, (_, values)) in p.series.iter().enumerate() {
            let color = palette[s % palette.len()];
            let bars = values.iter().enumerate().filter(|(_, v)| v.is_finite()).map(|(k, &v)| {
                let x0 = k as f64 + 0.1 + s as f64 * width;
                Rectangle::new([(x0, 0.0f64.clamp(p.y.0, p.y.1)), (x0 + width * 0.9, v.clamp(p.y.0, p.y.1))], color.filled())
            });
            chart.draw_series(bars).map_err(|e| err(&e))?;
        }
    }
    root.present().map_err(|e| err(&e))
}
