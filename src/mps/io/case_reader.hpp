#pragma once
// Case files: TOML in, a fully checked Case out; and the resolved case
// (every key, defaults filled in) back out. The keys, their defaults and
// bounds are declared once in case_schema.cpp.
#include <string>
#include <vector>

#include "mps/io/case.hpp"
#include "mps/io/case_error.hpp"

namespace mps {

/// Reads and checks a case file. overrides are "key=value" strings from
/// --set: a dotted TOML path (geometry entries as geometry.fluid_box.0.max)
/// and a TOML value; a value that is not valid TOML is taken as a string.
/// Throws CaseError naming the file, the key and the value.
Case read_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// TOML text of c with every key, so that read_case() of it gives c back.
std::string resolved_case_toml(const Case& c);

/// Writes resolved_case_toml(c) to path atomically (temporary file + rename).
void write_resolved_case(const Case& c, const std::string& path);

/// Markdown tables of every key: type, default, allowed values, description.
std::string case_schema_markdown();

}  // namespace mps
