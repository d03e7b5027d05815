// The contact-SPH system: fixed particle data (masses, gammas, boundaries), the layout of the
// evolved state Vec, and the work space of the RHS (method.md §h). Everything derived from the
// state (D, p, c, pairs, CSPM moments) is recomputed from the Vec at every evaluation.
// References: Parshikov & Medin (2002); Xu, Tang & Zhang (2006); docs/method.md.
#pragma once
#include <petscts.h>
#include <vector>
#include "riemann/solvers.hpp"
#include "scene/scene.hpp"
#include "sph/quiescent.hpp"
#include "sph/scheme.hpp"

namespace csph {

// Evolved state per particle, block size 4: position, velocity, density variable (rho, or the
// particle volume D = m/rho with -sph_evolve volume), energy (specific internal e, or total
// E = e + u^2/2 with -sph_energy total).
enum { SX = 0, SU = 1, SRHO = 2, SW = 3, NFIELDS = 4 };

// Density and volume of a particle of mass m from its state s, and the evolved variable of a given
// density (-sph_evolve; the kernels read both from SPHComputeDerived's rho and D).
inline PetscReal StateDensity(EvolveMode mode, const PetscScalar *s, PetscReal m) { return mode == EVOLVE_VOLUME ? m / s[SRHO] : s[SRHO]; }
inline PetscReal StateVolume(EvolveMode mode, const PetscScalar *s, PetscReal m) { return mode == EVOLVE_VOLUME ? s[SRHO] : m / s[SRHO]; }
inline PetscReal DensityVariable(EvolveMode mode, PetscReal rho, PetscReal m) { return mode == EVOLVE_VOLUME ? m / rho : rho; }

// A pair (i, j) with x_j > x_i: j is the front (R) particle along s_ij = +1 (method.md §0).
struct Pair {
  PetscInt i, j;
  PetscReal r;     // x_j - x_i (> 0), the image distance across a periodic end
  bool nearest;    // nearest-neighbour contact (j = i + 1, or the periodic wrap pair)
};

// A contact k (between window particles k-1 and k; k = n the periodic wrap) whose two sides are free
// surfaces (-sph_cavitation split, method.md §c): p* = 0, particle k-1's right face moves at face_left,
// particle k's left face at face_right.
struct SplitContact {
  PetscInt k;
  PetscReal face_left, face_right;
};

// The escape velocity of state S into vacuum ahead of it along its pair axis, by -sph_escape
// (method.md "Boundaries": free ends and split cavitation faces).
inline PetscReal EscapeVelocity(EscapeMode mode, const PairState &S) {
  return mode == ESCAPE_EXACT ? exact_escape_velocity(S) : dukowicz_escape_velocity(S);
}


// The kernels (pair loop, reconstruction, time-step bound, state check) work on a window of n
// particles: on one rank every particle; on P ranks this rank's own particles plus `halo`
// neighbours on each side, gathered from the other ranks by a VecScatter (sph/halo.cpp) and
// unwrapped across a periodic end. The window's ends are the domain's ends where it reaches them,
// BC_HALO where it stops inside the domain (no boundary partner; those particles' rates are dropped).
struct SPHContext {
  Scheme scheme;
  PetscInt n = 0;                    // particles in the window
  std::vector<PetscReal> m, gamma;   // of the window's particles (the own ones from own_begin)
  PetscReal gamma_max = 0;           // the largest of gamma (BuildWindow sets both)
  BCType bc_left = BC_FREE, bc_right = BC_FREE; // the window's ends
  PetscReal x_left = 0, x_right = 0; // domain ends (walls, periodic length)

  // distribution over the ranks (sph/halo.cpp)
  MPI_Comm comm = MPI_COMM_NULL;
  PetscMPIInt size = 1, rank = 0;
  PetscInt n_global = 0;
  const Scene *scene = nullptr;          // the particles' masses and gammas by global index (SceneParticle)
  BCType domain_left = BC_FREE, domain_right = BC_FREE;
  PetscInt own_lo = 0, own_hi = 0;       // global indices this rank owns
  PetscInt first = 0;                    // global index of window particle 0 (< 0 or beyond: wrapped)
  PetscInt own_begin = 0, own_end = 0;   // the owned particles in window indices
  PetscInt halo = 0;                     // halo particles on each side
  VecScatter halo_scatter = nullptr;     // U -> halo_values (P > 1)
  Vec halo_values = nullptr;             // the halo particles' states, left then right
  std::vector<PetscScalar> window;       // the window's state (P > 1) when the state Vec has no room for the halo
  bool window_in_state = false;          // the window lies in the state Vec's array and its room (halo.cpp)
  bool window_was_in_state = false, window_said = false; // for -info

