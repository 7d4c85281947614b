#pragma once
// What the files of the models (gap_model.cpp, the gap_*.cpp that build,
// split, encode and decode it, and the request models) share: the time
// tolerance.
namespace exsched::mip::detail {

// Times are sums of rounded doubles; comparisons allow this much.
inline constexpr double kTimeEps = 1e-9;

}  // namespace exsched::mip::detail
