// Robots: blocksim.robot("puma560") as the Robotics Toolbox for Python names things (fkine, ikine, jacob0,
// rne, inertia, coriolis, gravload, fdyn/accel), each over one state (1-D arrays) or a batch (N x n: N
// results), with the GIL released while a batch runs. The model is looked up and loaded as `blocksim robot`
// does it (apps/cmd_robot.cpp) and uses the build's generated dynamics where it has them.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "codegen/generated_models.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"
#include "robot/robot.hpp"
#include "util/input_error.hpp"

namespace py = pybind11;

namespace blocksim::python {

namespace {

using namespace blocksim::robot;

// Where a bare name is looked up: the folders robot_search_dirs gives for the working directory, then the
// robot files installed beside the package (`robots/`), then the source tree's (the build's own).
std::vector<std::string> search_dirs(const std::string& package_dir) {
  std::vector<std::string> dirs = robot_search_dirs(".");
  std::error_code ec;
  for (const std::string& d : {package_dir + "/robots", std::string(BLOCKSIM_SOURCE_ROBOTS)})
    if (!d.empty() && std::filesystem::is_directory(d, ec)) dirs.push_back(d);
  return dirs;
}

// The model of a name or path, with "did you mean" among the robot files found (as `blocksim robot`).
RobotModel load_model(const std::string& name, const std::string& package_dir) {
  const auto dirs = search_dirs(package_dir);
  const std::string path = resolve_robot(name, dirs);
  if (path.empty()) {
    std::vector<std::string> known, notes;
    for (const auto& d : dirs)
      for (const auto& n : robot_names(d)) known.push_back(n);
    const std::string near = closest_match(name, known);
    if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
    std::string where;
    for (const auto& d : dirs) where += (where.empty() ? "" : ", ") + d;
    notes.push_back("looked for a file of that path, then for " + name + ".yaml in: " + where);
    throw InputError({"robot('" + name + "')", 0, 0}, "no robot model '" + name + "'", notes);
  }
  return load_robot(path);
}

// One joint argument of a call: its array (not yet tested for NaN and infinities) and its name.
struct Joints {
  py::array_t<double> a;
  const char* name;
};
using JointArgs = std::vector<Joints>;

// The ValueError of the first argument, in their order, that holds a NaN or an infinity: what testing each
// on conversion (joint_array) would have raised first.
void require_finite_args(const JointArgs& ins) {
  for (const Joints& in : ins) require_finite(in.a, in.name);
}

// N rows of joint values (a batch) or one (N = 0 marks a single 1-D input): 1-D inputs broadcast over a batch.
struct Batch {
  py::ssize_t rows = 0;
  bool batched = false;
};

Batch batch_of(const JointArgs& ins) {
  Batch b;
  for (const Joints& in : ins) {
    const py::array_t<double>& a = in.a;
    if (a.ndim() != 2) continue;
    if (b.batched && a.shape(0) != b.rows) {
      require_finite_args(ins);
      throw py::value_error("the batched inputs have different numbers of rows (" + std::to_string(b.rows) +
                            " and " + std::to_string(a.shape(0)) + ")");
    }
    b.batched = true, b.rows = a.shape(0);
  }
  if (!b.batched) b.rows = 1;
  return b;
}

// Row i of a joint input (its only row when 1-D).
Eigen::Map<const Eigen::VectorXd> row(const py::array_t<double>& a, py::ssize_t i, int n) {
  const py::ssize_t r = a.ndim() == 2 ? i : 0;
  return Eigen::Map<const Eigen::VectorXd>(a.data() + r * n, n);
}
Eigen::Map<const Eigen::VectorXd> row(const Joints& in, py::ssize_t i, int n) {
  return row(in.a, i, n);
}

// An output of `shape` per row: (shape) for a single input, (N, shape) for a batch.
py::array_t<double> make_out(const Batch& b, std::vector<py::ssize_t> shape) {
  if (b.batched) shape.insert(shape.begin(), b.rows);
  return py::array_t<double>(shape);
}

template <class M>
void put(const M& m, double* out) {  // row-major, as NumPy holds it
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) out[r * m.cols() + c] = m(r, c);
}

Pose to_pose(const py::array_t<double>& T, py::ssize_t i) {
  Pose p;
  const double* d = T.data() + 16 * i;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) p(r, c) = d[4 * r + c];
  const Eigen::Matrix3d R = p.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0)
    throw py::value_error("T: the upper-left 3x3 block is not a rotation matrix");
  if (p(3, 0) != 0 || p(3, 1) != 0 || p(3, 2) != 0 || p(3, 3) != 1)
    throw py::value_error("T: the last row must be [0, 0, 0, 1]");
  return p;
}

class PyRobot {
 public:
  PyRobot(const std::string& name, const std::string& package_dir, bool rigid, bool generic)
      : m_(load_model(name, package_dir)) {
    if (rigid) m_ = rigid_only(m_);
    if (!generic) codegen::use_generated_dynamics(m_);
  }
  const RobotModel& model() const { return m_; }

