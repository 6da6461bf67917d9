#include "tuning/pso/checkpoint.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <istream>
#include <ostream>
#include <span>
#include <sstream>
#include <string_view>
#include <vector>

namespace blocksim::pso {

namespace {

constexpr std::string_view kMagic = "blocksim-pso-checkpoint 1";

void put(std::string& out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void put_hex(std::string& out, std::uint64_t v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, 16);
  out.append(buf, r.ptr);
}

template <class Range>
void put_all(std::string& out, const Range& values) {
  for (const double v : values) {
    out += ' ';
    put(out, v);
  }
}

// Free text (names, identity) kept on one line: backslash and newline escaped.
std::string escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// Splits a line at spaces.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

class Reader {
 public:
  Reader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(source_ + ":" + std::to_string(line_no_) + ": " + what);
  }
  // The next line; fails at end of file (a checkpoint always ends with "end").
  std::string_view next() {
    if (!std::getline(in_, line_)) fail("truncated checkpoint (no 'end' line)");
    ++line_no_;
    return line_;
  }
  // The next line, split, checked to start with `key` and to have `count` values after it (any if npos).
  std::vector<std::string_view> expect(std::string_view key, std::size_t count = std::string_view::npos) {
    auto w = words(next());
    if (w.empty() || w[0] != key) fail("expected '" + std::string(key) + "'");
    if (count != std::string_view::npos && w.size() != count + 1)
      fail("'" + std::string(key) + "' needs " + std::to_string(count) + " values");
    return w;
  }
  double number(std::string_view s) const {
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) fail("bad number '" + std::string(s) + "'");
    return v;
  }
  std::uint64_t integer(std::string_view s, int base = 10) const {
    std::uint64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v, base);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) fail("bad integer '" + std::string(s) + "'");
    return v;
  }
  void numbers(std::string_view key, std::size_t count, double* out) {
    const auto w = expect(key, count);
    for (std::size_t k = 0; k < count; ++k) out[k] = number(w[k + 1]);
  }
  // Positions and velocities: a swarm only ever holds finite ones (it starts in the box and clamps each
  // move).
  void finite_numbers(std::string_view key, std::size_t count, double* out) {
    numbers(key, count, out);
    for (std::size_t k = 0; k < count; ++k)
      if (!std::isfinite(out[k])) fail("'" + std::string(key) + "' values must be finite");
  }
  std::size_t scalar(std::string_view state_key) {
    const auto w = expect("state", 2);
    if (w[1] != state_key) fail("expected 'state " + std::string(state_key) + "'");
    return integer(w[2]);
  }
  double real(std::string_view state_key) {
    const auto w = expect("state", 2);
    if (w[1] != state_key) fail("expected 'state " + std::string(state_key) + "'");
    return number(w[2]);
  }

 private:
  std::istream& in_;
  std::string source_;
  std::string line_;
  std::size_t line_no_ = 0;
};

}  // namespace

std::string spec_text(const Problem& p, const Options& o) {
  std::string s;
  s += "dimension " + std::to_string(p.dimension()) + "\n";
  s += "lower";
  put_all(s, p.lower);
  s += "\nupper";
  put_all(s, p.upper);
  s += "\nlog";
  for (std::size_t d = 0; d < p.dimension(); ++d) s += p.is_log(d) ? " 1" : " 0";
  s += "\n";
  for (std::size_t d = 0; d < p.names.size(); ++d)
    s += "name " + std::to_string(d) + " " + escape(p.names[d]) + "\n";
  s += "identity " + escape(p.identity) + "\n";
  s += "particles " + std::to_string(o.particles) + "\n";
  s += "iterations " + std::to_string(o.iterations) + "\n";
  s += "variant " + std::string(to_string(o.variant)) + "\n";
  s += "topology " + std::string(to_string(o.topology)) + "\n";
  s += "w";
  put_all(s, std::initializer_list<double>{o.w_start, o.w_end});
  s += "\nc";
  put_all(s, std::initializer_list<double>{o.c1, o.c2});
  s += "\nvmax";
  put_all(s, std::initializer_list<double>{o.vmax});
  s += "\nbounds " + std::string(to_string(o.bounds)) + "\n";
  s += "stall " + std::to_string(o.stall_iterations);
  put_all(s, std::initializer_list<double>{o.stall_tolerance});
  s += "\npenalty";
  put_all(s, std::initializer_list<double>{o.penalty});
  s += "\nseed " + std::to_string(o.seed) + "\n";
  return s;
}

std::uint64_t fingerprint(const Problem& problem, const Options& options) {
  return fnv1a(spec_text(problem, options));
}

