// The app's JSON files: the text the summaries are written as and the failure of a write.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "json_file.hpp"

using evtol::app::ordered_json;

namespace fs = std::filesystem;

TEST_CASE("a JSON file keeps its keys in order, escapes strings and writes null for non-finite numbers",
          "[app][json]") {
  ordered_json j;
  j["z"] = 1.5;
  j["s"] = "q\"\\\n\t\x01";
  j["list"] = ordered_json::array({1.0, NAN, std::numeric_limits<double>::infinity()});
  j["o"] = {{"t", true}, {"n", evtol::app::or_null(std::optional<double>{})}, {"i", 3}};
  j["e"] = ordered_json::array();
  j["a"] = evtol::app::xyz(Eigen::Vector3d(0.1, -2.0, 1e-300));
  CHECK(evtol::app::json_text(j) ==
        "{\n  \"z\": 1.5,\n  \"s\": \"q\\\"\\\\\\n\\t\\u0001\",\n  \"list\": [\n    1.0,\n    null,\n    null\n  ],\n"
        "  \"o\": {\n    \"t\": true,\n    \"n\": null,\n    \"i\": 3\n  },\n  \"e\": [],\n"
        "  \"a\": [\n    0.1,\n    -2.0,\n    1e-300\n  ]\n}\n");
}

TEST_CASE("numbers in a JSON file read back as the same doubles", "[app][json]") {
  const double x = 0.1 + 0.2, tiny = 4.9406564584124654e-324, big = 1.7976931348623157e308;
  ordered_json j = ordered_json::array({x, tiny, big});
  const ordered_json back = ordered_json::parse(evtol::app::json_text(j));
  CHECK(back[0].get<double>() == x);
  CHECK(back[1].get<double>() == tiny);
  CHECK(back[2].get<double>() == big);
}

TEST_CASE("a string that is not UTF-8 is written with a replacement character, not refused", "[app][json]") {
  ordered_json j = "caf\xe9";
  CHECK(evtol::app::json_text(j) == "\"caf\xef\xbf\xbd\"\n");
}

TEST_CASE("a JSON file that cannot be written is an error that names it", "[app][json]") {
  const fs::path missing = fs::temp_directory_path() / "evtol-json-file-test-no-such-folder" / "summary.json";
  fs::remove_all(missing.parent_path());
  CHECK_THROWS_WITH(evtol::app::write_json(missing, ordered_json::object()),
                    Catch::Contains("could not write") && Catch::Contains(missing.string()));
  // A full disk shows only when the buffer goes out: /dev/full takes the open and fails the write.
  if (fs::exists("/dev/full")) {
    CHECK_THROWS_WITH(evtol::app::write_json("/dev/full", ordered_json::object()), Catch::Contains("/dev/full"));
  }
}

TEST_CASE("a JSON file is written whole", "[app][json]") {
  const fs::path path = fs::temp_directory_path() / "evtol-json-file-test.json";
  const ordered_json j = {{"status", "completed"}, {"steps", 20}};
  evtol::app::write_json(path, j);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == evtol::app::json_text(j));
  fs::remove(path);
}
