#pragma once
// A message from parts streamed in a row (numbers with `Precision` significant digits), for
// the geometry and grid errors that name a parameter and its value.
#include <sstream>
#include <string>

namespace evtol::flight {

template <int Precision = 6, typename... Parts>
[[nodiscard]] std::string text(const Parts&... parts) {
  std::ostringstream out;
  out.precision(Precision);
  (out << ... << parts);
  return out.str();
}

}  // namespace evtol::flight
