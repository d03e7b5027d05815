// TS type "arkode": SUNDIALS ARKODE ERKStep (adaptive or fixed-step explicit RK) as a PETSc TS implementation.
// References: D. R. Reynolds et al., ARKODE User Guide (SUNDIALS 6.4, ERKStep); PETSc TS manual and TS impls (3.18).
#include "numerics/ts_arkode.hpp"

#include <cstdio> // arkode_butcher.h uses FILE without including <stdio.h>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <petsc/private/tsimpl.h>

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_petsc.h>

#include "numerics/nvector_ops.hpp"
#include "numerics/stable_dt.hpp"

static_assert(sizeof(realtype) == sizeof(PetscReal), "SUNDIALS and PETSc must use the same real type");

namespace {

// ARKODE's names (ARKodeButcherTable_LoadERKByName) followed by csph's own tables.
const char *const kTableNames[] = {
  "ARKODE_HEUN_EULER_2_1_2",     "ARKODE_BOGACKI_SHAMPINE_4_2_3", "ARKODE_ARK324L2SA_ERK_4_2_3",
  "ARKODE_ZONNEVELD_5_3_4",      "ARKODE_ARK436L2SA_ERK_6_3_4",   "ARKODE_SAYFY_ABURUB_6_3_4",
  "ARKODE_CASH_KARP_6_4_5",      "ARKODE_FEHLBERG_6_4_5",         "ARKODE_DORMAND_PRINCE_7_4_5",
  "ARKODE_ARK548L2SA_ERK_8_4_5", "ARKODE_VERNER_8_5_6",           "ARKODE_FEHLBERG_13_7_8",
  "ARKODE_KNOTH_WOLKE_3_3",      "ARKODE_ARK437L2SA_ERK_7_3_4",   "ARKODE_ARK548L2SAb_ERK_8_4_5",
  "SSPRK3",                      "RK4"};
const PetscInt kNumTables = sizeof(kTableNames) / sizeof(kTableNames[0]);
const PetscInt kDefaultTable = 1; // ARKODE_BOGACKI_SHAMPINE_4_2_3: 3rd order, FSAL, 2nd-order embedding

// ARKODE multiplies the stable step it is given by its CFL fraction and refuses a fraction >= 1,
// so the default 0.5 is set explicitly and ARKODE is handed dt_max / 0.5 (exact in binary).
const realtype kCflFraction = 0.5;

struct TS_ARKode {
  PetscInt table = kDefaultTable; // index into kTableNames

  // ARKODE objects, created at the first step after TSSetUp (ARKodeCreateMemory)
  MPI_Comm comm = MPI_COMM_NULL; // SUNContext_Create keeps a pointer to it
  SUNContext sunctx = nullptr;
  ARKodeButcherTable B = nullptr;
  PetscBool fsal_stage_added = PETSC_FALSE; // B has the extra stage of MakeFSALIfNeeded
  N_Vector y = nullptr; // wraps ts->vec_sol (N_VMake_Petsc, no copy)
  void *mem = nullptr;
  PetscBool adaptive = PETSC_FALSE;

  // what ARKODE last saw of the TS, to detect restarts (new initial data, TSSetTime, TSSetTimeStep)
  PetscObjectId vec_id = 0;
  PetscObjectState vec_state = 0;
  PetscReal t_sync = 0, dt_sync = 0;
  PetscBool need_reset = PETSC_TRUE;
  PetscReal dt_fixed = 0; // requested step of fixed-step mode
  PetscBool cfl_steps = PETSC_FALSE; // fixed-step mode because the table has no embedding: every step at the CFL bound

  // set by the callbacks ARKODE calls
  PetscErrorCode callback_ierr = 0;
  PetscReal rtol = 0, atol = 0; // scalar tolerances: ARKodeErrorWeights
  PetscBool stage_rejected = PETSC_FALSE;
  PetscReal stage_reject_time = 0;
  long n_inadmissible = 0;
};

TS_ARKode *GetData(TS ts) { return static_cast<TS_ARKode *>(ts->data); }

PetscErrorCode ARKodeCheck(int flag, const char *call) {
  PetscFunctionBeginUser;
  if (flag < 0) {
    char *name = ERKStepGetReturnFlagName(flag); // malloc'ed by SUNDIALS
    char msg[128];
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "%s", name ? name : "?"));
    free(name);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s failed: %s (%d)", call, msg, flag);
  }
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// Butcher tables
// ---------------------------------------------------------------------------------------------

