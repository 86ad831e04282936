#pragma once
// The logger libmgfv writes through. Silent by default (a null sink), so that a library user
// sees nothing unless they inject a logger of their own, e.g. the app's console logger.
#include <memory>

#include <spdlog/logger.h>

namespace evtol::mgfv {

/// The logger in use; never null.
spdlog::logger& logger();

/// Replaces the logger; passing nullptr restores the silent default.
void set_logger(std::shared_ptr<spdlog::logger> logger);

}  // namespace evtol::mgfv
