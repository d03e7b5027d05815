// Particle profiles with their exact values, and the L1 errors of the summary line.
// References: Toro (2009) §6.4 (error norms of shock-tube tests); docs/scenes.md.
#include "diagnostics/errors.hpp"
#include <cmath>
#include <limits>

namespace csph {

// One column of this rank's particles appended, in rank order, to rank 0's column.
static PetscErrorCode GatherColumn(const SPHContext *sph, std::vector<PetscReal> *col) {
  PetscFunctionBeginUser;
  if (sph->size == 1) PetscFunctionReturn(0);
  std::vector<PetscMPIInt> counts(sph->size), offsets(sph->size);
  const PetscMPIInt mine = (PetscMPIInt)col->size();
  PetscCallMPI(MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, sph->comm));
  std::vector<PetscReal> all;
  if (sph->rank == 0) {
    PetscMPIInt total = 0;
    for (PetscMPIInt r = 0; r < sph->size; ++r) offsets[r] = total, total += counts[r];
    all.resize((size_t)total);
  }
  PetscCallMPI(MPI_Gatherv(col->data(), mine, MPIU_REAL, all.data(), counts.data(), offsets.data(), MPIU_REAL, 0, sph->comm));
  col->swap(all); // rank 0: every particle; the others: none
  PetscFunctionReturn(0);
}

PetscErrorCode SPHProfiles(const SPHContext *sph, Vec U, const Scene &scene, const Reference *ref, Profiles *prof) {
  const PetscScalar *u;
  const PetscReal nan = std::numeric_limits<PetscReal>::quiet_NaN();
  const bool total = sph->scheme.energy == ENERGY_TOTAL;
  PetscFunctionBeginUser;
  *prof = Profiles();
  PetscCall(VecGetArrayRead(U, &u));
  for (PetscInt g = sph->own_lo; g < sph->own_hi; ++g) {
    const PetscScalar *s = u + NFIELDS * (g - sph->own_lo);
    PetscReal x = s[SX];
    if (sph->domain_periodic()) x = sph->x_left + std::fmod(std::fmod(x - sph->x_left, sph->length()) + sph->length(), sph->length());
    const PetscReal e = total ? s[SW] - 0.5 * s[SU] * s[SU] : s[SW];
    prof->x.push_back(x);
    prof->rho.push_back(s[SRHO]);
    prof->u.push_back(s[SU]);
    prof->e.push_back(e);
    prof->p.push_back((sph->gamma_all[g] - 1) * s[SRHO] * e);
    prof->m.push_back(sph->m_all[g]);
    if (ref) {
      const ReferenceState r = ref->sample(x);
      prof->rho_exact.push_back(r.rho);
      prof->p_exact.push_back(r.p);
      prof->u_exact.push_back(r.vacuum ? nan : r.u);
      prof->e_exact.push_back(r.vacuum ? nan : r.e);
    } else {
      for (std::vector<PetscReal> *v : {&prof->rho_exact, &prof->u_exact, &prof->p_exact, &prof->e_exact}) v->push_back(nan);
    }
  }
  PetscCall(VecRestoreArrayRead(U, &u));
  for (std::vector<PetscReal> *v : {&prof->x, &prof->rho, &prof->u, &prof->p, &prof->e, &prof->m, &prof->rho_exact, &prof->u_exact, &prof->p_exact, &prof->e_exact})
    PetscCall(GatherColumn(sph, v));
  PetscFunctionReturn(0);
}

L1Errors L1FromProfiles(const Profiles &prof, const Scene &scene, const Reference *ref) {
  L1Errors l1;
  if (!ref) {
    l1.reason = "no reference solution";
    return l1;
  }
  const PetscReal a = scene.l1_range_set ? scene.l1_range[0] : -PETSC_MAX_REAL;
  const PetscReal b = scene.l1_range_set ? scene.l1_range[1] : PETSC_MAX_REAL;
  if (!scene.acoustic && !ref->valid_on(a, b, &l1.reason)) return l1;
  PetscInt n_u = 0;
  for (size_t i = 0; i < prof.x.size(); ++i) {
    if (prof.x[i] < a || prof.x[i] > b) continue;
    ++l1.count;
    l1.rho += std::fabs(prof.rho[i] - prof.rho_exact[i]);
    l1.p += std::fabs(prof.p[i] - prof.p_exact[i]);
    if (std::isnan(prof.u_exact[i])) continue; // exact vacuum: no velocity, no energy
    ++n_u;
    l1.u += std::fabs(prof.u[i] - prof.u_exact[i]);
    l1.e += std::fabs(prof.e[i] - prof.e_exact[i]);
  }
  if (l1.count == 0) {
    l1.reason = "no particle in the L1 range";
    return l1;
  }
  l1.valid = true;
  l1.rho /= l1.count;
  l1.p /= l1.count;
  l1.u = n_u ? l1.u / n_u : 0;
  l1.e = n_u ? l1.e / n_u : 0;
  return l1;
}

} // namespace csph
