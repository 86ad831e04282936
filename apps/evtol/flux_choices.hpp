#pragma once
// The flux and gradient options of the flow operator as a case names them, for the flow cases'
// [solver] and the coupled flights' [cfd] alike: the same four keys in either table
// (`<table>.gradient`, `<table>.low_mach`, `<table>.low_mach_cutoff`,
// `<table>.positivity_fallback`), registered by add_flux_keys (case_key_builders.hpp) and read
// by read_flux_options. The defaults are libmgfv's (OperatorSettings, RoeSettings).
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "case_file.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/roe_flux.hpp"

namespace evtol::app {

inline constexpr std::array<std::pair<evtol::mgfv::LowMach, std::string_view>, 2> low_mach_names = {
    {{evtol::mgfv::LowMach::none, "none"}, {evtol::mgfv::LowMach::lmroe, "lmroe"}}};
inline constexpr std::array<std::pair<evtol::mgfv::Gradient, std::string_view>, 2> gradient_names = {
    {{evtol::mgfv::Gradient::green_gauss, "green_gauss"}, {evtol::mgfv::Gradient::least_squares, "least_squares"}}};

/// The names of a choice's values, in the order of its table.
template <class Table>
std::vector<std::string> choice_names(const Table& table) {
  std::vector<std::string> names;
  for (const auto& [value, name] : table) names.emplace_back(name);
  return names;
}

/// The name of a value.
template <class Table, class Value>
std::string name_of(const Table& table, Value v) {
  for (const auto& [value, name] : table) {
    if (value == v) return std::string(name);
  }
  throw std::logic_error("a value without a name");
}

/// The value of a name that a getter has already checked against the names.
template <class Table>
auto value_of(const Table& table, const std::string& name) {
  for (const auto& [value, n] : table) {
    if (n == name) return value;
  }
  throw std::logic_error("unknown choice '" + name + "'");
}

/// Reads `table`.gradient, .low_mach, .low_mach_cutoff and .positivity_fallback into `op`, each
/// defaulting to what `op` holds.
inline void read_flux_options(CaseFile& c, const std::string& table, evtol::mgfv::OperatorSettings& op) {
  op.gradient = value_of(gradient_names, c.choice_or(table + ".gradient", name_of(gradient_names, op.gradient)));
  op.roe.low_mach = value_of(low_mach_names, c.choice_or(table + ".low_mach", name_of(low_mach_names, op.roe.low_mach)));
  op.roe.low_mach_cutoff = c.number_or(table + ".low_mach_cutoff", op.roe.low_mach_cutoff);
  op.roe.positivity_fallback = c.boolean_or(table + ".positivity_fallback", op.roe.positivity_fallback);
}

}  // namespace evtol::app
