// Checks of the options database before a run starts (docs/stability.md, "bad input").
#pragma once
#include <petscsys.h>

// An option of csph (or PETSc's -ts_type, -ts_dt, ...) that takes a value but was given none is an
// error naming it. Call after every option has been read: reading marks an option used.
PetscErrorCode CsphCheckOptionValues(MPI_Comm comm);
// Options nobody read stop the run, naming them (-sph_allow_unused: a warning instead).
PetscErrorCode CsphCheckUnusedOptions(MPI_Comm comm);
