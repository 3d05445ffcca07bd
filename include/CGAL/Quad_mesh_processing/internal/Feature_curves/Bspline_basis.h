// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: B-spline basis functions (Cox-de Boor recursion) on a clamped
// knot vector.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_BSPLINE_BASIS_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_BSPLINE_BASIS_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Feature_curves {

/// Index `s` of the knot span [k_s, k_{s+1}) holding u, with
/// degree <= s <= n - 1, where n = knots.size() - degree - 1 is the number of
/// control points; u at or beyond the last knot maps to the last span.
inline std::size_t find_knot_span(const std::vector<double>& knots, int degree, double u)
{
  const std::size_t n = knots.size() - std::size_t(degree) - 1;
  if(u >= knots[n]) return n - 1;
  if(u <= knots[std::size_t(degree)]) return std::size_t(degree);
  // last index s with knots[s] <= u
  std::size_t s = std::size_t(std::upper_bound(knots.begin(), knots.end(), u) - knots.begin()) - 1;
  return (std::min)(std::max(s, std::size_t(degree)), n - 1);
}

/// The degree + 1 non-zero basis functions N_{s-degree..s}(u) of span s.
inline void basis_functions(const std::vector<double>& knots, int degree, std::size_t s, double u,
                            std::vector<double>& N)
{
  const int p = degree;
  N.assign(std::size_t(p) + 1, 0.);
  std::vector<double> left(std::size_t(p) + 1), right(std::size_t(p) + 1);
  N[0] = 1.;
  for(int j = 1; j <= p; ++j)
  {
    left[std::size_t(j)] = u - knots[s + 1 - std::size_t(j)];
    right[std::size_t(j)] = knots[s + std::size_t(j)] - u;
    double saved = 0.;
    for(int r = 0; r < j; ++r)
    {
      double den = right[std::size_t(r) + 1] + left[std::size_t(j - r)];
      double tmp = (den != 0.) ? N[std::size_t(r)] / den : 0.;
      N[std::size_t(r)] = saved + right[std::size_t(r) + 1] * tmp;
      saved = left[std::size_t(j - r)] * tmp;
    }
    N[std::size_t(j)] = saved;
  }
}

} // namespace Feature_curves
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_BSPLINE_BASIS_H
