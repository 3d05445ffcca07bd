// SPDX-License-Identifier: GPL-3.0-or-later
//
// qcoarsen(): exact and property checks on generated meshes (torus, cube,
// grid with boundary, CAD-like cube with feature edges), on Surface_mesh and
// Polyhedron_3: valid quad-only manifold, same topology, no inverted quad,
// monotone face count, stop conditions, determinism, cancel.

#include "test_error_bound.h"
#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/curvature_attributes.h>
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/qcoarsen.h>
#include <CGAL/Quad_mesh_processing/internal/spatially_sorted_copy.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <functional>
#include <limits>
#include <map>
#include <set>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

// Records the face counts the visitor sees; cancels after `cancel_after` operations (0: never).
struct Recording_visitor : QMP::Quad_coarsening_visitor_base
{
  std::size_t started = 0, ops = 0, refusals = 0, cancel_after = 0, last = 0;
  bool monotone = true, finished = false;
  template <class Mesh>
  bool on_started(const Mesh&, std::size_t f) { started = last = f; return true; }
  template <class Mesh>
  bool on_operation(const Mesh& m, QMP::Coarsening_operation, std::size_t f)
  {
    ++ops;
    if(f >= last) monotone = false;
    if(ops % 97 == 1 && f != count_faces(m)) monotone = false; // the count the visitor sees is the real one
    last = f;
    return cancel_after == 0 || ops < cancel_after;
  }
  void on_refused(QMP::Coarsening_operation, QMP::Operation_status) { ++refusals; }
  void on_finished(const QMP::Simplification_report&) { finished = true; }
};

struct Topo
{
  long euler = 0;
  std::size_t loops = 0, components = 0;
};
template <class Mesh>
Topo topo(const Mesh& m)
{
  const auto s = QMP::compute_statistics(m);
  return Topo{ s.euler_characteristic, s.boundary_loops, s.connected_components };
}

// The invariants every run must keep; returns the statistics of the result.
template <class Mesh, class NP>
QMP::Quad_mesh_statistics run_checked(Mesh& m, const std::string& what, std::size_t target, const NP& np,
                                     QMP::Simplification_report* out = nullptr, Recording_visitor* vout = nullptr,
                                     unsigned int seed = 3u)
{
  const Topo t0 = topo(m);
  const std::size_t f0 = count_faces(m);
  Recording_visitor vis;
  if(vout) vis.cancel_after = vout->cancel_after;
  const QMP::Simplification_report r =
      QMP::qcoarsen(m, np.visitor(std::ref(vis)).random_seed(seed));
  const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  const Topo t1 = topo(m);
  QMP_EXPECT_EQ(t1.euler, t0.euler, what << ": Euler characteristic");
  QMP_EXPECT_EQ(t1.loops, t0.loops, what << ": boundary loops");
  QMP_EXPECT_EQ(t1.components, t0.components, what << ": components");
  const auto s = QMP::compute_statistics(m);
  QMP_EXPECT(s.scaled_jacobian.min > 0., what << ": min scaled Jacobian " << s.scaled_jacobian.min);
  QMP_EXPECT_EQ(r.faces_before, f0, what << ": report faces before");
  QMP_EXPECT_EQ(r.faces_after, count_faces(m), what << ": report faces after");
  QMP_EXPECT(vis.monotone, what << ": the face count seen by the visitor must decrease at every operation");
  QMP_EXPECT_EQ(vis.started, f0, what << ": on_started");
  QMP_EXPECT(vis.finished, what << ": on_finished");
  QMP_EXPECT_EQ(vis.ops, r.qe_merges + r.qu_merges, what << ": one on_operation per applied operation");
  QMP_EXPECT_EQ(vis.refusals, r.total_refusals(), what << ": one on_refused per refusal");
  if(r.stop_reason == QMP::Simplification_report::target_reached)
  {
    QMP_EXPECT(r.faces_after <= target && r.faces_after + 4 > target,
               what << ": target " << target << " reached within one operation, got " << r.faces_after);
  }
  else if(r.stop_reason == QMP::Simplification_report::queue_empty)
    QMP_EXPECT(r.faces_after > target, what << ": queue empty before the target");
  std::cout << what << ": " << f0 << " -> " << r.faces_after << " faces, qe " << r.qe_merges << ", qu " << r.qu_merges
            << ", ideal " << s.valence.percent_ideal << " %, SJ min " << s.scaled_jacobian.min << " median "
            << s.scaled_jacobian.median << ", " << r.time_total << " s" << std::endl;
  if(out) *out = r;
  if(vout) *vout = vis;
  return s;
}

