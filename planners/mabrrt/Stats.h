#pragma once
// Where the time and the checks of the last solve() calls went (accumulated since clear()): one struct per part,
// Stats composed of them (so stats().axisProbes reads as before). The planner's log prints them all.
#include <cstddef>

namespace unbolt::planners::mabrrt {

/// The core (Alg. 1-3).
struct CoreStats {
    double scaleSearchSeconds{0.0};  ///< Alg. 1 with its extra burn-in batches (and the angular and joint searches)
    std::size_t scaleSearchChecks{0};
    double growthSeconds{0.0};       ///< the RRT loop, goal tests and re-anchoring included
    double motionSeconds{0.0};       ///< inside checkMotion after the scale search (phases and loop)
    std::size_t growthChecks{0};     ///< motion checks after the scale search (phases, probes, re-anchoring included)
    double goalSeconds{0.0};         ///< inside Goal::isSatisfied
    std::size_t goalTests{0};
};

/// The axis probes, their slides and turn probes (ext/Probes.h); also the probe motions of the other parts.
struct ProbeStats {
    double axisProbeSeconds{0.0};    ///< the axis probes and the turn scan before Alg. 1
    std::size_t axisProbes{0};
    std::size_t axisProbeChecks{0};  ///< motion checks of the axis probes (slides and their tests included)
    std::size_t slides{0};           ///< tangents found (a probe slid on)
    std::size_t slideChecks{0};      ///< short test motions that found them
    double slideSeconds{0.0};        ///< inside checkMotion of the slides' short test motions
    std::size_t refineChecks{0};     ///< creep and bisection steps of blocked probes to their contact
    double refineSeconds{0.0};       ///< inside checkMotion of those steps
    std::size_t deferredProbes{0};   ///< probes blocked at once whose slides waited (axis_probe_slides_last)
    std::size_t turnProbes{0};       ///< rotation-only probes about a translation leg's axis (SE(3))
    std::size_t connectChecks{0};    ///< straight probe motions (connect arms and axis probes)
};

/// The connect arms (ext/ConnectArm.h).
struct ConnectStats {
    std::size_t endProbes{0};  ///< probe rounds from connect-arm ends (SE(3))
};

/// Re-anchoring (ext/Reanchoring.h).
struct ReanchorStats {
    std::size_t reanchorChecks{0};
    std::size_t reanchors{0};
    double reanchorSeconds{0.0};
};

/// The screw probe and walks (ext/ScrewWalks.h).
struct ScrewStats {
    std::size_t screwSteps{0};   ///< steps of the screw walks; their checks are in growthChecks
    std::size_t screwChecks{0};  ///< motion checks of the screw walks
    double screwPitch{0.0};      ///< pitch (length per radian) of the longest walk, signed along its axis
};

/// The turn scan (ext/TurnScan.h).
struct TurnScanStats {
    std::size_t scanStates{0};     ///< single-state validity tests of the turn scans and the screw walks
    std::size_t turnScanPulls{0};  ///< of them: the turn scan's turned and pulled states (the keyway search)
};

struct Stats : CoreStats, ProbeStats, ConnectStats, ReanchorStats, ScrewStats, TurnScanStats {};

}  // namespace unbolt::planners::mabrrt
