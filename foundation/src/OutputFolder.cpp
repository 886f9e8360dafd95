#include "emusim/foundation/OutputFolder.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileChecksum.h"
#include "emusim/foundation/FileOutput.h"

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

namespace emusim {
namespace {

namespace fs = std::filesystem;

const char* kMarker = ".emusim-output";
const char* kStagingMarker = ".emusim-staging";  // first file of a staging folder: it is ours
const char* kMarkerTitle = "emusim output folder";
const char* kOldMarkers[] = {".emusim-task", ".emusim-study"};  // emusim before the marker listed its files

// DIR as given, absolute, without a trailing separator ("out/" and "out" are one folder).
fs::path normalised(const std::string& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  return p;
}

std::string sibling(const fs::path& target, const std::string& kind) {
  return (target.parent_path() / ("." + target.filename().string() + ".emusim-" + kind)).string();
}

std::string newRunId() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  std::random_device rd;
  std::ostringstream s;
  s << std::chrono::duration_cast<std::chrono::milliseconds>(now).count() << "-" << ::getpid() << "-" << std::hex << rd();
  return s.str();
}

struct Marker {
  std::string tool, runId;
  std::map<std::string, std::string> entries;  // relative path -> "dir" or the file's fingerprint text
};

// The marker's text without its last line "check <fnv of everything before it>".
std::string markerBody(const Marker& m) {
  std::string s = std::string(kMarkerTitle) + "\ntool " + m.tool + "\nrun " + m.runId + "\n";
  for (const auto& [path, what] : m.entries) s += (what == "dir" ? "dir " + path : "file " + what + " " + path) + "\n";
  return s;
}

std::string checkLine(const std::string& body) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(body)));
  return std::string("check ") + hex + "\n";
}

// Parses a marker; "" and `m` filled, or why it is not a marker this code wrote.
std::string parseMarker(const fs::path& file, Marker& m) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::size_t last = text.rfind("check ");
  if (!in || text.empty() || last == std::string::npos || text.substr(last) != checkLine(text.substr(0, last)))
    return "its marker " + std::string(kMarker) + " is damaged or was not written by emusim";
  std::istringstream lines(text.substr(0, last));
  std::string line;
  std::getline(lines, line);
  if (line != kMarkerTitle) return "its marker " + std::string(kMarker) + " is not an emusim output marker";
  while (std::getline(lines, line)) {
    if (line.rfind("tool ", 0) == 0) m.tool = line.substr(5);
    else if (line.rfind("run ", 0) == 0) m.runId = line.substr(4);
    else if (line.rfind("dir ", 0) == 0) m.entries[line.substr(4)] = "dir";
    else if (line.rfind("file ", 0) == 0) {
      // "file <size> <checksum> <path>": the path is the rest of the line (it may hold spaces).
      std::istringstream f(line.substr(5));
      std::string size, sum;
      f >> size >> sum;
      const std::size_t at = 5 + size.size() + 1 + sum.size() + 1;
      if (line.size() <= at) return "its marker " + std::string(kMarker) + " has a malformed line";
      m.entries[line.substr(at)] = size + " " + sum;
    } else return "its marker " + std::string(kMarker) + " has an unknown line";
  }
  if (m.tool.empty() || m.runId.empty()) return "its marker " + std::string(kMarker) + " names no tool or run";
  return "";
}

