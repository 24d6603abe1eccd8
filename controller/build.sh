#!/usr/bin/env bash
# controller/build.sh: build and package the AttitudeController FMU (FMI 2.0 Co-Simulation).
#
# Usage: controller/build.sh [--test]
#   builds the cdylib (release), writes modelDescription.xml with the crate's own generator
#   (src/bin/attitude-controller-md.rs), and zips target/fmu/AttitudeController.fmu in the
#   HyperSpin repository root. With --test, runs `cargo test` and clippy on the crate first.
#   If validation/.venv exists, the packaged model description is validated with fmpy.
#
# Environment: CARGO_BUILD_JOBS is honoured (set it to 1 on a shared machine). The crate has
# its own target directory, controller/target, so it never contends with the HyperSpin build.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/.." && pwd)"
MODEL_ID="AttitudeController"
FMU_DIR="$ROOT/target/fmu"
STAGE="$FMU_DIR/stage-$MODEL_ID"
FMU="$FMU_DIR/$MODEL_ID.fmu"
export CARGO_TARGET_DIR="$HERE/target"

log() { printf '\033[1m[controller/build.sh]\033[0m %s\n' "$*" >&2; }

cd "$HERE"
OFFLINE=()
[[ "${CARGO_NET_OFFLINE:-}" == "true" ]] || OFFLINE=(--offline)
if [[ "${1:-}" == "--test" ]]; then
    log "cargo test + clippy"
    cargo test "${OFFLINE[@]}" --release
    cargo clippy "${OFFLINE[@]}" --release --all-targets -- -D warnings
fi

log "cargo build --release"
cargo build "${OFFLINE[@]}" --release

case "$(uname -s)-$(uname -m)" in
    Linux-x86_64) PLATFORM=linux64; LIB=libattitude_controller.so; EXT=so ;;
    Darwin-*) PLATFORM=darwin64; LIB=libattitude_controller.dylib; EXT=dylib ;;
    *) echo "unsupported platform $(uname -s)-$(uname -m)" >&2; exit 1 ;;
esac

rm -rf "$STAGE"
mkdir -p "$STAGE/binaries/$PLATFORM" "$FMU_DIR"
cp "$CARGO_TARGET_DIR/release/$LIB" "$STAGE/binaries/$PLATFORM/$MODEL_ID.$EXT"
"$CARGO_TARGET_DIR/release/attitude-controller-md" > "$STAGE/modelDescription.xml"
rm -f "$FMU.tmp"
(cd "$STAGE" && zip -qrX "$FMU.tmp" modelDescription.xml binaries)
mv -f "$FMU.tmp" "$FMU"
rm -rf "$STAGE"

PY="$ROOT/validation/.venv/bin/python"
if [[ -x "$PY" ]]; then
    "$PY" - "$FMU" <<'PYEOF'
import sys
import fmpy
md = fmpy.read_model_description(sys.argv[1], validate=True)
assert md.coSimulation.modelIdentifier == "AttitudeController"
print(f"[controller/build.sh] fmpy: model description valid, {len(md.modelVariables)} variables")
PYEOF
fi
log "wrote $FMU"
