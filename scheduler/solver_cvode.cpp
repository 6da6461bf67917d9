// bdf and adams: SUNDIALS CVODE (Hindmarsh et al.), one internal step per Solver::step, with the stop time
// set to what the Engine must land on, Newton iteration with a dense direct linear solver, and CVODE's own
// interpolant for event location and log rows. The Jacobian is the Engine's, assembled from the blocks'
// partials, where every block on a path from a state to a derivative provides them (Engine::set_up_jacobian);
// otherwise CVODE builds it by difference quotients over the Engine's derivative function (the one every
// solver calls), one evaluation per state.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "scheduler/engine.hpp"
#include "scheduler/solver.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {

class Cvode final : public Solver {
 public:
  Cvode(Engine& e, int method) : e_(e), n_(e.nx()), method_(method) {
    if (n_ == 0) return;  // nothing to integrate: the step loop never steps (it jumps between stops)
    bad_x_.reserve(static_cast<size_t>(n_));  // so that keeping a failed point never allocates in a step
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("CVODE: no SUNDIALS context");
    y_ = N_VNew_Serial(n_, ctx_);
    dky_ = N_VNew_Serial(n_, ctx_);
    atol_ = N_VNew_Serial(n_, ctx_);
    std::copy(e.x(), e.x() + n_, N_VGetArrayPointer(y_));
    std::copy(e.atol().begin(), e.atol().end(), N_VGetArrayPointer(atol_));
    mem_ = CVodeCreate(method, ctx_);
    const SolverSpec& s = e.spec();
    check(CVodeInit(mem_, rhs, e.t(), y_), "CVodeInit");
    check(CVodeSetErrHandlerFn(mem_, on_error, this), "CVodeSetErrHandlerFn");
    check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
    check(CVodeSVtolerances(mem_, s.rtol, atol_), "CVodeSVtolerances");
    A_ = SUNDenseMatrix(n_, n_, ctx_);
    ls_ = SUNLinSol_Dense(y_, A_, ctx_);
    check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
    block_jacobian_ = e.set_up_jacobian(why_dq_);
    if (block_jacobian_) check(CVodeSetJacFn(mem_, jac), "CVodeSetJacFn");
    if (s.max_order > 0) check(CVodeSetMaxOrd(mem_, s.max_order), "CVodeSetMaxOrd");
    if (s.max_step > 0) check(CVodeSetMaxStep(mem_, s.max_step), "CVodeSetMaxStep");
    if (s.initial_step > 0) check(CVodeSetInitStep(mem_, s.initial_step), "CVodeSetInitStep");
  }
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;
  ~Cvode() override {
    if (mem_ != nullptr) CVodeFree(&mem_);
    if (ls_ != nullptr) SUNLinSolFree(ls_);
    if (A_ != nullptr) SUNMatDestroy(A_);
    for (N_Vector v : {y_, dky_, atol_}) {
      if (v != nullptr) N_VDestroy(v);
    }
    if (ctx_ != nullptr) SUNContext_Free(&ctx_);
  }

  // CVODE forgets its history (order 1, a new first step): after an event or a breakpoint the solution's
  // derivatives jump, and a multistep method must not difference across that.
  void restart() override {
    if (n_ == 0) return;
    add(totals_, counters());
    std::copy(e_.x(), e_.x() + n_, N_VGetArrayPointer(y_));
    check(CVodeReInit(mem_, e_.t(), y_), "CVodeReInit");
    bad_x_.clear();
    stop_ = std::numeric_limits<double>::quiet_NaN();
  }

