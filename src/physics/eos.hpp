// Ideal-gas equation of state p = (gamma - 1) rho e, one gamma per particle (method.md §f).
// Reference: Toro (2009) §1.2.
#pragma once
#include <cmath>

namespace csph {

inline double eos_pressure(double gamma, double rho, double e) { return (gamma - 1.0) * rho * e; }
inline double eos_energy(double gamma, double rho, double p) { return p / ((gamma - 1.0) * rho); }
// c = sqrt(gamma p / rho); a cold state (p = 0) has c = 0, which the solvers accept.
inline double eos_sound_speed(double gamma, double rho, double p) {
  return p > 0.0 ? std::sqrt(gamma * p / rho) : 0.0;
}

} // namespace csph
