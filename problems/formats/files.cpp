// Files: reading a problem of any format, reading JSON, writing atomically.
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "exsched/problem/formats.hpp"
#include "exsched/problem/formats_text.hpp"
#include "json_fields.hpp"

namespace exsched {

namespace {

std::string errno_text(int e) { return std::generic_category().message(e); }

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) throw InputError(path + ": no such file");
  if (std::filesystem::is_directory(st)) throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading: " + errno_text(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return ss.str();
}

// The content-based choice of read_problem(automatic), documented in
// docs/formats.md: '{' or '[' -> json, "!!" -> tsptw, anything else -> optw.
// ('[' is never valid JSON here, but it is certainly not a text format.)
Format detect(const std::string& text) {
  std::size_t b = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) b = 3;  // a UTF-8 byte-order mark
  b = text.find_first_not_of(" \t\r\n", b);
  if (b == std::string::npos) return Format::optw;
  if (text[b] == '{' || text[b] == '[') return Format::json;
  if (text.compare(b, 2, "!!") == 0) return Format::tsptw;
  return Format::optw;
}

}  // namespace

Format format_from_string(const std::string& s) {
  if (s == "auto") return Format::automatic;
  if (s == "json") return Format::json;
  if (s == "optw") return Format::optw;
  if (s == "tsptw") return Format::tsptw;
  throw InputError("unknown format " + formats_detail::json_quoted(s) +
                   " (expected auto, json, optw or tsptw)");
}

Problem read_problem(const std::string& path, Format format, int optw_decimals) {
  return parse_problem_text(read_text_file(path), path, format, optw_decimals);
}

Problem parse_problem_text(const std::string& text, const std::string& path, Format format, int optw_decimals) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": empty file");
  if (format == Format::automatic) format = detect(text);
  switch (format) {
    case Format::json:
      return problem_from_json(formats_detail::parse_json_text(text, path), path);
    case Format::tsptw: {
      std::istringstream in(text);
      return read_tsptw(in, path);
    }
    case Format::optw:
    case Format::automatic:
      break;
  }
  std::istringstream in(text);
  return read_optw(in, path, optw_decimals);
}

nlohmann::json read_json_file(const std::string& path) { return parse_json_text(read_text_file(path), path); }

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  return formats_detail::parse_json_text(text, source);
}

void write_file_atomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (!target.has_filename()) throw InputError(path + ": not a file name");
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  // A unique name in the target's folder, so that the rename stays on one
  // file system (and is therefore atomic). O_EXCL refuses to reuse a name.
  static std::atomic<unsigned long> counter{0};
  fs::path tmp;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    // Appended piece by piece: GCC 12 misreports a chain of '+' here (-Wrestrict).
    std::string name = ".";
    name.append(target.filename().string()).append(".tmp.").append(std::to_string(::getpid()));
    name.append(".").append(std::to_string(counter++));
    tmp = dir / name;
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && (errno != EEXIST || attempt > 100))
      throw InputError(path + ": cannot create a temporary file in " + dir.string() + ": " +
                       errno_text(errno));
  }
  auto abandon = [&](const std::string& what, int e) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw InputError(path + ": " + what + ": " + errno_text(e));
  };
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write failed", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // No fsync: the rename alone guarantees readers see the old or the new
  // file, never a part; durability across a power cut is not promised.
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw InputError(path + ": write failed: " + errno_text(e));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw InputError(path + ": cannot replace the file: " + errno_text(e));
  }
}

}  // namespace exsched
