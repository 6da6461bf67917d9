#pragma once
// Files the tuner and the sweep write: best.yaml (readable by ParameterSet::from_file, i.e. by
// `blocksim run DIAGRAM --params best.yaml`), convergence.csv and its picture, sweep.csv. Numbers are in
// shortest round-trip form, so best.yaml gives back the exact bits that were evaluated.
#include <span>
#include <string>
#include <vector>

#include "tuning/pso/state.hpp"

namespace blocksim::tuning {

// Writes `path`.tmp then renames it over `path` (readers never see half a file). Throws std::runtime_error.
void write_file_atomic(const std::string& path, const std::string& text);

// A parameter target as a YAML key: quoted when it holds anything but letters, digits and _ . / - (so
// "ctrl.kp[2]" is quoted and the brackets are not read as a flow sequence).
std::string yaml_key(const std::string& target);

// `header` lines become YAML comments.
std::string best_yaml(const std::vector<std::string>& header, std::span<const std::string> names,
                      std::span<const double> values);

// Columns iteration,best,mean,worst,evaluations,failures,seconds.
std::string convergence_csv(const std::vector<pso::IterationRecord>& history);

// Draws the best-so-far column of convergence.csv into a PNG through gnuplot (the plot command's script
// generator). Returns "" on success, else why it was skipped (gnuplot missing or failing).
std::string plot_convergence(const std::string& csv_path, const std::string& png_path,
                             const std::string& title);

}  // namespace blocksim::tuning
