//! Case data: the network, the dispatch and every dynamic-model parameter of a study, in the project's
//! own TOML format, parsed with serde into [`Case`] and validated.
//!
//! # Built-in cases
//! All are embedded in the binary (`include_str!`), so `gridfmu --case NAME` works from any directory;
//! [`load_case`] also accepts the path of a user's own file in the same format.
//!
//! | name | what |
//! |---|---|
//! | `ne39-pai` | the published New England 39-bus system alone: no motors, every load constant impedance (docs/model.md §D1) |
//! | `ne39-paper` | the paper's modified system: the same network with the load composition of docs/model.md §P3 and induction motors at the generator terminals and load buses (docs/model.md §D3–D4), motor parameter set (b) |
//! | `ne39-paper-a` | `ne39-paper` with motor parameter set (a) (`extends`) |
//! | `ne39-paper-cgmes` | `ne39-paper` with the IEC 61970-302 `LoadMotor` typical motor data, set `cgmes` (`extends`) |
//!
//! # Inheritance
//! A case file may start with `extends = "<built-in name or path>"` and then hold only the keys it
//! changes: the base is read first (a built-in name wins over a file of the same name; a path is
//! relative to the extending file's folder; a built-in case extends built-in cases only), and the
//! extending file is merged into it key by key: tables merge deeply, arrays (the bus, branch and
//! machine tables, `motors.terminal`, …) and scalars replace the base's whole. A base may itself
//! extend another. Errors name the file and the key: an unknown base, a cycle of `extends`, a key
//! whose TOML type differs from the base's (integers and floats count as one), and every schema or
//! validation error of the merged case. Set `name` (and `description`) in the extending file:
//! otherwise it carries the base's name. Example, the `cgmes` motor set at its typical loading
//! factor 0.8 (the built-in `ne39-paper-a` and `ne39-paper-cgmes` are written the same way):
//!
//! ```toml
//! extends = "ne39-paper"
//! name = "my-variant"
//! description = "ne39-paper with motor set cgmes at loading factor 0.8"
//! [motors]
//! parameter_set = "cgmes"
//! loading_factor = 0.8
//! ```
//!
//! # Sources
//! - Network and dispatch (`buses`, `branches`, `generators`): a faithful copy of MATPOWER's pre-2009
//!   `case39.m` (loads 6150.5 MW + j1409.5 Mvar, based on M. A. Pai, *Energy Function Analysis for
//!   Power System Stability*, Kluwer 1989), kept in `tests/fixtures/reference/case39_pai.m`. The column
//!   meanings and units are MATPOWER's (case format v1): powers in MW/Mvar, shunts `gs_mw`/`bs_mvar` at
//!   1 pu voltage, `r`, `x`, `b` in pu on the 100 MVA base, `ratio` = 0 for a line (MATPOWER's
//!   convention: 0 means "no transformer", i.e. 1), `angle_deg` the phase shift. `base_kv` is 0 in the
//!   source (not given). The test `tests/power_case_reference.rs` proves every row equal to the reference.
//! - Machine data (`machines`): Pai's table (`tests/fixtures/reference/machines_pai.csv`), on the 100 MVA
//!   system base, G1 = bus 39 (aggregate external system), G2 = bus 31, G3..G9 = buses 32..38,
//!   G10 = bus 30 (docs/model.md §D1).
//!
//! # Defaults where the sources are silent (every value is a field of the case file)
//! | what | value | source / reason |
//! |---|---|---|
//! | frequency | 60 Hz | docs/model.md §P2 (ωs = 2π·60 rad/s) |
//! | swing bus | 31 (G2) at 0.982 pu; other generator buses PV at `vg` | docs/model.md §D1 |
//! | damping D | 0 for every machine | docs/model.md §D1 (the source gives none) |
//! | generator model | `one_axis` (also `classical`, `salient_one_axis`) | docs/model.md §D2, docs/model.md §P2, eqs 1–3 |
//! | static exciter | Ka = 50, Tr = 0.02 s, Efd from −7 to 7 pu | docs/model.md §D2 ranges (Ka 50–200, Tr 0.01–0.02 s, limits ±5–7 pu); Ka and Tr are those of the measured facts of §2; ±7 keeps field-forcing headroom for G5, whose high Xd puts Efd0 at 3.5 pu (4.0 with the salient model) on `ne39-pai`; a thyristor bridge's negative ceiling mirrors its positive one |
//! | ESAC1A exciter | mode `esac1a` (run inside the plant), data in the machine's optional `esac1a` table; absent: IEEE Std 421.5 AC1A sample data, KA 400, TA 0.02 s, TB = TC = 0, VAMAX/VAMIN ±14.5, VRMAX 6.03, VRMIN −5.43, TE 0.8 s, KF 0.03, TF 1 s, KC 0.20, KD 0.38, KE 1, (VE1, SE1) = (4.18, 0.10), (VE2, SE2) = (3.14, 0.03), TR 0.02 s; dEfd adds to its output, Vc is unused | docs/model.md §D2 (baseline); the files without the table parse unchanged |
//! | IEEEST stabiliser | `pss = { kind = "ieeest", a1 … a6, t1 … t6, ks, ls_min, ls_max }`, run inside the plant by [`crate::power::devices::ieeest`] (field for field); the configuration `baseline` puts G2's tuned set on it: KS 6.5, T1 = T3 0.247 s, T2 = T4 0.0731 s, T5 = T6 10 s, no A-filter, ±0.1 pu — two lead-lags compensating GEP's 65.7° lag at G2's mode (7.447 rad/s on `ne39-pai`), KS for ζ = 0.150 ([`crate::power::plant::config::baseline_ieeest`]) | docs/model.md §D2 ("tune it for G2 by the conventional method") |
//! | excitation modes | configuration `none`: G4 `fixed`; G2 `avr` without PSS; all others `avr` + conventional PSS | docs/model.md §D2 (the paper's open loop); commands apply other configurations on top |
//! | conventional PSS | K = 20, Tw = 10 s, T1 = T3 = 0.15 s, T2 = T4 = 0.05 s, Vs from −0.1 to 0.1 pu | docs/model.md §D2 (measured facts) and §7 (limits ±0.1 pu) |
//! | governor | `off` (constant Pm); `tgov1` available | docs/model.md §D1 |
//! | motor parameters | set (b): Rs 0.01, Xls 0.15, Xm 5.0, Rr 0.05, Xlr 0.15, Hm 3.0 s (ANDES `Motor3` defaults, after Milano); set (a) (Rs 0.0229, Xls 0.1153, Xm 3.469, Rr 0.0102, Xlr 0.0877, Hm 1.0 s) and `cgmes` (IEC 61970-302 `LoadMotor` typical values Ls 3.2, Lp 0.15, Ra 0, Tpo 1 s, H 0.4 s, converted with Xls = Xlr) listed beside it, selected by `ne39-paper-a` and `ne39-paper-cgmes` | docs/model.md §D3; the choice of (b): the study of docs/plant.md, "Motor data" |
//! | motor loading factor | 0.7 (electrical P / motor MVA rating at the operating point) | docs/model.md §D3 (0.6–0.8) |
//! | load torque | Tm = T0·(a + b·(1 − s)²), a = 1, b = 0 (constant torque) | docs/model.md §D3 form; constant torque as in the measurements of §8 and docs/model.md §P4 (s enters linearly) |
//! | terminal motors | 25 MW at each of buses 30, 32–38 (at 31 and 39 the listed load's motor share is the terminal motor) | docs/model.md §D3: calibrated (docs/design.md) so that `none` has G2's lightly damped mode of the paper's Table 1 |
//! | load composition | 35 % constant Z, 10 % constant P (→ Z below 0.7 pu), 5 % transformer exciting current, 50 % motor | docs/model.md §P3, docs/model.md §D4 |
//! | exciting current model | exponential, P ∝ V², Q ∝ V⁸ | docs/model.md §D4 (exponent 6–10 for Q); V² for the core losses of a transformer at no load |
//! | sequence networks | negative: positive-sequence network, generators at X'd, motors at Rs + jX', static loads as impedances; zero: lines R0 = 3R1, X0 = 3X1, B0 = 0.6B1; step-up transformers delta (generator side) – grounded wye; 11–12, 13–12, 19–20 grounded wye – grounded wye; G1 grounded behind X'd; loads ungrounded | docs/model.md §D5 |
//! | fault impedance | 3-phase shunt Zf = j1e-4 pu; 2LG Zf = 0 | docs/model.md §D5 |
//! | loss of synchronism | a generator's rotor angle more than 180° from the centre of inertia (Σ Hδ / Σ H) | brief of the plant issue |
//!
//! `ne39-pai` carries the same machine, exciter and PSS data (so every configuration runs on it too),
//! but 100 % constant-impedance loads and no motors (docs/model.md §D1).
//!
//! # Validation
//! [`Case::validate`] (run by [`load_case`] and [`parse_case`]) rejects, with an error naming the
//! field: duplicate bus numbers, a branch, generator or machine at an unknown bus, zero or negative
//! reactance, a generator without machine data, an islanded network, non-finite numbers, a missing or
//! repeated swing bus, PV buses without a generator, load shares that do not add up to 1, an unknown
//! motor parameter set and physically impossible machine or motor constants.
//!
//! Networks read from PSS/E or MATPOWER files ([`crate::power::import`]) carry no machine data:
//! [`Case::validate_network`] checks only their network tables (docs/cases.md).

