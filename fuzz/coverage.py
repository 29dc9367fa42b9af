"""Summarise a fuzzing campaign (campaign.sh): executions, rate and findings per target from
libFuzzer's final stats, and the edge coverage of gridfmu's own code from libFuzzer's
`-print_coverage=1` report (its SanitizerCoverage counters, symbolized).

    python3 fuzz/coverage.py target/campaign fmi2_calls fmu_state ...

Coverage counts the edges of functions whose source is under crates/<crate>/src/ (std and the
dependencies are left out). A function that appears in several copies (each unpacked FMU loads its
own copy of the library; several targets link the same code) counts once: an edge is covered when
some copy covered it, with edges told apart by the source line libFuzzer gives for each uncovered
one (a multiset intersection, so two edges on one line are still two)."""

import re
import sys
from collections import Counter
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
    """{(crate, file, function): (total edges, Counter of uncovered edges by line, or None when the
    function was never entered)} over gridfmu's own functions."""
    funcs = {}
    cur = None
    for raw in report.splitlines():
        line = raw.strip()
        if line.startswith("UNCOVERED_PC:") and cur is not None:
            if cur[1] is not None:
                cur[1][line.split(":", 1)[1].strip()] += 1
            continue
        m = FUNC.match(line)
        cur = None
        if not m:
            continue
        covered, total, func, path = int(m[3]), int(m[4]), m[5], m[6]
        c = CRATE.search(path)
        if not c:
            continue
        cur = [total, None if covered == 0 else Counter()]
        funcs.setdefault((c[1], c[2], func), []).append(cur)
    return funcs


def merge(copies):
    """Covered edges of a function over its copies (loaded libraries, targets): the edges
    uncovered in every copy that entered it, counted by line (a multiset intersection)."""
    total = max(t for t, _ in copies)
    entered = [u for _, u in copies if u is not None]
    if not entered:
        return 0, total
    common = entered[0]
    for u in entered[1:]:
        common = common & u
    return total - sum(common.values()), total


def by_crate(funcs):
    out = {}
    for (crate, _, _), copies in funcs.items():
        c, t = merge(copies)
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
        # One log per round (campaign.sh), in the order they ran.
        rounds = [stats(f.read_text(errors="replace")) for f in sorted(camp.glob(f"{t}.*.log"))]
        execs = sum(r["execs"] or 0 for r in rounds)
        secs = sum((r["execs"] or 0) / r["rate"] for r in rounds if r["rate"])
        last = rounds[-1] if rounds else stats("")
        total_execs += execs
        rate = f"{execs / secs:,.0f}" if secs else "?"
        finding = "yes: see its log" if any(r["finding"] for r in rounds) else "none"
        print(f"| {t} | {execs:,} | {rate} | {last['cov'] or '?'} | {last['corpus'] or '?'} | {finding} |")
        cov_file = camp / f"{t}.cov"
        funcs = coverage(cov_file.read_text(errors="replace")) if cov_file.exists() else {}
        per_target[t] = by_crate(funcs)
        for k, v in funcs.items():
            union.setdefault(k, []).extend(v)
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
    files = {}
    for (crate, path, _), copies in union.items():
        c, t = merge(copies)
        a = files.setdefault(f"crates/{crate}/src/{path}", [0, 0])
        a[0] += c
        a[1] += t
    print("\nPer file, all targets (files with at least 200 edges):\n")
    print("| file | edges covered | of | coverage |")
    print("|---|---:|---:|---:|")
    for f, (c, t) in sorted(files.items()):
        if t >= 200:
            print(f"| `{f}` | {c} | {t} | {pct(c, t)} |")


if __name__ == "__main__":
    main()
