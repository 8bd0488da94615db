// The lowest natural frequencies of the scaled model, K(s) phi = omega^2 M(r) phi on the free
// dofs: the acceptance check that a mass scale r keeps the vibration of the object (METHOD.md
// section 7; a mass step that shifts the frequencies changes the physics, not only its symmetry).
//
// Shift-invert Lanczos (Spectra) on M^{1/2} K^{-1} M^{1/2}, whose largest eigenvalues are
// 1 / omega^2 of the lowest modes: one sparse factorization of K(s), then one solve per Lanczos
// step.
#ifndef SYMMAT_DYNAMICS_EIGENFREQUENCIES_H_
#define SYMMAT_DYNAMICS_EIGENFREQUENCIES_H_

#include <string>

#include <Eigen/Core>

#include "symmat/fem/stiffness_assembler.h"

namespace symmat {

// The count lowest angular frequencies omega (rad/s, increasing) of K(s) with the free-dof
// masses dof_mass (num_free entries, > 0). s: #T scales. False with a message when K(s) is not
// positive definite or Lanczos does not converge. 1 <= count < num_free.
bool LowestEigenfrequencies(const StiffnessAssembler& assembler, const Eigen::VectorXd& s,
                            const Eigen::VectorXd& dof_mass, int count, Eigen::VectorXd* omega,
                            std::string* error);

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_EIGENFREQUENCIES_H_
