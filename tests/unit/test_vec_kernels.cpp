// csph's VecMAXPY, VecAXPY and VecAXPBYPCZ for the state vectors (numerics/vec_kernels.cpp) against
// PETSc's own: the same bits for 1 ... 9 vectors (every grouping of PETSc's: the remainder of nv / 4,
// then fours), an odd length, cancelling terms, every case of VecAXPBYPCZ_Seq, and duplicates that
// inherit the ops (the integrators' work vectors).
#include <petscvec.h>
#include <cstring>
#include <random>
#include <vector>
#include "check.hpp"
#include "numerics/vec_kernels.hpp"

static PetscErrorCode Fill(Vec v, std::mt19937 &rng) {
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  PetscScalar *a;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(v, &n));
  PetscCall(VecGetArray(v, &a));
  for (PetscInt i = 0; i < n; ++i) a[i] = value(rng) * std::pow(10.0, (int)(i % 7) - 3); // mixed magnitudes: rounding shows
  PetscCall(VecRestoreArray(v, &a));
  PetscFunctionReturn(0);
}

// Entries whose bits differ between a and b (0: identical vectors).
static PetscErrorCode DifferingEntries(Vec a, Vec b, PetscInt *count) {
  const PetscScalar *x, *y;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(a, &n));
  PetscCall(VecGetArrayRead(a, &x));
  PetscCall(VecGetArrayRead(b, &y));
  *count = 0;
  for (PetscInt i = 0; i < n; ++i) *count += std::memcmp(&x[i], &y[i], sizeof(PetscScalar)) != 0;
  PetscCall(VecRestoreArrayRead(a, &x));
  PetscCall(VecRestoreArrayRead(b, &y));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  const PetscInt n = 4 * 1001 + 3; // not a multiple of the vector width
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  Vec state, plain, ours, x[9];
  char what[200];
  PetscCall(VecCreateMPI(PETSC_COMM_WORLD, n, PETSC_DETERMINE, &state));
  PetscCall(csph::SetStateVecOps(state));
  PetscCall(VecDuplicate(state, &ours)); // must inherit the op, as TS's work vectors do
  PetscCall(VecCreateMPI(PETSC_COMM_WORLD, n, PETSC_DETERMINE, &plain));
  csph_test::truth("a duplicate of a state vector has csph's vector ops", csph::HasStateVecOps(ours));
  csph_test::truth("a plain PETSc vector has PETSc's", !csph::HasStateVecOps(plain));
  for (Vec &v : x) {
    PetscCall(VecDuplicate(plain, &v));
    PetscCall(Fill(v, rng));
  }
  for (PetscInt nv = 1; nv <= 9; ++nv) {
    std::vector<PetscScalar> alpha(nv);
    for (PetscScalar &a : alpha) a = coefficient(rng) / 3.0;
    PetscCall(Fill(plain, rng));
    PetscCall(VecCopy(plain, ours));
    PetscCall(VecMAXPY(plain, nv, alpha.data(), x));
    PetscCall(VecMAXPY(ours, nv, alpha.data(), x));
    PetscInt differ;
    PetscCall(DifferingEntries(plain, ours, &differ));
    std::snprintf(what, sizeof(what), "VecMAXPY of %d vectors: entries that differ from PETSc's", (int)nv);
    csph_test::near(what, (double)differ, 0, 0);
  }
  { // a change of a Sum kernel's order would show here too: the sum is not associative in floating point
    const PetscScalar alpha[4] = {1.0, 1e-17, -1.0, 1e-17};
    Vec same[4] = {x[0], x[1], x[0], x[1]};
    PetscCall(VecSet(plain, 0.0));
    PetscCall(VecSet(ours, 0.0));
    PetscCall(VecMAXPY(plain, 4, alpha, same));
    PetscCall(VecMAXPY(ours, 4, alpha, same));
    PetscInt differ;
    PetscCall(DifferingEntries(plain, ours, &differ));
    csph_test::near("VecMAXPY with cancelling terms: entries that differ from PETSc's", (double)differ, 0, 0);
  }
  for (const PetscScalar alpha : {0.0, 1.0, -0.37, 1e-17}) { // VecAXPY: alpha = 0 and 1 are special cases in PETSc or BLAS
    PetscCall(Fill(plain, rng));
    PetscCall(VecCopy(plain, ours));
    PetscCall(VecAXPY(plain, alpha, x[0]));
    PetscCall(VecAXPY(ours, alpha, x[0]));
    PetscInt differ;
    PetscCall(DifferingEntries(plain, ours, &differ));
    std::snprintf(what, sizeof(what), "VecAXPY with alpha = %g: entries that differ from PETSc's", alpha);
    csph_test::near(what, (double)differ, 0, 0);
  }
  const PetscScalar abc[][3] = {{1.0, -0.3, 0.7}, {0.4, -0.3, 1.0}, {0.4, -0.3, 0.0}, {0.4, -0.3, 0.7}, {0.0, 0.0, 0.5}};
  for (const auto &c : abc) { // VecAXPBYPCZ_Seq's cases: alpha = 1, gamma = 1, gamma = 0, general
    PetscCall(Fill(plain, rng));
    PetscCall(VecCopy(plain, ours));
    PetscCall(VecAXPBYPCZ(plain, c[0], c[1], c[2], x[0], x[1]));
    PetscCall(VecAXPBYPCZ(ours, c[0], c[1], c[2], x[0], x[1]));
    PetscInt differ;
    PetscCall(DifferingEntries(plain, ours, &differ));
    std::snprintf(what, sizeof(what), "VecAXPBYPCZ with (%g, %g, %g): entries that differ from PETSc's", c[0], c[1], c[2]);
    csph_test::near(what, (double)differ, 0, 0);
  }
  for (Vec &v : x) PetscCall(VecDestroy(&v));
  PetscCall(VecDestroy(&plain));
  PetscCall(VecDestroy(&ours));
  PetscCall(VecDestroy(&state));
  const int rc = csph_test::finish();
  PetscCall(PetscFinalize());
  return rc;
}
