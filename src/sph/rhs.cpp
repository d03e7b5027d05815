// RHS of the contact SPH (method.md §h): one Riemann solution per interacting pair, accumulated
// into density, velocity and energy rates, with or without CSPM normalisation (paper eqs. 4-6, 10-12);
// for the consistent weights (§k) in contact form: the contacts' solutions first, then the rates.
// References: Parshikov & Medin, JCP 180 (2002); Xu, Tang & Zhang (2006); Chen et al. (1999); docs/method.md.
#include "physics/eos.hpp"
#include "physics/kernel.hpp"
#include "riemann/dukowicz.hpp"
#include "riemann/solvers.hpp"
#include "sph/reconstruct.hpp"
#include "sph/sph.hpp"
#include <algorithm>
#include <limits>

namespace csph {

// ---------------------------------------------------------------------------------------------
// Pair loop, method.md §h steps 1-2. Pairs have x_j > x_i (s_ij = +1), so W_x,ij = W' and
// W_x,ji = -W'. Accumulated per particle, with V_j = D_j:
//   B = sum V_j (x_j - x_i) W_x, S = sum V_j W_x, Rrho = sum V_j (v* - v_i) W_x,
//   P = sum V_j p* W_x, Re = sum V_j p* (v* - v_i) W_x, RE = sum V_j p* v* W_x.
// Kernel weights (the paper and contact schemes): the pairs of SPHFindPairs, the particles' own states.
template <RiemannType T> static void PairLoop(SPHContext *sph, const PetscScalar *u) {
  const PetscReal *D = sph->D.data(), *p = sph->p.data(), *c = sph->c.data(), *gamma = sph->gamma.data();
  PetscReal *B = sph->B.data(), *S = sph->S.data(), *Rrho = sph->Rrho.data(), *P = sph->P.data(), *Re = sph->Re.data(), *RE = sph->RE.data();
  PetscReal *vstar_left = sph->vstar_left.data(), *vstar_right = sph->vstar_right.data();
  const PetscReal sw = sph->scheme.riemann_switch;
  const PetscInt newton = sph->scheme.riemann_newton;
  SolveCounts counts;
  for (const Pair &pr : sph->pairs) {
    const PetscInt i = pr.i, j = pr.j;
    const PetscReal r = pr.r, v_i = u[NFIELDS * i + SU], v_j = u[NFIELDS * j + SU];
    const PairState L = {SPHDensity(sph, u, i), v_i, p[i], c[i], gamma[i]};
    const PairState R = {SPHDensity(sph, u, j), v_j, p[j], c[j], gamma[j]};
    const PairStar star = SolvePair<T>(L, R, sw, counts, newton);
    const PetscReal v_star = star.u_star, p_star = star.p_star; // s = +1: lab frame = pair frame
    const PetscReal dW = kernel_dw(r, 0.5 * (D[i] + D[j]));     // W'(r_ij, h_ij)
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
    if (pr.nearest) {
      vstar_right[i] = v_star;
      vstar_left[j] = v_star;
    }
  }
  sph->solves += counts;
}

// ---------------------------------------------------------------------------------------------
// The acoustic solution (eqs. 1-2, method.md §a) of the nearest-neighbour pair (i, j) into
// p_contact[k], v_contact[k]: what SolvePair<acoustic or auto> gives with
// SPHReconstructedPair, without branches, with one division and two square roots per pair where
// the scalar solver takes five divisions: Z = rho c = sqrt(gamma p rho) for reconstructed states,
// and sigma < switch tested as |p* - p_K| < switch gamma_K p_K (rho c^2 = gamma p; the two tests
// differ only for a pair within round-off of the switch). Where that solver would not take the
// acoustic value -- a cold side (c = 0), Strength: sigma >= switch (method.md §j), Muscl: a
// reconstructed rho or p <= 0 -- p_contact is NaN, for the caller to solve one by one.
// (Out of line with restrict parameters gcc vectorises the loop over the pairs; that measured ~10%
// slower per RHS: the strided loads of the state cost more than the packed sqrt and division save.)
template <bool Strength, bool Muscl, bool Split, bool Volume>
static inline void AcousticContact(SPHContext *sph, const PetscScalar *__restrict u, PetscReal sw, PetscInt i, PetscInt j, PetscInt k) {
  const PetscReal *__restrict p = sph->p.data(), *__restrict gamma = sph->gamma.data();
  PetscReal rho_L = SPHDensity<Volume>(sph, u, i), rho_R = SPHDensity<Volume>(sph, u, j), u_L = u[NFIELDS * i + SU], u_R = u[NFIELDS * j + SU];
  PetscReal p_L = p[i], p_R = p[j], Z_L, Z_R;
  bool ok = true;
  if (Muscl) { // reconstruct.hpp: the states at the contact
    rho_L += sph->dq_rho[i], rho_R -= sph->dq_rho[j], u_L += sph->dq_u[i], u_R -= sph->dq_u[j], p_L += sph->dq_p[i], p_R -= sph->dq_p[j];
    ok = (rho_L > 0) & (rho_R > 0) & (p_L > 0) & (p_R > 0);
    Z_L = std::sqrt(gamma[i] * p_L * rho_L);
    Z_R = std::sqrt(gamma[j] * p_R * rho_R);
  } else {
    Z_L = rho_L * sph->c[i];
    Z_R = rho_R * sph->c[j];
  }
  const PetscReal inv = 1.0 / (Z_L + Z_R);
  const PetscReal p_star = (Z_R * p_L + Z_L * p_R + Z_L * Z_R * (u_L - u_R)) * inv; // (2)
  const PetscReal u_star = (Z_L * u_L + Z_R * u_R + p_L - p_R) * inv;             // (1)
  bool weak = ok & (Z_L > 0) & (Z_R > 0);
  if (Strength) weak = weak & (std::fabs(p_star - p_L) < sw * gamma[i] * p_L) & (std::fabs(p_star - p_R) < sw * gamma[j] * p_R);
  // a pair that opens a vacuum, u_R - u_L >= 2 c_L/(gamma_L - 1) + 2 c_R/(gamma_R - 1), has p* < 0 here
  // (2/(gamma - 1) > 1/gamma): the scalar path tests it and splits it (with auto such pairs are strong anyway)
  if (Split) weak = weak & (p_star >= 0);
  sph->p_contact[k] = weak ? (p_star < 0 ? 0.0 : p_star) : std::numeric_limits<PetscReal>::quiet_NaN(); // cavitation clip p* >= 0
  sph->v_contact[k] = u_star;
}

// ---------------------------------------------------------------------------------------------
// Consistent weights (method.md §k): each particle i has two contacts, k = i (with i-1) on its left
// and k = i+1 (with i+1) on its right; contacts 0 and n are the boundary partners' (or the periodic
// wrap contact). The pair solutions go to p_contact[k], v_contact[k]; no pair sums are accumulated.
// Muscl: the pair states are the reconstructed contact states of reconstruct.hpp.
// Split: -sph_cavitation split, a contact whose two states open a vacuum becomes two free surfaces, each
// side's face at its escape velocity as at a free end (method.md §c), p* = 0; with the volume evolved
// it stays split while its faces are apart, whatever the states (SPHFacesApart).
// Volume: -sph_evolve volume (rho from the derived array, SPHDensity).
template <RiemannType T, bool Muscl, bool Split, bool Volume> static void ContactLoop(SPHContext *sph, const PetscScalar *u) {
  const PetscReal *p = sph->p.data(), *c = sph->c.data(), *gamma = sph->gamma.data();
  PetscReal *p_contact = sph->p_contact.data(), *v_contact = sph->v_contact.data();
  const PetscReal sw = sph->scheme.riemann_switch;
  const PetscInt n = sph->n, newton = sph->scheme.riemann_newton;
  SolveCounts counts;
  PetscInt64 fallbacks = 0;
  sph->split.clear();
  // Volume: a contact whose faces are apart (SPHFacesApart) is a vacuum whatever its states, until they meet
  const bool faces = Volume && !sph->face_offset.empty();
  auto split = [&](const PairState &L, const PairState &R, PetscInt i, PetscInt j, PetscInt k) {
    const PetscReal du = R.u - L.u;
    const bool opens = du > 0 && du >= 2 * L.c / (L.gamma - 1) + 2 * R.c / (R.gamma - 1); // Toro (2009) eq. (4.40)
    if (!opens && !(faces && SPHFacesApart(sph, u, i, j, k))) return false;
    const PairState mirror = {R.rho, -R.u, R.p, R.c, R.gamma}; // R's escape is along -x
    const PetscReal face_left = EscapeVelocity(sph->scheme.escape, L), face_right = -EscapeVelocity(sph->scheme.escape, mirror);
    p_contact[k] = 0;
    v_contact[k] = 0.5 * (face_left + face_right); // read by nothing but kept finite: the rates take the faces
    sph->split.push_back({k, face_left, face_right});
    ++sph->split_contacts;
    return true;
  };
  auto contact = [&](PetscInt i, PetscInt j, PetscInt k) {
    PairState L, R;
    if (Muscl) {
      if (!SPHReconstructedPair<Volume>(sph, u, i, j, &L, &R)) ++fallbacks;
    } else {
      L = {SPHDensity<Volume>(sph, u, i), u[NFIELDS * i + SU], p[i], c[i], gamma[i]};
      R = {SPHDensity<Volume>(sph, u, j), u[NFIELDS * j + SU], p[j], c[j], gamma[j]};
    }
    if (Split && split(L, R, i, j, k)) return;
    const PairStar star = SolvePair<T>(L, R, sw, counts, newton);
    p_contact[k] = star.p_star;
    v_contact[k] = star.u_star;
  };
  constexpr bool acoustic_first = T == RIEMANN_AUTO || T == RIEMANN_ACOUSTIC;
  auto settle = [&](PetscInt i, PetscInt j, PetscInt k) { // after AcousticContact: the pairs it left (p* = NaN) one by one,
    if (p_contact[k] == p_contact[k] && !(Split && faces && SPHFacesApart(sph, u, i, j, k))) ++counts.acoustic; // and open vacuum gaps
    else contact(i, j, k);
  };
  for (const Window &w : sph->quiet.pairs) { // the pairs with an active particle (quiescent.hpp)
    if (!acoustic_first) {
      for (PetscInt i = w.lo; i < w.hi; ++i) contact(i, i + 1, i + 1);
      continue;
    }
    // the acoustic solutions of every pair in one branch-free pass; then the strong, cold or MUSCL-fallback ones
    for (PetscInt i = w.lo; i < w.hi; ++i) AcousticContact<T == RIEMANN_AUTO, Muscl, Split, Volume>(sph, u, sw, i, i + 1, i + 1);
    for (PetscInt i = w.lo; i < w.hi; ++i) settle(i, i + 1, i + 1);
  }
  if (sph->periodic() && n > 1) { // the wrap contact, as the interior ones (so P ranks, where it is interior, agree bit for bit)
    if (acoustic_first) {
      AcousticContact<T == RIEMANN_AUTO, Muscl, Split, Volume>(sph, u, sw, n - 1, 0, n);
      settle(n - 1, 0, n);
    } else contact(n - 1, 0, n);
    p_contact[0] = p_contact[n];
    v_contact[0] = v_contact[n];
  }
  sph->solves += counts;
  sph->reconstruct_fallbacks += fallbacks;
}

// The rates of particle i from its contacts (a = 1 present, 0 absent), the pair sums of §h in
// closed form with k = V_j W_x = -1/(2 D_i) for the right contact, +1/(2 D_i) for the left one:
//   S = k (aL - aR), Rrho = k (aL (vL - v) - aR (vR - v)), P = k (aL pL - aR pR),
//   Re = k (aL pL (vL - v) - aR pR (vR - v)), RE = k (aL pL vL - aR pR vR), B = -k (aL rL + aR rR);
// eqs. (4)-(6) or, Normalise, the CSPM forms (10)-(12). Interior particles (aL = aR = 1, no CSPM)
// reduce to Lagrangian Godunov fluxes: drho = rho^2/m (vL - vR), dv = (pL - pR)/m, dE = (pL vL - pR vR)/m.
// Volume (-sph_evolve volume): the rate of D = m/rho instead, dD = -(D/rho) drho, which in the contact
// form is aR (vR - v) - aL (vL - v): in the interior vR - vL, linear in the contact velocities (eq. V1).
template <bool Normalise, bool ContactMotion, bool Total, bool Volume>
static inline void ContactRates(const PetscScalar *s, PetscReal rho, PetscReal p_i, PetscReal D_i, PetscReal aL, PetscReal pL, PetscReal vL, PetscReal rL,
                                PetscReal aR, PetscReal pR, PetscReal vR, PetscReal rR, PetscScalar *fi) {
  const PetscReal v = s[SU], k = 0.5 / D_i;
  const PetscReal Rrho = k * (aL * (vL - v) - aR * (vR - v)), P = k * (aL * pL - aR * pR);
  const PetscReal Re = k * (aL * pL * (vL - v) - aR * pR * (vR - v));
  PetscReal drho, dD, dv, de, dE;
  if (Normalise) {
    const PetscReal inv_B = -1.0 / (k * (aL * rL + aR * rR)), S = k * (aL - aR);
    drho = -2.0 * rho * Rrho * inv_B;             // (10)
    dD = 2.0 * D_i * Rrho * inv_B;                // -(D/rho) (10)
    dv = -2.0 / rho * (P - p_i * S) * inv_B;      // (11)
    de = -2.0 / rho * Re * inv_B;                 // (12)
    dE = de + v * dv;
  } else {
    drho = 2.0 * rho * Rrho;                      // (4)
    dD = aR * vR - aL * vL - (aR - aL) * v;       // -(D/rho) (4), eq. (V1)
    dv = 2.0 / rho * P;                           // (5)
    de = 2.0 / rho * Re;                          // (6)
    dE = 2.0 / rho * k * (aL * pL * vL - aR * pR * vR); // (5)+(6): a flux difference, sum m E conserved
  }
  fi[SX] = ContactMotion ? 0.5 * ((aL ? vL : v) + (aR ? vR : v)) : v; // §k fix A (no contact: own velocity)
  fi[SU] = dv;
  fi[SRHO] = Volume ? dD : drho;
  fi[SW] = Total ? dE : de;
}

// Rates of the active own particles [lo, hi) of the consistent scheme; the interior loop has no
// branch and vectorises, the two end particles take their boundary contacts (and CSPM) apart.
template <bool ContactMotion, bool Total, bool Volume>
static void ContactRatesLoop(const SPHContext *sph, const PetscScalar *u, PetscInt lo, PetscInt hi, PetscScalar *f) {
  const PetscInt n = sph->n, own = sph->own_begin;
  const PetscReal *p = sph->p.data(), *D = sph->D.data(), *pc = sph->p_contact.data(), *vc = sph->v_contact.data();
  const bool cspm_ends = sph->scheme.cspm != CSPM_OFF && !sph->periodic(); // consistent + CSPM all is refused
  auto end = [&](PetscInt i, PetscReal vL, PetscReal vR) {
    const bool left = i == 0, right = i == n - 1;
    const PetscReal aL = left ? sph->contact_present[0] : 1.0, aR = right ? sph->contact_present[1] : 1.0;
    const PetscReal rL = left ? D[i] : u[NFIELDS * i + SX] - u[NFIELDS * (i - 1) + SX];
    const PetscReal rR = right ? D[i] : u[NFIELDS * (i + 1) + SX] - u[NFIELDS * i + SX];
    if (cspm_ends) ContactRates<true, ContactMotion, Total, Volume>(u + NFIELDS * i, SPHDensity<Volume>(sph, u, i), p[i], D[i], aL, pc[i], vL, rL, aR, pc[i + 1], vR, rR, f + NFIELDS * (i - own));
    else ContactRates<false, ContactMotion, Total, Volume>(u + NFIELDS * i, SPHDensity<Volume>(sph, u, i), p[i], D[i], aL, pc[i], vL, rL, aR, pc[i + 1], vR, rR, f + NFIELDS * (i - own));
  };
  const PetscInt lo0 = lo, hi0 = hi;
  if (lo == 0 && hi > 0) end(lo, vc[lo], vc[lo + 1]), ++lo;
  const bool last = hi == n && hi > lo;
  if (last) --hi;
  for (PetscInt i = lo; i < hi; ++i)
    ContactRates<false, ContactMotion, Total, Volume>(u + NFIELDS * i, SPHDensity<Volume>(sph, u, i), p[i], D[i], 1.0, pc[i], vc[i], 0.0, 1.0, pc[i + 1], vc[i + 1], 0.0, f + NFIELDS * (i - own));
  if (last) end(n - 1, vc[n - 1], vc[n]);
  if (sph->split.empty()) return;
  // split contacts (-sph_cavitation split): the particles beside them again, with their faces' velocities
  const std::vector<SplitContact> &split = sph->split; // in increasing k
  auto find = [&](PetscInt k) -> const SplitContact * {
    auto it = std::lower_bound(split.begin(), split.end(), k, [](const SplitContact &s, PetscInt key) { return s.k < key; });
    return it != split.end() && it->k == k ? &*it : nullptr;
  };
  const bool wrap = sph->periodic();
  auto redo = [&](PetscInt i) {
    if (i < lo0 || i >= hi0) return; // not among this call's particles
    const SplitContact *left = find(i == 0 && wrap ? n : i), *right = find(i + 1);
    const PetscReal vL = left ? left->face_right : vc[i], vR = right ? right->face_left : vc[i + 1];
    if (i == 0 || i == n - 1) end(i, vL, vR);
    else ContactRates<false, ContactMotion, Total, Volume>(u + NFIELDS * i, SPHDensity<Volume>(sph, u, i), p[i], D[i], 1.0, pc[i], vL, 0.0, 1.0, pc[i + 1], vR, 0.0, f + NFIELDS * (i - own));
  };
  for (const SplitContact &s : split) { // a particle between two split contacts is redone twice, to the same rates
    redo(s.k - 1);
    redo(s.k == n ? 0 : s.k);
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

// Whether the end on `side` has a contact of its own: a partner, or the periodic wrap (one rank).
static bool EndContact(const SPHContext *sph, int side) {
  const BCType bc = side == 0 ? sph->bc_left : sph->bc_right;
  return bc != BC_HALO && !(bc == BC_FREE && sph->scheme.free_surface == FREE_SURFACE_NONE);
}

// ---------------------------------------------------------------------------------------------
// The virtual partner g of an end particle b (method.md §c): at x_g = x_b + s D_b (s = -1 on the
// left, +1 on the right), V_g = h_bg = r_bg = D_b, so W' = -1/(2 D_b^2) for either weight.
//   free:         p* = 0, U* = escape velocity along b->g (Dukowicz curve or exact)
//   wall:         the mirror state; u* = 0 exactly (the wall is at rest), p* from the pair solver
//   transmissive: the end particle's own state, p* = p_b, v* = v_b
static void BoundaryPartner(SPHContext *sph, const PetscScalar *u, int side) {
  const BCType bc = side == 0 ? sph->bc_left : sph->bc_right;
  if (bc == BC_PERIODIC || !EndContact(sph, side) || !sph->quiet.end_active[side]) return;
  const PetscInt b = side == 0 ? 0 : sph->n - 1;
  const PetscReal s = side == 0 ? -1.0 : 1.0;
  const PetscReal v_b = u[NFIELDS * b + SU];
  const PairState Sb = {SPHDensity(sph, u, b), s * v_b, sph->p[b], sph->c[b], sph->gamma[b]};
  PetscReal p_star, v_star;
  if (bc == BC_FREE) {
    p_star = 0;
    v_star = s * EscapeVelocity(sph->scheme.escape, Sb);
  } else if (bc == BC_WALL) {
    PairState mirror = Sb;
    mirror.u = -Sb.u;
    p_star = SolveWallPair(sph, Sb, mirror, sph->solves).p_star;
    v_star = 0;
  } else {
    p_star = sph->p[b];
    v_star = v_b;
  }
  if (sph->scheme.weights == WEIGHTS_CONSISTENT) { // the end contact of ContactRatesLoop
    const PetscInt k = side == 0 ? 0 : sph->n;
    sph->p_contact[k] = p_star;
    sph->v_contact[k] = v_star;
    return;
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
    const PetscReal gamma = sph->own_gamma(g);
    const PetscReal e = sph->scheme.energy == ENERGY_TOTAL ? s[SW] - 0.5 * s[SU] * s[SU] : s[SW];
    const PetscReal rho = StateDensity(sph->scheme.evolve, s, sph->own_m(g));
    const PetscReal p = std::max(0.0, eos_pressure(gamma, rho, e));
    const PetscReal axis = side == 0 ? -1.0 : 1.0;
    const PairState Sb = {rho, axis * s[SU], p, eos_sound_speed(gamma, rho, p), gamma};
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
  bool derived; // kernel weights on P ranks: the halo covers every pair (and D, p, c are computed)
  PetscCall(SPHEnsureHaloReach(sph, U, &u, &derived));
  const PetscInt n = sph->n;
  PetscCall(VecGetArray(F, &f));

  PetscCall(PetscLogEventBegin(sph->ev_neighbours, 0, 0, 0, 0));
  const bool consistent = sph->scheme.weights == WEIGHTS_CONSISTENT;
  SPHFindQuiescent(sph, u, sph->scheme.skip_quiescent); // what to solve: [0, n) with -sph_skip off
  for (const Window &w : sph->quiet.halo) {
    if (!derived) SPHComputeDerived(sph, u, w.lo, w.hi);
    if (consistent) continue; // contact form: no pair sums
    for (std::vector<PetscReal> *acc : {&sph->B, &sph->S, &sph->Rrho, &sph->P, &sph->Re, &sph->RE}) std::fill(acc->begin() + w.lo, acc->begin() + w.hi, 0.0);
    for (PetscInt i = w.lo; i < w.hi; ++i) sph->vstar_left[i] = sph->vstar_right[i] = u[NFIELDS * i + SU]; // no contact: own velocity
  }
  if (!consistent) SPHFindPairs(sph, u, &sph->quiet); // the consistent weights pair nearest neighbours directly
  PetscCall(PetscLogEventEnd(sph->ev_neighbours, 0, 0, 0, 0));

  PetscCall(PetscLogEventBegin(sph->ev_pairs, 0, 0, 0, 0));
  const bool muscl = sph->scheme.reconstruct == RECONSTRUCT_MUSCL; // kernel weights with muscl are refused (scheme.cpp)
  if (muscl) SPHReconstruct(sph, u);
  const bool split = sph->scheme.cavitation == CAVITATION_SPLIT; // consistent weights only (scheme.cpp)
  const bool volume = sph->scheme.evolve == EVOLVE_VOLUME;
  switch (sph->scheme.riemann) { // the solver is chosen here, once per evaluation, not per pair
#define CSPH_CONTACTS_V(T, M, S) (volume ? ContactLoop<T, M, S, true>(sph, u) : ContactLoop<T, M, S, false>(sph, u))
#define CSPH_CONTACTS(T, M) (split ? CSPH_CONTACTS_V(T, M, true) : CSPH_CONTACTS_V(T, M, false))
#define CSPH_PAIRS(T) (consistent ? (muscl ? CSPH_CONTACTS(T, true) : CSPH_CONTACTS(T, false)) : PairLoop<T>(sph, u))
  case RIEMANN_ACOUSTIC: CSPH_PAIRS(RIEMANN_ACOUSTIC); break;
  case RIEMANN_DUKOWICZ: CSPH_PAIRS(RIEMANN_DUKOWICZ); break;
  case RIEMANN_EXACT: CSPH_PAIRS(RIEMANN_EXACT); break;
  case RIEMANN_TRRS: CSPH_PAIRS(RIEMANN_TRRS); break;
  case RIEMANN_AUTO: CSPH_PAIRS(RIEMANN_AUTO); break;
#undef CSPH_PAIRS
#undef CSPH_CONTACTS
#undef CSPH_CONTACTS_V
  }
  BoundaryPartner(sph, u, 0);
  BoundaryPartner(sph, u, 1);
  PetscCall(PetscLogEventEnd(sph->ev_pairs, 0, 0, 0, 0));

  // method.md §h step 3: CSPM (10)-(12) divides by B_i; the contact form (4)-(6) has B_i = -1
  PetscCall(PetscLogEventBegin(sph->ev_cspm, 0, 0, 0, 0));
  const bool total = sph->scheme.energy == ENERGY_TOTAL, contact_motion = sph->scheme.motion == MOTION_CONTACT;
  SPHQuiescentRates(sph, u, f);
  if (consistent) {
    sph->contact_present[0] = EndContact(sph, 0);
    sph->contact_present[1] = EndContact(sph, 1);
    for (const Window &w : sph->quiet.active) { // this rank's own particles: the halo's rates belong to other ranks
      const PetscInt lo = std::max(w.lo, sph->own_begin), hi = std::min(w.hi, sph->own_end);
      if (lo >= hi) continue;
#define CSPH_RATES(M, T) (volume ? ContactRatesLoop<M, T, true>(sph, u, lo, hi, f) : ContactRatesLoop<M, T, false>(sph, u, lo, hi, f))
      if (contact_motion) total ? CSPH_RATES(true, true) : CSPH_RATES(true, false);
      else total ? CSPH_RATES(false, true) : CSPH_RATES(false, false);
#undef CSPH_RATES
    }
  } else {
    const CspmMode cspm = sph->scheme.cspm;
    const bool has_ends = !sph->periodic();
    for (const Window &w : sph->quiet.active)
      for (PetscInt i = std::max(w.lo, sph->own_begin); i < std::min(w.hi, sph->own_end); ++i) { // the halo's rates belong to other ranks
        const PetscScalar *s = u + NFIELDS * i;
        PetscScalar *fi = f + NFIELDS * (i - sph->own_begin);
        const PetscReal rho = SPHDensity(sph, u, i), v = s[SU];
        const bool normalise = cspm == CSPM_ALL || (cspm == CSPM_BOUNDARY && has_ends && (i == 0 || i == n - 1));
        PetscReal drho, dv, de, dE;
        if (normalise) {
          const PetscReal inv_B = 1.0 / sph->B[i];
          drho = -2.0 * rho * sph->Rrho[i] * inv_B;                      // (10)
          dv = -2.0 / rho * (sph->P[i] - sph->p[i] * sph->S[i]) * inv_B; // (11): sum V_j (p* - p_i) W_x
          de = -2.0 / rho * sph->Re[i] * inv_B;                          // (12)
          dE = de + v * dv;
        } else {
          drho = 2.0 * rho * sph->Rrho[i]; // (4)
          dv = 2.0 / rho * sph->P[i];      // (5)
          de = 2.0 / rho * sph->Re[i];     // (6)
          dE = 2.0 / rho * sph->RE[i];     // (5)+(6): pairwise antisymmetric, conserves sum m E exactly
        }
        fi[SX] = contact_motion ? 0.5 * (sph->vstar_left[i] + sph->vstar_right[i]) : v; // §k fix A
        fi[SU] = dv;
        fi[SRHO] = volume ? -(sph->D[i] / rho) * drho : drho; // -sph_evolve volume: dD = -(D/rho) drho
        fi[SW] = total ? dE : de;
      }
  }
  PetscCall(PetscLogEventEnd(sph->ev_cspm, 0, 0, 0, 0));

  PetscCall(VecRestoreArray(F, &f));
  PetscCall(SPHRestoreWindow(sph, U, &u));
  PetscCall(PetscLogEventEnd(sph->ev_rhs, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

} // namespace csph
