#!/usr/bin/python3
"""Every integrator on one RHS (docs/integrators.md, issue 3):

1. every explicit TSRK type, every TSSSP type, euler and every ARKODE table runs paper32 at
   -scene_refine 0.25 (n = 250) to the final time with L1(rho) within a stated factor of rk/2a;
2. ARKODE's RK4 and PETSc's rk 4 on the same fixed steps give the same final CSV to round-off;
3. a huge initial step (-ts_dt 1): TSRK (sphcfl) rejects it and retries, with the default result;
   adaptive ARKODE cuts it to the CFL bound before the step, and recovers from error-test
   rejections (forced with tight tolerances); TSSSP and euler get it cut to the bound (times the
   SSP coefficient) before the step, no rejection;
4. temporal order on the smooth acoustic wave (fixed steps, reference run with a tiny step).
The measured numbers are printed beside each bound."""
import math
import re
import csphtest as T

# The integrator comparisons run the first-order scheme (the numbers of docs/integrators.md); rk 2a
# is named wherever a run stands for "the default integrator" of those measurements.
P32 = ["-scene", "paper32", "-scene_refine", "0.25", "-sph_reconstruct", "none"]
RK2A = ["-ts_type", "rk", "-ts_rk_type", "2a"]
T_FINAL = 0.01  # paper32's -ts_max_time

RK = ["1fe", "2a", "2b", "3", "3bs", "4", "5f", "5dp", "5bs", "6vr", "7vr", "8vr"]
SSP = {"rks2": 4.0, "rks3": 6.0, "rk104": 6.0}  # SSP coefficient at PETSc's default -ts_ssp_nstages (5, 9)
ARK_TABLES = ["ARKODE_HEUN_EULER_2_1_2", "ARKODE_BOGACKI_SHAMPINE_4_2_3", "ARKODE_ARK324L2SA_ERK_4_2_3", "ARKODE_ZONNEVELD_5_3_4",
              "ARKODE_ARK436L2SA_ERK_6_3_4", "ARKODE_SAYFY_ABURUB_6_3_4", "ARKODE_CASH_KARP_6_4_5", "ARKODE_FEHLBERG_6_4_5",
              "ARKODE_DORMAND_PRINCE_7_4_5", "ARKODE_ARK548L2SA_ERK_8_4_5", "ARKODE_VERNER_8_5_6", "ARKODE_FEHLBERG_13_7_8",
              "ARKODE_KNOTH_WOLKE_3_3", "ARKODE_ARK437L2SA_ERK_7_3_4", "ARKODE_ARK548L2SAb_ERK_8_4_5", "SSPRK3", "RK4"]

# Bounds on L1(rho) / L1(rho) of rk/2a at n = 250 (rk/2a: 5.640e-2). Measured: every method of
# order >= 2 0.991-1.000 except ssp rks2 1.228 (4 Euler substeps of 0.3 x the bound each, then
# the averaging: twice rk/2a's step per RHS evaluation, more smearing); forward Euler (rk 1fe and
# euler) 2.42-2.44 (first order at CFL 0.3 smears the Mach-12 fronts: docs/integrators.md).
FACTOR = 1.35
FACTOR_EULER = 2.7


def method(ts):
    return " ".join(ts)


def first_step(stdout):
    """The size of the first step taken, from -ts_monitor ('1 TS dt <next> time <t1>')."""
    m = re.search(r"^\s*1 TS dt \S+ time (\S+)", stdout, re.M)
    return float(m.group(1)) if m else None


def dt0(stdout):
    """dt0 of the config line: the CFL bound of the initial state (forward Euler, C = -sph_cfl)."""
    m = re.search(r"csph config:.* dt0=(\S+)", stdout)
    return float(m.group(1)) if m else None


