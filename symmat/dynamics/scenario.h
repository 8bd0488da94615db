// The two simulation scenarios of the paper's dynamics figures (METHOD.md section 7), as the time
// profile g(t) of a symmetric load f_ext(t) = g(t) f:
//
//   kImpulse   g = amplitude for the first num_impulse_steps steps, then 0: an equal impulse on
//              every symmetric part followed by free vibration (the fan of Fig. 11);
//   kFlapping  g = amplitude sin(2 pi t / period): a periodic symmetric flapping force (the bird
//              of Fig. 10).
//
// f is a symmetric load (symmetric_loads.h), so any asymmetry of the motion is the model's.
#ifndef SYMMAT_DYNAMICS_SCENARIO_H_
#define SYMMAT_DYNAMICS_SCENARIO_H_

#include <string>

namespace symmat {

enum class ScenarioKind { kImpulse, kFlapping };

struct Scenario {
  ScenarioKind kind = ScenarioKind::kImpulse;
  double amplitude = 1.0;
  int num_impulse_steps = 1;
  double period = 0.5;  // seconds
};

// "impulse" or "flap"; false with a message otherwise.
bool ParseScenarioKind(const std::string& name, ScenarioKind* kind, std::string* error);

// g at the start t = step * time_step of step `step` (0-based), held over the step.
double ScenarioLoadFactor(const Scenario& scenario, int step, double time_step);

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_SCENARIO_H_
