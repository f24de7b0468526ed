#pragma once
// The replay verdict as JSON (result.json's "replay" object, replay.json) and as summary lines.
#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "sim/Replay.h"

namespace unbolt::cli {

/// {followed, max_penetration, separated, physical, status, follow_tolerance, max_tracking_error, ...}.
nlohmann::json replayJson(const sim::ReplayResult& r, bool rotation);
/// Two lines for the terminal.
std::string replaySummary(const sim::ReplayResult& r, const std::string& units);
/// A progress line on stderr for ReplayOptions::progress, once the replay has run 2 s (a rewritten line on a
/// terminal, else one line every 10 s), cleared at the end.
std::function<void(std::size_t, std::size_t)> replayProgress();

}  // namespace unbolt::cli