PetscErrorCode LoadTable(PetscInt index, ARKodeButcherTable *B) {
  PetscFunctionBeginUser;
  const char *name = kTableNames[index];
  if (!std::strcmp(name, "SSPRK3")) { // Shu & Osher (1988), as a Butcher table
    realtype c[3] = {0, 1, 0.5};
    realtype A[9] = {0, 0, 0, 1, 0, 0, 0.25, 0.25, 0};
    realtype b[3] = {1.0 / 6, 1.0 / 6, 2.0 / 3};
    *B = ARKodeButcherTable_Create(3, 3, 0, c, A, b, nullptr);
  } else if (!std::strcmp(name, "RK4")) { // classical fourth-order Runge-Kutta
    realtype c[4] = {0, 0.5, 0.5, 1};
    realtype A[16] = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0};
    realtype b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
    *B = ARKodeButcherTable_Create(4, 4, 0, c, A, b, nullptr);
  } else {
    *B = ARKodeButcherTable_LoadERKByName(name);
  }
  PetscCheck(*B, PETSC_COMM_SELF, PETSC_ERR_LIB, "Could not create the Butcher table %s", name);
  if (index >= kNumTables - 2) { // our own tables: verify the order conditions once
    int q, p;
    PetscCheck(ARKodeButcherTable_CheckOrder(*B, &q, &p, nullptr) == 0 && q == (*B)->q, PETSC_COMM_SELF,
               PETSC_ERR_PLIB, "Butcher table %s fails its order conditions (order %d)", name, q);
  }
  PetscFunctionReturn(0);
}

PetscBool TableIsEmbedded(ARKodeButcherTable B) { return (B->d && B->p > 0) ? PETSC_TRUE : PETSC_FALSE; }

