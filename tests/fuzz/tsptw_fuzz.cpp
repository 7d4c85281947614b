// libFuzzer target: the TSPTW (Dumas) reader.
#include "exsched/problem/formats_text.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exsched;
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_input_error_only([&] { (void)parse_problem_text(text, fuzz::kSource, Format::tsptw); });
  return 0;
}
