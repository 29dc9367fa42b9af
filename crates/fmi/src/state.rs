//! FMU states: what `fmi2GetFMUstate` saves, and its serialised form.
//!
//! The byte format is versioned, pointer-free and little-endian on every platform, so a state
//! serialised in one process can be restored in another, on another machine, or by the FMU's
//! binary for another platform (linux64 ↔ win64: `validation/test_win64.py`):
//!
//! ```text
//! magic  "GRIDFMU\0"            8 bytes
//! format u32 LE                 (FORMAT_VERSION)
//! guid   u32 length + UTF-8     the interface it belongs to
//! phase  u8                     the state-machine phase
//! time, start_time, last_successful_time   f64 LE
//! stop   u8 flag + f64 LE
//! terminated u8
//! reals  u32 count + f64 LE each
//! ints   u32 count + i32 LE each
//! bools  u32 count + u8 each
//! strings u32 count + (u32 length + UTF-8) each
//! model  u32 count + f64 LE each   (the model's own internal state)
//! check  u64 LE                  FNV-1a of every byte before it
//! ```

use super::variables::Values;

/// The current version of the byte format.
pub const FORMAT_VERSION: u32 = 1;
const MAGIC: &[u8; 8] = b"GRIDFMU\0";

/// Everything needed to put an instance back where it was.
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState {
    /// The interface the state belongs to.
    pub guid: String,
    /// The state-machine phase (see `instance::Phase::code`).
    pub phase: u8,
    /// Current time (s).
    pub time: f64,
    /// Start time of the experiment (s).
    pub start_time: f64,
    /// Last successful communication point (s).
    pub last_successful_time: f64,
    /// Stop time, if one was set.
    pub stop_time: Option<f64>,
    /// Whether the model terminated (Discard).
    pub terminated: bool,
    /// All variable values.
    pub values: Values,
    /// The model's internal state.
    pub model: Vec<f64>,
}

/// Why bytes could not be read as a state.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum StateError {
    /// Not a gridfmu state.
    #[error("not a gridfmu FMU state (bad magic bytes)")]
    BadMagic,
    /// A version this binary does not read.
    #[error("serialized state has format version {found}, this FMU reads version {expected}")]
    Version {
        /// Found.
        found: u32,
        /// Expected.
        expected: u32,
    },
    /// Cut short or malformed.
    #[error("serialized state is truncated or malformed ({0})")]
    Truncated(&'static str),
    /// Checksum mismatch.
    #[error("serialized state is corrupted (checksum mismatch)")]
    Checksum,
}

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

impl SavedState {
    /// Serialise.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(64 + 8 * (self.values.reals.len() + self.model.len()));
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        put_str(&mut b, &self.guid);
        b.push(self.phase);
        for x in [self.time, self.start_time, self.last_successful_time] {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b.push(self.stop_time.is_some() as u8);
        b.extend_from_slice(&self.stop_time.unwrap_or(0.0).to_le_bytes());
        b.push(self.terminated as u8);
        put_len(&mut b, self.values.reals.len());
        for x in &self.values.reals {
            b.extend_from_slice(&x.to_le_bytes());
        }
        put_len(&mut b, self.values.integers.len());
        for x in &self.values.integers {
            b.extend_from_slice(&x.to_le_bytes());
        }
        put_len(&mut b, self.values.booleans.len());
        b.extend(self.values.booleans.iter().map(|&x| x as u8));
        put_len(&mut b, self.values.strings.len());
        for s in &self.values.strings {
            put_str(&mut b, s);
        }
        put_len(&mut b, self.model.len());
        for x in &self.model {
            b.extend_from_slice(&x.to_le_bytes());
        }
        let check = fnv1a(&b);
        b.extend_from_slice(&check.to_le_bytes());
        b
    }