# ---------------------------------------------------------------------------------------------
print("== 1. paper32 n=250 to t = %g, L1(rho) against rk/2a" % T_FINAL)
runs = {}
cases = [["-ts_type", "rk", "-ts_rk_type", r] for r in RK] + [["-ts_type", "ssp", "-ts_ssp_type", s] for s in SSP] + [["-ts_type", "euler"]]
cases += [["-ts_type", "arkode", "-ts_arkode_erk_table", tb] for tb in ARK_TABLES]
for ts in cases:
    s, _, proc = T.run(P32 + ts)
    runs[method(ts)] = (s, proc.stdout)
ref_l1 = runs["-ts_type rk -ts_rk_type 2a"][0]["l1_rho"]
print("rk/2a: L1(rho) = %.4e" % ref_l1)
for ts in cases:
    s = runs[method(ts)][0]
    fe = ts[-1] in ("1fe", "euler")
    factor = FACTOR_EULER if fe else FACTOR
    print("%-50s steps=%4d rhs_evals=%5d rejected=%d L1(rho)=%.4e ratio=%.3f" % (method(ts), s["steps"], s["rhs_evals"], s["rejected"], s["l1_rho"],
                                                                               s["l1_rho"] / ref_l1))
    T.check("%s reaches t = %g" % (method(ts), T_FINAL), abs(s["t"] - T_FINAL) < 1e-12, "(t = %.12g)" % s["t"])
    T.below("%s L1(rho)/L1(rk/2a)" % method(ts), s["l1_rho"] / ref_l1, factor)

# ---------------------------------------------------------------------------------------------
print("== 2. ARKODE RK4 against PETSc rk 4 on the same fixed steps (dt = 1e-5, below the CFL bound ~5.8e-5)")
fixed = P32 + ["-ts_adapt_type", "none", "-ts_dt", "1e-5"]
sp, cp, pp = T.run(fixed + ["-ts_type", "rk", "-ts_rk_type", "4"], csv_out=True)
sa, ca, pa = T.run(fixed + ["-ts_type", "arkode", "-ts_arkode_erk_table", "RK4"], csv_out=True)
T.check("no CFL warning (the fixed step is below the bound)", "csph warning" not in pp.stdout + pa.stdout)
# ARKODE may add a last step of round-off size to land on t_final (its stop time): 1000 vs 1001
print("steps: PETSc %d, ARKODE %d (a last step of round-off size may be added by ARKODE's stop time)" % (sp["steps"], sa["steps"]))
T.check("same number of steps (+- 1)", abs(sp["steps"] - sa["steps"]) <= 1)
worst = 0
for k in ("x", "rho", "u", "p", "e"):
    scale = max(abs(v) for v in cp[k])
    d = max(abs(a - b) for a, b in zip(ca[k], cp[k])) / scale
    worst = max(worst, d)
    print("  max |%s_arkode - %s_petsc| / max|%s| = %.3e" % (k, k, k, d))
T.below("ARKODE RK4 vs PETSc rk 4, largest relative difference of x,rho,u,p,e (measured 1.0e-14)", worst, 1e-11)

# ---------------------------------------------------------------------------------------------
print("== 3. a huge initial step, -ts_dt 1 (PETSc clips it to t_final - t = 0.01, 170 x the CFL bound)")
s_def, out_def = runs["-ts_type rk -ts_rk_type 2a"]
s, _, _ = T.run(P32 + RK2A + ["-ts_dt", "1"])
T.above("rk/2a (sphcfl): rejected steps", s["rejected"], 0)
T.check("rk/2a reaches t_final", abs(s["t"] - T_FINAL) < 1e-12)
T.below("rk/2a: |L1(rho) / L1(default dt) - 1|", abs(s["l1_rho"] / s_def["l1_rho"] - 1), 0.01)

