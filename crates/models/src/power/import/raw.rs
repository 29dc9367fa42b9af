//! PSS/E power-flow data (`.raw`, revisions 32, 33 and 34) into an [`ImportedCase`].
//!
//! # Format
//! Line 1 is the case identification `IC, SBASE, REV, XFRRAT, NXFRAT, BASFRQ` (REV absent: 33),
//! lines 2 and 3 are titles. Revision 34 then has system-wide data up to its `0` record. Then the
//! sections, each ended by a record whose first field is `0`; `Q` ends the data anywhere. Fields
//! are separated by commas or blanks; an empty field between commas takes the default of PSS/E;
//! strings are in single (or double) quotes; `/` outside quotes starts a comment; lines starting
//! with `@!` (revision 34 column headers) are comments.
//!
//! Sections read: bus, load, fixed shunt, generator, non-transformer branch, transformer (two- and
//! three-winding), area, zone, owner, switched shunt. Skipped (their records counted in a note):
//! two-terminal and VSC dc lines, impedance correction tables, multi-terminal dc lines,
//! multi-section line groupings, inter-area transfers, FACTS devices, and in revision 34 the
//! system-wide data and system switching devices. Everything after the switched shunts (GNE,
//! induction machines, substations) is not read.
//!
//! # Conversions (see `docs/cases.md`, "Reading PSS/E and MATPOWER files")
//! - Loads: each in-service load enters the power flow as the constant power
//!   `PL + IP·V0 + YP·V0²`, `QL + IQ·V0 − YQ·V0²` with V0 the bus voltage of the file, which is
//!   how ANDES's power flow takes them; the three parts are kept in [`ImportedLoad`].
//! - Generators: every in-service generator holds the voltage of its own bus at VS (a remote IREG
//!   is not represented, as in ANDES); where several share a bus, the first one's VS holds; a bus
//!   with an in-service generator is PV (REF if its IDE is 3) whatever its IDE; ZSORCE is kept in
//!   [`ImportedGenerator`] and does not enter the power flow.
//! - Transformers: CW 1/2/3 windings ratios to per unit of the bus base voltages (t1, t2), CZ 1/2/3
//!   impedances to the system base, then MATPOWER's from-side tap `t1/t2` with the impedance
//!   referred to the to side (`·t2²`); CM 1/2 magnetizing admittance as a shunt at the winding-1
//!   bus. A three-winding transformer becomes a star bus (numbered above every bus of the file)
//!   and three branches, one per winding, each with its own ratio and phase shift.
//! - Shunts: fixed shunts and the line-end shunts GI, BI, GJ, BJ go into the bus shunts; switched
//!   shunts are fixed at BINIT.
//! - Buses of type 4 (isolated) are left out, with what is connected to them.

use std::collections::HashMap;

use super::{
    ImportError, ImportedCase, ImportedGenerator, ImportedLoad, Location, network_case,
    parse_number, read_text,
};
use crate::power::case::{Branch, Bus, BusType, Generator};

/// The r and x (pu) given to a three-winding transformer's winding whose star impedance is zero
/// (Z12 + Z23 = Z31 and the like): what ANDES adds to the impedance of every branch.
pub const ZERO_STAR_IMPEDANCE: f64 = 1e-8;

/// Reads a `.raw` file from disk.
pub fn read(path: &std::path::Path) -> Result<ImportedCase, ImportError> {
    let (text, file) = read_text(path)?;
    parse(&text, &file)
}

/// One field of a record: `None` where it is empty (PSS/E's default applies).
type Field = Option<String>;

/// The fields of a line: what precedes `/` outside quotes, split at commas; each comma-separated
/// piece split again at blanks; quoted strings kept whole (quotes removed, padding trimmed).
fn fields_of(line: &str) -> Result<Vec<Field>, String> {
    let mut pieces: Vec<String> = Vec::new();
    let mut current = String::new();
    let mut quote: Option<char> = None;
    for c in line.chars() {
        match quote {
            Some(q) => {
                if c == q {
                    quote = None;
                }
                current.push(c);
            }
            None => match c {
                '\'' | '"' => {
                    quote = Some(c);
                    current.push(c);
                }
                '/' => break,
                ',' => pieces.push(std::mem::take(&mut current)),
                _ => current.push(c),
            },
        }
    }
    if let Some(q) = quote {
        return Err(format!("unclosed quote {q}"));
    }
    let had_comma = !pieces.is_empty();
    pieces.push(current);
    let mut out = Vec::new();
    let last = pieces.len() - 1;
    for (k, piece) in pieces.iter().enumerate() {
        let tokens = blank_split(piece);
        if tokens.is_empty() {
            // An empty field between commas; a trailing blank piece adds nothing.
            if had_comma && k < last {
                out.push(None);
            }
        } else {
            out.extend(tokens.into_iter().map(Some));
        }
    }
    Ok(out)
}

/// A comma-free piece split at blanks, quoted strings whole.
fn blank_split(piece: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut chars = piece.chars().peekable();
    while let Some(&c) = chars.peek() {
        if c.is_whitespace() {
            chars.next();
        } else if c == '\'' || c == '"' {
            chars.next();
            let mut s = String::new();
            for d in chars.by_ref() {
                if d == c {
                    break;
                }
                s.push(d);
            }
            out.push(s.trim().to_string());
        } else {
            let mut s = String::new();
            while let Some(&d) = chars.peek() {
                if d.is_whitespace() || d == '\'' || d == '"' {
                    break;
                }
                s.push(d);
                chars.next();
            }
            out.push(s);
        }
    }
    out
}

/// A record being read: its fields, where it is and how messages name it.
struct Rec<'a> {
    file: &'a str,
    line: usize,
    name: String,
    f: Vec<Field>,
}

impl Rec<'_> {
    fn err(&self, message: impl Into<String>) -> ImportError {
        ImportError::syntax(self.file, self.line, self.name.clone(), message)
    }

    fn raw(&self, k: usize) -> Option<&str> {
        self.f.get(k).and_then(|v| v.as_deref())
    }

    /// A number, `default` where the field is empty or absent.
    fn num(&self, k: usize, field: &str, default: f64) -> Result<f64, ImportError> {
        match self.raw(k) {
            None => Ok(default),
            Some(t) => parse_number(t).ok_or_else(|| {
                self.err(format!(
                    "field {} ({field}): `{t}` is not a finite number",
                    k + 1
                ))
            }),
        }
    }

    /// An integer (written `1` or `1.0`), `default` where empty or absent.
    fn int(&self, k: usize, field: &str, default: i64) -> Result<i64, ImportError> {
        match self.raw(k) {
            None => Ok(default),
            Some(t) => {
                let v = parse_number(t).filter(|v| v.fract() == 0.0 && v.abs() < 1e15);
                v.map(|v| v as i64).ok_or_else(|| {
                    self.err(format!(
                        "field {} ({field}): `{t}` is not an integer",
                        k + 1
                    ))
                })
            }
        }
    }

    /// A bus number (its absolute value: a negative J marks the metered end); required.
    fn bus(&self, k: usize, field: &str) -> Result<u32, ImportError> {
        let Some(t) = self.raw(k) else {
            return Err(self.err(format!("field {} ({field}) is missing", k + 1)));
        };
        let v = self.int(k, field, 0)?.unsigned_abs();
        if v == 0 || v > u64::from(u32::MAX) {
            return Err(self.err(format!(
                "field {} ({field}): `{t}` is not a bus number",
                k + 1
            )));
        }
        Ok(v as u32)
    }

    fn text(&self, k: usize, default: &str) -> String {
        self.raw(k).unwrap_or(default).to_string()
    }
}

