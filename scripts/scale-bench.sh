#!/usr/bin/env bash
# Scale benchmark of issue 6: a survey of 10⁵ and 10⁶ stations (a smooth
# build-hold well with a small corkscrew, 7 km), read, computed and written by
# `survey --json`, and `td` on a case using it. Prints wall time and peak
# memory (GNU time). Usage: scripts/scale-bench.sh [work dir]
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-$(mktemp -d)}"
cargo build --release -q -p drillstring-cli
bin="$PWD/target/release/drillstring"
python3 - "$work" <<'PY'
import math, sys
work = sys.argv[1]
for n, tag in ((100_000, "1e5"), (1_000_000, "1e6")):
    with open(f"{work}/s{tag}.csv", "w") as f:
        f.write("md_m,inc_deg,azi_deg\n")
        for k in range(n):
            md = 7000.0 * k / (n - 1)
            inc = 0.0 if md < 1000 else min(85.0, (md - 1000) * 3 / 30) + (0.2 * math.sin((md - 1100) / 7.0) if md > 1100 else 0.0)
            f.write(f"{md:.4f},{inc:.5f},{(30 + 0.002 * md) % 360:.5f}\n")
    with open(f"{work}/case{tag}.toml", "w") as f:
        f.write(f'''title = "scale {tag}"
[well]
survey_file = "s{tag}.csv"
[hole]
sections = [ {{ type = "cased", bottom = "2000 m", diameter = "8.835 in", friction = 0.2 }}, {{ type = "open", bottom = "7000 m", diameter = "8.5 in", friction = 0.25 }} ]
[fluid]
density = "10 ppg"
[[string]]
kind = "bit"
od = "8.5 in"
length = "0.3 m"
[[string]]
kind = "drill_collar"
od = "6.5 in"
id = "2.8 in"
length = "150 m"
[[string]]
kind = "drill_pipe"
od = "5 in"
id = "4.276 in"
joint_length = "9.4 m"
count = 760
weight = "19.5 lb/ft"
grade = "S-135"
tool_joint = {{ od = "6.625 in", id = "2.75 in", length = "0.5 m" }}
[[operations]]
kind = "trip_out"
speed = "0.3 m/s"
[[operations]]
kind = "trip_in"
speed = "0.3 m/s"
[[operations]]
kind = "rotate_off_bottom"
rpm = "120 rpm"
[[operations]]
kind = "rotary_drilling"
wob = "100 kN"
rpm = "120 rpm"
rop = "20 m/h"
bit_torque = "5 kN.m"
''')
PY
for tag in 1e5 1e6; do
  /usr/bin/time -f "survey --json, $tag stations: %e s, %M KiB peak" "$bin" survey "$work/s$tag.csv" --json --out "$work/survey$tag" > "$work/survey$tag.json"
  /usr/bin/time -f "td (table, CSV, JSON, plots), $tag stations: %e s, %M KiB peak" "$bin" td "$work/case$tag.toml" --out "$work/td$tag" > /dev/null
done
