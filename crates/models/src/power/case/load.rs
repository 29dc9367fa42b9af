//! The built-in cases, `extends` and parsing.

use std::path::{Path, PathBuf};

use super::*;

/// The built-in cases: (name, TOML text). Embedded so the binary works from any directory.
pub const BUILTIN_CASES: [(&str, &str); 4] = [
    (
        "ne39-pai",
        include_str!("../../../../../data/cases/ne39-pai.toml"),
    ),
    (
        "ne39-paper",
        include_str!("../../../../../data/cases/ne39-paper.toml"),
    ),
    (
        "ne39-paper-a",
        include_str!("../../../../../data/cases/ne39-paper-a.toml"),
    ),
    (
        "ne39-paper-cgmes",
        include_str!("../../../../../data/cases/ne39-paper-cgmes.toml"),
    ),
];

/// Name of the default case of every command (docs/model.md §Product, "Scenarios").
pub const DEFAULT_CASE: &str = "ne39-paper";

/// The key of a case file that names the case it inherits from (see "Inheritance" in the module
/// documentation).
pub const EXTENDS_KEY: &str = "extends";

/// Load a case by built-in name ([`builtin_names`]) or by file path, resolve its `extends` chain,
/// and validate it.
pub fn load_case(name_or_path: &str) -> Result<Case, CaseError> {
    if let Some(text) = builtin_case_text(name_or_path) {
        return parse_from(text, &Origin::Builtin(name_or_path.to_string()));
    }
    let text =
        std::fs::read_to_string(Path::new(name_or_path)).map_err(|error| CaseError::NotFound {
            name: name_or_path.to_string(),
            builtins: builtin_names().join(", "),
            error,
        })?;
    parse_from(&text, &Origin::File(PathBuf::from(name_or_path)))
}

/// The TOML text of a built-in case, if `name` is one.
pub fn builtin_case_text(name: &str) -> Option<&'static str> {
    BUILTIN_CASES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, text)| *text)
}

/// Names of the built-in cases.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN_CASES.iter().map(|(n, _)| *n).collect()
}

/// Parse a case from TOML text and validate it; `origin` names it in error messages and is taken
/// as the text's file path: a relative `extends` path is resolved against its folder.
pub fn parse_case(text: &str, origin: &str) -> Result<Case, CaseError> {
    parse_from(text, &Origin::File(PathBuf::from(origin)))
}

/// Where the TOML text of a case comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Origin {
    /// A built-in case, by name.
    Builtin(String),
    /// A file (or text labelled with a file path).
    File(PathBuf),
}

impl Origin {
    /// How error messages name it.
    fn label(&self) -> String {
        match self {
            Self::Builtin(name) => name.clone(),
            Self::File(path) => path.display().to_string(),
        }
    }

    /// What identifies it in an `extends` chain (files by their canonical path when it exists).
    fn identity(&self) -> String {
        match self {
            Self::Builtin(name) => format!("built-in {name}"),
            Self::File(path) => std::fs::canonicalize(path)
                .unwrap_or_else(|_| path.clone())
                .display()
                .to_string(),
        }
    }

    /// The case named by `extends = "base"` in this one, with its text: a built-in name first,
    /// else (for a file) a path relative to this file's folder. Built-in cases extend built-in
    /// cases only.
    fn base(&self, base: &str) -> Result<(Origin, String), CaseError> {
        if let Some(text) = builtin_case_text(base) {
            return Ok((Origin::Builtin(base.to_string()), text.to_string()));
        }
        let unknown = |tried: String, error: std::io::Error| {
            CaseError::UnknownBase(Box::new(UnknownBase {
                origin: self.label(),
                base: base.to_string(),
                builtins: builtin_names().join(", "),
                tried,
                error,
            }))
        };
        match self {
            Self::Builtin(_) => Err(unknown(
                "no file: a built-in case extends built-in cases only".to_string(),
                std::io::Error::from(std::io::ErrorKind::NotFound),
            )),
            Self::File(path) => {
                let dir = path.parent().unwrap_or_else(|| Path::new(""));
                let file = dir.join(base);
                match std::fs::read_to_string(&file) {
                    Ok(text) => Ok((Origin::File(file), text)),
                    Err(error) => Err(unknown(format!("the file {}", file.display()), error)),
                }
            }
        }
    }
}

