#!/usr/bin/python3
"""Claims of docs/accuracy.md (issue 6), each with its measured value and the bound asserted. The
default is MUSCL (minmod) pair states with rk 3bs ("Default" in docs/accuracy.md); FIRST is the
first-order scheme, OLD the default before (first order, rk 2a).
* smooth problem (scene acoustic at amplitude 1e-6, -sph_riemann acoustic): with -sph_reconstruct
  muscl the L1(rho) order over refine 1 -> 2 -> 4 is close to 2 (asserted > 1.8 minmod, > 1.9 van
  Leer); first order is ~1;
* toro1 with the default: each doubling lowers L1(rho) by a factor > 1.9 (measured 2.06, 2.05) and it
  is < 0.25x first order at refine 1 (measured 0.21x); it pays for itself: at refine 1 it beats OLD at
  refine 2 (L1(rho) 0.36x, measured) with 0.38x the particle-evaluations (RHS evaluations x n);
* overshoot at shocks and contacts with the default (toro1, paper32, noh at refine 1, paper32 at
  refine 2): < 1% of the local jump (measured <= 0.75%); the start-up spike of the one particle at
  toro3's contact (formed at t = 0 by a p-ratio-1e5 shock) is bounded: < 21% (measured 19.1%, first
  order 3.2%);
* conservation is untouched by the reconstruction (paper32, free ends: drifts < 1e-12);
* on the strong shocks the default beats first order with the same integrator (paper32 < 0.9x,
  measured 0.81x; noh < 1.0x, measured 0.95x), but with rk 2a MUSCL loses on noh (> 1.0x, measured
  1.05x): why the integrator changed with the reconstruction;
* -sph_riemann auto (TRRS on the two-rarefaction pairs) on paper33-mbar is not worse than dukowicz;
* muscl with kernel weights is refused with an error that says why; the kernel-weight presets run
  first order without being told."""
import math
import csphtest as T

MUSCL = ["-sph_reconstruct", "muscl"]
FIRST = ["-sph_reconstruct", "none"]
OLD = FIRST + ["-ts_type", "rk", "-ts_rk_type", "2a"]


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
l1 = [T.run(SMOOTH + FIRST + ["-scene_refine", str(r)])[0]["l1_rho"] for r in (1, 2)]
print("acoustic, first order for comparison: order %.2f" % math.log2(l1[0] / l1[1]))
T.below("acoustic refine 1: L1(rho) muscl-minmod / first order", smooth_l1["minmod"][0] / l1[0], 1.0)

# toro1: L1(rho) drop per doubling with the default (measured factors 2.06, 2.05: 1.370e-3, 6.66e-4,
# 3.25e-4 at refine 1, 2, 4; asserted > 1.9)
TORO1_FACTOR = 1.9
runs = [T.run(["-scene", "toro1", "-scene_refine", str(r)])[0] for r in (1, 2, 4)]
l1 = [s["l1_rho"] for s in runs]
for k in range(2):
    T.above("toro1 default L1(rho) drop factor refine %d->%d (%.3e -> %.3e)" % (2 ** k, 2 ** (k + 1), l1[k], l1[k + 1]), l1[k] / l1[k + 1], TORO1_FACTOR)
first = T.run(["-scene", "toro1"] + FIRST)[0]["l1_rho"]
T.below("toro1 refine 1: default L1(rho) / first-order L1(rho) (%.3e / %.3e)" % (l1[0], first), l1[0] / first, 0.25)
# it pays for itself: the default at refine 1 against OLD at refine 2 (measured 0.363x the L1 with
# 0.376x the particle-evaluations; the default costs ~1.5x per particle-evaluation, docs/accuracy.md)
old2 = T.run(["-scene", "toro1", "-scene_refine", "2"] + OLD)[0]
T.below("toro1: default refine 1 / old default refine 2, L1(rho) (%.3e / %.3e)" % (l1[0], old2["l1_rho"]), l1[0] / old2["l1_rho"], 0.4)
T.below("toro1: default refine 1 / old default refine 2, RHS evaluations x n (%d x %d / %d x %d)" % (
    runs[0]["rhs_evals"], runs[0]["n"], old2["rhs_evals"], old2["n"]), runs[0]["rhs_evals"] * runs[0]["n"] / (old2["rhs_evals"] * old2["n"]), 0.45)

