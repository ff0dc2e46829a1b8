//! The native model file: its serde schema, the parser with typed errors, and the writer.
//!
//! A TOML document holding the OpenSees commands of a model in order, Tcl's control flow
//! resolved (see the crate README for the schema and an example):
//!
//! ```toml
//! format = "seisfe-model"
//! version = 1
//!
//! [[command]]
//! cmd = "node"
//! args = [1, 0.0, 144.0]
//!
//! [[command]]
//! cmd = "pattern"
//! args = ["Plain", 1, 1]
//! [[command.body]]
//! cmd = "load"
//! args = [1, 0.0, -360.0, 0.0]
//! ```
//!
//! This file depends only on `serde`, `toml` and `thiserror` (the fuzz target compiles it
//! on its own).

use serde::{Deserialize, Serialize};
use toml::Spanned;

/// The `format` value of a native model file.
pub const FORMAT: &str = "seisfe-model";
/// The schema version this parser reads and the writer writes.
pub const VERSION: i64 = 1;

/// A model file, parsed and checked: every argument is an OpenSees word.
#[derive(Clone, Debug, PartialEq)]
pub struct NativeModel {
    /// The commands in order.
    pub commands: Vec<NativeCommand>,
}

/// One OpenSees command of a model file.
#[derive(Clone, Debug, PartialEq)]
pub struct NativeCommand {
    /// The command (`model`, `node`, `element`, `analyze`, ...).
    pub name: String,
    /// Its arguments as OpenSees words (numbers written so that they read back exactly;
    /// a list becomes one space-separated word, as a Tcl list).
    pub words: Vec<String>,
    /// The commands of its block (`pattern Plain`, `section Fiber`), if it has one.
    pub body: Option<Vec<NativeCommand>>,
    /// Line of the command's table in the file.
    pub line: usize,
}

/// Why a model file was rejected (each names the line).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NativeError {
    /// Not valid TOML, or a key of the wrong type or unknown.
    #[error("not a valid model file (TOML): {message}")]
    Syntax {
        /// Line of the problem (1-based).
        line: usize,
        /// The TOML parser's message (first line).
        message: String,
    },
    /// `format` is not [`FORMAT`].
    #[error("'format' must be \"{FORMAT}\", got \"{found}\"")]
    Format {
        /// Line of `format`.
        line: usize,
        /// The value found.
        found: String,
    },
    /// `version` is not one this parser reads.
    #[error("'version' {found} is not supported (this seisfe reads version {VERSION})")]
    Version {
        /// Line of `version`.
        line: usize,
        /// The value found.
        found: i64,
    },
    /// A command name that cannot be an OpenSees command.
    #[error("'{name}' is not a command name")]
    Name {
        /// Line of the command.
        line: usize,
        /// The name.
        name: String,
    },
    /// An argument that is not a number, a string or a list of those.
    #[error("{command}: argument {index}: {problem}")]
    Argument {
        /// Line of the command.
        line: usize,
        /// The command.
        command: String,
        /// 1-based argument position.
        index: usize,
        /// What is wrong.
        problem: String,
    },
    /// A block inside a block.
    #[error("{command}: blocks do not nest (a body inside a body)")]
    Nested {
        /// Line of the command.
        line: usize,
        /// The command.
        command: String,
    },
}

