// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Tests of rotate_quad_edge() (edge rotation in a quad mesh):
// - exact results on a 4x4 grid: counts unchanged, the valences of the four
//   vertices involved, the relaxed positions of the old ends, the descriptor of
//   the rotated edge; the rotation back restores every valence (two valence-3
//   and two valence-5 vertices become regular); Surface_mesh and Polyhedron_3;
// - every refusal reason triggered, with the mesh unchanged;
// - a randomized property test (fixed seeds) on the generated meshes of the
//   operator harness (genus 0, 1, 2, with boundary, with features): after each
//   application the counts are unchanged, the two ends lost one edge and the
//   two new ends gained one, the mesh is a valid quad-only manifold with the same
//   topology and feature graph, and every quad passes the exact corner test;
//   after each refusal the mesh is identical.
//
// argv[1]: number of random attempts (default 3000).

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/rotate_quad_edge.h>
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
#include "operator_test_harness.h"

typedef QMP::Rotation_direction Dir;

template <class Mesh>
void test_exact()
{
  const std::string M = mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_grid(4, 4, m, 4., 4.);
  const std::map<std::size_t, std::size_t> grid_valences = { { 2, 4 }, { 3, 12 }, { 4, 9 } };
  QMP_EXPECT(valence_histogram(m) == grid_valences, M << " grid: valences {2:4, 3:12, 4:9}");
  auto ft = no_features(m);
  // h = (2,1) -> (2,2); face(h) = (2,1) (2,2) (1,2) (1,1), face(opposite(h)) = (2,2) (2,1) (3,1) (3,2)
  const auto h = he(m, 2, 1, 2, 2);
  const auto e = edge(h, m);
  const auto a = vertex_at(m, 2, 1), b = vertex_at(m, 2, 2), c = vertex_at(m, 1, 2), ee = vertex_at(m, 3, 1);
  const QMP::Operation_result r = QMP::rotate_quad_edge(h, Dir::counterclockwise, m, CGAL::parameters::edge_is_constrained_map(ft));
  QMP_EXPECT(r, M << " grid: counterclockwise rotation refused: " << r);
  QMP_EXPECT_EQ(count_vertices(m), 25u, M << " grid: vertices unchanged");
  QMP_EXPECT_EQ(count_edges(m), 40u, M << " grid: edges unchanged");
  QMP_EXPECT_EQ(count_faces(m), 16u, M << " grid: faces unchanged");
  QMP_EXPECT(valid_quad(m), M << " grid: valid after the rotation: " << QMP::check_mesh_validity(m).first_problem());
  // the edge keeps its descriptor and now joins (3,1) -> (1,2)
  QMP_EXPECT(edge(h, m) == e, M << " grid: the edge keeps its descriptor");
  QMP_EXPECT(source(h, m) == ee && target(h, m) == c, M << " grid: h now goes from (3,1) to (1,2)");
  QMP_EXPECT_EQ(QOP::valence(a, m), 3u, M << " grid: old end (2,1) lost an edge");
  QMP_EXPECT_EQ(QOP::valence(b, m), 3u, M << " grid: old end (2,2) lost an edge");
  QMP_EXPECT_EQ(QOP::valence(c, m), 5u, M << " grid: new end (1,2) gained an edge");
  QMP_EXPECT_EQ(QOP::valence(ee, m), 5u, M << " grid: new end (3,1) gained an edge");
  const std::map<std::size_t, std::size_t> rotated = { { 2, 4 }, { 3, 14 }, { 4, 5 }, { 5, 2 } };
  QMP_EXPECT(valence_histogram(m) == rotated, M << " grid: valences {2:4, 3:14, 4:5, 5:2}");
  // the old ends moved to the centroids of their remaining neighbours
  const auto pa = get(CGAL::vertex_point, m, a), pb = get(CGAL::vertex_point, m, b);
  QMP_EXPECT(std::abs(pa.x() - 2.) < 1e-12 && std::abs(pa.y() - 2. / 3.) < 1e-12 && pa.z() == 0., M << " grid: (2,1) -> (2, 2/3)");
  QMP_EXPECT(std::abs(pb.x() - 2.) < 1e-12 && std::abs(pb.y() - 7. / 3.) < 1e-12 && pb.z() == 0., M << " grid: (2,2) -> (2, 7/3)");
  for(auto f : faces(m))
  {
    std::array<double, 3> n;
    QMP_EXPECT(QOP::quad_reference_normal(corners(f, m), n) && QOP::quad_corners_positive(corners(f, m), n, Kernel()),
               M << " grid: every quad positive after the rotation");
  }
  // the rotation back (clockwise) restores the connectivity: the two valence-3 and the two
  // valence-5 vertices become regular
  const QMP::Operation_result r2 = QMP::rotate_quad_edge(h, Dir::clockwise, m, CGAL::parameters::edge_is_constrained_map(ft));
  QMP_EXPECT(r2, M << " grid: clockwise rotation back refused: " << r2);
  QMP_EXPECT(valence_histogram(m) == grid_valences, M << " grid: rotation back restores {2:4, 3:12, 4:9}");
  QMP_EXPECT(halfedge(a, b, m).second, M << " grid: (2,1)-(2,2) is an edge again");
  QMP_EXPECT(valid_quad(m), M << " grid: valid after the rotation back");

  { // 8x8 torus: counts and valence histogram after one rotation
    Mesh t;
    QMP::make_quad_torus(8, 8, t);
    const QMP::Operation_result rt = QMP::rotate_quad_edge(*halfedges(t).begin(), Dir::clockwise, t);
    QMP_EXPECT(rt, M << " torus: rotation refused: " << rt);
    QMP_EXPECT_EQ(count_vertices(t), 64u, M << " torus: vertices");
    QMP_EXPECT_EQ(count_edges(t), 128u, M << " torus: edges");
    QMP_EXPECT_EQ(count_faces(t), 64u, M << " torus: faces");
    const std::map<std::size_t, std::size_t> expect = { { 3, 2 }, { 4, 60 }, { 5, 2 } };
    QMP_EXPECT(valence_histogram(t) == expect, M << " torus: valences {3:2, 4:60, 5:2}");
    QMP_EXPECT_EQ(QMP::check_mesh_validity(t).euler_characteristic, 0, M << " torus: genus kept");
  }
}

