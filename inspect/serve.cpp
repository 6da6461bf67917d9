#include "inspect/serve.hpp"

#include <httplib.h>
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "logio/log_reader.hpp"
#include "util/input_error.hpp"

namespace blocksim::inspect {

namespace fs = std::filesystem;

namespace {

// A PATH as served: a folder (anything below it), or one file (only itself).
struct Root {
  fs::path dir;   // canonical
  fs::path file;  // canonical; empty for a folder
};

bool inside(const fs::path& p, const fs::path& dir) {
  const auto [d, q] = std::mismatch(dir.begin(), dir.end(), p.begin(), p.end());
  return d == dir.end();
}

}  // namespace

struct PageServer::Impl {
  std::vector<Root> roots;
  Sources sources;
  PageOptions options;
  httplib::Server server;
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const Table>> tables;  // by resolved file, read on first use

  std::shared_ptr<const Table> table(const std::string& file) {
    std::lock_guard<std::mutex> lock(mutex);
    auto& t = tables[file];
    if (!t) t = std::make_shared<const Table>(read_log_table(file));
    return t;
  }
};

PageServer::PageServer(const std::vector<std::string>& paths, Sources sources, PageOptions options)
    : impl_(std::make_unique<Impl>()) {
  for (const auto& p : paths) {
    const fs::path c = fs::canonical(p);
    impl_->roots.push_back(fs::is_directory(c) ? Root{c, {}} : Root{c.parent_path(), c});
  }
  impl_->sources = std::move(sources);
  impl_->options = std::move(options);
  impl_->options.served_id = [this](const ScopeSource& s) { return id_of(s); };
}

PageServer::~PageServer() = default;

std::string PageServer::id_of(const ScopeSource& s) const {
  const fs::path c = fs::canonical(s.path);
  for (std::size_t k = 0; k < impl_->roots.size(); ++k) {
    const Root& r = impl_->roots[k];
    if (r.file.empty() ? inside(c, r.dir) : c == r.file)
      return std::to_string(k) + "/" + fs::relative(c, r.dir).generic_string();
  }
  return "";
}

std::string PageServer::resolve(const std::string& id) const {
  const auto slash = id.find('/');
  if (slash == std::string::npos || slash == 0) return "";
  std::size_t k = 0;
  for (std::size_t i = 0; i < slash; ++i) {
    if (id[i] < '0' || id[i] > '9') return "";
    k = k * 10 + static_cast<std::size_t>(id[i] - '0');
    if (k >= impl_->roots.size()) return "";
  }
  const fs::path rel(id.substr(slash + 1));
  if (rel.empty() || rel.is_absolute() || id.find('\0') != std::string::npos) return "";
  for (const auto& part : rel)
    if (part == ".." || part == ".") return "";
  const Root& r = impl_->roots[k];
  std::error_code ec;
  const fs::path c = fs::canonical(r.dir / rel, ec);  // follows links: one out of the folder is refused too
  if (ec || !fs::is_regular_file(c, ec)) return "";
  if (r.file.empty() ? !inside(c, r.dir) : c != r.file) return "";
  return c.string();
}

void PageServer::bind(int port) {
  auto& svr = impl_->server;
  svr.Get("/", [this](const httplib::Request&, httplib::Response& res) {
    try {
      res.set_content(page_html(impl_->sources, impl_->options), "text/html; charset=utf-8");
    } catch (const std::exception& e) {
      res.status = 500;
      res.set_content(e.what(), "text/plain");
    }
  });
  svr.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& res) { res.status = 204; });  // none
  svr.Get("/window", [this](const httplib::Request& req, httplib::Response& res) {
    const std::string file = resolve(req.get_param_value("src"));
    if (file.empty()) {
      res.status = 403;
      res.set_content("not a log of the served folders", "text/plain");
      return;
    }
    try {
      const double t0 = std::stod(req.get_param_value("t0")), t1 = std::stod(req.get_param_value("t1"));
      res.set_content(window_json(*impl_->table(file), t0, t1, impl_->options.resolution), "application/json");
    } catch (const InputError& e) {
      res.status = 422;
      res.set_content(e.formatted(), "text/plain");
    } catch (const std::exception& e) {
      res.status = 400;
      res.set_content(std::string("bad window: ") + e.what(), "text/plain");
    }
  });
  svr.Get(R"(/files/(.*))", [this](const httplib::Request& req, httplib::Response& res) {
    const std::string file = resolve(req.matches[1].str());
    if (file.empty()) {
      res.status = 403;
      res.set_content("not a file of the served folders", "text/plain");
      return;
    }
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    res.set_content(text.str(), "application/octet-stream");
  });
  // httplib's default also sets SO_REUSEPORT, with which a second server would share a port in use
  // instead of being refused; SO_REUSEADDR alone lets a restarted server take its port back at once.
  svr.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  const std::string where = "127.0.0.1:" + std::to_string(port);
  if (!svr.bind_to_port("127.0.0.1", port))
    throw InputError({where, 0, 0}, "cannot listen there: the port is in use or not allowed (choose another with --port)");
}

void PageServer::run() {
  // SIGINT and SIGTERM are taken by a thread of their own, which stops the server: none of the server's
  // threads is interrupted in a system call, and stop() is not called from a signal handler.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::atomic<bool> signalled{false};
  std::thread waiter([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    signalled = true;
    impl_->server.stop();
  });
  impl_->server.listen_after_bind();
  // stopped otherwise than by a signal (a listening error): wake the waiter up
  if (!signalled) pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  pthread_sigmask(SIG_UNBLOCK, &stop_signals, nullptr);
}

}  // namespace blocksim::inspect
