#include "tuning/output.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "analysis/gnuplot.hpp"
#include "analysis/plot_script.hpp"
#include "util/number_format.hpp"

namespace blocksim::tuning {

namespace fs = std::filesystem;

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write '" + tmp + "'");
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = std::fclose(f) == 0 && ok;
  if (!ok) throw std::runtime_error("error while writing '" + tmp + "' (disk full?)");
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

std::string yaml_key(const std::string& target) {
  bool plain = !target.empty() && target.front() != '-';
  for (const char c : target) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '.' || c == '/' || c == '-';
    plain = plain && ok;
  }
  if (plain) return target;
  std::string q = "\"";
  for (const char c : target) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string best_yaml(const std::vector<std::string>& header, std::span<const std::string> names,
                      std::span<const double> values) {
  std::string s;
  for (const auto& h : header) s += "# " + h + "\n";
  for (std::size_t i = 0; i < names.size(); ++i)
    s += yaml_key(names[i]) + ": " + format_number(values[i]) + "\n";
  return s;
}

std::string convergence_csv(const std::vector<pso::IterationRecord>& history) {
  std::string s = "iteration,best,mean,worst,evaluations,failures,seconds\n";
  for (const auto& r : history) {
    s += std::to_string(r.iteration);
    for (const double v : {r.best, r.mean, r.worst}) {
      s += ',';
      append_number(s, v);
    }
    s += ',' + std::to_string(r.evaluations) + ',' + std::to_string(r.failures) + ',';
    append_number(s, r.seconds);
    s += '\n';
  }
  return s;
}

std::string plot_convergence(const std::string& csv_path, const std::string& png_path,
                             const std::string& title) {
  analysis::PlotSpec spec;
  spec.output = png_path;
  spec.format = analysis::ImageFormat::Png;
  spec.title = title;
  // convergence.csv: iteration,best,mean,...; the swarm's mean shows how far it still is from converging,
  // and a log axis shows both when they are decades apart.
  analysis::PlotPanel p;
  p.xlabel = "iteration";
  p.ylabel = "objective";
  p.log_y = true;
  for (const std::size_t column : {1, 2}) {
    analysis::PlotLine l;
    l.file = csv_path;
    l.column = column;
    l.title = column == 1 ? "best so far" : "mean of the swarm";
    l.colour = 1;
    l.dashed = column == 2;
    p.lines.push_back(l);
  }
  spec.panels.push_back(std::move(p));
  std::error_code ec;
  fs::remove(png_path, ec);
  const analysis::GnuplotRun run = analysis::run_gnuplot(analysis::gnuplot_script(spec));
  using Status = analysis::GnuplotRun::Status;
  if (run.status == Status::NotFound) return "gnuplot not found, convergence.png skipped";
  if (run.status == Status::Failed)
    return "gnuplot failed (exit status " + std::to_string(run.exit_code) +
           "), convergence.png skipped: " + run.messages;
  if (!fs::exists(png_path, ec)) return "gnuplot wrote no picture, convergence.png skipped";
  return "";
}

}  // namespace blocksim::tuning