/// How a record is named in messages, from its first fields as written.
fn record_name(kind: Kind, f: &[Field], line: usize) -> String {
    let g = |k: usize| f.get(k).and_then(|v| v.as_deref()).unwrap_or("?");
    let id = |k: usize| f.get(k).and_then(|v| v.as_deref()).unwrap_or("1");
    match kind {
        Kind::Bus => format!("bus {}", g(0)),
        Kind::Load => format!("load at bus {} id '{}'", g(0), id(1)),
        Kind::FixedShunt => format!("fixed shunt at bus {} id '{}'", g(0), id(1)),
        Kind::Generator => format!("generator at bus {} id '{}'", g(0), id(1)),
        Kind::Branch => format!("branch {}-{} circuit '{}'", g(0), g(1), id(2)),
        Kind::Transformer => {
            if matches!(g(2), "0" | "?") {
                format!("transformer {}-{} circuit '{}'", g(0), g(1), id(3))
            } else {
                format!(
                    "three-winding transformer {}-{}-{} circuit '{}'",
                    g(0),
                    g(1),
                    g(2),
                    id(3)
                )
            }
        }
        Kind::Area => format!("area {}", g(0)),
        Kind::Zone => format!("zone {}", g(0)),
        Kind::Owner => format!("owner {}", g(0)),
        Kind::SwitchedShunt => format!("switched shunt at bus {}", g(0)),
        Kind::Skip(what) => format!("{what} record of line {line}"),
    }
}

/// The sections of a `.raw` file, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Bus,
    Load,
    FixedShunt,
    Generator,
    Branch,
    Transformer,
    Area,
    Zone,
    Owner,
    SwitchedShunt,
    Skip(&'static str),
}

impl Kind {
    fn section(self) -> &'static str {
        match self {
            Kind::Bus => "bus",
            Kind::Load => "load",
            Kind::FixedShunt => "fixed shunt",
            Kind::Generator => "generator",
            Kind::Branch => "branch",
            Kind::Transformer => "transformer",
            Kind::Area => "area",
            Kind::Zone => "zone",
            Kind::Owner => "owner",
            Kind::SwitchedShunt => "switched shunt",
            Kind::Skip(what) => what,
        }
    }
}

fn sections(version: i64) -> Vec<Kind> {
    let mut s = vec![
        Kind::Bus,
        Kind::Load,
        Kind::FixedShunt,
        Kind::Generator,
        Kind::Branch,
    ];
    if version >= 34 {
        s.push(Kind::Skip("system switching device"));
    }
    s.extend([
        Kind::Transformer,
        Kind::Area,
        Kind::Skip("two-terminal dc line"),
        Kind::Skip("VSC dc line"),
        Kind::Skip("impedance correction table"),
        Kind::Skip("multi-terminal dc line"),
        Kind::Skip("multi-section line"),
        Kind::Zone,
        Kind::Skip("inter-area transfer"),
        Kind::Owner,
        Kind::Skip("FACTS device"),
        Kind::SwitchedShunt,
    ]);
    s
}

/// The lines of the file with their numbers, `@!` comment lines left out.
struct Lines<'a> {
    lines: Vec<(usize, &'a str)>,
    pos: usize,
}

impl<'a> Lines<'a> {
    fn next(&mut self) -> Option<(usize, &'a str)> {
        while let Some(&(n, l)) = self.lines.get(self.pos) {
            self.pos += 1;
            if !l.trim_start().starts_with("@!") {
                return Some((n, l));
            }
        }
        None
    }

    fn last_line(&self) -> usize {
        self.lines.last().map_or(1, |&(n, _)| n)
    }
}

/// Whether the line is the `Q` record (end of data).
fn is_q(line: &str) -> bool {
    let t = line.trim_start();
    t.starts_with('Q') && t[1..].trim_start().is_empty_or_comment()
}

trait EmptyOrComment {
    fn is_empty_or_comment(&self) -> bool;
}

impl EmptyOrComment for str {
    fn is_empty_or_comment(&self) -> bool {
        self.is_empty() || self.starts_with('/') || self.starts_with(',')
    }
}

/// Whether the fields are a section's terminating `0` record.
fn is_end(f: &[Field]) -> bool {
    matches!(f.first(), Some(Some(t)) if t == "0")
}

struct RawBus {
    bus: Bus,
    name: String,
    ide: i64,
    line: usize,
}

struct RawGen {
    row: Generator,
    imported: ImportedGenerator,
    ireg: u32,
}

/// A branch before the isolated buses are dropped; the shunts its ends carry (MW, Mvar at 1 pu).
struct RawBranch {
    branch: Branch,
    end_shunts: [(u32, f64, f64); 2],
    line: usize,
    name: String,
}