template <class Mesh>
void test_torus()
{
  const std::string what = std::string("torus 24x16, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_torus(24, 16, m, 2., 0.7);
  QMP::Simplification_report r;
  const auto s = run_checked(m, what, 96, QMP::parameters::target_face_count(std::size_t(96)), &r);
  QMP_EXPECT(r.stop_reason == QMP::Simplification_report::target_reached, what << ": target reached");
  QMP_EXPECT(s.valence.percent_ideal >= 90., what << ": ideal vertices " << s.valence.percent_ideal);
}

template <class Mesh>
void test_torus_regular_steps()
{
  // A small regular torus halved.
  const std::string what = std::string("torus 12x8 regularity, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_torus(12, 8, m, 2., 0.7);
  const auto s = run_checked(m, what, 48, QMP::parameters::target_face_count(std::size_t(48)));
  // measured 87.5 % (6 extraordinary vertices of 48): qeMerge zippers leave a few valence 3/5 pairs
  QMP_EXPECT(s.valence.percent_ideal >= 85., what << ": ideal vertices " << s.valence.percent_ideal);
}

template <class Mesh>
void test_cube()
{
  const std::string what = std::string("cube 8x8, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_cube(8, m);
  QMP::Simplification_report r;
  run_checked(m, what, 24, QMP::parameters::target_face_count(std::size_t(24)), &r);
  QMP_EXPECT(r.faces_after <= 48, what << ": reaches a small face count, got " << r.faces_after);
}

template <class Mesh>
void test_grid()
{
  const std::string what = std::string("grid 16x16, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_grid(16, 16, m, 16., 16.);
  QMP::Simplification_report r;
  const auto s = run_checked(m, what, 64, QMP::parameters::target_face_count(std::size_t(64)), &r);
  QMP_EXPECT(r.faces_after <= 96, what << ": face count " << r.faces_after);
  // the grid is planar: every vertex stays in z = 0
  for(auto v : vertices(m)) QMP_EXPECT(std::fabs(get(CGAL::vertex_point, m, v).z()) < 1e-12, what << ": planar");
  (void)s;
}

// feature graph: corners (feature degree != 2) and curves (chains of feature edges between corners, or loops)
template <class Mesh, class ECM>
std::pair<std::size_t, std::size_t> feature_graph(const Mesh& m, const ECM& ecm, std::size_t& n_edges)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor V;
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor H;
  std::map<V, std::size_t> deg;
  n_edges = 0;
  for(auto e : edges(m))
    if(get(ecm, e)) { ++n_edges; ++deg[source(e, m)]; ++deg[target(e, m)]; }
  std::size_t corners = 0;
  for(const auto& d : deg) if(d.second != 2) ++corners;
  // curves: walk from each corner along each feature edge
  std::set<std::pair<V, V>> used;
  std::size_t curves = 0;
  for(const auto& d : deg)
  {
    if(d.second == 2) continue;
    for(H h : CGAL::halfedges_around_source(d.first, m))
    {
      if(!get(ecm, edge(h, m))) continue;
      const V a = source(h, m), b = target(h, m);
      if(used.count(std::make_pair(a, b))) continue;
      ++curves;
      H k = h;
      for(;;)
      {
        used.insert(std::make_pair(source(k, m), target(k, m)));
        used.insert(std::make_pair(target(k, m), source(k, m)));
        const V t = target(k, m);
        if(deg[t] != 2) break;
        H nk = k;
        for(H o : CGAL::halfedges_around_source(t, m))
          if(get(ecm, edge(o, m)) && target(o, m) != source(k, m)) { nk = o; break; }
        if(nk == k) break;
        k = nk;
      }
    }
  }
  return { corners, curves };
}

template <class Mesh>
void test_feature_cube()
{
  const std::string what = std::string("feature cube 6x6, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_cube(6, m, 6.);
  auto ecm = get(CGAL::dynamic_edge_property_t<bool>(), m);
  auto vpm = get(CGAL::vertex_point, m);
  auto normal = [&](typename boost::graph_traits<Mesh>::face_descriptor f) {
    const auto q = QMP::internal::Operators::quad_points<decltype(vpm)>(f, m, vpm);
    return CGAL::cross_product(q[2] - q[0], q[3] - q[1]);
  };
  for(auto e : edges(m))
  {
    const auto n1 = normal(face(halfedge(e, m), m)), n2 = normal(face(opposite(halfedge(e, m), m), m));
    put(ecm, e, n1 * n2 < 0.5 * std::sqrt(n1.squared_length() * n2.squared_length()));
  }
  std::size_t e0 = 0, e1 = 0;
  const auto g0 = feature_graph(m, ecm, e0);
  QMP_EXPECT_EQ(g0.first, std::size_t(8), what << ": 8 corners before");
  QMP_EXPECT_EQ(g0.second, std::size_t(12), what << ": 12 curves before");
  QMP_EXPECT_EQ(e0, std::size_t(72), what << ": 72 feature edges before");
  QMP::Simplification_report r;
  run_checked(m, what, 54, QMP::parameters::target_face_count(std::size_t(54), CGAL::parameters::edge_is_constrained_map(ecm)), &r);
  const auto g1 = feature_graph(m, ecm, e1);
  QMP_EXPECT_EQ(g1.first, g0.first, what << ": same number of feature corners");
  QMP_EXPECT_EQ(g1.second, g0.second, what << ": same number of feature curves");
  // the qeMerges contract feature edges (the curves get coarser with the mesh: 72 -> 36 here; when
  // qcoarsen() queued no candidate that contracts one, the curves kept their 72 edges)
  QMP_EXPECT(e1 <= 48 && e1 >= 12, what << ": feature edges " << e0 << " -> " << e1);
  // corners stay at the cube's corners
  std::size_t at_corner = 0;
  for(auto v : vertices(m))
  {
    const auto p = get(vpm, v);
    if((p.x() == 0. || p.x() == 6.) && (p.y() == 0. || p.y() == 6.) && (p.z() == 0. || p.z() == 6.)) ++at_corner;
  }
  QMP_EXPECT_EQ(at_corner, std::size_t(8), what << ": the 8 corners do not move");
  std::cout << what << ": feature edges " << e0 << " -> " << e1 << ", corners " << g1.first << ", curves " << g1.second << std::endl;
}

// The quality guard of the quMerge (with the quad merged from a removed doublet) and of
// the qeMerge: the linear split of a triangulated n x n cube (worst scaled Jacobian 0.6,
// sharp edges as features) simplified to 1/4 keeps every quad at or above 0.3. Without the
// qeMerge guard and the merged doublet quads, n = 4 gave 0.284 and n = 6 gave 0.211.
template <class Mesh>
void test_feature_quality()
{
  for(std::size_t n : { std::size_t(4), std::size_t(6) })
  {
    const std::string what = "split triangulated cube " + std::to_string(n) + ", " + mesh_name<Mesh>();
    Mesh m;
    QMP::make_quad_cube(n, m, double(n));
    CGAL::Polygon_mesh_processing::triangulate_faces(m);
    auto ecm = get(CGAL::dynamic_edge_property_t<bool>(), m);
    for(auto e : edges(m)) put(ecm, e, false);
    CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 30., ecm);
    QMP::linear_quad_split(m, CGAL::parameters::edge_is_constrained_map(ecm));
    const double before = QMP::compute_statistics(m).scaled_jacobian.min;
    QMP_EXPECT_NEAR(before, 0.6, 1e-9, what << ": worst scaled Jacobian of the split");
    std::size_t e0 = 0, e1 = 0;
    const auto g0 = feature_graph(m, ecm, e0);
    const std::size_t target = count_faces(m) / 4;
    QMP::Simplification_report r;
    const auto s = run_checked(m, what, target,
                               QMP::parameters::target_face_count(target, CGAL::parameters::edge_is_constrained_map(ecm)), &r);
    // the target is reached: the qeMerges contract the feature edges of the split (when none was
    // queued, n = 4 stopped at 176 faces, target 144, with no candidate left)
    QMP_EXPECT(r.faces_after <= target, what << ": the target " << target << " is reached, " << r.faces_after << " left");
    QMP_EXPECT(r.stop_reason == QMP::Simplification_report::target_reached, what << ": stopped by the target");
    QMP_EXPECT(s.scaled_jacobian.min >= 0.3, what << ": worst scaled Jacobian " << s.scaled_jacobian.min << ", expected >= 0.3");
    QMP_EXPECT(r.quality_refusals > 0, what << ": the guard refused candidates");
    const auto g1 = feature_graph(m, ecm, e1);
    QMP_EXPECT_EQ(g1.first, g0.first, what << ": feature corners");
    QMP_EXPECT_EQ(g1.second, g0.second, what << ": feature curves");
  }
}

// The worst corner between two constrained (feature or border) edges over the quads of m:
// the sine of the corner angle, signed by the Newell normal of the quad (1 if there is none).
template <class Mesh, class ECM>
double worst_constrained_corner(const Mesh& m, const ECM& ecm)
{
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor H;
  auto vpm = get(CGAL::vertex_point, m);
  auto constrained = [&](H h) { return get(ecm, edge(h, m)) || is_border(opposite(h, m), m); };
  double worst = 1.;
  for(auto f : faces(m))
  {
    CGAL::Epick::Vector_3 n(0., 0., 0.);
    for(H h : CGAL::halfedges_around_face(halfedge(f, m), m))
    {
      const auto p = get(vpm, source(h, m)), q = get(vpm, target(h, m));
      n = n + CGAL::Epick::Vector_3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                                    (p.x() - q.x()) * (p.y() + q.y()));
    }
    n = n / std::sqrt(n.squared_length());
    for(H h : CGAL::halfedges_around_face(halfedge(f, m), m))
    {
      if(!constrained(h) || !constrained(next(h, m))) continue;
      const auto v = get(vpm, target(h, m));
      const auto e1 = get(vpm, target(next(h, m), m)) - v, e2 = get(vpm, source(h, m)) - v;
      worst = (std::min)(worst, (CGAL::cross_product(e1, e2) * n) / std::sqrt(e1.squared_length() * e2.squared_length()));
    }
  }
  return worst;
}

// Structural corners: a fold (two planes at a dihedral of 147 degrees, the crease slightly
// wavy) triangulated with skinny triangles along the crease (crease vertices 0.25 apart, the
// next rows 1 apart), split
// and simplified to 1/4 with the crease as a feature. The split quads of the skinny triangles
// are bad (0.24), and they must not excuse a corner between two constrained edges that is
// flat: such a corner (a quad alone on one side of the straight crease) stays flat, because
// the smoothing keeps crease and border vertices on their lines. Every such corner keeps a
// sine of at least min(0.3, the worst one of the input). Without the separate comparison of
// these corners in the quality guards, the worst was 0.011 here (0.9998 with it).
template <class Mesh>
void test_structural_corners()
{
  const std::string what = std::string("fold with a skinny crease, ") + mesh_name<Mesh>();
  typedef CGAL::Epick::Point_3 Point;
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> tris;
  const int n = 40, rows = 4; // crease vertices 0..n at x = i / 4; rows k = 1..rows per side at x = j, y = +-k, z = -0.3 k
  for(int i = 0; i <= n; ++i) pts.push_back(Point(0.25 * i, 0., 0.03 * std::sin(0.7 * i)));
  auto row_vertex = [&](int side, int k, int j) { return std::size_t(n + 1 + ((side * rows + (k - 1)) * (n / 4 + 1)) + j); };
  for(int side = 0; side < 2; ++side)
    for(int k = 1; k <= rows; ++k)
      for(int j = 0; j <= n / 4; ++j) pts.push_back(Point(double(j), side == 0 ? double(k) : -double(k), -0.3 * k));
  for(int side = 0; side < 2; ++side)
  {
    auto tri = [&](std::size_t a, std::size_t b, std::size_t c) {
      if(side == 0) tris.push_back({ a, b, c });
      else tris.push_back({ a, c, b });
    };
    // the crease fans: crease vertices 4j .. 4j+4 to the row vertex j (or j+1)
    for(int j = 0; j < n / 4; ++j)
    {
      for(int i = 4 * j; i < 4 * j + 2; ++i) tri(std::size_t(i), std::size_t(i + 1), row_vertex(side, 1, j));
      tri(std::size_t(4 * j + 2), row_vertex(side, 1, j + 1), row_vertex(side, 1, j));
      for(int i = 4 * j + 2; i < 4 * j + 4; ++i) tri(std::size_t(i), std::size_t(i + 1), row_vertex(side, 1, j + 1));
    }
    for(int k = 1; k < rows; ++k)
      for(int j = 0; j < n / 4; ++j)
      {
        tri(row_vertex(side, k, j), row_vertex(side, k, j + 1), row_vertex(side, k + 1, j + 1));
        tri(row_vertex(side, k, j), row_vertex(side, k + 1, j + 1), row_vertex(side, k + 1, j));
      }
  }
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, tris, m);
  QMP_EXPECT(CGAL::is_valid_polygon_mesh(m) && count_faces(m) == tris.size(), what << ": the fold is a valid mesh");
  auto ecm = get(CGAL::dynamic_edge_property_t<bool>(), m);
  std::size_t crease = 0;
  for(auto e : edges(m))
  {
    const auto p = get(CGAL::vertex_point, m, source(e, m)), q = get(CGAL::vertex_point, m, target(e, m));
    put(ecm, e, p.y() == 0. && q.y() == 0.);
    crease += (p.y() == 0. && q.y() == 0.) ? 1 : 0;
  }
  QMP_EXPECT_EQ(crease, std::size_t(n), what << ": crease edges");
  QMP::linear_quad_split(m, CGAL::parameters::edge_is_constrained_map(ecm));
  const double worst_quad_before = QMP::compute_statistics(m).scaled_jacobian.min;
  const double before = worst_constrained_corner(m, ecm);
  QMP_EXPECT(worst_quad_before < 0.3, what << ": the split has bad quads (" << worst_quad_before << ")");
  const std::size_t target = count_faces(m) / 4;
  run_checked(m, what, target, QMP::parameters::target_face_count(target, CGAL::parameters::edge_is_constrained_map(ecm)));
  const double after = worst_constrained_corner(m, ecm);
  std::cout << what << ": worst quad of the split " << worst_quad_before << ", worst constrained corner " << before
            << " -> " << after << std::endl;
  QMP_EXPECT(after >= (std::min)(0.3, before) - 1e-9,
             what << ": worst corner between constrained edges " << after << ", expected >= min(0.3, " << before << ")");
}

template <class Mesh>
void test_determinism_and_cancel()
{
  const std::string what = std::string("split icosahedron, ") + mesh_name<Mesh>();
  Mesh m1, m2;
  QMP::make_split_icosahedron(3, m1);
  QMP::make_split_icosahedron(3, m2);
  const std::size_t f0 = count_faces(m1);
  run_checked(m1, what + " run 1", f0 / 4, QMP::parameters::target_face_count(f0 / 4));
  run_checked(m2, what + " run 2", f0 / 4, QMP::parameters::target_face_count(f0 / 4));
  const Soup s1 = to_soup(m1), s2 = to_soup(m2);
  QMP_EXPECT(s1.faces == s2.faces, what << ": two runs give the same faces");
  QMP_EXPECT(s1.points == s2.points, what << ": two runs give the same points");

  // cancel after 25 operations
  Mesh m3;
  QMP::make_split_icosahedron(3, m3);
  Recording_visitor cv;
  cv.cancel_after = 25;
  QMP::Simplification_report r;
  run_checked(m3, what + " cancelled", f0 / 4, QMP::parameters::target_face_count(f0 / 4), &r, &cv);
  QMP_EXPECT(r.stop_reason == QMP::Simplification_report::cancelled, what << ": cancelled");
  QMP_EXPECT_EQ(cv.ops, std::size_t(25), what << ": exactly 25 operations before the cancel");

  // the error bound: a tiny bound allows (almost) nothing
  Mesh m4;
  QMP::make_split_icosahedron(3, m4);
  run_checked(m4, what + " error bound", f0 / 4,
              QMP::parameters::target_face_count(f0 / 4, QMP::parameters::max_relative_error(1e-3)), &r);
  QMP_EXPECT(r.max_vertex_error <= 1e-3, what << ": max vertex error " << r.max_vertex_error);
  QMP_EXPECT(r.error_bound_refusals > 0, what << ": the bound refused candidates");
}

// Concurrency: with CGAL::Parallel_tag (the default CGAL::Parallel_if_available_tag when TBB
// is linked) the reference of the final smoothing is built from a copy of the input on
// another thread; the result is identical to CGAL::Sequential_tag's, with and without
// feature edges (whose segments the copy must carry over).
template <class Mesh>
void test_concurrency()
{
#ifdef CGAL_LINKED_WITH_TBB
  const std::string what = std::string("parallel and sequential runs, ") + mesh_name<Mesh>();
  {
    Mesh m1, m2;
    QMP::make_split_icosahedron(3, m1);
    QMP::make_split_icosahedron(3, m2);
    const std::size_t target = count_faces(m1) / 4;
    const QMP::Simplification_report r1 = QMP::qcoarsen<CGAL::Sequential_tag>(m1, QMP::parameters::target_face_count(target));
    const QMP::Simplification_report r2 = QMP::qcoarsen(m2, QMP::parameters::target_face_count(target));
    QMP_EXPECT_EQ(r1.evaluations, r2.evaluations, what << ": evaluations");
    QMP_EXPECT(r1.qe_merges > 0 && r1.qu_merges > 0, what << ": both operators applied");
    const Soup s1 = to_soup(m1), s2 = to_soup(m2);
    QMP_EXPECT(s1.faces == s2.faces, what << ": the same faces");
    QMP_EXPECT(s1.points == s2.points, what << ": the same points");
  }
  {
    Mesh m[2];
    for(Mesh& mi : m)
    {
      QMP::make_quad_cube(6, mi, 6.);
      CGAL::Polygon_mesh_processing::triangulate_faces(mi);
    }
    auto e1 = get(CGAL::dynamic_edge_property_t<bool>(), m[0]);
    auto e2 = get(CGAL::dynamic_edge_property_t<bool>(), m[1]);
    for(auto e : edges(m[0])) put(e1, e, false);
    for(auto e : edges(m[1])) put(e2, e, false);
    CGAL::Polygon_mesh_processing::detect_sharp_edges(m[0], 30., e1);
    CGAL::Polygon_mesh_processing::detect_sharp_edges(m[1], 30., e2);
    QMP::linear_quad_split(m[0], CGAL::parameters::edge_is_constrained_map(e1));
    QMP::linear_quad_split(m[1], CGAL::parameters::edge_is_constrained_map(e2));
    const std::size_t target = count_faces(m[0]) / 4;
    const QMP::Simplification_report r1 = QMP::qcoarsen<CGAL::Sequential_tag>(
        m[0], QMP::parameters::target_face_count(target, CGAL::parameters::edge_is_constrained_map(e1)));
    const QMP::Simplification_report r2 = QMP::qcoarsen<CGAL::Parallel_tag>(
        m[1], QMP::parameters::target_face_count(target, CGAL::parameters::edge_is_constrained_map(e2)));
    QMP_EXPECT_EQ(r1.evaluations, r2.evaluations, what << ", features: evaluations");
    QMP_EXPECT(r1.smoothing_moves > 0, what << ", features: the final smoothing moved vertices");
    const Soup s1 = to_soup(m[0]), s2 = to_soup(m[1]);
    QMP_EXPECT(s1.faces == s2.faces, what << ", features: the same faces");
    QMP_EXPECT(s1.points == s2.points, what << ", features: the same points");
  }
  {
    // non-planar quads: the reference built on the other thread triangulates them along the
    // same diagonals (it was built from a copy of a copy, whose faces start at other corners:
    // 92 of the 94 points differed)
    Mesh m1, m2;
    QMP::make_quad_torus(24, 16, m1, 2., 0.7);
    QMP::make_quad_torus(24, 16, m2, 2., 0.7);
    const QMP::Simplification_report r1 = QMP::qcoarsen<CGAL::Sequential_tag>(m1, QMP::parameters::target_face_count(std::size_t(96)));
    const QMP::Simplification_report r2 = QMP::qcoarsen<CGAL::Parallel_tag>(m2, QMP::parameters::target_face_count(std::size_t(96)));
    QMP_EXPECT(r1.smoothing_moves > 0, what << ", torus: the final smoothing moved vertices");
    const Soup s1 = to_soup(m1), s2 = to_soup(m2);
    QMP_EXPECT(s1.faces == s2.faces, what << ", torus: the same faces");
    QMP_EXPECT(s1.points == s2.points, what << ", torus: the same points");
  }
#else
  std::cout << "qcoarsen concurrency test skipped: CGAL is not linked with TBB" << std::endl;
#endif
}

// Attribute awareness: with importance 3 on the left half of a 16 x 16 grid and 1 on the right
// half, D is three times larger on the left, so more faces stay there. On a regular grid every
// first operation of a region creates irregular vertices and the next ones nearby repair them,
// so a run grows from where it starts and the split between the halves varies much from one
// tie-breaking seed to the next (left 54-99 of 128 over seeds 0-5 with the default cost): the
// test sums 16 seeds. Measured (the same on Surface_mesh and Polyhedron_3): the seed's cost
// (irregular_vertex_factor 1) 1418 vs 618 faces; the default cost (factor 8), which weighs the
// valences more, 1245 vs 788; without the importance map 977 vs 1062.
template <class Mesh>
void test_importance()
{
  const std::string what = std::string("grid 16x16 with importance, ") + mesh_name<Mesh>();
  std::size_t sum[3][2] = { { 0, 0 }, { 0, 0 }, { 0, 0 } }; // seed's cost, default cost, no importance
  for(unsigned int seed = 0; seed < 16; ++seed)
    for(int variant = 0; variant < 3; ++variant)
    {
      Mesh m;
      QMP::make_quad_grid(16, 16, m, 16., 16.);
      auto vpm = get(CGAL::vertex_point, m);
      auto imp = get(CGAL::dynamic_face_property_t<double>(), m);
      auto cx = [&](typename boost::graph_traits<Mesh>::face_descriptor f) {
        double x = 0.;
        for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) x += 0.25 * get(vpm, target(h, m)).x();
        return x;
      };
      for(auto f : faces(m)) put(imp, f, cx(f) < 8. ? 3. : 1.);
      const std::string w = what + (variant == 0 ? " seed's cost" : variant == 1 ? " default cost" : " no importance") +
                            ", seed " + std::to_string(seed);
      if(variant == 0)
        run_checked(m, w, 128,
                    QMP::parameters::target_face_count(std::size_t(128), QMP::parameters::face_importance_map(
                                                           imp, QMP::parameters::irregular_vertex_factor(1.))),
                    nullptr, nullptr, seed);
      else if(variant == 1)
        run_checked(m, w, 128, QMP::parameters::target_face_count(std::size_t(128), QMP::parameters::face_importance_map(imp)),
                    nullptr, nullptr, seed);
      else
        run_checked(m, w, 128, QMP::parameters::target_face_count(std::size_t(128)), nullptr, nullptr, seed);
      for(auto f : faces(m)) sum[variant][cx(f) < 8. ? 0 : 1] += 1;
    }
  for(int variant = 0; variant < 3; ++variant)
    std::cout << what << (variant == 0 ? ", seed's cost: " : variant == 1 ? ", default cost: " : ", no importance: ")
              << sum[variant][0] << " faces on the important half, " << sum[variant][1] << " on the other (16 seeds)" << std::endl;
  QMP_EXPECT(2 * sum[0][0] > 3 * sum[0][1], what << ", seed's cost: the important half keeps 1.5 times as many faces: "
                                             << sum[0][0] << " vs " << sum[0][1]);
  QMP_EXPECT(4 * sum[1][0] > 5 * sum[1][1], what << ", default cost: the important half keeps more faces: "
                                                 << sum[1][0] << " vs " << sum[1][1]);
  QMP_EXPECT(4 * sum[2][0] < 5 * sum[2][1] && 4 * sum[2][1] < 5 * sum[2][0],
             what << ", no importance: the halves keep about as many faces: " << sum[2][0] << " vs " << sum[2][1]);
}

