// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Exact expectations on the transactional operators (collapse_diagonal,
// remove_doublet(s)): counts and valences before / after on constructed
// cases, and every refusal reason triggered with the mesh verified unchanged
// (vertices, positions, faces and feature flags), on Surface_mesh and Polyhedron_3.

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/remove_doublets.h>
#include <CGAL/Quad_mesh_processing/collapse_polychord.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;
typedef QMP::Operation_status Status;

// Everything a refusal must leave unchanged: ordered vertices with positions,
// faces with their corner order, and the constrained edges.
struct Full_state
{
  Soup soup;
  std::vector<std::pair<std::size_t, std::size_t>> features;
  bool operator==(const Full_state& o) const
  {
    return soup.points == o.soup.points && soup.faces == o.soup.faces && features == o.features;
  }
};

template <class Mesh, class ECM>
Full_state full_state(const Mesh& m, const ECM& ecm)
{
  Full_state s;
  s.soup = to_soup(m);
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> id;
  for(auto v : vertices(m)) id.emplace(v, id.size());
  for(auto e : edges(m))
    if(get(ecm, e)) s.features.emplace_back(id[source(e, m)], id[target(e, m)]);
  return s;
}

// A canonical form independent of the descriptor order: faces as cycles of
// positions rotated to start at the smallest, sorted.
typedef std::array<double, 3> P3;
std::vector<std::vector<P3>> canonical(const Soup& s)
{
  std::vector<std::vector<P3>> r;
  for(const auto& f : s.faces)
  {
    std::vector<P3> c;
    for(std::size_t i : f) c.push_back(s.points[i]);
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    r.push_back(c);
  }
  std::sort(r.begin(), r.end());
  return r;
}

template <class Mesh>
typename boost::graph_traits<Mesh>::face_descriptor face_near(const Mesh& m, double x, double y, double z)
{
  typename boost::graph_traits<Mesh>::face_descriptor best = boost::graph_traits<Mesh>::null_face();
  double bd = 1e300;
  for(auto f : faces(m))
  {
    double c[3] = { 0, 0, 0 }, n = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
    {
      const Point_3 p = get(CGAL::vertex_point, m, target(h, m));
      c[0] += p.x(); c[1] += p.y(); c[2] += p.z(); n += 1;
    }
    const double d = std::pow(c[0] / n - x, 2) + std::pow(c[1] / n - y, 2) + std::pow(c[2] / n - z, 2);
    if(d < bd) { bd = d; best = f; }
  }
  return best;
}

template <class Mesh>
typename boost::graph_traits<Mesh>::vertex_descriptor vertex_at(const Mesh& m, double x, double y, double z)
{
  for(auto v : vertices(m))
  {
    const Point_3 p = get(CGAL::vertex_point, m, v);
    if(std::fabs(p.x() - x) < 1e-12 && std::fabs(p.y() - y) < 1e-12 && std::fabs(p.z() - z) < 1e-12) return v;
  }
  return boost::graph_traits<Mesh>::null_vertex();
}

// The halfedge of f whose source is at (x, y, z).
template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_from(typename boost::graph_traits<Mesh>::face_descriptor f,
                                                                     const Mesh& m, double x, double y, double z)
{
  for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
  {
    const Point_3 p = get(CGAL::vertex_point, m, source(h, m));
    if(std::fabs(p.x() - x) < 1e-12 && std::fabs(p.y() - y) < 1e-12 && std::fabs(p.z() - z) < 1e-12) return h;
  }
  return boost::graph_traits<Mesh>::null_halfedge();
}

template <class Mesh>
void move_vertex(Mesh& m, double x, double y, const Point_3& to)
{
  auto v = vertex_at(m, x, y, 0.);
  QMP_EXPECT(v != boost::graph_traits<Mesh>::null_vertex(), "move_vertex: no vertex at " << x << " " << y);
  put(get(CGAL::vertex_point, m), v, to);
}

// Inserts a doublet into face(h): splits it along (source(h), target(next(h)))
// and splits that diagonal at `p`. Returns the doublet vertex.
template <class Mesh>
typename boost::graph_traits<Mesh>::vertex_descriptor insert_doublet(typename boost::graph_traits<Mesh>::halfedge_descriptor h,
                                                                     Mesh& m, const Point_3& p)
{
  auto hd = CGAL::Euler::split_face(prev(h, m), next(h, m), m);
  auto hv = CGAL::Euler::split_edge(hd, m);
  put(get(CGAL::vertex_point, m), target(hv, m), p);
  return target(hv, m);
}

template <class Mesh>
std::size_t valence_of(typename boost::graph_traits<Mesh>::vertex_descriptor v, const Mesh& m)
{
  std::size_t n = 0;
  for(auto h : CGAL::halfedges_around_target(v, m)) { (void)h; ++n; }
  return n;
}

template <class Mesh>
std::map<std::size_t, std::size_t> valence_histogram(const Mesh& m)
{
  std::map<std::size_t, std::size_t> r;
  for(auto v : vertices(m)) ++r[valence_of(v, m)];
  return r;
}

std::string hist_str(const std::map<std::size_t, std::size_t>& h)
{
  std::ostringstream os;
  for(const auto& x : h) os << x.first << ":" << x.second << " ";
  return os.str();
}

