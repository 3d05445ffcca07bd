// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_FEATURE_CURVE_ACCURACY_H
#define CGAL_QUAD_MESH_PROCESSING_FEATURE_CURVE_ACCURACY_H

#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Point_search.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * Feature accuracy of DESIGN.md section 4, all lengths in units of the
 * bounding-box diagonal d_B of the reference model.
 */
struct Feature_accuracy
{
  double mean = 0, rms = 0, max = 0;     ///< extracted-to-truth distances
  std::array<double, 3> delta = {{0.005, 0.01, 0.02}};
  std::array<double, 3> coverage = {{0, 0, 0}};   ///< share of truth length within delta of the extraction
  std::array<double, 3> precision = {{0, 0, 0}};  ///< share of extracted length within delta of the truth
  std::array<double, 3> f1 = {{0, 0, 0}};
  double corner_radius = 0.02;          ///< a corner is matched within this distance
  double corner_precision = 0, corner_recall = 0;
  std::size_t truth_corners = 0, extracted_corners = 0;
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * ground-truth feature polylines of a triangle mesh: the edges whose
 * dihedral angle exceeds `angle_deg` (`PMP::detect_sharp_edges`), chained
 * into polylines that stop at corners (vertices with a number of incident
 * sharp edges other than 2). Corners are appended to `corners`.
 */
template <class TriangleMesh, class Point_3>
std::vector<std::vector<Point_3>> sharp_edge_polylines(const TriangleMesh& tm, double angle_deg,
                                                       std::vector<Point_3>& corners)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  std::map<edge_descriptor, bool> sharp_map;
  boost::associative_property_map<std::map<edge_descriptor, bool>> sharp(sharp_map);
  for(edge_descriptor e : edges(tm)) put(sharp, e, false);
  CGAL::Polygon_mesh_processing::detect_sharp_edges(tm, angle_deg, sharp);
  auto vpm = get(CGAL::vertex_point, tm);
  std::map<vertex_descriptor, int> degree;
  for(edge_descriptor e : edges(tm))
    if(get(sharp, e)) { ++degree[source(e, tm)]; ++degree[target(e, tm)]; }
  for(const auto& d : degree)
    if(d.second != 2) corners.push_back(Point_3(get(vpm, d.first)));
  std::set<edge_descriptor> used;
  std::vector<std::vector<Point_3>> result;
  auto walk = [&](halfedge_descriptor h) {
    std::vector<Point_3> pl;
    pl.push_back(Point_3(get(vpm, source(h, tm))));
    for(;;)
    {
      used.insert(edge(h, tm));
      vertex_descriptor v = target(h, tm);
      pl.push_back(Point_3(get(vpm, v)));
      if(degree[v] != 2) break;
      halfedge_descriptor next = h;
      bool found = false;
      for(halfedge_descriptor g : halfedges_around_source(v, tm))
        if(get(sharp, edge(g, tm)) && !used.count(edge(g, tm))) { next = g; found = true; break; }
      if(!found) break;   // closed loop done
      h = next;
    }
    result.push_back(pl);
  };
  for(const auto& d : degree)   // open chains from corners
    if(d.second != 2)
      for(halfedge_descriptor g : halfedges_around_source(d.first, tm))
        if(get(sharp, edge(g, tm)) && !used.count(edge(g, tm))) walk(g);
  for(edge_descriptor e : edges(tm))   // remaining closed loops
    if(get(sharp, e) && !used.count(e)) walk(halfedge(e, tm));
  return result;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * compares an extraction with ground-truth polylines.
 *
 * \param extracted_samples points sampling the extraction with uniform
 *        density (curves sampled at a fixed arc-length step, or the flagged
 *        points of a point classifier); each sample stands for the same length
 * \param extracted_corners corners of the extraction
 * \param truth ground-truth polylines, \param truth_corners their corners
 * \param d_B the bounding-box diagonal of the reference model
 */
template <class GeomTraits>
Feature_accuracy feature_accuracy(const std::vector<typename GeomTraits::Point_3>& extracted_samples,
                                  const std::vector<typename GeomTraits::Point_3>& extracted_corners,
                                  const std::vector<std::vector<typename GeomTraits::Point_3>>& truth,
                                  const std::vector<typename GeomTraits::Point_3>& truth_corners, double d_B)
{
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Segment_3 Segment_3;
  typedef std::vector<Segment_3> Segments;
  typedef CGAL::AABB_segment_primitive<GeomTraits, typename Segments::const_iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Primitive>> Tree;
  Feature_accuracy acc;
  Segments segs;
  for(const auto& pl : truth)
    for(std::size_t i = 1; i < pl.size(); ++i)
      if(pl[i - 1] != pl[i]) segs.push_back(Segment_3(pl[i - 1], pl[i]));
  if(segs.empty() || extracted_samples.empty() || !(d_B > 0)) return acc;
  Tree tree(segs.begin(), segs.end());
  tree.accelerate_distance_queries();
  double sum = 0, sum2 = 0;
  std::array<std::size_t, 3> within = {{0, 0, 0}};
  for(const Point_3& p : extracted_samples)
  {
    double d = std::sqrt(CGAL::to_double(tree.squared_distance(p))) / d_B;
    sum += d;
    sum2 += d * d;
    acc.max = (std::max)(acc.max, d);
    for(int k = 0; k < 3; ++k) if(d <= acc.delta[std::size_t(k)]) ++within[std::size_t(k)];
  }
  const double n = double(extracted_samples.size());
  acc.mean = sum / n;
  acc.rms = std::sqrt(sum2 / n);
  for(std::size_t k = 0; k < 3; ++k) acc.precision[k] = double(within[k]) / n;
  // coverage: truth sampled every 0.001 d_B, distance to the nearest extracted sample
  internal::Feature_curves::Point_search<GeomTraits> search(extracted_samples);
  double covered[3] = {0, 0, 0}, total = 0;
  const double step = 0.001 * d_B;
  for(const Segment_3& s : segs)
  {
    double l = std::sqrt(CGAL::to_double(s.squared_length()));
    std::size_t m = (std::max)(std::size_t(1), std::size_t(std::ceil(l / step)));
    for(std::size_t i = 0; i < m; ++i)
    {
      Point_3 q = s.source() + (s.target() - s.source()) * ((double(i) + 0.5) / double(m));
      std::size_t j = search.nearest(q);
      double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(q, extracted_samples[j]))) / d_B;
      for(std::size_t k = 0; k < 3; ++k) if(d <= acc.delta[k]) covered[k] += l / double(m);
      total += l / double(m);
    }
  }
  for(std::size_t k = 0; k < 3; ++k)
  {
    acc.coverage[k] = covered[k] / total;
    double P = acc.precision[k], C = acc.coverage[k];
    acc.f1[k] = (P + C > 0) ? 2 * P * C / (P + C) : 0.;
  }
  acc.truth_corners = truth_corners.size();
  acc.extracted_corners = extracted_corners.size();
  auto matched = [&](const std::vector<Point_3>& a, const std::vector<Point_3>& b) {
    std::size_t m = 0;
    for(const Point_3& p : a)
      for(const Point_3& q : b)
        if(std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q))) <= acc.corner_radius * d_B) { ++m; break; }
    return m;
  };
  if(!extracted_corners.empty())
    acc.corner_precision = double(matched(extracted_corners, truth_corners)) / double(extracted_corners.size());
  if(!truth_corners.empty())
    acc.corner_recall = double(matched(truth_corners, extracted_corners)) / double(truth_corners.size());
  return acc;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_FEATURE_CURVE_ACCURACY_H
