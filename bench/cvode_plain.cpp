// cvode_plain: the stiff problems of diagrams/stiff/ solved by SUNDIALS CVODE called directly, the baseline
// that blocksim's `solver: {method: bdf}` is measured against (scripts/stiff_bench.sh). CVODE is set up as a
// plain C++ user would and as blocksim's bdf does under `jacobian: dq`: BDF, Newton iteration, the dense
// direct linear solver, no Jacobian function (CVODE's difference quotients, one derivative evaluation per
// state), the scalar
// tolerances of each diagram, and no other option changed except the step limit (the default 500 ends ROBER
// early).
//
// Prints one line per problem:
//   problem n steps rhs rhs_dq jacs etf nni ncf solve_ms scd wnorm
// rhs: the right-hand side evaluations CVODE made itself; rhs_dq: those its difference-quotient Jacobian
// made; jacs: Jacobian evaluations; etf: error-test failures; nni / ncf: nonlinear iterations / convergence
// failures; solve_ms: the best of --repeats solves, wall clock from CVodeCreate to the return of CVode at
// t_end (the context, the reference and printing outside); scd: correct digits, -log10 max_i |y_i -
// ref_i| / |ref_i|; wnorm: max_i |y_i - ref_i| / (rtol |ref_i| + atol), the tests' weighted error.
// Usage: cvode_plain [--repeats N] [--only NAME]
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace {

using Rhs = void (*)(const double* y, double* ydot);

struct Problem {
  const char* name;
  Rhs rhs;
  std::vector<double> y0;
  double t_end, rtol, atol;
  std::vector<double> reference;  // y(t_end)
};

// ROBER, HIRES and VDPOL as the Test Set for IVP Solvers (University of Bari, Mazzia & Magherini) writes them
// in src/problems/{rober,hires,vdpol}.f; the same equations as diagrams/stiff/*.yaml.
void rober(const double* y, double* f) {
  f[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
  f[2] = 3e7 * y[1] * y[1];
  f[1] = -f[0] - f[2];
}

void hires(const double* y, double* f) {
  f[0] = -1.71 * y[0] + 0.43 * y[1] + 8.32 * y[2] + 0.0007;
  f[1] = 1.71 * y[0] - 8.75 * y[1];
  f[2] = -10.03 * y[2] + 0.43 * y[3] + 0.035 * y[4];
  f[3] = 8.32 * y[1] + 1.71 * y[2] - 1.12 * y[3];
  f[4] = -1.745 * y[4] + 0.43 * y[5] + 0.43 * y[6];
  f[5] = -280.0 * y[5] * y[7] + 0.69 * y[3] + 1.71 * y[4] - 0.43 * y[5] + 0.69 * y[6];
  f[6] = 280.0 * y[5] * y[7] - 1.81 * y[6];
  f[7] = -f[6];
}

void vdpol(const double* y, double* f) {
  f[0] = y[1];
  f[1] = ((1.0 - y[0] * y[0]) * y[1] - y[0]) / 1e-6;
}

// The heated rod of diagrams/stiff/heat_rod_50.yaml: x_j' = (x_(j-1) - 2 x_j + x_(j+1)) / h^2, h = 1/51, with
// the end values x_0 = 1 and x_51 = 0; the same arithmetic, in the same order, as the diagram's blocks.
constexpr int kRod = 50;
constexpr double kRodK = (kRod + 1.0) * (kRod + 1.0);

void heat_rod(const double* y, double* f) {
  for (int i = 0; i < kRod; ++i) {
    const double left = i > 0 ? y[i - 1] : 1.0;
    const double right = i < kRod - 1 ? y[i + 1] : 0.0;
    f[i] = kRodK * (left + right - 2 * y[i]);
  }
}

// The rod's exact solution: x(t) = x_ss + sum_k v_k exp(lambda_k t) (v_k . (x0 - x_ss)), x0 = 0, with the
// steady state x_ss,j = 1 - j/51 and the eigenpairs of tridiag(1, -2, 1): v_k,j = sqrt(2/51) sin(j k pi/51),
// lambda_k = -(4/h^2) sin^2(k pi/102).
std::vector<double> heat_rod_exact(double t) {
  const double m = kRod + 1.0;
  std::vector<double> ss(kRod), x(kRod);
  for (int j = 1; j <= kRod; ++j) ss[j - 1] = 1.0 - j / m;
  x = ss;
  for (int k = 1; k <= kRod; ++k) {
    const double lambda = -4 * kRodK * std::pow(std::sin(k * std::numbers::pi / (2 * m)), 2);
    double c = 0;
    for (int j = 1; j <= kRod; ++j)
      c += std::sqrt(2 / m) * std::sin(j * k * std::numbers::pi / m) * (0.0 - ss[j - 1]);
    const double w = c * std::exp(lambda * t);
    for (int j = 1; j <= kRod; ++j) x[j - 1] += w * std::sqrt(2 / m) * std::sin(j * k * std::numbers::pi / m);
  }
  return x;
}

std::vector<Problem> problems() {
  return {
      // Reference values: the test set's `solut` subroutines (rober.f, hires.f, vdpol.f: RADAU/RADAU5 at
      // rtol = atol = h0 = 1.1e-18 in extended precision), as diagrams/stiff/*.yaml quote them.
      {"rober",
       rober,
       {1.0, 0.0, 0.0},
       1e11,
       1e-8,
       1e-14,
       {0.2083340149701255e-07, 0.8333360770334713e-13, 0.9999999791665050e+00}},
      {"hires",
       hires,
       {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0057},
       321.8122,
       1e-8,
       1e-12,
       {0.7371312573325668e-3, 0.1442485726316185e-3, 0.5888729740967575e-4, 0.1175651343283149e-2,
        0.2386356198831331e-2, 0.6238968252742796e-2, 0.2849998395185769e-2, 0.2850001604814231e-2}},
      {"vdpol", vdpol, {2.0, 0.0}, 2.0, 1e-8, 1e-8, {0.1706167732170483e+01, -0.8928097010247975e+00}},
      {"heat_rod_50", heat_rod, std::vector<double>(kRod, 0.0), 0.1, 1e-8, 1e-10, heat_rod_exact(0.1)},
  };
}

int cvode_rhs(double /*t*/, N_Vector y, N_Vector ydot, void* user) {
  static_cast<const Problem*>(user)->rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

struct Stats {
  long steps = 0, rhs = 0, rhs_dq = 0, jacs = 0, etf = 0, nni = 0, ncf = 0;
};

void check(int flag, const char* what) {
  if (flag < 0) {
    std::fprintf(stderr, "cvode_plain: %s failed with flag %d\n", what, flag);
    std::exit(1);
  }
}

// One solve from t = 0 to t_end; returns its wall time in seconds and fills y and the counters.
double solve(const Problem& p, SUNContext ctx, std::vector<double>& y, Stats& s) {
  const auto n = static_cast<sunindextype>(p.y0.size());
  N_Vector v = N_VNew_Serial(n, ctx);
  std::copy(p.y0.begin(), p.y0.end(), N_VGetArrayPointer(v));
  const auto start = std::chrono::steady_clock::now();
  void* mem = CVodeCreate(CV_BDF, ctx);
  check(CVodeInit(mem, cvode_rhs, 0.0, v), "CVodeInit");
  check(CVodeSetUserData(mem, const_cast<Problem*>(&p)), "CVodeSetUserData");
  check(CVodeSStolerances(mem, p.rtol, p.atol), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(mem, 1000000), "CVodeSetMaxNumSteps");
  SUNMatrix a = SUNDenseMatrix(n, n, ctx);
  SUNLinearSolver ls = SUNLinSol_Dense(v, a, ctx);
  check(CVodeSetLinearSolver(mem, ls, a), "CVodeSetLinearSolver");
  double t = 0;
  check(CVode(mem, p.t_end, v, &t, CV_NORMAL), "CVode");
  const auto stop = std::chrono::steady_clock::now();
  y.assign(N_VGetArrayPointer(v), N_VGetArrayPointer(v) + n);
  CVodeGetNumSteps(mem, &s.steps);
  CVodeGetNumRhsEvals(mem, &s.rhs);
  CVodeGetNumLinRhsEvals(mem, &s.rhs_dq);
  CVodeGetNumJacEvals(mem, &s.jacs);
  CVodeGetNumErrTestFails(mem, &s.etf);
  CVodeGetNumNonlinSolvIters(mem, &s.nni);
  CVodeGetNumNonlinSolvConvFails(mem, &s.ncf);
  CVodeFree(&mem);
  SUNLinSolFree(ls);
  SUNMatDestroy(a);
  N_VDestroy(v);
  return std::chrono::duration<double>(stop - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 20;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) {
      only = argv[++i];
    } else {
      std::fprintf(stderr, "usage: cvode_plain [--repeats N] [--only NAME]\n");
      return 2;
    }
  }
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) {
    std::fprintf(stderr, "cvode_plain: SUNContext_Create failed\n");
    return 1;
  }
  std::printf("%-12s %3s %6s %7s %7s %5s %4s %6s %4s %10s %6s %9s\n", "problem", "n", "steps", "rhs",
              "rhs_dq", "jacs", "etf", "nni", "ncf", "solve_ms", "scd", "wnorm");
  for (const Problem& p : problems()) {
    if (!only.empty() && only != p.name) continue;
    std::vector<double> y;
    Stats s;
    double best = INFINITY;
    for (int r = 0; r < repeats; ++r) best = std::min(best, solve(p, ctx, y, s));
    double rel = 0, wnorm = 0;
    for (size_t i = 0; i < y.size(); ++i) {
      const double err = std::abs(y[i] - p.reference[i]);
      rel = std::max(rel, err / std::abs(p.reference[i]));
      wnorm = std::max(wnorm, err / (p.rtol * std::abs(p.reference[i]) + p.atol));
    }
    std::printf("%-12s %3zu %6ld %7ld %7ld %5ld %4ld %6ld %4ld %10.3f %6.2f %9.3g\n", p.name, y.size(),
                s.steps, s.rhs, s.rhs_dq, s.jacs, s.etf, s.nni, s.ncf, best * 1e3, -std::log10(rel), wnorm);
  }
  SUNContext_Free(&ctx);
  return 0;
}