//!
//! # Files
//! [`schema`](self) (`schema.rs`: the tables of a case file, as serde reads them), `error.rs` (what
//! can be wrong with one), `load.rs` (the built-in cases, `extends` and parsing) and
//! `validate.rs` (the checks of [`Case::validate`]).

mod error;
mod load;
mod schema;
mod validate;

pub use error::*;
pub use load::*;
pub use schema::*;

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> Case {
        load_case("ne39-paper").expect("built-in case loads")
    }

    #[test]
    fn builtins_load_and_differ_in_loads_and_motors() {
        let pai = load_case("ne39-pai").expect("ne39-pai loads");
        let paper = paper();
        assert_eq!(pai.buses, paper.buses);
        assert_eq!(pai.branches, paper.branches);
        assert_eq!(pai.loads.constant_impedance, 1.0);
        assert_eq!(pai.loads.motor, 0.0);
        assert!(pai.motors.terminal.is_empty());
        assert_eq!(paper.loads.motor, 0.5);
        assert_eq!(paper.motors.terminal.len(), 8);
    }

    #[test]
    fn motor_set_a_derived_constants() {
        // docs/model.md §D3 quotes X' = 0.201 and T'dom = 0.925 s for set (a), the set of the
        // built-in `ne39-paper-a`.
        let case = load_case("ne39-paper-a").expect("built-in case loads");
        assert_eq!(case.motors.parameter_set, "a");
        let p = case.motor_parameters().expect("set a");
        assert!((p.x_prime() - 0.201).abs() < 5e-4, "{}", p.x_prime());
        assert!((p.t_dom(60.0) - 0.925).abs() < 5e-4, "{}", p.t_dom(60.0));
    }

    #[test]
    fn motor_set_cgmes_reproduces_the_loadmotor_constants() {
        // IEC 61970-302 LoadMotor typical values: Ls = 3.2, Lp = 0.15, Tpo = 1 s, Ra = 0, H = 0.4 s;
        // the case file converts them with Xls = Xlr (its comment gives the derivation).
        let case = paper();
        let p = &case.motors.parameter_sets["cgmes"];
        assert!((p.xs() - 3.2).abs() < 1e-9, "{}", p.xs());
        assert!((p.x_prime() - 0.15).abs() < 1e-9, "{}", p.x_prime());
        assert!((p.t_dom(60.0) - 1.0).abs() < 1e-9, "{}", p.t_dom(60.0));
        assert_eq!(p.xls, p.xlr);
        assert_eq!((p.rs, p.hm), (0.0, 0.4));
    }

    #[test]
    fn merge_replaces_scalars_and_arrays_and_merges_tables() {
        let mut base: toml::Table = "a = 1\nl = [1, 2]\n[t]\nx = 1.5\ny = \"k\"\n"
            .parse()
            .unwrap();
        let over: toml::Table = "a = 2.5\nl = [3]\nn = true\n[t]\ny = \"m\"\n"
            .parse()
            .unwrap();
        merge_tables(&mut base, over, "", "over", "base").unwrap();
        let want: toml::Table = "a = 2.5\nl = [3]\nn = true\n[t]\nx = 1.5\ny = \"m\"\n"
            .parse()
            .unwrap();
        assert_eq!(base, want);
        let over: toml::Table = "[t]\nx = [1]\n".parse().unwrap();
        let err = merge_tables(&mut base, over, "", "over", "base").unwrap_err();
        assert!(
            matches!(&err, CaseError::WrongType(w) if w.key == "t.x" && (w.found, w.expected) == ("array", "float")),
            "{err}"
        );
    }

    #[test]
    fn unknown_name_is_reported_with_builtins() {
        let err = load_case("no-such-case").expect_err("must fail");
        let msg = err.to_string();
        assert!(
            msg.contains("ne39-pai") && msg.contains("no-such-case"),
            "{msg}"
        );
    }

    #[test]
    fn nan_in_toml_is_named() {
        let text = builtin_case_text("ne39-pai")
            .expect("built-in")
            .replace("x = 0.0411,", "x = nan,");
        let err = parse_case(&text, "test").expect_err("must fail");
        assert!(
            matches!(&err, CaseError::NonFinite { field } if field == "branches[0].x"),
            "{err}"
        );
    }

    #[test]
    fn malformed_toml_names_origin() {
        let err = parse_case("name = ", "broken.toml").expect_err("must fail");
        assert!(err.to_string().contains("broken.toml"), "{err}");
    }

    #[test]
    fn every_pss_and_governor_kind_parses() {
        let text = builtin_case_text("ne39-paper")
            .expect("built-in")
            .replacen(
                "governor = { kind = \"off\" }",
                "governor = { kind = \"tgov1\", r = 0.05, t1 = 0.5, t2 = 1.0, t3 = 3.0, dt = 0.0, \
                 v_max = 7.5, v_min = 0.0 }",
                1,
            )
            .replacen(
                "pss = { kind = \"none\" }",
                "pss = { kind = \"ieeest\", a1 = 0.0, a2 = 0.0, a3 = 0.0, a4 = 0.0, a5 = 0.0, \
                 a6 = 0.0, t1 = 0.15, t2 = 0.05, t3 = 0.15, t4 = 0.05, t5 = 10.0, t6 = 10.0, \
                 ks = 20.0, ls_min = -0.1, ls_max = 0.1 }",
                1,
            )
            .replacen(
                "pss = { kind = \"none\" }",
                "pss = { kind = \"external\" }",
                1,
            );
        let case = parse_case(&text, "variant").expect("parses");
        assert!(matches!(&case.machines[0].governor, Governor::Tgov1(g) if g.v_max == 7.5));
        // G2 (second entry) and G4 (fourth) had no PSS in the built-in file.
        assert!(matches!(&case.machines[1].pss, Pss::Ieeest(p) if p.ks == 20.0));
        assert_eq!(case.machines[3].pss, Pss::External);
        assert_eq!(case.machines[3].excitation, ExcitationMode::Fixed);
        assert!(
            matches!(&case.machines[2].pss, Pss::LeadLag(p) if p.Kstab == 20.0 && p.Tw == 10.0)
        );
    }

    #[test]
    fn round_trip_through_toml() {
        let case = paper();
        let text = toml::to_string(&case).expect("serialises");
        let again = parse_case(&text, "round trip").expect("parses back");
        assert_eq!(case, again);
    }
}