// Every entry below `root`, relative, not following symbolic links: "dir", "link", "other" or
// the file's fingerprint text. With `listed`, a file is checksummed only if it is listed there as
// a file of its size (otherwise "size <n>": it differs anyway), so refusing a folder that holds
// a large file of the user's does not read that file.
std::map<std::string, std::string> scan(const fs::path& root, const std::map<std::string, std::string>* listed = nullptr) {
  std::map<std::string, std::string> found;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end; it != end; it.increment(ec)) {
    if (ec) throw Error(root.string() + ": cannot read the folder (" + ec.message() + ")");
    const fs::file_status st = it->symlink_status();
    const std::string rel = it->path().lexically_relative(root).generic_string();
    if (fs::is_symlink(st)) found[rel] = "link";
    else if (fs::is_directory(st)) found[rel] = "dir";
    else if (fs::is_regular_file(st)) {
      const std::string size = std::to_string(fs::file_size(it->path(), ec));
      const auto l = listed ? listed->find(rel) : found.end();
      const bool sizeMatches = listed && l != listed->end() && l->second.rfind(size + " ", 0) == 0;
      found[rel] = !listed || sizeMatches ? fileFingerprint(it->path().string()).text() : "size " + size;
    } else found[rel] = "other";
  }
  if (ec) throw Error(root.string() + ": cannot read the folder (" + ec.message() + ")");
  return found;
}

void removeAll(const fs::path& p, const std::string& why) {
  std::error_code ec;
  fs::remove_all(p, ec);
  if (ec) throw Error(p.string() + ": cannot remove " + why + " (" + ec.message() + ")");
}

// Why `dir` may not be replaced by `tool` (any emusim tool when `tool` is empty), or "".
std::string whyNotReplaceableBy(const fs::path& dir, const std::string& tool) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return "";
  const std::string d = dir.string(), writer = tool.empty() ? std::string("emusim") : tool;
  if (fs::is_symlink(st)) return d + " is a symbolic link; emusim replaces only folders it wrote";
  if (!fs::is_directory(st)) return d + " exists and is not a folder";
  if (fs::is_empty(dir, ec)) return "";
  if (ec) return d + ": cannot read the folder (" + ec.message() + ")";
  const fs::file_status markerStatus = fs::symlink_status(dir / kMarker, ec);
  if (!fs::is_regular_file(markerStatus)) {
    for (const char* old : kOldMarkers)
      if (fs::exists(fs::symlink_status(dir / old, ec)))
        return d + " holds the marker " + old + " of an earlier emusim, which lists no files, so emusim cannot tell its " +
               "files from yours: remove the folder yourself or choose another --output";
    std::string first;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
      first = e.path().filename().string();
      break;
    }
    return d + " exists and was not written by " + writer + " (it holds " + printable(first) + " and no emusim marker)";
  }
  Marker m;
  const std::string bad = parseMarker(dir / kMarker, m);
  if (!bad.empty()) return d + ": " + bad;
  if (!tool.empty() && m.tool != tool) return d + " was written by " + printable(m.tool) + ", not by " + tool;
  for (const auto& [rel, what] : scan(dir, &m.entries)) {
    if (rel == kMarker) continue;
    const auto listed = m.entries.find(rel);
    if (listed == m.entries.end()) return d + " holds " + printable(rel) + ", which " + printable(m.tool) + " did not write";
    if (listed->second == what) continue;
    if (what == "link") return d + "/" + printable(rel) + " is now a symbolic link";
    if (what == "dir" || listed->second == "dir") return d + "/" + printable(rel) + " has changed from file to folder or back";
    return d + "/" + printable(rel) + " was changed after " + printable(m.tool) + " wrote it";
  }
  return "";
}

// Removes an output folder that whyNotReplaceableBy allowed: its marker last, so a removal
// stopped part way leaves either a folder its marker still covers or an empty one.
void removeOutputFolder(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> entries;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != kMarker) entries.push_back(e.path());
  for (const fs::path& p : entries) removeAll(p, "an earlier output");
  removeAll(dir, "an earlier output");
}

}  // namespace

const char* OutputFolder::markerName() { return kMarker; }

std::string whyNotReplaceable(const fs::path& dir, const std::string& tool) { return whyNotReplaceableBy(dir, tool); }