  py::array_t<double> joints(py::handle v, const char* name) const { return joint_array(v, name, m_.n); }
  // The joint arguments of a batched call, converted in order and tested for NaN by each() as it reads
  // their rows: one pass over the data rather than a test of its own before it. The errors are those of
  // converting each with joint() in turn (a NaN in q comes before a wrong shape of qd).
  JointArgs joints(std::initializer_list<std::pair<py::handle, const char*>> args) const {
    JointArgs out;
    out.reserve(args.size());
    for (const auto& [v, name] : args) {
      try {
        out.push_back({joint_array_unchecked(v, name, m_.n), name});
      } catch (...) {
        require_finite_args(out);
        throw;
      }
    }
    return out;
  }

  // fn(ws, i, out) for every row, GIL released; `ins` decide single or batched. A row holding a NaN or an
  // infinity stops the loop and raises require_finite's error.
  template <class Fn>
  py::array_t<double> each(const JointArgs& ins, std::vector<py::ssize_t> shape, Fn fn) const {
    const Batch b = batch_of(ins);
    py::array_t<double> out = make_out(b, shape);
    py::ssize_t per = 1;
    for (auto s : shape) per *= s;
    double* o = out.mutable_data();
    const auto n = static_cast<size_t>(m_.n);
    // The 1-D inputs are one row: tested here; the rows of the batched ones as the loop reaches them.
    std::array<const double*, 3> batched{};
    size_t nb = 0;
    for (const Joints& in : ins) {
      if (in.a.ndim() == 2) {
        batched.at(nb++) = in.a.data();
      } else if (!all_finite(in.a.data(), n)) {
        require_finite_args(ins);
      }
    }
    // The batched rows are tested a block at a time, just before they are used (still in the cache then):
    // a block is long enough for the test to be vectorised, short enough to stay in the L1 cache.
    constexpr py::ssize_t kBlock = 64;
    bool finite = true;
    {
      py::gil_scoped_release nogil;
      Workspace ws;
      for (py::ssize_t i0 = 0; i0 < b.rows && finite; i0 += kBlock) {
        const py::ssize_t i1 = std::min(b.rows, i0 + kBlock);
        for (size_t k = 0; k < nb; ++k)
          finite &= all_finite(batched[k] + static_cast<size_t>(i0) * n, static_cast<size_t>(i1 - i0) * n);
        for (py::ssize_t i = i0; i < i1 && finite; ++i) fn(ws, i, o + i * per);
      }
    }
    if (!finite) require_finite_args(ins);
    return out;
  }

 private:
  RobotModel m_;
};

}  // namespace

