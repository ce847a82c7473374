#pragma once
// Conversions between toml++ nodes and schema Values, with the type, range
// and choice checks of a ParamInfo; and the TOML text of a Value, used for
// the resolved case file and for error messages.
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "mps/io/schema.hpp"
#include "mps/setup/geometry.hpp"

namespace mps::io {

/// The checked value, or why the node cannot be used (e.g. "must be > 0").
struct Converted {
  std::optional<Value> value;
  std::string reason;
};

/// Checks node against p: type (integers are accepted for reals), finite
/// numbers, dim entries for vectors, bounds and choices.
Converted convert(const ParamInfo& p, const toml::node& node, int dim);

/// "> 0 and <= 1", "" when unbounded.
std::string describe_bounds(const ParamInfo& p);

/// TOML text of a value: floats always look like floats ("5.0", "1e+30").
std::string format_value(const Value& v);
std::string format_real(double x);
std::string quote(const std::string& s);

/// TOML text of a node as the user wrote it (for error messages).
std::string node_text(const toml::node& node);

std::vector<double> to_doubles(const Point3& p, int dim);

}  // namespace mps::io
