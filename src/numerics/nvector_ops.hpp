// csph's N_Vector operations for ARKODE on PETSc vectors: the fused operations of nvector_petsc
// switched on, its weighted RMS norm replaced by one that is not a single chain of additions, and
// ARKODE's error weights in one pass.
// References: SUNDIALS 6.4 NVECTOR interface (ARKODE User Guide, "Vector data structures"); docs/integrators.md.
#pragma once
#include <nvector/nvector_petsc.h>
#include <petscsys.h>

namespace csph {

// Sets up the operations of an N_Vector that wraps csph's state Vec (N_VMake_Petsc); every clone
// ARKODE makes copies them. The linear combinations then go to VecMAXPY (csph's own, vec_kernels.hpp),
// and the error norm reads the arrays without bumping their object state.
PetscErrorCode SetStateNVectorOps(N_Vector y);

// ARKODE's error weights for scalar tolerances, ewt_i = 1 / (rtol |y_i| + atol), in one pass: ARKODE's
// own are five (N_VAbs, N_VScale, N_VAddConst, N_VMin, N_VInv), with the same operations in the same
// order, so the weights are the same bits. positive: false when a weight would not be (atol = 0, y_i = 0).
PetscErrorCode ErrorWeights(Vec y, PetscReal rtol, PetscReal atol, Vec ewt, PetscBool *positive);

} // namespace csph
