#pragma once
// Reading YAML files with errors that point at the file, line and column.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "util/input_error.hpp"

namespace blocksim {

// Parses a whole file. Malformed YAML, unreadable, empty or oversized files (16 MiB), tabs in indentation,
// non-UTF-8 bytes, duplicate or non-text keys, nesting deeper than 64 levels, more than 10^6 values (aliases
// counted per use), a second document and an unclosed quoted string become InputError at the offending place.
YAML::Node load_yaml_file(const std::string& path,
                          const std::string& kind = "a diagram");  // kind: for the size error
// Same for text already in memory (`name` is what errors call it).
YAML::Node load_yaml_text(const std::string& text, const std::string& name);

// True when `text` is a number whose magnitude is beyond double (1e400): callers say so instead of "not a
// number".
bool number_out_of_range(const std::string& text);

SourceLoc loc_of(const YAML::Node& node, const std::string& file);

// Checks that a map has only `allowed` keys; an unknown one is an error with a "did you mean" note.
void check_keys(const YAML::Node& map, const std::string& file, const std::vector<std::string>& allowed,
                const std::string& what);

// Typed field access with located errors.
double yaml_number(const YAML::Node& node, const std::string& file, const std::string& what);
std::string yaml_string(const YAML::Node& node, const std::string& file, const std::string& what);
// A whole number in [lo, hi] (counts and seeds are written as plain integers, not as 1e3).
std::uint64_t yaml_whole(const YAML::Node& node, const std::string& file, const std::string& what,
                         std::uint64_t lo, std::uint64_t hi);
void require_map(const YAML::Node& node, const std::string& file, const std::string& what);

}  // namespace blocksim
