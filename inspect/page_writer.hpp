#pragma once
// The inspector's page: one self-contained HTML file (dygraphs, the page's script and style, and the data as
// JSON, all inlined) that opens from disk with no server and no network. inspect/page/ holds its sources.
#include <cstddef>
#include <functional>
#include <string>

#include "inspect/discover.hpp"
#include "inspect/envelope.hpp"
#include "util/csv_table.hpp"

namespace blocksim::inspect {

struct PageOptions {
  std::size_t resolution = kDefaultResolution;  // envelope buckets per scope (inspect/envelope.hpp)
  std::string title = "blocksim inspector";
  // --serve: each scope's ID on the server (inspect/serve.hpp), which the page asks for zoomed windows
  std::function<std::string(const ScopeSource&)> served_id;
};

// The page's data, as the JSON the page reads (reads every scope, metrics table, best.yaml and convergence
// log; a bad one is an InputError at FILE:LINE:COL).
std::string page_data_json(const Sources& sources, const PageOptions& options);

// A scope's window for --serve: {"t": base64 float64, "columns": [base64 float32…], "rows", "reduced"}, the
// envelope of its rows with t0 <= t <= t1 and one more on each side (so the lines reach the window's edges).
std::string window_json(const Table& table, double t0, double t1, std::size_t resolution);

// The whole page.
std::string page_html(const Sources& sources, const PageOptions& options);

// Writes the page to `out`, atomically (a temporary file renamed over it).
void write_page(const Sources& sources, const PageOptions& options, const std::string& out);

}  // namespace blocksim::inspect
