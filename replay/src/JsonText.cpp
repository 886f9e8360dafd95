#include "emusim/replay/JsonText.h"

#include "emusim/foundation/Error.h"

#include <cmath>
#include <cstdio>

namespace emusim {

std::string jsonString(const std::string& text) {
  std::string s = "\"";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      s += '\\';
      s += c;
    } else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      s += buf;
    } else {
      s += c;
    }
  }
  return s + "\"";
}

std::string jsonNumber(double value, const std::string& what) {
  if (!std::isfinite(value)) throw Error("glTF: " + what + " is not finite");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

namespace {
std::string joined(const std::vector<std::string>& items, char open, char close) {
  std::string s(1, open);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) s += ',';
    s += items[i];
  }
  return s + close;
}
}  // namespace

std::string jsonList(const std::vector<std::string>& items) { return joined(items, '[', ']'); }
std::string jsonObject(const std::vector<std::string>& members) { return joined(members, '{', '}'); }
std::string jsonMember(const std::string& key, const std::string& value) { return jsonString(key) + ":" + value; }

}  // namespace emusim
