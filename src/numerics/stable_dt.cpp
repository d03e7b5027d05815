// Attaches the stable-step function and the state check of the RHS to a TS (PetscObjectCompose),
// so that adaptors and TS implementations find them without knowing the application context.
#include "numerics/stable_dt.hpp"
#include <petsc/private/petscimpl.h> // PetscObjectStateGet

namespace {
struct StepHooks {
  CsphStableDtFn stable_dt = nullptr;
  void *stable_dt_ctx = nullptr;
  CsphStateCheckFn check = nullptr;
  void *check_ctx = nullptr;
  PetscObjectId memo_id = -1; // last state asked for (unique object id) and its object state
  PetscObjectState memo_state = -1;
  PetscReal memo_dt = 0;
  PetscObjectId check_id = -1; // last state checked and its result
  PetscObjectState check_state = -1;
  PetscBool check_ok = PETSC_TRUE;
  PetscBool start_set = PETSC_FALSE;
  PetscReal start_dt = 0;
};

PetscErrorCode DestroyHooks(void *p) {
  PetscFunctionBeginUser;
  delete static_cast<StepHooks *>(p);
  PetscFunctionReturn(0);
}

PetscErrorCode GetHooks(TS ts, PetscBool create, StepHooks **hooks) {
  PetscContainer container;
  PetscFunctionBeginUser;
  *hooks = nullptr;
  PetscCall(PetscObjectQuery((PetscObject)ts, "CsphStepHooks", (PetscObject *)&container));
  if (container) {
    void *p;
    PetscCall(PetscContainerGetPointer(container, &p));
    *hooks = static_cast<StepHooks *>(p);
  } else if (create) {
    *hooks = new StepHooks;
    PetscCall(PetscContainerCreate(PetscObjectComm((PetscObject)ts), &container));
    PetscCall(PetscContainerSetPointer(container, *hooks));
    PetscCall(PetscContainerSetUserDestroy(container, DestroyHooks));
    PetscCall(PetscObjectCompose((PetscObject)ts, "CsphStepHooks", (PetscObject)container));
    PetscCall(PetscContainerDestroy(&container));
  }
  PetscFunctionReturn(0);
}
} // namespace

PetscErrorCode CsphTSSetStableDt(TS ts, CsphStableDtFn fn, void *ctx) {
  StepHooks *hooks;
  PetscFunctionBeginUser;
  PetscCall(GetHooks(ts, PETSC_TRUE, &hooks));
  hooks->stable_dt = fn;
  hooks->stable_dt_ctx = ctx;
  hooks->memo_id = -1;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSGetStableDt(TS ts, Vec U, PetscReal *dt_max) {
  StepHooks *hooks;
  PetscFunctionBeginUser;
  *dt_max = PETSC_MAX_REAL;
  PetscCall(GetHooks(ts, PETSC_FALSE, &hooks));
  if (!hooks || !hooks->stable_dt) PetscFunctionReturn(0);
  PetscObjectState state;
  PetscObjectId id;
  PetscCall(PetscObjectStateGet((PetscObject)U, &state));
  PetscCall(PetscObjectGetId((PetscObject)U, &id));
  if (id != hooks->memo_id || state != hooks->memo_state) {
    PetscCall(hooks->stable_dt(ts, U, &hooks->memo_dt, hooks->stable_dt_ctx));
    hooks->memo_id = id;
    hooks->memo_state = state;
  }
  *dt_max = hooks->memo_dt;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSSetStepStartBound(TS ts, PetscReal dt_max) {
  StepHooks *hooks;
  PetscFunctionBeginUser;
  PetscCall(GetHooks(ts, PETSC_TRUE, &hooks));
  hooks->start_dt = dt_max;
  hooks->start_set = PETSC_TRUE;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSGetStepStartBound(TS ts, PetscReal *dt_max, PetscBool *set) {
  StepHooks *hooks;
  PetscFunctionBeginUser;
  PetscCall(GetHooks(ts, PETSC_FALSE, &hooks));
  *set = hooks ? hooks->start_set : PETSC_FALSE;
  *dt_max = hooks && hooks->start_set ? hooks->start_dt : PETSC_MAX_REAL;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSSetStateCheck(TS ts, CsphStateCheckFn fn, void *ctx) {
  StepHooks *hooks;
  PetscFunctionBeginUser;
  PetscCall(GetHooks(ts, PETSC_TRUE, &hooks));
  hooks->check = fn;
  hooks->check_ctx = ctx;
  hooks->check_id = -1;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTSCheckState(TS ts, PetscReal t, Vec U, PetscBool *ok) {
  StepHooks *hooks;
  PetscFunctionBeginUser;
  *ok = PETSC_TRUE;
  PetscCall(GetHooks(ts, PETSC_FALSE, &hooks));
  if (!hooks || !hooks->check) PetscFunctionReturn(0);
  PetscObjectState state;
  PetscObjectId id;
  PetscCall(PetscObjectStateGet((PetscObject)U, &state));
  PetscCall(PetscObjectGetId((PetscObject)U, &id));
  if (id != hooks->check_id || state != hooks->check_state) {
    PetscCall(hooks->check(ts, t, U, &hooks->check_ok, hooks->check_ctx));
    hooks->check_id = id;
    hooks->check_state = state;
  }
  *ok = hooks->check_ok;
  PetscFunctionReturn(0);
}
