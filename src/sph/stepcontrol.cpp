// Time-step bound, physical-state check and conserved totals of the contact-SPH state:
// dt <= C min_i D_i / (c_i + max_j |v_i - v_j|) (docs/method.md, "Time step"), rho > 0, e >= 0, order.
// References: Toro (2009) §6.3.2 (CFL condition); method.md §h step 5.
#include "riemann/dukowicz.hpp"
#include "sph/sph.hpp"
#include <algorithm>
#include <cmath>

namespace csph {

PetscErrorCode SPHStableDt(TS ts, Vec U, PetscReal *dt_max, void *ctx) {
  SPHContext *sph = static_cast<SPHContext *>(ctx);
  const PetscScalar *u;
  const PetscInt n = sph->n;
  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(U, &u));
  // -sph_skip_cfl: a quiescent particle's contacts all have its velocity (dv = 0) and its D/c is the same bits
  // over its whole stretch, so the stretch's bound is that of any one particle (sph/quiescent.hpp)
  SPHFindQuiescent(sph, u, sph->scheme.skip_cfl);
  const QuiescentWindows &q = sph->quiet;
  std::vector<PetscReal> &dv_max = sph->Rrho; // work space: largest |v_i - v_j| over i's contacts
  for (const Window &w : q.halo) {
    SPHComputeDerived(sph, u, w.lo, w.hi);
    std::fill(dv_max.begin() + w.lo, dv_max.begin() + w.hi, 0.0);
  }
  auto contact = [&](PetscInt i, PetscInt j) {
    const PetscReal dv = std::fabs(u[NFIELDS * i + SU] - u[NFIELDS * j + SU]);
    dv_max[i] = std::max(dv_max[i], dv);
    dv_max[j] = std::max(dv_max[j], dv);
  };
  if (sph->scheme.weights == WEIGHTS_CONSISTENT) { // nearest neighbours, as in the RHS
    for (const Window &w : q.pairs)
      for (PetscInt i = w.lo; i < w.hi; ++i) contact(i, i + 1);
    if (sph->periodic() && n > 1) contact(n - 1, 0);
  } else {
    SPHFindPairs(sph, u, &q);
    for (const Pair &pr : sph->pairs) contact(pr.i, pr.j);
  }
  // boundary partners: the escape velocity relative to v_b (free), the mirror 2|v_b| (wall)
  for (int side = 0; side < 2 && !sph->periodic(); ++side) {
    if (!q.end_active[side]) continue; // a quiet end: transmissive, a wall at v_b = 0, no partner (dv = 0)
    const BCType bc = side == 0 ? sph->bc_left : sph->bc_right;
    const PetscInt b = side == 0 ? 0 : n - 1;
    const PetscReal v_b = u[NFIELDS * b + SU];
    PetscReal dv = 0;
    if (bc == BC_FREE && sph->scheme.free_surface == FREE_SURFACE_PARTNER) {
      const PairState Sb = {u[NFIELDS * b + SRHO], 0.0, sph->p[b], sph->c[b], sph->gamma[b]};
      dv = sph->scheme.escape == ESCAPE_EXACT ? exact_escape_velocity(Sb) : dukowicz_escape_velocity(Sb);
    } else if (bc == BC_WALL) dv = 2 * std::fabs(v_b);
    dv_max[b] = std::max(dv_max[b], dv);
  }
  PetscReal dt = PETSC_MAX_REAL;
  auto bound = [&](PetscInt lo, PetscInt hi) {
    for (PetscInt i = lo; i < hi; ++i) {
      const PetscReal speed = sph->c[i] + dv_max[i];
      if (speed > 0) dt = std::min(dt, sph->D[i] / speed);
    }
  };
  PetscInt from = 0;
  for (const Window &w : q.active) {
    if (from < w.lo) { // a quiescent stretch: one particle (halos do not reach it, so dv_max is cleared here)
      SPHComputeDerived(sph, u, from, from + 1);
      dv_max[from] = 0;
      bound(from, from + 1);
    }
    bound(w.lo, w.hi);
    from = w.hi;
  }
  if (from < n) {
    SPHComputeDerived(sph, u, from, from + 1);
    dv_max[from] = 0;
    bound(from, from + 1);
  }
  PetscCall(VecRestoreArrayRead(U, &u));
  *dt_max = dt < PETSC_MAX_REAL ? sph->scheme.cfl * dt : PETSC_MAX_REAL;
  PetscFunctionReturn(0);
}