// ERKStep 6.4 treats every table whose last node is c_s = 1 as FSAL: it reuses the last stage's RHS
// as f(t_n+1, y_n+1) even when that stage is not y_n+1 (b != A[s-1]), e.g. RK4, Heun-Euler, Verner,
// Fehlberg 13, which silently loses accuracy. Such a table gets the extra stage y_n+1 (A row = b,
// c = 1, b = d = 0): the method is unchanged, now truly FSAL, at the s RHS per step it costs anyway.
PetscErrorCode MakeFSALIfNeeded(ARKodeButcherTable *B, PetscBool *augmented) {
  const ARKodeButcherTable T = *B;
  const int s = T->stages, n = s + 1;
  PetscFunctionBeginUser;
  *augmented = PETSC_FALSE;
  PetscBool fsal = PETSC_TRUE;
  for (int j = 0; j < s; j++) fsal = (fsal && PetscAbsReal(T->b[j] - T->A[s - 1][j]) <= 1e-14) ? PETSC_TRUE : PETSC_FALSE;
  if (PetscAbsReal(T->c[s - 1] - 1) > 1e-14 || fsal) PetscFunctionReturn(0);
  std::vector<realtype> c(n, 0), A(n * n, 0), b(n, 0), d(n, 0);
  for (int i = 0; i < s; i++) {
    c[i] = T->c[i];
    b[i] = T->b[i];
    d[i] = T->d ? T->d[i] : 0;
    for (int j = 0; j < i; j++) A[i * n + j] = T->A[i][j];
    A[s * n + i] = T->b[i];
  }
  c[s] = 1;
  *B = ARKodeButcherTable_Create(n, T->q, T->p, c.data(), A.data(), b.data(), T->d ? d.data() : nullptr);
  ARKodeButcherTable_Free(T);
  PetscCheck(*B, PETSC_COMM_SELF, PETSC_ERR_LIB, "ARKodeButcherTable_Create failed");
  *augmented = PETSC_TRUE;
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// Callbacks given to ARKODE (C interface: they store PETSc errors and return a nonzero flag)
// ---------------------------------------------------------------------------------------------

// A stage: admissibility (CsphTSCheckState, TSFunctionDomainError), then the TS's RHS function.
PetscErrorCode EvaluateStage(TS ts, PetscReal t, Vec Y, Vec F, PetscBool *admissible) {
  TS_ARKode *ark = GetData(ts);
  PetscFunctionBeginUser;
  PetscBool domain_ok;
  PetscCall(CsphTSCheckState(ts, t, Y, admissible));
  PetscCall(TSFunctionDomainError(ts, t, Y, &domain_ok)); // also on a rejected stage: the application may say what is wrong
  *admissible = (PetscBool)(*admissible && domain_ok);
  if (!*admissible) {
    ark->stage_rejected = PETSC_TRUE;
    ark->stage_reject_time = t;
    PetscFunctionReturn(0);
  }
  PetscCall(TSPreStage(ts, t));
  PetscCall(TSComputeRHSFunction(ts, t, Y, F));
  PetscFunctionReturn(0);
}

int ARKodeRHS(realtype t, N_Vector y, N_Vector ydot, void *ctx) {
  TS ts = static_cast<TS>(ctx);
  PetscBool admissible;
  PetscErrorCode ierr = EvaluateStage(ts, t, N_VGetVector_Petsc(y), N_VGetVector_Petsc(ydot), &admissible);
  if (ierr) {
    GetData(ts)->callback_ierr = ierr;
    return -1; // unrecoverable
  }
  // "Recoverable": ERKStep 6.4 nevertheless stops (ARK_UNREC_RHSFUNC_ERR); TSStep_ARKode retries.
  return admissible ? 0 : 1;
}

int ARKodeErrorWeights(N_Vector y, N_Vector ewt, void *ctx) {
  TS ts = static_cast<TS>(ctx);
  TS_ARKode *ark = GetData(ts);
  PetscBool positive;
  PetscErrorCode ierr = csph::ErrorWeights(N_VGetVector_Petsc(y), ark->rtol, ark->atol, N_VGetVector_Petsc(ewt), &positive);
  if (ierr) {
    ark->callback_ierr = ierr;
    return -1;
  }
  return positive ? 0 : -1; // ARKODE then stops: a zero absolute tolerance at y_i = 0
}

PetscErrorCode EvaluateStableDt(TS ts, Vec Y, realtype *hstab) {
  PetscReal dt_max;
  PetscFunctionBeginUser;
  PetscCall(CsphTSGetStableDt(ts, Y, &dt_max));
  PetscCheck(dt_max > 0, PetscObjectComm((PetscObject)ts), PETSC_ERR_PLIB, "Stable-step function returned dt_max = %g",
             (double)dt_max);
  *hstab = dt_max < PETSC_MAX_REAL / 4 ? dt_max / kCflFraction : 0; // 0: no restriction for ARKODE
  PetscFunctionReturn(0);
}

int ARKodeStableDt(N_Vector y, realtype, realtype *hstab, void *ctx) {
  TS ts = static_cast<TS>(ctx);
  PetscErrorCode ierr = EvaluateStableDt(ts, N_VGetVector_Petsc(y), hstab);
  if (ierr) {
    GetData(ts)->callback_ierr = ierr;
    return -1;
  }
  return 0;
}

// ARKODE's messages (including those of the rejected stages retried here) go to -info, not stderr.
void ARKodeErrorHandler(int code, const char *module, const char *function, char *msg, void *ctx) {
  (void)PetscInfo(static_cast<TS>(ctx), "ARKODE %s::%s (flag %d): %s\n", module, function, code, msg);
}

// ---------------------------------------------------------------------------------------------
// ARKODE memory and its synchronisation with the TS
// ---------------------------------------------------------------------------------------------

PetscErrorCode ARKodeDestroyMemory(TS ts) {
  TS_ARKode *ark = GetData(ts);
  PetscFunctionBeginUser;
  if (ark->mem) ERKStepFree(&ark->mem);
  if (ark->y) N_VDestroy(ark->y); // the wrapper only: ts->vec_sol is not owned
  if (ark->B) ARKodeButcherTable_Free(ark->B);
  if (ark->sunctx) PetscCheck(SUNContext_Free(&ark->sunctx) == 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "SUNContext_Free failed");
  ark->mem = nullptr;
  ark->y = nullptr;
  ark->B = nullptr;
  ark->sunctx = nullptr;
  ark->n_inadmissible = 0;
  PetscFunctionReturn(0);
}

// Adaptive mode: the table has an embedding and the TSAdapt is not "none".
PetscErrorCode WantsAdaptive(TS ts, ARKodeButcherTable B, PetscBool *adaptive) {
  TSAdapt adapt;
  PetscBool adapt_none;
  PetscFunctionBeginUser;
  PetscCall(TSGetAdapt(ts, &adapt));
  PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTNONE, &adapt_none));
  *adaptive = (TableIsEmbedded(B) && !adapt_none) ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionReturn(0);
}