// The options beyond the seed: irregular_vertex_factor(1) is the seed's cost, local smoothing and
// edge rotations can be switched off; all keep every invariant; a factor below 1 is rejected with a clear error.
template <class Mesh>
void test_parameters()
{
  const std::string what = std::string("split icosahedron options, ") + mesh_name<Mesh>();
  Mesh m1, m2, m3;
  QMP::make_split_icosahedron(3, m1);
  QMP::make_split_icosahedron(3, m2);
  QMP::make_split_icosahedron(3, m3);
  const std::size_t f0 = count_faces(m1);
  QMP::Simplification_report r;
  run_checked(m1, what + " seed cost", f0 / 4,
              QMP::parameters::target_face_count(f0 / 4, QMP::parameters::irregular_vertex_factor(1.)), &r);
  QMP_EXPECT(r.stop_reason == QMP::Simplification_report::target_reached, what << ": seed cost reaches the target");
  run_checked(m2, what + " no local smoothing", f0 / 4,
              QMP::parameters::target_face_count(f0 / 4, QMP::parameters::local_smoothing_iterations(0u)), &r);
  QMP_EXPECT(r.stop_reason == QMP::Simplification_report::target_reached, what << ": no smoothing reaches the target");
  // edge rotations: applied by default (the split icosahedron has many valence-3/5/6 vertices),
  // none when switched off; both runs keep every invariant
  Mesh m4, m5;
  QMP::make_split_icosahedron(3, m4);
  QMP::make_split_icosahedron(3, m5);
  run_checked(m4, what + " default (edge rotations)", f0 / 4, QMP::parameters::target_face_count(f0 / 4), &r);
  QMP_EXPECT(r.edge_rotations > 0, what << ": no edge rotation applied by default");
  run_checked(m5, what + " no edge rotations", f0 / 4,
              QMP::parameters::target_face_count(f0 / 4, QMP::parameters::edge_rotations(false)), &r);
  QMP_EXPECT_EQ(r.edge_rotations, std::size_t(0), what << ": edge_rotations(false) applies no rotation");
  QMP_EXPECT(r.stop_reason == QMP::Simplification_report::target_reached, what << ": no rotations reaches the target");
  bool thrown = false;
  try { QMP::qcoarsen(m3, QMP::parameters::target_face_count(f0 / 4, QMP::parameters::irregular_vertex_factor(0.5))); }
  catch(const QMP::Bad_input_error&) { thrown = true; }
  QMP_EXPECT(thrown, what << ": irregular_vertex_factor 0.5 is rejected");
  QMP_EXPECT_EQ(count_faces(m3), f0, what << ": the rejected call leaves the mesh unchanged");
}

