// The flow case's registry against its readers: every registered key is read by some case of
// examples/flow (or a variant of one), a key that the readers read is registered (the readers
// throw std::logic_error otherwise), and the patterns match the names they stand for only.
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "case_file.hpp"
#include "case_keys.hpp"
#include "flow_case.hpp"

namespace app = evtol::app;

namespace {

// The registry entries that reading `file` with `overrides` touched.
void read_into(std::set<std::string>& entries, const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  INFO(file.string());
  app::CaseFile c = app::CaseFile::from_file(file);
  c.apply_overrides(overrides);
  (void)app::flow::read_flow_case(c, file, c.table_names("boundary"));
  for (const auto& [key, value] : c.resolved()) {
    const app::KeySpec* k = app::find_flow_case_key(key);
    REQUIRE(k != nullptr);
    entries.insert(k->name);
  }
}

// A case written for the test, beside the other temporary files.
std::filesystem::path written(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "evtol-flow-keys-test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace

TEST_CASE("the flow keys' patterns stand for one segment each", "[app][keys]") {
  CHECK(app::find_flow_case_key("boundary.xmin.kind")->name == "boundary.<tag>.kind");
  CHECK(app::find_flow_case_key("boundary.box.far.kind")->name == "boundary.<domain>.<tag>.kind");
  CHECK(app::find_flow_case_key("initial.region.2.box.min")->name == "initial.region.<n>.box.min");
  CHECK(app::find_flow_case_key("initial.rho")->name == "initial.rho");
  CHECK(app::find_flow_case_key("domain.rotor.mesh.inner.radius")->name == "domain.<name>.mesh.inner.radius");
  CHECK(app::find_flow_case_key("boundary..kind") == nullptr);
  CHECK(app::find_flow_case_key("boundary.kind") == nullptr);
  CHECK(app::find_flow_case_key("solver.no_such_key") == nullptr);
}

TEST_CASE("every registered flow key is read by the flow case's readers", "[app][keys]") {
  const std::filesystem::path dir = EVTOL_FLOW_EXAMPLES;
  std::set<std::string> read;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".toml") read_into(read, entry.path(), {});
  }
  // What no example sets: a rigid motion, the inner schemes' settings, the held limiters.
  read_into(read, dir / "vortex.toml",
            {"motion.kind=\"rigid\"", "solver.inner_scheme=\"newton-krylov\"", "solver.krylov_dimension=20",
             "solver.krylov_tolerance=0.1", "solver.sweep_blocks=2", "solver.freeze_limiter_after=5",
             "solver.freeze_limiter_span=2", "solver.venkatakrishnan_k=5", "solver.limiter=\"venkatakrishnan\"", "mesh.seed=3"});
  // A mesh from a file, for one mesh and for a tree's domain; the outer tags per face; the star
  // shapes no example uses (a box ball, a shell from a box hole to a cylinder).
  const std::filesystem::path cases = EVTOL_FLOW_TEST_CASES;
  read_into(read, cases / "gmsh_box.toml", {});
  read_into(read, cases / "tree_missing_condition.toml", {"boundary.box.top.kind=\"slip_wall\""});
  const std::string time = "[time]\ndt = 0.1\nend_time = 1.0\n";
  read_into(read,
            written("from_file.toml", "[domain.box.mesh]\nfile = \"" + (cases / "closed_box.msh").string() +
                                          "\"\n[boundary.box.walls]\nkind = \"slip_wall\"\n" + time),
            {});
  read_into(read,
            written("box_ball.toml", "[domain.cube.mesh]\ngenerator = \"star_ball\"\ncells = [2, 2, 2]\n"
                                     "shape = { kind = \"box\", centre = [0.0, 0.0, 0.0], half_extents = [1.0, 1.0, 1.0] }\n"
                                     "surface_tag = \"wall\"\n[boundary.cube.wall]\nkind = \"slip_wall\"\n" + time),
            {});
  read_into(read,
            written("can.toml", "[domain.can.mesh]\ngenerator = \"star_shell\"\ncells = [2, 2, 2]\n"
                                "inner = { kind = \"box\", centre = [0.0, 0.0, 0.0], half_extents = [0.3, 0.3, 0.3] }\n"
                                "outer = { kind = \"cylinder\", centre = [0.0, 0.0, 0.0], axis = [0.0, 1.0, 0.0], "
                                "radius = 1.0, half_height = 1.0 }\n"
                                "inner_tag = \"hole\"\nouter_tag = \"far\"\n[boundary.can.hole]\nkind = \"slip_wall\"\n"
                                "[boundary.can.far]\nkind = \"far_field\"\n" + time),
            {});
  std::vector<std::string> missing;
  for (const app::KeySpec& k : app::flow_case_keys()) {
    if (read.count(k.name) == 0) missing.push_back(k.name);
  }
  INFO("registered but read by no case: " << Catch::Detail::stringify(missing));
  CHECK(missing.empty());
}
