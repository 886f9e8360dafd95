#include "emusim/replay/GlbContainer.h"

#include "emusim/foundation/Error.h"

#include <cstring>

namespace emusim {

namespace {

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));  // little-endian on any host
}

std::uint32_t get32(const std::vector<std::uint8_t>& in, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(in[at + k]) << (8 * k);
  return v;
}

std::size_t padded(std::size_t n) { return (n + 3) / 4 * 4; }

}  // namespace

std::vector<std::uint8_t> GlbContainer::pack(const std::string& json, const std::vector<std::uint8_t>& bin) {
  const std::size_t jsonLength = padded(json.size()), binLength = padded(bin.size());
  const std::size_t total = 12 + 8 + jsonLength + (bin.empty() ? 0 : 8 + binLength);
  if (total > 0xFFFFFFFFu) throw Error("glb: the asset is over 4 GiB, which the container cannot hold");
  std::vector<std::uint8_t> out;
  out.reserve(total);
  put32(out, kGlbMagic);
  put32(out, 2);
  put32(out, static_cast<std::uint32_t>(total));
  put32(out, static_cast<std::uint32_t>(jsonLength));
  put32(out, kGlbJsonChunk);
  out.insert(out.end(), json.begin(), json.end());
  out.resize(out.size() + jsonLength - json.size(), ' ');
  if (!bin.empty()) {
    put32(out, static_cast<std::uint32_t>(binLength));
    put32(out, kGlbBinChunk);
    out.insert(out.end(), bin.begin(), bin.end());
    out.resize(out.size() + binLength - bin.size(), 0);
  }
  return out;
}

GlbChunks GlbContainer::unpack(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  auto fail = [&](const std::string& what) { return Error(source + ": not a valid GLB file: " + what); };
  if (bytes.size() < 20) throw fail("shorter than a header and a chunk header (" + std::to_string(bytes.size()) + " bytes)");
  if (get32(bytes, 0) != kGlbMagic) throw fail("the magic is not 'glTF'");
  if (get32(bytes, 4) != 2) throw fail("version " + std::to_string(get32(bytes, 4)) + ", not 2");
  if (get32(bytes, 8) != bytes.size())
    throw fail("the header says " + std::to_string(get32(bytes, 8)) + " bytes, the file has " + std::to_string(bytes.size()));
  GlbChunks c;
  std::size_t at = 12;
  for (int chunk = 0; at < bytes.size(); ++chunk) {
    if (at + 8 > bytes.size()) throw fail("a truncated chunk header at byte " + std::to_string(at));
    const std::uint32_t length = get32(bytes, at), type = get32(bytes, at + 4);
    if (length % 4 != 0) throw fail("chunk " + std::to_string(chunk) + "'s length " + std::to_string(length) + " is not a multiple of 4");
    if (at + 8 + length > bytes.size()) throw fail("chunk " + std::to_string(chunk) + " runs past the end");
    const auto* data = bytes.data() + at + 8;
    if (chunk == 0) {
      if (type != kGlbJsonChunk) throw fail("the first chunk is not JSON");
      c.json.assign(reinterpret_cast<const char*>(data), length);
    } else if (chunk == 1) {
      if (type != kGlbBinChunk) throw fail("the second chunk is not BIN");
      c.bin.assign(data, data + length);
    }  // further chunks: glTF says to ignore unknown ones
    at += 8 + length;
  }
  return c;
}

}  // namespace emusim
