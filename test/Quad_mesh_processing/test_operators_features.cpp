// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Exact tests of the deleting operators on feature curves (seed 4.2.4.6), on
// self-intersecting polychords (seed 4.2.4.4) and of the vertex placement
// policy (Centroid_placement, QEM_placement, user functors), on Surface_mesh
// and Polyhedron_3:
// - a polychord crossing a straight feature line is collapsed: counts,
//   valences, feature edges and the feature curves (same end corners) exact;
//   the same for merge_quad_edge across a feature line;
// - crossings that would merge a corner with another feature vertex, merge two
//   curves or make a feature loop vanish are refused with the mesh unchanged;
// - the self-intersecting polychord of the 2x2-per-face cube after one
//   diagonal collapse is collapsed: exact counts and valences;
// - QEM placement: on a plane the result stays on the plane, along a cube
//   edge on the edge, at a cube corner on the corner, the quadrics of merged
//   vertices are summed; a user functor is used by all three operators.

#include "test_mesh_types.h"
#include "test_fixtures.h"

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/collapse_polychord.h>
#include <CGAL/Quad_mesh_processing/merge_quad_edge.h>
#include <CGAL/Quad_mesh_processing/vertex_placement.h>
#include <CGAL/Quad_mesh_processing/Quad_quadrics.h>
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/polychords.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
#include "operator_test_harness.h"

