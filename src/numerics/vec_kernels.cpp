// VecMAXPY of csph's state vectors (y += sum_j alpha_j x_j: every TSRK stage and step is one), in loops
// the compiler vectorises, with the sums grouped and ordered as PETSc 3.18's VecMAXPY_Seq, so the same bits.
// References: PETSc manual pages VecMAXPY, VecSetOperation; docs/performance.md ("The hot loop").
#include "numerics/vec_kernels.hpp"
#include <petsc/private/vecimpl.h>

namespace csph {

using MAXPYOp = PetscErrorCode (*)(Vec, PetscInt, const PetscScalar *, Vec *);
static MAXPYOp petsc_maxpy = nullptr; // the op the vector type had: one-vector sums go there

// y[i] += (a0 x0[i] + a1 x1[i]) + ...: the order of PETSc's PetscKernelAXPY2/3/4. Debian's PETSc is
// built -O2, where these loops stay scalar (~1 multiply-add per cycle); at -O3 they run two lanes wide.
static void Sum2(PetscInt n, PetscScalar *__restrict y, const PetscScalar *a, const PetscScalar *__restrict x0, const PetscScalar *__restrict x1) {
  const PetscScalar a0 = a[0], a1 = a[1];
  for (PetscInt i = 0; i < n; ++i) y[i] += a0 * x0[i] + a1 * x1[i];
}

static void Sum3(PetscInt n, PetscScalar *__restrict y, const PetscScalar *a, const PetscScalar *__restrict x0, const PetscScalar *__restrict x1,
                 const PetscScalar *__restrict x2) {
  const PetscScalar a0 = a[0], a1 = a[1], a2 = a[2];
  for (PetscInt i = 0; i < n; ++i) y[i] += a0 * x0[i] + a1 * x1[i] + a2 * x2[i];
}

static void Sum4(PetscInt n, PetscScalar *__restrict y, const PetscScalar *a, const PetscScalar *__restrict x0, const PetscScalar *__restrict x1,
                 const PetscScalar *__restrict x2, const PetscScalar *__restrict x3) {
  const PetscScalar a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3];
  for (PetscInt i = 0; i < n; ++i) y[i] += a0 * x0[i] + a1 * x1[i] + a2 * x2[i] + a3 * x3[i];
}

// PETSc's grouping: nv mod 4 vectors first (one vector: BLAS axpy, which stays PETSc's), then fours.
// VecMAXPY refuses y among the x, so the loops' restrict holds.
static PetscErrorCode StateMAXPY(Vec y, PetscInt nv, const PetscScalar *alpha, Vec *x) {
  PetscScalar *yy;
  const PetscScalar *xx[4];
  PetscInt n;
  PetscFunctionBeginUser;
  const PetscInt first = nv % 4;
  if (first == 1) PetscCall(petsc_maxpy(y, 1, alpha, x));
  PetscCall(VecGetLocalSize(y, &n));
  PetscCall(VecGetArray(y, &yy));
  for (PetscInt j = first == 1 ? 1 : 0; j < nv;) {
    const PetscInt group = j == 0 && first > 1 ? first : 4;
    for (PetscInt k = 0; k < group; ++k) PetscCall(VecGetArrayRead(x[j + k], &xx[k]));
    if (group == 2) Sum2(n, yy, alpha + j, xx[0], xx[1]);
    else if (group == 3) Sum3(n, yy, alpha + j, xx[0], xx[1], xx[2]);
    else Sum4(n, yy, alpha + j, xx[0], xx[1], xx[2], xx[3]);
    for (PetscInt k = 0; k < group; ++k) PetscCall(VecRestoreArrayRead(x[j + k], &xx[k]));
    j += group;
  }
  PetscCall(VecRestoreArray(y, &yy));
  PetscCall(PetscLogFlops(2.0 * (nv - (first == 1)) * n));
  PetscFunctionReturn(0);
}

// PETSc 3.18's VecOperation enum names only a few ops (VECOP_DUPLICATE, VECOP_VIEW, ...) and it has no
// VecGetOperation, so the op is read and set in the ops table of the private header, as PETSc's own
// vector types set theirs.
PetscErrorCode SetStateVecOps(Vec U) {
  PetscFunctionBeginUser;
  if (U->ops->maxpy == StateMAXPY) PetscFunctionReturn(0);
  PetscCheck(!petsc_maxpy || U->ops->maxpy == petsc_maxpy, PetscObjectComm((PetscObject)U), PETSC_ERR_PLIB, "csph's VecMAXPY replaces one PETSc type's: the state vectors must all be of that type");
  petsc_maxpy = U->ops->maxpy;
  U->ops->maxpy = StateMAXPY;
  PetscFunctionReturn(0);
}

bool HasStateVecOps(Vec U) { return U->ops->maxpy == StateMAXPY; }

} // namespace csph
