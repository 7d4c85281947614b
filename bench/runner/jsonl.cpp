#include "exsched/runner/jsonl.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "exsched/problem/types.hpp"
#include "exsched/runner/hash.hpp"

namespace exsched::runner {

namespace {

// Splits `text` into complete lines; returns the byte length of the complete
// part (everything up to and including the last newline).
std::size_t parse_lines(const std::string& text, const std::string& path, std::vector<JsonLine>& out,
                        const std::function<void(const std::string&)>& note) {
  std::size_t pos = 0, lineno = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    ++lineno;
    if (nl == std::string::npos) {
      note(path + ": line " + std::to_string(lineno) + ": torn last line (" + std::to_string(text.size() - pos) +
           " bytes, no newline) dropped: its job runs again");
      return pos;
    }
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.push_back({nlohmann::ordered_json::parse(line), lineno});
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ": line " + std::to_string(lineno) + ": not a JSON record (" + e.what() + ")");
    }
    if (!out.back().value.is_object())
      throw InputError(path + ": line " + std::to_string(lineno) + ": not a JSON object");
  }
  return pos;
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

std::vector<JsonLine> read_jsonl(const std::string& path, const std::function<void(const std::string&)>& note) {
  return parse_jsonl_text(read_file_bytes(path), path, note);
}

std::vector<JsonLine> parse_jsonl_text(const std::string& text, const std::string& source,
                                       const std::function<void(const std::string&)>& note) {
  std::vector<JsonLine> out;
  parse_lines(text, source, out, note);
  return out;
}

ResultsWriter::ResultsWriter(const std::string& path, const std::function<void(const std::string&)>& note)
    : path_(path) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path + ": cannot open for appending (" + errno_text() + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path + ": another runner is writing this file (locked)");
  }
  const std::string text = read_file_bytes(path);
  const std::size_t complete = parse_lines(text, path, existing_, note);
  if (complete < text.size() && ::ftruncate(fd_, static_cast<off_t>(complete)) != 0)
    throw InputError(path + ": cannot cut the torn last line (" + errno_text() + ")");
  if (::lseek(fd_, 0, SEEK_END) < 0) throw InputError(path + ": seek failed (" + errno_text() + ")");
}

ResultsWriter::~ResultsWriter() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

void ResultsWriter::append(const nlohmann::ordered_json& record) {
  // One write() per record: a kill leaves at most one torn line, and it is
  // always the last one (read back and cut off above).
  // Invalid UTF-8 (a child's stderr) is replaced rather than thrown on.
  const std::string line = record.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path_ + ": write failed (" + errno_text() + ")");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) throw InputError(path_ + ": fsync failed (" + errno_text() + ")");
}

}  // namespace exsched::runner
