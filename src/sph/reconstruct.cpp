// MUSCL pair states for the consistent scheme (docs/accuracy.md): limited slopes of rho, u, p in the
// mass coordinate, extrapolated by half a particle (m_i/2) to each contact; per-pair first-order
// fallback where a reconstructed rho or p would not be positive.
// References: van Leer (1979); Toro (2009) §13.4 (minmod, van Leer, monotonised central limiters).
#include "sph/reconstruct.hpp"
#include "physics/eos.hpp"
#include <cmath>

namespace csph {

// Limited slope from the backward and forward slopes a, b (zero at extrema).
template <LimiterType T> static inline PetscReal Limit(PetscReal a, PetscReal b);
template <> inline PetscReal Limit<LIMITER_MINMOD>(PetscReal a, PetscReal b) {
  if (a * b <= 0) return 0;
  return a > 0 ? std::fmin(a, b) : std::fmax(a, b);
}
template <> inline PetscReal Limit<LIMITER_VANLEER>(PetscReal a, PetscReal b) {
  const PetscReal ab = a * b;
  return ab > 0 ? 2.0 * ab / (a + b) : 0.0;
}
template <> inline PetscReal Limit<LIMITER_MC>(PetscReal a, PetscReal b) {
  if (a * b <= 0) return 0;
  const PetscReal m = std::fmin(std::fmin(2.0 * std::fabs(a), 2.0 * std::fabs(b)), 0.5 * std::fabs(a + b));
  return a > 0 ? m : -m;
}

template <LimiterType T> static void Slopes(SPHContext *sph, const PetscScalar *u, PetscInt lo, PetscInt hi) {
  const PetscInt n = sph->n;
  const bool periodic = sph->periodic();
  const PetscReal *m = sph->m.data(), *p = sph->p.data();
  auto q = [&](PetscInt k, int f) { return f == 2 ? p[k] : u[NFIELDS * k + (f == 0 ? SRHO : SU)]; };
  std::vector<PetscReal> *out[3] = {&sph->dq_rho, &sph->dq_u, &sph->dq_p};
  const PetscReal flatten = sph->scheme.reconstruct_flatten;
  for (PetscInt i = lo; i < hi; ++i) {
    const bool end = !periodic && (i == 0 || i == n - 1);
    if (end || n < 3) {
      for (int f = 0; f < 3; ++f) (*out[f])[i] = 0;
      continue;
    }
    const PetscInt a = i == 0 ? n - 1 : i - 1, b = i == n - 1 ? 0 : i + 1;
    if (flatten > 0 && u[NFIELDS * b + SU] < u[NFIELDS * a + SU]) { // in a strong compression: first order
      const PetscReal pmax = std::fmax(p[a], std::fmax(p[i], p[b])), pmin = std::fmin(p[a], std::fmin(p[i], p[b]));
      if (pmax > flatten * pmin) {
        for (int f = 0; f < 3; ++f) (*out[f])[i] = 0;
        continue;
      }
    }
    const PetscReal inv_ma = 2.0 / (m[a] + m[i]), inv_mb = 2.0 / (m[i] + m[b]);
    for (int f = 0; f < 3; ++f) {
      const PetscReal qi = q(i, f);
      (*out[f])[i] = 0.5 * m[i] * Limit<T>((qi - q(a, f)) * inv_ma, (q(b, f) - qi) * inv_mb);
    }
  }
}

void SPHReconstruct(SPHContext *sph, const PetscScalar *u) {
  const size_t n = (size_t)sph->n;
  for (std::vector<PetscReal> *v : {&sph->dq_rho, &sph->dq_u, &sph->dq_p})
    if (v->size() != n) v->assign(n, 0.0);
  for (const Window &w : sph->quiet.near) { // the particles of the pairs solved (all of them without skipping)
    switch (sph->scheme.limiter) {
    case LIMITER_MINMOD: Slopes<LIMITER_MINMOD>(sph, u, w.lo, w.hi); break;
    case LIMITER_VANLEER: Slopes<LIMITER_VANLEER>(sph, u, w.lo, w.hi); break;
    case LIMITER_MC: Slopes<LIMITER_MC>(sph, u, w.lo, w.hi); break;
    }
  }
}

} // namespace csph
