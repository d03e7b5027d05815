#!/usr/bin/python3
"""The integrator comparison of docs/integrators.md: runs scenes across a list of integrators and
resolutions (default step control: sphcfl, C = 0.3), writes bench/results/integrators.csv
(scene, integrator, refine, n, steps, rhs_evals, rejected, wall_s, l1_rho, l1_u, l1_p, ok) and the
work-precision plot bench/results/integrators.png (L1(rho) against wall time and against RHS
evaluations, one line per integrator over the resolutions, log-log, one row per scene).
Usage: /usr/bin/python3 bench/integrators.py [--scenes paper32,toro1,paper33-mbar] [--refine 0.5,1,2,4]
                                             [--integrators NAME,...]  (names: see INTEGRATORS)
       /usr/bin/python3 bench/integrators.py --plot-only   (redraws the PNG from the CSV)"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
import csphtest as T  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib as B  # noqa: E402

INTEGRATORS = {name: B.INTEGRATORS[name] for name in ['rk/1fe', 'rk/2a', 'rk/3bs', 'rk/4', 'rk/5dp', 'rk/8vr', 'ssp/rks2', 'ssp/rks3', 'ssp/rk104', 'euler', 'arkode/BS3(2)', 'arkode/DP5(4)', 'arkode/SSPRK3', 'arkode/RK4']}
DEFAULT = "rk/2a,rk/3bs,rk/4,rk/5dp,rk/8vr,ssp/rks2,ssp/rks3,ssp/rk104,euler,arkode/BS3(2),arkode/DP5(4),arkode/SSPRK3,arkode/RK4"

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--scenes", default="paper32,toro1,paper33-mbar")
ap.add_argument("--refine", default="0.5,1,2,4")
ap.add_argument("--integrators", default=DEFAULT)
ap.add_argument("--plot-only", action="store_true", help="redraw the PNG from bench/results/integrators.csv")
args = ap.parse_args()
scenes = args.scenes.split(",")
refines = [float(r) for r in args.refine.split(",")]
names = args.integrators.split(",")
B.check_names(names, INTEGRATORS)

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
out = os.path.join(root, "bench", "results", "integrators.csv")
rows = []
for scene in (scenes if not args.plot_only else []):
    for name in names:
        for r in refines:
            # first-order scheme, as measured in docs/integrators.md
            s, _, proc = T.run(["-scene", scene, "-scene_refine", repr(r), "-sph_reconstruct", "none"] + INTEGRATORS[name], expect_fail=True)
            row = {"scene": scene, "integrator": name, "refine": r, "n": s.get("n"), "steps": s.get("steps"), "rhs_evals": s.get("rhs_evals"),
                   "rejected": s.get("rejected"), "wall_s": s.get("wall_s"), "l1_rho": s.get("l1_rho"), "l1_u": s.get("l1_u"), "l1_p": s.get("l1_p"),
                   "ok": proc.returncode == 0}
            rows.append(row)
            if row["ok"]:
                print("%-13s %-14s refine %-4g n %5d steps %6d rhs %7d rej %3d wall %7.3f s  L1 rho %.4e u %.4e p %.4e" % (
                    scene, name, r, row["n"], row["steps"], row["rhs_evals"], row["rejected"], row["wall_s"], row["l1_rho"], row["l1_u"], row["l1_p"]))
            else:
                print("%-13s %-14s refine %-4g FAILED: %s" % (scene, name, r, (proc.stdout + proc.stderr).strip().splitlines()[-1]))
            sys.stdout.flush()

if args.plot_only:
    with open(out) as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        row["ok"] = row["ok"] == "True"
        for k in ("refine", "n", "steps", "rhs_evals", "rejected", "wall_s", "l1_rho", "l1_u", "l1_p"):
            row[k] = float(row[k]) if row[k] not in ("", "None") else None
    scenes = list(dict.fromkeys(row["scene"] for row in rows))
    names = list(dict.fromkeys(row["integrator"] for row in rows))
    refines = sorted(set(row["refine"] for row in rows))
else:
    B.write_csv(out, rows)

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
fig, axes = plt.subplots(len(scenes), 2, figsize=(11, 3.8 * len(scenes)), squeeze=False)
styles = ["o-", "s-", "^-", "v-", "D-", "<-", ">-", "p-", "h-", "*-", "x-", "+-", "d-", "1-"]
colors = [plt.get_cmap("tab20")(k / 19.0) for k in range(20)]
for i, scene in enumerate(scenes):
    for k, name in enumerate(names):
        pts = sorted((row["wall_s"], row["rhs_evals"], row["l1_rho"]) for row in rows
                     if row["scene"] == scene and row["integrator"] == name and row["ok"] and row["l1_rho"])
        if not pts:
            continue
        wall, rhs, l1 = zip(*pts)
        style = dict(color=colors[(2 * k) % 20 if k < 10 else (2 * k + 1) % 20], label=name, ms=4)
        axes[i][0].loglog([max(w, 1e-4) for w in wall], l1, styles[k % len(styles)], **style)
        axes[i][1].loglog(rhs, l1, styles[k % len(styles)], **style)
    axes[i][0].set_xlabel("wall time [s]")
    axes[i][1].set_xlabel("RHS evaluations")
    for ax in axes[i]:
        ax.set_ylabel("L1(rho), %s" % scene)
        ax.grid(True, which="both", alpha=0.3)
    axes[i][0].set_title("%s: work-precision (refine %s)" % (scene, ",".join("%g" % r for r in refines)), fontsize=9)
axes[0][1].legend(fontsize=7, ncol=2)
fig.tight_layout()
png = os.path.join(root, "bench", "results", "integrators.png")
fig.savefig(png + ".tmp.png", dpi=100)
os.replace(png + ".tmp.png", png)
print("wrote", out, "and", png)
