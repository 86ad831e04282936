#pragma once
// The three resolutions of the grid: `tiny` (tests: at most 60k cells, under a minute), `coarse`
// (a laptop run: at most 250k cells) and `paper` (about 3.2M cells split like the paper's Table 2:
// outer 371k, middle 318k, body 1.54M, each propeller 120k; 0.001 L at the blade edges).
#include <optional>
#include <string_view>

#include "grid/grid_params.hpp"

namespace evtol::grid {

[[nodiscard]] MeshSizes preset_sizes(Preset preset);

// "tiny", "coarse", "paper"; nullopt for anything else.
[[nodiscard]] std::optional<Preset> parse_preset(std::string_view name);
[[nodiscard]] std::optional<AeroMode> parse_aero_mode(std::string_view name);

// The paper's Table 2 cell counts, for comparison.
struct Table2 {
  static constexpr long long outer = 371128, middle = 318014, body = 1544660, propeller = 120194;
};

}  // namespace evtol::grid
