#include "sim/experiment/results.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/experiment/run_identity.h"

namespace ropras3::sim::experiment {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
// Results files are regular files: a device (/dev/zero, /dev/full) or a FIFO would be read or
// written without end.
void require_regular(const std::string& path, const char* what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st))
    throw std::runtime_error(
        fmt::format("{} '{}' is not a regular file (a device, FIFO or folder); {}", what, path,
                    "name a results file (JSON lines)"));
}
}  // namespace

namespace {
// The summary fields the report reads, with the JSON type each must have: a record edited by
// hand or by another tool is refused naming the field, not by the JSON library's type error.
std::string wrong_summary_type(const json& r) {
  static const std::pair<const char*, json::value_t> kNumbers[] = {
      {"episode", json::value_t::number_integer},
      {"total_reward", json::value_t::number_float},
      {"steps", json::value_t::number_integer},
      {"plans", json::value_t::number_integer},
      {"sbmp_calls", json::value_t::number_integer},
      {"sbmp_failures", json::value_t::number_integer}};
  for (const auto& [field, type] : kNumbers) {
    const auto it = r.find(field);
    if (it == r.end()) continue;
    const bool ok = type == json::value_t::number_float ? it->is_number() : it->is_number_integer();
    if (!ok)
      return fmt::format("field \"{}\" must be {}, not {}", field,
                         type == json::value_t::number_float ? "a number" : "a whole number",
                         it->dump());
  }
  for (const char* field : {"world", "planner", "heuristic"})
    if (const auto it = r.find(field); it != r.end() && !it->is_string())
      return fmt::format("field \"{}\" must be a string, not {}", field, it->dump());
  if (const auto it = r.find("success"); it != r.end() && !it->is_boolean())
    return fmt::format("field \"success\" must be true or false, not {}", it->dump());
  return "";
}
}  // namespace

std::vector<json> read_results(const std::string& path) {
  require_regular(path, "results file");
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(
        fmt::format("cannot read results file '{}': {}", path, std::strerror(errno)));
  std::vector<json> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    try {
      out.push_back(json::parse(line));
    } catch (const json::exception& e) {  // parse errors, and numbers out of range (1e400)
      throw std::runtime_error(fmt::format("{}:{}: not a JSON record ({})", path, n, e.what()));
    }
    if (!out.back().is_object() || !out.back().contains("episode"))
      throw std::runtime_error(fmt::format("{}:{}: a record needs an \"episode\" field", path, n));
    const std::string bad = wrong_summary_type(out.back());
    if (!bad.empty()) throw std::runtime_error(fmt::format("{}:{}: {}", path, n, bad));
  }
  return out;
}

namespace {
// An advisory lock (flock) on the results file for as long as a run writes it: a second run on
// the same --out is refused at once instead of running the same episodes again beside it.
// Opening read-only (creating the file if it is new) changes nothing in a file not ours.
int lock_or_refuse(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(
        fmt::format("cannot open results file '{}': {}", path, std::strerror(errno)));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK)
      throw std::runtime_error(fmt::format(
          "--out '{}' is being written by another ropras3 run (it holds the file's lock); wait "
          "for that run to end, or use another --out",
          path));
    throw std::runtime_error(
        fmt::format("cannot lock results file '{}': {}", path, std::strerror(err)));
  }
  return fd;
}
}  // namespace

ResultsFile::ResultsFile(std::string path, json identity)
    : path_(std::move(path)), identity_(std::move(identity)) {
  const fs::path p(path_);
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  require_regular(path_, "--out");
  lock_.fd = lock_or_refuse(path_);
  if (fs::exists(p)) {
    // Keep every complete line; drop a partial last line left by a killed run — but only
    // once every complete line is a record of this run and the partial line starts like one,
    // so a file that is not ours is never cut.
    std::string text;
    {
      std::ifstream in(path_, std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      text = ss.str();
    }
    const std::size_t last_newline = text.rfind('\n');
    const std::size_t complete = last_newline == std::string::npos ? 0 : last_newline + 1;
    std::istringstream lines(text.substr(0, complete));
    std::string line;
    int n = 0;
    while (std::getline(lines, line)) {
      ++n;
      if (line.empty()) continue;
      json rec;
      try {
        rec = json::parse(line);
      } catch (const json::exception& e) {
        throw std::runtime_error(
            fmt::format("{}:{}: not a JSON record ({}); use another --out", path_, n, e.what()));
      }
      if (!rec.is_object() || !rec.contains("episode") || !rec["episode"].is_number_integer())
        throw std::runtime_error(fmt::format(
            "{}:{}: not a `ropras3 run` record (no whole-number \"episode\"); use another --out",
            path_, n));
      const std::string why = identity_mismatch(rec, identity_);
      if (!why.empty())
        throw std::runtime_error(fmt::format(
            "{}:{} holds a different run: {}; use another --out to keep both", path_, n, why));
      done_.insert(rec["episode"].get<int>());
      existing_.push_back(std::move(rec));
    }
    if (complete < text.size()) {
      const std::size_t start = text.find_first_not_of(" \t", complete);
      if (start != std::string::npos && text[start] != '{')
        throw std::runtime_error(
            fmt::format("{}:{}: not a JSON record (an unfinished line that is not one either); "
                        "use another --out",
                        path_, n + 1));
      fs::resize_file(p, complete);
    }
  }
  // Probe writability now, before any episode runs.
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0)
    throw std::runtime_error(
        fmt::format("cannot write results file '{}': {}", path_, std::strerror(errno)));
  ::close(fd);
}

ResultsFile::LockFd::~LockFd() {
  if (fd >= 0) ::close(fd);
}

void ResultsFile::append(json record) {
  for (const auto& [field, value] : identity_.items()) record[field] = value;
  const std::string line = record.dump() + "\n";
  std::lock_guard lock(mutex_);
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0)
    throw std::runtime_error(
        fmt::format("cannot write results file '{}': {}", path_, std::strerror(errno)));
  std::size_t off = 0;
  while (off < line.size()) {
    const ssize_t w = ::write(fd, line.data() + off, line.size() - off);
    if (w < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw std::runtime_error(fmt::format("writing '{}' failed: {}", path_, std::strerror(err)));
    }
    off += std::size_t(w);
  }
  ::fsync(fd);
  ::close(fd);
  done_.insert(record.at("episode").get<int>());
}

}  // namespace ropras3::sim::experiment
