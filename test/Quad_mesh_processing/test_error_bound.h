// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// The error bound (max_relative_error) of simplify_quad_mesh() and qcoarsen(): the input of
// their tests and the two distances the bound keeps below E d_B.

#ifndef QMP_TEST_ERROR_BOUND_H
#define QMP_TEST_ERROR_BOUND_H

#include "test_mesh_types.h"
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/internal/quad_triangulation.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace qmp_test {

// A 16 x 16 grid of unit quads with a blade: the 9 vertices of the row y = 8 with 4 <= x <= 12
// lifted to z = 3. Simplified to 1/4 without a bound, the blade is cut.
template <class Mesh>
void make_blade_grid(Mesh& m)
{
  CGAL::Quad_mesh_processing::make_quad_grid(16, 16, m, 16., 16.);
  for(auto v : vertices(m))
  {
    const Point_3 p = get(CGAL::vertex_point, m, v);
    if(p.y() == 8. && p.x() >= 4. && p.x() <= 12.) put(get(CGAL::vertex_point, m), v, Point_3(p.x(), p.y(), 3.));
  }
}

// The two distances of the error bound, relative to `input`'s bounding-box diagonal: the
// farthest vertex of `input` from `out` (each quad as the two triangles of
// internal::split_along_02(), as the Hausdorff error is measured), and the farthest of the 25
// samples of every quad of `out` (the bound's test points: barycentric coordinates (i/4, j/4, k/4)
// of both triangles) from the triangulated `input`.
struct Bound_distances
{
  double input_vertex = 0., sample = 0.;
};

template <class Mesh>
Bound_distances bound_distances(const Mesh& input, const Mesh& out)
{
  typedef CGAL::Surface_mesh<Point_3> Tri;
  typedef CGAL::AABB_face_graph_triangle_primitive<Tri> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> Tree;
  auto triangulated = [](const Mesh& m, Tri& t) {
    CGAL::copy_face_graph(m, t);
    CGAL::Quad_mesh_processing::internal::triangulate_quads_consistently(t);
  };
  Tri tin, tout;
  triangulated(input, tin);
  triangulated(out, tout);
  const Tree in_tree(faces(tin).first, faces(tin).second, tin), out_tree(faces(tout).first, faces(tout).second, tout);
  const CGAL::Bbox_3 box = CGAL::bbox_3(tin.points().begin(), tin.points().end());
  const double dB = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                              CGAL::square(box.zmax() - box.zmin()));
  Bound_distances d;
  for(auto v : vertices(input))
    d.input_vertex = (std::max)(d.input_vertex, std::sqrt(CGAL::to_double(out_tree.squared_distance(get(CGAL::vertex_point, input, v)))));
  for(auto f : faces(out))
  {
    std::array<Point_3, 4> q;
    std::size_t i = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, out), out)) q[i++] = get(CGAL::vertex_point, out, v);
    const bool d02 = CGAL::Quad_mesh_processing::internal::split_along_02(q);
    const std::array<std::size_t, 3> t0 = d02 ? std::array<std::size_t, 3>{ { 0, 1, 2 } } : std::array<std::size_t, 3>{ { 1, 2, 3 } };
    const std::array<std::size_t, 3> t1 = d02 ? std::array<std::size_t, 3>{ { 0, 2, 3 } } : std::array<std::size_t, 3>{ { 1, 3, 0 } };
    for(const auto& t : { t0, t1 })
      for(int a = 0; a <= 4; ++a)
        for(int b = 0; a + b <= 4; ++b)
        {
          const double wa = 0.25 * a, wb = 0.25 * b, wc = 1. - wa - wb;
          const Point_3 x(wa * q[t[0]].x() + wb * q[t[1]].x() + wc * q[t[2]].x(), wa * q[t[0]].y() + wb * q[t[1]].y() + wc * q[t[2]].y(),
                          wa * q[t[0]].z() + wb * q[t[1]].z() + wc * q[t[2]].z());
          d.sample = (std::max)(d.sample, std::sqrt(CGAL::to_double(in_tree.squared_distance(x))));
        }
  }
  d.input_vertex /= dB;
  d.sample /= dB;
  return d;
}

} // namespace qmp_test

#endif // QMP_TEST_ERROR_BOUND_H
