// The flow operator's flux keys (flux_choices.hpp) in both case layouts: read into the settings
// with libmgfv's defaults, refused naming the key when out of their set or bounds, carried to the
// propeller test, and joined to the restart rule; and Gresho's vortex as [initial.gresho] sets
// it up: its pressure continuous and in balance with the swirl.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "case_file.hpp"
#include "flight_case_reader.hpp"
#include "flow_case.hpp"
#include "propcal_case_reader.hpp"
#include "restart_inputs.hpp"

namespace app = evtol::app;
namespace mgfv = evtol::mgfv;

namespace {

app::MeshCase flight_case(app::CaseFile& c, const std::vector<std::string>& overrides) {
  c.apply_overrides(overrides);
  return app::read_mesh_case(c);
}

app::flow::FlowCase flow_case(const std::string& example, const std::vector<std::string>& overrides) {
  const std::filesystem::path file = std::filesystem::path(EVTOL_FLOW_EXAMPLES) / example;
  app::CaseFile c = app::CaseFile::from_file(file);
  c.apply_overrides(overrides);
  return app::flow::read_flow_case(c, file, c.table_names("boundary"));
}

}  // namespace

TEST_CASE("the [cfd] flux keys default to libmgfv's and reach the flight's and propcal's settings", "[app][keys]") {
  app::CaseFile plain = app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
  const app::MeshCase d = flight_case(plain, {});
  const mgfv::OperatorSettings lib;
  CHECK(d.cfd.settings.flow.gradient == lib.gradient);
  CHECK(d.cfd.settings.flow.roe.low_mach == lib.roe.low_mach);
  CHECK(d.cfd.settings.flow.roe.low_mach_cutoff == lib.roe.low_mach_cutoff);
  CHECK(d.cfd.settings.flow.roe.positivity_fallback == lib.roe.positivity_fallback);
  CHECK(plain.default_of("cfd.low_mach") == "\"none\"");
  CHECK(plain.default_of("cfd.gradient") == "\"green_gauss\"");

  app::CaseFile set = app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
  const app::MeshCase m =
      flight_case(set, {"cfd.low_mach=\"lmroe\"", "cfd.low_mach_cutoff=0.002", "cfd.positivity_fallback=false",
                        "cfd.gradient=\"least_squares\"", "cfd.inner_max_capped_fraction=0.5"});
  CHECK(m.cfd.settings.flow.roe.low_mach == mgfv::LowMach::lmroe);
  CHECK(m.cfd.settings.flow.roe.low_mach_cutoff == 0.002);
  CHECK_FALSE(m.cfd.settings.flow.roe.positivity_fallback);
  CHECK(m.cfd.settings.flow.gradient == mgfv::Gradient::least_squares);
  CHECK(m.cfd.inner_max_capped_fraction == 0.5);
  CHECK(m.cfd.settings.flow.flux_level == d.cfd.settings.flow.flux_level);
  // propcal runs its propeller with the flight's flow operator.
  const evtol::fsi::PropellerTestSettings ts = app::propeller_test_settings(m.cfd.settings, m.propcal);
  CHECK(ts.flow.roe.low_mach == mgfv::LowMach::lmroe);
  CHECK(ts.flow.roe.low_mach_cutoff == 0.002);
  CHECK_FALSE(ts.flow.roe.positivity_fallback);
  CHECK(ts.flow.gradient == mgfv::Gradient::least_squares);
}

TEST_CASE("a bad [cfd] flux key is refused naming it", "[app][keys]") {
  for (const auto& [assignment, key] : std::vector<std::pair<std::string, std::string>>{
           {"cfd.low_mach=\"weiss_smith\"", "cfd.low_mach"},
           {"cfd.low_mach_cutoff=0", "cfd.low_mach_cutoff"},
           {"cfd.low_mach_cutoff=1.5", "cfd.low_mach_cutoff"},
           {"cfd.positivity_fallback=1", "cfd.positivity_fallback"},
           {"cfd.gradient=\"lsq\"", "cfd.gradient"},
           {"cfd.inner_max_capped_fraction=-0.1", "cfd.inner_max_capped_fraction"},
           {"cfd.inner_max_capped_fraction=1.1", "cfd.inner_max_capped_fraction"}}) {
    INFO(assignment);
    app::CaseFile c = app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
    CHECK_THROWS_WITH(flight_case(c, {assignment}), Catch::Contains("key '" + key + "'"));
  }
}

