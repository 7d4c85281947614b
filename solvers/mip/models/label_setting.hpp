#pragma once
// Label setting (Dijkstra's selection rule on a dense graph) for the time
// bounds of the gap model: earliest starts forward, latest starts backward.
#include <cmath>
#include <cstddef>
#include <vector>

namespace exsched::mip::detail {

/// Settles the items one at a time: among the unsettled ones with a finite
/// label, the one whose label comes first (`first(a, b)`: label a comes before
/// label b; ties to the lower index), and calls `relax(u)` for it, which may
/// move the labels of the others. Correct when a relaxation never moves a
/// label past the settled one's (arrival times are FIFO: waiting never makes
/// a later departure arrive earlier), so that relaxing settled items changes
/// nothing. O(n^2) plus n calls of `relax`.
template <class First, class Relax>
void label_setting(const std::vector<double>& label, First first, Relax relax) {
  const std::size_t n = label.size();
  std::vector<char> done(n, 0);
  for (;;) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && std::isfinite(label[i]) && (u == n || first(label[i], label[u]))) u = i;
    if (u == n) return;
    done[u] = 1;
    relax(u);
  }
}

}  // namespace exsched::mip::detail
