// blocksim convert FILE --to csv|mat|h5 [-o OUT] [--mat-version 5|7.3] [--compression N]: a scope log from one
// format to another (README, "Scopes"), through the readers of logio/log_reader.hpp and the same writers
// a run uses, so a converted file is what the run would have written.
#include <filesystem>
#include <iostream>

#include "apps/commands.hpp"
#include "apps/cli_common.hpp"
#include "scheduler/log_options.hpp"
#include "logio/log_reader.hpp"

namespace blocksim::apps {

namespace {

struct ConvertArgs {
  std::string file, to, out;
  double mat_version = 7.3;
  int compression = 0;
};

int convert(const ConvertArgs& a) {
  const SourceLoc cli{"<command line>", 0, 0};
  const LogFormat to = require_log_format(a.to, cli);
  if (a.mat_version != 5 && a.mat_version != 7.3) throw InputError(cli, "--mat-version must be 5 or 7.3");
  std::string scope = std::filesystem::path(a.file).stem().string();
  Table table;
  switch (log_format_of(a.file)) {
    case LogFormat::H5:
      table = read_h5_log(a.file, &scope);
      break;
    case LogFormat::Mat:
      table = read_mat_log(a.file, &scope);
      break;
    case LogFormat::Csv:
      table = read_log_table(a.file);
      break;
  }
  std::string in = a.file;
  if (in.ends_with(".partial")) in.resize(in.size() - 8);
  const std::string out = a.out.empty() ? log_file_name(in, to) : a.out;
  if (std::filesystem::exists(out) && std::filesystem::equivalent(out, a.file))
    throw InputError(cli, "'" + a.file + "' is the output file already; name another with -o");

  LogOptions options;
  options.mat_version = a.mat_version == 5 ? MatVersion::V5 : MatVersion::V73;
  options.compression = a.compression;
  const auto writer = make_log_writer(to, options);
  const std::vector<std::string> labels(table.names.begin() + 1, table.names.end());
  const std::string partial = out + ".partial";  // renamed once complete, as a run's logs are
  writer->open(partial, scope, labels);
  // the table is column-major, the writer takes rows: a block of them at a time
  constexpr size_t kBlock = 4096;
  const size_t cols = table.columns();
  std::vector<double> rows;
  bool ok = true;
  for (size_t r0 = 0; ok && r0 < table.rows; r0 += kBlock) {
    const size_t n = std::min(kBlock, table.rows - r0);
    rows.resize(n * cols);
    for (size_t r = 0; r < n; ++r)
      for (size_t c = 0; c < cols; ++c) rows[r * cols + c] = table.data[c * table.rows + r0 + r];
    ok = writer->append(rows.data(), n);
  }
  ok = writer->close() && ok;
  if (!ok) throw std::runtime_error(writer->error());
  std::filesystem::rename(partial, out);
  std::cout << out << ": " << table.rows << " rows\n";
  return 0;
}

}  // namespace

void add_convert_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("convert", "Convert a scope log between CSV, MAT-file and HDF5");
  auto a = std::make_shared<ConvertArgs>();
  cmd->add_option("file", a->file, "Scope log (.csv, .mat or .h5; a .partial one too)")->required();
  cmd->add_option("--to", a->to, "Format to write: csv, mat or h5")->required();
  cmd->add_option("-o,--out", a->out, "Output file (default: FILE with the format's extension)");
  cmd->add_option("--mat-version", a->mat_version, "MAT-file version of --to mat: 7.3 (default) or 5");
  cmd->add_option("--compression", a->compression, "Deflate level of --to mat and h5 (0: none)")
      ->check(CLI::Range(0, 9));
  cmd->callback([a, &status] { status = guarded([&] { return convert(*a); }); });
}

}  // namespace blocksim::apps
