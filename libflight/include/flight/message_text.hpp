#pragma once
// A message from parts written in a row, for the geometry and grid errors that name a parameter
// and its value: numbers with `Precision` significant digits ({:g}), everything else as fmt
// writes it.
#include <concepts>
#include <string>

#include <fmt/format.h>

namespace evtol::flight {

template <int Precision = 6, typename... Parts>
[[nodiscard]] std::string text(const Parts&... parts) {
  std::string out;
  const auto add = [&out](const auto& part) {
    if constexpr (std::floating_point<std::decay_t<decltype(part)>>) {
      fmt::format_to(std::back_inserter(out), "{:.{}g}", part, Precision);
    } else {
      fmt::format_to(std::back_inserter(out), "{}", part);
    }
  };
  (add(parts), ...);
  return out;
}

}  // namespace evtol::flight
