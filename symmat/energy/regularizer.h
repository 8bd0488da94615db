// The volume-weighted regularizer R(s) = sum_e vol_e (s_e - 1)^2 / V (paper eq. 27, divided by
// the total volume V so that its weight w_r means the same on every mesh, METHOD.md section 6).
#ifndef SYMMAT_ENERGY_REGULARIZER_H_
#define SYMMAT_ENERGY_REGULARIZER_H_

#include <ceres/sized_cost_function.h>
#include <Eigen/Core>

namespace symmat {

class Regularizer {
 public:
  // tet_volumes: #T positive volumes.
  explicit Regularizer(const Eigen::VectorXd& tet_volumes);
  double Value(const Eigen::VectorXd& s) const;
  // gradient += weight * dR/ds.
  void AddGradient(const Eigen::VectorXd& s, double weight, Eigen::VectorXd* gradient) const;
  // d^2 R / ds_e^2 = 2 vol_e / V.
  Eigen::VectorXd HessianDiagonal() const { return 2.0 * relative_volumes_; }
  double relative_volume(int e) const { return relative_volumes_[e]; }

 private:
  Eigen::VectorXd relative_volumes_;  // vol_e / V
};

// One element's share of w_r R as a Ceres residual: r = sqrt(w_r vol_e / V) (s_e - 1), so that
// |r|^2 summed over elements is w_r R(s). Parameter: the element's s_e.
class RegularizerResidual : public ceres::SizedCostFunction<1, 1> {
 public:
  // weight: w_r; relative_volume: vol_e / V.
  RegularizerResidual(double weight, double relative_volume);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double scale_;
};

}  // namespace symmat

#endif  // SYMMAT_ENERGY_REGULARIZER_H_
