// The injectable logger: silent by default, a user's sink receives messages once injected.
#include <catch2/catch.hpp>

#include <spdlog/sinks/ostream_sink.h>

#include <sstream>

#include "mgfv/log.hpp"

TEST_CASE("the library logger is silent until one is injected", "[mgfv][log]") {
  std::ostringstream captured;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(captured);
  evtol::mgfv::logger().info("dropped");
  evtol::mgfv::set_logger(std::make_shared<spdlog::logger>("test", sink));
  evtol::mgfv::logger().info("kept {}", 42);
  evtol::mgfv::set_logger(nullptr);
  evtol::mgfv::logger().info("dropped again");
  CHECK(captured.str().find("kept 42") != std::string::npos);
  CHECK(captured.str().find("dropped") == std::string::npos);
}
