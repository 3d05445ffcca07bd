// SPDX-License-Identifier: GPL-3.0-or-later
//
// Simplification-based remeshing (seed 4.5) of triangle meshes: quad-only,
// same topology, about the requested face count, close to the input.

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/remesh_by_simplification.h>
#include <CGAL/Quad_mesh_processing/statistics.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>
#include <limits>
#include <unordered_map>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

// The largest angle in degrees between the reference normals (quad_reference_normal(): the
// cross product of the diagonals) of two quads sharing an edge. A quad folded onto its neighbour
// (a thin quad along a feature curve, split into children) gives about 180, which no per-quad
// measure sees.
template <class Mesh>
double max_dihedral(const Mesh& m)
{
  const auto vpm = get(CGAL::vertex_point, m);
  auto normal = [&](typename boost::graph_traits<Mesh>::face_descriptor f) {
    std::array<double, 3> n{ { 0., 0., 0. } };
    QMP::internal::Operators::quad_reference_normal(QMP::internal::Operators::quad_points(f, m, vpm), n);
    return n;
  };
  double worst = 0.;
  for(auto e : edges(m))
  {
    const auto h = halfedge(e, m);
    if(is_border_edge(h, m)) continue;
    const auto n1 = normal(face(h, m)), n2 = normal(face(opposite(h, m), m));
    const double l = std::sqrt((n1[0] * n1[0] + n1[1] * n1[1] + n1[2] * n1[2]) * (n2[0] * n2[0] + n2[1] * n2[1] + n2[2] * n2[2]));
    const double c = l > 0. ? (std::max)(-1., (std::min)(1., (n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2]) / l)) : -1.;
    worst = (std::max)(worst, std::acos(c) * 180. / 3.14159265358979323846);
  }
  return worst;
}

template <class Mesh>
void test_torus(QMP::Simplification_method method, const char* mname)
{
  const std::string what = std::string("remesh triangulated torus (") + mname + "), " + mesh_name<Mesh>();
  Mesh input;
  QMP::make_quad_torus(48, 24, input);
  CGAL::Polygon_mesh_processing::triangulate_faces(input); // 2304 triangles
  Mesh out;
  std::unordered_map<typename boost::graph_traits<Mesh>::edge_descriptor, bool> of;
  const auto r = QMP::remesh_by_simplification(input, out, 576, boost::make_assoc_property_map(of),
                                               QMP::parameters::simplification_method(method));
  const QMP::Mesh_validity v = QMP::check_mesh_validity(out);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  QMP_EXPECT_EQ(v.euler_characteristic, 0L, what);
  QMP_EXPECT_EQ(r.split_faces, std::size_t(3 * 2304), what);
  QMP_EXPECT_EQ(r.final_faces, 4 * r.simplified_faces, what << ": the last split makes 4 quads of each");
  // issue 4: the result is within 5 % of the requested face count
  QMP_EXPECT(r.final_faces >= 548 && r.final_faces <= 604, what << ": " << r.final_faces << " quads for 576");
  const auto s = QMP::compute_statistics(out);
  QMP_EXPECT(s.scaled_jacobian.min > 0., what << ": SJ min " << s.scaled_jacobian.min);
  const double fold = max_dihedral(out);
  QMP_EXPECT(fold < 90., what << ": no fold (largest angle between neighbouring quads " << fold << " degrees)");
  const QMP::Hausdorff_error h = QMP::hausdorff_error(input, out, 20000);
  // QMS and qCoarsen favour valences over geometry (alpha_v = 0.9): with 576 quads the tube
  // keeps few quads around, and the chordal error dominates (0.021 d_B measured with
  // qCoarsen, 0.032 with QMS)
  QMP_EXPECT(h.relative < 0.04, what << ": Hausdorff " << h.relative << " d_B");
  std::cout << what << ": " << r.split_faces << " -> " << r.simplified_faces << " -> " << r.final_faces << " quads, "
            << s.valence.percent_ideal << "% ideal, SJ min " << s.scaled_jacobian.min << ", Hausdorff " << h.relative << " d_B" << std::endl;
}

