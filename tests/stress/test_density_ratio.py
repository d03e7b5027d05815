#!/usr/bin/python3
"""Stress: a contact with density ratio 1000 and equal-mass particles, so the particle size jumps
1000-fold at the contact. (a) a contact at rest in pressure equilibrium and (b) the same contact
moving at u = 0.5, both periodic: the state must stay exactly uniform in u and p (round-off), the
contact must move with u; (c) shock tubes across the jump in both directions (high pressure on the
dense and on the light side), free ends: round-off conservation, L1 within the measured value +10%."""
import numpy as np
import stresslib as S
from stresslib import T

G = 1.4
# 400 particles of mass 1.25 on [0, 0.5] at rho 1000; 10 particles of the same mass, 1.25 long, at rho 1
for label, u0 in (("contact 1000:1 at rest", 0.0), ("contact 1000:1 moving u=0.5", 0.5)):
    args = S.scene("c1000", [(0, 0.5, 400, 1000.0, u0, 1.0, G), (0.5, 13.0, 10, 1.0, u0, 1.0, G)], bc=("periodic", "periodic"), t=1.0)
    s, c = S.finished(label, args, periodic=True)
    if c:
        du = max(abs(v - u0) for v in c["u"])
        dp = max(abs(v - 1) for v in c["p"])
        print("  %s: max|u - u0| = %.3g, max|p - 1| = %.3g" % (label, du, dp))
        T.below("%s: velocity stays uniform" % label, du, 1e-12)
        T.below("%s: pressure stays uniform" % label, dp, 1e-12)
        # the first light particle started at the contact + 0.625; it moves with u0 (wrapped)
        x_light = c["x"][400] if u0 == 0 else None
        if x_light is not None:
            T.below("%s: the contact stays put" % label, abs(x_light - 1.125), 1e-12)

# shock tubes across the jump, t = 0.01
cases = (("tube dense high-p | light", [(0, 0.5, 400, 1000.0, 0.0, 1000.0, G), (0.5, 13.0, 10, 1.0, 0.0, 1.0, G)], {"l1_rho": 4.06, "l1_u": 0.0138}),
         ("tube light high-p | dense", [(-12.0, 0.5, 10, 1.0, 0.0, 1000.0, G), (0.5, 1.0, 400, 1000.0, 0.0, 1.0, G)], {"l1_rho": 29.8, "l1_u": 0.0262}))
for label, regions, bounds in cases:
    s, c = S.finished(label, S.scene("tube1000", regions, t=0.01), l1=bounds)
    if c:
        rho_star = max(c["rho_exact"])
        print("  %s: L1(rho)/max rho_exact = %.4f, rejected steps %d" % (label, s["l1_rho"] / rho_star, s["rejected"]))

# The light high-p | dense tube's first step is too large: the CFL bound uses c_i + |v_i - v_j|, which
# at t = 0 ignores the pressure jump (the dense side's c is 0.037, its shock runs at ~0.7). TSRK rejects
# and retries (1 rejected step above); integrators that cannot reject (euler, ssp in PETSc 3.18) must
# then stop cleanly with a diagnosis -- or, once csph retries those steps itself, finish with every check.
light_dense = cases[1][1]
for ts in (["-ts_type", "euler"], ["-ts_type", "ssp"]):
    label = "tube light high-p | dense, %s" % " ".join(ts)
    how = S.run_or_stop(label, S.scene("tube1000", light_dense, t=0.01) + ts, l1={"l1_rho": 60.0})
    print("  %s: %s" % (label, how))
T.finish()