PetscErrorCode ARKodeCreateMemory(TS ts) {
  TS_ARKode *ark = GetData(ts);
  TSAdapt adapt;
  PetscFunctionBeginUser;
  PetscCall(ARKodeDestroyMemory(ts));
  PetscCall(LoadTable(ark->table, &ark->B));
  PetscCall(MakeFSALIfNeeded(&ark->B, &ark->fsal_stage_added));
  PetscCall(TSGetAdapt(ts, &adapt));
  PetscCall(WantsAdaptive(ts, ark->B, &ark->adaptive));
  {
    PetscBool adapt_none;
    PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTNONE, &adapt_none));
    ark->cfl_steps = (PetscBool)(!ark->adaptive && !adapt_none); // no embedding, but the user did not ask for a fixed step
  }

  ark->comm = PetscObjectComm((PetscObject)ts);
  PetscCheck(SUNContext_Create(&ark->comm, &ark->sunctx) == 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "SUNContext_Create failed");
  ark->y = N_VMake_Petsc(ts->vec_sol, ark->sunctx);
  PetscCheck(ark->y, PETSC_COMM_SELF, PETSC_ERR_LIB, "N_VMake_Petsc failed");
  PetscCall(csph::SetStateNVectorOps(ark->y)); // fused sums through VecMAXPY, a faster error norm; clones inherit them
  ark->mem = ERKStepCreate(ARKodeRHS, ts->ptime, ark->y, ark->sunctx);
  PetscCheck(ark->mem, PETSC_COMM_SELF, PETSC_ERR_LIB, "ERKStepCreate failed");
  PetscCall(ARKodeCheck(ERKStepSetUserData(ark->mem, ts), "ERKStepSetUserData"));
  PetscCall(ARKodeCheck(ERKStepSetErrHandlerFn(ark->mem, ARKodeErrorHandler, ts), "ERKStepSetErrHandlerFn"));
  PetscCall(ARKodeCheck(ERKStepSetTable(ark->mem, ark->B), "ERKStepSetTable"));
  if (ark->adaptive) {
    PetscReal atol, rtol, hmin, hmax;
    Vec vatol, vrtol;
    PetscCall(TSGetTolerances(ts, &atol, &vatol, &rtol, &vrtol));
    PetscCheck(!vrtol, PetscObjectComm((PetscObject)ts), PETSC_ERR_SUP, "ARKODE takes a scalar relative tolerance only");
    PetscCheck(rtol >= 0 && (vatol || atol >= 0), PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_OUTOFRANGE,
               "ARKODE needs -ts_rtol >= 0 and -ts_atol >= 0 (got rtol = %g, atol = %g)", (double)rtol, (double)atol);
    if (vatol) {
      N_Vector nv_atol = N_VMake_Petsc(vatol, ark->sunctx); // ARKODE copies it
      PetscCall(ARKodeCheck(ERKStepSVtolerances(ark->mem, rtol, nv_atol), "ERKStepSVtolerances"));
      N_VDestroy(nv_atol);
    } else { // ARKODE's weights for scalar tolerances, in one pass (numerics/nvector_ops.hpp)
      ark->rtol = rtol;
      ark->atol = atol;
      PetscCall(ARKodeCheck(ERKStepWFtolerances(ark->mem, ARKodeErrorWeights), "ERKStepWFtolerances"));
    }
    PetscCall(ARKodeCheck(ERKStepSetStabilityFn(ark->mem, ARKodeStableDt, ts), "ERKStepSetStabilityFn"));
    PetscCall(ARKodeCheck(ERKStepSetCFLFraction(ark->mem, kCflFraction), "ERKStepSetCFLFraction"));
    PetscCall(TSAdaptGetStepLimits(adapt, &hmin, &hmax));
    PetscCall(ARKodeCheck(ERKStepSetMinStep(ark->mem, hmin), "ERKStepSetMinStep"));
    PetscCall(ARKodeCheck(ERKStepSetMaxStep(ark->mem, hmax), "ERKStepSetMaxStep"));
    if (ts->max_reject >= 0) PetscCall(ARKodeCheck(ERKStepSetMaxErrTestFails(ark->mem, (int)ts->max_reject), "ERKStepSetMaxErrTestFails"));
  } else {
    PetscCall(ARKodeCheck(ERKStepSetFixedStep(ark->mem, ts->time_step), "ERKStepSetFixedStep"));
  }
  PetscCall(PetscObjectGetId((PetscObject)ts->vec_sol, &ark->vec_id));
  ark->dt_fixed = ts->time_step;
  ark->dt_sync = ts->time_step;
  ark->need_reset = PETSC_TRUE;
  PetscCall(PetscInfo(ts, "ARKODE ERKStep created: table %s, %s\n", kTableNames[ark->table], ark->adaptive ? "adaptive" : "fixed step"));
  PetscFunctionReturn(0);
}

