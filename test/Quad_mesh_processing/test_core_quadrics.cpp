// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quadric error metrics on the 4-triangle centroid split (seed 4.2.4.2).

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/Quad_quadrics.h>
#include <CGAL/Quad_mesh_processing/generators.h>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

template <class Mesh>
std::array<double, 3> P(const Mesh& m, typename boost::graph_traits<Mesh>::vertex_descriptor v)
{
  const auto& p = get(CGAL::vertex_point, m, v);
  return { p.x(), p.y(), p.z() };
}

template <class Mesh>
void test_cube()
{
  const std::string what = std::string("quadrics on the cube, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_cube(2, m, 2.); // [0,2]^3, 24 quads of side 1
  const QMP::Quad_quadrics<Mesh> Q(m);
  std::size_t corners = 0, flat = 0, ridge = 0;
  for(auto v : vertices(m))
  {
    const auto p = P(m, v);
    const QMP::Quadric q = Q[v];
    QMP_EXPECT_NEAR(q.error(p), 0., 1e-12, what << ": a vertex lies on its own planes");
    int on_faces = 0;
    for(int k = 0; k < 3; ++k) on_faces += (p[k] == 0. || p[k] == 2.) ? 1 : 0;
    std::array<double, 3> x;
    const bool solved = q.minimizer(x);
    if(on_faces == 3)
    {
      ++corners;
      QMP_EXPECT(solved, what << ": a cube corner has a unique minimizer");
      if(solved) for(int k = 0; k < 3; ++k) QMP_EXPECT_NEAR(x[k], p[k], 1e-9, what << ": minimizer is the corner");
    }
    else if(on_faces == 1)
    {
      ++flat;
      QMP_EXPECT(!solved, what << ": a flat vertex has a plane of minimizers");
      // moving off the plane by t costs (area around the vertex) * t^2: 4 quads x 2 triangles x 1/4 each = 2
      std::array<double, 3> off = p;
      for(int k = 0; k < 3; ++k) if(p[k] == 0.) off[k] -= 0.1; else if(p[k] == 2.) off[k] += 0.1;
      QMP_EXPECT_NEAR(q.error(off), 2. * 0.01, 1e-12, what << ": error of a normal offset");
    }
    else ++ridge;
  }
  QMP_EXPECT_EQ(corners, std::size_t(8), what);
  QMP_EXPECT_EQ(flat, std::size_t(6), what);
  QMP_EXPECT_EQ(ridge, std::size_t(12), what);
  // summing the quadrics of the two endpoints of a cube edge and minimizing on the segment keeps the edge
  for(auto e : edges(m))
  {
    const auto a = P(m, source(e, m)), b = P(m, target(e, m));
    const QMP::Quadric q = Q[source(e, m)] + Q[target(e, m)];
    const auto x = q.best_on_segment(a, b);
    QMP_EXPECT(q.error(x) <= q.error(a) + 1e-12 && q.error(x) <= q.error(b) + 1e-12, what << ": best on segment");
  }
}

template <class Mesh>
void test_boundary_constraint()
{
  const std::string what = std::string("quadrics on a grid, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_grid(2, 2, m, 2., 2.);
  const QMP::Quad_quadrics<Mesh> Q(m, 1.);
  for(auto v : vertices(m))
  {
    const auto p = P(m, v);
    const bool corner = (p[0] == 0. || p[0] == 2.) && (p[1] == 0. || p[1] == 2.);
    const bool side = !corner && (p[0] == 0. || p[0] == 2. || p[1] == 0. || p[1] == 2.);
    std::array<double, 3> x;
    const bool solved = Q[v].minimizer(x);
    if(corner)
    {
      QMP_EXPECT(solved, what << ": the boundary planes pin a grid corner");
      if(solved) for(int k = 0; k < 3; ++k) QMP_EXPECT_NEAR(x[k], p[k], 1e-9, what);
    }
    if(side)
    {
      // moving along the boundary is free, moving inwards is not
      std::array<double, 3> along = p, inward = p;
      if(p[0] == 0. || p[0] == 2.) { along[1] += 0.1; inward[0] += (p[0] == 0. ? 0.1 : -0.1); }
      else { along[0] += 0.1; inward[1] += (p[1] == 0. ? 0.1 : -0.1); }
      QMP_EXPECT_NEAR(Q[v].error(along), 0., 1e-12, what << ": sliding along the boundary");
      QMP_EXPECT(Q[v].error(inward) > 1e-4, what << ": leaving the boundary costs");
    }
  }
}

template <class Mesh>
void test_set()
{
  Mesh m;
  QMP::make_quad_torus(8, 6, m);
  QMP::Quad_quadrics<Mesh> Q(m);
  auto v = *vertices(m).begin(), w = *std::next(vertices(m).begin());
  const QMP::Quadric s = Q[v] + Q[w];
  Q.set(v, s);
  QMP_EXPECT_NEAR(Q[v].c(), s.c(), 0., "set() stores the quadric");
  QMP_EXPECT((Q[v].A() - s.A()).norm() == 0., "set() stores the matrix");
}

int main()
{
  test_cube<SM>(); QMP_ALSO_ON_POLYHEDRON(test_cube<Polyhedron>());
  test_boundary_constraint<SM>(); QMP_ALSO_ON_POLYHEDRON(test_boundary_constraint<Polyhedron>());
  test_set<SM>(); QMP_ALSO_ON_POLYHEDRON(test_set<Polyhedron>());
  return qmp_test::report("test_core_quadrics");
}
