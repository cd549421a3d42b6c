// Results files: JSON lines, one record per finished episode, appended as each episode ends,
// so an interrupted run loses only the episodes in flight and a re-run resumes.
//
// Every record carries its run's identity (run_identity.h: world and its hash, planner,
// heuristic, budget, seed, particles, epsilon, max_plans, overrides): a results file holds one
// run, and resuming with other settings is refused, naming the setting, rather than mixed.
#pragma once

#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ropras3::sim::experiment {

// Append-only, thread-safe writer over one results file.
class ResultsFile {
 public:
  // Opens `path` (creating its folder and the file). Reads the complete records already there;
  // a truncated last line (a run killed mid-write) is cut off. Throws std::runtime_error when
  // the file cannot be written, is not JSON lines, or holds a different run than `identity`.
  // The file is locked (flock) until the writer is destroyed: a second writer on the same file,
  // in this process or another, is refused with a message saying so.
  ResultsFile(std::string path, nlohmann::json identity);
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  const std::string& path() const { return path_; }
  // Indices of the episodes already recorded.
  const std::set<int>& done() const { return done_; }
  const std::vector<nlohmann::json>& existing() const { return existing_; }

  // Append one record (its "episode" field must be set); written as one line and flushed to
  // disk before returning.
  void append(nlohmann::json record);

 private:
  std::string path_;
  nlohmann::json identity_;
  std::set<int> done_;
  std::vector<nlohmann::json> existing_;
  std::mutex mutex_;
  // The descriptor holding the lock; closed (so unlocked) however the writer ends, a refusal
  // in the constructor included.
  struct LockFd {
    int fd = -1;
    ~LockFd();
  } lock_;
};

// Read every record of a results file; errors name the file and line. A half-written last
// line (a run killed mid-write, which the run resuming the file cuts off) is skipped, and said
// in `warnings` as FILE:LINE when given.
std::vector<nlohmann::json> read_results(const std::string& path,
                                         std::vector<std::string>* warnings = nullptr);

// The one reading of a results file's text that `report` (read_results) and a resuming run
// (ResultsFile) share, so they never disagree on a file: each non-blank line a record (a JSON
// object with "episode" and the summary fields of their types); a last line without its
// newline is a record when it parses, a half-written one when it starts with '{' (skipped),
// else the file is refused. Throws std::runtime_error naming FILE:LINE (or the file, for a
// trace or a pretty-printed document given as a results file).
struct ParsedResults {
  std::vector<std::pair<int, nlohmann::json>> records;  // line number, record
  int half_line = 0;            // line number of a half-written last line; 0: none
  bool unterminated = false;    // the last record has no newline after it
  std::size_t whole_bytes = 0;  // the length of the file without its half-written line
};
ParsedResults parse_results(const std::string& path, const std::string& text);

}  // namespace ropras3::sim::experiment
