//! What an entry reports: inputs, checks against references, a plot, the time it took.

use serde::Serialize;

/// How an entry's inputs relate to the dissertation's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// The dissertation's own inputs.
    Exact,
    /// Its method with inputs we had to choose (said in the entry's inputs).
    Substitute,
    /// Needs data we lack.
    Missing,
}

impl Status {
    /// Lower-case name as printed by `list`.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Exact => "exact",
            Status::Substitute => "substitute",
            Status::Missing => "missing",
        }
    }
}

/// One numeric check: `pass = |value - reference| <= tolerance` (tolerance in `unit`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Check {
    /// What is compared.
    pub name: String,
    /// Our value.
    pub value: f64,
    /// The reference value (OpenSees, the dissertation, theory).
    pub reference: f64,
    /// Allowed absolute difference.
    pub tolerance: f64,
    /// Unit of value, reference and tolerance.
    pub unit: String,
    /// Whether it passed.
    pub pass: bool,
}

impl Check {
    /// An absolute-tolerance check.
    pub fn abs(
        name: impl Into<String>,
        value: f64,
        reference: f64,
        tolerance: f64,
        unit: &str,
    ) -> Self {
        let pass = (value - reference).abs() <= tolerance && value.is_finite();
        Self {
            name: name.into(),
            value,
            reference,
            tolerance,
            unit: unit.to_string(),
            pass,
        }
    }

    /// A relative check: tolerance = `rel * |reference|`.
    pub fn rel(name: impl Into<String>, value: f64, reference: f64, rel: f64, unit: &str) -> Self {
        Self::abs(name, value, reference, rel * reference.abs(), unit)
    }

    /// `value <= bound` expressed as a check against the bound (reference = bound,
    /// tolerance 0 when violated).
    pub fn at_most(name: impl Into<String>, value: f64, bound: f64, unit: &str) -> Self {
        let pass = value <= bound && value.is_finite();
        Self {
            name: name.into(),
            value,
            reference: bound,
            tolerance: (bound - value).max(0.0),
            unit: unit.to_string(),
            pass,
        }
    }
}

/// A line, a set of markers or a group of bars of a plot panel.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Points (for bars: `(category index, value)`).
    pub points: Vec<(f64, f64)>,
    /// Draw markers instead of a line.
    pub markers: bool,
    /// The dissertation's printed values (drawn as open squares, or as pale outlined bars,
    /// in the colour of the computed series of the same rank).
    pub printed: bool,
}

/// A figure: one panel (its own series) followed by further [`Plot::panels`], as the
/// dissertation's figures of several parts. A panel is a line plot, or grouped bars when
/// [`Plot::categories`] is not empty (a table: each series one bar per category).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Plot {
    /// Title (of the first panel; of the whole figure when this plot has no series of its
    /// own but panels).
    pub title: String,
    /// x axis label.
    pub x_label: String,
    /// y axis label.
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// Category names of a grouped-bar panel (empty: a line plot).
    pub categories: Vec<String>,
    /// Further panels, drawn after this one in a grid.
    pub panels: Vec<Plot>,
    /// Columns of the panel grid (0: up to 2).
    pub columns: usize,
    /// Least y range to show `(lo, hi)` (the data may widen it).
    pub y_range: Option<(f64, f64)>,
}

impl Plot {
    /// A plot with a title and axis labels.
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            ..Self::default()
        }
    }

    /// A figure of several panels under a common title (add them with [`Plot::panel`]).
    pub fn figure(title: &str) -> Self {
        Self::new(title, "", "")
    }

    /// A grouped-bar panel (a table): one bar per category and series
    /// ([`Plot::group`], [`Plot::printed_group`]); name the categories' axis with
    /// [`Plot::x_label`].
    pub fn bars(title: &str, y_label: &str, categories: &[&str]) -> Self {
        Self {
            categories: categories.iter().map(|c| c.to_string()).collect(),
            ..Self::new(title, "", y_label)
        }
    }

    /// Sets the x axis label.
    pub fn x_label(mut self, label: &str) -> Self {
        self.x_label = label.into();
        self
    }

    fn push(mut self, label: &str, points: Vec<(f64, f64)>, markers: bool, printed: bool) -> Self {
        self.series.push(Series {
            label: label.into(),
            points,
            markers,
            printed,
        });
        self
    }

    /// Adds a line.
    pub fn line(self, label: &str, points: Vec<(f64, f64)>) -> Self {
        self.push(label, points, false, false)
    }

    /// Adds markers.
    pub fn markers(self, label: &str, points: Vec<(f64, f64)>) -> Self {
        self.push(label, points, true, false)
    }

    /// Adds the dissertation's printed values (open squares).
    pub fn printed(self, label: &str, points: Vec<(f64, f64)>) -> Self {
        self.push(label, points, true, true)
    }

    /// Adds a group of bars, one value per category (NaN: no bar).
    pub fn group(self, label: &str, values: &[f64]) -> Self {
        let pts = values
            .iter()
            .enumerate()
            .map(|(i, &v)| (i as f64, v))
            .collect();
        self.push(label, pts, false, false)
    }

    /// Adds the dissertation's printed values of a table as a group of bars.
    pub fn printed_group(self, label: &str, values: &[f64]) -> Self {
        let pts = values
            .iter()
            .enumerate()
            .map(|(i, &v)| (i as f64, v))
            .collect();
        self.push(label, pts, false, true)
    }

    /// Adds a further panel.
    pub fn panel(mut self, panel: Plot) -> Self {
        self.panels.push(panel);
        self
    }

    /// Sets the columns of the panel grid.
    pub fn columns(mut self, columns: usize) -> Self {
        self.columns = columns;
        self
    }

    /// Shows at least `lo..hi` on the y axis.
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    /// The panels to draw: this plot (when it has series) and every further panel, nested
    /// ones flattened.
    pub fn all_panels(&self) -> Vec<&Plot> {
        let mut v = Vec::new();
        if !self.series.is_empty() || self.panels.is_empty() {
            v.push(self);
        }
        for p in &self.panels {
            v.extend(p.all_panels());
        }
        v
    }
}

/// The result of running an entry.
#[derive(Clone, Debug, Default)]
pub struct Outcome {
    /// Inputs (parameters, files, choices made).
    pub inputs: serde_json::Value,
    /// The checks.
    pub checks: Vec<Check>,
    /// The figure.
    pub plot: Option<Plot>,
    /// Extra tables (e.g. the reproduced table's columns).
    pub tables: serde_json::Value,
}

/// The JSON file written per entry (ARCHITECTURE.md, validation contract).
#[derive(Clone, Debug, Serialize)]
pub struct EntryReport {
    /// Entry id.
    pub id: String,
    /// Title.
    pub title: String,
    /// exact / substitute / missing.
    pub status: Status,
    /// Inputs.
    pub inputs: serde_json::Value,
    /// Checks.
    pub checks: Vec<Check>,
    /// Tables.
    pub tables: serde_json::Value,
    /// Wall time.
    pub seconds: f64,
}
