// Fuzz target: `--set KEY=VALUE` overrides (one per line of the input) on the default flight
// case, read as the commands read it. Bad input must end in a CaseError.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "flight_case_reader.hpp"

namespace {

const std::string& default_case() {
  static const std::string text = [] {
    std::ifstream in(EVTOL_FLIGHT_CASE);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> assignments;
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(lines, line) && assignments.size() < 16;) assignments.push_back(line);
  try {
    evtol::app::CaseFile c = evtol::app::CaseFile::from_string(default_case(), "alt12.toml");
    c.apply_overrides(assignments);
    (void)evtol::app::read_mesh_case(c);
  } catch (const evtol::app::CaseError&) {
  }
  return 0;
}
