//! A cursor over the words of one OpenSees command, with typed readers that name the
//! command and the argument in their errors.

use std::borrow::Cow;

use crate::error::Error;

/// The arguments of one command (the command word itself excluded).
#[derive(Clone, Debug)]
pub struct Args {
    /// The command name of the messages: borrowed for a table's command (no allocation on
    /// the `analyze 1` path), owned once renamed.
    command: Cow<'static, str>,
    words: Vec<String>,
    pos: usize,
}

fn parse_number(word: &str) -> Option<f64> {
    let w = word.trim();
    let v: f64 = w.parse().ok()?;
    v.is_finite().then_some(v)
}

/// `word` as a non-negative integer that fits a `u32`: plain digits directly, otherwise any
/// number with no fraction (`2.0`, `1e3`), as Tcl scripts write counts and tags.
fn parse_count(word: &str) -> Option<usize> {
    if let Ok(v) = word.parse::<u32>() {
        return Some(v as usize);
    }
    match parse_number(word) {
        Some(v) if v >= 0.0 && v.fract() == 0.0 && v <= f64::from(u32::MAX) => Some(v as usize),
        _ => None,
    }
}

impl Args {
    /// The words of `command`.
    pub fn new(command: impl Into<Cow<'static, str>>, words: Vec<String>) -> Self {
        Self {
            command: command.into(),
            words,
            pos: 0,
        }
    }

    /// The command name used in messages (e.g. `element zeroLength`).
    pub fn command(&self) -> &str {
        &self.command
    }

    /// Renames the command in messages (after reading a sub-type word).
    pub fn rename(&mut self, name: impl Into<Cow<'static, str>>) {
        self.command = name.into();
    }

    /// An input error of this command.
    pub fn error(&self, message: impl Into<String>) -> Error {
        Error::input(&self.command, message)
    }

    /// Words not yet read.
    pub fn remaining(&self) -> usize {
        self.words.len() - self.pos
    }

    /// Whether every word was read.
    pub fn is_empty(&self) -> bool {
        self.remaining() == 0
    }

    /// The next word without consuming it.
    pub fn peek(&self) -> Option<&str> {
        self.words.get(self.pos).map(String::as_str)
    }

    /// Whether the next word parses as a number.
    pub fn next_is_number(&self) -> bool {
        self.peek().is_some_and(|w| parse_number(w).is_some())
    }

    /// The next word, required.
    pub fn word(&mut self, what: &str) -> Result<String, Error> {
        let i = self.advance(what)?;
        Ok(self.words[i].clone())
    }

    /// The position of the next word, consumed (the numeric readers parse it in place).
    fn advance(&mut self, what: &str) -> Result<usize, Error> {
        if self.pos < self.words.len() {
            self.pos += 1;
            Ok(self.pos - 1)
        } else {
            Err(self.error(format!("missing argument '{what}'")))
        }
    }

    /// The next word, if any.
    pub fn opt_word(&mut self) -> Option<String> {
        let w = self.words.get(self.pos).cloned();
        if w.is_some() {
            self.pos += 1;
        }
        w
    }

    /// The next word as a finite number.
    pub fn f64(&mut self, what: &str) -> Result<f64, Error> {
        let i = self.advance(what)?;
        let w = &self.words[i];
        parse_number(w)
            .ok_or_else(|| self.error(format!("'{what}' must be a finite number, got '{w}'")))
    }

    /// The next word as a number when one follows, else `default`.
    pub fn opt_f64(&mut self, what: &str, default: f64) -> Result<f64, Error> {
        if self.next_is_number() {
            self.f64(what)
        } else {
            Ok(default)
        }
    }

    /// The next word as a non-negative integer (a tag, a count).
    pub fn usize(&mut self, what: &str) -> Result<usize, Error> {
        let i = self.advance(what)?;
        let w = &self.words[i];
        parse_count(w).ok_or_else(|| {
            self.error(format!(
                "'{what}' must be a non-negative integer, got '{w}'"
            ))
        })
    }

    /// The next word as a tag.
    pub fn tag(&mut self, what: &str) -> Result<u32, Error> {
        Ok(self.usize(what)? as u32)
    }

    /// A 1-based DOF or direction turned 0-based, checked against `max`.
    pub fn dof(&mut self, what: &str, max: usize) -> Result<usize, Error> {
        let d = self.usize(what)?;
        if d == 0 || d > max {
            return Err(self.error(format!("'{what}' must be in 1..={max}, got {d}")));
        }
        Ok(d - 1)
    }

    /// `n` numbers.
    pub fn f64s(&mut self, what: &str, n: usize) -> Result<Vec<f64>, Error> {
        (0..n).map(|_| self.f64(what)).collect()
    }

    /// Numbers up to the next non-number (or the end).
    pub fn numbers(&mut self, what: &str) -> Result<Vec<f64>, Error> {
        let mut out = Vec::new();
        while self.next_is_number() {
            out.push(self.f64(what)?);
        }
        Ok(out)
    }

    /// Tags up to the next non-number (or the end).
    pub fn tags(&mut self, what: &str) -> Result<Vec<u32>, Error> {
        let mut out = Vec::new();
        while self.next_is_number() {
            out.push(self.tag(what)?);
        }
        Ok(out)
    }

    /// Fails if words are left (too many arguments).
    pub fn finish(&self) -> Result<(), Error> {
        match self.peek() {
            None => Ok(()),
            Some(w) => Err(self.error(format!(
                "unexpected argument '{w}' ({} left over)",
                self.remaining()
            ))),
        }
    }

    /// The error for an option this front end does not know.
    pub fn unknown_option(&self, option: &str) -> Error {
        self.error(format!("unknown or unsupported option '{option}'"))
    }
}
