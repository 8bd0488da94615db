#include "symmat/dynamics/scenario.h"

#include <cmath>

#include <glog/logging.h>

namespace symmat {

bool ParseScenarioKind(const std::string& name, ScenarioKind* kind, std::string* error) {
  if (name == "impulse") {
    *kind = ScenarioKind::kImpulse;
  } else if (name == "flap") {
    *kind = ScenarioKind::kFlapping;
  } else {
    *error = "unknown scenario '" + name + "'; expected impulse or flap";
    return false;
  }
  return true;
}

double ScenarioLoadFactor(const Scenario& scenario, int step, double time_step) {
  CHECK_GE(step, 0);
  CHECK_GT(time_step, 0);
  if (scenario.kind == ScenarioKind::kImpulse)
    return step < scenario.num_impulse_steps ? scenario.amplitude : 0.0;
  CHECK_GT(scenario.period, 0);
  return scenario.amplitude * std::sin(2 * M_PI * step * time_step / scenario.period);
}

}  // namespace symmat