s_ark = runs["-ts_type arkode -ts_arkode_erk_table ARKODE_BOGACKI_SHAMPINE_4_2_3"][0]
s, _, proc = T.run(P32 + ["-ts_type", "arkode", "-ts_dt", "1", "-ts_monitor"])
h1, bound0 = first_step(proc.stdout), dt0(out_def)
print("arkode adaptive: first step %.6g, CFL bound at t = 0 %.6g" % (h1, bound0))
T.check("arkode adaptive: the huge step is cut to the CFL bound before the first step", h1 is not None and abs(h1 / bound0 - 1) < 1e-5, "(ratio %.7f)" % (h1 / bound0))
T.check("arkode adaptive: reaches t_final", abs(s["t"] - T_FINAL) < 1e-12)
T.below("arkode adaptive: |L1(rho) / L1(default dt) - 1|", abs(s["l1_rho"] / s_ark["l1_rho"] - 1), 0.01)
# ARKODE rejecting and retrying: tight tolerances make its error test fail (measured 88 rejections)
s, _, _ = T.run(P32 + ["-ts_type", "arkode", "-ts_dt", "1", "-ts_rtol", "1e-6", "-ts_atol", "1e-6"])
T.above("arkode adaptive, -ts_rtol/-ts_atol 1e-6: rejected steps (error test)", s["rejected"], 0)
T.check("arkode rejected = arkode_rejected_error + arkode_rejected_stage", s["rejected"] == s["arkode_rejected_error"] + s["arkode_rejected_stage"],
        "(%d = %d + %d)" % (s["rejected"], s["arkode_rejected_error"], s["arkode_rejected_stage"]))
T.check("arkode with rejections reaches t_final", abs(s["t"] - T_FINAL) < 1e-12)
T.below("arkode with rejections: |L1(rho) / L1(default) - 1|", abs(s["l1_rho"] / s_ark["l1_rho"] - 1), 0.01)

for ts, coef in [(["-ts_type", "ssp", "-ts_ssp_type", k], c) for k, c in SSP.items()] + [(["-ts_type", "euler"], 1.0)]:
    s0 = runs[method(ts)][0]
    s, _, proc = T.run(P32 + ts + ["-ts_dt", "1", "-ts_monitor"])
    h1 = first_step(proc.stdout)
    print("%s: first step %.6g = %.4f x the forward-Euler bound %.6g (SSP coefficient %g)" % (method(ts), h1, h1 / bound0, bound0, coef))
    T.check("%s: no rejection (the step is cut before it is taken)" % method(ts), s["rejected"] == 0, "(rejected = %d)" % s["rejected"])
    T.check("%s: first step = SSP coefficient x CFL bound" % method(ts), abs(h1 / (coef * bound0) - 1) < 1e-5, "(ratio %.7f)" % (h1 / (coef * bound0)))
    T.check("%s: reaches t_final" % method(ts), abs(s["t"] - T_FINAL) < 1e-12)
    # the default first step is the forward-Euler bound (main.cpp's dt0), so for SSP the step
    # sequences differ by about one step: measured within 1.1%
    T.below("%s: |L1(rho) / L1(default dt) - 1|" % method(ts), abs(s["l1_rho"] / s0["l1_rho"] - 1), 0.03)
# the coefficient follows -ts_ssp_nstages: rks2 with s stages s - 1, rks3 with n^2 stages n^2 - n
for ts, coef in ((["-ts_type", "ssp", "-ts_ssp_type", "rks2", "-ts_ssp_nstages", "10"], 9.0),
                 (["-ts_type", "ssp", "-ts_ssp_type", "rks3", "-ts_ssp_nstages", "16"], 12.0)):
    s, _, proc = T.run(P32 + ts + ["-ts_dt", "1", "-ts_monitor"])
    h1 = first_step(proc.stdout)
    T.check("%s: first step = %g x CFL bound, no rejection" % (method(ts), coef), s["rejected"] == 0 and abs(h1 / (coef * bound0) - 1) < 1e-5,
            "(ratio %.7f, rejected %d)" % (h1 / (coef * bound0), s["rejected"]))
_, _, proc = T.run(P32 + ["-ts_type", "ssp", "-ts_ssp_type", "rks3", "-ts_ssp_nstages", "5"], expect_fail=True)
T.check("ssp rks3 with a non-square -ts_ssp_nstages: exit 1 naming the option", proc.returncode == 1 and "-ts_ssp_nstages" in proc.stderr,
        "(%s)" % proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else "")

