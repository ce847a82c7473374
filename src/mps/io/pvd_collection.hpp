#pragma once
// particles.pvd: the ParaView collection that lists every frame with its
// time. It is rewritten atomically after each frame so that ParaView (or a
// script) opening it mid-run always sees a complete file.
#include <string>
#include <vector>

namespace mps {

class PvdCollection {
 public:
  struct Entry {
    double time;
    std::string file;  ///< relative to the directory of the .pvd
  };

  explicit PvdCollection(std::string directory, std::string filename = "particles.pvd");

  /// Reads directory/filename if it exists, keeping the entries with
  /// time <= t_max (a restart from t_max drops the frames after it).
  /// Nothing is written until the next add() or write().
  static PvdCollection load(const std::string& directory, double t_max,
                            const std::string& filename = "particles.pvd");

  /// Records a frame and rewrites the .pvd.
  void add(double time, const std::string& file);
  void write() const;

  const std::vector<Entry>& entries() const { return entries_; }
  std::string path() const;

 private:
  std::string directory_;
  std::string filename_;
  std::vector<Entry> entries_;
};

}  // namespace mps
