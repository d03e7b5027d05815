// RHS of the contact SPH (method.md §h): one Riemann solution per interacting pair, accumulated
// into density, velocity and energy rates, with or without CSPM normalisation (paper eqs. 4-6, 10-12).
// References: Parshikov & Medin, JCP 180 (2002); Xu, Tang & Zhang (2006); Chen et al. (1999); docs/method.md.
#include "physics/eos.hpp"
#include "physics/kernel.hpp"
#include "riemann/dukowicz.hpp"
#include "riemann/solvers.hpp"
#include "sph/reconstruct.hpp"
#include "sph/sph.hpp"
#include <algorithm>

namespace csph {

// ---------------------------------------------------------------------------------------------
// Pair loop, method.md §h steps 1-2. Pairs have x_j > x_i (s_ij = +1), so W_x,ij = W' and
// W_x,ji = -W'. Accumulated per particle, with V_j = D_j:
//   B = sum V_j (x_j - x_i) W_x, S = sum V_j W_x, Rrho = sum V_j (v* - v_i) W_x,
//   P = sum V_j p* W_x, Re = sum V_j p* (v* - v_i) W_x, RE = sum V_j p* v* W_x.
// Muscl: the pair states are the reconstructed contact states of reconstruct.hpp (consistent scheme:
// every pair is a nearest-neighbour pair), else the particles' own states.
template <RiemannType T, bool Consistent, bool Muscl> static void PairLoop(SPHContext *sph, const PetscScalar *u) {
  const PetscReal *D = sph->D.data(), *p = sph->p.data(), *c = sph->c.data(), *gamma = sph->gamma.data();
  PetscReal *B = sph->B.data(), *S = sph->S.data(), *Rrho = sph->Rrho.data(), *P = sph->P.data(), *Re = sph->Re.data(), *RE = sph->RE.data();
  PetscReal *vstar_left = sph->vstar_left.data(), *vstar_right = sph->vstar_right.data();
  const PetscReal sw = sph->scheme.riemann_switch;
  const PetscInt newton = sph->scheme.riemann_newton;
  SolveCounts counts;
  PetscInt64 fallbacks = 0;
  auto pair = [&](PetscInt i, PetscInt j, PetscReal r, bool nearest) {
    const PetscReal v_i = u[NFIELDS * i + SU], v_j = u[NFIELDS * j + SU];
    PairState L, R;
    if (Muscl) {
      if (!SPHReconstructedPair(sph, u, i, j, &L, &R)) ++fallbacks;
    } else {
      L = {u[NFIELDS * i + SRHO], v_i, p[i], c[i], gamma[i]};
      R = {u[NFIELDS * j + SRHO], v_j, p[j], c[j], gamma[j]};
    }
    const PairStar star = SolvePair<T>(L, R, sw, counts, newton);
    const PetscReal v_star = star.u_star, p_star = star.p_star; // s = +1: lab frame = pair frame
    // W'(r_ij, h_ij), or the consistent weight -1/(2 D_i D_j) that makes 2 V_i V_j |W'| = 1 (§k)
    const PetscReal dW = Consistent ? -0.5 / (D[i] * D[j]) : kernel_dw(r, 0.5 * (D[i] + D[j]));
    const PetscReal w_i = D[j] * dW, w_j = -D[i] * dW; // V_j W_x,ij and V_i W_x,ji
    B[i] += w_i * r;
    B[j] -= w_j * r;
    S[i] += w_i;
    S[j] += w_j;
    Rrho[i] += w_i * (v_star - v_i);
    Rrho[j] += w_j * (v_star - v_j);
    P[i] += w_i * p_star;
    P[j] += w_j * p_star;
    Re[i] += w_i * p_star * (v_star - v_i);
    Re[j] += w_j * p_star * (v_star - v_j);
    RE[i] += w_i * p_star * v_star;
    RE[j] += w_j * p_star * v_star;
    if (nearest) {
      vstar_right[i] = v_star;
      vstar_left[j] = v_star;
    }
  };
  if (Consistent) { // nearest neighbours by construction: no pair list (SPHFindPairs gives the same pairs)
    const PetscInt n = sph->n;
    for (const Window &w : sph->quiet.pairs) // the pairs with an active particle (quiescent.hpp)
      for (PetscInt i = w.lo; i < w.hi; ++i) pair(i, i + 1, u[NFIELDS * (i + 1) + SX] - u[NFIELDS * i + SX], true);
    if (sph->periodic() && n > 1) pair(n - 1, 0, u[SX] + sph->length() - u[NFIELDS * (n - 1) + SX], true);
  } else {
    for (const Pair &pr : sph->pairs) pair(pr.i, pr.j, pr.r, pr.nearest);
  }
  sph->solves.acoustic += counts.acoustic;
  sph->solves.dukowicz += counts.dukowicz;
  sph->solves.exact += counts.exact;
  sph->solves.trrs += counts.trrs;
  sph->solves.newton += counts.newton;
  sph->reconstruct_fallbacks += fallbacks;
}

template <RiemannType T> static void PairLoopFor(SPHContext *sph, const PetscScalar *u) {
  if (sph->scheme.weights == WEIGHTS_CONSISTENT) {
    if (sph->scheme.reconstruct == RECONSTRUCT_MUSCL) PairLoop<T, true, true>(sph, u);
    else PairLoop<T, true, false>(sph, u);
  } else {
    PairLoop<T, false, false>(sph, u); // muscl with kernel weights is refused in SchemeSetFromOptions
  }
}

static PairStar SolveWallPair(const SPHContext *sph, const PairState &L, const PairState &R, SolveCounts &n) {
  const PetscReal sw = sph->scheme.riemann_switch;
  const PetscInt nw = sph->scheme.riemann_newton;
  switch (sph->scheme.riemann) {
  case RIEMANN_ACOUSTIC: return SolvePair<RIEMANN_ACOUSTIC>(L, R, sw, n, nw);
  case RIEMANN_DUKOWICZ: return SolvePair<RIEMANN_DUKOWICZ>(L, R, sw, n, nw);
  case RIEMANN_EXACT: return SolvePair<RIEMANN_EXACT>(L, R, sw, n, nw);
  case RIEMANN_TRRS: return SolvePair<RIEMANN_TRRS>(L, R, sw, n, nw);
  default: return SolvePair<RIEMANN_AUTO>(L, R, sw, n, nw);
  }
}

// ---------------------------------------------------------------------------------------------
// The virtual partner g of an end particle b (method.md §c): at x_g = x_b + s D_b (s = -1 on the
// left, +1 on the right), V_g = h_bg = r_bg = D_b, so W' = -1/(2 D_b^2) for either weight.
//   free:         p* = 0, U* = escape velocity along b->g (Dukowicz curve or exact)
//   wall:         the mirror state; u* = 0 exactly (the wall is at rest), p* from the pair solver
//   transmissive: the end particle's own state, p* = p_b, v* = v_b
static void BoundaryPartner(SPHContext *sph, const PetscScalar *u, int side) {
  const BCType bc = side == 0 ? sph->bc_left : sph->bc_right;
  if (bc == BC_PERIODIC || bc == BC_HALO || (bc == BC_FREE && sph->scheme.free_surface == FREE_SURFACE_NONE) || !sph->quiet.end_active[side]) return;
  const PetscInt b = side == 0 ? 0 : sph->n - 1;
  const PetscReal s = side == 0 ? -1.0 : 1.0;
  const PetscReal v_b = u[NFIELDS * b + SU];
  const PairState Sb = {u[NFIELDS * b + SRHO], s * v_b, sph->p[b], sph->c[b], sph->gamma[b]};
  PetscReal p_star, v_star;
  if (bc == BC_FREE) {
    p_star = 0;
    v_star = s * (sph->scheme.escape == ESCAPE_EXACT ? exact_escape_velocity(Sb) : dukowicz_escape_velocity(Sb));
  } else if (bc == BC_WALL) {
    PairState mirror = Sb;
    mirror.u = -Sb.u;
    p_star = SolveWallPair(sph, Sb, mirror, sph->solves).p_star;
    v_star = 0;
  } else {
    p_star = sph->p[b];
    v_star = v_b;
  }
  const PetscReal D_b = sph->D[b];
  const PetscReal w = D_b * s * (-0.5 / (D_b * D_b)); // V_g W_x,bg
  sph->B[b] += w * s * D_b;
  sph->S[b] += w;
  sph->Rrho[b] += w * (v_star - v_b);
  sph->P[b] += w * p_star;
  sph->Re[b] += w * p_star * (v_star - v_b);
  sph->RE[b] += w * p_star * v_star;
  (side == 0 ? sph->vstar_left : sph->vstar_right)[b] = v_star;
}

// p* at each wall partner of state U (0 where the end is not a wall), without a full evaluation;
// the rank that owns the end particle solves it, every rank gets it.
PetscErrorCode SPHWallPressures(SPHContext *sph, Vec U, PetscReal p_star[2]) {
  const PetscScalar *u;
  PetscReal mine[2] = {0, 0};
  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(U, &u));
  for (int side = 0; side < 2; ++side) {
    const bool owner = side == 0 ? sph->own_lo == 0 : sph->own_hi == sph->n_global;
    if ((side == 0 ? sph->domain_left : sph->domain_right) != BC_WALL || !owner) continue;
    const PetscInt g = side == 0 ? 0 : sph->n_global - 1;
    const PetscScalar *s = u + NFIELDS * (g - sph->own_lo);
    const PetscReal gamma = sph->gamma_all[g];
    const PetscReal e = sph->scheme.energy == ENERGY_TOTAL ? s[SW] - 0.5 * s[SU] * s[SU] : s[SW];
    const PetscReal p = std::max(0.0, eos_pressure(gamma, s[SRHO], e));
    const PetscReal axis = side == 0 ? -1.0 : 1.0;
    const PairState Sb = {s[SRHO], axis * s[SU], p, eos_sound_speed(gamma, s[SRHO], p), gamma};
    PairState mirror = Sb;
    mirror.u = -Sb.u;
    SolveCounts uncounted;
    mine[side] = SolveWallPair(sph, Sb, mirror, uncounted).p_star;
  }
  PetscCall(VecRestoreArrayRead(U, &u));
  if (sph->size > 1) PetscCallMPI(MPIU_Allreduce(mine, p_star, 2, MPIU_REAL, MPIU_SUM, sph->comm));
  else p_star[0] = mine[0], p_star[1] = mine[1];
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
PetscErrorCode SPHRHSFunction(TS ts, PetscReal t, Vec U, Vec F, void *ctx) {
  SPHContext *sph = static_cast<SPHContext *>(ctx);
  const PetscScalar *u;
  PetscScalar *f;
  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(sph->ev_rhs, 0, 0, 0, 0));
  ++sph->rhs_evals;
  PetscCall(SPHGetWindow(sph, U, &u));       // own particles and their halo
  PetscCall(SPHEnsureHaloReach(sph, U, &u)); // kernel weights on P ranks: the halo covers every pair
  const PetscInt n = sph->n;
  PetscCall(VecGetArray(F, &f));

