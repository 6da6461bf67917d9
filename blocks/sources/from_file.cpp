// A signal read from a CSV file, as Simulink's From File / From Workspace: measured data, or a scope's log of
// an earlier run (CSV, MAT or HDF5), played back as a function of time.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>

#include "blocks/math/breakpoints.hpp"
#include "blocks/sources/csv_signal.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {

enum class Extrapolation { Hold, Zero, Error };

Extrapolation extrapolation_of(const Params& p) {
  const std::string& e = p.string("extrapolation");
  if (e == "hold") return Extrapolation::Hold;
  if (e == "zero") return Extrapolation::Zero;
  if (e == "error") return Extrapolation::Error;
  p.fail("extrapolation", "must be 'hold', 'zero' or 'error', not '" + e + "'");
}

bool zoh_of(const Params& p) {
  const std::string& mode = p.string("interpolation");
  if (mode != "linear" && mode != "zoh")
    p.fail("interpolation", "must be 'linear' or 'zoh' (zero-order hold), not '" + mode + "'");
  return mode == "zoh";
}

class FromFile final : public Block {
 public:
  explicit FromFile(const Params& p)
      : signal_(load_csv_signal(p)),
        zoh_(zoh_of(p)),
        extrapolation_(extrapolation_of(p)),
        block_loc_(p.block_loc()),
        block_name_(p.block_name()) {
    const CsvSignal& s = *signal_;
    // Built here, once: BlockIo::fault takes a pointer that must outlive the run, and the step loop must
    // not allocate.
    before_fault_ = "the time is before the first row of '" + s.file + "' (t=" + format_number(s.times(0)) +
                    ") and extrapolation is 'error': start the file at t=0, or use 'hold' or 'zero',";
    after_fault_ = "the time is past the last row of '" + s.file +
                   "' (t=" + format_number(s.times(s.knots() - 1)) +
                   ") and extrapolation is 'error': give rows up to t_end, shorten t_end, or use 'hold' or "
                   "'zero',";
    add_output("y", s.width, {"the file's columns at t", "number of columns read"});
  }

  // As in piecewise: the knot and the segment are chosen at t_major and every knot is a breakpoint, so a
  // solver step never straddles a row, the stage that ends a step on a jump still sees the segment of that
  // step, and the step that starts there sees the new one. Within a linear segment the value follows t.
  void outputs(const BlockIo& io) const override {
    const CsvSignal& s = *signal_;
    const Eigen::Index last = s.knots() - 1;
    if (io.t_major < s.times(0)) return extrapolate(io, s.left_at(0), before_fault_);
    // Past the last row the stages of the step that leaves it already see the extrapolation, while the
    // row itself (t == its time) is still read exactly.
    if (io.t > s.times(last)) return extrapolate(io, s.right_at(last), after_fault_);
    if (io.t_major >= s.times(last)) return copy(io, s.right_at(last));
    const Eigen::Index k = segment(s.times, io.t_major);  // t_k <= t_major < t_k+1
    if (zoh_) return copy(io, s.right_at(k));
    const double f = std::clamp(fraction(s.times, k, io.t), 0.0, 1.0);
    // At the next row itself (an interpolated log row, a stage that ends the step) its value exactly, which
    // y0 + 1·(y1 − y0) need not round to.
    if (f == 1) return copy(io, s.left_at(k + 1));
    const double* y0 = s.right_at(k);
    const double* y1 = s.left_at(k + 1);
    auto y = io.out(0);
    for (size_t j = 0; j < y.size(); ++j) y[j] = y0[j] + f * (y1[j] - y0[j]);
  }

