#!/usr/bin/python3
"""Work-precision of issue 7 (docs/performance.md): L1(rho) against wall time for toro1 (run to
t = 0.2, the grid comparison's time), paper32, paper33-mbar and noh, refine 1, 2, 4, ... with the
default options, and first order for comparison; beside them the Athena++ (PLM + HLLC) figures the
issue quotes. Also: the wall time csph needs to reach Athena++'s error, interpolated in log-log
between the bracketing refinements.

wall_s is the summary line's time integration (setup and output excluded), serial. Writes
bench/results/workprecision.csv and docs/figures/workprecision_<scene>.png.
Usage: /usr/bin/python3 bench/workprecision.py [--max-refine 16] [--max-refine-toro1 64] [--repeat 1] [--plot-only]
       [--scenes toro1,paper32] [--configs NAME;NAME] [--out FILE.csv]  (a partial study: CSV only, no plots)
The full study of docs/performance.md: --max-refine 64 --repeat 5."""
import argparse
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests"))
sys.path.insert(0, HERE)
import csphtest as T  # noqa: E402
from accuracy import profile_metrics  # noqa: E402
from benchlib import write_csv  # noqa: E402

SCENES = {"toro1": ["-ts_max_time", "0.2"], "paper32": [], "paper33-mbar": [], "noh": []}
LARGE_STEPS = ["-sph_evolve", "volume", "-ts_type", "ssp", "-ts_ssp_type", "rks3", "-ts_ssp_nstages", "4"]
CONFIGS = {"default": [], "first order, rk/2a": ["-sph_reconstruct", "none", "-ts_type", "rk", "-ts_rk_type", "2a"],
           "default, -sph_cfl 0.6": ["-sph_cfl", "0.6"],  # how far a user's step choice goes (rk 3bs is stable to C ~ 1.5, docs/stability.md)
           # the particle volume evolved with SSP RK3 in 4 stages, steps of 1 and 1.5 forward-Euler bounds (docs/performance.md "Large steps")
           "large steps (C 0.5)": LARGE_STEPS + ["-sph_cfl", "0.5"],
           "large steps (C 0.75)": LARGE_STEPS + ["-sph_cfl", "0.75"]}
VOLUME_WEIGHTED = ("default", "large steps (C 0.5)", "large steps (C 0.75)")  # configs whose volume-weighted L1 is also plotted
# Athena++ figures of issue 7 (one core of this machine): (scene, cells, L1(rho), wall s)
ATHENA = [("toro1", 800, 8.0e-4, 0.05), ("paper32", 1600, 3.5e-3, 0.05)]
CSV_OUT = os.path.join(HERE, "results", "workprecision.csv")
REPEAT_BELOW_S = 2.0  # --repeat: runs shorter than this are repeated, and the fastest time kept
FIG = os.path.join(ROOT, "docs", "figures")


def measure(max_refine, max_refine_toro1, scenes, configs, out, repeat):
    rows = []
    for scene in scenes:
        extra = SCENES[scene]
        top = max_refine_toro1 if scene == "toro1" else max_refine
        for config in configs:
            opts = CONFIGS[config]
            r = 1
            while r <= top:
                args = ["-scene", scene, "-scene_refine", str(r)] + extra + opts
                s, cols, _ = T.run(args, csv_out=True)
                walls = [s["wall_s"]]
                while len(walls) < repeat and s["wall_s"] < REPEAT_BELOW_S:  # the short runs scatter most, and cost least
                    walls.append(T.run(args)[0]["wall_s"])
                s["wall_s"] = min(walls)
                row = {"scene": scene, "config": config, "refine": r, "n": int(s["n"]), "t": s["t"], "l1_rho": s["l1_rho"],
                       "l1v_rho": profile_metrics(cols)["l1v_rho"], "steps": int(s["steps"]), "rhs_evals": int(s["rhs_evals"]), "wall_s": s["wall_s"]}
                rows.append(row)
                print("%-13s %-22s r=%-3d n=%-7d L1rho=%.4e L1v=%.4e wall=%.4f s" % (scene, config, r, row["n"], row["l1_rho"], row["l1v_rho"], row["wall_s"]),
                      flush=True)
                r *= 2
    write_csv(out, rows)
    return rows