  double step(double stop) override {
    if (!(stop == stop_)) {
      check(CVodeSetStopTime(mem_, stop), "CVodeSetStopTime");
      stop_ = stop;
    }
    const double t0 = e_.t();
    double t = t0;
    message_[0] = '\0';
    const int flag = CVode(mem_, stop, y_, &t, CV_ONE_STEP);
    if (flag < 0) {
      fail(flag);
      return std::numeric_limits<double>::quiet_NaN();
    }
    // CVODE only warns when its step no longer moves t (and goes on): near a singularity its steps shrink
    // without end, and the run would never finish.
    if (!(t > t0) && flag != CV_TSTOP_RETURN) {
      if (fail_on_nonfinite(t0)) return std::numeric_limits<double>::quiet_NaN();
      const std::string name = method_ == CV_BDF ? "bdf" : "adams";
      e_.fail(name + " at t=" + format_number(t0) +
                  ": step size underflow (the step no longer moves t); the solution is not smooth there (a "
                  "singularity, or a block's output that stops being defined: check the blocks' inputs near "
                  "that time)",
              "");
      return std::numeric_limits<double>::quiet_NaN();
    }
    std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, e_.x());
    // A step that time can no longer resolve: CVODE would go on warning "t + h = t" for ever.
    double h = 0;
    CVodeGetLastStep(mem_, &h);
    if (std::abs(h) <= 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t))) {
      if (fail_on_nonfinite(t)) return std::numeric_limits<double>::quiet_NaN();
      e_.fail(std::string(method_ == CV_BDF ? "bdf" : "adams") +
                  ": step size underflow at t=" + format_number(t) + " (h=" + format_number(h) +
                  "): the solution blows up there (a finite-time singularity), or the diagram is "
                  "discontinuous without a zero crossing to locate it",
              "");
      return std::numeric_limits<double>::quiet_NaN();
    }
    // Landed on the stop time: return it exactly, so that the Engine's sample hits and breakpoints match.
    return (flag == CV_TSTOP_RETURN || t >= stop - e_.tol()) ? stop : t;
  }

  void interpolate(double t, double* x) override {
    if (n_ == 0) return;
    check(CVodeGetDky(mem_, t, 0, dky_), "CVodeGetDky");
    std::copy(N_VGetArrayPointer(dky_), N_VGetArrayPointer(dky_) + n_, x);
  }

  void add_stats(SolverStats& stats) const override {
    add(stats, totals_);
    add(stats, counters());
    if (n_ == 0) return;
    stats.jacobian = block_jacobian_ ? "blocks" : "difference_quotients";
    stats.jacobian_note = why_dq_;
  }

 private:
  // The Engine's derivative function; a non-finite derivative is a recoverable failure (CVODE retries with a
  // smaller step, and reports repeated ones as a failure the Engine names). So is a non-finite state: a
  // Newton iterate that overflowed near a blow-up can still give finite derivatives, and CVODE, whose
  // convergence and error tests compare NaN norms, then retries at the same t without end.
  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* self) {
    auto& c = *static_cast<Cvode*>(self);
    double* dx = N_VGetArrayPointer(ydot);
    const double* x = N_VGetArrayPointer(y);
    c.e_.eval(t, x, dx, true);
    for (int i = 0; i < c.n_; ++i) {
      if (!std::isfinite(dx[i]) || !std::isfinite(x[i])) {
        c.bad_t_ = t;
        c.bad_x_.assign(x, x + c.n_);
        return 1;
      }
    }
    return 0;
  }

  // The Engine's Jacobian into CVODE's dense (column-major, n x n) matrix. A non-finite entry (a product's
  // zero divisor) is a recoverable failure, as in rhs: CVODE retries with a smaller step.
  static int jac(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* self, N_Vector /*tmp1*/,
                 N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
    auto& c = *static_cast<Cvode*>(self);
    double* a = SUNDenseMatrix_Data(J);
    c.e_.jacobian(t, N_VGetArrayPointer(y), a);
    const auto size = static_cast<size_t>(c.n_) * static_cast<size_t>(c.n_);
    for (size_t k = 0; k < size; ++k) {
      if (!std::isfinite(a[k])) return 1;
    }
    return 0;
  }

  // CVODE reports its errors here instead of printing them; the Engine's message says what to change.
  static void on_error(int /*code*/, const char* /*module*/, const char* /*function*/, char* msg,
                       void* self) {
    auto& c = *static_cast<Cvode*>(self);
    std::strncpy(c.message_, msg, sizeof(c.message_) - 1);
    c.message_[sizeof(c.message_) - 1] = '\0';
  }

  // When CVODE met non-finite states or derivatives where it got stuck at t (its failed attempts there, in
  // this step or the ones before that hardly moved t): evaluates that point again so that the Engine's
  // failure names the block that produced them, and says so.
  bool fail_on_nonfinite(double t) {
    if (bad_x_.empty() || !(std::abs(bad_t_ - t) <= 1e-6 * std::max(1.0, std::abs(t)))) return false;
    std::vector<double> dx(static_cast<size_t>(n_));
    e_.eval(bad_t_, bad_x_.data(), dx.data(), true);
    e_.fail_nonfinite(bad_t_);
    return true;
  }

  void fail(int flag) {
    const std::string name = method_ == CV_BDF ? "bdf" : "adams";
    // Recoverable derivative failures that ran the step down to nothing end as a convergence or error-test
    // failure, but the cause is the Inf or NaN: evaluate that point again so that the Engine names the block.
    double t = e_.t();
    CVodeGetCurrentTime(mem_, &t);
    if ((flag == CV_CONV_FAILURE || flag == CV_ERR_FAILURE) && fail_on_nonfinite(t)) return;
    std::string what, change;
    switch (flag) {
      case CV_CONV_FAILURE:
        what = "the Newton iteration did not converge, even at the smallest step";
        change =
            "the diagram is discontinuous there without a zero crossing to locate it, or its "
            "derivatives jump; declare the switch as an event (relay, switch, saturation), loosen "
            "rtol/atol, or set solver.max_step";
        break;
      case CV_ERR_FAILURE:
        what = "the error test failed repeatedly, even at the smallest step";
        change =
            "the solution is not smooth there (an unlocated discontinuity, a singularity); check the "
            "blocks' inputs near that time, or loosen rtol/atol";
        break;
      case CV_RHSFUNC_FAIL:
      case CV_REPTD_RHSFUNC_ERR:
      case CV_UNREC_RHSFUNC_ERR:
      case CV_FIRST_RHSFUNC_ERR:
        e_.fail_nonfinite(t);
        return;
      case CV_TOO_CLOSE:
        what = "the stop time is too close to the start";
        change = "check t_end and the sample times";
        break;
      default:
        what = std::string("CVODE failed (") + CVodeGetReturnFlagName(flag) + ")";
        change = "check the solver settings";
    }
    std::string msg = name + " at t=" + format_number(t) + ": " + what;
    if (message_[0] != '\0') msg += " (CVODE: " + std::string(message_) + ")";
    e_.fail(msg + "; " + change, "");
  }

  // CVODE's counters since the last CVodeReInit (which resets them).
  SolverStats counters() const {
    SolverStats now;
    if (mem_ == nullptr) return now;
    long v = 0;
    CVodeGetNumErrTestFails(mem_, &v), now.rejected = v;
    CVodeGetNumJacEvals(mem_, &v), now.jacobians = v;
    CVodeGetNumLinRhsEvals(mem_, &v), now.dq_evaluations = v;
    CVodeGetNumNonlinSolvIters(mem_, &v), now.nonlinear_iterations = v;
    CVodeGetNumNonlinSolvConvFails(mem_, &v), now.nonlinear_failures = v;
    return now;
  }
  static void add(SolverStats& to, const SolverStats& from) {
    to.rejected += from.rejected;
    to.jacobians += from.jacobians;
    to.dq_evaluations += from.dq_evaluations;
    to.nonlinear_iterations += from.nonlinear_iterations;
    to.nonlinear_failures += from.nonlinear_failures;
  }

  void check(int flag, const char* call) const {
    if (flag < 0)
      throw std::runtime_error(std::string("CVODE: ") + call + " failed (" + CVodeGetReturnFlagName(flag) +
                               ")");
  }

  Engine& e_;
  int n_;
  int method_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, dky_ = nullptr, atol_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  void* mem_ = nullptr;
  bool block_jacobian_ = false;  // the Engine's Jacobian from the blocks' partials; else difference quotients
  std::string why_dq_;           // why not the blocks'
  double stop_ = std::numeric_limits<double>::quiet_NaN();
  SolverStats totals_;  // the counters of the runs' earlier stretches, before each CVodeReInit
  char message_[512] = {};
  // The last point whose states or derivatives were not finite (empty: none since the start).
  double bad_t_ = 0;
  std::vector<double> bad_x_;
};

}  // namespace

std::unique_ptr<Solver> make_bdf(Engine& engine) {
  return std::make_unique<Cvode>(engine, CV_BDF);
}
std::unique_ptr<Solver> make_adams(Engine& engine) {
  return std::make_unique<Cvode>(engine, CV_ADAMS);
}

}  // namespace blocksim
