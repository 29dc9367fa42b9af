//! MATPOWER case files (`.m`, case format 1 or 2) into an [`ImportedCase`].
//!
//! Read: `mpc.baseMVA` (default 100), the matrices `mpc.bus` (13 columns), `mpc.gen` (at least
//! 10) and `mpc.branch` (at least 11); the older form without `mpc.` (`baseMVA = 100;`) too.
//! Everything else (`mpc.version`, `gencost`, `bus_name`, `areas`, the `function` line, other
//! fields) is skipped. `%` starts a comment (outside quotes), `...` continues a line, rows end at
//! `;` or at the end of a line, values are separated by blanks or commas.
//!
//! The tables are MATPOWER's already: they are copied. Generators get [`ImportedGenerator`]s with
//! their `mBase` (column 7) and a zero source impedance; every bus with a demand gets one constant
//! power [`ImportedLoad`]. Type-4 (isolated) buses are left out with what is connected to them; a
//! type-2 bus without an in-service generator becomes PQ (as MATPOWER's `bustypes` does).

use std::collections::HashMap;

use super::{
    ImportError, ImportedCase, ImportedGenerator, ImportedLoad, Location, network_case,
    parse_number, read_text,
};
use crate::power::case::{Branch, Bus, BusType, Generator};

/// Reads a `.m` file from disk.
pub fn read(path: &std::path::Path) -> Result<ImportedCase, ImportError> {
    let (text, file) = read_text(path)?;
    parse(&text, &file)
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Num(String),
    Str,
    Sym(char),
    Newline,
}

/// Tokens with their line numbers.
fn tokens(text: &str, file: &str) -> Result<Vec<(usize, Tok)>, ImportError> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line_no = n + 1;
        let chars: Vec<char> = line.chars().collect();
        let mut i = 0;
        let mut continued = false;
        while i < chars.len() {
            let c = chars[i];
            if c == '%' || c == '#' {
                break;
            }
            if c == '.' && chars.get(i + 1) == Some(&'.') && chars.get(i + 2) == Some(&'.') {
                continued = true;
                break;
            }
            if c.is_whitespace() {
                i += 1;
            } else if c == '\'' || c == '"' {
                // A string, unless the quote transposes what precedes it (`a'`).
                let transpose = c == '\''
                    && matches!(out.last(), Some((l, Tok::Ident(_) | Tok::Num(_) | Tok::Sym(']' | ')'))) if *l == line_no)
                    && i > 0
                    && !chars[i - 1].is_whitespace();
                if transpose {
                    i += 1;
                    continue;
                }
                let mut j = i + 1;
                while j < chars.len() && chars[j] != c {
                    j += 1;
                }
                if j >= chars.len() {
                    return Err(ImportError::syntax(
                        file,
                        line_no,
                        "string",
                        format!("unclosed quote {c}"),
                    ));
                }
                out.push((line_no, Tok::Str));
                i = j + 1;
            } else if c.is_ascii_alphabetic() || c == '_' {
                let mut s = String::new();
                while i < chars.len()
                    && (chars[i].is_ascii_alphanumeric() || chars[i] == '_' || chars[i] == '.')
                {
                    s.push(chars[i]);
                    i += 1;
                }
                out.push((line_no, Tok::Ident(s)));
            } else if c.is_ascii_digit()
                || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
                || ((c == '-' || c == '+')
                    && chars
                        .get(i + 1)
                        .is_some_and(|d| d.is_ascii_digit() || *d == '.'))
            {
                let mut s = String::new();
                s.push(c);
                i += 1;
                while i < chars.len() {
                    let d = chars[i];
                    let exp_sign = (d == '-' || d == '+')
                        && matches!(s.chars().last(), Some('e' | 'E' | 'd' | 'D'));
                    if d.is_ascii_alphanumeric() || d == '.' || exp_sign {
                        if d == '.' && chars.get(i + 1) == Some(&'.') {
                            break;
                        }
                        s.push(d);
                        i += 1;
                    } else {
                        break;
                    }
                }
                out.push((line_no, Tok::Num(s)));
            } else {
                out.push((line_no, Tok::Sym(c)));
                i += 1;
            }
        }
        if !continued {
            out.push((line_no, Tok::Newline));
        }
    }
    Ok(out)
}