template <class Mesh, class ECM>
void expect_refusal(Mesh& m, ECM ft, typename boost::graph_traits<Mesh>::halfedge_descriptor h, Dir d, Status s,
                    const std::string& what)
{
  const auto before = full_state(m, ft);
  const QMP::Operation_result r = QMP::rotate_quad_edge(h, d, m, CGAL::parameters::edge_is_constrained_map(ft));
  QMP_EXPECT(!r && r.status() == s, mesh_name<Mesh>() << " " << what << ": expected " << s << ", got " << r);
  QMP_EXPECT(same_state(full_state(m, ft), before), mesh_name<Mesh>() << " " << what << ": mesh changed by a refusal");
}

template <class Mesh>
void test_refusals()
{
  typedef boost::graph_traits<Mesh> GTr;
  {
    Mesh m;
    QMP::make_quad_grid(4, 4, m, 4., 4.);
    auto ft = no_features(m);
    expect_refusal(m, ft, GTr::null_halfedge(), Dir::clockwise, Status::invalid_input, "null halfedge");
    expect_refusal(m, ft, he(m, 0, 0, 1, 0), Dir::clockwise, Status::boundary, "border edge");
    put(ft, edge(he(m, 2, 1, 2, 2), m), true);
    expect_refusal(m, ft, he(m, 2, 1, 2, 2), Dir::counterclockwise, Status::feature_violation, "feature edge");
    put(ft, edge(he(m, 2, 1, 2, 2), m), false);
    // (2,2) on a feature edge cannot move: it would be a flat corner of a new quad
    put(ft, edge(he(m, 2, 2, 2, 3), m), true);
    put(ft, edge(he(m, 2, 1, 2, 0), m), true);
    expect_refusal(m, ft, he(m, 2, 1, 2, 2), Dir::counterclockwise, Status::inversion, "fixed ends, flat corners");
    put(ft, edge(he(m, 2, 2, 2, 3), m), false);
    put(ft, edge(he(m, 2, 1, 2, 0), m), false);
    // an interior end of valence 3 would become a doublet
    QMP_EXPECT(QMP::rotate_quad_edge(he(m, 2, 1, 2, 2), Dir::counterclockwise, m), "setup rotation");
    const auto a = vertex_at(m, 2, 2. / 3.);
    const auto down = halfedge(a, vertex_at(m, 2, 0), m);
    QMP_EXPECT(down.second, "setup: edge (2,2/3)-(2,0)");
    expect_refusal(m, ft, down.first, Dir::clockwise, Status::degenerate, "end of valence 3");
  }
  { // a triangle next to the edge
    Mesh m;
    QMP::make_quad_grid(3, 3, m, 3., 3.);
    auto ft = no_features(m);
    const auto h = he(m, 1, 1, 1, 2);
    const auto g = next(next(opposite(h, m), m), m); // a diagonal of the right quad
    CGAL::Euler::split_face(opposite(h, m), g, m);
    expect_refusal(m, ft, h, Dir::clockwise, Status::not_quad, "triangle on one side");
  }
  { // scan every edge of small closed meshes: each remaining reason occurs, the mesh never changes on a refusal
    std::map<Status, std::size_t> seen;
    for(int which = 0; which < 3; ++which)
    {
      Mesh m;
      if(which == 0) QMP::make_quad_cube(1, m);
      else if(which == 1) QMP::make_quad_cube(2, m);
      else QMP::make_quad_torus(3, 3, m);
      auto ft = no_features(m);
      for(auto h : halfedges(m))
        for(Dir d : { Dir::clockwise, Dir::counterclockwise })
        {
          const auto before = full_state(m, ft);
          Mesh copy = m;
          const QMP::Operation_result r = QMP::rotate_quad_edge(h, d, copy);
          if(r) continue;
          ++seen[r.status()];
          const QMP::Operation_result r2 = QMP::rotate_quad_edge(h, d, m, CGAL::parameters::edge_is_constrained_map(ft));
          QMP_EXPECT(!r2 && r2.status() == r.status(), "same refusal on the copy and the original");
          QMP_EXPECT(same_state(full_state(m, ft), before), mesh_name<Mesh>() << " scan: mesh changed by a refusal");
        }
    }
    QMP_EXPECT(seen[Status::degenerate] > 0, mesh_name<Mesh>() << " scan: degenerate (valence-3 ends of the cube)");
    QMP_EXPECT(seen[Status::inversion] > 0, mesh_name<Mesh>() << " scan: inversion");
  }
}

