#include "logio/log_reader.hpp"

#include <matio.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>

#include "logio/h5_attributes.hpp"
#include "logio/h5_handle.hpp"
#include "util/input_error.hpp"
#include "util/utf16.hpp"

namespace blocksim {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw InputError({path, 0, 0}, why);
}

// What read_csv_table checks of its rows, for the tables the binary readers built.
void check_rows(const Table& t, const CsvOptions& options) {
  if (!options.time_column.empty()) {
    const auto time = t.time();
    for (size_t r = 0; r < time.size(); ++r) {
      if (!std::isfinite(time[r])) fail(t.file, "row " + std::to_string(r + 1) + ": time is not finite");
      if (r > 0 && time[r] < time[r - 1]) fail(t.file, "row " + std::to_string(r + 1) + ": time decreases");
    }
  }
  if (options.finite) {
    for (size_t c = 0; c < t.columns(); ++c)
      for (size_t r = 0; r < t.rows; ++r)
        if (!std::isfinite(t.data[c * t.rows + r]))
          fail(t.file, "row " + std::to_string(r + 1) + ", column '" + t.names[c] + "': not a finite number");
  }
}

Table table_of(const std::string& path, std::vector<std::string> labels, size_t rows) {
  Table t;
  t.file = path;
  t.names.push_back("t");
  for (auto& l : labels) t.names.push_back(std::move(l));
  t.header_cols.assign(t.names.size(), 0);
  t.rows = rows;
  t.data.resize(t.names.size() * rows);
  return t;
}

// ---- h5 -------------------------------------------------------------------------------------------------

// The first group (depth first) holding both `t` and `values`: a scope's.
herr_t find_scope_group(hid_t obj, const char* name, const H5O_info_t* info, void* out) {
  if (info->type != H5O_TYPE_GROUP) return 0;
  if (H5Lexists(obj, (std::string(name) + "/t").c_str(), H5P_DEFAULT) > 0 &&
      H5Lexists(obj, (std::string(name) + "/values").c_str(), H5P_DEFAULT) > 0) {
    *static_cast<std::string*>(out) = name;
    return 1;  // stop
  }
  return 0;
}

std::vector<hsize_t> dims_of(hid_t set) {
  H5Handle space = h5_checked(H5Dget_space(set), H5Sclose, "cannot read a dataset's shape");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) throw std::runtime_error("cannot read a dataset's shape");
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

Table read_h5(const std::string& path, std::string* scope) {
  h5_quiet();
  if (!std::filesystem::exists(path)) fail(path, "cannot open the file");
  H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) fail(path, "not an HDF5 file (or one a killed run left unreadable)");
  std::string group;
  if (H5Ovisit(file.get(), H5_INDEX_NAME, H5_ITER_NATIVE, find_scope_group, &group) < 0 || group.empty())
    fail(path, "no scope log in this HDF5 file (a group with datasets 't' and 'values')");
  if (scope) *scope = group;
  H5Handle t(H5Dopen2(file.get(), (group + "/t").c_str(), H5P_DEFAULT), H5Dclose);
  H5Handle v(H5Dopen2(file.get(), (group + "/values").c_str(), H5P_DEFAULT), H5Dclose);
  if (!t.valid() || !v.valid()) fail(path, "cannot open '" + group + "/t' and '" + group + "/values'");
  std::vector<std::string> labels;
  try {
    labels = h5_read_strings_attribute(v.get(), "labels");
  } catch (const std::exception&) {
    fail(path, "'" + group + "/values' has no attribute 'labels'");
  }
  const auto td = dims_of(t.get()), vd = dims_of(v.get());
  if (td.size() != 1 || vd.size() != 2 || vd[0] != td[0] || vd[1] != labels.size())
    fail(path,
         "'" + group + "': t must be N, values N x " + std::to_string(labels.size()) + " (one per label)");
  const size_t rows = td[0], width = labels.size();
  Table out = table_of(path, std::move(labels), rows);
  std::vector<double> values(rows * width);
  if (rows > 0 &&
      (H5Dread(t.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data.data()) < 0 ||
       (width > 0 && H5Dread(v.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)))
    fail(path, "cannot read the rows of '" + group + "'");
  for (size_t r = 0; r < rows; ++r)
    for (size_t c = 0; c < width; ++c) out.data[(c + 1) * rows + r] = values[r * width + c];
  return out;
}

