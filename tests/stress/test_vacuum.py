#!/usr/bin/python3
"""Stress: vacuum. Expansion of a gas slab into vacuum at both free ends, and vacuum generation by
two streams moving apart (rho 1, p 0.4, gamma 1.4: 2c/(gamma-1) = 3.74, so u = +-5 and +-20 open a
vacuum at the centre; u = +-2 is Toro 2, which does not). Default scheme, free ends (round-off
conservation). The reference leaves particles in exact vacuum out of u; bounds are the measured L1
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

for u, bounds in ((2.0, {"l1_rho": 0.0232, "l1_u": 0.048}), (5.0, {"l1_rho": 0.0232, "l1_u": 0.066}), (20.0, {"l1_rho": 0.0233, "l1_u": 0.044})):
    label = "streams apart u = +-%g" % u
    s, c = S.finished(label, S.scene("apart", [(0, 0.5, 100, 1.0, -u, 0.4, G), (0.5, 1, 100, 1.0, u, 0.4, G)], t=0.15), l1=bounds)
    if c:
        x, r = np.array(c["x"]), np.array(c["rho"])
        gap = np.diff(x).max()
        k = np.argmax(np.diff(x))
        exact_gap = max(0.0, 2 * (u - 2 * np.sqrt(G * 0.4) / (G - 1)) * 0.15)  # width of the exact vacuum
        print("  %s: largest particle gap %.4g at x = %.4g (exact vacuum width %.4g), centre rho %.4g (exact %.4g)" % (
            label, gap, x[k], exact_gap, r[k], c["rho_exact"][k]))
        T.check("%s: the gap opens at the centre" % label, abs(0.5 * (x[k] + x[k + 1]) - 0.5) < 1e-9)
        # the default scheme has no gaps: the cavitating centre contact keeps u* = 0, so the two innermost
        # particles inflate to fill the vacuum (their volumes end at x = 0.5) and their density -> 0
        D = c["m"][k] / r[k]
        T.below("%s: the innermost particle's volume ends at the centre (relative to D)" % label, abs(x[k] + 0.5 * D - 0.5) / D, 0.01)
        if exact_gap > 0:
            T.below("%s: the innermost particles' density (vacuum)" % label, r[k], 0.02)
T.finish()