  PetscCall(PetscLogEventBegin(sph->ev_neighbours, 0, 0, 0, 0));
  SPHFindQuiescent(sph, u, sph->scheme.skip_quiescent); // what to solve: [0, n) with -sph_skip off
  for (const Window &w : sph->quiet.halo) {
    SPHComputeDerived(sph, u, w.lo, w.hi);
    for (std::vector<PetscReal> *acc : {&sph->B, &sph->S, &sph->Rrho, &sph->P, &sph->Re, &sph->RE}) std::fill(acc->begin() + w.lo, acc->begin() + w.hi, 0.0);
    for (PetscInt i = w.lo; i < w.hi; ++i) sph->vstar_left[i] = sph->vstar_right[i] = u[NFIELDS * i + SU]; // no contact: own velocity
  }
  if (sph->scheme.weights == WEIGHTS_KERNEL) SPHFindPairs(sph, u, &sph->quiet); // the consistent weights pair nearest neighbours directly
  PetscCall(PetscLogEventEnd(sph->ev_neighbours, 0, 0, 0, 0));

  PetscCall(PetscLogEventBegin(sph->ev_pairs, 0, 0, 0, 0));
  if (sph->scheme.reconstruct == RECONSTRUCT_MUSCL) SPHReconstruct(sph, u);
  switch (sph->scheme.riemann) {
  case RIEMANN_ACOUSTIC: PairLoopFor<RIEMANN_ACOUSTIC>(sph, u); break;
  case RIEMANN_DUKOWICZ: PairLoopFor<RIEMANN_DUKOWICZ>(sph, u); break;
  case RIEMANN_EXACT: PairLoopFor<RIEMANN_EXACT>(sph, u); break;
  case RIEMANN_TRRS: PairLoopFor<RIEMANN_TRRS>(sph, u); break;
  case RIEMANN_AUTO: PairLoopFor<RIEMANN_AUTO>(sph, u); break;
  }
  BoundaryPartner(sph, u, 0);
  BoundaryPartner(sph, u, 1);
  PetscCall(PetscLogEventEnd(sph->ev_pairs, 0, 0, 0, 0));