namespace {

template <class Mesh>
typename boost::graph_traits<Mesh>::vertex_descriptor find_vertex(const Mesh& m, double x, double y, double z = 0.)
{
  for(auto v : vertices(m))
  {
    const Point_3 p = get(CGAL::vertex_point, m, v);
    if(std::fabs(p.x() - x) < 1e-12 && std::fabs(p.y() - y) < 1e-12 && std::fabs(p.z() - z) < 1e-12) return v;
  }
  return boost::graph_traits<Mesh>::null_vertex();
}

template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor hedge(const Mesh& m, double x0, double y0, double x1, double y1)
{
  const auto u = find_vertex(m, x0, y0), v = find_vertex(m, x1, y1);
  QMP_EXPECT(u != boost::graph_traits<Mesh>::null_vertex() && v != boost::graph_traits<Mesh>::null_vertex(),
             "no vertex at (" << x0 << "," << y0 << ") or (" << x1 << "," << y1 << ")");
  const auto r = halfedge(u, v, m);
  QMP_EXPECT(r.second, "no halfedge (" << x0 << "," << y0 << ")->(" << x1 << "," << y1 << ")");
  return r.first;
}

template <class Mesh>
typename boost::property_map<Mesh, CGAL::dynamic_edge_property_t<bool>>::type feature_map(Mesh& m)
{
  auto ft = get(CGAL::dynamic_edge_property_t<bool>(), m);
  for(auto e : edges(m)) put(ft, e, false);
  return ft;
}

template <class Mesh, class ECM>
std::size_t feature_count(const Mesh& m, const ECM& ecm)
{
  std::size_t n = 0;
  for(auto e : edges(m)) n += get(ecm, e) ? 1 : 0;
  return n;
}

template <class Mesh, class ECM>
std::size_t feature_valence_at(const Mesh& m, const ECM& ecm, double x, double y, double z = 0.)
{
  const auto v = find_vertex(m, x, y, z);
  QMP_EXPECT(v != boost::graph_traits<Mesh>::null_vertex(), "no vertex at (" << x << "," << y << "," << z << ")");
  if(v == boost::graph_traits<Mesh>::null_vertex()) return 0;
  std::size_t n = 0;
  for(auto h : CGAL::halfedges_around_target(v, m)) n += get(ecm, edge(h, m)) ? 1 : 0;
  return n;
}

template <class Mesh>
std::map<std::size_t, std::size_t> valences(const Mesh& m)
{
  std::map<std::size_t, std::size_t> h;
  for(auto v : vertices(m)) ++h[QOP::valence(v, m)];
  return h;
}

std::string str(const std::map<std::size_t, std::size_t>& h)
{
  std::ostringstream os;
  for(const auto& x : h) os << x.first << ":" << x.second << " ";
  return os.str();
}

template <class Mesh>
void expect_valid(const Mesh& m, long euler, const std::string& what)
{
  const QMP::Mesh_validity mv = QMP::check_mesh_validity(m);
  QMP_EXPECT(mv.is_valid_quad_mesh(), what << ": invalid mesh: " << mv.first_problem());
  QMP_EXPECT_EQ(mv.euler_characteristic, euler, what << ": Euler characteristic");
}

template <class Mesh, class ECM, class Op>
void expect_feature_refusal(Mesh& m, const ECM& ecm, const Op& op, const std::string& what)
{
  const auto before = full_state(m, ecm);
  const QMP::Operation_result r = op();
  QMP_EXPECT(!r, what << ": expected a feature_violation refusal, but it was applied");
  QMP_EXPECT_EQ(std::string(QMP::to_string(r.status())), std::string("feature_violation"), what << " (" << r << ")");
  QMP_EXPECT(same_state(full_state(m, ecm), before), what << ": the refused operation changed the mesh");
}

template <class Mesh>
QMP::Polychord<Mesh> self_intersecting_polychord(const Mesh& m)
{
  std::vector<QMP::Polychord<Mesh>> pcs;
  QMP::polychords(m, std::back_inserter(pcs));
  for(const auto& p : pcs)
    if(p.is_self_intersecting) return p;
  QMP_EXPECT(false, "no self-intersecting polychord");
  return QMP::Polychord<Mesh>();
}

// ------------------------------------------------------------------ feature crossings

template <class Mesh>
void test_polychord_crossing_a_feature_line()
{
  const std::string T = std::string(mesh_name<Mesh>()) + " polychord across a feature line";
  Mesh m;
  QMP::make_quad_grid(6, 6, m, 6., 6.);
  auto ft = feature_map(m);
  for(int i = 0; i < 6; ++i) put(ft, edge(hedge(m, i, 3, i + 1, 3), m), true); // the line y = 3
  const std::string curves0 = feature_curves_signature(m, ft);
  QMP_EXPECT_EQ(count_faces(m), 36u, T);
  QMP_EXPECT_EQ(count_vertices(m), 49u, T);
  QMP_EXPECT_EQ(str(valences(m)), std::string("2:4 3:20 4:25 "), T << ": valences before");
  // the column x in [2, 3] crosses the line at the feature edge (2,3)-(3,3)
  const QMP::Operation_result r =
      QMP::collapse_polychord(hedge(m, 2, 3, 3, 3), m, CGAL::parameters::edge_is_constrained_map(ft));
  QMP_EXPECT(r, T << ": refused: " << r);
  QMP_EXPECT_EQ(count_faces(m), 30u, T << ": 36 - 6 quads");
  QMP_EXPECT_EQ(count_vertices(m), 42u, T << ": 49 - 7 vertices");
  QMP_EXPECT_EQ(str(valences(m)), std::string("2:4 3:18 4:20 "), T << ": valences after (a 5 x 6 grid)");
  expect_valid(m, 1, T);
  // the curve lost one edge, kept its end corners (0,3) and (6,3); the merged
  // feature vertex sits at the midpoint of the contracted feature edge
  QMP_EXPECT_EQ(feature_count(m, ft), 5u, T << ": feature edges");
  QMP_EXPECT_EQ(feature_curves_signature(m, ft), curves0, T << ": feature curves");
  QMP_EXPECT_EQ(feature_valence_at(m, ft, 2.5, 3), 2u, T << ": merged feature vertex on the line");
  for(double x0 : { 0., 4., 5. }) QMP_EXPECT(get(ft, edge(hedge(m, x0, 3, x0 + 1, 3), m)), T << ": edge at x=" << x0 << " still a feature");
  QMP_EXPECT(get(ft, edge(hedge(m, 1, 3, 2.5, 3), m)), T << ": edge to the merged vertex is a feature");
  QMP_EXPECT(get(ft, edge(hedge(m, 2.5, 3, 4, 3), m)), T << ": edge from the merged vertex is a feature");
  QMP_EXPECT(find_vertex(m, 2., 3.) == boost::graph_traits<Mesh>::null_vertex(), T << ": (2,3) merged");
  QMP_EXPECT(find_vertex(m, 2.5, 0.) != boost::graph_traits<Mesh>::null_vertex(), T << ": other groups at the midpoint");
}

template <class Mesh>
void test_merge_quad_edge_crossing_a_feature_line()
{
  const std::string T = std::string(mesh_name<Mesh>()) + " merge_quad_edge across a feature line";
  Mesh m;
  QMP::make_quad_grid(6, 6, m, 6., 6.);
  auto ft = feature_map(m);
  for(int j = 0; j < 6; ++j) put(ft, edge(hedge(m, 2, j, 2, j + 1), m), true); // the line x = 2
  const std::string curves0 = feature_curves_signature(m, ft);
  // merging the quads of (2,3)-(3,3) contracts the feature edges (2,2)-(2,3)-(2,4) into (2,3)
  const QMP::Operation_result r = QMP::merge_quad_edge(hedge(m, 2, 3, 3, 3), m, CGAL::parameters::edge_is_constrained_map(ft));
  QMP_EXPECT(r, T << ": refused: " << r);
  QMP_EXPECT_EQ(count_faces(m), 32u, T << ": 36 - 4 quads");
  QMP_EXPECT_EQ(count_vertices(m), 45u, T << ": 49 - 4 vertices");
  expect_valid(m, 1, T);
  QMP_EXPECT_EQ(feature_count(m, ft), 4u, T << ": 6 - 2 feature edges");
  QMP_EXPECT_EQ(feature_curves_signature(m, ft), curves0, T << ": feature curves");
  QMP_EXPECT_EQ(feature_valence_at(m, ft, 2, 3), 2u, T << ": the middle vertex of the contracted path stays on the line");
  QMP_EXPECT(get(ft, edge(hedge(m, 2, 1, 2, 3), m)) && get(ft, edge(hedge(m, 2, 3, 2, 5), m)), T << ": the new feature edges");
}

template <class Mesh>
void test_refused_crossings()
{
  const std::string M = mesh_name<Mesh>();
  auto np_of = [](const auto& ft) { return CGAL::parameters::edge_is_constrained_map(ft); };
  { // a one-edge curve: its two corners would merge (the curve would vanish)
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = feature_map(m);
    put(ft, edge(hedge(m, 2, 3, 3, 3), m), true);
    expect_feature_refusal(m, ft, [&] { return QMP::collapse_polychord(hedge(m, 2, 3, 3, 3), m, np_of(ft)); },
                           M + " polychord: one-edge curve would vanish");
  }
  { // a two-edge curve (2,3)-(3,3)-(4,3): its corner (2,3) would merge with (3,3)
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = feature_map(m);
    put(ft, edge(hedge(m, 2, 3, 3, 3), m), true);
    put(ft, edge(hedge(m, 3, 3, 4, 3), m), true);
    expect_feature_refusal(m, ft, [&] { return QMP::collapse_polychord(hedge(m, 2, 3, 3, 3), m, np_of(ft)); },
                           M + " polychord: corner merged with a curve vertex");
  }
  { // two parallel curves x = 2 and x = 3 along the column: they would merge
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = feature_map(m);
    for(int j = 0; j < 6; ++j) { put(ft, edge(hedge(m, 2, j, 2, j + 1), m), true); put(ft, edge(hedge(m, 3, j, 3, j + 1), m), true); }
    expect_feature_refusal(m, ft, [&] { return QMP::collapse_polychord(hedge(m, 2, 3, 3, 3), m, np_of(ft)); },
                           M + " polychord: two curves would merge");
  }
  { // a feature loop around the quad where the polychord crosses itself: all its edges are crossed
    Mesh m; make_self_intersecting_cube(m);
    auto ft = feature_map(m);
    const auto pc = self_intersecting_polychord(m);
    std::set<typename boost::graph_traits<Mesh>::face_descriptor> seen;
    typename boost::graph_traits<Mesh>::face_descriptor twice = boost::graph_traits<Mesh>::null_face();
    for(auto f : pc.faces) if(!seen.insert(f).second) twice = f;
    for(auto h : CGAL::halfedges_around_face(halfedge(twice, m), m)) put(ft, edge(h, m), true);
    QMP_EXPECT_EQ(feature_curves_signature(m, ft), std::string("corners{} curves{} loops 1"), M << " one feature loop");
    expect_feature_refusal(m, ft, [&] { return QMP::collapse_polychord(pc.halfedges[0], m, np_of(ft)); },
                           M + " polychord: a feature loop would vanish");
  }
  { // merge_quad_edge: the curve (2,2)-(2,3)-(2,4) would collapse with its two corners
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = feature_map(m);
    put(ft, edge(hedge(m, 2, 2, 2, 3), m), true);
    put(ft, edge(hedge(m, 2, 3, 2, 4), m), true);
    expect_feature_refusal(m, ft, [&] { return QMP::merge_quad_edge(hedge(m, 2, 3, 3, 3), m, np_of(ft)); },
                           M + " merge_quad_edge: corners merged");
  }
  { // merge_quad_edge: the curves x = 2 (below (2,3)) and y = 4 (left of (2,4)) would join at the merged vertex
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = feature_map(m);
    put(ft, edge(hedge(m, 2, 2, 2, 1), m), true);
    put(ft, edge(hedge(m, 2, 1, 2, 0), m), true);
    put(ft, edge(hedge(m, 2, 4, 1, 4), m), true);
    put(ft, edge(hedge(m, 1, 4, 0, 4), m), true);
    expect_feature_refusal(m, ft, [&] { return QMP::merge_quad_edge(hedge(m, 2, 3, 3, 3), m, np_of(ft)); },
                           M + " merge_quad_edge: two curves would join");
  }
  { // collapse_diagonal: two feature vertices of one curve that are not joined by an edge
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    auto ft = feature_map(m);
    put(ft, edge(hedge(m, 2, 2, 3, 2), m), true);
    put(ft, edge(hedge(m, 3, 2, 3, 3), m), true); // the curve (2,2)-(3,2)-(3,3) turns at (3,2)
    // merging (2,2) with (3,3) across the quad would fold the curve onto itself
    auto h = hedge(m, 2, 2, 3, 2);
    if(is_border(h, m) || QOP::face_corners(h, m)[2] != find_vertex(m, 3, 3)) h = hedge(m, 2, 2, 2, 3);
    expect_feature_refusal(m, ft, [&] { return QMP::collapse_diagonal(h, m, np_of(ft)); }, M + " collapse_diagonal: curve folded");
  }
}

// ------------------------------------------------------------------ self-intersecting polychord

template <class Mesh>
void test_self_intersecting_polychord()
{
  const std::string T = std::string(mesh_name<Mesh>()) + " self-intersecting polychord";
  Mesh m;
  make_self_intersecting_cube(m);
  QMP_EXPECT_EQ(count_faces(m), 23u, T);
  QMP_EXPECT_EQ(count_vertices(m), 25u, T);
  QMP_EXPECT_EQ(str(valences(m)), std::string("3:9 4:15 5:1 "), T << ": valences before (the merged vertex has valence 3 + 4 - 2)");
  const auto pc = self_intersecting_polychord(m);
  QMP_EXPECT_EQ(pc.faces.size(), 14u, T << ": 14 crossings");
  QMP_EXPECT_EQ(pc.halfedges.size(), 14u, T << ": 14 crossed edges");
  QMP_EXPECT_EQ(std::set<typename boost::graph_traits<Mesh>::face_descriptor>(pc.faces.begin(), pc.faces.end()).size(), 13u,
                T << ": 13 distinct quads");
  auto ft = feature_map(m);
  const QMP::Operation_result r = QMP::collapse_polychord(pc.halfedges[0], m, CGAL::parameters::edge_is_constrained_map(ft));
  QMP_EXPECT(r, T << ": refused: " << r);
  // The polychord is the union of the two rings of the cube that crossed in the
  // merged quad: collapsing it removes both, i.e. both 2-layer directions of the
  // 2 x 2 x 2 cube become 1 layer: the result is the 2 x 1 x 1 box (10 quads,
  // 12 vertices, its 8 corners of valence 3 and the 4 middle vertices of valence 4).
  QMP_EXPECT_EQ(count_faces(m), 10u, T << ": 23 - 13 quads");
  QMP_EXPECT_EQ(count_vertices(m), 12u, T << ": vertices after");
  QMP_EXPECT_EQ(str(valences(m)), std::string("3:8 4:4 "), T << ": valences after");
  expect_valid(m, 2, T);
}

// ------------------------------------------------------------------ placement

template <class Mesh>
Point_3 point_of(const Mesh& m, typename boost::graph_traits<Mesh>::vertex_descriptor v) { return get(CGAL::vertex_point, m, v); }

// QEM on a plane: z = x / 2 - y / 4 (exact in binary), grid perturbed inside the plane.
template <class Mesh>
void test_qem_on_a_plane()
{
  const std::string T = std::string(mesh_name<Mesh>()) + " QEM on a plane";
  auto on_plane = [](const Point_3& p) { return std::fabs(p.z() - (0.5 * p.x() - 0.25 * p.y())); };
  for(int variant = 0; variant < 2; ++variant)
  {
    Mesh m;
    QMP::make_quad_grid(6, 6, m, 6., 6.);
    for(auto v : vertices(m))
    {
      Point_3 p = point_of(m, v);
      if(p.x() == 3. && p.y() == 3.) p = Point_3(3.3, 2.8, 0.);
      put(CGAL::vertex_point, m, v, Point_3(p.x(), p.y(), 0.5 * p.x() - 0.25 * p.y()));
    }
    QMP::Quad_quadrics<Mesh> quadrics(m);
    const bool project = (variant == 1);
    const QMP::QEM_placement<Mesh> qem(quadrics, project);
    // full-rank system at a border corner: the plane and the two border planes meet at the corner
    const auto c0 = find_vertex(m, 0, 0, 0), c1 = find_vertex(m, 1, 0, 0.5);
    const Point_3 pc = qem(std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>{ c0, c1 }, m, get(CGAL::vertex_point, m));
    QMP_EXPECT(std::sqrt(CGAL::squared_distance(pc, Point_3(0, 0, 0))) < 1e-12, T << ": border corner group goes to the corner, got " << pc);
    // an interior group: rank-1 system (one plane)
    const auto a = find_vertex(m, 2, 2, 0.5), c = find_vertex(m, 3.3, 2.8, 0.95);
    QMP_EXPECT(a != boost::graph_traits<Mesh>::null_vertex() && c != boost::graph_traits<Mesh>::null_vertex(), T);
    const QMP::Quadric sum = quadrics[a] + quadrics[c];
    auto h = halfedge(a, m);
    for(auto g : CGAL::halfedges_around_target(a, m))
      if(!is_border(g, m) && target(next(g, m), m) != c && target(next(next(g, m), m), m) == c) h = next(g, m);
    QMP_EXPECT(source(h, m) == a && target(next(h, m), m) == c, T << ": the diagonal (2,2)-(3.3,2.8)");
    const Point_3 mid = CGAL::midpoint(point_of(m, a), point_of(m, c));
    const QMP::Operation_result r = QMP::collapse_diagonal(h, m, CGAL::parameters::get_placement(qem));
    QMP_EXPECT(r, T << ": refused: " << r);
    typename boost::graph_traits<Mesh>::vertex_descriptor v = boost::graph_traits<Mesh>::null_vertex();
    for(auto w : vertices(m))
      if(w == a || w == c) v = w;
    QMP_EXPECT(v != boost::graph_traits<Mesh>::null_vertex(), T << ": merged vertex");
    const Point_3 p = point_of(m, v);
    QMP_EXPECT(on_plane(p) < 1e-12, T << ": the placement " << p << " is on the plane (off by " << on_plane(p) << ")");
    if(!project) QMP_EXPECT(p == mid, T << ": singular system, midpoint fallback: " << p << " vs " << mid);
    else QMP_EXPECT(std::sqrt(CGAL::squared_distance(p, mid)) < 1e-12, T << ": the midpoint is already on the minimizing plane");
    // the quadric of the merged vertex is the sum of the two
    QMP_EXPECT((quadrics[v].A() - sum.A()).norm() == 0. && (quadrics[v].b() - sum.b()).norm() == 0. && quadrics[v].c() == sum.c(),
               T << ": the quadric of the merged vertex is the sum of the merged quadrics");
    expect_valid(m, 1, T);
  }
}

// QEM on the surface of a cube (no feature map): along a cube edge, with the
// projection of singular systems, the merged groups of merge_quad_edge stay on
// the edge; the default (centroid fallback) leaves it. A group at a cube corner
// has a full-rank quadric whose minimizer is the corner.
template <class Mesh>
void test_qem_on_a_cube()
{
  const std::string T = std::string(mesh_name<Mesh>()) + " QEM on a cube";
  auto on_edge_line = [](const Point_3& p) { // distance to the cube edge y = 0, z = 0
    return std::sqrt(p.y() * p.y() + p.z() * p.z());
  };
  for(int variant = 0; variant < 2; ++variant)
  {
    Mesh m;
    QMP::make_quad_cube(8, m);
    QMP::Quad_quadrics<Mesh> quadrics(m);
    const QMP::QEM_placement<Mesh> qem(quadrics, variant == 1);
    if(variant == 0)
    {
      const auto corner = find_vertex(m, 0, 0, 0), next_on_edge = find_vertex(m, 0.125, 0, 0);
      const Point_3 p = qem(std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>{ corner, next_on_edge }, m,
                            get(CGAL::vertex_point, m));
      QMP_EXPECT(std::sqrt(CGAL::squared_distance(p, Point_3(0, 0, 0))) < 1e-12, T << ": corner group at the corner, got " << p);
    }
    // the edge (0.5,0,0)-(0.75,0,0) of the cube edge y = z = 0; its quads lie on the faces y = 0 and z = 0
    const auto h = hedge(m, 0.5, 0, 0.625, 0);
    const QMP::Operation_result r = QMP::merge_quad_edge(h, m, CGAL::parameters::get_placement(qem));
    QMP_EXPECT(r, T << ": refused: " << r);
    expect_valid(m, 2, T);
    QMP_EXPECT_EQ(count_faces(m), 380u, T << ": 384 - 4 quads");
    const auto A = find_vertex(m, 0.5, 0, 0), B = find_vertex(m, 0.625, 0, 0);
    if(variant == 1)
    {
      // the groups {(0.5,0.125,0), (0.5,0,0), (0.5,0,0.125)} project back onto the edge at x = 0.5
      QMP_EXPECT(A != boost::graph_traits<Mesh>::null_vertex() && B != boost::graph_traits<Mesh>::null_vertex(),
                 T << ": merged vertices stay on the cube edge (projected QEM)");
    }
    else
    {
      // centroid fallback: (0.5, 1/24, 1/24), off the edge
      QMP_EXPECT(A == boost::graph_traits<Mesh>::null_vertex(), T << ": the centroid fallback leaves the edge");
      bool found = false;
      for(auto v : vertices(m))
      {
        const Point_3 p = point_of(m, v);
        if(std::fabs(p.x() - 0.5) < 1e-12 && std::fabs(on_edge_line(p) - std::sqrt(2.) / 24.) < 1e-12) found = true;
      }
      QMP_EXPECT(found, T << ": the centroid of the group is used when the system is singular");
    }
  }
}

// QEM_placement keeps the quadrics up to date in collapse_polychord (every merged
// class, border classes included) and merge_quad_edge (both groups).
template <class Mesh>
void test_qem_quadric_updates()
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  const std::string T = std::string(mesh_name<Mesh>()) + " QEM quadric updates";
  auto same = [](const QMP::Quadric& a, const QMP::Quadric& b) {
    return (a.A() - b.A()).norm() <= 1e-12 * (1. + a.A().norm()) && (a.b() - b.b()).norm() <= 1e-12 * (1. + a.b().norm()) &&
           std::fabs(a.c() - b.c()) <= 1e-12 * (1. + std::fabs(a.c()));
  };
  { // the column x in [2, 3] of a bent 6 x 6 grid (z = (x - 3)^2 / 8): 7 pairs {(2,y), (3,y)}
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    for(auto v : vertices(m)) { const Point_3 p = point_of(m, v); put(CGAL::vertex_point, m, v, Point_3(p.x(), p.y(), (p.x() - 3) * (p.x() - 3) / 8.)); }
    QMP::Quad_quadrics<Mesh> quadrics(m);
    const QMP::QEM_placement<Mesh> qem(quadrics);
    std::vector<QMP::Quadric> sums;
    std::vector<std::pair<vertex_descriptor, vertex_descriptor>> pairs;
    for(int y = 0; y <= 6; ++y)
    {
      const auto u = find_vertex(m, 2, y, 0.125), w = find_vertex(m, 3, y, 0.);
      pairs.emplace_back(u, w);
      sums.push_back(quadrics[u] + quadrics[w]);
    }
    const auto h3 = halfedge(pairs[3].first, pairs[3].second, m);
    QMP_EXPECT(h3.second, T << ": the edge (2,3)-(3,3)");
    const QMP::Operation_result r = QMP::collapse_polychord(h3.first, m, CGAL::parameters::get_placement(qem));
    QMP_EXPECT(r, T << ": collapse_polychord refused: " << r);
    std::size_t checked = 0;
    for(std::size_t i = 0; i < pairs.size(); ++i)
      for(auto v : vertices(m))
        if(v == pairs[i].first || v == pairs[i].second)
        {
          QMP_EXPECT(same(quadrics[v], sums[i]), T << ": quadric of the merged pair " << i);
          ++checked;
        }
    QMP_EXPECT_EQ(checked, 7u, T << ": one survivor per pair");
  }
  { // merge_quad_edge: groups {d, a, e} -> a and {g, b, c} -> b
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    QMP::Quad_quadrics<Mesh> quadrics(m);
    const QMP::QEM_placement<Mesh> qem(quadrics);
    const auto a = find_vertex(m, 2, 3), b = find_vertex(m, 3, 3);
    const QMP::Quadric qa = quadrics[find_vertex(m, 2, 2)] + quadrics[a] + quadrics[find_vertex(m, 2, 4)];
    const QMP::Quadric qb = quadrics[find_vertex(m, 3, 2)] + quadrics[b] + quadrics[find_vertex(m, 3, 4)];
    const QMP::Operation_result r = QMP::merge_quad_edge(hedge(m, 2, 3, 3, 3), m, CGAL::parameters::get_placement(qem));
    QMP_EXPECT(r, T << ": merge_quad_edge refused: " << r);
    QMP_EXPECT(same(quadrics[a], qa) && same(quadrics[b], qb), T << ": quadrics of the two merged groups");
  }
}