// The mean-quality shape passes after the final smoothing (shape_iterations): the split
// icosahedron (a sphere) simplified to 1/4 with the default 3 sweeps and with none ends with the
// same connectivity (the passes only move vertices; without rotations, whose rounds after the
// smoothing alternate with the shape passes), a higher median scaled Jacobian, a worst quad no
// lower than min(0.5, the worst without them), and every vertex as close to the input.
template <class Mesh>
void test_shape_iterations()
{
  const std::string what = std::string("split icosahedron, shape iterations, ") + mesh_name<Mesh>();
  Mesh m[2];
  for(Mesh& x : m) QMP::make_split_icosahedron(3, x);
  const Mesh input = m[0];
  const std::size_t target = count_faces(m[0]) / 4;
  run_checked(m[0], what + " 3", target, QMP::parameters::target_face_count(target, QMP::parameters::edge_rotations(false)));
  run_checked(m[1], what + " 0", target,
              QMP::parameters::target_face_count(target, QMP::parameters::shape_iterations(0u, QMP::parameters::edge_rotations(false))));
  const Soup s0 = to_soup(m[0]), s1 = to_soup(m[1]);
  QMP_EXPECT(s0.faces == s1.faces, what << ": the same faces with and without the shape passes");
  QMP_EXPECT(s0.points != s1.points, what << ": the shape passes moved vertices");
  const auto a = QMP::compute_statistics(m[0]).scaled_jacobian, b = QMP::compute_statistics(m[1]).scaled_jacobian;
  std::cout << what << ": SJ median " << b.median << " -> " << a.median << ", min " << b.min << " -> " << a.min << std::endl;
  QMP_EXPECT(a.median > b.median + 0.01, what << ": median " << b.median << " -> " << a.median);
  QMP_EXPECT(a.min >= (std::min)(0.5, b.min), what << ": worst quad " << b.min << " -> " << a.min);
  const double e0 = QMP::hausdorff_error(input, m[0], 4000).relative, e1 = QMP::hausdorff_error(input, m[1], 4000).relative;
  QMP_EXPECT(e0 <= 1.25 * e1, what << ": Hausdorff " << e1 << " -> " << e0);
}

