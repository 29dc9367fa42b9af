//! A fixed-step co-simulation master for FMI 2.0 and FMI 3.0 CS FMUs (ours or anyone's, of
//! either version or a mix): instances connected by variable names, stepped in Gauss–Seidel or
//! Jacobi order, outputs exchanged once after initialisation, chosen variables recorded.
//!
//! Signals are named `<instance>.<variable>` (the instance name has no dot; the variable name may:
//! `ctrl.G4.Vc`). Connections are Real → Real (FMI 3.0: Float64 → Float64) between scalar
//! variables; an FMI 3.0 array variable can only be set whole as a parameter
//! ([`Master::set_parameter_array`]).

use std::path::Path;
use std::sync::Arc;

use crate::import::{FmiVersion, Fmu, ImportError, Instance, InstantiateOptions};
use gridfmu_fmi::types::Fmi2Status;
use gridfmu_fmi::variables::VarType;

/// Order of stepping within a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Ordering {
    /// Each FMU steps with the newest outputs of those before it in the list.
    #[default]
    GaussSeidel,
    /// Every FMU steps with the outputs of the previous communication point.
    Jacobi,
}

impl std::str::FromStr for Ordering {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.to_ascii_lowercase().replace(['-', '_'], "").as_str() {
            "gaussseidel" | "gs" => Ok(Self::GaussSeidel),
            "jacobi" => Ok(Self::Jacobi),
            _ => Err(format!("unknown ordering `{s}` (gauss-seidel or jacobi)")),
        }
    }
}

/// Master failures.
#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    /// From the importer.
    #[error(transparent)]
    Import(#[from] ImportError),
    /// Bad wiring or names.
    #[error("wiring: {0}")]
    Wiring(String),
    /// Bad experiment settings.
    #[error("experiment: {0}")]
    Config(String),
    /// I/O.
    #[error("{0}: {1}")]
    Io(String, std::io::Error),
}

/// A piecewise-constant input signal (zero-order hold between samples).
#[derive(Debug, Clone)]
pub struct InputSeries {
    /// `<instance>.<variable>`.
    pub target: String,
    /// Sample times (s), non-decreasing.
    pub times: Vec<f64>,
    /// Values.
    pub values: Vec<f64>,
}

impl InputSeries {
    /// The value held at `t` (the last sample at or before t; the first before it).
    pub fn at(&self, t: f64) -> f64 {
        let k = self.times.partition_point(|&x| x <= t + 1e-12);
        self.values[k.saturating_sub(1).min(self.values.len() - 1)]
    }
}

/// Experiment settings.
#[derive(Debug, Clone, Copy)]
pub struct Experiment {
    /// Start (s).
    pub start: f64,
    /// Stop (s).
    pub stop: f64,
    /// Communication step (s).
    pub step: f64,
    /// Ordering.
    pub ordering: Ordering,
    /// Record every this many steps (1 = every step).
    pub record_every: usize,
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum RunEnd {
    /// Reached the stop time.
    Completed,
    /// An FMU ended the run: fmi2Discard (with the terminated flag) in FMI 2.0; fmi3Discard or
    /// terminateSimulation = true from fmi3DoStep in FMI 3.0.
    Terminated {
        /// Instance.
        instance: String,
        /// Time (s).
        time: f64,
        /// The FMU's last message.
        reason: String,
    },
}

/// Recorded signals: column names (time first) and rows.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    /// Column names, `time` first.
    pub columns: Vec<String>,
    /// Rows of values.
    pub rows: Vec<Vec<f64>>,
}

impl Recording {
    /// A column by name.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let k = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[k]).collect())
    }

    /// Write as CSV: the column names, then one row per sample, each number in Rust's shortest
    /// round-trip decimal (`{}` of an `f64`); a name is quoted only if it holds a comma, a quote or
    /// a line break.
    pub fn write_csv(&self, path: &Path) -> Result<(), MasterError> {
        let io = |e| MasterError::Io(path.display().to_string(), e);
        let mut w = csv::Writer::from_path(path).map_err(|e| io(e.into()))?;
        w.write_record(&self.columns).map_err(|e| io(e.into()))?;
        for r in &self.rows {
            w.write_record(r.iter().map(|x| format!("{x}")))
                .map_err(|e| io(e.into()))?;
        }
        w.flush().map_err(io)
    }
}

