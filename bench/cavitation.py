#!/usr/bin/python3
"""Cavitation figures of docs/stability.md ("Vacuum") and docs/method.md ("Boundaries"): two streams
moving apart (rho 1, p 0.4, gamma 1.4, u = +-2, +-5, +-20, 200 particles, t = 0.15) with
-sph_cavitation split and joined, and split with -sph_evolve volume (split while the faces are apart): split contact solutions, the gap between the innermost particles'
faces against the exact vacuum, where their centres lie; and a vacuum that closes again (a slab at
rest against a wall, p = 1, and one flying off it at u = 10, p = 0.1, towards a second wall): the
resting slab's momentum, exactly t while the two do not interact, and the gap between the faces.
Writes bench/results/cavitation.csv. Usage: /usr/bin/python3 bench/cavitation.py"""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import write_csv  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CSPH = os.environ.get("CSPH", os.path.join(ROOT, "build", "csph"))
G = 1.4


def run(args):
    """csph with args: the summary line's fields and the final state's columns (arrays)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "final.csv")
        out = subprocess.run([CSPH] + args + ["-final_csv", path], capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit("csph failed: %s\n%s" % (" ".join(args), out.stdout[-400:] + out.stderr[-400:]))
        line = [l for l in out.stdout.splitlines() if l.startswith("csph summary:")][0]
        summary = dict(f.split("=", 1) for f in line.split()[2:] if "=" in f)
        with open(path) as f:
            rows = list(csv.DictReader(f))
    cols = {k: np.array([float(r[k]) for r in rows]) for k in ("x", "u", "rho", "m")}
    return summary, cols


def faces_gap(c, k):
    """Gap between particle k's right face and particle k + 1's left face."""
    D = c["m"] / c["rho"]
    return (c["x"][k + 1] - 0.5 * D[k + 1]) - (c["x"][k] + 0.5 * D[k])


rows = []
c0 = np.sqrt(G * 0.4)
MODES = {"split": ["-sph_cavitation", "split"], "joined": ["-sph_cavitation", "joined"],
         "split, volume": ["-sph_cavitation", "split", "-sph_evolve", "volume"]}  # the volume: split while the faces are apart
for u in (2.0, 5.0, 20.0):
    for mode in MODES:
        s, c = run(["-scene_name", "apart", "-scene_regions", "2", "-scene_region0", "0,0.5,100,1,%r,0.4,1.4" % -u,
                    "-scene_region1", "0.5,1,100,1,%r,0.4,1.4" % u, "-scene_bc_left", "free", "-scene_bc_right", "free",
                    "-ts_max_time", "0.15"] + MODES[mode])
        exact = max(0.0, 2 * (u - 2 * c0 / (G - 1)) * 0.15)
        row = {"case": "apart u=+-%g" % u, "mode": mode, "t": 0.15, "rhs_evals": s["rhs_evals"], "split_contacts": s["split_contacts"],
               "l1_rho": s["l1_rho"], "l1_u": s["l1_u"], "faces_gap": "%.4g" % faces_gap(c, 99), "exact_vacuum": "%.4g" % exact,
               "centre_left": "%.4g" % c["x"][99], "centre_right": "%.4g" % c["x"][100], "resting_slab_momentum": ""}
        rows.append(row)
        print("apart u = +-%-4g %-6s: %s of %s evaluations split, L1(rho) %s, faces %s apart (exact vacuum %s), centres %s %s" % (
            u, mode, row["split_contacts"], row["rhs_evals"], row["l1_rho"], row["faces_gap"], row["exact_vacuum"], row["centre_left"], row["centre_right"]))
for t in (0.03, 0.04, 0.05, 0.15):
    for mode in MODES:
        s, c = run(["-scene_name", "closing", "-scene_regions", "2", "-scene_region0", "0,0.5,100,1,0,1,1.4", "-scene_region1", "0.5,1,100,1,10,0.1,1.4",
                    "-scene_bc_left", "wall", "-scene_bc_right", "wall", "-ts_max_time", repr(t)] + MODES[mode])
        P = float((c["m"][:100] * c["u"][:100]).sum())
        row = {"case": "closing", "mode": mode, "t": t, "rhs_evals": s["rhs_evals"], "split_contacts": s["split_contacts"], "l1_rho": "",
               "l1_u": "", "faces_gap": "%.4g" % faces_gap(c, 99), "exact_vacuum": "", "centre_left": "", "centre_right": "",
               "resting_slab_momentum": "%.6g" % P}
        rows.append(row)
        print("closing t = %-4g %-6s: resting slab's momentum %s (t while apart), faces %s apart" % (t, mode, row["resting_slab_momentum"], row["faces_gap"]))
out = os.path.join(ROOT, "bench", "results", "cavitation.csv")
write_csv(out, rows)
print("wrote", out)
