#pragma once
// The short constructors of registry entries that case_keys.cpp and flow_case_keys.cpp write
// their tables with (internal to the app).
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "case_keys.hpp"
#include "flux_choices.hpp"
#include "inner_scheme_choice.hpp"

namespace evtol::app::key_builders {

inline constexpr double inf = std::numeric_limits<double>::infinity();

inline Bounds any() { return {}; }
inline Bounds positive() { return Bounds::positive(); }
inline Bounds non_negative() { return Bounds::non_negative(); }
inline Bounds between(double lo, double hi) { return Bounds::between(lo, hi); }
inline Bounds above_open(double lo, double hi, std::string text) { return Bounds{lo, hi, true, std::move(text)}; }
inline Bounds whole_from(long lo) {
  return Bounds{static_cast<double>(lo), 1e9, false, fmt::format("a whole number >= {}", lo)};
}
inline Bounds whole_between(long lo, long hi) {
  return Bounds{static_cast<double>(lo), static_cast<double>(hi), false, fmt::format("a whole number in [{}, {}]", lo, hi)};
}

inline KeySpec number(std::string name, std::string unit, Bounds b, std::string what, OnRestart r = OnRestart::refuse) {
  return KeySpec{std::move(name), KeyKind::number, std::move(unit), std::move(b), {}, r, std::move(what), false, {}};
}
inline KeySpec integer(std::string name, Bounds b, std::string what, OnRestart r = OnRestart::refuse) {
  return KeySpec{std::move(name), KeyKind::integer, "", std::move(b), {}, r, std::move(what), false, {}};
}
inline KeySpec vector3(std::string name, std::string unit, Bounds b, std::string what) {
  return KeySpec{std::move(name), KeyKind::vector3, std::move(unit), std::move(b), {}, OnRestart::refuse, std::move(what), false, {}};
}
inline KeySpec boolean(std::string name, std::string what) {
  return KeySpec{std::move(name), KeyKind::boolean, "", Bounds{}, {}, OnRestart::refuse, std::move(what), false, {}};
}
inline KeySpec choice(std::string name, std::vector<std::string> choices, std::string what) {
  return KeySpec{std::move(name), KeyKind::choice, "", Bounds{}, std::move(choices), OnRestart::refuse, std::move(what), false, {}};
}
inline KeySpec text(std::string name, std::string what) {
  return KeySpec{std::move(name), KeyKind::text, "", Bounds{}, {}, OnRestart::refuse, std::move(what), false, {}};
}

/// The inner schemes' names, for the choices of the keys that pick one.
inline std::vector<std::string> inner_schemes() {
  std::vector<std::string> names;
  for (const evtol::mgfv::InnerScheme s : all_inner_schemes) names.emplace_back(evtol::mgfv::to_string(s));
  return names;
}

/// The flux and gradient keys of the flow operator under `table` ("solver", "cfd"), read by
/// read_flux_options (flux_choices.hpp).
inline void add_flux_keys(std::vector<KeySpec>& k, const std::string& table) {
  k.push_back(choice(table + ".gradient", choice_names(gradient_names), "the cells' gradients"));
  k.push_back(choice(table + ".low_mach", choice_names(low_mach_names),
                     "Roe's dissipation at low Mach: plain, or Rieper's fix (lmroe)"));
  k.push_back(number(table + ".low_mach_cutoff", "", above_open(0.0, 1.0, "a number in (0, 1]"),
                     "lmroe: the Mach number below which the fix holds its scaling"));
  k.push_back(boolean(table + ".positivity_fallback", "the HLLE flux where Roe's intermediate states are unphysical"));
}
}  // namespace evtol::app::key_builders