# ---------------------------------------------------------------------------------------------
# Temporal order. Scene acoustic with a 1%, 10-wavelength wave (20 particles per wavelength, so
# that k c dt is large enough for the time error to stand above round-off), the acoustic pair
# solver (a smooth RHS), fixed steps below the CFL bound (1.5e-3), the spatial discretisation
# held fixed: the reference is rk 4 with dt = 5e-5. Error: max(mean|u - u_ref|, mean|rho -
# rho_ref|) / amplitude; its round-off floor is ~4e-13 (measured with rk 5dp).
print("== 4. temporal order, acoustic wave, fixed steps")
AMP = 1e-2
ACOUSTIC = ["-scene", "acoustic", "-sph_riemann", "acoustic", "-scene_acoustic", "%g,0.1" % AMP, "-ts_adapt_type", "none", "-sph_reconstruct", "none"]
_, ref, _ = T.run(ACOUSTIC + ["-ts_type", "rk", "-ts_rk_type", "4", "-ts_dt", "5e-5"], csv_out=True)


def order_error(ts, dt):
    s, cols, proc = T.run(ACOUSTIC + ts + ["-ts_dt", repr(dt)], csv_out=True)
    T.check("%s dt=%g: fixed step below the CFL bound (no warning), t = 1" % (method(ts), dt), "csph warning" not in proc.stdout and abs(s["t"] - 1) < 1e-12)
    eu = sum(abs(a - b) for a, b in zip(cols["u"], ref["u"])) / len(ref["u"])
    er = sum(abs(a - b) for a, b in zip(cols["rho"], ref["rho"])) / len(ref["rho"])
    return max(eu, er) / AMP


# (options, nominal order, two steps in the window where the time error dominates); measured orders
# in the comments
ORDER = [
    (["-ts_type", "rk", "-ts_rk_type", "1fe"], 1, (1e-4, 5e-5)),  # 1.01
    (["-ts_type", "euler"], 1, (1e-4, 5e-5)),  # 1.01
    (["-ts_type", "rk", "-ts_rk_type", "2a"], 2, (5e-4, 2.5e-4)),  # 2.03
    (["-ts_type", "rk", "-ts_rk_type", "2b"], 2, (5e-4, 2.5e-4)),  # 1.92
    (["-ts_type", "ssp", "-ts_ssp_type", "rks2"], 2, (5e-4, 2.5e-4)),  # 2.00
    (["-ts_type", "rk", "-ts_rk_type", "3"], 3, (1e-3, 5e-4)),  # 3.00
    (["-ts_type", "rk", "-ts_rk_type", "3bs"], 3, (1e-3, 5e-4)),  # 3.01
    (["-ts_type", "ssp", "-ts_ssp_type", "rks3"], 3, (1e-3, 5e-4)),  # 3.00
    (["-ts_type", "arkode", "-ts_arkode_erk_table", "SSPRK3"], 3, (1e-3, 5e-4)),  # 3.01
    (["-ts_type", "arkode"], 3, (1e-3, 5e-4)),  # Bogacki-Shampine, fixed step: 3.01
    (["-ts_type", "rk", "-ts_rk_type", "4"], 4, (5e-4, 2.5e-4)),  # 3.96
    (["-ts_type", "arkode", "-ts_arkode_erk_table", "RK4"], 4, (5e-4, 2.5e-4)),  # 3.96
    # SSP coefficient 6 allows 2e-3; at 5e-4 its error (3.9e-11) is already round-off-bound
    (["-ts_type", "ssp", "-ts_ssp_type", "rk104"], 4, (2e-3, 1e-3)),  # 3.85
]
for ts, nominal, (dt1, dt2) in ORDER:
    e1, e2 = order_error(ts, dt1), order_error(ts, dt2)
    p = math.log(e1 / e2) / math.log(dt1 / dt2)
    print("%-45s error %.3e at dt=%g, %.3e at dt=%g: order %.3f (nominal %d)" % (method(ts), e1, dt1, e2, dt2, p, nominal))
    T.below("%s: |measured order - %d|" % (method(ts), nominal), abs(p - nominal), 0.3)
