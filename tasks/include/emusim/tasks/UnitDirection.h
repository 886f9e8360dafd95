#pragma once
// A direction given as any non-zero finite vector, made unit length without overflow or
// underflow: scaled by its largest component before the norm is taken (a component of 1e155
// would square to infinity, one of 1e-170 to zero).
#include <Simbody.h>

#include <string>

namespace emusim {

// Throws emusim::Error "<what> must be a finite non-zero vector" otherwise.
SimTK::Vec3 unitDirection(const SimTK::Vec3& v, const std::string& what);

}  // namespace emusim
