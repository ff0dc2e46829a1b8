//! The outputs of an IDA plan: `ida.csv`, the IDA curves (one per record and parameter
//! combination: the EDP against the intensity, ascending, with the collapse flag), and
//! `fragility.csv`, the lognormal collapse fragility of each parameter combination fitted
//! by maximum likelihood ([`super::fragility`]) to every case with a known collapse flag.

use super::csv;
use super::fragility;
use super::plan::Plan;
use super::results::{write_atomically, Row};
use std::collections::HashMap;
use std::hash::Hash;
use std::path::Path;

/// `rows` grouped by `key`, the groups in the order of their first row.
fn grouped<'a, K: Clone + Eq + Hash>(
    rows: impl Iterator<Item = &'a Row>,
    key: impl Fn(&Row) -> K,
) -> Vec<(K, Vec<&'a Row>)> {
    let mut at: HashMap<K, usize> = HashMap::new();
    let mut groups: Vec<(K, Vec<&'a Row>)> = Vec::new();
    for row in rows {
        let k = key(row);
        let i = *at.entry(k.clone()).or_insert_with(|| {
            groups.push((k, Vec::new()));
            groups.len() - 1
        });
        groups[i].1.push(row);
    }
    groups
}

/// Writes `ida.csv` (and `fragility.csv` when the plan asks) into `dir` from the rows in
/// plan order; gives one line per fragility for the summary.
pub fn write(dir: &Path, plan: &Plan, rows: &[&Row]) -> Result<Vec<String>, String> {
    let Some(ida) = &plan.ida else {
        return Ok(Vec::new());
    };
    let k = plan
        .quantities
        .iter()
        .position(|q| q.name == ida.edp)
        .ok_or_else(|| format!("ida.edp '{}' is not a quantity", ida.edp))?;
    let names = plan.param_names();
    // curves of (record, parameters) in plan order, points sorted by intensity
    let curves = grouped(rows.iter().filter(|r| r.im.is_some()).copied(), |r| {
        (r.record.clone(), r.params.clone())
    });
    let mut head = vec!["record".to_string()];
    head.extend(names.iter().map(|n| n.to_string()));
    head.extend([
        "im".into(),
        ida.edp.clone(),
        "status".into(),
        "collapse".into(),
    ]);
    let mut text = csv::line(&head) + "\n";
    for ((record, params), mut points) in curves {
        points.sort_by(|a, b| a.im.partial_cmp(&b.im).unwrap_or(std::cmp::Ordering::Equal));
        for p in points {
            let mut f = vec![record.clone()];
            f.extend(params.iter().cloned());
            f.push(p.im.map(|v| v.to_string()).unwrap_or_default());
            f.push(p.quantities[k].map(|v| v.to_string()).unwrap_or_default());
            f.push(p.status.word().into());
            f.push(match p.collapse {
                Some(c) => u8::from(c).to_string(),
                None => String::new(),
            });
            text.push_str(&(csv::line(&f) + "\n"));
        }
    }
    write_atomically(&dir.join("ida.csv"), &text)?;
    if !ida.fragility {
        return Ok(Vec::new());
    }
    let known = rows
        .iter()
        .filter(|r| r.im.is_some() && r.collapse.is_some())
        .copied();
    let groups = grouped(known, |r| r.params.clone());
    let mut head: Vec<String> = names.iter().map(|n| n.to_string()).collect();
    head.extend(
        [
            "theta",
            "beta",
            "cases",
            "collapses",
            "log_likelihood",
            "error",
        ]
        .map(String::from),
    );
    let mut text = csv::line(&head) + "\n";
    let mut summary = Vec::new();
    for (params, rows) in &groups {
        let data: Vec<(f64, bool)> = rows
            .iter()
            .filter_map(|r| Some((r.im?, r.collapse?)))
            .collect();
        let collapses = data.iter().filter(|d| d.1).count();
        let label: Vec<String> = names
            .iter()
            .zip(params)
            .map(|(n, v)| format!("{n}={v}"))
            .collect();
        let mut f = params.clone();
        match fragility::fit(&data) {
            Ok(fit) => {
                f.extend([
                    fit.theta.to_string(),
                    fit.beta.to_string(),
                    data.len().to_string(),
                    collapses.to_string(),
                    fit.log_likelihood.to_string(),
                    String::new(),
                ]);
                summary.push(format!(
                    "fragility {}: theta {:.4}, beta {:.4} ({collapses} collapses in {} cases)",
                    label.join(" "),
                    fit.theta,
                    fit.beta,
                    data.len()
                ));
            }
            Err(e) => {
                f.extend([
                    String::new(),
                    String::new(),
                    data.len().to_string(),
                    collapses.to_string(),
                    String::new(),
                    e.clone(),
                ]);
                summary.push(format!("fragility {}: {e}", label.join(" ")));
            }
        }
        text.push_str(&(csv::line(&f) + "\n"));
    }
    write_atomically(&dir.join("fragility.csv"), &text)?;
    Ok(summary)
}
