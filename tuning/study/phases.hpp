#pragma once
// The phases of `blocksim study`, in the order run_study (tuning/study_run.cpp) calls them, each a function
// over the one StudyState (state.hpp) that reads what the earlier phases left there and adds its own part.
#include <iosfwd>
#include <string>

#include "tuning/spec.hpp"
#include "tuning/study/state.hpp"

namespace blocksim::tuning {

// ---- open (study_open.cpp) ----
// The output folder (created), the entries --only keeps (an unknown id is an InputError with "did you
// mean"), the results' heading fields from the spec, and the reference table when the study names one.
void open_study(StudyState& s);

// ---- tune and run (study_tune.cpp) ----
// Tunes an entry into DIR/tune/ID (its summary in DIR/tune_ID.txt) and records its TuneSummary in
// s.entries[ID] (replacing what was there).
void tune_entry(StudyState& s, const StudyEntry& e);
// Runs the entry's diagram with DIR/tune/ID/best.yaml; its scopes go to DIR/runs/ID. Throws on a failed run.
void run_entry(StudyState& s, const StudyEntry& e);
// Every controller, then every yardstick: tuned, then run (a failing run stops the study before the next
// tuning). Sets the results' tune_seconds.
void tune_and_run(StudyState& s);
// The objective in words: "1 × mse(resp: x1)", "mean over 2 scenarios of …".
std::string objective_text(const Spec& spec);
// Runs a diagram with a parameter file; writes its scopes into `dir`. Throws on a failed run.
void run_diagram(const std::string& diagram, const std::string& params, const std::string& dir,
                 std::ostream& err);

// ---- sweep (study_sweep.cpp) ----
// Sweeps every controller that has a sweep with its tuned parameters into DIR/robust/ID and reads the table
// back into s.entries[ID].sweep.
void sweep_all(StudyState& s);
// A sweep.csv as the report reads it: the spec's axes and terms by name (NaN where a cell is empty), and each
// row's status. An empty file, a header without one of those columns, or a cell of them that is not a number
// is an InputError at FILE:LINE:COL.
SweepTable read_sweep_csv(const std::string& path, const Spec& spec);

// ---- bound (study_bound.cpp) ----
// The open-loop yardstick's MSE per link (s.open_loop, the column mse_open_loop_best).
void bound_open_loop(StudyState& s);
// The lower bound of the MSE per link (res.lower_bounds) from the study's lower_bound section, with where the
// runs of every entry went on each joint.
void bound_lower(StudyState& s);

// ---- measure (study_measure.cpp) ----
// Per link of a controller's run: step metrics, peak torque, chattering, the limit and bounds beside them
// (s.entries[ID].links), and DIR/runs/ID/{joint,torque}_metrics.csv and chattering.csv.
void measure_links(StudyState& s, const StudyEntry& e);
// The tool position's step metrics (s.entries[ID].cartesian), running the Cartesian diagram when it has one.
void measure_cartesian(StudyState& s, const StudyEntry& e);
// The tracking experiment (s.entries[ID].tracking): the entry's tracking diagram with its tuned parameters,
// run into tracking_dir(), its RMS and peak error and peak torque per link.
void measure_tracking(StudyState& s, const StudyEntry& e);
std::string tracking_dir(const StudyState& s, const StudyEntry& e);
// The margins section's loops of each controller it names (study_margins.cpp): s.entries[ID].margins,
// DIR/runs/ID/margins/bode_POSE_linkI.csv at the last pose and the Bode figure (res.margins_figures).
void measure_margins(StudyState& s);
// All three for every controller, then the margins; then the results' controllers and yardsticks, in order.
void measure_all(StudyState& s);

// ---- figures (study_figures.cpp) ----
// The step, convergence, torque and error figures (res.figures, in that order) and the diagrams
// (res.diagram_links); what could not be drawn goes to the outcome's warnings.
void draw_figures(StudyState& s);
// The smallest 1, 2 or 5 × 10^k at or above v (0 for v <= 0): a round end for a time axis.
double nice_ceiling(double v);

// ---- report (study_output.cpp) ----
// DIR/metrics.csv and DIR/report.md (the total time counted up to here), the warnings on s.err and, unless
// quiet, the summary on `out`.
void write_outputs(StudyState& s, std::ostream& out);

}  // namespace blocksim::tuning
