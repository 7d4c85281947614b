#pragma once
// JSON Lines results files: reading (a torn last line — a write cut short by
// a kill — is dropped, any other bad line is an error) and the append-only
// writer the runner uses (one write() per line, then fsync).
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace exsched::runner {

struct JsonLine {
  nlohmann::ordered_json value;  // ordered: objective names keep their priority order
  std::size_t line = 0;  // 1-based, for messages
};

/// Reads every complete line. A final line without its newline is dropped
/// (with a note) when it is not valid JSON... or even when it is: a record is
/// only final once its newline is written. A missing file is an InputError.
std::vector<JsonLine> read_jsonl(const std::string& path, const std::function<void(const std::string&)>& note);
/// read_jsonl on a file's content already in memory; `source` names it in messages.
std::vector<JsonLine> parse_jsonl_text(const std::string& text, const std::string& source,
                                       const std::function<void(const std::string&)>& note);

/// The runner's results file, opened for appending and locked (flock) so two
/// runners never write one file. A torn tail is cut off (ftruncate) before the
/// first append, so the next record starts on a fresh line.
class ResultsWriter {
 public:
  ResultsWriter(const std::string& path, const std::function<void(const std::string&)>& note);
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  ~ResultsWriter();
  /// The complete lines that were in the file when it was opened.
  const std::vector<JsonLine>& existing() const { return existing_; }
  /// Appends `record` as one line, then fsync. Throws InputError on I/O failure.
  void append(const nlohmann::ordered_json& record);

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<JsonLine> existing_;
};

}  // namespace exsched::runner