struct Recorded {
    inst: usize,
    ty: VarType,
    vr: u32,
}

/// The master.
#[derive(Default)]
pub struct Master {
    instances: Vec<Instance>,
    /// Instance, variable, values (one for a scalar; an array's all).
    parameters: Vec<(usize, String, Vec<f64>)>,
    wires: Vec<((usize, u32), (usize, u32))>,
    inputs: Vec<(usize, u32, InputSeries)>,
    recorded: Vec<Recorded>,
    columns: Vec<String>,
}

impl Master {
    /// An empty master.
    pub fn new() -> Self {
        Self::default()
    }

    /// Load an FMU file and instantiate it under `name`.
    pub fn add_fmu(
        &mut self,
        name: &str,
        path: &Path,
        opts: InstantiateOptions,
    ) -> Result<usize, MasterError> {
        let fmu = Fmu::load(path)?;
        self.add_instance(name, &fmu, opts)
    }

    /// Instantiate a loaded FMU under `name` (no dot in it).
    pub fn add_instance(
        &mut self,
        name: &str,
        fmu: &Arc<Fmu>,
        opts: InstantiateOptions,
    ) -> Result<usize, MasterError> {
        if name.is_empty() || name.contains('.') {
            return Err(MasterError::Wiring(format!(
                "instance name `{name}` must be non-empty and contain no dot"
            )));
        }
        if self.instances.iter().any(|i| i.name == name) {
            return Err(MasterError::Wiring(format!("two instances named `{name}`")));
        }
        self.instances.push(Instance::new(fmu, name, opts)?);
        Ok(self.instances.len() - 1)
    }

    /// The instances.
    pub fn instances(&self) -> &[Instance] {
        &self.instances
    }

