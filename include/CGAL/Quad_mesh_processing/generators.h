// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_GENERATORS_H
#define CGAL_QUAD_MESH_PROCESSING_GENERATORS_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

namespace internal {

template <typename PolygonMesh, typename Point>
void soup_to_mesh(const std::vector<Point>& points, const std::vector<std::array<std::size_t, 4>>& quads,
                  PolygonMesh& pmesh)
{
  CGAL::clear(pmesh);
  std::vector<std::vector<std::size_t>> polygons(quads.size());
  for(std::size_t i = 0; i < quads.size(); ++i) polygons[i].assign(quads[i].begin(), quads[i].end());
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, pmesh);
}

template <typename PolygonMesh>
struct Point_of
{
  typedef typename boost::property_traits<
      typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type type;
};

} // namespace internal

/// \ingroup PkgQuadMeshProcessingGenerators
/// Replaces `pmesh` by a planar `nx` x `ny` grid of quads in the rectangle
/// `[0, width] x [0, height]` of the plane z = 0, oriented towards +z:
/// `(nx+1)(ny+1)` vertices, `nx ny` quads, one boundary loop.
template <typename PolygonMesh>
void make_quad_grid(std::size_t nx, std::size_t ny, PolygonMesh& pmesh, double width = 1., double height = 1.)
{
  typedef typename internal::Point_of<PolygonMesh>::type Point;
  if(nx == 0 || ny == 0) throw Bad_input_error(Bad_input_error::EMPTY, "make_quad_grid: nx and ny must be positive");
  std::vector<Point> pts;
  std::vector<std::array<std::size_t, 4>> quads;
  for(std::size_t j = 0; j <= ny; ++j)
    for(std::size_t i = 0; i <= nx; ++i)
      pts.push_back(Point(width * double(i) / double(nx), height * double(j) / double(ny), 0.));
  auto id = [nx](std::size_t i, std::size_t j) { return j * (nx + 1) + i; };
  for(std::size_t j = 0; j < ny; ++j)
    for(std::size_t i = 0; i < nx; ++i)
      quads.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
  internal::soup_to_mesh(pts, quads, pmesh);
}

/// \ingroup PkgQuadMeshProcessingGenerators
/// Replaces `pmesh` by the boundary of a union of unit voxels, each voxel face
/// split into `n` x `n` quads, oriented outwards. `filled(i, j, k)` tells
/// whether voxel `[i, i+1] x [j, j+1] x [k, k+1]` (with `0 <= i < sx`, ...)
/// is in the solid. Coordinates are scaled by `size`. The caller must choose
/// a solid whose boundary is a 2-manifold (no two voxels touching along an
/// edge or at a vertex only).
template <typename PolygonMesh, typename Filled>
void make_voxel_quad_surface(std::size_t sx, std::size_t sy, std::size_t sz, const Filled& filled,
                             std::size_t n, PolygonMesh& pmesh, double size = 1.)
{
  typedef typename internal::Point_of<PolygonMesh>::type Point;
  if(n == 0) throw Bad_input_error(Bad_input_error::EMPTY, "make_voxel_quad_surface: n must be positive");
  const long dims[3] = { long(sx), long(sy), long(sz) };
  auto inside = [&](long x, long y, long z) {
    if(x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) return false;
    return bool(filled(std::size_t(x), std::size_t(y), std::size_t(z)));
  };
  std::map<std::array<long, 3>, std::size_t> index;
  std::vector<Point> pts;
  std::vector<std::array<std::size_t, 4>> quads;
  auto vid = [&](const std::array<long, 3>& c) {
    auto it = index.find(c);
    if(it != index.end()) return it->second;
    const std::size_t i = pts.size();
    index.emplace(c, i);
    pts.push_back(Point(size * double(c[0]) / double(n), size * double(c[1]) / double(n), size * double(c[2]) / double(n)));
    return i;
  };
  const long N = long(n);
  for(long x = 0; x < dims[0]; ++x)
    for(long y = 0; y < dims[1]; ++y)
      for(long z = 0; z < dims[2]; ++z)
      {
        if(!inside(x, y, z)) continue;
        const long v[3] = { x, y, z };
        for(int a = 0; a < 3; ++a)
          for(int s = -1; s <= 1; s += 2)
          {
            long w[3] = { x, y, z };
            w[a] += s;
            if(inside(w[0], w[1], w[2])) continue;
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            for(long i = 0; i < N; ++i)
              for(long j = 0; j < N; ++j)
              {
                std::array<std::array<long, 3>, 4> q;
                const long bi[4] = { i, i + 1, i + 1, i }, cj[4] = { j, j, j + 1, j + 1 };
                for(int k = 0; k < 4; ++k)
                {
                  q[k][a] = (v[a] + (s > 0 ? 1 : 0)) * N;
                  q[k][b] = v[b] * N + bi[k];
                  q[k][c] = v[c] * N + cj[k];
                }
                std::array<std::size_t, 4> f = { vid(q[0]), vid(q[1]), vid(q[2]), vid(q[3]) };
                if(s < 0) std::swap(f[1], f[3]);
                quads.push_back(f);
              }
          }
      }
  internal::soup_to_mesh(pts, quads, pmesh);
}

