//! PSS/E `.dyr` dynamic data: records `BUS 'MODEL' ID p1 p2 … /`, over as many lines as they need.
//!
//! The format (PSS/E Program Operation Manual, "Dynamics data file"): fields separated by blanks or
//! commas; the model name in single quotes (padding ignored, case ignored); the machine ID quoted
//! or not; a record ends at `/`, and the rest of that line is a comment. Lines whose first
//! non-blank characters are `//` or `@!` are comments. ANDES adds its own event records
//! (`Line 'Toggle' Line_8 2.0 /`, first field not a bus number): they are not PSS/E and are
//! returned apart, as notes, and never run.

use super::{DyrRecord, ImportError, Location};

/// What a `.dyr` file holds.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DyrFile {
    /// The dynamic records, in file order.
    pub records: Vec<DyrRecord>,
    /// Records that are not PSS/E (ANDES's `Toggle`), one note each, with their line.
    pub ignored: Vec<String>,
}

/// Longest record accepted (fields): the largest PSS/E models have about 100 parameters
/// (GGOV1: 36; WT3G: 40; user models more); beyond this a missing `/` is the likelier cause.
pub const MAX_FIELDS: usize = 400;

/// Reads a `.dyr` file from disk.
pub fn read(path: &std::path::Path) -> Result<DyrFile, ImportError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ImportError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    let text = String::from_utf8_lossy(&bytes);
    parse(&text, &file)
}

/// Parses the text of a `.dyr` file; `file` names it in messages.
pub fn parse(text: &str, file: &str) -> Result<DyrFile, ImportError> {
    let mut out = DyrFile::default();
    let mut fields: Vec<String> = Vec::new();
    let mut start_line = 0usize;
    for (n, raw_line) in text.lines().enumerate() {
        let line_no = n + 1;
        let trimmed = raw_line.trim_start();
        if trimmed.starts_with("//") || trimmed.starts_with("@!") {
            continue;
        }
        let (body, ends) = split_terminator(raw_line);
        let tokens = tokenise(body).map_err(|m| {
            ImportError::syntax(
                file,
                line_no,
                record_name(&fields, start_line.max(line_no)),
                m,
            )
        })?;
        if fields.is_empty() && !tokens.is_empty() {
            start_line = line_no;
        }
        fields.extend(tokens);
        if fields.len() > MAX_FIELDS {
            return Err(ImportError::syntax(
                file,
                start_line,
                record_name(&fields, start_line),
                format!("more than {MAX_FIELDS} fields without the terminating `/`"),
            ));
        }
        if ends && !fields.is_empty() {
            let f = std::mem::take(&mut fields);
            match record(f, file, start_line)? {
                Parsed::Record(r) => out.records.push(r),
                Parsed::Ignored(note) => out.ignored.push(note),
            }
        }
    }
    if !fields.is_empty() {
        return Err(ImportError::syntax(
            file,
            start_line,
            record_name(&fields, start_line),
            "the file ends inside the record (no terminating `/`)",
        ));
    }
    Ok(out)
}

enum Parsed {
    Record(DyrRecord),
    Ignored(String),
}

/// The part of a line before its `/` (outside quotes), and whether there was one.
fn split_terminator(line: &str) -> (&str, bool) {
    let mut quoted = false;
    for (i, c) in line.char_indices() {
        match c {
            '\'' | '"' => quoted = !quoted,
            '/' if !quoted => return (&line[..i], true),
            _ => {}
        }
    }
    (line, false)
}

/// Fields of a line: blank- or comma-separated, a quoted field kept whole (quotes removed,
/// surrounding blanks trimmed).
fn tokenise(body: &str) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    let mut chars = body.chars().peekable();
    while let Some(&c) = chars.peek() {
        if c.is_whitespace() || c == ',' {
            chars.next();
            continue;
        }
        if c == '\'' || c == '"' {
            chars.next();
            let mut s = String::new();
            let mut closed = false;
            for d in chars.by_ref() {
                if d == c {
                    closed = true;
                    break;
                }
                s.push(d);
            }
            if !closed {
                return Err(format!("unclosed quote {c}"));
            }
            out.push(s.trim().to_string());
        } else {
            let mut s = String::new();
            while let Some(&d) = chars.peek() {
                if d.is_whitespace() || d == ',' || d == '\'' || d == '"' {
                    break;
                }
                s.push(d);
                chars.next();
            }
            out.push(s);
        }
    }
    Ok(out)
}

/// How a record is named in messages: `MODEL at bus B id 'I'`, or its first fields.
fn record_name(fields: &[String], line: usize) -> String {
    match fields {
        [bus, model, id, ..] => format!("{} at bus {bus} id '{id}'", model.to_uppercase()),
        [bus, model] => format!("{} at bus {bus}", model.to_uppercase()),
        _ => format!("the record of line {line}"),
    }
}

