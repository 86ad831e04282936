#pragma once
// The paper's Table 5 PD gains, verbatim.

#include "control/handling.hpp"
#include "control/pd_law.hpp"

namespace evtol::control {

// Channel order as everywhere: throttle (climb speed), aileron (roll rate p), rudder (yaw rate
// q), elevator (pitch rate r).
struct ChannelGains {
  PdGains throttle, aileron, rudder, elevator;
};

inline PdGains& gains_of(ChannelGains& g, Channel ch) {
  switch (ch) {
    case Channel::throttle: return g.throttle;
    case Channel::aileron: return g.aileron;
    case Channel::rudder: return g.rudder;
    case Channel::elevator: return g.elevator;
  }
  return g.throttle;
}
inline const PdGains& gains_of(const ChannelGains& g, Channel ch) { return gains_of(const_cast<ChannelGains&>(g), ch); }

// Table 5: throttle Kp 2e4, Kd 1e4; aileron 3e2, 1e2; rudder 5e3, 8e3; elevator 2e3, 8e2.
// The paper does not state the units behind these numbers (its flow solver is nondimensional
// and Eq. 6 mixes km/h with metres). Here they are read in docs/design.md's convention: handling in
// rad/s, errors in m/s (climb) and rad/s (rates), derivative per second. Read that way they
// are far too large for the SI plants (a 4 m/s climb error would ask for 8e4 rad/s), which is
// why the project re-derives its gains with the paper's procedure (tune_pd) instead.
ChannelGains paper_table5_gains();

}  // namespace evtol::control
