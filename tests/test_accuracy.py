#!/usr/bin/python3
"""Claims of docs/accuracy.md (issue 6), each with its measured value and the bound asserted:
* smooth problem (scene acoustic at amplitude 1e-6, -sph_riemann acoustic): with -sph_reconstruct
  muscl the L1(rho) order over refine 1 -> 2 -> 4 is close to 2 (measured minmod 1.89, 1.91;
  van Leer 2.01, 2.02; asserted > 1.8 and > 1.9); first order is ~1;
* toro1 with muscl (minmod): each doubling lowers L1(rho) by a factor > 1.9 (measured 2.05, 2.04) and
  muscl is < 0.25x first order at refine 1 (measured 0.21x);
* overshoot at shocks and contacts with muscl minmod (toro1, paper32, noh at refine 1: < 0.5% of the
  local jump, measured <= 0.06%; paper32 at refine 2: < 1.5%, measured 1.01%);
* conservation is untouched by the reconstruction (paper32, free ends: drifts < 1e-12);
* with rk 3bs, muscl beats first order on the strong shocks at refine 1 (paper32 < 0.9x, measured
  0.81x; noh < 1.0x, measured 0.95x);
* -sph_riemann auto (TRRS on the two-rarefaction pairs) on paper33-mbar is not worse than dukowicz;
* muscl with kernel weights is refused with an error that says why."""
import math
import csphtest as T

MUSCL = ["-sph_reconstruct", "muscl"]


def overshoot(q, ex, window=5, jump_frac=0.05):
    """As bench/accuracy.py: the largest rise of q above the exact maximum around each
    discontinuity of the exact profile (a jump of more than jump_frac of its range between two
    particles), relative to the local jump."""
    n, rng, over = len(ex), max(ex) - min(ex), 0.0
    for k in range(n - 1):
        if abs(ex[k + 1] - ex[k]) > jump_frac * rng:
            a, b = max(0, k - window), min(n, k + 2 + window)
            hi, lo = max(ex[a:b]), min(ex[a:b])
            over = max(over, max((q[i] - hi) / (hi - lo) for i in range(a, b)))
    return over


# smooth problem: order close to 2 with reconstruction (the amplitude 1e-6 keeps the nonlinear error
# of the linear reference, ~A^2, below the discretisation error at refine 4)
SMOOTH = ["-scene", "acoustic", "-scene_acoustic", "1e-6,1", "-sph_riemann", "acoustic"]
smooth_l1 = {}
for limiter, min_order in (("minmod", 1.8), ("vanleer", 1.9)):
    l1 = smooth_l1[limiter] = [T.run(SMOOTH + MUSCL + ["-sph_limiter", limiter, "-scene_refine", str(r)])[0]["l1_rho"] for r in (1, 2, 4)]
    for k in range(2):
        T.above("acoustic muscl-%s L1(rho) order refine %d->%d (%.3e -> %.3e)" % (limiter, 2 ** k, 2 ** (k + 1), l1[k], l1[k + 1]),
                math.log2(l1[k] / l1[k + 1]), min_order)
l1 = [T.run(SMOOTH + ["-scene_refine", str(r)])[0]["l1_rho"] for r in (1, 2)]
print("acoustic, first order for comparison: order %.2f" % math.log2(l1[0] / l1[1]))
T.below("acoustic refine 1: L1(rho) muscl-minmod / first order", smooth_l1["minmod"][0] / l1[0], 1.0)

# toro1: L1(rho) drop per doubling with muscl minmod (measured factors 2.05, 2.04: 1.375e-3, 6.70e-4,
# 3.28e-4 at refine 1, 2, 4; asserted > 1.9)
TORO1_FACTOR = 1.9
l1 = [T.run(["-scene", "toro1", "-scene_refine", str(r)] + MUSCL)[0]["l1_rho"] for r in (1, 2, 4)]
for k in range(2):
    T.above("toro1 muscl L1(rho) drop factor refine %d->%d (%.3e -> %.3e)" % (2 ** k, 2 ** (k + 1), l1[k], l1[k + 1]), l1[k] / l1[k + 1], TORO1_FACTOR)
first = T.run(["-scene", "toro1"])[0]["l1_rho"]
T.below("toro1 refine 1: muscl L1(rho) / first-order L1(rho) (%.3e / %.3e)" % (l1[0], first), l1[0] / first, 0.25)

# overshoot at shocks and contacts, muscl minmod, default integrator: refine 1 (measured <= 0.06%,
# bound 0.5%) and paper32 at refine 2 (measured 0.81% rho, 1.01% p, bound 1.5%; the largest minmod
# value in bench/accuracy.py is 1.3% in p on paper32 with ssp rks3; MC and van Leer reach 5-8%)
for scene, refine, bound in (("toro1", 1, 0.005), ("paper32", 1, 0.005), ("noh", 1, 0.005), ("paper32", 2, 0.015)):
    s, cols, _ = T.run(["-scene", scene, "-scene_refine", str(refine)] + MUSCL, csv_out=True)
    for q in ("rho", "p"):
        T.below("%s refine %d muscl-minmod overshoot of %s at discontinuities (fraction of the local jump)" % (scene, refine, q),
                overshoot(cols[q], cols[q + "_exact"]), bound)
    if scene == "paper32" and refine == 1:
        for key in ("dmass", "dmomentum", "denergy"):
            T.below("paper32 muscl %s (free ends, total energy: conservative)" % key, s[key], 1e-12)

# strong shocks: with a third-order RK at the same C, muscl beats first order (measured paper32 0.81x,
# noh 0.95x at refine 1; with the default rk 2a noh is 1.05x: docs/accuracy.md)
RK3BS = ["-ts_type", "rk", "-ts_rk_type", "3bs"]
for scene, bound in (("paper32", 0.9), ("noh", 1.0)):
    a = T.run(["-scene", scene] + RK3BS + MUSCL)[0]["l1_rho"]
    b = T.run(["-scene", scene] + RK3BS)[0]["l1_rho"]
    T.below("%s rk 3bs: muscl / first-order L1(rho) (%.4e / %.4e)" % (scene, a, b), a / b, bound)

# TRRS on the two-rarefaction pairs of paper33-mbar is not worse than Dukowicz (which cavitates them)
auto = T.run(["-scene", "paper33-mbar", "-sph_riemann", "auto"])[0]
duk = T.run(["-scene", "paper33-mbar", "-sph_riemann", "dukowicz"])[0]
if "solves_trrs" in auto:  # printed by main.cpp once it reports SolveCounts::trrs
    T.above("paper33-mbar: auto solved pairs with TRRS", auto["solves_trrs"], 0)
T.below("paper33-mbar L1(u): auto (TRRS) / dukowicz (%.4e / %.4e)" % (auto["l1_u"], duk["l1_u"]), auto["l1_u"] / duk["l1_u"], 1.0)
T.below("paper33-mbar L1(rho): auto (TRRS) / dukowicz (%.4e / %.4e), within 0.5%%" % (auto["l1_rho"], duk["l1_rho"]), auto["l1_rho"] / duk["l1_rho"], 1.005)

# muscl needs the nearest-neighbour pairs of the consistent weights
_, _, proc = T.run(["-scene", "toro1", "-sph_scheme", "paper"] + MUSCL, expect_fail=True)
T.check("-sph_scheme paper -sph_reconstruct muscl is refused with a reason (exit %d)" % proc.returncode,
        proc.returncode != 0 and "needs -sph_weights consistent" in proc.stdout + proc.stderr)
T.finish()