// ---- mat ------------------------------------------------------------------------------------------------

struct MatClose {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct MatVarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

std::string text_of(const matvar_t* v) {
  if (!v || v->class_type != MAT_C_CHAR) return {};
  std::string s;
  const size_t n = v->nbytes / (v->data_size > 0 ? static_cast<size_t>(v->data_size) : 1);
  if (v->data_size == 2) {  // UTF-16 code units, as MATLAB and the writers keep text
    s = utf16_to_utf8(std::u16string_view(static_cast<const char16_t*>(v->data), n));
  } else if (v->data) {
    s.assign(static_cast<const char*>(v->data), v->nbytes);
  }
  return s;
}

const matvar_t* field(matvar_t* s, const char* name) {
  if (!s || s->class_type != MAT_C_STRUCT) return nullptr;
  return Mat_VarGetStructFieldByName(s, name, 0);
}

bool is_doubles(const matvar_t* v) {
  return v && v->class_type == MAT_C_DOUBLE && v->rank == 2 && !v->isComplex;
}

Table read_mat(const std::string& path, std::string* scope) {
  h5_quiet();
  if (!std::filesystem::exists(path)) fail(path, "cannot open the file");
  std::unique_ptr<mat_t, MatClose> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat) fail(path, "not a MAT-file (a killed MAT v5 run leaves an empty one)");
  // the first struct with time and signals: a scope's
  std::unique_ptr<matvar_t, MatVarFree> var;
  while (true) {
    std::unique_ptr<matvar_t, MatVarFree> info(Mat_VarReadNextInfo(mat.get()));
    if (!info) break;
    if (info->class_type != MAT_C_STRUCT || !info->name) continue;
    var.reset(Mat_VarRead(mat.get(), info->name));
    if (var && field(var.get(), "time") && field(var.get(), "signals")) break;
    var.reset();
  }
  if (!var) fail(path, "no scope log in this MAT-file (a struct with fields time and signals)");
  matvar_t* signals = const_cast<matvar_t*>(field(var.get(), "signals"));
  const matvar_t* time = field(var.get(), "time");
  const matvar_t* values = field(signals, "values");
  const matvar_t* label = field(signals, "label");
  const std::string name = var->name;
  if (!is_doubles(time) || !is_doubles(values) || !label || label->class_type != MAT_C_CELL)
    fail(path, "'" + name + "' is not a structure with time (time, signals.values, signals.label)");
  const size_t rows = time->dims[0] * time->dims[1];
  const size_t width = label->dims[0] * label->dims[1];
  if (values->dims[0] != rows || values->dims[1] != width)
    fail(path, "'" + name + "': signals.values must be " + std::to_string(rows) + " x " +
                   std::to_string(width) + " (a row per time, a column per label)");
  std::vector<std::string> labels;
  for (size_t c = 0; c < width; ++c)
    labels.push_back(text_of(Mat_VarGetCell(const_cast<matvar_t*>(label), static_cast<int>(c))));
  if (scope) {
    const std::string block = text_of(field(var.get(), "blockName"));
    *scope = block.empty() ? name : block;
  }
  Table out = table_of(path, std::move(labels), rows);
  // MATLAB's arrays are column-major, as the table is: t, then the values' columns
  if (rows > 0) {
    std::memcpy(out.data.data(), time->data, rows * sizeof(double));
    if (width > 0) std::memcpy(out.data.data() + rows, values->data, rows * width * sizeof(double));
  }
  return out;
}

}  // namespace

Table read_h5_log(const std::string& path, std::string* scope) {
  try {
    return read_h5(path, scope);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    fail(path, e.what());
  }
}

Table read_mat_log(const std::string& path, std::string* scope) {
  return read_mat(path, scope);
}

Table read_log_table(const std::string& path, const CsvOptions& options) {
  switch (log_format_of(path)) {
    case LogFormat::H5: {
      Table t = read_h5_log(path);
      check_rows(t, options);
      return t;
    }
    case LogFormat::Mat: {
      Table t = read_mat_log(path);
      check_rows(t, options);
      return t;
    }
    case LogFormat::Csv:
      break;
  }
  return read_csv_table(path, options);
}

}  // namespace blocksim
