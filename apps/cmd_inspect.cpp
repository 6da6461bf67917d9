// `blocksim inspect PATH… [-o FILE.html | --serve [--port N]] [--resolution N] [--title TEXT]`: one
// self-contained HTML page to browse, overlay, zoom and compare every scope of the runs found under PATH…
// (inspect/), written to a file or served on the loopback interface (inspect/serve.hpp).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "inspect/discover.hpp"
#include "inspect/page_writer.hpp"
#include "inspect/serve.hpp"
#include "util/input_error.hpp"

namespace blocksim::apps {

namespace {
struct InspectArgs {
  std::vector<std::string> paths;
  std::string out = "inspector.html";
  std::size_t resolution = inspect::kDefaultResolution;
  std::string title;
  bool serve = false;
  int port = 8765;
};

int run_inspect(const InspectArgs& a) {
  try {
    const inspect::Sources sources = inspect::discover(a.paths);
    inspect::PageOptions o;
    o.resolution = a.resolution;
    o.title = a.title.empty() ? "blocksim inspector: " + [&] {
      std::string s;
      for (const auto& p : a.paths) s += (s.empty() ? "" : ", ") + p;
      return s;
    }() : a.title;
    if (a.serve) {
      inspect::PageServer server(a.paths, sources, o);
      server.bind(a.port);
      std::cout << "serving " << sources.scopes.size() << " scopes at http://127.0.0.1:" << a.port
                << "/ (Ctrl-C stops)" << std::endl;
      server.run();
      return 0;
    }
    inspect::write_page(sources, o, a.out);
    std::cout << "wrote " << a.out << " (" << sources.scopes.size() << " scopes, "
              << std::filesystem::file_size(a.out) / 1024 << " KiB)\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << e.formatted() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << a.out << ": error: " << e.what() << "\n";
    return 1;
  }
}
}  // namespace

void add_inspect_command(CLI::App& app, int& status) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inspect", "One HTML page (no server, no network) to browse, overlay, zoom and compare the scopes of runs");
  cmd->add_option("path", args->paths,
                  "Scope logs (CSV with first column t, .h5, .mat), run folders or study output folders")
      ->required();
  CLI::Option* out = cmd->add_option("-o,--out", args->out, "The page to write")->default_val("inspector.html");
  cmd->add_option("--resolution", args->resolution,
                  "Envelope buckets per scope: a longer scope keeps each bucket's min and max")
      ->default_val(inspect::kDefaultResolution)
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 24));
  cmd->add_option("--title", args->title, "The page's title (default: the paths)");
  cmd->add_flag("--serve", args->serve,
                "Serve the page on 127.0.0.1 instead, with each zoomed window at full resolution")
      ->excludes(out);
  cmd->add_option("--port", args->port, "The port of --serve")->default_val(8765)->check(CLI::Range(1, 65535));
  cmd->callback([args, &status] { status = run_inspect(*args); });
}

}  // namespace blocksim::apps
