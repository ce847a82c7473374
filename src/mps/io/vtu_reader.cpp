#include "mps/io/vtu_reader.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mps {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

/// Value of attribute name in the tag text (between '<' and '>'), or "".
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto p = tag.find(key);
  if (p == std::string::npos) return "";
  const auto b = p + key.size();
  const auto e = tag.find('"', b);
  return e == std::string::npos ? "" : tag.substr(b, e - b);
}

std::size_t type_size(const std::string& type) {
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "Float32" || type == "Int32" || type == "UInt32") return 4;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int8" || type == "UInt8") return 1;
  return 0;
}

template <class T>
double load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

double binary_value(const std::string& type, const unsigned char* p) {
  if (type == "Float64") return load<double>(p);
  if (type == "Float32") return load<float>(p);
  if (type == "Int64") return load<std::int64_t>(p);
  if (type == "UInt64") return load<std::uint64_t>(p);
  if (type == "Int32") return load<std::int32_t>(p);
  if (type == "UInt32") return load<std::uint32_t>(p);
  if (type == "Int16") return load<std::int16_t>(p);
  if (type == "UInt16") return load<std::uint16_t>(p);
  if (type == "Int8") return load<std::int8_t>(p);
  return load<std::uint8_t>(p);
}

struct Tag {
  std::string text;            ///< the opening tag, without '<' '>'
  std::size_t body_begin = 0;  ///< after '>'
  bool self_closing = false;
};

}  // namespace

const VtuArray& VtuFrame::array(const std::string& name) const {
  const auto it = arrays.find(name);
  if (it == arrays.end()) throw std::out_of_range("the frame has no point array '" + name + "'");
  return it->second;
}