/// A matrix: its rows, each with the line it starts on and its numbers (text kept for messages).
type Matrix = Vec<(usize, Vec<String>)>;

/// What the file assigns: `baseMVA` and the three matrices.
#[derive(Default)]
struct Assigned {
    base_mva: Option<(usize, String)>,
    bus: Option<(usize, Matrix)>,
    gen_: Option<(usize, Matrix)>,
    branch: Option<(usize, Matrix)>,
}

fn parse_statements(toks: &[(usize, Tok)], file: &str) -> Result<Assigned, ImportError> {
    let mut a = Assigned::default();
    let mut i = 0;
    while i < toks.len() {
        let (line, ref t) = toks[i];
        let target = match t {
            Tok::Ident(name) if matches!(toks.get(i + 1), Some((_, Tok::Sym('=')))) => {
                name.strip_prefix("mpc.").unwrap_or(name).to_string()
            }
            _ => {
                i += 1;
                continue;
            }
        };
        i += 2;
        match target.as_str() {
            "baseMVA" => match toks.get(i) {
                Some((_, Tok::Num(v))) => {
                    a.base_mva = Some((line, v.clone()));
                    i += 1;
                }
                _ => {
                    return Err(ImportError::syntax(
                        file,
                        line,
                        "mpc.baseMVA",
                        "the system MVA base is not a number",
                    ));
                }
            },
            "bus" | "gen" | "branch" => {
                let record = format!("mpc.{target}");
                if !matches!(toks.get(i), Some((_, Tok::Sym('[')))) {
                    return Err(ImportError::syntax(
                        file,
                        line,
                        record,
                        "expected a matrix `[ … ]`",
                    ));
                }
                let (m, next) = matrix(toks, i + 1, file, &record, line)?;
                i = next;
                let slot = match target.as_str() {
                    "bus" => &mut a.bus,
                    "gen" => &mut a.gen_,
                    _ => &mut a.branch,
                };
                *slot = Some((line, m));
            }
            _ => {
                // Skip the value: up to `;` or the end of the line at bracket depth 0.
                let mut depth = 0usize;
                while let Some((_, t)) = toks.get(i) {
                    match t {
                        Tok::Sym('[' | '{' | '(') => depth += 1,
                        Tok::Sym(']' | '}' | ')') => depth = depth.saturating_sub(1),
                        Tok::Sym(';') | Tok::Newline if depth == 0 => break,
                        _ => {}
                    }
                    i += 1;
                }
            }
        }
    }
    Ok(a)
}

/// The rows of a matrix from just after its `[` to its `]`; returns them and the next position.
fn matrix(
    toks: &[(usize, Tok)],
    mut i: usize,
    file: &str,
    record: &str,
    start: usize,
) -> Result<(Matrix, usize), ImportError> {
    let mut rows: Matrix = Vec::new();
    let mut row: Vec<String> = Vec::new();
    let mut row_line = start;
    loop {
        let Some((line, t)) = toks.get(i) else {
            return Err(ImportError::syntax(
                file,
                start,
                record.to_string(),
                "the file ends inside the matrix (no closing `]`)",
            ));
        };
        i += 1;
        match t {
            Tok::Num(v) => {
                if row.is_empty() {
                    row_line = *line;
                }
                row.push(v.clone());
            }
            Tok::Sym(',') => {}
            Tok::Sym(';') | Tok::Newline => {
                if !row.is_empty() {
                    rows.push((row_line, std::mem::take(&mut row)));
                }
            }
            Tok::Sym(']') => {
                if !row.is_empty() {
                    rows.push((row_line, row));
                }
                return Ok((rows, i));
            }
            Tok::Ident(s) => {
                return Err(ImportError::syntax(
                    file,
                    *line,
                    format!("{record} row {}", rows.len() + 1),
                    format!("`{s}` is not a number"),
                ));
            }
            other => {
                return Err(ImportError::syntax(
                    file,
                    *line,
                    format!("{record} row {}", rows.len() + 1),
                    format!("unexpected {}", describe(other)),
                ));
            }
        }
    }
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Sym(c) => format!("`{c}`"),
        Tok::Str => "string".to_string(),
        Tok::Ident(s) | Tok::Num(s) => format!("`{s}`"),
        Tok::Newline => "end of line".to_string(),
    }
}

