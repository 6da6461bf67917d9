#pragma once
// The files the inspector's page is made of, compiled in at build time (inspect/page/embed.cmake):
// "inspector.html", "inspector.js", "inspector.css" from inspect/page/, and Debian's libjs-dygraphs
// "dygraph.min.js" and "dygraph.min.css".
#include <string_view>

namespace blocksim::inspect {

std::string_view page_asset(std::string_view name);

}  // namespace blocksim::inspect
