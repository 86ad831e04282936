// The restart rule over every key of the flight case (case_keys.hpp, restart_inputs.hpp): each
// registered key is read by the readers; each key of the default case, changed to another
// value the case accepts, makes a restart refused naming that key alone, unless the registry
// lets a restart change it, in which case the restart is accepted.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "case_file.hpp"
#include "case_keys.hpp"
#include "restart_inputs.hpp"
#include "flight_case_reader.hpp"

namespace app = evtol::app;
namespace fsi = evtol::fsi;

namespace {

// Read as the grids' commands read it, or (`model_mode`) as model mode does, which alone takes a
// rotor ring.
app::CaseFile read_default(const std::vector<std::string>& overrides, bool model_mode = false) {
  app::CaseFile c = app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
  c.apply_overrides(overrides);
  if (model_mode)
    (void)app::read_flight_case(c);
  else
    (void)app::read_mesh_case(c);
  return c;
}

std::vector<double> numbers_in(std::string text) {
  std::vector<double> v;
  for (char& ch : text) ch = (ch == '[' || ch == ']' || ch == ',') ? ' ' : ch;
  std::istringstream in(text);
  for (double x; in >> x;) v.push_back(x);
  return v;
}

std::string toml_array(const std::vector<double>& v) {
  std::vector<std::string> parts;
  for (const double x : v) parts.push_back(fmt::format("{}", x));
  return fmt::format("[{}]", fmt::join(parts, ", "));
}

// Other values of a key, in TOML, that its kind and bounds allow (the case may still refuse
// some of them for reasons across keys: the caller tries them in turn).
std::vector<std::string> other_values(const app::KeySpec& k, const std::string& now) {
  std::vector<std::string> out;
  const auto within = [&k](double x) { return k.bounds.contains(x); };
  switch (k.kind) {
    case app::KeyKind::boolean: out.push_back(now == "true" ? "false" : "true"); break;
    case app::KeyKind::choice:
      for (const std::string& c : k.choices) {
        if (fmt::format("\"{}\"", c) != now) out.push_back(fmt::format("\"{}\"", c));
      }
      break;
    case app::KeyKind::integer: {
      const double x = std::stod(now);
      for (const double y : {x + 1, x - 1}) {
        if (within(y)) out.push_back(fmt::format("{}", static_cast<long>(y)));
      }
      break;
    }
    case app::KeyKind::number: {
      const double x = std::stod(now);
      for (const double y : {x * 1.1, x * 0.9, x + 0.01, x - 0.01}) {
        if (within(y) && y != x) out.push_back(fmt::format("{}", y));
      }
      break;
    }
    case app::KeyKind::vector3:
    case app::KeyKind::numbers: {
      const std::vector<double> v = numbers_in(now);
      for (const double f : {1.1, 0.9}) {
        std::vector<double> w = v;
        w.front() *= f;
        if (within(w.front())) out.push_back(toml_array(w));
      }
      break;
    }
    case app::KeyKind::text: out.push_back("\"other\""); break;
  }
  return out;
}

}  // namespace

TEST_CASE("every registered key is read by the flight case's readers", "[cfd][restart][keys]") {
  std::set<std::string> read;
  for (const auto& overrides : std::vector<std::vector<std::string>>{
           {},
           {"control.gains=\"custom\"", "control.custom.throttle.kp=1", "control.custom.throttle.kd=0",
            "control.custom.aileron.kp=1", "control.custom.aileron.kd=0", "control.custom.rudder.kp=1",
            "control.custom.rudder.kd=0", "control.custom.elevator.kp=1", "control.custom.elevator.kd=0"},
           {"flight.target_change.at_altitude_m=6", "flight.target_change.new_target_altitude_m=18"}}) {
    const app::CaseFile c = read_default(overrides);
    for (const auto& [key, value] : c.resolved()) read.insert(key);
  }
  const app::CaseFile ring = read_default({"aircraft.rotor_ring.rotors=6", "aircraft.rotor_ring.radius_m=1.7",
                                           "aircraft.rotor_ring.height_m=0.25", "aircraft.rotor_ring.first_azimuth_deg=0"},
                                          true);
  for (const auto& [key, value] : ring.resolved()) read.insert(key);
  for (const app::KeySpec& k : app::flight_case_keys()) {
    INFO(k.name);
    CHECK(read.count(k.name) == 1);
  }
  CHECK(read.size() == app::flight_case_keys().size());
}

TEST_CASE("a restart with any key of the default case changed is refused naming it, or accepted by the rule",
          "[cfd][restart][keys]") {
  const app::CaseFile base = read_default({});
  const fsi::RunInputs checkpoint{base.resolved(), {{"aero", "disk"}}};
  int refused = 0, accepted = 0;
  for (const auto& [key, value] : base.resolved()) {
    const app::KeySpec& spec = app::flight_case_key(key);
    INFO(key << " = " << value);
    std::optional<app::CaseFile> changed;
    std::string assignment;
    for (const std::string& v : other_values(spec, value)) {
      try {
        assignment = key + "=" + v;
        changed = read_default({assignment});
        break;
      } catch (const app::CaseError&) {
        // a value that the case refuses as a whole (a geometry that does not fit): try the next
      }
    }
    REQUIRE(changed.has_value());
    INFO("--set " << assignment);
    const fsi::RunInputs run{changed->resolved(), checkpoint.derived};
    if (spec.restart == app::OnRestart::refuse) {
      try {
        app::check_restart_inputs("run.ckpt", checkpoint, run);
        FAIL("accepted");
      } catch (const app::CaseError& e) {
        const std::string m = e.what();
        CHECK(m.find(fmt::format("inputs: {} (checkpoint {}, this run ", key, value)) != std::string::npos);
        CHECK(m.find("; a restart may change only") != std::string::npos);
        CHECK(m.find(") ;") == std::string::npos);  // one input named, no second
        CHECK(m.find("run.ckpt") != std::string::npos);
      }
      ++refused;
    } else {
      CHECK_NOTHROW(app::check_restart_inputs("run.ckpt", checkpoint, run));
      ++accepted;
    }
  }
  // The end time, the two output intervals, the capped steps' warning threshold and the eight
  // [propcal] keys; all others refused.
  CHECK(accepted == 12);
  CHECK(refused > 0);
}
