#include "mps/io/checkpoint.hpp"

#include <fmt/format.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "mps/io/atomic_file.hpp"

namespace mps::io {
namespace {

static_assert(std::endian::native == std::endian::little,
              "checkpoints are little-endian; add byte swapping for this machine");

constexpr char kMagic[8] = {'M', 'P', 'S', 'C', 'K', 'P', 'T', '\0'};
constexpr std::size_t kHeaderBytes = 128;
constexpr std::uint32_t kFlagSearchPositions = 1;

std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    out.append(p, sizeof(T));
  }
  template <class T>
  void put_array(const exec::Buffer<T>& b) {
    const std::vector<T> h = exec::to_host_vector(b);
    if (!h.empty()) out.append(reinterpret_cast<const char*>(h.data()), h.size() * sizeof(T));
  }
  std::string out;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::size_t offset, const std::string& name)
      : bytes_(bytes), pos_(offset), name_(name) {}
  template <class T>
  T get() {
    T v;
    need(sizeof(T));
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  void get_array(exec::Buffer<T>& b, std::size_t n) {
    need(n * sizeof(T));
    std::vector<T> h(n);
    if (n > 0) std::memcpy(h.data(), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    exec::assign_from_host(b, h);
  }
  std::size_t position() const { return pos_; }

 private:
  void need(std::size_t n) const {
    if (n > bytes_.size() || pos_ > bytes_.size() - n)
      throw CheckpointError(name_ + ": not a complete checkpoint (file cut short)");
  }
  const std::string& bytes_;
  std::size_t pos_;
  const std::string& name_;
};

/// Payload bytes of n particles in D dimensions with precision real_bytes.
std::uint64_t payload_bytes(std::uint64_t n, int dim, int real_bytes, bool search) {
  const std::uint64_t per = static_cast<std::uint64_t>(2 * dim + 4) * real_bytes + 2 + 8 +
                            (search ? static_cast<std::uint64_t>(dim) * real_bytes : 0);
  return n * per;
}

CheckpointInfo decode_header(const std::string& bytes, const std::string& name) {
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw CheckpointError(name + ": not an mps checkpoint (bad magic number)");
  if (bytes.size() < kHeaderBytes)
    throw CheckpointError(name + ": not a complete checkpoint (header cut short)");
  Reader r(bytes, sizeof(kMagic), name);
  CheckpointInfo c;
  c.version = r.get<std::uint32_t>();
  if (c.version != kCheckpointVersion)
    throw CheckpointError(fmt::format("{}: checkpoint version {}, this mps reads version {}", name,
                                      c.version, kCheckpointVersion));
  c.dimension = static_cast<int>(r.get<std::uint32_t>());
  if (c.dimension != 2 && c.dimension != 3)
    throw CheckpointError(fmt::format("{}: invalid dimension {}", name, c.dimension));
  c.real_bytes = static_cast<int>(r.get<std::uint32_t>());
  if (c.real_bytes != 4 && c.real_bytes != 8)
    throw CheckpointError(
        fmt::format("{}: invalid precision ({} bytes per real)", name, c.real_bytes));
  const std::uint32_t flags = r.get<std::uint32_t>();
  if ((flags & ~kFlagSearchPositions) != 0)
    throw CheckpointError(fmt::format("{}: unknown flags {:#x}", name, flags));
  c.has_search_positions = (flags & kFlagSearchPositions) != 0;
  c.particles = r.get<std::uint64_t>();
  c.time = r.get<double>();
  c.step = r.get<std::int64_t>();
  c.next_output = r.get<double>();
  c.frames = r.get<std::uint64_t>();
  c.next_checkpoint = r.get<double>();
  c.checkpoints = r.get<std::uint64_t>();
  c.max_speed = r.get<double>();
  c.ppe_failures = r.get<std::int32_t>();
  (void)r.get<std::uint32_t>();
  c.particle_spacing = r.get<double>();
  const std::uint64_t payload = r.get<std::uint64_t>();
  const std::uint64_t hash = r.get<std::uint64_t>();
  if (!std::isfinite(c.time) || c.step < 0 || c.ppe_failures < 0 || !std::isfinite(c.max_speed))
    throw CheckpointError(name + ": corrupt header (time, step or solver state out of range)");
  // Sizes: compare in a way that cannot overflow for a hostile count.
  const std::uint64_t per = payload_bytes(1, c.dimension, c.real_bytes, c.has_search_positions);
  if (c.particles > (std::uint64_t(1) << 40) / per || payload != c.particles * per)
    throw CheckpointError(
        fmt::format("{}: corrupt header ({} particles do not match a payload of {} bytes)", name,
                    c.particles, payload));
  if (bytes.size() - kHeaderBytes != payload)
    throw CheckpointError(
        fmt::format("{}: size {} bytes, expected {} for {} particles ({})", name, bytes.size(),
                    kHeaderBytes + payload, c.particles,
                    bytes.size() < kHeaderBytes + payload ? "file cut short" : "trailing bytes"));
  if (fnv1a(bytes.data() + kHeaderBytes, payload) != hash)
    throw CheckpointError(name + ": checksum mismatch (the file is corrupt)");
  return c;
}

std::string read_bytes(const std::string& path) {
  // A device or a pipe (/dev/zero) would be read forever.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw CheckpointError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open checkpoint: " + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw CheckpointError(path + ": cannot read checkpoint");
  return bytes;
}

}  // namespace

std::string checkpoint_name(std::int64_t step) {
  return fmt::format("checkpoint_{:06d}.bin", step);
}

