// Fuzz target: an `evtol flow` case file as text, read and checked as `evtol flow` reads it
// (mesh files it names are not there: the target runs in an empty folder). Bad input must end
// in a CaseError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "case_file.hpp"
#include "flow_case.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto dir = std::filesystem::temp_directory_path() / ("evtol_fuzz_flow_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::current_path(dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    evtol::app::CaseFile c = evtol::app::CaseFile::from_string(text, "fuzz.toml");
    (void)evtol::app::flow::read_flow_case(c, "fuzz.toml", c.table_names("boundary"));
  } catch (const evtol::app::CaseError&) {
  }
  return 0;
}
