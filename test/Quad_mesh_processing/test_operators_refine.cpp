// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Tests of split_polychord() (seed 6.1.2) and pillow_edge_loop() (seed 6.1.1):
// - exact combinatorial results on constructed cases: n x n cubes, tori in
//   both directions, an open grid strip, the self-intersecting polychord of
//   the cube with one diagonal merge, closed loops on the cube and the torus,
//   an open boundary-to-boundary path, features, Surface_mesh and Polyhedron_3;
// - every refusal reason triggered at least once, with the mesh unchanged;
// - a randomized property test (fixed seeds) on 14 generated meshes of genus
//   0, 1, 2 and with boundary, plus the linear quad splits of CGAL's
//   fandisk.off (sharp edges as features) and elephant.off when
//   QMP_CGAL_DATA_DIR points to CGAL's data set (attempts / 500 each): after each application the mesh is a valid
//   quad-only manifold with unchanged topology and feature-graph topology and
//   every quad passes the exact corner test against its own normal; after
//   each refusal the mesh is identical.
//
// argv[1]: number of random attempts (default 20000).

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/split_polychord.h>
#include <CGAL/Quad_mesh_processing/pillow_edge_loop.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
#include "operator_test_harness.h"


// Invariants after an applied operation (new faces have no previous reference:
// every quad must pass the exact corner test against its own normal).


template <class Mesh>
typename boost::graph_traits<Mesh>::vertex_descriptor vertex_at3(const Mesh& m, double x, double y, double z)
{
  return vertex_at(m, x, y, z);
}

template <class Mesh>
typename boost::graph_traits<Mesh>::vertex_descriptor nth_vertex(const Mesh& m, std::size_t i)
{
  return *std::next(vertices(m).begin(), long(i));
}

template <class Mesh>
std::map<std::array<double, 3>, std::size_t> valences_by_position(const Mesh& m)
{
  std::map<std::array<double, 3>, std::size_t> r;
  for(auto v : vertices(m))
  {
    const auto p = get(CGAL::vertex_point, m, v);
    r[{ p.x(), p.y(), p.z() }] = QOP::valence(v, m);
  }
  return r;
}

// every old vertex keeps its valence
template <class Mesh>
bool old_valences_kept(const Mesh& m, const std::map<std::array<double, 3>, std::size_t>& before)
{
  const auto after = valences_by_position(m);
  for(const auto& b : before)
  {
    auto it = after.find(b.first);
    if(it == after.end() || it->second != b.second) return false;
  }
  return true;
}

// ---------------------------------------------------------------- split_polychord, exact

