// Marker nodes for watching a symmetric motion: one node per symmetric part, a node x_0 and the
// mesh nodes nearest to its images g_k(x_0), so that a symmetric motion moves every marker the
// same way up to its T_k (METHOD.md section 2). The fan's wings "vibrate in phase" (Fig. 11) when
// the markers' pulled-back trajectories T_k^T u(x_k, t) agree; MarkerPhaseSpread() measures how
// far their phases are apart.
#ifndef SYMMAT_DYNAMICS_MARKERS_H_
#define SYMMAT_DYNAMICS_MARKERS_H_

#include <vector>

#include <Eigen/Core>

#include "symmat/mesh/tet_mesh.h"
#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

struct Markers {
  std::vector<int> nodes;            // nodes[0] = x_0, nodes[k] nearest to g_k(x_0)
  std::vector<Eigen::Matrix3d> T;    // T[0] = I, T[k] = T_k
  std::vector<double> image_offset;  // |node position - g_k(x_0)| (0 for the reference)
};

// x_0: the free node farthest from the group's fixed set (largest sum_k |g_k(x) - x|): a wing
// or blade tip. node_is_fixed: #V flags.
Markers ChooseMarkers(const TetMesh& mesh, const SymmetryGroup& group,
                      const std::vector<bool>& node_is_fixed);

// The pulled-back trajectories: for every marker k, a frames by 3 matrix of T_k^T u(x_k, t).
// displacements: frames of 3 #V fields.
std::vector<Eigen::MatrixXd> PulledBackTrajectories(
    const Markers& markers, const std::vector<Eigen::VectorXd>& displacements);

struct PhaseSpread {
  double frequency = 0;         // Hz, the dominant frequency of the mean trajectory
  double spread = 0;            // radians: the largest phase difference between two markers
  double amplitude_spread = 0;  // (max - min) / mean of the markers' amplitudes at that frequency
};

// The markers' phases at the dominant frequency (the largest peak of the DFT of the mean pulled-
// back trajectory projected on its principal direction, searched between 2 / duration and the
// Nyquist frequency). trajectories: as above, sampled every dt seconds.
PhaseSpread MarkerPhaseSpread(const std::vector<Eigen::MatrixXd>& trajectories, double dt);

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_MARKERS_H_
