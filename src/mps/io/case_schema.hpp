#pragma once
// The schema of a case file: the top-level parameters (Param<Case>), the
// [[geometry.*]] groups, and the cross-field checks. Defined once in
// case_schema.cpp; read by the reader, the writer and the doc generator.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "mps/io/case.hpp"
#include "mps/io/schema.hpp"

namespace mps::io {

/// A parameter of one entry of a geometry group, addressed by entry index.
struct GroupParam : ParamInfo {
  std::function<void(Case&, std::size_t, const Value&)> set;
  std::function<Value(const Case&, std::size_t, int dim)> get;
};

/// An array of tables such as [[geometry.fluid_box]].
struct Group {
  std::string key;  ///< "geometry.fluid_box"
  std::string doc;
  std::vector<GroupParam> params;
  std::function<std::size_t(const Case&)> size;
  std::function<void(Case&)> append_default;
  std::function<std::optional<Issue>(const Case&, std::size_t, int dim)> check;
};

struct CaseSchema {
  std::vector<Param<Case>> params;  ///< in documentation (and resolved-file) order
  std::vector<Group> groups;
  std::vector<Check<Case>> checks;

  const Param<Case>* find(const std::string& key) const;  ///< by key or alias
  const Group* find_group(const std::string& key) const;
};

const CaseSchema& case_schema();

/// Full key of an alias: "scheme.beta" for alias "beta" of "scheme.kk_beta"
/// (aliases live in the same table as their key).
std::string alias_key(const std::string& key, const std::string& alias);

/// Wraps per-item parameters into a group over std::vector<Item> in Case.
template <class Item, class Items>
Group make_group(std::string key, std::string doc, Items items, std::vector<Param<Item>> params,
                 Check<Item> check) {
  Group g;
  g.key = std::move(key);
  g.doc = std::move(doc);
  for (auto& p : params) {
    GroupParam gp;
    static_cast<ParamInfo&>(gp) = p;
    gp.set = [items, set = p.set](Case& c, std::size_t i, const Value& v) {
      set(items(c)[i], v);
    };
    gp.get = [items, get = p.get](const Case& c, std::size_t i, int dim) {
      return get(items(c)[i], dim);
    };
    g.params.push_back(std::move(gp));
  }
  g.size = [items](const Case& c) {
    return items(c).size();
  };
  g.append_default = [items](Case& c) {
    items(c).emplace_back();
  };
  g.check = [items, check](const Case& c, std::size_t i, int dim) -> std::optional<Issue> {
    if (!check) return std::nullopt;
    return check(items(c)[i], dim);
  };
  return g;
}

}  // namespace mps::io
