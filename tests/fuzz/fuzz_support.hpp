#pragma once
// Shared by the libFuzzer targets (docs/reliability.md). A reader may only
// fail with an InputError whose message is one line that starts with the
// source name; any other exception, a multi-line message or a sanitizer
// report is a finding (libFuzzer saves the input as crash-*).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "exsched/problem/types.hpp"

namespace exsched::fuzz {

/// The name the targets pass as the file name; every message must start with it.
inline const std::string kSource = "fuzz-input";

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

inline void expect_one_line(const InputError& e, const std::string& source = kSource) {
  const std::string m = e.what();
  if (m.empty()) finding("empty InputError message");
  if (m.find('\n') != std::string::npos || m.find('\r') != std::string::npos)
    finding("InputError message is not one line: " + m);
  if (m.compare(0, source.size() + 2, source + ": ") != 0)
    finding("InputError message does not start with the source name: " + m);
}

/// Runs `f`; an InputError is the expected outcome for bad input, anything
/// else that escapes is a finding.
template <class F>
void expect_input_error_only(F&& f, const std::string& source = kSource) {
  try {
    f();
  } catch (const InputError& e) {
    expect_one_line(e, source);
  } catch (const std::exception& e) {
    finding(std::string("escaped exception (not InputError): ") + e.what());
  }
}

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// The repository's tests/data/good/NAME (compiled-in source path).
std::string good_file(const std::string& name);

}  // namespace exsched::fuzz
