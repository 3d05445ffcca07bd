// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: the triangulation of quads on which the package measures distances (the Hausdorff
// error, the reference surface of projection and of the error bound, the samples of the bound).
// Each quad is split along the diagonal of `PMP::triangulate_faces()` (CGAL's rule: the diagonal
// whose two triangles have the larger dot product of their unnormalized normals), with one
// change: when the two products are equal, CGAL's rule takes the diagonal q[1] q[3] of the
// face's own labelling, so that the split depends on which halfedge the face starts at (a copy
// made by `copy_face_graph()` may start elsewhere). Equal products are not rare: a planar
// rectangle, or a square with one corner lifted, gives them. Here a tie takes the diagonal
// through the lexicographically smallest corner, the same for every labelling of the face.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_QUAD_TRIANGULATION_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_QUAD_TRIANGULATION_H

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {

// Is the quad q split along its diagonal q[0] q[2]? (CGAL's rule in double precision, ties
// broken by the smallest corner; see above.) The result does not change when the labelling of q
// is rotated: the two products swap exactly.
template <typename Point>
bool split_along_02(const std::array<Point, 4>& q)
{
  double p[4][3];
  for(int i = 0; i < 4; ++i)
  {
    p[i][0] = CGAL::to_double(q[i].x());
    p[i][1] = CGAL::to_double(q[i].y());
    p[i][2] = CGAL::to_double(q[i].z());
  }
  auto cross_dot = [&](int a, int b, int c, int d, int e, int f, int g, int h) {
    // ((p[b] - p[a]) x (p[d] - p[c])) . ((p[f] - p[e]) x (p[h] - p[g]))
    double u[3], v[3], w[3], x[3];
    for(int k = 0; k < 3; ++k)
    {
      u[k] = p[b][k] - p[a][k];
      v[k] = p[d][k] - p[c][k];
      w[k] = p[f][k] - p[e][k];
      x[k] = p[h][k] - p[g][k];
    }
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    const double m[3] = { w[1] * x[2] - w[2] * x[1], w[2] * x[0] - w[0] * x[2], w[0] * x[1] - w[1] * x[0] };
    return n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
  };
  // as in triangulate_faces(): p1p3 = (p2 - p1) x (p3 - p2) . (p0 - p3) x (p1 - p0),
  // p0p2 = (p1 - p0) x (p1 - p2) . (p3 - p2) x (p3 - p0)
  const double p1p3 = cross_dot(1, 2, 2, 3, 3, 0, 0, 1);
  const double p0p2 = cross_dot(0, 1, 2, 1, 2, 3, 0, 3);
  if(p0p2 != p1p3) return p0p2 > p1p3;
  int smallest = 0;
  for(int i = 1; i < 4; ++i)
    if(p[i][0] < p[smallest][0] ||
       (p[i][0] == p[smallest][0] && (p[i][1] < p[smallest][1] || (p[i][1] == p[smallest][1] && p[i][2] < p[smallest][2]))))
      smallest = i;
  return smallest % 2 == 0;
}

// Triangulates the faces of `tm`: each quad into the two triangles of split_along_02(), the
// other faces of more than three sides with `PMP::triangulate_faces()`. Returns false if some
// face could not be triangulated (as `PMP::triangulate_faces()`).
template <typename TriangleMesh, typename VPM>
bool triangulate_quads_consistently(TriangleMesh& tm, const VPM& vpm)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  std::vector<face_descriptor> quads;
  bool others = false;
  for(face_descriptor f : faces(tm))
  {
    const std::size_t n = CGAL::halfedges_around_face(halfedge(f, tm), tm).size();
    if(n == 4) quads.push_back(f);
    else if(n > 4) others = true;
  }
  for(face_descriptor f : quads)
  {
    const halfedge_descriptor h0 = halfedge(f, tm);
    const halfedge_descriptor h1 = next(h0, tm), h2 = next(h1, tm), h3 = next(h2, tm);
    const std::array<typename boost::property_traits<VPM>::value_type, 4> q = {
      { get(vpm, target(h0, tm)), get(vpm, target(h1, tm)), get(vpm, target(h2, tm)), get(vpm, target(h3, tm)) }
    };
    if(split_along_02(q)) CGAL::Euler::split_face(h0, h2, tm);
    else CGAL::Euler::split_face(h1, h3, tm);
  }
  return others ? CGAL::Polygon_mesh_processing::triangulate_faces(tm, CGAL::parameters::vertex_point_map(vpm)) : true;
}

template <typename TriangleMesh>
bool triangulate_quads_consistently(TriangleMesh& tm)
{
  return triangulate_quads_consistently(tm, get(CGAL::vertex_point, tm));
}

} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_QUAD_TRIANGULATION_H
