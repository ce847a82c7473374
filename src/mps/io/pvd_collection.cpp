#include "mps/io/pvd_collection.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "mps/io/atomic_file.hpp"

namespace mps {
namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string xml_unescape(std::string s) {
  const std::pair<const char*, const char*> map[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : map) {
    for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += 1)
      s.replace(pos, std::strlen(from), to);
  }
  return s;
}

/// Value of attribute name="..." (or '...') inside one tag, if present.
bool attribute(const std::string& tag, const std::string& name, std::string& value) {
  for (std::size_t pos = 0; (pos = tag.find(name, pos)) != std::string::npos; ++pos) {
    if (pos > 0 && !std::isspace(static_cast<unsigned char>(tag[pos - 1]))) continue;
    std::size_t i = pos + name.size();
    while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
    if (i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) continue;
    const char quote = tag[i];
    const std::size_t end = tag.find(quote, i + 1);
    if (end == std::string::npos) return false;
    value = xml_unescape(tag.substr(i + 1, end - i - 1));
    return true;
  }
  return false;
}

}  // namespace

PvdCollection::PvdCollection(std::string directory, std::string filename)
    : directory_(std::move(directory)), filename_(std::move(filename)) {}

std::string PvdCollection::path() const {
  return (std::filesystem::path(directory_) / filename_).string();
}

PvdCollection PvdCollection::load(const std::string& directory, double t_max,
                                  const std::string& filename) {
  PvdCollection pvd(directory, filename);
  if (!std::filesystem::exists(pvd.path())) return pvd;
  // Only files we wrote are read back: a scan of <DataSet .../> tags suffices.
  const std::string text = io::read_file(pvd.path());
  for (std::size_t pos = 0; (pos = text.find("<DataSet", pos)) != std::string::npos;) {
    const std::size_t end = text.find('>', pos);
    if (end == std::string::npos) break;
    const std::string tag = text.substr(pos, end - pos);
    pos = end;
    std::string time, file;
    if (!attribute(tag, "timestep", time) || !attribute(tag, "file", file))
      throw std::runtime_error(pvd.path() + ": a DataSet without timestep or file");
    double t = 0;
    try {
      t = std::stod(time);
    } catch (const std::exception&) {
      throw std::runtime_error(pvd.path() + ": bad timestep \"" + time + "\"");
    }
    if (t <= t_max) pvd.entries_.push_back({t, file});
  }
  return pvd;
}

void PvdCollection::add(double time, const std::string& file) {
  entries_.push_back({time, file});
  write();
}

void PvdCollection::write() const {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\">\n"
      "  <Collection>\n";
  for (const auto& e : entries_)
    xml += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time,
                       xml_escape(e.file));
  xml += "  </Collection>\n</VTKFile>\n";
  io::write_file_atomic(path(), xml);
}

}  // namespace mps
