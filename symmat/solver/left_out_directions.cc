#include "symmat/solver/left_out_directions.h"

#include <limits>

#include <glog/logging.h>

#include "symmat/solver/compress_training_forces.h"

namespace symmat {

bool LeftOutDirections::Measure(AsymmetryEnergy& energy, const Eigen::VectorXd& s,
                                std::string* error) {
  if (forces_.cols() == 0) {
    gram_.resize(0, 0);
    kept_ = ratio_ = 0;
    return true;
  }
  if (!energy.ResponseGram(s, forces_, &gram_, error)) return false;
  kept_ = energy.last_asymmetry();
  const double left_out = gram_.trace();
  ratio_ =
      kept_ > 0 ? left_out / kept_ : (left_out > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  return true;
}

int LeftOutDirections::PromoteInto(double target_ratio, Eigen::MatrixXd* forces,
                                   Eigen::VectorXd* weights) {
  CHECK_EQ(gram_.rows(), forces_.cols()) << "Measure() first";
  CHECK_EQ(forces->rows(), forces_.rows());
  const Eigen::Index m = forces_.cols();
  // The combinations of the directions that carry their asymmetry at s, most first.
  Eigen::MatrixXd V;
  Eigen::VectorXd share;
  DirectionsByShare(gram_, &V, &share);
  double rest = share.sum();
  Eigen::Index k = 0;
  while (k < m && rest > target_ratio * kept_) rest -= share[k++];
  const Eigen::MatrixXd rotated = forces_ * V;
  const Eigen::Index n = forces->cols();
  forces->conservativeResize(Eigen::NoChange, n + k);
  forces->rightCols(k) = rotated.leftCols(k);
  weights->conservativeResize(n + k);
  weights->tail(k).setOnes();
  forces_ = rotated.rightCols(m - k);
  gram_.resize(0, 0);
  ratio_ = kept_ > 0 ? rest / kept_ : 0.0;
  return static_cast<int>(k);
}

}  // namespace symmat
