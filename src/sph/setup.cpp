// Sets up the contact-SPH system from a scene's particles: fixed masses and gammas, boundaries,
// the initial state Vec, the work space and the -log_view events.
// References: docs/method.md; docs/scenes.md.
#include "physics/eos.hpp"
#include "sph/sph.hpp"

namespace csph {

PetscErrorCode SPHSetUp(const Scene &scene, const ParticleSet &ps, const Scheme &scheme, SPHContext *sph) {
  PetscFunctionBeginUser;
  sph->scheme = scheme;
  sph->n = (PetscInt)ps.x.size();
  sph->m = ps.m;
  sph->gamma = ps.gamma;
  sph->bc_left = scene.bc_left;
  sph->bc_right = scene.bc_right;
  sph->x_left = scene.x_left();
  sph->x_right = scene.x_right();
  const size_t n = (size_t)sph->n;
  for (std::vector<PetscReal> *v : {&sph->D, &sph->p, &sph->c, &sph->e, &sph->B, &sph->S, &sph->Rrho, &sph->P, &sph->Re, &sph->RE,
                                    &sph->vstar_left, &sph->vstar_right})
    v->assign(n, 0.0);
  sph->pairs.reserve(4 * n);
  PetscCall(PetscLogEventRegister("SPHRHS", TS_CLASSID, &sph->ev_rhs));
  PetscCall(PetscLogEventRegister("SPHNeighbours", TS_CLASSID, &sph->ev_neighbours));
  PetscCall(PetscLogEventRegister("SPHPairRiemann", TS_CLASSID, &sph->ev_pairs));
  PetscCall(PetscLogEventRegister("SPHCSPM", TS_CLASSID, &sph->ev_cspm));
  PetscFunctionReturn(0);
}

PetscErrorCode SPHStateFromParticles(const SPHContext *sph, const ParticleSet &ps, Vec U) {
  PetscScalar *u;
  PetscFunctionBeginUser;
  PetscCall(VecGetArray(U, &u));
  for (PetscInt i = 0; i < sph->n; ++i) {
    const PetscReal e = eos_energy(ps.gamma[i], ps.rho[i], ps.p[i]);
    u[NFIELDS * i + SX] = ps.x[i];
    u[NFIELDS * i + SU] = ps.u[i];
    u[NFIELDS * i + SRHO] = ps.rho[i];
    u[NFIELDS * i + SW] = sph->scheme.energy == ENERGY_TOTAL ? e + 0.5 * ps.u[i] * ps.u[i] : e;
  }
  PetscCall(VecRestoreArray(U, &u));
  PetscFunctionReturn(0);
}

} // namespace csph
