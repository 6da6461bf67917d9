// The study's first phase: what it writes where, which entries it runs, and the report's heading.
#include <algorithm>
#include <filesystem>

#include "tuning/study/phases.hpp"
#include "util/input_error.hpp"

namespace blocksim::tuning {

namespace fs = std::filesystem;

namespace {

// --only: every id must be a controller's or a yardstick's; at least one controller must be left.
void select_entries(StudyState& s) {
  const StudySpec& spec = s.spec;
  const std::vector<std::string>& only = s.args.only;
  std::vector<std::string> ids;
  for (const auto* list : {&spec.controllers, &spec.yardsticks})
    for (const auto& e : *list) ids.push_back(e.id);
  for (const auto& id : only) {
    if (find_entry(spec, id)) continue;
    InputError e({"<command line>", 0, 0}, "--only: the study has no controller or yardstick '" + id + "'");
    const std::string guess = closest_match(id, ids);
    if (!guess.empty()) e.add_note("did you mean '" + guess + "'?");
    throw e;
  }
  const auto included = [&](const StudyEntry& e) {
    return only.empty() || std::find(only.begin(), only.end(), e.id) != only.end();
  };
  for (const auto& e : spec.controllers)
    if (included(e)) s.controllers.push_back(&e);
  for (const auto& e : spec.yardsticks)
    if (included(e)) s.yardsticks.push_back(&e);
  if (s.controllers.empty())
    throw InputError({"<command line>", 0, 0}, "--only leaves no controller (the rows of the tables)");
}

}  // namespace

void open_study(StudyState& s) {
  const StudySpec& spec = s.spec;
  s.oc.out_dir = s.args.out.empty() ? (fs::path("out") / spec.study).string() : s.args.out;
  s.dir = fs::path(s.oc.out_dir);
  select_entries(s);
  fs::create_directories(s.dir);

  StudyResults& res = s.res();
  res.title = spec.title;
  res.setup = spec.setup;
  res.notes = spec.notes;
  res.quick = s.args.quick;
  res.links = spec.links;
  res.chattering_threshold = spec.chattering_threshold;
  res.robustness_terms = spec.robustness.terms;
  res.robustness_labels = spec.robustness.labels;
  res.has_tau_limit = !spec.torque_limit.empty();
  if (spec.reference) {
    res.has_reference = true;
    res.reference = read_reference_csv(spec.reference->file);
    res.reference_label = spec.reference->label;
    res.reference_tables = spec.reference->tables;
  }
}

}  // namespace blocksim::tuning
