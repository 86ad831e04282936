#pragma once
// What `evtol fly --restart` compares with its checkpoint (checkpoint.hpp): the case's keys as
// read, and what the run made of them and of the grid; and the refusal that names every input
// a restart would change, by the case-key registry's rule (case_keys.hpp).
#include <filesystem>

#include "fsi/checkpoint.hpp"
#include "fsi/coupled_flight.hpp"

namespace evtol::app {

/// The run's inputs: `case_keys` (app::CaseFile::resolved) and the derived ones: the mode, the
/// cell count, the grid's content hash, the flow step, the spin-up steps and the PD gains.
[[nodiscard]] fsi::RunInputs run_inputs(const fsi::InputTexts& case_keys, const fsi::CoupledFlight& f,
                                   const flight::PreparedFlight& p);

/// Throws app::CaseError naming `file`, each input that differs (with both values) and the
/// keys a restart may change, unless only those differ.
void check_restart_inputs(const std::filesystem::path& file, const fsi::RunInputs& checkpoint, const fsi::RunInputs& run);

}  // namespace evtol::app