  // derived per evaluation (work space, sized once)
  std::vector<PetscReal> D, p, c;
  std::vector<PetscReal> rho; // -sph_evolve volume only: m/D (the density mode's kernels read rho from the state, SPHDensity)
  std::vector<PetscReal> dp_rise; // the CFL bound's work space: largest pressure rise p_j - p_i over i's contacts
  std::vector<PetscReal> B, S, Rrho, P, Re, RE; // pair sums, method.md §h step 2
  std::vector<PetscReal> vstar_left, vstar_right; // kernel weights: nearest contact velocities (contact motion)
  std::vector<PetscReal> p_contact, v_contact;    // consistent weights: contact k between particles k-1 and k (n + 1)
  PetscReal contact_present[2] = {1, 1};          // consistent weights: the end contacts 0 and n exist
  std::vector<PetscReal> dq_rho, dq_u, dq_p;      // -sph_reconstruct muscl: limited half increments (reconstruct.hpp)
  std::vector<PetscReal> inv_m_contact;           // muscl: 2/(m_{k-1} + m_k) across contact k; built once per window (BuildWindow clears it)
  std::vector<SplitContact> split;                // -sph_cavitation split: this evaluation's split contacts, in increasing k
  // -sph_evolve volume with split cavitation: eq. V2's initial value x_k - x_{k-1} - (D_{k-1} + D_k)/2 per window
  // contact k (k = 1 .. n-1; n the one-rank periodic wrap), from the scene, so that a contact whose faces are apart
  // stays split until they meet (SPHFacesApart); empty unless faces_exact
  std::vector<PetscReal> face_offset;
  bool faces_exact = false; // the faces have been kept exactly since t = 0 (SPHSetUp; a restart may clear it)
  std::vector<Pair> pairs;
  QuiescentWindows quiet; // the particles each evaluation solves (sph/quiescent.hpp)

  // run statistics
  PetscInt64 rhs_evals = 0;
  SolveCounts solves;
  PetscInt64 reconstruct_fallbacks = 0; // muscl pairs that fell back to first order (rho or p <= 0)
  PetscInt64 split_contacts = 0;        // contact solutions that were two free surfaces (-sph_cavitation split)

  PetscLogEvent ev_rhs = 0, ev_halo = 0, ev_stable_dt = 0, ev_check = 0, ev_neighbours = 0, ev_pairs = 0, ev_cspm = 0;