impl NativeError {
    /// Line in the file the error is about.
    pub fn line(&self) -> usize {
        match self {
            NativeError::Syntax { line, .. }
            | NativeError::Format { line, .. }
            | NativeError::Version { line, .. }
            | NativeError::Name { line, .. }
            | NativeError::Argument { line, .. }
            | NativeError::Nested { line, .. } => *line,
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileIn {
    format: Spanned<String>,
    version: Spanned<i64>,
    #[serde(default)]
    command: Vec<Spanned<CommandIn>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CommandIn {
    cmd: String,
    #[serde(default)]
    args: Vec<toml::Value>,
    #[serde(default)]
    body: Option<Vec<Spanned<CommandIn>>>,
}

#[derive(Serialize)]
struct FileOut<'a> {
    format: &'static str,
    version: i64,
    command: Vec<CommandOut<'a>>,
}

#[derive(Serialize)]
struct CommandOut<'a> {
    cmd: &'a str,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    args: Vec<toml::Value>,
    #[serde(skip_serializing_if = "Option::is_none")]
    body: Option<Vec<CommandOut<'a>>>,
}

fn line_at(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    1 + text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

/// A word that reads as a number: `[+-]digits[.digits][e[+-]digits]` (no `inf`, `nan`,
/// hex or Tcl octal forms, which stay strings).
fn is_decimal(word: &str) -> bool {
    let s = word.strip_prefix(['+', '-']).unwrap_or(word);
    let (mantissa, exponent) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], Some(&s[i + 1..])),
        None => (s, None),
    };
    let (int, frac) = match mantissa.split_once('.') {
        Some((i, f)) => (i, f),
        None => (mantissa, ""),
    };
    let digits = |d: &str| d.bytes().all(|b| b.is_ascii_digit());
    let exp_ok = exponent.is_none_or(|e| {
        let e = e.strip_prefix(['+', '-']).unwrap_or(e);
        !e.is_empty() && digits(e)
    });
    !(int.is_empty() && frac.is_empty()) && digits(int) && digits(frac) && exp_ok
}

fn scalar_value(word: &str) -> Option<toml::Value> {
    if !is_decimal(word) {
        return None;
    }
    let plain_int = !word.contains(['.', 'e', 'E']);
    if plain_int {
        if let Ok(i) = word.parse::<i64>() {
            return Some(toml::Value::Integer(i));
        }
    }
    word.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .map(toml::Value::Float)
}

/// An OpenSees word as a TOML value: a number when it reads as one, an array when it is a
/// list of numbers (`-values {...}`), else a string.
pub fn word_value(word: &str) -> toml::Value {
    if let Some(v) = scalar_value(word) {
        return v;
    }
    let items: Vec<&str> = word.split_whitespace().collect();
    if items.len() > 1 || (items.len() == 1 && items[0] != word) {
        let values: Option<Vec<toml::Value>> = items.iter().map(|w| scalar_value(w)).collect();
        if let Some(values) = values {
            return toml::Value::Array(values);
        }
    }
    toml::Value::String(word.to_string())
}

fn scalar_word(v: &toml::Value) -> Result<String, String> {
    match v {
        toml::Value::Integer(i) => Ok(i.to_string()),
        toml::Value::Float(f) if f.is_finite() => Ok(format!("{f:?}")),
        toml::Value::Float(f) => Err(format!("{f} is not a finite number")),
        toml::Value::String(s) => Ok(s.clone()),
        toml::Value::Boolean(_) => {
            Err("a boolean is not an OpenSees argument (write 0 or 1)".into())
        }
        toml::Value::Datetime(_) => Err("a date is not an OpenSees argument".into()),
        toml::Value::Array(_) => Err("lists do not nest".into()),
        toml::Value::Table(_) => Err("a table is not an OpenSees argument".into()),
    }
}

/// A TOML value as the OpenSees word it stands for (lists as space-separated words).
fn value_word(v: &toml::Value) -> Result<String, String> {
    match v {
        toml::Value::Array(items) => {
            let words = items
                .iter()
                .enumerate()
                .map(|(i, x)| {
                    let w = scalar_word(x).map_err(|e| format!("item {}: {e}", i + 1))?;
                    if w.is_empty() || w.contains(char::is_whitespace) {
                        return Err(format!("item {}: list strings must be single words", i + 1));
                    }
                    Ok(w)
                })
                .collect::<Result<Vec<_>, _>>()?;
            Ok(words.join(" "))
        }
        other => scalar_word(other),
    }
}