template <class Mesh>
struct Features
{
  typedef typename boost::property_map<Mesh, CGAL::dynamic_edge_property_t<bool>>::type Map;
  Map map;
  explicit Features(Mesh& m) : map(get(CGAL::dynamic_edge_property_t<bool>(), m))
  {
    for(auto e : edges(m)) put(map, e, false);
  }
  std::size_t count(const Mesh& m) const
  {
    std::size_t n = 0;
    for(auto e : edges(m)) n += get(map, e) ? 1 : 0;
    return n;
  }
};

// Runs op, expects a refusal with `reason`, and the mesh unchanged.
template <class Mesh, class ECM, class Op>
void expect_refusal(Mesh& m, const ECM& ecm, Status reason, const Op& op, const std::string& what)
{
  const Full_state before = full_state(m, ecm);
  const QMP::Operation_result r = op();
  QMP_EXPECT(!r, what << ": expected a refusal (" << QMP::to_string(reason) << ") but it was applied");
  QMP_EXPECT_EQ(std::string(QMP::to_string(r.status())), std::string(QMP::to_string(reason)),
                what << ": refusal reason (message: " << r.message() << ")");
  QMP_EXPECT(!r.message().empty(), what << ": a refusal has no message");
  QMP_EXPECT(full_state(m, ecm) == before, what << ": the refused operation modified the mesh");
}

// Collects the vertices the operators report as changed.
template <class Mesh>
struct Collecting_visitor
{
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>* out;
  void on_changed_vertex(typename boost::graph_traits<Mesh>::vertex_descriptor v) const { out->push_back(v); }
};

struct Far_placement
{
  template <class Mesh, class VPM>
  Point_3 operator()(typename boost::graph_traits<Mesh>::halfedge_descriptor, const Mesh&, const VPM&) const
  {
    return Point_3(5., 5., 0.);
  }
};

template <class Mesh>
void expect_valid(const Mesh& m, long euler, std::size_t loops, const std::string& what)
{
  const QMP::Mesh_validity mv = QMP::check_mesh_validity(m);
  QMP_EXPECT(mv.is_valid_quad_mesh(), what << ": " << mv.first_problem());
  QMP_EXPECT_EQ(mv.euler_characteristic, euler, what << ": Euler characteristic");
  QMP_EXPECT_EQ(mv.boundary_loops, loops, what << ": boundary loops");
}