// The geometric error factor of the cost (geometric_error_scale): on a flat grid with a narrow bump,
// simplified to 1/4, the quadric error keeps the operations off the bump, so the Hausdorff error is
// much lower than with the factor left out (0); a negative or NaN scale is rejected.
// the 32 x 32 grid of side 32 with a Gaussian bump of height 5 centred at (cx, cy)
template <class Mesh>
void make_bump_grid(Mesh& m, double cx = 10., double cy = 12.)
{
  QMP::make_quad_grid(32, 32, m, 32., 32.);
  auto vpm = get(CGAL::vertex_point, m);
  for(auto v : vertices(m))
  {
    const auto p = get(vpm, v);
    const double x = CGAL::to_double(p.x()) - cx, y = CGAL::to_double(p.y()) - cy;
    put(vpm, v, typename boost::property_traits<decltype(vpm)>::value_type(p.x(), p.y(), 5. * std::exp(-(x * x + y * y) / 8.)));
  }
}

template <class Mesh>
void test_geometric_error()
{
  const std::string what = std::string("grid 32x32 with a bump, geometric error factor, ") + mesh_name<Mesh>();
  Mesh input, with, without, bad;
  make_bump_grid(input);
  make_bump_grid(with);
  make_bump_grid(without);
  make_bump_grid(bad);
  const std::size_t f0 = count_faces(input), target = f0 / 4;
  QMP::Simplification_report r;
  run_checked(with, what + " default", target, QMP::parameters::target_face_count(target), &r);
  QMP_EXPECT(r.stop_reason == QMP::Simplification_report::target_reached, what << ": default reaches the target");
  run_checked(without, what + " scale 0", target,
              QMP::parameters::target_face_count(target, QMP::parameters::geometric_error_scale(0.)), &r);
  QMP_EXPECT(r.stop_reason == QMP::Simplification_report::target_reached, what << ": scale 0 reaches the target");
  const double e1 = QMP::hausdorff_error(input, with, 20000).relative;
  const double e0 = QMP::hausdorff_error(input, without, 20000).relative;
  std::cout << what << ": Hausdorff " << e1 << " d_B with the factor, " << e0 << " without" << std::endl;
  // measured 0.0136 and 0.0302 d_B (both mesh types) before the spatially sorted copy was made
  // independent of the layout; since then 0.0091 and 0.0270 (Surface_mesh), 0.0080 and 0.0270
  // (Polyhedron_3)
  QMP_EXPECT(e1 < 0.6 * e0, what << ": the factor should lower the Hausdorff error by 40 %: " << e1 << " vs " << e0);
  auto expect_rejected = [&](const auto& np, const std::string& setting) {
    bool thrown = false;
    try { QMP::qcoarsen(bad, np); }
    catch(const QMP::Bad_input_error&) { thrown = true; }
    QMP_EXPECT(thrown, what << ": " << setting << " is rejected");
    QMP_EXPECT_EQ(count_faces(bad), f0, what << ": the rejected call leaves the mesh unchanged");
  };
  for(const double k : { -1e-4, std::numeric_limits<double>::quiet_NaN() })
    expect_rejected(QMP::parameters::target_face_count(target, QMP::parameters::geometric_error_scale(k)),
                    "geometric_error_scale " + std::to_string(k));
  for(const double k : { -1e-2, std::numeric_limits<double>::quiet_NaN() })
    expect_rejected(QMP::parameters::target_face_count(target, QMP::parameters::max_relative_error(k)),
                    "max_relative_error " + std::to_string(k));
}

// The error bound (max_relative_error E), as in test_qms: a grid with a blade simplified to 1/4
// loses the blade without the bound; with it, every vertex of the input is within E d_B of the
// result and the 25 samples of every quad are within E d_B of the input, after every operation,
// rotation, local and final smoothing and shape pass.
template <class Mesh>
void test_error_bound()
{
  const std::string what = std::string("qCoarsen error bound, grid 16x16 with a blade, ") + mesh_name<Mesh>();
  Mesh input, free;
  qmp_test::make_blade_grid(input);
  free = input;
  const std::size_t target = count_faces(input) / 4;
  run_checked(free, what + " without the bound", target, QMP::parameters::target_face_count(target));
  const double e_free = QMP::hausdorff_error(input, free, 20000).relative;
  const double E = 0.02;
  QMP_EXPECT(e_free > 2. * E, what << ": without the bound the blade is cut (" << e_free << " d_B)");

  Mesh m = input;
  QMP::Simplification_report r;
  run_checked(m, what, target, QMP::parameters::target_face_count(target, QMP::parameters::max_relative_error(E)), &r);
  QMP_EXPECT(r.error_bound_refusals > 0, what << ": the bound refused nothing");
  QMP_EXPECT(count_faces(m) < count_faces(input), what << ": nothing was simplified");
  const qmp_test::Bound_distances d = qmp_test::bound_distances(input, m);
  std::cout << what << ": Hausdorff " << e_free << " d_B without the bound, " << QMP::hausdorff_error(input, m, 20000).relative
            << " with E = " << E << "; farthest input vertex " << d.input_vertex << ", farthest sample " << d.sample << ", "
            << r.error_bound_refusals << " refusals" << std::endl;
  QMP_EXPECT(d.input_vertex <= E * (1. + 1e-9), what << ": input vertex " << d.input_vertex << " d_B from the result");
  QMP_EXPECT(d.sample <= E * (1. + 1e-9), what << ": a sample " << d.sample << " d_B from the input");
}

