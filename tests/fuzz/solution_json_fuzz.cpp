// libFuzzer target: the solution / schedule JSON reader against a valid
// problem, then the checker on whatever schedule it accepts.
#include "exsched/problem/check.hpp"
#include "exsched/problem/formats_text.hpp"
#include "fuzz_support.hpp"

namespace {
const exsched::Problem& problem() {
  static const exsched::Problem p = exsched::read_problem(exsched::fuzz::good_file("tiny-solomon.txt"));
  return p;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exsched;
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_input_error_only([&] {
    const Schedule s = schedule_from_json(problem(), parse_json_text(text, fuzz::kSource), fuzz::kSource);
    (void)check(problem(), s);
  });
  return 0;
}
