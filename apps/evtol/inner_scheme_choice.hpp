#pragma once
// The inner scheme of dual time stepping as a case names it ("runge-kutta", "lu-sgs",
// "newton-krylov"), for the flow cases' [solver] and the coupled flights' [cfd] alike.
#include <string>
#include <vector>

#include "case_file.hpp"
#include "mgfv/dual_time.hpp"

namespace evtol::app {

inline mgfv::InnerScheme inner_scheme(CaseFile& c, const std::string& key, mgfv::InnerScheme fallback) {
  constexpr mgfv::InnerScheme all[] = {mgfv::InnerScheme::runge_kutta, mgfv::InnerScheme::lu_sgs,
                                       mgfv::InnerScheme::newton_krylov};
  std::vector<std::string> names;
  for (const mgfv::InnerScheme s : all) names.emplace_back(mgfv::to_string(s));
  const std::string name = c.choice_or(key, mgfv::to_string(fallback), names);
  for (const mgfv::InnerScheme s : all) {
    if (name == mgfv::to_string(s)) return s;
  }
  return fallback;  // not reached: choice_or allows only the names
}

}  // namespace evtol::app
