// TS monitors of csph: conservation since t = 0 (-sph_monitor_conservation) and a progress line
// for long runs (-sph_progress true|false; automatic on a terminal).
#pragma once
#include <petscts.h>
#include "sph/sph.hpp"

namespace csph {

struct ConservationMonitor {
  const SPHContext *sph;
  Totals initial;
};
// Prints "step k t: dmass .. dmomentum .. denergy .." (relative, as in the summary line).
PetscErrorCode MonitorConservation(TS ts, PetscInt step, PetscReal t, Vec U, void *ctx);

struct ProgressMonitor {
  PetscReal t_start = 0, t_final = 1;
  double wall_start = 0, last_print = -1e300;
  bool terminal = false; // \r-updated line on a terminal, plain lines otherwise
  bool printed = false;
  double delay = 2.0;    // seconds before the first line (long runs only)
};
// Percent of the final time, steps, dt and the estimated time left, at most once per second.
PetscErrorCode MonitorProgress(TS ts, PetscInt step, PetscReal t, Vec U, void *ctx);
// Ends the progress line (a newline on a terminal).
PetscErrorCode MonitorProgressEnd(ProgressMonitor *p);

} // namespace csph