// A CAD-like input: the cube [0,1]^3 with 24 x 24 quads per side, triangulated, its 12 edges
// marked as features (288 feature edges, 6,912 triangles). The remesh to 600 quads (10 x 10
// per side) must keep the feature graph (8 corners at the cube's corners, every feature
// vertex on a cube edge, every cube edge covered), be quad-only, of genus 0, within 5 % of the
// target, without inverted quads, close to the cube.
template <class Mesh>
QMP::Quad_mesh_statistics test_cube_features(double factor, bool use_default, const char* label)
{
  typedef boost::graph_traits<Mesh> GTr;
  const std::string what = std::string("remesh triangulated cube with features (") + label + "), " + mesh_name<Mesh>();
  Mesh input;
  QMP::make_quad_cube(24, input);
  CGAL::Polygon_mesh_processing::triangulate_faces(input);
  auto vpm = get(CGAL::vertex_point, input);
  auto on_cube_edge = [](const auto& p) {
    int extreme = 0;
    for(int k = 0; k < 3; ++k)
      if(CGAL::to_double(p[k]) == 0. || CGAL::to_double(p[k]) == 1.) ++extreme;
    return extreme >= 2;
  };
  std::unordered_map<typename GTr::edge_descriptor, bool> in_features;
  std::size_t nin = 0;
  for(auto e : edges(input))
  {
    const bool f = on_cube_edge(get(vpm, source(e, input))) && on_cube_edge(get(vpm, target(e, input))) &&
                   // both ends on the same cube edge: two coordinates extreme and equal at both ends
                   [&] {
                     int same = 0;
                     for(int k = 0; k < 3; ++k)
                     {
                       const double a = CGAL::to_double(get(vpm, source(e, input))[k]), b = CGAL::to_double(get(vpm, target(e, input))[k]);
                       if(a == b && (a == 0. || a == 1.)) ++same;
                     }
                     return same >= 2;
                   }();
    in_features[e] = f;
    nin += f ? 1 : 0;
  }
  QMP_EXPECT_EQ(nin, std::size_t(12 * 24), what << ": input feature edges");
  Mesh out;
  std::unordered_map<typename GTr::edge_descriptor, bool> of;
  QMP::Remeshing_report r;
  if(use_default)
    r = QMP::remesh_by_simplification(input, out, 600, boost::make_assoc_property_map(of),
                                      CGAL::parameters::edge_is_constrained_map(boost::make_assoc_property_map(in_features)));
  else
    r = QMP::remesh_by_simplification(input, out, 600, boost::make_assoc_property_map(of),
                                      QMP::parameters::isotropic_preprocessing_factor(
                                          factor, CGAL::parameters::edge_is_constrained_map(boost::make_assoc_property_map(in_features))));
  const QMP::Mesh_validity v = QMP::check_mesh_validity(out);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  QMP_EXPECT_EQ(v.euler_characteristic, 2L, what);
  QMP_EXPECT((factor > 0.) == (r.preprocessed_faces > 0), what << ": pre-remeshing ran iff the factor is positive");
  QMP_EXPECT((factor > 0.) == (r.paired_quads > 0), what << ": " << r.paired_quads << " triangle pairs");
  // the feature graph: 8 corners of feature valence 3 at the cube's corners, 12 chains,
  // every feature vertex on a cube edge
  auto opm = get(CGAL::vertex_point, out);
  std::size_t corners = 0, off_edge = 0, bad_valence = 0, nfeat = 0;
  for(auto vd : vertices(out))
  {
    std::size_t fv = 0;
    for(auto h : CGAL::halfedges_around_target(vd, out))
      if(of[edge(h, out)]) ++fv;
    if(fv == 0) continue;
    const auto p = get(opm, vd);
    double dmin = 1.; // distance to the nearest cube edge
    for(int a = 0; a < 3; ++a)
      for(int b = a + 1; b < 3; ++b)
      {
        const double x = CGAL::to_double(p[a]), y = CGAL::to_double(p[b]);
        dmin = (std::min)(dmin, std::hypot((std::min)(std::abs(x), std::abs(x - 1.)), (std::min)(std::abs(y), std::abs(y - 1.))));
      }
    if(dmin > 1e-9) ++off_edge;
    if(fv == 3) ++corners;
    else if(fv != 2) ++bad_valence;
  }
  for(auto e : edges(out)) nfeat += of[e] ? 1 : 0;
  QMP_EXPECT_EQ(corners, std::size_t(8), what << ": feature corners");
  QMP_EXPECT_EQ(bad_valence, std::size_t(0), what << ": feature vertices of valence other than 2 and 3");
  QMP_EXPECT_EQ(off_edge, std::size_t(0), what << ": feature vertices off the cube edges");
  QMP_EXPECT(nfeat >= 12, what << ": " << nfeat << " feature edges");
  // without the pre-remeshing the feature curves keep too many vertices and the base mesh
  // stays far above 150 quads (measured: 506 on Surface_mesh, 431 on Polyhedron_3)
  if(factor > 0.)
    QMP_EXPECT(r.final_faces >= 570 && r.final_faces <= 630, what << ": " << r.final_faces << " quads for 600");
  const auto s = QMP::compute_statistics(out);
  QMP_EXPECT(s.scaled_jacobian.min > 0., what << ": SJ min " << s.scaled_jacobian.min);
  const double fold = max_dihedral(out);
  QMP_EXPECT(fold < 120., what << ": no fold (largest angle between neighbouring quads " << fold << " degrees; the cube's 90)");
  const QMP::Hausdorff_error h = QMP::hausdorff_error(input, out, 20000);
  QMP_EXPECT(h.relative < 0.02, what << ": Hausdorff " << h.relative << " d_B");
  std::cout << what << ": " << r.preprocessed_faces << " triangles -> " << r.split_faces << " -> " << r.simplified_faces
            << " -> " << r.final_faces << " quads, " << nfeat << " feature edges, " << s.valence.percent_ideal
            << "% ideal, SJ min " << s.scaled_jacobian.min << " median " << s.scaled_jacobian.median << ", Hausdorff "
            << h.relative << " d_B" << std::endl;
  return s;
}

