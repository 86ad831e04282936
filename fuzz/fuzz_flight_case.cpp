// Fuzz target: a flight case file (the one case of `evtol fly`, `tune`, `mesh`, `propcal`) as
// text, read and checked as the commands read it. Bad input must end in a CaseError, never in
// a crash, undefined behaviour or a logic_error (a key read but not registered).
#include <cstddef>
#include <cstdint>
#include <string>

#include "case_file.hpp"
#include "flight_case_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    evtol::app::CaseFile c = evtol::app::CaseFile::from_string(text, "fuzz.toml");
    (void)evtol::app::read_mesh_case(c);
  } catch (const evtol::app::CaseError&) {
  }
  return 0;
}
