// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: the erosion test of the vertex moves of smoothing and of edge rotations. A move
// that slides the vertices of a sharp tip or ridge along the surface (or pulls them inside)
// leaves the input's extremities uncovered, although every vertex stays on the input: the
// distance of the moved vertices and of the quad centroids to the input does not see it.
// The test looks the other way, from the input to the quads: the vertices of the input that
// were within `e` of the old quads must be within `e` of the new ones.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_EROSION_GUARD_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_EROSION_GUARD_H

#include <CGAL/Quad_mesh_processing/Reference_surface.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {

// A quad as the fan of four triangles around its centroid, in the reference's kernel.
template <typename Kernel>
struct Fan_quad
{
  typedef typename Kernel::Point_3 Point_3;
  std::array<typename Kernel::Triangle_3, 4> t;
  CGAL::Bbox_3 box;

  template <typename Point>
  explicit Fan_quad(const std::array<Point, 4>& q)
  {
    std::array<Point_3, 4> c;
    double m[3] = { 0., 0., 0. };
    for(int i = 0; i < 4; ++i)
    {
      c[i] = Point_3(CGAL::to_double(q[i].x()), CGAL::to_double(q[i].y()), CGAL::to_double(q[i].z()));
      for(int k = 0; k < 3; ++k) m[k] += 0.25 * CGAL::to_double(c[i][k]);
      box += c[i].bbox();
    }
    const Point_3 mc(m[0], m[1], m[2]);
    for(int i = 0; i < 4; ++i) t[i] = typename Kernel::Triangle_3(c[i], c[(i + 1) % 4], mc);
  }
};

// The squared distance from x to the nearest of the quads (infinite without quads).
template <typename Kernel>
double squared_distance_to_quads(const typename Kernel::Point_3& x, const std::vector<Fan_quad<Kernel>>& quads)
{
  double best = std::numeric_limits<double>::infinity();
  for(const Fan_quad<Kernel>& f : quads)
    for(const auto& t : f.t) best = (std::min)(best, CGAL::to_double(CGAL::squared_distance(x, t)));
  return best;
}

// Is x within distance e of one of the quads? (the boxes first, and the first triangle within e)
template <typename Kernel>
bool within_quads(const typename Kernel::Point_3& x, const std::vector<Fan_quad<Kernel>>& quads, double e)
{
  const double e2 = e * e;
  const double px = CGAL::to_double(x.x()), py = CGAL::to_double(x.y()), pz = CGAL::to_double(x.z());
  for(const Fan_quad<Kernel>& f : quads)
  {
    const CGAL::Bbox_3& b = f.box;
    if(px < b.xmin() - e || px > b.xmax() + e || py < b.ymin() - e || py > b.ymax() + e || pz < b.zmin() - e ||
       pz > b.zmax() + e)
      continue;
    for(const auto& t : f.t)
      if(CGAL::to_double(CGAL::squared_distance(x, t)) <= e2) return true;
  }
  return false;
}

// The erosion test: every vertex of `ref` within e of the quads `before` is within e of the
// quads `after` (the two ranges cover the same region of the mesh). A measurement in double
// precision (a bound on the error, not a validity decision).
template <typename Kernel>
class Erosion_guard
{
public:
  typedef typename Kernel::Point_3 Point_3;

  // no test without a reference or with e <= 0
  Erosion_guard(const Reference_surface<Kernel>* ref, double e) : ref_(e > 0. ? ref : nullptr), e_(e) {}

  bool active() const { return ref_ != nullptr; }
  double bound() const { return e_; }

  // Gathers the vertices of the reference within e of `before` (the quads before the move).
  template <typename QuadRange>
  void set_before(const QuadRange& before)
  {
    covered_.clear();
    if(!ref_) return;
    quads_.clear();
    CGAL::Bbox_3 box;
    for(const auto& q : before)
    {
      quads_.emplace_back(q);
      box += quads_.back().box;
    }
    if(quads_.empty()) return;
    const Point_3 c(0.5 * (box.xmin() + box.xmax()), 0.5 * (box.ymin() + box.ymax()), 0.5 * (box.zmin() + box.zmax()));
    const double r = 0.5 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                     CGAL::square(box.zmax() - box.zmin()));
    near_.clear();
    ref_->vertices_within(c, r + e_, near_);
    for(const Point_3& y : near_)
      if(within_quads<Kernel>(y, quads_, e_)) covered_.push_back(y);
  }

  // true iff every vertex gathered by set_before() is within e of `after`
  template <typename QuadRange>
  bool keeps(const QuadRange& after)
  {
    if(!ref_ || covered_.empty()) return true;
    quads_.clear();
    for(const auto& q : after) quads_.emplace_back(q);
    for(const Point_3& y : covered_)
      if(!within_quads<Kernel>(y, quads_, e_)) return false;
    return true;
  }

private:
  const Reference_surface<Kernel>* ref_;
  double e_;
  std::vector<Fan_quad<Kernel>> quads_;
  std::vector<Point_3> near_, covered_;
};

} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_EROSION_GUARD_H
