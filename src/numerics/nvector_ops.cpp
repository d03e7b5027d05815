// csph's N_Vector operations for ARKODE on PETSc vectors (nvector_ops.hpp).
// References: SUNDIALS 6.4 NVECTOR interface (N_VWrmsNorm, N_VWSqrSumLocal, N_VEnableFusedOps_Petsc); ARKODE arkEwtSetSS.
#include "numerics/nvector_ops.hpp"
#include <cmath>
#include <petscvec.h>

namespace csph {

// sum_i (x_i w_i)^2 over the local entries, in four interleaved partial sums: nvector_petsc's scalar
// loop, one chain of dependent additions, was ~40% of an adaptive ARKODE step at n = 1500. The order is
// fixed by the code (no reassociation), so the norm is reproducible; it differs from the single
// chain only in round-off, and it only steers ARKODE's step size.
static sunrealtype WSqrSumLocal(N_Vector x, N_Vector w) {
  Vec X = N_VGetVector_Petsc(x), W = N_VGetVector_Petsc(w);
  const PetscScalar *xd, *wd;
  PetscInt n;
  const MPI_Comm comm = PetscObjectComm((PetscObject)X);
  PetscCallAbort(comm, VecGetLocalSize(X, &n));
  PetscCallAbort(comm, VecGetArrayRead(X, &xd)); // read-only: the state Vec's object state stays, so csph's memos hold
  PetscCallAbort(comm, VecGetArrayRead(W, &wd));
  PetscReal s[4] = {0, 0, 0, 0};
  PetscInt i = 0;
  for (; i + 3 < n; i += 4)
    for (int l = 0; l < 4; ++l) {
      const PetscReal v = xd[i + l] * wd[i + l];
      s[l] += v * v;
    }
  for (; i < n; ++i) s[0] += (xd[i] * wd[i]) * (xd[i] * wd[i]);
  PetscCallAbort(comm, VecRestoreArrayRead(X, &xd));
  PetscCallAbort(comm, VecRestoreArrayRead(W, &wd));
  return (s[0] + s[1]) + (s[2] + s[3]);
}

// sqrt(sum_i (x_i w_i)^2 / N) over all ranks
static sunrealtype WrmsNorm(N_Vector x, N_Vector w) {
  Vec X = N_VGetVector_Petsc(x);
  const MPI_Comm comm = PetscObjectComm((PetscObject)X);
  PetscInt N;
  PetscCallAbort(comm, VecGetSize(X, &N));
  PetscReal sum = WSqrSumLocal(x, w), global;
  PetscCallAbort(comm, MPIU_Allreduce(&sum, &global, 1, MPIU_REAL, MPIU_SUM, comm));
  return std::sqrt(global / (PetscReal)N);
}

PetscErrorCode ErrorWeights(Vec y, PetscReal rtol, PetscReal atol, Vec ewt, PetscBool *positive) {
  const PetscScalar *yd;
  PetscScalar *wd;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(y, &n));
  PetscCall(VecGetArrayRead(y, &yd));
  PetscCall(VecGetArrayWrite(ewt, &wd));
  PetscReal smallest = PETSC_MAX_REAL;
#pragma omp simd reduction(min : smallest) // a minimum is exact in any order; each weight is one division
  for (PetscInt i = 0; i < n; ++i) {
    const PetscReal tol = std::fabs(yd[i]) * rtol + atol; // VecAbs, VecScale, VecShift
    smallest = tol < smallest ? tol : smallest;
    wd[i] = 1.0 / tol; // VecReciprocal
  }
  PetscCall(VecRestoreArrayRead(y, &yd));
  PetscCall(VecRestoreArrayWrite(ewt, &wd));
  // with atol > 0 every finite weight is positive (rtol >= 0): ARKODE, too, checks only when atol = 0
  if (atol <= 0) PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &smallest, 1, MPIU_REAL, MPIU_MIN, PetscObjectComm((PetscObject)y)));
  *positive = atol > 0 || smallest > 0 ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionReturn(0);
}

PetscErrorCode SetStateNVectorOps(N_Vector y) {
  PetscFunctionBeginUser;
  PetscCheck(N_VEnableFusedOps_Petsc(y, SUNTRUE) == 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "N_VEnableFusedOps_Petsc failed");
  y->ops->nvwsqrsumlocal = WSqrSumLocal;
  y->ops->nvwrmsnorm = WrmsNorm;
  PetscFunctionReturn(0);
}

} // namespace csph
