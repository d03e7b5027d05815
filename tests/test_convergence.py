#!/usr/bin/python3
"""Convergence of the default scheme (MUSCL pair states, rk 3bs: docs/accuracy.md "Default"): each
doubling of the particle count lowers L1(rho) on toro1, paper32 and noh. The observed orders at
refine 1 -> 2 -> 4 are 1.04, 1.04 (toro1), 0.79, 1.12 (paper32) and 0.95, 0.98 (noh); asserted with
a margin of 0.1 below the lowest. (First order with rk 2a, the default before: 0.78, 0.80; 0.60,
0.73; 0.63, 0.69.)"""
import math
import csphtest as T

MIN_ORDER = {"toro1": 0.94, "paper32": 0.69, "noh": 0.85}
for scene, min_order in MIN_ORDER.items():
    l1 = [T.run(["-scene", scene, "-scene_refine", str(r)])[0]["l1_rho"] for r in (1, 2, 4)]
    for k in range(2):
        order = math.log2(l1[k] / l1[k + 1])
        T.above("%s L1(rho) order refine %d->%d (%.3e -> %.3e)" % (scene, 2 ** k, 2 ** (k + 1), l1[k], l1[k + 1]), order, min_order)
T.finish()
