#include "python/src/convert.hpp"

#include <cmath>
#include <string>

namespace py = pybind11;

namespace blocksim::python {

namespace {

std::string type_name(py::handle obj) {
  return py::str(py::type::handle_of(obj).attr("__name__"));
}

bool is_real_number(py::handle obj) {
  if (py::isinstance<py::bool_>(obj)) return false;
  if (py::isinstance<py::int_>(obj) || py::isinstance<py::float_>(obj)) return true;
  // NumPy scalars (np.float64 is a float already; np.int64, np.float32 are not).
  const py::module_ np = py::module_::import("numpy");
  return py::isinstance(obj, np.attr("integer")) || py::isinstance(obj, np.attr("floating"));
}

ParamExpr number_expr(py::handle obj, const std::string& where) {
  const double v = obj.cast<double>();
  if (!std::isfinite(v)) throw py::value_error(where + ": " + py::repr(obj).cast<std::string>() + " is not finite");
  ParamExpr e;
  e.kind = ParamExpr::Kind::Number;
  e.number = v;
  e.text = py::repr(py::float_(v)).cast<std::string>();
  return e;
}

ParamExpr value_expr(py::handle obj, const std::string& where, const SourceLoc& loc, int depth) {
  if (py::isinstance<py::str>(obj)) {
    if (depth > 0) throw py::type_error(where + ": a list holds numbers, not the string " + py::repr(obj).cast<std::string>());
    return parse_param_text(obj.cast<std::string>(), loc);
  }
  if (is_real_number(obj)) return number_expr(obj, where);
  if (py::isinstance<py::array>(obj)) return value_expr(obj.attr("tolist")(), where, loc, depth);
  if ((py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) && depth < 2) {
    ParamExpr e;
    e.kind = ParamExpr::Kind::List;
    e.loc = loc;
    for (py::handle item : obj) e.items.push_back(value_expr(item, where, loc, depth + 1));
    if (e.items.empty()) throw py::value_error(where + ": an empty list is no value");
    return e;
  }
  throw py::type_error(where + ": expected a number, a list or array of numbers, or an expression string, got " +
                       type_name(obj));
}

}  // namespace

ParameterSet to_parameter_set(py::handle set, const std::string& where) {
  ParameterSet out;
  if (set.is_none()) return out;
  if (!py::isinstance<py::dict>(set))
    throw py::type_error(where + " must be a dict of {\"name\": value}, got " + type_name(set));
  for (auto [key, value] : py::reinterpret_borrow<py::dict>(set)) {
    if (!py::isinstance<py::str>(key))
      throw py::type_error(where + ": keys are parameter names (str), got " + type_name(key));
    const std::string target = key.cast<std::string>();
    const std::string at = where + "['" + target + "']";
    const SourceLoc loc{at, 0, 0};
    parse_target(target, loc);
    ParamExpr e = value_expr(value, at, loc, 0);
    e.loc = loc;
    out.set(target, std::move(e), loc);
  }
  return out;
}

double to_number(py::handle obj, const char* name) {
  if (!is_real_number(obj))
    throw py::type_error(std::string(name) + " must be a number, got " + type_name(obj));
  const double v = obj.cast<double>();
  if (!std::isfinite(v)) throw py::value_error(std::string(name) + " must be finite, got " + py::repr(obj).cast<std::string>());
  return v;
}

namespace {

// float_array without the finiteness test.
py::array_t<double> real_array(py::handle obj, const char* name) {
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj))
    throw py::type_error(std::string(name) + " must be numbers (an array or a list), got " + type_name(obj));
  if (obj.is_none()) throw py::type_error(std::string(name) + " must be numbers (an array or a list), got None");
  const py::module_ np = py::module_::import("numpy");
  py::object a;
  try {
    a = np.attr("asarray")(obj);
  } catch (py::error_already_set&) {  // ragged lists
    throw py::value_error(std::string(name) + " is not a rectangular array of numbers");
  }
  const std::string kind = py::str(a.attr("dtype").attr("kind"));
  if (kind != "f" && kind != "i" && kind != "u")
    throw py::type_error(std::string(name) + " must be real numbers, got an array of dtype " +
                         py::str(a.attr("dtype")).cast<std::string>());
  auto out = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!out) throw py::error_already_set();
  return out;
}

}  // namespace

void require_finite(const py::array_t<double>& a, const char* name) {
  const double* p = a.data();
  const py::ssize_t size = a.size();
  if (all_finite(p, static_cast<std::size_t>(size))) return;
  for (py::ssize_t i = 0; i < size; ++i)
    if (!std::isfinite(p[i]))
      throw py::value_error(std::string(name) + " holds " + (std::isnan(p[i]) ? "NaN" : "an infinity") +
                            " (flat index " + std::to_string(i) + ")");
}

py::array_t<double> float_array(py::handle obj, const char* name) {
  py::array_t<double> out = real_array(obj, name);
  require_finite(out, name);
  return out;
}

py::array_t<double> joint_array_unchecked(py::handle obj, const char* name, int n) {
  py::array_t<double> a = real_array(obj, name);
  const bool ok = (a.ndim() == 1 && a.shape(0) == n) || (a.ndim() == 2 && a.shape(1) == n);
  if (!ok) {
    require_finite(a, name);
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
    shape += a.ndim() == 1 ? ",)" : ")";
    throw py::value_error(std::string(name) + ": expected shape (" + std::to_string(n) + ",) or (N, " +
                          std::to_string(n) + ") for this " + std::to_string(n) + "-joint robot, got " + shape);
  }
  return a;
}

py::array_t<double> joint_array(py::handle obj, const char* name, int n) {
  py::array_t<double> a = joint_array_unchecked(obj, name, n);
  require_finite(a, name);
  return a;
}

}  // namespace blocksim::python