fn is_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn check_command(
    text: &str,
    c: Spanned<CommandIn>,
    depth: usize,
) -> Result<NativeCommand, NativeError> {
    let line = line_at(text, c.span().start);
    let c = c.into_inner();
    if !is_name(&c.cmd) {
        return Err(NativeError::Name { line, name: c.cmd });
    }
    let words = c
        .args
        .iter()
        .enumerate()
        .map(|(i, v)| {
            value_word(v).map_err(|problem| NativeError::Argument {
                line,
                command: c.cmd.clone(),
                index: i + 1,
                problem,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let body = match c.body {
        None => None,
        Some(_) if depth > 0 => {
            return Err(NativeError::Nested {
                line,
                command: c.cmd,
            })
        }
        Some(b) => Some(
            b.into_iter()
                .map(|x| check_command(text, x, depth + 1))
                .collect::<Result<Vec<_>, _>>()?,
        ),
    };
    Ok(NativeCommand {
        name: c.cmd,
        words,
        body,
        line,
    })
}

/// Parses and checks a native model file.
pub fn parse(text: &str) -> Result<NativeModel, NativeError> {
    let file: FileIn = toml::from_str(text).map_err(|e| NativeError::Syntax {
        line: e.span().map(|s| line_at(text, s.start)).unwrap_or(1),
        message: e.message().lines().next().unwrap_or("").to_string(),
    })?;
    if file.format.get_ref() != FORMAT {
        return Err(NativeError::Format {
            line: line_at(text, file.format.span().start),
            found: file.format.into_inner(),
        });
    }
    if *file.version.get_ref() != VERSION {
        return Err(NativeError::Version {
            line: line_at(text, file.version.span().start),
            found: file.version.into_inner(),
        });
    }
    let commands = file
        .command
        .into_iter()
        .map(|c| check_command(text, c, 0))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(NativeModel { commands })
}

/// One command to write.
#[derive(Clone, Debug)]
pub struct CommandWords<'a> {
    /// Command name.
    pub name: &'a str,
    /// Its words.
    pub words: &'a [String],
    /// Its block's commands, if it has a block.
    pub body: Option<Vec<CommandWords<'a>>>,
}

fn command_out<'a>(c: &CommandWords<'a>) -> CommandOut<'a> {
    CommandOut {
        cmd: c.name,
        args: c.words.iter().map(|w| word_value(w)).collect(),
        body: c.body.as_ref().map(|b| b.iter().map(command_out).collect()),
    }
}

/// Writes commands as a native model file (numbers as TOML numbers, lists of numbers as
/// arrays, everything else as strings), preceded by `header` comment lines.
pub fn write(header: &[String], commands: &[CommandWords<'_>]) -> Result<String, String> {
    let file = FileOut {
        format: FORMAT,
        version: VERSION,
        command: commands.iter().map(command_out).collect(),
    };
    let body = toml::to_string(&file).map_err(|e| e.to_string())?;
    let mut out: String = header.iter().map(|h| format!("# {h}\n")).collect();
    out.push_str(&body);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every word comes back as one that reads as the same number, or as itself.
    #[test]
    fn words_round_trip_through_values() {
        for w in ["1", "-3", "0.5", "1.0e-10", "3.4e+5", "345.6", ".5", "7."] {
            let back = value_word(&word_value(w)).unwrap();
            assert_eq!(
                back.parse::<f64>().unwrap(),
                w.parse::<f64>().unwrap(),
                "{w}"
            );
        }
        for w in [
            "0x10", "nan", "inf", "-dir", "a b", "1 x", "", "1e", "e5", "+",
        ] {
            assert_eq!(value_word(&word_value(w)).unwrap(), w, "{w}");
        }
        assert_eq!(
            word_value("0.0 1.5 -2"),
            toml::Value::Array(vec![
                toml::Value::Float(0.0),
                toml::Value::Float(1.5),
                toml::Value::Integer(-2)
            ])
        );
        assert_eq!(value_word(&word_value(" 1 2 ")).unwrap(), "1 2");
    }

    #[test]
    fn written_commands_parse_back() {
        let w = |s: &str| s.split(' ').map(str::to_string).collect::<Vec<_>>();
        let (a, b) = (w("Plain 1 1"), w("3 0.25 -1e-7"));
        let cmds = [CommandWords {
            name: "pattern",
            words: &a,
            body: Some(vec![CommandWords {
                name: "load",
                words: &b,
                body: None,
            }]),
        }];
        let text = write(&["test".into()], &cmds).unwrap();
        let m = parse(&text).unwrap();
        assert_eq!(m.commands[0].words, a);
        let body = m.commands[0].body.as_ref().unwrap();
        assert_eq!(body[0].words, w("3 0.25 -1e-7"));
    }
}
