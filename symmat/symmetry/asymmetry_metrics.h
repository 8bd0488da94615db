// How asymmetric a displacement (or acceleration) field is (METHOD.md section 8).
//
//   deviation of block (k, i):  eps = |T_k u(x_i) - u(g_k(x_i))|
//   mean_rel = mean over blocks of eps / max_n |u_n|      (the largest nodal displacement)
//   l2_rel   = sqrt(A(u)) / sqrt(sum_i w_i |u(x_i)|^2),  A(u) = |W^{1/2} S u|^2
//   histogram: counts of eps / max_n |u_n| in equal bins over [0, histogram_max]
#ifndef SYMMAT_SYMMETRY_ASYMMETRY_METRICS_H_
#define SYMMAT_SYMMETRY_ASYMMETRY_METRICS_H_

#include <vector>

#include <Eigen/Core>

#include "symmat/symmetry/asymmetry_operator.h"

namespace symmat {

struct AsymmetryMetrics {
  double mean_rel = 0;
  double l2_rel = 0;
  double max_rel = 0;           // largest eps / max_n |u_n|
  double max_displacement = 0;  // max_n |u_n|
  double asymmetry = 0;         // A(u), the square of l2_rel's numerator
  double magnitude = 0;         // sum_i w_i |u(x_i)|^2, the square of its denominator
  double histogram_max = 0;     // upper end of the last bin
  std::vector<int> histogram;
};

// u: 3 #V nodal field (node-major).
AsymmetryMetrics MeasureAsymmetry(const AsymmetryOperator& op, const Eigen::VectorXd& u,
                                  int num_histogram_bins = 10);

// Per node n of the operator's blocks, the largest deviation over the group elements; nodes
// without a block get 0. With an operator built with restrict_to_domain = false this is a
// deviation for every node of the mesh. Returns #V values.
Eigen::VectorXd NodalDeviation(const AsymmetryOperator& op, const Eigen::VectorXd& u);

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_ASYMMETRY_METRICS_H_
