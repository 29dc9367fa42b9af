#!/usr/bin/env bash
# libFuzzer (cargo fuzz) runs of gridfmu's FMUs, parsers and importer under AddressSanitizer +
# LeakSanitizer. What CI calls, and what the campaign (campaign.sh) builds on.
#
#   bash fuzz/run.sh [SECONDS]     every target for SECONDS (default 15) after its regressions
#   FUZZ_TARGETS="fmu_state case_toml" bash fuzz/run.sh 60
#
# Steps: (1) install cargo-fuzz if missing (pinned, from crates.io); (2) `cargo fuzz build -O -a`:
# the targets and the FMUs' cdylib (gridfmu-models, a dependency of the harness, so cargo builds
# its cdylib with the same flags) with ASan, SanitizerCoverage and debug assertions, on the
# stable toolchain (RUSTC_BOOTSTRAP=1 unlocks the -Z flags cargo fuzz passes); (3) export the
# FMI 2.0 and 3.0 FMUs around that library with the normal `gridfmu` binary (export packages the
# library, it never loads it) and unpack them into target/fuzz-fmus/{fmi2,fmi3}/<Name>/; (4) the
# ASan self-test; (5) per target: the kept regression inputs (regressions/<target>/), then
# libFuzzer for SECONDS from the checked-in seed corpus (corpus/<target>/; new inputs go to
# target/fuzz-corpus/<target>/, not into the checkout).
#
# Runtime linking: the cdylib keeps its __asan_* and __sanitizer_cov_* references undefined; they
# resolve at dlopen against the ASan runtime and libFuzzer inside the target executable, which
# exports them (build.rs). The same .so cannot be loaded by a host built without ASan: these FMUs
# are for the fuzz targets only.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
SECONDS_PER_TARGET="${1:-15}"
ALL_TARGETS="fmi2_calls fmi3_calls fmu_state case_toml design_json model_description fmu_archive psse_raw psse_dyr matpower_m"
TARGETS="${FUZZ_TARGETS:-$ALL_TARGETS}"
CARGO_FUZZ_VERSION=0.13.2
TRIPLE=x86_64-unknown-linux-gnu
export RUSTC_BOOTSTRAP=1
target_dir="$here/target"
out="$target_dir/$TRIPLE/release"
fmus="$target_dir/fuzz-fmus"

t0=$(date +%s)
if ! cargo fuzz --version 2>/dev/null | grep -q "$CARGO_FUZZ_VERSION"; then
  echo "fuzz: installing cargo-fuzz $CARGO_FUZZ_VERSION"
  cargo install --locked --quiet cargo-fuzz --version "$CARGO_FUZZ_VERSION"
fi
# The export binary, built normally in gridfmu's own workspace and target dir, by the very
# command test.sh uses, so that it is a no-op there.
echo "fuzz: building the gridfmu export binary (normal build)"
(unset RUSTC_BOOTSTRAP; cargo build --release --quiet --manifest-path "$root/Cargo.toml")
exporter="$root/target/release/gridfmu"
echo "fuzz: building the targets and the FMU library with ASan + SanitizerCoverage (cargo fuzz build -O -a)"
(cd "$root" && cargo fuzz build -O -a --fuzz-dir fuzz)
t1=$(date +%s)

lib="$out/libgridfmu_models.so"
[ -f "$lib" ] || lib="$out/deps/libgridfmu_models.so"
# (nm's output is read whole: `nm | grep -q` under pipefail fails when grep stops reading early.)
imports=$(nm -D "$lib")
for sym in __asan_report __sanitizer_cov_8bit_counters_init; do
  if ! grep -q " U $sym" <<<"$imports"; then
    echo "fuzz: ERROR: $lib is not instrumented ($sym is not imported)" >&2
    exit 1
  fi
done
echo "fuzz: $lib carries ASan and SanitizerCoverage"

rm -rf "$fmus" && mkdir -p "$fmus/packed"
"$exporter" export --library "$lib" \
  --design "$root/data/designs/test-diagonal-7.json" --out "$fmus/packed" --fmi 2,3 >/dev/null
for v in 2 3; do
  src="$fmus/packed"; [ "$v" = 3 ] && src="$fmus/packed/fmi3"
  for f in "$src"/*.fmu; do
    d="$fmus/fmi$v/$(basename "$f" .fmu)"
    mkdir -p "$d" && (cd "$d" && python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall()' "$f")
  done
done
echo "fuzz: unpacked $(cd "$fmus" && ls -d fmi2/* fmi3/* | tr '\n' ' ')"

# Proof that ASan watches the FMU library itself: the self-test lies to fmi2SerializeFMUstate about
# a buffer's size; the write inside the FMU library must be reported as a heap-buffer-overflow.
selftest=$(GRIDFMU_FUZZ_ASAN_SELFTEST=1 ASAN_OPTIONS=detect_leaks=0 "$out/fmi2_calls" -runs=1 2>&1 || true)
if grep -q "AddressSanitizer: heap-buffer-overflow" <<<"$selftest"; then
  echo "fuzz: ASan self-test: an overflow inside the FMU library is caught"
else
  echo "$selftest" | tail -20 >&2
  echo "fuzz: ERROR: ASan self-test: an overflow inside the FMU library went unnoticed" >&2
  exit 1
fi

export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1"
status=0
for t in $TARGETS; do
  mkdir -p "$here/corpus/$t" "$target_dir/fuzz-corpus/$t" "$target_dir/artifacts/$t"
  reg=("$here/regressions/$t"/*)
  if [ -e "${reg[0]}" ]; then
    if ! "$out/$t" "${reg[@]}" >"$target_dir/$t-regressions.log" 2>&1; then
      tail -30 "$target_dir/$t-regressions.log" >&2
      echo "fuzz: $t: a kept regression input fails again (log above)" >&2
      status=1
    else
      echo "fuzz: $t: ${#reg[@]} regression inputs pass"
    fi
  fi
  log="$target_dir/$t.log"
  if "$out/$t" "$target_dir/fuzz-corpus/$t" "$here/corpus/$t" \
      -max_total_time="$SECONDS_PER_TARGET" -rss_limit_mb=4096 -timeout=60 -print_final_stats=1 \
      -artifact_prefix="$target_dir/artifacts/$t/" >"$log" 2>&1; then
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)
    echo "fuzz: $t: $execs executions in ${SECONDS_PER_TARGET} s ($rate/s), ${cov:-cov: ?} edges, no failure"
  else
    tail -40 "$log" >&2
    echo "fuzz: $t: FAILURE (log above; the input is in $target_dir/artifacts/$t/; replay: $out/$t FILE)" >&2
    status=1
  fi
done
t2=$(date +%s)
echo "fuzz: build $((t1 - t0)) s, fuzz $((t2 - t1)) s, exit $status"
exit "$status"
