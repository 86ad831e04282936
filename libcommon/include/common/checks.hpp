#pragma once
// Argument checks shared by the libraries, so that every refused number is named the same way:
// "<what> must be finite and positive, got <value>".
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace evtol {

/// The shortest text that reads back as `value` ("nan", "inf", "-inf" for those).
[[nodiscard]] inline std::string number_text(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

/// Throws Error("<what> must be finite and positive, got <value>") unless `value` is; `what`
/// names the number and where it belongs ("hover_speed: mass_kg").
template <class Error = std::invalid_argument>
void require_positive(double value, std::string_view what) {
  if (!(std::isfinite(value) && value > 0.0))
    throw Error(std::string(what) + " must be finite and positive, got " + number_text(value));
}

}  // namespace evtol
