#include "fuzz_support.hpp"

namespace exsched::fuzz {

std::string good_file(const std::string& name) { return std::string(EXSCHED_SOURCE_DIR) + "/tests/data/good/" + name; }

}  // namespace exsched::fuzz
