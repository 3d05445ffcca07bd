// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact expectations on the procedural generators, the polychords, the
// validity report and the linear quad split, on Surface_mesh and Polyhedron_3.

#include "test_mesh_types.h"
#include "test_fixtures.h"

#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <iterator>
#include <unordered_map>
#include <unordered_set>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

// The conventions documented for Polychord, checked on every polychord of the mesh;
// returns the polychords.
template <class Mesh>
std::vector<QMP::Polychord<Mesh>> checked_polychords(const Mesh& m, const std::string& what)
{
  std::vector<QMP::Polychord<Mesh>> pcs;
  QMP::polychords(m, std::back_inserter(pcs));
  std::unordered_map<typename boost::graph_traits<Mesh>::edge_descriptor, int> seen;
  for(const auto& p : pcs)
  {
    const std::size_t n = p.faces.size();
    QMP_EXPECT(n > 0, what << ": empty polychord");
    QMP_EXPECT_EQ(p.halfedges.size(), p.is_closed ? n : n + 1, what << ": halfedge count");
    for(std::size_t i = 0; i < n; ++i)
    {
      QMP_EXPECT(face(p.halfedges[i], m) == p.faces[i], what << ": face(halfedges[i]) != faces[i]");
      const auto nxt = opposite(next(next(p.halfedges[i], m), m), m);
      const auto expected = (i + 1 < p.halfedges.size()) ? p.halfedges[i + 1] : p.halfedges[0];
      QMP_EXPECT(nxt == expected, what << ": halfedges[i+1] is not across faces[i]");
    }
    if(!p.is_closed)
    {
      QMP_EXPECT(is_border(opposite(p.halfedges.front(), m), m), what << ": open polychord does not start on the border");
      QMP_EXPECT(is_border(p.halfedges.back(), m), what << ": open polychord does not end on the border");
    }
    for(auto h : p.halfedges) ++seen[edge(h, m)];
    // polychord(h) from any of its edges gives the same class
    const auto q = QMP::polychord(p.halfedges[p.halfedges.size() / 2], m);
    QMP_EXPECT_EQ(q.faces.size(), n, what << ": polychord(h) from the middle has another length");
    QMP_EXPECT_EQ(q.is_closed, p.is_closed, what);
    QMP_EXPECT_EQ(q.is_self_intersecting, p.is_self_intersecting, what);
  }
  QMP_EXPECT_EQ(seen.size(), count_edges(m), what << ": polychords do not cover every edge");
  for(const auto& s : seen) QMP_EXPECT_EQ(s.second, 1, what << ": an edge is in two polychords");

  std::unordered_map<typename boost::graph_traits<Mesh>::edge_descriptor, std::size_t> ids;
  boost::associative_property_map<decltype(ids)> idmap(ids);
  QMP_EXPECT_EQ(QMP::label_polychords(m, idmap), pcs.size(), what << ": label_polychords count");
  for(std::size_t k = 0; k < pcs.size(); ++k)
    for(auto h : pcs[k].halfedges) QMP_EXPECT_EQ(ids[edge(h, m)], k, what << ": label_polychords id");
  return pcs;
}

// Stats of the package agree with the independent computation of test_util.h.
template <class Mesh>
void check_against_independent(const Mesh& m, const std::string& what)
{
  expect_same_statistics(QMP::compute_statistics(m), independent_stats(to_soup(m)), what);
}

template <class Mesh>
std::map<std::size_t, std::size_t> valence_histogram(const Mesh& m)
{
  std::map<std::size_t, std::size_t> h;
  for(auto v : vertices(m)) ++h[degree(v, m)];
  return h;
}

