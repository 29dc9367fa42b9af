#!/usr/bin/env bash
# The fuzzing campaign (outside CI): every target in turn for its share of a time budget, from the
# checked-in seeds plus what earlier campaigns found (target/fuzz-corpus/<target>/), then each
# target's corpus replayed once with -print_coverage=1 for the coverage table (coverage.py).
#
#   bash fuzz/campaign.sh [HOURS]            (default 1; needs `bash fuzz/run.sh 1` once, for the build)
#   FUZZ_TARGETS="fmu_state case_toml" bash fuzz/campaign.sh 0.5
#
# Shares: the FMI targets get 3 parts each (where the state space is; an execution instantiates an
# FMU and steps the plant: tens to hundreds per second), the two fast parsers (FMU states, design
# JSON: thousands per second) 2 parts, the case TOML, modelDescription and archive targets 1 part.
# Writes target/campaign/<target>.<start time>.log (one per round: a later campaign adds to the
# totals), <target>.cov (the latest replay) and summary.md (the numbers of docs/reliability.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
HOURS="${1:-1}"
TARGETS="${FUZZ_TARGETS:-fmi2_calls fmi3_calls fmu_state case_toml design_json model_description fmu_archive psse_raw psse_dyr matpower_m}"
out="$here/target/x86_64-unknown-linux-gnu/release"
camp="$here/target/campaign"
mkdir -p "$camp"
[ -x "$out/fmi2_calls" ] && [ -d "$here/target/fuzz-fmus/fmi2" ] || {
  echo "campaign: run 'bash fuzz/run.sh 1' first (it builds the targets and unpacks the FMUs)" >&2; exit 2; }
share() { case "$1" in fmi2_calls|fmi3_calls) echo 3 ;; fmu_state|design_json) echo 2 ;; *) echo 1 ;; esac; }
parts=0; for t in $TARGETS; do parts=$((parts + $(share "$t"))); done
total=$(python3 -c "print(int(float('$HOURS') * 3600))")
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1"
for t in $TARGETS; do
  secs=$((total * $(share "$t") / parts))
  mkdir -p "$here/target/fuzz-corpus/$t" "$here/corpus/$t" "$here/target/artifacts/$t"
  echo "campaign: $t for $secs s ($(date -u +%H:%M:%S))"
  log="$camp/$t.$(date -u +%Y%m%dT%H%M%S).log"
  "$out/$t" "$here/target/fuzz-corpus/$t" "$here/corpus/$t" -max_total_time="$secs" \
    -rss_limit_mb=4096 -timeout=60 -print_final_stats=1 \
    -artifact_prefix="$here/target/artifacts/$t/" >"$log" 2>&1 \
    || echo "campaign: $t stopped with a finding: see $log and target/artifacts/$t/"
  # Coverage: replay the whole corpus once; libFuzzer symbolizes the covered and uncovered edges.
  "$out/$t" "$here/target/fuzz-corpus/$t" "$here/corpus/$t" -runs=0 -print_coverage=1 \
    >"$camp/$t.cov" 2>&1 || true
done
python3 "$here/coverage.py" "$camp" $TARGETS | tee "$camp/summary.md"
