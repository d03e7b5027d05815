#!/usr/bin/python3
"""Throughput of the RHS: particle-RHS evaluations per second and seconds per step against n, per
pair solver and scheme, serial, with -sph_skip off (the pair loop itself, not what a scene lets it skip); peak
memory per particle (max RSS). Writes
bench/results/throughput.csv. A baseline for the performance issue (docs/performance.md).
Usage: /usr/bin/python3 bench/throughput.py [--max-n 1e6]"""
import argparse
import csv
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
import csphtest as T  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--max-n", type=float, default=1e6)
args = ap.parse_args()

CASES = [("auto", []), ("acoustic", ["-sph_riemann", "acoustic"]), ("dukowicz", ["-sph_riemann", "dukowicz"]),
         ("exact", ["-sph_riemann", "exact"]), ("paper (kernel, CSPM all)", ["-sph_scheme", "paper"])]
rows = []
n = 1000
while n <= args.max_n:
    refine = n / 450.0  # toro1 has 450 particles at refine 1
    steps = max(5, int(2e6 / n))
    for name, opts in CASES:
        cmd = ["/usr/bin/time", "-v", T.CSPH, "-scene", "toro1", "-scene_refine", "%.6g" % refine, "-sph_skip", "off", "-ts_adapt_type", "none", "-ts_dt", "1e-6",
               "-ts_max_steps", str(steps)] + opts
        proc = subprocess.run(cmd, capture_output=True, text=True)
        s = T.summary(proc.stdout)
        rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr).group(1)) * 1024
        rate = s["n"] * s["rhs_evals"] / s["wall_s"]
        rows.append({"case": name, "n": int(s["n"]), "steps": int(s["steps"]), "rhs_evals": int(s["rhs_evals"]), "wall_s": s["wall_s"],
                     "particle_rhs_per_s": rate, "s_per_step": s["wall_s"] / s["steps"], "bytes_per_particle": rss / s["n"]})
        print("%-26s n %8d  %.3e particle-RHS/s  %.3e s/step  %6.0f B/particle" % (name, s["n"], rate, s["wall_s"] / s["steps"], rss / s["n"]))
    n *= 10
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "throughput.csv")
with open(out + ".tmp", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
os.replace(out + ".tmp", out)
print("wrote", out)
