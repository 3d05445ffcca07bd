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

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <cmath>
#include <limits>
#include <unordered_map>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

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
  // stays far above 150 quads (measured: 506 on Surface_mesh, 449 to 487 on Polyhedron_3, whose
  // result varies between runs)
  if(factor > 0.)
    QMP_EXPECT(r.final_faces >= 570 && r.final_faces <= 630, what << ": " << r.final_faces << " quads for 600");
  const auto s = QMP::compute_statistics(out);
  QMP_EXPECT(s.scaled_jacobian.min > 0., what << ": SJ min " << s.scaled_jacobian.min);
  const QMP::Hausdorff_error h = QMP::hausdorff_error(input, out, 20000);
  QMP_EXPECT(h.relative < 0.02, what << ": Hausdorff " << h.relative << " d_B");
  std::cout << what << ": " << r.preprocessed_faces << " triangles -> " << r.split_faces << " -> " << r.simplified_faces
            << " -> " << r.final_faces << " quads, " << nfeat << " feature edges, " << s.valence.percent_ideal
            << "% ideal, SJ min " << s.scaled_jacobian.min << " median " << s.scaled_jacobian.median << ", Hausdorff "
            << h.relative << " d_B" << std::endl;
  return s;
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

int main()
{
#ifndef QMP_TEST_SANITIZED
  // Release run only (the three runs took 318 s at -O0 with the sanitizers): the sanitized
  // build remeshes with qCoarsen, and test_qms runs QMS under the sanitizers
  test_torus<SM>(QMP::Simplification_method::QMS, "QMS");
  QMP_ALSO_ON_POLYHEDRON(test_torus<Polyhedron>(QMP::Simplification_method::QMS, "QMS"));
#endif
  test_torus<SM>(QMP::Simplification_method::QCOARSEN, "qCoarsen");
  test_cube_preprocessing<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_cube_preprocessing<Polyhedron>());
  test_bad_input();
  return qmp_test::report("test_remesh_by_simplification");
}
