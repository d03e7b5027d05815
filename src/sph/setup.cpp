// The initial state Vec from a scene's particles (the setup of the system and its distribution
// over the ranks is in sph/halo.cpp).
// References: docs/method.md; docs/scenes.md.
#include "physics/eos.hpp"
#include "sph/sph.hpp"

namespace csph {

PetscErrorCode SPHStateFromParticles(const SPHContext *sph, const ParticleSet &ps, Vec U) {
  PetscScalar *u;
  PetscFunctionBeginUser;
  PetscCall(VecGetArray(U, &u));
  for (PetscInt i = sph->own_lo; i < sph->own_hi; ++i) { // this rank's particles
    const PetscReal e = eos_energy(ps.gamma[i], ps.rho[i], ps.p[i]);
    PetscScalar *s = u + NFIELDS * (i - sph->own_lo);
    s[SX] = ps.x[i];
    s[SU] = ps.u[i];
    s[SRHO] = ps.rho[i];
    s[SW] = sph->scheme.energy == ENERGY_TOTAL ? e + 0.5 * ps.u[i] * ps.u[i] : e;
  }
  PetscCall(VecRestoreArray(U, &u));
  PetscFunctionReturn(0);
}

} // namespace csph
