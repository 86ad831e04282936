#pragma once
// Umbrella header for libcontrol.

#include "control/allocation.hpp"
#include "control/controller.hpp"
#include "control/conventions.hpp"
#include "control/flight_targets.hpp"
#include "control/handling.hpp"
#include "control/layout.hpp"
#include "control/linear_plants.hpp"
#include "control/mixing.hpp"
#include "control/paper_gains.hpp"
#include "control/pd_law.hpp"
#include "control/propeller_law.hpp"
#include "control/propeller_wrench.hpp"
#include "control/step_response.hpp"
#include "control/tuning.hpp"