OutputFolder::OutputFolder(const std::string& dir, const std::string& tool)
    : target_(dir.empty() ? fs::path() : normalised(dir)), tool_(tool) {
  if (dir.empty()) throw Error("--output is empty: it must name a folder");
  const fs::path given = fs::path(dir).lexically_normal();
  const std::string last = (given.has_filename() ? given : given.parent_path()).filename().string();
  if (target_ == target_.root_path() || last == "." || last == ".." || last.empty())
    throw Error("--output must name a folder below the root, not '" + printable(dir) + "'");
  // Replacing the current folder or one above it would pull the ground from under the shell.
  std::error_code cwdError;
  const fs::path cwd = fs::current_path(cwdError);
  const fs::path fromTarget = cwd.lexically_relative(target_);
  if (!cwdError && !fromTarget.empty() && *fromTarget.begin() != "..")
    throw Error("--output " + printable(dir) + " is the current folder or holds it: choose a folder beside or below it");
  std::error_code ec;
  for (fs::path p = target_.parent_path(); !fs::exists(fs::symlink_status(p, ec)) && p != p.root_path(); p = p.parent_path())
    createdParent_ = p;  // the outermost folder this run creates, removed again if it fails
  fs::create_directories(target_.parent_path(), ec);
  if (ec) throw Error(target_.parent_path().string() + ": cannot create the folder the output goes in (" + ec.message() + ")");
  struct ParentsOnFailure {
    OutputFolder& self;
    bool done = false;
    ~ParentsOnFailure() {
      if (!done) self.removeCreatedParents();
    }
  } parents{*this};
  lock_ = std::make_unique<FolderLock>(sibling(target_, "lock"), target_.string());
  // What a killed run of any emusim tool left beside DIR (under the lock: no live process owns it).
  const std::string stagingPrefix = "." + target_.filename().string() + ".emusim-staging-";
  const std::string oldPrefix = "." + target_.filename().string() + ".emusim-old-";
  for (const fs::directory_entry& e : fs::directory_iterator(target_.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    const fs::file_status st = e.symlink_status();
    if (!fs::is_directory(st)) continue;
    // A staging folder: ours while it has its staging marker, or once its output marker is in
    // (the run stopped in its commit); an empty one was stopped before its first file.
    if (name.rfind(stagingPrefix, 0) == 0 &&
        (fs::is_empty(e.path()) || fs::exists(e.path() / kStagingMarker) || whyNotReplaceableBy(e.path(), "").empty()))
      removeAll(e.path(), "an earlier run's staging folder");
    else if (name.rfind(oldPrefix, 0) == 0) {
      if (!fs::exists(fs::symlink_status(target_))) {
        fs::rename(e.path(), target_, ec);
        if (ec) throw Error(e.path().string() + ": cannot put the earlier output back at " + target_.string() + " (" + ec.message() + ")");
        std::cerr << "note: " << target_.string() << " put back from " << name << ", where a stopped run had moved it\n";
      } else if (whyNotReplaceableBy(e.path(), "").empty()) {
        try {
          removeOutputFolder(e.path());  // DIR is there: the stopped run had moved its new output in
        } catch (const Error& error) {
          std::cerr << "warning: " << error.what() << "\n";  // it stays aside; it does not stop this run
        }
      }
    }
  }
  const std::string why = whyNotReplaceable(target_, tool_);
  if (!why.empty()) throw Error(why + "; it is left as it is: choose another --output");
  runId_ = newRunId();
  staging_ = target_.parent_path() / (stagingPrefix + std::to_string(::getpid()));
  if (!fs::create_directory(staging_, ec))
    throw Error(staging_.string() + ": cannot create the staging folder (" + (ec ? ec.message() : "it exists") + ")" +
                (ec == std::errc::filename_too_long ? ": emusim adds up to 30 characters to the folder's name; choose a shorter one"
                                                    : ""));
  writeFileAtomically((staging_ / kStagingMarker).string(), tool_ + " " + runId_ + "\n");
  parents.done = true;
}

std::string OutputFolder::keepResult() {
  const fs::path kept = sibling(target_, "kept-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::rename(staging_, kept, ec);
  committed_ = true;  // the user decides what becomes of it
  const fs::path& where = ec ? staging_ : kept;
  return "the new result is kept in " + where.string() + " (emusim never removes it)";
}

void OutputFolder::removeCreatedParents() {
  lock_.reset();  // its file lies in the innermost of them
  if (createdParent_.empty()) return;
  std::error_code ec;
  for (fs::path p = target_.parent_path(); fs::remove(p, ec) && p != createdParent_; p = p.parent_path()) {
  }
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (ec) std::cerr << "warning: " << staging_.string() << ": cannot remove the staging folder (" << ec.message() << ")\n";
  removeCreatedParents();
}

void OutputFolder::refuseInputsInside(const std::vector<std::pair<std::string, std::string>>& inputs) const {
  const fs::path folder = fs::weakly_canonical(target_);
  for (const auto& [option, file] : inputs) {
    if (file.empty()) continue;
    const fs::path p = fs::weakly_canonical(fs::absolute(file));
    const fs::path rel = p.lexically_relative(folder);
    if (p == folder || (!rel.empty() && *rel.begin() != ".."))
      throw Error(option + " " + file + " lies inside --output " + target_.string() +
                  ", which this run would replace: copy it elsewhere or choose another --output");
  }
}

std::string OutputFolder::path(const std::string& relative) const { return (staging_ / relative).string(); }

void OutputFolder::commit() {
  const auto step = [this](CommitStep s) {
    if (afterStepForTesting) afterStepForTesting(s);
  };
  std::error_code ec;
  Marker m;
  m.tool = tool_;
  m.runId = runId_;
  m.entries = scan(staging_);
  m.entries.erase(kStagingMarker);
  for (const auto& [rel, what] : m.entries)
    if (what == "link" || what == "other") throw Error(path(rel) + ": a tool wrote a link or special file into its output");
  const std::string body = markerBody(m);
  writeFileAtomically((staging_ / kMarker).string(), body + checkLine(body));
  removeAll(staging_ / kStagingMarker, "the staging marker");  // a stop before this: both markers, still ours
  step(CommitStep::MarkerWritten);
  // DIR may have changed while the tool ran (a user saved a file into it).
  const std::string why = whyNotReplaceable(target_, tool_);
  if (!why.empty()) throw Error(why + "; it is left as it is, and " + keepResult());
  step(CommitStep::TargetChecked);
  const fs::path old = sibling(target_, "old-" + std::to_string(::getpid()));
  const bool hadOld = fs::exists(fs::symlink_status(target_, ec));
  if (hadOld) {
    fs::rename(target_, old, ec);
    if (ec) throw Error(target_.string() + ": cannot move the earlier output aside (" + ec.message() + "); it is unchanged");
    const std::string late = whyNotReplaceableBy(old, tool_);
    if (!late.empty()) {
      std::error_code back;
      fs::rename(old, target_, back);
      throw Error(late + " (saved while " + tool_ + " replaced it); " +
                  (back ? "it is in " + old.string() : std::string("it is back in place")) + ", and " + keepResult());
    }
  }
  step(CommitStep::OldMovedAside);
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code back;
    if (hadOld) fs::rename(old, target_, back);
    throw Error(target_.string() + ": cannot move the new output into place (" + ec.message() + ")" +
                (hadOld ? (back ? "; the earlier output is in " + old.string() : "; the earlier output is back in place")
                        : std::string()));
  }
  committed_ = true;
  step(CommitStep::NewMovedIn);
  if (hadOld) {
    try {
      removeOutputFolder(old);
    } catch (const Error& e) {
      std::cerr << "warning: " << e.what() << "; the next run into " << target_.string() << " tries again\n";
    }
  }
  step(CommitStep::OldRemoved);
}

}  // namespace emusim
