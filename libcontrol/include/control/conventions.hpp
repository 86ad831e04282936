#pragma once
// The project's frame and propeller conventions (docs/design.md "Units and frames"), in ONE place.
// Everything else in libcontrol (layout, mixing, wrench, plants) derives its signs from this
// file; nothing else spells out propeller numbers or axis signs.
//
// Frames (world and body alike, right-handed):
//   x forward, y up (altitude), z to starboard.
//   roll  = rotation about x: positive lowers the starboard side,
//   yaw   = rotation about y: positive turns the nose to port,
//   pitch = rotation about z: positive raises the nose
// (right-hand rule in every case). A thrust f along +y at body position r gives the torque
// r x (0, f, 0) = (-z f, 0, x f): port thrust (z < 0) rolls positive, front thrust (x > 0)
// pitches positive. A clockwise rotor (seen from above, spin vector along -y) is driven by a
// motor torque along -y, so the body feels its reaction along +y: clockwise rotors yaw the
// body positive.

#include <array>
#include <cstddef>

namespace evtol::control {

// Body-frame component indices of the rotation axes.
inline constexpr int kRollAxis = 0;   // x
inline constexpr int kYawAxis = 1;    // y (also the thrust direction and the "up" axis)
inline constexpr int kPitchAxis = 2;  // z

// Spin direction of a propeller as seen from above.
enum class Spin { clockwise, counter_clockwise };

// +1 where the rotor's reaction torque yaws the body positive (clockwise rotors), -1 otherwise.
constexpr double yaw_reaction_sign(Spin s) { return s == Spin::clockwise ? 1.0 : -1.0; }

enum class ForeAft { front, rear };     // front: x > 0
enum class Side { port, starboard };    // port: z < 0
enum class Level { upper, lower };      // upper rotor of a coaxial pair: larger y

// One row of the numbering table: where propeller `number` sits and how it turns.
struct PropellerPlace {
  int number;  // 1..8 as in the paper's Fig. 2(b) and Table 4
  ForeAft fore_aft;
  Side side;
  Level level;
  Spin spin;
};

// THE numbering table (docs/design.md): 5-8 front, 1-4 rear; 1,2,5,6 port, 3,4,7,8 starboard;
// 2,3,5,8 clockwise, 1,4,6,7 counter-clockwise; coaxial pairs (1,2),(3,4),(5,6),(7,8), odd
// number = upper rotor. Index i holds propeller i+1.
inline constexpr std::array<PropellerPlace, 8> kPropellerTable{{
    {1, ForeAft::rear, Side::port, Level::upper, Spin::counter_clockwise},
    {2, ForeAft::rear, Side::port, Level::lower, Spin::clockwise},
    {3, ForeAft::rear, Side::starboard, Level::upper, Spin::clockwise},
    {4, ForeAft::rear, Side::starboard, Level::lower, Spin::counter_clockwise},
    {5, ForeAft::front, Side::port, Level::upper, Spin::clockwise},
    {6, ForeAft::front, Side::port, Level::lower, Spin::counter_clockwise},
    {7, ForeAft::front, Side::starboard, Level::upper, Spin::counter_clockwise},
    {8, ForeAft::front, Side::starboard, Level::lower, Spin::clockwise},
}};

// Structural rules the table must obey; checked at compile time so that an edit that breaks
// the coaxial arrangement cannot build.
constexpr bool propeller_table_is_consistent() {
  int spin_balance = 0;
  for (std::size_t i = 0; i < kPropellerTable.size(); ++i) {
    const PropellerPlace& p = kPropellerTable[i];
    if (p.number != static_cast<int>(i) + 1) return false;
    // Odd numbers are the upper rotors of their coaxial pair.
    if ((p.number % 2 == 1) != (p.level == Level::upper)) return false;
    spin_balance += p.spin == Spin::clockwise ? 1 : -1;
  }
  for (std::size_t i = 0; i < kPropellerTable.size(); i += 2) {
    const PropellerPlace& upper = kPropellerTable[i];
    const PropellerPlace& lower = kPropellerTable[i + 1];
    // A coaxial pair shares its place and counter-rotates.
    if (upper.fore_aft != lower.fore_aft || upper.side != lower.side) return false;
    if (upper.spin == lower.spin) return false;
    // Each pair occupies its own quadrant.
    for (std::size_t j = i + 2; j < kPropellerTable.size(); j += 2) {
      if (kPropellerTable[j].fore_aft == upper.fore_aft && kPropellerTable[j].side == upper.side)
        return false;
    }
  }
  return spin_balance == 0;  // hover is yaw-neutral
}
static_assert(propeller_table_is_consistent(), "kPropellerTable breaks the coaxial-quad rules");

}  // namespace evtol::control