// Before a step: restart ARKODE from (ts->ptime, ts->vec_sol) if the TS moved on without it
// (new TSSolve, TSRestartStep after a post-step change, TSSetTime, a modified solution, a
// TSSetTimeStep in adaptive mode). ARKODE keeps its own copy of the state, so this matters.
PetscErrorCode ARKodeSyncWithTS(TS ts) {
  TS_ARKode *ark = GetData(ts);
  PetscObjectId id;
  PetscObjectState state;
  PetscFunctionBeginUser;
  PetscCall(PetscObjectGetId((PetscObject)ts->vec_sol, &id));
  if (ark->mem) { // a new solution Vec or a changed TSAdapt type needs a new ARKODE memory
    PetscBool adaptive;
    PetscCall(WantsAdaptive(ts, ark->B, &adaptive));
    if (id != ark->vec_id || adaptive != ark->adaptive) PetscCall(ARKodeDestroyMemory(ts));
  }
  if (!ark->mem) PetscCall(ARKodeCreateMemory(ts));
  PetscCall(PetscObjectStateGet((PetscObject)ts->vec_sol, &state));
  const PetscBool new_dt = ts->time_step != ark->dt_sync ? PETSC_TRUE : PETSC_FALSE;
  if (!ark->adaptive && new_dt) ark->dt_fixed = ts->time_step;
  if (ts->steprestart || ark->need_reset || ts->ptime != ark->t_sync || state != ark->vec_state || (ark->adaptive && new_dt)) {
    if (ark->adaptive) { // ERKStepReset uses the initial step last set, so always set it
      PetscReal dt_max;
      PetscCall(CsphTSGetStableDt(ts, ts->vec_sol, &dt_max));
      PetscCall(ARKodeCheck(ERKStepSetInitStep(ark->mem, PetscMin(ts->time_step, dt_max)), "ERKStepSetInitStep"));
    }
    PetscCall(ARKodeCheck(ERKStepReset(ark->mem, ts->ptime, ark->y), "ERKStepReset"));
    PetscCall(PetscInfo(ts, "ARKODE (re)started at t = %g\n", (double)ts->ptime));
    ark->need_reset = PETSC_FALSE;
  }
  PetscFunctionReturn(0);
}

// ARKODE's stop time: the next TSSetTimeSpan point or -ts_max_time (never passed), or none.
PetscReal StopTime(TS ts) {
  PetscReal t = PETSC_MAX_REAL;
  if (ts->exact_final_time != TS_EXACTFINALTIME_STEPOVER && ts->max_time > ts->ptime) t = ts->max_time;
  if (ts->tspan && ts->tspan->spanctr < ts->tspan->num_span_times) {
    const PetscReal tspan = ts->tspan->span_times[ts->tspan->spanctr];
    if (tspan > ts->ptime) t = PetscMin(t, tspan);
  }
  return t;
}

// ---------------------------------------------------------------------------------------------
// TS operations
// ---------------------------------------------------------------------------------------------

PetscErrorCode TSSetUp_ARKode(TS ts) {
  TSRHSFunction rhs;
  TSIFunction ifun;
  PetscFunctionBeginUser;
  PetscCall(TSGetRHSFunction(ts, nullptr, &rhs, nullptr));
  PetscCall(TSGetIFunction(ts, nullptr, &ifun, nullptr));
  PetscCheck(rhs && !ifun, PetscObjectComm((PetscObject)ts), PETSC_ERR_SUP,
             "TS type arkode integrates U_t = G(t,U) given with TSSetRHSFunction() only");
  PetscFunctionReturn(0);
}

