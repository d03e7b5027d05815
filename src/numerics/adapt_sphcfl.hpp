// The sphcfl TSAdapt: CFL-limited steps for every TS type, with rejection of a step that broke
// the bound or left the physical states (PETSc 3.18's TSADAPTCFL cannot reject).
#pragma once
#include <petscts.h>

#define TSADAPTSPHCFL "sphcfl"

// Registers "sphcfl" with TSAdaptRegister (idempotent).
PetscErrorCode CsphTSAdaptRegisterSPHCFL(void);
// The step-size coefficient of ts's method relative to forward Euler: the SSP coefficient for
// TSSSP, 1 for every other type (docs/integrators.md).
PetscErrorCode CsphTSGetStepCoefficient(TS ts, PetscReal *coef);
