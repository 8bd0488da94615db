#include "symmat/symmetry/asymmetry_metrics.h"

#include <algorithm>
#include <cmath>

namespace symmat {

AsymmetryMetrics MeasureAsymmetry(const AsymmetryOperator& op, const Eigen::VectorXd& u,
                                  int num_histogram_bins) {
  AsymmetryMetrics m;
  const Eigen::VectorXd Su = op.S * u;
  for (int n = 0; 3 * n < u.size(); ++n)
    m.max_displacement = std::max(m.max_displacement, u.segment<3>(3 * n).norm());
  m.asymmetry = (op.row_weights.array() * Su.array().square()).sum();
  for (size_t i = 0; i < op.sample_nodes.size(); ++i) {
    m.magnitude += op.sample_weights[i] * u.segment<3>(3 * op.sample_nodes[i]).squaredNorm();
  }
  m.l2_rel = m.magnitude > 0 ? std::sqrt(m.asymmetry / m.magnitude) : 0.0;
  std::vector<double> eps(op.num_blocks());
  for (int b = 0; b < op.num_blocks(); ++b) {
    eps[b] = m.max_displacement > 0 ? Su.segment<3>(3 * b).norm() / m.max_displacement : 0.0;
  }
  if (!eps.empty()) {
    double sum = 0;
    for (double e : eps) sum += e;
    m.mean_rel = sum / eps.size();
    m.max_rel = *std::max_element(eps.begin(), eps.end());
  }
  m.histogram.assign(num_histogram_bins, 0);
  m.histogram_max = m.max_rel > 0 ? m.max_rel : 1.0;
  for (double e : eps) {
    const int bin = std::min(num_histogram_bins - 1,
                             static_cast<int>(e / m.histogram_max * num_histogram_bins));
    ++m.histogram[bin];
  }
  return m;
}

Eigen::VectorXd NodalDeviation(const AsymmetryOperator& op, const Eigen::VectorXd& u) {
  Eigen::VectorXd deviation = Eigen::VectorXd::Zero(u.size() / 3);
  const Eigen::VectorXd Su = op.S * u;
  for (int b = 0; b < op.num_blocks(); ++b) {
    deviation[op.block_node[b]] =
        std::max(deviation[op.block_node[b]], Su.segment<3>(3 * b).norm());
  }
  return deviation;
}

}  // namespace symmat
