// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// The mesh types every test runs on, and conversion to an index soup.

#ifndef QMP_TEST_MESH_TYPES_H
#define QMP_TEST_MESH_TYPES_H

#include "test_util.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/boost/graph/iterator.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace qmp_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> SM;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;

/// Every test runs on both mesh types; a build with QMP_TEST_SURFACE_MESH_ONLY defined (the
/// ASan + UBSan build of scripts/test.sh, CMake option QMP_TESTS_SURFACE_MESH_ONLY) skips the
/// Polyhedron_3 runs: fewer instantiations make the sanitized build faster (the core suite
/// compiles in 205 s instead of 259 s at -O0), and the Release run covers Polyhedron_3. Wrap a statement that instantiates a test on
/// Polyhedron_3 in QMP_ALSO_ON_POLYHEDRON(...).
#ifdef QMP_TEST_SURFACE_MESH_ONLY
#define QMP_ALSO_ON_POLYHEDRON(...) ((void)0)
#else
#define QMP_ALSO_ON_POLYHEDRON(...) __VA_ARGS__
#endif

/// The share of `n` randomized attempts that runs on Surface_mesh: half of them, or all of
/// them when the Polyhedron_3 runs are skipped (the rest runs on Polyhedron_3).
inline std::size_t surface_mesh_share(std::size_t n)
{
#ifdef QMP_TEST_SURFACE_MESH_ONLY
  return n;
#else
  return n / 2;
#endif
}

template <class Mesh> const char* mesh_name();
template <> inline const char* mesh_name<SM>() { return "Surface_mesh"; }
template <> inline const char* mesh_name<Polyhedron>() { return "Polyhedron_3"; }

/// Element counts that skip the removed elements of a Surface_mesh (num_faces() does not).
template <class Mesh> std::size_t count_vertices(const Mesh& m) { return std::size_t(std::distance(vertices(m).begin(), vertices(m).end())); }
template <class Mesh> std::size_t count_edges(const Mesh& m) { return std::size_t(std::distance(edges(m).begin(), edges(m).end())); }
template <class Mesh> std::size_t count_faces(const Mesh& m) { return std::size_t(std::distance(faces(m).begin(), faces(m).end())); }

/// Copies a BGL mesh into an index soup (vertex order of vertices(), face corners from source(halfedge(f))).
template <class Mesh>
Soup to_soup(const Mesh& m)
{
  Soup s;
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> id;
  auto vpm = get(CGAL::vertex_point, m);
  for(auto v : vertices(m))
  {
    id.emplace(v, s.points.size());
    const auto& p = get(vpm, v);
    s.points.push_back({ p.x(), p.y(), p.z() });
  }
  for(auto f : faces(m))
  {
    std::vector<std::size_t> F;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) F.push_back(id[source(h, m)]);
    s.faces.push_back(F);
  }
  return s;
}

/// `out` receives `m` in another layout, the same points and faces: the vertices renumbered and
/// the faces reordered by permutations drawn from `seed`, and each face's corner list rotated by
/// a number of steps drawn from it (the orientation is kept). `out` must be empty.
template <class Mesh>
void shuffled_copy(const Mesh& m, unsigned int seed, Mesh& out)
{
  const Soup s = to_soup(m);
  std::mt19937 rng(seed);
  auto below = [&rng](std::size_t n) { return std::size_t(rng() % n); }; // not uniform: any draw will do
  std::vector<std::size_t> index(s.points.size());
  for(std::size_t i = 0; i < index.size(); ++i) index[i] = i;
  for(std::size_t i = index.size(); i > 1; --i) std::swap(index[i - 1], index[below(i)]);
  std::vector<Point_3> points(s.points.size());
  for(std::size_t i = 0; i < index.size(); ++i) points[index[i]] = Point_3(s.points[i][0], s.points[i][1], s.points[i][2]);
  std::vector<std::vector<std::size_t>> faces;
  for(const auto& f : s.faces)
  {
    std::vector<std::size_t> g;
    for(std::size_t i : f) g.push_back(index[i]);
    std::rotate(g.begin(), g.begin() + long(below(g.size())), g.end());
    faces.push_back(g);
  }
  for(std::size_t i = faces.size(); i > 1; --i) std::swap(faces[i - 1], faces[below(i)]);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, out);
}

/// The faces of a soup as cycles of points, each from its smallest point, in a multiset: two
/// soups of the same mesh give the same value whatever their orders of points and faces and the
/// first corner of each face.
inline std::multiset<std::vector<std::array<double, 3>>> canonical_faces(const Soup& s)
{
  std::multiset<std::vector<std::array<double, 3>>> r;
  for(const auto& f : s.faces)
  {
    std::vector<std::array<double, 3>> c;
    for(std::size_t i : f) c.push_back(s.points[i]);
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    r.insert(c);
  }
  return r;
}

/// The same for a mesh: two meshes with the same result give the same value whatever their layouts.
template <class Mesh>
std::multiset<std::vector<std::array<double, 3>>> canonical_faces(const Mesh& m)
{
  return canonical_faces(to_soup(m));
}

/// The statistics of the package agree with the independent computation of test_util.h
/// (counts exactly, SJ to 1e-12, angles to 1e-9 degrees).
template <class Stats>
void expect_same_statistics(const Stats& s, const Independent_stats& r, const std::string& what)
{
  QMP_EXPECT_EQ(s.vertices, r.vertices, what);
  QMP_EXPECT_EQ(s.edges, r.edges, what);
  QMP_EXPECT_EQ(s.faces, r.faces, what);
  QMP_EXPECT_EQ(s.euler_characteristic, r.euler, what);
  QMP_EXPECT_EQ(s.boundary_loops, r.boundary_loops, what);
  QMP_EXPECT_EQ(s.quad_only, r.quad_only, what);
  QMP_EXPECT_EQ(s.valence.extraordinary, r.extraordinary, what);
  QMP_EXPECT_EQ(s.valence.worst, r.worst, what);
  QMP_EXPECT_EQ(s.valence.boundary_extraordinary, r.boundary_extraordinary, what);
  QMP_EXPECT_EQ(s.valence.boundary_worst, r.boundary_worst, what);
  QMP_EXPECT_NEAR(s.valence.percent_ideal, r.percent_ideal, 1e-12, what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.min, r.sj_min, 1e-12, what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.median, r.sj_median, 1e-12, what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.mean, r.sj_mean, 1e-12, what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.inverted_fraction, r.inverted_fraction, 1e-12, what);
  QMP_EXPECT_NEAR(s.angles.mean, r.angle_mean, 1e-9, what);
  QMP_EXPECT_NEAR(s.angles.stddev, r.angle_stddev, 1e-9, what);
  if(r.quad_only)
  {
    QMP_EXPECT_EQ(s.polychords.count, r.polychords, what);
    QMP_EXPECT_EQ(s.polychords.open, r.open, what);
    QMP_EXPECT_EQ(s.polychords.closed, r.closed, what);
    QMP_EXPECT_EQ(s.polychords.self_intersecting, r.self_intersecting, what);
  }
}

} // namespace qmp_test

#endif // QMP_TEST_MESH_TYPES_H