/// Everything read, before the case is assembled.
struct Data {
    sbase: f64,
    version: i64,
    buses: Vec<RawBus>,
    loads: Vec<ImportedLoad>,
    shunts: Vec<(u32, f64, f64, usize)>,
    gens: Vec<RawGen>,
    branches: Vec<RawBranch>,
    three_winding: Vec<ThreeWinding>,
    switched: Vec<(u32, f64, usize)>,
    areas: Vec<(u32, String)>,
    zones: Vec<(u32, String)>,
    owners: Vec<(u32, String)>,
    skipped: Vec<(&'static str, usize)>,
    notes: Vec<String>,
}

/// One winding of a three-winding transformer: bus, r, x, ratio, angle, rates A, B, C, in service.
type Winding = (u32, f64, f64, f64, f64, [f64; 3], bool);

/// A three-winding transformer, converted: per winding (bus, r, x, ratio, angle, rate A, B, C,
/// in service); the star voltage; the magnetizing shunt at the winding-1 bus (MW, Mvar).
struct ThreeWinding {
    name: String,
    line: usize,
    windings: [Winding; 3],
    star_v: (f64, f64),
    magnetizing: (f64, f64),
    any_in_service: bool,
    /// A winding whose star impedance is zero: the star bus starts from its bus's voltage.
    zero_winding: Option<usize>,
}

/// Parses the text of a `.raw` file; `file` names it in messages.
pub fn parse(text: &str, file: &str) -> Result<ImportedCase, ImportError> {
    let all: Vec<(usize, &str)> = text.lines().enumerate().map(|(i, l)| (i + 1, l)).collect();
    let mut lines = Lines { lines: all, pos: 0 };
    let head = "case identification";
    let Some((n1, first)) = lines.next() else {
        return Err(ImportError::syntax(file, 1, head, "the file is empty"));
    };
    let f = fields_of(first).map_err(|m| ImportError::syntax(file, n1, head, m))?;
    let rec = Rec {
        file,
        line: n1,
        name: head.to_string(),
        f,
    };
    let ic = rec.int(0, "IC", 0)?;
    if ic != 0 {
        return Err(rec.err(format!(
            "field 1 (IC) is {ic}: a change case (data added to a base case) is not read; only IC = 0"
        )));
    }
    let sbase = rec.num(1, "SBASE", 100.0)?;
    if sbase <= 0.0 {
        return Err(rec.err(format!("field 2 (SBASE): {sbase} MVA is not positive")));
    }
    let version = rec.int(2, "REV", 33)?;
    if !(32..=34).contains(&version) {
        return Err(rec.err(format!(
            "field 3 (REV): revision {version} is not read (32, 33 and 34 are)"
        )));
    }
    let frequency = rec.num(5, "BASFRQ", 60.0)?;
    let frequency = if frequency == 0.0 { 60.0 } else { frequency };
    if frequency < 0.0 {
        return Err(rec.err(format!("field 6 (BASFRQ): {frequency} Hz is not positive")));
    }
    let mut titles = Vec::new();
    for k in 0..2 {
        match lines.lines.get(lines.pos) {
            Some(&(_, l)) => {
                titles.push(l.trim().to_string());
                lines.pos += 1;
            }
            None => {
                return Err(ImportError::syntax(
                    file,
                    lines.last_line(),
                    head,
                    format!("the file ends before title line {} (line {})", k + 1, k + 2),
                ));
            }
        }
    }
    let mut data = Data {
        sbase,
        version,
        buses: Vec::new(),
        loads: Vec::new(),
        shunts: Vec::new(),
        gens: Vec::new(),
        branches: Vec::new(),
        three_winding: Vec::new(),
        switched: Vec::new(),
        areas: Vec::new(),
        zones: Vec::new(),
        owners: Vec::new(),
        skipped: Vec::new(),
        notes: Vec::new(),
    };
    let mut ended = false;
    if version >= 34 {
        ended = skip_section(&mut lines, file, "system-wide", &mut data)?;
    }
    for kind in sections(version) {
        if ended {
            break;
        }
        ended = read_section(&mut lines, file, kind, &mut data)?;
    }
    let name = std::path::Path::new(file)
        .file_stem()
        .map_or_else(|| file.to_string(), |s| s.to_string_lossy().into_owned());
    let description = titles
        .iter()
        .filter(|t| !t.is_empty())
        .cloned()
        .collect::<Vec<_>>()
        .join(" / ");
    assemble(data, &name, &description, file, frequency)
}

/// Skips the records of a section up to its `0` record; returns whether `Q` ended the data.
fn skip_section(
    lines: &mut Lines<'_>,
    file: &str,
    what: &'static str,
    data: &mut Data,
) -> Result<bool, ImportError> {
    let mut count = 0usize;
    loop {
        let Some((n, line)) = lines.next() else {
            return Err(ImportError::syntax(
                file,
                lines.last_line(),
                format!("{what} data"),
                format!("the file ends inside the {what} data (no `0` record ends it)"),
            ));
        };
        if is_q(line) {
            return Ok(true);
        }
        let f =
            fields_of(line).map_err(|m| ImportError::syntax(file, n, format!("{what} data"), m))?;
        if is_end(&f) {
            break;
        }
        if !f.is_empty() {
            count += 1;
        }
    }
    if count > 0 && what != "system-wide" {
        data.skipped.push((what, count));
    }
    Ok(false)
}

/// Reads one section up to its `0` record; returns whether `Q` ended the data.
fn read_section(
    lines: &mut Lines<'_>,
    file: &str,
    kind: Kind,
    data: &mut Data,
) -> Result<bool, ImportError> {
    if let Kind::Skip(what) = kind {
        return skip_section(lines, file, what, data);
    }
    loop {
        let Some((n, line)) = lines.next() else {
            return Err(ImportError::syntax(
                file,
                lines.last_line(),
                format!("{} data", kind.section()),
                format!(
                    "the file ends inside the {} data (no `0` record ends it)",
                    kind.section()
                ),
            ));
        };
        if is_q(line) {
            return Ok(true);
        }
        let f = fields_of(line)
            .map_err(|m| ImportError::syntax(file, n, format!("{} data", kind.section()), m))?;
        if f.is_empty() {
            continue;
        }
        if is_end(&f) {
            return Ok(false);
        }
        let name = record_name(kind, &f, n);
        let rec = Rec {
            file,
            line: n,
            name,
            f,
        };
        match kind {
            Kind::Bus => bus(&rec, data)?,
            Kind::Load => load(&rec, data)?,
            Kind::FixedShunt => {
                let b = rec.bus(0, "I")?;
                if rec.int(2, "STATUS", 1)? != 0 {
                    let g = rec.num(3, "GL", 0.0)?;
                    let bl = rec.num(4, "BL", 0.0)?;
                    data.shunts.push((b, g, bl, rec.line));
                }
            }
            Kind::Generator => generator(&rec, data)?,
            Kind::Branch => branch(&rec, data)?,
            Kind::Transformer => transformer(rec, lines, data)?,
            Kind::Area => {
                let a = rec.int(0, "I", 0)?;
                data.areas.push((a as u32, rec.text(4, "")));
            }
            Kind::Zone => {
                let z = rec.int(0, "I", 0)?;
                data.zones.push((z as u32, rec.text(1, "")));
            }
            Kind::Owner => {
                let o = rec.int(0, "I", 0)?;
                data.owners.push((o as u32, rec.text(1, "")));
            }
            Kind::SwitchedShunt => {
                let b = rec.bus(0, "I")?;
                let k = if data.version >= 34 { 10 } else { 9 };
                if rec.int(3, "STAT", 1)? != 0 {
                    let binit = rec.num(k, "BINIT", 0.0)?;
                    data.switched.push((b, binit, rec.line));
                }
            }
            Kind::Skip(_) => {}
        }
    }
}

fn location(rec: &Rec<'_>) -> Location {
    Location {
        file: rec.file.to_string(),
        line: rec.line,
    }
}

fn bus(rec: &Rec<'_>, data: &mut Data) -> Result<(), ImportError> {
    let number = rec.bus(0, "I")?;
    let ide = rec.int(3, "IDE", 1)?;
    if !(1..=4).contains(&ide) {
        return Err(rec.err(format!("field 4 (IDE): bus type {ide} is not 1, 2, 3 or 4")));
    }
    let small = |v: i64, field: &str| -> Result<u32, ImportError> {
        u32::try_from(v).map_err(|_| rec.err(format!("{field} {v} is not a non-negative number")))
    };
    let vm = rec.num(7, "VM", 1.0)?;
    if vm <= 0.0 {
        return Err(rec.err(format!("field 8 (VM): {vm} pu is not positive")));
    }
    let (vmax, vmin) = if data.version >= 33 {
        (rec.num(9, "NVHI", 1.1)?, rec.num(10, "NVLO", 0.9)?)
    } else {
        (1.1, 0.9)
    };
    data.buses.push(RawBus {
        bus: Bus {
            bus: number,
            bus_type: BusType::PQ,
            pd_mw: 0.0,
            qd_mvar: 0.0,
            gs_mw: 0.0,
            bs_mvar: 0.0,
            area: small(rec.int(4, "AREA", 1)?, "AREA")?,
            vm,
            va_deg: rec.num(8, "VA", 0.0)?,
            base_kv: rec.num(2, "BASKV", 0.0)?,
            zone: small(rec.int(5, "ZONE", 1)?, "ZONE")?,
            vmax,
            vmin,
        },
        name: rec.text(1, ""),
        ide,
        line: rec.line,
    });
    Ok(())
}

fn load(rec: &Rec<'_>, data: &mut Data) -> Result<(), ImportError> {
    let bus = rec.bus(0, "I")?;
    let status = rec.int(2, "STATUS", 1)?;
    data.loads.push(ImportedLoad {
        bus,
        id: rec.text(1, "1"),
        in_service: status != 0,
        pq: (rec.num(5, "PL", 0.0)?, rec.num(6, "QL", 0.0)?),
        current: (rec.num(7, "IP", 0.0)?, rec.num(8, "IQ", 0.0)?),
        // PSS/E's YQ is positive for a capacitive load; stored as a demand.
        admittance: (rec.num(9, "YP", 0.0)?, -rec.num(10, "YQ", 0.0)?),
        at: location(rec),
    });
    Ok(())
}

fn generator(rec: &Rec<'_>, data: &mut Data) -> Result<(), ImportError> {
    let bus = rec.bus(0, "I")?;
    // Revision 34 adds NREG after IREG: the later fields move by one.
    let o = usize::from(data.version >= 34);
    let vs = rec.num(6, "VS", 1.0)?;
    if vs <= 0.0 {
        return Err(rec.err(format!("field 7 (VS): {vs} pu is not positive")));
    }
    let ireg = rec
        .int(7, "IREG", 0)?
        .unsigned_abs()
        .min(u64::from(u32::MAX)) as u32;
    let mbase = rec.num(8 + o, "MBASE", data.sbase)?;
    let status = rec.int(14 + o, "STAT", 1)?;
    data.gens.push(RawGen {
        row: Generator {
            bus,
            pg_mw: rec.num(2, "PG", 0.0)?,
            qg_mvar: rec.num(3, "QG", 0.0)?,
            qmax_mvar: rec.num(4, "QT", 9999.0)?,
            qmin_mvar: rec.num(5, "QB", -9999.0)?,
            vg: vs,
            mbase_mva: mbase,
            status: u8::from(status != 0),
            pmax_mw: rec.num(16 + o, "PT", 9999.0)?,
            pmin_mw: rec.num(17 + o, "PB", -9999.0)?,
        },
        imported: ImportedGenerator {
            bus,
            id: rec.text(1, "1"),
            mbase_mva: mbase,
            r_source: rec.num(9 + o, "ZR", 0.0)?,
            x_source: rec.num(10 + o, "ZX", 1.0)?,
            at: location(rec),
        },
        ireg,
    });
    Ok(())
}

fn branch(rec: &Rec<'_>, data: &mut Data) -> Result<(), ImportError> {
    let from = rec.bus(0, "I")?;
    let to = rec.bus(1, "J")?;
    let (rate, shunt, st) = if data.version >= 34 {
        (7, 19, 23)
    } else {
        (6, 9, 13)
    };
    let r = rec.num(3, "R", 0.0)?;
    let x = rec.num(4, "X", 0.0)?;
    if r == 0.0 && x == 0.0 {
        return Err(rec.err(
            "R = X = 0: zero-impedance branches (bus ties) are not read; give the branch an impedance",
        ));
    }
    data.branches.push(RawBranch {
        branch: Branch {
            from,
            to,
            r,
            x,
            b: rec.num(5, "B", 0.0)?,
            rate_a_mva: rec.num(rate, "RATEA", 0.0)?,
            rate_b_mva: rec.num(rate + 1, "RATEB", 0.0)?,
            rate_c_mva: rec.num(rate + 2, "RATEC", 0.0)?,
            ratio: 0.0,
            angle_deg: 0.0,
            status: u8::from(rec.int(st, "ST", 1)? != 0),
        },
        end_shunts: [
            (
                from,
                rec.num(shunt, "GI", 0.0)? * data.sbase,
                rec.num(shunt + 1, "BI", 0.0)? * data.sbase,
            ),
            (
                to,
                rec.num(shunt + 2, "GJ", 0.0)? * data.sbase,
                rec.num(shunt + 3, "BJ", 0.0)? * data.sbase,
            ),
        ],
        line: rec.line,
        name: rec.name.clone(),
    });
    Ok(())
}

/// The base voltage of a bus read so far (kV; 0 when the bus is unknown or has none).
fn base_kv(data: &Data, bus: u32) -> f64 {
    data.buses
        .iter()
        .find(|b| b.bus.bus == bus)
        .map_or(0.0, |b| b.bus.base_kv)
}

/// Winding ratio in per unit of the bus base voltage (CW 1, 2 or 3).
fn winding_ratio(
    rec: &Rec<'_>,
    cw: i64,
    windv: f64,
    nomv: f64,
    bus_kv: f64,
    which: usize,
) -> Result<f64, ImportError> {
    match cw {
        1 => Ok(windv),
        2 | 3 if bus_kv <= 0.0 => Err(rec.err(format!(
            "CW = {cw} needs the base voltage of the winding-{which} bus, which is 0"
        ))),
        2 => Ok(windv / bus_kv),
        _ => {
            let nom = if nomv == 0.0 { bus_kv } else { nomv };
            Ok(windv * nom / bus_kv)
        }
    }
}

/// Leakage impedance on the system base (CZ 1, 2 or 3) from the file's (R or load loss, X or |Z|,
/// winding MVA base).
fn impedance(
    rec: &Rec<'_>,
    cz: i64,
    (r, x, s): (f64, f64, f64),
    sbase: f64,
    pair: &str,
) -> Result<(f64, f64), ImportError> {
    if cz == 1 {
        return Ok((r, x));
    }
    if s <= 0.0 {
        return Err(rec.err(format!(
            "SBASE{pair} = {s} MVA: CZ = {cz} needs a positive winding MVA base"
        )));
    }
    let (r, x) = if cz == 3 {
        // Load loss (W) and |Z| (pu on the winding base).
        let rw = r / (1e6 * s);
        if x.abs() < rw {
            return Err(rec.err(format!(
                "CZ = 3: |Z{pair}| = {x} pu is smaller than the resistance {rw} pu of the load loss"
            )));
        }
        (rw, (x * x - rw * rw).sqrt())
    } else {
        (r, x)
    };
    Ok((r * sbase / s, x * sbase / s))
}

/// Magnetizing admittance at the winding-1 bus on the system base (MW, Mvar at 1 pu).
fn magnetizing(
    rec: &Rec<'_>,
    cm: i64,
    (mag1, mag2): (f64, f64),
    s12: f64,
    nomv1: f64,
    bus_kv: f64,
    sbase: f64,
) -> Result<(f64, f64), ImportError> {
    if cm == 1 {
        return Ok((mag1 * sbase, mag2 * sbase));
    }
    // CM = 2: no-load loss (W) and exciting current (pu on SBASE1-2 and NOMV1).
    if s12 <= 0.0 {
        return Err(rec.err("CM = 2 needs a positive SBASE1-2"));
    }
    let scale = if nomv1 != 0.0 && bus_kv > 0.0 {
        (nomv1 / bus_kv).powi(2)
    } else {
        1.0
    };
    let g = mag1 / 1e6 / sbase;
    let y = mag2 * s12 / sbase;
    let b = if y.abs() > g.abs() {
        -(y * y - g * g).sqrt()
    } else {
        0.0
    };
    Ok((g * sbase / scale, b * sbase / scale))
}

fn transformer(first: Rec<'_>, lines: &mut Lines<'_>, data: &mut Data) -> Result<(), ImportError> {
    let i = first.bus(0, "I")?;
    let j = first.bus(1, "J")?;
    let k = first.int(2, "K", 0)?.unsigned_abs();
    let three = k != 0;
    let k = if three { first.bus(2, "K")? } else { 0 };
    let count = if three { 4 } else { 3 };
    let mut more = Vec::with_capacity(count);
    for n in 0..count {
        let Some((ln, line)) = lines.next() else {
            return Err(first.err(format!(
                "the file ends inside the record (line {} of {} missing)",
                n + 2,
                count + 1
            )));
        };
        if is_q(line) {
            return Err(first.err(format!(
                "`Q` inside the record (line {} of {})",
                n + 2,
                count + 1
            )));
        }
        let f = fields_of(line).map_err(|m| first.err(format!("line {ln}: {m}")))?;
        more.push(Rec {
            file: first.file,
            line: ln,
            name: format!("{} (line {} of the record)", first.name, n + 2),
            f,
        });
    }
    let cw = first.int(4, "CW", 1)?;
    let cz = first.int(5, "CZ", 1)?;
    let cm = first.int(6, "CM", 1)?;
    for (code, v, field) in [(cw, 3, "CW"), (cz, 3, "CZ"), (cm, 2, "CM")] {
        if !(1..=v).contains(&code) {
            return Err(first.err(format!("{field} = {code} is not a code of PSS/E (1..{v})")));
        }
    }
    let mag1 = first.num(7, "MAG1", 0.0)?;
    let mag2 = first.num(8, "MAG2", 0.0)?;
    let stat = first.int(11, "STAT", 1)?;
    let sbase = data.sbase;
    let z = &more[0];
    let windv_default = |kv: f64| if cw == 2 { kv } else { 1.0 };
    if !three {
        let (kvi, kvj) = (base_kv(data, i), base_kv(data, j));
        let s12 = z.num(2, "SBASE1-2", sbase)?;
        let (r, x) = impedance(
            z,
            cz,
            (z.num(0, "R1-2", 0.0)?, z.num(1, "X1-2", 0.0)?, s12),
            sbase,
            "1-2",
        )?;
        let w1 = &more[1];
        let w2 = &more[2];
        let nomv1 = w1.num(1, "NOMV1", 0.0)?;
        let t1 = winding_ratio(
            w1,
            cw,
            w1.num(0, "WINDV1", windv_default(kvi))?,
            nomv1,
            kvi,
            1,
        )?;
        let t2 = winding_ratio(
            w2,
            cw,
            w2.num(0, "WINDV2", windv_default(kvj))?,
            w2.num(1, "NOMV2", 0.0)?,
            kvj,
            2,
        )?;
        if t1 <= 0.0 || t2 <= 0.0 {
            return Err(first.err(format!("winding ratios {t1}, {t2} are not positive")));
        }
        let (r, x) = (r * t2 * t2, x * t2 * t2);
        if r == 0.0 && x == 0.0 {
            return Err(first.err("R1-2 = X1-2 = 0: a transformer needs an impedance"));
        }
        let (g, b) = magnetizing(&first, cm, (mag1, mag2), s12, nomv1, kvi, sbase)?;
        data.branches.push(RawBranch {
            branch: Branch {
                from: i,
                to: j,
                r,
                x,
                b: 0.0,
                rate_a_mva: w1.num(3, "RATA1", 0.0)?,
                rate_b_mva: w1.num(4, "RATB1", 0.0)?,
                rate_c_mva: w1.num(5, "RATC1", 0.0)?,
                ratio: t1 / t2,
                angle_deg: w1.num(2, "ANG1", 0.0)?,
                status: u8::from(stat != 0),
            },
            end_shunts: [(i, g, b), (j, 0.0, 0.0)],
            line: first.line,
            name: first.name.clone(),
        });
        return Ok(());
    }
    let buses = [i, j, k];
    let mut zs = [(0.0, 0.0); 3];
    for (p, pair) in ["1-2", "2-3", "3-1"].iter().enumerate() {
        let s = z.num(3 * p + 2, &format!("SBASE{pair}"), sbase)?;
        zs[p] = impedance(
            z,
            cz,
            (
                z.num(3 * p, &format!("R{pair}"), 0.0)?,
                z.num(3 * p + 1, &format!("X{pair}"), 0.0)?,
                s,
            ),
            sbase,
            pair,
        )?;
    }
    let star = |a: usize, b: usize, c: usize| {
        (
            (zs[a].0 + zs[c].0 - zs[b].0) / 2.0,
            (zs[a].1 + zs[c].1 - zs[b].1) / 2.0,
        )
    };
    // Winding 1: Z12 + Z31 − Z23; winding 2: Z12 + Z23 − Z31; winding 3: Z23 + Z31 − Z12.
    let zw = [star(0, 1, 2), star(1, 2, 0), star(2, 0, 1)];
    let star_v = (z.num(9, "VMSTAR", 1.0)?, z.num(10, "ANSTAR", 0.0)?);
    if star_v.0 <= 0.0 {
        return Err(z.err(format!("VMSTAR = {} pu is not positive", star_v.0)));
    }
    let s12 = z.num(2, "SBASE1-2", sbase)?;
    let mut windings: [Winding; 3] = [(0, 0.0, 0.0, 0.0, 0.0, [0.0; 3], false); 3];
    let mut zero_star = Vec::new();
    let mut nomv1 = 0.0;
    for w in 0..3 {
        let rec = &more[w + 1];
        let kv = base_kv(data, buses[w]);
        let nomv = rec.num(1, &format!("NOMV{}", w + 1), 0.0)?;
        if w == 0 {
            nomv1 = nomv;
        }
        let t = winding_ratio(
            rec,
            cw,
            rec.num(0, &format!("WINDV{}", w + 1), windv_default(kv))?,
            nomv,
            kv,
            w + 1,
        )?;
        if t <= 0.0 {
            return Err(rec.err(format!("winding ratio {t} is not positive")));
        }
        let (mut r, mut x) = zw[w];
        let scale = zs
            .iter()
            .map(|z| z.0.abs().max(z.1.abs()))
            .fold(0.0, f64::max);
        if r.abs() <= 1e-12 * scale && x.abs() <= 1e-12 * scale {
            // Z12 + Z23 = Z31 (or the like): the winding's star impedance is zero up to round-off.
            // ANDES adds 1e-8 pu to the r and x of every branch; the same stand-in here keeps
            // the Jacobian regular and the solution within 1e-8 of a bus merged with the star point.
            r = ZERO_STAR_IMPEDANCE;
            x = ZERO_STAR_IMPEDANCE;
            zero_star.push(w + 1);
        }
        // STAT: 0 all out, 1 all in, 2 winding 2 out, 3 winding 3 out, 4 winding 1 out.
        let out = match stat {
            0 => true,
            2 => w == 1,
            3 => w == 2,
            4 => w == 0,
            _ => false,
        };
        windings[w] = (
            buses[w],
            r,
            x,
            t,
            rec.num(2, &format!("ANG{}", w + 1), 0.0)?,
            [
                rec.num(3, "RATA", 0.0)?,
                rec.num(4, "RATB", 0.0)?,
                rec.num(5, "RATC", 0.0)?,
            ],
            !out,
        );
    }
    let (g, b) = magnetizing(
        &first,
        cm,
        (mag1, mag2),
        s12,
        nomv1,
        base_kv(data, i),
        sbase,
    )?;
    let zero_winding = zero_star.first().map(|w| w - 1);
    for w in zero_star {
        data.notes.push(format!(
            "{}:{}: {}: the star impedance of winding {w} is zero; it is given r = x = {ZERO_STAR_IMPEDANCE} pu (ANDES adds that much to every branch)",
            first.file, first.line, first.name
        ));
    }
    data.three_winding.push(ThreeWinding {
        name: first.name.clone(),
        line: first.line,
        windings,
        star_v,
        magnetizing: (g, b),
        any_in_service: stat != 0,
        zero_winding,
    });
    Ok(())
}

/// Builds the case from what was read: bus types, loads and shunts into the bus table, isolated
/// buses left out, star buses of three-winding transformers added, notes.
fn assemble(
    mut data: Data,
    name: &str,
    description: &str,
    file: &str,
    frequency: f64,
) -> Result<ImportedCase, ImportError> {
    let sbase = data.sbase;
    let mut notes = std::mem::take(&mut data.notes);
    let mut case = network_case(
        name,
        description,
        &format!("PSS/E RAW revision {} file {file}", data.version),
        sbase,
        frequency,
    );
    let mut index: HashMap<u32, usize> = HashMap::new();
    let mut isolated: HashMap<u32, ()> = HashMap::new();
    let mut bus_names = Vec::new();
    let mut ides = Vec::new();
    for rb in &data.buses {
        if index.contains_key(&rb.bus.bus) || isolated.contains_key(&rb.bus.bus) {
            return Err(ImportError::syntax(
                file,
                rb.line,
                format!("bus {}", rb.bus.bus),
                "the bus number appears twice in the bus data",
            ));
        }
        if rb.ide == 4 {
            isolated.insert(rb.bus.bus, ());
            continue;
        }
        index.insert(rb.bus.bus, case.buses.len());
        case.buses.push(rb.bus.clone());
        bus_names.push((rb.bus.bus, rb.name.clone()));
        ides.push(rb.ide);
    }
    let mut dropped = 0usize;
    // Where an element names a bus: Ok(Some(k)) known, Ok(None) isolated (dropped), Err unknown.
    let at = |bus: u32, what: &str, loc: (usize, &str)| -> Result<Option<usize>, ImportError> {
        if let Some(&k) = index.get(&bus) {
            Ok(Some(k))
        } else if isolated.contains_key(&bus) {
            Ok(None)
        } else {
            Err(ImportError::syntax(
                file,
                loc.0,
                loc.1.to_string(),
                format!("{what} bus {bus} is not in the bus data"),
            ))
        }
    };
    // Loads: constant power at the file's bus voltage (ANDES's power flow).
    let mut voltage_dependent = 0usize;
    let mut loads = Vec::new();
    for l in std::mem::take(&mut data.loads) {
        let name = format!("load at bus {} id '{}'", l.bus, l.id);
        let Some(k) = at(l.bus, "its", (l.at.line, &name))? else {
            dropped += 1;
            continue;
        };
        if l.in_service {
            let v0 = case.buses[k].vm;
            let b = &mut case.buses[k];
            b.pd_mw += l.pq.0 + l.current.0 * v0 + l.admittance.0 * v0 * v0;
            b.qd_mvar += l.pq.1 + l.current.1 * v0 + l.admittance.1 * v0 * v0;
            if l.current != (0.0, 0.0) || l.admittance != (0.0, 0.0) {
                voltage_dependent += 1;
            }
        }
        loads.push(l);
    }
    if voltage_dependent > 0 {
        notes.push(format!(
            "{voltage_dependent} load(s) with constant-current (IP, IQ) or constant-admittance (YP, YQ) parts: \
             the power flow takes them as constant power evaluated at the bus voltage of the file \
             (PL + IP·V0 + YP·V0², QL + IQ·V0 − YQ·V0²), as ANDES does; the parts are kept in the imported loads"
        ));
    }
    for &(bus, g, b, line) in &data.shunts {
        if let Some(&k) = index.get(&bus) {
            case.buses[k].gs_mw += g;
            case.buses[k].bs_mvar += b;
        } else if isolated.contains_key(&bus) {
            dropped += 1;
        } else {
            return Err(ImportError::syntax(
                file,
                line,
                format!("fixed shunt at bus {bus}"),
                format!("bus {bus} is not in the bus data"),
            ));
        }
    }
    if !data.switched.is_empty() {
        for &(bus, binit, line) in &data.switched {
            if let Some(&k) = index.get(&bus) {
                case.buses[k].bs_mvar += binit;
            } else if isolated.contains_key(&bus) {
                dropped += 1;
            } else {
                return Err(ImportError::syntax(
                    file,
                    line,
                    format!("switched shunt at bus {bus}"),
                    format!("bus {bus} is not in the bus data"),
                ));
            }
        }
        notes.push(format!(
            "{} switched shunt(s) fixed at their initial susceptance BINIT (no switching in the power flow)",
            data.switched.len()
        ));
    }
    // Generators.
    let mut generators = Vec::new();
    let mut remote = 0usize;
    for g in std::mem::take(&mut data.gens) {
        let name = format!("generator at bus {} id '{}'", g.row.bus, g.imported.id);
        if at(g.row.bus, "its", (g.imported.at.line, &name))?.is_none() {
            dropped += 1;
            continue;
        }
        if g.ireg != 0 && g.ireg != g.row.bus {
            remote += 1;
        }
        case.generators.push(g.row);
        generators.push(g.imported);
    }
    if remote > 0 {
        notes.push(format!(
            "{remote} generator(s) regulate a remote bus (IREG): each holds its own bus at VS instead, as in ANDES"
        ));
    }
    // Branches, with their end shunts.
    let mut end_shunts = 0usize;
    for rb in std::mem::take(&mut data.branches) {
        let br = rb.branch;
        if !index.contains_key(&br.from) || !index.contains_key(&br.to) {
            for bus in [br.from, br.to] {
                if !index.contains_key(&bus) && !isolated.contains_key(&bus) {
                    return Err(ImportError::syntax(
                        file,
                        rb.line,
                        rb.name.clone(),
                        format!("bus {bus} is not in the bus data"),
                    ));
                }
            }
            dropped += 1;
            continue;
        }
        if br.in_service() {
            for (bus, g, b) in rb.end_shunts {
                if g != 0.0 || b != 0.0 {
                    if let Some(&k) = index.get(&bus) {
                        case.buses[k].gs_mw += g;
                        case.buses[k].bs_mvar += b;
                    }
                    end_shunts += 1;
                }
            }
        }
        case.branches.push(br);
    }
    if end_shunts > 0 {
        notes.push(format!(
            "{end_shunts} branch-end shunt(s) (line GI, BI, GJ, BJ; transformer magnetizing admittance) added to the bus shunts"
        ));
    }
    // Three-winding transformers: a star bus each, numbered above every bus of the file.
    let max_bus = data.buses.iter().map(|b| b.bus.bus).max().unwrap_or(0);
    let mut next = max_bus;
    for t in std::mem::take(&mut data.three_winding) {
        if t.windings.iter().any(|w| !index.contains_key(&w.0)) {
            for w in &t.windings {
                if !index.contains_key(&w.0) && !isolated.contains_key(&w.0) {
                    return Err(ImportError::syntax(
                        file,
                        t.line,
                        t.name.clone(),
                        format!("bus {} is not in the bus data", w.0),
                    ));
                }
            }
            dropped += 1;
            continue;
        }
        if !t.any_in_service {
            notes.push(format!(
                "{file}:{}: {} is out of service (STAT 0): left out with its star bus",
                t.line, t.name
            ));
            continue;
        }
        next = next.checked_add(1).ok_or_else(|| {
            ImportError::syntax(
                file,
                t.line,
                t.name.clone(),
                "no bus number is left for the star bus",
            )
        })?;
        let w1 = index[&t.windings[0].0];
        let b1 = case.buses[w1].clone();
        // Started at VMSTAR, ANSTAR; behind a zero star impedance at that winding's bus voltage
        // (else the first mismatch is the voltage difference times 1e8).
        let (vm, va) = match t.zero_winding.and_then(|w| t.windings.get(w)) {
            Some(&(bus, _, _, ratio, angle, _, true)) => {
                let b = &case.buses[index[&bus]];
                (b.vm / ratio, b.va_deg - angle)
            }
            _ => t.star_v,
        };
        index.insert(next, case.buses.len());
        case.buses.push(Bus {
            bus: next,
            bus_type: BusType::PQ,
            pd_mw: 0.0,
            qd_mvar: 0.0,
            gs_mw: 0.0,
            bs_mvar: 0.0,
            area: b1.area,
            vm,
            va_deg: va,
            base_kv: 0.0,
            zone: b1.zone,
            vmax: b1.vmax,
            vmin: b1.vmin,
        });
        let (g, b) = t.magnetizing;
        case.buses[w1].gs_mw += g;
        case.buses[w1].bs_mvar += b;
        bus_names.push((next, format!("star of {}", t.name)));
        ides.push(1);
        for &(bus, r, x, ratio, angle, rates, on) in &t.windings {
            case.branches.push(Branch {
                from: bus,
                to: next,
                r,
                x,
                b: 0.0,
                rate_a_mva: rates[0],
                rate_b_mva: rates[1],
                rate_c_mva: rates[2],
                ratio,
                angle_deg: angle,
                status: u8::from(on),
            });
        }
        notes.push(format!(
            "{file}:{}: {} becomes star bus {next} and three branches (winding bus to star point, \
             each with its winding's ratio and phase shift)",
            t.line, t.name
        ));
    }
    if dropped > 0 {
        notes.push(format!(
            "{} isolated bus(es) (IDE 4) left out with {dropped} element(s) connected to them",
            isolated.len()
        ));
    } else if !isolated.is_empty() {
        notes.push(format!(
            "{} isolated bus(es) (IDE 4) left out",
            isolated.len()
        ));
    }
    // Bus types: REF for IDE 3; PV where an in-service generator is; else PQ.
    let mut pv_without = 0usize;
    let mut gen_at_pq = 0usize;
    let mut setpoints: HashMap<u32, f64> = HashMap::new();
    let mut differing = 0usize;
    for g in case.generators.iter().filter(|g| g.in_service()) {
        match setpoints.get(&g.bus) {
            None => {
                setpoints.insert(g.bus, g.vg);
            }
            Some(&v) if v != g.vg => differing += 1,
            _ => {}
        }
    }
    for g in &mut case.generators {
        if let Some(&v) = setpoints.get(&g.bus) {
            g.vg = v;
        }
    }
    if differing > 0 {
        notes.push(format!(
            "{differing} generator(s) share a bus with an earlier one of another VS: the first in-service generator's VS holds the bus"
        ));
    }
    for (k, b) in case.buses.iter_mut().enumerate() {
        let ide = ides.get(k).copied().unwrap_or(1);
        let has_gen = setpoints.contains_key(&b.bus);
        b.bus_type = if ide == 3 {
            BusType::REF
        } else if has_gen {
            if ide == 1 {
                gen_at_pq += 1;
            }
            BusType::PV
        } else {
            if ide == 2 {
                pv_without += 1;
            }
            BusType::PQ
        };
    }
    if pv_without > 0 {
        notes.push(format!(
            "{pv_without} bus(es) of type 2 without an in-service generator are PQ buses"
        ));
    }
    if gen_at_pq > 0 {
        notes.push(format!(
            "{gen_at_pq} bus(es) of type 1 with an in-service generator are PV buses (the generator holds VS, as in ANDES)"
        ));
    }
    for (what, count) in &data.skipped {
        notes.push(format!(
            "{count} {what} record(s) skipped: not represented in the network tables"
        ));
    }
    Ok(ImportedCase {
        case,
        generators,
        loads,
        bus_names,
        area_names: data.areas,
        zone_names: data.zones,
        owner_names: data.owners,
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A three-bus v33 case written for these tests: every section read, a two- and a
    /// three-winding transformer, a switched shunt, empty fields, comments.
    const V33: &str = "0, 100.0, 33, 0, 1, 50.0 / test case\n\
TITLE ONE\n\
TITLE TWO\n\
1,'ONE  ', 230.0, 3, 1, 1, 1, 1.02, 0.0\n\
2,'TWO', 230.0, 2, 1, 2, 1, 1.0, -1.0\n\
3,'THREE', 115.0, 1, 2, 1, 1, 0.98, -3.0\n\
4,'FOUR', 13.8, 1, 1, 1, 1, 1.0, -2.0\n\
9,'ISOL', 13.8, 4, 1, 1, 1, 1.0, 0.0\n\
0 / END OF BUS DATA\n\
3,'1 ',1, 1, 1, 50.0, 10.0, 20.0, 5.0, 10.0, -4.0, 1\n\
3,'2 ',0, 1, 1, 99.0, 9.0\n\
9,'1 ',1, 1, 1, 1.0, 1.0\n\
0 / END OF LOAD DATA\n\
3,'1 ',1, 2.0, 30.0\n\
0 / END OF FIXED SHUNT DATA\n\
1,'1 ', 100.0, 0.0, 999, -999, 1.02, 0, 200.0, 0.0, 0.25, 0, 0, 1.0, 1, 100.0, 300, 0\n\
2,'1 ', 80.0, 0.0, 999, -999, 1.01, 5, 150.0, 0.003, 0.3, 0, 0, 1.0, 1, 100.0, 200, 0\n\
2,'2 ', 0.0, 0.0, 999, -999, 1.01,  ,  ,  , , 0, 0, 1.0, 0\n\
0 / END OF GENERATOR DATA\n\
1, 2,'1 ', 0.01, 0.1, 0.02, 100, 0, 0, 0.0, 0.01, 0.0, 0.01, 1\n\
1, 2,'2 ', 0.01, -0.05, 0.0, 100, 0, 0, 0, 0, 0, 0, 0\n\
0 / END OF BRANCH DATA\n\
2, 3, 0,'1 ',1,2,1, 0.0, -0.02, 2,'T1',1\n\
 0.002, 0.08, 50.0\n\
1.05, 0.0, 30.0, 100, 110, 120\n\
1.0, 0.0\n\
1, 3, 4,'1 ',1,1,1, 0, 0, 2,'T3',1\n\
 0.01, 0.10, 100.0, 0.02, 0.20, 100.0, 0.03, 0.30, 100.0, 1.01, -1.5\n\
1.0, 0, 0\n\
1.02, 0, 0\n\
0.98, 0, 0\n\
0 / END OF TRANSFORMER DATA\n\
1, 1, 0, 10, 'AREA ONE'\n\
0 / END OF AREA DATA\n\
0 / two-terminal\n\
0 / vsc\n\
0 / impedance correction\n\
0 / mtdc\n\
0 / msline\n\
1, 'ZONE A'\n\
0 / END OF ZONE DATA\n\
0 / inter-area\n\
1, 'OWNER X'\n\
0 / END OF OWNER DATA\n\
0 / facts\n\
3, 1, 0, 1, 1.05, 0.95, 0, 100.0, '', 12.5, 1, 12.5\n\
0 / END OF SWITCHED SHUNT DATA\n\
0 / gne\n\
Q\n";

    #[test]
    fn every_section_of_v33_is_read_and_converted() {
        let c = parse(V33, "t.raw").unwrap();
        let case = &c.case;
        assert_eq!((case.base_mva, case.frequency_hz), (100.0, 50.0));
        // Buses 1..4 and the star bus 10 (above the isolated 9, which is left out).
        let numbers: Vec<u32> = case.buses.iter().map(|b| b.bus).collect();
        assert_eq!(numbers, vec![1, 2, 3, 4, 10]);
        let types: Vec<BusType> = case.buses.iter().map(|b| b.bus_type).collect();
        assert_eq!(
            types,
            vec![
                BusType::REF,
                BusType::PV,
                BusType::PQ,
                BusType::PQ,
                BusType::PQ
            ]
        );
        // Load at V0 = 0.98: 50 + 20·0.98 + 10·0.98², Q: 10 + 5·0.98 − (−4)·0.98²; the
        // out-of-service load is kept but not counted.
        let b3 = &case.buses[2];
        assert!((b3.pd_mw - (50.0 + 20.0 * 0.98 + 10.0 * 0.98 * 0.98)).abs() < 1e-12);
        assert!((b3.qd_mvar - (10.0 + 5.0 * 0.98 + 4.0 * 0.98 * 0.98)).abs() < 1e-12);
        assert_eq!(c.loads.len(), 2);
        assert!(!c.loads[1].in_service);
        assert_eq!(c.loads[0].admittance, (10.0, 4.0));
        // Fixed shunt 2 + j30, switched shunt at BINIT 12.5.
        assert_eq!((b3.gs_mw, b3.bs_mvar), (2.0, 42.5));
        // Line-end shunts of the in-service line (0.01 pu each side) on bus 1 and 2; the
        // magnetizing B of T1 (−0.02 pu) on bus 2.
        assert!((case.buses[0].bs_mvar - 1.0).abs() < 1e-12);
        assert!((case.buses[1].bs_mvar - (1.0 - 2.0)).abs() < 1e-12);
        // Generators: the empty fields take PSS/E's defaults (MBASE = SBASE, ZX = 1).
        assert_eq!(case.generators.len(), 3);
        assert_eq!(c.generators[2].mbase_mva, 100.0);
        assert_eq!(c.generators[2].x_source, 1.0);
        assert_eq!(case.generators[2].status, 0);
        assert_eq!(
            (c.generators[1].r_source, c.generators[1].x_source),
            (0.003, 0.3)
        );
        // Branches: two lines, the two-winding transformer (CZ 2: ×100/50), three star branches.
        assert_eq!(case.branches.len(), 6);
        assert_eq!(case.branches[1].x, -0.05);
        assert_eq!(case.branches[1].status, 0);
        let t1 = &case.branches[2];
        assert_eq!((t1.from, t1.to), (2, 3));
        assert!((t1.r - 0.004).abs() < 1e-15 && (t1.x - 0.16).abs() < 1e-15);
        assert_eq!((t1.ratio, t1.angle_deg, t1.rate_a_mva), (1.05, 30.0, 100.0));
        let star: Vec<(u32, u32, f64, f64)> = case.branches[3..]
            .iter()
            .map(|b| (b.from, b.to, b.x, b.ratio))
            .collect();
        assert_eq!(star[0].0, 1);
        assert_eq!(star[1].0, 3);
        assert_eq!(star[2].0, 4);
        assert!(star.iter().all(|s| s.1 == 10));
        // X1 = (0.1 + 0.3 − 0.2)/2, X2 = (0.1 + 0.2 − 0.3)/2, X3 = (0.2 + 0.3 − 0.1)/2.
        assert!((star[0].2 - 0.1).abs() < 1e-15);
        // Winding 2's star impedance is zero (Z12 + Z23 = Z31): ANDES's 1e-8 pu stands in.
        assert_eq!(star[1].2, ZERO_STAR_IMPEDANCE);
        assert!((star[2].2 - 0.2).abs() < 1e-15);
        assert_eq!((star[1].3, star[2].3), (1.02, 0.98));
        // The star bus starts at the voltage of bus 3, behind the zero star impedance.
        assert_eq!(
            (case.buses[4].vm, case.buses[4].va_deg),
            (0.98 / 1.02, -3.0)
        );
        assert_eq!(c.area_names, vec![(1, "AREA ONE".to_string())]);
        assert_eq!(c.zone_names, vec![(1, "ZONE A".to_string())]);
        assert_eq!(c.owner_names, vec![(1, "OWNER X".to_string())]);
        assert!(c.bus_names.contains(&(1, "ONE".to_string())));
        let notes = c.notes.join("\n");
        for n in [
            "star bus 10",
            "BINIT",
            "IREG",
            "isolated",
            "constant power",
            "star impedance of winding 2 is zero",
        ] {
            assert!(notes.contains(n), "{n} missing in {notes}");
        }
    }

    #[test]
    fn v34_skips_system_wide_and_switching_data_and_moves_the_generator_fields() {
        let text = "0, 100.0, 34, 0, 0, 60.0\nA\nB\n\
GENERAL, THRSHZ=0.0001, PQBRAK=0.7\n\
RATING, 1, \"RATE1 \", \"RATING SET 1\"\n\
0 / END OF SYSTEM-WIDE DATA\n\
@!   I,'NAME', BASKV, IDE\n\
1,'A', 230.0, 3\n\
2,'B', 230.0, 2\n\
0 / END OF BUS DATA\n\
0 / END OF LOAD DATA\n\
0 / END OF FIXED SHUNT DATA\n\
1,'1', 10.0, 0.0, 99, -99, 1.03, 0, 0, 500.0, 0.0, 0.2, 0, 0, 1, 1\n\
2,'1', 10.0, 0.0, 99, -99, 1.01, 0, 0, 300.0, 0.0, 0.2, 0, 0, 1, 1\n\
0 / END OF GENERATOR DATA\n\
1, 2,'1 ', 0.01, 0.1, 0.0, 'L1', 100, 0,0,0,0,0,0,0,0,0,0,0, 0,0,0,0, 1\n\
0 / END OF BRANCH DATA\n\
1, 2, '@1', 0.0, 0.0001, 0, 0,0,0,0,0,0,0,0,0,0,0, 1\n\
0 / END OF SYSTEM SWITCHING DEVICE DATA\n\
0\n0\n0\n0\n0\n0\n0\n0\n0\n0\n0\n0\n0\nQ\n";
        let c = parse(text, "v34.raw").unwrap();
        assert_eq!(c.case.buses.len(), 2);
        assert_eq!(c.generators[0].mbase_mva, 500.0);
        assert_eq!(c.generators[1].x_source, 0.2);
        assert_eq!(c.case.branches[0].status, 1);
        assert!(
            c.notes
                .iter()
                .any(|n| n.contains("system switching device"))
        );
    }

    #[test]
    fn errors_name_file_line_record_and_field() {
        let bad_gen = V33.replace("2,'1 ', 80.0, 0.0, 999", "2,'1 ', 8x0, 0.0, 999");
        let e = parse(&bad_gen, "g.raw").unwrap_err().to_string();
        assert!(
            e.starts_with("g.raw:17: generator at bus 2 id '1': field 3 (PG): `8x0`"),
            "{e}"
        );
        let bad_bus = V33.replace("3,'THREE', 115.0, 1,", "3,'THREE', 115.0, 7,");
        let e = parse(&bad_bus, "b.raw").unwrap_err().to_string();
        assert!(e.starts_with("b.raw:6: bus 3: field 4 (IDE)"), "{e}");
        let unknown = V33.replace("3,'1 ',1, 2.0, 30.0", "5,'1 ',1, 2.0, 30.0");
        let e = parse(&unknown, "s.raw").unwrap_err().to_string();
        assert!(e.starts_with("s.raw:14: fixed shunt at bus 5:"), "{e}");
        let e = parse("0, 100.0, 30\nA\nB\n", "r.raw")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("r.raw:1: case identification: field 3 (REV)"),
            "{e}"
        );
        let zero = V33.replace("1, 2,'1 ', 0.01, 0.1,", "1, 2,'1 ', 0.0, 0.0,");
        let e = parse(&zero, "z.raw").unwrap_err().to_string();
        assert!(
            e.starts_with("z.raw:20: branch 1-2 circuit '1': R = X = 0"),
            "{e}"
        );
        let quote = V33.replace("'TWO'", "'TWO");
        let e = parse(&quote, "q.raw").unwrap_err().to_string();
        assert!(e.contains("q.raw:5") && e.contains("unclosed quote"), "{e}");
    }

    #[test]
    fn truncated_files_are_errors_naming_where_they_end() {
        let lines: Vec<&str> = V33.lines().collect();
        // Every prefix ending before the switched-shunt section's `0` record is an error.
        let last_needed = lines
            .iter()
            .position(|l| l.contains("END OF SWITCHED SHUNT"))
            .unwrap();
        for n in 0..=last_needed {
            let prefix = lines[..n].join("\n");
            let e = parse(&prefix, "cut.raw");
            assert!(e.is_err(), "prefix of {n} lines accepted");
        }
        let e = parse(&lines[..25].join("\n"), "cut.raw")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("transformer 2-3 circuit '1'") && e.contains("ends inside the record"),
            "{e}"
        );
        let e = parse(&lines[..10].join("\n"), "cut.raw")
            .unwrap_err()
            .to_string();
        assert!(e.contains("ends inside the load data"), "{e}");
    }

    #[test]
    fn q_ends_the_data_early_and_hostile_inputs_never_panic() {
        let early = "0,100,33\nA\nB\n1,'A',230,3\n0\nQ\n";
        // Bus 1 is a swing bus without a generator: read, and the network check refuses it.
        let c = parse(early, "e.raw").unwrap();
        assert!(c.case.validate_network().is_err());
        for t in [
            "",
            "0",
            "0,",
            ",,,,",
            "0,-5,33\n\n\n",
            "0,100,34\na\nb\n",
            "0,100,33\na\nb\n1,'\n",
            "0,100,33\na\nb\n4294967296,'A'\n0\n",
            "0,100,33\na\nb\n1\n0\n0\n0\n0\n0\n1,2,3,'1'\n",
            "0,100,33\na\nb\n0\n0\n0\n0\n0\n1,2,0\n1\n",
            "0,1e999,33\n",
            "\u{0}\u{1}'/",
            "Q",
        ] {
            let _ = parse(t, "h.raw");
        }
    }
}