  PetscReal length() const { return x_right - x_left; }
  bool periodic() const { return bc_left == BC_PERIODIC; } // the window wraps (one rank, periodic domain)
  bool domain_periodic() const { return domain_left == BC_PERIODIC; }
  PetscInt n_owned() const { return own_hi - own_lo; }
  PetscInt global_index(PetscInt i) const { return ((first + i) % n_global + n_global) % n_global; } // of window particle i
  PetscReal own_m(PetscInt g) const { return m[own_begin + g - own_lo]; }         // of own particle g (global index)
  PetscReal own_gamma(PetscInt g) const { return gamma[own_begin + g - own_lo]; }
};

// The density of window particle i as the kernels read it: the state's own field, or with
// -sph_evolve volume (Volume) SPHComputeDerived's rho = m/D. A template parameter of the loops, so the
// choice is made once per evaluation and the density mode's loops are what they were.
template <bool Volume> inline PetscReal SPHDensity(const SPHContext *sph, const PetscScalar *u, PetscInt i) {
  return Volume ? sph->rho[i] : u[NFIELDS * i + SRHO];
}
// The same, chosen at run time: outside the hot loops (boundaries, the CFL bound's end contacts, the
// kernel-weight schemes, whose kernel costs far more than the branch).
inline PetscReal SPHDensity(const SPHContext *sph, const PetscScalar *u, PetscInt i) {
  return sph->scheme.evolve == EVOLVE_VOLUME ? SPHDensity<true>(sph, u, i) : SPHDensity<false>(sph, u, i);
}

// Distributes the scene's particles over the ranks of comm by index (own_lo, own_hi), sets up the
// halo window with its masses, gammas and boundaries, and registers log events. Keeps a pointer
// to scene (which must outlive sph): a widened halo takes its new particles' masses from it.
PetscErrorCode SPHSetUp(MPI_Comm comm, const Scene &scene, const Scheme &scheme, SPHContext *sph);
PetscErrorCode SPHDestroy(SPHContext *sph);
// The state Vec of this distribution: n_owned() particles of block size NFIELDS on this rank.
PetscErrorCode SPHCreateState(const SPHContext *sph, Vec *U);
// Fills U from the particles (x, u, rho, e or E): ps holds at least this rank's own.
PetscErrorCode SPHStateFromParticles(const SPHContext *sph, const ParticleSet &ps, Vec U);

// Halo exchange (sph/halo.cpp): the window's state of U (read-only; one rank: U's own array).
// SPHEnsureHaloReach (kernel weights on P ranks; a no-op otherwise) checks that the halo covers
// every pair of the own particles and widens it, exchanging again, when it does not; *derived says
// whether it left D, p, c of the whole window computed (so the caller need not compute them again).
PetscErrorCode SPHGetWindow(SPHContext *sph, Vec U, const PetscScalar **u);
PetscErrorCode SPHEnsureHaloReach(SPHContext *sph, Vec U, const PetscScalar **u, bool *derived);
// The halo particles' states alone (P > 1): the left halo's, then the right halo's.
PetscErrorCode SPHGetHalo(SPHContext *sph, Vec U, const PetscScalar **h);
PetscErrorCode SPHRestoreHalo(SPHContext *sph, const PetscScalar **h);
PetscErrorCode SPHRestoreWindow(SPHContext *sph, Vec U, const PetscScalar **u);

// Restarted from a state whose faces were not kept exactly since t = 0 (-sph_evolve density before):
// the split is decided from the states alone (method.md "Boundaries").
void SPHFacesNotExact(SPHContext *sph);

// Whether the faces of window particles i = k - 1 and j (k, or 0 across the periodic wrap k = n) are
// apart (-sph_evolve volume, split cavitation): eq. V2's gap beyond its initial value by more than
// 1e-6 of the two volumes (its round-off drift is ~1e-11 after thousands of steps). Needs D.
inline bool SPHFacesApart(const SPHContext *sph, const PetscScalar *u, PetscInt i, PetscInt j, PetscInt k) {
  const PetscReal x_j = u[NFIELDS * j + SX] + (k == sph->n ? sph->length() : 0.0), D_sum = sph->D[i] + sph->D[j];
  return x_j - u[NFIELDS * i + SX] - 0.5 * D_sum - sph->face_offset[k] > 1e-6 * D_sum;
}

// The RHS of method.md §h: TSRHSFunction.
PetscErrorCode SPHRHSFunction(TS ts, PetscReal t, Vec U, Vec F, void *ctx);

// p* of the wall partners of state U (index 0 left, 1 right; 0 where the end is not a wall).
PetscErrorCode SPHWallPressures(SPHContext *sph, Vec U, PetscReal p_star[2]);

// Derived fields of one state: D = m/rho (and rho = m/D, -sph_evolve volume), p = (gamma-1) rho e, c (eos.hpp).
void SPHComputeDerived(SPHContext *sph, const PetscScalar *u);
void SPHComputeDerived(SPHContext *sph, const PetscScalar *u, PetscInt lo, PetscInt hi); // particles [lo, hi) only
// Interacting pairs of the state (needs D): nearest neighbours with consistent weights, every
// pair within r < 2 h_ij = D_i + D_j with kernel weights (distance search, any density ratio).
// With quiet (kernel weights, SPHFindQuiescent of this state): only the pairs with an active particle,
// searched inside the halo, which needs D there only.
void SPHFindPairs(SPHContext *sph, const PetscScalar *u, const QuiescentWindows *quiet = nullptr);

// Largest stable forward-Euler step times C (CsphStableDtFn): dt <= C min_i D_i / s_i,
// s_i = max(c_i + max_j |v_i - v_j|, sqrt(c_i^2 + (gamma_i + 1)/2 max_j (p_j - p_i)_+ / rho_i)), j over i's contacts
// (docs/method.md, "Time step").
PetscErrorCode SPHStableDt(TS ts, Vec U, PetscReal *dt_max, void *ctx);
// Physical-state check (CsphStateCheckFn); SPHDiagnose says what is wrong and where.
PetscErrorCode SPHCheckState(TS ts, PetscReal t, Vec U, PetscBool *ok, void *ctx);
PetscErrorCode SPHDiagnose(SPHContext *sph, Vec U, char *msg, size_t len, PetscBool *ok);

// Conserved totals over all ranks: mass sum m, momentum sum m u, energy sum m (e + u^2/2); and the
// momentum scale sum m (|u| + c).
struct Totals {
  PetscReal mass, momentum, energy, momentum_scale;
};
PetscErrorCode SPHTotals(const SPHContext *sph, Vec U, Totals *tot);

} // namespace csph
