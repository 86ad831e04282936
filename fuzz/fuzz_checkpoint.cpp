// Fuzz target: a checkpoint file's bytes, parsed as `evtol fly --restart` parses them. Bad
// input must end in a CheckpointError. Inputs whose first byte is odd are sealed with their
// checksum first (the rest of them, with the FNV-1a hash appended), so that the fuzzer reaches
// the sections behind the checksum.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "fsi/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto* begin = reinterpret_cast<const char*>(data);
  const bool seal = (data[0] & 1u) != 0;
  std::vector<char> bytes(begin + (seal ? 1 : 0), begin + size);
  if (seal) {
    const std::uint64_t sum = evtol::fsi::fnv1a(std::string_view(bytes.data(), bytes.size()));
    const auto* p = reinterpret_cast<const char*>(&sum);
    bytes.insert(bytes.end(), p, p + sizeof sum);
  }
  try {
    (void)evtol::fsi::parse_checkpoint(bytes, "fuzz.ckpt");
  } catch (const evtol::fsi::CheckpointError&) {
  }
  return 0;
}
