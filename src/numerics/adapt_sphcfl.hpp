// The sphcfl TSAdapt: CFL-limited steps for every TS type, with rejection of a step that broke
// the bound or left the physical states (PETSc 3.18's TSADAPTCFL cannot reject).
#pragma once
#include <petscts.h>

#define TSADAPTSPHCFL "sphcfl"

// Registers "sphcfl" with TSAdaptRegister (idempotent).
PetscErrorCode CsphTSAdaptRegisterSPHCFL(void);
