#!/usr/bin/env bash
# Fuzz every target (or the ones named after the options) for SECONDS each (default 600,
# ten minutes), seed SEED (default 1), JOBS targets at a time (default 1), at the lowest
# priority, each under a 4 GiB memory limit.
#   fuzz/run.sh [SECONDS [SEED [JOBS]]] [TARGET...]
# Findings go to fuzz/crashes/TARGET/ and fuzz/slow/TARGET/ (an input that panics, takes
# more than two seconds of CPU time, aborts the process or hangs it past SECONDS + 60); the
# exit status is non-zero if any target found one. Not part of `cargo test` (which replays
# the kept files). Built with overflow checks (an overflow is a panic, as in the tests), in
# its own target folder so the ordinary release build is not rebuilt.
set -u
cd "$(dirname "$0")/.."
seconds=${1:-600}
seed=${2:-1}
jobs=${3:-1}
shift $(($# < 3 ? $# : 3))
targets=${*:-text geojson wkt obj gltf image las shapefile svg methods}
export CARGO_TARGET_DIR=target/fuzz CARGO_PROFILE_RELEASE_OVERFLOW_CHECKS=true
nice -n 19 cargo build --release --example fuzz --features raster,mesh,gis || exit 2
one() {
    target=$1
    (ulimit -v 4194304; exec nice -n 19 timeout $((seconds + 60)) \
        target/fuzz/release/examples/fuzz "$target" "$seconds" "$seed")
    code=$?
    if [ "$code" -gt 1 ] && [ -f "fuzz/last-$target" ]; then
        mkdir -p "fuzz/crashes/$target"
        kept="fuzz/crashes/$target/died-$code-$(cksum < "fuzz/last-$target" | cut -d' ' -f1)"
        cp "fuzz/last-$target" "$kept"
        echo "fuzz $target: the process died (status $code) on $kept"
    fi
    rm -f "fuzz/last-$target"
    [ "$code" -eq 0 ]
}
export -f one
export seconds seed
printf '%s\n' $targets | xargs -P "$jobs" -I{} bash -c 'one {}'
