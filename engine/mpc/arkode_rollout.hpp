#pragma once
// Rolls the kinodynamic model forward with SUNDIALS ARKODE (ERKStep, fixed
// step, pinned Butcher table — default tables changed between releases, so the
// table is named, never defaulted). Used where the stack integrates the model
// outside the SQP, and in tests as the reference for the MPC's own RK2.
#include <functional>

#include "engine/mpc/kinodynamic_model.hpp"

namespace terrace {

struct RolloutOptions {
  double step = 1e-3;  // fixed step [s]
  int table = 3;       // ARKODE_ZONNEVELD_5_3_4 (4th order); named explicitly, see above
};

// Integrates ẋ = f(x, u(t)) from x0 over [0, duration]; u(t) is called at the
// integrator's stage times. Throws std::runtime_error if ARKODE fails.
StateVector rolloutArkode(const ModelParams& m, const StateVector& x0, const std::function<InputVector(double)>& input,
                          double duration, const RolloutOptions& options = {});

}  // namespace terrace
