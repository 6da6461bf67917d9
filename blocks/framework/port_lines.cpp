#include "blocks/framework/port_lines.hpp"

namespace blocksim {

namespace {

template <class Port>
std::vector<PortLine> lines_of(const std::vector<Port>& ports) {
  std::vector<PortLine> each;
  for (const Port& p : ports) {
    const std::string width = !p.doc.width.empty()  ? p.doc.width
                              : p.width == kInherit ? "inherited"
                                                    : std::to_string(p.width);
    each.push_back({p.name, width, p.doc.what});
  }
  std::vector<PortLine> out;
  for (size_t i = 0; i < each.size();) {
    const std::string& name = each[i].name;
    const std::string stem = name.size() > 1 && name.back() == '1' ? name.substr(0, name.size() - 1) : "";
    size_t k = i + 1;  // one past the last port of the run stem1, stem2, …
    while (!stem.empty() && k < each.size() && each[k].name == stem + std::to_string(k - i + 1) &&
           each[k].width == each[i].width && each[k].what == each[i].what) {
      ++k;
    }
    out.push_back(each[i]);
    if (k - i >= 2) out.back().name = stem + "1…" + stem + "n";
    i = k - i >= 2 ? k : i + 1;
  }
  return out;
}

}  // namespace

std::vector<PortLine> port_lines(const std::vector<InputPort>& ports) {
  return lines_of(ports);
}
std::vector<PortLine> port_lines(const std::vector<OutputPort>& ports) {
  return lines_of(ports);
}

}  // namespace blocksim