// ---------------------------------------------------------------- random

template <class Mesh>
void attempt_rotation(World<Mesh>& w, std::mt19937& rng)
{
  auto fl = w.face_list();
  auto f = fl[rng() % fl.size()];
  auto h = halfedge(f, w.m);
  for(unsigned k = rng() % 4; k > 0; --k) h = next(h, w.m);
  const Dir d = (rng() % 2) ? Dir::clockwise : Dir::counterclockwise;
  const auto before = full_state(w.m, w.ft);
  const std::string sig = feature_signature(w.m, w.ft) + " " + feature_curves_signature(w.m, w.ft);
  const std::size_t f0 = count_faces(w.m), v0 = count_vertices(w.m), e0 = count_edges(w.m);
  // the four vertices whose valence changes
  typename boost::graph_traits<Mesh>::vertex_descriptor lose[2], win[2];
  std::size_t vl[2] = { 0, 0 }, vw[2] = { 0, 0 };
  const bool interior = !is_border(h, w.m) && !is_border(opposite(h, w.m), w.m);
  if(interior)
  {
    const auto h2 = opposite(h, w.m);
    lose[0] = target(h, w.m);
    lose[1] = source(h, w.m);
    win[0] = d == Dir::counterclockwise ? target(next(h, w.m), w.m) : source(prev(h2, w.m), w.m);
    win[1] = d == Dir::counterclockwise ? target(next(h2, w.m), w.m) : source(prev(h, w.m), w.m);
    for(int i = 0; i < 2; ++i) { vl[i] = QOP::valence(lose[i], w.m); vw[i] = QOP::valence(win[i], w.m); }
  }
  const QMP::Operation_result r = QMP::rotate_quad_edge(h, d, w.m, CGAL::parameters::edge_is_constrained_map(w.ft));
  record<Mesh>("rotate_quad_edge", r);
  const std::string what = w.name + " rotate_quad_edge";
  if(r)
  {
    QMP_CHECK(interior, what << ": a border edge was rotated");
    QMP_CHECK(count_faces(w.m) == f0 && count_vertices(w.m) == v0 && count_edges(w.m) == e0, what << ": counts changed");
    for(int i = 0; i < 2; ++i)
    {
      QMP_CHECK(QOP::valence(lose[i], w.m) + 1 == vl[i], what << ": an old end did not lose exactly one edge");
      QMP_CHECK(QOP::valence(win[i], w.m) == vw[i] + 1, what << ": a new end did not gain exactly one edge");
    }
    QMP_CHECK(halfedge(win[0], win[1], w.m).second, what << ": the new diagonal is not an edge");
    QMP_CHECK(!halfedge(lose[0], lose[1], w.m).second, what << ": the old edge is still there");
    check_applied_invariants(w, sig, what, true);
  }
  else QMP_CHECK(same_state(full_state(w.m, w.ft), before), what << ": refused (" << r << ") but the mesh changed");
}

