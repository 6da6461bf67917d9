#include "logio/h5_attributes.hpp"

#include <stdexcept>

#include "logio/h5_handle.hpp"

namespace blocksim {

void h5_string_attribute(hid_t obj, const char* name, const std::string& value) {
  const std::string what = std::string("cannot write the attribute '") + name + "'";
  H5Handle type = h5_checked(H5Tcopy(H5T_C_S1), H5Tclose, what);
  if (H5Tset_size(type.get(), value.empty() ? 1 : value.size()) < 0) throw std::runtime_error(what);
  H5Handle space = h5_checked(H5Screate(H5S_SCALAR), H5Sclose, what);
  H5Handle attr =
      h5_checked(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, what);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  if (H5Awrite(attr.get(), type.get(), padded.data()) < 0) throw std::runtime_error(what);
}

void h5_strings_attribute(hid_t obj, const char* name, const std::vector<std::string>& values) {
  const std::string what = std::string("cannot write the attribute '") + name + "'";
  H5Handle type = h5_checked(H5Tcopy(H5T_C_S1), H5Tclose, what);
  if (H5Tset_size(type.get(), H5T_VARIABLE) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
    throw std::runtime_error(what);
  const hsize_t n = values.size();
  H5Handle space = h5_checked(H5Screate_simple(1, &n, nullptr), H5Sclose, what);
  H5Handle attr =
      h5_checked(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, what);
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  if (H5Awrite(attr.get(), type.get(), ptrs.data()) < 0) throw std::runtime_error(what);
}

std::vector<std::string> h5_read_strings_attribute(hid_t obj, const char* name) {
  const std::string what = std::string("cannot read the attribute '") + name + "'";
  H5Handle attr = h5_checked(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, what);
  H5Handle space = h5_checked(H5Aget_space(attr.get()), H5Sclose, what);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) throw std::runtime_error(what);
  H5Handle type = h5_checked(H5Tcopy(H5T_C_S1), H5Tclose, what);
  if (H5Tset_size(type.get(), H5T_VARIABLE) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
    throw std::runtime_error(what);
  std::vector<char*> ptrs(static_cast<size_t>(n), nullptr);
  if (H5Aread(attr.get(), type.get(), ptrs.data()) < 0) throw std::runtime_error(what);
  std::vector<std::string> out;
  for (char* p : ptrs) {
    out.emplace_back(p ? p : "");
    H5free_memory(p);  // HDF5 allocated each string
  }
  return out;
}

std::string h5_read_string_attribute(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return "";
  const std::string what = std::string("cannot read the attribute '") + name + "'";
  H5Handle attr = h5_checked(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, what);
  H5Handle type = h5_checked(H5Aget_type(attr.get()), H5Tclose, what);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0) return "";
  const size_t size = H5Tget_size(type.get());
  std::string buf(size, '\0');
  if (H5Aread(attr.get(), type.get(), buf.data()) < 0) throw std::runtime_error(what);
  buf.resize(buf.find('\0') == std::string::npos ? buf.size() : buf.find('\0'));
  return buf;
}

}  // namespace blocksim
