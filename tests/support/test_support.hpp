#pragma once
// Helpers shared by the tests: where the benchmark data is, where the CLI is.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace exsched::testing {

/// True in the sanitizer build (ASan + UBSan, several times slower). A test
/// that repeats an agreement check between backends over many random cases
/// runs every case there too, but compares with the slower backends on a
/// sample (kSanitizerSample: one case in that many), so that the suite stays
/// within its CI budget; the Release build compares on every case.
/// gcc says so with __SANITIZE_ADDRESS__, clang with __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define EXSCHED_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EXSCHED_TEST_SANITIZED 1
#endif
#endif
#if defined(EXSCHED_TEST_SANITIZED)
inline constexpr bool kSanitizerBuild = true;
inline constexpr int kSanitizerSample = 4;
#else
inline constexpr bool kSanitizerBuild = false;
inline constexpr int kSanitizerSample = 1;
#endif

/// The shared instances folder: $EXSCHED_DATA, else <checkout>/../shared/instances
/// when it exists; nullopt otherwise (tests then GTEST_SKIP saying so).
inline std::optional<std::filesystem::path> data_dir() {
  if (const char* e = std::getenv("EXSCHED_DATA"); e && *e) {
    std::filesystem::path p(e);
    if (std::filesystem::is_directory(p)) return p;
    return std::nullopt;
  }
  std::filesystem::path p = std::filesystem::path(EXSCHED_SOURCE_DIR) / ".." / "shared" / "instances";
  if (std::filesystem::is_directory(p)) return std::filesystem::canonical(p);
  return std::nullopt;
}

/// Source-tree path, e.g. source_path("problems/examples/paper-figure3.json").
inline std::filesystem::path source_path(const std::string& rel) {
  return std::filesystem::path(EXSCHED_SOURCE_DIR) / rel;
}

/// The built CLI: $EXSCHED_CLI, else the build tree's bin/exsched.
inline std::string cli_path() {
  const char* e = std::getenv("EXSCHED_CLI");
  return e && *e ? e : EXSCHED_CLI_PATH;
}

}  // namespace exsched::testing

#define EXSCHED_REQUIRE_DATA(var)                                                          \
  auto var##_opt = ::exsched::testing::data_dir();                                         \
  if (!var##_opt) GTEST_SKIP() << "skipped: benchmark data folder absent (set EXSCHED_DATA " \
                                  "or provide ../shared/instances)";                        \
  const std::filesystem::path var = *var##_opt
