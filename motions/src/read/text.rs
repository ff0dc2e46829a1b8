//! Shared low-level reading: a file as lines, and numbers parsed with file/line context.

use crate::error::MotionError;
use std::path::{Path, PathBuf};

/// A text file split into lines (LF, CRLF and CR-CR-LF terminators all stripped).
pub(crate) struct Text {
    pub path: PathBuf,
    pub lines: Vec<String>,
}

impl Text {
    /// Reads `path`; invalid UTF-8 bytes are replaced (they can only occur in header text).
    pub fn load(path: &Path) -> Result<Text, MotionError> {
        let bytes = std::fs::read(path).map_err(|source| MotionError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let text = String::from_utf8_lossy(&bytes);
        let lines = text
            .split('\n')
            .map(|l| l.trim_end_matches('\r').to_string())
            .collect();
        Ok(Text {
            path: path.to_path_buf(),
            lines,
        })
    }

    /// A parse error at 0-based line `index`.
    pub fn error(&self, index: usize, expected: &str, found: &str) -> MotionError {
        MotionError::Parse {
            path: self.path.clone(),
            line: index + 1,
            expected: expected.to_string(),
            found: found.to_string(),
        }
    }

    /// Parses one number token at 0-based line `index` (Fortran `D` exponents accepted);
    /// NaN and infinities are an error.
    pub fn number(&self, index: usize, token: &str) -> Result<f64, MotionError> {
        let value = parse_float(token).ok_or_else(|| self.error(index, "a number", token))?;
        if value.is_finite() {
            Ok(value)
        } else {
            Err(MotionError::NonFinite {
                path: self.path.clone(),
                line: index + 1,
                value: token.to_string(),
            })
        }
    }

    /// An error at line `index` when a value of `new` (just read from it) is not finite once
    /// multiplied by `factor`, the conversion of the record's units to m/s² (`1e308` in g).
    pub fn finite_scaled(&self, index: usize, new: &[f64], factor: f64) -> Result<(), MotionError> {
        match new.iter().find(|v| !(*v * factor).is_finite()) {
            Some(v) => Err(self.error(
                index,
                &format!("an acceleration finite in m/s^2 (|a| * {factor} <= 1.8e308)"),
                &v.to_string(),
            )),
            None => Ok(()),
        }
    }

    /// Appends the whitespace- (or comma-) separated numbers of line `index` to `out`.
    pub fn free_format(&self, index: usize, out: &mut Vec<f64>) -> Result<(), MotionError> {
        for token in split_tokens(&self.lines[index]) {
            out.push(self.number(index, token)?);
        }
        Ok(())
    }

    /// Appends the numbers of line `index`, read in fixed columns of `width` characters
    /// (Fortran `nFw.d`: adjacent numbers may touch), to `out`. Trailing blanks are ignored.
    pub fn fixed_format(
        &self,
        index: usize,
        width: usize,
        out: &mut Vec<f64>,
    ) -> Result<(), MotionError> {
        let chars: Vec<char> = self.lines[index].trim_end().chars().collect();
        for (k, field) in chars.chunks(width).enumerate() {
            let field: String = field.iter().collect();
            let token = field.trim();
            if token.is_empty() {
                let expected = format!(
                    "a number in columns {}-{}",
                    k * width + 1,
                    k * width + width
                );
                return Err(self.error(index, &expected, &field));
            }
            out.push(self.number(index, token)?);
        }
        Ok(())
    }
}

/// Tokens separated by whitespace or commas.
pub(crate) fn split_tokens(line: &str) -> impl Iterator<Item = &str> {
    line.split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
}

/// `str::parse::<f64>` that also accepts Fortran `D`/`d` exponents (`1.5D-03`).
pub(crate) fn parse_float(token: &str) -> Option<f64> {
    token.parse::<f64>().ok().or_else(|| {
        if token.contains(['D', 'd']) {
            token.replace(['D', 'd'], "E").parse::<f64>().ok()
        } else {
            None
        }
    })
}

/// Whether every token of `line` is a number (and there is at least one).
pub(crate) fn is_numeric_line(line: &str) -> bool {
    let mut tokens = split_tokens(line).peekable();
    tokens.peek().is_some() && tokens.all(|t| parse_float(t).is_some())
}