// One TSStep is one ARKODE internal step (ARK_ONE_STEP), retried here when a stage is inadmissible.
PetscErrorCode TSStep_ARKode(TS ts) {
  TS_ARKode *ark = GetData(ts);
  const PetscReal t0 = ts->ptime;
  PetscInt inadmissible = 0;
  long netf0, netf1;
  realtype tret;
  PetscFunctionBeginUser;
  PetscCall(ARKodeSyncWithTS(ts));
  const PetscReal tstop = StopTime(ts);
  PetscCall(ARKodeCheck(ERKStepSetStopTime(ark->mem, tstop), "ERKStepSetStopTime"));
  PetscCall(ARKodeCheck(ERKStepGetNumErrTestFails(ark->mem, &netf0), "ERKStepGetNumErrTestFails"));
  for (;;) {
    if (!ark->adaptive) {
      PetscReal dt_max;
      PetscCall(CsphTSGetStableDt(ts, ts->vec_sol, &dt_max));
      // -ts_adapt_type none: the requested step, never above the bound; a table without an
      // embedding under any other adaptor: the CFL bound itself, step after step
      const PetscReal h = ark->cfl_steps && dt_max < PETSC_MAX_REAL ? dt_max : PetscMin(ark->dt_fixed, dt_max);
      PetscCheck(h > 0, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_OUTOFRANGE, "Fixed step %g is not positive", (double)h);
      PetscCall(ARKodeCheck(ERKStepSetFixedStep(ark->mem, h), "ERKStepSetFixedStep")); // applies to the next step
    }
    ark->stage_rejected = PETSC_FALSE;
    const int flag = ERKStepEvolve(ark->mem, tstop, ark->y, &tret, ARK_ONE_STEP);
    if (ark->callback_ierr) {
      const PetscErrorCode ierr = ark->callback_ierr;
      ark->callback_ierr = 0;
      ark->need_reset = PETSC_TRUE;
      PetscCall(ierr);
    }
    if (flag >= 0) break; // ARK_SUCCESS or ARK_TSTOP_RETURN

    // A failed ARKODE step leaves ts->vec_sol at t0 but may leave ARKODE's stage data stale.
    ark->need_reset = PETSC_TRUE;
    if (!ark->stage_rejected) {
      PetscCheck(flag == ARK_ERR_FAILURE || flag == ARK_TOO_MUCH_ACC || flag == ARK_TOO_MUCH_WORK, PetscObjectComm((PetscObject)ts),
                 PETSC_ERR_LIB, "ERKStepEvolve failed at t = %g with flag %d", (double)t0, flag);
      PetscCall(PetscInfo(ts, "Step %" PetscInt_FMT " from t = %g: ARKODE gave up (flag %d)\n", ts->steps, (double)t0, flag));
      ts->reason = TS_DIVERGED_STEP_REJECTED;
      PetscFunctionReturn(0);
    }
    ts->reject++;
    ark->n_inadmissible++;
    inadmissible++;
    realtype h;
    PetscCall(ARKodeCheck(ERKStepGetCurrentStep(ark->mem, &h), "ERKStepGetCurrentStep"));
    if (!ark->adaptive || (ts->max_reject >= 0 && inadmissible > ts->max_reject)) {
      PetscCall(PetscInfo(ts, "Step %" PetscInt_FMT " from t = %g with h = %g: the stage state at t = %g is not admissible (CsphTSCheckState/TSFunctionDomainError); %s\n",
                          ts->steps, (double)t0, (double)h, (double)ark->stage_reject_time,
                          ark->adaptive ? "too many retries" : "a fixed-step method cannot shrink the step"));
      ts->reason = TS_DIVERGED_STEP_REJECTED;
      PetscFunctionReturn(0);
    }
    const PetscReal h_retry = h * ts->adapt->scale_solve_failed;
    PetscCall(PetscInfo(ts, "Step %" PetscInt_FMT " from t = %g with h = %g: stage state at t = %g not admissible, retrying with h = %g\n",
                        ts->steps, (double)t0, (double)h, (double)ark->stage_reject_time, (double)h_retry));
    PetscCall(ARKodeCheck(ERKStepSetInitStep(ark->mem, h_retry), "ERKStepSetInitStep"));
    PetscCall(ARKodeCheck(ERKStepReset(ark->mem, t0, ark->y), "ERKStepReset"));
    ark->need_reset = PETSC_FALSE;
  }

  PetscCall(ARKodeCheck(ERKStepGetNumErrTestFails(ark->mem, &netf1), "ERKStepGetNumErrTestFails"));
  ts->reject += (PetscInt)(netf1 - netf0);
  ts->ptime = tret; // == tstop exactly on ARK_TSTOP_RETURN
  if (ark->adaptive) {
    realtype h_next;
    PetscCall(ARKodeCheck(ERKStepGetCurrentStep(ark->mem, &h_next), "ERKStepGetCurrentStep"));
    ts->time_step = h_next;
  } else {
    ts->time_step = ark->dt_fixed; // the requested step; the step just taken is ptime - ptime_prev
  }
  ark->t_sync = ts->ptime;
  ark->dt_sync = ts->time_step;
  PetscCall(PetscObjectStateGet((PetscObject)ts->vec_sol, &ark->vec_state));
  PetscFunctionReturn(0);
}

