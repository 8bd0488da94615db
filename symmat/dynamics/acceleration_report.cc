#include "symmat/dynamics/acceleration_report.h"

#include <algorithm>
#include <cmath>

#include "symmat/dynamics/eigenfrequencies.h"
#include "symmat/dynamics/mass_parameterization.h"
#include "symmat/dynamics/rest_acceleration.h"

namespace symmat {

bool ReportMassState(const StaticSetup& setup, const Eigen::VectorXd& s, const Eigen::VectorXd& r,
                     double time_step, const Eigen::MatrixXd& loads, int num_frequencies,
                     MassStateReport* report, std::string* error) {
  RestAccelerationSystem system(setup, s, time_step);
  Eigen::MatrixXd a;
  if (!system.Initialize(error) || !system.Accelerations(r, loads, &a, error)) return false;
  report->loads.clear();
  report->max_acceleration = 0;
  for (int j = 0; j < a.cols(); ++j) {
    report->loads.push_back(MeasureAsymmetry(setup.boundary_operator(), a.col(j)));
    report->max_acceleration =
        std::max(report->max_acceleration, report->loads.back().max_displacement);
  }
  report->free_mass = MassParameterization(system.lumped_mass(), setup.node_is_fixed()).FreeMass(r);
  return LowestEigenfrequencies(setup.assembler(), s, system.FreeDofMass(r), num_frequencies,
                                &report->omega, error);
}

double LargestPerLoadAccelerationChange(const MassStateReport& before,
                                        const MassStateReport& after) {
  double change = 0;
  for (size_t j = 0; j < before.loads.size(); ++j) {
    const double reference = before.loads[j].max_displacement;
    if (reference > 0)
      change = std::max(change, std::abs(after.loads[j].max_displacement / reference - 1));
  }
  return change;
}

double LargestFrequencyChange(const MassStateReport& before, const MassStateReport& after) {
  return (after.omega.array() / before.omega.array() - 1).abs().maxCoeff();
}

}  // namespace symmat
