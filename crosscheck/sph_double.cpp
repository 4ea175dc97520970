#include "sph_double.hpp"

#include <cmath>
#include <stdexcept>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_sf_exp.h>
#include <gsl/gsl_sf_trig.h>
#include <gsl/gsl_vector.h>

namespace crosscheck {

const char* kernel_name(Kernel k) { return k == Kernel::cubic ? "cubic" : "quartic"; }

double kernel_derivative(Kernel kernel, double r, double h) {
    const double phi = r / h;
    const double scale = 1 / (h * h);  // alpha_{w,d} / h^{d+1}, d = 1 (alpha applied below)
    if (kernel == Kernel::cubic) {
        const double alpha = 2.0 / 3.0;  // Eq. (20), alpha_{w,1} = 2/3
        if (phi < 1) return alpha * scale * (-3 * phi + 9.0 / 4.0 * phi * phi);
        if (phi < 2) return alpha * scale * (-3.0 / 4.0 * (2 - phi) * (2 - phi));
        return 0;
    }
    const double alpha = 1;  // Eq. (22), alpha_{w,1} = 1
    if (phi < 2)
        return alpha * scale * (-9.0 / 4.0 * phi + 19.0 / 8.0 * phi * phi - 5.0 / 8.0 * phi * phi * phi);
    return 0;
}

Tridiagonal brookshaw_matrix(Kernel kernel, int np) {
    const double dx = 1.0 / np;
    const double h = dx;        // k = 1: the smoothing length is the particle spacing
    const double volume = dx;   // m_j / rho_j
    const int n = np + 1;
    Tridiagonal a{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    // Neighbour search over an index window one particle wider than the support, so that the
    // particles at exactly r = 2h are summed too (their weight must come out zero).
    const int window = static_cast<int>(std::ceil(support_in_h * h / dx)) + 1;
    for (int i = 0; i < n; ++i) {
        const double xi = i * dx;
        for (int j = std::max(0, i - window); j <= std::min(np, i + window); ++j) {
            if (j == i) continue;
            const double r = std::fabs(xi - j * dx);
            const double c = 2 * volume * kernel_derivative(kernel, r, h) / r;  // Eq. (9)-(10)
            if (c == 0) continue;
            a.diag[i] += c;
            if (j == i - 1)
                a.below[i] = -c;
            else if (j == i + 1)
                a.above[i] = -c;
            else
                throw std::logic_error(std::string("the ") + kernel_name(kernel) +
                                       " kernel sum couples particles " + std::to_string(i) + " and " +
                                       std::to_string(j) + ": the matrix is not tridiagonal");
        }
    }
    return a;
}

namespace {

void check_gsl(int status, const char* what) {
    if (status != GSL_SUCCESS) throw std::runtime_error(std::string(what) + ": " + gsl_strerror(status));
}

double source(Case c, double x) {
    if (c == Case::I) return gsl_sf_exp(x);                         // Eq. (3)
    if (c == Case::II) return -M_PI * M_PI * gsl_sf_sin(M_PI * x);  // Eq. (4)
    return 0;                                                       // Eq. (5)
}

// Dirichlet values (Sec. 2.1).
double boundary(Case c, double x) {
    if (c == Case::I) return gsl_sf_exp(x);
    return 0;  // sin(0) = sin(pi) = 0
}

// A sum of products accumulated in twice the working precision with error-free transformations
// (TwoSum, and TwoProduct by fma: Ogita, Rump, Oishi 2005, "Dot2"). Double arithmetic only.
struct Accumulator {
    double hi = 0, lo = 0;
    void add_product(double a, double b) {
        const double p = a * b;
        const double pe = std::fma(a, b, -p);
        const double s = hi + p;
        const double z = s - hi;
        lo += (hi - (s - z)) + (p - z) + pe;
        hi = s;
    }
    void add(double a) { add_product(a, 1.0); }
    double value() const { return hi + lo; }
};

// T x = b for the tridiagonal T of an interior system (diag[k], above[k] = T(k, k+1),
// below[k] = T(k+1, k)) with gsl_linalg_solve_tridiag. With `refine`, two rounds of iterative
// refinement follow, their residual b - T x formed by Accumulator from b = b_hi + b_lo: the
// elimination's round-off, which grows like cond(T) eps ~ N_p^2 eps for the Poisson matrix, is
// removed and x becomes the double nearest the solution of the double system, up to a few ulp.
void solve_tridiagonal(const std::vector<double>& diag, const std::vector<double>& above,
                       const std::vector<double>& below, const std::vector<double>& b_hi,
                       const std::vector<double>& b_lo, std::vector<double>& x, bool refine) {
    const std::size_t m = diag.size();
    std::vector<double> rhs(m), delta(m);
    for (std::size_t k = 0; k < m; ++k) rhs[k] = b_hi[k] + b_lo[k];
    auto solve = [&](std::vector<double>& r, std::vector<double>& out) {
        const gsl_vector_const_view d = gsl_vector_const_view_array(diag.data(), m);
        const gsl_vector_const_view e = gsl_vector_const_view_array(above.data(), m - 1);
        const gsl_vector_const_view f = gsl_vector_const_view_array(below.data(), m - 1);
        const gsl_vector_const_view b = gsl_vector_const_view_array(r.data(), m);
        gsl_vector_view xv = gsl_vector_view_array(out.data(), m);
        check_gsl(gsl_linalg_solve_tridiag(&d.vector, &e.vector, &f.vector, &b.vector, &xv.vector),
                  "gsl_linalg_solve_tridiag");
    };
    x.assign(m, 0.0);
    solve(rhs, x);
    if (!refine) return;
    for (int round = 0; round < 2; ++round) {
        for (std::size_t k = 0; k < m; ++k) {
            Accumulator r;
            r.add(b_hi[k]);
            r.add(b_lo[k]);
            if (k > 0) r.add_product(-below[k - 1], x[k - 1]);
            r.add_product(-diag[k], x[k]);
            if (k + 1 < m) r.add_product(-above[k], x[k + 1]);
            rhs[k] = r.value();
        }
        solve(rhs, delta);
        for (std::size_t k = 0; k < m; ++k) x[k] += delta[k];
    }
}

}  // namespace

std::vector<double> solve_field(Case c, Kernel kernel, int np, bool refine) {
    if (np < 4) throw std::invalid_argument("solve_field needs N_p >= 4");
    const Tridiagonal a = brookshaw_matrix(kernel, np);
    const double dx = 1.0 / np;
    const std::size_t m = static_cast<std::size_t>(np - 1);  // interior unknowns 1 .. N_p-1
    std::vector<double> psi(np + 1);
    psi[0] = boundary(c, 0);
    psi[np] = boundary(c, 1);
    std::vector<double> diag(m), above(m - 1), below(m - 1), b_hi(m), b_lo(m, 0.0), x;

    if (c != Case::III) {
        // sum_j A_ij psi_j = f_i; the known boundary values move to the right-hand side.
        for (std::size_t k = 0; k < m; ++k) {
            const int i = static_cast<int>(k) + 1;
            diag[k] = a.diag[i];
            if (k + 1 < m) above[k] = a.above[i], below[k] = a.below[i + 1];
            Accumulator b;
            b.add(source(c, i * dx));
            if (i == 1) b.add_product(-a.below[1], psi[0]);
            if (i == np - 1) b.add_product(-a.above[np - 1], psi[np]);
            b_hi[k] = b.hi;
            b_lo[k] = refine ? b.lo : 0.0;
        }
        solve_tridiagonal(diag, above, below, b_hi, b_lo, x, refine);
        for (std::size_t k = 0; k < m; ++k) psi[k + 1] = x[k];
        return psi;
    }

    // Case III, Eq. (17): (psi^{n+1} - psi^n)/dt = (A psi^n + A psi^{n+1})/2, i.e.
    // (I - dt/2 A) psi^{n+1} = (I + dt/2 A) psi^n, with dt = h = dx and N_p steps to t = 1.
    // The boundary values are zero at every time, so they add nothing to either side.
    const double dt = dx;
    const double half = dt / 2;
    for (std::size_t k = 0; k < m; ++k) {
        const int i = static_cast<int>(k) + 1;
        diag[k] = 1 - half * a.diag[i];
        if (k + 1 < m) above[k] = -half * a.above[i], below[k] = -half * a.below[i + 1];
    }
    for (int i = 1; i < np; ++i) psi[i] = gsl_sf_sin(M_PI * (i * dx));  // Psi(x, 0) = sin(pi x)
    for (int step = 0; step < np; ++step) {
        for (std::size_t k = 0; k < m; ++k) {
            const int i = static_cast<int>(k) + 1;
            if (refine) {
                Accumulator b;
                b.add(psi[i]);
                b.add_product(half * a.below[i], psi[i - 1]);
                b.add_product(half * a.diag[i], psi[i]);
                b.add_product(half * a.above[i], psi[i + 1]);
                b_hi[k] = b.hi;
                b_lo[k] = b.lo;
            } else {
                b_hi[k] = psi[i] + half * (a.below[i] * psi[i - 1] + a.diag[i] * psi[i] + a.above[i] * psi[i + 1]);
            }
        }
        solve_tridiagonal(diag, above, below, b_hi, b_lo, x, refine);
        for (std::size_t k = 0; k < m; ++k) psi[k + 1] = x[k];
    }
    return psi;
}

namespace {

struct PsiParams {
    Case c;
};

double psi_exact(double x, void* params) {
    const Case c = static_cast<PsiParams*>(params)->c;
    if (c == Case::I) return gsl_sf_exp(x);                               // Psi = e^x
    if (c == Case::II) return gsl_sf_sin(M_PI * x);                       // Psi = sin(pi x)
    return gsl_sf_sin(M_PI * x) * gsl_sf_exp(-M_PI * M_PI);               // Psi(x, 1)
}

}  // namespace

double exact_mid(Case c) {
    PsiParams p{c};
    return psi_exact(0.5, &p);
}

double exact_mean(Case c) {
    PsiParams p{c};
    gsl_function f;
    f.function = &psi_exact;
    f.params = &p;
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(100);
    if (!w) throw std::runtime_error("gsl_integration_workspace_alloc failed");
    double result = 0, abserr = 0;
    // epsrel 1e-13 is a request GSL accepts (it refuses < 50 eps); the 61-point Gauss-Kronrod
    // rule on these entire functions is exact to round-off in one panel.
    const int status = gsl_integration_qag(&f, 0, 1, 0, 1e-13, 100, GSL_INTEG_GAUSS61, w, &result, &abserr);
    gsl_integration_workspace_free(w);
    check_gsl(status, "gsl_integration_qag");
    return result;  // L = 1: the mean is the integral
}

double trapezoid_gsl(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("trapezoid_gsl: bad sizes");
    gsl_interp* interp = gsl_interp_alloc(gsl_interp_linear, x.size());
    gsl_interp_accel* acc = gsl_interp_accel_alloc();
    if (!interp || !acc) throw std::runtime_error("gsl_interp_alloc failed");
    double result = 0;
    int status = gsl_interp_init(interp, x.data(), y.data(), x.size());
    if (status == GSL_SUCCESS)
        status = gsl_interp_eval_integ_e(interp, x.data(), y.data(), x.front(), x.back(), acc, &result);
    gsl_interp_accel_free(acc);
    gsl_interp_free(interp);
    check_gsl(status, "gsl_interp_eval_integ");
    return result / (x.back() - x.front());  // mean over [0, L]
}

}  // namespace crosscheck
