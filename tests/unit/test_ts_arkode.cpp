// Unit test of the TS type "arkode" (numerics/ts_arkode): accuracy, exact final time, agreement with
// PETSc's TSRK 4, temporal order of RK4/SSPRK3, the stable-step bound, state-check failures, statistics, csph's N_Vector operations.
#include <cmath>
#include <cstdio>
#include <cstring>

#include <petscts.h>
#include <petsc/private/petscimpl.h> // PetscObjectStateGet

#include "check.hpp"
#include "numerics/nvector_ops.hpp"
#include "numerics/stable_dt.hpp"
#include "numerics/ts_arkode.hpp"

namespace {

enum class Ode { Decay, Nonlinear }; // y' = -y, y = e^-t;  y' = -2 t y^2, y = 1/(1+t^2)

struct Problem {
  Ode ode = Ode::Decay;
  long rhs_evals = 0;
  PetscReal stable_dt = PETSC_MAX_REAL; // returned by the attached stable-step function
  PetscReal min_state = PETSC_MIN_REAL; // states with min(U) <= min_state are not admissible
  PetscReal rhs_error_after = PETSC_MAX_REAL; // the RHS raises a PETSc error beyond this time
  PetscReal max_dt_taken = 0, min_dt_taken = PETSC_MAX_REAL, t_last = 0;
  PetscReal max_dt_next = 0; // largest TSGetTimeStep seen by the monitor (ARKODE's next step)
};

PetscReal Exact(Ode ode, PetscReal t) { return ode == Ode::Decay ? std::exp(-t) : 1 / (1 + t * t); }

PetscErrorCode RHS(TS, PetscReal t, Vec U, Vec F, void *ctx) {
  Problem *p = static_cast<Problem *>(ctx);
  PetscFunctionBeginUser;
  p->rhs_evals++;
  PetscCheck(t <= p->rhs_error_after, PETSC_COMM_SELF, PETSC_ERR_USER, "RHS error requested by the test at t = %g", (double)t);
  if (p->ode == Ode::Decay) {
    PetscCall(VecAXPBY(F, -1.0, 0.0, U));
  } else {
    PetscCall(VecPointwiseMult(F, U, U));
    PetscCall(VecScale(F, -2 * t));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode StableDt(TS, Vec, PetscReal *dt_max, void *ctx) {
  PetscFunctionBeginUser;
  *dt_max = static_cast<Problem *>(ctx)->stable_dt;
  PetscFunctionReturn(0);
}

PetscErrorCode CheckState(TS, PetscReal, Vec U, PetscBool *ok, void *ctx) {
  PetscReal umin;
  PetscFunctionBeginUser;
  PetscCall(VecMin(U, nullptr, &umin));
  *ok = umin > static_cast<Problem *>(ctx)->min_state ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionReturn(0);
}

// Records the steps actually taken (time differences between monitor calls).
PetscErrorCode StepMonitor(TS ts, PetscInt step, PetscReal t, Vec, void *ctx) {
  Problem *p = static_cast<Problem *>(ctx);
  PetscReal dt;
  PetscFunctionBeginUser;
  PetscCall(TSGetTimeStep(ts, &dt));
  if (step > 0) p->max_dt_next = PetscMax(p->max_dt_next, dt);
  if (step > 0) {
    p->max_dt_taken = PetscMax(p->max_dt_taken, t - p->t_last);
    p->min_dt_taken = PetscMin(p->min_dt_taken, t - p->t_last);
  }
  p->t_last = t;
  PetscFunctionReturn(0);
}

struct Run {
  TS ts = nullptr;
  Vec u = nullptr;
  PetscReal y = 0, t = 0; // solution value and TSGetSolveTime
  PetscInt steps = 0, rejections = 0;
  TSConvergedReason reason = TS_CONVERGED_ITERATING;
};

// Solves y(0) = 1 on [0, -ts_max_time] with the options `options` (all given with `prefix`).
PetscErrorCode Solve(const char *prefix, const char *options, Problem *p, Run *r, PetscBool keep = PETSC_FALSE) {
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsInsertString(nullptr, options));
  PetscCall(TSCreate(PETSC_COMM_WORLD, &r->ts));
  PetscCall(TSSetOptionsPrefix(r->ts, prefix));
  PetscCall(TSSetRHSFunction(r->ts, nullptr, RHS, p));
  PetscCall(CsphTSSetStableDt(r->ts, StableDt, p));
  PetscCall(CsphTSSetStateCheck(r->ts, CheckState, p));
  PetscCall(TSMonitorSet(r->ts, StepMonitor, p, nullptr));
  PetscCall(TSSetTime(r->ts, 0.0));
  PetscCall(TSSetExactFinalTime(r->ts, TS_EXACTFINALTIME_MATCHSTEP));
  PetscCall(TSSetFromOptions(r->ts));
  PetscCall(VecCreateMPI(PETSC_COMM_WORLD, PETSC_DECIDE, 1, &r->u));
  PetscCall(VecSet(r->u, 1.0));
  PetscCall(TSSolve(r->ts, r->u));
  PetscCall(VecSum(r->u, &r->y));
  PetscCall(TSGetSolveTime(r->ts, &r->t));
  PetscCall(TSGetStepNumber(r->ts, &r->steps));
  PetscCall(TSGetStepRejections(r->ts, &r->rejections));
  PetscCall(TSGetConvergedReason(r->ts, &r->reason));
  if (!keep) {
    PetscCall(TSDestroy(&r->ts));
    PetscCall(VecDestroy(&r->u));
  }
  PetscFunctionReturn(0);
}

// TSView printed to a temporary file (rank 0), searched for `what`.
PetscErrorCode ViewContains(TS ts, const char *what, PetscBool *found) {
  PetscMPIInt rank;
  PetscViewer viewer;
  char buf[8192] = "";
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  FILE *fp = rank ? nullptr : std::tmpfile();
  PetscCheck(rank || fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "tmpfile() failed");
  PetscCall(PetscViewerASCIIOpenWithFILE(PETSC_COMM_WORLD, fp, &viewer));
  PetscCall(TSView(ts, viewer));
  PetscCall(PetscViewerDestroy(&viewer));
  if (!rank) {
    std::rewind(fp);
    buf[std::fread(buf, 1, sizeof(buf) - 1, fp)] = 0;
    std::fclose(fp);
  }
  PetscMPIInt hit = std::strstr(buf, what) ? 1 : 0;
  PetscCallMPI(MPI_Bcast(&hit, 1, MPI_INT, 0, PETSC_COMM_WORLD));
  *found = hit ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionReturn(0);
}

// Error at t = 1 of `table` with fixed step dt on the nonlinear problem (-ts_adapt_type none).
PetscErrorCode FixedStepError(const char *table, PetscReal dt, PetscReal *err) {
  char options[256];
  Problem p;
  Run r;
  PetscFunctionBeginUser;
  p.ode = Ode::Nonlinear;
  PetscCall(PetscSNPrintf(options, sizeof(options), "-o_ts_type arkode -o_ts_arkode_erk_table %s -o_ts_adapt_type none -o_ts_dt %g -o_ts_max_time 1", table, (double)dt));
  PetscCall(Solve("o_", options, &p, &r));
  *err = PetscAbsReal(r.y - Exact(Ode::Nonlinear, 1.0));
  PetscFunctionReturn(0);
}

PetscErrorCode RunTests() {
  PetscFunctionBeginUser;
  PetscCall(CsphTSRegisterARKode());
  PetscCall(CsphTSRegisterARKode()); // idempotent

  // (a) adaptive, default table, y' = -y to t = 1; (e) ARKODE's statistics of the same run
  {
    Problem p;
    Run r;
    PetscCall(Solve("a_", "-a_ts_type arkode -a_ts_rtol 1e-8 -a_ts_atol 1e-8 -a_ts_max_time 1", &p, &r, PETSC_TRUE));
    csph_test::near("(a) adaptive BS23: |y(1) - exp(-1)|", PetscAbsReal(r.y - std::exp(-1.0)), 0, 1e-6);
    csph_test::near("(a) final time hit exactly", r.t, 1.0, 1e-14);
    csph_test::truth("(a) converged by time", r.reason == TS_CONVERGED_TIME);
    PetscBool table, adaptive;
    PetscCall(ViewContains(r.ts, "ARKODE_BOGACKI_SHAMPINE_4_2_3", &table));
    PetscCall(ViewContains(r.ts, "mode: adaptive", &adaptive));
    csph_test::truth("(a) TSView shows the default table and adaptive mode", table && adaptive);

    long steps, nfe, netf, nother;
    PetscCall(CsphTSARKodeGetStats(r.ts, &steps, &nfe, &netf, &nother));
    std::printf("     stats: %ld steps, %ld RHS, %ld error-test failures, %ld other; TS: %d steps, %d rejections\n", steps, nfe,
                netf, nother, (int)r.steps, (int)r.rejections);
    csph_test::truth("(e) steps and RHS evaluations positive", steps > 0 && nfe > 0);
    csph_test::near("(e) ARKODE steps == TSGetStepNumber", (double)steps, (double)r.steps, 0);
    csph_test::near("(e) ARKODE RHS evaluations == application's RHS count", (double)nfe, (double)p.rhs_evals, 0);
    csph_test::near("(e) BS23 (FSAL): RHS == 1 + 3 (steps + error-test failures)", (double)nfe, 1.0 + 3.0 * (steps + netf), 0);
    csph_test::near("(e) TSGetStepRejections == ARKODE rejections", (double)r.rejections, (double)(netf + nother), 0);

    // the same TS again from t = 0: ARKODE must restart from the new initial data
    PetscReal y1 = r.y;
    PetscInt steps1 = r.steps;
    PetscCall(TSSetTime(r.ts, 0.0));
    PetscCall(TSSetStepNumber(r.ts, 0));
    PetscCall(TSSetTimeStep(r.ts, 0.1));
    PetscCall(VecSet(r.u, 1.0));
    PetscCall(TSSolve(r.ts, r.u));
    PetscCall(VecSum(r.u, &r.y));
    PetscCall(TSGetStepNumber(r.ts, &r.steps));
    csph_test::near("(a) second TSSolve from t = 0 reproduces y(1)", r.y, y1, 1e-15);
    csph_test::near("(a) second TSSolve takes the same number of steps", (double)r.steps, (double)steps1, 0);
    PetscCall(TSDestroy(&r.ts));
    PetscCall(VecDestroy(&r.u));
  }

  // (b) our RK4 in ARKODE vs PETSc's TSRK 4, fixed dt = 0.05
  {
    Problem pa, pp;
    Run ra, rp;
    PetscCall(Solve("b_", "-b_ts_type arkode -b_ts_arkode_erk_table RK4 -b_ts_adapt_type none -b_ts_dt 0.05 -b_ts_max_time 1", &pa, &ra, PETSC_TRUE));
    PetscCall(Solve("p_", "-p_ts_type rk -p_ts_rk_type 4 -p_ts_adapt_type none -p_ts_dt 0.05 -p_ts_max_time 1", &pp, &rp));
    csph_test::near("(b) ARKODE RK4 - PETSc TSRK4 at t = 1 (dt = 0.05)", ra.y - rp.y, 0, 1e-13);
    csph_test::near("(b) same number of steps", (double)ra.steps, (double)rp.steps, 0);
    csph_test::near("(b) final time", ra.t, 1.0, 1e-14);
    long steps, nfe;
    PetscCall(CsphTSARKodeGetStats(ra.ts, &steps, &nfe, nullptr, nullptr));
    csph_test::near("(e) RK4 fixed step: RHS == 1 + 4 steps", (double)nfe, 1.0 + 4.0 * steps, 0);
    PetscBool fixed;
    PetscCall(ViewContains(ra.ts, "mode: fixed step", &fixed));
    csph_test::truth("(b) TSView shows fixed-step mode", fixed);
    PetscCall(TSDestroy(&ra.ts));
    PetscCall(VecDestroy(&ra.u));
  }

  // (c) temporal order on y' = -2 t y^2 (SSPRK3 without -ts_adapt_type none: no embedding, fixed anyway)
  {
    PetscReal e1, e2;
    PetscCall(FixedStepError("RK4", 0.1, &e1));
    PetscCall(FixedStepError("RK4", 0.05, &e2));
    std::printf("     RK4 errors %.3e %.3e\n", (double)e1, (double)e2);
    csph_test::near("(c) measured order of RK4", std::log2(e1 / e2), 4.0, 0.3);
    PetscCall(FixedStepError("SSPRK3", 0.1, &e1));
    PetscCall(FixedStepError("SSPRK3", 0.05, &e2));
    std::printf("     SSPRK3 errors %.3e %.3e\n", (double)e1, (double)e2);
    csph_test::near("(c) measured order of SSPRK3", std::log2(e1 / e2), 3.0, 0.3);
  }

  // (d) adaptive steps bounded by the stable-step function (0.01), tolerances that alone would allow more
  {
    Problem p;
    Run r;
    p.stable_dt = 0.01;
    PetscCall(Solve("d_", "-d_ts_type arkode -d_ts_rtol 1e-3 -d_ts_atol 1e-3 -d_ts_max_time 1", &p, &r));
    std::printf("     steps taken in [%.17g, %.17g], %d steps\n", (double)p.min_dt_taken, (double)p.max_dt_taken, (int)r.steps);
    std::printf("     largest TSGetTimeStep after a step %.17g\n", (double)p.max_dt_next);
    csph_test::truth("(d) no step above the stable dt 0.01 (time differences, 1e-12 relative)", p.max_dt_taken <= 0.01 * (1 + 1e-12));
    csph_test::truth("(d) ARKODE's next step (TSGetTimeStep) never above 0.01", p.max_dt_next <= 0.01);
    csph_test::near("(d) the bound is reached (CFL fraction compensated)", p.max_dt_taken, 0.01, 1e-12);
    csph_test::truth("(d) at least 100 steps", r.steps >= 100);
    csph_test::near("(d) final time", r.t, 1.0, 1e-14);
  }

  // (f) fixed step: an inadmissible stage (y <= 0.5 from t ~ ln 2 on) ends the solve as diverged
  {
    Problem p;
    Run r;
    p.min_state = 0.5;
    PetscCall(PetscOptionsInsertString(nullptr, "-f_ts_error_if_step_fails false"));
    PetscCall(Solve("f_", "-f_ts_type arkode -f_ts_arkode_erk_table RK4 -f_ts_dt 0.1 -f_ts_max_time 2", &p, &r));
    csph_test::truth("(f) fixed step, inadmissible stage: TS_DIVERGED_STEP_REJECTED", r.reason == TS_DIVERGED_STEP_REJECTED);
    csph_test::near("(f) stopped at the last admissible step t = 0.6", r.t, 0.6, 1e-12);
    csph_test::near("(f) solution there is the step's result", r.y, std::exp(-0.6), 1e-6);
    csph_test::near("(f) one rejection", (double)r.rejections, 1, 0);
  }

  // (g) adaptive: an inadmissible stage (y < 0 for the initial step 5) is retried with a smaller step
  {
    Problem p;
    Run r;
    p.min_state = 0.0;
    PetscCall(Solve("g_", "-g_ts_type arkode -g_ts_rtol 1e-8 -g_ts_atol 1e-12 -g_ts_dt 5 -g_ts_max_time 10", &p, &r, PETSC_TRUE));
    long nother;
    PetscCall(CsphTSARKodeGetStats(r.ts, nullptr, nullptr, nullptr, &nother));
    csph_test::truth("(g) adaptive, inadmissible stage: converged", r.reason == TS_CONVERGED_TIME);
    csph_test::truth("(g) inadmissible stages counted (stats and TSGetStepRejections)", nother >= 1 && r.rejections >= nother);
    csph_test::near("(g) y(10) after the retries (relative)", r.y / std::exp(-10.0), 1, 1e-6);
    PetscCall(TSDestroy(&r.ts));
    PetscCall(VecDestroy(&r.u));
  }

  // (h) -ts_max_steps ends the solve like for PETSc's own types
  {
    Problem p;
    Run r;
    PetscCall(Solve("h_", "-h_ts_type arkode -h_ts_max_steps 5 -h_ts_max_time 100", &p, &r));
    csph_test::near("(h) -ts_max_steps 5: TSGetStepNumber", (double)r.steps, 5, 0);
    csph_test::truth("(h) converged by step count", r.reason == TS_CONVERGED_ITS);
  }

  // (i) -ts_exact_final_time stepover: the last step passes max_time
  {
    Problem p;
    Run r;
    PetscCall(Solve("s_", "-s_ts_type arkode -s_ts_arkode_erk_table RK4 -s_ts_dt 0.3 -s_ts_max_time 1 -s_ts_exact_final_time stepover", &p, &r));
    csph_test::near("(i) stepover: solve time 4 x 0.3", r.t, 1.2, 1e-14);
  }

  // (k) a PETSc error raised in the RHS comes back from TSSolve as that error, not a crash
  {
    Problem p;
    TS ts;
    Vec u;
    p.rhs_error_after = 0.5;
    PetscCall(TSCreate(PETSC_COMM_WORLD, &ts));
    PetscCall(TSSetType(ts, CSPH_TSARKODE));
    PetscCall(TSSetRHSFunction(ts, nullptr, RHS, &p));
    PetscCall(TSSetMaxTime(ts, 1.0));
    PetscCall(TSSetExactFinalTime(ts, TS_EXACTFINALTIME_MATCHSTEP));
    PetscCall(VecCreateMPI(PETSC_COMM_WORLD, PETSC_DECIDE, 1, &u));
    PetscCall(VecSet(u, 1.0));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
    const PetscErrorCode ierr = TSSolve(ts, u);
    PetscCall(PetscPopErrorHandler());
    csph_test::near("(k) RHS error propagated by TSSolve (PETSC_ERR_USER)", (double)ierr, (double)PETSC_ERR_USER, 0);
    PetscCall(TSDestroy(&ts));
    PetscCall(VecDestroy(&u));
  }

  // (j) every ARKODE table by name reaches t = 1 accurately (KNOTH_WOLKE has no embedding: fixed dt)
  {
    const char *names[] = {"ARKODE_HEUN_EULER_2_1_2", "ARKODE_BOGACKI_SHAMPINE_4_2_3", "ARKODE_ARK324L2SA_ERK_4_2_3",
                           "ARKODE_ZONNEVELD_5_3_4", "ARKODE_ARK436L2SA_ERK_6_3_4", "ARKODE_SAYFY_ABURUB_6_3_4",
                           "ARKODE_CASH_KARP_6_4_5", "ARKODE_FEHLBERG_6_4_5", "ARKODE_DORMAND_PRINCE_7_4_5",
                           "ARKODE_ARK548L2SA_ERK_8_4_5", "ARKODE_VERNER_8_5_6", "ARKODE_FEHLBERG_13_7_8",
                           "ARKODE_KNOTH_WOLKE_3_3", "ARKODE_ARK437L2SA_ERK_7_3_4", "ARKODE_ARK548L2SAb_ERK_8_4_5"};
    PetscReal worst = 0, worst_t = 0;
    PetscBool modes_ok = PETSC_TRUE;
    for (const char *name : names) {
      char options[256];
      Problem p;
      Run r;
      PetscBool fixed, adaptive;
      PetscCall(PetscSNPrintf(options, sizeof(options), "-t_ts_type arkode -t_ts_arkode_erk_table %s -t_ts_rtol 1e-8 -t_ts_atol 1e-8 -t_ts_dt 0.01 -t_ts_max_steps 1000000 -t_ts_max_time 1", name));
      PetscCall(Solve("t_", options, &p, &r, PETSC_TRUE));
      worst = PetscMax(worst, PetscAbsReal(r.y - std::exp(-1.0)));
      worst_t = PetscMax(worst_t, PetscAbsReal(r.t - 1));
      PetscCall(ViewContains(r.ts, "mode: fixed", &fixed));
      PetscCall(ViewContains(r.ts, "mode: adaptive", &adaptive));
      if (std::strcmp(name, "ARKODE_KNOTH_WOLKE_3_3") ? !adaptive : !fixed) modes_ok = PETSC_FALSE;
      PetscCall(TSDestroy(&r.ts));
      PetscCall(VecDestroy(&r.u));
    }
    csph_test::near("(j) all 15 ARKODE tables: worst |y(1) - exp(-1)|", worst, 0, 1e-6);
    csph_test::near("(j) all 15 ARKODE tables: worst |t_final - 1|", worst_t, 0, 1e-14);
    csph_test::truth("(j) adaptive with an embedding, fixed without", modes_ok);

    // fixed-step order of each ARKODE table (the tables with c_s = 1 need the FSAL workaround)
    const int orders[] = {2, 3, 3, 4, 4, 4, 5, 5, 5, 5, 6, 8, 3, 4, 5};
    PetscReal worst_defect = 0;
    for (int i = 0; i < 15; i++) {
      const PetscReal dt = orders[i] > 5 ? 0.25 : (orders[i] > 3 ? 0.1 : 0.025); // asymptotic, above roundoff
      PetscReal e1, e2;
      PetscCall(FixedStepError(names[i], 2 * dt, &e1));
      PetscCall(FixedStepError(names[i], dt, &e2));
      std::printf("     %-30s order %d measured %.2f (errors %.2e %.2e)\n", names[i], orders[i], (double)std::log2(e1 / e2), (double)e1, (double)e2);
      worst_defect = PetscMax(worst_defect, orders[i] - std::log2(e1 / e2));
    }
    csph_test::truth("(j) fixed step: every ARKODE table within 0.5 of its order or better", worst_defect < 0.5);
  }

  // (l) csph's N_Vector operations (numerics/nvector_ops): the WRMS norm against a long-double sum
  // and nvector_petsc's own, the Vec's object state untouched, clones inheriting every op
  {
    MPI_Comm comm = PETSC_COMM_WORLD;
    SUNContext sunctx;
    PetscCheck(SUNContext_Create(&comm, &sunctx) == 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "SUNContext_Create failed");
    const PetscInt n = 1003; // not a multiple of 4: the tail of the four partial sums
    Vec X, W;
    PetscCall(VecCreateSeq(PETSC_COMM_SELF, n, &X));
    PetscCall(VecDuplicate(X, &W));
    PetscScalar *x, *w;
    PetscCall(VecGetArray(X, &x));
    PetscCall(VecGetArray(W, &w));
    long double sum = 0;
    for (PetscInt i = 0; i < n; i++) { // magnitudes over six decades, as the fields of a state
      x[i] = std::sin(1.0 + i) * std::pow(1e3, (double)(i % 3) - 1.0);
      w[i] = 1.0 / (1e-4 + std::fabs(std::cos(0.5 * i)));
      sum += (long double)x[i] * w[i] * x[i] * w[i];
    }
    PetscCall(VecRestoreArray(X, &x));
    PetscCall(VecRestoreArray(W, &w));
    N_Vector nx = N_VMake_Petsc(X, sunctx), nw = N_VMake_Petsc(W, sunctx);
    const PetscReal library = N_VWrmsNorm_Petsc(nx, nw);
    PetscCall(csph::SetStateNVectorOps(nx));
    PetscObjectState before, after;
    PetscCall(PetscObjectStateGet((PetscObject)X, &before));
    const PetscReal ours = N_VWrmsNorm(nx, nw);
    PetscCall(PetscObjectStateGet((PetscObject)X, &after));
    const PetscReal exact = (PetscReal)std::sqrt(sum / n);
    csph_test::rel("(l) csph's WRMS norm against a long-double sum", ours, exact, 1e-14);
    csph_test::rel("(l) csph's WRMS norm against nvector_petsc's", ours, library, 1e-14);
    csph_test::truth("(l) the norm reads the arrays: the Vec's object state is unchanged", before == after);
    N_Vector clone = N_VClone(nx);
    csph_test::truth("(l) a clone has csph's norm and the fused linear combination",
                     clone->ops->nvwrmsnorm == nx->ops->nvwrmsnorm && clone->ops->nvwsqrsumlocal == nx->ops->nvwsqrsumlocal &&
                       clone->ops->nvlinearcombination != nullptr);
    N_VDestroy(clone);

    // the error weights in one pass: the same bits as ARKODE's five (nvector_petsc's ops, as arkEwtSetSS)
    const PetscReal rtol = 1e-4, atol = 1e-7;
    Vec E;
    PetscCall(VecDuplicate(X, &E));
    PetscBool positive;
    PetscCall(csph::ErrorWeights(X, rtol, atol, E, &positive));
    N_Vector tmp = N_VClone(nw);
    N_VAbs_Petsc(nx, tmp);
    N_VScale_Petsc(rtol, tmp, tmp);
    N_VAddConst_Petsc(tmp, atol, tmp);
    N_VInv_Petsc(tmp, nw); // W now holds ARKODE's weights
    PetscBool same;
    PetscCall(VecEqual(E, W, &same));
    csph_test::truth("(l) error weights: the same bits as N_VAbs, N_VScale, N_VAddConst, N_VInv", same && positive);
    PetscScalar *xa;
    PetscCall(VecGetArray(X, &xa));
    xa[7] = 0; // with atol = 0 that weight would be infinite: ARKODE's own check refuses it
    PetscCall(VecRestoreArray(X, &xa));
    PetscCall(csph::ErrorWeights(X, rtol, 0.0, E, &positive));
    csph_test::truth("(l) error weights: atol = 0 at y_i = 0 is reported", !positive);
    N_VDestroy(tmp);
    PetscCall(VecDestroy(&E));
    N_VDestroy(nx);
    N_VDestroy(nw);
    PetscCall(VecDestroy(&X));
    PetscCall(VecDestroy(&W));
    SUNContext_Free(&sunctx);
  }
  PetscFunctionReturn(0);
}
} // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(RunTests());
  PetscCall(PetscFinalize());
  return csph_test::finish();
}