template <int D>
std::string encode_checkpoint(const CheckpointInfo& info, const ParticleSet<D>& p,
                              const exec::Buffer<Vec<D>>& search) {
  static_assert(sizeof(Vec<D>) == D * sizeof(Real), "Vec<D> must be D packed reals");
  const std::uint64_t n = p.size();
  const bool has_search = search.size() == n && n > 0;
  Writer w;
  w.out.reserve(kHeaderBytes + payload_bytes(n, D, sizeof(Real), has_search));
  w.out.append(kMagic, sizeof(kMagic));
  w.put<std::uint32_t>(kCheckpointVersion);
  w.put<std::uint32_t>(D);
  w.put<std::uint32_t>(sizeof(Real));
  w.put<std::uint32_t>(has_search ? kFlagSearchPositions : 0);
  w.put<std::uint64_t>(n);
  w.put<double>(info.time);
  w.put<std::int64_t>(info.step);
  w.put<double>(info.next_output);
  w.put<std::uint64_t>(info.frames);
  w.put<double>(info.next_checkpoint);
  w.put<std::uint64_t>(info.checkpoints);
  w.put<double>(info.max_speed);
  w.put<std::int32_t>(info.ppe_failures);
  w.put<std::uint32_t>(0);
  w.put<double>(info.particle_spacing);
  const std::size_t size_at = w.out.size();
  w.put<std::uint64_t>(0);  // payload bytes, filled below
  w.put<std::uint64_t>(0);  // hash
  w.out.resize(kHeaderBytes, '\0');
  w.put_array(p.pos);
  w.put_array(p.vel);
  w.put_array(p.pressure);
  w.put_array(p.pnd);
  w.put_array(p.pnd_k);
  w.put_array(p.pnd_km1);
  w.put_array(p.kind);
  w.put_array(p.surface);
  w.put_array(p.id);
  if (has_search) w.put_array(search);
  const std::uint64_t payload = w.out.size() - kHeaderBytes;
  const std::uint64_t hash = fnv1a(w.out.data() + kHeaderBytes, payload);
  std::memcpy(w.out.data() + size_at, &payload, sizeof(payload));
  std::memcpy(w.out.data() + size_at + 8, &hash, sizeof(hash));
  return std::move(w.out);
}

template <int D>
std::string write_checkpoint(const std::string& dir, const CheckpointInfo& info,
                             const ParticleSet<D>& particles,
                             const exec::Buffer<Vec<D>>& search_positions) {
  const std::string bytes = encode_checkpoint<D>(info, particles, search_positions);
  const std::string path = dir + "/" + checkpoint_name(info.step);
  write_file_atomic(path, bytes);
  write_file_atomic(dir + "/checkpoint_latest.bin", bytes);
  return path;
}

CheckpointInfo read_checkpoint_info(const std::string& path) {
  return decode_header(read_bytes(path), path);
}

template <int D>
CheckpointInfo decode_checkpoint(const std::string& bytes, const std::string& name,
                                 ParticleSet<D>& p, exec::Buffer<Vec<D>>& search) {
  const CheckpointInfo c = decode_header(bytes, name);
  if (c.dimension != D)
    throw CheckpointError(
        fmt::format("{}: a {}D checkpoint, but the case has dimension {}", name, c.dimension, D));
  if (c.real_bytes != static_cast<int>(sizeof(Real)))
    throw CheckpointError(fmt::format(
        "{}: written in {} precision, this mps is built for {} precision", name,
        c.real_bytes == 8 ? "double" : "single", sizeof(Real) == 8 ? "double" : "single"));
  const std::size_t n = static_cast<std::size_t>(c.particles);
  Reader r(bytes, kHeaderBytes, name);
  ParticleSet<D> h(exec::Backend::host, 0);
  r.get_array(h.pos, n);
  r.get_array(h.vel, n);
  r.get_array(h.pressure, n);
  r.get_array(h.pnd, n);
  r.get_array(h.pnd_k, n);
  r.get_array(h.pnd_km1, n);
  r.get_array(h.kind, n);
  r.get_array(h.surface, n);
  r.get_array(h.id, n);
  h.resize(n);
  exec::Buffer<Vec<D>> s(exec::Backend::host);
  if (c.has_search_positions) r.get_array(s, n);
  const std::vector<std::uint8_t> kinds = exec::to_host_vector(h.kind);
  for (std::size_t i = 0; i < n; ++i)
    if (kinds[i] > 2)
      throw CheckpointError(fmt::format("{}: particle {} has an invalid kind {}", name, i,
                                        static_cast<int>(kinds[i])));
  p.copy_from(h);
  search.resize(s.size());
  if (s.size() > 0) exec::deep_copy(search, s);
  return c;
}

template <int D>
CheckpointInfo read_checkpoint(const std::string& path, ParticleSet<D>& particles,
                               exec::Buffer<Vec<D>>& search_positions) {
  return decode_checkpoint<D>(read_bytes(path), path, particles, search_positions);
}

#define MPS_INSTANTIATE(D)                                                                      \
  template std::string encode_checkpoint<D>(const CheckpointInfo&, const ParticleSet<D>&,       \
                                            const exec::Buffer<Vec<D>>&);                       \
  template std::string write_checkpoint<D>(const std::string&, const CheckpointInfo&,           \
                                           const ParticleSet<D>&, const exec::Buffer<Vec<D>>&); \
  template CheckpointInfo decode_checkpoint<D>(const std::string&, const std::string&,          \
                                               ParticleSet<D>&, exec::Buffer<Vec<D>>&);         \
  template CheckpointInfo read_checkpoint<D>(const std::string&, ParticleSet<D>&,               \
                                             exec::Buffer<Vec<D>>&);
MPS_INSTANTIATE(2)
MPS_INSTANTIATE(3)
#undef MPS_INSTANTIATE

}  // namespace mps::io
