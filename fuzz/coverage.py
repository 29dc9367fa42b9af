"""Summarise a fuzzing campaign (campaign.sh): executions, rate and findings per target from
libFuzzer's final stats, and the edge coverage of gridfmu's own code from libFuzzer's
`-print_coverage=1` report (its SanitizerCoverage counters, symbolized).

    python3 fuzz/coverage.py target/campaign fmi2_calls fmu_state ...

Coverage counts the edges of functions whose source is under crates/<crate>/src/ (std and the
dependencies are left out). A function that appears in several loaded copies of the FMU library
(each unpacked FMU loads its own) counts once, with its best copy; "all targets" takes each
function's best over the targets, a lower bound of the union (libFuzzer reports edges per
function, not which ones)."""

import re
import sys
from pathlib import Path

FUNC = re.compile(r"^(FULL|UN)?COVERED_FUNC: hits: (\d+) edges: (\d+)/(\d+) (.*) (\S+?):(\d+)$")
CRATE = re.compile(r"/crates/([a-z0-9_]+)/src/(.*)$")


def stats(log: str):
    def last(key):
        m = re.findall(rf"{key}:\s*(\d+)", log)
        return int(m[-1]) if m else None

    done = re.findall(r"#(\d+)\s+DONE\s+cov: (\d+) ft: (\d+) corp: (\d+)", log)
    crashed = "ERROR: libFuzzer" in log or "==ERROR: AddressSanitizer" in log or "panicked" in log
    return {
        "execs": last("stat::number_of_executed_units"),
        "rate": last("stat::average_exec_per_sec"),
        "seconds": None,
        "cov": int(done[-1][1]) if done else None,
        "corpus": int(done[-1][3]) if done else None,
        "finding": crashed,
    }


def coverage(report: str):
    """{(crate, file, function): (covered, total)} over gridfmu's own functions."""
    best = {}
    for line in report.splitlines():
        m = FUNC.match(line.strip())
        if not m:
            continue
        covered, total, func, path = int(m[3]), int(m[4]), m[5], m[6]
        c = CRATE.search(path)
        if not c:
            continue
        key = (c[1], c[2], func)
        if key not in best or best[key][0] < covered:
            best[key] = (covered, total)
    return best


def by_crate(funcs):
    out = {}
    for (crate, _, _), (c, t) in funcs.items():
        a = out.setdefault(crate, [0, 0, 0, 0])
        a[0] += c
        a[1] += t
        a[2] += 1 if c > 0 else 0
        a[3] += 1
    return out


def pct(a, b):
    return f"{100.0 * a / b:.1f} %" if b else "–"


def main():
    camp = Path(sys.argv[1])
    targets = sys.argv[2:]
    total_execs = 0
    union = {}
    print("| target | executions | per second | final cov (edges, whole binary) | corpus | finding |")
    print("|---|---:|---:|---:|---:|---|")
    per_target = {}
    for t in targets:
        log = (camp / f"{t}.log").read_text(errors="replace") if (camp / f"{t}.log").exists() else ""
        s = stats(log)
        total_execs += s["execs"] or 0
        print(f"| {t} | {s['execs'] or '?':,} | {s['rate'] or '?'} | {s['cov'] or '?'} | {s['corpus'] or '?'} | {'yes: see log' if s['finding'] else 'none'} |"
              .replace("?,", "?"))
        cov_file = camp / f"{t}.cov"
        funcs = coverage(cov_file.read_text(errors="replace")) if cov_file.exists() else {}
        per_target[t] = by_crate(funcs)
        for k, v in funcs.items():
            if k not in union or union[k][0] < v[0]:
                union[k] = v
    print(f"\nTotal: {total_execs:,} executions.\n")
    crates = sorted({c for d in per_target.values() for c in d} | set(by_crate(union)))
    print("Edge coverage of gridfmu's code (edges covered / edges in the functions of the binary it loads):\n")
    print("| target | " + " | ".join(f"crates/{c}" for c in crates) + " |")
    print("|---|" + "---:|" * len(crates))
    for t, d in list(per_target.items()) + [("all targets", by_crate(union))]:
        cells = []
        for c in crates:
            a = d.get(c)
            cells.append(f"{pct(a[0], a[1])} ({a[0]}/{a[1]})" if a else "–")
        print(f"| {t} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
