#!/usr/bin/python3
"""Stress: a long run, the acoustic scene (a linear sound wave, A = 1e-4, periodic) for 100
crossing times at 50 and 100 particles. Mass, momentum and total energy stay at round-off; the
wave never grows; its amplitude decays at the first-order scheme's rate, which halves when the
particle count doubles (the numerical diffusion of a first-order Godunov scheme is O(dx)); these
runs pass the first-order options. The default (MUSCL) is run once at 100 particles: round-off
conservation, and a damping rate below 0.06x first order's (measured 0.047x). The amplitude and phase are a least-squares fit of u = a sin(2 pi (x - t)) + b cos(2 pi (x - t)) + c."""
import math
import numpy as np
import stresslib as S
from stresslib import T


def fit(cols, t):
    x, u = np.array(cols["x"]), np.array(cols["u"])
    k = 2 * math.pi
    M = np.vstack([np.sin(k * (x - t)), np.cos(k * (x - t)), np.ones_like(x)]).T
    a, b, _ = np.linalg.lstsq(M, u, rcond=None)[0]
    return math.hypot(a, b) / 1e-4, math.atan2(b, a)


FIRST = ["-sph_reconstruct", "none", "-ts_rk_type", "2a"]  # the claim is about the first-order scheme (the default before MUSCL)
rates = {}
for refine in (0.25, 0.5):
    amps = {}
    for t in (10, 100):
        label = "acoustic refine %g, t = %g" % (refine, t)
        s, c = S.finished(label, ["-scene", "acoustic", "-scene_refine", str(refine), "-ts_max_time", str(t)] + FIRST, periodic=True, timeout=300)
        if c:
            amps[t], phase = fit(c, t)
            print("  %s: amplitude/A = %.4g, phase lag %.4g rad, steps %d" % (label, amps[t], phase, s["steps"]))
    if len(amps) == 2:
        rates[refine] = -math.log(amps[10]) / 10
        print("  refine %g: damping rate %.4g per crossing (amplitude factor %.4f per crossing)" % (refine, rates[refine], math.exp(-rates[refine])))
        T.check("refine %g: the wave decays, never grows" % refine, amps[100] < amps[10] < 1)
if len(rates) == 2:
    T.check("damping rate halves when n doubles (ratio in [1.7, 2.3])", 1.7 < rates[0.25] / rates[0.5] < 2.3, "(ratio %.3f)" % (rates[0.25] / rates[0.5]))
# the default (MUSCL, rk 3bs) on the same long run: round-off conservation, and far less damping
s, c = S.finished("acoustic refine 0.5, t = 100, default scheme", ["-scene", "acoustic", "-scene_refine", "0.5", "-ts_max_time", "100"], periodic=True, timeout=300)
if c and 0.5 in rates:
    amp, phase = fit(c, 100)
    rate = -math.log(amp) / 100
    print("  default scheme, refine 0.5: amplitude/A = %.4g after 100 crossings, damping rate %.4g (first order %.4g)" % (amp, rate, rates[0.5]))
    T.check("default scheme: the wave decays, never grows", amp < 1)
    T.below("default scheme: damping rate / first order's at refine 0.5 (measured 0.047)", rate / rates[0.5], 0.06)
T.finish()
