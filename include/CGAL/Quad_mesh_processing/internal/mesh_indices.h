// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_MESH_INDICES_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_MESH_INDICES_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <cmath>
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {

// Minimal union-find on [0, n).
class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t i)
  {
    while(parent_[i] != i) { parent_[i] = parent_[parent_[i]]; i = parent_[i]; }
    return i;
  }
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a); b = find(b);
    if(a == b) return false;
    if(a < b) std::swap(a, b);
    parent_[a] = b;
    return true;
  }
private:
  std::vector<std::size_t> parent_;
};

// One past the largest index that `index_map` gives to an element of `range`
// (Surface_mesh with removed elements has indices beyond its element count).
template <class Range, class IndexMap>
std::size_t index_bound(const Range& range, const IndexMap& index_map)
{
  std::size_t n = 0;
  for(auto x : range) n = (std::max)(n, static_cast<std::size_t>(get(index_map, x)) + 1);
  return n;
}

// Number of vertices on the face of `h` (the face degree).
template <class PolygonMesh>
std::size_t face_degree(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                        const PolygonMesh& pm)
{
  std::size_t d = 0;
  for(auto hh : CGAL::halfedges_around_face(h, pm)) { (void)hh; ++d; }
  return d;
}

// Number of edges incident to `v` (0 for an isolated vertex).
template <class PolygonMesh>
std::size_t vertex_valence(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                           const PolygonMesh& pm)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  if(halfedge(v, pm) == GT::null_halfedge()) return 0;
  std::size_t d = 0;
  for(auto hh : CGAL::halfedges_around_target(halfedge(v, pm), pm)) { (void)hh; ++d; }
  return d;
}

// true iff `v` has a border halfedge among its incoming halfedges.
template <class PolygonMesh>
bool is_boundary_vertex(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                        const PolygonMesh& pm)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  if(halfedge(v, pm) == GT::null_halfedge()) return false;
  for(auto hh : CGAL::halfedges_around_target(halfedge(v, pm), pm))
    if(is_border(hh, pm) || is_border(opposite(hh, pm), pm)) return true;
  return false;
}

template <class Point>
bool is_finite_point(const Point& p)
{
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
         std::isfinite(CGAL::to_double(p.z()));
}

} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_MESH_INDICES_H