template <class Mesh>
void test_grid()
{
  const std::string what = std::string("grid on ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_grid(5, 3, m, 5., 3.);
  const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  QMP_EXPECT_EQ(v.number_of_vertices, std::size_t(24), what);
  QMP_EXPECT_EQ(v.number_of_faces, std::size_t(15), what);
  QMP_EXPECT_EQ(v.boundary_loops, std::size_t(1), what);
  QMP_EXPECT_EQ(v.euler_characteristic, 1L, what);
  const auto pcs = checked_polychords(m, what);
  QMP_EXPECT_EQ(pcs.size(), std::size_t(8), what);
  for(const auto& p : pcs)
  {
    QMP_EXPECT(!p.is_closed && !p.is_self_intersecting && !p.is_self_adjacent, what);
    QMP_EXPECT(p.faces.size() == 3 || p.faces.size() == 5, what << ": length " << p.faces.size());
  }
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  QMP_EXPECT_EQ(s.valence.interior_vertices, std::size_t(8), what);
  QMP_EXPECT_NEAR(s.valence.percent_ideal, 100., 0., what);
  QMP_EXPECT_EQ(s.valence.boundary_extraordinary, std::size_t(4), what); // the 4 corners have valence 2
  QMP_EXPECT_EQ(s.valence.boundary_worst, std::size_t(2), what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.min, 1., 1e-15, what);
  QMP_EXPECT_NEAR(s.angles.mean, 90., 1e-12, what);
  QMP_EXPECT_NEAR(s.angles.stddev, 0., 1e-12, what);
  check_against_independent(m, what);
}

template <class Mesh>
void test_cube(std::size_t n)
{
  const std::string what = std::string("cube n=") + std::to_string(n) + " on " + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_cube(n, m);
  const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  QMP_EXPECT_EQ(v.number_of_faces, 6 * n * n, what);
  QMP_EXPECT_EQ(v.number_of_vertices, 6 * n * n + 2, what);
  QMP_EXPECT_EQ(v.euler_characteristic, 2L, what);
  QMP_EXPECT_EQ(v.boundary_loops, std::size_t(0), what);
  QMP_EXPECT_EQ(v.connected_components, std::size_t(1), what);
  auto hist = valence_histogram(m);
  QMP_EXPECT_EQ(hist[3], std::size_t(8), what);
  QMP_EXPECT_EQ(hist[4], 6 * n * n + 2 - 8, what);
  const auto pcs = checked_polychords(m, what);
  QMP_EXPECT_EQ(pcs.size(), 3 * n, what);
  for(const auto& p : pcs)
  {
    QMP_EXPECT_EQ(p.faces.size(), 4 * n, what);
    QMP_EXPECT(p.is_closed && !p.is_self_intersecting && !p.is_self_adjacent, what);
  }
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  QMP_EXPECT_EQ(s.valence.extraordinary, std::size_t(8), what);
  QMP_EXPECT_EQ(s.valence.worst, std::size_t(3), what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.min, 1., 1e-15, what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.inverted_fraction, 0., 0., what);
  check_against_independent(m, what);
}

template <class Mesh>
void test_torus(std::size_t u, std::size_t v)
{
  const std::string what = "torus " + std::to_string(u) + "x" + std::to_string(v) + " on " + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_torus(u, v, m);
  const QMP::Mesh_validity val = QMP::check_mesh_validity(m);
  QMP_EXPECT(val.is_valid_quad_mesh(), what << ": " << val.first_problem());
  QMP_EXPECT_EQ(val.number_of_vertices, u * v, what);
  QMP_EXPECT_EQ(val.euler_characteristic, 0L, what);
  auto hist = valence_histogram(m);
  QMP_EXPECT_EQ(hist[4], u * v, what);
  const auto pcs = checked_polychords(m, what);
  QMP_EXPECT_EQ(pcs.size(), u + v, what);
  std::size_t of_u = 0, of_v = 0;
  for(const auto& p : pcs)
  {
    QMP_EXPECT(p.is_closed && !p.is_self_intersecting && !p.is_self_adjacent, what);
    if(p.faces.size() == u) ++of_u;
    if(p.faces.size() == v) ++of_v;
  }
  if(u != v) { QMP_EXPECT_EQ(of_u, v, what); QMP_EXPECT_EQ(of_v, u, what); }
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  QMP_EXPECT_NEAR(s.valence.percent_ideal, 100., 0., what);
  QMP_EXPECT_EQ(s.valence.extraordinary, std::size_t(0), what);
  check_against_independent(m, what);
}

template <class Mesh>
void test_genus2(std::size_t n)
{
  const std::string what = "genus 2 n=" + std::to_string(n) + " on " + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_genus2(n, m);
  const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  QMP_EXPECT_EQ(v.euler_characteristic, -2L, what);
  QMP_EXPECT_EQ(v.number_of_faces, 50 * n * n, what);
  QMP_EXPECT_EQ(v.boundary_loops, std::size_t(0), what);
  checked_polychords(m, what);
  check_against_independent(m, what);
}

template <class Mesh>
void test_cylinder(std::size_t u, std::size_t v)
{
  const std::string what = "cylinder on " + std::string(mesh_name<Mesh>());
  Mesh m;
  QMP::make_quad_open_cylinder(u, v, m);
  const QMP::Mesh_validity val = QMP::check_mesh_validity(m);
  QMP_EXPECT(val.is_valid_quad_mesh(), what << ": " << val.first_problem());
  QMP_EXPECT_EQ(val.number_of_vertices, u * (v + 1), what);
  QMP_EXPECT_EQ(val.boundary_loops, std::size_t(2), what);
  QMP_EXPECT_EQ(val.euler_characteristic, 0L, what);
  const auto pcs = checked_polychords(m, what);
  std::size_t open = 0, closed = 0;
  for(const auto& p : pcs)
  {
    if(p.is_closed) { ++closed; QMP_EXPECT_EQ(p.faces.size(), u, what); }
    else { ++open; QMP_EXPECT_EQ(p.faces.size(), v, what); }
  }
  QMP_EXPECT_EQ(open, u, what);
  QMP_EXPECT_EQ(closed, v, what);
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  QMP_EXPECT_EQ(s.valence.boundary_extraordinary, std::size_t(0), what);
  QMP_EXPECT_NEAR(s.valence.percent_ideal, 100., 0., what);
  check_against_independent(m, what);
}

// Splitting a mesh with faces of degrees d_i gives sum(d_i) quads and moves no vertex.
template <class Mesh>
void test_split(Mesh& m, const std::string& what)
{
  std::size_t sum_deg = 0;
  for(auto f : faces(m)) sum_deg += degree(f, m);
  const std::size_t V = count_vertices(m), E = count_edges(m), F = count_faces(m);
  const QMP::Mesh_validity before = QMP::check_mesh_validity(m);
  std::vector<std::pair<typename boost::graph_traits<Mesh>::vertex_descriptor, Point_3>> old;
  for(auto v : vertices(m)) old.emplace_back(v, get(CGAL::vertex_point, m, v));
  const std::size_t created = QMP::linear_quad_split(m);
  QMP_EXPECT_EQ(created, sum_deg, what);
  QMP_EXPECT_EQ(count_faces(m), sum_deg, what);
  QMP_EXPECT_EQ(count_vertices(m), V + E + F, what);
  for(const auto& o : old) QMP_EXPECT(get(CGAL::vertex_point, m, o.first) == o.second, what << ": a vertex moved");
  const QMP::Mesh_validity after = QMP::check_mesh_validity(m);
  QMP_EXPECT(after.is_valid_quad_mesh(), what << ": " << after.first_problem());
  QMP_EXPECT_EQ(after.euler_characteristic, before.euler_characteristic, what);
  QMP_EXPECT_EQ(after.boundary_loops, before.boundary_loops, what);
  QMP_EXPECT_EQ(after.connected_components, before.connected_components, what);
  checked_polychords(m, what);
  check_against_independent(m, what);
}

template <class Mesh>
void test_splits()
{
  const std::string name = mesh_name<Mesh>();
  {
    Mesh m;
    QMP::make_split_icosahedron(1, m);
    const auto hist = valence_histogram(m);
    QMP_EXPECT_EQ(count_faces(m), std::size_t(60), "split icosahedron on " << name);
    QMP_EXPECT_EQ(hist.at(5), std::size_t(12), name);
    QMP_EXPECT_EQ(hist.at(4), std::size_t(30), name);
    QMP_EXPECT_EQ(hist.at(3), std::size_t(20), name);
    const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
    QMP_EXPECT_NEAR(s.valence.percent_ideal, 100. * 30. / 62., 1e-12, name);
    QMP_EXPECT_EQ(s.valence.worst, std::size_t(5), "ties go to the larger valence");
    checked_polychords(m, "split icosahedron on " + name);
    check_against_independent(m, "split icosahedron on " + name);
  }
  { Mesh m; CGAL::make_icosahedron(m, Point_3(0, 0, 0), 1.); test_split(m, "icosahedron split on " + name); }
  { Mesh m; CGAL::make_icosahedron(m, Point_3(0, 0, 0), 1.); QMP::linear_quad_split(m); test_split(m, "twice split icosahedron on " + name); }
  { Mesh m; QMP::make_quad_grid(3, 2, m); test_split(m, "grid split on " + name); }
  { Mesh m; QMP::make_quad_torus(5, 4, m); test_split(m, "torus split on " + name); }
  { Mesh m; QMP::make_quad_open_cylinder(5, 2, m); test_split(m, "cylinder split on " + name); }
  {
    // a mixed polygon mesh with boundary: a pentagon, a triangle and a quad
    Mesh m;
    std::vector<Point_3> pts = { Point_3(0, 0, 0), Point_3(2, 0, 0), Point_3(3, 1, 0), Point_3(1, 2, 0), Point_3(-1, 1, 0),
                                 Point_3(4, -1, 0), Point_3(3, -2, 0), Point_3(1, -2, 0) };
    std::vector<std::vector<std::size_t>> polys = { { 0, 1, 2, 3, 4 }, { 1, 5, 2 }, { 0, 7, 6, 1 } };
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, m);
    test_split(m, "pentagon+triangle+quad split on " + name);
  }
  {
    // self-intersecting polychords exist on irregular meshes; the flags agree with the independent count
    Mesh m;
    QMP::make_split_icosahedron(1, m);
    std::vector<QMP::Polychord<Mesh>> pcs;
    QMP::polychords(m, std::back_inserter(pcs));
    std::size_t si = 0, sa = 0;
    for(const auto& p : pcs) { si += p.is_self_intersecting; sa += p.is_self_adjacent; }
    const Independent_stats r = independent_stats(to_soup(m));
    QMP_EXPECT_EQ(si, r.self_intersecting, name);
    std::cout << "split icosahedron on " << name << ": " << pcs.size() << " polychords, " << si
              << " self-intersecting, " << sa << " self-adjacent" << std::endl;
  }
}

