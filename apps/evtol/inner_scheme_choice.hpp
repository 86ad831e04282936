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

inline constexpr std::array<evtol::mgfv::InnerScheme, 3> all_inner_schemes = {
    evtol::mgfv::InnerScheme::runge_kutta, evtol::mgfv::InnerScheme::lu_sgs, evtol::mgfv::InnerScheme::newton_krylov};

/// The scheme of a name that a getter has already checked against the names.
inline evtol::mgfv::InnerScheme parse_inner_scheme(const std::string& name) {
  for (const evtol::mgfv::InnerScheme s : all_inner_schemes) {
    if (name == evtol::mgfv::to_string(s)) return s;
  }
  throw std::logic_error("unknown inner scheme '" + name + "'");
}

}  // namespace evtol::app
