#pragma once
// The string attributes of the HDF5 logs (a scope's labels, its name), written by the h5 and MAT v7.3 writers
// and read back by the log reader.
#include <hdf5.h>

#include <string>
#include <vector>

namespace blocksim {

// Attributes and small datasets, each throwing std::runtime_error when HDF5 fails.
void h5_string_attribute(hid_t obj, const char* name, const std::string& value);  // fixed-length ASCII
void h5_strings_attribute(hid_t obj, const char* name,
                          const std::vector<std::string>& values);  // UTF-8, vlen
std::vector<std::string> h5_read_strings_attribute(hid_t obj, const char* name);
std::string h5_read_string_attribute(hid_t obj, const char* name);  // "" when it is not there

}  // namespace blocksim