template <class Mesh>
void test_collapse_diagonal()
{
  const std::string T = mesh_name<Mesh>();
  // 3 x 3 grid of [0,1]^2: the centre quad [1/3, 2/3]^2.
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    const double t = 1. / 3., u = 2. / 3.;
    auto f = face_near(m, 0.5, 0.5, 0.);
    auto h = halfedge_from(f, m, t, t, 0.);
    QMP_EXPECT(h != boost::graph_traits<Mesh>::null_halfedge(), T << ": corner of the centre quad");
    auto b = vertex_at(m, u, t, 0.), d = vertex_at(m, t, u, 0.);
    QMP_EXPECT_EQ(valence_of(b, m), 4u, T);
    const QMP::Operation_result r = QMP::collapse_diagonal(h, m);
    QMP_EXPECT(bool(r), T << ": centre collapse refused: " << r);
    QMP_EXPECT_EQ(count_vertices(m), 15u, T << ": vertices after the merge");
    QMP_EXPECT_EQ(count_faces(m), 8u, T << ": faces after the merge");
    QMP_EXPECT_EQ(count_edges(m), 22u, T << ": edges after the merge");
    QMP_EXPECT_EQ(valence_of(b, m), 3u, T << ": valence of a remaining corner");
    QMP_EXPECT_EQ(valence_of(d, m), 3u, T << ": valence of a remaining corner");
    auto v = vertex_at(m, 0.5, 0.5, 0.);
    QMP_EXPECT(v != boost::graph_traits<Mesh>::null_vertex(), T << ": merged vertex at the midpoint");
    if(v != boost::graph_traits<Mesh>::null_vertex()) QMP_EXPECT_EQ(valence_of(v, m), 6u, T << ": merged valence 4 + 4 - 2");
    const QMP::Mesh_validity mv = QMP::check_mesh_validity(m);
    QMP_EXPECT(mv.is_valid_quad_mesh(), T << ": " << mv.first_problem());
    QMP_EXPECT_EQ(mv.euler_characteristic, 1L, T);
    QMP_EXPECT_EQ(mv.boundary_loops, 1u, T);
  }
  // The visitor is told the changed region (the merged vertex and the corners of its
  // faces), only for a committed operation.
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    const double t = 1. / 3.;
    std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> changed;
    Collecting_visitor<Mesh> vis{ &changed };
    auto f = face_near(m, 0.5, 0.5, 0.);
    QMP_EXPECT(!QMP::collapse_diagonal(halfedge_from(f, m, t, t, 0.), m, CGAL::parameters::visitor(vis).get_placement(Far_placement())),
               T << ": far placement must be refused");
    QMP_EXPECT_EQ(changed.size(), 0u, T << ": the visitor was called for a refused operation");
    QMP_EXPECT(bool(QMP::collapse_diagonal(halfedge_from(f, m, t, t, 0.), m, CGAL::parameters::visitor(vis))), T);
    // merged vertex + the corners of its 6 quads: all 15 vertices but the grid corners (1,0) and (0,1)
    QMP_EXPECT_EQ(changed.size(), 13u, T << ": changed region");
    QMP_EXPECT(std::find(changed.begin(), changed.end(), vertex_at(m, 0.5, 0.5, 0.)) != changed.end(), T << ": merged vertex reported");
  }
  // Boundary-interior merge on a corner quad: the boundary vertex stays in place.
  // (On a straight boundary the neighbouring quads would get a 180 degree corner,
  // which the exact test refuses; bend the boundary at the two neighbours.)
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    const double t = 1. / 3.;
    {
      Features<Mesh> ft(m);
      auto f0 = face_near(m, t / 2, t / 2, 0.);
      expect_refusal(m, ft.map, Status::inversion, [&] { return QMP::collapse_diagonal(halfedge_from(f0, m, t, t, 0.), m); },
                     T + " 180 degree corner on a straight boundary");
    }
    move_vertex(m, t, 0., Point_3(t, -0.03, 0.));
    move_vertex(m, 0., t, Point_3(-0.03, t, 0.));
    auto f = face_near(m, t / 2, t / 2, 0.);
    auto h = halfedge_from(f, m, t, t, 0.); // interior corner -> merged onto (0, 0)
    const QMP::Operation_result r = QMP::collapse_diagonal(h, m);
    QMP_EXPECT(bool(r), T << ": corner-quad collapse refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 8u, T);
    auto v = vertex_at(m, 0., 0., 0.);
    QMP_EXPECT(v != boost::graph_traits<Mesh>::null_vertex(), T << ": boundary vertex kept its position");
    if(v != boost::graph_traits<Mesh>::null_vertex()) QMP_EXPECT_EQ(valence_of(v, m), 4u, T << ": merged valence 2 + 4 - 2");
    QMP_EXPECT(vertex_at(m, t, t, 0.) == boost::graph_traits<Mesh>::null_vertex(), T << ": interior vertex moved");
    const QMP::Mesh_validity mv = QMP::check_mesh_validity(m);
    QMP_EXPECT(mv.is_valid_quad_mesh(), T << ": " << mv.first_problem());
    QMP_EXPECT_EQ(mv.boundary_loops, 1u, T);
  }
  // A feature vertex stays in place; the merged edge keeps its feature flag.
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    Features<Mesh> ft(m);
    const double t = 1. / 3., u = 2. / 3.;
    // feature line y = 1/3 across the grid
    for(auto e : edges(m))
    {
      const Point_3 p = get(CGAL::vertex_point, m, source(e, m)), q = get(CGAL::vertex_point, m, target(e, m));
      if(std::fabs(p.y() - t) < 1e-12 && std::fabs(q.y() - t) < 1e-12) put(ft.map, e, true);
    }
    QMP_EXPECT_EQ(ft.count(m), 3u, T);
    move_vertex(m, u, t, Point_3(u, 0.3, 0.)); // bend the feature line at (2/3, 1/3)
    move_vertex(m, t, u, Point_3(0.3, u, 0.));
    auto f = face_near(m, 0.5, 0.5, 0.);
    auto h = halfedge_from(f, m, u, u, 0.); // (2/3, 2/3) merged onto feature vertex (1/3, 1/3)
    const QMP::Operation_result r = QMP::collapse_diagonal(h, m, CGAL::parameters::edge_is_constrained_map(ft.map));
    QMP_EXPECT(bool(r), T << ": collapse onto a feature vertex refused: " << r);
    QMP_EXPECT(vertex_at(m, t, t, 0.) != boost::graph_traits<Mesh>::null_vertex(), T << ": feature vertex moved");
    QMP_EXPECT_EQ(ft.count(m), 3u, T << ": feature edges after the merge");
    QMP_EXPECT(QMP::is_valid_quad_mesh(m), T);
  }

  // Refusals, each with the mesh unchanged.
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    Features<Mesh> ft(m);
    auto np = CGAL::parameters::edge_is_constrained_map(ft.map);
    auto f = face_near(m, 0.5, 0.5, 0.);
    auto h = halfedge(f, m);
    auto border_h = h;
    for(auto g : halfedges(m))
      if(is_border(g, m)) { border_h = g; break; }
    QMP_EXPECT(is_border(border_h, m), T << ": a grid has border halfedges");
    expect_refusal(m, ft.map, Status::invalid_input, [&] { return QMP::collapse_diagonal(border_h, m, np); }, T + " border halfedge");
    expect_refusal(m, ft.map, Status::inversion, [&] {
        return QMP::collapse_diagonal(h, m, np.get_placement(Far_placement())); }, T + " far placement");
    // features at both merged vertices
    auto a = source(h, m), c = target(next(h, m), m);
    for(auto g : CGAL::halfedges_around_target(a, m)) if(face(g, m) != f && face(opposite(g, m), m) != f) { put(ft.map, edge(g, m), true); break; }
    for(auto g : CGAL::halfedges_around_target(c, m)) if(face(g, m) != f && face(opposite(g, m), m) != f) { put(ft.map, edge(g, m), true); break; }
    QMP_EXPECT_EQ(ft.count(m), 2u, T);
    expect_refusal(m, ft.map, Status::feature_violation, [&] { return QMP::collapse_diagonal(h, m, np); }, T + " two feature vertices");
  }
  {
    Mesh m; // one row: every vertex is on the boundary
    QMP::make_quad_grid(3, 1, m);
    Features<Mesh> ft(m);
    auto f = face_near(m, 0.5, 0.5, 0.);
    expect_refusal(m, ft.map, Status::boundary, [&] { return QMP::collapse_diagonal(halfedge(f, m), m); }, T + " two boundary vertices");
  }
  {
    Mesh m; // cube n = 2: the cube corner between two merged edge midpoints becomes a doublet,
            // whose merged quad would be folded over the corner
    QMP::make_quad_cube(2, m);
    Features<Mesh> ft(m);
    auto f = face_near(m, 0.25, 0.25, 0.);
    auto h = halfedge_from(f, m, 0.5, 0., 0.);
    if(target(h, m) != vertex_at(m, 0., 0., 0.)) h = halfedge_from(f, m, 0., 0.5, 0.);
    QMP_EXPECT(target(h, m) == vertex_at(m, 0., 0., 0.), T << ": cube corner setup");
    expect_refusal(m, ft.map, Status::inversion, [&] { return QMP::collapse_diagonal(h, m); }, T + " doublet folded over a corner");
  }
  {
    Mesh m; // unit cube: both remaining corners become doublets, whose removal leaves valence-2 vertices
    QMP::make_quad_cube(1, m);
    Features<Mesh> ft(m);
    expect_refusal(m, ft.map, Status::degenerate, [&] { return QMP::collapse_diagonal(halfedge(*faces(m).begin(), m), m); },
                   T + " doublet cascade");
  }
  // A merge that creates a doublet removes it in the same transaction.
  {
    Mesh m;
    QMP::make_quad_grid(4, 4, m, 4., 4.);
    auto f0 = face_near(m, 1.5, 1.5, 0.);
    QMP_EXPECT(bool(QMP::collapse_diagonal(halfedge_from(f0, m, 1., 1., 0.), m)), T); // (2,1) gets valence 3
    move_vertex(m, 2., 0., Point_3(2., -0.3, 0.)); // keeps the merged quad of the doublet convex
    QMP_EXPECT_EQ(valence_of(vertex_at(m, 2., 1., 0.), m), 3u, T);
    QMP_EXPECT_EQ(count_faces(m), 15u, T);
    auto f = face_near(m, 2.5, 1.4, 0.);
    auto h = halfedge_from(f, m, 3., 1., 0.);
    QMP_EXPECT(target(next(h, m), m) != vertex_at(m, 2., 1., 0.), T << ": setup: (2,1) must be a remaining corner");
    const QMP::Operation_result r = QMP::collapse_diagonal(h, m);
    QMP_EXPECT(bool(r), T << ": merge with a doublet refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 13u, T << ": the merged quad and one quad of the doublet");
    QMP_EXPECT_EQ(count_vertices(m), 22u, T << ": the merged vertex and the doublet vertex");
    QMP_EXPECT(vertex_at(m, 2., 1., 0.) == boost::graph_traits<Mesh>::null_vertex(), T << ": the doublet vertex is gone");
    QMP_EXPECT_EQ(valence_of(vertex_at(m, 2., -0.3, 0.), m), 2u, T << ": the doublet's third neighbour lost an edge");
    expect_valid(m, 1, 1, T + " merge with doublet removal");
  }
  {
    Mesh m; // 3 x 3 torus: the merged vertices share neighbours outside the quad
    QMP::make_quad_torus(3, 3, m);
    Features<Mesh> ft(m);
    QMP_EXPECT(QMP::is_valid_quad_mesh(m), T);
    expect_refusal(m, ft.map, Status::topology_change, [&] { return QMP::collapse_diagonal(halfedge(*faces(m).begin(), m), m); },
                   T + " Link condition");
  }
  {
    Mesh m; // a triangle next to the centre quad
    QMP::make_quad_grid(3, 3, m);
    Features<Mesh> ft(m);
    const double t = 1. / 3.;
    auto g = face_near(m, 0.5, t / 2, 0.);
    auto hg = halfedge(g, m);
    CGAL::Euler::split_face(hg, next(next(hg, m), m), m);
    auto f = face_near(m, 0.5, 0.5, 0.);
    auto h = halfedge_from(f, m, t, t, 0.);
    expect_refusal(m, ft.map, Status::not_quad, [&] { return QMP::collapse_diagonal(h, m); }, T + " triangle in the one-ring");
  }
}