/// One row being converted, for messages.
struct Row<'a> {
    file: &'a str,
    line: usize,
    name: String,
    v: &'a [String],
}

impl Row<'_> {
    fn err(&self, m: impl Into<String>) -> ImportError {
        ImportError::syntax(self.file, self.line, self.name.clone(), m)
    }

    fn num(&self, k: usize, col: &str) -> Result<f64, ImportError> {
        let t = self.v.get(k).map_or("", String::as_str);
        parse_number(t).ok_or_else(|| {
            self.err(format!(
                "column {} ({col}): `{t}` is not a finite number",
                k + 1
            ))
        })
    }

    fn int(&self, k: usize, col: &str) -> Result<i64, ImportError> {
        let v = self.num(k, col)?;
        if v.fract() != 0.0 || v.abs() >= 1e15 {
            return Err(self.err(format!("column {} ({col}): {v} is not an integer", k + 1)));
        }
        Ok(v as i64)
    }

    fn bus(&self, k: usize, col: &str) -> Result<u32, ImportError> {
        let v = self.int(k, col)?;
        u32::try_from(v)
            .ok()
            .filter(|&b| b > 0)
            .ok_or_else(|| self.err(format!("column {} ({col}): {v} is not a bus number", k + 1)))
    }

    fn small(&self, k: usize, col: &str) -> Result<u32, ImportError> {
        let v = self.int(k, col)?;
        u32::try_from(v).map_err(|_| {
            self.err(format!(
                "column {} ({col}): {v} is not a non-negative integer",
                k + 1
            ))
        })
    }

    fn columns(&self, n: usize) -> Result<(), ImportError> {
        if self.v.len() < n {
            return Err(self.err(format!("{} columns, at least {n} expected", self.v.len())));
        }
        Ok(())
    }
}