// Feature edges survive the split as pairs of halves.
void test_split_features()
{
  SM m;
  QMP::make_quad_cube(1, m);
  auto ecm = m.add_property_map<SM::Edge_index, bool>("e:feature", false).first;
  std::size_t marked = 0;
  for(auto e : edges(m)) if(marked < 4) { put(ecm, e, true); ++marked; }
  QMP::linear_quad_split(m, CGAL::parameters::edge_is_constrained_map(ecm));
  std::size_t after = 0;
  for(auto e : edges(m)) after += get(ecm, e) ? 1 : 0;
  QMP_EXPECT_EQ(after, 2 * marked, "split feature edges become two halves");
  // every marked edge joins an original vertex (valence 3 corner) to an edge midpoint
  for(auto e : edges(m))
    if(get(ecm, e))
      QMP_EXPECT(degree(source(e, m), m) == 3 || degree(target(e, m), m) == 3, "a feature half touches a cube corner");
}

template <class Mesh>
void test_bad_inputs()
{
  const std::string name = mesh_name<Mesh>();
  {
    Mesh m; // empty
    const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
    QMP_EXPECT(v.is_empty() && !v.is_valid_quad_mesh(), name);
    QMP_EXPECT(!v.first_problem().empty(), name);
    bool thrown = false;
    try { QMP::require_valid_quad_mesh(m); } catch(const QMP::Bad_input_error& e) { thrown = e.reason() == QMP::Bad_input_error::EMPTY; }
    QMP_EXPECT(thrown, "empty mesh -> Bad_input_error(EMPTY) on " << name);
    const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
    QMP_EXPECT_EQ(s.vertices, std::size_t(0), name);
    QMP_EXPECT(!s.quad_only, name);
    std::vector<QMP::Polychord<Mesh>> pcs;
    QMP::polychords(m, std::back_inserter(pcs));
    QMP_EXPECT(pcs.empty(), name);
  }
  {
    Mesh m; // triangles: not quad
    CGAL::make_icosahedron(m, Point_3(0, 0, 0), 1.);
    const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
    QMP_EXPECT(!v.is_quad_only() && v.non_quad_faces == 20, name);
    bool thrown = false;
    try { std::vector<QMP::Polychord<Mesh>> pcs; QMP::polychords(m, std::back_inserter(pcs)); }
    catch(const QMP::Bad_input_error& e) { thrown = e.reason() == QMP::Bad_input_error::NOT_QUAD; }
    QMP_EXPECT(thrown, "polychords on triangles throws NOT_QUAD on " << name);
    thrown = false;
    try { QMP::polychord(*halfedges(m).begin(), m); }
    catch(const QMP::Bad_input_error& e) { thrown = e.reason() == QMP::Bad_input_error::NOT_QUAD; }
    QMP_EXPECT(thrown, "polychord on triangles throws NOT_QUAD on " << name);
    const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
    QMP_EXPECT(!s.quad_only && !s.has_polychords && s.scaled_jacobian.count == 0, "stats on triangles report what applies");
    QMP_EXPECT_EQ(s.valence.worst, std::size_t(5), name);
  }
  {
    Mesh m; // NaN coordinate
    QMP::make_quad_cube(2, m);
    put(get(CGAL::vertex_point, m), *vertices(m).begin(), Point_3(std::nan(""), 0, 0));
    const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
    QMP_EXPECT(!v.is_finite() && v.non_finite_vertices == 1, name);
    bool thrown = false;
    try { QMP::compute_statistics(m); } catch(const QMP::Bad_input_error& e) { thrown = e.reason() == QMP::Bad_input_error::NON_FINITE; }
    QMP_EXPECT(thrown, "statistics with NaN throws NON_FINITE on " << name);
    thrown = false;
    try { QMP::require_valid_quad_mesh(m); } catch(const QMP::Bad_input_error& e) { thrown = e.reason() == QMP::Bad_input_error::NON_FINITE; }
    QMP_EXPECT(thrown, name);
  }
}

