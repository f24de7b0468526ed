#pragma once
// The replay verdict as JSON (result.json's "replay" object, replay.json) and as summary lines.
#include <nlohmann/json.hpp>

#include <string>

#include "sim/Replay.h"

namespace unbolt::cli {

/// {followed, max_penetration, separated, physical, status, follow_tolerance, max_tracking_error, ...}.
nlohmann::json replayJson(const sim::ReplayResult& r, bool rotation);
/// Two lines for the terminal.
std::string replaySummary(const sim::ReplayResult& r, const std::string& units);

}  // namespace unbolt::cli
