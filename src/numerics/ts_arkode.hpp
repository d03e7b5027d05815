// The PETSc TS type "arkode": SUNDIALS ARKODE's explicit ERKStep stepping the TS's own RHS function
// on the TS solution Vec, registered so that -ts_type arkode works like PETSc's own TS types.
#pragma once
#include <petscts.h>

#define CSPH_TSARKODE "arkode"

// Registers the TS type "arkode" (TSRegister). Idempotent; call once before TSSetFromOptions/TSSetType.
//
// Options (-help lists them under "ARKODE ERKStep options"):
//   -ts_arkode_erk_table NAME  any ARKODE explicit table by its ARKODE name (ARKODE_HEUN_EULER_2_1_2,
//                              ARKODE_BOGACKI_SHAMPINE_4_2_3 (default), ..., ARKODE_FEHLBERG_13_7_8),
//                              or SSPRK3 / RK4 (csph's own tables, no embedding).
// Step control:
//   adaptive   tables with an embedding, unless -ts_adapt_type none: ARKODE's error control with the
//              TS tolerances (-ts_rtol, -ts_atol), the first step from -ts_dt, steps bounded by
//              CsphTSGetStableDt, -ts_adapt_dt_min/-ts_adapt_dt_max and -ts_max_reject honoured;
//   fixed      -ts_adapt_type none, or a table without an embedding: every step is
//              min(-ts_dt, CsphTSGetStableDt).
// Output times (-ts_max_time, TSSetTimeSpan) are hit exactly through ARKODE's stop time, unless
// -ts_exact_final_time stepover. A stage state rejected by CsphTSCheckState or TSFunctionDomainError
// is retried with a smaller step in adaptive mode (counted in TSGetStepRejections); in fixed mode it
// ends the solve with TS_DIVERGED_STEP_REJECTED.
PetscErrorCode CsphTSRegisterARKode(void);

// Selects the Butcher table by name (same names as -ts_arkode_erk_table).
PetscErrorCode CsphTSARKodeSetTable(TS ts, const char name[]);

// ARKODE's own counters since the ARKODE memory was created (TSSetUp/first step; TSReset clears):
// accepted steps, RHS evaluations, steps rejected by the error test, and step attempts rejected
// because a stage state was not admissible. Any pointer may be NULL.
PetscErrorCode CsphTSARKodeGetStats(TS ts, long *steps, long *rhs_evals, long *rejected_err,
                                    long *rejected_other);