template <class Mesh>
void test_doublets()
{
  const std::string T = mesh_name<Mesh>();
  const double t = 1. / 3., u = 2. / 3.;
  // Insert a doublet into the centre quad and remove it: back to the grid.
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    const auto ref = canonical(to_soup(m));
    const auto hist = valence_histogram(m);
    auto f = face_near(m, 0.5, 0.5, 0.);
    auto v = insert_doublet(halfedge_from(f, m, t, t, 0.), m, Point_3(0.55, 0.45, 0.));
    QMP_EXPECT_EQ(count_faces(m), 10u, T);
    QMP_EXPECT_EQ(valence_of(v, m), 2u, T);
    QMP_EXPECT(!QMP::is_valid_quad_mesh(m), T << ": a doublet is not a valid quad mesh");
    const QMP::Operation_result r = QMP::remove_doublet(v, m);
    QMP_EXPECT(bool(r), T << ": doublet removal refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 9u, T);
    QMP_EXPECT_EQ(count_vertices(m), 16u, T);
    QMP_EXPECT_EQ(count_edges(m), 24u, T);
    QMP_EXPECT(canonical(to_soup(m)) == ref, T << ": the grid is not restored");
    QMP_EXPECT_EQ(hist_str(valence_histogram(m)), hist_str(hist), T << ": valences");
    QMP_EXPECT(QMP::is_valid_quad_mesh(m), T);
  }
  // remove_doublets on three doublets (one of them nested in another).
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    const auto ref = canonical(to_soup(m));
    insert_doublet(halfedge_from(face_near(m, 0.5, 0.5, 0.), m, t, t, 0.), m, Point_3(0.55, 0.45, 0.));
    insert_doublet(halfedge_from(face_near(m, t / 2, t / 2, 0.), m, 0., 0., 0.), m, Point_3(0.2, 0.15, 0.));
    insert_doublet(halfedge_from(face_near(m, 0.5 + t, 0.5 + t, 0.), m, u, u, 0.), m, Point_3(0.85, 0.8, 0.));
    QMP_EXPECT_EQ(count_faces(m), 12u, T);
    QMP_EXPECT_EQ(QMP::remove_doublets(m), 3u, T << ": doublets removed");
    QMP_EXPECT(canonical(to_soup(m)) == ref, T << ": the grid is not restored");
    QMP_EXPECT(QMP::is_valid_quad_mesh(m), T);
    QMP_EXPECT_EQ(QMP::remove_doublets(m), 0u, T << ": nothing left to remove");
  }
  // Feature doublet: the two doublet edges are features; the feature curve survives.
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    Features<Mesh> ft(m);
    auto f = face_near(m, 0.5, 0.5, 0.);
    auto h = halfedge_from(f, m, t, t, 0.);
    auto v = insert_doublet(h, m, Point_3(0.55, 0.45, 0.));
    for(auto g : CGAL::halfedges_around_target(v, m)) put(ft.map, edge(g, m), true);
    QMP_EXPECT_EQ(ft.count(m), 2u, T);
    const QMP::Operation_result r = QMP::remove_doublet(v, m, CGAL::parameters::edge_is_constrained_map(ft.map));
    QMP_EXPECT(bool(r), T << ": feature doublet refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 9u, T << ": one quad of the doublet collapsed");
    QMP_EXPECT_EQ(count_vertices(m), 16u, T);
    QMP_EXPECT_EQ(ft.count(m), 2u, T << ": the two feature edges survive");
    QMP_EXPECT(vertex_at(m, 0.55, 0.45, 0.) != boost::graph_traits<Mesh>::null_vertex(), T << ": the feature vertex stays");
    const QMP::Mesh_validity mv = QMP::check_mesh_validity(m);
    QMP_EXPECT(mv.is_valid_quad_mesh(), T << ": " << mv.first_problem());
    // the feature path is still (1/3,1/3) - doublet vertex - (2/3,2/3)
    std::size_t at_v = 0;
    for(auto g : CGAL::halfedges_around_target(vertex_at(m, 0.55, 0.45, 0.), m)) at_v += get(ft.map, edge(g, m)) ? 1 : 0;
    QMP_EXPECT_EQ(at_v, 2u, T << ": feature degree of the doublet vertex");
  }
  // Refusals.
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    Features<Mesh> ft(m);
    expect_refusal(m, ft.map, Status::invalid_input, [&] { return QMP::remove_doublet(vertex_at(m, t, t, 0.), m); },
                   T + " valence-4 vertex");
    expect_refusal(m, ft.map, Status::invalid_input, [&] { return QMP::remove_doublet(vertex_at(m, 0., 0., 0.), m); },
                   T + " boundary vertex");
    // a doublet vertex far outside its quad flips one of the doublet faces; neither the
    // merge nor a diagonal collapse through it (corner at the midpoint or at the doublet
    // vertex, both outside the grid) is valid
    auto f = face_near(m, 0.5, 0.5, 0.);
    auto v = insert_doublet(halfedge_from(f, m, t, t, 0.), m, Point_3(3.0, -2.0, 0.));
    expect_refusal(m, ft.map, Status::inversion, [&] { return QMP::remove_doublet(v, m); }, T + " flipped doublet");
    QMP_EXPECT_EQ(QMP::remove_doublets(m), 0u, T << ": remove_doublets skips the refused doublet");
  }
  // A doublet vertex at the grid corner (1, 0) flips a doublet face, so the merged quad is
  // refused against its reference normal. The fallback collapses that face along its diagonal
  // through the doublet vertex: the same connectivity as the merge, with the opposite corner
  // (2/3, 1/3) moved to the midpoint (5/6, 1/6) of it and the doublet vertex.
  {
    Mesh m;
    QMP::make_quad_grid(3, 3, m);
    const auto hist = valence_histogram(m);
    auto f = face_near(m, 0.5, 0.5, 0.);
    auto v = insert_doublet(halfedge_from(f, m, t, t, 0.), m, Point_3(1.0, 0.0, 0.));
    const QMP::Operation_result r = QMP::remove_doublet(v, m);
    QMP_EXPECT(bool(r), T << ": flipped doublet not removed by the fallback: " << r);
    QMP_EXPECT_EQ(count_faces(m), 9u, T);
    QMP_EXPECT_EQ(count_vertices(m), 16u, T);
    QMP_EXPECT_EQ(count_edges(m), 24u, T);
    QMP_EXPECT_EQ(hist_str(valence_histogram(m)), hist_str(hist), T << ": valences of the grid");
    QMP_EXPECT(vertex_at(m, 5. / 6., 1. / 6., 0.) != boost::graph_traits<Mesh>::null_vertex(), T << ": the moved corner");
    QMP_EXPECT(vertex_at(m, u, t, 0.) == boost::graph_traits<Mesh>::null_vertex(), T << ": the corner has moved");
    QMP_EXPECT(vertex_at(m, 1., 0., 0.) != boost::graph_traits<Mesh>::null_vertex(), T << ": the grid corner stays");
    const QMP::Mesh_validity mv = QMP::check_mesh_validity(m);
    QMP_EXPECT(mv.is_valid_quad_mesh(), T << ": " << mv.first_problem());
  }
}

