#pragma once
// The inner scheme of dual time stepping as a case names it ("runge-kutta", "lu-sgs",
// "newton-krylov"), for the flow cases' [solver] and the coupled flights' [cfd] alike.
#include <string>

#include "case_file.hpp"
#include "mgfv/dual_time.hpp"

namespace evtol::app {

inline mgfv::InnerScheme inner_scheme(CaseFile& c, const std::string& key, mgfv::InnerScheme fallback) {
  const std::string name = c.choice_or(key, mgfv::to_string(fallback), {"runge-kutta", "lu-sgs", "newton-krylov"});
  return name == "lu-sgs"          ? mgfv::InnerScheme::lu_sgs
         : name == "newton-krylov" ? mgfv::InnerScheme::newton_krylov
                                   : mgfv::InnerScheme::runge_kutta;
}

}  // namespace evtol::app
