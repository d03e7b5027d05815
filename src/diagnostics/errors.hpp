// L1 errors of the particle state against the scene's exact solution (the summary line's l1_*):
// l1_q = (1/N) sum |q_i - q_exact(x_i)| over the N particles in the L1 range; vacuum is left out of u, e.
#pragma once
#include "scene/reference.hpp"
#include "sph/sph.hpp"
#include <string>

namespace csph {

struct L1Errors {
  bool valid = false;     // a reference exists and holds on the range
  std::string reason;     // why not, when !valid
  PetscReal rho = 0, u = 0, p = 0, e = 0;
  PetscInt count = 0;     // particles in the range
};

// Particle primitives (x wrapped into the domain for periodic runs) and the exact values at x.
struct Profiles {
  std::vector<PetscReal> x, rho, u, p, e, m;
  std::vector<PetscReal> rho_exact, u_exact, p_exact, e_exact; // NaN without a reference / in vacuum
};

// This rank's particles' profiles; with gather, every particle's on rank 0 (the other ranks get
// none: for the CSV files, which are for runs that fit one node), collective then.
PetscErrorCode SPHProfiles(const SPHContext *sph, Vec U, const Scene &scene, const Reference *ref, bool gather, Profiles *prof);
// The L1 errors of the particles of every rank from each rank's own profiles (sums reduced over comm).
PetscErrorCode L1FromProfiles(MPI_Comm comm, const Profiles &prof, const Scene &scene, const Reference *ref, L1Errors *l1);

} // namespace csph
