#include "json_file.hpp"

#include "io/vtk_series.hpp"

namespace evtol::app {

std::string json_text(const ordered_json& j) {
  return j.dump(2, ' ', false, ordered_json::error_handler_t::replace) + '\n';
}

void write_json(const std::filesystem::path& path, const ordered_json& j) { io::write_text(path, json_text(j)); }

}  // namespace evtol::app
