//! Fuzzes the native model file parser (cli/src/native/schema.rs, compiled here on its own):
//! any input is either rejected with a typed error naming a line inside the file, or
//! accepted; an accepted model written back by the writer parses again to the same commands.
#![no_main]

#[allow(dead_code)]
#[path = "../../src/native/schema.rs"]
mod schema;

use libfuzzer_sys::fuzz_target;
use schema::{CommandWords, NativeCommand};

fn words(c: &NativeCommand) -> CommandWords<'_> {
    CommandWords {
        name: &c.name,
        words: &c.words,
        body: c.body.as_ref().map(|b| b.iter().map(words).collect()),
    }
}

fn shape(c: &NativeCommand) -> (String, usize, Option<Vec<(String, usize, Option<()>)>>) {
    (
        c.name.clone(),
        c.words.len(),
        c.body.as_ref().map(|b| {
            b.iter()
                .map(|x| (x.name.clone(), x.words.len(), None))
                .collect()
        }),
    )
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match schema::parse(text) {
        Err(e) => {
            let lines = 1 + text.bytes().filter(|&b| b == b'\n').count();
            assert!(e.line() >= 1 && e.line() <= lines, "line {} of {lines}", e.line());
            assert!(!e.to_string().is_empty());
        }
        Ok(model) => {
            let cmds: Vec<CommandWords<'_>> = model.commands.iter().map(words).collect();
            let written = schema::write(&["fuzz".into()], &cmds).expect("writer");
            let again = schema::parse(&written).expect("the writer's output parses");
            let a: Vec<_> = model.commands.iter().map(shape).collect();
            let b: Vec<_> = again.commands.iter().map(shape).collect();
            assert_eq!(a, b);
        }
    }
});
