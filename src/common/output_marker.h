#pragma once
// One consistent set of files per output folder. Each file is replaced atomically
// (atomic_file.h), but a run writes several (trace.csv, then result.json, then figures): a
// kill between two of them would leave a new trace.csv beside the old result.json. So a command
// that writes a folder first puts a marker file INCOMPLETE into it and removes it only after
// its last file is in place:
//
//   MarkOutputIncomplete(out, "adrc simulate");   // before the first output file
//   … write the outputs …
//   MarkOutputComplete(out);                      // after the last one
//
// A folder without INCOMPLETE holds the files of one run (or of no adrc run at all); one with
// it may mix runs (the command is still running, was killed, or failed half-way). Readers of
// results (--gains, --model, --perturb-from, --replay, export) refuse a file whose folder, or
// one of the two folders above it (a Pareto point's gains are in OUT/points/K/), holds the
// marker; --resume reads the folder anyway (it exists for stopped jobs). The marker's text is
// fixed (no time, no pid): it says which command writes the folder and what to do.

#include <filesystem>
#include <string_view>

namespace adrc {

inline constexpr const char* kIncompleteMarkerName = "INCOMPLETE";

/// Writes dir/INCOMPLETE (atomically, durably) naming `command`. Throws std::system_error.
void MarkOutputIncomplete(const std::filesystem::path& dir, std::string_view command);

/// Removes dir/INCOMPLETE and fsyncs dir. Throws std::system_error if it cannot be removed.
void MarkOutputComplete(const std::filesystem::path& dir);

/// The marker of `file`'s folder or of one of the two folders above it, or "" if none has one.
std::filesystem::path FindIncompleteMarker(const std::filesystem::path& file);

/// Throws InputError when FindIncompleteMarker(file) is not empty; `what` names the file
/// ("gain-set file").
void RequireCompleteOutput(const std::filesystem::path& file, std::string_view what);

}  // namespace adrc
