#pragma once
// The robot library's kernels (robot/kernels/: joint frames, RNE, CRBA, the DH link transform), the very
// templates the generic double path of robot/dynamics.cpp runs, instantiated once over symbols instead of
// numbers, for one robot model. What is fixed by the robot's geometry is folded into the code: the twists
// (cos/sin of alpha, snapped to 0 and +-1 where they are that to 1e-12), link lengths and offsets, the joint
// types, gravity. What a variant of the same robot may change (masses, centres, inertias, drives: payload,
// mass_scale, locked wrist, friction) stays a read of the model at run time, except the inertial terms that
// are zero in the model the code is generated from: those are assumed zero, and `assumptions()` lists them,
// so that the code is used only for models where they are (codegen/generated_models.hpp,
// use_generated_dynamics).
//
// What is the generator's own: those folded frames and model reads, fdyn's factorization (L D L^T, tip
// first, balanced sums: see factor()), the pose products of fkine(), and the graph, scheduling and printing.
// The arithmetic is otherwise the generic kernels', operation for operation and in the same order, so
// generated and generic results agree to rounding (tests/codegen/generated_dynamics_test.cpp): the folds are
// exact, but the snapped twists, fdyn's factorization and the double path's 3x3 products (Eigen's order of
// sums, robot/kernels/vec3.hpp) round differently.
#include <array>
#include <string>
#include <vector>

#include "codegen/generator/expr_graph.hpp"
#include "robot/kernels/joint_frames.hpp"
#include "robot/model.hpp"

namespace blocksim::codegen {

// |x| at or below this is zero, and |x -+ 1| at or below it is +-1 (cos(pi/2) is 6e-17 in doubles).
inline constexpr double kSnap = 1e-12;

class SymbolicDynamics {
 public:
  explicit SymbolicDynamics(const robot::RobotModel& model);

  ExprGraph& graph() { return g_; }
  int joints() const { return n_; }
  // Symbols name[0] .. name[n-1] (function arguments).
  std::vector<Sym> arguments(const std::string& name);

  // tau = rne(q, qd, qdd): gravity and drive as the generic kernel's template flags; empty qd / qdd are zero.
  std::vector<Sym> rne(const std::vector<Sym>& q, const std::vector<Sym>& qd, const std::vector<Sym>& qdd,
                       bool gravity, bool drive);
  // M(q), column-major n x n.
  std::vector<Sym> inertia(const std::vector<Sym>& q);
  // qdd = M^-1 (tau - rne(q, qd, 0)) by M = L D L^T; `pivots` receives D, the Cholesky pivots before their
  // square roots (each must be > 0 and finite, else the model has no forward dynamics at q). It is
  // terms(), factor() and substitute() below, in one graph.
  std::vector<Sym> fdyn(const std::vector<Sym>& q, const std::vector<Sym>& qd, const std::vector<Sym>& tau,
                        std::vector<Sym>& pivots);

  // fdyn() in parts, for a model-based controller whose plant is the same model: terms() are M(q)
  // (column-major n x n, motor inertia on the diagonal) and h = rne(q, qd, 0) = C qd + g + F (drive friction
  // included); applied() the controller's torque M v + h; factor() M's L D L^T (its `pivots` as fdyn's);
  // substitute() the qdd = M^-1 (tau - h) of those. fdyn() is exactly these in one graph.
  struct Terms {
    std::vector<Sym> M, h;
  };
  struct Factors {
    std::vector<Sym> L;            // column-major n x n, joints tip first; strictly below the diagonal only
    std::vector<Sym> inv, pivots;  // 1 / D_j and D_j
  };
  Terms terms(const std::vector<Sym>& q, const std::vector<Sym>& qd);
  std::vector<Sym> applied(const Terms& t, const std::vector<Sym>& v);
  Factors factor(const std::vector<Sym>& M);
  std::vector<Sym> substitute(const Factors& f, const std::vector<Sym>& h, const std::vector<Sym>& tau);
  // What substitute() reads, as one list: h, L below the diagonal (by columns), 1 / D.
  std::vector<Sym> flatten(const std::vector<Sym>& h, const Factors& f) const;
  // substitute() over arguments name[0..] in place of flatten()'s list `like`, but for the entries that are
  // constants in `like`: those stay that constant. So it folds what fdyn() folds and computes the same
  // operations on the same values: the same qdd to the bit.
  std::vector<Sym> substitute_from(const std::string& name, const std::vector<Sym>& like,
                                   const std::vector<Sym>& tau);

  // World <- tool frame at q, column-major 4 x 4, as robot::fkine: base, the DH link transforms in the
  // model's convention (twists, lengths, offsets folded), tool. Base and tool stay reads of the model (a
  // reduced model moves its tool), except their last rows, taken as (0 0 0 1).
  std::vector<Sym> fkine(const std::vector<Sym>& q);

  // The model fields the generated code assumes zero ("m.jf[1].h[2]", ...).
  const std::vector<std::string>& assumptions() const { return zero_; }

 private:
  using V3 = robot::kernels::Vec3<Sym>;
  struct Mat3 {
    Sym e[3][3];
    const Sym& operator()(int r, int c) const { return e[r][c]; }
  };
  // One joint frame as the kernels read robot::JointFrame: constants folded, inertial data as reads of the
  // model.
  struct Frame {
    bool revolute = true;
    Sym ca, sa, a, fixed, cf, sf, offset;
    Sym m;
    V3 h;
    Mat3 Io;
    Sym jm_link, b_link, tc_pos_link, tc_neg_link;
  };

  Sym c(double v) { return {&g_, g_.constant(v)}; }
  Sym snapped(double v) {
    return c(std::abs(v) <= kSnap ? 0.0 : std::abs(std::abs(v) - 1) <= kSnap ? (v > 0 ? 1.0 : -1.0) : v);
  }
  Sym field(const std::string& name, double value, bool may_be_zeroed);
  void prepare(const std::vector<Sym>& q);
  std::vector<Sym> crba();
  Sym tree_sum(std::vector<Sym> terms);
  size_t tip_first(size_t i) const { return static_cast<size_t>(n_) - 1 - i; }

  struct DhRow {  // one row of the DH table, folded
    bool revolute = true;
    Sym a, ca, sa, d, theta, offset;
  };
  using Pose4 = std::array<Sym, 16>;  // column-major
  Pose4 product(const Pose4& A, const Pose4& B);
  Pose4 pose_field(const std::string& name);

  ExprGraph g_;
  int n_ = 0;
  bool standard_ = true;
  std::vector<DhRow> dh_;
  V3 gravity0_;
  std::vector<Frame> jf_;
  std::vector<std::string> zero_;
  // prepare(): cos/sin of each joint angle and each joint frame's origin in the previous one; the kernels'
  // scratch.
  robot::kernels::State<Sym> k_;
};

}  // namespace blocksim::codegen
