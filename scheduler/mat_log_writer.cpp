#include "scheduler/mat_log_writer.hpp"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <optional>
#include <stdexcept>

#include "scheduler/h5_growing.hpp"
#include "scheduler/mat5_log_writer.hpp"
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

// the fields of the structure with time and of its `signals`
const char* const kTopFields[] = {"time", "signals", "blockName", nullptr};
const char* const kSignalFields[] = {"values", "dimensions", "label", nullptr};

}  // namespace

std::string mat_file_header(const char* version) {
  char when[64];
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::strftime(when, sizeof when, "%a %b %d %H:%M:%S %Y", &tm);
  return std::string("MATLAB ") + version + " MAT-file, Platform: GLNXA64, Created on: " + when +
         " by blocksim";
}

namespace {

// ---- v7.3: HDF5 in MATLAB's layout ----------------------------------------------------------------------

// The 128 bytes MATLAB reads before the HDF5 superblock (which starts at 512, after the user block):
// 116 bytes of text, 8 of subsystem offset, the version 0x0200 and the endian mark "IM".
void write_v73_header(const std::string& path) {
  std::string block = mat_file_header("7.3") + " HDF5 schema 1.00 .";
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

}  // namespace

std::unique_ptr<LogWriter> make_mat_log_writer(MatVersion version, int compression) {
  if (version == MatVersion::V5) return make_mat5_log_writer(compression);
  return std::make_unique<Mat73Writer>(compression);
}

}  // namespace blocksim
