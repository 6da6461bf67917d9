#include "scheduler/mat_log_writer.hpp"

#include <matio.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <optional>
#include <stdexcept>

#include "scheduler/h5_growing.hpp"
#include "scheduler/log_options.hpp"
#include "util/utf16.hpp"

namespace blocksim {


std::string mat_variable_name(const std::string& scope) {
  std::string name;
  for (unsigned char c : scope) name += std::isalnum(c) || c == '_' ? static_cast<char>(c) : '_';
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) name.insert(0, "x");
  if (name.size() > 63) name.resize(63);
  return name;
}

namespace {

// null-terminated, as matio takes them
const char* const kTopFields[] = {"time", "signals", "blockName", nullptr};
const char* const kSignalFields[] = {"values", "dimensions", "label", nullptr};

std::string mat_header(const char* version) {
  char when[64];
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::strftime(when, sizeof when, "%a %b %d %H:%M:%S %Y", &tm);
  return std::string("MATLAB ") + version + " MAT-file, Platform: GLNXA64, Created on: " + when +
         " by blocksim";
}

// ---- v7.3: HDF5 in MATLAB's layout ----------------------------------------------------------------------

// The 128 bytes MATLAB reads before the HDF5 superblock (which starts at 512, after the user block):
// 116 bytes of text, 8 of subsystem offset, the version 0x0200 and the endian mark "IM".
void write_v73_header(const std::string& path) {
  std::string block = mat_header("7.3") + " HDF5 schema 1.00 .";
  block.resize(116, ' ');
  block.append(8, ' ');
  block += std::string("\x00\x02", 2) + "IM";
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  const bool ok = std::fwrite(block.data(), 1, block.size(), f) == block.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write '" + path + "'");
}

void matlab_class(hid_t obj, const char* cls) { h5_string_attribute(obj, "MATLAB_class", cls); }

// The field names of a struct group, in order, as MATLAB writes them: a 1-D attribute of variable-length
// character sequences.
void matlab_fields(hid_t group, const char* const* fields, size_t n) {
  const std::string what = "cannot write MATLAB_fields";
  H5Handle type = h5_checked(H5Tvlen_create(H5T_NATIVE_CHAR), H5Tclose, what);
  const hsize_t dims = n;
  H5Handle space = h5_checked(H5Screate_simple(1, &dims, nullptr), H5Sclose, what);
  H5Handle attr = h5_checked(H5Acreate2(group, "MATLAB_fields", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                             H5Aclose, what);
  std::vector<hvl_t> names(n);
  for (size_t i = 0; i < n; ++i)
    names[i] = {std::char_traits<char>::length(fields[i]), const_cast<char*>(fields[i])};
  if (H5Awrite(attr.get(), type.get(), names.data()) < 0) throw std::runtime_error(what);
}

H5Handle struct_group(hid_t loc, const std::string& name, const char* const* fields, size_t n) {
  H5Handle g = h5_checked(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                          "cannot create the group '" + name + "'");
  matlab_class(g.get(), "struct");
  matlab_fields(g.get(), fields, n);
  return g;
}

// A 1 x n char array: the n UTF-16 code units of the (UTF-8) text, stored with its dimensions reversed (n x 1).
void char_dataset(hid_t loc, const std::string& name, const std::string& text) {
  const std::string what = "cannot write the text '" + name + "'";
  const std::u16string units = utf8_to_utf16(text);
  const hsize_t dims[2] = {units.size(), 1};
  H5Handle space = h5_checked(H5Screate_simple(2, dims, nullptr), H5Sclose, what);
  H5Handle set = h5_checked(
      H5Dcreate2(loc, name.c_str(), H5T_STD_U16LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
      what);
  if (!units.empty() && H5Dwrite(set.get(), H5T_NATIVE_UINT16, H5S_ALL, H5S_ALL, H5P_DEFAULT, units.data()) < 0)
    throw std::runtime_error(what);
  matlab_class(set.get(), "char");
  const int decode = 2;  // UTF-16
  H5Handle scalar = h5_checked(H5Screate(H5S_SCALAR), H5Sclose, what);
  H5Handle attr = h5_checked(
      H5Acreate2(set.get(), "MATLAB_int_decode", H5T_STD_I32LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
      what);
  if (H5Awrite(attr.get(), H5T_NATIVE_INT, &decode) < 0) throw std::runtime_error(what);
}

void double_dataset(hid_t loc, const char* name, double value) {
  const std::string what = std::string("cannot write '") + name + "'";
  const hsize_t dims[2] = {1, 1};
  H5Handle space = h5_checked(H5Screate_simple(2, dims, nullptr), H5Sclose, what);
  H5Handle set = h5_checked(
      H5Dcreate2(loc, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose, what);
  if (H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) < 0)
    throw std::runtime_error(what);
  matlab_class(set.get(), "double");
}

// A 1 x n cell of texts: a dataset of references (n x 1, reversed) to char arrays kept in /#refs#, where
// MATLAB keeps the contents of its cells.
void cell_of_texts(hid_t file, hid_t loc, const std::string& prefix, const std::vector<std::string>& texts) {
  const std::string what = "cannot write the cell '" + prefix + "'";
  H5Handle refs;
  if (H5Lexists(file, "#refs#", H5P_DEFAULT) > 0)
    refs = h5_checked(H5Gopen2(file, "#refs#", H5P_DEFAULT), H5Gclose, what);
  else
    refs = h5_checked(H5Gcreate2(file, "#refs#", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, what);
  std::vector<hobj_ref_t> ids(texts.size());
  for (size_t i = 0; i < texts.size(); ++i) {
    const std::string name = prefix + std::to_string(i);
    char_dataset(refs.get(), name, texts[i]);
    if (H5Rcreate(&ids[i], refs.get(), name.c_str(), H5R_OBJECT, -1) < 0) throw std::runtime_error(what);
  }
  const hsize_t dims[2] = {texts.size(), 1};
  H5Handle space = h5_checked(H5Screate_simple(2, dims, nullptr), H5Sclose, what);
  H5Handle set = h5_checked(
      H5Dcreate2(loc, "label", H5T_STD_REF_OBJ, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose, what);
  if (!ids.empty() && H5Dwrite(set.get(), H5T_STD_REF_OBJ, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids.data()) < 0)
    throw std::runtime_error(what);
  matlab_class(set.get(), "cell");
}

class Mat73Writer final : public H5SinkLogWriter {
 public:
  explicit Mat73Writer(int compression) : H5SinkLogWriter(compression) {}

  void create(const std::string& path, const std::string& name, const std::vector<std::string>& labels) override {
    const std::string what = "HDF5 cannot create the file";
    H5Handle fcpl = h5_checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, what);
    H5Pset_userblock(fcpl.get(), 512);
    H5Handle file = h5_checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), H5Fclose, what);
    write_v73_header(path);  // HDF5 never writes into its user block
    const std::string var = mat_variable_name(name);
    H5Handle top = struct_group(file.get(), var, kTopFields, 3);
    const size_t width = labels.size(), chunk = h5_chunk_rows(width);
    H5GrowingDataset time(top.get(), "time", 1, 1, chunk, compression_);
    matlab_class(time.id(), "double");
    H5Handle signals = struct_group(top.get(), "signals", kSignalFields, 3);
    H5GrowingDataset values(signals.get(), "values", width, 1, chunk, compression_);
    matlab_class(values.id(), "double");
    double_dataset(signals.get(), "dimensions", static_cast<double>(width));
    cell_of_texts(file.get(), signals.get(), var + "_label_", labels);
    char_dataset(top.get(), "blockName", name);
    start(std::move(file), std::move(time), std::move(values), width, chunk, 1);
  }
};

// ---- v5: matio, at close ---------------------------------------------------------------------------------

struct MatVarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatVarPtr = std::unique_ptr<matvar_t, MatVarFree>;

struct MatClose {
  void operator()(mat_t* m) const { Mat_Close(m); }
};

MatVarPtr checked(matvar_t* v) {
  if (!v) throw std::runtime_error("matio cannot create a variable");
  return MatVarPtr(v);
}

// As v7.3's: UTF-16 code units, as MATLAB writes them. (matio reads a UTF-8 char field of a compressed struct
// back as nothing.) matio copies the data: no MAT_F_DONT_COPY_DATA.
MatVarPtr mat_text(const std::string& text) {
  std::u16string units = utf8_to_utf16(text);
  size_t dims[2] = {1, units.size()};
  return checked(Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, dims, units.data(), 0));
}

MatVarPtr mat_doubles(size_t rows, size_t cols, const double* data) {
  size_t dims[2] = {rows, cols};
  return checked(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(data), 0));
}

// A struct takes over the fields set into it (and a cell its cells); matio hands back what was there before
// (nothing: the struct was created with empty fields).
void set_field(matvar_t* s, const char* field, MatVarPtr v) {
  Mat_VarFree(Mat_VarSetStructFieldByName(s, field, 0, v.release()));
}

class Mat5Writer final : public LogWriter {
 public:
  explicit Mat5Writer(int compression) : compression_(compression) {}

