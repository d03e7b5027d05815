#!/usr/bin/python3
"""Why paper32 stays short of Athena++ (docs/performance.md, issue 7): where the volume-weighted
L1(rho) of the default sits at n = 1500, particle by particle (the particle inside each shock, the two
ahead of it, the free-surface fans, the foot of their heads, the wall-heating pair, the spike beside
it, the rest of the plateaus); which particle sets the CFL bound D/(c + max|v_i - v_j|) at the end;
and the step choices that were tried: steps at n = 1000, L1v(rho) at n = 4000, L1(rho) at n = 16000;
how large the time error is (L1v(rho) of rk 3bs against C at n = 1500 and 8000, C = 0.5 at n = 16000
and 32000, C = 0.8 and 1.0 near the target error, rk 2a at n = 1500,
and where C = 0.6 adds error at n = 16000). Writes bench/results/paper32_budget.csv.
Usage: /usr/bin/python3 bench/paper32_budget.py [--no-configs]   (about 3 minutes)"""
import argparse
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

CSV_OUT = os.path.join(HERE, "results", "paper32_budget.csv")
SSP = ["-ts_type", "ssp", "-ts_ssp_type", "rks3", "-ts_ssp_nstages"]
CONFIGS = {"default (rk 3bs, C = 0.3)": [], "-sph_cfl 0.6": ["-sph_cfl", "0.6"], "ssp rks3, 4 stages": SSP + ["4"],
           "ssp rks3, 9 stages": SSP + ["9"], "ssp rks3, 16 stages": SSP + ["16"]}
GAMMA = 1.4


def budget(cols):
    """Shares of the volume-weighted L1(rho) by feature (both halves of the symmetric collision)."""
    rho, ex, m, x = cols["rho"], cols["rho_exact"], cols["m"], cols["x"]
    n = len(rho)
    w = [m[i] / rho[i] * abs(rho[i] - ex[i]) for i in range(n)]
    total = sum(w)
    plateau = [i for i in range(n) if ex[i] > 5]
    first, last = plateau[0], plateau[-1]  # the plateau's ends: the shocks are just outside
    centre = sorted(range(n), key=lambda i: abs(x[i] - 0.5 * (x[0] + x[-1])))[:2]
    spike = [min(centre) - 1, max(centre) + 1]
    fans = [i for i in range(n) if ex[i] < 0.999]
    fan_left, fan_right = max(i for i in fans if i < first), min(i for i in fans if i > last)
    groups = {
        "particle inside each shock": [first - 1, last + 1],
        "two particles ahead of each shock": [first - 2, first - 3, last + 2, last + 3],
        "free-surface fans": fans,
        "end particles (in the fans)": [0, n - 1],
        "foot of the fan heads (10 particles)": list(range(fan_left + 1, fan_left + 11)) + list(range(fan_right - 10, fan_right)),
        "wall-heating pair": centre,
        "spike beside it": spike,
    }
    counted = set(i for k, g in groups.items() if k != "end particles (in the fans)" for i in g)
    groups["rest (mostly the plateaus)"] = [i for i in range(n) if i not in counted]
    out = {k: sum(w[i] for i in g) / total for k, g in groups.items()}
    return out, total / sum(m[i] / rho[i] for i in range(n)), (first - 1, rho[first - 1], ex[first - 1]), (centre, [rho[i] for i in centre])