template <class Mesh>
void run(std::size_t attempts, unsigned seed)
{
  std::vector<Mesh_case<Mesh>> cs;
  for(const auto& c : cases<Mesh>())
    if(!c.large) cs.push_back(c); // the generated meshes only: each check is O(mesh)
  for(std::size_t ci = 0; ci < cs.size(); ++ci)
  {
    std::mt19937 rng(seed + unsigned(ci) * 7919u);
    std::unique_ptr<World<Mesh>> wp(new World<Mesh>());
    const std::string name = std::string(mesh_name<Mesh>()) + " " + cs[ci].name;
    init_world(*wp, cs[ci].make, cs[ci].features, name);
    const std::size_t per_case = attempts / cs.size() + (ci < attempts % cs.size() ? 1 : 0);
    for(std::size_t k = 0; k < per_case; ++k)
    {
      if(k % 200 == 199) // a fresh mesh now and then: rotations accumulate high valences
      {
        wp.reset(new World<Mesh>());
        init_world(*wp, cs[ci].make, cs[ci].features, name);
      }
      attempt_rotation(*wp, rng);
    }
  }
}

int main(int argc, char** argv)
{
  const std::size_t attempts = argc > 1 ? std::size_t(std::strtoul(argv[1], nullptr, 10)) : 3000;
  test_exact<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_exact<Polyhedron>());
  test_refusals<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_refusals<Polyhedron>());
  run<SM>(surface_mesh_share(attempts), 1717u);
  QMP_ALSO_ON_POLYHEDRON(run<Polyhedron>(attempts - surface_mesh_share(attempts), 1717u));
  print_operator_stats(attempts, 20);
  // the random walk reaches every refusal reason that the constructed cases do not isolate
  // (e.g. topology_change: the new diagonal is already an edge)
  for(const char* reason : { "boundary", "degenerate", "feature_violation", "inversion", "topology_change" })
    QMP_EXPECT(stats()["rotate_quad_edge"].refusals[reason] > 0, "random: no refusal for " << reason);
  return report("test_operators_rotate");
}