# overshoot at shocks and contacts with the default: refine 1 and paper32 at refine 2 (measured
# paper32 0.64% rho / 0.75% p at refine 1, 0.27% at 2; noh 0.12%, toro1 0.06%; bound 1%; 0.96% is the
# largest at any refinement, paper32 refine 8, bench/default_study.py; MC and van Leer reach 4-8%)
for scene, refine, bound in (("toro1", 1, 0.01), ("paper32", 1, 0.01), ("noh", 1, 0.01), ("paper32", 2, 0.01)):
    s, cols, _ = T.run(["-scene", scene, "-scene_refine", str(refine)], csv_out=True)
    for q in ("rho", "p"):
        T.below("%s refine %d default overshoot of %s at discontinuities (fraction of the local jump)" % (scene, refine, q),
                overshoot(cols[q], cols[q + "_exact"]), bound)
    if scene == "paper32" and refine == 1:
        for key in ("dmass", "dmomentum", "denergy"):
            T.below("paper32 default %s (free ends, total energy: conservative)" % key, s[key], 1e-12)
# toro3: the first shocked particle at the contact carries a start-up spike (it was shocked by the
# not yet formed p-ratio-1e5 shock at t = 0); MUSCL makes it taller: measured 19.1% (same at refine 2)
# against 3.2% first order (same integrator); bounded so that a change is noticed
_, cols, _ = T.run(["-scene", "toro3"], csv_out=True)
T.below("toro3 default: start-up spike at the contact (overshoot of rho, fraction of the jump)", overshoot(cols["rho"], cols["rho_exact"]), 0.21)
_, cols, _ = T.run(["-scene", "toro3"] + FIRST, csv_out=True)
T.below("toro3 first order: the same spike", overshoot(cols["rho"], cols["rho_exact"]), 0.035)

# strong shocks: with rk 3bs (the default) MUSCL beats first order (measured paper32 0.81x, noh 0.95x
# at refine 1); with rk 2a it loses on noh (measured 1.05x), which is why the default integrator
# changed with the reconstruction (docs/accuracy.md)
for scene, bound in (("paper32", 0.9), ("noh", 1.0)):
    a = T.run(["-scene", scene])[0]["l1_rho"]
    b = T.run(["-scene", scene] + FIRST)[0]["l1_rho"]
    T.below("%s rk 3bs: default (muscl) / first-order L1(rho) (%.4e / %.4e)" % (scene, a, b), a / b, bound)
a = T.run(["-scene", "noh", "-ts_rk_type", "2a"] + MUSCL)[0]["l1_rho"]
b = T.run(["-scene", "noh"] + OLD)[0]["l1_rho"]
T.above("noh rk 2a: muscl / first-order L1(rho) (%.4e / %.4e)" % (a, b), a / b, 1.0)

# TRRS on the two-rarefaction pairs of paper33-mbar is not worse than Dukowicz (which cavitates them)
auto = T.run(["-scene", "paper33-mbar", "-sph_riemann", "auto"] + OLD)[0]
duk = T.run(["-scene", "paper33-mbar", "-sph_riemann", "dukowicz"] + OLD)[0]
if "solves_trrs" in auto:  # printed by main.cpp once it reports SolveCounts::trrs
    T.above("paper33-mbar: auto solved pairs with TRRS", auto["solves_trrs"], 0)
T.below("paper33-mbar L1(u): auto (TRRS) / dukowicz (%.4e / %.4e)" % (auto["l1_u"], duk["l1_u"]), auto["l1_u"] / duk["l1_u"], 1.0)
T.below("paper33-mbar L1(rho): auto (TRRS) / dukowicz (%.4e / %.4e), within 0.5%%" % (auto["l1_rho"], duk["l1_rho"]), auto["l1_rho"] / duk["l1_rho"], 1.005)

# muscl needs the nearest-neighbour pairs of the consistent weights
_, _, proc = T.run(["-scene", "toro1", "-sph_scheme", "paper"] + MUSCL, expect_fail=True)
T.check("-sph_scheme paper -sph_reconstruct muscl is refused with a reason (exit %d)" % proc.returncode,
        proc.returncode != 0 and "needs -sph_weights consistent" in proc.stdout + proc.stderr)
for args in (["-sph_scheme", "paper"], ["-sph_scheme", "contact"], ["-sph_weights", "kernel"]):
    _, _, proc = T.run(["-scene", "toro1", "-scene_refine", "0.25"] + args)
    T.check("%s without -sph_reconstruct runs first order (reconstruct=none)" % " ".join(args), " reconstruct=none " in proc.stdout)
T.finish()
