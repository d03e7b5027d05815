#!/usr/bin/python3
"""Stress: pressure equilibrium on jittered particles (-scene_jitter 0.3,SEED): rho 1, u 0, p 1,
gamma 1.4, 100 particles, periodic, t = 1 (about one sound crossing). The default (consistent)
scheme must keep the gas at rest to round-off with every pair Riemann solver: with p uniform every
p* = p and u* = 0 whatever the spacing. The paper preset also stays at rest: its CSPM pressure term
sums (p* - p_i), exact for constant p. The contact preset (plain kernel sums) feels spurious forces
from the uneven spacing: measured and bounded from both sides so a change is noticed, as is the
kernel-weights variant of the default scheme (-sph_weights kernel), which is worse."""
import stresslib as S
from stresslib import T

BASE = S.scene("equilibrium", [(0, 1, 100, 1.0, 0.0, 1.0, 1.4)], bc=("periodic", "periodic"), t=1.0)


def measure(label, extra, seed):
    s, c = S.finished(label, BASE + ["-scene_jitter", "0.3,%d" % seed] + extra, periodic=True, drift={"dmass": 1e-13, "dmomentum": 1e-12}, quiet=True)
    if not c:
        return None, None, None
    du = max(abs(v) for v in c["u"])
    drho = max(abs(v - 1) for v in c["rho"])
    print("  %s: max|u| = %.3g, max|rho - 1| = %.3g, denergy = %.3g" % (label, du, drho, s["denergy"]))
    return du, drho, s["denergy"]


for seed in (1, 2):
    for riemann in ("auto", "acoustic", "dukowicz", "exact"):
        for scheme in ("consistent", "paper"):
            label = "jitter seed %d, %s scheme, %s solver" % (seed, scheme, riemann)
            du, drho, de = measure(label, ["-sph_scheme", scheme, "-sph_riemann", riemann], seed)
            if du is not None:
                T.below(label + ": stays at rest (max|u|)", du, 1e-13)
                T.below(label + ": density unchanged", drho, 1e-13)
                T.below(label + ": energy", de, 1e-12)
    # contact preset: spurious forces (measured max|u| 0.021-0.023, rho down to 0.89, seeds 1-2)
    label = "jitter seed %d, contact scheme" % seed
    du, drho, de = measure(label, ["-sph_scheme", "contact"], seed)
    if du is not None:
        T.check(label + ": spurious velocities of the kernel sums, 0.005 < max|u| < 0.05", 0.005 < du < 0.05, "(%.3g)" % du)
    # consistent motion with kernel weights: worse (measured max|u| 0.043-0.045, rho down to 0.48)
    label = "jitter seed %d, default scheme with -sph_weights kernel" % seed
    du, drho, de = measure(label, ["-sph_weights", "kernel"], seed)
    if du is not None:
        T.check(label + ": spurious velocities, 0.01 < max|u| < 0.1", 0.01 < du < 0.1, "(%.3g)" % du)
T.finish()
