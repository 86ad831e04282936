// An output folder appears under its name only when complete.
#include <catch2/catch.hpp>

#include <fstream>

#include "output_dir.hpp"

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("evtol-output-dir-test-" + name);
  fs::remove_all(p);
  return p;
}

}  // namespace

TEST_CASE("nothing appears until commit, and an abandoned run leaves nothing", "[app][output]") {
  const fs::path root = fresh_dir("abandon");
  {
    evtol::app::OutputDir out(root / "result");
    std::ofstream(out.file("a.txt")) << "x";
    CHECK_FALSE(fs::exists(root / "result"));
  }
  CHECK_FALSE(fs::exists(root / "result"));
  CHECK(fs::is_empty(root));
  fs::remove_all(root);
}

TEST_CASE("commit replaces an older result as a whole", "[app][output]") {
  const fs::path root = fresh_dir("replace");
  fs::create_directories(root / "result");
  std::ofstream(root / "result" / "stale.txt") << "old";
  {
    evtol::app::OutputDir out(root / "result");
    std::ofstream(out.file("figures/new.txt")) << "new";
    CHECK(fs::exists(root / "result" / "stale.txt"));
    out.commit();
  }
  CHECK(fs::exists(root / "result" / "figures" / "new.txt"));
  CHECK_FALSE(fs::exists(root / "result" / "stale.txt"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(root)) ++entries;
  CHECK(entries == 1);
  fs::remove_all(root);
}