VtuFrame read_vtu(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();

  // The XML part ends where the raw data begins: everything after the '_' of
  // <AppendedData encoding="raw"> is binary.
  const auto app = s.find("<AppendedData");
  std::size_t data_begin = std::string::npos;
  if (app != std::string::npos) {
    const auto close = s.find('>', app);
    if (close == std::string::npos) fail(path, "truncated AppendedData tag");
    const std::string tag = s.substr(app, close - app);
    if (attribute(tag, "encoding") != "raw")
      fail(path, "only raw appended data is supported (encoding=\"raw\")");
    const auto us = s.find('_', close);
    if (us == std::string::npos) fail(path, "AppendedData without '_'");
    data_begin = us + 1;
  }
  const std::string xml = s.substr(0, app == std::string::npos ? s.size() : app);
  if (xml.find("<VTKFile") == std::string::npos ||
      xml.find("UnstructuredGrid") == std::string::npos)
    fail(path, "not a VTK XML UnstructuredGrid file");
  const auto vtk = xml.find("<VTKFile");
  const std::string vtk_tag = xml.substr(vtk, xml.find('>', vtk) - vtk);
  if (!attribute(vtk_tag, "compressor").empty()) fail(path, "compressed files are not supported");
  const std::string order = attribute(vtk_tag, "byte_order");
  const bool native_little = std::endian::native == std::endian::little;
  if (!order.empty() && (order == "LittleEndian") != native_little)
    fail(path, "byte order " + order + " differs from this machine's");
  const std::string header = attribute(vtk_tag, "header_type");
  const std::size_t header_size = header == "UInt32" ? 4 : 8;

  VtuFrame f;
  const auto piece = xml.find("<Piece");
  if (piece == std::string::npos) fail(path, "no Piece");
  if (xml.find("<Piece", piece + 1) != std::string::npos) fail(path, "several pieces");
  {
    const std::string tag = xml.substr(piece, xml.find('>', piece) - piece);
    f.points = static_cast<std::size_t>(std::stoull(attribute(tag, "NumberOfPoints")));
  }
  const auto pd_begin = xml.find("<PointData");
  const auto pd_end = xml.find("</PointData>");
  const auto pts_begin = xml.find("<Points>");
  const auto pts_end = xml.find("</Points>");
  const auto fd_begin = xml.find("<FieldData");
  const auto fd_end = xml.find("</FieldData>");

  auto read_values = [&](const Tag& t, std::size_t count) {
    const std::string type = attribute(t.text, "type");
    const std::size_t es = type_size(type);
    if (es == 0) fail(path, "unsupported DataArray type '" + type + "'");
    std::vector<double> v;
    if (count != std::size_t(-1)) v.reserve(count);
    const std::string format = attribute(t.text, "format");
    if (format == "ascii") {
      const auto end = xml.find("</DataArray>", t.body_begin);
      if (end == std::string::npos) fail(path, "unterminated DataArray");
      std::istringstream is(xml.substr(t.body_begin, end - t.body_begin));
      is.imbue(std::locale::classic());
      std::string word;
      while (is >> word) {
        try {
          v.push_back(std::stod(word));
        } catch (const std::exception&) {
          fail(path, "bad ascii value '" + word + "'");
        }
      }
    } else if (format == "appended") {
      if (data_begin == std::string::npos) fail(path, "appended array but no AppendedData");
      const std::size_t at = data_begin + std::stoull(attribute(t.text, "offset"));
      if (at + header_size > s.size()) fail(path, "appended data truncated");
      const auto* p = reinterpret_cast<const unsigned char*>(s.data()) + at;
      const std::uint64_t bytes = header_size == 4
                                      ? static_cast<std::uint64_t>(load<std::uint32_t>(p))
                                      : load<std::uint64_t>(p);
      if (at + header_size + bytes > s.size()) fail(path, "appended data truncated");
      for (std::uint64_t b = 0; b + es <= bytes; b += es)
        v.push_back(binary_value(type, p + header_size + b));
    } else {
      fail(path, "unsupported DataArray format '" + format + "' (ascii or appended raw only)");
    }
    if (count != std::size_t(-1) && v.size() != count)
      fail(path, "DataArray '" + attribute(t.text, "Name") + "' has " + std::to_string(v.size()) +
                     " values, expected " + std::to_string(count));
    return v;
  };

  // Every DataArray tag with its position.
  auto arrays_in = [&](std::size_t b, std::size_t e) {
    std::vector<Tag> tags;
    if (b == std::string::npos || e == std::string::npos) return tags;
    for (auto p = xml.find("<DataArray", b); p != std::string::npos && p < e;
         p = xml.find("<DataArray", p + 1)) {
      const auto close = xml.find('>', p);
      if (close == std::string::npos) fail(path, "truncated DataArray tag");
      Tag t;
      t.text = xml.substr(p, close - p);
      t.self_closing = !t.text.empty() && t.text.back() == '/';
      t.body_begin = close + 1;
      tags.push_back(t);
    }
    return tags;
  };

  for (const Tag& t : arrays_in(fd_begin, fd_end))
    if (attribute(t.text, "Name") == "TimeValue") {
      const auto v = read_values(t, std::size_t(-1));
      if (!v.empty()) f.time = v[0];
    }
  for (const Tag& t : arrays_in(pd_begin, pd_end)) {
    VtuArray a;
    const std::string nc = attribute(t.text, "NumberOfComponents");
    a.components = nc.empty() ? 1 : std::stoi(nc);
    if (a.components < 1) fail(path, "bad NumberOfComponents");
    a.values = read_values(t, f.points * static_cast<std::size_t>(a.components));
    f.arrays[attribute(t.text, "Name")] = std::move(a);
  }
  const auto pts = arrays_in(pts_begin, pts_end);
  if (pts.empty()) fail(path, "no Points");
  const std::string nc = attribute(pts[0].text, "NumberOfComponents");
  if (!nc.empty() && nc != "3") fail(path, "Points must have 3 components");
  f.xyz = read_values(pts[0], 3 * f.points);
  return f;
}

}  // namespace mps
