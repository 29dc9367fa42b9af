//! The checks of [`Case::validate`].

use std::collections::{HashMap, HashSet, VecDeque};

use super::*;

impl Case {
    /// Check the case; the first problem found is returned, naming its field.
    pub fn validate(&self) -> Result<(), CaseError> {
        check_finite(self)?;
        self.check_scalars()?;
        let index = self.check_buses()?;
        self.check_branches(&index)?;
        self.check_generators(&index)?;
        self.check_machines(&index)?;
        self.check_motors(&index)?;
        self.check_loads()?;
        self.check_sequence(&index)?;
        self.check_connected(&index)
    }

    /// Check the network tables only (buses, branches, generators, connectivity, finite numbers,
    /// base and frequency): what a power flow needs, without the machine, motor, load-composition
    /// and sequence data that [`Case::validate`] demands. For networks read from PSS/E or MATPOWER
    /// files ([`crate::power::import`]), which carry no machine data: a branch may have a negative
    /// reactance (series capacitors, the star branches of three-winding transformers) or resistance,
    /// but not a zero impedance.
    pub fn validate_network(&self) -> Result<(), CaseError> {
        check_finite(self)?;
        positive("base_mva", self.base_mva)?;
        positive("frequency_hz", self.frequency_hz)?;
        let index = self.check_buses()?;
        for (i, br) in self.branches.iter().enumerate() {
            known_bus(&index, &format!("branches[{i}].from"), br.from)?;
            known_bus(&index, &format!("branches[{i}].to"), br.to)?;
            if br.r == 0.0 && br.x == 0.0 {
                return Err(invalid(
                    &format!("branches[{i}].x"),
                    br.x,
                    "a branch needs a non-zero impedance",
                ));
            }
            non_negative(&format!("branches[{i}].ratio"), br.ratio)?;
            if br.from == br.to {
                return Err(invalid(
                    &format!("branches[{i}].to"),
                    f64::from(br.to),
                    "a branch must join two different buses",
                ));
            }
        }
        self.check_generators(&index)?;
        self.check_connected(&index)
    }

    /// Map from bus number to its position in `buses` (the row/column of [`crate::power::powerflow::ybus`]).
    pub fn bus_index(&self) -> HashMap<u32, usize> {
        self.buses
            .iter()
            .enumerate()
            .map(|(i, b)| (b.bus, i))
            .collect()
    }

    /// The machine data of the generator at `bus`, if any.
    pub fn machine_at(&self, bus: u32) -> Option<&Machine> {
        self.machines.iter().find(|m| m.bus == bus)
    }

    /// The motor parameter set in use.
    pub fn motor_parameters(&self) -> Option<&MotorParameters> {
        self.motors.parameter_sets.get(&self.motors.parameter_set)
    }

    /// The swing (REF) bus number.
    pub fn swing_bus(&self) -> Option<u32> {
        self.buses
            .iter()
            .find(|b| b.bus_type == BusType::REF)
            .map(|b| b.bus)
    }

    /// Total listed load (MW).
    pub fn listed_load_mw(&self) -> f64 {
        self.buses.iter().map(|b| b.pd_mw).sum()
    }

    /// Nominal angular frequency ωs = 2π·f (rad/s).
    pub fn omega_s(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.frequency_hz
    }

    fn check_scalars(&self) -> Result<(), CaseError> {
        positive("base_mva", self.base_mva)?;
        positive("frequency_hz", self.frequency_hz)?;
        positive(
            "stability.loss_of_synchronism_deg",
            self.stability.loss_of_synchronism_deg,
        )
    }

    fn check_buses(&self) -> Result<HashMap<u32, usize>, CaseError> {
        let mut index = HashMap::new();
        for (i, b) in self.buses.iter().enumerate() {
            if index.insert(b.bus, i).is_some() {
                return Err(CaseError::DuplicateBus {
                    index: i,
                    bus: b.bus,
                });
            }
            positive(&format!("buses[{i}].vm"), b.vm)?;
        }
        let count = self
            .buses
            .iter()
            .filter(|b| b.bus_type == BusType::REF)
            .count();
        if count != 1 {
            return Err(CaseError::SwingBusCount { count });
        }
        Ok(index)
    }

    fn check_branches(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        for (i, br) in self.branches.iter().enumerate() {
            known_bus(index, &format!("branches[{i}].from"), br.from)?;
            known_bus(index, &format!("branches[{i}].to"), br.to)?;
            if br.x <= 0.0 {
                return Err(CaseError::NonPositiveReactance {
                    index: i,
                    from: br.from,
                    to: br.to,
                    x: br.x,
                });
            }
            non_negative(&format!("branches[{i}].r"), br.r)?;
            non_negative(&format!("branches[{i}].ratio"), br.ratio)?;
            if br.from == br.to {
                return Err(CaseError::InvalidValue {
                    field: format!("branches[{i}].to"),
                    value: f64::from(br.to),
                    reason: "a branch must join two different buses",
                });
            }
        }
        Ok(())
    }

