#!/usr/bin/python3
"""Stress: strong shocks beyond Toro 3. Shock tubes with pressure ratio 1e6 and 1e10, colliding
cold streams at Mach 10, 100 and 1000, and the noh scene (wall heating). Default scheme, free ends
(so mass, momentum and total energy are conserved to round-off), small n. Bounds on L1 are the
values measured at this resolution (docs/stability.md) plus a margin of about 10%; the density dip at
the collision centre (wall heating) is reported and bounded from both sides."""
import numpy as np
import stresslib as S
from stresslib import T

G = 1.4

# shock tubes: rho 1, p 1000 | 1e-3 and 1000 | 1e-7, gamma 1.4, t = 0.012 (Toro 3's time). The left
# region is [-0.5, 0.5] so that the free end's rarefaction (head speed c_L = 37.4) never meets the
# central one; 200 particles per unit length, equal masses.
for label, p_right, bounds in (("pressure ratio 1e6", 1e-3, {"l1_rho": 0.045, "l1_u": 0.84}),
                               ("pressure ratio 1e10", 1e-7, {"l1_rho": 0.045, "l1_u": 0.84})):
    args = S.scene("tube", [(-0.5, 0.5, 200, 1.0, 0.0, 1000.0, G), (0.5, 1.0, 100, 1.0, 0.0, p_right, G)], t=0.012)
    s, c = S.finished(label, args, l1=bounds)
    if c:
        p_star = max(c["p_exact"][k] for k in range(len(c["x"])) if c["x"][k] > 0.5)
        rel = s["l1_p"] / p_star
        print("  %s: p* = %.6g, L1(p)/p* = %.4f" % (label, p_star, rel))
        T.below("%s: L1(p)/p*" % label, rel, 0.045)

# colliding cold streams rho 1, u = +-1, Mach M (p = 1/(gamma M^2)), on [0, 2], 100 particles per side,
# t = 0.6: the shocks reach x = 1 +- 0.12 (rho* -> 6 for gamma 1.4).
for M, l1_bound in ((10, 0.083), (100, 0.079), (1000, 0.077)):
    label = "streams Mach %d" % M
    p = 1.0 / (G * M * M)
    args = S.scene("streams", [(0, 1, 100, 1.0, 1.0, p, G), (1, 2, 100, 1.0, -1.0, p, G)], t=0.6)
    s, c = S.finished(label, args, l1={"l1_rho": l1_bound, "l1_u": 0.0086})
    if c:
        x, r, re = np.array(c["x"]), np.array(c["rho"]), np.array(c["rho_exact"])
        centre = r[np.argsort(abs(x - 1))[:2]].mean()
        plateau = np.median(r[(abs(x - 1) > 0.03) & (abs(x - 1) < 0.09)])
        rho_star = re[np.argmin(abs(x - 1))]
        print("  %s: rho* = %.5f, plateau %.5f, centre pair %.5f (dip %.1f%%)" % (label, rho_star, plateau, centre, 100 * (1 - centre / rho_star)))
        T.check("%s: plateau within 1%% of rho*" % label, abs(plateau / rho_star - 1) < 0.01, "(%.5f vs %.5f)" % (plateau, rho_star))
        T.check("%s: centre dip (wall heating) between 25%% and 45%%" % label, 0.25 < 1 - centre / rho_star < 0.45)

# jittered particles in a strong collision (found by bench/fuzz.py). The default scheme moves a particle
# with the mean of its contact velocities and its volume with their difference, so x_{i+1} - x_i -
# (D_i + D_{i+1})/2 keeps its initial (jitter) value forever: behind a shock of compression r two
# neighbours meet once r > ~1/(2a). Mach 10 (r = 5.8): a = 0.05 and 0.08 finish, a >= 0.1 "crosses"
# and the run stops after its step collapses -- asserted as a clean stop (or a finished run once csph
# stops treating those positions as physical).
M10 = S.scene("streams", [(0, 1, 100, 1.0, 1.0, 1.0 / (G * 100), G), (1, 2, 100, 1.0, -1.0, 1.0 / (G * 100), G)], t=0.6)
S.finished("streams Mach 10, jitter 0.05", M10 + ["-scene_jitter", "0.05,1"], l1={"l1_rho": 0.083})
how = S.run_or_stop("streams Mach 10, jitter 0.3", M10 + ["-scene_jitter", "0.3,1"], l1={"l1_rho": 0.083})
print("  streams Mach 10, jitter 0.3: %s" % how)

# noh (gamma 5/3, Mach ~800) at refine 0.5 and 1: the wall-heating dip
for refine, l1_bound in ((0.5, 0.057), (1, 0.030)):
    label = "noh refine %g" % refine
    s, c = S.finished(label, ["-scene", "noh", "-scene_refine", str(refine)], l1={"l1_rho": l1_bound})
    if c:
        x, r = np.array(c["x"]), np.array(c["rho"])
        centre = r[np.argsort(abs(x - 1))[:2]].mean()
        plateau = np.median(r[(abs(x - 1) > 0.05) & (abs(x - 1) < 0.15)])
        print("  %s: rho* = 4, plateau %.5f, centre pair %.5f (dip %.1f%%)" % (label, plateau, centre, 100 * (1 - centre / 4)))
        T.check("%s: plateau within 1%% of 4" % label, abs(plateau / 4 - 1) < 0.01)
        T.check("%s: centre dip between 25%% and 45%%" % label, 0.25 < 1 - centre / 4 < 0.45)
T.finish()