// The triangle pairing of the pre-remeshing on a triangulated grid: the quads it forms are best
// (scaled Jacobian 1) across the diagonals of the grid cells, so it joins exactly those; a
// feature diagonal is never crossed and the quality bound is honoured.
template <class Mesh>
void test_pair_triangles()
{
  typedef boost::graph_traits<Mesh> GTr;
  const std::string what = std::string("pair_triangles, ") + mesh_name<Mesh>();
  auto make = [] {
    Mesh m;
    QMP::make_quad_grid(8, 6, m);
    CGAL::Polygon_mesh_processing::triangulate_faces(m);
    return m;
  };
  auto count = [](const Mesh& m, std::size_t degree) {
    std::size_t n = 0;
    for(auto f : faces(m)) n += CGAL::degree(f, m) == degree ? 1 : 0;
    return n;
  };
  auto vpm_x = [](const Mesh& m, typename GTr::vertex_descriptor v) { return CGAL::to_double(get(CGAL::vertex_point, m, v).x()); };
  auto is_diagonal = [&](const Mesh& m, typename GTr::edge_descriptor e) {
    const auto p = get(CGAL::vertex_point, m, source(e, m)), q = get(CGAL::vertex_point, m, target(e, m));
    return p.x() != q.x() && p.y() != q.y();
  };
  {
    Mesh m = make();
    std::unordered_map<typename GTr::edge_descriptor, bool> features;
    for(auto e : edges(m)) features[e] = false;
    const std::size_t joined = QMP::internal::pair_triangles(m, boost::make_assoc_property_map(features), 0.3);
    QMP_EXPECT_EQ(joined, std::size_t(48), what << ": joins");
    QMP_EXPECT_EQ(count(m, 4), std::size_t(48), what << ": quads");
    QMP_EXPECT_EQ(count(m, 3), std::size_t(0), what << ": triangles left");
    QMP_EXPECT(CGAL::is_valid_polygon_mesh(m), what << ": valid");
    std::size_t diagonals = 0;
    for(auto e : edges(m)) diagonals += is_diagonal(m, e) ? 1 : 0;
    QMP_EXPECT_EQ(diagonals, std::size_t(0), what << ": every cell diagonal removed");
    std::vector<double> sj;
    QMP::scaled_jacobians(m, std::back_inserter(sj));
    QMP_EXPECT(*std::min_element(sj.begin(), sj.end()) > 0.999, what << ": the quads are the grid cells");
  }
  {
    // the diagonals of the cells in the column 3/8 <= x <= 4/8 are features
    Mesh m = make();
    std::unordered_map<typename GTr::edge_descriptor, bool> features;
    std::size_t nf = 0;
    for(auto e : edges(m))
    {
      const double a = vpm_x(m, source(e, m)), b = vpm_x(m, target(e, m));
      features[e] = is_diagonal(m, e) && (std::min)(a, b) > 0.37 && (std::max)(a, b) < 0.51;
      nf += features[e] ? 1 : 0;
    }
    QMP_EXPECT_EQ(nf, std::size_t(6), what << ": feature diagonals");
    const std::size_t joined = QMP::internal::pair_triangles(m, boost::make_assoc_property_map(features), 0.3);
    // the 12 triangles beside the feature diagonals pair across grid edges where they can
    // (trapezoids, scaled Jacobian 0.71): measured 47 joins and 2 triangles left on both mesh types
    QMP_EXPECT_EQ(joined, std::size_t(47), what << ": joins with features");
    QMP_EXPECT_EQ(count(m, 3), std::size_t(2), what << ": triangles left");
    QMP_EXPECT_EQ(2 * joined + count(m, 3), std::size_t(96), what << ": every triangle joined once at most");
    std::size_t kept = 0;
    for(auto e : edges(m)) kept += features[e] && is_diagonal(m, e) ? 1 : 0;
    QMP_EXPECT_EQ(kept, std::size_t(6), what << ": feature diagonals kept");
  }
  {
    Mesh m = make();
    std::unordered_map<typename GTr::edge_descriptor, bool> features;
    for(auto e : edges(m)) features[e] = false;
    QMP_EXPECT_EQ(QMP::internal::pair_triangles(m, boost::make_assoc_property_map(features), 1.5), std::size_t(0),
                  what << ": no quad reaches a scaled Jacobian of 1.5");
    QMP_EXPECT_EQ(count(m, 3), std::size_t(96), what << ": unchanged");
  }
}