  // method.md §h step 3: CSPM (10)-(12) divides by B_i; the contact form (4)-(6) has B_i = -1
  PetscCall(PetscLogEventBegin(sph->ev_cspm, 0, 0, 0, 0));
  const CspmMode cspm = sph->scheme.cspm;
  const bool has_ends = !sph->periodic(), total = sph->scheme.energy == ENERGY_TOTAL;
  const bool contact_motion = sph->scheme.motion == MOTION_CONTACT;
  SPHQuiescentRates(sph, u, f);
  for (const Window &w : sph->quiet.active)
    for (PetscInt i = std::max(w.lo, sph->own_begin); i < std::min(w.hi, sph->own_end); ++i) { // the halo's rates belong to other ranks
    const PetscScalar *s = u + NFIELDS * i;
    PetscScalar *fi = f + NFIELDS * (i - sph->own_begin);
    const PetscReal rho = s[SRHO], v = s[SU];
    const bool normalise = cspm == CSPM_ALL || (cspm == CSPM_BOUNDARY && has_ends && (i == 0 || i == n - 1));
    PetscReal drho, dv, de, dE;
    if (normalise) {
      const PetscReal inv_B = 1.0 / sph->B[i];
      drho = -2.0 * rho * sph->Rrho[i] * inv_B;                 // (10)
      dv = -2.0 / rho * (sph->P[i] - sph->p[i] * sph->S[i]) * inv_B; // (11): sum V_j (p* - p_i) W_x
      de = -2.0 / rho * sph->Re[i] * inv_B;                     // (12)
      dE = de + v * dv;
    } else {
      drho = 2.0 * rho * sph->Rrho[i]; // (4)
      dv = 2.0 / rho * sph->P[i];      // (5)
      de = 2.0 / rho * sph->Re[i];     // (6)
      dE = 2.0 / rho * sph->RE[i];     // (5)+(6): pairwise antisymmetric, conserves sum m E exactly
    }
    fi[SX] = contact_motion ? 0.5 * (sph->vstar_left[i] + sph->vstar_right[i]) : v; // §k fix A
    fi[SU] = dv;
    fi[SRHO] = drho;
    fi[SW] = total ? dE : de;
  }
  PetscCall(PetscLogEventEnd(sph->ev_cspm, 0, 0, 0, 0));

  PetscCall(VecRestoreArray(F, &f));
  PetscCall(SPHRestoreWindow(sph, U, &u));
  PetscCall(PetscLogEventEnd(sph->ev_rhs, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

} // namespace csph