/// Parse, resolve `extends`, deserialise and validate. A file without `extends` is deserialised
/// from its text (so that schema errors keep their line and column); an extended one from the
/// merged table.
fn parse_from(text: &str, origin: &Origin) -> Result<Case, CaseError> {
    let parse_error = |origin: String, e: toml::de::Error| CaseError::Parse {
        origin,
        error: Box::new(e),
    };
    let table: toml::Table = text.parse().map_err(|e| parse_error(origin.label(), e))?;
    let case: Case = if table.contains_key(EXTENDS_KEY) {
        let (merged, chain) = resolve(table, origin, &mut Vec::new())?;
        toml::Value::Table(merged)
            .try_into()
            .map_err(|e| parse_error(chain.join(" extends "), e))?
    } else {
        toml::from_str(text).map_err(|e| parse_error(origin.label(), e))?
    };
    case.validate()?;
    Ok(case)
}

/// The table of `origin` (parsed as `table`) with its `extends` chain merged in, base first, and
/// the labels of the chain (this case first). `seen` holds the identities of the cases that
/// extend this one, to find cycles.
fn resolve(
    mut table: toml::Table,
    origin: &Origin,
    seen: &mut Vec<String>,
) -> Result<(toml::Table, Vec<String>), CaseError> {
    let id = origin.identity();
    if seen.contains(&id) {
        let mut chain = seen.clone();
        chain.push(id);
        return Err(CaseError::ExtendsCycle { chain });
    }
    let Some(extends) = table.remove(EXTENDS_KEY) else {
        return Ok((table, vec![origin.label()]));
    };
    let toml::Value::String(base) = extends else {
        return Err(CaseError::ExtendsNotAString {
            origin: origin.label(),
            found: extends.type_str(),
        });
    };
    let (base_origin, base_text) = origin.base(&base)?;
    let base_table: toml::Table = base_text.parse().map_err(|e| CaseError::Parse {
        origin: base_origin.label(),
        error: Box::new(e),
    })?;
    seen.push(id);
    let (mut merged, base_chain) = resolve(base_table, &base_origin, seen)?;
    seen.pop();
    merge_tables(
        &mut merged,
        table,
        "",
        &origin.label(),
        &base_origin.label(),
    )?;
    let mut chain = vec![origin.label()];
    chain.extend(base_chain);
    Ok((merged, chain))
}

/// Merge `over` into `base` key by key: tables merge deeply, arrays and scalars replace. A key whose
/// value has another TOML type than the base's (integers and floats count as one: numbers) is an
/// error naming `origin`, the key's dotted path and `base_origin`.
pub fn merge_tables(
    base: &mut toml::Table,
    over: toml::Table,
    path: &str,
    origin: &str,
    base_origin: &str,
) -> Result<(), CaseError> {
    for (key, value) in over {
        let key_path = if path.is_empty() {
            key.clone()
        } else {
            format!("{path}.{key}")
        };
        match base.get_mut(&key) {
            Some(toml::Value::Table(b)) if value.is_table() => {
                let toml::Value::Table(o) = value else {
                    unreachable!("checked by the guard")
                };
                merge_tables(b, o, &key_path, origin, base_origin)?;
            }
            Some(b) if !same_kind(b, &value) => {
                return Err(CaseError::WrongType(Box::new(WrongType {
                    origin: origin.to_string(),
                    key: key_path,
                    found: value.type_str(),
                    expected: b.type_str(),
                    base: base_origin.to_string(),
                })));
            }
            Some(b) => *b = value,
            None => {
                base.insert(key, value);
            }
        }
    }
    Ok(())
}

/// Whether two TOML values may replace one another: the same type, or both numbers.
fn same_kind(a: &toml::Value, b: &toml::Value) -> bool {
    let number = |v: &toml::Value| matches!(v, toml::Value::Integer(_) | toml::Value::Float(_));
    a.same_type(b) || (number(a) && number(b))
}
