#pragma once
// `blocksim inspect PATH… --serve`: the same page over HTTP on the loopback interface (Debian's cpp-httplib),
// plus what a file cannot hold: on zoom the page asks GET /window?src=ID&t0=A&t1=B and gets the rows of that
// time window, at full resolution when they fit (else their envelope), and GET /files/ID gives a log itself.
// An ID is K/RELATIVE: the K-th PATH and a path below it. Nothing outside the PATHs is ever read: an ID with
// an absolute path, a `..` (also percent-encoded: the server decodes before it looks) or a link out of its
// folder is refused with 403.
#include <memory>
#include <string>
#include <vector>

#include "inspect/discover.hpp"
#include "inspect/page_writer.hpp"

namespace blocksim::inspect {

class PageServer {
 public:
  PageServer(const std::vector<std::string>& paths, Sources sources, PageOptions options);
  ~PageServer();
  PageServer(const PageServer&) = delete;
  PageServer& operator=(const PageServer&) = delete;

  // Listens on 127.0.0.1:port; a port in use (or not allowed) is an InputError at "127.0.0.1:PORT".
  void bind(int port);
  // Serves until SIGINT or SIGTERM.
  void run();

  // The file a served ID names, or "" when it names none or would leave its folder.
  std::string resolve(const std::string& id) const;
  // The ID of a discovered scope.
  std::string id_of(const ScopeSource& s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace blocksim::inspect