template <class Mesh>
void test_split_exact()
{
  const std::string M = mesh_name<Mesh>();
  for(std::size_t n : { 1u, 2u, 3u })
  { // n x n cube: the polychord has 4n quads and 4n crossed edges
    Mesh m;
    QMP::make_quad_cube(n, m);
    const auto val0 = valences_by_position(m);
    const std::size_t f0 = count_faces(m), v0 = count_vertices(m);
    const QMP::Operation_result r = QMP::split_polychord(*halfedges(m).begin(), m);
    QMP_EXPECT(r, M << " cube " << n << ": refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), f0 + 4 * n, M << " cube " << n << ": +4n quads");
    QMP_EXPECT_EQ(count_vertices(m), v0 + 4 * n, M << " cube " << n << ": +4n vertices");
    QMP_EXPECT(valid_quad(m), M << " cube " << n << ": valid");
    QMP_EXPECT(old_valences_kept(m, val0), M << " cube " << n << ": old valences kept");
    QMP_EXPECT_EQ(QMP::check_mesh_validity(m).euler_characteristic, 2, M << " cube: genus 0");
  }
  { // u x v torus: both directions
    for(int dir = 0; dir < 2; ++dir)
    {
      Mesh m;
      QMP::make_quad_torus(10, 6, m);
      auto h = halfedge(nth_vertex(m, 0), dir == 0 ? nth_vertex(m, 1) : nth_vertex(m, 6), m);
      QMP_EXPECT(h.second, M << " torus: edge");
      const std::size_t len = QMP::polychord(h.first, m).faces.size();
      const QMP::Operation_result r = QMP::split_polychord(h.first, m);
      QMP_EXPECT(r, M << " torus: refused: " << r);
      QMP_EXPECT(len == 10 || len == 6, M << " torus: polychord length " << len);
      QMP_EXPECT_EQ(count_faces(m), 60u + len, M << " torus: + length quads");
      QMP_EXPECT_EQ(count_vertices(m), 60u + len, M << " torus: + length vertices");
      QMP_EXPECT(valid_quad(m), M << " torus: valid");
      QMP_EXPECT_EQ(QMP::check_mesh_validity(m).euler_characteristic, 0, M << " torus: genus 1");
    }
  }
  { // open grid: the polychord of a vertical interior edge is a horizontal strip of 5 quads, 6 crossed edges
    Mesh m;
    QMP::make_quad_grid(5, 4, m, 5., 4.);
    auto ft = no_features(m);
    put(ft, edge(he(m, 2, 1, 2, 2), m), true);
    put(ft, edge(he(m, 0, 1, 0, 2), m), true); // a border edge
    const auto val0 = valences_by_position(m);
    const QMP::Operation_result r = QMP::split_polychord(he(m, 2, 1, 2, 2), m, CGAL::parameters::edge_is_constrained_map(ft));
    QMP_EXPECT(r, M << " grid: refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 25u, M << " grid: 20 + 5 quads");
    QMP_EXPECT_EQ(count_vertices(m), 36u, M << " grid: 30 + 6 vertices");
    QMP_EXPECT(valid_quad(m), M << " grid: valid");
    QMP_EXPECT(old_valences_kept(m, val0), M << " grid: old valences kept");
    QMP_EXPECT_EQ(QMP::check_mesh_validity(m).boundary_loops, 1u, M << " grid: one boundary loop");
    std::size_t nf = 0;
    for(auto e : edges(m)) if(get(ft, e)) ++nf;
    QMP_EXPECT_EQ(nf, 4u, M << " grid: both halves of the two split constrained edges stay constrained");
    QMP_EXPECT(get(ft, edge(he(m, 2, 1, 2, 1.5), m)) && get(ft, edge(he(m, 2, 1.5, 2, 2), m)), M << " grid: halves marked");
    QMP_EXPECT_EQ(QOP::valence(vertex_at(m, 2, 1.5), m), 4u, M << " grid: new interior vertex has valence 4");
    QMP_EXPECT_EQ(QOP::valence(vertex_at(m, 0, 1.5), m), 3u, M << " grid: new border vertex has valence 3");
  }
  { // self-intersecting polychord: cube 2 with one quMerge at a corner (14 traversals, one quad twice)
    Mesh m;
    QMP::make_quad_cube(2, m);
    typename boost::graph_traits<Mesh>::halfedge_descriptor hc = boost::graph_traits<Mesh>::null_halfedge();
    for(auto v : vertices(m)) if(QOP::valence(v, m) == 3) { hc = halfedge(v, m); break; }
    if(is_border(hc, m)) hc = opposite(hc, m);
    hc = next(hc, m); // source is the corner
    QMP_EXPECT(QMP::collapse_diagonal(hc, m), M << " setup quMerge at a cube corner");
    QMP_EXPECT_EQ(count_faces(m), 23u, M << " setup: 23 quads");
    std::vector<QMP::Polychord<Mesh>> pcs;
    QMP::polychords(m, std::back_inserter(pcs));
    const QMP::Polychord<Mesh>* si = nullptr;
    for(const auto& p : pcs) if(p.is_self_intersecting) si = &p;
    QMP_EXPECT(si != nullptr && si->faces.size() == 14u && si->halfedges.size() == 14u, M << " setup: self-intersecting polychord of 14");
    if(si)
    {
      const auto val0 = valences_by_position(m);
      const QMP::Operation_result r = QMP::split_polychord(si->halfedges[0], m);
      QMP_EXPECT(r, M << " self-intersecting: refused: " << r);
      // 14 traversals, 1 quad crossed twice: +15 faces (12 quads -> 24, 1 -> 4), +15 vertices (14 edges + 1 centre)
      QMP_EXPECT_EQ(count_faces(m), 23u + 15u, M << " self-intersecting: +15 faces");
      QMP_EXPECT_EQ(count_vertices(m), 25u + 15u, M << " self-intersecting: +15 vertices");
      QMP_EXPECT(valid_quad(m), M << " self-intersecting: valid");
      QMP_EXPECT(old_valences_kept(m, val0), M << " self-intersecting: old valences kept");
      QMP_EXPECT_EQ(QMP::check_mesh_validity(m).euler_characteristic, 2, M << " self-intersecting: genus 0");
    }
  }
}

// ---------------------------------------------------------------- pillow_edge_loop, exact

// the closed loop of the cube [0,3]^3 at height z (oriented with +z on the left... either way)
template <class Mesh>
std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> cube_ring(const Mesh& m, double z, bool up)
{
  std::vector<std::array<double, 2>> pts;
  for(int i = 0; i < 3; ++i) pts.push_back({ double(i), 0. });
  for(int i = 0; i < 3; ++i) pts.push_back({ 3., double(i) });
  for(int i = 3; i > 0; --i) pts.push_back({ double(i), 3. });
  for(int i = 3; i > 0; --i) pts.push_back({ 0., double(i) });
  std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> r;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const auto& a = pts[i];
    const auto& b = pts[(i + 1) % pts.size()];
    auto h = halfedge(vertex_at(m, a[0], a[1], z), vertex_at(m, b[0], b[1], z), m);
    QMP_EXPECT(h.second, "cube ring edge");
    r.push_back(h.first);
  }
  if(!up)
  {
    std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> s;
    for(auto it = r.rbegin(); it != r.rend(); ++it) s.push_back(opposite(*it, m));
    r.swap(s);
  }
  return r;
}

template <class Mesh>
void test_pillow_exact()
{
  const std::string M = mesh_name<Mesh>();
  for(bool up : { true, false })
  { // cube 3: equator loop of 12 edges
    Mesh m;
    QMP::make_quad_cube(3, m, 3.);
    auto ft = no_features(m);
    const auto loop = cube_ring(m, 1., up);
    for(auto h : loop) put(ft, edge(h, m), true);
    const std::string sig = feature_signature(m, ft);
    const QMP::Operation_result r = QMP::pillow_edge_loop(loop, m, CGAL::parameters::edge_is_constrained_map(ft));
    QMP_EXPECT(r, M << " cube pillow: refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 54u + 12u, M << " cube pillow: +12 quads");
    QMP_EXPECT_EQ(count_vertices(m), 56u + 12u, M << " cube pillow: +12 vertices");
    QMP_EXPECT(valid_quad(m), M << " cube pillow: valid");
    QMP_EXPECT_EQ(QMP::check_mesh_validity(m).euler_characteristic, 2, M << " cube pillow: genus 0");
    QMP_EXPECT(feature_signature(m, ft) == sig, M << " cube pillow: feature loop kept");
    std::size_t nf = 0;
    for(auto e : edges(m)) if(get(ft, e)) ++nf;
    QMP_EXPECT_EQ(nf, 12u, M << " cube pillow: 12 constrained edges");
    // the new polychord runs along the loop: 12 quads
    auto ring = cube_ring(m, 1., true);
    for(auto h : ring) QMP_EXPECT(get(ft, edge(h, m)), M << " cube pillow: old loop still constrained");
  }
  { // torus: meridian (v edges) and longitude (u edges)
    for(int dir = 0; dir < 2; ++dir)
    {
      Mesh m;
      QMP::make_quad_torus(10, 6, m);
      std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> loop;
      const std::size_t len = dir == 0 ? 6 : 10;
      for(std::size_t t = 0; t < len; ++t)
      {
        const std::size_t a = dir == 0 ? t : t * 6, b = dir == 0 ? (t + 1) % 6 : ((t + 1) % 10) * 6;
        auto h = halfedge(nth_vertex(m, a), nth_vertex(m, b), m);
        QMP_EXPECT(h.second, M << " torus loop edge");
        loop.push_back(h.first);
      }
      const QMP::Operation_result r = QMP::pillow_edge_loop(loop, m);
      QMP_EXPECT(r, M << " torus pillow: refused: " << r);
      QMP_EXPECT_EQ(count_faces(m), 60u + len, M << " torus pillow: + loop-length quads");
      QMP_EXPECT_EQ(count_vertices(m), 60u + len, M << " torus pillow: + loop-length vertices");
      QMP_EXPECT(valid_quad(m), M << " torus pillow: valid");
      QMP_EXPECT_EQ(QMP::check_mesh_validity(m).euler_characteristic, 0, M << " torus pillow: genus 1");
      QMP_EXPECT_EQ(QMP::polychord(next(loop[0], m), m).faces.size(), len, M << " torus pillow: the new polychord runs along the loop");
    }
  }
  { // open grid path x = 2 from the bottom to the top border
    Mesh m;
    QMP::make_quad_grid(4, 4, m, 4., 4.);
    std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> path;
    for(int j = 0; j < 4; ++j) path.push_back(he(m, 2, j, 2, j + 1));
    const QMP::Operation_result r = QMP::pillow_edge_loop(path, m);
    QMP_EXPECT(r, M << " grid pillow: refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 20u, M << " grid pillow: 16 + 4 quads");
    QMP_EXPECT_EQ(count_vertices(m), 30u, M << " grid pillow: 25 + 5 vertices");
    QMP_EXPECT(valid_quad(m), M << " grid pillow: valid");
    QMP_EXPECT_EQ(QMP::check_mesh_validity(m).boundary_loops, 1u, M << " grid pillow: one boundary loop");
    QMP_EXPECT_EQ(QMP::polychord(next(path[0], m), m).faces.size(), 4u, M << " grid pillow: new polychord of 4 quads along the path");
    vertex_at(m, 1.75, 0.); // the border end slid a quarter of the inside border edge
    vertex_at(m, 1.75, 4.);
  }
  { // loop around one quad, both sides
    for(int side = 0; side < 2; ++side)
    {
      Mesh m;
      QMP::make_quad_grid(4, 4, m, 4., 4.);
      auto f = face(he(m, 1, 1, 2, 1), m);
      std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> loop;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) loop.push_back(h);
      if(side == 1)
      {
        std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> s;
        for(auto it = loop.rbegin(); it != loop.rend(); ++it) s.push_back(opposite(*it, m));
        loop.swap(s);
      }
      const QMP::Operation_result r = QMP::pillow_edge_loop(loop, m);
      QMP_EXPECT(r, M << " quad pillow side " << side << ": refused: " << r);
      QMP_EXPECT_EQ(count_faces(m), 20u, M << " quad pillow: +4 quads");
      QMP_EXPECT_EQ(count_vertices(m), 29u, M << " quad pillow: +4 vertices");
      QMP_EXPECT(valid_quad(m), M << " quad pillow: valid");
    }
  }
}

// ---------------------------------------------------------------- refusals

template <class Mesh, class F>
void expect_refusal(Mesh& m, const F& op, Status s, const std::string& what, std::set<Status>& seen)
{
  auto ft = get(CGAL::dynamic_edge_property_t<bool>(), m);
  for(auto e : edges(m)) put(ft, e, false);
  expect_refusal_ft(m, ft, op, s, what, seen);
}

template <class Mesh, class ECM, class F>
void expect_refusal_ft(Mesh& m, ECM ft, const F& op, Status s, const std::string& what, std::set<Status>& seen)
{
  const auto before = full_state(m, ft);
  const QMP::Operation_result r = op(m, ft);
  QMP_EXPECT(!r && r.status() == s, mesh_name<Mesh>() << " " << what << ": expected " << QMP::to_string(s) << ", got " << r);
  QMP_EXPECT(same_state(full_state(m, ft), before), mesh_name<Mesh>() << " " << what << ": mesh changed by a refusal");
  if(!r) seen.insert(r.status());
}

template <class Mesh>
void test_refusals()
{
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  const std::string M = mesh_name<Mesh>();
  std::set<Status> split_seen, pillow_seen;
  auto split = [](halfedge_descriptor h) {
    return [h](Mesh& m, auto ft) { return QMP::split_polychord(h, m, CGAL::parameters::edge_is_constrained_map(ft)); };
  };
  auto pillow = [](std::vector<halfedge_descriptor> p) {
    return [p](Mesh& m, auto ft) { return QMP::pillow_edge_loop(p, m, CGAL::parameters::edge_is_constrained_map(ft)); };
  };
  // split_polychord
  { Mesh m; QMP::make_quad_grid(3, 3, m, 3., 3.);
    expect_refusal(m, split(boost::graph_traits<Mesh>::null_halfedge()), Status::invalid_input, "split: null halfedge", split_seen); }
  { Mesh m; QMP::make_quad_grid(3, 3, m, 3., 3.);
    auto g = he(m, 1, 1, 2, 1);
    CGAL::Euler::split_face(g, next(next(g, m), m), m); // a triangle pair on the polychord of (1,0)-(1,1)... the strip above
    expect_refusal(m, split(he(m, 0, 1, 0, 2)), Status::not_quad, "split: triangle on the polychord", split_seen); }
  { Mesh m; QMP::make_quad_grid(1, 1, m, 1., 1.);
    put(CGAL::vertex_point, m, vertex_at(m, 1, 1), Point_3(0.3, 0.3, 0.));
    expect_refusal(m, split(he(m, 0, 0, 1, 0)), Status::inversion, "split: dart-shaped quad", split_seen); }
  // pillow_edge_loop
  { Mesh m; QMP::make_quad_grid(4, 4, m, 4., 4.);
    expect_refusal(m, pillow({}), Status::invalid_input, "pillow: empty path", pillow_seen);
    expect_refusal(m, pillow({ he(m, 2, 0, 2, 1), he(m, 2, 2, 2, 3) }), Status::invalid_input, "pillow: not consecutive", pillow_seen);
    expect_refusal(m, pillow({ he(m, 2, 1, 2, 2), he(m, 2, 2, 2, 3) }), Status::invalid_input, "pillow: open path not ending on the border", pillow_seen);
    expect_refusal(m, pillow({ he(m, 1, 1, 2, 1), he(m, 2, 1, 2, 2), he(m, 2, 2, 1, 2), he(m, 1, 2, 1, 1), he(m, 1, 1, 1, 0) }),
                   Status::invalid_input, "pillow: not simple", pillow_seen);
    expect_refusal(m, pillow({ he(m, 0, 0, 1, 0) }), Status::boundary, "pillow: border edge", pillow_seen);
  }
  { Mesh m; QMP::make_quad_grid(4, 4, m, 4., 4.);
    auto g = he(m, 1, 3, 1, 2);
    CGAL::Euler::split_face(g, next(next(g, m), m), m);
    std::vector<halfedge_descriptor> path;
    for(int j = 0; j < 4; ++j) path.push_back(he(m, 2, j, 2, j + 1));
    expect_refusal(m, pillow(path), Status::not_quad, "pillow: triangle inside", pillow_seen); }
  { Mesh m; QMP::make_quad_grid(4, 4, m, 4., 4.);
    auto ft = no_features(m);
    put(ft, edge(he(m, 1, 2, 2, 2), m), true); // inside at (2,2)
    put(ft, edge(he(m, 2, 2, 3, 2), m), true); // outside at (2,2)
    std::vector<halfedge_descriptor> path;
    for(int j = 0; j < 4; ++j) path.push_back(he(m, 2, j, 2, j + 1));
    expect_refusal_ft(m, ft, pillow(path), Status::feature_violation, "pillow: feature crossing the path", pillow_seen); }
  { Mesh m; QMP::make_quad_grid(4, 4, m, 4., 4.);
    put(CGAL::vertex_point, m, vertex_at(m, 1, 2), Point_3(1.95, 2., 0.));
    std::vector<halfedge_descriptor> path;
    for(int j = 0; j < 4; ++j) path.push_back(he(m, 2, j, 2, j + 1));
    expect_refusal(m, pillow(path), Status::inversion, "pillow: copy lands beyond a flattened inside quad", pillow_seen); }
  for(Status s : { Status::invalid_input, Status::not_quad, Status::inversion })
    QMP_EXPECT(split_seen.count(s), M << ": split_polychord refusal " << QMP::to_string(s) << " never triggered");
  for(Status s : { Status::invalid_input, Status::boundary, Status::not_quad, Status::feature_violation, Status::inversion })
    QMP_EXPECT(pillow_seen.count(s), M << ": pillow_edge_loop refusal " << QMP::to_string(s) << " never triggered");
  std::cout << M << ": split_polychord refusal reasons triggered: " << split_seen.size()
            << ", pillow_edge_loop: " << pillow_seen.size() << std::endl;
}

// ---------------------------------------------------------------- random

template <class Mesh>
void finish_attempt(World<Mesh>& w, const std::string& op, const QMP::Operation_result& r,
                    const std::pair<Soup, std::vector<std::pair<std::size_t, std::size_t>>>& before, const std::string& sig,
                    std::size_t f0, std::size_t v0, long df_expected, long dv_expected)
{
  record<Mesh>(op, r);
  const std::string what = w.name + " " + op;
  if(r)
  {
    const long df = long(count_faces(w.m)) - long(f0), dv = long(count_vertices(w.m)) - long(v0);
    QMP_CHECK(df_expected < 0 || df == df_expected, what << ": " << df << " faces added, expected " << df_expected);
    QMP_CHECK(dv_expected < 0 || dv == dv_expected, what << ": " << dv << " vertices added, expected " << dv_expected);
    check_applied_invariants(w, sig, what, false);
  }
  else QMP_CHECK(same_state(full_state(w.m, w.ft), before), what << ": refused (" << r << ") but the mesh changed");
}

template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor random_halfedge(World<Mesh>& w, std::mt19937& rng)
{
  auto fl = w.face_list();
  auto h = halfedge(fl[rng() % fl.size()], w.m);
  for(unsigned k = rng() % 4; k > 0; --k) h = next(h, w.m);
  return h;
}

template <class Mesh>
void attempt_split(World<Mesh>& w, std::mt19937& rng)
{
  const auto h = random_halfedge(w, rng);
  const auto before = full_state(w.m, w.ft);
  const std::string sig = feature_signature(w.m, w.ft);
  const QMP::Polychord<Mesh> pc = QMP::polychord(h, w.m);
  std::set<typename boost::graph_traits<Mesh>::face_descriptor> distinct(pc.faces.begin(), pc.faces.end());
  const long s = long(pc.faces.size()) - long(distinct.size());
  const std::size_t f0 = count_faces(w.m), v0 = count_vertices(w.m);
  const QMP::Operation_result r = QMP::split_polychord(h, w.m, CGAL::parameters::edge_is_constrained_map(w.ft));
  finish_attempt(w, "split_polychord", r, before, sig, f0, v0, long(pc.faces.size()) + s, long(pc.halfedges.size()) + s);
}

// A random path: the boundary of a face, the link of a vertex, or a side of a polychord, in either orientation.
template <class Mesh>
void attempt_pillow(World<Mesh>& w, std::mt19937& rng)
{
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  const auto h = random_halfedge(w, rng);
  std::vector<halfedge_descriptor> path;
  const unsigned kind = rng() % 3;
  if(kind == 0)
    for(auto g : CGAL::halfedges_around_face(h, w.m)) path.push_back(g);
  else if(kind == 1)
  { // link of target(h), star inside: face(g) = (source(g), v, x, y) gives x -> y -> source(g)
    const auto v = target(h, w.m);
    bool ok = !QOP::is_border_vertex(v, w.m);
    halfedge_descriptor g = h;
    for(std::size_t i = 0; ok && i < 1000; ++i)
    {
      const halfedge_descriptor n1 = next(g, w.m), n2 = next(n1, w.m), n3 = next(n2, w.m);
      path.push_back(n2);
      path.push_back(n3);
      g = prev(opposite(g, w.m), w.m);
      if(g == h) break;
    }
    if(!ok) path.clear();
  }
  else
  {
    const QMP::Polychord<Mesh> pc = QMP::polychord(h, w.m);
    for(std::size_t i = 0; i < pc.faces.size(); ++i) path.push_back(next(pc.halfedges[i], w.m));
  }
  if(!path.empty() && rng() % 2)
  {
    std::vector<halfedge_descriptor> s;
    for(auto it = path.rbegin(); it != path.rend(); ++it) s.push_back(opposite(*it, w.m));
    path.swap(s);
  }
  const bool closed = !path.empty() && target(path.back(), w.m) == source(path.front(), w.m);
  const auto before = full_state(w.m, w.ft);
  const std::string sig = feature_signature(w.m, w.ft);
  const std::size_t f0 = count_faces(w.m), v0 = count_vertices(w.m);
  const QMP::Operation_result r = QMP::pillow_edge_loop(path, w.m, CGAL::parameters::edge_is_constrained_map(w.ft));
  finish_attempt(w, std::string("pillow_edge_loop") + (kind == 0 ? " (face)" : kind == 1 ? " (vertex link)" : " (polychord side)"),
                 r, before, sig, f0, v0, long(path.size()), long(path.size()) + (closed ? 0 : 1));
}

template <class Mesh>
void run(std::size_t attempts, unsigned seed)
{
  const auto cs = cases<Mesh>();
  // large (real) meshes get attempts / 500 each, the generated ones share the rest
  std::size_t nl = 0;
  for(const auto& c : cs) nl += c.large ? 1 : 0;
  const std::size_t large_share = attempts / 500, rest = attempts - nl * large_share, ns = cs.size() - nl;
  std::size_t si = 0;
  for(std::size_t ci = 0; ci < cs.size(); ++ci)
  {
    std::mt19937 rng(seed + unsigned(ci) * 7919u);
    std::unique_ptr<World<Mesh>> wp(new World<Mesh>());
    const std::string name = std::string(mesh_name<Mesh>()) + " " + cs[ci].name;
    init_world(*wp, cs[ci].make, cs[ci].features, name);
    const std::size_t per_case = cs[ci].large ? large_share : rest / ns + (si < rest % ns ? 1 : 0);
    if(!cs[ci].large) ++si;
    for(std::size_t k = 0; k < per_case; ++k)
    {
      if(count_faces(wp->m) > 3 * wp->initial_faces + 200)
      {
        wp.reset(new World<Mesh>());
        init_world(*wp, cs[ci].make, cs[ci].features, name);
      }
      if(rng() % 5 < 2) attempt_split(*wp, rng);
      else attempt_pillow(*wp, rng);
    }
  }
}

void print_stats(std::size_t attempts) { print_operator_stats(attempts, 36); }

int main(int argc, char** argv)
{
  const std::size_t attempts = argc > 1 ? std::size_t(std::strtoul(argv[1], nullptr, 10)) : 20000;
  test_split_exact<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_split_exact<Polyhedron>());
  test_pillow_exact<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_pillow_exact<Polyhedron>());
  test_refusals<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_refusals<Polyhedron>());
  run<SM>(surface_mesh_share(attempts), 777u);
  QMP_ALSO_ON_POLYHEDRON(run<Polyhedron>(attempts - surface_mesh_share(attempts), 777u));
  print_stats(attempts);
  return report("test_operators_refine");
}