def time_to_reach(rows, scene, config, target, key="l1_rho"):
    """Wall time at which the config's L1 reaches target (log-log interpolation), or None."""
    pts = sorted((r["wall_s"], r[key]) for r in rows if r["scene"] == scene and r["config"] == config)
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e0 >= target >= e1 and e0 > e1:
            f = math.log(e0 / target) / math.log(e0 / e1)
            return math.exp(math.log(t0) + f * math.log(t1 / t0))
    return pts[0][0] if pts and pts[0][1] <= target else None


def report(rows):
    print("\nTime to reach the Athena++ error (serial, this machine):")
    have = sorted({r["config"] for r in rows}, key=list(CONFIGS).index)
    for scene, cells, l1, wall in ATHENA:
        for config in have:
            for key in ("l1_rho", "l1v_rho"):
                t = time_to_reach(rows, scene, config, l1, key)
                print("  %-8s L1=%.1e (Athena++ %d cells, %.2f s)  %-22s %-7s: %s" % (
                    scene, l1, cells, wall, config, key, "%.3f s = %.1fx Athena++" % (t, t / wall) if t else "not reached"))
    print("\nFitted slope of log L1(rho) against log wall time (last three refinements):")
    for scene in SCENES:
        for config in have:
            pts = sorted((r["wall_s"], r["l1_rho"]) for r in rows if r["scene"] == scene and r["config"] == config)[-3:]
            if len(pts) >= 2:
                slope = math.log(pts[-1][1] / pts[0][1]) / math.log(pts[-1][0] / pts[0][0])
                print("  %-13s %-22s %.2f" % (scene, config, slope))


def plots(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for scene in SCENES:
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for config, style in zip(CONFIGS, ("o-", "s--", "^:", "d-.", "v-.")):
            pts = sorted((r["wall_s"], r["l1_rho"], r["n"]) for r in rows if r["scene"] == scene and r["config"] == config)
            if not pts:
                continue
            line, = ax.loglog([p[0] for p in pts], [p[1] for p in pts], style, label="csph " + config)
            ax.annotate("n=%d" % pts[-1][2], (pts[-1][0], pts[-1][1]), fontsize=7)
            if config in VOLUME_WEIGHTED:  # the grid code's L1 is a volume integral: the like-for-like norm
                vw = sorted((r["wall_s"], r["l1v_rho"]) for r in rows if r["scene"] == scene and r["config"] == config)
                ax.loglog([p[0] for p in vw], [p[1] for p in vw], style[0] + "-", color=line.get_color(), mfc="none", alpha=0.6, lw=0.8,
                          label="csph %s, volume-weighted" % config)
        for s, cells, l1, wall in ATHENA:
            if s == scene:
                ax.loglog([wall], [l1], "k*", markersize=12, label="Athena++ PLM+HLLC, %d cells" % cells)
        ax.set_xlabel("wall time of the integration [s]")
        ax.set_ylabel("L1(rho): mean over particles, or volume-weighted")
        ax.set_title("%s: error against cost (serial)" % scene)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        path = os.path.join(FIG, "workprecision_%s.png" % scene)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        print("wrote", path)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--max-refine", type=int, default=16)
    ap.add_argument("--max-refine-toro1", type=int, default=64)
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--scenes", default=",".join(SCENES), help="comma-separated")
    ap.add_argument("--configs", default=";".join(CONFIGS), help="semicolon-separated names of CONFIGS")
    ap.add_argument("--out", default=CSV_OUT, help="CSV file (default bench/results/workprecision.csv)")
    ap.add_argument("--repeat", type=int, default=1, help="best of this many runs for every run shorter than %g s" % REPEAT_BELOW_S)
    args = ap.parse_args()
    configs = args.configs.split(";")
    for c in configs:
        if c not in CONFIGS:
            sys.exit("unknown config %r (have: %s)" % (c, "; ".join(CONFIGS)))
    if args.plot_only:
        with open(args.out) as f:
            rows = [{k: (v if k in ("scene", "config") else float(v)) for k, v in r.items()} for r in csv.DictReader(f)]
    else:
        rows = measure(args.max_refine, args.max_refine_toro1, args.scenes.split(","), configs, args.out, args.repeat)
    report(rows)
    if os.path.abspath(args.out) == os.path.abspath(CSV_OUT):
        plots(rows)
