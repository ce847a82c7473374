#pragma once
// A declarative schema: every case parameter is declared once, with its
// dotted key, type, default, bounds or choices, unit, one-line description and
// the Case field it fills. The reader, the resolved-case writer and the
// generated documentation (docs/case-format.md) all walk the same list, so
// they cannot disagree.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "mps/exec/config.hpp"

namespace mps::io {

enum class Type { real, integer, boolean, string, choice, vector, string_list };

/// A checked value in the schema's own terms: real -> double, integer ->
/// int64, boolean -> bool, string and choice -> string, vector -> doubles
/// (dimension entries), string_list -> strings.
using Value = std::variant<double, std::int64_t, bool, std::string, std::vector<double>,
                           std::vector<std::string>>;

struct Bound {
  double value;
  bool strict;  ///< true: > or <, false: >= or <=
};

/// What a parameter is, without knowing where it is stored.
struct ParamInfo {
  std::string key;  ///< dotted, relative to its table ("simulation.end_time", or "min" in a group)
  Type type = Type::real;
  std::string unit;  ///< SI unit, "" when dimensionless
  std::string doc;
  bool required = false;
  std::optional<Bound> lo, hi;
  std::vector<std::string> choices;  ///< choice and string_list; integer: allowed values
  std::vector<std::string> aliases;  ///< other accepted keys (same table), never written
  std::string default_doc;           ///< overrides the generated default in the docs
};

/// A parameter stored in an object of type T.
template <class T>
struct Param : ParamInfo {
  std::function<void(T&, const Value&)> set;
  std::function<Value(const T&, int dim)> get;
  /// Set for defaults that depend on the dimension; returns the default for dim.
  std::function<Value(int dim)> dim_default;

  Param gt(double v) && { return bound(lo, v, true); }
  Param ge(double v) && { return bound(lo, v, false); }
  Param lt(double v) && { return bound(hi, v, true); }
  Param le(double v) && { return bound(hi, v, false); }
  Param req() && {
    required = true;
    return std::move(*this);
  }
  Param alias(std::string a) && {
    aliases.push_back(std::move(a));
    return std::move(*this);
  }
  Param allowed(std::vector<std::string> c) && {
    choices = std::move(c);
    return std::move(*this);
  }
  Param default_text(std::string d) && {
    default_doc = std::move(d);
    return std::move(*this);
  }
  Param by_dimension(std::function<Value(int)> f) && {
    dim_default = std::move(f);
    return std::move(*this);
  }

 private:
  Param bound(std::optional<Bound>& b, double v, bool strict) {
    b = Bound{v, strict};
    return std::move(*this);
  }
};

/// Field accessor: MPS_FIELD(solver.density) works on T& and const T&.
#define MPS_FIELD(member) \
  [](auto& o) -> auto& {  \
    return o.member;      \
  }

template <class T>
Param<T> make_info(std::string key, Type type, std::string unit, std::string doc) {
  Param<T> p;
  p.key = std::move(key);
  p.type = type;
  p.unit = std::move(unit);
  p.doc = std::move(doc);
  return p;
}

template <class T, class F>
Param<T> real(std::string key, F f, std::string unit, std::string doc) {
  auto p = make_info<T>(std::move(key), Type::real, std::move(unit), std::move(doc));
  p.set = [f](T& t, const Value& v) {
    f(t) = static_cast<Real>(std::get<double>(v));
  };
  p.get = [f](const T& t, int) {
    return Value(static_cast<double>(f(t)));
  };
  return p;
}

template <class T, class F>
Param<T> integer(std::string key, F f, std::string unit, std::string doc) {
  auto p = make_info<T>(std::move(key), Type::integer, std::move(unit), std::move(doc));
  p.set = [f](T& t, const Value& v) {
    f(t) = static_cast<int>(std::get<std::int64_t>(v));
  };
  p.get = [f](const T& t, int) {
    return Value(static_cast<std::int64_t>(f(t)));
  };
  return p;
}

template <class T, class F>
Param<T> boolean(std::string key, F f, std::string doc) {
  auto p = make_info<T>(std::move(key), Type::boolean, "", std::move(doc));
  p.set = [f](T& t, const Value& v) {
    f(t) = std::get<bool>(v);
  };
  p.get = [f](const T& t, int) {
    return Value(static_cast<bool>(f(t)));
  };
  return p;
}

template <class T, class F>
Param<T> text(std::string key, F f, std::string doc) {
  auto p = make_info<T>(std::move(key), Type::string, "", std::move(doc));
  p.set = [f](T& t, const Value& v) {
    f(t) = std::get<std::string>(v);
  };
  p.get = [f](const T& t, int) {
    return Value(f(t));
  };
  return p;
}

/// A string that names one enumerator; options are listed in documentation order.
template <class T, class E, class F>
Param<T> choice(std::string key, F f, std::vector<std::pair<std::string, E>> options,
                std::string doc) {
  auto p = make_info<T>(std::move(key), Type::choice, "", std::move(doc));
  for (const auto& o : options) p.choices.push_back(o.first);
  p.set = [f, options](T& t, const Value& v) {
    for (const auto& o : options)
      if (o.first == std::get<std::string>(v)) f(t) = o.second;
  };
  p.get = [f, options](const T& t, int) {
    for (const auto& o : options)
      if (o.second == f(t)) return Value(o.first);
    return Value(std::string("?"));
  };
  return p;
}

/// An array of `dimension` numbers stored in a 3-array; the third entry is 0 in 2D.
template <class T, class F>
Param<T> point(std::string key, F f, std::string unit, std::string doc) {
  auto p = make_info<T>(std::move(key), Type::vector, std::move(unit), std::move(doc));
  p.set = [f](T& t, const Value& v) {
    const auto& x = std::get<std::vector<double>>(v);
    std::array<Real, 3>& a = f(t);
    for (std::size_t d = 0; d < 3; ++d) a[d] = d < x.size() ? static_cast<Real>(x[d]) : Real(0);
  };
  p.get = [f](const T& t, int dim) {
    const std::array<Real, 3>& a = f(t);
    std::vector<double> x;
    for (int d = 0; d < dim; ++d) x.push_back(static_cast<double>(a[d]));
    return Value(std::move(x));
  };
  return p;
}

template <class T, class F>
Param<T> text_list(std::string key, F f, std::vector<std::string> allowed_values, std::string doc) {
  auto p = make_info<T>(std::move(key), Type::string_list, "", std::move(doc));
  p.choices = std::move(allowed_values);
  p.set = [f](T& t, const Value& v) {
    f(t) = std::get<std::vector<std::string>>(v);
  };
  p.get = [f](const T& t, int) {
    return Value(f(t));
  };
  return p;
}

/// A cross-field problem found after all values were read.
struct Issue {
  std::string key;     ///< dotted key (relative to the group entry inside a group)
  std::string reason;  ///< e.g. "must be > min = [0, 0] in every component"
};

template <class T>
using Check = std::function<std::optional<Issue>(const T&, int dim)>;

}  // namespace mps::io
