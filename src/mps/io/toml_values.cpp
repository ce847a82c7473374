#include "mps/io/toml_values.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <sstream>

namespace mps::io {
namespace {

std::string join_quoted(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quote(v[i]);
  return s;
}

std::string join_plain(const std::vector<std::string>& v, const char* last_sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += (i + 1 == v.size()) ? last_sep : ", ";
    s += v[i];
  }
  return s;
}

Converted fail(std::string reason) {
  return Converted{std::nullopt, std::move(reason)};
}

/// A number node as a double; integers are accepted where floats are expected.
std::optional<double> number_of(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

std::string check_bounds(const ParamInfo& p, double x) {
  const bool lo_ok = !p.lo || (p.lo->strict ? x > p.lo->value : x >= p.lo->value);
  const bool hi_ok = !p.hi || (p.hi->strict ? x < p.hi->value : x <= p.hi->value);
  return lo_ok && hi_ok ? std::string() : "must be " + describe_bounds(p);
}

Converted convert_real(const ParamInfo& p, const toml::node& n) {
  const auto x = number_of(n);
  if (!x) return fail("expected a number");
  if (!std::isfinite(*x)) return fail("must be a finite number");
  if (auto r = check_bounds(p, *x); !r.empty()) return fail(r);
  return Converted{Value(*x), {}};
}

Converted convert_integer(const ParamInfo& p, const toml::node& n) {
  const auto* i = n.as_integer();
  if (!i) return fail("expected an integer");
  const std::int64_t x = i->get();
  if (!p.choices.empty()) {
    bool found = false;
    for (const auto& c : p.choices) found = found || c == std::to_string(x);
    if (!found) return fail("must be " + join_plain(p.choices, " or "));
  }
  if (auto r = check_bounds(p, static_cast<double>(x)); !r.empty()) return fail(r);
  // int fields: keep values representable.
  if (x < -2147483647 || x > 2147483647) return fail("is out of the integer range");
  return Converted{Value(x), {}};
}

Converted convert_choice(const ParamInfo& p, const toml::node& n) {
  const auto* s = n.as_string();
  if (!s) return fail("expected a string, one of " + join_quoted(p.choices));
  for (const auto& c : p.choices)
    if (c == s->get()) return Converted{Value(std::string(s->get())), {}};
  return fail("must be one of " + join_quoted(p.choices));
}

Converted convert_vector(const ParamInfo& p, const toml::node& n, int dim) {
  const auto* a = n.as_array();
  const std::string expected =
      fmt::format("expected an array of {} numbers (dimension {})", dim, dim);
  if (!a) return fail(expected);
  if (static_cast<int>(a->size()) != dim)
    return fail(fmt::format("has {} entries, expected {} (dimension {})", a->size(), dim, dim));
  std::vector<double> x;
  for (const auto& e : *a) {
    const auto v = number_of(e);
    if (!v) return fail(expected);
    if (!std::isfinite(*v)) return fail("entries must be finite numbers");
    if (auto r = check_bounds(p, *v); !r.empty()) return fail("entries " + r);
    x.push_back(*v);
  }
  return Converted{Value(std::move(x)), {}};
}

Converted convert_string_list(const ParamInfo& p, const toml::node& n) {
  const auto* a = n.as_array();
  const std::string expected = "expected an array of strings from " + join_quoted(p.choices);
  if (!a) return fail(expected);
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& e : *a) {
    const auto* s = e.as_string();
    if (!s) return fail(expected);
    const std::string v(s->get());
    bool known = p.choices.empty();
    for (const auto& c : p.choices) known = known || c == v;
    if (!known) return fail(quote(v) + " is not one of " + join_quoted(p.choices));
    if (!seen.insert(v).second) return fail("lists " + quote(v) + " twice");
    out.push_back(v);
  }
  return Converted{Value(std::move(out)), {}};
}

}  // namespace

Converted convert(const ParamInfo& p, const toml::node& n, int dim) {
  switch (p.type) {
    case Type::real:
      return convert_real(p, n);
    case Type::integer:
      return convert_integer(p, n);
    case Type::boolean:
      if (const auto* b = n.as_boolean()) return Converted{Value(b->get()), {}};
      return fail("expected true or false");
    case Type::string:
      if (const auto* s = n.as_string()) return Converted{Value(std::string(s->get())), {}};
      return fail("expected a string");
    case Type::choice:
      return convert_choice(p, n);
    case Type::vector:
      return convert_vector(p, n, dim);
    case Type::string_list:
      return convert_string_list(p, n);
  }
  return fail("unsupported type");
}

std::string describe_bounds(const ParamInfo& p) {
  std::string s;
  if (p.lo) s += fmt::format("{} {}", p.lo->strict ? ">" : ">=", p.lo->value);
  if (p.hi) {
    if (!s.empty()) s += " and ";
    s += fmt::format("{} {}", p.hi->strict ? "<" : "<=", p.hi->value);
  }
  return s;
}

std::string format_real(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  // Shortest text that reads back to the same Real: exact round trips.
  std::string s = fmt::format("{}", static_cast<Real>(x));
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20 || c == 0x7f)
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
        else
          out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string format_value(const Value& v) {
  struct Visitor {
    std::string operator()(double x) const { return format_real(x); }
    std::string operator()(std::int64_t x) const { return std::to_string(x); }
    std::string operator()(bool x) const { return x ? "true" : "false"; }
    std::string operator()(const std::string& x) const { return quote(x); }
    std::string operator()(const std::vector<double>& x) const {
      std::string s = "[";
      for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + format_real(x[i]);
      return s + "]";
    }
    std::string operator()(const std::vector<std::string>& x) const {
      return "[" + join_quoted(x) + "]";
    }
  };
  return std::visit(Visitor{}, v);
}

std::string node_text(const toml::node& node) {
  // Our own spelling rather than toml++'s, so that messages quote values the
  // way the resolved file writes them ("a" rather than 'a', [1, 2]).
  if (const auto* s = node.as_string()) return quote(std::string(s->get()));
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return format_real(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + node_text(*a->get(i));
    return s + "]";
  }
  if (const auto* t = node.as_table()) {
    std::string s = "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      s += (first ? "" : ", ") + std::string(k.str()) + " = " + node_text(v);
      first = false;
    }
    return s + "}";
  }
  std::ostringstream os;  // dates and times: toml++'s spelling is fine
  node.visit([&](const auto& n) { os << n; });
  return os.str();
}

std::vector<double> to_doubles(const Point3& p, int dim) {
  std::vector<double> x;
  for (int d = 0; d < dim; ++d) x.push_back(static_cast<double>(p[d]));
  return x;
}

}  // namespace mps::io
