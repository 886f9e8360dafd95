#include "emusim/sweep/RunFolderCheck.h"

#include "emusim/sweep/SweepText.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileChecksum.h"
#include "emusim/sweep/SweepRunFolder.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace emusim {
namespace {

namespace fs = std::filesystem;

// The marker's format version (its second line): a DONE without it is an older emusim's.
const std::string kMarkerTag = "emusim_sweep run marker 1";

RunFolderCheck damaged(const std::string& reason) {
  RunFolderCheck c;
  c.state = RunFolderCheck::State::Damaged;
  c.reason = reason;
  return c;
}

// A listed path must stay inside the run folder.
bool insideFolder(const std::string& rel) {
  if (rel.empty() || rel.front() == '/') return false;
  for (const auto& part : fs::path(rel))
    if (part == "..") return false;
  return true;
}

// Why `file` (relative to `folder`) is not the one DONE lists; empty if it is.
std::string fileProblem(const fs::path& folder, const std::string& rel, const FileFingerprint& listed) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(folder / rel, ec);
  if (!fs::exists(st)) return rel + " is missing (DONE lists it)";
  if (fs::is_symlink(st)) return rel + " is a symbolic link (DONE lists a file)";
  FileFingerprint found;
  try {
    found = fileFingerprint((folder / rel).string());
  } catch (const Error& e) {
    return e.what();
  }
  if (found.size_bytes != listed.size_bytes)
    return rel + " is " + std::to_string(found.size_bytes) + " bytes, DONE says " + std::to_string(listed.size_bytes);
  if (found.checksum != listed.checksum)
    return rel + " has checksum " + found.text().substr(found.text().find(' ') + 1) + ", DONE says " +
           listed.text().substr(listed.text().find(' ') + 1) + " (the file was changed)";
  return "";
}

}  // namespace

bool RunFolderCheck::has(const std::string& relativePath) const {
  return std::find(files.begin(), files.end(), relativePath) != files.end();
}

const char* RunFolderCheck::name() const {
  switch (state) {
    case State::Ok: return "ok";
    case State::Failed: return "failed";
    case State::Missing: return "missing";
    case State::Damaged: return "damaged";
  }
  return "damaged";
}

std::string runMarkerText(const std::string& folderName, const SweepManifest& m, const SweepRun& run,
                          const std::string& statusLine) {
  std::string s = statusLine + "\n" + kMarkerTag + "\nrun " + run.id + "\n";
  for (std::size_t p = 0; p < m.parameters.size(); ++p) s += "value " + m.parameters[p] + " " + shortNumberText(run.values[p]) + "\n";
  const fs::path folder(folderName);
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file() && e.path().filename() != "DONE") files.push_back(e.path().lexically_relative(folder).generic_string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) s += "file " + fileFingerprint((folder / f).string()).text() + " " + f + "\n";
  return s + "end " + std::to_string(files.size()) + " files\n";
}

RunFolderCheck verifyRunFolder(const std::string& dir, const SweepManifest& m, const SweepRun& run) {
  const fs::path folder = fs::path(dir) / "runs" / run.id;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(folder, ec);
  if (!fs::exists(st)) {
    RunFolderCheck c;
    c.reason = "runs/" + run.id + " does not exist";
    return c;
  }
  if (fs::is_symlink(st)) return damaged("runs/" + run.id + " is a symbolic link (a run folder must be the run's own; it is not followed)");
  if (!fs::is_directory(st)) return damaged("runs/" + run.id + " is not a folder");
  const fs::file_status doneSt = fs::symlink_status(folder / "DONE", ec);
  if (!fs::exists(doneSt)) return damaged("no DONE marker (the folder was not finished by emusim_sweep)");
  if (!fs::is_regular_file(doneSt)) return damaged("DONE is not a regular file");
  std::string marker;
  try {
    marker = readWholeFile((folder / "DONE").string());
  } catch (const Error& e) {
    return damaged(e.what());
  }
  std::istringstream in(marker);
  std::string status, tag, line;
  std::getline(in, status);
  std::getline(in, tag);
  if (status != "ok" && status.rfind("failed: ", 0) != 0) return damaged("DONE's first line is neither 'ok' nor 'failed: ...'");
  if (tag != kMarkerTag) return damaged("DONE lists no files (written by an older emusim_sweep, or by hand)");
  RunFolderCheck c;
  std::size_t values = 0;
  bool end = false;
  while (std::getline(in, line)) {
    if (end) return damaged("DONE has text after its end line");
    if (line.rfind("run ", 0) == 0) {
      if (line.substr(4) != run.id) return damaged("DONE is run " + printable(line.substr(4)) + "'s (the folder was copied from another run)");
    } else if (line.rfind("value ", 0) == 0) {
      std::istringstream v(line.substr(6));
      std::string name, text;
      v >> name >> text;
      if (values >= m.parameters.size() || name != m.parameters[values])
        return damaged("DONE's values are not the manifest's parameters (" + printable(line) + ")");
      // The value, not its text: a folder written before the shortest-text rule (200 as "2e+02") still matches.
      const char* first = text.c_str();
      char* stop = nullptr;
      const double read = std::strtod(first, &stop);
      if (text.empty() || *stop != '\0' || read != run.values[values])
        return damaged("DONE says " + name + " = " + printable(text) + ", the manifest " + shortNumberText(run.values[values]) +
                       " (the folder is another run's)");
      ++values;
    } else if (line.rfind("file ", 0) == 0) {
      // "file <size> <hex> <path>": the path is the rest of the line.
      const std::size_t a = line.find(' ', 5), b = a == std::string::npos ? a : line.find(' ', a + 1);
      if (b == std::string::npos) return damaged("DONE line '" + printable(line) + "' is not 'file <size> <checksum> <path>'");
      FileFingerprint listed;
      try {
        listed = parseFingerprint(line.substr(5, b - 5), "DONE");
      } catch (const Error& e) {
        return damaged(e.what());
      }
      const std::string rel = line.substr(b + 1);
      if (!insideFolder(rel)) return damaged("DONE lists '" + printable(rel) + "', outside the run folder");
      const std::string problem = fileProblem(folder, rel, listed);
      if (!problem.empty()) return damaged(problem);
      c.files.push_back(rel);
    } else if (line.rfind("end ", 0) == 0) {
      if (line != "end " + std::to_string(c.files.size()) + " files")
        return damaged("DONE's end line says '" + printable(line) + "', it lists " + std::to_string(c.files.size()) + " files");
      end = true;
    } else {
      return damaged("DONE has an unknown line '" + printable(line) + "'");
    }
  }
  if (!end) return damaged("DONE is cut short (no end line)");
  if (values != m.parameters.size()) return damaged("DONE gives " + std::to_string(values) + " values, the manifest " + std::to_string(m.parameters.size()));
  if (marker.find("\nrun " + run.id + "\n") == std::string::npos) return damaged("DONE names no run");
  for (const char* required : {"values.csv", "summary.csv"})
    if (!c.has(required)) return damaged(std::string("DONE lists no ") + required);
  // Another emusim version's summary format is never collected into this one's table.
  if (!runSummaryCurrent(folder.string())) return damaged("summary.csv is another emusim version's format (its header differs)");
  c.state = status == "ok" ? RunFolderCheck::State::Ok : RunFolderCheck::State::Failed;
  if (c.state == RunFolderCheck::State::Failed) c.reason = status.substr(8);
  return c;
}

bool runComplete(const std::string& dir, const SweepManifest& manifest, const SweepRun& run) {
  return verifyRunFolder(dir, manifest, run).state == RunFolderCheck::State::Ok;
}

}  // namespace emusim
