#!/usr/bin/python3
"""MPI scaling of issue 7 (docs/performance.md): strong scaling at n = 1e6 (1 and 2 ranks: the
speed-up), weak scaling at 1e6 particles per rank, two independent serial runs at once (the speed-up's
ceiling on this machine), and the communication per step read from
PETSc's -log_view (the halo exchange's messages and bytes, all reductions), for the default scheme and the kernel-weight paper
scheme. toro1 scaled to n, its first steps, `-sph_skip off` where csph has it (all particles work).
Writes bench/results/scaling.csv.
Usage: /usr/bin/python3 bench/scaling.py [--n 1e6] [--steps 40] [--ranks 1,2] [--repeat 3]"""
import argparse
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests"))
sys.path.insert(0, HERE)
import csphtest as T  # noqa: E402
from benchlib import write_csv  # noqa: E402
from throughput import has_option  # noqa: E402

CASES = {"default": [], "paper": ["-sph_scheme", "paper"]}  # paper: kernel weights, a wider halo


def logview_total(text, label):
    """The 'Total' column of a -log_view summary row ('MPI Msg Count:' ...; the reductions row has
    only the per-rank 'Max', which is what it counts: collective calls)."""
    m = re.search(r"^%s(.*)$" % re.escape(label), text, re.M)
    values = [float(v) for v in m.group(1).split()] if m else [0.0]
    return values[3] if len(values) >= 4 else values[0]


def halo_traffic(text):
    """Messages and bytes of the halo exchange: the SPHHalo row of -log_view (Mess, AvgLen: totals
    over the ranks)."""
    m = re.search(r"^SPHHalo\s+(.*)$", text, re.M)
    if not m:
        return 0.0, 0.0
    v = [float(x) for x in m.group(1).split()]
    return v[6], v[6] * v[7]


def best_of(repeat, n, P, steps, opts):
    """The run with the smallest wall time of `repeat` (the VM's timings scatter by up to 30%)."""
    return min((run(n, P, steps, opts) for _ in range(repeat)), key=lambda r: r["wall_s"])


def run(n, P, steps, opts):
    cmd = (T.mpiexec(P) if P > 1 else []) + [T.CSPH, "-scene", "toro1", "-scene_refine", "%.6g" % (n / 450.0), "-ts_max_steps", str(steps), "-log_view", "-sph_allow_unused"] + opts
    proc = subprocess.run(cmd, capture_output=True, text=True)
    s = T.summary(proc.stdout)
    if not s:
        sys.exit("csph failed: %s\n%s" % (" ".join(cmd), proc.stdout + proc.stderr))
    messages, message_bytes = halo_traffic(proc.stdout)
    return {"n": int(s["n"]), "ranks": P, "steps": int(s["steps"]), "rhs_evals": int(s["rhs_evals"]), "wall_s": s["wall_s"], "messages": messages,
            "message_bytes": message_bytes, "reductions": logview_total(proc.stdout, "MPI Reductions:")}


def two_at_once(n, steps, opts):
    """Wall times of two independent serial runs started together: how much the two cores slow each
    other down (memory, the VM) with no communication at all, the ceiling of a 2-rank speed-up."""
    cmd = [T.CSPH, "-scene", "toro1", "-scene_refine", "%.6g" % (n / 450.0), "-ts_max_steps", str(steps), "-sph_allow_unused"] + opts
    procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True) for _ in range(2)]
    return [T.summary(p.communicate()[0])["wall_s"] for p in procs]


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=float, default=1e6)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--repeat", type=int, default=3, help="runs per point; the fastest counts")
    args = ap.parse_args()
    unskipped = ["-sph_skip", "off"] if has_option("-sph_skip") else []
    ranks = [int(p) for p in args.ranks.split(",")]
    rows = []
    for name, opts in CASES.items():
        base = None
        for kind in ("strong", "weak"):
            for P in ranks:
                if kind == "weak" and P == 1:
                    continue  # the 1-rank run is the strong series' first
                r = best_of(args.repeat, args.n * (P if kind == "weak" else 1), P, args.steps, unskipped + opts)
                base = base or r
                r.update({"case": name, "kind": kind, "speedup": base["wall_s"] / r["wall_s"] * (P if kind == "weak" else 1),
                          "efficiency": base["wall_s"] / r["wall_s"] / (1 if kind == "weak" else P),
                          "bytes_per_step": r["message_bytes"] / r["steps"], "reductions_per_step": r["reductions"] / r["steps"]})
                rows.append(r)
                print("%-15s %-6s P=%d n=%-9d wall %.3f s  speed-up %.2f  efficiency %.2f  %.0f messages, %.0f bytes, %.1f reductions per step" % (
                    name, kind, P, r["n"], r["wall_s"], r["speedup"], r["efficiency"], r["messages"] / r["steps"], r["bytes_per_step"],
                    r["reductions_per_step"]), flush=True)
        pair = min((two_at_once(args.n, args.steps, unskipped + opts) for _ in range(args.repeat)), key=max)
        print("%-15s two serial runs at once, n=%d each: %.3f s and %.3f s (alone %.3f s): ceiling of the speed-up %.2f" % (
            name, args.n, pair[0], pair[1], base["wall_s"], 2 * base["wall_s"] / max(pair)), flush=True)
    write_csv(os.path.join(HERE, "results", "scaling.csv"), rows)
