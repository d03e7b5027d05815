#!/usr/bin/python3
"""Stress: vacuum. Expansion of a gas slab into vacuum at both free ends, and vacuum generation by
two streams moving apart (rho 1, p 0.4, gamma 1.4: 2c/(gamma-1) = 3.74, so u = +-5 and +-20 open a
vacuum at the centre; u = +-2 is Toro 2, which does not). Default scheme, free ends (round-off
conservation); the centre contact splits into two free surfaces where a vacuum opens (-sph_cavitation
split), and does not with -sph_cavitation joined. The reference leaves particles in exact vacuum out of u; bounds are the measured L1
plus about 10% (docs/stability.md)."""
import numpy as np
import stresslib as S
from stresslib import T

G = 1.4
# a slab at rest expanding into vacuum at both ends, t = 0.3 (the two end fans meet at t = 0.42)
S.finished("expansion into vacuum", S.scene("expand", [(0, 1, 200, 1.0, 0.0, 1.0, G)], t=0.3),
           l1={"l1_rho": 0.0163, "l1_u": 0.047, "l1_p": 0.0224})
# past t = 0.42 there is no exact reference: the run must still finish cleanly and say so
code, text, s, cols, _ = S.run(S.scene("expand", [(0, 1, 200, 1.0, 0.0, 1.0, G)], t=0.6))
T.check("expansion past the fans' meeting: finishes, L1 'na' with a note", code == 0 and s.get("l1_rho", 0) is None and "have met" in text)
if cols:
    S.state_ok("expansion t=0.6", cols)

def apart(u, extra=()):
    return S.scene("apart", [(0, 0.5, 100, 1.0, -u, 0.4, G), (0.5, 1, 100, 1.0, u, 0.4, G)], t=0.15, extra=extra)


c0 = np.sqrt(G * 0.4)
# the default, -sph_cavitation split: a contact whose states open a vacuum becomes two free surfaces
for u, bounds in ((2.0, {"l1_rho": 0.0095, "l1_u": 0.0228}), (5.0, {"l1_rho": 0.0085, "l1_u": 0.0267}), (20.0, {"l1_rho": 0.0086, "l1_u": 0.0195})):
    label = "streams apart u = +-%g" % u
    s, c = S.finished(label, apart(u), l1=bounds)
    if c:
        x, r = np.array(c["x"]), np.array(c["rho"])
        D = np.array(c["m"]) / r
        k = np.argmax(np.diff(x))
        exact_gap = max(0.0, 2 * (u - 2 * c0 / (G - 1)) * 0.15)  # width of the exact vacuum
        faces = (x[k + 1] - 0.5 * D[k + 1]) - (x[k] + 0.5 * D[k])  # between the innermost particles' volumes
        print("  %s: innermost centres %.4g, %.4g; gap between their faces %.4g (exact vacuum width %.4g); rho %.4g (exact at the centre %.4g); %d split contacts" % (
            label, x[k], x[k + 1], faces, exact_gap, r[k], c["rho_exact"][k], s.get("split_contacts", -1)))
        T.check("%s: the gap opens at the centre" % label, abs(0.5 * (x[k] + x[k + 1]) - 0.5) < 1e-9)
        if exact_gap == 0:  # Toro 2: no vacuum, nothing split, the volumes touch
            T.check("%s: no contact split" % label, s.get("split_contacts") == 0, "(%s)" % s.get("split_contacts"))
            T.below("%s: the innermost volumes touch (relative to D)" % label, abs(faces) / D[k], 0.01)
        else:
            T.check("%s: the centre contact split" % label, s.get("split_contacts", 0) > 0, "(%s)" % s.get("split_contacts"))
            # each side's face moves at its escape velocity: the particles stay out of the exact vacuum,
            # and the vacuum between their faces is wider than the exact one (the Dukowicz escape velocity
            # of -sph_escape dukowicz is below the exact front's 2c/(gamma-1))
            T.check("%s: the innermost centres lie outside the exact vacuum" % label,
                    x[k] < 0.5 - 0.5 * exact_gap and x[k + 1] > 0.5 + 0.5 * exact_gap)
            T.check("%s: the gap between the faces is at least the exact vacuum" % label, faces >= exact_gap, "(%.4g against %.4g)" % (faces, exact_gap))

