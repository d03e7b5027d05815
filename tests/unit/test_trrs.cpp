// The two-rarefaction solver (TRRS) and the Newton corrections of shock + rarefaction pairs against
// the exact solver: sweeps of strengths with each solver's measured bound where 'auto' uses it, the
// vacuum rule, mirror symmetry, the choices of 'auto', and the cost per solve (printed, not asserted).
#include <chrono>
#include <cmath>
#include <random>
#include <vector>
#include "check.hpp"
#include "pair_test_util.hpp"
#include "physics/eos.hpp"
#include "riemann/solvers.hpp"

using namespace csph;
using csph_test::near;
using csph_test::rel;
using csph_test::truth;

using csph_test::ErrP;
using csph_test::ErrU;
using csph_test::Gas;

// Max p* and u* errors of trrs_pair against the exact solver over 20000 random two-rarefaction
// pairs (rho, p in [0.1, 10], u in [-2, 2]); gammas equal or drawn per side from [1.1, 3.1].
template <class RNG> static void RandomTwoRarefactionSweep(RNG &rng, bool equal_gammas, double *ep, double *eu) {
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  *ep = *eu = 0;
  int n = 0;
  while (n < 20000) {
    const double g = 1.1 + 2.0 * U01(rng);
    const PairState L = Gas(std::pow(10, 2 * U01(rng) - 1), 4 * U01(rng) - 2, std::pow(10, 2 * U01(rng) - 1), g);
    const PairState R = Gas(std::pow(10, 2 * U01(rng) - 1), 4 * U01(rng) - 2, std::pow(10, 2 * U01(rng) - 1), equal_gammas ? g : 1.1 + 2.0 * U01(rng));
    const PairStar ex = exact_pair(L, R);
    if (!(ex.p_star > 0 && ex.p_star <= std::fmin(L.p, R.p))) continue; // two rarefactions, no vacuum
    ++n;
    const PairStar t = trrs_pair(L, R);
    *ep = std::fmax(*ep, ErrP(t, ex));
    *eu = std::fmax(*eu, ErrU(L, R, t, ex));
  }
}

