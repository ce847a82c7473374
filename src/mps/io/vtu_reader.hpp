#pragma once
// Reads back the VTU frames that write_vtu produces (appended raw binary or
// ascii; see docs/output-format.md): points, point arrays and the TimeValue.
// It is a reader for our own files, not a general VTK reader: compressed
// data, base64 encoding and several pieces are refused.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace mps {

/// One point array, values converted to double, components interleaved.
struct VtuArray {
  int components = 1;
  std::vector<double> values;  ///< size = points * components
};

struct VtuFrame {
  double time = 0;                         ///< TimeValue field data (0 if absent)
  std::size_t points = 0;                  ///< NumberOfPoints
  std::vector<double> xyz;                 ///< 3 * points
  std::map<std::string, VtuArray> arrays;  ///< point arrays by name

  bool has(const std::string& name) const { return arrays.count(name) != 0; }
  /// The array or throws std::out_of_range naming it.
  const VtuArray& array(const std::string& name) const;
};

/// Reads path. Throws std::runtime_error naming the file for anything it
/// cannot read (missing file, unknown type, truncated data).
VtuFrame read_vtu(const std::string& path);

}  // namespace mps
