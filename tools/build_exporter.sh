#!/usr/bin/env bash
# Builds the Modelica-to-FMU exporter (rumoca, FMI 2.0/3.0 source FMUs) into a cache outside
# the repository, keyed by rumoca's version, from PyPI (the sdist) and crates.io only.
# Prints the exporter's path. Takes about half an hour on 2 cores; a cached build returns at once.
#   AFTC_CACHE   cache root (default ~/.cache/aftc-cosim)
#   PYTHON       Python with pip, to fetch the sdist (default python3)
#   CARGO_JOBS   parallel compile jobs (default 2)
set -euo pipefail

RUMOCA_VERSION=0.10.2
HERE="$(cd "$(dirname "$0")" && pwd)"
CACHE="${AFTC_CACHE:-$HOME/.cache/aftc-cosim}/rumoca-$RUMOCA_VERSION"
SRC="$CACHE/src"
PROJECT="$CACHE/exporter"
BIN="$CACHE/bin/aftc-rumoca-export"
PYTHON="${PYTHON:-python3}"

fail() { echo "error: tools/build_exporter.sh: $*" >&2; exit 2; }

# What the binary is built from: a change of either rebuilds it.
recipe_hash() {
    { echo "$RUMOCA_VERSION"; cat "$HERE/rumoca_exporter/Cargo.toml.in" \
        "$HERE/rumoca_exporter/src/main.rs"; } | sha256sum | cut -d' ' -f1
}

fetch_sdist() {
    # pip unpacks the sdist, then fails to prepare its metadata (vendor/diffsol is not in the
    # sdist); --no-clean keeps the unpacked tree, which is all this needs.
    local tmp
    tmp="$(mktemp -d)"
    TMPDIR="$tmp" "$PYTHON" -m pip download --no-clean --no-deps --no-binary :all: \
        "rumoca==$RUMOCA_VERSION" -d "$tmp/dl" >"$tmp/pip.log" 2>&1 || true
    local unpacked
    unpacked="$(find "$tmp" -maxdepth 3 -name Cargo.toml -path '*rumoca*' -printf '%h\n' | head -n1)"
    [ -n "$unpacked" ] || fail "pip did not fetch the rumoca $RUMOCA_VERSION sdist from PyPI (log: $tmp/pip.log)"
    rm -rf "$SRC" && mkdir -p "$CACHE" && cp -a "$unpacked" "$SRC"
    rm -rf "$tmp"
    # The sdist's workspace patches diffsol with a vendor/ folder it does not ship: use crates.io's.
    sed -i '/^diffsol = { path = "vendor\/diffsol" }/d' "$SRC/Cargo.toml"
}

write_project() {
    mkdir -p "$PROJECT/src"
    sed "s|@RUMOCA_CRATE@|$SRC/crates/rumoca|" "$HERE/rumoca_exporter/Cargo.toml.in" >"$PROJECT/Cargo.toml"
    cp "$HERE/rumoca_exporter/src/main.rs" "$PROJECT/src/main.rs"
    # Resolve the same dependency versions rumoca $RUMOCA_VERSION was released with.
    [ -f "$PROJECT/Cargo.lock" ] || cp "$SRC/Cargo.lock" "$PROJECT/Cargo.lock"
}

rust_is_recent() {
    local version
    version="$(cargo --version 2>/dev/null | cut -d' ' -f2)"
    [ -n "$version" ] && [ "$(printf '%s\n' 1.85.0 "$version" | sort -V | head -n1)" = 1.85.0 ]
}

build() {
    rust_is_recent || fail "rumoca $RUMOCA_VERSION needs cargo and Rust >= 1.85 (edition 2024); found: $(cargo --version 2>&1 | head -n1)"
    local start=$SECONDS
    nice -n 10 cargo build --release --jobs "${CARGO_JOBS:-2}" \
        --manifest-path "$PROJECT/Cargo.toml" --target-dir "$CACHE/target" >&2
    mkdir -p "$(dirname "$BIN")"
    cp "$CACHE/target/release/aftc-rumoca-export" "$BIN"
    echo "rumoca $RUMOCA_VERSION exporter built in $((SECONDS - start)) s" >&2
}

if [ -x "$BIN" ] && [ "$(cat "$BIN.recipe" 2>/dev/null)" = "$(recipe_hash)" ]; then
    echo "$BIN"
    exit 0
fi
[ -f "$SRC/crates/rumoca/Cargo.toml" ] || fetch_sdist
write_project
build
recipe_hash >"$BIN.recipe"
echo "$BIN"
