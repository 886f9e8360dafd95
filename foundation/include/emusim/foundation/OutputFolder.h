#pragma once
// The output folder of a tool (`--output DIR`), written whole or not at all, and never over a
// user's files. Every emusim tool that writes a folder goes through this class:
//
//   emusim::OutputFolder out(dir, "emusim_task");   // locks DIR, checks it may be replaced
//   writeFileAtomically(out.path("summary.csv"), ...);  // everything into the staging folder
//   out.commit();                                    // DIR replaced by the staging folder
//
// Rules (docs/tool-files.md, "What the tools write, and what they will replace"):
// - DIR may be replaced only if it is absent, an empty folder, or a folder this same tool wrote:
//   its marker DIR/.emusim-output names the tool and a run id, lists every file and folder the
//   tool wrote with each file's size and checksum, and ends with a checksum of its own text.
//   A folder with anything else in it (a file the user added, a file changed since, a symbolic
//   link, another tool's marker, an earlier version's marker that lists nothing) is refused with
//   one line naming what was found, and nothing is changed.
// - The result is built in a staging folder beside DIR (.<name>.emusim-staging-<pid>), which the
//   marker is written into last. commit() moves an old DIR aside (.<name>.emusim-old-<pid>),
//   moves the staging folder in and only then removes the old one; if the move in fails, the old
//   DIR is put back. A folder that is not committed (an error, an exception) is removed; one
//   stopped by a signal is removed by the next run into DIR.
// - A lock beside DIR (.<name>.emusim-lock, FolderLock.h) keeps a second process out of DIR from
//   the constructor to the destructor. Under that lock, what a killed run left is tidied first:
//   staging folders are removed, an old DIR moved aside is put back if DIR is missing (the kill
//   came between the two moves) and removed otherwise (the kill came after the move in).
// - An input inside DIR is refused (refuseInputsInside): replacing DIR would delete it.
#include "emusim/foundation/FolderLock.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace emusim {

class OutputFolder {
public:
  // The steps of commit(), for tests that stop a commit between two of them.
  enum class CommitStep { MarkerWritten, TargetChecked, OldMovedAside, NewMovedIn, OldRemoved };

  // Locks DIR, tidies what a killed run left, checks that DIR may be replaced and creates the
  // staging folder (and DIR's missing parent folders, removed again if the run fails). Throws
  // emusim::Error naming what it found.
  OutputFolder(const std::string& dir, const std::string& tool);
  ~OutputFolder();  // removes the staging folder unless committed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Throws if one of `inputs` (option name, path) is DIR or lies inside it.
  void refuseInputsInside(const std::vector<std::pair<std::string, std::string>>& inputs) const;

  // `relative` inside the staging folder (where every file of the result is written).
  std::string path(const std::string& relative) const;
  const std::filesystem::path& stagingFolder() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }

  // Writes the marker and moves the result into place (see the rules above). Throws
  // emusim::Error if DIR changed so that it may no longer be replaced (the new result is then
  // kept in .<name>.emusim-kept-<pid>, named in the message, and never removed by emusim) or a
  // move fails (the old DIR put back).
  void commit();

  // Tests only: called after each step of commit(); it may throw or end the process.
  std::function<void(CommitStep)> afterStepForTesting;

  // The marker's file name inside an output folder.
  static const char* markerName();

private:
  void removeCreatedParents();  // the folders above DIR this run created (when it fails), if empty
  std::string keepResult();     // moves the staging folder to .<name>.emusim-kept-<pid>; says so

  std::filesystem::path target_, staging_, createdParent_;
  std::string tool_, runId_;
  std::unique_ptr<FolderLock> lock_;
  bool committed_ = false;
};

// Why `dir` may not be replaced by `tool`, or "" when it may (absent, empty, or a folder `tool`
// wrote and nobody changed). Reads the folder; changes nothing.
std::string whyNotReplaceable(const std::filesystem::path& dir, const std::string& tool);

}  // namespace emusim
