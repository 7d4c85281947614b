// libFuzzer target: the OPTW reader (read_problem with format optw, both roundings).
#include "exsched/problem/formats_text.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exsched;
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_input_error_only([&] { (void)parse_problem_text(text, fuzz::kSource, Format::optw); });
  return 0;
}
