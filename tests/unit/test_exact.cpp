// Unit test of the exact Riemann solver (src/riemann/exact.cpp): Toro's tests 1-5 (Table 4.3), the
// paper problems 3.1 and 3.2, different gammas, vacuum, cold collisions, sampling, and exact_pair.
#include "check.hpp"
#include "riemann/exact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using csph::ExactRiemann;
using csph::GasState;
using csph_test::near;
using csph_test::rel;
using csph_test::truth;

namespace {

double sound(const GasState &s) { return s.p > 0.0 ? std::sqrt(s.gamma * s.p / s.rho) : 0.0; }

GasState mirror(const GasState &s) { return GasState{s.rho, -s.u, s.p, s.gamma}; }

// Largest normalised residual of the relations that tie each star state to its initial state: the
// Rankine-Hugoniot conditions F(W) - S W = const (mass, momentum, energy) across a shock, the isentrope
// p/rho^gamma and the Riemann invariant u +- 2c/(gamma-1) across a rarefaction.
double star_relation_error(const ExactRiemann &rp) {
  double err = 0.0;
  for (int side = 0; side < 2; ++side) {
    const GasState &W = side == 0 ? rp.L : rp.R;
    const double rho_s = side == 0 ? rp.rho_star_L : rp.rho_star_R;
    const double p_s = rp.p_star, u_s = rp.u_star, g = W.gamma;
    const bool shock = (side == 0 ? rp.wave_L : rp.wave_R) == csph::RiemannWave::Shock;
    if (shock) {
      const double S = side == 0 ? rp.head_L : rp.head_R;
      const double E = W.p / (g - 1.0) + 0.5 * W.rho * W.u * W.u;
      const double E_s = p_s / (g - 1.0) + 0.5 * rho_s * u_s * u_s;
      const double mass[2] = {W.rho * (W.u - S), rho_s * (u_s - S)};
      const double mom[2] = {W.rho * W.u * (W.u - S) + W.p, rho_s * u_s * (u_s - S) + p_s};
      const double ener[2] = {E * (W.u - S) + W.p * W.u, E_s * (u_s - S) + p_s * u_s};
      const double scale_m = std::fabs(mass[0]) + std::fabs(mass[1]);
      const double scale_q = std::fabs(W.rho * W.u * (W.u - S)) + W.p + std::fabs(rho_s * u_s * (u_s - S)) + p_s;
      const double scale_e = std::fabs(E * (W.u - S)) + std::fabs(W.p * W.u) + std::fabs(E_s * (u_s - S)) +
                             std::fabs(p_s * u_s);
      err = std::max(err, std::fabs(mass[1] - mass[0]) / scale_m);
      err = std::max(err, std::fabs(mom[1] - mom[0]) / scale_q);
      err = std::max(err, std::fabs(ener[1] - ener[0]) / scale_e);
    } else {
      const double c = sound(W), c_s = std::sqrt(g * p_s / rho_s);
      const double sign = side == 0 ? 1.0 : -1.0; // left: u + 2c/(g-1), right: u - 2c/(g-1)
      const double J = W.u + sign * 2.0 * c / (g - 1.0), J_s = u_s + sign * 2.0 * c_s / (g - 1.0);
      err = std::max(err, std::fabs(J_s - J) / (std::fabs(W.u) + std::fabs(u_s) + c + c_s));
      const double entropy = W.p / std::pow(W.rho, g), entropy_s = p_s / std::pow(rho_s, g);
      err = std::max(err, std::fabs(entropy_s - entropy) / entropy);
    }
  }
  return err;
}

// Independent fan formula from the Riemann invariant and the characteristic xi = u -+ c:
// left fan: u + 2c/(g-1) = J_L, xi = u - c; right fan: u - 2c/(g-1) = J_R, xi = u + c.
GasState fan_state(const GasState &W, double xi, bool left) {
  const double g = W.gamma, c_K = sound(W);
  const double J = W.u + (left ? 2.0 : -2.0) * c_K / (g - 1.0);
  const double c = (left ? (J - xi) : (xi - J)) * (g - 1.0) / (g + 1.0);
  GasState s;
  s.gamma = g;
  s.u = left ? xi + c : xi - c;
  s.rho = W.rho * std::pow(c / c_K, 2.0 / (g - 1.0));
  s.p = W.p * std::pow(s.rho / W.rho, g);
  return s;
}

// Mass, momentum and energy of the sampled solution on [a, b] at time t (midpoint rule, n cells).
void integrals(const ExactRiemann &rp, double x0, double t, double a, double b, int n, double out[3]) {
  out[0] = out[1] = out[2] = 0.0;
  const double h = (b - a) / n;
  for (int i = 0; i < n; ++i) {
    const double x = a + (i + 0.5) * h;
    const GasState s = csph::exact_riemann_sample(rp, (x - x0) / t);
    out[0] += h * s.rho;
    out[1] += h * s.rho * s.u;
    out[2] += h * (s.p / (s.gamma - 1.0) + 0.5 * s.rho * s.u * s.u);
  }
}

double flux_mass(const GasState &s) { return s.rho * s.u; }
double flux_mom(const GasState &s) { return s.rho * s.u * s.u + s.p; }
double flux_energy(const GasState &s) {
  return s.u * (s.p / (s.gamma - 1.0) + 0.5 * s.rho * s.u * s.u + s.p);
}

// Conservation of the sampled solution on [a, b], which the waves must not reach by time t:
// integral(t) = integral(0) + t (F(W_L) - F(W_R)).
void check_conservation(const char *name, const ExactRiemann &rp, double x0, double t, double a, double b) {
  const int n = 400000;
  double now[3];
  integrals(rp, x0, t, a, b, n, now);
  const GasState &L = rp.L, &R = rp.R;
  const double EL = L.p / (L.gamma - 1.0) + 0.5 * L.rho * L.u * L.u;
  const double ER = R.rho > 0.0 ? R.p / (R.gamma - 1.0) + 0.5 * R.rho * R.u * R.u : 0.0;
  const double start[3] = {(x0 - a) * L.rho + (b - x0) * R.rho, (x0 - a) * L.rho * L.u + (b - x0) * R.rho * R.u,
                           (x0 - a) * EL + (b - x0) * ER};
  const double gain[3] = {t * (flux_mass(L) - flux_mass(R)), t * (flux_mom(L) - flux_mom(R)),
                          t * (flux_energy(L) - (R.rho > 0.0 ? flux_energy(R) : 0.0))};
  const char *what[3] = {"mass", "momentum", "energy"};
  for (int k = 0; k < 3; ++k) {
    char label[128];
    std::snprintf(label, sizeof label, "%s: %s of the sampled solution", name, what[k]);
    const double expected = start[k] + gain[k];
    near(label, now[k], expected, 1e-5 * std::max(1.0, std::fabs(expected)));
  }
}

// exact_pair must reproduce p*, u* of exact_riemann_solve.
void check_pair(const char *name, const GasState &L, const GasState &R) {
  const ExactRiemann rp = csph::exact_riemann_solve(L, R);
  const csph::PairState pL{L.rho, L.u, L.p, sound(L), L.gamma}, pR{R.rho, R.u, R.p, sound(R), R.gamma};
  const csph::PairStar ps = csph::exact_pair(pL, pR);
  char label[128];
  std::snprintf(label, sizeof label, "%s: exact_pair p*", name);
  near(label, ps.p_star, rp.p_star, 1e-14 * std::max(1.0, rp.p_star));
  std::snprintf(label, sizeof label, "%s: exact_pair u*", name);
  near(label, ps.u_star, rp.u_star, 1e-14 * std::max(1.0, std::fabs(rp.u_star)));
}

// Toro's Table 4.3 (and the paper problems): p*, u*, rho*_L, rho*_R to the printed digits. The
// tolerance is 0.51 units of the last printed digit (5 significant digits for Toro's test 5 p*).
struct TableCase {
  const char *name;
  GasState L, R;
  double p_star, u_star, rho_star_L, rho_star_R;
  double tol_p, tol_u, tol_rL, tol_rR;
};

void check_table(const TableCase &tc) {
  const ExactRiemann rp = csph::exact_riemann_solve(tc.L, tc.R);
  char label[128];
  std::snprintf(label, sizeof label, "%s: solver converged, no vacuum", tc.name);
  truth(label, rp.ok && !rp.vacuum);
  std::snprintf(label, sizeof label, "%s: p*", tc.name);
  near(label, rp.p_star, tc.p_star, tc.tol_p);
  std::snprintf(label, sizeof label, "%s: u*", tc.name);
  near(label, rp.u_star, tc.u_star, tc.tol_u);
  std::snprintf(label, sizeof label, "%s: rho*_L", tc.name);
  near(label, rp.rho_star_L, tc.rho_star_L, tc.tol_rL);
  std::snprintf(label, sizeof label, "%s: rho*_R", tc.name);
  near(label, rp.rho_star_R, tc.rho_star_R, tc.tol_rR);
  std::snprintf(label, sizeof label, "%s: star states satisfy RH / isentrope (1e-10)", tc.name);
  near(label, star_relation_error(rp), 0.0, 1e-10);
  check_pair(tc.name, tc.L, tc.R);
}

// Star state relations, mirror symmetry and exact_pair for a case without a table.
void check_general(const char *name, const GasState &L, const GasState &R) {
  const ExactRiemann rp = csph::exact_riemann_solve(L, R);
  const ExactRiemann mr = csph::exact_riemann_solve(mirror(R), mirror(L));
  char label[160];
  std::snprintf(label, sizeof label, "%s: converged, no vacuum (p* %.6g u* %.6g, %d it)", name, rp.p_star,
                rp.u_star, rp.iterations);
  truth(label, rp.ok && !rp.vacuum && rp.p_star > 0.0);
  std::snprintf(label, sizeof label, "%s: star states satisfy RH / isentrope (1e-10)", name);
  near(label, star_relation_error(rp), 0.0, 1e-10);
  std::snprintf(label, sizeof label, "%s: mirror p*", name);
  near(label, mr.p_star, rp.p_star, 1e-13 * rp.p_star);
  std::snprintf(label, sizeof label, "%s: mirror u* = -u*", name);
  near(label, mr.u_star, -rp.u_star, 1e-13 * (std::fabs(L.u) + std::fabs(R.u) + sound(L) + sound(R)));
  std::snprintf(label, sizeof label, "%s: mirror rho*_L = rho*_R", name);
  near(label, mr.rho_star_L, rp.rho_star_R, 1e-12 * rp.rho_star_R);
  check_pair(name, L, R);
}

} // namespace

