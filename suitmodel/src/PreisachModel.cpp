#include "emusim/suitmodel/PreisachModel.h"

#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/MajorLoop.h"

#include <algorithm>
#include <cmath>

namespace emusim {

PreisachModel::PreisachModel(std::shared_ptr<const EverettSurface> surface, const HistoryOptions& options)
    : surface_(std::move(surface)), options_(options) {
  if (!surface_) throw Error("PreisachModel: no Everett surface");
  if (options_.capacity < 3)
    throw Error("history options: capacity must be >= 3 turning points, got " +
                std::to_string(options_.capacity));
  if (!(options_.reversalTolerance_rad >= 0.0) || !std::isfinite(options_.reversalTolerance_rad))
    throw Error("history options: reversalTolerance_rad must be finite and >= 0");
}

PreisachModel PreisachModel::fromMajorLoopFile(const std::string& path, const FamilyOptions& family,
                                               const SurfaceOptions& surface,
                                               const HistoryOptions& history) {
  const MajorLoop loop = MajorLoop::fromCsvFile(path);
  return PreisachModel(std::make_shared<const EverettSurface>(
                           EverettSurface::fromFamily(TransitionFamily::generate(loop, family), surface)),
                       history);
}

PreisachModel PreisachModel::fromReversalCurveFile(const std::string& path, const SurfaceOptions& surface,
                                                   const HistoryOptions& history) {
  return PreisachModel(std::make_shared<const EverettSurface>(
                           EverettSurface::fromFamily(TransitionFamily::fromCsvFile(path), surface)),
                       history);
}

double PreisachModel::clamp(double angle_rad) const {
  return std::clamp(angle_rad, surface_->minAngle_rad(), surface_->maxAngle_rad());
}

PreisachHistory PreisachModel::makeHistory(InitialBranch branch, double angle_rad) const {
  if (!std::isfinite(angle_rad)) throw Error("PreisachModel::makeHistory: non-finite angle");
  PreisachHistory h;
  h.capacity_ = options_.capacity;
  h.turningPoint_rad_.reserve(options_.capacity);
  h.turningTorque_Nm_.reserve(options_.capacity);
  h.turningPoint_rad_.push_back(surface_->minAngle_rad());
  h.turningTorque_Nm_.push_back(surface_->negativeSaturation_Nm());
  if (branch == InitialBranch::Descending) {
    h.turningPoint_rad_.push_back(surface_->maxAngle_rad());
    h.turningTorque_Nm_.push_back(surface_->positiveSaturation_Nm());
  }
  h.input_rad_ = clamp(angle_rad);
  return h;
}

double PreisachModel::torque_Nm(const PreisachHistory& h, double angle_rad) const {
  if (std::isnan(angle_rad)) return angle_rad;  // propagate; never index the surface with NaN
  const double u = clamp(angle_rad);
  const std::vector<double>& p = h.turningPoint_rad_;
  const std::vector<double>& v = h.turningTorque_Nm_;
  std::size_t k = p.size() - 1;
  if (h.rising()) {
    // Rising from the minimum p[k]; passing the maximum p[k-1] wipes the pair out.
    while (k >= 2 && u >= p[k - 1]) k -= 2;
    return v[k] + 2.0 * surface_->everett_Nm(u, p[k]);
  }
  // Falling from the maximum p[k]; passing the minimum p[k-1] wipes the pair out.
  while (k >= 3 && u <= p[k - 1]) k -= 2;
  return v[k] - 2.0 * surface_->everett_Nm(p[k], u);
}

void PreisachModel::wipe(PreisachHistory& h, double u) const {
  std::vector<double>& p = h.turningPoint_rad_;
  std::vector<double>& v = h.turningTorque_Nm_;
  if (h.rising()) {
    while (p.size() >= 3 && u >= p[p.size() - 2]) {
      p.resize(p.size() - 2);
      v.resize(v.size() - 2);
    }
  } else {
    while (p.size() >= 4 && u <= p[p.size() - 2]) {
      p.resize(p.size() - 2);
      v.resize(v.size() - 2);
    }
    if (p.size() == 2 && u <= p[0]) {  // reached negative saturation: nothing left to remember
      p.resize(1);
      v.resize(1);
    }
  }
}

void PreisachModel::recordReversal(PreisachHistory& h, double angle_rad) const {
  if (!std::isfinite(angle_rad)) throw Error("PreisachModel::recordReversal: non-finite angle");
  const double x = clamp(angle_rad);
  wipe(h, x);
  std::vector<double>& p = h.turningPoint_rad_;
  std::vector<double>& v = h.turningTorque_Nm_;
  const double tol = options_.reversalTolerance_rad;
  h.input_rad_ = x;
  if (h.rising()) {
    if (p.size() == 1 && x - p[0] <= tol) return;  // at negative saturation: nothing to record
    if (p.size() >= 3 && x - p.back() <= tol) {    // leg too short: erase its start instead
      p.pop_back();
      v.pop_back();
      return;
    }
  } else if (p.back() - x <= tol) {
    p.pop_back();
    v.pop_back();
    return;
  }
  if (p.size() + 1 > options_.capacity) {  // forget the innermost (smallest) minor loop
    p.resize(p.size() - 2);
    v.resize(v.size() - 2);
  }
  const double torque = torque_Nm(h, x);
  p.push_back(x);
  v.push_back(torque);
}

double PreisachModel::advance(PreisachHistory& h, double angle_rad) const {
  if (!std::isfinite(angle_rad)) throw Error("PreisachModel::advance: non-finite angle");
  const double u = clamp(angle_rad);
  const bool reversed = h.rising() ? u < h.input_rad_ : u > h.input_rad_;
  if (reversed) recordReversal(h, h.input_rad_);
  h.input_rad_ = u;
  wipe(h, u);
  return torque_Nm(h, u);
}

}  // namespace emusim