// Exact self-intersecting polychord: on the 2x2-per-side cube, two perpendicular rings
// cross in two quads. Merging the diagonal (cube corner, face centre) of one of them
// joins the two rings into one polychord that still crosses itself in the other quad.
template <class Mesh>
void test_self_intersecting()
{
  const std::string what = std::string("cube with one diagonal merge on ") + mesh_name<Mesh>();
  Mesh m;
  make_self_intersecting_cube(m);
  const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
  QMP_EXPECT(v.is_manifold() && v.is_quad_only() && v.euler_characteristic == 2 - 0, what << ": " << v.first_problem());
  QMP_EXPECT_EQ(count_faces(m), std::size_t(23), what);
  const auto pcs = checked_polychords(m, what);
  QMP_EXPECT_EQ(pcs.size(), std::size_t(5), what);
  std::size_t si = 0, longest = 0;
  for(const auto& p : pcs) { si += p.is_self_intersecting ? 1 : 0; longest = std::max(longest, p.faces.size()); }
  QMP_EXPECT_EQ(si, std::size_t(1), what);
  QMP_EXPECT_EQ(longest, std::size_t(14), what << ": the merged ring crosses 8 + 8 - 2 quads, one of them twice");
  check_against_independent(m, what);
}

// A non-manifold vertex: two open cones glued at their tips (the tip of the second
// cone is merged into the first with low-level BGL calls, since add_face refuses it).
void test_non_manifold_vertex()
{
  SM m;
  std::vector<SM::Vertex_index> v;
  const double P[10][3] = { { 0, 0, 0 }, { 1, 0, -1 }, { 0, 1, -1 }, { -1, 0, -1 }, { 0, -1, -1 },
                            { 0, 0, 0 }, { 1, 0, 1 }, { 0, 1, 1 }, { -1, 0, 1 }, { 0, -1, 1 } };
  for(const auto& p : P) v.push_back(m.add_vertex(Point_3(p[0], p[1], p[2])));
  for(int i = 0; i < 4; ++i) m.add_face(v[0], v[1 + (i + 1) % 4], v[1 + i]);
  for(int i = 0; i < 4; ++i) m.add_face(v[5], v[6 + i], v[6 + (i + 1) % 4]);
  QMP_EXPECT(QMP::check_mesh_validity(m).is_manifold(), "two separate cones are manifold");
  QMP_EXPECT_EQ(QMP::check_mesh_validity(m).connected_components, std::size_t(2), "two separate cones");
  for(auto h : halfedges(m)) if(target(h, m) == v[5]) set_target(h, v[0], m);
  remove_vertex(v[5], m);
  const QMP::Mesh_validity r = QMP::check_mesh_validity(m);
  QMP_EXPECT_EQ(r.non_manifold_vertices, std::size_t(1), "two cones glued at their tip");
  QMP_EXPECT(!r.combinatorially_valid, "CGAL rejects a vertex with two fans");
  QMP_EXPECT(!r.is_manifold() && !r.is_valid_quad_mesh(), "non-manifold vertex detected");
  QMP_EXPECT(r.first_problem().find("non-manifold") != std::string::npos, r.first_problem());
}

