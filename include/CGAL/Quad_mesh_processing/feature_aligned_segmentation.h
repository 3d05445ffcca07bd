// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_FEATURE_ALIGNED_SEGMENTATION_H
#define CGAL_QUAD_MESH_PROCESSING_FEATURE_ALIGNED_SEGMENTATION_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/feature_curve_parameters.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Parallel.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Point_search.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <cmath>
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * segments a point set into feature-aligned regions (seed 3.3.1) using only
 * Euclidean distances: points within distance `r` of a feature curve are
 * boundary points; the others are grouped by advancing-front region growing
 * over radius-`r` neighbourhoods (seeded at the unvisited point of smallest
 * index, so the result is deterministic); finally every boundary point joins
 * the region of its nearest non-boundary point.
 *
 * \tparam ConcurrencyTag `CGAL::Sequential_tag` or a parallel tag (the
 *         boundary classification runs in parallel; the result is the same).
 * \param points the input points
 * \param curves a range of polylines (each a range of `Point_3`), e.g. sampled feature curves
 * \param region receives one region id (0, 1, ...) per point, in input order
 * \param np optional named parameters: `point_map`, `geom_traits` and
 *        `segmentation_radius` (default: the mean distance to the 20th nearest neighbour)
 * \returns the number of regions
 * \throws Bad_input_error with reason `NON_FINITE` for a non-finite coordinate.
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PointRange, typename PolylineRange,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t segment_along_feature_curves(const PointRange& points, const PolylineRange& curves,
                                         std::vector<std::size_t>& region,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Geom_traits GT;
  typedef typename GT::Point_3 Point_3;
  typename NP_helper::Const_point_map pm = NP_helper::get_const_point_map(points, np);
  std::vector<Point_3> pts;
  for(const auto& v : points)
  {
    const auto& p = get(pm, v);
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      throw Bad_input_error(Bad_input_error::NON_FINITE, "segmentation: point " + std::to_string(pts.size()) +
                                                           " has a non-finite coordinate");
    pts.push_back(Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
  }
  region.assign(pts.size(), 0);
  if(pts.empty()) return 0;
  internal::Feature_curves::Point_search<GT> search(pts);
  double r = choose_parameter(get_parameter(np, internal_np::segmentation_radius), 0.);
  if(!(r > 0))
  {
    const std::size_t stride = (std::max)(std::size_t(1), pts.size() / 20000);
    double sum = 0;
    std::size_t count = 0;
    std::vector<std::size_t> nb;
    std::vector<typename GT::FT> d2;
    for(std::size_t i = 0; i < pts.size(); i += stride)
    {
      search.k_nearest(pts[i], 21, nb, &d2);
      if(!d2.empty()) { sum += std::sqrt(CGAL::to_double(d2.back())); ++count; }
    }
    r = count ? sum / double(count) : 0.;
  }
  if(!(r > 0)) return 1;   // all points coincide: one region

  // (1) boundary points
  std::vector<Point_3> samples;
  for(const auto& c : curves)
  {
    const Point_3* prev = nullptr;
    for(const auto& q : c)
    {
      if(prev)
      {
        double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(*prev, q)));
        std::size_t m = std::size_t(std::ceil(l / (0.25 * r)));
        for(std::size_t k = 1; k < m; ++k)
          samples.push_back(*prev + (q - *prev) * (double(k) / double(m)));
      }
      samples.push_back(q);
      prev = &q;
    }
  }
  std::vector<unsigned char> boundary(pts.size(), 0);
  if(!samples.empty())
  {
    internal::Feature_curves::Point_search<GT> csearch(samples);
    internal::Feature_curves::parallel_for_index<ConcurrencyTag>(pts.size(), [&](std::size_t i) {
      std::size_t j = csearch.nearest(pts[i]);
      boundary[i] = CGAL::to_double(CGAL::squared_distance(pts[i], samples[j])) < r * r ? 1 : 0;
    });
  }
  // (2) region growing over the unvisited points
  const std::size_t unset = std::size_t(-1);
  std::vector<std::size_t> label(pts.size(), unset);
  std::size_t nregions = 0;
  std::vector<std::size_t> nb;
  std::deque<std::size_t> front;
  for(std::size_t s = 0; s < pts.size(); ++s)
  {
    if(boundary[s] || label[s] != unset) continue;
    label[s] = nregions;
    front.push_back(s);
    while(!front.empty())
    {
      std::size_t t = front.front();
      front.pop_front();
      search.in_ball(pts[t], r, nb);
      for(std::size_t j : nb)
        if(!boundary[j] && label[j] == unset) { label[j] = nregions; front.push_back(j); }
    }
    ++nregions;
  }
  if(nregions == 0) return 1;   // every point is a boundary point: one region
  // (3) boundary points join the region of the nearest visited point
  std::vector<Point_3> visited;
  std::vector<std::size_t> visited_label;
  for(std::size_t i = 0; i < pts.size(); ++i)
    if(label[i] != unset) { visited.push_back(pts[i]); visited_label.push_back(label[i]); }
  internal::Feature_curves::Point_search<GT> vsearch(visited);
  internal::Feature_curves::parallel_for_index<ConcurrencyTag>(pts.size(), [&](std::size_t i) {
    region[i] = (label[i] != unset) ? label[i] : visited_label[vsearch.nearest(pts[i])];
  });
  return nregions;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_FEATURE_ALIGNED_SEGMENTATION_H