void bind_robot(py::module_& m) {
  const auto n = [](const PyRobot& r) { return static_cast<py::ssize_t>(r.model().n); };
  py::class_<PyRobot>(m, "_Robot")
      .def(py::init<const std::string&, const std::string&, bool, bool>(), py::arg("name"),
           py::arg("package_dir"), py::arg("rigid") = false, py::arg("generic") = false)
      .def_property_readonly("name", [](const PyRobot& r) { return r.model().name; })
      .def_property_readonly("n", [](const PyRobot& r) { return r.model().n; })
      .def_property_readonly("generated", [](const PyRobot& r) { return r.model().generated != nullptr; })
      .def_property_readonly("configs",
                             [](const PyRobot& r) {
                               py::dict out;
                               for (const auto& [name, q] : r.model().configs)
                                 out[py::str(name)] = py::array_t<double>(q.size(), q.data());
                               return out;
                             })
      .def_property_readonly("gravity",
                             [](const PyRobot& r) { return py::array_t<double>(3, r.model().gravity.data()); })
      .def("fkine",
           [](const PyRobot& r, py::handle q_) {
             const auto in = r.joints({{q_, "q"}});
             const int nj = r.model().n;
             return r.each(in, {4, 4}, [&](Workspace&, py::ssize_t i, double* o) {
               put(fkine(r.model(), row(in[0], i, nj)), o);
             });
           })
      .def("jacob0",
           [n](const PyRobot& r, py::handle q_) {
             const auto in = r.joints({{q_, "q"}});
             const int nj = r.model().n;
             return r.each(in, {6, n(r)}, [&](Workspace&, py::ssize_t i, double* o) {
               put(jacob0(r.model(), row(in[0], i, nj)), o);
             });
           })
      .def("inertia",
           [n](const PyRobot& r, py::handle q_) {
             const auto in = r.joints({{q_, "q"}});
             const int nj = r.model().n;
             return r.each(in, {n(r), n(r)}, [&](Workspace& ws, py::ssize_t i, double* o) {
               put(inertia(r.model(), ws, row(in[0], i, nj)), o);
             });
           })
      .def("gravload",
           [n](const PyRobot& r, py::handle q_) {
             const auto in = r.joints({{q_, "q"}});
             const int nj = r.model().n;
             return r.each(in, {n(r)}, [&](Workspace& ws, py::ssize_t i, double* o) {
               put(gravload(r.model(), ws, row(in[0], i, nj)), o);
             });
           })
      .def("rne",
           [n](const PyRobot& r, py::handle q_, py::handle qd_, py::handle qdd_) {
             const auto in = r.joints({{q_, "q"}, {qd_, "qd"}, {qdd_, "qdd"}});
             const int nj = r.model().n;
             return r.each(in, {n(r)}, [&](Workspace& ws, py::ssize_t i, double* o) {
               put(rne(r.model(), ws, row(in[0], i, nj), row(in[1], i, nj), row(in[2], i, nj)), o);
             });
           })
      .def("coriolis_torque",
           [n](const PyRobot& r, py::handle q_, py::handle qd_) {
             const auto in = r.joints({{q_, "q"}, {qd_, "qd"}});
             const int nj = r.model().n;
             return r.each(in, {n(r)}, [&](Workspace& ws, py::ssize_t i, double* o) {
               put(coriolis(r.model(), ws, row(in[0], i, nj), row(in[1], i, nj)), o);
             });
           })
      .def("coriolis",
           [n](const PyRobot& r, py::handle q_, py::handle qd_) {
             const auto in = r.joints({{q_, "q"}, {qd_, "qd"}});
             const int nj = r.model().n;
             return r.each(in, {n(r), n(r)}, [&](Workspace& ws, py::ssize_t i, double* o) {
               put(coriolis_matrix(r.model(), ws, row(in[0], i, nj), row(in[1], i, nj)), o);
             });
           })
      .def("friction",
           [n](const PyRobot& r, py::handle qd_) {
             const auto in = r.joints({{qd_, "qd"}});
             const int nj = r.model().n;
             return r.each(in, {n(r)}, [&](Workspace&, py::ssize_t i, double* o) {
               put(friction(r.model(), row(in[0], i, nj)), o);
             });
           })
      .def("fdyn",
           [n](const PyRobot& r, py::handle q_, py::handle qd_, py::handle tau_) {
             const auto in = r.joints({{q_, "q"}, {qd_, "qd"}, {tau_, "tau"}});
             const int nj = r.model().n;
             py::ssize_t bad = -1;
             auto out = r.each(in, {n(r)}, [&](Workspace& ws, py::ssize_t i, double* o) {
               VectorJ qdd;
               if (fdyn(r.model(), ws, row(in[0], i, nj), row(in[1], i, nj), row(in[2], i, nj), qdd))
                 put(qdd, o);
               else if (bad < 0)
                 bad = i;
             });
             if (bad >= 0)
               throw py::value_error("fdyn: the inertia matrix of '" + r.model().name +
                                     "' is not positive definite at q (row " + std::to_string(bad) + ")");
             return out;
           })
      .def("ikine",
           [](const PyRobot& r, py::handle T_, const std::string& config, py::handle q0_) {
             auto T = float_array(T_, "T");
             const bool ok = (T.ndim() == 2 || T.ndim() == 3) && T.shape(T.ndim() - 1) == 4 &&
                             T.shape(T.ndim() - 2) == 4;
             if (!ok) throw py::value_error("T: expected a 4x4 pose or an (N, 4, 4) batch of them");
             const RobotModel& mdl = r.model();
             const bool puma = is_puma_like(mdl);
             PumaConfig cfg;
             if (puma && !parse_puma_config(config, cfg))
               throw py::value_error("config: '" + config + "' uses letters other than l/r, u/d, n/f");
             py::array_t<double> q0 = q0_.is_none() ? py::array_t<double>(mdl.n) : r.joints(q0_, "q0");
             if (q0_.is_none()) std::fill_n(q0.mutable_data(), mdl.n, 0.0);
             if (q0.ndim() != 1) throw py::value_error("q0: one start (n,) for every pose");
             const Batch b{T.ndim() == 3 ? T.shape(0) : 1, T.ndim() == 3};
             std::vector<Pose> poses;
             for (py::ssize_t i = 0; i < b.rows; ++i) poses.push_back(to_pose(T, i));
             py::array_t<double> out = make_out(b, {mdl.n});
             double* o = out.mutable_data();
             std::string failure;
             {
               py::gil_scoped_release nogil;
               for (py::ssize_t i = 0; i < b.rows && failure.empty(); ++i) {
                 IkResult res;
                 if (puma) {
                   res = ikine_puma(mdl, poses[static_cast<size_t>(i)], cfg);
                 } else {
                   DlsOptions opt;
                   opt.position_only = mdl.n < 6;
                   res = ikine_dls(mdl, poses[static_cast<size_t>(i)], row(q0, 0, mdl.n), opt);
                 }
                 if (res.status != IkStatus::Ok)
                   failure = std::string(res.message) + (b.batched ? " (pose " + std::to_string(i) + ")" : "");
                 else
                   put(res.q, o + i * mdl.n);
               }
             }
             if (!failure.empty()) throw py::value_error("ikine: " + failure);
             return out;
           },
           py::arg("T"), py::arg("config") = "lun", py::arg("q0") = py::none())
      .def("is_puma_like", [](const PyRobot& r) { return is_puma_like(r.model()); });
}

}  // namespace blocksim::python