// The fast default attributes of qcoarsen() (curvature at a face cover, degree-2 jets) on a torus
// R = 2, r = 0.7: every face gets an importance in [1, 3] and a unit tangent vector along a principal
// direction (toroidal or poloidal: the alignment term of the cost is invariant under 90-degree turns).
template <class Mesh>
void test_fast_attributes()
{
  const std::string what = std::string("fast curvature attributes on a torus, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_torus(48, 24, m, 2., 0.7);
  auto imp = get(CGAL::dynamic_face_property_t<double>(), m);
  auto al = get(CGAL::dynamic_face_property_t<std::array<double, 3>>(), m);
  auto vpm = get(CGAL::vertex_point, m);
  QMP::internal::Curvature::fast_face_attributes(m, imp, al, 24, vpm, Kernel());
  std::size_t n = 0, bad_range = 0, not_unit = 0, misaligned = 0;
  for(auto f : faces(m))
  {
    ++n;
    double c[3] = { 0., 0., 0. };
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
      for(int k = 0; k < 3; ++k) c[k] += 0.25 * CGAL::to_double(get(vpm, target(h, m))[k]);
    const double t[3] = { -c[1], c[0], 0. };
    const double tl = std::sqrt(t[0] * t[0] + t[1] * t[1]);
    const double i = get(imp, f);
    const std::array<double, 3> a = get(al, f);
    const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if(!(i >= 1. && i <= 3.)) ++bad_range;
    if(std::fabs(l - 1.) > 1e-9) { ++not_unit; continue; }
    const double cosine = std::fabs(a[0] * t[0] + a[1] * t[1]) / tl;
    if(cosine > 0.15 && cosine < 0.985) ++misaligned;
  }
  QMP_EXPECT_EQ(bad_range, std::size_t(0), what << ": importance outside [1, 3]");
  QMP_EXPECT_EQ(not_unit, std::size_t(0), what << ": alignment vectors that are not unit");
  QMP_EXPECT(misaligned * 20 <= n, what << ": " << misaligned << " of " << n << " faces not aligned to a principal direction");
}

// Spatial sorting (the default) and its copies: the copy of the spatial sorting is exact (the
// same faces as vertex cycles, the same points, the feature edges carried over); in place
// (spatial_sorting(false)) the faces the run does not touch keep their descriptors, and with or
// without sorting the caller's property maps stay usable (a Surface_mesh keeps them through
// the copy back; ASan checks the accesses). Bad input (not quad-only, a NaN coordinate, empty)
// is rejected with Bad_input_error before anything changes.
template <class Mesh>
void test_spatial_sorting()
{
  typedef typename boost::graph_traits<Mesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  const std::string what = std::string("spatial sorting, ") + mesh_name<Mesh>();
  {
    // the copy and the copy back: the same soup up to the order of the elements
    Mesh m, work, back;
    QMP::make_quad_grid(7, 5, m, 7., 5.);
    QMP::internal::Spatially_sorted_copy<Mesh> sorted(m, get(CGAL::vertex_point, m), Kernel());
    QMP_EXPECT(CGAL::is_valid_polygon_mesh(sorted.work()), what << ": the copy is a valid halfedge graph");
    QMP_EXPECT(canonical_faces(sorted.work()) == canonical_faces(m), what << ": the copy has the faces of the mesh");
    std::size_t first_border = 0, n = 0;
    for(vertex_descriptor v : vertices(sorted.work()))
    {
      ++n;
      if(is_border(v, sorted.work()) && is_border(halfedge(v, sorted.work()), sorted.work())) ++first_border;
    }
    std::size_t border_vertices = 0;
    for(vertex_descriptor v : vertices(sorted.work())) if(is_border(v, sorted.work())) ++border_vertices;
    QMP_EXPECT_EQ(first_border, border_vertices, what << ": a border vertex keeps its border halfedge");
    QMP_EXPECT_EQ(n, count_vertices(m), what << ": vertex count");
    const auto before = canonical_faces(m);
    sorted.copy_back();
    QMP_EXPECT(CGAL::is_valid_polygon_mesh(m), what << ": the copy back is a valid halfedge graph");
    QMP_EXPECT(canonical_faces(m) == before, what << ": the copy back has the same faces");
  }
  {
    // in place: the faces far from every operation keep their descriptors and the values the
    // caller's map gives them (the searches of the rotations undo rotations everywhere, and an
    // undone rotation gives its two quads back with their descriptors); with and without sorting
    // the map stays usable
    for(const bool sort : { false, true })
    {
      Mesh m;
      QMP::make_split_icosahedron(3, m);
      const std::size_t f0 = count_faces(m);
      // the corners as the caller's vertex ids (the final smoothing moves every vertex)
      auto vid = get(CGAL::dynamic_vertex_property_t<int>(), m);
      int next_id = 1;
      for(vertex_descriptor v : vertices(m)) put(vid, v, next_id++);
      auto corners = [&](face_descriptor f) {
        std::vector<int> c;
        for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) c.push_back(get(vid, target(h, m)));
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        return c;
      };
      auto user = get(CGAL::dynamic_face_property_t<int>(), m);
      std::vector<std::vector<int>> by_id(1);
      for(face_descriptor f : faces(m))
      {
        put(user, f, int(by_id.size()));
        by_id.push_back(corners(f));
      }
      run_checked(m, what + (sort ? " sorted" : " in place"), f0 / 2,
                  QMP::parameters::target_face_count(f0 / 2, QMP::parameters::spatial_sorting(sort)));
      std::size_t kept = 0, total = 0;
      for(face_descriptor f : faces(m))
      {
        const int id = get(user, f);
        if(id > 0 && std::size_t(id) < by_id.size() && by_id[std::size_t(id)] == corners(f)) ++kept;
        put(user, f, -1);
        total += std::size_t(get(user, f) == -1);
      }
      QMP_EXPECT_EQ(total, count_faces(m), what << ": the caller's face map is usable afterwards");
      std::cout << what << (sort ? " sorted" : " in place") << ": " << kept << " of " << count_faces(m)
                << " faces keep their descriptor and map value" << std::endl;
      if(!sort) QMP_EXPECT(kept > 0, what << ": in place, untouched faces keep their descriptors and map values");
    }
  }
  {
    // the caller's dynamic map made first keeps its own storage after a sorted run: a dynamic
    // map of the same type made afterwards does not alias it (the copy back must not restart
    // the numbering of anonymous property maps)
    Mesh m;
    QMP::make_split_icosahedron(2, m);
    auto first = get(CGAL::dynamic_face_property_t<int>(), m);
    const std::size_t f0 = count_faces(m);
    QMP::qcoarsen(m, QMP::parameters::target_face_count(f0 / 2));
    for(face_descriptor f : faces(m)) put(first, f, 7);
    {
      auto later = get(CGAL::dynamic_face_property_t<int>(), m);
      for(face_descriptor f : faces(m)) put(later, f, 1);
    }
    std::size_t kept = 0;
    for(face_descriptor f : faces(m)) kept += std::size_t(get(first, f) == 7);
    QMP_EXPECT_EQ(kept, count_faces(m), what << ": a dynamic map made after the run does not alias the caller's");
  }
  {
    // bad input: rejected before anything changes, with and without sorting
    for(const bool sort : { false, true })
    {
      Mesh tri;
      QMP::make_quad_cube(3, tri, 1.);
      CGAL::Polygon_mesh_processing::triangulate_faces(tri);
      const std::size_t f0 = count_faces(tri);
      bool thrown = false;
      try { QMP::qcoarsen(tri, QMP::parameters::target_face_count(std::size_t(4), QMP::parameters::spatial_sorting(sort))); }
      catch(const QMP::Bad_input_error& e) { thrown = (e.reason() == QMP::Bad_input_error::NOT_QUAD); }
      QMP_EXPECT(thrown, what << ": a triangle mesh is rejected as not quad-only");
      QMP_EXPECT_EQ(count_faces(tri), f0, what << ": the rejected triangle mesh is unchanged");

      Mesh nan;
      QMP::make_quad_cube(3, nan, 1.);
      auto vpm = get(CGAL::vertex_point, nan);
      const auto p = get(vpm, *vertices(nan).begin());
      put(vpm, *vertices(nan).begin(), decltype(p)(std::numeric_limits<double>::quiet_NaN(), p.y(), p.z()));
      const Soup s0 = to_soup(nan);
      thrown = false;
      try { QMP::qcoarsen(nan, QMP::parameters::target_face_count(std::size_t(6), QMP::parameters::spatial_sorting(sort))); }
      catch(const QMP::Bad_input_error& e) { thrown = (e.reason() == QMP::Bad_input_error::NON_FINITE); }
      QMP_EXPECT(thrown, what << ": a NaN coordinate is rejected");
      QMP_EXPECT(to_soup(nan).faces == s0.faces, what << ": the rejected mesh is unchanged");

      Mesh empty;
      thrown = false;
      try { QMP::qcoarsen(empty, QMP::parameters::spatial_sorting(sort)); }
      catch(const QMP::Bad_input_error& e) { thrown = (e.reason() == QMP::Bad_input_error::EMPTY); }
      QMP_EXPECT(thrown, what << ": an empty mesh is rejected");
    }
  }
}

