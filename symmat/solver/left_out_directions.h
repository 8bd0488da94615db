// The directions of the training set that force compression left out, watched while the
// optimizer runs.
//
// Compression (compress_training_forces.h) keeps the directions that carry all but a share
// `force_compression` of F(1). Those left out carry almost nothing at s = 1, but nothing in the
// objective keeps them small as the optimizer changes the material: on a 12k-tet fan with 3 of
// 90 directions kept, the whole set's asymmetry ended 17 times the kept one's (BUILD_NOTES.md,
// "Compression at 1e-4, the directions left out watched"). The kept and the left-out directions
// are orthogonal combinations of the weighted forces, so F = F_kept + F_left_out at every s, and
// one block solve at an iterate measures what the optimizer does not see. When that exceeds a
// ratio of F_kept, the directions that carry it at that s (the leading eigenvectors of their Gram
// matrix) join the training set.
#ifndef SYMMAT_SOLVER_LEFT_OUT_DIRECTIONS_H_
#define SYMMAT_SOLVER_LEFT_OUT_DIRECTIONS_H_

#include <string>
#include <utility>

#include <Eigen/Core>

#include "symmat/energy/asymmetry_energy.h"

namespace symmat {

class LeftOutDirections {
 public:
  // forces: num_free by M directions with unit weights (CompressTrainingForces' left_out).
  explicit LeftOutDirections(Eigen::MatrixXd forces) : forces_(std::move(forces)) {}

  int size() const { return static_cast<int>(forces_.cols()); }

  // Their asymmetry at s relative to that of energy's forces (the kept ones) at s:
  // ratio() = F_left_out(s) / F_kept(s). One block solve with size() columns (and a
  // factorization unless energy was last evaluated at s).
  bool Measure(AsymmetryEnergy& energy, const Eigen::VectorXd& s, std::string* error);
  double ratio() const { return ratio_; }

  // After Measure(): moves the fewest directions, the most asymmetric at that s first, into the
  // training set (*forces gets them as new columns, *weights ones) so that the rest carry at most
  // target_ratio of F_kept(s) there. Returns how many moved.
  int PromoteInto(double target_ratio, Eigen::MatrixXd* forces, Eigen::VectorXd* weights);

 private:
  Eigen::MatrixXd forces_;
  Eigen::MatrixXd gram_;  // Y^T Y / F(1) at the last Measure()
  double kept_ = 0;       // F_kept(s) / F(1) there
  double ratio_ = 0;
};

}  // namespace symmat

#endif  // SYMMAT_SOLVER_LEFT_OUT_DIRECTIONS_H_
