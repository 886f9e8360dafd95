#pragma once
// The binary glTF container (glTF 2.0 spec, section "GLB File Format Specification"): a 12-byte
// header (magic "glTF" = 0x46546C67, version 2, total length), a JSON chunk padded with spaces
// and a BIN chunk padded with zeros, each to a multiple of 4 bytes. All little-endian.
#include <cstdint>
#include <string>
#include <vector>

namespace emusim {

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kGlbBinChunk = 0x004E4942;   // "BIN\0"

struct GlbChunks {
  std::string json;               // padding included (trailing spaces)
  std::vector<std::uint8_t> bin;  // padding included (trailing zeros); empty: no BIN chunk
};

class GlbContainer {
public:
  // The file's bytes; bin may be empty (then no BIN chunk).
  static std::vector<std::uint8_t> pack(const std::string& json, const std::vector<std::uint8_t>& bin);
  // Reads the bytes back, checking magic, version, the total and chunk lengths, their 4-byte
  // alignment and chunk types; throws emusim::Error naming `source` and what is wrong.
  static GlbChunks unpack(const std::vector<std::uint8_t>& bytes, const std::string& source);
};

}  // namespace emusim
