// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Structural corners (not in the seed): a corner of a quad between two constrained (feature or
// border) edges. Its three vertices are on the constraints, where no smoothing moves them off
// their curves, so a flat one (a quad alone on one side of a straight feature curve) stays
// flat for good; only a combinatorial change removes it. The quality guards of qCoarsen
// (quality_guard.h) compare these corners on their own: a region may hold a bad quad that
// smoothing repairs later (the split of a skinny triangle), and that quad must not excuse a
// new flat structural corner (fandisk at 1/4: a worst quad of 0.024 without the separate
// comparison, 0.304 with it).

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_STRUCTURAL_CORNERS_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_STRUCTURAL_CORNERS_H

#include <CGAL/Quad_mesh_processing/statistics.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cstddef>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Operators {

// Whether the edge of h is a feature or border edge.
template <typename PolygonMesh, typename ECM>
bool is_constrained_edge(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, const PolygonMesh& pm,
                         const ECM& ecm)
{
  return get(ecm, edge(h, pm)) || is_border(h, pm) || is_border(opposite(h, pm), pm);
}

// The worst corner term of scaled_jacobian() of the quad p at a corner between two constrained
// edges (c[i]: the edge p[i] -> p[i+1]); 1 if there is none.
template <typename Point>
double worst_structural_corner(const std::array<Point, 4>& p, const std::array<bool, 4>& c)
{
  if(!((c[0] && c[1]) || (c[1] && c[2]) || (c[2] && c[3]) || (c[3] && c[0]))) return 1.;
  const std::array<double, 4> sj = internal::corner_scaled_jacobians(p);
  double w = 1.;
  for(std::size_t i = 0; i < 4; ++i)
    if(c[(i + 3) % 4] && c[i]) w = (std::min)(w, sj[i]);
  return w;
}

// The constrained flags of the edges of face f in the order of quad_points().
template <typename PolygonMesh, typename ECM>
std::array<bool, 4> constrained_edges(typename boost::graph_traits<PolygonMesh>::face_descriptor f, const PolygonMesh& pm,
                                      const ECM& ecm)
{
  std::array<bool, 4> c{ { false, false, false, false } };
  std::size_t i = 0;
  for(auto g : CGAL::halfedges_around_face(halfedge(f, pm), pm))
  {
    if(i < 4) c[i] = is_constrained_edge(g, pm, ecm);
    ++i;
  }
  return c;
}

} // namespace Operators
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_STRUCTURAL_CORNERS_H