// A user placement with the group shape (a model of VertexPlacement): a pair
// goes to the point at a quarter from its first vertex, a larger group to its
// middle vertex.
template <class Mesh>
struct Quarter_or_middle
{
  std::size_t* calls;
  Point_3 operator()(const std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>& g, const Mesh& m,
                     const typename boost::property_map<Mesh, CGAL::vertex_point_t>::type& vpm) const
  {
    ++*calls;
    (void)m;
    if(g.size() == 2)
    {
      const Point_3 p = get(vpm, g[0]), q = get(vpm, g[1]);
      return p + 0.25 * (q - p);
    }
    return get(vpm, g[g.size() / 2]);
  }
};

template <class Mesh>
void test_user_placement()
{
  const std::string T = std::string(mesh_name<Mesh>()) + " user placement";
  std::size_t calls = 0;
  const Quarter_or_middle<Mesh> place{ &calls };
  { // collapse_diagonal: group {source(h), target(next(h))} = {(2,2), (3,3)} -> (2.25, 2.25)
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    const auto h = hedge(m, 2, 2, 3, 2); // face (2,2) (3,2) (3,3) (2,3)
    const auto f_ok = !is_border(h, m) && target(next(h, m), m) == find_vertex(m, 3, 3);
    const auto hh = f_ok ? h : hedge(m, 2, 2, 2, 3);
    const QMP::Operation_result r = QMP::collapse_diagonal(hh, m, CGAL::parameters::get_placement(place));
    QMP_EXPECT(r, T << ": collapse_diagonal refused: " << r);
    QMP_EXPECT(find_vertex(m, 2, 2) == boost::graph_traits<Mesh>::null_vertex() && find_vertex(m, 3, 3) == boost::graph_traits<Mesh>::null_vertex() &&
               find_vertex(m, 2.25, 2.25) != boost::graph_traits<Mesh>::null_vertex(), T << ": collapse_diagonal used the functor");
  }
  const std::size_t after_diagonal = calls;
  QMP_EXPECT_EQ(after_diagonal, 1u, T << ": one group");
  { // collapse_polychord: the 7 groups {(2,y), (3,y)} of the column go to (2.25,y)
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    const QMP::Operation_result r = QMP::collapse_polychord(hedge(m, 2, 3, 3, 3), m, CGAL::parameters::get_placement(place));
    QMP_EXPECT(r, T << ": collapse_polychord refused: " << r);
    std::size_t at2 = 0, at3 = 0, atq = 0;
    for(auto v : vertices(m)) { const double x = point_of(m, v).x(); at2 += (x == 2.); at3 += (x == 3.); atq += (x == 2.25); }
    QMP_EXPECT_EQ(at2 + at3, 0u, T << ": no vertex left at x = 2 or 3");
    QMP_EXPECT_EQ(atq, 7u, T << ": the merged column at x = 2.25");
  }
  QMP_EXPECT_EQ(calls - after_diagonal, 7u, T << ": 7 groups of the polychord (the 2 border groups included)");
  const std::size_t after_polychord = calls;
  { // merge_quad_edge: groups {d, a, e} -> a even when d is moved (the centroid would move a)
    Mesh m; QMP::make_quad_grid(6, 6, m, 6., 6.);
    put(CGAL::vertex_point, m, find_vertex(m, 2, 4), Point_3(2.2, 4, 0));
    const QMP::Operation_result r = QMP::merge_quad_edge(hedge(m, 2, 3, 3, 3), m, CGAL::parameters::get_placement(place));
    QMP_EXPECT(r, T << ": merge_quad_edge refused: " << r);
    QMP_EXPECT(find_vertex(m, 2, 3) != boost::graph_traits<Mesh>::null_vertex() && find_vertex(m, 3, 3) != boost::graph_traits<Mesh>::null_vertex(),
               T << ": merge_quad_edge used the functor");
  }
  QMP_EXPECT_EQ(calls - after_polychord, 2u, T << ": 2 groups of the edge merge");
  // the legacy names are the default policy
  Mesh m; QMP::make_quad_grid(2, 2, m);
  const auto v0 = *vertices(m).begin();
  const std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> g{ v0, v0 };
  QMP_EXPECT(QMP::Midpoint_placement()(g, m, get(CGAL::vertex_point, m)) == QMP::Centroid_placement()(g, m, get(CGAL::vertex_point, m)) &&
             QMP::Group_centroid_placement()(g, m, get(CGAL::vertex_point, m)) == point_of(m, v0), T << ": aliases");
}

} // namespace

int main()
{
  test_qem_on_a_plane<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_qem_on_a_plane<Polyhedron>());
  test_qem_on_a_cube<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_qem_on_a_cube<Polyhedron>());
  test_qem_quadric_updates<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_qem_quadric_updates<Polyhedron>());
  test_user_placement<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_user_placement<Polyhedron>());
  test_polychord_crossing_a_feature_line<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_polychord_crossing_a_feature_line<Polyhedron>());
  test_merge_quad_edge_crossing_a_feature_line<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_merge_quad_edge_crossing_a_feature_line<Polyhedron>());
  test_refused_crossings<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_refused_crossings<Polyhedron>());
  test_self_intersecting_polychord<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_self_intersecting_polychord<Polyhedron>());
  return report("test_operators_features");
}
