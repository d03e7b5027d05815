#!/usr/bin/python3
"""Throughput of the RHS (issue 7, docs/performance.md): particle-RHS evaluations per second and
seconds per step against n = 1e3 ... 1e7, for each pair solver, CSPM mode and scheme, serial and on
2 MPI ranks; peak memory per particle (max RSS of the largest rank); the fitted exponent of the
cost per step in n (linear expected).

toro1 scaled to n, its first steps (the default CFL-bounded step; the waves stay near the middle),
`-sph_skip off` where csph has it, so the figure measures the unskipped hot loop. The rate is
n x RHS evaluations / integration wall time, which includes the integrator's vector updates and
the CFL bound of every step. Writes bench/results/throughput.csv and docs/figures/throughput.png.
Usage: /usr/bin/python3 bench/throughput.py [--max-n 1e7] [--ranks 1,2] [--cases default,paper] [--out FILE.csv] [--plot-only]
As run for docs/performance.md: --max-n 1e6 (every case), then --max-n 1e7 --cases "default,first order,paper"
--out bench/results/throughput_1e7.csv, then --plot-only (the figure of both)."""
import argparse
import csv
import math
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

CASES = {
    "default": [],
    "acoustic": ["-sph_riemann", "acoustic"],
    "dukowicz": ["-sph_riemann", "dukowicz"],
    "trrs": ["-sph_riemann", "trrs"],
    "exact": ["-sph_riemann", "exact"],
    "cspm boundary": ["-sph_cspm", "boundary"],
    "muscl": ["-sph_reconstruct", "muscl"],
    "first order": ["-sph_reconstruct", "none"],
    "paper": ["-sph_scheme", "paper"],      # kernel weights, CSPM all
    "contact": ["-sph_scheme", "contact"],  # kernel weights, CSPM off
    "volume": ["-sph_evolve", "volume"],    # the particle volume evolved (docs/method.md)
}
CSV_OUT = os.path.join(HERE, "results", "throughput.csv")


def has_option(name):
    return name in subprocess.run([T.CSPH, "-help"], capture_output=True, text=True).stdout


def measure(max_n, ranks, cases):
    unskipped = ["-sph_skip", "off"] if has_option("-sph_skip") else []
    rows = []
    for P in ranks:
        n = 1000
        while n <= max_n * 1.0001:
            steps = max(10, int(2e6 / n))  # >= 10: the first step also faults in the work vectors' pages
            for name in cases:
                cmd = ["/usr/bin/time", "-v"] + (T.mpiexec(P) if P > 1 else []) + [T.CSPH, "-scene", "toro1", "-scene_refine", "%.6g" % (n / 450.0),
                                                                                    "-ts_max_steps", str(steps),
                                                                                    "-sph_allow_unused"] + unskipped + CASES[name]
                proc = subprocess.run(cmd, capture_output=True, text=True)
                s = T.summary(proc.stdout)
                if not s:
                    sys.exit("csph failed: %s\n%s" % (" ".join(cmd), proc.stdout + proc.stderr))
                rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr).group(1)) * 1024
                rate = s["n"] * s["rhs_evals"] / s["wall_s"]
                row = {"case": name, "ranks": P, "n": int(s["n"]), "steps": int(s["steps"]), "rhs_evals": int(s["rhs_evals"]), "wall_s": s["wall_s"],
                       "particle_rhs_per_s": rate, "per_core": rate / P, "s_per_step": s["wall_s"] / s["steps"], "bytes_per_particle": rss * P / s["n"]}
                rows.append(row)
                print("%-27s P=%d n %9d  %.3e particle-RHS/s (%.3e per core)  %.3e s/step  %6.0f B/particle" % (
                    name, P, row["n"], rate, rate / P, row["s_per_step"], row["bytes_per_particle"]), flush=True)
            n *= 10
    write_csv(CSV_OUT, rows)
    return rows


def exponents(rows):
    """Least-squares slope of log(s/step) against log n for n >= 1e4, per case and rank count."""
    out = {}
    for key in sorted({(r["case"], int(r["ranks"])) for r in rows}):
        pts = [(math.log(r["n"]), math.log(r["s_per_step"])) for r in rows if (r["case"], int(r["ranks"])) == key and r["n"] >= 1e4]
        if len(pts) >= 2:
            mx, my = sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts)
            out[key] = sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
    return out


def plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    colour = {name: plt.cm.tab10(k % 10) for k, name in enumerate(CASES)}  # one colour per case, the line style per rank count
    for key in sorted({(r["case"], int(r["ranks"])) for r in rows}):
        pts = sorted((r["n"], r["per_core"]) for r in rows if (r["case"], int(r["ranks"])) == key)
        ax.semilogx([p[0] for p in pts], [p[1] for p in pts], "o-" if key[1] == 1 else "s--", color=colour.get(key[0]),
                    label="%s, %d rank%s" % (key[0], key[1], "s" * (key[1] > 1)))
    ax.axhline(2e7, color="k", lw=0.8, ls=":", label="target 2e7 per core")
    ax.set_xlabel("particles n")
    ax.set_ylabel("particle-RHS evaluations / s / core")
    ax.set_title("Throughput, -sph_skip off (toro1 scaled, fixed step)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    path = os.path.join(ROOT, "docs", "figures", "throughput.png")
    fig.savefig(path, dpi=110)
    print("wrote", path)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--max-n", type=float, default=1e7)
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--cases", default=",".join(CASES), help="comma-separated names of CASES")
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--out", default=CSV_OUT, help="CSV file (default bench/results/throughput.csv)")
    args = ap.parse_args()
    CSV_OUT = args.out
    if args.plot_only:  # the figure of docs/performance.md: throughput.csv, and n = 1e7 from throughput_1e7.csv
        rows = []
        for path, n_min in ((CSV_OUT, 0), (os.path.join(HERE, "results", "throughput_1e7.csv"), 5e6)):
            if os.path.exists(path):
                with open(path) as f:
                    rows += [r for r in ({k: (v if k == "case" else float(v)) for k, v in r.items()} for r in csv.DictReader(f)) if r["n"] >= n_min]
    else:
        names = args.cases.split(",")
        for name in names:
            if name not in CASES:
                sys.exit("unknown case %s; known: %s" % (name, ", ".join(CASES)))
        rows = measure(args.max_n, [int(p) for p in args.ranks.split(",")], names)
    print("\nFitted exponent of seconds per step in n (n >= 1e4; linear = 1):")
    for (case, P), e in exponents(rows).items():
        print("  %-27s P=%d  %.3f" % (case, P, e))
    plot(rows)
