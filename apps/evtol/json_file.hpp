#pragma once
// The app's JSON files (summary.json, tune.json, propcal.json, mesh_report.json), built as
// nlohmann::ordered_json so that their keys stay in the order they are set in: the order
// docs/commands.md describes them in.
#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace evtol::app {

using nlohmann::ordered_json;

/// The file's text: two-space indentation and a final newline. NaN and infinities are null
/// (JSON has no number for them), numbers are in shortest round-trip form, and bytes that are
/// not UTF-8 (a path in another encoding) become U+FFFD rather than failing a run at its end.
[[nodiscard]] std::string json_text(const ordered_json& j);

/// Writes json_text(j) to `path` whole, or throws std::runtime_error naming the file.
void write_json(const std::filesystem::path& path, const ordered_json& j);

/// The value, or null where there is none.
template <class T>
[[nodiscard]] ordered_json or_null(const std::optional<T>& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}

/// [x, y, z].
[[nodiscard]] inline ordered_json xyz(const Eigen::Vector3d& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

}  // namespace evtol::app
