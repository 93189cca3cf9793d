#include "engine/mpc/arkode_rollout.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace terrace {
namespace {

struct RhsData {
  const ModelParams* model;
  const std::function<InputVector(double)>* input;
};

int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  const auto* d = static_cast<const RhsData*>(user);
  const StateVector x = Eigen::Map<const StateVector>(N_VGetArrayPointer(y));
  StateVector xd;
  flowMap(*d->model, x, (*d->input)(t), xd);
  Eigen::Map<StateVector>(N_VGetArrayPointer(ydot)) = xd;
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("ARKODE: ") + what + " failed (flag " + std::to_string(flag) + ")");
}

}  // namespace

StateVector rolloutArkode(const ModelParams& m, const StateVector& x0, const std::function<InputVector(double)>& input,
                          double duration, const RolloutOptions& o) {
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  N_Vector y = N_VNew_Serial(kNx, ctx);
  Eigen::Map<StateVector>(N_VGetArrayPointer(y)) = x0;
  RhsData data{&m, &input};
  void* mem = ERKStepCreate(rhs, 0.0, y, ctx);
  StateVector out = x0;
  try {
    if (!mem) throw std::runtime_error("ARKODE: ERKStepCreate failed");
    check(ERKStepSetUserData(mem, &data), "ERKStepSetUserData");
    check(ERKStepSetTableNum(mem, static_cast<ARKODE_ERKTableID>(o.table)), "ERKStepSetTableNum");
    check(ERKStepSetFixedStep(mem, o.step), "ERKStepSetFixedStep");
    check(ERKStepSetMaxNumSteps(mem, static_cast<long>(std::ceil(duration / o.step)) + 10), "ERKStepSetMaxNumSteps");
    check(ERKStepSetStopTime(mem, duration), "ERKStepSetStopTime");
    realtype t = 0.0;
    check(ERKStepEvolve(mem, duration, y, &t, ARK_NORMAL), "ERKStepEvolve");
    out = Eigen::Map<const StateVector>(N_VGetArrayPointer(y));
  } catch (...) {
    ERKStepFree(&mem);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
    throw;
  }
  ERKStepFree(&mem);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  return out;
}

}  // namespace terrace