print("skipped: rk 5f 5dp 5bs 6vr 7vr 8vr and the 4th- to 8th-order ARKODE tables other than RK4: at steps below the "
      "CFL bound their time error is within about two decades of the round-off floor (rk 5dp: 1.1e-11 at dt = 1e-3, "
      "5.8e-13 at dt = 5e-4, floor ~4e-13), so no window of two step sizes measures their order; above the bound the "
      "step is not the method's alone (csph warns).")

# --- save-and-retry (TSSSP, euler): a step that leaves the physical states is redone from the last
# good state with half the step; toro3 with rks3 at C = 2.5 (x the SSP coefficient 6) needs it
s, _, _ = T.run(["-scene", "toro3", "-scene_refine", "0.5", "-ts_type", "ssp", "-ts_ssp_type", "rks3", "-sph_cfl", "2.5", "-sph_reconstruct", "none"])
T.above("ssp rks3 at CFL 2.5 on toro3: steps retried by save-and-retry", s["rejected"], 0)
T.below("ssp rks3 at CFL 2.5 on toro3: finishes with L1(rho) (measured 0.098)", s["l1_rho"], 0.12)

# --- -sph_adapt_error: the embedded error estimate under the CFL bound (rk 3bs, tight tolerances)
base, _, _ = T.run(["-scene", "toro1", "-scene_refine", "0.5", "-ts_rk_type", "3bs"])
tight, _, _ = T.run(["-scene", "toro1", "-scene_refine", "0.5", "-ts_rk_type", "3bs", "-sph_adapt_error", "-ts_rtol", "1e-7", "-ts_atol", "1e-7"])
loose, _, _ = T.run(["-scene", "toro1", "-scene_refine", "0.5", "-ts_rk_type", "3bs", "-sph_adapt_error", "-ts_rtol", "1", "-ts_atol", "1"])
T.check("-sph_adapt_error with rtol 1e-7 takes more steps than the CFL bound alone (%d > %d)" % (tight["steps"], base["steps"]), tight["steps"] > base["steps"])
T.check("-sph_adapt_error with rtol 1 never exceeds the CFL bound: the same %d steps" % base["steps"], loose["steps"] == base["steps"], "(%d)" % loose["steps"])
_, _, proc = T.run(["-scene", "toro1", "-ts_type", "ssp", "-sph_adapt_error"], expect_fail=True)
T.check("-sph_adapt_error without an embedded pair is refused", proc.returncode == 1 and "embedded error estimate" in proc.stderr)

# --- the step-size floor
_, _, proc = T.run(["-scene", "toro1", "-scene_refine", "0.25", "-sph_dt_floor", "0.1"], expect_fail=True)
T.check("a step below -sph_dt_floor stops the run with a message", proc.returncode == 1 and "below the floor" in proc.stdout + proc.stderr)
# adaptive ARKODE far above the bound (docs/stability.md, "Stability map"): an accepted step leaves two
# particles at the centre a round-off apart, every later stage crosses them and the step collapses;
# the stop names the particles of the last rejected stage
_, _, proc = T.run(P32[:4] + ["-sph_cfl", "4", "-ts_type", "arkode", "-ts_rtol", "1", "-ts_atol", "1"], expect_fail=True)
out = proc.stdout + proc.stderr
crossed = re.search(r"below the floor.*the last rejected stage: particles (\d+) and (\d+) crossed", out)
T.check("a collapsed ARKODE step names the crossing particles (%s)" % (crossed.group(0)[-40:] if crossed else "no match"),
        proc.returncode == 1 and crossed is not None and 100 <= int(crossed.group(1)) < 150)
T.finish()
