// The stable-step bound and the physical-state check of the RHS, attached to a TS, so that every
// step controller (the sphcfl TSAdapt, the pre-step guard, the arkode TS type) asks the same code.
#pragma once
#include <petscts.h>

// dt_max: the largest step a forward-Euler step may take, with the user's CFL number (-sph_cfl)
// already applied. A multi-stage method multiplies it by its own stability coefficient.
typedef PetscErrorCode (*CsphStableDtFn)(TS ts, Vec U, PetscReal *dt_max, void *ctx);
// ok = PETSC_FALSE when U is not a physical state (non-finite, rho <= 0, e < 0, particles crossed).
typedef PetscErrorCode (*CsphStateCheckFn)(TS ts, PetscReal t, Vec U, PetscBool *ok, void *ctx);

PetscErrorCode CsphTSSetStableDt(TS ts, CsphStableDtFn fn, void *ctx);
// PETSC_MAX_REAL when no function is attached. Memoised on the Vec's object state, so asking
// twice for the same unchanged state costs one evaluation.
PetscErrorCode CsphTSGetStableDt(TS ts, Vec U, PetscReal *dt_max);
// The bound at the state the current step starts from, recorded by the pre-step guard
// (numerics/step_guard.hpp); set = PETSC_FALSE when none was recorded.
PetscErrorCode CsphTSSetStepStartBound(TS ts, PetscReal dt_max);
PetscErrorCode CsphTSGetStepStartBound(TS ts, PetscReal *dt_max, PetscBool *set);
PetscErrorCode CsphTSSetStateCheck(TS ts, CsphStateCheckFn fn, void *ctx);
// ok = PETSC_TRUE when no function is attached. Memoised on the Vec's object state, like the bound.
PetscErrorCode CsphTSCheckState(TS ts, PetscReal t, Vec U, PetscBool *ok);
