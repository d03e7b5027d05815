// sphcfl TSAdapt: accept a step when it kept the CFL bound of its start state and a physical
// state; propose the bound of the new state next (docs/integrators.md). The bound is the
// forward-Euler bound times the method's coefficient (CsphTSGetStepCoefficient: the SSP
// coefficient for TSSSP, 1 otherwise).
// References: PETSc TSAdapt manual pages (TSAdaptRegister, TSAdaptChoose); Toro (2009) §6.3.2.
#include "numerics/adapt_sphcfl.hpp"
#include "numerics/stable_dt.hpp"
#include <petsc/private/tsimpl.h>
#include <cmath>
#include <cstring>

// The step-size coefficient of the method relative to forward Euler (docs/integrators.md): for
// TSSSP its SSP coefficient (rks2 with s stages: s - 1; rks3 with s = n^2 stages: n^2 - n; rk104:
// 6; Ketcheson 2008), so that C = -sph_cfl stays relative to the forward-Euler bound; 1 for every
// other type (TSRK, euler, arkode: C is relative to the forward-Euler bound).
PetscErrorCode CsphTSGetStepCoefficient(TS ts, PetscReal *coef) {
  PetscBool is_ssp;
  PetscFunctionBeginUser;
  *coef = 1;
  PetscCall(PetscObjectTypeCompare((PetscObject)ts, TSSSP, &is_ssp));
  if (!is_ssp) PetscFunctionReturn(0);
  TSSSPType type;
  PetscInt s;
  PetscCall(TSSSPGetType(ts, &type));
  PetscCall(TSSSPGetNumStages(ts, &s));
  if (!std::strcmp(type, TSSSPRKS2)) {
    PetscCheck(s >= 2, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_OUTOFRANGE, "-ts_ssp_type rks2 needs -ts_ssp_nstages >= 2, got %" PetscInt_FMT, s);
    *coef = (PetscReal)(s - 1);
  } else if (!std::strcmp(type, TSSSPRKS3)) {
    const PetscInt n = (PetscInt)(std::sqrt((double)s) + 0.001);
    PetscCheck(n >= 2 && n * n == s, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_OUTOFRANGE,
               "-ts_ssp_type rks3 needs -ts_ssp_nstages = n^2 with n >= 2 (4, 9, 16, ...), got %" PetscInt_FMT, s);
    *coef = (PetscReal)(s - n);
  } else if (!std::strcmp(type, TSSSPRK104)) {
    *coef = 6; // SSPRK(10,4), c_eff = 0.6; -ts_ssp_nstages is ignored
  } else {
    PetscCall(PetscInfo(ts, "TSSSP type %s has no known SSP coefficient: using 1 (the forward-Euler bound)\n", type));
  }
  PetscFunctionReturn(0);
}

struct SPHCFLData {
  PetscBool error_control; // -sph_adapt_error: the embedded error estimate as well, never above the CFL bound
  Vec embedded;            // work: the embedded solution of the step
};