def limiting_particle(cols):
    """The particle with the smallest D / (c + max|v_i - v_j|) at the end, and the plateau's median."""
    rho, u, p, m = cols["rho"], cols["u"], cols["p"], cols["m"]
    n = len(rho)
    bound = []
    for i in range(n):
        dv = max(abs(u[i] - u[j]) for j in (i - 1, i + 1) if 0 <= j < n)
        c = math.sqrt(GAMMA * p[i] / rho[i])
        bound.append((m[i] / rho[i] / (c + dv), i, m[i] / rho[i], c, dv, rho[i]))
    plateau = sorted(b[0] for b in bound if cols["rho_exact"][b[1]] > 5)
    return min(bound), plateau[len(plateau) // 2]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-configs", action="store_true", help="the budget and the CFL bound only")
    args = ap.parse_args()
    rows = []
    s, cols, _ = T.run(["-scene", "paper32", "-scene_refine", "1.5"], csv_out=True)
    shares, l1v, shock, centre = budget(cols)
    print("paper32 n = %d (default): L1v(rho) %.3e in %d steps; shares of the volume-weighted L1:" % (s["n"], l1v, s["steps"]))
    for k, v in shares.items():
        print("  %-40s %5.1f%%" % (k, 100 * v))
        rows.append({"part": "budget", "item": k, "value": v})
    print("  the particle inside the left shock: #%d, rho %.3f where the exact value at its centre is %.3f" % shock)
    print("  the wall-heating pair #%s: rho %s (plateau 5.859)" % (centre[0], ", ".join("%.3f" % r for r in centre[1])))
    (b, i, D, c, dv, r), plateau = limiting_particle(cols)
    D0 = 0.1 / s["n"]
    print("CFL bound at the end: particle #%d, D = D0/%.2f, c = %.3f, max|dv| = %.3f, rho = %.3f: D/(c + dv) = %.3e; plateau median %.3e"
          % (i, D0 / D, c, dv, r, b, plateau))
    rows += [{"part": "cfl", "item": "limiting D/(c+dv)", "value": b}, {"part": "cfl", "item": "plateau median D/(c+dv)", "value": plateau},
             {"part": "cfl", "item": "limiting compression D0/D", "value": D0 / D}]
    if not args.no_configs:
        print("\nStep choices: steps at n = 1000, L1v(rho) at n = 4000, L1(rho) at n = 16000")
        for name, opts in CONFIGS.items():
            s1, _, _ = T.run(["-scene", "paper32"] + opts)
            _, c4, _ = T.run(["-scene", "paper32", "-scene_refine", "4"] + opts, csv_out=True)
            s16, _, _ = T.run(["-scene", "paper32", "-scene_refine", "16"] + opts)
            l1v4 = profile_metrics(c4)["l1v_rho"]
            print("  %-28s %6d  %.3e  %.3e" % (name, s1["steps"], l1v4, s16["l1_rho"]), flush=True)
            rows += [{"part": name, "item": "steps n=1000", "value": s1["steps"]}, {"part": name, "item": "L1v n=4000", "value": l1v4},
                     {"part": name, "item": "L1 n=16000", "value": s16["l1_rho"]}]
        rows += time_error()
    write_csv(CSV_OUT, rows)
    print("wrote", CSV_OUT)


def time_error():
    """L1v(rho) against the CFL number: is the default's error spatial, and what a larger step adds."""
    rows = []
    print("\nTime error: L1v(rho) at n = 1500 against C (rk 3bs; rk 2a at C = 0.3 and 0.05)")
    for ts, cfl in [("3bs", c) for c in (0.03, 0.1, 0.2, 0.3, 0.5)] + [("2a", 0.3), ("2a", 0.05)]:
        s, cols, _ = T.run(["-scene", "paper32", "-scene_refine", "1.5", "-ts_rk_type", ts, "-sph_cfl", repr(cfl)], csv_out=True)
        l1v = profile_metrics(cols)["l1v_rho"]
        print("  rk %-3s C = %-4g steps %6d  L1v %.4e" % (ts, cfl, s["steps"], l1v))
        rows.append({"part": "time error n=1500", "item": "rk %s C=%g L1v" % (ts, cfl), "value": l1v})
    for cfl in (0.3, 0.5):
        s, cols, _ = T.run(["-scene", "paper32", "-scene_refine", "8", "-sph_cfl", repr(cfl)], csv_out=True)
        l1v = profile_metrics(cols)["l1v_rho"]
        print("  n = 8000, C = %g: steps %d  L1v %.4e" % (cfl, s["steps"], l1v))
        rows += [{"part": "time error n=8000", "item": "C=%g L1v" % cfl, "value": l1v}, {"part": "time error n=8000", "item": "C=%g steps" % cfl, "value": s["steps"]}]
    for refine in (16, 32):  # C = 0.5 at high resolution (the default's figures: bench/results/workprecision.csv)
        s, cols, _ = T.run(["-scene", "paper32", "-scene_refine", str(refine), "-sph_cfl", "0.5"], csv_out=True)
        l1v = profile_metrics(cols)["l1v_rho"]
        print("  n = %d, C = 0.5: steps %d  L1v %.4e  L1 %.4e" % (s["n"], s["steps"], l1v, s["l1_rho"]))
        rows += [{"part": "time error n=%d" % s["n"], "item": "C=0.5 L1v", "value": l1v}, {"part": "time error n=%d" % s["n"], "item": "C=0.5 L1", "value": s["l1_rho"]}]
    print("Larger steps near the target error (L1v 3.5e-3): n = 1000, 1500, 2000")
    for cfl in (0.8, 1.0):
        for refine in (1, 1.5, 2):
            s, cols, _ = T.run(["-scene", "paper32", "-scene_refine", repr(refine), "-sph_cfl", repr(cfl)], csv_out=True)
            l1v = profile_metrics(cols)["l1v_rho"]
            print("  C = %g, n = %d: steps %d  L1v %.4e  wall %.4f s" % (cfl, s["n"], s["steps"], l1v, s["wall_s"]))
            rows.append({"part": "large steps C=%g" % cfl, "item": "L1v n=%d" % s["n"], "value": l1v})
    print("n = 16000: contributions to L1v(rho) (share x L1v, both halves)")
    parts = {"shocks (inside and two ahead)": ("particle inside each shock", "two particles ahead of each shock"), "fans": ("free-surface fans",),
             "wall-heating pair and spike": ("wall-heating pair", "spike beside it"), "rest (the plateaus)": ("rest (mostly the plateaus)",)}
    for cfl in (0.3, 0.6):
        _, cols, _ = T.run(["-scene", "paper32", "-scene_refine", "16", "-sph_cfl", repr(cfl)], csv_out=True)
        shares, l1v, _, _ = budget(cols)
        line = ", ".join("%s %.2e" % (k, l1v * sum(shares[g] for g in groups)) for k, groups in parts.items())
        print("  C = %g: L1v %.3e: %s" % (cfl, l1v, line))
        rows += [{"part": "n=16000 C=%g" % cfl, "item": k, "value": l1v * sum(shares[g] for g in groups)} for k, groups in parts.items()]
    return rows


if __name__ == "__main__":
    main()
