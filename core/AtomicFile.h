#pragma once
// Durable file writes: write to a temporary file in the same folder, flush, then rename into place,
// so a reader never sees a half-written file even if the writer is killed.
#include <filesystem>
#include <string>

namespace unbolt {

/// Writes `content` to `path` atomically (temporary file + fsync + rename). Throws InputError on failure.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

/// Appends one line (a newline is added) and fsyncs, for append-only logs that must survive a kill.
void appendLineDurable(const std::filesystem::path& path, const std::string& line);

}  // namespace unbolt