    fn check_generators(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        for (i, g) in self.generators.iter().enumerate() {
            known_bus(index, &format!("generators[{i}].bus"), g.bus)?;
            positive(&format!("generators[{i}].vg"), g.vg)?;
        }
        for (i, b) in self.buses.iter().enumerate() {
            let has_gen = self
                .generators
                .iter()
                .any(|g| g.bus == b.bus && g.in_service());
            if b.bus_type != BusType::PQ && !has_gen {
                return Err(CaseError::VoltageControlWithoutGenerator {
                    index: i,
                    bus: b.bus,
                    bus_type: b.bus_type,
                });
            }
        }
        Ok(())
    }

    fn check_machines(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        let (mut buses, mut gens) = (HashSet::new(), HashSet::new());
        for (i, m) in self.machines.iter().enumerate() {
            known_bus(index, &format!("machines[{i}].bus"), m.bus)?;
            if !self.generators.iter().any(|g| g.bus == m.bus) {
                return Err(CaseError::UnknownBus {
                    field: format!("machines[{i}].bus (no generator there)"),
                    bus: m.bus,
                });
            }
            if !buses.insert(m.bus) {
                return Err(duplicate_machine(i, "bus", m.bus));
            }
            if !gens.insert(m.generator) {
                return Err(duplicate_machine(i, "gen", m.generator));
            }
            check_machine(i, m)?;
        }
        for (i, g) in self.generators.iter().enumerate() {
            if g.in_service() && !buses.contains(&g.bus) {
                return Err(CaseError::MissingMachine {
                    index: i,
                    bus: g.bus,
                });
            }
        }
        Ok(())
    }

