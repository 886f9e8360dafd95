#pragma once
// Internal: reading the small XML side files of the astronaut model (loop closures, passive
// joints, EMU mass properties, postures) with TinyXML, with errors naming file, line, element.
#include "emusim/foundation/Error.h"
#include "emusim/foundation/TextFile.h"
#include "XmlBounds.h"

#include <tinyxml.h>

#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

namespace emusim {
namespace detail {

class XmlFile {
public:
  XmlFile(const std::string& path, const char* rootElement) : path_(path), doc_(path.c_str()) {
    const std::string text = readTextFile(path, "XML file");
    checkXmlBounds(text, path);  // before TinyXML's recursive parser sees it
    doc_.Parse(text.c_str());
    if (doc_.Error())
      throw Error(path + ": cannot read XML (" + std::string(doc_.ErrorDesc()) + " at line " +
                  std::to_string(doc_.ErrorRow()) + ")");
    root_ = doc_.RootElement();
    if (!root_ || std::string(root_->Value()) != rootElement)
      throw Error(path + ": expected the root element <" + rootElement + ">, found " +
                  (root_ ? "<" + std::string(root_->Value()) + ">" : std::string("nothing")));
  }
  const TiXmlElement& root() const { return *root_; }
  const std::string& path() const { return path_; }

  std::string where(const TiXmlElement& e) const {
    return path_ + ":" + std::to_string(e.Row()) + ": <" + e.Value() + ">";
  }
  std::string text(const TiXmlElement& e, const char* name) const {
    const char* v = e.Attribute(name);
    if (!v) throw Error(where(e) + " has no attribute '" + name + "'");
    return v;
  }
  bool has(const TiXmlElement& e, const char* name) const { return e.Attribute(name) != nullptr; }
  double number(const TiXmlElement& e, const char* name) const {
    const std::string v = text(e, name);
    std::istringstream in(v);
    double x = 0;
    in >> x;
    if (!in || !(in >> std::ws).eof() || !std::isfinite(x))
      throw Error(where(e) + " attribute '" + name + "' must be a finite number, got '" + v + "'");
    return x;
  }
  template <std::size_t N>
  std::array<double, N> numbers(const TiXmlElement& e, const char* name) const {
    const std::string v = text(e, name);
    std::istringstream in(v);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
      in >> out[i];
      if (!in || !std::isfinite(out[i]))
        throw Error(where(e) + " attribute '" + name + "' must hold " + std::to_string(N) +
                    " finite numbers, got '" + v + "'");
    }
    if (!(in >> std::ws).eof())
      throw Error(where(e) + " attribute '" + name + "' must hold exactly " + std::to_string(N) +
                  " numbers, got '" + v + "'");
    return out;
  }

private:
  std::string path_;
  TiXmlDocument doc_;
  const TiXmlElement* root_ = nullptr;
};

}  // namespace detail
}  // namespace emusim