// max_wide_detour_chain_length: the wide detours of the last round of rotations keep every
// invariant of run_checked() and leave fewer irregular vertices than without them (the grid
// with a bump, make_bump_grid(), to 1/4); the default is the run with 6.
// Layout independence: the spatially sorted copy depends only on the points and the
// connectivity, so the same mesh in another layout (vertices renumbered, faces reordered,
// each face's corners rotated: what another file of the same mesh gives) is simplified to the
// same faces. On a split icosahedron and, with feature edges, on the split of a triangulated
// cube, whose planes hold runs of equal coordinates (the Hilbert sort splits such runs by the
// order it is given). Before the orders were made canonical, the fandisk split in ten layouts
// gave 92.37-92.94 % ideal vertices at 1/4.
template <class Mesh>
void test_layout_independence()
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  const std::string name = mesh_name<Mesh>();
  auto make_icosahedron = [](Mesh& m) { QMP::make_split_icosahedron(3, m); };
  auto make_cube = [](Mesh& m) {
    QMP::make_quad_cube(4, m, 4.);
    CGAL::Polygon_mesh_processing::triangulate_faces(m);
    QMP::linear_quad_split(m);
  };
  for(int shape = 0; shape < 2; ++shape)
  {
    const bool features = shape == 1;
    const std::string what = std::string(features ? "split cube with features" : "split icosahedron") + ", " + name;
    Mesh base;
    if(features) make_cube(base);
    else make_icosahedron(base);
    // the work copies of two layouts are the same mesh element by element
    {
      Mesh other;
      shuffled_copy(base, 7u, other);
      Mesh a = base;
      QMP::internal::Spatially_sorted_copy<Mesh> sa(a, get(CGAL::vertex_point, a), Kernel());
      QMP::internal::Spatially_sorted_copy<Mesh> sb(other, get(CGAL::vertex_point, other), Kernel());
      const Soup wa = to_soup(sa.work()), wb = to_soup(sb.work());
      QMP_EXPECT(wa.points == wb.points, what << ": the copies have their vertices in the same order");
      QMP_EXPECT(wa.faces == wb.faces, what << ": the copies have the same faces from the same halfedges");
      auto vertex_halfedges = [](Mesh& w) {
        std::vector<std::array<double, 3>> r;
        for(vertex_descriptor v : vertices(w))
        {
          const auto p = get(CGAL::vertex_point, w, source(halfedge(v, w), w));
          r.push_back({ p.x(), p.y(), p.z() });
        }
        return r;
      };
      QMP_EXPECT(vertex_halfedges(sa.work()) == vertex_halfedges(sb.work()),
                 what << ": the vertices of the copies hold the same halfedges");
    }
    // and the simplified meshes are the same, in four layouts
    std::multiset<std::vector<std::array<double, 3>>> reference;
    std::set<std::pair<std::array<double, 3>, std::array<double, 3>>> reference_features;
    for(unsigned int seed : { 0u, 1u, 2u, 3u })
    {
      Mesh m;
      if(seed == 0) m = base;
      else shuffled_copy(base, seed, m);
      auto ecm = get(CGAL::dynamic_edge_property_t<bool>(), m);
      for(auto e : edges(m)) put(ecm, e, false);
      if(features) CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 30., ecm);
      const std::size_t goal = count_faces(m) / 4;
      run_checked(m, what + ", layout " + std::to_string(seed), goal,
                  QMP::parameters::target_face_count(goal, CGAL::parameters::edge_is_constrained_map(ecm)));
      std::set<std::pair<std::array<double, 3>, std::array<double, 3>>> fe;
      for(auto e : edges(m))
        if(get(ecm, e))
        {
          const auto p = get(CGAL::vertex_point, m, source(e, m)), q = get(CGAL::vertex_point, m, target(e, m));
          std::array<double, 3> a{ { p.x(), p.y(), p.z() } }, b{ { q.x(), q.y(), q.z() } };
          if(b < a) std::swap(a, b);
          fe.insert(std::make_pair(a, b));
        }
      if(seed == 0)
      {
        reference = canonical_faces(m);
        reference_features = fe;
        QMP_EXPECT(features == !fe.empty(), what << ": feature edges after the run");
        continue;
      }
      QMP_EXPECT(canonical_faces(m) == reference, what << ": layout " << seed << " gives the faces of the first layout");
      QMP_EXPECT(fe == reference_features, what << ": layout " << seed << " gives the feature edges of the first layout");
    }
  }
}

template <class Mesh>
void test_wide_detours()
{
  const std::string what = std::string("wide detours, grid 32x32 with a centred bump, ") + mesh_name<Mesh>();
  Mesh with, without, by_default, six;
  make_bump_grid(with, 16., 16.);
  without = with;
  by_default = with;
  six = with;
  const std::size_t target = count_faces(with) / 5;
  QMP::Simplification_report r0, r1, rd, r6;
  const auto s0 = run_checked(without, what + " off", target,
                              QMP::parameters::target_face_count(target, QMP::parameters::max_wide_detour_chain_length(0u)), &r0);
  const auto s1 = run_checked(with, what + " 10", target,
                              QMP::parameters::target_face_count(target, QMP::parameters::max_wide_detour_chain_length(10u)), &r1);
  const auto s6 = run_checked(six, what + " 6", target,
                              QMP::parameters::target_face_count(target, QMP::parameters::max_wide_detour_chain_length(6u)), &r6);
  const auto sd = run_checked(by_default, what + " default", target, QMP::parameters::target_face_count(target), &rd);
  // measured 12 -> 5 (6) and 9 (10) on Surface_mesh, 12 -> 5 and 8 on Polyhedron_3 (the bump at
  // (10, 12) to 1/4 gave 15 -> 13 before the spatially sorted copy was made independent of the
  // layout, and no change since: its path now leaves no irregular vertex a wide detour removes)
  QMP_EXPECT(s1.valence.extraordinary < s0.valence.extraordinary,
             what << ": " << s0.valence.extraordinary << " -> " << s1.valence.extraordinary << " irregular vertices");
  QMP_EXPECT(s6.valence.extraordinary < s0.valence.extraordinary,
             what << ": " << s0.valence.extraordinary << " -> " << s6.valence.extraordinary << " irregular vertices with 6");
  QMP_EXPECT_EQ(sd.valence.extraordinary, s6.valence.extraordinary, what << ": the default is 6");
  QMP_EXPECT_EQ(rd.edge_rotations, r6.edge_rotations, what << ": the default is 6");
  std::cout << what << ": irregular interior vertices " << s0.valence.extraordinary << " -> " << s6.valence.extraordinary
            << " (6) and " << s1.valence.extraordinary << " (10), rotations " << r0.edge_rotations << " -> " << r6.edge_rotations
            << " and " << r1.edge_rotations << std::endl;
}

