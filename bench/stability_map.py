#!/usr/bin/python3
"""Stability map of the integrators (docs/stability.md): for each integrator and scene, the
largest -sph_cfl C (relative to the forward-Euler bound; default step control sphcfl, so every step
is at the bound C * SSP * forward-Euler bound) at which the run stays stable, found by bisection.

Stable at C means: csph exits 0 with its summary line, the final CSV is finite, rho > 0, e >= 0,
the particle order is kept (x strictly increasing), and L1(rho) <= 2 * L1(rho) of the same
integrator at C = 0.1. The bisection starts from [0.1, --cfl-max] (0.1 is stable by definition when
its run succeeds; if it does not, 0.05 is tried) and stops when the bracket is <= --resolution.
Bisection assumes that stability is monotone in C; --scan (default on) also runs a grid of C above
the limit and records the largest stable grid point above it (column stable_above_limit), so that
a pocket of stability above the first failure is visible.

A second bisection, from the first limit up, drops the L1 test ("physical only": exit 0, finite,
rho > 0, e >= 0, order kept): columns cfl_max_phys, l1_at_phys, rejected_at_phys, phys_fail_at,
phys_fail_reason, phys_above_limit (largest physical grid point above that limit).

Writes bench/results/stability_map.csv (integrator, scene, cfl_max, l1_at_limit, l1_at_0.1,
rejected_at_limit, then steps_at_limit, fail_at, fail_reason, stable_above_limit and the
physical-only columns) and
docs/figures/stability_map.png (grouped bars: one group per integrator, one colour per scene).
cfl_max equal to --cfl-max means no failure was found up to it (drawn hatched).
Usage: /usr/bin/python3 bench/stability_map.py [--scenes paper32,toro3,noh] [--refine 0.5]
          [--integrators NAME,...] [--cfl-max 4] [--resolution 0.02] [--timeout 120] [--jobs 3]
          [--no-scan] [--plot-only] [--update]
       CSPH=/path/to/csph selects the binary (default build/csph)."""
import argparse
import concurrent.futures
import csv
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
import csphtest as T  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib as B  # noqa: E402

INTEGRATORS = {name: B.INTEGRATORS[name] for name in ['rk/1fe', 'rk/2a', 'rk/3', 'rk/3bs', 'rk/4', 'rk/5dp', 'ssp/rks2', 'ssp/rks3', 'ssp/rk104', 'euler', 'arkode/BS3(2)', 'arkode/SSPRK3', 'arkode/RK4']}
INTEGRATORS.update({
    # the default table with its error control switched off in effect, so that the CFL bound (not
    # rtol = 1e-4) limits the step; -ts_max_steps stops the step-size collapse it can fall into
    # (docs/stability.md) instead of running until the timeout
    "arkode/BS3(2)-tol1": ["-ts_type", "arkode", "-ts_rtol", "1", "-ts_atol", "1", "-ts_max_steps", "20000"],
    # MUSCL (the default pair states; the rows above are first order) with either evolved variable,
    # and the large-step configuration of docs/performance.md (ssp rks3 in 4 stages, SSP coefficient 2)
    "rk/3bs muscl": ["-sph_reconstruct", "muscl"],
    "rk/3bs muscl volume": ["-sph_reconstruct", "muscl", "-sph_evolve", "volume"],
    "ssp/rks3(4) muscl": ["-sph_reconstruct", "muscl", "-ts_type", "ssp", "-ts_ssp_type", "rks3", "-ts_ssp_nstages", "4"],
    "ssp/rks3(4) muscl volume": ["-sph_reconstruct", "muscl", "-sph_evolve", "volume", "-ts_type", "ssp", "-ts_ssp_type", "rks3",
                                 "-ts_ssp_nstages", "4"],
})
DEFAULT = ",".join(INTEGRATORS)
FIELDS = ["integrator", "scene", "cfl_max", "l1_at_limit", "l1_at_0.1", "rejected_at_limit",
          "steps_at_limit", "fail_at", "fail_reason", "stable_above_limit",
          "cfl_max_phys", "l1_at_phys", "rejected_at_phys", "phys_fail_at", "phys_fail_reason", "phys_above_limit"]

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--scenes", default="paper32,toro3,noh")
ap.add_argument("--refine", default="0.5")
ap.add_argument("--integrators", default=DEFAULT)
ap.add_argument("--cfl-max", type=float, default=4.0)
ap.add_argument("--resolution", type=float, default=0.02)
ap.add_argument("--timeout", type=float, default=60.0, help="per run, seconds (a timeout counts as unstable)")
ap.add_argument("--jobs", type=int, default=3, help="(integrator, scene) pairs run in parallel")
ap.add_argument("--no-scan", action="store_true", help="skip the grid scan above the limit")
ap.add_argument("--scan-step", type=float, default=0.25)
ap.add_argument("--plot-only", action="store_true", help="redraw the PNG from bench/results/stability_map.csv")
ap.add_argument("--update", action="store_true", help="keep the other rows of the existing CSV, replace (or add) the ones computed now")
args = ap.parse_args()
scenes = args.scenes.split(",")
names = args.integrators.split(",")
B.check_names(names, INTEGRATORS)

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
out = os.path.join(root, "bench", "results", "stability_map.csv")
png = os.path.join(root, "docs", "figures", "stability_map.png")


