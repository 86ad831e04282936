#pragma once
// Union–find over the faces of both sides of an interface (side a's first, then side b's): the
// connected groups of the overlap graph, each named by its smallest face. Internal to
// libsliding (the closure and the interface both need the groups).
#include <algorithm>
#include <cstdint>
#include <vector>

namespace evtol::sliding::detail {

class FaceGroups {
 public:
  explicit FaceGroups(std::size_t n) : root_(n) {
    for (std::size_t k = 0; k < n; ++k) root_[k] = static_cast<std::int32_t>(k);
  }
  [[nodiscard]] std::int32_t find(std::int32_t k) {
    while (root_[k] != k) k = root_[k] = root_[root_[k]];
    return k;
  }
  void join(std::int32_t u, std::int32_t v) {
    u = find(u);
    v = find(v);
    if (u != v) root_[std::max(u, v)] = std::min(u, v);
  }
  [[nodiscard]] std::int32_t count() {
    std::int32_t c = 0;
    for (std::size_t k = 0; k < root_.size(); ++k) c += find(static_cast<std::int32_t>(k)) == static_cast<std::int32_t>(k);
    return c;
  }

 private:
  std::vector<std::int32_t> root_;
};

}  // namespace evtol::sliding::detail