# -sph_cavitation joined (the behaviour before split, and the kernel-weight schemes'): no gaps, the
# cavitating centre contact keeps u* = 0, so the two innermost particles inflate to fill the vacuum
# (their volumes end at x = 0.5) and their density -> 0
for u, bounds in ((5.0, {"l1_rho": 0.0103, "l1_u": 0.0417}), (20.0, {"l1_rho": 0.011, "l1_u": 0.0193})):
    label = "streams apart u = +-%g, -sph_cavitation joined" % u
    s, c = S.finished(label, apart(u, ["-sph_cavitation", "joined"]), l1=bounds)
    if c:
        x, r = np.array(c["x"]), np.array(c["rho"])
        k = np.argmax(np.diff(x))
        D = c["m"][k] / r[k]
        T.below("%s: the innermost particle's volume ends at the centre (relative to D)" % label, abs(x[k] + 0.5 * D - 0.5) / D, 0.01)
        T.below("%s: the innermost particles' density (vacuum)" % label, r[k], 0.02)

# -sph_evolve volume keeps the faces exactly (method.md eq. V2), so a contact stays split while its faces
# are apart, whatever its states. At u = +-5 the innermost states stop opening a vacuum late in the run:
# with rho evolved the contact re-joins (153 of 277 evaluations split), with the volume it stays split.
s, c = S.finished("streams apart u = +-5, -sph_evolve volume", apart(5.0, ["-sph_evolve", "volume"]), l1={"l1_rho": 0.0086, "l1_u": 0.0267})
T.check("streams apart u = +-5, volume: the centre contact split in every evaluation", s.get("split_contacts") == s.get("rhs_evals"),
        "(%s of %s)" % (s.get("split_contacts"), s.get("rhs_evals")))
# a vacuum that closes again: a slab at rest against a wall (p = 1) and one flying off it at u = 10 towards a
# second wall. While the gap is open nothing crosses it: the resting slab's momentum is exactly t (its wall's
# push; the free surface's rarefaction reaches that wall only at t = 0.42). With rho evolved the contact
# re-joins across a gap 0.27 wide and the slabs interact through it.
def closing(t, extra):
    return S.scene("closing", [(0, 0.5, 100, 1.0, 0.0, 1.0, G), (0.5, 1, 100, 1.0, 10.0, 0.1, G)], bc=("wall", "wall"), t=t, extra=extra)


def faces_gap(c):
    D = np.array(c["m"]) / np.array(c["rho"])
    return (c["x"][100] - 0.5 * D[100]) - (c["x"][99] + 0.5 * D[99])


for mode in ("density", "volume"):
    code, text, s, c, _ = S.run(closing(0.05, ["-sph_evolve", mode]))
    P = float(np.sum(np.array(c["m"][:100]) * np.array(c["u"][:100]))) if c else float("nan")
    print("  closing, %s, t = 0.05: resting slab's momentum %.6g (t = 0.05 while apart), faces %.4g apart" % (mode, P, faces_gap(c) if c else float("nan")))
    if mode == "volume":
        T.below("closing, volume, t = 0.05: |resting slab's momentum - t| (nothing crosses the open gap)", abs(P - 0.05), 1e-12)
    else:
        T.above("closing, density, t = 0.05: |resting slab's momentum - t| (re-joined across the gap: the contrast)", abs(P - 0.05), 1e-3)
code, text, s, c, _ = S.run(closing(0.15, ["-sph_evolve", "volume"]))
T.check("closing, volume, t = 0.15: finishes", code == 0 and c is not None, text[-200:] if code else "")
if c:
    T.below("closing, volume, t = 0.15: |faces' gap| once the slabs have met (density: 0.27)", abs(faces_gap(c)), 2e-3)
T.finish()