    /// Parse, checking magic, version, lengths and checksum.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, StateError> {
        if bytes.len() < 12 || &bytes[..8] != MAGIC {
            return Err(StateError::BadMagic);
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if version != FORMAT_VERSION {
            return Err(StateError::Version {
                found: version,
                expected: FORMAT_VERSION,
            });
        }
        if bytes.len() < 20 {
            return Err(StateError::Truncated("no checksum"));
        }
        let (body, check) = bytes.split_at(bytes.len() - 8);
        if fnv1a(body) != u64::from_le_bytes(check.try_into().expect("8 bytes")) {
            return Err(StateError::Checksum);
        }
        let mut r = Reader { b: body, at: 12 };
        let guid = r.string()?;
        let phase = r.u8()?;
        let time = r.f64()?;
        let start_time = r.f64()?;
        let last_successful_time = r.f64()?;
        let has_stop = r.u8()? != 0;
        let stop = r.f64()?;
        let terminated = r.u8()? != 0;
        let n = r.len(8)?;
        let reals = (0..n).map(|_| r.f64()).collect::<Result<_, _>>()?;
        let n = r.len(4)?;
        let integers = (0..n).map(|_| r.i32()).collect::<Result<_, _>>()?;
        let n = r.len(1)?;
        let booleans = (0..n)
            .map(|_| r.u8().map(|x| x != 0))
            .collect::<Result<_, _>>()?;
        let n = r.len(4)?;
        let strings = (0..n).map(|_| r.string()).collect::<Result<_, _>>()?;
        let n = r.len(8)?;
        let model = (0..n).map(|_| r.f64()).collect::<Result<_, _>>()?;
        if r.at != body.len() {
            return Err(StateError::Truncated("trailing bytes"));
        }
        Ok(Self {
            guid,
            phase,
            time,
            start_time,
            last_successful_time,
            stop_time: has_stop.then_some(stop),
            terminated,
            values: Values {
                reals,
                integers,
                booleans,
                strings,
            },
            model,
        })
    }
}

fn put_len(b: &mut Vec<u8>, n: usize) {
    b.extend_from_slice(&(n as u32).to_le_bytes());
}

fn put_str(b: &mut Vec<u8>, s: &str) {
    put_len(b, s.len());
    b.extend_from_slice(s.as_bytes());
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], StateError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.b.len())
            .ok_or(StateError::Truncated("field runs past the end"))?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, StateError> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4")))
    }
    fn i32(&mut self) -> Result<i32, StateError> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().expect("4")))
    }
    fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8")))
    }
    /// A count whose elements take at least `unit` bytes each (refuses absurd counts early).
    fn len(&mut self, unit: usize) -> Result<usize, StateError> {
        let n = self.u32()? as usize;
        if n.saturating_mul(unit) > self.b.len() - self.at {
            return Err(StateError::Truncated("count larger than the data"));
        }
        Ok(n)
    }
    fn string(&mut self) -> Result<String, StateError> {
        let n = self.len(1)?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| StateError::Truncated("bad UTF-8"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> SavedState {
        SavedState {
            guid: "{abc}".into(),
            phase: 3,
            time: 1.25,
            start_time: 0.0,
            last_successful_time: 1.25,
            stop_time: Some(10.0),
            terminated: false,
            values: Values {
                reals: vec![1.0, -0.0, f64::MIN_POSITIVE, 1e300],
                integers: vec![7, -3],
                booleans: vec![true, false],
                strings: vec!["x".into()],
            },
            model: vec![0.1, 0.2],
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let s = sample();
        let b = s.to_bytes();
        let back = SavedState::from_bytes(&b).unwrap();
        assert_eq!(back, s);
        assert_eq!(back.values.reals[1].to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn refuses_truncated_corrupt_foreign_and_future_bytes() {
        let b = sample().to_bytes();
        for n in [0, 5, 11, 12, 19, b.len() - 1] {
            assert!(SavedState::from_bytes(&b[..n]).is_err(), "len {n}");
        }
        let mut c = b.clone();
        c[30] ^= 0x40;
        assert_eq!(SavedState::from_bytes(&c), Err(StateError::Checksum));
        let mut v = b.clone();
        v[8] = 9;
        assert!(matches!(
            SavedState::from_bytes(&v),
            Err(StateError::Version { found: 9, .. })
        ));
        assert_eq!(
            SavedState::from_bytes(b"something else entirely"),
            Err(StateError::BadMagic)
        );
    }
}
