#pragma once
// One HDF5 identifier and the function that closes it, so that every file, group, dataset, space, type and
// property list the log writers and readers open is closed on every path, exceptions included.
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace blocksim {

class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  H5Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  H5Handle(H5Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  H5Handle& operator=(H5Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      close_ = o.close_;
    }
    return *this;
  }
  ~H5Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now; false when HDF5 reports that closing failed (a file's last write-out).
  bool reset() {
    if (id_ < 0) return true;
    const bool ok = close_(std::exchange(id_, H5I_INVALID_HID)) >= 0;
    return ok;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Throws std::runtime_error(`what`) when `id` is invalid; otherwise wraps it.
inline H5Handle h5_checked(hid_t id, H5Handle::Closer close, const std::string& what) {
  if (id < 0) throw std::runtime_error(what);
  return {id, close};
}

// HDF5 prints its error stack to stderr by default; blocksim reports errors itself, in its own format.
inline void h5_quiet() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

}  // namespace blocksim
