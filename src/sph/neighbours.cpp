// Derived fields of the state (rho, D, p, c) and the interacting pairs: nearest neighbours for the
// consistent weights; every pair with r < D_i + D_j for kernel weights (method.md §e).
// References: Xu, Tang & Zhang (2006) §3 (h_ij = (D_i + D_j)/2); docs/method.md.
#include "physics/eos.hpp"
#include "sph/sph.hpp"
#include <algorithm>
#include <cmath>

namespace csph {

void SPHComputeDerived(SPHContext *sph, const PetscScalar *u) { SPHComputeDerived(sph, u, 0, sph->n); }

// Written for the vectoriser: restrict pointers, the energy and density variables template parameters.
template <bool Total, bool Volume>
static void Derived(const PetscScalar *__restrict u, const PetscReal *__restrict m, const PetscReal *__restrict gamma, PetscReal *__restrict rho_out,
                    PetscReal *__restrict D, PetscReal *__restrict p, PetscReal *__restrict c, PetscInt lo, PetscInt hi) {
  for (PetscInt i = lo; i < hi; ++i) {
    const PetscScalar *s = u + NFIELDS * i;
    const PetscReal rho = Volume ? m[i] / s[SRHO] : s[SRHO];
    const PetscReal e_i = Total ? s[SW] - 0.5 * s[SU] * s[SU] : s[SW];
    if (Volume) rho_out[i] = rho;
    D[i] = Volume ? s[SRHO] : m[i] / rho;
    // a cold state may carry round-off-negative e: no tension in a gas (the state check
    // rejects a genuinely negative energy); p = 0 gives c = 0 (eos.hpp)
    const PetscReal p_i = std::max(0.0, eos_pressure(gamma[i], rho, e_i));
    p[i] = p_i;
    c[i] = std::sqrt(gamma[i] * p_i / rho);
  }
}

void SPHComputeDerived(SPHContext *sph, const PetscScalar *u, PetscInt lo, PetscInt hi) {
  const PetscReal *m = sph->m.data(), *g = sph->gamma.data();
  PetscReal *rho = sph->rho.data(), *D = sph->D.data(), *p = sph->p.data(), *c = sph->c.data();
  const bool total = sph->scheme.energy == ENERGY_TOTAL;
  if (sph->scheme.evolve == EVOLVE_VOLUME) total ? Derived<true, true>(u, m, g, rho, D, p, c, lo, hi) : Derived<false, true>(u, m, g, rho, D, p, c, lo, hi);
  else total ? Derived<true, false>(u, m, g, rho, D, p, c, lo, hi) : Derived<false, false>(u, m, g, rho, D, p, c, lo, hi);
}

void SPHFindPairs(SPHContext *sph, const PetscScalar *u, const QuiescentWindows *quiet) {
  const PetscInt n = sph->n;
  const bool periodic = sph->periodic();
  const PetscReal L = sph->length();
  std::vector<Pair> &pairs = sph->pairs;
  pairs.clear();
  if (quiet && !quiet->all && sph->scheme.weights == WEIGHTS_KERNEL) { // non-periodic (SPHFindQuiescent)
    // the same scan inside each halo window, the same D_max: the pairs with an active particle, in the same order
    const char *active = quiet->flag.data();
    for (const Window &h : quiet->halo)
      for (PetscInt i = h.lo; i < h.hi; ++i) {
        const PetscReal x_i = u[NFIELDS * i + SX], reach = sph->D[i] + quiet->D_max;
        for (PetscInt j = i + 1; j < h.hi; ++j) {
          const PetscReal r = u[NFIELDS * j + SX] - x_i;
          if (r >= reach) break;
          if (r < sph->D[i] + sph->D[j] && (active[i] || active[j])) pairs.push_back({i, j, r, j == i + 1});
        }
      }
    return;
  }
  if (sph->scheme.weights == WEIGHTS_CONSISTENT) { // nearest neighbours only, by construction
    for (PetscInt i = 0; i + 1 < n; ++i) pairs.push_back({i, i + 1, u[NFIELDS * (i + 1) + SX] - u[NFIELDS * i + SX], true});
    if (periodic && n > 1) pairs.push_back({n - 1, 0, u[SX] + L - u[NFIELDS * (n - 1) + SX], true});
    return;
  }
  // kernel weights: scan to the right of i while r < D_i + D_max; keep r < D_i + D_j = 2 h_ij
  const PetscReal D_max = *std::max_element(sph->D.begin(), sph->D.end());
  for (PetscInt i = 0; i < n; ++i) {
    const PetscReal x_i = u[NFIELDS * i + SX], reach = sph->D[i] + D_max;
    const PetscInt k_end = periodic ? i + n : n; // images of the first particles lie beyond x_right
    for (PetscInt k = i + 1; k < k_end; ++k) {
      const PetscInt j = k < n ? k : k - n;
      const PetscReal r = u[NFIELDS * j + SX] + (k < n ? 0.0 : L) - x_i;
      if (r >= reach) break;
      if (r < sph->D[i] + sph->D[j]) pairs.push_back({i, j, r, k == i + 1});
    }
  }
}

} // namespace csph
