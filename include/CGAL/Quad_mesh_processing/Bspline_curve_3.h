// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_BSPLINE_CURVE_3_H
#define CGAL_QUAD_MESH_PROCESSING_BSPLINE_CURVE_3_H

#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Bspline_basis.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <algorithm>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * A clamped (open uniform end conditions, interior knots arbitrary)
 * B-spline curve in 3D: a degree `p`, a non-decreasing knot vector
 * `k_0 .. k_{m}` whose first and last `p + 1` knots are equal, and
 * `m - p` control points. The parameter domain is `[k_p, k_{m-p}]`,
 * `[0, 1]` for the curves computed by `extract_feature_curves()`.
 *
 * \tparam GeomTraits a model of `Kernel` (only `FT` and `Point_3` are used).
 */
template <class GeomTraits>
class Bspline_curve_3
{
public:
  /// \name Types
  /// @{
  typedef GeomTraits Geom_traits;
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;
  /// @}

  /// creates an empty curve (no control point).
  Bspline_curve_3() : degree_(3) {}

  /// creates a curve from its degree, knot vector and control points.
  /// \pre `knots.size() == control_points.size() + degree + 1` and the knots are non-decreasing.
  Bspline_curve_3(int degree, const std::vector<double>& knots, const std::vector<Point_3>& control_points)
    : degree_(degree), knots_(knots), cps_(control_points)
  {
    CGAL_precondition(knots_.size() == cps_.size() + std::size_t(degree_) + 1);
  }

  /// the degree (3 for the feature curves).
  int degree() const { return degree_; }
  /// the knot vector.
  const std::vector<double>& knots() const { return knots_; }
  /// the control points.
  const std::vector<Point_3>& control_points() const { return cps_; }
  /// returns `true` when the curve has no control point.
  bool is_empty() const { return cps_.empty(); }
  /// the first parameter of the domain.
  double domain_begin() const { return knots_[std::size_t(degree_)]; }
  /// the last parameter of the domain.
  double domain_end() const { return knots_[knots_.size() - std::size_t(degree_) - 1]; }

  /// evaluates the curve at parameter `u` (clamped to the domain).
  /// \pre `!is_empty()`
  Point_3 operator()(double u) const
  {
    CGAL_precondition(!is_empty());
    u = (std::min)((std::max)(u, domain_begin()), domain_end());
    std::size_t s = internal::Feature_curves::find_knot_span(knots_, degree_, u);
    std::vector<double> N;
    internal::Feature_curves::basis_functions(knots_, degree_, s, u, N);
    double x = 0, y = 0, z = 0;
    for(int j = 0; j <= degree_; ++j)
    {
      const Point_3& c = cps_[s - std::size_t(degree_) + std::size_t(j)];
      x += N[std::size_t(j)] * CGAL::to_double(c.x());
      y += N[std::size_t(j)] * CGAL::to_double(c.y());
      z += N[std::size_t(j)] * CGAL::to_double(c.z());
    }
    return Point_3(x, y, z);
  }

  /// samples the curve at `n >= 2` parameters uniformly spaced over the domain.
  std::vector<Point_3> sample(std::size_t n) const
  {
    std::vector<Point_3> out;
    if(is_empty()) return out;
    if(n < 2) n = 2;
    for(std::size_t i = 0; i < n; ++i)
      out.push_back((*this)(domain_begin() + (domain_end() - domain_begin()) * double(i) / double(n - 1)));
    return out;
  }

  /// the length of the polyline through `n` uniform samples (an approximation of the arc length).
  double approximate_length(std::size_t n = 200) const
  {
    std::vector<Point_3> s = sample(n);
    double l = 0;
    for(std::size_t i = 1; i < s.size(); ++i)
      l += std::sqrt(CGAL::to_double(CGAL::squared_distance(s[i - 1], s[i])));
    return l;
  }

private:
  int degree_;
  std::vector<double> knots_;
  std::vector<Point_3> cps_;
};

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_BSPLINE_CURVE_3_H
