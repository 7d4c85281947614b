// libFuzzer target: the native problem JSON reader, and the writer on what it
// accepts (a problem read back from its own JSON must read again).
#include "exsched/problem/formats_text.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exsched;
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_input_error_only([&] {
    const Problem p = parse_problem_text(text, fuzz::kSource, Format::json);
    const std::string again = problem_to_json(p).dump();
    try {
      (void)problem_from_json(nlohmann::json::parse(again), "round-trip");
    } catch (const InputError& e) {
      fuzz::finding(std::string("an accepted problem does not read back from its own JSON: ") + e.what());
    }
  });
  return 0;
}