// The partitioned start of large meshes (partition_face_count(), lowered here to 500 faces):
// two parts simplified each to its share, the second on a copy, then put back and the queue
// run over the whole mesh. On a closed mesh, a mesh with a border, a torus and a cube with
// feature edges: a valid quad-only manifold with the same topology and feature graph, no
// inverted quad, the target reached, the same result with Sequential_tag and Parallel_tag and
// from one run to the next, and about the share of ideal vertices of the run without it.
// A visitor that cancels leaves a valid mesh.
template <class Mesh>
void test_partition()
{
  struct Case
  {
    std::string name;
    std::function<void(Mesh&)> make;
    bool features;
  };
  const std::vector<Case> cases = {
    { "split icosahedron 3", [](Mesh& m) { QMP::make_split_icosahedron(3, m); }, false },
    { "grid 40x40", [](Mesh& m) { QMP::make_quad_grid(40, 40, m, 40., 40.); }, false },
    { "torus 48x32", [](Mesh& m) { QMP::make_quad_torus(48, 32, m, 2., 0.7); }, false },
    // two components, one in each part: no seam
    { "two tori",
      [](Mesh& m) {
        QMP::make_quad_torus(24, 16, m, 2., 0.7);
        Mesh other;
        QMP::make_quad_torus(24, 16, other, 2., 0.7);
        auto vpm = get(CGAL::vertex_point, other);
        typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
        for(auto v : vertices(other))
        {
          const Point p = get(vpm, v);
          put(vpm, v, Point(p.x() + 10., p.y(), p.z()));
        }
        CGAL::copy_face_graph(other, m);
      },
      false },
    { "split cube 8 with features",
      [](Mesh& m) {
        QMP::make_quad_cube(8, m, 8.);
        CGAL::Polygon_mesh_processing::triangulate_faces(m);
        QMP::linear_quad_split(m);
      },
      true },
  };
  for(const Case& c : cases)
  {
    const std::string what = "partitioned queue, " + c.name + ", " + mesh_name<Mesh>();
    Mesh m[4];
    for(Mesh& mi : m) c.make(mi);
    const std::size_t f0 = count_faces(m[0]), target = f0 / 4;
    const Topo t0 = topo(m[0]);
    typedef typename boost::property_map<Mesh, CGAL::dynamic_edge_property_t<bool>>::type ECM;
    std::vector<ECM> ecm;
    for(Mesh& mi : m)
    {
      ecm.push_back(get(CGAL::dynamic_edge_property_t<bool>(), mi));
      for(auto e : edges(mi)) put(ecm.back(), e, false);
      if(c.features) CGAL::Polygon_mesh_processing::detect_sharp_edges(mi, 30., ecm.back());
    }
    std::size_t n0 = 0;
    const auto g0 = feature_graph(m[0], ecm[0], n0);
    QMP::Simplification_report r[4];
    auto np = [&](int i, std::size_t partition) {
      return QMP::parameters::target_face_count(
          target, QMP::parameters::partition_face_count(partition, CGAL::parameters::edge_is_constrained_map(ecm[i])));
    };
    r[0] = QMP::qcoarsen<CGAL::Sequential_tag>(m[0], np(0, 500));
    r[1] = QMP::qcoarsen(m[1], np(1, 500));
    r[2] = QMP::qcoarsen(m[2], np(2, 500));
    r[3] = QMP::qcoarsen(m[3], np(3, 0));
    QMP_EXPECT(r[0].partition_seam_edges > 0 || c.name == "two tori", what << ": partitioned");
    QMP_EXPECT_EQ(r[3].partition_seam_edges, std::size_t(0), what << ": partition_face_count(0): not partitioned");
    for(int i = 0; i < 3; ++i)
    {
      const QMP::Mesh_validity v = QMP::check_mesh_validity(m[i]);
      QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
      const Topo t1 = topo(m[i]);
      QMP_EXPECT_EQ(t1.euler, t0.euler, what << ": Euler characteristic");
      QMP_EXPECT_EQ(t1.loops, t0.loops, what << ": boundary loops");
      QMP_EXPECT_EQ(t1.components, t0.components, what << ": components");
      QMP_EXPECT(r[i].stop_reason == QMP::Simplification_report::target_reached, what << ": target reached");
      QMP_EXPECT(r[i].faces_after <= target && r[i].faces_after + 4 > target, what << ": faces " << r[i].faces_after);
      QMP_EXPECT_EQ(r[i].faces_after, count_faces(m[i]), what << ": report faces after");
      std::size_t n1 = 0;
      const auto g1 = feature_graph(m[i], ecm[i], n1);
      QMP_EXPECT(g1 == g0, what << ": feature corners " << g0.first << " -> " << g1.first << ", curves " << g0.second
                                << " -> " << g1.second);
    }
    QMP_EXPECT_EQ(r[0].evaluations, r[1].evaluations, what << ": Sequential_tag and the default tag, evaluations");
    const Soup s0 = to_soup(m[0]), s1 = to_soup(m[1]), s2 = to_soup(m[2]);
    QMP_EXPECT(s0.faces == s1.faces && s0.points == s1.points, what << ": Sequential_tag and the default tag, the same mesh");
    QMP_EXPECT(s1.faces == s2.faces && s1.points == s2.points, what << ": two runs, the same mesh");
    const auto st = QMP::compute_statistics(m[1]), st3 = QMP::compute_statistics(m[3]);
    QMP_EXPECT(st.scaled_jacobian.min > 0., what << ": min scaled Jacobian " << st.scaled_jacobian.min);
    QMP_EXPECT(st.valence.percent_ideal >= st3.valence.percent_ideal - 6.,
               what << ": ideal vertices " << st.valence.percent_ideal << " %, without the partition "
                    << st3.valence.percent_ideal << " %");
    std::cout << what << ": " << f0 << " -> " << r[1].faces_after << " faces, seam " << r[1].partition_seam_edges
              << " edges, ideal " << st.valence.percent_ideal << " % (without the partition " << st3.valence.percent_ideal
              << " %), SJ min " << st.scaled_jacobian.min << " (" << st3.scaled_jacobian.min << ")" << std::endl;
  }
  // cancel during the parts
  {
    const std::string what = std::string("partitioned queue, cancelled, ") + mesh_name<Mesh>();
    Mesh m;
    QMP::make_split_icosahedron(3, m);
    const Topo t0 = topo(m);
    Recording_visitor vis;
    vis.cancel_after = 40;
    const QMP::Simplification_report r = QMP::qcoarsen(
        m, QMP::parameters::target_face_count(count_faces(m) / 4, QMP::parameters::partition_face_count(std::size_t(500)))
               .visitor(std::ref(vis)));
    QMP_EXPECT(r.stop_reason == QMP::Simplification_report::cancelled, what << ": cancelled");
    QMP_EXPECT(r.partition_seam_edges > 0, what << ": partitioned");
    const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
    QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
    QMP_EXPECT_EQ(topo(m).euler, t0.euler, what << ": Euler characteristic");
    QMP_EXPECT_EQ(r.faces_after, count_faces(m), what << ": report faces after");
  }
}

template <class Mesh>
void run_all()
{
  test_parameters<Mesh>();
  test_fast_attributes<Mesh>();
  test_geometric_error<Mesh>();
  test_error_bound<Mesh>();
  test_shape_iterations<Mesh>();
  test_torus<Mesh>();
  test_torus_regular_steps<Mesh>();
  test_cube<Mesh>();
  test_grid<Mesh>();
  test_importance<Mesh>();
  test_feature_cube<Mesh>();
  test_feature_quality<Mesh>();
  test_structural_corners<Mesh>();
  test_determinism_and_cancel<Mesh>();
  test_concurrency<Mesh>();
  test_spatial_sorting<Mesh>();
  test_layout_independence<Mesh>();
  test_wide_detours<Mesh>();
  test_partition<Mesh>();
}

// The alignment term of seed 4.3.3, (2 <x, c>^2 - 1)^2: 1 for aligned (0 or 90 degrees), 0 at 45 degrees,
// 1/2 at 22.5 degrees, 1 for a null attribute vector.
void test_alignment_term()
{
  using QMP::internal::qCoarsen::align_term;
  const double pi = 3.14159265358979323846;
  const QMP::internal::qCoarsen::Vec x{ { 1., 0., 0. } };
  auto dir = [&](double deg) { return QMP::internal::qCoarsen::Vec{ { std::cos(deg * pi / 180.), std::sin(deg * pi / 180.), 0. } }; };
  QMP_EXPECT_NEAR(align_term(x, true, dir(0.)), 1., 1e-12, "aligned");
  QMP_EXPECT_NEAR(align_term(x, true, dir(90.)), 1., 1e-12, "orthogonal is aligned modulo 90 degrees");
  QMP_EXPECT_NEAR(align_term(x, true, dir(45.)), 0., 1e-12, "45 degrees is misaligned");
  QMP_EXPECT_NEAR(align_term(x, true, dir(22.5)), 0.5, 1e-12, "22.5 degrees");
  QMP_EXPECT_NEAR(align_term(x, false, dir(45.)), 1., 1e-12, "null attribute vector");
}

int main()
{
  test_alignment_term();
  run_all<SM>();
  QMP_ALSO_ON_POLYHEDRON(run_all<Polyhedron>());
  return report("test_qcoarsen");
}