_memo = {}


def run(name, scene, cfl):
    """One run at -sph_cfl cfl; returns (stable-before-L1-test, reason, summary dict)."""
    key = (name, scene, "%.6g" % cfl)
    if key not in _memo:
        _memo[key] = run_uncached(name, scene, cfl)
    return _memo[key]


def run_uncached(name, scene, cfl):
    # first-order scheme, as measured in docs/stability.md
    cmd = [T.CSPH, "-scene", scene, "-scene_refine", args.refine, "-sph_cfl", "%.6g" % cfl, "-sph_reconstruct", "none"] + INTEGRATORS[name]
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "final.csv")
        try:
            proc = subprocess.run(cmd + ["-final_csv", path], capture_output=True, text=True, timeout=args.timeout)
        except subprocess.TimeoutExpired:
            return False, "timeout", {}
        s = T.summary(proc.stdout)
        t_final = None
        for line in proc.stdout.splitlines():
            if line.startswith("csph config:"):
                t_final = float(line.split("t_final=")[1].split()[0])
        if proc.returncode != 0 or not s:
            lines = (proc.stdout + proc.stderr).strip().splitlines()
            msg = lines[-1] if lines else "exit %d" % proc.returncode
            return False, "exit %d: %s" % (proc.returncode, msg[:160]), s
        if t_final is None or s.get("t") is None or abs(s["t"] - t_final) > 1e-6 * t_final:
            return False, "stopped at t = %s before t_final = %s (steps %s)" % (s.get("t"), t_final, s.get("steps")), s
        if not os.path.exists(path):
            return False, "no final CSV", s
        with open(path) as f:
            rows = list(csv.reader(f))
    cols = {k: [float(r[i]) for r in rows[1:]] for i, k in enumerate(rows[0])}
    if not all(math.isfinite(v) for c in cols.values() for v in c):
        return False, "non-finite value in the final CSV", s
    if min(cols["rho"]) <= 0:
        return False, "rho <= 0 (min %.3g)" % min(cols["rho"]), s
    if min(cols["e"]) < 0:
        return False, "e < 0 (min %.3g)" % min(cols["e"]), s
    x = cols["x"]
    if any(b <= a for a, b in zip(x, x[1:])):
        return False, "particle order lost", s
    if s.get("l1_rho") is None or not math.isfinite(s["l1_rho"]):
        return False, "no L1(rho)", s
    return True, "", s


def stable(name, scene, cfl, l1_ref):
    ok, why, s = run(name, scene, cfl)
    if ok and s["l1_rho"] > 2 * l1_ref:
        ok, why = False, "L1(rho) %.3e > 2 x %.3e" % (s["l1_rho"], l1_ref)
    return ok, why, s


