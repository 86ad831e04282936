#include "control/paper_gains.hpp"

namespace evtol::control {

ChannelGains paper_table5_gains() {
  return ChannelGains{
      PdGains{2e4, 1e4},  // throttle, target v
      PdGains{3e2, 1e2},  // aileron, target p
      PdGains{5e3, 8e3},  // rudder, target q
      PdGains{2e3, 8e2},  // elevator, target r
  };
}

}  // namespace evtol::control
