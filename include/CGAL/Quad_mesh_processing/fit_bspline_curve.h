// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_FIT_BSPLINE_CURVE_H
#define CGAL_QUAD_MESH_PROCESSING_FIT_BSPLINE_CURVE_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/Bspline_curve_3.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Bspline_fitting.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * least-squares cubic B-spline fit with iterative knot insertion (seed
 * 3.2.5). The fit starts from the single span `{0,0,0,0,1,1,1,1}`; at each
 * round the curve is compared, at the midpoint `u` of every two consecutive
 * nodal values `(k_i + k_{i+1} + k_{i+2} + k_{i+3}) / 4`, with the weighted
 * average of the data `sum_j theta(|u_j - u|) p_j / sum_j theta(|u_j - u|)`,
 * `theta(x) = exp(-x^2 / falloff^2)`; every `u` where they differ by
 * `tolerance` or more becomes a knot, and the curve is refit. It stops when
 * no knot is inserted (or after `max_refinements` rounds). The first and last
 * control points are the points of smallest and largest parameter, so the
 * curve interpolates the ends (corners stay shared between curves).
 *
 * \param points the data points
 * \param parameters one parameter in `[0, 1]` per point (values outside are clamped)
 * \param tolerance knot insertion tolerance (a length), `> 0`
 * \param falloff the fall-off of the data average, in parameter units, `> 0`
 * \param max_refinements the largest number of insertion rounds
 *
 * A data set sampled from one cubic polynomial is reproduced exactly (up to rounding).
 *
 * \throws Bad_input_error when the sizes differ, there are fewer than two
 *         points, a value is not finite or a tolerance is not positive.
 */
template <class GeomTraits>
Bspline_curve_3<GeomTraits> fit_cubic_bspline_curve(const std::vector<typename GeomTraits::Point_3>& points,
                                                    const std::vector<double>& parameters, double tolerance,
                                                    double falloff, std::size_t max_refinements = 30)
{
  using internal::Feature_curves::Vec3;
  if(points.size() != parameters.size())
    throw Bad_input_error(Bad_input_error::INVALID, "B-spline fit: one parameter per point is required");
  if(points.size() < 2)
    throw Bad_input_error(Bad_input_error::EMPTY, "B-spline fit: at least two points are required");
  if(!(tolerance > 0) || !(falloff > 0) || !std::isfinite(tolerance) || !std::isfinite(falloff))
    throw Bad_input_error(Bad_input_error::INVALID, "B-spline fit: tolerance and fall-off must be positive");
  std::vector<Vec3> pts;
  std::size_t first = 0, last = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    pts.push_back(Vec3(CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()), CGAL::to_double(points[i].z())));
    if(!pts.back().allFinite() || !std::isfinite(parameters[i]))
      throw Bad_input_error(Bad_input_error::NON_FINITE, "B-spline fit: non-finite point or parameter");
    if(parameters[i] < parameters[first]) first = i;
    if(parameters[i] > parameters[last]) last = i;
  }
  internal::Feature_curves::Bspline_fit f;
  if(!internal::Feature_curves::fit_cubic_bspline(pts, parameters, pts[first], pts[last], tolerance, falloff,
                                                  max_refinements, f))
    throw Bad_input_error(Bad_input_error::DEGENERATE, "B-spline fit: the least-squares system could not be solved");
  std::vector<typename GeomTraits::Point_3> cps;
  for(const Vec3& c : f.control_points) cps.emplace_back(c.x(), c.y(), c.z());
  return Bspline_curve_3<GeomTraits>(3, f.knots, cps);
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_FIT_BSPLINE_CURVE_H
