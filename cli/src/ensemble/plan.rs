//! The study plan (`PLAN.toml`) of `seisfe ensemble`: the model script and its variables,
//! the records, the intensity levels, the parameter grid, the response quantities and the
//! IDA options; [`Plan::cases`] expands it into the cases, in plan order.

use super::quantity::Quantity;
use super::records::{self, RecordSpec};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The names of the Tcl variables every case sets; plan variables and parameters must not
/// take them.
pub const CASE_VARIABLES: [&str; 7] = ["record", "scale", "im", "dt", "npts", "caseId", "caseDir"];

/// The `[model]` table.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// The Tcl script, relative to the plan's folder.
    pub script: PathBuf,
    /// More Tcl variables of every case (`--set name=value` overrides one).
    #[serde(default)]
    pub vars: BTreeMap<String, toml::Value>,
}

/// What the intensity of a case measures (`[levels] intensity`).
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Intensity {
    /// The scale factor itself (IM of the unscaled record = 1).
    Scale,
    /// The peak ground acceleration of the scaled record, in g.
    Pga,
}

/// The `[levels]` table: scale factors or target intensities.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Levels {
    /// The intensity measure (default `scale`).
    #[serde(default = "default_intensity")]
    pub intensity: Intensity,
    /// Scale factors of the records (IM = factor x the record's IM).
    pub factors: Option<Vec<f64>>,
    /// Target intensities (scale = target / the record's IM).
    pub targets: Option<Vec<f64>>,
}

fn default_intensity() -> Intensity {
    Intensity::Scale
}

/// The `[ida]` table: collapse and the fragility fit.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IdaSpec {
    /// The quantity on the IDA curves' damage axis (a `[[quantities]]` name).
    pub edp: String,
    /// A case collapses when its EDP reaches this (and when its analysis fails).
    pub collapse_limit: Option<f64>,
    /// Fit a lognormal fragility of collapse by maximum likelihood (`fragility.csv`).
    #[serde(default)]
    pub fragility: bool,
}

/// The `[output]` table.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Keep each case's recorder files under `DIR/cases/ID/`.
    #[serde(default)]
    pub case_files: bool,
}

/// The plan file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlanFile {
    model: ModelSpec,
    records: RecordSpec,
    levels: Levels,
    #[serde(default)]
    params: BTreeMap<String, Vec<toml::Value>>,
    quantities: Vec<Quantity>,
    ida: Option<IdaSpec>,
    #[serde(default)]
    output: OutputSpec,
}

/// One record of the study: its name (as the plan or the manifest gives it) and its file.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    /// The name in `results.csv`.
    pub name: String,
    /// The file (it may be missing: the case then fails with that error).
    pub path: PathBuf,
}

/// One analysis: a record at one level with one combination of parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Position in plan order.
    pub index: usize,
    /// Stable identifier (record, parameters, level): the key of `--resume`.
    pub id: String,
    /// Index into [`Plan::records`].
    pub record: usize,
    /// The level: a scale factor or a target intensity.
    pub level: f64,
    /// The parameter values, in [`Plan::param_names`] order.
    pub params: Vec<String>,
}

/// A checked plan.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The model script (absolute).
    pub script: PathBuf,
    /// The plan variables (after `--set`), as Tcl strings.
    pub vars: Vec<(String, String)>,
    /// The records.
    pub records: Vec<Record>,
    /// The levels.
    pub levels: Levels,
    /// The parameter names (sorted) and their values.
    pub params: Vec<(String, Vec<String>)>,
    /// The response quantities.
    pub quantities: Vec<Quantity>,
    /// IDA options.
    pub ida: Option<IdaSpec>,
    /// Output options.
    pub output: OutputSpec,
}

/// A TOML scalar as the word a Tcl script reads.
fn tcl_word(v: &toml::Value) -> Result<String, String> {
    match v {
        toml::Value::String(s) => Ok(s.clone()),
        toml::Value::Integer(i) => Ok(i.to_string()),
        toml::Value::Float(f) => Ok(f.to_string()),
        toml::Value::Boolean(b) => Ok(if *b { "1" } else { "0" }.to_string()),
        other => Err(format!(
            "expected a number, string or boolean, got {}",
            other.type_str()
        )),
    }
}

/// `s` as a piece of a case id: letters, digits and `.`, `-`, `+` kept, the rest `_`.
fn id_piece(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '+') {
                c
            } else {
                '_'
            }
        })
        .collect()
}

