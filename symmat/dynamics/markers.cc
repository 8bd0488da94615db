#include "symmat/dynamics/markers.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <glog/logging.h>
#include <Eigen/Eigenvalues>

namespace symmat {

Markers ChooseMarkers(const TetMesh& mesh, const SymmetryGroup& group,
                      const std::vector<bool>& node_is_fixed) {
  const std::vector<Isometry> elements = group.NonIdentityElements();
  int best = -1;
  double best_distance = -1;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (node_is_fixed[n]) continue;
    const Eigen::Vector3d x = mesh.V.row(n).transpose();
    double distance = 0;
    for (const Isometry& g : elements) distance += (g.Apply(x) - x).norm();
    if (distance > best_distance) best_distance = distance, best = n;
  }
  CHECK_GE(best, 0) << "no free node";
  Markers markers;
  markers.nodes.push_back(best);
  markers.T.push_back(Eigen::Matrix3d::Identity());
  markers.image_offset.push_back(0);
  const Eigen::Vector3d x0 = mesh.V.row(best).transpose();
  for (const Isometry& g : elements) {
    const Eigen::Vector3d y = g.Apply(x0);
    int nearest = 0;
    (mesh.V.rowwise() - y.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
    markers.nodes.push_back(nearest);
    markers.T.push_back(g.T);
    markers.image_offset.push_back((mesh.V.row(nearest).transpose() - y).norm());
  }
  return markers;
}

std::vector<Eigen::MatrixXd> PulledBackTrajectories(
    const Markers& markers, const std::vector<Eigen::VectorXd>& displacements) {
  std::vector<Eigen::MatrixXd> trajectories(markers.nodes.size(),
                                            Eigen::MatrixXd(displacements.size(), 3));
  for (size_t k = 0; k < markers.nodes.size(); ++k)
    for (size_t t = 0; t < displacements.size(); ++t) {
      trajectories[k].row(t) =
          (markers.T[k].transpose() * displacements[t].segment<3>(3 * markers.nodes[k]))
              .transpose();
    }
  return trajectories;
}

PhaseSpread MarkerPhaseSpread(const std::vector<Eigen::MatrixXd>& trajectories, double dt) {
  CHECK(!trajectories.empty());
  CHECK_GT(dt, 0);
  const int frames = static_cast<int>(trajectories[0].rows());
  PhaseSpread result;
  if (frames < 4) return result;
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(frames, 3);
  for (const Eigen::MatrixXd& t : trajectories) mean += t / trajectories.size();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(mean.transpose() * mean);
  const Eigen::Vector3d direction = pca.eigenvectors().col(2);
  auto dft = [&](const Eigen::VectorXd& q, double frequency) {
    std::complex<double> sum = 0;
    for (int t = 0; t < frames; ++t) sum += q[t] * std::polar(1.0, -2 * M_PI * frequency * t * dt);
    return sum;
  };
  const Eigen::VectorXd q_mean = mean * direction;
  const double duration = frames * dt, nyquist = 0.5 / dt, df = 0.25 / duration;
  double best_power = -1;
  for (double f = 2 / duration; f <= nyquist; f += df) {
    const double power = std::norm(dft(q_mean, f));
    if (power > best_power) best_power = power, result.frequency = f;
  }
  std::vector<std::complex<double>> phasors;
  for (const Eigen::MatrixXd& t : trajectories)
    phasors.push_back(dft(t * direction, result.frequency));
  double amp_min = 1e300, amp_max = 0, amp_sum = 0;
  for (size_t a = 0; a < phasors.size(); ++a) {
    amp_min = std::min(amp_min, std::abs(phasors[a]));
    amp_max = std::max(amp_max, std::abs(phasors[a]));
    amp_sum += std::abs(phasors[a]);
    for (size_t b = a + 1; b < phasors.size(); ++b)
      result.spread = std::max(result.spread, std::abs(std::arg(phasors[a] / phasors[b])));
  }
  result.amplitude_spread = amp_sum > 0 ? (amp_max - amp_min) / (amp_sum / phasors.size()) : 0;
  return result;
}

}  // namespace symmat
