#!/usr/bin/env bash
# tools/mutants.sh: mutation testing of gridfmu with cargo-mutants (issue 16, item 4).
#
# Usage:  tools/mutants.sh [BUDGET_MINUTES] [AREA...]
#   BUDGET_MINUTES  wall-time budget for all areas together (default 40). Each area gets an equal
#                   share; an area whose mutants do not fit in its share is measured on a
#                   deterministic sample, shard 0/N of cargo-mutants' round-robin sharding (mutant
#                   i is in the sample if i mod N = 0), N chosen from the mutant count and the
#                   seconds a mutant takes (SECS_PER_MUTANT below, measured on two shared cores).
#                   The score of a sample is a sample: say so when quoting it.
#   AREA            fmi | control | devices (default: all three)
# Environment:
#   OUT        where cargo-mutants writes (default /tmp/w/mutants-<area>; never inside the repo)
#   SHARD_N    force the sample size N (1 = every mutant)
#   RERUN      a previous OUT of the same area: test again only the mutants it missed (exact
#              names, one `--re` each; line numbers must not have moved, so add tests at the end
#              of a file), e.g. after writing tests for them. The previous caught, unviable and
#              timeout ones stay what they were: new tests cannot make a caught mutant missed.
#   CARGO_TARGET_DIR  honoured; default <repo>/target
#
# What runs per mutant (the package's own unit tests only, so a mutant takes seconds):
#   fmi      `cargo test -p gridfmu-fmi` (its unit tests, ~0.1 s; the build re-links gridfmu-host,
#            a dev-dependency)
#   control  `cargo test -p gridfmu-models --lib -- control::` (~7 s in the debug profile)
#   devices  `cargo test -p gridfmu-models --lib -- power::` (the devices' tests and the plant,
#            network and case tests that drive them, ~2 s)
# The root package's integration tests (tests/main.rs, one binary, minutes in debug) are far too
# slow to run per mutant: a mutant they would catch but the unit tests do not counts as missed.
#
# cargo-mutants runs `--in-place` (no copy of the tree or of target/): do not edit the tree while
# this runs, and run it in a clean checkout (it restores each file after its mutant). One job:
# `--in-place` runs one mutant at a time; CARGO_BUILD_JOBS=1 keeps cargo to one job (the machine is
# shared).
set -euo pipefail

BUDGET_MIN=${1:-40}
shift || true
AREAS=("$@")
[ ${#AREAS[@]} -eq 0 ] && AREAS=(fmi control devices)

ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT"
export CARGO_BUILD_JOBS=1
command -v cargo-mutants >/dev/null || { echo "cargo install cargo-mutants --locked" >&2; exit 1; }

per_area_s=$((BUDGET_MIN * 60 / ${#AREAS[@]}))

for area in "${AREAS[@]}"; do
    case "$area" in
    fmi)
        sel=(-p gridfmu-fmi)
        test=(--test-package gridfmu-fmi)
        extra=()
        secs=6
        timeout=20
        ;;
    control)
        sel=(-p gridfmu-models --file 'crates/models/src/control/*.rs')
        test=(--test-package gridfmu-models)
        extra=(-- --lib -- control::)
        secs=14
        timeout=60
        ;;
    devices)
        sel=(-p gridfmu-models --file 'crates/models/src/power/devices/*.rs')
        test=(--test-package gridfmu-models)
        extra=(-- --lib -- power::)
        secs=8
        timeout=30
        ;;
    *)
        echo "unknown area $area (fmi | control | devices)" >&2
        exit 2
        ;;
    esac
    out=${OUT:-/tmp/w/mutants-$area}
    mkdir -p "$out"
    if [ -n "${RERUN:-}" ]; then
        res=()
        while IFS= read -r m; do
            res+=(--re "^$(printf '%s' "$m" | sed 's/[][\\.^$*+?(){}|]/\\&/g')\$")
        done <"$RERUN/mutants.out/missed.txt"
        echo "== $area: again the $((${#res[@]} / 2)) mutants $RERUN missed, output $out"
        start=$(date +%s)
        cargo mutants --in-place "${sel[@]}" "${test[@]}" "${res[@]}" \
            --timeout "$timeout" --minimum-test-timeout "$timeout" \
            --output "$out" "${extra[@]}" || true
        echo "== $area: $(($(date +%s) - start)) s wall"
        for k in caught missed unviable timeout; do
            printf '%-9s %s\n' "$k" "$(wc -l <"$out/mutants.out/$k.txt" 2>/dev/null || echo 0)"
        done
        continue
    fi
    count=$(cargo mutants --in-place --list "${sel[@]}" | wc -l)
    if [ -n "${SHARD_N:-}" ]; then
        n=$SHARD_N
    else
        n=$(((count * secs + per_area_s - 1) / per_area_s))
        [ "$n" -lt 1 ] && n=1
    fi
    echo "== $area: $count mutants, sample shard 0/$n (~$((count / n)) mutants), output $out"
    start=$(date +%s)
    # cargo-mutants exits non-zero when mutants are missed: that is a result, not a failure.
    cargo mutants --in-place "${sel[@]}" "${test[@]}" \
        --shard "0/$n" --sharding round-robin \
        --timeout "$timeout" --minimum-test-timeout "$timeout" \
        --output "$out" "${extra[@]}" || true
    echo "== $area: $(($(date +%s) - start)) s wall"
    for k in caught missed unviable timeout; do
        printf '%-9s %s\n' "$k" "$(wc -l <"$out/mutants.out/$k.txt" 2>/dev/null || echo 0)"
    done
done