impl Plan {
    /// Reads and checks the plan at `path`; `sets` (`name=value`) override `[model.vars]`.
    pub fn load(path: &Path, sets: &[String]) -> Result<Plan, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read plan '{}': {e}", path.display()))?;
        let file: PlanFile =
            toml::from_str(&text).map_err(|e| format!("plan '{}': {e}", path.display()))?;
        let dir = path
            .canonicalize()
            .ok()
            .and_then(|p| p.parent().map(Path::to_path_buf))
            .unwrap_or_default();
        Self::check(file, &dir, sets).map_err(|e| format!("plan '{}': {e}", path.display()))
    }

    fn check(file: PlanFile, dir: &Path, sets: &[String]) -> Result<Plan, String> {
        let script = dir.join(&file.model.script);
        if !script.is_file() {
            return Err(format!("model script '{}' not found", script.display()));
        }
        let reserved = |name: &str, what: &str| -> Result<(), String> {
            if CASE_VARIABLES.contains(&name) {
                Err(format!(
                    "{what} '{name}' is a variable every case sets ({})",
                    CASE_VARIABLES.join(", ")
                ))
            } else {
                Ok(())
            }
        };
        let mut vars = BTreeMap::new();
        for (name, value) in &file.model.vars {
            reserved(name, "model variable")?;
            vars.insert(
                name.clone(),
                tcl_word(value).map_err(|e| format!("model.vars.{name}: {e}"))?,
            );
        }
        for set in sets {
            let (name, value) = set
                .split_once('=')
                .ok_or_else(|| format!("--set '{set}': expected name=value"))?;
            if !vars.contains_key(name) {
                return Err(format!(
                    "--set {name}: the plan has no model variable '{name}' (its [model.vars]: {})",
                    vars.keys().cloned().collect::<Vec<_>>().join(", ")
                ));
            }
            vars.insert(name.to_string(), value.to_string());
        }
        let mut params = Vec::new();
        for (name, values) in &file.params {
            reserved(name, "parameter")?;
            if vars.contains_key(name) {
                return Err(format!("parameter '{name}' is also a model variable"));
            }
            if values.is_empty() {
                return Err(format!("parameter '{name}' has no values"));
            }
            let words = values
                .iter()
                .map(tcl_word)
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| format!("params.{name}: {e}"))?;
            params.push((name.clone(), words));
        }
        let levels = file.levels;
        let values = match (&levels.factors, &levels.targets) {
            (Some(v), None) | (None, Some(v)) => v,
            _ => return Err("[levels] needs exactly one of factors and targets".into()),
        };
        if values.is_empty() || values.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            return Err("[levels]: the levels must be positive numbers (at least one)".into());
        }
        let records = records::resolve(&file.records)?;
        if file.quantities.is_empty() {
            return Err("the plan keeps no quantity (add [[quantities]])".into());
        }
        let mut names: Vec<&str> = vec![
            "case", "record", "scale", "im", "status", "error", "collapse", "wall_s", "rank",
        ];
        names.extend(params.iter().map(|(n, _)| n.as_str()));
        for q in &file.quantities {
            q.check()?;
            if names.contains(&q.name.as_str()) {
                return Err(format!(
                    "quantity '{}': the name is taken by another column",
                    q.name
                ));
            }
            names.push(&q.name);
        }
        if let Some(ida) = &file.ida {
            if !file.quantities.iter().any(|q| q.name == ida.edp) {
                return Err(format!(
                    "ida.edp '{}' is not a quantity of the plan",
                    ida.edp
                ));
            }
            if ida.fragility && ida.collapse_limit.is_none() {
                return Err("ida.fragility needs ida.collapse_limit".into());
            }
        }
        let plan = Plan {
            script,
            vars: vars.into_iter().collect(),
            records,
            levels,
            params,
            quantities: file.quantities,
            ida: file.ida,
            output: file.output,
        };
        let mut ids = std::collections::BTreeSet::new();
        if let Some(c) = plan.cases().into_iter().find(|c| !ids.insert(c.id.clone())) {
            return Err(format!(
                "two cases have the id '{}' (two records with the same file name, or a \
                 repeated level or parameter value)",
                c.id
            ));
        }
        Ok(plan)
    }

    /// The level values (factors or targets).
    pub fn level_values(&self) -> &[f64] {
        self.levels
            .factors
            .as_deref()
            .or(self.levels.targets.as_deref())
            .unwrap_or_default()
    }

    /// Whether the levels are target intensities (else scale factors).
    pub fn targets(&self) -> bool {
        self.levels.targets.is_some()
    }

    /// The parameter names, in column order.
    pub fn param_names(&self) -> Vec<&str> {
        self.params.iter().map(|(n, _)| n.as_str()).collect()
    }

    /// Every combination of the parameter values (the first name varies slowest).
    fn combinations(&self) -> Vec<Vec<String>> {
        let mut combos = vec![Vec::new()];
        for (_, values) in &self.params {
            combos = combos
                .into_iter()
                .flat_map(|c| {
                    values.iter().map(move |v| {
                        let mut c = c.clone();
                        c.push(v.clone());
                        c
                    })
                })
                .collect();
        }
        combos
    }

    /// The cases in plan order: records, then parameter combinations, then levels.
    pub fn cases(&self) -> Vec<Case> {
        let level_key = if self.targets() { "im" } else { "s" };
        let mut cases = Vec::new();
        for (r, record) in self.records.iter().enumerate() {
            let stem = Path::new(&record.name)
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| record.name.clone());
            for combo in self.combinations() {
                for &level in self.level_values() {
                    let mut id = id_piece(&stem);
                    for ((name, _), value) in self.params.iter().zip(&combo) {
                        id.push_str(&format!("__{}={}", id_piece(name), id_piece(value)));
                    }
                    id.push_str(&format!("__{level_key}={level}"));
                    cases.push(Case {
                        index: cases.len(),
                        id,
                        record: r,
                        level,
                        params: combo.clone(),
                    });
                }
            }
        }
        cases
    }
}
