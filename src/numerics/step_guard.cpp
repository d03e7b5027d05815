// Pre-step guard: the CFL bound at the start of every step, for every TS type and adaptor.
// TSRK with sphcfl rejects and retries; TSSSP, euler and the other adaptors get the step cut first.
// For TSSSP the bound is the forward-Euler bound times the SSP coefficient.
// References: PETSc TSSetPreStep, TSAdapt manual pages; docs/integrators.md.
#include "numerics/step_guard.hpp"
#include "numerics/adapt_sphcfl.hpp"
#include "numerics/stable_dt.hpp"
#include <cstring>

static PetscErrorCode StepGuard(TS ts) {
  static PetscBool warned = PETSC_FALSE;
  TSAdapt adapt;
  TSType ts_type;
  TSAdaptType adapt_type;
  PetscReal bound, dt, t, coef;
  Vec U;
  PetscFunctionBeginUser;
  PetscCall(TSGetType(ts, &ts_type));
  PetscCall(TSGetAdapt(ts, &adapt));
  PetscCall(TSAdaptGetType(adapt, &adapt_type));
  // arkode bounds every step itself unless the step is fixed (-ts_adapt_type none, warned about below):
  // ARKODE's stability function when adaptive, min(CFL bound, the table's step) otherwise (ts_arkode.cpp)
  if (!std::strcmp(ts_type, "arkode") && std::strcmp(adapt_type, TSADAPTNONE)) PetscFunctionReturn(0);
  PetscCall(TSGetSolution(ts, &U));
  PetscCall(CsphTSGetStableDt(ts, U, &bound));
  PetscCall(CsphTSGetStepCoefficient(ts, &coef)); // TSSSP: C stays relative to forward Euler
  if (bound < PETSC_MAX_REAL) bound *= coef;
  PetscCall(CsphTSSetStepStartBound(ts, bound));
  PetscCall(TSGetTimeStep(ts, &dt));
  PetscCall(TSGetTime(ts, &t));
  if (dt <= bound * (1 + 1e-10)) PetscFunctionReturn(0);
  if (!std::strcmp(adapt_type, TSADAPTNONE)) {
    // arkode's fixed-step mode takes min(dt, bound) itself (numerics/ts_arkode.hpp): say so
    const PetscBool arkode = (PetscBool)!std::strcmp(ts_type, "arkode");
    char what[64] = "C = -sph_cfl";
    if (coef != 1) PetscCall(PetscSNPrintf(what, sizeof(what), "C = -sph_cfl times the SSP coefficient %g", (double)coef));
    if (!warned)
      PetscCall(PetscPrintf(PetscObjectComm((PetscObject)ts), "csph warning: the fixed step dt = %g exceeds the CFL bound %g (%s) at t = %g; %s (this warning is printed once)\n",
                            (double)dt, (double)bound, what, (double)t,
                            arkode ? "arkode takes min(dt, bound) for every step" : "taking it as asked"));
    warned = PETSC_TRUE;
    PetscFunctionReturn(0);
  }
  // TSRK can reject and retry under sphcfl; everything else is cut to the bound before the step
  const PetscBool can_reject = (PetscBool)(!std::strcmp(adapt_type, TSADAPTSPHCFL) && (!std::strcmp(ts_type, TSRK) || !std::strcmp(ts_type, "arkode")));
  if (!can_reject) PetscCall(TSSetTimeStep(ts, bound));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSInstallStepGuard(TS ts) {
  PetscFunctionBeginUser;
  PetscCall(TSSetPreStep(ts, StepGuard));
  PetscFunctionReturn(0);
}
