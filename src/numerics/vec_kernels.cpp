// VecMAXPY, VecAXPY and VecAXPBYPCZ of csph's state vectors (every TSRK stage and step is a VecMAXPY;
// TSSSP's stages and ARKODE's sums are VecAXPY and VecAXPBYPCZ), in loops the compiler vectorises,
// with the sums grouped and ordered as PETSc 3.18's _Seq kernels, so the same bits.
// References: PETSc manual pages VecMAXPY, VecAXPY, VecAXPBYPCZ, VecSetOperation; docs/performance.md ("The hot loop").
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

// y += alpha x, as PETSc's VecAXPY_Seq: nothing for alpha = 0, else the BLAS axpy y_i + alpha x_i
// (the reference BLAS Debian links: one multiply, one add per entry; an FMA BLAS would round once).
static void Axpy(PetscInt n, PetscScalar *__restrict y, PetscScalar alpha, const PetscScalar *__restrict x) {
  for (PetscInt i = 0; i < n; ++i) y[i] = y[i] + alpha * x[i];
}

// VecAXPY refuses x = y, so the loop's restrict holds.
static PetscErrorCode StateAXPY(Vec y, PetscScalar alpha, Vec x) {
  PetscScalar *yy;
  const PetscScalar *xx;
  PetscInt n;
  PetscFunctionBeginUser;
  if (alpha == (PetscScalar)0.0) PetscFunctionReturn(0);
  PetscCall(VecGetLocalSize(y, &n));
  PetscCall(VecGetArrayRead(x, &xx));
  PetscCall(VecGetArray(y, &yy));
  Axpy(n, yy, alpha, xx);
  PetscCall(VecRestoreArrayRead(x, &xx));
  PetscCall(VecRestoreArray(y, &yy));
  PetscCall(PetscLogFlops(2.0 * n));
  PetscFunctionReturn(0);
}

// z = alpha x + beta y + gamma z with VecAXPBYPCZ_Seq's four cases and their expressions
static void Axpbypcz(PetscInt n, PetscScalar *__restrict z, PetscScalar alpha, PetscScalar beta, PetscScalar gamma, const PetscScalar *__restrict x,
                     const PetscScalar *__restrict y) {
  if (alpha == (PetscScalar)1.0) {
    for (PetscInt i = 0; i < n; ++i) z[i] = x[i] + beta * y[i] + gamma * z[i];
  } else if (gamma == (PetscScalar)1.0) {
    for (PetscInt i = 0; i < n; ++i) z[i] = alpha * x[i] + beta * y[i] + z[i];
  } else if (gamma == (PetscScalar)0.0) {
    for (PetscInt i = 0; i < n; ++i) z[i] = alpha * x[i] + beta * y[i];
  } else {
    for (PetscInt i = 0; i < n; ++i) z[i] = alpha * x[i] + beta * y[i] + gamma * z[i];
  }
}

// VecAXPBYPCZ refuses x, y, z that are not distinct, so the loops' restrict holds.
static PetscErrorCode StateAXPBYPCZ(Vec z, PetscScalar alpha, PetscScalar beta, PetscScalar gamma, Vec x, Vec y) {
  const PetscScalar *xx, *yy;
  PetscScalar *zz;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(z, &n));
  PetscCall(VecGetArrayRead(x, &xx));
  PetscCall(VecGetArrayRead(y, &yy));
  PetscCall(VecGetArray(z, &zz));
  Axpbypcz(n, zz, alpha, beta, gamma, xx, yy);
  PetscCall(VecRestoreArrayRead(x, &xx));
  PetscCall(VecRestoreArrayRead(y, &yy));
  PetscCall(VecRestoreArray(z, &zz));
  PetscCall(PetscLogFlops(4.0 * n));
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
  U->ops->axpy = StateAXPY;
  U->ops->axpbypcz = StateAXPBYPCZ;
  PetscFunctionReturn(0);
}

bool HasStateVecOps(Vec U) { return U->ops->maxpy == StateMAXPY && U->ops->axpy == StateAXPY && U->ops->axpbypcz == StateAXPBYPCZ; }

} // namespace csph
