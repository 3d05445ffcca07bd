// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Tests of merge_quad_edge() (qeMerge, seed 4.3.1.1):
// - exact combinatorial results on constructed cases: the 4-, 2- and
//   0-triangle cases (interior edge, one end on the boundary, both ends on the
//   boundary), valence-5 ends (torus after a first merge, planar pillowed quad), a user placement, features, Surface_mesh and Polyhedron_3;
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
#include <CGAL/Quad_mesh_processing/merge_quad_edge.h>
#include <CGAL/Quad_mesh_processing/pillow_edge_loop.h>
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
// ---------------------------------------------------------------- exact cases

// a user group placement: the first vertex of the group
struct First_of_group
{
  template <class PM, class VPM>
  typename boost::property_traits<VPM>::value_type
  operator()(const std::array<typename boost::graph_traits<PM>::vertex_descriptor, 3>& g, const PM&, const VPM& vpm) const
  {
    return get(vpm, g[0]);
  }
};

template <class Mesh>
void test_exact()
{
  const std::string M = mesh_name<Mesh>();
  { // 4 triangles: interior edge of a 6x6 grid (unit spacing)
    Mesh m;
    QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = no_features(m);
    const auto h = he(m, 2, 3, 3, 3);
    const QMP::Operation_result r = QMP::merge_quad_edge(h, m, CGAL::parameters::edge_is_constrained_map(ft));
    QMP_EXPECT(r, M << " grid 4-triangle case refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 32u, M << " grid: 36 - 4 faces");
    QMP_EXPECT_EQ(count_vertices(m), 45u, M << " grid: 49 - 4 vertices");
    QMP_EXPECT(valid_quad(m), M << " grid: valid after qeMerge");
    // merged ends stay at (2,3) and (3,3) (centroids of their groups), valence 5;
    // the left and right neighbours lose an edge (valence 3) and move to the
    // centroid of their 3 remaining neighbours.
    QMP_EXPECT_EQ(valence_at(m, 2, 3), 5u, M << " grid: valence of the merged end A");
    QMP_EXPECT_EQ(valence_at(m, 3, 3), 5u, M << " grid: valence of the merged end B");
    QMP_EXPECT_EQ(QOP::valence(vertex_at(m, 2. / 3., 3), m), 3u, M << " grid: relaxed left neighbour");
    QMP_EXPECT_EQ(QOP::valence(vertex_at(m, 4. + 1. / 3., 3), m), 3u, M << " grid: relaxed right neighbour");
  }
  { // 4 triangles on a torus: valence histogram
    Mesh m;
    QMP::make_quad_torus(8, 8, m);
    auto h = *halfedges(m).begin();
    const QMP::Operation_result r = QMP::merge_quad_edge(h, m);
    QMP_EXPECT(r, M << " torus refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 60u, M << " torus: 64 - 4 faces");
    QMP_EXPECT_EQ(count_vertices(m), 60u, M << " torus: 64 - 4 vertices");
    QMP_EXPECT(valid_quad(m), M << " torus: valid");
    const std::map<std::size_t, std::size_t> expect = { { 3, 2 }, { 4, 56 }, { 5, 2 } };
    QMP_EXPECT(valence_histogram(m) == expect, M << " torus: valences {3:2, 4:56, 5:2}");
    QMP_EXPECT_EQ(QMP::check_mesh_validity(m).euler_characteristic, 0, M << " torus: genus kept");
  }
  { // 2 triangles: one end is a border vertex of valence 3 (bottom row of a 4x4 grid)
    Mesh m;
    QMP::make_quad_grid(4, 4, m, 4., 4.);
    const auto h = he(m, 2, 0, 2, 1);
    const QMP::Operation_result r = QMP::merge_quad_edge(h, m);
    QMP_EXPECT(r, M << " grid 2-triangle case refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 13u, M << " grid: 16 - 3 faces");
    QMP_EXPECT_EQ(count_vertices(m), 21u, M << " grid: 25 - 4 vertices");
    QMP_EXPECT(valid_quad(m), M << " grid 2-triangle: valid");
    QMP_EXPECT_EQ(QMP::check_mesh_validity(m).boundary_loops, 1u, M << " one boundary loop");
    QMP_EXPECT_EQ(valence_at(m, 2, 0), 3u, M << " border end: valence 3 (2 border edges + merged edge)");
  }
  { // 0 triangles: a 1x5 strip, both ends on the boundary
    Mesh m;
    QMP::make_quad_grid(1, 5, m, 1., 5.);
    const auto h = he(m, 0, 2, 1, 2);
    const QMP::Operation_result r = QMP::merge_quad_edge(h, m);
    QMP_EXPECT(r, M << " strip 0-triangle case refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 3u, M << " strip: 5 - 2 faces");
    QMP_EXPECT_EQ(count_vertices(m), 8u, M << " strip: 12 - 4 vertices");
    QMP_EXPECT(valid_quad(m), M << " strip: valid");
    const std::map<std::size_t, std::size_t> expect = { { 2, 4 }, { 3, 4 } };
    QMP_EXPECT(valence_histogram(m) == expect, M << " strip: valences {2:4, 3:4}");
  }
  { // valence-5 end: after a first qeMerge on an 8x8 torus, merge every edge around a valence-5 vertex
    auto build = [](Mesh& m) { QMP::make_quad_torus(8, 8, m); QMP::merge_quad_edge(*halfedges(m).begin(), m); };
    Mesh m0;
    build(m0);
    std::size_t vi = 0, target_index = 0, deg = 0;
    for(auto v : vertices(m0))
    {
      if(QOP::valence(v, m0) == 5) { target_index = vi; deg = 5; break; }
      ++vi;
    }
    QMP_EXPECT_EQ(deg, 5u, M << " setup: a valence-5 vertex");
    std::size_t applied = 0;
    for(std::size_t j = 0; j < deg; ++j)
    {
      Mesh m;
      build(m);
      auto v = *std::next(vertices(m).begin(), long(target_index));
      auto h = *std::next(CGAL::halfedges_around_source(v, m).begin(), long(j));
      const std::size_t f0 = count_faces(m), v0 = count_vertices(m);
      const QMP::Operation_result r = QMP::merge_quad_edge(h, m);
      if(r)
      {
        ++applied;
        QMP_EXPECT_EQ(count_faces(m), f0 - 4, M << " valence-5 end: 4 faces fewer");
        QMP_EXPECT_EQ(count_vertices(m), v0 - 4, M << " valence-5 end: 4 vertices fewer");
        QMP_EXPECT(valid_quad(m), M << " valence-5 end: valid");
      }
      else std::cout << M << " valence-5 end, edge " << j << ": " << r << std::endl;
    }
    QMP_EXPECT(applied >= 1, M << " valence-5 end: at least one of the five edges merges (" << applied << ")");
  }
  { // planar valence-5 ends: pillow a quad of a 6x6 grid (its corners get valence 5), then merge each loop edge
    auto build = [](Mesh& m) {
      QMP::make_quad_grid(6, 6, m, 6., 6.);
      auto f = face(he(m, 2, 2, 3, 2), m);
      std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> loop;
      for(auto g : CGAL::halfedges_around_face(halfedge(f, m), m)) loop.push_back(g);
      QMP_EXPECT(QMP::pillow_edge_loop(loop, m), "setup pillow");
    };
    const double ends[4][4] = { { 2, 2, 3, 2 }, { 3, 2, 3, 3 }, { 3, 3, 2, 3 }, { 2, 3, 2, 2 } };
    for(const auto& en : ends)
    {
      Mesh m;
      build(m);
      QMP_EXPECT_EQ(QOP::valence(vertex_at(m, en[0], en[1]), m), 5u, M << " pillowed quad: corner of valence 5");
      const std::size_t f0 = count_faces(m), v0 = count_vertices(m);
      const QMP::Operation_result r = QMP::merge_quad_edge(he(m, en[0], en[1], en[2], en[3]), m);
      QMP_EXPECT(r, M << " valence-5 planar ends refused: " << r);
      QMP_EXPECT_EQ(count_faces(m), f0 - 4, M << " valence-5 planar ends: 4 faces fewer");
      QMP_EXPECT_EQ(count_vertices(m), v0 - 4, M << " valence-5 planar ends: 4 vertices fewer");
      QMP_EXPECT(valid_quad(m), M << " valence-5 planar ends: valid");
    }
  }
  { // user placement: each merged vertex goes to the first vertex of its group (d, resp. g)
    Mesh m;
    QMP::make_quad_grid(6, 6, m, 6., 6.);
    const QMP::Operation_result r = QMP::merge_quad_edge(he(m, 2, 3, 3, 3), m, CGAL::parameters::get_placement(First_of_group()));
    QMP_EXPECT(r, M << " user placement refused: " << r);
    QMP_EXPECT(valid_quad(m), M << " user placement: valid");
    // group {d, a, e} = {(2,4), (2,3), (2,2)} -> (2,4); group {g, b, c} = {(3,2), (3,3), (3,4)} -> (3,2)
    QMP_EXPECT_EQ(QOP::valence(vertex_at(m, 2, 4), m), 5u, M << " user placement: A at d");
    QMP_EXPECT_EQ(QOP::valence(vertex_at(m, 3, 2), m), 5u, M << " user placement: B at g");
  }
  { // feature line y = 4: the merged parallel edge stays constrained, the group ends are pinned
    Mesh m;
    QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = no_features(m);
    for(int i = 0; i < 6; ++i) put(ft, edge(he(m, i, 4, i + 1, 4), m), true);
    const QMP::Operation_result r = QMP::merge_quad_edge(he(m, 2, 3, 3, 3), m, CGAL::parameters::edge_is_constrained_map(ft));
    QMP_EXPECT(r, M << " feature case refused: " << r);
    std::size_t nf = 0;
    for(auto e : edges(m)) if(get(ft, e)) ++nf;
    QMP_EXPECT_EQ(nf, 6u, M << " feature: six constrained edges remain");
    auto ab = halfedge(vertex_at(m, 2, 4), vertex_at(m, 3, 4), m);
    QMP_EXPECT(ab.second && get(ft, edge(ab.first, m)), M << " feature: merged edge pinned at (2,4)-(3,4) and constrained");
    QMP_EXPECT(valid_quad(m), M << " feature: valid");
  }
}

// ---------------------------------------------------------------- refusals

template <class Mesh>
void expect_refusal(Mesh& m, typename boost::graph_traits<Mesh>::halfedge_descriptor h, Status s, const std::string& what,
                    std::set<Status>& seen)
{
  auto ft = no_features(m);
  const auto before = full_state(m, ft);
  const QMP::Operation_result r = QMP::merge_quad_edge(h, m, CGAL::parameters::edge_is_constrained_map(ft));
  QMP_EXPECT(!r && r.status() == s, mesh_name<Mesh>() << " " << what << ": expected " << QMP::to_string(s) << ", got " << r);
  QMP_EXPECT(same_state(full_state(m, ft), before), mesh_name<Mesh>() << " " << what << ": mesh changed by a refusal");
  if(!r) seen.insert(r.status());
}

template <class Mesh, class ECM>
void expect_refusal_ft(Mesh& m, ECM ft, typename boost::graph_traits<Mesh>::halfedge_descriptor h, Status s,
                       const std::string& what, std::set<Status>& seen)
{
  const auto before = full_state(m, ft);
  const QMP::Operation_result r = QMP::merge_quad_edge(h, m, CGAL::parameters::edge_is_constrained_map(ft));
  QMP_EXPECT(!r && r.status() == s, mesh_name<Mesh>() << " " << what << ": expected " << QMP::to_string(s) << ", got " << r);
  QMP_EXPECT(same_state(full_state(m, ft), before), mesh_name<Mesh>() << " " << what << ": mesh changed by a refusal");
  if(!r) seen.insert(r.status());
}

template <class Mesh>
void test_refusals()
{
  std::set<Status> seen;
  { Mesh m; QMP::make_quad_grid(4, 4, m, 4., 4.);
    auto h = he(m, 0, 0, 1, 0); if(!is_border(h, m)) h = opposite(h, m);
    expect_refusal(m, h, Status::invalid_input, "border halfedge", seen); }
  { Mesh m; QMP::make_quad_grid(4, 4, m, 4., 4.);
    auto h = he(m, 2, 2, 3, 3 - 1); (void)h;
    // split the quad above (1,2)-(2,2) into two triangles
    auto g = he(m, 1, 2, 2, 2);
    if(is_border(g, m)) g = opposite(g, m);
    CGAL::Euler::split_face(g, next(next(g, m), m), m);
    expect_refusal(m, he(m, 2, 2, 2, 1), Status::not_quad, "triangle in the region", seen); }
  { Mesh m; QMP::make_quad_cube(2, m);
    // an edge from a cube corner (interior vertex of valence 3)
    typename boost::graph_traits<Mesh>::halfedge_descriptor hc = boost::graph_traits<Mesh>::null_halfedge();
    for(auto v : vertices(m)) if(QOP::valence(v, m) == 3) { hc = opposite(halfedge(v, m), m); break; }
    expect_refusal(m, hc, Status::degenerate, "valence-3 end", seen); }
  { Mesh m; QMP::make_quad_grid(4, 4, m, 4., 4.);
    expect_refusal(m, he(m, 1, 1, 2, 1), Status::boundary, "parallel edge on the border", seen); }
  { Mesh m; QMP::make_quad_grid(4, 4, m, 4., 4.);
    expect_refusal(m, he(m, 1, 1, 1, 2), Status::boundary, "merged vertex on the border, end interior", seen); }
  { Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = no_features(m);
    put(ft, edge(he(m, 2, 3, 2, 4), m), true); // collapsed edge (a, d)
    expect_refusal_ft(m, ft, he(m, 2, 3, 3, 3), Status::feature_violation, "constrained collapsed edge", seen); }
  { Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = no_features(m);
    put(ft, edge(he(m, 2, 3, 1, 3), m), true); // removed one-ring edge (a, q1)
    expect_refusal_ft(m, ft, he(m, 2, 3, 3, 3), Status::feature_violation, "constrained one-ring edge", seen); }
  { Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = no_features(m);
    put(ft, edge(he(m, 2, 3, 3, 3), m), true); put(ft, edge(he(m, 2, 4, 3, 4), m), true);
    expect_refusal_ft(m, ft, he(m, 2, 3, 3, 3), Status::feature_violation, "two constrained parallel edges", seen); }
  { // inversion: pull the group vertex e far across the grid, the centroid lands beyond the left neighbours
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto v = vertex_at(m, 2, 2);
    put(CGAL::vertex_point, m, v, Point_3(-3.5, 2.2, 0.));
    expect_refusal(m, he(m, 2, 3, 3, 3), Status::inversion, "centroid placement inverts a quad", seen); }
  // topology_change: search small closed meshes for a merge that fails the Link condition
  {
    bool found = false;
    for(std::size_t u = 3; u <= 5 && !found; ++u)
      for(std::size_t v = 3; v <= 5 && !found; ++v)
      {
        Mesh m; QMP::make_quad_torus(u, v, m);
        std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> hs(halfedges(m).begin(), halfedges(m).end());
        for(auto h : hs)
        {
          auto ft = no_features(m);
          const auto before = full_state(m, ft);
          const QMP::Operation_result r = QMP::merge_quad_edge(h, m, CGAL::parameters::edge_is_constrained_map(ft));
          if(r) break; // mesh changed; next torus
          QMP_EXPECT(same_state(full_state(m, ft), before), mesh_name<Mesh>() << " torus scan: mesh changed by a refusal");
          if(r.status() == Status::topology_change)
          {
            found = true;
            seen.insert(r.status());
            std::cout << mesh_name<Mesh>() << ": topology_change on torus " << u << "x" << v << ": " << r << std::endl;
            break;
          }
        }
      }
    QMP_EXPECT(found, mesh_name<Mesh>() << ": no topology_change refusal found on the small tori");
  }
  for(Status s : { Status::invalid_input, Status::not_quad, Status::degenerate, Status::boundary, Status::feature_violation,
                   Status::inversion, Status::topology_change })
    QMP_EXPECT(seen.count(s), mesh_name<Mesh>() << ": refusal " << QMP::to_string(s) << " never triggered");
  std::cout << mesh_name<Mesh>() << ": merge_quad_edge refusal reasons triggered: " << seen.size() << std::endl;
}

// ---------------------------------------------------------------- random

std::size_t& qe_feature_crossing_attempts() { static std::size_t n = 0; return n; }
std::size_t& qe_feature_crossings_applied() { static std::size_t n = 0; return n; }
std::size_t& qe_feature_edges_contracted() { static std::size_t n = 0; return n; }

template <class Mesh>
void attempt_merge(World<Mesh>& w, std::mt19937& rng)
{
  auto fl = w.face_list();
  auto f = fl[rng() % fl.size()];
  auto h = halfedge(f, w.m);
  for(unsigned k = rng() % 4; k > 0; --k) h = next(h, w.m);
  const auto before = full_state(w.m, w.ft);
  const std::string sig = feature_signature(w.m, w.ft) + " " + feature_curves_signature(w.m, w.ft);
  const std::size_t f0 = count_faces(w.m), v0 = count_vertices(w.m);
  // collapsed feature edges (a, d), (a, e), (b, c), (b, g): contracted if the merge applies (seed 4.2.4.6)
  std::size_t collapsed_features = 0;
  if(!is_border(h, w.m) && !is_border(opposite(h, w.m), w.m))
    for(auto k : { prev(h, w.m), next(h, w.m), next(opposite(h, w.m), w.m), prev(opposite(h, w.m), w.m) })
      collapsed_features += get(w.ft, edge(k, w.m)) ? 1 : 0;
  const QMP::Operation_result r = QMP::merge_quad_edge(h, w.m, CGAL::parameters::edge_is_constrained_map(w.ft));
  record<Mesh>("merge_quad_edge", r);
  const std::string what = w.name + " merge_quad_edge";
  if(collapsed_features > 0) ++qe_feature_crossing_attempts();
  if(r)
  {
    if(collapsed_features > 0) { ++qe_feature_crossings_applied(); qe_feature_edges_contracted() += collapsed_features; }
    const std::size_t df = f0 - count_faces(w.m);
    QMP_CHECK(df >= 2 && df <= 4, what << ": " << df << " faces removed");
    QMP_CHECK(v0 - count_vertices(w.m) == 4, what << ": vertices removed " << (v0 - count_vertices(w.m)));
    check_applied_invariants(w, sig, what, true);
  }
  else QMP_CHECK(same_state(full_state(w.m, w.ft), before), what << ": refused (" << r << ") but the mesh changed");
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
    const std::size_t applied0 = stats()["merge_quad_edge"].applied, crossings0 = qe_feature_crossings_applied();
    for(std::size_t k = 0; k < per_case; ++k)
    {
      if(count_faces(wp->m) * 2 < wp->initial_faces || count_faces(wp->m) < 12)
      {
        wp.reset(new World<Mesh>());
        init_world(*wp, cs[ci].make, cs[ci].features, name);
      }
      attempt_merge(*wp, rng);
    }
    if(cs[ci].large)
      std::cout << name << ": " << per_case << " attempts, applied " << stats()["merge_quad_edge"].applied - applied0
                << ", contracting feature edges " << qe_feature_crossings_applied() - crossings0 << std::endl;
  }
}

void print_stats(std::size_t attempts)
{
  print_operator_stats(attempts, 26, [] {
    std::cout << "merges contracting feature edges: attempted " << qe_feature_crossing_attempts() << ", applied "
              << qe_feature_crossings_applied() << ", feature edges contracted " << qe_feature_edges_contracted() << std::endl;
  });
}

int main(int argc, char** argv)
{
  const std::size_t attempts = argc > 1 ? std::size_t(std::strtoul(argv[1], nullptr, 10)) : 20000;
  test_exact<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_exact<Polyhedron>());
  test_refusals<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_refusals<Polyhedron>());
  run<SM>(surface_mesh_share(attempts), 4242u);
  QMP_ALSO_ON_POLYHEDRON(run<Polyhedron>(attempts - surface_mesh_share(attempts), 4242u));
  print_stats(attempts);
  return report("test_operators_qemerge");
}
