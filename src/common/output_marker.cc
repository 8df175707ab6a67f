#include "src/common/output_marker.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "src/common/atomic_file.h"
#include "src/common/input_error.h"

namespace adrc {

namespace fs = std::filesystem;

void MarkOutputIncomplete(const fs::path& dir, std::string_view command) {
  const std::string c(command);
  WriteFileAtomically(
      dir / kIncompleteMarkerName,
      c + " is writing this folder, or stopped before it finished (killed, or an error): its "
          "files may come from different runs.\n"
          "adrc refuses to read them (--gains, --model, --perturb-from, --replay, export) while "
          "this file exists.\n"
          "Run the command again to complete the folder (tune, robustness: with --resume), or "
          "delete this file if you know that the files belong together.\n");
}

void MarkOutputComplete(const fs::path& dir) {
  const fs::path marker = dir / kIncompleteMarkerName;
  if (::unlink(marker.c_str()) != 0 && errno != ENOENT) {
    throw std::system_error(errno, std::generic_category(),
                            "cannot remove the marker '" + marker.string() + "'");
  }
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {  // best effort, as for the renames
    ::fsync(fd);
    ::close(fd);
  }
}

fs::path FindIncompleteMarker(const fs::path& file) {
  // Spelled as the caller spelled `file` (relative stays relative); "" is the working directory.
  fs::path dir = file.lexically_normal().parent_path();
  for (int level = 0; level < 3; ++level) {
    std::error_code ec;
    const fs::path marker = (dir.empty() ? fs::path(".") : dir) / kIncompleteMarkerName;
    if (fs::is_regular_file(marker, ec)) return marker;
    if (dir.empty() || dir.filename() == "..") {
      dir /= "..";
    } else if (dir == dir.root_path()) {
      break;
    } else {
      dir = dir.parent_path();
    }
  }
  return {};
}

void RequireCompleteOutput(const fs::path& file, std::string_view what) {
  const fs::path marker = FindIncompleteMarker(file);
  if (marker.empty()) return;
  throw InputError(file.string() + ": " + std::string(what) +
                   " in a folder that is incomplete: " + marker.string() +
                   " says its files may come from different runs (a command was stopped or "
                   "failed while writing it); run that command again, or delete the marker if "
                   "the files belong together");
}

}  // namespace adrc
