#include "codegen/generator/write_source.hpp"

#include "codegen/generator/emit_cpp.hpp"
#include "codegen/generator/symbolic_dynamics.hpp"

namespace blocksim::codegen {

namespace {

std::string indexed(const std::string& array, size_t i) {
  return array + "[" + std::to_string(i) + "]";
}

std::vector<Assignment> assign(const std::string& array, const std::vector<Sym>& values) {
  std::vector<Assignment> out;
  for (size_t i = 0; i < values.size(); ++i) out.push_back({indexed(array, i), values[i]});
  return out;
}

// The geometry the code folded must be the model's to the bit, and the inertial terms it dropped must be
// (near) zero in it.
void write_matches(std::ostream& os, const ModelToGenerate& g) {
  const robot::RobotModel& m = g.model;
  os << "bool " << g.id << "_matches(const RobotModel& m) {\n";
  const Eigen::Vector3d g0 = m.base.topLeftCorner<3, 3>().transpose() * m.gravity;
  os << "  const Eigen::Vector3d g0 = m.base.topLeftCorner<3, 3>().transpose() * m.gravity;\n";
  os << "  if (g0 != Eigen::Vector3d(" << literal(g0.x()) << ", " << literal(g0.y()) << ", "
     << literal(g0.z()) << ")) return false;\n";
  for (int k = 0; k < m.n; ++k) {
    const robot::JointFrame& j = m.jf[static_cast<size_t>(k)];
    const std::string f = "m.jf[" + std::to_string(k) + "].";
    os << "  if (" << (j.revolute ? "!" : "") << f << "revolute";
    const std::pair<const char*, double> geometry[] = {{"ca", j.ca},        {"sa", j.sa}, {"a", j.a},
                                                       {"fixed", j.fixed},  {"cf", j.cf}, {"sf", j.sf},
                                                       {"offset", j.offset}};
    for (const auto& [name, value] : geometry) os << " || " << f << name << " != " << literal(value);
    os << ") return false;\n";
  }
  // Forward kinematics folds the DH table itself (the joint frames above do not hold the last link's twist
  // and length), and takes the last rows of base and tool as (0 0 0 1).
  os << "  if (m.convention != robot::Convention::"
     << (m.convention == robot::Convention::Standard ? "Standard" : "Modified") << ") return false;\n";
  for (int k = 0; k < m.n; ++k) {
    const robot::Link& l = m.links[static_cast<size_t>(k)];
    const std::string f = "m.links[" + std::to_string(k) + "].";
    os << "  if ((" << f << "type == robot::JointType::Revolute) != "
       << (l.type == robot::JointType::Revolute ? "true" : "false");
    const std::pair<const char*, double> row[] = {
        {"a", l.a}, {"alpha", l.alpha}, {"d", l.d}, {"theta", l.theta}, {"offset", l.offset}};
    for (const auto& [name, value] : row) os << " || " << f << name << " != " << literal(value);
    os << ") return false;\n";
  }
  os << "  if (m.base.row(3) != Eigen::RowVector4d(0, 0, 0, 1) || m.tool.row(3) != Eigen::RowVector4d(0, 0, "
        "0, 1)) return false;\n";
  SymbolicDynamics probe(m);
  os << "  return true";
  for (const std::string& field : probe.assumptions())
    os << " &&\n         std::abs(" << field << ") <= " << literal(kSnap);
  os << ";\n}\n\n";
}

void write_functions(std::ostream& os, const ModelToGenerate& g) {
  const std::string model_arg = "[[maybe_unused]] const RobotModel& m";
  const std::string arg = "[[maybe_unused]] const double* ";
  {
    SymbolicDynamics s(g.model);
    const auto q = s.arguments("q"), qd = s.arguments("qd"), qdd = s.arguments("qdd");
    os << "void " << g.id << "_rne(" << model_arg << ", " << arg << "q, " << arg << "qd, " << arg
       << "qdd, double* tau) {\n";
    emit_body(os, s.graph(), assign("tau", s.rne(q, qd, qdd, true, true)));
    os << "}\n\n";
  }
  {
    SymbolicDynamics s(g.model);
    const auto q = s.arguments("q");
    os << "void " << g.id << "_gravload(" << model_arg << ", " << arg << "q, double* tau) {\n";
    emit_body(os, s.graph(), assign("tau", s.rne(q, {}, {}, true, false)));
    os << "}\n\n";
  }
  {
    SymbolicDynamics s(g.model);
    const auto q = s.arguments("q"), qd = s.arguments("qd");
    os << "void " << g.id << "_nonlinear(" << model_arg << ", " << arg << "q, " << arg
       << "qd, double* h) {\n";
    emit_body(os, s.graph(), assign("h", s.rne(q, qd, {}, true, false)));
    os << "}\n\n";
  }
  {
    SymbolicDynamics s(g.model);
    const auto q = s.arguments("q");
    os << "void " << g.id << "_inertia(" << model_arg << ", " << arg << "q, double* M) {\n";
    emit_body(os, s.graph(), assign("M", s.inertia(q)));
    os << "}\n\n";
  }
  {
    SymbolicDynamics s(g.model);
    const auto q = s.arguments("q");
    os << "void " << g.id << "_fkine(" << model_arg << ", " << arg << "q, double* T) {\n";
    emit_body(os, s.graph(), assign("T", s.fkine(q)));
    os << "}\n\n";
  }
  {
    SymbolicDynamics s(g.model);
    const auto q = s.arguments("q"), qd = s.arguments("qd"), tau = s.arguments("tau");
    std::vector<Sym> pivots;
    const auto qdd = s.fdyn(q, qd, tau, pivots);
    os << "bool " << g.id << "_fdyn(" << model_arg << ", " << arg << "q, " << arg << "qd, " << arg
       << "tau, double* qdd) {\n";
    emit_body(os, s.graph(), assign("qdd", qdd), pivots);
    os << "}\n\n";
  }
  {
    SymbolicDynamics s(g.model);
    const auto q = s.arguments("q"), qd = s.arguments("qd"), v = s.arguments("v");
    const SymbolicDynamics::Terms t = s.terms(q, qd);
    const SymbolicDynamics::Factors f = s.factor(t.M);
    std::vector<Assignment> out = assign("tau", s.applied(t, v));
    for (const Assignment& a : assign("factors", s.flatten(t.h, f))) out.push_back(a);
    os << "bool " << g.id << "_controller_torque(" << model_arg << ", " << arg << "q, " << arg << "qd, "
       << arg << "v, double* tau, double* factors) {\n";
    emit_body(os, s.graph(), out, f.pivots);
    os << "}\n\n";
  }
  {
    SymbolicDynamics s(g.model);
    const SymbolicDynamics::Terms t = s.terms(s.arguments("q"), s.arguments("qd"));
    const auto like = s.flatten(t.h, s.factor(t.M));
    os << "void " << g.id << "_solve(" << model_arg << ", " << arg << "factors, " << arg
       << "tau, double* qdd) {\n";
    emit_body(os, s.graph(), assign("qdd", s.substitute_from("factors", like, s.arguments("tau"))));
    os << "}\n\n";
  }
}

}  // namespace

void write_source(std::ostream& os, const std::vector<ModelToGenerate>& models) {
  os << "// Generated by blocksim_codegen (codegen/generator/) at build time: do not edit.\n";
  for (const auto& g : models) os << "//   " << g.id << ": " << g.source << "\n";
  os << "#include <cmath>\n\n#include \"codegen/generated_models.hpp\"\n#include "
        "\"codegen/sincos_batch.hpp\"\n\n";
  os << "namespace blocksim::codegen {\n\nnamespace {\n\nusing robot::RobotModel;\n\n";
  for (const auto& g : models) {
    os << "// ---- " << g.source << "\n\n";
    write_matches(os, g);
    write_functions(os, g);
  }
  os << "const robot::GeneratedDynamics kModels[] = {\n";
  for (const auto& g : models) {
    os << "    {\"" << g.source << "\", " << g.model.n << ", " << g.id << "_matches, " << g.id << "_rne, "
       << g.id << "_gravload, " << g.id << "_nonlinear, " << g.id << "_inertia, " << g.id << "_fdyn, " << g.id
       << "_fkine, " << g.id << "_controller_torque, " << g.id << "_solve},\n";
  }
  os << "};\n\n}  // namespace\n\n";
  os << "std::span<const robot::GeneratedDynamics> generated_models() { return kModels; }\n\n";
  os << "}  // namespace blocksim::codegen\n";
}

}  // namespace blocksim::codegen
