#include "mps/app/output_directory.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "mps/app/distribution.hpp"
#include "mps/io/case_error.hpp"
#include "mps/io/case_reader.hpp"

namespace mps::app {

namespace fs = std::filesystem;

namespace {

std::shared_ptr<spdlog::logger> make_logger(const std::string& dir, bool append) {
  if (process_rank() != 0)  // rank 0 speaks for all
    return std::make_shared<spdlog::logger>("mps", std::make_shared<spdlog::sinks::null_sink_mt>());
  auto console = std::make_shared<spdlog::sinks::stdout_color_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(dir + "/log.txt", !append);
  console->set_pattern("%v");
  file->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  auto logger = std::make_shared<spdlog::logger>("mps", spdlog::sinks_init_list{console, file});
  logger->flush_on(spdlog::level::info);
  return logger;
}

}  // namespace

std::shared_ptr<spdlog::logger> open_output(const Case& c, const RunOptions& o,
                                            exec::Backend backend) {
  if (process_rank() != 0) return make_logger(c.output.directory, false);
  const std::string what = o.out_dir.empty()
                               ? o.case_file + ": output.directory = \"" + c.output.directory + "\""
                               : "--out " + o.out_dir;
  std::error_code ec;
  fs::create_directories(c.output.directory, ec);
  if (ec) throw CaseError(what + ": cannot create it: " + ec.message());
  std::shared_ptr<spdlog::logger> log;
  try {
    log = make_logger(c.output.directory, !o.restart.empty());
  } catch (const spdlog::spdlog_ex& e) {
    throw CaseError(what + ": cannot write log.txt there: " + e.what());
  }
  log->info("mps {} | case {} | backend {} | {} host thread(s){}", MPS_VERSION, o.case_file,
            exec::to_string(backend), exec::host_threads(),
            process_count() > 1 ? fmt::format(" x {} MPI ranks", process_count()) : "");
  write_resolved_case(c, c.output.directory + "/case_resolved.toml");
  return log;
}

}  // namespace mps::app