template <class Mesh>
void test_cube_preprocessing()
{
  // 288 feature edges of total length 12 against 12 / (2 sqrt(6 / 600)) = 60 base edges: on by default
  QMP_EXPECT(QMP::default_isotropic_preprocessing(
                 [] { Mesh m; QMP::make_quad_cube(24, m); return m; }(), 600,
                 CGAL::Constant_property_map<typename boost::graph_traits<Mesh>::edge_descriptor, bool>(false)) == 0.,
             "no feature edges: no pre-remeshing by default");
  const auto with = test_cube_features<Mesh>(QMP::default_isotropic_preprocessing_factor, true, "default pre-remeshing");
  const auto without = test_cube_features<Mesh>(0., false, "no pre-remeshing");
  // the 288 feature edges of the input, split to 576, are more than a 150-quad base can take
  QMP_EXPECT(with.scaled_jacobian.median > without.scaled_jacobian.median,
             "pre-remeshing: SJ median " << with.scaled_jacobian.median << " against " << without.scaled_jacobian.median);
  QMP_EXPECT(with.scaled_jacobian.median > 0.8, "pre-remeshing: SJ median " << with.scaled_jacobian.median);
}

void test_bad_input()
{
  SM empty, out;
  std::unordered_map<SM::Edge_index, bool> of;
  bool thrown = false;
  try { QMP::remesh_by_simplification(empty, out, 100, boost::make_assoc_property_map(of)); }
  catch(const QMP::Bad_input_error& e) { thrown = e.reason() == QMP::Bad_input_error::EMPTY; }
  QMP_EXPECT(thrown, "empty input");
  SM in, nonempty;
  QMP::make_quad_cube(2, in);
  QMP::make_quad_cube(1, nonempty);
  thrown = false;
  try { QMP::remesh_by_simplification(in, nonempty, 100, boost::make_assoc_property_map(of)); }
  catch(const QMP::Bad_input_error&) { thrown = true; }
  QMP_EXPECT(thrown, "non-empty output");
  for(double bad : { -1., std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    SM empty_out;
    thrown = false;
    try { QMP::remesh_by_simplification(in, empty_out, 100, boost::make_assoc_property_map(of), QMP::parameters::isotropic_preprocessing_factor(bad)); }
    catch(const QMP::Bad_input_error&) { thrown = true; }
    QMP_EXPECT(thrown, "isotropic_preprocessing_factor " << bad);
  }
}

// The error-weighted final smoothing on an elongated ellipsoid (the curvature grows 9 times
// towards its tips): the weights move vertices towards the quads that cut the surface most,
// so the error is lower than with the seed's unweighted smoothing; bad weights throw before
// the output is touched.
template <class Mesh>
void test_error_weighted_smoothing()
{
  typedef boost::graph_traits<Mesh> GTr;
  const std::string what = std::string("error-weighted smoothing, ") + mesh_name<Mesh>();
  Mesh input;
  QMP::make_quad_cube(12, input);
  auto vpm = get(CGAL::vertex_point, input);
  for(auto v : vertices(input))
  {
    const auto p = get(vpm, v);
    const double x = CGAL::to_double(p.x()) - 0.5, y = CGAL::to_double(p.y()) - 0.5, z = CGAL::to_double(p.z()) - 0.5;
    const double l = std::sqrt(x * x + y * y + z * z);
    put(vpm, v, typename boost::property_traits<decltype(vpm)>::value_type(3. * x / l, y / l, z / l));
  }
  CGAL::Polygon_mesh_processing::triangulate_faces(input);
  double error[2];
  for(int k = 0; k < 2; ++k)
  {
    const double weight = k == 0 ? 0. : QMP::default_smoothing_error_weight;
    Mesh out;
    std::unordered_map<typename GTr::edge_descriptor, bool> of;
    const QMP::Remeshing_report r = QMP::remesh_by_simplification(
        input, out, 400, boost::make_assoc_property_map(of), QMP::parameters::smoothing_error_weight(weight));
    const QMP::Mesh_validity v = QMP::check_mesh_validity(out);
    QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
    QMP_EXPECT_EQ(v.euler_characteristic, 2L, what);
    QMP_EXPECT(QMP::compute_statistics(out).scaled_jacobian.min > 0., what << ": weight " << weight << ": inverted quad");
    QMP_EXPECT(r.final_faces >= 380 && r.final_faces <= 420, what << ": " << r.final_faces << " quads for 400");
    error[k] = QMP::hausdorff_error(input, out, 20000).relative;
  }
  QMP_EXPECT(error[1] < error[0], what << ": Hausdorff " << error[1] << " with the weights against " << error[0] << " without");
  std::cout << what << ": Hausdorff " << error[0] << " -> " << error[1] << " d_B" << std::endl;
  for(const double bad : { -1., std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    Mesh out;
    std::unordered_map<typename GTr::edge_descriptor, bool> of;
    bool thrown = false;
    try { QMP::remesh_by_simplification(input, out, 400, boost::make_assoc_property_map(of), QMP::parameters::smoothing_error_weight(bad)); }
    catch(const QMP::Bad_input_error&) { thrown = true; }
    QMP_EXPECT(thrown, what << ": smoothing_error_weight " << bad << " accepted");
    QMP_EXPECT(CGAL::is_empty(out), what << ": output touched by a refused call");
  }
}

// The valence-improving diagonal collapses on the base mesh: an 8 x 8 grid whose interior
// vertex (4, 4) is split in two along x (the inverse of a diagonal collapse) has a quad with
// corners of valence 3, 5, 3, 5; the sweep collapses it (one face fewer, every interior vertex
// of valence 4 again) and then finds nothing more. On the regular grid, and when the quad's
// corners are feature vertices, it applies nothing.
template <class Mesh>
void split_grid(Mesh& m)
{
  const int n = 8;
  std::vector<Point_3> pts;
  auto id = [&](int i, int j) { return std::size_t(j * (n + 1) + i); };
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) pts.push_back(Point_3(i, j, 0));
  const std::size_t a = id(4, 4), c = pts.size(); // a: the east half of (4, 4), c: the west half
  pts[a] = Point_3(4.25, 4, 0);
  pts.push_back(Point_3(3.75, 4, 0));
  std::vector<std::vector<std::size_t>> faces;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      std::vector<std::size_t> f{ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) };
      if(i < 4) for(std::size_t& x : f) if(x == a) x = c; // the faces west of (4, 4) take c
      faces.push_back(f);
    }
  faces.push_back({ a, id(4, 5), c, id(4, 3) }); // the quad between the two halves
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, faces, m);
}

