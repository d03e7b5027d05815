// Pre-step guard: the CFL bound at the start of every step, for every TS type and adaptor.
// TSRK with sphcfl rejects and retries; TSSSP, euler and the other adaptors get the step cut first.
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
  PetscReal bound, dt, t;
  Vec U;
  PetscFunctionBeginUser;
  PetscCall(TSGetSolution(ts, &U));
  PetscCall(CsphTSGetStableDt(ts, U, &bound));
  PetscCall(CsphTSSetStepStartBound(ts, bound));
  PetscCall(TSGetTimeStep(ts, &dt));
  PetscCall(TSGetTime(ts, &t));
  PetscCall(TSGetType(ts, &ts_type));
  PetscCall(TSGetAdapt(ts, &adapt));
  PetscCall(TSAdaptGetType(adapt, &adapt_type));
  if (dt <= bound * (1 + 1e-10)) PetscFunctionReturn(0);
  if (!std::strcmp(adapt_type, TSADAPTNONE)) {
    if (!warned)
      PetscCall(PetscPrintf(PetscObjectComm((PetscObject)ts),
                            "csph warning: the fixed step dt = %g exceeds the CFL bound %g (C = -sph_cfl) at t = %g; taking it as asked "
                            "(this warning is printed once)\n", (double)dt, (double)bound, (double)t));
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
