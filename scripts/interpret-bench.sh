#!/usr/bin/env bash
# Interpretation benchmark of issue 8: a 1 Hz surface log of about 10⁶
# samples (13 bit runs on a 5,000 m well: trips by stands, 2,000 m drilled
# in stands with connections) made by `drillstring synth --runs 13`, then
# `ingest` into SQLite and `interpret`, each on one core (taskset, one
# rayon thread). Prints GNU time's wall clock and peak memory, and the
# interpretation's own time (all its stages: rig state, friction, model
# hookload, WOB/TOB, stick-slip; without reading the database and writing
# the outputs). Usage: scripts/interpret-bench.sh [work dir]
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-$(mktemp -d)}"
cargo build --release -q -p drillstring-cli
bin="$PWD/target/release/drillstring"
case="$PWD/scripts/data/interpret-5000m.toml"
one_core=(env RAYON_NUM_THREADS=1 taskset -c 0)
"$bin" synth "$case" --out "$work" --runs 13
rm -f "$work/bench.sqlite" "$work/bench.sqlite-wal" "$work/bench.sqlite-shm"
/usr/bin/time -f "ingest: %e s wall, %M KB peak" "${one_core[@]}" "$bin" ingest "$work/synthetic.las" --db "$work/bench.sqlite"
/usr/bin/time -f "interpret (with reading, CSV, JSON, plots, storing): %e s wall, %M KB peak" \
    "${one_core[@]}" "$bin" interpret --case "$case" --db "$work/bench.sqlite" --out "$work/out" --units si | grep interpreted