def bisect(name, scene, l1_ref, lo, slo, test, log, tag):
    """Largest stable C by bisection from [lo, --cfl-max] (lo known stable, summary slo).
    Returns (lo, summary at lo, first failing C or None, its reason)."""
    hi = args.cfl_max
    okh, why_hi, sh = test(name, scene, hi, l1_ref)
    log.append("%s C=%g %s %s" % (tag, hi, "stable" if okh else "unstable:", why_hi))
    if okh:
        return hi, sh, None, ""
    while hi - lo > args.resolution:
        mid = 0.5 * (lo + hi)
        okm, whym, sm = test(name, scene, mid, l1_ref)
        log.append("%s C=%.4f %s %s" % (tag, mid, "stable" if okm else "unstable:", whym))
        if okm:
            lo, slo = mid, sm
        else:
            hi, why_hi = mid, whym
    return lo, slo, hi, why_hi


def one(name, scene):
    log = []
    row = {"integrator": name, "scene": scene}
    ok, why, s = run(name, scene, 0.1)
    if ok:
        l1_ref, lo, slo = s["l1_rho"], 0.1, s
        row["l1_at_0.1"] = l1_ref
    else:
        log.append("C=0.1 unstable: %s" % why)
        ok05, why05, s05 = run(name, scene, 0.05)
        if not ok05:  # nothing is stable
            row.update({"fail_at": 0.05, "fail_reason": why05, "phys_fail_at": 0.05})
            return row, log
        l1_ref, lo, slo = s05["l1_rho"], 0.05, s05
    c, sc, hi, why_hi = bisect(name, scene, l1_ref, lo, slo, stable, log, "L1+phys")
    row.update({"cfl_max": c, "l1_at_limit": sc.get("l1_rho"), "rejected_at_limit": sc.get("rejected"),
                "steps_at_limit": sc.get("steps"), "fail_at": hi, "fail_reason": why_hi})
    # the same without the L1 test: runs to the end with a physical final state
    if hi is None:
        cp, sp, hip, whyp = c, sc, None, ""
    else:
        cp, sp, hip, whyp = bisect(name, scene, l1_ref, c, sc, lambda *a: run(*a[:3]), log, "phys")
    row.update({"cfl_max_phys": cp, "l1_at_phys": sp.get("l1_rho"), "rejected_at_phys": sp.get("rejected"),
                "phys_fail_at": hip, "phys_fail_reason": whyp})
    if not args.no_scan:
        grid = [args.scan_step * k for k in range(1, int(round(args.cfl_max / args.scan_step)) + 1)]
        above, above_p = None, None
        for cg in grid:
            if (hi is None or cg <= hi) and (hip is None or cg <= hip):
                continue
            okc, whyc, sg = run(name, scene, cg)
            if okc and hip is not None and cg > hip:
                above_p = cg
                log.append("scan C=%g physical (above the physical limit), L1 %.3e, rejected %s" % (cg, sg["l1_rho"], sg.get("rejected")))
            if okc and sg["l1_rho"] <= 2 * l1_ref and hi is not None and cg > hi:
                above = cg
                log.append("scan C=%g stable (above the bisection limit)" % cg)
        row["stable_above_limit"], row["phys_above_limit"] = above, above_p
    return row, log


