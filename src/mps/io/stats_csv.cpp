#include "mps/io/stats_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "mps/io/atomic_file.hpp"

namespace mps {
namespace {

// Rows are flushed at least this often, so that a crash or a user watching
// the file loses little, without a flush (and write syscall) per step.
constexpr std::chrono::seconds kFlushInterval{1};

void check_columns(const std::vector<std::string>& extra) {
  for (const auto& c : extra) {
    if (c.empty() || c.find_first_of(",\"\n\r") != std::string::npos)
      throw std::invalid_argument("stats.csv: bad column name '" + c + "'");
    for (const auto& s : StatsWriter::standard_columns())
      if (s == c) throw std::invalid_argument("stats.csv: column '" + c + "' is standard");
  }
}

std::string header_for(const std::vector<std::string>& extra) {
  std::string h;
  for (const auto& c : StatsWriter::standard_columns()) h += (h.empty() ? "" : ",") + c;
  for (const auto& c : extra) h += "," + c;
  return h;
}

}  // namespace

const std::vector<std::string>& StatsWriter::standard_columns() {
  static const std::vector<std::string> cols{"step",           "time",           "dt",
                                             "particles",      "ppe_iterations", "ppe_residual",
                                             "kinetic_energy", "max_speed"};
  return cols;
}

StatsWriter::StatsWriter(const std::string& path, std::vector<std::string> extra_columns)
    : StatsWriter(path, std::move(extra_columns), false) {}

StatsWriter::StatsWriter(std::string path, std::vector<std::string> extra_columns, bool append)
    : path_(std::move(path)), extra_(std::move(extra_columns)) {
  check_columns(extra_);
  out_.open(path_, append ? std::ios::app : std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + path_);
  if (!append) out_ << header() << '\n' << std::flush;
  last_flush_ = std::chrono::steady_clock::now();
}

StatsWriter StatsWriter::reopen(const std::string& path, std::vector<std::string> extra_columns,
                                std::int64_t last_step) {
  if (!std::filesystem::exists(path)) return StatsWriter(path, std::move(extra_columns), false);
  check_columns(extra_columns);
  const std::string expected = header_for(extra_columns);
  std::istringstream in(io::read_file(path));
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  // A file of an earlier version whose columns are a prefix of these (the
  // columns added since come last): its rows are kept with those fields
  // empty, unknown rather than 0.
  std::string padding;
  if (line != expected) {
    if (line.empty() || expected.compare(0, line.size() + 1, line + ",") != 0)
      throw std::runtime_error(path + ": cannot append, its header '" + line + "' is not '" +
                               expected + "'");
    const std::string added = expected.substr(line.size());
    padding.assign(static_cast<std::size_t>(std::count(added.begin(), added.end(), ',')), ',');
  }
  std::string kept = expected + '\n';
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline: a row cut short by a crash
    std::int64_t step = 0;
    try {
      step = std::stoll(line.substr(0, line.find(',')));
    } catch (const std::exception&) {
      continue;
    }
    if (step <= last_step) kept += line + padding + '\n';
  }
  // Truncate atomically, then append: a crash in between leaves a valid file.
  io::write_file_atomic(path, kept);
  return StatsWriter(path, std::move(extra_columns), true);
}

StatsWriter::~StatsWriter() {
  // Destructors must not throw; a failed final flush is only lost rows.
  try {
    if (out_.is_open()) out_.flush();
  } catch (...) {
  }
}

std::string StatsWriter::header() const {
  return header_for(extra_);
}

void StatsWriter::write(const StepStats& s, std::span<const double> extras) {
  if (extras.size() != extra_.size())
    throw std::invalid_argument(fmt::format("stats.csv: {} extra values for {} extra columns",
                                            extras.size(), extra_.size()));
  fmt::memory_buffer row;
  auto out = std::back_inserter(row);
  fmt::format_to(out, "{},{},{},{},{},{},{},{}", s.step, s.time, s.dt, s.particles,
                 s.ppe_iterations, s.ppe_residual, s.kinetic_energy, s.max_speed);
  for (const double x : extras) fmt::format_to(out, ",{}", x);
  row.push_back('\n');
  out_.write(row.data(), static_cast<std::streamsize>(row.size()));
  if (!out_) throw std::runtime_error("error while writing " + path_);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_flush_ >= kFlushInterval) {
    out_.flush();
    last_flush_ = now;
  }
}

void StatsWriter::flush() {
  out_.flush();
  last_flush_ = std::chrono::steady_clock::now();
}

}  // namespace mps