TEST_CASE("a restart with another cfd.low_mach is refused naming it", "[app][cfd][restart]") {
  app::CaseFile a = app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
  (void)flight_case(a, {});
  app::CaseFile b = app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
  (void)flight_case(b, {"cfd.low_mach=\"lmroe\""});
  const evtol::fsi::RunInputs checkpoint{a.resolved(), {{"aero", "disk"}}};
  const evtol::fsi::RunInputs run{b.resolved(), {{"aero", "disk"}}};
  CHECK_THROWS_WITH(app::check_restart_inputs("run.ckpt", checkpoint, run),
                    Catch::Contains("cfd.low_mach (checkpoint \"none\", this run \"lmroe\")"));
  // The warning's threshold may change.
  app::CaseFile w = app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
  (void)flight_case(w, {"cfd.inner_max_capped_fraction=0.5"});
  CHECK_NOTHROW(app::check_restart_inputs("run.ckpt", checkpoint, evtol::fsi::RunInputs{w.resolved(), checkpoint.derived}));
}

TEST_CASE("the [solver] flux keys default to libmgfv's and are read", "[app][keys]") {
  const app::flow::FlowCase d = flow_case("sod.toml", {});
  const mgfv::OperatorSettings lib;
  CHECK(d.op.roe.low_mach == lib.roe.low_mach);
  CHECK(d.op.roe.low_mach_cutoff == lib.roe.low_mach_cutoff);
  CHECK(d.op.roe.positivity_fallback == lib.roe.positivity_fallback);
  CHECK(d.op.gradient == lib.gradient);
  CHECK(d.max_capped_fraction == 0.0);
  const app::flow::FlowCase f =
      flow_case("sod.toml", {"solver.low_mach=\"lmroe\"", "solver.low_mach_cutoff=1e-4",
                             "solver.positivity_fallback=false", "solver.max_capped_fraction=0.25"});
  CHECK(f.op.roe.low_mach == mgfv::LowMach::lmroe);
  CHECK(f.op.roe.low_mach_cutoff == 1e-4);
  CHECK_FALSE(f.op.roe.positivity_fallback);
  CHECK(f.max_capped_fraction == 0.25);
}

TEST_CASE("Gresho's vortex: the swirl of the case, the pressure continuous and in balance with it", "[app][gresho]") {
  const app::flow::FlowCase f = flow_case("gresho.toml", {"initial.gresho.mach=0.3", "initial.gresho.centre=[0.1,0,0]"});
  REQUIRE(f.gresho);
  const double mach = 0.3, p_inf = 1.0 / 1.4;
  const Eigen::Vector3d c(0.1, 0.0, 0.0);
  const auto at = [&](double r) { return app::flow::initial_state(f, c + Eigen::Vector3d(0.0, r, 0.0)); };
  // The peak at r = 0.2, the swirl's sense (counter-clockwise about +z: -x at +y), nothing beyond 0.4.
  CHECK(at(0.2).u.x() == Approx(-mach).epsilon(1e-12));
  CHECK(at(0.1).u.x() == Approx(-0.5 * mach).epsilon(1e-12));
  CHECK(at(0.3).u.x() == Approx(-0.5 * mach).epsilon(1e-12));
  CHECK(at(0.45).u.norm() == 0.0);
  CHECK(at(0.45).p == p_inf);
  CHECK(at(0.0).u.norm() == 0.0);
  CHECK(at(0.0).p == Approx(p_inf - mach * mach * (4.0 * std::log(2.0) - 2.0)).epsilon(1e-12));
  CHECK(at(0.25).rho == 1.0);
  // Continuous at the two kinks; dp/dr = rho u^2 / r by central differences inside each part.
  const double h = 1e-7;
  for (const double r : {0.2, 0.4}) CHECK(at(r - h).p == Approx(at(r + h).p).margin(1e-9));
  for (const double r : {0.05, 0.15, 0.25, 0.35}) {
    INFO("r = " << r);
    const double dpdr = (at(r + 1e-5).p - at(r - 1e-5).p) / 2e-5;
    const double u = at(r).u.norm();
    CHECK(dpdr == Approx(u * u / r).epsilon(1e-6));
  }
}

TEST_CASE("[initial.gresho] is refused with a Mach number out of (0, 0.5] and beside [initial.vortex]", "[app][gresho]") {
  for (const char* m : {"initial.gresho.mach=0", "initial.gresho.mach=0.6"}) {
    INFO(m);
    CHECK_THROWS_WITH(flow_case("gresho.toml", {m}), Catch::Contains("key 'initial.gresho.mach'"));
  }
  CHECK_THROWS_WITH(flow_case("gresho.toml", {"initial.vortex.centre=[0,0,0]", "initial.vortex.strength=1"}),
                    Catch::Contains("initial.gresho") && Catch::Contains("not both"));
}
