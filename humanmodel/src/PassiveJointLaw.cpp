#include "emusim/humanmodel/PassiveJointLaw.h"

#include "XmlAttributes.h"

#include <cmath>
#include <set>

namespace emusim {

PassiveJointLaw::PassiveJointLaw(const PassiveJointParameters& p, StopLaw law) : p_(p), law_(law) {
  const std::string who = "passive joint '" + p.coordinate + "': ";
  if (!(p.k_Nm_per_rad >= 0) || !(p.b_Nms_per_rad >= 0) || !(p.kStop_Nm_per_rad >= 0))
    throw Error(who + "k, b and k_stop must be >= 0");
  if (!(p.qMin_rad <= p.qMax_rad))
    throw Error(who + "q_min must not exceed q_max");
  if (!std::isfinite(p.qBias_rad)) throw Error(who + "q_bias must be finite");
}

double PassiveJointLaw::torque_Nm(double q, double qdot) const {
  const double inside = -p_.k_Nm_per_rad * (q - p_.qBias_rad) - p_.b_Nms_per_rad * qdot;
  if (q > p_.qMax_rad) {
    const double stop = -p_.kStop_Nm_per_rad * (q - p_.qMax_rad);
    return law_ == StopLaw::Thesis ? stop : inside + stop;
  }
  if (q < p_.qMin_rad) {
    const double stop = -p_.kStop_Nm_per_rad * (q - p_.qMin_rad);
    return law_ == StopLaw::Thesis ? stop : inside + stop;
  }
  return inside;
}

double PassiveJointLaw::potentialEnergy_J(double q) const {
  const double k = p_.k_Nm_per_rad, ks = p_.kStop_Nm_per_rad;
  auto spring = [&](double x) { return 0.5 * k * (x - p_.qBias_rad) * (x - p_.qBias_rad); };
  double lim = q;
  if (q > p_.qMax_rad) lim = p_.qMax_rad;
  if (q < p_.qMin_rad) lim = p_.qMin_rad;
  const double stop = 0.5 * ks * (q - lim) * (q - lim);
  if (law_ == StopLaw::Thesis) return spring(lim) + stop;
  return spring(q) + stop;
}

std::vector<PassiveJointParameters> PassiveJointLaw::readFile(const std::string& path) {
  const detail::XmlFile file(path, "passive_joints");
  std::vector<PassiveJointParameters> out;
  std::set<std::string> names;
  const double deg = M_PI / 180.0;
  for (const TiXmlElement* e = file.root().FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string(e->Value()) != "coordinate")
      throw Error(file.where(*e) + " is unexpected; expected <coordinate>");
    PassiveJointParameters p;
    p.coordinate = file.text(*e, "name");
    if (!names.insert(p.coordinate).second)
      throw Error(file.where(*e) + " repeats coordinate '" + p.coordinate + "'");
    p.k_Nm_per_rad = file.number(*e, "k_Nm_per_rad");
    p.b_Nms_per_rad = file.number(*e, "b_Nms_per_rad");
    p.qBias_rad = file.number(*e, "q_bias_deg") * deg;
    p.qMin_rad = file.number(*e, "q_min_deg") * deg;
    p.qMax_rad = file.number(*e, "q_max_deg") * deg;
    p.kStop_Nm_per_rad = file.number(*e, "k_stop_Nm_per_rad");
    if (file.has(*e, "source")) p.source = file.text(*e, "source");
    try {
      PassiveJointLaw check(p);
      (void)check;
    } catch (const Error& err) {
      throw Error(file.where(*e) + ": " + err.what());
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace emusim
