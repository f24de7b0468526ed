#pragma once
// What the turn scan (TurnScan.h) found about the start's turns, which the axis probes read (Probes.h): how far
// the start turns each way about each start turn axis, the angular play, and the tilt axes it left for later.
// Empty (no turn scan, or before it ran): the probes turn as without it.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace unbolt::planners::mabrrt {

struct StartTurns {
    std::vector<std::array<double, 2>> reach;  // about each start turn axis (given direction), + and - (radians)
    double play{0.0};                          // the angular play (the scan's spacing, radians)
    std::vector<Eigen::Index> tilts;           // turn_scan_tilt_first: start turn axes still to scan
};

}  // namespace unbolt::planners::mabrrt
