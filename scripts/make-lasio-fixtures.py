"""Writes the LAS fixtures of crates/rigdata/tests/data with the Python
`lasio` package (pip install lasio==0.32), and the values lasio reads back
from them, so that the Rust reader is checked against an independent one.

Run from the repository root: python3 scripts/make-lasio-fixtures.py
"""
import json
import math
import lasio
import numpy as np

out = "crates/rigdata/tests/data"
rng = np.random.default_rng(2026)
n = 240
# A time log at uneven spacing (1 s with jitter), surface channels in field units.
time = np.cumsum(1.0 + 0.3 * rng.random(n))
hookload = 180.0 + 20.0 * np.sin(time / 30.0) + rng.normal(0.0, 1.5, n)
torque = 12.0 + 3.0 * rng.random(n)
rpm = 120.0 + 10.0 * np.sin(time / 7.0)
bit = 9000.0 + time * 0.02
hole = np.full(n, 9010.0)
spp = 3200.0 + 50.0 * rng.random(n)
for column, gaps in ((hookload, [5, 6, 7]), (torque, [100]), (spp, [200, 201])):
    column[gaps] = np.nan

def build(wide):
    las = lasio.LASFile()
    las.well["WELL"] = lasio.HeaderItem("WELL", value="SYNTHETIC-1", descr="well name")
    las.well["COMP"] = lasio.HeaderItem("COMP", value="drillstring tests", descr="company")
    las.well["NULL"] = lasio.HeaderItem("NULL", value=-999.25, descr="null value")
    las.append_curve("TIME", time, unit="s", descr="elapsed time")
    las.append_curve("HKLD", hookload, unit="klbf", descr="hookload")
    las.append_curve("TORQUE", torque, unit="kft.lbf", descr="surface torque")
    las.append_curve("RPM", rpm, unit="rpm", descr="surface rotary speed")
    las.append_curve("BITDEP", bit, unit="ft", descr="bit depth")
    las.append_curve("DMEA", hole, unit="ft", descr="hole depth")
    las.append_curve("SPPA", spp, unit="psi", descr="standpipe pressure")
    if wide:
        # More curves than fit in 80 characters: WRAP YES really wraps.
        las.append_curve("WOBA", 20.0 + rng.random(n), unit="klbf", descr="surface WOB")
        las.append_curve("MFIA", 600.0 + rng.random(n), unit="gpm", descr="flow in")
        las.append_curve("ROPA", 60.0 + rng.random(n), unit="ft/h", descr="rate of penetration")
        las.append_curve("HEAVE", 0.1 * rng.random(n), unit="m", descr="rig heave")
        las.append_curve("BPOS", 30.0 - 0.02 * time, unit="ft", descr="block position")
        las.append_curve("ACTC", np.floor(10.0 * rng.random(n)), unit="", descr="rig activity code")
    return las

values = {}
for name, wrap in (("lasio_unwrapped.las", False), ("lasio_wrapped.las", True)):
    path = f"{out}/{name}"
    with open(path, "w") as f:
        build(wrap).write(f, version=2.0, wrap=wrap, STRT=float(time[0]), STOP=float(time[-1]), STEP=0.0)
    back = lasio.read(path)
    values[name] = {c.mnemonic: [None if math.isnan(v) else float(v) for v in c.data] for c in back.curves}
    values[name]["_units"] = {c.mnemonic: c.unit for c in back.curves}
    values[name]["_wrap"] = str(back.version["WRAP"].value)
with open(f"{out}/lasio_values.json", "w") as f:
    json.dump({"lasio": lasio.__version__, "files": values}, f)
print("lasio", lasio.__version__, "wrote", list(values))
