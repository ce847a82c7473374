#pragma once
// Files that readers may open at any moment (particles.pvd while ParaView
// watches it, summary.json, restart inputs) are written to a temporary file
// in the same directory and renamed over the target: rename is atomic on
// POSIX file systems, so a reader sees the old file or the new one, never a
// half-written one.
#include <fstream>
#include <string>
#include <string_view>

namespace mps::io {

class AtomicFile {
 public:
  /// Opens a temporary file next to path; throws std::runtime_error on failure.
  explicit AtomicFile(std::string path, std::ios::openmode mode = std::ios::out);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /// Without commit() the temporary file is removed and the target untouched.
  ~AtomicFile();

  std::ofstream& stream() { return out_; }
  const std::string& path() const { return path_; }

  /// Closes the temporary file and renames it over the target; throws
  /// std::runtime_error (naming the path) when anything was not written.
  void commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes content to path atomically.
void write_file_atomic(const std::string& path, std::string_view content);

/// Reads a whole file; throws std::runtime_error naming the path.
std::string read_file(const std::string& path);

}  // namespace mps::io