PetscErrorCode TSReset_ARKode(TS ts) {
  PetscFunctionBeginUser;
  PetscCall(ARKodeDestroyMemory(ts));
  PetscFunctionReturn(0);
}

PetscErrorCode TSARKodeSetTable_ARKode(TS ts, const char name[]) {
  TS_ARKode *ark = GetData(ts);
  PetscFunctionBeginUser;
  for (PetscInt i = 0; i < kNumTables; i++) {
    PetscBool match;
    PetscCall(PetscStrcmp(name, kTableNames[i], &match));
    if (!match) continue;
    if (i != ark->table && ark->mem) PetscCall(ARKodeDestroyMemory(ts)); // rebuilt at the next step
    ark->table = i;
    PetscFunctionReturn(0);
  }
  SETERRQ(PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown ERK table %s (see -help)", name);
}

PetscErrorCode TSSetFromOptions_ARKode(TS ts, PetscOptionItems *PetscOptionsObject) {
  TS_ARKode *ark = GetData(ts);
  PetscInt table = ark->table;
  PetscBool set;
  PetscFunctionBeginUser;
  PetscOptionsHeadBegin(PetscOptionsObject, "ARKODE ERKStep options");
  PetscCall(PetscOptionsEList("-ts_arkode_erk_table",
                              "Butcher table: ARKODE's name, or SSPRK3/RK4 (no embedding: fixed step); "
                              "default ARKODE_BOGACKI_SHAMPINE_4_2_3, adaptive unless -ts_adapt_type none",
                              "CsphTSARKodeSetTable", kTableNames, kNumTables, kTableNames[table], &table, &set));
  if (set) PetscCall(TSARKodeSetTable_ARKode(ts, kTableNames[table]));
  PetscOptionsHeadEnd();
  PetscFunctionReturn(0);
}

PetscErrorCode TSView_ARKode(TS ts, PetscViewer viewer) {
  TS_ARKode *ark = GetData(ts);
  PetscBool ascii;
  PetscFunctionBeginUser;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &ascii));
  if (!ascii) PetscFunctionReturn(0);
  char table[256] = "";
  if (ark->B) {
    PetscCall(PetscSNPrintf(table, sizeof(table), ": %d stages, order %d, embedding order %d%s", ark->B->stages - (ark->fsal_stage_added ? 1 : 0), ark->B->q,
                            ark->B->p, ark->fsal_stage_added ? " (+ stage y_n+1: ARKODE 6.4 takes c_s = 1 for FSAL)" : ""));
  }
  PetscCall(PetscViewerASCIIPrintf(viewer, "  ARKODE ERKStep (SUNDIALS %s), Butcher table %s%s\n", SUNDIALS_VERSION, kTableNames[ark->table], table));
  if (!ark->mem) {
    PetscCall(PetscViewerASCIIPrintf(viewer, "  mode: adaptive if the table has an embedding and -ts_adapt_type is not none (decided at the first step)\n"));
    PetscFunctionReturn(0);
  }
  if (ark->adaptive) {
    PetscCall(PetscViewerASCIIPrintf(viewer, "  mode: adaptive (ARKODE error control), rtol %g, atol %g%s; steps bounded by CsphTSGetStableDt\n",
                                     (double)ts->rtol, (double)ts->atol, ts->vatol ? " (vector)" : ""));
  } else {
    PetscCall(PetscViewerASCIIPrintf(viewer, "  mode: fixed step %g, each step min(dt, CsphTSGetStableDt)\n", (double)ark->dt_fixed));
  }
  PetscCall(PetscViewerASCIIPrintf(viewer, "  output times: %s\n",
                                   ts->exact_final_time == TS_EXACTFINALTIME_STEPOVER ? "stepped over" : "hit exactly (ARKODE stop time)"));
  long nst, nfe, netf, attempts;
  PetscCall(ARKodeCheck(ERKStepGetNumSteps(ark->mem, &nst), "ERKStepGetNumSteps"));
  PetscCall(ARKodeCheck(ERKStepGetNumStepAttempts(ark->mem, &attempts), "ERKStepGetNumStepAttempts"));
  PetscCall(ARKodeCheck(ERKStepGetNumRhsEvals(ark->mem, &nfe), "ERKStepGetNumRhsEvals"));
  PetscCall(ARKodeCheck(ERKStepGetNumErrTestFails(ark->mem, &netf), "ERKStepGetNumErrTestFails"));
  PetscCall(PetscViewerASCIIPrintf(viewer, "  ARKODE: %ld steps, %ld attempts, %ld RHS evaluations, %ld error-test failures, %ld inadmissible-stage retries\n",
                                   nst, attempts, nfe, netf, ark->n_inadmissible));
  PetscCall(PetscViewerASCIIPrintf(viewer, "  (the TSAdapt below only selects the mode and gives -ts_adapt_dt_min/-ts_adapt_dt_max)\n"));
  PetscFunctionReturn(0);
}

