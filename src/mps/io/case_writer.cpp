#include <fmt/format.h>

#include "mps/io/atomic_file.hpp"
#include "mps/io/case_reader.hpp"
#include "mps/io/case_schema.hpp"
#include "mps/io/toml_values.hpp"

namespace mps {
namespace {

std::string section_of(const std::string& key) {
  return key.substr(0, key.find('.'));
}
std::string leaf_of(const std::string& key) {
  return key.substr(key.find('.') + 1);
}

std::string comment(const io::ParamInfo& p) {
  return p.unit.empty() || p.unit == "l0" ? p.doc : fmt::format("{} [{}]", p.doc, p.unit);
}

}  // namespace

std::string resolved_case_toml(const Case& c) {
  const auto& schema = io::case_schema();
  const int dim = c.solver.dimension;
  std::string out =
      "# Resolved case: every key, with the defaults filled in.\n"
      "# mps run of this file repeats the run that wrote it.\n";
  if (!c.source_file.empty()) out += "# Source: " + c.source_file + "\n";
  std::string section;
  for (const auto& p : schema.params) {
    if (section_of(p.key) != section) {
      section = section_of(p.key);
      out += "\n[" + section + "]\n";
    }
    out +=
        fmt::format("{} = {}  # {}\n", leaf_of(p.key), io::format_value(p.get(c, dim)), comment(p));
  }
  for (const auto& g : schema.groups) {
    for (std::size_t i = 0; i < g.size(c); ++i) {
      out += "\n[[" + g.key + "]]  # " + g.doc + "\n";
      for (const auto& p : g.params)
        out +=
            fmt::format("{} = {}  # {}\n", p.key, io::format_value(p.get(c, i, dim)), comment(p));
    }
  }
  return out;
}

void write_resolved_case(const Case& c, const std::string& path) {
  io::write_file_atomic(path, resolved_case_toml(c));
}

}  // namespace mps
