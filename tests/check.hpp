// Minimal assertion helpers for csph's unit tests: each test is an executable whose exit code is
// the number of failed checks (CTest reads it), and which prints every check with its numbers.
#pragma once
#include <cmath>
#include <cstdio>

namespace csph_test {
inline int &failures() { static int n = 0; return n; }
inline int &checks() { static int n = 0; return n; }

// |a - b| <= tol (absolute)
inline bool near(const char *what, double a, double b, double tol) {
  ++checks();
  const bool ok = std::isfinite(a) && std::fabs(a - b) <= tol;
  std::printf("%s %-60s got % .10e expected % .10e tol %.1e\n", ok ? "PASS" : "FAIL", what, a, b, tol);
  if (!ok) ++failures();
  return ok;
}
// |a - b| <= rtol*|b|
inline bool rel(const char *what, double a, double b, double rtol) {
  return near(what, a, b, rtol * std::fabs(b));
}
inline bool truth(const char *what, bool cond) {
  ++checks();
  std::printf("%s %s\n", cond ? "PASS" : "FAIL", what);
  if (!cond) ++failures();
  return cond;
}
// closing line in the form CI reads ("N passed, N failed")
inline int finish() {
  std::printf("%d passed, %d failed\n", checks() - failures(), failures());
  return failures() ? 1 : 0;
}
} // namespace csph_test
