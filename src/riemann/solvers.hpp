// The pair solvers behind one signature, SolvePair<T>(L, R, sigma_switch, counts): acoustic,
// Dukowicz, exact, and auto (acoustic where the pair is weak, method.md §j). The choice is a
// template parameter of the pair loop, resolved once per RHS evaluation, not per pair.
// References: Toro (2009) ch. 4, 9; Dukowicz (1985); Parshikov & Medin (2002).
#pragma once
#include <petscsys.h>
#include "riemann/acoustic.hpp"
#include "riemann/dukowicz.hpp"
#include "riemann/exact.hpp"
#include "sph/scheme.hpp"

namespace csph {

// Per-solver counts of pair solves (the run reports them).
struct SolveCounts {
  PetscInt64 acoustic = 0, dukowicz = 0, exact = 0;
};

template <RiemannType T> inline PairStar SolvePair(const PairState &L, const PairState &R, PetscReal sigma_switch, SolveCounts &n);

template <> inline PairStar SolvePair<RIEMANN_DUKOWICZ>(const PairState &L, const PairState &R, PetscReal, SolveCounts &n) {
  ++n.dukowicz;
  return dukowicz_pair(L, R);
}
template <> inline PairStar SolvePair<RIEMANN_ACOUSTIC>(const PairState &L, const PairState &R, PetscReal sw, SolveCounts &n) {
  if (L.c > 0 && R.c > 0) {
    ++n.acoustic;
    return acoustic_pair(L, R);
  }
  return SolvePair<RIEMANN_DUKOWICZ>(L, R, sw, n); // a cold side: Z_i + Z_j may vanish (method.md §a)
}
template <> inline PairStar SolvePair<RIEMANN_EXACT>(const PairState &L, const PairState &R, PetscReal, SolveCounts &n) {
  ++n.exact;
  return exact_pair(L, R);
}
// auto: acoustic where sigma = max_K |p*_ac - p_K|/(rho_K c_K^2) < switch, Dukowicz elsewhere;
// a cold side counts as a strong pair (method.md §j).
template <> inline PairStar SolvePair<RIEMANN_AUTO>(const PairState &L, const PairState &R, PetscReal sw, SolveCounts &n) {
  if (L.c > 0 && R.c > 0) {
    PairStar s = acoustic_pair_unclipped(L, R);
    if (acoustic_strength(L, R, s.p_star) < sw) {
      ++n.acoustic;
      if (s.p_star < 0) s.p_star = 0;
      return s;
    }
  }
  return SolvePair<RIEMANN_DUKOWICZ>(L, R, sw, n);
}

} // namespace csph
