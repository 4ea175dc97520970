// An independent double-precision SPH discretization of the paper's three cases, written from
// the paper's formulas (Sec. 2.2) and solved with GSL. It shares no code with solver/: it is the
// second opinion the cross-check compares the binary128 solver against.
#pragma once

#include <string>
#include <vector>

#include "solver/names.hpp"

namespace crosscheck {

// The paper's cases, named as everywhere (solver/names.hpp: names only, no numerics).
using Case = sph::HeatCase;
enum class Kernel { cubic, quartic };

const char* kernel_name(Kernel k);  // "cubic", "quartic"

// dW/dr of Eq. (20) (cubic, alpha = 2/3) or Eq. (22) (quartic, alpha = 1), d = 1, phi = r/h.
double kernel_derivative(Kernel kernel, double r, double h);

// Support radius in units of h: both splines vanish for phi >= 2.
constexpr double support_in_h = 2;

// The Brookshaw Laplacian (Eq. 9-10) on N_p + 1 uniform particles x_i = i/N_p of [0, 1], with
// volume m_j/rho_j = dx and smoothing length h = dx:
//   <psi''>_i = sum_j c_ij (psi_i - psi_j),  c_ij = 2 (m_j/rho_j) (dW/dr)(r_ij) / r_ij,
// since x_ij . grad_i W_ij = r_ij dW/dr. Row i of the matrix is diag_i = sum_j c_ij and
// A_ij = -c_ij. Rows are kept for every particle (0 .. N_p); the boundary rows are unused.
// Throws std::logic_error if a neighbour farther than the nearest one gets a non-zero weight:
// the reduction to a tridiagonal matrix is checked, not assumed.
struct Tridiagonal {
    std::vector<double> below;  // A(i, i-1), index i (entry 0 unused)
    std::vector<double> diag;   // A(i, i)
    std::vector<double> above;  // A(i, i+1), index i (entry N_p unused)
};
Tridiagonal brookshaw_matrix(Kernel kernel, int np);

// psi at x_0 .. x_Np: cases I and II steady (Psi'' = f, Dirichlet), case III Crank-Nicolson
// (Eq. 17, lambda = 1, dt = h) marched N_p steps to t = 1. Every solve is gsl_linalg_solve_tridiag.
// refine = false: plain double (one GSL solve per system, right-hand sides in double).
// refine = true: right-hand sides accumulated in twice the working precision and two rounds of
// iterative refinement per solve (still double arithmetic and GSL solves; see the .cpp).
std::vector<double> solve_field(Case c, Kernel kernel, int np, bool refine);

// Analytical values computed with GSL special functions and quadrature (Sec. 2.1).
double exact_mid(Case c);   // Psi(1/2) (at t = 1 for case III)
double exact_mean(Case c);  // Psi_mean = integral of Psi over [0, 1] (gsl_integration_qag)

// Composite trapezoid rule over (x_i, y_i) via gsl_interp_linear + gsl_interp_eval_integ.
double trapezoid_gsl(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace crosscheck
