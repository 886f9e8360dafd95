#include "emusim/humanmodel/Posture.h"

#include "XmlAttributes.h"

#include <cmath>

namespace emusim {

Posture Posture::readFile(const std::string& path) {
  const detail::XmlFile file(path, "posture");
  Posture p;
  if (file.has(file.root(), "name")) p.name_ = file.text(file.root(), "name");
  for (const TiXmlElement* e = file.root().FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string(e->Value()) != "coordinate")
      throw Error(file.where(*e) + " is unexpected; expected <coordinate>");
    const std::string name = file.text(*e, "name");
    for (const auto& kv : p.values_)
      if (kv.first == name) throw Error(file.where(*e) + " repeats coordinate '" + name + "'");
    p.values_.emplace_back(name, file.number(*e, "value_deg") * M_PI / 180.0);
  }
  return p;
}

void Posture::set(const std::string& coordinate, double value_rad) {
  for (auto& kv : values_)
    if (kv.first == coordinate) {
      kv.second = value_rad;
      return;
    }
  values_.emplace_back(coordinate, value_rad);
}

}  // namespace emusim