fn record(fields: Vec<String>, file: &str, line: usize) -> Result<Parsed, ImportError> {
    let name = record_name(&fields, line);
    if fields.len() >= 2 && fields[1].eq_ignore_ascii_case("toggle") {
        return Ok(Parsed::Ignored(format!(
            "{file}:{line}: ANDES `Toggle` event record ({}) ignored: not PSS/E dynamic data",
            fields.join(" ")
        )));
    }
    if fields.len() < 3 {
        return Err(ImportError::syntax(
            file,
            line,
            name,
            "a record needs at least a bus number, a model name and a machine ID",
        ));
    }
    let bus: u32 = fields[0].parse().map_err(|_| {
        ImportError::syntax(
            file,
            line,
            name.clone(),
            format!(
                "the bus number `{}` is not a non-negative integer",
                fields[0]
            ),
        )
    })?;
    let model = fields[1].to_uppercase();
    if model.is_empty() || !model.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Err(ImportError::syntax(
            file,
            line,
            name,
            format!("`{}` is not a model name", fields[1]),
        ));
    }
    let mut params = Vec::with_capacity(fields.len() - 3);
    let mut not_a_number = None;
    for (k, t) in fields[3..].iter().enumerate() {
        match parse_number(t) {
            Some(v) => params.push(v),
            None => {
                if not_a_number.is_none() {
                    not_a_number = Some((k + 1, t.clone()));
                }
                params.push(f64::NAN);
            }
        }
    }
    Ok(Parsed::Record(DyrRecord {
        bus,
        model,
        id: fields[2].clone(),
        params,
        not_a_number,
        at: Location {
            file: file.to_string(),
            line,
        },
    }))
}

/// A PSS/E number: Fortran-style `0.3E-01`, `1.D0`, integers; finite only.
fn parse_number(t: &str) -> Option<f64> {
    let s = t.replace(['D', 'd'], "E");
    let v: f64 = s.parse().ok()?;
    v.is_finite().then_some(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO: &str = "      1 'GENROU' 1     8.0000      0.30000E-01  0.40000\n          6.5000  /  comment\n  2 'EXDC2 ' '1 ' 0.02, 20.0 /\n   Line 'Toggle' Line_8     2.0  /\n";

    #[test]
    fn records_span_lines_and_toggles_are_set_apart() {
        let f = parse(TWO, "t.dyr").unwrap();
        assert_eq!(f.records.len(), 2);
        let g = &f.records[0];
        assert_eq!((g.bus, g.model.as_str(), g.id.as_str()), (1, "GENROU", "1"));
        assert_eq!(g.params, vec![8.0, 0.03, 0.4, 6.5]);
        assert_eq!(g.at.line, 1);
        let e = &f.records[1];
        assert_eq!((e.bus, e.model.as_str(), e.id.as_str()), (2, "EXDC2", "1"));
        assert_eq!(e.params, vec![0.02, 20.0]);
        assert_eq!(e.at.line, 3);
        assert_eq!(f.ignored.len(), 1);
        assert!(f.ignored[0].contains("t.dyr:4"), "{}", f.ignored[0]);
    }

    #[test]
    fn errors_name_file_line_and_record() {
        let e = parse("1 'GENROU' 1 8.0\n 0.3\n", "a.dyr").unwrap_err();
        assert_eq!(
            e.to_string(),
            "a.dyr:1: GENROU at bus 1 id '1': the file ends inside the record (no terminating `/`)"
        );
        let e = parse("\n x 'GENROU' 1 8.0 /\n", "b.dyr").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("b.dyr:2: GENROU at bus x id '1':"),
            "{e}"
        );
        let e = parse("1 'GENROU 1 8.0 /\n", "c.dyr").unwrap_err();
        assert!(e.to_string().contains("unclosed quote"), "{e}");
    }

    #[test]
    fn strings_in_parameters_are_kept_apart_not_fatal() {
        let f = parse("5 'USRMDL' 1 'MYMODEL' 1 2 /\n", "u.dyr").unwrap();
        assert_eq!(f.records[0].not_a_number, Some((1, "MYMODEL".to_string())));
        assert_eq!(f.records[0].params.len(), 3);
    }

    #[test]
    fn hostile_inputs_are_errors_or_records_never_panics() {
        for t in [
            "/",
            "''/",
            "1 '' 1 /",
            "1 'A' /",
            "\u{0}\u{1}'",
            "1 'X' 1 1e999 /",
            "1,'X',1,nan/",
        ] {
            let _ = parse(t, "h.dyr");
        }
        let long = format!("1 'GENROU' 1 {}", "1 ".repeat(MAX_FIELDS + 5));
        assert!(parse(&long, "l.dyr").is_err());
    }
}
