// Checks of the options database before a run: valued options given without a value, and options
// nobody read (misspelt or unknown). References: PETSc PetscOptionsLeftGet manual page; docs/output.md.
#include "io/option_checks.hpp"
#include <string>

// An option that takes a value but was given none (PETSc would read a list option as its first
// choice and ignore a number) is an error that names it.
PetscErrorCode CsphCheckOptionValues(MPI_Comm comm) {
  static const char *const valued[] = {"-scene_name", "-scene_regions", "-scene_refine", "-scene_bc_left", "-scene_bc_right", "-scene_acoustic", "-scene_jitter",
                                       "-scene_l1_range", "-sph_scheme", "-sph_cspm", "-sph_motion", "-sph_weights", "-sph_energy", "-sph_free_surface",
                                       "-sph_escape", "-sph_riemann", "-sph_riemann_switch", "-sph_riemann_newton", "-sph_reconstruct", "-sph_limiter", "-sph_cfl",
                                       "-sph_output", "-sph_output_every", "-sph_output_dt", "-sph_restart", "-sph_exact_csv", "-sph_dt_floor", "-final_csv",
                                       "-ts_max_time", "-ts_dt", "-ts_type", "-ts_rk_type", "-ts_ssp_type", "-ts_adapt_type", "-ts_arkode_erk_table"};
  char value[PETSC_MAX_PATH_LEN];
  PetscBool set;
  PetscFunctionBeginUser;
  for (const char *name : valued) {
    PetscCall(PetscOptionsGetString(nullptr, nullptr, name, value, sizeof(value), &set));
    PetscCheck(!set || value[0], comm, PETSC_ERR_USER_INPUT, "Option %s needs a value", name);
  }
  PetscInt regions = 0;
  PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-scene_regions", &regions, nullptr));
  for (PetscInt k = 0; k < regions; ++k) { // -scene_region<k>
    char name[32];
    PetscCall(PetscSNPrintf(name, sizeof(name), "-scene_region%" PetscInt_FMT, k));
    PetscCall(PetscOptionsGetString(nullptr, nullptr, name, value, sizeof(value), &set));
    PetscCheck(!set || value[0], comm, PETSC_ERR_USER_INPUT, "Option %s needs a value", name);
  }
  PetscFunctionReturn(0);
}

// Options nobody read (misspelt or unknown) stop the run, naming them; -sph_allow_unused turns
// that into a warning for scripts that pass extra options. Options PETSc reads only at the end
// of TSSolve or at PetscFinalize are marked as read first.
PetscErrorCode CsphCheckUnusedOptions(MPI_Comm comm) {
  PetscInt n;
  char **names, **values;
  PetscBool allow = PETSC_FALSE, help, flag;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetBool(nullptr, nullptr, "-sph_allow_unused", &allow, nullptr));
  PetscCall(PetscOptionsHasHelp(nullptr, &help));
  for (const char *late : {"-ts_view", "-ts_view_solution", "-ts_adapt_view", "-log_view", "-options_left", "-malloc_dump", "-memory_view", "-log_view_memory"})
    PetscCall(PetscOptionsHasName(nullptr, nullptr, late, &flag));
  PetscCall(PetscOptionsLeftGet(nullptr, &n, &names, &values));
  std::string list;
  for (PetscInt k = 0; k < n; ++k) list += std::string(" -") + names[k];
  const PetscInt unused = n;
  PetscCall(PetscOptionsLeftRestore(nullptr, &n, &names, &values));
  if (unused && !help) {
    PetscCheck(allow, comm, PETSC_ERR_USER_INPUT, "Unknown or unused option(s):%s (misspelt? csph -help lists every option; -sph_allow_unused accepts them)",
               list.c_str());
    PetscCall(PetscPrintf(comm, "csph warning: unused option(s):%s\n", list.c_str()));
  }
  PetscFunctionReturn(0);
}