    fn check_motors(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        let m = &self.motors;
        let Some(p) = self.motor_parameters() else {
            return Err(CaseError::UnknownMotorParameterSet {
                name: m.parameter_set.clone(),
                available: m
                    .parameter_sets
                    .keys()
                    .cloned()
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        };
        let set = format!("motors.parameter_sets.{}", m.parameter_set);
        non_negative(&format!("{set}.rs"), p.rs)?;
        positive(&format!("{set}.xls"), p.xls)?;
        positive(&format!("{set}.xm"), p.xm)?;
        positive(&format!("{set}.rr"), p.rr)?;
        positive(&format!("{set}.xlr"), p.xlr)?;
        positive(&format!("{set}.hm"), p.hm)?;
        let lf = m.loading_factor;
        if !(lf > 0.0 && lf <= 1.0) {
            return Err(invalid("motors.loading_factor", lf, "must be in (0, 1]"));
        }
        for (i, t) in m.terminal.iter().enumerate() {
            let field = format!("motors.terminal[{i}].bus");
            let pos = known_bus(index, &field, t.bus)?;
            if !self.generators.iter().any(|g| g.bus == t.bus) {
                return Err(CaseError::UnknownBus {
                    field: format!("{field} (no generator there)"),
                    bus: t.bus,
                });
            }
            if self.buses[pos].pd_mw != 0.0 {
                return Err(CaseError::TerminalMotorAtLoadBus {
                    index: i,
                    bus: t.bus,
                });
            }
            non_negative(&format!("motors.terminal[{i}].p_mw"), t.p_mw)?;
        }
        Ok(())
    }

    fn check_loads(&self) -> Result<(), CaseError> {
        let l = &self.loads;
        for (name, v) in [
            ("constant_impedance", l.constant_impedance),
            ("constant_power", l.constant_power),
            ("exciting_current", l.exciting_current),
            ("motor", l.motor),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err(invalid(&format!("loads.{name}"), v, "must be in [0, 1]"));
            }
        }
        let sum = l.total_share();
        if (sum - 1.0).abs() > 1e-9 {
            return Err(invalid(
                "loads",
                sum,
                "constant_impedance + constant_power + exciting_current + motor must be 1",
            ));
        }
        for (i, m) in l.motor_at.iter().enumerate() {
            if !self.buses.iter().any(|b| b.bus == m.bus) {
                return Err(invalid(
                    &format!("loads.motor_at[{i}].bus"),
                    f64::from(m.bus),
                    "no such bus",
                ));
            }
            let z = l.constant_impedance + l.motor - m.motor;
            if !(0.0..=1.0).contains(&m.motor) || z < -1e-12 {
                return Err(invalid(
                    &format!("loads.motor_at[{i}].motor"),
                    m.motor,
                    "must be in [0, 1] and at most motor + constant_impedance (the difference comes from the constant-impedance share)",
                ));
            }
        }
        non_negative(
            "loads.constant_power_to_z_below_pu",
            l.constant_power_to_z_below_pu,
        )
    }

    fn check_sequence(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        let s = &self.sequence;
        non_negative("sequence.zero_line_r_factor", s.zero_line_r_factor)?;
        positive("sequence.zero_line_x_factor", s.zero_line_x_factor)?;
        non_negative("sequence.zero_line_b_factor", s.zero_line_b_factor)?;
        for (i, t) in s.transformers.iter().enumerate() {
            let field = format!("sequence.transformers[{i}]");
            known_bus(index, &format!("{field}.from"), t.from)?;
            known_bus(index, &format!("{field}.to"), t.to)?;
            let exists = self
                .branches
                .iter()
                .any(|b| b.is_transformer() && b.from == t.from && b.to == t.to);
            if !exists {
                return Err(CaseError::UnknownBus {
                    field: format!("{field}.to (no transformer branch {}-{})", t.from, t.to),
                    bus: t.to,
                });
            }
            if t.connection == WindingConnection::DeltaYg {
                match t.delta_bus {
                    Some(d) if d == t.from || d == t.to => {}
                    Some(d) => {
                        return Err(CaseError::UnknownBus {
                            field: format!("{field}.delta_bus (not an end of the branch)"),
                            bus: d,
                        });
                    }
                    None => {
                        return Err(invalid(
                            &format!("{field}.delta_bus"),
                            f64::NAN,
                            "required for a delta_yg transformer",
                        ));
                    }
                }
            }
        }
        for (i, &bus) in s.grounded_generator_buses.iter().enumerate() {
            let field = format!("sequence.grounded_generator_buses[{i}]");
            known_bus(index, &field, bus)?;
            if self.machine_at(bus).is_none() {
                return Err(CaseError::UnknownBus {
                    field: format!("{field} (no machine there)"),
                    bus,
                });
            }
        }
        Ok(())
    }

    /// Breadth-first search from the swing bus over in-service branches.
    fn check_connected(&self, index: &HashMap<u32, usize>) -> Result<(), CaseError> {
        let n = self.buses.len();
        let mut adjacency = vec![Vec::new(); n];
        for br in self.branches.iter().filter(|b| b.in_service()) {
            if let (Some(&f), Some(&t)) = (index.get(&br.from), index.get(&br.to)) {
                adjacency[f].push(t);
                adjacency[t].push(f);
            }
        }
        let reference = self.swing_bus().unwrap_or(self.buses[0].bus);
        let start = index.get(&reference).copied().unwrap_or(0);
        let mut seen = vec![false; n];
        seen[start] = true;
        let mut queue = VecDeque::from([start]);
        while let Some(k) = queue.pop_front() {
            for &j in &adjacency[k] {
                if !seen[j] {
                    seen[j] = true;
                    queue.push_back(j);
                }
            }
        }
        let buses: Vec<u32> = (0..n)
            .filter(|&k| !seen[k])
            .map(|k| self.buses[k].bus)
            .collect();
        if buses.is_empty() {
            Ok(())
        } else {
            Err(CaseError::Islanded { reference, buses })
        }
    }
}

fn check_machine(i: usize, m: &Machine) -> Result<(), CaseError> {
    let f = |name: &str| format!("machines[{i}].{name}");
    positive(&f("h"), m.h)?;
    non_negative(&f("xl"), m.xl)?;
    positive(&f("xd_prime"), m.xd_prime)?;
    positive(&f("xq_prime"), m.xq_prime)?;
    non_negative(&f("tq0_prime"), m.tq0_prime)?;
    non_negative(&f("d"), m.d)?;
    if m.xd < m.xd_prime {
        return Err(invalid(&f("xd"), m.xd, "must not be below xd_prime"));
    }
    if m.xq <= 0.0 {
        return Err(invalid(&f("xq"), m.xq, "must be positive"));
    }
    if m.model != MachineModel::Classical {
        positive(&f("td0_prime"), m.td0_prime)?;
    }
    let e = &m.exciter;
    non_negative(&f("exciter.ka"), e.ka)?;
    positive(&f("exciter.tr"), e.tr)?;
    if e.efd_min >= e.efd_max {
        return Err(invalid(
            &f("exciter.efd_min"),
            e.efd_min,
            "must be below efd_max",
        ));
    }
    match &m.pss {
        Pss::LeadLag(p) => {
            positive(&f("pss.tw"), p.Tw)?;
            positive(&f("pss.t2"), p.T2)?;
            positive(&f("pss.t4"), p.T4)?;
            if p.VsMin >= p.VsMax {
                return Err(invalid(&f("pss.vs_min"), p.VsMin, "must be below vs_max"));
            }
        }
        Pss::Ieeest(p) => {
            positive(&f("pss.t6"), p.t6)?;
            if p.ls_min >= p.ls_max {
                return Err(invalid(&f("pss.ls_min"), p.ls_min, "must be below ls_max"));
            }
            p.validate().map_err(|e| CaseError::InvalidDevice {
                field: f(&format!("pss.{}", e.field)),
                reason: e.reason,
            })?;
        }
        Pss::None | Pss::External => {}
    }
    if let Some(p) = &m.esac1a {
        p.validate().map_err(|e| {
            let (field, reason) = match e {
                crate::power::devices::esac1a::Esac1aError::Parameter { field, reason }
                | crate::power::devices::esac1a::Esac1aError::OperatingPoint { field, reason } => {
                    (field, reason)
                }
            };
            CaseError::InvalidDevice {
                field: f(&format!("esac1a.{field}")),
                reason,
            }
        })?;
    }
    if let Governor::Tgov1(g) = &m.governor {
        positive(&f("governor.r"), g.r)?;
        positive(&f("governor.t1"), g.t1)?;
        positive(&f("governor.t3"), g.t3)?;
    }
    if let Some(c) = &m.voltage_controller {
        let n = c.ac.len();
        if n == 0 || c.ac.iter().any(|r| r.len() != n) || c.bc.len() != n || c.cc.len() != n {
            return Err(invalid(
                &f("voltage_controller.ac"),
                n as f64,
                "Ac must be square n × n with Bc and Cc of length n, n ≥ 1",
            ));
        }
        let all = c.ac.iter().flatten().chain(&c.bc).chain(&c.cc);
        if all.chain([&c.vc_min, &c.vc_max]).any(|v| !v.is_finite()) {
            return Err(CaseError::NonFinite {
                field: f("voltage_controller"),
            });
        }
        if c.vc_min >= c.vc_max {
            return Err(invalid(
                &f("voltage_controller.vc_min"),
                c.vc_min,
                "must be below vc_max",
            ));
        }
        if m.excitation != ExcitationMode::ExternalVc {
            return Err(invalid(
                &f("voltage_controller"),
                n as f64,
                "needs excitation = \"external_vc\" (the controller's Vc drives the exciter)",
            ));
        }
    }
    Ok(())
}

fn known_bus(index: &HashMap<u32, usize>, field: &str, bus: u32) -> Result<usize, CaseError> {
    index
        .get(&bus)
        .copied()
        .ok_or_else(|| CaseError::UnknownBus {
            field: field.to_string(),
            bus,
        })
}

fn duplicate_machine(index: usize, field: &'static str, value: u32) -> CaseError {
    CaseError::DuplicateMachine {
        index,
        field,
        value,
    }
}

fn invalid(field: &str, value: f64, reason: &'static str) -> CaseError {
    CaseError::InvalidValue {
        field: field.to_string(),
        value,
        reason,
    }
}

fn positive(field: &str, value: f64) -> Result<(), CaseError> {
    if value > 0.0 {
        Ok(())
    } else {
        Err(invalid(field, value, "must be positive"))
    }
}

fn non_negative(field: &str, value: f64) -> Result<(), CaseError> {
    if value >= 0.0 {
        Ok(())
    } else {
        Err(invalid(field, value, "must not be negative"))
    }
}

/// Every number of the case must be finite. The case is walked through its serde form: serde_json
/// turns a non-finite f64 into `null`, and no field of a case serialises to `null` otherwise (the
/// only optional field is skipped when absent), so every `null` is a non-finite number.
fn check_finite(case: &Case) -> Result<(), CaseError> {
    let value = serde_json::to_value(case).map_err(|_| CaseError::NonFinite {
        field: "<case>".to_string(),
    })?;
    match first_null(&value, String::new()) {
        Some(field) => Err(CaseError::NonFinite { field }),
        None => Ok(()),
    }
}

fn first_null(value: &serde_json::Value, path: String) -> Option<String> {
    match value {
        serde_json::Value::Null => Some(path),
        serde_json::Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, v)| first_null(v, format!("{path}[{i}]"))),
        serde_json::Value::Object(map) => map.iter().find_map(|(k, v)| {
            let p = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            first_null(v, p)
        }),
        _ => None,
    }
}
