// The mass scales r of METHOD.md section 7, parameterized so that the total mass of the free
// nodes is kept exactly and fixed nodes keep r = 1.
//
// A mass optimizer must not be able to lower the acceleration asymmetry by adding mass (smaller
// accelerations everywhere) or by moving mass between fixed and free nodes; both were measured
// to make held-out asymmetry worse (METHOD.md section 7). A linear equality sum_n m_n r_n = m_free
// is not something a bounded quasi-Newton code takes, so it is removed by normalization: the
// optimizer moves parameters q (one per free node) inside a box and the mass scales are
//
//   r_n = c(q) q_n on free nodes,  c(q) = m_free / sum_{free n} m_n q_n,   r_n = 1 on fixed nodes,
//
// which is invariant to the scale of q, equals q at any q that already keeps the mass (q = 1 in
// particular), and whose derivative ChainGradient() applies. The bounds hold on q; r stays within
// them up to the factor c, which the optimizer reports (it remains close to 1 in practice).
#ifndef SYMMAT_DYNAMICS_MASS_PARAMETERIZATION_H_
#define SYMMAT_DYNAMICS_MASS_PARAMETERIZATION_H_

#include <vector>

#include <Eigen/Core>

namespace symmat {

class MassParameterization {
 public:
  // lumped_mass: #V nodal masses m_n (> 0); node_is_fixed: #V flags. At least one free node.
  MassParameterization(const Eigen::VectorXd& lumped_mass, const std::vector<bool>& node_is_fixed);

  // Number of parameters q: the free nodes.
  int num_parameters() const { return static_cast<int>(free_nodes_.size()); }
  // The #V mass scales r(q). q: num_parameters() positive entries.
  Eigen::VectorXd MassScale(const Eigen::VectorXd& q) const;
  // dJ/dq from dJ/dr (#V entries; those of fixed nodes are ignored) at q.
  Eigen::VectorXd ChainGradient(const Eigen::VectorXd& q, const Eigen::VectorXd& dJ_dr) const;
  // The normalization factor c(q).
  double Normalization(const Eigen::VectorXd& q) const;
  // sum of m_n r_n over free nodes, for #V scales r.
  double FreeMass(const Eigen::VectorXd& r) const;
  double reference_free_mass() const { return free_mass_; }
  const std::vector<int>& free_nodes() const { return free_nodes_; }

 private:
  Eigen::VectorXd free_node_mass_;  // m_n of each free node
  std::vector<int> free_nodes_;
  int num_nodes_ = 0;
  double free_mass_ = 0;
};

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_MASS_PARAMETERIZATION_H_
