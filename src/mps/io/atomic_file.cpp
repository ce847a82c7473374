#include "mps/io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace mps::io {
namespace fs = std::filesystem;

namespace {

// Unique within the process (counter) and across processes (pid), so that
// two writers of the same target never share a temporary file.
std::string temp_name_for(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  const fs::path p(path);
  const std::string name = "." + p.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter++);
  return (p.parent_path() / name).string();
}

}  // namespace

AtomicFile::AtomicFile(std::string path, std::ios::openmode mode)
    : path_(std::move(path)), temp_path_(temp_name_for(path_)) {
  out_.open(temp_path_, mode | std::ios::out | std::ios::trunc);
  if (!out_)
    throw std::runtime_error("cannot write " + path_ + " (temporary file " + temp_path_ +
                             "): " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  // Destructors must not throw: drop the partial file quietly.
  out_.close();
  std::error_code ec;
  fs::remove(temp_path_, ec);
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    std::error_code ec;
    fs::remove(temp_path_, ec);
    committed_ = true;
    throw std::runtime_error("error while writing " + path_);
  }
  std::error_code ec;
  fs::rename(temp_path_, path_, ec);
  committed_ = true;
  if (ec) {
    std::error_code ignored;
    fs::remove(temp_path_, ignored);
    throw std::runtime_error("cannot rename " + temp_path_ + " to " + path_ + ": " + ec.message());
  }
}

void write_file_atomic(const std::string& path, std::string_view content) {
  AtomicFile f(path, std::ios::binary);
  f.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  f.commit();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace mps::io
