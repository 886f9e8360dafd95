#pragma once
// A file's size and a 64-bit checksum of its bytes, to prove that a file is the one a tool
// wrote: a run folder's DONE and an output folder's marker list each file with both, and a
// reader compares them before it trusts the file. FNV-1a (64 bit) detects truncation, a file
// copied from elsewhere or edited by hand; it is not a defence against a deliberate forger.
#include <cstddef>
#include <cstdint>
#include <string>

namespace emusim {

struct FileFingerprint {
  std::uint64_t size_bytes = 0;
  std::uint64_t checksum = 0;  // FNV-1a 64 of the bytes
  bool operator==(const FileFingerprint& o) const { return size_bytes == o.size_bytes && checksum == o.checksum; }
  bool operator!=(const FileFingerprint& o) const { return !(*this == o); }
  // "<size> <16 hex digits>", the form the markers store.
  std::string text() const;
};

// FNV-1a 64 of `bytes`, continuing from `hash` (its offset basis by default).
std::uint64_t fnv1a64(const std::string& bytes, std::uint64_t hash = 0xcbf29ce484222325ull);
std::uint64_t fnv1a64(const char* bytes, std::size_t n, std::uint64_t hash = 0xcbf29ce484222325ull);

// Reads `path` (a regular file, not followed if it is a symlink). Throws emusim::Error naming the
// path if it is missing, not a regular file or cannot be read.
FileFingerprint fileFingerprint(const std::string& path);

// Parses FileFingerprint::text(); throws emusim::Error naming `where` if it is not that form.
FileFingerprint parseFingerprint(const std::string& text, const std::string& where);

}  // namespace emusim