    fn resolve(&self, signal: &str) -> Result<(usize, VarType, u32, String), MasterError> {
        let (inst, var) = signal.split_once('.').ok_or_else(|| {
            MasterError::Wiring(format!("signal `{signal}` must read <instance>.<variable>"))
        })?;
        let i = self
            .instances
            .iter()
            .position(|x| x.name == inst)
            .ok_or_else(|| {
                MasterError::Wiring(format!(
                    "no instance `{inst}` (instances: {})",
                    self.instances
                        .iter()
                        .map(|x| x.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            })?;
        let (ty, vr) = self.instances[i].fmu.reference(var)?;
        let causality = self.instances[i].fmu.variable(var)?.causality.clone();
        Ok((i, ty, vr, causality))
    }

    /// Set a start value or parameter of a scalar variable (applied before initialisation).
    pub fn set_parameter(&mut self, signal: &str, value: f64) -> Result<(), MasterError> {
        if let Some((i, var)) = self.array_variable(signal)? {
            let n = self.instances[i].fmu.variable(&var)?.count;
            return Err(MasterError::Wiring(format!(
                "{signal} is an array of {n} values: set it whole (set_parameter_array; \
                 gridfmu cosim --param '{signal}=v1 v2 …')"
            )));
        }
        let (i, _, _, _) = self.resolve(signal)?;
        let var = signal.split_once('.').map(|x| x.1).unwrap_or_default();
        self.parameters.push((i, var.to_string(), vec![value]));
        Ok(())
    }

    /// Set every value of an FMI 3.0 array parameter, in its order (applied before
    /// initialisation; as many values as the array holds). A scalar takes one value.
    pub fn set_parameter_array(&mut self, signal: &str, values: &[f64]) -> Result<(), MasterError> {
        let Some((i, var)) = self.array_variable(signal)? else {
            return match values {
                [v] => self.set_parameter(signal, *v),
                _ => Err(MasterError::Wiring(format!(
                    "{signal} is a scalar: it takes one value, not {}",
                    values.len()
                ))),
            };
        };
        let v = self.instances[i].fmu.variable(&var)?;
        if v.ty.is_none() || v.ty == Some(VarType::String) {
            return Err(MasterError::Wiring(format!(
                "{signal} is an array of {}: only Float64, Int32 and Boolean arrays are set",
                v.type_name
            )));
        }
        if values.len() != v.count {
            return Err(MasterError::Wiring(format!(
                "{signal} holds {} values, {} given",
                v.count,
                values.len()
            )));
        }
        self.parameters.push((i, var, values.to_vec()));
        Ok(())
    }

    /// The instance and variable of `signal` if it is an array variable.
    fn array_variable(&self, signal: &str) -> Result<Option<(usize, String)>, MasterError> {
        let Some((inst, var)) = signal.split_once('.') else {
            return Ok(None);
        };
        let Some(i) = self.instances.iter().position(|x| x.name == inst) else {
            return Ok(None);
        };
        let v = self.instances[i].fmu.variable(var)?;
        Ok(v.is_array().then(|| (i, var.to_string())))
    }

    /// Connect an output to an input: `from` → `to`.
    pub fn connect(&mut self, from: &str, to: &str) -> Result<(), MasterError> {
        let (fi, ft, fvr, fc) = self.resolve(from)?;
        let (ti, tt, tvr, tc) = self.resolve(to)?;
        if ft != VarType::Real || tt != VarType::Real {
            return Err(MasterError::Wiring(format!(
                "{from} → {to}: only Real signals can be connected"
            )));
        }
        if fc != "output" {
            return Err(MasterError::Wiring(format!(
                "{from} is a {fc}, not an output"
            )));
        }
        if tc != "input" {
            return Err(MasterError::Wiring(format!("{to} is a {tc}, not an input")));
        }
        if fi == ti {
            return Err(MasterError::Wiring(format!(
                "{from} → {to}: an instance cannot feed itself"
            )));
        }
        if self.wires.iter().any(|w| w.1 == (ti, tvr))
            || self.inputs.iter().any(|x| (x.0, x.1) == (ti, tvr))
        {
            return Err(MasterError::Wiring(format!("{to} is driven twice")));
        }
        self.wires.push(((fi, fvr), (ti, tvr)));
        Ok(())
    }

    /// Drive an input from a series.
    pub fn drive(&mut self, series: InputSeries) -> Result<(), MasterError> {
        let (i, ty, vr, c) = self.resolve(&series.target)?;
        if ty != VarType::Real || c != "input" {
            return Err(MasterError::Wiring(format!(
                "{} is not a Real input",
                series.target
            )));
        }
        if series.times.is_empty() || series.times.len() != series.values.len() {
            return Err(MasterError::Config(format!(
                "input series for {} is empty or ragged",
                series.target
            )));
        }
        if self.wires.iter().any(|w| w.1 == (i, vr)) {
            return Err(MasterError::Wiring(format!(
                "{} is driven twice",
                series.target
            )));
        }
        self.inputs.push((i, vr, series));
        Ok(())
    }

    /// Record a signal.
    pub fn record(&mut self, signal: &str) -> Result<(), MasterError> {
        let (inst, ty, vr, _) = self.resolve(signal)?;
        if ty == VarType::String {
            return Err(MasterError::Wiring(format!(
                "{signal}: String variables cannot be recorded"
            )));
        }
        self.recorded.push(Recorded { inst, ty, vr });
        self.columns.push(signal.to_string());
        Ok(())
    }

    /// Record every output of every instance.
    pub fn record_all_outputs(&mut self) -> Result<(), MasterError> {
        let mut names = Vec::new();
        for inst in &self.instances {
            // Scalar outputs of the types the importer reads (an FMI 3.0 Float32 output, say,
            // is left out); FMI 3.0's `time` is independent, not an output.
            for v in inst.fmu.variables() {
                if v.causality == "output"
                    && !v.is_array()
                    && v.ty.is_some_and(|t| t != VarType::String)
                {
                    names.push(format!("{}.{}", inst.name, v.name));
                }
            }
        }
        for n in names {
            self.record(&n)?;
        }
        Ok(())
    }

    fn sample(&self, t: f64, rec: &mut Recording) -> Result<(), MasterError> {
        let mut row = Vec::with_capacity(self.recorded.len() + 1);
        row.push(t);
        for r in &self.recorded {
            let inst = &self.instances[r.inst];
            row.push(match r.ty {
                VarType::Real => {
                    // Into a stack slot: recording every step allocates nothing per signal.
                    let mut x = [0.0];
                    inst.get_real_into(&[r.vr], &mut x)?;
                    x[0]
                }
                VarType::Integer => inst.get_integer(&[r.vr])?[0] as f64,
                VarType::Boolean => inst.get_boolean(&[r.vr])?[0] as u8 as f64,
                VarType::String => unreachable!("refused in record()"),
            });
        }
        rec.rows.push(row);
        Ok(())
    }

    /// Run the experiment: setup, parameters, initialisation, one exchange, then fixed steps.
    pub fn run(&mut self, exp: &Experiment) -> Result<(Recording, RunEnd), MasterError> {
        if !(exp.step.is_finite() && exp.step > 0.0) {
            return Err(MasterError::Config(format!(
                "communication step {} must be > 0",
                exp.step
            )));
        }
        if !(exp.start.is_finite() && exp.stop.is_finite() && exp.stop > exp.start) {
            return Err(MasterError::Config(format!(
                "stop time {} must be after start time {}",
                exp.stop, exp.start
            )));
        }
        let n_inst = self.instances.len();
        // Per instance: the vrs to read after its step, and where they go in `out`.
        let mut out_vrs: Vec<Vec<u32>> = vec![vec![]; n_inst];
        let mut wire_src: Vec<(usize, usize)> = Vec::new(); // per wire: (instance, slot in out_vrs)
        for &((fi, fvr), _) in &self.wires {
            let slot = match out_vrs[fi].iter().position(|&v| v == fvr) {
                Some(s) => s,
                None => {
                    out_vrs[fi].push(fvr);
                    out_vrs[fi].len() - 1
                }
            };
            wire_src.push((fi, slot));
        }
        let mut in_vrs: Vec<Vec<u32>> = vec![vec![]; n_inst];
        let mut in_from: Vec<Vec<(usize, usize)>> = vec![vec![]; n_inst];
        for (w, &(_, (ti, tvr))) in self.wires.iter().enumerate() {
            in_vrs[ti].push(tvr);
            in_from[ti].push(wire_src[w]);
        }
        let mut out: Vec<Vec<f64>> = out_vrs.iter().map(|v| vec![0.0; v.len()]).collect();
        let mut inbuf: Vec<Vec<f64>> = in_vrs.iter().map(|v| vec![0.0; v.len()]).collect();

        for inst in &self.instances {
            inst.setup_experiment(exp.start, Some(exp.stop))?;
        }
        for (i, name, values) in &self.parameters {
            match values.as_slice() {
                [v] if !self.instances[*i].fmu.variable(name)?.is_array() => {
                    self.instances[*i].set_by_name(name, *v)?
                }
                vs => self.instances[*i].set_array_by_name(name, vs)?,
            };
        }
        for inst in &self.instances {
            inst.enter_initialization_mode()?;
        }
        for (i, vr, s) in &self.inputs {
            self.instances[*i].set_real(&[*vr], &[s.at(exp.start)])?;
        }
        for inst in &self.instances {
            inst.exit_initialization_mode()?;
        }
        // One exchange of outputs after initialisation.
        for i in 0..n_inst {
            self.instances[i].get_real_into(&out_vrs[i], &mut out[i])?;
        }
        for i in 0..n_inst {
            for (k, &(src, slot)) in in_from[i].iter().enumerate() {
                inbuf[i][k] = out[src][slot];
            }
            self.instances[i].set_real(&in_vrs[i], &inbuf[i])?;
        }

        let mut rec = Recording {
            columns: std::iter::once("time".to_string())
                .chain(self.columns.iter().cloned())
                .collect(),
            rows: Vec::new(),
        };
        self.sample(exp.start, &mut rec)?;
        let span = exp.stop - exp.start;
        let n_steps = ((span / exp.step) - 1e-9).ceil().max(1.0) as usize;
        let every = exp.record_every.max(1);
        let mut t = exp.start;
        for k in 0..n_steps {
            let t_next = if k + 1 == n_steps {
                exp.stop
            } else {
                exp.start + (k + 1) as f64 * exp.step
            };
            // A constant step (the last may be shorter, to land on the stop time); the points
            // themselves are start + k·step, not a running sum.
            let h = if k + 1 == n_steps {
                exp.stop - t
            } else {
                exp.step
            };
            if exp.ordering == Ordering::Jacobi {
                for i in 0..n_inst {
                    self.set_inputs(i, t, &in_vrs, &in_from, &out, &mut inbuf)?;
                }
            }
            for i in 0..n_inst {
                if exp.ordering == Ordering::GaussSeidel {
                    self.set_inputs(i, t, &in_vrs, &in_from, &out, &mut inbuf)?;
                }
                let status = self.instances[i].do_step(t, h)?;
                if status == Fmi2Status::Discard || self.instances[i].step_requested_termination() {
                    let inst = &self.instances[i];
                    let time = inst.last_successful_time().unwrap_or(t);
                    // FMI 3.0 ends with fmi3OK and terminateSimulation: its reason is a warning.
                    let least = match inst.fmu.version() {
                        FmiVersion::Fmi2 => Fmi2Status::Discard,
                        FmiVersion::Fmi3 => Fmi2Status::Warning,
                    };
                    let reason = inst
                        .log()
                        .iter()
                        .rev()
                        .find(|m| m.status >= least)
                        .map(|m| m.message.clone())
                        .unwrap_or_else(|| match inst.fmu.version() {
                            FmiVersion::Fmi2 => "fmi2DoStep returned fmi2Discard".into(),
                            FmiVersion::Fmi3 => format!(
                                "fmi3DoStep returned {} with terminateSimulation = {}",
                                if status == Fmi2Status::Discard {
                                    "fmi3Discard"
                                } else {
                                    "fmi3OK"
                                },
                                inst.step_requested_termination()
                            ),
                        });
                    let _ = self.sample(time, &mut rec);
                    return Ok((
                        rec,
                        RunEnd::Terminated {
                            instance: inst.name.clone(),
                            time,
                            reason,
                        },
                    ));
                }
                if exp.ordering == Ordering::GaussSeidel {
                    self.instances[i].get_real_into(&out_vrs[i], &mut out[i])?;
                }
            }
            if exp.ordering == Ordering::Jacobi {
                for i in 0..n_inst {
                    self.instances[i].get_real_into(&out_vrs[i], &mut out[i])?;
                }
            }
            t = t_next;
            if (k + 1) % every == 0 || k + 1 == n_steps {
                // Inputs for the next point are set before sampling so that outputs with
                // direct feedthrough are recorded consistent with their inputs (these are the
                // values the next step starts from in either ordering).
                for i in 0..n_inst {
                    self.set_inputs(i, t, &in_vrs, &in_from, &out, &mut inbuf)?;
                }
                self.sample(t, &mut rec)?;
            }
        }
        for inst in &self.instances {
            inst.terminate()?;
        }
        Ok((rec, RunEnd::Completed))
    }

    fn set_inputs(
        &self,
        i: usize,
        t: f64,
        in_vrs: &[Vec<u32>],
        in_from: &[Vec<(usize, usize)>],
        out: &[Vec<f64>],
        inbuf: &mut [Vec<f64>],
    ) -> Result<(), MasterError> {
        for (k, &(src, slot)) in in_from[i].iter().enumerate() {
            inbuf[i][k] = out[src][slot];
        }
        let inst = &self.instances[i];
        if !in_vrs[i].is_empty() {
            inst.set_real(&in_vrs[i], &inbuf[i])?;
        }
        for (j, vr, s) in &self.inputs {
            if *j == i {
                inst.set_real(&[*vr], &[s.at(t)])?;
            }
        }
        Ok(())
    }
}

/// Read input series from a CSV file: a `time` column, then one column per `<instance>.<variable>`.
/// Fields may be quoted (RFC 4180); blanks around a field and lines holding only blanks are ignored.
pub fn read_input_csv(path: &Path) -> Result<Vec<InputSeries>, MasterError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| MasterError::Io(path.display().to_string(), e))?;
    let config = |msg: String| MasterError::Config(format!("{}: {msg}", path.display()));
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    // The reader skips empty lines itself; a line of blanks is one blank field.
    let is_blank = |r: &csv::StringRecord| r.len() == 1 && r[0].trim().is_empty();
    let mut records = reader.records().filter(|r| !r.as_ref().is_ok_and(is_blank));
    let header: Vec<String> = records
        .next()
        .ok_or_else(|| config("empty input file".into()))?
        .map_err(|e| config(e.to_string()))?
        .iter()
        .map(|s| s.trim().trim_matches('"').to_string())
        .collect();
    if header.first().map(|s| s.as_str()) != Some("time") {
        return Err(config("the first column must be `time`".into()));
    }
    let mut series: Vec<InputSeries> = header[1..]
        .iter()
        .map(|h| InputSeries {
            target: h.clone(),
            times: vec![],
            values: vec![],
        })
        .collect();
    for record in records {
        let record = record.map_err(|e| config(e.to_string()))?;
        // The line number only for a message: counting it scans the file up to the record.
        let line = || record_line(&text, &record);
        if record.len() != header.len() {
            return Err(config(format!(
                "line {} has {} cells, the header {}",
                line(),
                record.len(),
                header.len()
            )));
        }
        let nums: Result<Vec<f64>, _> = record.iter().map(|c| c.trim().parse::<f64>()).collect();
        let nums = nums.map_err(|e| config(format!("line {}: {e}", line())))?;
        for (k, s) in series.iter_mut().enumerate() {
            s.times.push(nums[0]);
            s.values.push(nums[k + 1]);
        }
    }
    Ok(series)
}

/// The 1-based line on which a record starts (the reader's own position is where the previous
/// record ended, before the empty lines it skipped).
fn record_line(text: &str, record: &csv::StringRecord) -> usize {
    let bytes = text.as_bytes();
    let end_of_previous = record.position().map_or(0, |p| p.byte() as usize);
    let start = end_of_previous
        + bytes[end_of_previous..]
            .iter()
            .take_while(|b| matches!(b, b'\n' | b'\r'))
            .count();
    1 + bytes[..start].iter().filter(|&&b| b == b'\n').count()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A file in the temporary folder, removed when dropped.
    struct TempFile(std::path::PathBuf);
    impl TempFile {
        fn new(name: &str) -> Self {
            Self(
                std::env::temp_dir()
                    .join(format!("gridfmu-host-{}-{name}.csv", std::process::id())),
            )
        }
    }
    impl Drop for TempFile {
        fn drop(&mut self) {
            let _ = std::fs::remove_file(&self.0);
        }
    }

    #[test]
    fn a_recording_is_written_unquoted_with_shortest_round_trip_numbers() {
        let f = TempFile::new("write");
        let rec = Recording {
            columns: vec!["time".into(), "ctrl.G4.Vc".into(), "plant.y".into()],
            rows: vec![vec![0.0, 1.5, -0.0], vec![0.1, 1e-7, 1e21]],
        };
        rec.write_csv(&f.0).unwrap();
        assert_eq!(
            std::fs::read_to_string(&f.0).unwrap(),
            "time,ctrl.G4.Vc,plant.y\n0,1.5,-0\n0.1,0.0000001,1000000000000000000000\n"
        );
    }

    #[test]
    fn a_quoted_field_with_a_comma_round_trips_through_the_reader() {
        let f = TempFile::new("quoted");
        let rec = Recording {
            columns: vec!["time".into(), "plant.a,b".into(), "plant.c".into()],
            rows: vec![vec![0.0, 1.0, 2.0], vec![0.5, -3.25, 4.0]],
        };
        rec.write_csv(&f.0).unwrap();
        let text = std::fs::read_to_string(&f.0).unwrap();
        assert!(text.starts_with("time,\"plant.a,b\",plant.c\n"), "{text}");
        let series = read_input_csv(&f.0).unwrap();
        let targets: Vec<&str> = series.iter().map(|s| s.target.as_str()).collect();
        assert_eq!(targets, ["plant.a,b", "plant.c"]);
        assert_eq!(series[0].times, [0.0, 0.5]);
        assert_eq!(series[0].values, [1.0, -3.25]);
        assert_eq!(series[1].values, [2.0, 4.0]);
    }

    #[test]
    fn the_reader_skips_blank_lines_and_names_the_line_of_a_bad_row() {
        let f = TempFile::new("bad");
        std::fs::write(&f.0, "\n time , p.u\n  \n0, 1\n\n1,2,3\n").unwrap();
        let err = read_input_csv(&f.0).unwrap_err().to_string();
        assert!(err.ends_with("line 6 has 3 cells, the header 2"), "{err}");
        std::fs::write(&f.0, "time,p.u\r\n0,1\r\n  \r\n1, 2 \r\n").unwrap();
        let series = read_input_csv(&f.0).unwrap();
        assert_eq!(series[0].target, "p.u");
        assert_eq!(series[0].times, [0.0, 1.0]);
        assert_eq!(series[0].values, [1.0, 2.0]);
        std::fs::write(&f.0, "u,time\n").unwrap();
        assert!(read_input_csv(&f.0).is_err());
    }
}
