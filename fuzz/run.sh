#!/usr/bin/env bash
# Bounded fuzz run of gridfmu's FMUs and parsers under AddressSanitizer + LeakSanitizer, on the
# stable toolchain (RUSTC_BOOTSTRAP=1 unlocks -Zsanitizer=address). What CI calls.
#
#   bash fuzz/run.sh [EXECS]        (default 1500; FUZZ_SEED=S picks another seed)
#
# Steps: (1) build the FMUs' cdylib (gridfmu-models without its `design` feature) and fuzz-calls
# with ASan for x86_64-unknown-linux-gnu (--target keeps build scripts and proc-macros
# unsanitized); the CLI crates (clap, plotters, fonts) and faer are not in this build; (2) export
# RobustExcitation.fmu and NewEngland39.fmu around the ASan library with the normal `gridfmu`
# binary (export only packages the library, it never loads it); (3) run fuzz-calls with
# detect_leaks=1.
#
# Runtime linking: rustc links the ASan runtime statically into *executables* only; the cdylib
# keeps its __asan_* references undefined. They resolve at dlopen time against the runtime inside
# the ASan-built fuzz-calls (which exports them), so no LD_PRELOAD is needed. Loading the ASan
# .so into a NON-ASan host fails ("undefined symbol: __asan_..."): these FMUs are for this
# harness only; the shipped ones are built normally.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
EXECS="${1:-1500}"
SEED="${FUZZ_SEED:-1}"
TRIPLE=x86_64-unknown-linux-gnu
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$here/target}"
export RUSTC_BOOTSTRAP=1
export RUSTFLAGS="-Zsanitizer=address"
out="$CARGO_TARGET_DIR/$TRIPLE/release"
fmus="$CARGO_TARGET_DIR/fuzz-fmus"

t0=$(date +%s)
# The export binary, built normally in gridfmu's own workspace and target dir, by the very command
# test.sh uses, so that it is a no-op there (`-p gridfmu --bin gridfmu` resolves the dependencies'
# features for that package alone, and rebuilt the tree).
echo "fuzz: building the gridfmu export binary (normal build)"
(unset RUSTFLAGS RUSTC_BOOTSTRAP CARGO_TARGET_DIR
 cargo build --release --quiet --manifest-path "$root/Cargo.toml")
exporter="$root/target/release/gridfmu"
# One ASan build, in the fuzz workspace: the cdylib and fuzz-calls. (Building gridfmu-models from
# its own workspace into the same target dir as well makes the two workspaces rebuild each
# other's crates every time.)
echo "fuzz: building the FMU library (gridfmu-models cdylib) and fuzz-calls with AddressSanitizer"
cargo build --release --target "$TRIPLE" --manifest-path "$here/Cargo.toml" -p gridfmu-models -p gridfmu-fuzz
t1=$(date +%s)

lib="$out/libgridfmu_models.so"
n_asan=$(nm -D "$lib" | grep -c ' U __asan' || true)
if [ "$n_asan" -eq 0 ]; then
  echo "fuzz: ERROR: $lib is not instrumented by ASan (no __asan_report symbols)" >&2
  exit 1
fi
echo "fuzz: $lib is ASan-instrumented ($n_asan __asan imports)"

rm -rf "$fmus" && mkdir -p "$fmus"
"$exporter" export --library "$lib" \
  --design "$root/data/designs/test-diagonal-7.json" --out "$fmus" --fmi 2,3 >/dev/null
echo "fuzz: exported $(cd "$fmus" && ls *.fmu fmi3/*.fmu | tr '\n' ' ')"

# Proof that ASan watches the FMU library itself: the self-test lies to fmi2SerializeFMUstate about
# a buffer's size; the write inside NewEngland39.so must be reported as a heap-buffer-overflow.
selftest=$(ASAN_OPTIONS=detect_leaks=0 "$out/fuzz-calls" --fmu-dir "$fmus" --asan-selftest 2>&1 || true)
if grep -q "AddressSanitizer: heap-buffer-overflow" <<<"$selftest"; then
  echo "fuzz: ASan self-test: an overflow inside the FMU library is caught"
else
  echo "fuzz: ERROR: ASan self-test: an overflow inside the FMU library went unnoticed" >&2
  exit 1
fi

# LeakSanitizer runs at exit: any leak in the FMU library or the harness fails the run.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1"
status=0
"$out/fuzz-calls" --execs "$EXECS" --seed "$SEED" --fmu-dir "$fmus" \
  --corpus "$here/corpus" --crashes "$here/crashes" --data "$root/data" || status=$?
t2=$(date +%s)
if [ -f "$here/crashes/inflight.bin" ]; then
  keep="$here/crashes/died-$(date +%s).bin"
  mv "$here/crashes/inflight.bin" "$keep"
  echo "fuzz: the process died (abort, ASan or LSan report above) during the input saved as $keep" >&2
  echo "fuzz: replay with: $out/fuzz-calls --replay $keep --fmu-dir $fmus" >&2
  [ "$status" -ne 0 ] || status=1
elif [ "$status" -ne 0 ]; then
  echo "fuzz: fuzz-calls exited with $status (failures above, or a LeakSanitizer report at exit)" >&2
fi
echo "fuzz: build $((t1 - t0)) s, fuzz $((t2 - t1)) s, exit $status"
exit "$status"
