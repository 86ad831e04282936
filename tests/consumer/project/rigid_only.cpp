// evtol::rigid alone pulls in Eigen and nothing else.
#include "rigid/model.hpp"

int main() { return evtol::rigid::Model(1.0, Eigen::Matrix3d::Identity()).mass() == 1.0 ? 0 : 1; }
