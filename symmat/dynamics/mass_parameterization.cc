#include "symmat/dynamics/mass_parameterization.h"

#include <glog/logging.h>

namespace symmat {

MassParameterization::MassParameterization(const Eigen::VectorXd& lumped_mass,
                                           const std::vector<bool>& node_is_fixed)
    : num_nodes_(static_cast<int>(lumped_mass.size())) {
  CHECK_EQ(node_is_fixed.size(), static_cast<size_t>(num_nodes_));
  CHECK((lumped_mass.array() > 0).all()) << "nodal masses must be positive";
  for (int n = 0; n < num_nodes_; ++n) {
    if (!node_is_fixed[n]) free_nodes_.push_back(n);
  }
  CHECK(!free_nodes_.empty()) << "no free node";
  free_node_mass_.resize(num_parameters());
  for (int k = 0; k < num_parameters(); ++k) free_node_mass_[k] = lumped_mass[free_nodes_[k]];
  free_mass_ = free_node_mass_.sum();
}

double MassParameterization::Normalization(const Eigen::VectorXd& q) const {
  CHECK_EQ(q.size(), num_parameters());
  return free_mass_ / free_node_mass_.dot(q);
}

Eigen::VectorXd MassParameterization::MassScale(const Eigen::VectorXd& q) const {
  const double c = Normalization(q);
  Eigen::VectorXd r = Eigen::VectorXd::Ones(num_nodes_);
  for (int k = 0; k < num_parameters(); ++k) r[free_nodes_[k]] = c * q[k];
  return r;
}

Eigen::VectorXd MassParameterization::ChainGradient(const Eigen::VectorXd& q,
                                                    const Eigen::VectorXd& dJ_dr) const {
  CHECK_EQ(dJ_dr.size(), num_nodes_);
  // r_k = c q_k, dc/dq_j = -c m_j / (m . q), so dJ/dq_j = c g_j - c m_j (g . q) / (m . q).
  const double c = Normalization(q), mq = free_node_mass_.dot(q);
  Eigen::VectorXd g(num_parameters());
  for (int k = 0; k < num_parameters(); ++k) g[k] = dJ_dr[free_nodes_[k]];
  return c * g - (c * g.dot(q) / mq) * free_node_mass_;
}

double MassParameterization::FreeMass(const Eigen::VectorXd& r) const {
  CHECK_EQ(r.size(), num_nodes_);
  double total = 0;
  for (int k = 0; k < num_parameters(); ++k) total += free_node_mass_[k] * r[free_nodes_[k]];
  return total;
}

}  // namespace symmat
