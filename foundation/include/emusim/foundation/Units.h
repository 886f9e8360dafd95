#pragma once
// Unit conversions. emusim is SI inside (rad, N m); degrees appear only in data files
// and reports, in columns that say so.
namespace emusim {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kDegPerRad = 180.0 / kPi;
}  // namespace emusim