/// \ingroup PkgQuadMeshProcessingGenerators
/// Replaces `pmesh` by the surface of the cube `[0, size]^3` with `n` x `n`
/// quads per side: `6 n^2` quads, `6 n^2 + 2` vertices, 8 of valence 3,
/// `3 n` polychords of `4 n` quads each.
template <typename PolygonMesh>
void make_quad_cube(std::size_t n, PolygonMesh& pmesh, double size = 1.)
{
  make_voxel_quad_surface(1, 1, 1, [](std::size_t, std::size_t, std::size_t) { return true; }, n, pmesh, size);
}

/// \ingroup PkgQuadMeshProcessingGenerators
/// Replaces `pmesh` by a closed genus-2 quad surface: a 3 x 5 x 1 slab of
/// voxels with two square holes through it, each voxel face split into
/// `n` x `n` quads (Euler characteristic -2).
template <typename PolygonMesh>
void make_quad_genus2(std::size_t n, PolygonMesh& pmesh, double size = 1.)
{
  make_voxel_quad_surface(3, 5, 1, [](std::size_t i, std::size_t j, std::size_t) {
      return !(i == 1 && (j == 1 || j == 3)); }, n, pmesh, size);
}

/// \ingroup PkgQuadMeshProcessingGenerators
/// Replaces `pmesh` by a `u` x `v` quad torus (major radius `R`, minor `r`,
/// `u` quads around the axis, `v` around the tube): all vertices of valence
/// 4, `u + v` closed polychords. Requires `u, v >= 3`.
template <typename PolygonMesh>
void make_quad_torus(std::size_t u, std::size_t v, PolygonMesh& pmesh, double R = 1., double r = 0.4)
{
  typedef typename internal::Point_of<PolygonMesh>::type Point;
  if(u < 3 || v < 3) throw Bad_input_error(Bad_input_error::DEGENERATE, "make_quad_torus: u and v must be at least 3");
  std::vector<Point> pts;
  std::vector<std::array<std::size_t, 4>> quads;
  for(std::size_t i = 0; i < u; ++i)
    for(std::size_t j = 0; j < v; ++j)
    {
      const double phi = 2. * CGAL_PI * double(i) / double(u), th = 2. * CGAL_PI * double(j) / double(v);
      pts.push_back(Point((R + r * std::cos(th)) * std::cos(phi), (R + r * std::cos(th)) * std::sin(phi), r * std::sin(th)));
    }
  auto id = [u, v](std::size_t i, std::size_t j) { return (i % u) * v + (j % v); };
  for(std::size_t i = 0; i < u; ++i)
    for(std::size_t j = 0; j < v; ++j)
      quads.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
  internal::soup_to_mesh(pts, quads, pmesh);
}

/// \ingroup PkgQuadMeshProcessingGenerators
/// Replaces `pmesh` by an open cylinder of radius `radius` and height
/// `height` around the z axis, `u` quads around and `v` along: two boundary
/// loops, `u (v + 1)` vertices. Requires `u >= 3`, `v >= 1`.
template <typename PolygonMesh>
void make_quad_open_cylinder(std::size_t u, std::size_t v, PolygonMesh& pmesh, double radius = 1., double height = 1.)
{
  typedef typename internal::Point_of<PolygonMesh>::type Point;
  if(u < 3 || v < 1) throw Bad_input_error(Bad_input_error::DEGENERATE, "make_quad_open_cylinder: needs u >= 3 and v >= 1");
  std::vector<Point> pts;
  std::vector<std::array<std::size_t, 4>> quads;
  for(std::size_t j = 0; j <= v; ++j)
    for(std::size_t i = 0; i < u; ++i)
    {
      const double phi = 2. * CGAL_PI * double(i) / double(u);
      pts.push_back(Point(radius * std::cos(phi), radius * std::sin(phi), height * double(j) / double(v)));
    }
  auto id = [u](std::size_t i, std::size_t j) { return j * u + (i % u); };
  for(std::size_t j = 0; j < v; ++j)
    for(std::size_t i = 0; i < u; ++i)
      quads.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
  internal::soup_to_mesh(pts, quads, pmesh);
}

/// \ingroup PkgQuadMeshProcessingGenerators
/// Replaces `pmesh` by an irregular closed quad mesh of genus 0: the
/// icosahedron (radius `radius`) after `splits` linear quad splits. One split
/// gives 60 quads with 12 vertices of valence 5, 30 of valence 4 and 20 of
/// valence 3. Requires `splits >= 1`.
template <typename PolygonMesh>
void make_split_icosahedron(std::size_t splits, PolygonMesh& pmesh, double radius = 1.)
{
  typedef typename internal::Point_of<PolygonMesh>::type Point;
  if(splits == 0) throw Bad_input_error(Bad_input_error::DEGENERATE, "make_split_icosahedron: needs at least one split");
  CGAL::clear(pmesh);
  CGAL::make_icosahedron(pmesh, Point(0., 0., 0.), radius);
  for(std::size_t i = 0; i < splits; ++i) linear_quad_split(pmesh);
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_GENERATORS_H