  // The rows where the output has a corner or a jump, in (0, t_end]: with linear interpolation every row;
  // with zoh the rows where the held value changes. Both: the first row when the value before it differs
  // (extrapolation zero or error), the last when the one after it does.
  void breakpoints(double t_end, std::vector<double>& times) const override {
    const CsvSignal& s = *signal_;
    const Eigen::Index last = s.knots() - 1;
    const size_t before = times.size();
    const auto changes_at = [&](Eigen::Index k) {
      if (!zoh_ && last > 0) return true;  // one row is a constant, linear or not
      if (k == 0)  // from the value before the file (hold: its first row) to the value from its first time on
        return extrapolation_ != Extrapolation::Hold ||
               !std::equal(s.right_at(0), s.right_at(0) + s.width, s.left_at(0));
      return !std::equal(s.right_at(k), s.right_at(k) + s.width, s.right_at(k - 1));
    };
    for (Eigen::Index k = 0; k <= last && s.times(k) <= t_end; ++k) {
      const bool jump_after_end = k == last && extrapolation_ != Extrapolation::Hold;
      if (!(s.times(k) > 0) || !(changes_at(k) || jump_after_end)) continue;
      times.push_back(s.times(k));
      if (static_cast<double>(times.size() - before) > kMaxBreakpoints) {
        times.resize(before);
        throw InputError(block_loc_, block_prefix(block_name_) + "'" + s.file +
                                         "' has more than 1e7 rows before t_end, and each is a solver "
                                         "breakpoint: resample the file, or shorten t_end");
      }
    }
  }

 private:
  void extrapolate(const BlockIo& io, const double* held, const std::string& fault) const {
    switch (extrapolation_) {
      case Extrapolation::Hold:
        return copy(io, held);
      case Extrapolation::Zero:
        for (double& v : io.out(0)) v = 0;
        return;
      case Extrapolation::Error:
        io.fault(fault.c_str());
        for (double& v : io.out(0)) v = std::numeric_limits<double>::quiet_NaN();  // stops the run
        return;
    }
  }

  static void copy(const BlockIo& io, const double* values) {
    auto y = io.out(0);
    std::copy(values, values + y.size(), y.begin());
  }

  std::shared_ptr<const CsvSignal> signal_;  // shared by every Context of the diagram
  bool zoh_;
  Extrapolation extrapolation_;
  SourceLoc block_loc_;
  std::string block_name_;
  std::string before_fault_, after_fault_;
};

}  // namespace

BlockInfo from_file_info() {
  return {
      .type = "from_file",
      .doc = R"(A signal read from a CSV file, as Simulink's From File / From Workspace: measured data, or
          the file a scope wrote in an earlier run (CSV, MAT or HDF5, by its extension), which it reads as it
          is and reproduces exactly at its rows. The first line names the columns; each row is a time and the values there; the output is
          the chosen columns (all but time by default), interpolated linearly between the rows or held from
          each row to the next (interpolation: zoh). Two rows at one time are a jump there: the first row's
          value is approached from before, the last one's holds from that time on. Before the first row and
          after the last the end row holds (extrapolation: hold), the output is 0 (zero), or the run stops
          with an error naming the block and the time (error). Every row where the output has a corner or a
          jump is a solver breakpoint. The file is read and checked once, when the diagram is loaded: a cell
          that is not a finite number (a gap), a ragged row or a time that goes back is an error at its line
          and column.)",
      .params =
          {required_param("file", ParamType::Path,
                          "CSV file (or a scope's .mat or .h5 log), relative to the diagram's folder"),
           param("time_column", ParamType::String, "t",
                 "the column holding time in s (a unit in the header is allowed: t[s])"),
           param("columns", ParamType::StringList, "",
                 "the columns to output, in order (default: every column but time)"),
           param("interpolation", ParamType::String, "linear",
                 "'linear' (straight lines between the rows) or 'zoh' (each row's value until the next)"),
           param("extrapolation", ParamType::String, "hold",
                 "before the first row and after the last: 'hold' (the end row), 'zero' or 'error' (the "
                 "run stops)")},
      .sample_time = SampleTime::Continuous,
      .example = "{file: examples/data/motor_voltage.csv, columns: [V]}",
      .make = factory<FromFile>};
}

}  // namespace blocksim
