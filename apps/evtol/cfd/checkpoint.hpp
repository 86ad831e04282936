#pragma once
// Checkpoints of a coupled CFD flight: the flow state and every flow step's record so far
// (coupled_flight.hpp: a restart replays the records through the flight loop and takes the
// flow state, which reproduces the run bit for bit). One binary file per checkpoint, written
// to a temporary name, flushed to disk and renamed into place, and closed by a checksum: a run
// killed while writing leaves at most a stray temporary file, never a checkpoint that reads.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "cfd/coupled_flight.hpp"

namespace evtol::cfd {

struct Checkpoint {
  std::uint64_t fingerprint = 0;  // of the case, the mode and the grid: a restart must match it
  std::vector<FlowStepRecord> records;
  mgfv::States q;
};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A 64-bit FNV-1a hash, for fingerprints.
[[nodiscard]] std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed = 14695981039346656037ull);

/// The file name of the checkpoint after `steps` flow steps: step_NNNNNNNN.ckpt.
[[nodiscard]] std::filesystem::path checkpoint_name(long steps);

/// Writes atomically (see above). Throws CheckpointError naming the file.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c);
/// Throws CheckpointError naming the file and what is wrong with it (not a checkpoint, another
/// version, truncated, checksum mismatch).
[[nodiscard]] Checkpoint read_checkpoint(const std::filesystem::path& file);
/// The checkpoint of the most steps in a folder (by name), if any.
[[nodiscard]] std::optional<std::filesystem::path> latest_checkpoint(const std::filesystem::path& dir);

}  // namespace evtol::cfd
