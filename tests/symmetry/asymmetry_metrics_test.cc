#include "symmat/symmetry/asymmetry_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace symmat {
namespace {

// Three nodes, one element, three blocks:
//   block 0 (node 0): u0 - u1,  block 1 (node 1): u1 - u2,  block 2 (node 2): u2.
// Sample weights 1, 2, 3.
AsymmetryOperator TinyOperator() {
  AsymmetryOperator op;
  std::vector<Eigen::Triplet<double>> entries;
  for (int r = 0; r < 3; ++r) {
    entries.emplace_back(r, r, 1.0);
    entries.emplace_back(r, 3 + r, -1.0);
    entries.emplace_back(3 + r, 3 + r, 1.0);
    entries.emplace_back(3 + r, 6 + r, -1.0);
    entries.emplace_back(6 + r, 6 + r, 1.0);
  }
  op.S.resize(9, 9);
  op.S.setFromTriplets(entries.begin(), entries.end());
  op.row_weights.resize(9);
  op.row_weights << 1, 1, 1, 2, 2, 2, 3, 3, 3;
  op.block_node = {0, 1, 2};
  op.block_element = {0, 0, 0};
  op.sample_nodes = {0, 1, 2};
  op.sample_weights = Eigen::Vector3d(1, 2, 3);
  op.num_group_elements = 1;
  return op;
}

TEST(MeasureAsymmetry, GivesTheHandComputedValuesOnATinyOperator) {
  Eigen::VectorXd u(9);
  u << 0, 0, 2, 0, 1, 0, 0, 0, 0;
  // Deviations sqrt(5), 1, 0; largest |u_n| = 2.
  // A = 1 * 5 + 2 * 1 + 3 * 0 = 7; sum w |u|^2 = 1 * 4 + 2 * 1 + 0 = 6.
  const AsymmetryMetrics m = MeasureAsymmetry(TinyOperator(), u, 4);
  EXPECT_DOUBLE_EQ(m.max_displacement, 2.0);
  EXPECT_DOUBLE_EQ(m.mean_rel, (std::sqrt(5.0) / 2 + 0.5) / 3);
  EXPECT_DOUBLE_EQ(m.max_rel, std::sqrt(5.0) / 2);
  EXPECT_DOUBLE_EQ(m.asymmetry, 7.0);
  EXPECT_DOUBLE_EQ(m.magnitude, 6.0);
  EXPECT_DOUBLE_EQ(m.l2_rel, std::sqrt(7.0 / 6.0));
  EXPECT_DOUBLE_EQ(m.histogram_max, std::sqrt(5.0) / 2);
  // eps / max_rel = 1, 0.447, 0 over 4 bins: the last, the second and the first.
  EXPECT_EQ(m.histogram, (std::vector<int>{1, 1, 0, 1}));
}

TEST(MeasureAsymmetry, HistogramCountsSumToTheNumberOfBlocks) {
  const AsymmetryOperator op = TinyOperator();
  for (int bins : {1, 3, 10, 50}) {
    Eigen::VectorXd u = Eigen::VectorXd::Random(9);
    const AsymmetryMetrics m = MeasureAsymmetry(op, u, bins);
    ASSERT_EQ(static_cast<int>(m.histogram.size()), bins);
    int total = 0;
    for (int c : m.histogram) total += c;
    EXPECT_EQ(total, op.num_blocks());
  }
}

TEST(MeasureAsymmetry, IsZeroForAZeroFieldAndScaleInvariant) {
  const AsymmetryOperator op = TinyOperator();
  const AsymmetryMetrics zero = MeasureAsymmetry(op, Eigen::VectorXd::Zero(9));
  EXPECT_EQ(zero.l2_rel, 0.0);
  EXPECT_EQ(zero.mean_rel, 0.0);
  EXPECT_TRUE(std::isfinite(zero.histogram_max));
  Eigen::VectorXd u = Eigen::VectorXd::Random(9);
  const AsymmetryMetrics a = MeasureAsymmetry(op, u), b = MeasureAsymmetry(op, 1e-7 * u);
  EXPECT_NEAR(a.l2_rel, b.l2_rel, 1e-12 * a.l2_rel);
  EXPECT_NEAR(a.mean_rel, b.mean_rel, 1e-12 * a.mean_rel);
}

TEST(NodalDeviation, IsTheLargestBlockDeviationPerNode) {
  Eigen::VectorXd u(9);
  u << 0, 0, 2, 0, 1, 0, 0, 0, 0;
  const Eigen::VectorXd d = NodalDeviation(TinyOperator(), u);
  ASSERT_EQ(d.size(), 3);
  EXPECT_DOUBLE_EQ(d[0], std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(d[1], 1.0);
  EXPECT_DOUBLE_EQ(d[2], 0.0);
}

}  // namespace
}  // namespace symmat