rows = []
if not args.plot_only:
    print("csph: %s; refine %s; C in [0.05, %g], resolution %g, timeout %g s" % (T.CSPH, args.refine, args.cfl_max, args.resolution, args.timeout))
    pairs = [(n, sc) for n in names for sc in scenes]
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        futs = {ex.submit(one, n, sc): (n, sc) for n, sc in pairs}
        done = {}
        for fut in concurrent.futures.as_completed(futs):
            row, log = fut.result()
            done[futs[fut]] = row
            print("%-14s %-8s cfl_max %-7s rejected %-5s L1 %s (at 0.1: %s)  first failure at %s: %s%s" % (
                row["integrator"], row["scene"], "%.4f" % row["cfl_max"] if row.get("cfl_max") is not None else "none",
                row.get("rejected_at_limit"), row.get("l1_at_limit"), row.get("l1_at_0.1"), row.get("fail_at"), row.get("fail_reason"),
                "; stable again at %g" % row["stable_above_limit"] if row.get("stable_above_limit") else ""))
            print("%-14s %-8s physical-only limit %s rejected %s L1 %s; first failure at %s: %s%s" % (
                "", "", row.get("cfl_max_phys"), row.get("rejected_at_phys"), row.get("l1_at_phys"), row.get("phys_fail_at"),
                row.get("phys_fail_reason"), "; physical again at %g" % row["phys_above_limit"] if row.get("phys_above_limit") else ""))
            for line in log:
                print("    " + line)
            sys.stdout.flush()
    rows = [done[p] for p in pairs]
    if args.update and os.path.exists(out):
        with open(out) as f:
            old = list(csv.DictReader(f))
        order = list(dict.fromkeys([r["integrator"] for r in old] + names))
        sc_order = list(dict.fromkeys([r["scene"] for r in old] + scenes))
        merged = {(r["integrator"], r["scene"]): r for r in old}
        merged.update({(r["integrator"], r["scene"]): r for r in rows})
        rows = [merged[(n, sc)] for n in order for sc in sc_order if (n, sc) in merged]
    with open(out + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for row in rows:
            w.writerow({k: ("" if row.get(k) in (None, "None") else ("%.6g" % row[k] if isinstance(row[k], float) else row[k])) for k in FIELDS})
    os.replace(out + ".tmp", out)
else:
    with open(out) as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for k in FIELDS[2:]:
            if k.endswith("reason"):
                continue
            row[k] = float(row[k]) if row[k] not in ("", "None") else None
    scenes = list(dict.fromkeys(row["scene"] for row in rows))
    names = list(dict.fromkeys(row["integrator"] for row in rows))

for row in rows:
    for k in FIELDS[2:]:
        if not k.endswith("reason") and isinstance(row.get(k), str):
            row[k] = float(row[k]) if row[k] not in ("", "None") else None
scenes = list(dict.fromkeys(row["scene"] for row in rows))
names = list(dict.fromkeys(row["integrator"] for row in rows))

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
by = {(row["integrator"], row["scene"]): row for row in rows}
fig, ax = plt.subplots(figsize=(12, 4.6))
width = 0.8 / len(scenes)
colors = plt.get_cmap("tab10")
for j, scene in enumerate(scenes):
    for i, name in enumerate(names):
        row = by.get((name, scene))
        if row is None or row["cfl_max"] is None:
            continue
        capped = row["fail_at"] is None
        xpos = i + (j - (len(scenes) - 1) / 2) * width
        ax.bar(xpos, row["cfl_max"], width, color=colors(j), edgecolor="k", linewidth=0.5,
               hatch="//" if capped else None, label=scene if i == 0 else None)
        if row["rejected_at_limit"]:
            ax.text(xpos, row["cfl_max"] + 0.03, "r%d" % row["rejected_at_limit"], ha="center", va="bottom", fontsize=6, rotation=90)
        if row.get("cfl_max_phys") is not None:
            ax.plot([xpos], [row["cfl_max_phys"]], "k_", ms=7, mew=1.2, label="physical only (no L1 test)" if (i, j) == (0, 0) else None)
        if row.get("stable_above_limit"):
            ax.plot([xpos], [row["stable_above_limit"]], "k^", ms=4)
        if row.get("phys_above_limit"):
            ax.plot([xpos], [row["phys_above_limit"]], "kv", ms=4, mfc="none")
ax.axhline(1.0, color="grey", lw=0.8, ls="--")
ax.set_xticks(range(len(names)))
ax.set_xticklabels(names, rotation=30, ha="right", fontsize=8)
ax.set_ylabel("largest stable -sph_cfl (x forward-Euler bound)")
ax.set_title("Stability map (refine %s, sphcfl, bisection to %g; bar: stable with L1(rho) <= 2 x L1 at C = 0.1; -: runs with a physical state, no L1 test;\n"
             "hatched: no failure up to %g; rN: N rejected steps at the limit; ^ / open v: stable / physical grid point above the limit (non-monotone))" % (
    args.refine, args.resolution, args.cfl_max), fontsize=8)
ax.grid(True, axis="y", alpha=0.3)
ax.set_ylim(0, args.cfl_max * 1.12)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(png + ".tmp.png", dpi=110)
os.replace(png + ".tmp.png", png)
print("wrote", out, "and", png)
