#pragma once
// A named set of coordinate values (rad), e.g. the thesis's initial posture
// (models/astronaut/initial_posture.xml). Coordinates not listed keep their value.
//
// File format:  <posture name="..."><coordinate name="r_knee_flexion" value_deg="47" .../>
#include <string>
#include <utility>
#include <vector>

namespace emusim {

class Posture {
public:
  static Posture readFile(const std::string& path);

  const std::string& name() const { return name_; }
  // (coordinate name, value in rad), in file order.
  const std::vector<std::pair<std::string, double>>& values_rad() const { return values_; }
  void set(const std::string& coordinate, double value_rad);

private:
  std::string name_;
  std::vector<std::pair<std::string, double>> values_;
};

}  // namespace emusim
