// Neighbour search of the kernel weights against brute force: every pair with r < D_i + D_j is
// found once, for a particle-size jump of 8:1 and 1000:1, with random spacing, and across a periodic end.
#include <petscsys.h>
#include <algorithm>
#include <random>
#include <set>
#include "check.hpp"
#include "sph/sph.hpp"

using namespace csph;

static int CheckCase(const char *label, std::vector<double> D, bool periodic, unsigned seed) {
  SPHContext sph;
  sph.scheme.weights = WEIGHTS_KERNEL;
  sph.n = (PetscInt)D.size();
  sph.D = D;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> gap(0.6, 1.2); // touching = 1
  std::vector<PetscScalar> u(NFIELDS * D.size(), 0.0);
  double x = 0.5 * D[0];
  for (size_t i = 0; i < D.size(); ++i) {
    if (i) x += gap(rng) * 0.5 * (D[i - 1] + D[i]);
    u[NFIELDS * i + SX] = x;
  }
  sph.x_left = 0;
  sph.x_right = x + 0.5 * D.back();
  sph.bc_left = sph.bc_right = periodic ? BC_PERIODIC : BC_FREE;
  SPHFindPairs(&sph, u.data());
  std::set<std::pair<PetscInt, PetscInt>> found;
  bool distances_ok = true;
  for (const Pair &p : sph.pairs) {
    found.insert({std::min(p.i, p.j), std::max(p.i, p.j)});
    distances_ok = distances_ok && p.r > 0 && p.r < D[p.i] + D[p.j];
  }
  std::set<std::pair<PetscInt, PetscInt>> expected;
  const double L = sph.length();
  for (PetscInt i = 0; i < sph.n; ++i)
    for (PetscInt j = i + 1; j < sph.n; ++j) {
      double r = u[NFIELDS * j + SX] - u[NFIELDS * i + SX];
      if (periodic) r = std::min(r, L - r);
      if (r < D[i] + D[j]) expected.insert({i, j});
    }
  char what[200];
  std::snprintf(what, sizeof(what), "%s: %zu pairs found, %zu by brute force, none twice", label, found.size(), expected.size());
  csph_test::truth(what, found == expected && found.size() == sph.pairs.size());
  std::snprintf(what, sizeof(what), "%s: every pair distance in (0, 2 h_ij)", label);
  csph_test::truth(what, distances_ok);
  return 0;
}

int main() {
  std::vector<double> jump8(400, 1.0 / 800);
  for (int i = 200; i < 400; ++i) jump8[i] = 8.0 / 800; // equal masses across an 8:1 density jump
  CheckCase("8:1 size jump", jump8, false, 1);
  std::vector<double> jump1000(300, 1e-3);
  for (int i = 150; i < 160; ++i) jump1000[i] = 1.0;
  CheckCase("1000:1 size jump", jump1000, false, 2);
  std::vector<double> random(500);
  std::mt19937 rng(3);
  std::lognormal_distribution<double> size(0.0, 1.0);
  for (double &d : random) d = 1e-3 * size(rng);
  CheckCase("random sizes", random, false, 4);
  CheckCase("random sizes, periodic", random, true, 5);
  return csph_test::finish();
}