void write_checkpoint(std::ostream& out, const Problem& problem, const Options& options, const State& st) {
  const std::string spec = spec_text(problem, options);
  const std::size_t dim = problem.dimension();
  std::string s;
  s += kMagic;
  s += "\nfingerprint ";
  put_hex(s, fnv1a(spec));
  s += "\n";
  std::istringstream lines(spec);
  for (std::string line; std::getline(lines, line);) s += "spec " + line + "\n";
  s += "state iteration " + std::to_string(st.iteration) + "\n";
  s += "state evaluations " + std::to_string(st.evaluations) + "\n";
  s += "state failures " + std::to_string(st.failures) + "\n";
  s += "state seconds ";
  put(s, st.seconds);
  s += "\nstate gbest_value ";
  put(s, st.gbest_value);
  s += "\ngbest";
  put_all(s, st.gbest);
  s += "\n";
  for (std::size_t i = 0; i < st.pbest_value.size(); ++i) {
    const auto row = [&](const std::vector<double>& a) {
      return std::span<const double>(a.data() + i * dim, dim);
    };
    s += "particle ";
    s += std::to_string(i);
    s += ' ';
    put(s, st.pbest_value[i]);
    s += "\nx";
    put_all(s, row(st.x));
    s += "\nv";
    put_all(s, row(st.v));
    s += "\np";
    put_all(s, row(st.pbest));
    s += "\nrng";
    for (const std::uint64_t word : st.rng[i].state()) {
      s += ' ';
      put_hex(s, word);
    }
    s += "\n";
  }
  for (const IterationRecord& r : st.history) {
    s += "history ";
    s += std::to_string(r.iteration);
    put_all(s, std::initializer_list<double>{r.best, r.swarm_best, r.mean, r.worst});
    s += ' ';
    s += std::to_string(r.evaluations);
    s += ' ';
    s += std::to_string(r.failures);
    put_all(s, std::initializer_list<double>{r.seconds});
    s += "\n";
  }
  s += "end\n";
  out << s;
}

State read_checkpoint(std::istream& in, const Problem& problem, const Options& options,
                      const std::string& source) {
  Reader r(in, source);
  if (r.next() != kMagic)
    r.fail("not a blocksim PSO checkpoint (first line must be '" + std::string(kMagic) + "')");
  const std::uint64_t stored_fp = r.integer(r.expect("fingerprint", 1)[1], 16);
  // Compare the spec line by line so the message can say what changed, not only that something did.
  const std::string expected = spec_text(problem, options);
  std::istringstream want(expected);
  std::string stored;
  for (std::string line; std::getline(want, line);) {
    const std::string_view got = r.next();
    if (got.substr(0, 5) != "spec ") r.fail("checkpoint has fewer spec lines than this run");
    const std::string_view have = got.substr(5);
    stored += std::string(have) + "\n";
    if (have != line) {
      const std::string key = line.substr(0, line.find(' '));
      r.fail("checkpoint was written for a different problem or options: '" + std::string(have) +
             "' in the checkpoint, '" + line + "' in this run (refusing to resume; key '" + key + "')");
    }
  }
  if (stored_fp != fnv1a(stored)) r.fail("fingerprint does not match the spec lines (corrupt file)");

  const std::size_t dim = problem.dimension(), n = options.particles;
  State st;
  st.iteration = r.scalar("iteration");
  // Also bounds the history read below (a huge count would be a huge allocation).
  if (st.iteration > options.iterations)
    r.fail("iteration " + std::to_string(st.iteration) + " is past the run's " +
           std::to_string(options.iterations) + " iterations");
  st.evaluations = r.scalar("evaluations");
  st.failures = r.scalar("failures");
  st.seconds = r.real("seconds");
  if (!(st.seconds >= 0.0) || !std::isfinite(st.seconds)) r.fail("seconds must be a finite number >= 0");
  // Values: +inf until a particle is evaluated; never NaN (a NaN objective never becomes a best).
  st.gbest_value = r.real("gbest_value");
  if (std::isnan(st.gbest_value)) r.fail("gbest_value must not be nan");
  st.gbest.resize(dim);
  r.finite_numbers("gbest", dim, st.gbest.data());
  st.x.resize(n * dim);
  st.v.resize(n * dim);
  st.pbest.resize(n * dim);
  st.pbest_value.resize(n);
  st.rng.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto head = r.expect("particle", 2);
    if (r.integer(head[1]) != i) r.fail("expected particle " + std::to_string(i));
    st.pbest_value[i] = r.number(head[2]);
    if (std::isnan(st.pbest_value[i])) r.fail("a particle's best value must not be nan");
    r.finite_numbers("x", dim, &st.x[i * dim]);
    r.finite_numbers("v", dim, &st.v[i * dim]);
    r.finite_numbers("p", dim, &st.pbest[i * dim]);
    const auto w = r.expect("rng", 4);
    Xoshiro256ss::State s{};
    for (std::size_t k = 0; k < 4; ++k) s[k] = r.integer(w[k + 1], 16);
    if (s == Xoshiro256ss::State{}) r.fail("all-zero random state");
    st.rng[i] = Xoshiro256ss(s);
  }
  st.history.reserve(st.iteration);
  for (std::size_t k = 0; k < st.iteration; ++k) {
    const auto w = r.expect("history", 8);
    IterationRecord h;
    h.iteration = r.integer(w[1]);
    h.best = r.number(w[2]);
    h.swarm_best = r.number(w[3]);
    h.mean = r.number(w[4]);
    h.worst = r.number(w[5]);
    h.evaluations = r.integer(w[6]);
    h.failures = r.integer(w[7]);
    h.seconds = r.number(w[8]);
    if (h.iteration != k + 1) r.fail("history out of order");
    st.history.push_back(h);
  }
  if (r.next() != "end") r.fail("expected 'end'");
  return st;
}

void save_checkpoint(const std::filesystem::path& path, const Problem& problem, const Options& options,
                     const State& state) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw CheckpointError("cannot write checkpoint " + tmp.string());
    write_checkpoint(out, problem, options, state);
    out.flush();
    if (!out) throw CheckpointError("error writing checkpoint " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);  // atomic replacement on POSIX file systems
  if (ec)
    throw CheckpointError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

State load_checkpoint(const std::filesystem::path& path, const Problem& problem, const Options& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot read checkpoint " + path.string());
  return read_checkpoint(in, problem, options, path.string());
}

}  // namespace blocksim::pso
