// Linear isotropic elasticity on one P1 (linear) tetrahedron: the 12x12 element stiffness K_e of
// METHOD.md section 2, and the strain-displacement and elasticity matrices it is made of.
//
// Degrees of freedom are node-major: (x0, y0, z0, x1, y1, z1, ..., z3), matching the nodal
// vector layout used everywhere in symmat (dof 3 n + c is component c of node n). Strains and
// stresses use Voigt order (xx, yy, zz, yz, xz, xy) with engineering shear strains
// (gamma_yz = 2 eps_yz), so the elastic energy density is eps^T C eps / 2.
#ifndef SYMMAT_FEM_ELEMENT_STIFFNESS_H_
#define SYMMAT_FEM_ELEMENT_STIFFNESS_H_

#include <Eigen/Core>

namespace symmat {

// The Lame parameters (lambda, mu) of Young's modulus E > 0 and Poisson ratio -1 < nu < 0.5
// (CHECK-fails outside that range).
Eigen::Vector2d LameParameters(double youngs_modulus, double poisson_ratio);

// The 6x6 isotropic elasticity matrix C with sigma = C eps (Voigt order above). youngs_modulus
// > 0 (stress units), -1 < poisson_ratio < 0.5.
Eigen::Matrix<double, 6, 6> IsotropicElasticity(double youngs_modulus, double poisson_ratio);

// The 6x12 strain-displacement matrix B of the tet with corners X (row i = x_i): eps = B u_e for
// the 12 nodal displacements u_e in node-major order. Units 1/length; constant over the tet.
Eigen::Matrix<double, 6, 12> StrainDisplacement(const Eigen::Matrix<double, 4, 3>& X);

// K_e = |vol| B^T C B for the tet with corners X, node-major dofs. Symmetric positive
// semi-definite with exactly the six rigid motions in its kernel. Units: stress x length
// (force / length). Evaluated in the closed form
// K_ab = vol (lambda g_a g_b^T + mu g_b g_a^T + mu (g_a . g_b) I), g = shape gradients.
Eigen::Matrix<double, 12, 12> ElementStiffness(const Eigen::Matrix<double, 4, 3>& X,
                                               double youngs_modulus, double poisson_ratio);

}  // namespace symmat

#endif  // SYMMAT_FEM_ELEMENT_STIFFNESS_H_