template <class Mesh>
void test_valence_collapses()
{
  typedef boost::graph_traits<Mesh> GTr;
  const std::string what = std::string("valence collapse sweep, ") + mesh_name<Mesh>();
  auto interior_irregular = [](const Mesh& m) {
    std::size_t k = 0;
    for(auto v : vertices(m))
      if(!QMP::internal::is_boundary_vertex(v, m) && QMP::internal::vertex_valence(v, m) != 4) ++k;
    return k;
  };
  Mesh m;
  split_grid(m);
  QMP_EXPECT_EQ(count_faces(m), std::size_t(65), what << ": 64 grid quads and the split quad");
  QMP_EXPECT_EQ(interior_irregular(m), std::size_t(4), what << ": the split quad's corners are irregular");
  // the sweep without feature edges
  auto sweep = [](Mesh& mesh) {
    std::unordered_map<typename GTr::edge_descriptor, bool> none;
    for(auto e : edges(mesh)) none[e] = false;
    return QMP::internal::valence_collapse_sweep(mesh, boost::make_assoc_property_map(none));
  };
  QMP_EXPECT_EQ(sweep(m), std::size_t(1), what << ": one collapse");
  const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  QMP_EXPECT_EQ(count_faces(m), std::size_t(64), what << ": one face fewer");
  QMP_EXPECT_EQ(interior_irregular(m), std::size_t(0), what << ": every interior vertex of valence 4");
  QMP_EXPECT_EQ(sweep(m), std::size_t(0), what << ": nothing on the regular grid");
  // the split quad's two halves on feature edges (the edges from a and from c): both ends are
  // constrained, so the collapse is not tried
  Mesh f;
  split_grid(f);
  std::unordered_map<typename GTr::edge_descriptor, bool> feat;
  const auto vpm = get(CGAL::vertex_point, f);
  for(auto e : edges(f))
  {
    const Point_3 p = get(vpm, source(e, f)), q = get(vpm, target(e, f));
    const bool at_split = (p.y() == 4. && (p.x() == 4.25 || p.x() == 3.75)) || (q.y() == 4. && (q.x() == 4.25 || q.x() == 3.75));
    const bool horizontal = p.y() == 4. && q.y() == 4.;
    feat[e] = at_split && horizontal;
  }
  QMP_EXPECT_EQ(QMP::internal::valence_collapse_sweep(f, boost::make_assoc_property_map(feat)), std::size_t(0),
                what << ": no collapse of two feature vertices");
  QMP_EXPECT_EQ(count_faces(f), std::size_t(65), what << ": unchanged");
}

int main()
{
#ifndef QMP_TEST_SANITIZED
  // Release run only (the three runs took 318 s at -O0 with the sanitizers): the sanitized
  // build remeshes with qCoarsen, and test_qms runs QMS under the sanitizers
  test_torus<SM>(QMP::Simplification_method::QMS, "QMS");
  QMP_ALSO_ON_POLYHEDRON(test_torus<Polyhedron>(QMP::Simplification_method::QMS, "QMS"));
#endif
  test_torus<SM>(QMP::Simplification_method::QCOARSEN, "qCoarsen");
  test_pair_triangles<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_pair_triangles<Polyhedron>());
  test_error_weighted_smoothing<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_error_weighted_smoothing<Polyhedron>());
  test_cube_preprocessing<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_cube_preprocessing<Polyhedron>());
  test_bad_input();
  test_valence_collapses<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_valence_collapses<Polyhedron>());
  return qmp_test::report("test_remesh_by_simplification");
}
