#pragma once
// Checkpoints of a coupled CFD flight: the run's inputs, the flow state and every flow step's
// record so far (coupled_flight.hpp: a restart replays the records through the flight loop and
// takes the flow state, which reproduces the run bit for bit). One binary file per checkpoint,
// written to a temporary name, flushed to disk and renamed into place, and closed by a
// checksum: a run killed while writing leaves at most a stray temporary file, never a
// checkpoint that reads.
//
// The file is a header (magic, format version) and a list of sections, each with its own tag
// and version: the case's keys, the run's derived inputs, the records and the flow state
// (docs/checkpoints.md). A record or a key added later changes its section's version alone;
// a file whose format or any section's version this build does not read is refused, naming it.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "fsi/coupled_flight.hpp"

namespace evtol::fsi {

/// Named inputs of a run as canonical texts, sorted by name.
using InputTexts = std::map<std::string, std::string>;

/// What a restart must match: the case's keys as read (defaults and overrides included), and
/// what the run derived from them and from the grid (mode, cell count and order, flow step,
/// tuned gains, the grid's content).
struct RunInputs {
  InputTexts case_keys;
  InputTexts derived;
};

struct Checkpoint {
  RunInputs inputs;
  std::vector<FlowStepRecord> records;
  evtol::mgfv::States q;
};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A 64-bit FNV-1a hash, for checksums and the grid's content.
[[nodiscard]] std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed = 14695981039346656037ull);

/// A hash of the tree's meshes as the flight uses them: every domain's name, node coordinates
/// (bit for bit), cells in their order, boundary tags and interface tags.
[[nodiscard]] std::uint64_t grid_content_hash(const evtol::sliding::DomainTree& tree);

/// One input a restart would change.
struct InputDifference {
  std::string name;
  std::optional<std::string> checkpoint, run;  // none where that side did not read it
};

/// The inputs that differ between a checkpoint and a run, case keys first, in name order,
/// except the case keys that `may_change` accepts. The derived inputs must always match.
[[nodiscard]] std::vector<InputDifference> restart_differences(const RunInputs& checkpoint, const RunInputs& run,
                                                               const std::function<bool(const std::string&)>& may_change);

/// The file name of the checkpoint after `steps` flow steps: step_NNNNNNNN.ckpt.
[[nodiscard]] std::filesystem::path checkpoint_name(long steps);

/// The format version this build writes and reads.
[[nodiscard]] std::uint32_t checkpoint_format_version();

/// Called between the chunks of a write with the bytes written so far and the file's size.
using WriteProgress = std::function<void(std::size_t written, std::size_t total)>;

/// Writes atomically (see above), in chunks of 256 KiB. Throws CheckpointError naming the file.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c, const WriteProgress& progress = {});
/// Throws CheckpointError naming the file and what is wrong with it (not a checkpoint, another
/// format or section version, truncated, checksum mismatch, a section missing or unknown).
[[nodiscard]] Checkpoint read_checkpoint(const std::filesystem::path& file);
/// The same for a file's bytes already in memory, `name` standing for the file in messages.
[[nodiscard]] Checkpoint parse_checkpoint(const std::vector<char>& bytes, const std::string& name);
/// The checkpoint of the most steps in a folder (by name), if any.
[[nodiscard]] std::optional<std::filesystem::path> latest_checkpoint(const std::filesystem::path& dir);

}  // namespace evtol::fsi
