// The pre-step guard: records the CFL bound of each step's start state and keeps the bound for
// the combinations that cannot reject a step (docs/integrators.md).
#pragma once
#include <petscts.h>

// Installs the guard as the TS pre-step (TSSetPreStep). With -ts_adapt_type none a step above
// the bound is taken as asked, with one warning that gives the numbers.
PetscErrorCode CsphTSInstallStepGuard(TS ts);
