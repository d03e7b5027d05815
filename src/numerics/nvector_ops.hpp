// csph's N_Vector operations for ARKODE on PETSc vectors: the fused operations of nvector_petsc
// switched on, and its weighted RMS norm replaced by one that is not a single chain of additions.
// References: SUNDIALS 6.4 NVECTOR interface (ARKODE User Guide, "Vector data structures"); docs/integrators.md.
#pragma once
#include <nvector/nvector_petsc.h>
#include <petscsys.h>

namespace csph {

// Sets up the operations of an N_Vector that wraps csph's state Vec (N_VMake_Petsc); every clone
// ARKODE makes copies them. The linear combinations then go to VecMAXPY (csph's own, vec_kernels.hpp),
// and the error norm reads the arrays without bumping their object state.
PetscErrorCode SetStateNVectorOps(N_Vector y);

} // namespace csph
