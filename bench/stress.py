#!/usr/bin/python3
"""The stress cases of tests/stress at larger n, and every shipped scene at refine 1 and 16 (too slow
for CI). Writes bench/results/stress.csv (one row per run: case, resolution factor, n, steps,
rejected, exit code, L1, conservation drift, case-specific measure) and prints the table.
Usage: bench/stress.py [--scenes-refine 1,16] [--cases-refine 1,4] [--acoustic-n 200,800] [--only scenes|cases|acoustic]
       [--csph PATH] [--out CSV]"""
import argparse
import csv
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "stress"))
import numpy as np  # noqa: E402
import stresslib as S  # noqa: E402

G = 1.4
FIELDS = ["case", "refine", "n", "exit", "steps", "rejected", "wall_s", "l1_rho", "l1_u", "l1_p", "dmass", "dmomentum", "denergy", "measure"]


def centre_dip(c, x0, rho_star=None):
    x, r = np.array(c["x"]), np.array(c["rho"])
    rs = rho_star if rho_star else np.array(c["rho_exact"])[np.argmin(abs(x - x0))]
    return "centre dip %.1f%% (centre %.4f, rho* %.4f)" % (100 * (1 - r[np.argsort(abs(x - x0))[:2]].mean() / rs), r[np.argsort(abs(x - x0))[:2]].mean(), rs)


def cases(k):
    """(label, args, measure function or None) at k times the CI particle counts."""
    n = lambda v: max(1, int(round(v * k)))  # noqa: E731
    out = []
    for label, pr in (("tube p ratio 1e6", 1e-3), ("tube p ratio 1e10", 1e-7)):
        out.append((label, S.scene("tube", [(-0.5, 0.5, n(200), 1.0, 0.0, 1000.0, G), (0.5, 1.0, n(100), 1.0, 0.0, pr, G)], t=0.012), None))
    for M in (10, 100, 1000):
        p = 1.0 / (G * M * M)
        out.append(("streams Mach %d" % M, S.scene("streams", [(0, 1, n(100), 1.0, 1.0, p, G), (1, 2, n(100), 1.0, -1.0, p, G)], t=0.6),
                    lambda c: centre_dip(c, 1.0)))
    out.append(("noh", ["-scene", "noh", "-scene_refine", repr(0.5 * k)], lambda c: centre_dip(c, 1.0, 4.0)))
    out.append(("expansion into vacuum", S.scene("expand", [(0, 1, n(200), 1.0, 0.0, 1.0, G)], t=0.3), None))
    for u in (2.0, 5.0, 20.0):
        out.append(("streams apart u=+-%g" % u, S.scene("apart", [(0, 0.5, n(100), 1.0, -u, 0.4, G), (0.5, 1, n(100), 1.0, u, 0.4, G)], t=0.15),
                    lambda c: "innermost rho %.4g" % min(c["rho"])))
    out.append(("tube rho 1000 dense high-p | light", S.scene("t1000", [(0, 0.5, n(400), 1000.0, 0.0, 1000.0, G), (0.5, 13.0, n(10), 1.0, 0.0, 1.0, G)], t=0.01), None))
    out.append(("tube rho 1000 light high-p | dense", S.scene("t1000", [(-12.0, 0.5, n(10), 1.0, 0.0, 1000.0, G), (0.5, 1.0, n(400), 1000.0, 0.0, 1.0, G)], t=0.01), None))
    for scheme in ("consistent", "paper", "contact"):
        out.append(("jitter 0.3 equilibrium, %s" % scheme, S.scene("eq", [(0, 1, n(100), 1.0, 0.0, 1.0, G)], bc=("periodic", "periodic"), t=1.0)
                    + ["-scene_jitter", "0.3,1", "-sph_scheme", scheme], lambda c: "max|u| %.3g, max|rho-1| %.3g" % (max(map(abs, c["u"])), max(abs(v - 1) for v in c["rho"]))))
    return out


def amplitude(c, t):
    x, u = np.array(c["x"]), np.array(c["u"])
    M = np.vstack([np.sin(2 * math.pi * (x - t)), np.cos(2 * math.pi * (x - t)), np.ones_like(x)]).T
    a, b, _ = np.linalg.lstsq(M, u, rcond=None)[0]
    return math.hypot(a, b) / 1e-4, math.atan2(b, a)


def row(label, refine, args, measure=None, timeout=3600):
    code, text, s, c, good = S.run(args, timeout=timeout)
    r = {"case": label, "refine": refine, "exit": code}
    for key in ("n", "steps", "rejected", "wall_s", "l1_rho", "l1_u", "l1_p", "dmass", "dmomentum", "denergy"):
        v = s.get(key)
        r[key] = "" if v is None else ("%d" % v if key in ("n", "steps", "rejected") else "%.4g" % v)
    if code == 0 and c and measure:
        r["measure"] = measure(c)
    elif code != 0:
        r["measure"] = ([l for l in text.splitlines() if "csph error" in l] or [text.strip()[-200:]])[-1][:200]
    print("%-40s %6s %6s exit=%s steps=%s rej=%s l1_rho=%s dmom=%s dE=%s wall=%s %s" % (label, refine, r["n"], code, r["steps"], r["rejected"], r["l1_rho"],
                                                                                   r["dmomentum"], r["denergy"], r["wall_s"], r.get("measure", "")), flush=True)
    return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes-refine", default="1,16")
    ap.add_argument("--cases-refine", default="1,4")
    ap.add_argument("--acoustic-n", default="200,800")
    ap.add_argument("--only", default="")
    ap.add_argument("--csph", default=None)
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results", "stress.csv"))
    a = ap.parse_args()
    if a.csph:
        S.T.CSPH = a.csph
    rows = []
    if a.only in ("", "cases"):
        for k in [float(v) for v in a.cases_refine.split(",") if v]:
            for label, args, measure in cases(k):
                rows.append(row(label, k, args, measure))
    if a.only in ("", "acoustic"):
        for n in [int(v) for v in a.acoustic_n.split(",") if v]:
            for t in (1, 10, 100):
                def measure(c, t=t):
                    amp, ph = amplitude(c, t)
                    return "amplitude/A %.4g, phase %.4g rad" % (amp, ph)
                rows.append(row("acoustic t=%d" % t, n / 200, ["-scene", "acoustic", "-scene_refine", repr(n / 200), "-ts_max_time", str(t)], measure))
    if a.only in ("", "scenes"):
        names = sorted(f[:-5] for f in os.listdir(os.path.join(ROOT, "options")) if f.endswith(".opts"))
        for refine in [float(v) for v in a.scenes_refine.split(",") if v]:
            for name in names:
                rows.append(row("scene %s" % name, refine, ["-scene", name, "-scene_refine", repr(refine)]))
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
    print("results: %s" % a.out)


if __name__ == "__main__":
    main()