static PetscErrorCode TSAdaptChoose_SPHCFL(TSAdapt adapt, TS ts, PetscReal h, PetscInt *next_sc, PetscReal *next_h, PetscBool *accept,
                                           PetscReal *wlte, PetscReal *wltea, PetscReal *wlter) {
  PetscReal bound_start, bound_new, t, coef;
  PetscBool have_start, physical;
  Vec U;
  PetscFunctionBegin;
  PetscCall(TSGetSolution(ts, &U)); // the state at the end of the step just taken
  PetscCall(TSGetTime(ts, &t));
  PetscCall(CsphTSGetStepStartBound(ts, &bound_start, &have_start)); // already times coef (step guard)
  PetscCall(CsphTSGetStepCoefficient(ts, &coef));
  PetscCall(CsphTSCheckState(ts, t + h, U, &physical));
  *next_sc = 0;
  *wlte = *wltea = *wlter = -1;
  // TSSSP and euler abort TSSolve on a rejection (PETSc 3.18): their unphysical steps are
  // accepted here and retried by the application's post-step (save-and-retry, src/main.cpp)
  PetscBool can_retry;
  PetscCall(PetscObjectTypeCompareAny((PetscObject)ts, &can_retry, TSRK, "arkode", ""));
  if (!physical && !can_retry) physical = PETSC_TRUE;
  if (!physical) { // retry from the start state with half the step (never above its bound)
    *accept = PETSC_FALSE;
    *next_h = PetscMin(0.5 * h, bound_start);
    PetscCall(PetscInfo(adapt, "Step of %g left the physical states: rejected, retrying with %g\n", (double)h, (double)*next_h));
  } else if (have_start && h > bound_start * (1 + 1e-10)) {
    *accept = PETSC_FALSE;
    *next_h = bound_start;
    PetscCall(PetscInfo(adapt, "Step of %g exceeded the CFL bound %g of its start state: rejected\n", (double)h, (double)bound_start));
  } else {
    *accept = PETSC_TRUE;
    PetscCall(CsphTSGetStableDt(ts, U, &bound_new));
    *next_h = bound_new < PETSC_MAX_REAL ? coef * bound_new : bound_new;
    if (static_cast<SPHCFLData *>(adapt->data)->error_control) {
      // the weighted local error of the embedded pair (-ts_rtol, -ts_atol), with the usual
      // controller h (safety / wlte)^(1/(order+1)); the CFL bound stays the ceiling
      PetscInt order = adapt->candidates.n ? adapt->candidates.order[0] : 1;
      SPHCFLData *data = static_cast<SPHCFLData *>(adapt->data);
      PetscReal err = -1, err_a, err_r;
      PetscBool done = PETSC_FALSE;
      if (!data->embedded) PetscCall(VecDuplicate(U, &data->embedded));
      if (order > 1) PetscCall(TSEvaluateStep(ts, order - 1, data->embedded, &done)); // the embedded solution
      if (done) PetscCall(TSErrorWeightedNorm(ts, U, data->embedded, adapt->wnormtype, &err, &err_a, &err_r));
      if (err >= 0) {
        const PetscReal factor = PetscClipInterval(adapt->safety * PetscPowReal(1 / PetscMax(err, 1e-10), 1.0 / (order + 1)), adapt->clip[0], adapt->clip[1]);
        if (err > 1) {
          *accept = PETSC_FALSE;
          *next_h = PetscMin(h * factor, bound_start);
        } else *next_h = PetscMin(h * factor, *next_h);
        *wlte = err;
      }
    }
  }
  *next_h = PetscClipInterval(*next_h, adapt->dt_min, adapt->dt_max);
  PetscFunctionReturn(0);
}

static PetscErrorCode TSAdaptDestroy_SPHCFL(TSAdapt adapt) {
  PetscFunctionBegin;
  PetscCall(VecDestroy(&static_cast<SPHCFLData *>(adapt->data)->embedded));
  PetscCall(PetscFree(adapt->data));
  PetscFunctionReturn(0);
}

static PetscErrorCode TSAdaptCreate_SPHCFL(TSAdapt adapt) {
  SPHCFLData *data;
  PetscFunctionBegin;
  PetscCall(PetscNew(&data));
  PetscCall(PetscOptionsGetBool(nullptr, nullptr, "-sph_adapt_error", &data->error_control, nullptr));
  adapt->data = data;
  adapt->ops->choose = TSAdaptChoose_SPHCFL;
  adapt->ops->destroy = TSAdaptDestroy_SPHCFL;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSAdaptRegisterSPHCFL(void) {
  static PetscBool registered = PETSC_FALSE;
  PetscFunctionBeginUser;
  if (!registered) PetscCall(TSAdaptRegister(TSADAPTSPHCFL, TSAdaptCreate_SPHCFL));
  registered = PETSC_TRUE;
  PetscFunctionReturn(0);
}
