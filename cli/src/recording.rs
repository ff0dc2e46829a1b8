//! The OpenSees commands a script carried out, in order, with Tcl's control flow resolved
//! (what `seisfe convert` writes as a native model file).

/// One command as the session received it.
#[derive(Clone, Debug, PartialEq)]
pub struct Recorded {
    /// Command name (`node`, `element`, ...).
    pub name: String,
    /// Its words after the name (a block's body word left out).
    pub words: Vec<String>,
    /// The commands of its block (`pattern Plain ... { load ... }`, `section Fiber ... {}`);
    /// `None` for a command without a block.
    pub body: Option<Vec<Recorded>>,
}

/// Commands that only read the model: not recorded.
pub const QUERIES: &[&str] = &[
    "getTime",
    "testIter",
    "testNorm",
    "nodeDisp",
    "nodeVel",
    "nodeAccel",
    "nodeReaction",
    "nodeCoord",
    "eleResponse",
];

/// The commands recorded so far, and the blocks being filled.
#[derive(Clone, Debug, Default)]
pub struct Recording {
    /// Finished top-level commands.
    pub commands: Vec<Recorded>,
    open: Vec<Recorded>,
}

impl Recording {
    /// Nothing recorded yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a command that succeeded; `opens_block` when it returned a body to evaluate
    /// (its last word, the body, is then left out: its commands are recorded inside).
    pub fn record(&mut self, name: &str, mut words: Vec<String>, opens_block: bool) {
        if name == crate::session::END_BODY {
            if let Some(done) = self.open.pop() {
                self.push(done);
            }
            return;
        }
        if QUERIES.contains(&name) {
            return;
        }
        if opens_block {
            words.pop();
        }
        let r = Recorded {
            name: name.to_string(),
            words,
            body: opens_block.then(Vec::new),
        };
        if opens_block {
            self.open.push(r);
        } else {
            self.push(r);
        }
    }

    fn push(&mut self, r: Recorded) {
        match self.open.last_mut().and_then(|o| o.body.as_mut()) {
            Some(body) => body.push(r),
            None => self.commands.push(r),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_nest_and_queries_are_left_out() {
        let mut r = Recording::new();
        let w = |s: &str| s.split(' ').map(str::to_string).collect::<Vec<_>>();
        r.record("node", w("1 0.0"), false);
        let mut pattern = w("Plain 1 1");
        pattern.push("load 1 2.0".into());
        r.record("pattern", pattern, true);
        r.record("load", w("1 2.0"), false);
        r.record("nodeDisp", w("1 1"), false);
        r.record("__endbody", vec![], false);
        r.record("analyze", w("1"), false);
        assert_eq!(r.commands.len(), 3);
        assert_eq!(r.commands[1].words, w("Plain 1 1"));
        let body = r.commands[1].body.as_ref().unwrap();
        assert_eq!(body.len(), 1);
        assert_eq!(body[0].name, "load");
        assert_eq!(r.commands[2].name, "analyze");
    }
}
