// Model-mode flight benchmark: the 12 m case (examples/takeoff_yaw/alt12.toml) flown end to end,
// repeated; prints the time of the preparation (mass model and PD tuning), of the flight loop,
// and per step. Usage: bench_flight_model [repetitions]   (default 5; the best run is reported)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "case_file.hpp"
#include "flight/flight_summary.hpp"
#include "flight_case_reader.hpp"
#include "common/clock.hpp"

using evtol::seconds_since;

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  evtol::app::CaseFile c = evtol::app::CaseFile::from_file(EVTOL_EXAMPLES_DIR "/takeoff_yaw/alt12.toml");
  const evtol::flight::FlightCase input = evtol::app::read_flight_case(c);
  double best_prepare = 1e30, best_fly = 1e30;
  std::size_t steps = 0;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const evtol::flight::PreparedFlight p = evtol::flight::prepare(input);
    best_prepare = std::min(best_prepare, seconds_since(t0));
    const auto t1 = std::chrono::steady_clock::now();
    const evtol::flight::PropellerLawModel aero(p.mass.layout, input.law, input.drag);
    auto schedule = evtol::flight::scenario_schedule(input);
    const auto history = evtol::flight::simulate(p.airframe, p.settings, aero, schedule);
    best_fly = std::min(best_fly, seconds_since(t1));
    steps = history.size() - 1;
  }
  std::printf("model-mode flight, alt12 case, best of %d\n", reps);
  std::printf("  prepare (surface model, mass properties, PD tuning): %.4f s\n", best_prepare);
  std::printf("  flight loop: %zu steps of %.4g s in %.4f s = %.3f us per step\n", steps, input.interval_s, best_fly,
              1e6 * best_fly / static_cast<double>(steps));
  std::printf("  whole flight: %.4f s (target: under 1 s)\n", best_prepare + best_fly);
  return 0;
}