int main() {
  const double g = 1.4;

  // ---- Toro's tests 1-5, Table 4.3 --------------------------------------------------------------
  const GasState t1L{1.0, 0.0, 1.0, g}, t1R{0.125, 0.0, 0.1, g};
  const TableCase table[] = {
      {"Toro test 1", t1L, t1R, 0.30313, 0.92745, 0.42632, 0.26557, 0.51e-5, 0.51e-5, 0.51e-5, 0.51e-5},
      {"Toro test 2", {1.0, -2.0, 0.4, g}, {1.0, 2.0, 0.4, g}, 0.00189, 0.0, 0.02185, 0.02185, 0.51e-5, 1e-13,
       0.51e-5, 0.51e-5},
      {"Toro test 3", {1.0, 0.0, 1000.0, g}, {1.0, 0.0, 0.01, g}, 460.894, 19.5975, 0.57506, 5.99924, 0.51e-3,
       0.51e-4, 0.51e-5, 0.51e-5},
      {"Toro test 4", {1.0, 0.0, 0.01, g}, {1.0, 0.0, 100.0, g}, 46.0950, -6.19633, 5.99242, 0.57511, 0.51e-4,
       0.51e-5, 0.51e-5, 0.51e-5},
      // Toro prints p* = 1691.64; from the printed (rounded) inputs p* = 1691.647: 5 significant digits
      {"Toro test 5", {5.99924, 19.5975, 460.894, g}, {5.99242, -6.19633, 46.0950, g}, 1691.64, 8.68977, 14.2823,
       31.0426, 5e-6 * 1691.64, 0.51e-5, 0.51e-4, 0.51e-4},
      // paper problem 3.2: symmetric cold-ish collision
      {"paper 3.2", {1.0, 1.0, 0.005, g}, {1.0, -1.0, 0.005, g}, 1.21081, 0.0, 5.85896, 5.85896, 0.51e-5, 1e-13,
       0.51e-5, 0.51e-5},
      // paper problem 3.1: gamma = 3
      {"paper 3.1", {1.5, 0.0, 3.0, 3.0}, {1.2, 0.0, 1.0, 3.0}, 1.85923, 0.361093, 1.27888, 1.46717, 0.51e-5,
       0.51e-6, 0.51e-5, 0.51e-5},
  };
  for (const TableCase &tc : table) check_table(tc);

  // test 2 more precisely: two rarefactions of one gamma have the closed form (4.46)
  {
    const ExactRiemann rp = csph::exact_riemann_solve(table[1].L, table[1].R);
    const double c = sound(table[1].L), z = (g - 1.0) / (2.0 * g);
    const double p_tr = 0.4 * std::pow((c - 0.25 * (g - 1.0) * 4.0) / c, 1.0 / z);
    rel("Toro test 2: p* = two-rarefaction closed form", rp.p_star, p_tr, 1e-13);
  }

  // ---- Test 1 sampled at t = 0.25, x0 = 0.5 -----------------------------------------------------
  {
    const ExactRiemann rp = csph::exact_riemann_solve(t1L, t1R);
    const double t = 0.25, x0 = 0.5;
    auto at = [&](double x) { return csph::exact_riemann_sample(rp, (x - x0) / t); };
    double s_min, s_max;
    csph::exact_riemann_fan(rp, &s_min, &s_max);
    near("Toro test 1: fan s_min = left head u_L - c_L", s_min, -1.18322, 0.51e-5);
    near("Toro test 1: fan s_max = shock speed", s_max, 1.75216, 0.51e-5);
    truth("Toro test 1: left rarefaction, right shock", rp.wave_L == csph::RiemannWave::Rarefaction &&
                                                            rp.wave_R == csph::RiemannWave::Shock);

    const GasState a = at(0.1); // undisturbed left
    truth("Toro test 1 sample x=0.10: left state", a.rho == 1.0 && a.u == 0.0 && a.p == 1.0);
    const GasState b = at(0.3), fb = fan_state(t1L, (0.3 - x0) / t, true); // inside the left fan
    rel("Toro test 1 sample x=0.30 (fan): rho", b.rho, fb.rho, 1e-13);
    rel("Toro test 1 sample x=0.30 (fan): u", b.u, fb.u, 1e-13);
    rel("Toro test 1 sample x=0.30 (fan): p", b.p, fb.p, 1e-13);
    const GasState c = at(0.6); // left star region
    near("Toro test 1 sample x=0.60 (star L): rho", c.rho, 0.42632, 0.51e-5);
    near("Toro test 1 sample x=0.60 (star L): u", c.u, 0.92745, 0.51e-5);
    near("Toro test 1 sample x=0.60 (star L): p", c.p, 0.30313, 0.51e-5);
    const GasState d = at(0.8); // right star region
    near("Toro test 1 sample x=0.80 (star R): rho", d.rho, 0.26557, 0.51e-5);
    near("Toro test 1 sample x=0.80 (star R): u", d.u, 0.92745, 0.51e-5);
    const GasState e = at(x0 + 1.75216 * t - 1e-4), f = at(x0 + 1.75216 * t + 1e-4); // across the shock
    near("Toro test 1 sample just behind the shock: rho", e.rho, 0.26557, 0.51e-5);
    near("Toro test 1 sample just ahead of the shock: rho", f.rho, 0.125, 0.0);
    const GasState h = at(0.95);
    truth("Toro test 1 sample x=0.95: right state", h.rho == 0.125 && h.u == 0.0 && h.p == 0.1);
    // continuity of the fan at its tail
    const GasState tail_in = csph::exact_riemann_sample(rp, rp.tail_L - 1e-9);
    rel("Toro test 1: fan joins the star state at its tail", tail_in.rho, rp.rho_star_L, 1e-8);
    check_conservation("Toro test 1", rp, x0, t, 0.0, 1.0);
  }

  // ---- Different gammas: RH / isentrope relations, mirror symmetry ------------------------------
  check_general("gamma 1.4 | 5/3, shock tube", {1.0, 0.0, 1.0, 1.4}, {0.125, 0.0, 0.1, 5.0 / 3.0});
  check_general("gamma 3 | 1.2, collision", {1.5, 2.0, 3.0, 3.0}, {1.2, -1.0, 1.0, 1.2});
  check_general("gamma 5/3 | 1.1, receding", {1.0, -0.5, 1.0, 5.0 / 3.0}, {0.5, 0.7, 0.3, 1.1});
  check_general("gamma 1.2 | 1.67, right high p", {0.3, 0.2, 0.01, 1.2}, {2.0, -0.1, 50.0, 1.67});
  check_general("gamma 1.4 | 3, strong two-rarefaction", {1.0, -3.0, 1.0, 1.4}, {0.01, 1.0, 1e-4, 3.0});
  check_general("gamma 5/3 | 1.4, cold | hot", {1.0, 0.5, 0.0, 5.0 / 3.0}, {1.0, 0.0, 1.0, 1.4});
  {
    const ExactRiemann rp = csph::exact_riemann_solve({1.0, 0.3, 2.0, 1.4}, {0.2, -0.4, 0.5, 5.0 / 3.0});
    double s_min, s_max;
    csph::exact_riemann_fan(rp, &s_min, &s_max);
    const double t = 0.2, x0 = 0.0;
    check_conservation("gamma 1.4 | 5/3", rp, x0, t, s_min * t - 0.5, s_max * t + 0.5);
  }

  // ---- Vacuum generation -------------------------------------------------------------------------
  {
    const GasState L{1.0, -5.0, 0.4, g}, R{1.0, 5.0, 0.4, g};
    const ExactRiemann rp = csph::exact_riemann_solve(L, R);
    truth("vacuum generation u=-+5: vacuum flag, ok", rp.vacuum && rp.ok);
    near("vacuum generation u=-+5: p* = 0", rp.p_star, 0.0, 0.0);
    near("vacuum generation u=-+5: u* = 0", rp.u_star, 0.0, 1e-15);
    const GasState s0 = csph::exact_riemann_sample(rp, 0.0);
    truth("vacuum generation u=-+5: sampled rho = p = 0 at xi = 0", s0.rho == 0.0 && s0.p == 0.0);
    const double c = sound(L), front = -5.0 + 2.0 * c / (g - 1.0);
    const GasState fan = csph::exact_riemann_sample(rp, front - 0.3), ref = fan_state(L, front - 0.3, true);
    rel("vacuum generation u=-+5: left fan density", fan.rho, ref.rho, 1e-13);
    near("vacuum generation u=-+5: density vanishes at the front", csph::exact_riemann_sample(rp, front - 1e-9).rho,
         0.0, 1e-12);
    double s_min, s_max;
    csph::exact_riemann_fan(rp, &s_min, &s_max);
    near("vacuum generation u=-+5: fan s_min = -5 - c", s_min, -5.0 - c, 1e-14);
    near("vacuum generation u=-+5: fan s_max = 5 + c", s_max, 5.0 + c, 1e-14);
    check_pair("vacuum generation u=-+5", L, R);
    check_conservation("vacuum generation u=-+5", rp, 0.0, 0.5, -8.0, 8.0);
  }
  {
    // asymmetric, different gammas: u* = mean of the fronts
    const GasState L{1.0, -1.0, 1.0, 5.0 / 3.0}, R{0.5, 8.0, 0.2, 1.4};
    const ExactRiemann rp = csph::exact_riemann_solve(L, R);
    const double front_L = L.u + 2.0 * sound(L) / (L.gamma - 1.0), front_R = R.u - 2.0 * sound(R) / (R.gamma - 1.0);
    truth("vacuum generation, gamma 5/3 | 1.4: vacuum flag", rp.vacuum && rp.ok && rp.p_star == 0.0);
    near("vacuum generation, gamma 5/3 | 1.4: u* = mean of fronts", rp.u_star, 0.5 * (front_L + front_R), 1e-14);
    truth("vacuum generation, gamma 5/3 | 1.4: rho = 0 between the fronts",
          csph::exact_riemann_sample(rp, 0.5 * (front_L + front_R)).rho == 0.0);
    check_pair("vacuum generation, gamma 5/3 | 1.4", L, R);
  }
  {
    // two cold states receding: vacuum from u_L to u_R
    const GasState L{1.0, -1.0, 0.0, 5.0 / 3.0}, R{1.0, 1.0, 0.0, 5.0 / 3.0};
    const ExactRiemann rp = csph::exact_riemann_solve(L, R);
    truth("cold receding: vacuum, p* = 0, u* = 0", rp.vacuum && rp.ok && rp.p_star == 0.0 && rp.u_star == 0.0);
    truth("cold receding: rho(xi=-1.5) = 1, rho(xi=-0.5) = 0, rho(xi=1.5) = 1",
          csph::exact_riemann_sample(rp, -1.5).rho == 1.0 && csph::exact_riemann_sample(rp, -0.5).rho == 0.0 &&
              csph::exact_riemann_sample(rp, 1.5).rho == 1.0);
    check_pair("cold receding", L, R);
    // two cold states moving together: no vacuum, no wave
    const ExactRiemann rq = csph::exact_riemann_solve({1.0, 0.7, 0.0, 1.4}, {2.0, 0.7, 0.0, 5.0 / 3.0});
    truth("cold co-moving: no vacuum, p* = 0, u* = u", !rq.vacuum && rq.ok && rq.p_star == 0.0 && rq.u_star == 0.7);
    truth("cold co-moving: sampled rho = 1 | 2 around the contact",
          csph::exact_riemann_sample(rq, 0.69).rho == 1.0 && csph::exact_riemann_sample(rq, 0.71).rho == 2.0);
  }

  // ---- Initial vacuum ------------------------------------------------------------------------------
  {
    const GasState L{1.0, 0.5, 1.0, g}, V{0.0, 0.0, 0.0, g};
    const ExactRiemann rp = csph::exact_riemann_solve(L, V);
    const double c = sound(L), front = L.u + 2.0 * c / (g - 1.0);
    truth("gas | vacuum: vacuum flag, p* = 0", rp.vacuum && rp.ok && rp.p_star == 0.0);
    near("gas | vacuum: u* = front speed u_L + 2c_L/(g-1)", rp.u_star, front, 1e-14);
    for (double xi : {-0.5, 1.0, 3.0, 6.0}) {
      char label[96];
      std::snprintf(label, sizeof label, "gas | vacuum: fan density at xi = %.1f", xi);
      rel(label, csph::exact_riemann_sample(rp, xi).rho, fan_state(L, xi, true).rho, 1e-13);
    }
    const GasState beyond = csph::exact_riemann_sample(rp, front + 0.1);
    truth("gas | vacuum: vacuum beyond the front (rho = p = 0, u = u*)",
          beyond.rho == 0.0 && beyond.p == 0.0 && beyond.u == rp.u_star);
    double s_min, s_max;
    csph::exact_riemann_fan(rp, &s_min, &s_max);
    near("gas | vacuum: fan s_min = u_L - c_L", s_min, L.u - c, 1e-14);
    near("gas | vacuum: fan s_max = front", s_max, front, 1e-14);
    check_pair("gas | vacuum", L, V);
    check_conservation("gas | vacuum", rp, 0.0, 1.0, -5.0, 10.0);
  }
  {
    const double gR = 5.0 / 3.0;
    const GasState V{0.0, 0.0, 0.0, gR}, R{1.0, -0.5, 1.0, gR};
    const ExactRiemann rp = csph::exact_riemann_solve(V, R);
    const double c = sound(R), front = R.u - 2.0 * c / (gR - 1.0);
    truth("vacuum | gas: vacuum flag, p* = 0", rp.vacuum && rp.ok && rp.p_star == 0.0);
    near("vacuum | gas: u* = front speed u_R - 2c_R/(g-1)", rp.u_star, front, 1e-14);
    for (double xi : {-4.0, -2.0, 0.0, 0.7}) {
      char label[96];
      std::snprintf(label, sizeof label, "vacuum | gas: fan density at xi = %.1f", xi);
      rel(label, csph::exact_riemann_sample(rp, xi).rho, fan_state(R, xi, false).rho, 1e-13);
    }
    truth("vacuum | gas: vacuum before the front", csph::exact_riemann_sample(rp, front - 0.1).rho == 0.0);
    double s_min, s_max;
    csph::exact_riemann_fan(rp, &s_min, &s_max);
    near("vacuum | gas: fan s_min = front", s_min, front, 1e-14);
    near("vacuum | gas: fan s_max = u_R + c_R", s_max, R.u + c, 1e-14);
    check_pair("vacuum | gas", V, R);
    // cold gas next to vacuum: no fan, a sharp edge moving with the gas
    const ExactRiemann rc = csph::exact_riemann_solve({1.0, 0.3, 0.0, g}, V);
    truth("cold gas | vacuum: u* = u_L, rho = 1 behind, 0 ahead",
          rc.vacuum && rc.u_star == 0.3 && csph::exact_riemann_sample(rc, 0.2).rho == 1.0 &&
              csph::exact_riemann_sample(rc, 0.4).rho == 0.0);
  }

  // ---- Noh: cold streams colliding --------------------------------------------------------------
  {
    const double gN = 5.0 / 3.0;
    const GasState L{1.0, 1.0, 1e-6, gN}, R{1.0, -1.0, 1e-6, gN};
    const ExactRiemann rp = csph::exact_riemann_solve(L, R);
    truth("Noh p=1e-6: two shocks, ok", rp.ok && !rp.vacuum && rp.wave_L == csph::RiemannWave::Shock &&
                                              rp.wave_R == csph::RiemannWave::Shock);
    near("Noh p=1e-6: rho* -> 4", rp.rho_star_L, 4.0, 1e-3);
    near("Noh p=1e-6: p* -> 4/3", rp.p_star, 4.0 / 3.0, 1e-3);
    near("Noh p=1e-6: u* = 0", rp.u_star, 0.0, 1e-14);
    check_general("Noh p=1e-6", L, R);
    const ExactRiemann rc = csph::exact_riemann_solve({1.0, 1.0, 0.0, gN}, {1.0, -1.0, 0.0, gN});
    near("Noh p=0: rho* = 4", rc.rho_star_R, 4.0, 1e-12);
    near("Noh p=0: p* = 4/3", rc.p_star, 4.0 / 3.0, 1e-12);
    near("Noh p=0: right shock speed 1/3", rc.head_R, 1.0 / 3.0, 1e-12);
    check_pair("Noh p=0", {1.0, 1.0, 0.0, gN}, {1.0, -1.0, 0.0, gN});
  }

  // ---- Identical states at rest -------------------------------------------------------------------
  {
    const GasState W{1.3, 0.0, 2.0, g};
    const ExactRiemann rp = csph::exact_riemann_solve(W, W);
    rel("uniform state: p* = p", rp.p_star, 2.0, 1e-14);
    near("uniform state: u* = 0", rp.u_star, 0.0, 1e-14);
    double s_min, s_max;
    csph::exact_riemann_fan(rp, &s_min, &s_max);
    const double c = sound(W);
    truth("uniform state: fan within [-c, c]", s_min >= -c * (1 + 1e-12) && s_max <= c * (1 + 1e-12) && s_min <= s_max);
    rel("uniform state: sampled rho at xi = 0.1", csph::exact_riemann_sample(rp, 0.1).rho, 1.3, 1e-13);
  }

  // ---- Robustness sweep: pressure ratios to 1e12, velocities, gammas 1.1 .. 3 ----------------------
  {
    int cases = 0, bad = 0, vac = 0, max_it = 0, pair_bad = 0;
    double worst = 0.0;
    const double gammas[] = {1.1, 1.4, 5.0 / 3.0, 3.0};
    const double pressures[] = {1e-6, 1e-3, 0.1, 1.0, 10.0, 1e3, 1e6};
    const double velocities[] = {-30.0, -3.0, -0.3, 0.0, 0.3, 3.0, 30.0};
    const double densities[] = {1e-3, 1.0, 1e3};
    for (double gL : gammas)
      for (double gR : gammas)
        for (double pL : pressures)
          for (double pR : pressures)
            for (double du : velocities)
              for (double rR : densities) {
                const GasState L{1.0, -0.5 * du, pL, gL}, R{rR, 0.5 * du, pR, gR};
                const ExactRiemann rp = csph::exact_riemann_solve(L, R);
                ++cases;
                if (!rp.ok) { ++bad; continue; }
                if (rp.vacuum) { ++vac; continue; }
                max_it = std::max(max_it, rp.iterations);
                const double err = star_relation_error(rp);
                worst = std::max(worst, err);
                if (!(err <= 1e-10)) ++bad;
                const csph::PairStar ps = csph::exact_pair({L.rho, L.u, L.p, sound(L), L.gamma},
                                                           {R.rho, R.u, R.p, sound(R), R.gamma});
                if (ps.p_star != rp.p_star || ps.u_star != rp.u_star) ++pair_bad;
              }
    char label[160];
    std::snprintf(label, sizeof label, "sweep: %d cases (%d vacuum) all converge, RH/isentrope <= 1e-10 (worst %.2e, max %d it)",
                  cases, vac, worst, max_it);
    truth(label, bad == 0);
    truth("sweep: exact_pair identical to exact_riemann_solve", pair_bad == 0);
  }

  // two cold neighbours approaching at a vanishing speed (fuzz finding: p_ss underflows to 0)
  {
    const csph::PairState L = {158.46, 5.25e-283, 0.0, 0.0, 3.0}, R = {158.46, 0.0, 0.0, 0.0, 3.0};
    const csph::PairStar s = csph::exact_pair(L, R);
    truth("cold pair with du = -5e-283: finite p* >= 0 and u* between the velocities",
          std::isfinite(s.p_star) && s.p_star >= 0 && std::isfinite(s.u_star) && s.u_star >= 0 && s.u_star <= 5.25e-283);
  }

  return csph_test::finish();
}
