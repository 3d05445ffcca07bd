// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_EXTRACT_FEATURE_CURVES_H
#define CGAL_QUAD_MESH_PROCESSING_EXTRACT_FEATURE_CURVES_H

#include <CGAL/Quad_mesh_processing/Feature_curve_extractor.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * extracts the sharp feature curves of an unorganized, possibly noisy point
 * set without normals (seed chapter 3): residual-based candidate points
 * with an automatic threshold, Newton projection onto intersections of
 * robust MLS surfaces, upsampling, polyline growing, completion (gaps,
 * corners, splits) and cubic B-spline fitting with knot insertion.
 *
 * \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag`
 *         or `CGAL::Parallel_if_available_tag`; the result does not depend on it.
 * \tparam PointRange a model of `ConstRange` whose value type is the key type of the point map.
 *
 * \param points the input points
 * \param np optional named parameters: `point_map`, `geom_traits`,
 *        `random_seed`, `callback` (CGAL's) and the options of
 *        `Feature_curve_extractor`'s constructor, with the same defaults.
 *
 * \returns the curves, their polylines, the corners and per-stage diagnostics.
 *          A point set without sharp features (a plane, a sphere) gives no curve.
 * \throws Bad_input_error for fewer than 10 points, a non-finite
 *         coordinate, coincident points or invalid parameters.
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PointRange,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Feature_curves_3<typename CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>::Geom_traits>
extract_feature_curves(const PointRange& points, const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>::Geom_traits GT;
  Feature_curve_extractor<GT, ConcurrencyTag> extractor(points, np);
  return extractor.run();
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_EXTRACT_FEATURE_CURVES_H
