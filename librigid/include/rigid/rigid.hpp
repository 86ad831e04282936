#pragma once
// Everything in librigid: Newton–Euler dynamics of a rigid body and mass properties of closed
// triangulated surfaces (Eigen only, SI units).

#include "rigid/dynamics.hpp"
#include "rigid/euler_angles.hpp"
#include "rigid/integrator.hpp"
#include "rigid/invariants.hpp"
#include "rigid/mass_properties.hpp"
#include "rigid/model.hpp"
#include "rigid/principal_axes.hpp"
#include "rigid/so3.hpp"
#include "rigid/state.hpp"
#include "rigid/surface.hpp"
#include "rigid/surface_check.hpp"
#include "rigid/surface_shapes.hpp"
#include "rigid/wrench.hpp"
