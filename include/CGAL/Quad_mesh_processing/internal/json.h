// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_JSON_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_JSON_H

#include <cmath>
#include <cstdio>
#include <string>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {

// A double as a JSON number that reads back to the same value; null if not finite.
inline std::string json_number(double x)
{
  if(!std::isfinite(x)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_JSON_H
