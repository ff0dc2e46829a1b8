//! A cursor over the words of one OpenSees command, with typed readers that name the
//! command and the argument in their errors.

use crate::error::Error;

/// The arguments of one command (the command word itself excluded).
#[derive(Clone, Debug)]
pub struct Args {
    command: String,
    words: Vec<String>,
    pos: usize,
}

fn parse_number(word: &str) -> Option<f64> {
    let w = word.trim();
    let v: f64 = w.parse().ok()?;
    v.is_finite().then_some(v)
}

impl Args {
    /// The words of `command`.
    pub fn new(command: impl Into<String>, words: Vec<String>) -> Self {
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
    pub fn rename(&mut self, name: impl Into<String>) {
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
        match self.words.get(self.pos) {
            Some(w) => {
                self.pos += 1;
                Ok(w.clone())
            }
            None => Err(self.error(format!("missing argument '{what}'"))),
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
        let w = self.word(what)?;
        parse_number(&w)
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
        let w = self.word(what)?;
        match parse_number(&w) {
            Some(v) if v >= 0.0 && v.fract() == 0.0 && v <= u32::MAX as f64 => Ok(v as usize),
            _ => Err(self.error(format!(
                "'{what}' must be a non-negative integer, got '{w}'"
            ))),
        }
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
