#!/usr/bin/env bash
# Runs every test of gridfmu: formatting and lints, the Rust unit and integration tests, the
# conformance matrices (FMI 2.0 and 3.0), a one-hour soak, a leak check of the FMUs under
# valgrind, a bounded fuzz run under AddressSanitizer, the fmi crate as a third importer, and the
# Python validation with fmpy, libcosim and fmu-manipulation-toolbox (in its own virtual
# environment, created on first use), and the FMUs' win64 binaries under Wine. Needs Rust,
# Python 3 and gcc; installs the rest itself (valgrind, libclang for the fmi crate, libtbb12 for
# ecos, mingw-w64 and Wine, the Rust target x86_64-pc-windows-gnu, the Python wheels) where it can.
set -euo pipefail
cd "$(dirname "$0")"
root=$(pwd)

# What `git status` says now: the tests must leave it so (a clean clone stays clean).
git_before=""
if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git_before=$(git -C "$root" status --porcelain; echo end)
fi

t_start=$(date +%s)
t_step=$t_start
# Each step's header also says how long the previous one took (where CI time goes).
step() {
    local now; now=$(date +%s)
    printf '\n=== %s === (previous step %d s, total %d s)\n' "$*" $((now - t_step)) $((now - t_start))
    t_step=$now
}

step "format and lints"
cargo fmt --check
cargo clippy --all-targets --release -- -D warnings

step "layers: the FMUs' cdylib carries no CLI crate"
if cargo tree -e normal -p gridfmu-models --prefix none | grep -E '^(clap|anyhow|plotters|dejavu|indicatif|rayon|libloading) '; then
    echo "gridfmu-models (the cdylib) depends on a CLI or host crate (above)" >&2
    exit 1
fi
echo "gridfmu-models: none of clap, anyhow, plotters, dejavu, indicatif, rayon, libloading"

step "Rust tests"
# The tests compute designs A and B of the default case once (tests/common) and write their files
# here for the Python validation at the end, which would otherwise compute both again.
designs="$root/target/test-designs"
rm -rf "$designs"
GRIDFMU_DESIGN_DIR="$designs" cargo test --release
cargo build --release   # puts the binary and libgridfmu_models.so in target/release

step "win64: the FMUs' DLL and gridfmu's tools cross-built for x86_64-pc-windows-gnu"
# Debian's mingw-w64 links them; Wine runs them in validation/test_win64.py.
if ! command -v x86_64-w64-mingw32-gcc >/dev/null || ! command -v wine >/dev/null; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
            gcc-mingw-w64-x86-64 wine64) >/dev/null
    else
        echo "needs gcc-mingw-w64-x86-64 and wine64 (Debian packages)" >&2
        exit 1
    fi
fi
rustup target list --installed | grep -qx x86_64-pc-windows-gnu || rustup target add x86_64-pc-windows-gnu
win64="$root/target/x86_64-pc-windows-gnu/release"
cargo build --release --locked --target x86_64-pc-windows-gnu -p gridfmu-models --no-default-features --lib
# The tools drive the FMUs' (release) DLL and compute nothing the comparison depends on: built
# without optimisation (profile wine-tools), in half the time of a release build.
cargo build --profile wine-tools --locked --target x86_64-pc-windows-gnu --bin gridfmu --example conformance --example state_transfer
win64_tools="$root/target/x86_64-pc-windows-gnu/wine-tools"
cargo build --release --example state_transfer
ls -l "$win64/gridfmu_models.dll" "$root/target/release/libgridfmu_models.so"

step "exporting the FMUs for the Python validation"
fmus="$root/target/validation-fmus"
rm -rf "$fmus" && mkdir -p "$fmus"
./target/release/gridfmu export --design data/designs/test-diagonal-7.json --out "$fmus" \
    --platforms linux64,win64 --library "win64=$win64/gridfmu_models.dll" --fmi 2,3
bash tests/fixtures/c_fmu/build_fmu.sh "$fmus" >/dev/null
ls "$fmus"

step "conformance matrix: every function in every state, every FMU of the export"
cargo run --release --quiet --example conformance -- "$fmus" | tail -n 3

step "conformance matrix (FMI 3.0): every function in every state, every FMI 3.0 FMU of the export"
cargo run --release --quiet --example conformance3 -- "$fmus/fmi3" | tail -n 3

step "soak: plant + controller coupled for 1 hour of simulated time with four faults"
cargo run --release --quiet --example soak -- --hours 1

# Valgrind reports any block definitely lost at exit; each cycle takes every instantiate, step,
# state and free path (logging on in every other one), so 1 000 and 10 cycles cover them; memory
# growth over 10 000 cycles is the churn test of tests/fmu_hardening.rs (without valgrind).
step "leak check: instantiate/run/free churn under valgrind (FMI 2.0: 1 000 controller, 10 plant cycles; FMI 3.0: 200, 3)"
if ! command -v valgrind >/dev/null; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        (apt-get update -qq && apt-get install -y -qq valgrind) >/dev/null || true
    fi
fi
if command -v valgrind >/dev/null; then
    cargo build --release --example instance_churn --example instance_churn3
    for spec in RobustExcitation:1000 NewEngland39:10; do
        valgrind --quiet --leak-check=full --errors-for-leak-kinds=definite,indirect \
            --error-exitcode=97 ./target/release/examples/instance_churn "$fmus/${spec%%:*}.fmu" "${spec##*:}"
    done
    for spec in RobustExcitation:200 NewEngland39:3; do
        valgrind --quiet --leak-check=full --errors-for-leak-kinds=definite,indirect \
            --error-exitcode=97 ./target/release/examples/instance_churn3 "$fmus/fmi3/${spec%%:*}.fmu" "${spec##*:}"
    done
else
    echo "valgrind not available: leak check skipped" >&2
fi

step "fuzz: the libFuzzer targets (cargo fuzz, ASan + LeakSanitizer), 10 s each after their regressions"
bash fuzz/run.sh 10

step "third importer: the fmi crate (own workspace; needs libclang, installed if missing)"
bash tests/fmi_crate_importer/run.sh "$fmus/RobustExcitation.fmu"

step "Python validation (fmpy, libcosim, ecos, fmu-manipulation-toolbox)"
# ecospy's engine links Debian's libtbb12 (oneTBB); without it validation/test_engines.py fails.
if ! ldconfig -p 2>/dev/null | grep -q 'libtbb\.so\.12'; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        (apt-get install -y -qq libtbb12 || (apt-get update -qq && apt-get install -y -qq libtbb12)) \
            >/dev/null 2>&1 || true
    fi
fi
venv="$root/.venv"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/pip" install -q --disable-pip-version-check -r validation/requirements.txt
GRIDFMU_BIN="$root/target/release/gridfmu" GRIDFMU_FMU_DIR="$fmus" GRIDFMU_DESIGN_DIR="$designs" \
    GRIDFMU_WIN64_DIR="$win64_tools" "$venv/bin/python" -m pytest validation -q -p no:cacheprovider
step "the work tree is as the tests found it"
if [ -n "$git_before" ]; then
    git_after=$(git -C "$root" status --porcelain; echo end)
    if [ "$git_after" != "$git_before" ]; then
        echo "the tests changed the work tree (git status before, then after):" >&2
        printf '%s\n---\n%s\n' "$git_before" "$git_after" >&2
        exit 1
    fi
    echo "git status: as before the tests"
fi
step "done"