int main()
{
  test_grid<SM>();        QMP_ALSO_ON_POLYHEDRON(test_grid<Polyhedron>());
  for(std::size_t n : { 1, 2, 5 }) { test_cube<SM>(n); QMP_ALSO_ON_POLYHEDRON(test_cube<Polyhedron>(n)); }
  test_torus<SM>(6, 4);   QMP_ALSO_ON_POLYHEDRON(test_torus<Polyhedron>(6, 4));
  test_torus<SM>(5, 5);   QMP_ALSO_ON_POLYHEDRON(test_torus<Polyhedron>(3, 7));
  test_genus2<SM>(1);     QMP_ALSO_ON_POLYHEDRON(test_genus2<Polyhedron>(2));
  test_cylinder<SM>(7, 3); QMP_ALSO_ON_POLYHEDRON(test_cylinder<Polyhedron>(4, 1));
  test_splits<SM>();      QMP_ALSO_ON_POLYHEDRON(test_splits<Polyhedron>());
  test_split_features();
  test_self_intersecting<SM>(); QMP_ALSO_ON_POLYHEDRON(test_self_intersecting<Polyhedron>());
  test_bad_inputs<SM>();  QMP_ALSO_ON_POLYHEDRON(test_bad_inputs<Polyhedron>());
  test_non_manifold_vertex();
  return qmp_test::report("test_core_generators");
}
