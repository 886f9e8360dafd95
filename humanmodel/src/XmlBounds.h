#pragma once
// Internal: what emusim's XML loaders (URDF, side files) accept before any XML parser sees the
// text. TinyXML (also inside urdfdom) parses recursively, so a document nested tens of
// thousands of elements deep overflows the stack; the limits are far above any model file.
#include "emusim/foundation/Error.h"

#include <cstddef>
#include <string>

namespace emusim::detail {

constexpr std::size_t kMaxXmlBytes = 64u << 20;  // 64 MB; the astronaut's URDF is about 30 kB
constexpr std::size_t kMaxXmlDepth = 200;        // nesting of elements; a URDF needs about 5

// Throws emusim::Error naming `source` if the text is larger than kMaxXmlBytes or its elements
// nest deeper than kMaxXmlDepth. A linear scan of the tags that skips comments, CDATA,
// processing instructions, declarations and quoted attribute values; it never undercounts the
// depth a parser would reach.
inline void checkXmlBounds(const std::string& xml, const std::string& source) {
  if (xml.size() > kMaxXmlBytes)
    throw Error(source + ": the XML document has " + std::to_string(xml.size()) + " bytes, more than the " +
                std::to_string(kMaxXmlBytes) + " accepted");
  std::size_t depth = 0, i = 0;
  const std::size_t n = xml.size();
  auto skipPast = [&](std::size_t from, const char* end) {
    const std::size_t k = xml.find(end, from);
    return k == std::string::npos ? n : k + std::char_traits<char>::length(end);
  };
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) { i = skipPast(i + 4, "-->"); continue; }
    if (xml.compare(i, 9, "<![CDATA[") == 0) { i = skipPast(i + 9, "]]>"); continue; }
    // Declarations, processing instructions, DOCTYPE: TinyXML ends them at the first '>'.
    if (xml.compare(i, 2, "<?") == 0 || xml.compare(i, 2, "<!") == 0) { i = skipPast(i + 2, ">"); continue; }
    if (xml.compare(i, 2, "</") == 0) {
      if (depth > 0) --depth;
      i = skipPast(i + 2, ">");
      continue;
    }
    // A start tag: up to its '>' outside quoted attribute values (a quote opens one only right
    // after '=', as for the parser); "/>" closes it at once.
    std::size_t k = i + 1;
    char quote = 0, previous = 0;
    for (; k < n; ++k) {
      const char c = xml[k];
      if (quote) { if (c == quote) quote = 0; continue; }
      if ((c == '"' || c == '\'') && previous == '=') quote = c;
      else if (c == '>' || c == '<') break;
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') previous = c;
    }
    const bool selfClosing = k < n && xml[k] == '>' && xml[k - 1] == '/';
    if (!selfClosing && ++depth > kMaxXmlDepth)
      throw Error(source + ": XML elements nest more than " + std::to_string(kMaxXmlDepth) +
                  " deep; not accepted");
    i = (k < n && xml[k] == '>') ? k + 1 : k;
  }
}

}  // namespace emusim::detail
