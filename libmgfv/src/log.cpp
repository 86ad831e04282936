#include "mgfv/log.hpp"

#include <spdlog/sinks/null_sink.h>

namespace evtol::mgfv {
namespace {

std::shared_ptr<spdlog::logger> silent_logger() {
  return std::make_shared<spdlog::logger>("mgfv", std::make_shared<spdlog::sinks::null_sink_mt>());
}

std::shared_ptr<spdlog::logger>& current() {
  static std::shared_ptr<spdlog::logger> instance = silent_logger();
  return instance;
}

}  // namespace

spdlog::logger& logger() { return *current(); }

void set_logger(std::shared_ptr<spdlog::logger> logger) {
  current() = logger ? std::move(logger) : silent_logger();
}

}  // namespace evtol::mgfv
