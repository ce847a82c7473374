#include "mps/io/vtu_writer.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "mps/io/atomic_file.hpp"

namespace mps {
namespace {

/// One DataArray: its XML attributes and its values as raw bytes.
struct Array {
  std::string name;  // "" for Points
  std::string type;  // VTK type name
  int components = 1;
  std::vector<unsigned char> bytes;
  std::size_t element_size = 0;
  void (*to_text)(const unsigned char*, fmt::memory_buffer&) = nullptr;
};

template <class T>
constexpr const char* vtk_type() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  if constexpr (std::is_same_v<T, float>) return "Float32";
  if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
}

template <class T>
Array make_array(std::string name, int components, const std::vector<T>& values) {
  Array a;
  a.name = std::move(name);
  a.type = vtk_type<T>();
  a.components = components;
  a.element_size = sizeof(T);
  a.bytes.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  a.to_text = [](const unsigned char* p, fmt::memory_buffer& out) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    if constexpr (std::is_floating_point_v<T>)
      fmt::format_to(std::back_inserter(out), "{}", v);  // shortest exact text
    else
      fmt::format_to(std::back_inserter(out), "{}", static_cast<std::int64_t>(v));
  };
  return a;
}

/// Vectors as 3 Float64 components, z = 0 in 2D: what readers expect.
template <int D>
std::vector<double> as_xyz(const Vec<D>* v, std::size_t n) {
  std::vector<double> out(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) out[3 * i + d] = static_cast<double>(v[i][d]);
  return out;
}

template <class T, class Out = T>
std::vector<Out> as_vector(const T* p, std::size_t n) {
  std::vector<Out> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<Out>(p[i]);
  return out;
}

template <int D>
Array point_array(const std::string& field, const ParticleSet<D>& p) {
  const std::size_t n = p.size();
  if (field == "velocity") return make_array("velocity", 3, as_xyz<D>(p.vel.data(), n));
  if (field == "pressure")
    return make_array("pressure", 1, as_vector<Real, double>(p.pressure.data(), n));
  if (field == "pnd") return make_array("pnd", 1, as_vector<Real, double>(p.pnd.data(), n));
  if (field == "kind") return make_array("kind", 1, as_vector(p.kind.data(), n));
  if (field == "free_surface") return make_array("free_surface", 1, as_vector(p.surface.data(), n));
  if (field == "id") return make_array("id", 1, as_vector(p.id.data(), n));
  throw std::invalid_argument("write_vtu: unknown field '" + field + "'");
}

void write_text_values(std::ostream& os, const Array& a) {
  fmt::memory_buffer buf;
  const std::size_t count = a.element_size ? a.bytes.size() / a.element_size : 0;
  for (std::size_t i = 0; i < count; ++i) {
    a.to_text(a.bytes.data() + i * a.element_size, buf);
    buf.push_back((i + 1) % 12 == 0 || i + 1 == count ? '\n' : ' ');
    if (buf.size() > (1u << 20)) {
      os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

/// Opening tag of a DataArray; appended arrays get their offset, ascii ones their values.
void write_array(std::ostream& os, const Array& a, const char* indent, bool appended,
                 std::uint64_t& offset) {
  os << indent << "<DataArray type=\"" << a.type << '"';
  if (!a.name.empty()) os << " Name=\"" << a.name << '"';
  // Scalars carry no NumberOfComponents: meshio would read them as n x 1.
  if (a.components > 1) os << " NumberOfComponents=\"" << a.components << '"';
  if (appended) {
    os << " format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sizeof(std::uint64_t) + a.bytes.size();
  } else {
    os << " format=\"ascii\">\n";
    write_text_values(os, a);
    os << indent << "</DataArray>\n";
  }
}

}  // namespace

const std::vector<std::string>& vtu_field_names() {
  static const std::vector<std::string> names{"velocity", "pressure",     "pnd",
                                              "kind",     "free_surface", "id"};
  return names;
}

std::string vtu_frame_name(std::size_t frame) {
  return fmt::format("particles_{:06d}.vtu", frame);
}

template <int D>
void write_vtu(const std::string& path, const ParticleSet<D>& p,
               const std::vector<std::string>& fields, VtuEncoding enc, double time) {
  if (p.backend() != exec::Backend::host)
    throw std::invalid_argument("write_vtu: copy the particles to a host ParticleSet first");
  const std::size_t n = p.size();
  std::vector<Array> point_data;
  for (const auto& f : fields) point_data.push_back(point_array(f, p));
  const Array points = make_array("", 3, as_xyz<D>(p.pos.data(), n));
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  const std::vector<Array> cells{
      make_array("connectivity", 1, connectivity), make_array("offsets", 1, offsets),
      make_array("types", 1, std::vector<std::uint8_t>(n, 1))};  // 1 = VTK_VERTEX

  const bool appended = enc == VtuEncoding::binary;
  io::AtomicFile file(path, std::ios::binary);
  std::ostream& os = file.stream();
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
     << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
     << "\" header_type=\"UInt64\">\n"
     << "  <UnstructuredGrid>\n"
     << "    <FieldData>\n"
     << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">"
     << fmt::format("{}", time) << "</DataArray>\n"
     << "    </FieldData>\n"
     << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
     << "      <PointData>\n";
  std::uint64_t offset = 0;
  for (const auto& a : point_data) write_array(os, a, "        ", appended, offset);
  os << "      </PointData>\n      <Points>\n";
  write_array(os, points, "        ", appended, offset);
  os << "      </Points>\n      <Cells>\n";
  for (const auto& a : cells) write_array(os, a, "        ", appended, offset);
  os << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  if (appended) {
    // Raw blocks in the order of the offsets above, each after its byte count.
    // The newline before </AppendedData> is where readers (meshio) expect the data to end.
    os << "  <AppendedData encoding=\"raw\">\n   _";
    auto block = [&](const Array& a) {
      const std::uint64_t bytes = a.bytes.size();
      os.write(reinterpret_cast<const char*>(&bytes), sizeof(bytes));
      os.write(reinterpret_cast<const char*>(a.bytes.data()), static_cast<std::streamsize>(bytes));
    };
    for (const auto& a : point_data) block(a);
    block(points);
    for (const auto& a : cells) block(a);
    os << "\n  </AppendedData>\n";
  }
  os << "</VTKFile>\n";
  file.commit();
}

template void write_vtu<2>(const std::string&, const ParticleSet<2>&,
                           const std::vector<std::string>&, VtuEncoding, double);
template void write_vtu<3>(const std::string&, const ParticleSet<3>&,
                           const std::vector<std::string>&, VtuEncoding, double);

}  // namespace mps
