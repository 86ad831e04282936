#pragma once
// The inner scheme of dual time stepping as a case names it ("runge-kutta", "lu-sgs",
// "newton-krylov"), for the flow cases' [solver] and the coupled flights' [cfd] alike.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "mgfv/dual_time.hpp"

namespace evtol::app {

inline constexpr std::array<mgfv::InnerScheme, 3> all_inner_schemes = {
    mgfv::InnerScheme::runge_kutta, mgfv::InnerScheme::lu_sgs, mgfv::InnerScheme::newton_krylov};

/// The scheme of a name that a getter has already checked against the names.
inline mgfv::InnerScheme parse_inner_scheme(const std::string& name) {
  for (const mgfv::InnerScheme s : all_inner_schemes) {
    if (name == mgfv::to_string(s)) return s;
  }
  throw std::logic_error("unknown inner scheme '" + name + "'");
}

/// Reads an inner scheme from a case that is not bound to a registry.
inline mgfv::InnerScheme inner_scheme(CaseFile& c, const std::string& key, mgfv::InnerScheme fallback) {
  std::vector<std::string> names;
  for (const mgfv::InnerScheme s : all_inner_schemes) names.emplace_back(mgfv::to_string(s));
  return parse_inner_scheme(c.choice_or(key, mgfv::to_string(fallback), names));
}

}  // namespace evtol::app
