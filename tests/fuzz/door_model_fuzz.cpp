// libFuzzer target: the door-model reader of `--door-model FILE`
// (docs/formats.md) for the default office building over a 30-minute
// interval. An accepted model must give a probability in [0, 1] for every
// door at every whole minute of the interval.
#include <sstream>

#include "exsched/problem/office/building.hpp"
#include "exsched/problem/office/door_model_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exsched;
  const office::Building& b = office::default_building();
  std::istringstream in(fuzz::text_of(data, size));
  fuzz::expect_input_error_only([&] {
    const office::Truth t = office::parse_door_model(in, fuzz::kSource, b, 30.0);
    if (t.door_count() != b.doors().size()) fuzz::finding("an accepted model does not cover every door");
    for (std::size_t d = 0; d < t.door_count(); ++d)
      for (int m = 0; m <= 30; ++m) {
        const double p = t.p_open(office::door_id(d), m);
        if (!(p >= 0.0 && p <= 1.0)) fuzz::finding("an accepted model gives a probability outside [0, 1]");
      }
  });
  return 0;
}