PetscErrorCode TSARKodeGetStats_ARKode(TS ts, long *steps, long *rhs_evals, long *rejected_err, long *rejected_other) {
  TS_ARKode *ark = GetData(ts);
  long nst = 0, nfe = 0, netf = 0;
  PetscFunctionBeginUser;
  if (ark->mem) {
    PetscCall(ARKodeCheck(ERKStepGetNumSteps(ark->mem, &nst), "ERKStepGetNumSteps"));
    PetscCall(ARKodeCheck(ERKStepGetNumRhsEvals(ark->mem, &nfe), "ERKStepGetNumRhsEvals"));
    PetscCall(ARKodeCheck(ERKStepGetNumErrTestFails(ark->mem, &netf), "ERKStepGetNumErrTestFails"));
  }
  if (steps) *steps = nst;
  if (rhs_evals) *rhs_evals = nfe;
  if (rejected_err) *rejected_err = netf;
  if (rejected_other) *rejected_other = ark->n_inadmissible;
  PetscFunctionReturn(0);
}

PetscErrorCode TSDestroy_ARKode(TS ts) {
  PetscFunctionBeginUser;
  PetscCall(ARKodeDestroyMemory(ts));
  delete GetData(ts);
  ts->data = nullptr;
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "CsphTSARKodeSetTable_C", nullptr));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "CsphTSARKodeGetStats_C", nullptr));
  PetscFunctionReturn(0);
}

PetscErrorCode TSCreate_ARKode(TS ts) {
  PetscFunctionBeginUser;
  ts->data = new TS_ARKode;
  ts->ops->setup = TSSetUp_ARKode;
  ts->ops->step = TSStep_ARKode;
  ts->ops->reset = TSReset_ARKode;
  ts->ops->destroy = TSDestroy_ARKode;
  ts->ops->setfromoptions = TSSetFromOptions_ARKode;
  ts->ops->view = TSView_ARKode;
  ts->usessnes = PETSC_FALSE;
  ts->default_adapt_type = TSADAPTBASIC; // only its type is read: "none" selects fixed-step mode
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "CsphTSARKodeSetTable_C", TSARKodeSetTable_ARKode));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "CsphTSARKodeGetStats_C", TSARKodeGetStats_ARKode));
  PetscFunctionReturn(0);
}

PetscBool registered = PETSC_FALSE;

PetscErrorCode ForgetRegistration(void) {
  PetscFunctionBeginUser;
  registered = PETSC_FALSE; // PetscFinalize clears TSList; a new PetscInitialize needs a new TSRegister
  PetscFunctionReturn(0);
}
} // namespace

PetscErrorCode CsphTSRegisterARKode(void) {
  PetscFunctionBeginUser;
  if (registered) PetscFunctionReturn(0);
  PetscCall(TSRegister(CSPH_TSARKODE, TSCreate_ARKode));
  PetscCall(PetscRegisterFinalize(ForgetRegistration));
  registered = PETSC_TRUE;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSARKodeSetTable(TS ts, const char name[]) {
  PetscFunctionBeginUser;
  PetscValidHeaderSpecific(ts, TS_CLASSID, 1);
  PetscTryMethod(ts, "CsphTSARKodeSetTable_C", (TS, const char[]), (ts, name));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSARKodeGetStats(TS ts, long *steps, long *rhs_evals, long *rejected_err, long *rejected_other) {
  PetscFunctionBeginUser;
  PetscValidHeaderSpecific(ts, TS_CLASSID, 1);
  PetscUseMethod(ts, "CsphTSARKodeGetStats_C", (TS, long *, long *, long *, long *), (ts, steps, rhs_evals, rejected_err, rejected_other));
  PetscFunctionReturn(0);
}
