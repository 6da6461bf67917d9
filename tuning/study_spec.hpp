#pragma once
// The study file (`blocksim study STUDY.yaml`): an experiment declared in YAML. Which controllers are tuned
// (tune specs), run (diagrams) and swept (sweep specs); where the measured signals are in their scopes; which
// reference table they are compared with; which figures are drawn; the prose of the report. Loaded with
// FILE:LINE:COL errors and "did you mean" for unknown keys and names. The format is in the README
// ("Studies: `blocksim study`").
//
// Paths are relative to the study file and are stored resolved (relative to the working directory). In
// templates, `{i}` stands for the link number (1-based) and, in `cartesian.diagram` and `tracking.diagram`,
// `{id}` for the controller's id.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "util/input_error.hpp"

namespace blocksim::tuning {

struct StudyEntry {                  // a controller row or a yardstick
  std::string name;                  // as shown in tables and legends
  std::string id;                    // folder name under tune/, runs/, robust/
  std::string tune, diagram, sweep;  // resolved paths; sweep "" when not given
  std::string role;                  // yardsticks: "open_loop" or ""
  SourceLoc loc, id_loc;
};

struct StudySignal {
  std::string file, column, reference;  // templates with {i}; reference "" when none
  SourceLoc loc;
};

struct StudyFigure {
  bool enabled = true;
  std::string file, title, ylabel;       // templates with {i}
  std::string xrange, yrange;            // "MIN:MAX" or ""
  std::vector<std::string> controllers;  // names; empty: every controller
  SourceLoc loc;
  bool log_y = false;  // a logarithmic y axis (errors, convergence: |y| is drawn)
};

struct StudyDiagramFigure {
  std::string diagram;  // resolved
  std::string file;     // under the output folder: .svg, .png or .dot
  std::string caption;  // link text in the report ("" = the file name)
  SourceLoc loc;
};

struct StudyReference {
  std::string file;  // resolved CSV: controller,link,<metrics.csv column>...
  std::string label = "reference";
  std::vector<std::string> tables;  // per link, the reference's own caption ("Table 2"); may be empty
  SourceLoc loc;
};

struct StudyLowerBound {
  std::string model;  // resolved robot file
  int joints = 0;     // 0: the model's own
  double step = 1.0, t_end = 10.0, dt = 0.001;
  std::vector<double> q_lo, q_hi, qd_max;
  int grid = 5;
  SourceLoc loc;
};

struct StudyCartesian {
  std::string diagram;  // template with {id}, resolved when it has none; "" = read `file` from the run itself
  std::string file;
  std::vector<std::string> columns, references;
  SourceLoc loc;
};

// Each tuned controller following a smooth reference (a jtraj quintic) in a diagram of its own, measured with
// the study's signals: RMS and peak error and peak torque per link, and a figure of the errors.
struct StudyTracking {
  std::string diagram;  // template with {id}, or one file for all
  StudyFigure figure;
  SourceLoc loc;
};

// Each linear controller's loops linearised about poses (`blocksim margins` per link): the loop opened at
// element i-1 of `loop` for link i, the diagram with its tuned parameters, then `set`, then the pose's own.
struct StudyPose {
  std::string name;
  double at = 0;                 // linearised at the state a simulation reaches at this time
  std::vector<std::string> set;  // NAME=VALUE or BLOCK.PARAM=VALUE
};
struct StudyMargins {
  std::string loop;               // block.port
  std::vector<std::string> set;   // for every pose: what the linear model leaves out (encoders' rounding, ...)
  std::vector<StudyPose> poses;
  std::vector<std::string> controllers;  // names of those whose law is linear about the poses; the note says why
                                         // the others are left out
  StudyFigure figure;                    // Bode of every loop at the last pose
  SourceLoc loc;
};

struct StudyRobustness {
  std::vector<std::string> terms;  // sweep.csv term columns shown; empty: all of the first sweep's terms
  std::map<std::string, std::string> labels;  // axis or term name -> heading
  SourceLoc loc;
};

struct StudySpec {
  std::string file;  // as given
  std::string study;
  std::string title, setup;
  int links = 1;
  std::optional<StudyReference> reference;
  std::vector<StudyEntry> controllers, yardsticks;
  StudySignal position, torque, error;
  bool has_error_signal = false;
  std::vector<double> torque_limit;  // empty, or one per link
  double chattering_threshold = 1.0;
  std::optional<StudyLowerBound> lower_bound;
  std::optional<StudyCartesian> cartesian;
  std::optional<StudyTracking> tracking;
  std::optional<StudyMargins> margins;
  StudyRobustness robustness;
  StudyFigure step, torque_fig, error_fig, convergence;
  std::vector<StudyDiagramFigure> diagrams;
  std::optional<std::size_t> quick_particles, quick_iterations;
  std::map<std::string, std::string> notes;  // section -> Markdown (sections: kNoteSections)
  SourceLoc root_loc;
};

// Where `notes:` blocks go in the report.
extern const std::vector<std::string> kNoteSections;

// Throws InputError.
StudySpec load_study(const std::string& path);

// `text` with {i} replaced by the link number (and {id} by `id` when given).
std::string expand(const std::string& text, int link, const std::string& id = "");

// The entry (controller or yardstick) with this id, or nullptr.
const StudyEntry* find_entry(const StudySpec& s, const std::string& id);

}  // namespace blocksim::tuning