  void open(const std::string& path, const std::string& name, const std::vector<std::string>& labels) override {
    path_ = path, name_ = name, labels_ = labels;
    make_log_folder(path);
    // An empty file until close: not a MAT-file, so a killed run cannot leave one that looks complete.
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f || std::fclose(f) != 0) throw std::runtime_error("cannot write '" + path + "'");
    open_ = true;
  }
  bool append(const double* data, size_t rows) override {
    if (!error_.empty()) return false;
    rows_.insert(rows_.end(), data, data + rows * (labels_.size() + 1));
    return true;
  }
  bool flush() override { return error_.empty(); }
  bool close() override {
    if (!open_) return error_.empty();
    open_ = false;
    try {
      write();
    } catch (const std::exception& e) {
      error_ = "error while writing '" + path_ + "': " + e.what();
    }
    rows_.clear();
    rows_.shrink_to_fit();
    return error_.empty();
  }
  std::string error() const override { return error_; }

 private:
  void write() {
    const size_t width = labels_.size(), cols = width + 1, n = rows_.size() / cols;
    std::vector<double> t(n), values(n * width);  // MATLAB's arrays are column-major
    for (size_t r = 0; r < n; ++r) {
      t[r] = rows_[r * cols];
      for (size_t c = 0; c < width; ++c) values[c * n + r] = rows_[r * cols + 1 + c];
    }
    size_t one[2] = {1, 1};
    MatVarPtr signals = checked(Mat_VarCreateStruct2(nullptr, 2, one, kSignalFields));
    set_field(signals.get(), "values", mat_doubles(n, width, values.data()));
    const double w = static_cast<double>(width);
    set_field(signals.get(), "dimensions", mat_doubles(1, 1, &w));
    size_t cell_dims[2] = {1, width};
    MatVarPtr label = checked(Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, cell_dims, nullptr, 0));
    for (size_t c = 0; c < width; ++c) {
      MatVarPtr text = mat_text(labels_[c]);
      Mat_VarFree(Mat_VarSetCell(label.get(), static_cast<int>(c), text.release()));
    }
    set_field(signals.get(), "label", std::move(label));
    const std::string var = mat_variable_name(name_);
    MatVarPtr top = checked(Mat_VarCreateStruct2(var.c_str(), 2, one, kTopFields));
    set_field(top.get(), "time", mat_doubles(n, 1, t.data()));
    set_field(top.get(), "signals", std::move(signals));
    set_field(top.get(), "blockName", mat_text(name_));
    const std::string header = mat_header("5.0");
    std::unique_ptr<mat_t, MatClose> mat(Mat_CreateVer(path_.c_str(), header.c_str(), MAT_FT_MAT5));
    if (!mat) throw std::runtime_error("matio cannot create the file");
    if (Mat_VarWrite(mat.get(), top.get(), compression_ > 0 ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE) != 0)
      throw std::runtime_error("matio cannot write the variable (disk full?)");
    if (Mat_Close(mat.release()) != 0) throw std::runtime_error("matio cannot close the file (disk full?)");
  }

  int compression_;
  std::string path_, name_, error_;
  std::vector<std::string> labels_;
  std::vector<double> rows_;
  bool open_ = false;
};

}  // namespace

std::unique_ptr<LogWriter> make_mat_log_writer(MatVersion version, int compression) {
  if (version == MatVersion::V5) return std::make_unique<Mat5Writer>(compression);
  return std::make_unique<Mat73Writer>(compression);
}

}  // namespace blocksim
