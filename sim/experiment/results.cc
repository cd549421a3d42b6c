#include "sim/experiment/results.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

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

namespace {

// A trace (sim/render/trace.h) is one JSON document, not JSON lines: said by name when one is
// given where a results file belongs, however an editor re-saved it.
bool is_trace(const json& j) {
  return j.is_object() && j.contains("format") && j["format"] == "ropras3-trace-1";
}

std::string read_whole(const std::string& path, const char* what) {
  require_regular(path, what);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(
        fmt::format("cannot read {} '{}': {}", what, path, std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trace_given(const std::string& path) {
  return fmt::format(
      "{}: an episode's trace (\"format\": \"ropras3-trace-1\"), not a results "
      "file: `ropras3 render {}` replays it",
      path, path);
}

// A first line that is no JSON record: say what the file is when it is one JSON document
// (a trace, or a results file pretty-printed by an editor) rather than JSON lines.
std::string not_json_lines(const std::string& path, const std::string& text, int n,
                           const std::string& why) {
  if (n == 1) {
    json whole;
    try {
      whole = json::parse(text);
    } catch (const json::exception&) {
    }
    if (is_trace(whole)) return trace_given(path);
    if (whole.is_object() || whole.is_array())
      return fmt::format(
          "{}: one JSON document over several lines, not a results file (JSON "
          "lines: one record per line, as `ropras3 run` writes them)",
          path);
  }
  return fmt::format("{}:{}: not a JSON record ({})", path, n, why);
}

}  // namespace

ParsedResults parse_results(const std::string& path, const std::string& text) {
  ParsedResults out;
  const std::size_t last_newline = text.rfind('\n');
  const std::size_t complete = last_newline == std::string::npos ? 0 : last_newline + 1;
  std::size_t pos = 0;
  int n = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line(text.data() + pos, end - pos);
    const bool last_unfinished = end == text.size();
    pos = end + 1;
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    json rec;
    try {
      rec = json::parse(line);
    } catch (const json::exception& e) {  // parse errors, and numbers out of range (1e400)
      // A run killed mid-write leaves the start of a record without its end: skipped (a run
      // resuming the file cuts it off); anything else is not a results file.
      if (last_unfinished && line[line.find_first_not_of(" \t")] == '{') {
        out.half_line = n;
        break;
      }
      throw std::runtime_error(not_json_lines(path, text, n, e.what()));
    }
    if (is_trace(rec)) throw std::runtime_error(trace_given(path));
    if (!rec.is_object() || !rec.contains("episode"))
      throw std::runtime_error(fmt::format("{}:{}: a record needs an \"episode\" field", path, n));
    const std::string bad = wrong_summary_type(rec);
    if (!bad.empty()) throw std::runtime_error(fmt::format("{}:{}: {}", path, n, bad));
    out.records.push_back({n, std::move(rec)});
    out.unterminated = last_unfinished;
  }
  out.whole_bytes = out.unterminated ? text.size() : complete;
  return out;
}

std::vector<json> read_results(const std::string& path, std::vector<std::string>* warnings) {
  ParsedResults parsed = parse_results(path, read_whole(path, "results file"));
  if (parsed.half_line > 0 && warnings)
    warnings->push_back(fmt::format(
        "{}:{}: skipped a half-written last line (a run killed while writing it; running the "
        "same command again drops it and reruns that episode)",
        path, parsed.half_line));
  std::vector<json> out;
  for (auto& [line, rec] : parsed.records) out.push_back(std::move(rec));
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
    // The records as `report` reads them (parse_results): a file that is not ours is refused
    // before anything in it changes; a half-written last line is cut off, a last record
    // without its newline gets one.
    ParsedResults parsed;
    try {
      parsed = parse_results(path_, read_whole(path_, "--out"));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(fmt::format("{}; use another --out", e.what()));
    }
    for (auto& [n, rec] : parsed.records) {
      if (!rec["episode"].is_number_integer())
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
    if (parsed.half_line > 0) fs::resize_file(p, parsed.whole_bytes);
    if (parsed.unterminated) {
      std::ofstream end(path_, std::ios::binary | std::ios::app);
      end << '\n';
      if (!end.flush())
        throw std::runtime_error(fmt::format("cannot write results file '{}'", path_));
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
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(
        fmt::format("cannot write results file '{}': {}", path_, std::strerror(errno)));
  // Where the record starts: a write that fails part-way (a full disk, a file-size limit) is
  // cut back to here, so the file keeps only whole records and the next run resumes it as is.
  struct stat st {};
  const off_t start = ::fstat(fd, &st) == 0 ? st.st_size : -1;
  auto fail = [&](const char* what, int err) {
    const bool cut = start >= 0 && ::ftruncate(fd, start) == 0;
    ::close(fd);
    throw std::runtime_error(fmt::format(
        "{} results file '{}' failed: {} (episode {} not recorded{}; the episodes before it "
        "are kept: run the same command again to resume)",
        what, path_, std::strerror(err), record.value("episode", -1),
        cut ? "" : "; its partial line is dropped when the run resumes"));
  };
  std::size_t off = 0;
  while (off < line.size()) {
    const ssize_t w = ::write(fd, line.data() + off, line.size() - off);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("writing", errno);
    }
    off += std::size_t(w);
  }
  // The record is only promised once it is on disk: a failed flush (EIO, a full disk on a
  // file system that allocates late) is a failed write.
  if (::fsync(fd) != 0 && errno != EINVAL) fail("flushing", errno);
  if (::close(fd) != 0)
    throw std::runtime_error(
        fmt::format("closing results file '{}' failed: {}", path_, std::strerror(errno)));
  done_.insert(record.at("episode").get<int>());
}

}  // namespace ropras3::sim::experiment