int main() {
  char what[200];
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U01(0, 1);

  // 1. TRRS is exact for two rarefactions with equal gammas: symmetric expansions up to the vacuum
  //    limit w = 2c/(g-1) and random two-rarefaction pairs (rho, p over two decades)
  for (double g : {1.4, 5.0 / 3.0, 3.0}) {
    double ep = 0, eu = 0;
    const double w_vac = 2.0 / (g - 1.0);
    for (double f = 0.001; f < 0.999; f *= 1.05) { // w = f * w_vac, c = 1
      const PairState L = Gas(1, -f * w_vac, 1 / g, g), R = Gas(1, f * w_vac, 1 / g, g);
      const PairStar ex = exact_pair(L, R), t = trrs_pair(L, R);
      ep = std::fmax(ep, ErrP(t, ex));
      eu = std::fmax(eu, std::fabs(t.u_star - ex.u_star));
    }
    std::snprintf(what, sizeof(what), "gamma %.4g symmetric expansions to 0.999 w_vac: TRRS p* rel error %.2e <= 1e-12", g, ep);
    truth(what, ep <= 1e-12);
    std::snprintf(what, sizeof(what), "gamma %.4g symmetric expansions: TRRS |u* - u*_exact| %.2e <= 1e-12 c", g, eu);
    truth(what, eu <= 1e-12);
  }
  {
    double ep, eu;
    RandomTwoRarefactionSweep(rng, true, &ep, &eu);
    std::snprintf(what, sizeof(what), "20000 random two-rarefaction pairs, equal gammas: TRRS p* rel error %.2e <= 1e-12", ep);
    truth(what, ep <= 1e-12);
    std::snprintf(what, sizeof(what), "20000 random two-rarefaction pairs, equal gammas: TRRS u* error %.2e <= 1e-12", eu);
    truth(what, eu <= 1e-12);
  }
  // the named problems whose pairs are two rarefactions: toro2, paper33-mbar (both 1,-2,0.4 | 1,2,0.4)
  {
    const PairState L = Gas(1, -2, 0.4, 1.4), R = Gas(1, 2, 0.4, 1.4);
    const PairStar ex = exact_pair(L, R), t = trrs_pair(L, R);
    rel("toro2 / paper33-mbar: TRRS p* = exact 0.00189387", t.p_star, ex.p_star, 1e-12);
    near("toro2 / paper33-mbar: TRRS u* = 0", t.u_star, 0.0, 1e-14);
    rel("toro2: exact p* is Toro's 0.00189", ex.p_star, 0.00189387, 1e-5);
    SolveCounts n;
    const PairStar a = SolvePair<RIEMANN_AUTO>(L, R, 0.1, n);
    truth("toro2 pair: auto uses TRRS (Dukowicz falsely cavitates it)", n.trrs == 1 && a.p_star == t.p_star && dukowicz_pair(L, R).p_star == 0);
  }
  // 2. different gammas: no closed form, trrs_pair uses the exact solver (trrs.hpp)
  {
    double ep, eu;
    RandomTwoRarefactionSweep(rng, false, &ep, &eu);
    std::snprintf(what, sizeof(what), "20000 random two-rarefaction pairs, gammas in [1.1,3.1]: trrs p* rel error %.2e <= 1e-12", ep);
    truth(what, ep <= 1e-12);
    std::snprintf(what, sizeof(what), "same: trrs u* error %.2e <= 1e-12", eu);
    truth(what, eu <= 1e-12);
  }
  // 3. vacuum: p* = 0 and u* = the mean of the vacuum fronts, the rule of exact.hpp
  for (double g : {1.4, 3.0}) {
    // u_R - u_L = 4.04/(g-1) > a_L + a_R = 2(1 + 1/sqrt 2)/(g-1) (c_L = 1, c_R = 1/sqrt 2)
    const PairState L = Gas(1, -2.02 / (g - 1.0), 1 / g, g), R = Gas(2, 2.02 / (g - 1.0), 1 / g, g);
    const PairStar ex = exact_pair(L, R), t = trrs_pair(L, R);
    std::snprintf(what, sizeof(what), "gamma %g separating rarefactions: TRRS p* = 0 and u* = exact's vacuum u*", g);
    truth(what, t.p_star == 0 && ex.p_star == 0 && std::fabs(t.u_star - ex.u_star) < 1e-14 * (1 + std::fabs(ex.u_star)));
  }
  // 4. mirror symmetry: TRRS, and auto with 0/1/2 Newton corrections, over random pairs
  {
    double err = 0;
    for (int k = 0; k < 20000; ++k) {
      const PairState L = Gas(std::pow(10, 2 * U01(rng) - 1), 6 * U01(rng) - 3, std::pow(10, 4 * U01(rng) - 2), 1.1 + 2 * U01(rng));
      const PairState R = Gas(std::pow(10, 2 * U01(rng) - 1), 6 * U01(rng) - 3, std::pow(10, 4 * U01(rng) - 2), 1.1 + 2 * U01(rng));
      PairState Lm = R, Rm = L;
      Lm.u = -R.u;
      Rm.u = -L.u;
      const double scale = std::fabs(L.u) + std::fabs(R.u) + L.c + R.c;
      SolveCounts n;
      for (int s = 0; s < 4; ++s) {
        const PairStar a = s == 0 ? trrs_pair(L, R) : SolvePair<RIEMANN_AUTO>(L, R, 0.1, n, s - 1);
        const PairStar b = s == 0 ? trrs_pair(Lm, Rm) : SolvePair<RIEMANN_AUTO>(Lm, Rm, 0.1, n, s - 1);
        err = std::fmax(err, std::fmax(std::fabs(a.p_star - b.p_star) / (L.p + R.p + a.p_star), std::fabs(a.u_star + b.u_star) / scale));
      }
    }
    near("mirror symmetry of TRRS and auto (newton 0, 1, 2) over 20000 random pairs", err, 0, 1e-12);
  }
  // 5. shock + rarefaction pairs (Toro 3, 4 and pressure-ratio sweeps): Dukowicz estimate and
  //    1 or 2 Newton corrections of the exact pressure function
  {
    struct Named { const char *name; PairState L, R; };
    const Named named[] = {{"Toro 3", Gas(1, 0, 1000, 1.4), Gas(1, 0, 0.01, 1.4)},
                           {"Toro 4", Gas(1, 0, 0.01, 1.4), Gas(1, 0, 100, 1.4)},
                           {"Toro 1", Gas(1, 0, 1, 1.4), Gas(0.125, 0, 0.1, 1.4)}};
    const double bound[3] = {0.42, 0.053, 1.02e-3}; // measured max 0.394, 0.0502, 9.72e-4 (Toro 4)
    for (const Named &c : named) {
      const PairStar ex = exact_pair(c.L, c.R);
      truth((std::string(c.name) + " is a shock + rarefaction pair").c_str(), is_shock_rarefaction(c.L, c.R));
      for (int k = 0; k <= 2; ++k) {
        SolveCounts n;
        const PairStar a = SolvePair<RIEMANN_AUTO>(c.L, c.R, 0.1, n, k);
        std::snprintf(what, sizeof(what), "%s: auto newton %d p* rel error %.3e (u* %.2e) < %.3g", c.name, k, ErrP(a, ex), ErrU(c.L, c.R, a, ex), bound[k]);
        truth(what, ErrP(a, ex) < bound[k] && (k == 0 || n.newton == 1));
      }
    }
    // sweeps: pressure ratio r at rest (gamma 1.4, 3) and random shock + rarefaction pairs
    for (int k = 0; k <= 2; ++k) {
      double ep = 0, eu = 0;
      for (double g : {1.4, 3.0})
        for (double r = 1.01; r < 2e5; r *= 1.1) {
          const PairState L = Gas(1, 0, r / g, g), R = Gas(1, 0, 1 / g, g);
          const PairStar ex = exact_pair(L, R);
          SolveCounts n;
          const PairStar a = SolvePair<RIEMANN_DUKOWICZ>(L, R, 0.1, n, k);
          ep = std::fmax(ep, ErrP(a, ex));
          eu = std::fmax(eu, ErrU(L, R, a, ex));
        }
      const double bp[3] = {0.52, 0.061, 1.17e-3}, bu[3] = {0.225, 8.3e-3, 2.0e-4}; // measured 0.489, 0.0578, 1.105e-3; 0.214, 7.8e-3, 1.9e-4
      std::snprintf(what, sizeof(what), "pressure ratios 1.01..2e5, gamma 1.4, 3: newton %d max p* error %.3e < %.3g, u* %.3e < %.3g", k, ep, bp[k], eu, bu[k]);
      truth(what, ep < bp[k] && eu < bu[k]);
    }
    for (int k = 0; k <= 2; ++k) {
      std::mt19937_64 r2(5);
      double ep = 0, eu = 0;
      int n = 0;
      while (n < 20000) {
        const PairState L = Gas(std::pow(10, 2 * U01(r2) - 1), 6 * U01(r2) - 3, std::pow(10, 4 * U01(r2) - 2), 1.1 + 2 * U01(r2));
        const PairState R = Gas(std::pow(10, 2 * U01(r2) - 1), 6 * U01(r2) - 3, std::pow(10, 4 * U01(r2) - 2), 1.1 + 2 * U01(r2));
        if (!is_shock_rarefaction(L, R)) continue;
        ++n;
        const PairStar ex = exact_pair(L, R);
        SolveCounts c;
        const PairStar a = SolvePair<RIEMANN_DUKOWICZ>(L, R, 0.1, c, k);
        ep = std::fmax(ep, ErrP(a, ex));
        eu = std::fmax(eu, ErrU(L, R, a, ex));
      }
      const double bp[3] = {1.2, 0.105, 3.5e-3}, bu[3] = {0.83, 0.015, 4.0e-4}; // measured 1.133, 0.0984, 3.31e-3; 0.783, 0.0142, 3.8e-4
      std::snprintf(what, sizeof(what), "20000 random shock + rarefaction pairs (mixed gamma): newton %d max p* error %.3e < %.3g, u* %.3e < %.3g", k, ep, bp[k], eu, bu[k]);
      truth(what, ep < bp[k] && eu < bu[k]);
    }
  }
  // 6. auto's choices
  {
    const double g = 1.4, p0 = 1 / g;
    SolveCounts n;
    SolvePair<RIEMANN_AUTO>(Gas(1, -0.02, p0, g), Gas(1, 0.02, p0, g), 0.1, n);
    truth("auto: a weak expansion (sigma 0.02) stays acoustic", n.acoustic == 1 && n.trrs == 0);
    SolvePair<RIEMANN_AUTO>(Gas(1, -1, p0, g), Gas(1, 1, p0, g), 0.1, n);
    truth("auto: a strong symmetric expansion goes to TRRS", n.trrs == 1 && n.dukowicz == 0);
    SolvePair<RIEMANN_AUTO>(Gas(1, 1, p0, g), Gas(1, -1, p0, g), 0.1, n, 1);
    truth("auto: a strong collision (two shocks) goes to Dukowicz, without Newton", n.dukowicz == 1 && n.newton == 0);
    SolvePair<RIEMANN_AUTO>(Gas(1, 0, 10 * p0, g), Gas(1, 0, p0, g), 0.1, n, 1);
    truth("auto newton 1: a strong pressure ratio (shock + rarefaction) gets a Newton correction", n.dukowicz == 2 && n.newton == 1);
    SolvePair<RIEMANN_AUTO>(Gas(1, -1, 0, g), Gas(1, 1, p0, g), 0.1, n, 1);
    truth("auto: a cold side goes to Dukowicz", n.dukowicz == 3 && n.trrs == 1);
    SolvePair<RIEMANN_TRRS>(Gas(1, 1, 0, g), Gas(1, -1, 0, g), 0.1, n);
    truth("trrs: a cold pair goes to Dukowicz", n.dukowicz == 4);
  }
  // 7. cost per solve (printed): random strong pairs
  {
    std::vector<PairState> Ls, Rs;
    for (int k = 0; k < 4096; ++k) {
      Ls.push_back(Gas(std::pow(10, 2 * U01(rng) - 1), 6 * U01(rng) - 3, std::pow(10, 4 * U01(rng) - 2), 1.4));
      Rs.push_back(Gas(std::pow(10, 2 * U01(rng) - 1), 6 * U01(rng) - 3, std::pow(10, 4 * U01(rng) - 2), 1.4));
    }
    const char *names[] = {"acoustic", "dukowicz", "trrs", "auto newton 0", "auto newton 1", "auto newton 2", "exact"};
    for (int s = 0; s < 7; ++s) {
      double sink = 0;
      SolveCounts n;
      const auto t0 = std::chrono::steady_clock::now();
      const int reps = 100;
      for (int r = 0; r < reps; ++r)
        for (size_t k = 0; k < Ls.size(); ++k) {
          PairStar a;
          switch (s) {
          case 0: a = acoustic_pair(Ls[k], Rs[k]); break;
          case 1: a = dukowicz_pair(Ls[k], Rs[k]); break;
          case 2: a = trrs_pair(Ls[k], Rs[k]); break;
          case 6: a = exact_pair(Ls[k], Rs[k]); break;
          default: a = SolvePair<RIEMANN_AUTO>(Ls[k], Rs[k], 0.1, n, s - 3);
          }
          sink += a.p_star;
        }
      const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / (reps * Ls.size());
      std::printf("cost: %-14s %6.1f ns per pair solve (random pairs, sigma mostly > 0.1) [%g]\n", names[s], ns, sink > 0 ? 1.0 : 0.0);
    }
  }
  return csph_test::finish();
}