PetscErrorCode SPHDiagnose(const SPHContext *sph, Vec U, char *msg, size_t len, PetscBool *ok) {
  const PetscScalar *u;
  static const char *names[NFIELDS] = {"position x", "velocity u", "density rho", "energy"};
  const bool total = sph->scheme.energy == ENERGY_TOTAL;
  PetscFunctionBeginUser;
  *ok = PETSC_TRUE;
  if (msg && len) msg[0] = 0;
  PetscCall(VecGetArrayRead(U, &u));
  for (PetscInt i = 0; i < sph->n && *ok; ++i) // non-finite values first: they would also look like crossings
    for (int q = 0; q < NFIELDS && *ok; ++q)
      if (!std::isfinite(u[NFIELDS * i + q])) {
        *ok = PETSC_FALSE;
        if (msg) PetscCall(PetscSNPrintf(msg, len, "non-finite %s (%g) at particle %" PetscInt_FMT, names[q], (double)u[NFIELDS * i + q], i));
      }
  for (PetscInt i = 0; i < sph->n && *ok; ++i) {
    const PetscScalar *s = u + NFIELDS * i;
    const PetscReal e = total ? s[SW] - 0.5 * s[SU] * s[SU] : s[SW];
    const PetscReal e_tol = 1e-13 * (total ? std::fabs(s[SW]) + 0.5 * s[SU] * s[SU] : 0.0); // round-off of E - u^2/2
    if (!(s[SRHO] > 0)) {
      *ok = PETSC_FALSE;
      if (msg) PetscCall(PetscSNPrintf(msg, len, "density rho = %g <= 0 at particle %" PetscInt_FMT " (x = %.10g)", (double)s[SRHO], i, (double)s[SX]));
    } else if (e < -e_tol) {
      *ok = PETSC_FALSE;
      if (msg) PetscCall(PetscSNPrintf(msg, len, "specific internal energy e = %g < 0 at particle %" PetscInt_FMT " (x = %.10g)", (double)e, i, (double)s[SX]));
    } else if (i + 1 < sph->n && !(u[NFIELDS * (i + 1) + SX] > s[SX])) {
      *ok = PETSC_FALSE;
      if (msg)
        PetscCall(PetscSNPrintf(msg, len, "particles %" PetscInt_FMT " and %" PetscInt_FMT " crossed (x = %.10g >= %.10g)", i, i + 1, (double)s[SX],
                                (double)u[NFIELDS * (i + 1) + SX]));
    }
  }
  if (*ok && sph->periodic() && sph->n > 1 && !(u[SX] + sph->length() > u[NFIELDS * (sph->n - 1) + SX])) {
    *ok = PETSC_FALSE;
    if (msg) PetscCall(PetscSNPrintf(msg, len, "particles %" PetscInt_FMT " and 0 crossed across the periodic end", sph->n - 1));
  }
  PetscCall(VecRestoreArrayRead(U, &u));
  PetscFunctionReturn(0);
}

PetscErrorCode SPHCheckState(TS ts, PetscReal t, Vec U, PetscBool *ok, void *ctx) {
  PetscFunctionBeginUser;
  PetscCall(SPHDiagnose(static_cast<SPHContext *>(ctx), U, nullptr, 0, ok));
  PetscFunctionReturn(0);
}

PetscErrorCode SPHTotals(const SPHContext *sph, Vec U, Totals *tot) {
  const PetscScalar *u;
  const bool total = sph->scheme.energy == ENERGY_TOTAL;
  PetscFunctionBeginUser;
  *tot = Totals{0, 0, 0, 0};
  PetscCall(VecGetArrayRead(U, &u));
  for (PetscInt i = 0; i < sph->n; ++i) {
    const PetscScalar *s = u + NFIELDS * i;
    const PetscReal m = sph->m[i], v = s[SU];
    const PetscReal E = total ? s[SW] : s[SW] + 0.5 * v * v;
    const PetscReal e = E - 0.5 * v * v;
    const PetscReal p = std::max(0.0, (sph->gamma[i] - 1) * s[SRHO] * e);
    tot->mass += m;
    tot->momentum += m * v;
    tot->energy += m * E;
    tot->momentum_scale += m * (std::fabs(v) + std::sqrt(sph->gamma[i] * p / s[SRHO]));
  }
  PetscCall(VecRestoreArrayRead(U, &u));
  PetscFunctionReturn(0);
}

} // namespace csph
