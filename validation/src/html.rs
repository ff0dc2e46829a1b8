//! `index.html`: the report of a run that a reader opens in a browser. A summary table of
//! every entry (id, title, status, checks passed and failed, time), then per entry its
//! failing checks listed, its figure inline (the PNG, linked to the SVG), every check in a
//! collapsible table and links to its JSON.

use crate::registry::Entry;
use crate::report::{Check, EntryReport};
use std::fmt::Write;
use std::path::Path;

/// What became of one entry of the run.
pub struct Ran<'a> {
    /// The entry.
    pub entry: &'a Entry,
    /// Its report, or why it could not run.
    pub result: Result<EntryReport, String>,
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        format!("{v}")
    } else if v.abs() >= 1e5 || v.abs() < 1e-3 {
        format!("{v:.4e}")
    } else {
        format!("{:.5}", v)
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    }
}

fn check_rows(checks: &[&Check]) -> String {
    let mut s = String::from(
        "<table class=\"checks\"><tr><th></th><th>check</th><th>value</th><th>reference</th><th>tolerance</th><th>unit</th></tr>\n",
    );
    for c in checks {
        let _ = writeln!(
            s,
            "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            if c.pass { "pass" } else { "fail" },
            if c.pass { "&#10003;" } else { "&#10007;" },
            esc(&c.name),
            num(c.value),
            num(c.reference),
            num(c.tolerance),
            esc(&c.unit)
        );
    }
    s.push_str("</table>\n");
    s
}

/// Width of a PNG file (its IHDR chunk), if it is one.
fn png_width(path: &Path) -> Option<u32> {
    let bytes = std::fs::read(path).ok()?;
    let w = bytes.get(16..20)?;
    (bytes.get(1..4)? == b"PNG").then(|| u32::from_be_bytes([w[0], w[1], w[2], w[3]]))
}

/// Writes `out/index.html` for the entries run (`seconds`: the run's wall time).
pub fn write_index(out: &Path, ran: &[Ran<'_>], quick: bool, seconds: f64) -> std::io::Result<()> {
    let mut s = String::new();
    let (mut passed, mut failed, mut errors) = (0, 0, 0);
    for r in ran {
        match &r.result {
            Ok(rep) if rep.checks.iter().all(|c| c.pass) => passed += 1,
            Ok(_) => failed += 1,
            Err(_) => errors += 1,
        }
    }
    let _ = write!(
        s,
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>seisfe validation report</title>
<style>
body {{ font-family: "DejaVu Sans", Arial, sans-serif; margin: 2em auto; max-width: 1260px; color: #222; }}
h1 {{ margin-bottom: 0.2em; }}
table {{ border-collapse: collapse; }}
td, th {{ padding: 3px 8px; border-bottom: 1px solid #ddd; text-align: left; vertical-align: top; font-size: 14px; }}
.summary td:nth-child(4), .summary td:nth-child(5), .summary td:nth-child(6) {{ text-align: right; }}
.fail td:first-child, .bad {{ color: #b00; font-weight: bold; }}
.pass td:first-child, .good {{ color: #080; }}
.status {{ font-size: 12px; padding: 1px 6px; border-radius: 3px; background: #eee; }}
.status.exact {{ background: #d7f0d7; }} .status.substitute {{ background: #fdf0c8; }} .status.missing {{ background: #f4d0d0; }}
section {{ border-top: 2px solid #888; margin-top: 2em; padding-top: 0.5em; }}
section img {{ max-width: 100%; border: 1px solid #ddd; }}
.checks td:nth-child(3), .checks td:nth-child(4), .checks td:nth-child(5) {{ font-family: monospace; text-align: right; }}
</style></head><body>
<h1>seisfe: the dissertation's figures and tables</h1>
<p>{} entries{}: <span class="good">{passed} pass every check</span>, <span class="{}">{failed} fail some</span>, <span class="{}">{errors} could not run</span>. Wall time {:.0} s.
Status: <span class="status exact">exact</span> the dissertation's inputs, <span class="status substitute">substitute</span> its method on inputs we chose (said in the entry's JSON), <span class="status missing">missing</span> data we lack.</p>
<table class="summary"><tr><th>id</th><th>title</th><th>status</th><th>checks passed</th><th>failed</th><th>time (s)</th></tr>
"#,
        ran.len(),
        if quick { " (quick forms)" } else { "" },
        if failed > 0 { "bad" } else { "good" },
        if errors > 0 { "bad" } else { "good" },
        seconds
    );
    for r in ran {
        let e = r.entry;
        let (ok, bad, t) = match &r.result {
            Ok(rep) => {
                let bad = rep.checks.iter().filter(|c| !c.pass).count();
                (
                    (rep.checks.len() - bad).to_string(),
                    bad.to_string(),
                    format!("{:.1}", rep.seconds),
                )
            }
            Err(_) => ("-".into(), "error".into(), "-".into()),
        };
        let _ = writeln!(
            s,
            "<tr><td><a href=\"#{id}\">{id}</a></td><td>{}</td><td><span class=\"status {st}\">{st}</span></td><td>{ok}</td><td class=\"{}\">{bad}</td><td>{t}</td></tr>",
            esc(e.title),
            if bad == "0" { "good" } else { "bad" },
            id = esc(e.id),
            st = e.status.as_str(),
        );
    }
    s.push_str("</table>\n");
    for r in ran {
        let e = r.entry;
        let id = esc(e.id);
        let _ = writeln!(
            s,
            "<section id=\"{id}\"><h2>{id}: {}</h2><p><span class=\"status {st}\">{st}</span>",
            esc(e.title),
            st = e.status.as_str()
        );
        match &r.result {
            Err(msg) => {
                let _ = writeln!(
                    s,
                    " <span class=\"bad\">could not run: {}</span></p>",
                    esc(msg)
                );
            }
            Ok(rep) => {
                let bad: Vec<&Check> = rep.checks.iter().filter(|c| !c.pass).collect();
                let _ = writeln!(
                    s,
                    " {} of {} checks pass, {:.1} s. <a href=\"{id}.json\">{id}.json</a> (inputs, checks, tables)</p>",
                    rep.checks.len() - bad.len(),
                    rep.checks.len(),
                    rep.seconds
                );
                if !bad.is_empty() {
                    let _ = writeln!(
                        s,
                        "<p class=\"bad\">Failing checks:</p>{}",
                        check_rows(&bad)
                    );
                }
                if let Some(w) = png_width(&out.join(format!("{}.png", e.id))) {
                    // shown at the figure's display size (the PNG has S pixels per pixel)
                    let _ = writeln!(
                        s,
                        "<p><a href=\"{id}.svg\"><img src=\"{id}.png\" width=\"{}\" alt=\"figure of {id}\" loading=\"lazy\"></a></p>",
                        w / crate::plot::S
                    );
                }
                let all: Vec<&Check> = rep.checks.iter().collect();
                let _ = writeln!(
                    s,
                    "<details><summary>all {} checks</summary>{}</details>",
                    all.len(),
                    check_rows(&all)
                );
            }
        }
        s.push_str("</section>\n");
    }
    s.push_str("</body></html>\n");
    std::fs::write(out.join("index.html"), s)
}
