// sphcfl TSAdapt: accept a step when it kept the CFL bound of its start state and a physical
// state; propose the bound of the new state next (docs/integrators.md).
// References: PETSc TSAdapt manual pages (TSAdaptRegister, TSAdaptChoose); Toro (2009) §6.3.2.
#include "numerics/adapt_sphcfl.hpp"
#include "numerics/stable_dt.hpp"
#include <petsc/private/tsimpl.h>

static PetscErrorCode TSAdaptChoose_SPHCFL(TSAdapt adapt, TS ts, PetscReal h, PetscInt *next_sc, PetscReal *next_h, PetscBool *accept,
                                           PetscReal *wlte, PetscReal *wltea, PetscReal *wlter) {
  PetscReal bound_start, bound_new, t;
  PetscBool have_start, physical;
  Vec U;
  PetscFunctionBegin;
  PetscCall(TSGetSolution(ts, &U)); // the state at the end of the step just taken
  PetscCall(TSGetTime(ts, &t));
  PetscCall(CsphTSGetStepStartBound(ts, &bound_start, &have_start));
  PetscCall(CsphTSCheckState(ts, t + h, U, &physical));
  *next_sc = 0;
  *wlte = *wltea = *wlter = -1;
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
    *next_h = bound_new;
  }
  *next_h = PetscClipInterval(*next_h, adapt->dt_min, adapt->dt_max);
  PetscFunctionReturn(0);
}

static PetscErrorCode TSAdaptCreate_SPHCFL(TSAdapt adapt) {
  PetscFunctionBegin;
  adapt->ops->choose = TSAdaptChoose_SPHCFL;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSAdaptRegisterSPHCFL(void) {
  static PetscBool registered = PETSC_FALSE;
  PetscFunctionBeginUser;
  if (!registered) PetscCall(TSAdaptRegister(TSADAPTSPHCFL, TSAdaptCreate_SPHCFL));
  registered = PETSC_TRUE;
  PetscFunctionReturn(0);
}
