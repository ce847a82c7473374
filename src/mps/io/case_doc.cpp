// Generates the key reference of docs/case-format.md from the schema, so
// that the documentation lists exactly what the reader accepts.
#include <fmt/format.h>

#include "mps/io/case_reader.hpp"
#include "mps/io/case_schema.hpp"
#include "mps/io/toml_values.hpp"

namespace mps {
namespace {

std::string type_name(const io::ParamInfo& p) {
  switch (p.type) {
    case io::Type::real:
      return "float";
    case io::Type::integer:
      return "integer";
    case io::Type::boolean:
      return "boolean";
    case io::Type::string:
      return "string";
    case io::Type::choice:
      return "string";
    case io::Type::vector:
      return "array of `dimension` floats";
    case io::Type::string_list:
      return "array of strings";
  }
  return "?";
}

std::string allowed(const io::ParamInfo& p) {
  std::string s;
  if (p.type == io::Type::choice || p.type == io::Type::string_list ||
      p.type == io::Type::integer) {
    for (std::size_t i = 0; i < p.choices.size(); ++i)
      s += (i ? ", " : "") + (p.type == io::Type::integer ? p.choices[i] : io::quote(p.choices[i]));
  }
  const std::string b = io::describe_bounds(p);
  if (!b.empty()) s += (s.empty() ? "" : "; ") + b;
  return s;
}

std::string cell(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

template <class P>
std::string default_of(const P& p, const Case& c2, const Case& c3) {
  if (p.required) return "required";
  if (!p.default_doc.empty()) return p.default_doc;
  if (p.dim_default)
    return fmt::format("`{}` (2D), `{}` (3D)", io::format_value(p.dim_default(2)),
                       io::format_value(p.dim_default(3)));
  const std::string d2 = io::format_value(p.get(c2, 2));
  const std::string d3 = io::format_value(p.get(c3, 3));
  return d2 == d3 ? "`" + d2 + "`" : fmt::format("`{}` (2D), `{}` (3D)", d2, d3);
}

std::string row(const std::string& key, const io::ParamInfo& p, const std::string& def) {
  const std::string unit = p.unit.empty() ? "" : (p.unit == "l0" ? "multiple of l0" : p.unit);
  return fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", key, type_name(p), cell(def),
                     cell(allowed(p)), unit, cell(p.doc));
}

const char* kHeader =
    "| Key | Type | Default | Allowed | Unit | Description |\n"
    "|-----|------|---------|---------|------|-------------|\n";

}  // namespace

std::string case_schema_markdown() {
  const auto& schema = io::case_schema();
  Case c2, c3;
  c3.solver.dimension = 3;
  std::string out, section;
  for (const auto& p : schema.params) {
    const std::string s = p.key.substr(0, p.key.find('.'));
    if (s != section) {
      section = s;
      out += (out.empty() ? "" : "\n") + fmt::format("### [{}]\n\n", section) + kHeader;
    }
    out += row(p.key, p, default_of(p, c2, c3));
  }
  for (const auto& g : schema.groups) {
    out += fmt::format("\n### [[{}]]\n\n{}; any number of entries.\n\n", g.key, g.doc) + kHeader;
    Case with_entry;
    g.append_default(with_entry);
    for (const auto& p : g.params) {
      const std::string def =
          p.required ? "required" : "`" + io::format_value(p.get(with_entry, 0, 2)) + "`";
      out += row(p.key, p, def);
    }
  }
  return out;
}

}  // namespace mps
