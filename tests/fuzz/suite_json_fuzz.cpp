// libFuzzer target: the suite reader (parse_suite on parsed JSON text), with
// this build's registry validating backend names and options.
#include "exsched/problem/formats_text.hpp"
#include "exsched/runner/suite.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exsched;
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_input_error_only(
      [&] { (void)runner::parse_suite(parse_json_text(text, fuzz::kSource), fuzz::kSource); });
  return 0;
}