/// Parses the text of a MATPOWER `.m` case file; `file` names it in messages.
pub fn parse(text: &str, file: &str) -> Result<ImportedCase, ImportError> {
    let toks = tokens(text, file)?;
    let a = parse_statements(&toks, file)?;
    let last = text.lines().count().max(1);
    let base_mva = match &a.base_mva {
        Some((line, v)) => parse_number(v).filter(|b| *b > 0.0).ok_or_else(|| {
            ImportError::syntax(
                file,
                *line,
                "mpc.baseMVA",
                format!("`{v}` is not a positive number"),
            )
        })?,
        None => 100.0,
    };
    let missing = |what: &str| {
        ImportError::syntax(
            file,
            last,
            format!("mpc.{what}"),
            format!("the file has no `mpc.{what} = [ … ];` matrix"),
        )
    };
    let (_, bus_rows) = a.bus.as_ref().ok_or_else(|| missing("bus"))?;
    let (_, gen_rows) = a.gen_.as_ref().ok_or_else(|| missing("gen"))?;
    let (_, branch_rows) = a.branch.as_ref().ok_or_else(|| missing("branch"))?;
    let name = std::path::Path::new(file)
        .file_stem()
        .map_or_else(|| file.to_string(), |s| s.to_string_lossy().into_owned());
    let mut case = network_case(
        &name,
        &format!("MATPOWER case {name}"),
        &format!("MATPOWER case file {file}"),
        base_mva,
        60.0,
    );
    let mut notes = Vec::new();
    let mut index: HashMap<u32, usize> = HashMap::new();
    let mut isolated: HashMap<u32, ()> = HashMap::new();
    let mut loads = Vec::new();
    for (line, v) in bus_rows {
        let first = v.first().map_or("?", String::as_str);
        let row = Row {
            file,
            line: *line,
            name: format!("bus {first}"),
            v,
        };
        row.columns(13)?;
        let number = row.bus(0, "BUS_I")?;
        let ty = row.int(1, "BUS_TYPE")?;
        let bus_type = match ty {
            1 => BusType::PQ,
            2 => BusType::PV,
            3 => BusType::REF,
            4 => BusType::PQ,
            _ => return Err(row.err(format!("column 2 (BUS_TYPE): {ty} is not 1, 2, 3 or 4"))),
        };
        if index.contains_key(&number) || isolated.contains_key(&number) {
            return Err(row.err("the bus number appears twice"));
        }
        if ty == 4 {
            isolated.insert(number, ());
            continue;
        }
        let vm = row.num(7, "VM")?;
        if vm <= 0.0 {
            return Err(row.err(format!("column 8 (VM): {vm} pu is not positive")));
        }
        let bus = Bus {
            bus: number,
            bus_type,
            pd_mw: row.num(2, "PD")?,
            qd_mvar: row.num(3, "QD")?,
            gs_mw: row.num(4, "GS")?,
            bs_mvar: row.num(5, "BS")?,
            area: row.small(6, "BUS_AREA")?,
            vm,
            va_deg: row.num(8, "VA")?,
            base_kv: row.num(9, "BASE_KV")?,
            zone: row.small(10, "ZONE")?,
            vmax: row.num(11, "VMAX")?,
            vmin: row.num(12, "VMIN")?,
        };
        if bus.pd_mw != 0.0 || bus.qd_mvar != 0.0 {
            loads.push(ImportedLoad {
                bus: number,
                id: "1".to_string(),
                in_service: true,
                pq: (bus.pd_mw, bus.qd_mvar),
                current: (0.0, 0.0),
                admittance: (0.0, 0.0),
                at: Location {
                    file: file.to_string(),
                    line: *line,
                },
            });
        }
        index.insert(number, case.buses.len());
        case.buses.push(bus);
    }
    let mut dropped = 0usize;
    let mut generators = Vec::new();
    let mut per_bus: HashMap<u32, usize> = HashMap::new();
    for (k, (line, v)) in gen_rows.iter().enumerate() {
        let first = v.first().map_or("?", String::as_str);
        let row = Row {
            file,
            line: *line,
            name: format!("generator {} at bus {first}", k + 1),
            v,
        };
        row.columns(10)?;
        let bus = row.bus(0, "GEN_BUS")?;
        if !index.contains_key(&bus) {
            if isolated.contains_key(&bus) {
                dropped += 1;
                continue;
            }
            return Err(row.err(format!("bus {bus} is not in mpc.bus")));
        }
        let vg = row.num(5, "VG")?;
        if vg <= 0.0 {
            return Err(row.err(format!("column 6 (VG): {vg} pu is not positive")));
        }
        let mbase = row.num(6, "MBASE")?;
        let n = per_bus.entry(bus).or_insert(0);
        *n += 1;
        case.generators.push(Generator {
            bus,
            pg_mw: row.num(1, "PG")?,
            qg_mvar: row.num(2, "QG")?,
            qmax_mvar: row.num(3, "QMAX")?,
            qmin_mvar: row.num(4, "QMIN")?,
            vg,
            mbase_mva: mbase,
            status: u8::from(row.num(7, "GEN_STATUS")? > 0.0),
            pmax_mw: row.num(8, "PMAX")?,
            pmin_mw: row.num(9, "PMIN")?,
        });
        generators.push(ImportedGenerator {
            bus,
            id: n.to_string(),
            mbase_mva: mbase,
            r_source: 0.0,
            x_source: 0.0,
            at: Location {
                file: file.to_string(),
                line: *line,
            },
        });
    }
    for (k, (line, v)) in branch_rows.iter().enumerate() {
        let (f, t) = (
            v.first().map_or("?", String::as_str),
            v.get(1).map_or("?", String::as_str),
        );
        let row = Row {
            file,
            line: *line,
            name: format!("branch {} ({f}-{t})", k + 1),
            v,
        };
        row.columns(11)?;
        let from = row.bus(0, "F_BUS")?;
        let to = row.bus(1, "T_BUS")?;
        let mut skip = false;
        for b in [from, to] {
            if !index.contains_key(&b) {
                if isolated.contains_key(&b) {
                    skip = true;
                } else {
                    return Err(row.err(format!("bus {b} is not in mpc.bus")));
                }
            }
        }
        if skip {
            dropped += 1;
            continue;
        }
        let (r, x) = (row.num(2, "BR_R")?, row.num(3, "BR_X")?);
        if r == 0.0 && x == 0.0 {
            return Err(row.err("BR_R = BR_X = 0: a branch needs an impedance"));
        }
        let ratio = row.num(8, "TAP")?;
        if ratio < 0.0 {
            return Err(row.err(format!("column 9 (TAP): {ratio} is negative")));
        }
        case.branches.push(Branch {
            from,
            to,
            r,
            x,
            b: row.num(4, "BR_B")?,
            rate_a_mva: row.num(5, "RATE_A")?,
            rate_b_mva: row.num(6, "RATE_B")?,
            rate_c_mva: row.num(7, "RATE_C")?,
            ratio,
            angle_deg: row.num(9, "SHIFT")?,
            status: u8::from(row.num(10, "BR_STATUS")? > 0.0),
        });
    }
    if !isolated.is_empty() {
        notes.push(format!(
            "{} isolated bus(es) (type 4) left out with {dropped} element(s) connected to them",
            isolated.len()
        ));
    }
    let mut pv_without = 0usize;
    for b in &mut case.buses {
        if b.bus_type == BusType::PV
            && !case
                .generators
                .iter()
                .any(|g| g.bus == b.bus && g.in_service())
        {
            b.bus_type = BusType::PQ;
            pv_without += 1;
        }
    }
    if pv_without > 0 {
        notes.push(format!(
            "{pv_without} PV bus(es) without an in-service generator are PQ buses (as MATPOWER's bustypes)"
        ));
    }
    let mut vg_at: HashMap<u32, f64> = HashMap::new();
    let mut differing = 0usize;
    for g in case.generators.iter().filter(|g| g.in_service()) {
        if let Some(&v) = vg_at.get(&g.bus) {
            if v != g.vg {
                differing += 1;
            }
        }
        vg_at.insert(g.bus, g.vg);
    }
    if differing > 0 {
        notes.push(format!(
            "{differing} generator(s) share a bus with another of a different VG: the last in-service one holds the bus (as MATPOWER)"
        ));
    }
    Ok(ImportedCase {
        case,
        generators,
        loads,
        bus_names: Vec::new(),
        area_names: Vec::new(),
        zone_names: Vec::new(),
        owner_names: Vec::new(),
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const CASE: &str = "function mpc = t3\n\
% a three-bus case written for these tests\n\
mpc.version = '2';\n\
mpc.baseMVA = 50;\n\
mpc.bus = [\n\
\t1\t3\t0\t0\t0\t0\t1\t1.02\t0\t230\t1\t1.1\t0.9;\n\
\t2\t2\t10\t5\t0\t2.5\t1\t1\t0\t230\t1\t1.1\t0.9; % comment\n\
\t3\t1\t20, 8, 1, 0, 2, 1, -1, 230, 1, 1.1, ...\n\
\t 0.9\n\
\t4\t4\t0\t0\t0\t0\t1\t1\t0\t230\t1\t1.1\t0.9;\n\
];\n\
mpc.gen = [\n\
\t1\t20\t0\t99\t-99\t1.02\t100\t1\t50\t0\t0;\n\
\t2\t10\t0\t99\t-99\t1.01\t80\t1\t50\t0;\n\
\t2\t5\t0\t99\t-99\t1.01\t60\t0\t50\t0;\n\
];\n\
mpc.branch = [\n\
\t1\t2\t0.01\t0.1\t0.02\t100\t0\t0\t0\t0\t1\t-360\t360;\n\
\t2\t3\t0.01\t-0.1\t0\t0\t0\t0\t1.05\t3\t1;\n\
\t3\t4\t0.01\t0.1\t0\t0\t0\t0\t0\t0\t1;\n\
];\n\
mpc.gencost = [ 2 0 0 3 0.1 1 0; ];\n\
mpc.bus_name = { 'A'; 'B'; };\n";

    #[test]
    fn tables_rows_and_conversions() {
        let c = parse(CASE, "t3.m").unwrap();
        let case = &c.case;
        assert_eq!(case.base_mva, 50.0);
        assert_eq!(case.buses.len(), 3);
        assert_eq!(case.buses[2].vmin, 0.9);
        assert_eq!(case.buses[1].bs_mvar, 2.5);
        assert_eq!(case.buses[2].va_deg, -1.0);
        assert_eq!(case.generators.len(), 3);
        assert_eq!(case.generators[2].status, 0);
        assert_eq!(
            c.generators
                .iter()
                .map(|g| (g.bus, g.id.as_str(), g.mbase_mva, g.x_source))
                .collect::<Vec<_>>(),
            vec![
                (1, "1", 100.0, 0.0),
                (2, "1", 80.0, 0.0),
                (2, "2", 60.0, 0.0)
            ]
        );
        assert_eq!(case.branches.len(), 2);
        assert_eq!(
            (case.branches[1].ratio, case.branches[1].angle_deg),
            (1.05, 3.0)
        );
        assert_eq!(c.loads.len(), 2);
        assert_eq!(c.loads[1].pq, (20.0, 8.0));
        assert_eq!(c.loads[1].at.line, 8);
        assert!(c.notes.iter().any(|n| n.contains("isolated")));
        assert!(case.validate_network().is_ok());
    }

    #[test]
    fn errors_name_file_line_and_row() {
        let e = parse(&CASE.replace("\t20\t0\t99", "\t2x\t0\t99"), "a.m")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("a.m:13: generator 1 at bus 1: column 2 (PG)"),
            "{e}"
        );
        let e = parse(
            &CASE.replace("\t2\t3\t0.01\t-0.1", "\t2\t7\t0.01\t-0.1"),
            "b.m",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with("b.m:19: branch 2 (2-7): bus 7 is not in mpc.bus"),
            "{e}"
        );
        let e = parse(&CASE.replace("1.1\t0.9;\n\t2", "1.1;\n\t2"), "c.m")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("c.m:6: bus 1: 12 columns, at least 13"),
            "{e}"
        );
        let e = parse(&CASE.replace("mpc.branch = [", "mpc.branchX = ["), "d.m")
            .unwrap_err()
            .to_string();
        assert!(e.contains("no `mpc.branch"), "{e}");
        let cut = &CASE[..CASE.find("mpc.gen").unwrap() + 30];
        let e = parse(cut, "e.m").unwrap_err().to_string();
        assert!(
            e.starts_with("e.m:12: mpc.gen: the file ends inside the matrix"),
            "{e}"
        );
    }

    #[test]
    fn hostile_inputs_never_panic() {
        for t in [
            "",
            "mpc.bus = [",
            "mpc.bus = [ 1 2 3 ]",
            "mpc.baseMVA = ;",
            "mpc.bus = [ ; ; ]; mpc.gen = []; mpc.branch = [];",
            "mpc.bus = [ 1 3 0 0 0 0 1 1 0 1 1 1 1 ];\nmpc.gen=[1 0 0 0 0 1 1 1 0 0];\nmpc.branch=[];",
            "'",
            "mpc.bus = [ 1e999 ];",
            "...\n...",
            "a'b = [",
            "mpc.bus = [ -4294967297 3 0 0 0 0 1 1 0 1 1 1 1 ];",
        ] {
            let _ = parse(t, "h.m");
        }
    }
}
