#pragma once
// The one check every reader of a run folder goes through (resume, collect, the findings and
// robustness tables): a run folder counts only if its marker DONE (SweepRunFolder.h) is this
// run's (its id and values equal the manifest's) and every file it lists has the size and
// checksum it lists. Anything else is "damaged" with the reason, and the next run redoes it; a
// folder that is a symbolic link is damaged (never followed: it would be another run's).
#include "emusim/sweep/SweepManifest.h"

#include <string>
#include <vector>

namespace emusim {

struct RunFolderCheck {
  enum class State { Ok, Failed, Missing, Damaged };
  State state = State::Missing;
  std::string reason;              // failed: the marker's error; missing, damaged: why (one line)
  std::vector<std::string> files;  // ok, failed: the files DONE lists (relative paths)

  bool has(const std::string& relativePath) const;
  const char* name() const;  // "ok", "failed", "missing", "damaged"
};

// Checks DIR/runs/<run.id> against the manifest; never throws for a bad folder (it is a state).
RunFolderCheck verifyRunFolder(const std::string& dir, const SweepManifest& manifest, const SweepRun& run);

// Whether the run's folder passes the check and says ok (resume skips it).
bool runComplete(const std::string& dir, const SweepManifest& manifest, const SweepRun& run);

// DONE's text for a run folder built in `folder`: the status line ("ok" or "failed: <error>"),
// the run's id and values, then every file under `folder` with its fingerprint. Throws
// emusim::Error if a file cannot be read.
std::string runMarkerText(const std::string& folder, const SweepManifest& manifest, const SweepRun& run,
                          const std::string& statusLine);

}  // namespace emusim
