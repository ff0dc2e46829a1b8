//! The CSV of `results.csv` and of the records' `MANIFEST.csv` (RFC 4180 fields: a field
//! with a comma, a quote or a line break is quoted, quotes doubled; one record per line,
//! since the writer never puts a line break inside a field).

/// `field` as a CSV field (quoted when it must be; line breaks become spaces so that one
/// row stays one line).
pub fn field(field: &str) -> String {
    let flat: String = field
        .chars()
        .map(|c| if c == '\n' || c == '\r' { ' ' } else { c })
        .collect();
    if flat.contains([',', '"']) || flat.starts_with(' ') || flat.ends_with(' ') {
        format!("\"{}\"", flat.replace('"', "\"\""))
    } else {
        flat
    }
}

/// The fields joined into one line (without the line break).
pub fn line<S: AsRef<str>>(fields: &[S]) -> String {
    fields
        .iter()
        .map(|f| field(f.as_ref()))
        .collect::<Vec<_>>()
        .join(",")
}

/// The fields of one line (without its line break); `None` when a quote is not closed.
pub fn split(line: &str) -> Option<Vec<String>> {
    let mut fields = Vec::new();
    let mut current = String::new();
    let mut chars = line.chars().peekable();
    let mut quoted = false;
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                current.push('"');
            }
            (true, '"') => quoted = false,
            (true, c) => current.push(c),
            (false, '"') if current.is_empty() => quoted = true,
            (false, ',') => fields.push(std::mem::take(&mut current)),
            (false, c) => current.push(c),
        }
    }
    if quoted {
        return None;
    }
    fields.push(current);
    Some(fields)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_round_trip() {
        let fields = [
            "plain",
            "with, comma",
            "a \"quote\"",
            "",
            " lead",
            "line\nbreak",
        ];
        let parsed = split(&line(&fields)).unwrap();
        assert_eq!(
            parsed,
            [
                "plain",
                "with, comma",
                "a \"quote\"",
                "",
                " lead",
                "line break"
            ]
        );
    }

    #[test]
    fn manifest_style_line() {
        // a line of shared/ground_motions/MANIFEST.csv: a quoted event name with a comma
        let l = r#"RSN1120_KOBE_TAK090.AT2,"Kobe, Japan",1995,Takatori"#;
        assert_eq!(
            split(l).unwrap(),
            ["RSN1120_KOBE_TAK090.AT2", "Kobe, Japan", "1995", "Takatori"]
        );
        assert_eq!(split("a,\"open"), None);
    }
}