// An edge whose endpoints are at the given points.
template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor edge_between(const Mesh& m, const Point_3& p, const Point_3& q)
{
  for(auto h : halfedges(m))
    if(get(CGAL::vertex_point, m, source(h, m)) == p && get(CGAL::vertex_point, m, target(h, m)) == q) return h;
  return boost::graph_traits<Mesh>::null_halfedge();
}

template <class Mesh>
void test_polychord()
{
  const std::string T = mesh_name<Mesh>();
  // Open polychord of a 4 x 3 grid (a column of 3 quads): becomes a 3 x 3 grid.
  {
    Mesh m;
    QMP::make_quad_grid(4, 3, m, 4., 3.);
    auto h = edge_between(m, Point_3(1, 1, 0), Point_3(2, 1, 0));
    QMP_EXPECT(h != boost::graph_traits<Mesh>::null_halfedge(), T);
    const QMP::Operation_result r = QMP::collapse_polychord(h, m);
    QMP_EXPECT(bool(r), T << ": open polychord refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 9u, T);
    QMP_EXPECT_EQ(count_vertices(m), 16u, T);
    QMP_EXPECT_EQ(count_edges(m), 24u, T);
    expect_valid(m, 1, 1, T + " open polychord");
    std::map<std::size_t, std::size_t> expected{ { 2, 4 }, { 3, 8 }, { 4, 4 } };
    QMP_EXPECT_EQ(hist_str(valence_histogram(m)), hist_str(expected), T << ": valences of a 3 x 3 grid");
    QMP_EXPECT(vertex_at(m, 1.5, 0., 0.) != boost::graph_traits<Mesh>::null_vertex(), T << ": border edge collapsed to its midpoint");
    QMP_EXPECT(vertex_at(m, 1.5, 1., 0.) != boost::graph_traits<Mesh>::null_vertex(), T << ": crossed edge collapsed to its midpoint");
  }
  // Closed polychord of a 6 x 4 torus: becomes a 5 x 4 torus.
  {
    Mesh m;
    QMP::make_quad_torus(6, 4, m);
    const QMP::Operation_result r = QMP::collapse_polychord(halfedge(*faces(m).begin(), m), m);
    QMP_EXPECT(bool(r), T << ": closed polychord refused: " << r);
    const std::size_t F = count_faces(m);
    QMP_EXPECT(F == 20u || F == 18u, T << ": faces after collapsing a torus polychord: " << F);
    expect_valid(m, 0, 0, T + " closed polychord");
    std::map<std::size_t, std::size_t> expected{ { 4, F } };
    QMP_EXPECT_EQ(hist_str(valence_histogram(m)), hist_str(expected), T << ": all valences 4");
  }
  // Open polychord of a cylinder (along the axis): one column fewer, two boundary loops.
  {
    Mesh m;
    QMP::make_quad_open_cylinder(8, 3, m);
    auto h = edge_between(m, get(CGAL::vertex_point, m, *vertices(m).begin()), Point_3(std::cos(2 * CGAL_PI / 8), std::sin(2 * CGAL_PI / 8), 0.));
    if(h == boost::graph_traits<Mesh>::null_halfedge())
      for(auto g : halfedges(m)) if(is_border(g, m)) { h = g; break; }
    const QMP::Operation_result r = QMP::collapse_polychord(h, m);
    QMP_EXPECT(bool(r), T << ": cylinder polychord refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 21u, T);
    QMP_EXPECT_EQ(count_vertices(m), 28u, T);
    expect_valid(m, 0, 2, T + " cylinder polychord");
  }
  // Feature edges along the side of the polychord stay; the merged side keeps the flag.
  {
    Mesh m;
    QMP::make_quad_grid(4, 3, m, 4., 3.);
    Features<Mesh> ft(m);
    for(auto e : edges(m))
    {
      const Point_3 p = get(CGAL::vertex_point, m, source(e, m)), q = get(CGAL::vertex_point, m, target(e, m));
      if(p.x() == 1. && q.x() == 1.) put(ft.map, e, true); // the line x = 1, a side of the column [1, 2]
    }
    QMP_EXPECT_EQ(ft.count(m), 3u, T);
    auto h = edge_between(m, Point_3(1, 1, 0), Point_3(2, 1, 0));
    const QMP::Operation_result r = QMP::collapse_polychord(h, m, CGAL::parameters::edge_is_constrained_map(ft.map));
    QMP_EXPECT(bool(r), T << ": polychord along a feature refused: " << r);
    QMP_EXPECT_EQ(ft.count(m), 3u, T << ": feature edges kept");
    QMP_EXPECT(vertex_at(m, 1., 1., 0.) != boost::graph_traits<Mesh>::null_vertex(), T << ": feature vertex did not move");
    expect_valid(m, 1, 1, T + " polychord along a feature");
  }
  // A collapse that creates a doublet removes it in the same transaction: two quad
  // vertex merges leave the adjacent vertices (2,2) and (3,2) of a 6 x 6 grid with
  // valence 3; collapsing the column [2,3] merges them into a valence-2 vertex.
  {
    Mesh m;
    QMP::make_quad_grid(6, 6, m, 6., 6.);
    QMP_EXPECT(bool(QMP::collapse_diagonal(edge_between(m, Point_3(1, 2, 0), Point_3(1, 1, 0)), m)), T);
    QMP_EXPECT(bool(QMP::collapse_diagonal(edge_between(m, Point_3(3, 1, 0), Point_3(4, 1, 0)), m)), T);
    move_vertex(m, 2., 3., Point_3(2, 3.4, 0)); // keeps the merged quad of the doublet convex
    move_vertex(m, 3., 3., Point_3(3, 3.4, 0));
    QMP_EXPECT_EQ(valence_of(vertex_at(m, 2., 2., 0.), m), 3u, T);
    QMP_EXPECT_EQ(valence_of(vertex_at(m, 3., 2., 0.), m), 3u, T);
    QMP_EXPECT_EQ(count_faces(m), 34u, T);
    QMP_EXPECT_EQ(count_vertices(m), 47u, T);
    auto h = edge_between(m, Point_3(2, 2, 0), Point_3(3, 2, 0));
    QMP_EXPECT_EQ(QMP::polychord(h, m).faces.size(), 6u, T);
    const QMP::Operation_result r = QMP::collapse_polychord(h, m);
    QMP_EXPECT(bool(r), T << ": collapse with a doublet refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 27u, T << ": 6 quads of the polychord and one of the doublet");
    QMP_EXPECT_EQ(count_vertices(m), 39u, T << ": 7 crossed edges and the doublet vertex");
    QMP_EXPECT(vertex_at(m, 2.5, 2., 0.) == boost::graph_traits<Mesh>::null_vertex(), T << ": the doublet vertex is gone");
    expect_valid(m, 1, 1, T + " polychord collapse with doublet removal");
    for(auto v : vertices(m))
      QMP_EXPECT(QMP::internal::Operators::is_border_vertex(v, m) || valence_of(v, m) >= 3, T << ": interior vertex of valence < 3 left");
  }
  // Refusals.
  {
    Mesh m; // the ring of a unit cube: every merged vertex would get valence 2
    QMP::make_quad_cube(1, m);
    Features<Mesh> ft(m);
    expect_refusal(m, ft.map, Status::degenerate, [&] { return QMP::collapse_polychord(halfedge(*faces(m).begin(), m), m); },
                   T + " cube ring");
  }
  {
    Mesh m; // one row: the vertical edges join the two sides of the boundary
    QMP::make_quad_grid(3, 1, m, 3., 1.);
    Features<Mesh> ft(m);
    auto h = edge_between(m, Point_3(1, 0, 0), Point_3(1, 1, 0));
    expect_refusal(m, ft.map, Status::boundary, [&] { return QMP::collapse_polychord(h, m); }, T + " row of a one-row grid");
    // the middle column (one quad, two border crossed edges) collapses: a 2 x 1 grid
    auto g = edge_between(m, Point_3(1, 0, 0), Point_3(2, 0, 0));
    const QMP::Operation_result r = QMP::collapse_polychord(g, m);
    QMP_EXPECT(bool(r), T << ": one-quad column refused: " << r);
    QMP_EXPECT_EQ(count_faces(m), 2u, T);
    QMP_EXPECT_EQ(count_vertices(m), 6u, T);
    expect_valid(m, 1, 1, T + " one-quad column");
    // a single quad left: its polychords are bridges (both sides on the border)
    QMP::make_quad_grid(1, 1, m);
    Features<Mesh> ft1(m);
    expect_refusal(m, ft1.map, Status::topology_change, [&] { return QMP::collapse_polychord(halfedge(*faces(m).begin(), m), m); },
                   T + " single quad");
  }
  {
    Mesh m; // cube with its sharp edges as features: every polychord crosses cube-edge segments that join a
            // cube corner (a feature corner) to an edge midpoint, which must not merge (seed 4.2.4.6)
    QMP::make_quad_cube(2, m);
    Features<Mesh> ft(m);
    for(auto e : edges(m))
    {
      const Point_3 p = get(CGAL::vertex_point, m, source(e, m)), q = get(CGAL::vertex_point, m, target(e, m));
      int on = 0;
      for(int k = 0; k < 3; ++k) on += ((p[k] == 0. || p[k] == 1.) && p[k] == q[k]) ? 1 : 0;
      if(on >= 2) put(ft.map, e, true);
    }
    QMP_EXPECT_EQ(ft.count(m), 24u, T << ": cube edges");
    auto np = CGAL::parameters::edge_is_constrained_map(ft.map);
    expect_refusal(m, ft.map, Status::feature_violation, [&] { return QMP::collapse_polychord(halfedge(*faces(m).begin(), m), m, np); },
                   T + " polychord crossing features");
  }
  {
    Mesh m; // 3 x 3 torus: collapsing a polychord leaves a 2 x 3 torus whose quads share two edges
    QMP::make_quad_torus(3, 3, m);
    Features<Mesh> ft(m);
    expect_refusal(m, ft.map, Status::topology_change, [&] { return QMP::collapse_polychord(halfedge(*faces(m).begin(), m), m); },
                   T + " 3 x 3 torus");
  }
  {
    Mesh m; // a folded grid: collapsing the middle column flips the quads next to it
    QMP::make_quad_grid(3, 1, m, 3., 1.);
    Features<Mesh> ft(m);
    move_vertex(m, 1., 0., Point_3(1., 0., 0.)); // (no-op, keeps the layout explicit)
    put(get(CGAL::vertex_point, m), vertex_at(m, 2., 0., 0.), Point_3(2.9, 0., 0.));
    put(get(CGAL::vertex_point, m), vertex_at(m, 2., 1., 0.), Point_3(2.9, 1., 0.));
    put(get(CGAL::vertex_point, m), vertex_at(m, 1., 0., 0.), Point_3(0.1, 0., 0.));
    put(get(CGAL::vertex_point, m), vertex_at(m, 1., 1., 0.), Point_3(0.1, 1., 0.));
    // column [0.1, 2.9] collapses to x = 1.5: the left column [0, 0.1] keeps its shape, fine;
    // but now make the left column's outer side lie beyond the midpoint
    put(get(CGAL::vertex_point, m), vertex_at(m, 0., 0., 0.), Point_3(-0.0, 0., 0.));
    put(get(CGAL::vertex_point, m), vertex_at(m, 0., 1., 0.), Point_3(1.7, 1., 0.));
    auto g = edge_between(m, Point_3(0.1, 0, 0), Point_3(2.9, 0, 0));
    QMP_EXPECT(g != boost::graph_traits<Mesh>::null_halfedge(), T);
    expect_refusal(m, ft.map, Status::inversion, [&] { return QMP::collapse_polychord(g, m); }, T + " folded column");
  }
  {
    Mesh m; // a polychord through a triangle
    QMP::make_quad_grid(3, 3, m, 3., 3.);
    Features<Mesh> ft(m);
    auto f = face_near(m, 1.5, 2.5, 0.);
    auto hf = halfedge(f, m);
    CGAL::Euler::split_face(hf, next(next(hf, m), m), m);
    auto h = edge_between(m, Point_3(1, 1, 0), Point_3(2, 1, 0));
    expect_refusal(m, ft.map, Status::not_quad, [&] { return QMP::collapse_polychord(h, m); }, T + " triangle on the polychord");
  }
  // A self-adjacent polychord (its two sides touch): quad vertex merges on a torus
  // bend polychords until one runs along itself; its collapse removes all its quads.
  {
    Mesh m;
    QMP::make_quad_torus(8, 8, m);
    bool collapsed = false;
    for(int k = 0; k < 12 && !collapsed; ++k)
    {
      for(auto f : faces(m))
        if(QMP::collapse_diagonal(halfedge(f, m), m)) break;
      std::vector<QMP::Polychord<Mesh>> pcs;
      QMP::polychords(m, std::back_inserter(pcs));
      for(const auto& p : pcs)
      {
        if(!p.is_self_adjacent || p.is_self_intersecting) continue;
        const std::size_t F = count_faces(m), V = count_vertices(m);
        Features<Mesh> ft(m);
        const Full_state before = full_state(m, ft.map);
        const QMP::Operation_result r = QMP::collapse_polychord(p.halfedges[0], m);
        if(!r)
        {
          QMP_EXPECT(full_state(m, ft.map) == before, T << ": refused self-adjacent collapse changed the mesh");
          continue;
        }
        QMP_EXPECT(F - count_faces(m) >= p.faces.size(), T << ": self-adjacent collapse removed " << F - count_faces(m));
        QMP_EXPECT(V - count_vertices(m) >= p.halfedges.size() / 2, T << ": vertices removed " << V - count_vertices(m));
        expect_valid(m, 0, 0, T + " self-adjacent polychord");
        collapsed = true;
        break;
      }
    }
    QMP_EXPECT(collapsed, T << ": no self-adjacent polychord was collapsed");
  }
  // Self-intersecting polychords (seed 4.2.4.4): a quad vertex merge on a cube
  // swaps two polychords and makes one of them self-intersecting; its collapse
  // removes each of its distinct quads once (the quad where it crosses itself
  // collapses both ways: its four corners merge). Exact counts on the 2 x 2 cube:
  // test_operators_features.cpp.
  {
    Mesh m;
    QMP::make_quad_cube(3, m);
    bool found = false;
    for(int k = 0; k < 10 && !found; ++k)
    {
      for(auto f : faces(m))
        if(QMP::collapse_diagonal(halfedge(f, m), m)) break;
      std::vector<QMP::Polychord<Mesh>> pcs;
      QMP::polychords(m, std::back_inserter(pcs));
      for(const auto& p : pcs)
        if(p.is_self_intersecting)
        {
          Features<Mesh> ft(m);
          const Full_state before = full_state(m, ft.map);
          const std::size_t F = count_faces(m);
          const std::size_t distinct = std::set<typename boost::graph_traits<Mesh>::face_descriptor>(p.faces.begin(), p.faces.end()).size();
          QMP_EXPECT(distinct < p.faces.size(), T << ": a self-intersecting polychord visits a quad twice");
          const QMP::Operation_result r = QMP::collapse_polychord(p.halfedges[0], m, CGAL::parameters::edge_is_constrained_map(ft.map));
          if(!r)
          {
            QMP_EXPECT(full_state(m, ft.map) == before, T << ": refused self-intersecting collapse changed the mesh");
            continue;
          }
          QMP_EXPECT(F - count_faces(m) >= distinct, T << ": self-intersecting collapse removed " << F - count_faces(m)
                                                       << " faces, " << distinct << " distinct quads");
          expect_valid(m, 2, 0, T + " self-intersecting polychord");
          found = true;
          break;
        }
    }
    QMP_EXPECT(found, T << ": no self-intersecting polychord was produced and collapsed");
  }
}

int main()
{
  test_collapse_diagonal<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_collapse_diagonal<Polyhedron>());
  test_doublets<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_doublets<Polyhedron>());
  test_polychord<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_polychord<Polyhedron>());
  return report("test_operators_exact");
}
