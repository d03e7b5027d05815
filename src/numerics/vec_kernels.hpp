// Vector operations of csph's state vectors that replace PETSc's (VecSetOperation): VecMAXPY, VecAXPY, VecAXPBYPCZ.
// References: PETSc manual pages VecMAXPY, VecSetOperation; src/numerics/vec_kernels.cpp.
#pragma once
#include <petscvec.h>

namespace csph {

// Gives U csph's VecMAXPY, VecAXPY and VecAXPBYPCZ (the same bits as PETSc's, vectorised). Duplicates must get it too: call it
// on every vector the integrators make from U (the state vectors' VECOP_DUPLICATE does, sph/halo.cpp).
PetscErrorCode SetStateVecOps(Vec U);

// Whether U has csph's three ops (tests: the integrators' duplicates must).
bool HasStateVecOps(Vec U);

} // namespace csph
