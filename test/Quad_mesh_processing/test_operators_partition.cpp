// SPDX-License-Identifier: GPL-3.0-or-later
//
// The partitioned start of qcoarsen() (partition_face_count(), lowered here to 500 faces): the
// second part is simplified on a copy, on another thread with the parallel tag, then its faces
// in the mesh are removed with Euler::remove_face() and its result added with
// Euler::add_face(). This test is in the operators suite so that the sanitized build (ASan +
// UBSan) runs this code (test_qcoarsen, which checks the same and more in the Release run, is
// not sanitized). On a torus and on a split cube with sharp edges as features: a valid
// quad-only manifold with the same topology and feature edges kept as curves, the target
// reached, and the same mesh with Sequential_tag and the parallel tag.

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/qcoarsen.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <string>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

template <class Mesh>
void run_case(const std::string& name, bool features)
{
  const std::string what = "partitioned start, " + name + ", " + mesh_name<Mesh>();
  Mesh m[2];
  for(Mesh& mi : m)
  {
    if(features)
    {
      QMP::make_quad_cube(6, mi, 6.);
      CGAL::Polygon_mesh_processing::triangulate_faces(mi);
      QMP::linear_quad_split(mi);
    }
    else
      QMP::make_quad_torus(32, 20, mi, 2., 0.7);
  }
  typedef typename boost::property_map<Mesh, CGAL::dynamic_edge_property_t<bool>>::type ECM;
  ECM ecm[2] = { get(CGAL::dynamic_edge_property_t<bool>(), m[0]), get(CGAL::dynamic_edge_property_t<bool>(), m[1]) };
  std::size_t features0 = 0;
  for(int i = 0; i < 2; ++i)
  {
    for(auto e : edges(m[i])) put(ecm[i], e, false);
    if(features) CGAL::Polygon_mesh_processing::detect_sharp_edges(m[i], 30., ecm[i]);
  }
  for(auto e : edges(m[0])) features0 += get(ecm[0], e) ? 1 : 0;
  const auto s0 = QMP::compute_statistics(m[0]);
  const std::size_t target = count_faces(m[0]) / 4;
  auto np = [&](int i) {
    return QMP::parameters::target_face_count(
        target, QMP::parameters::partition_face_count(std::size_t(500), CGAL::parameters::edge_is_constrained_map(ecm[i])));
  };
  QMP::Simplification_report r[2];
  r[0] = QMP::qcoarsen<CGAL::Sequential_tag>(m[0], np(0));
  r[1] = QMP::qcoarsen(m[1], np(1));
  for(int i = 0; i < 2; ++i)
  {
    QMP_EXPECT(r[i].partition_seam_edges > 0, what << ": partitioned");
    const QMP::Mesh_validity v = QMP::check_mesh_validity(m[i]);
    QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
    const auto s = QMP::compute_statistics(m[i]);
    QMP_EXPECT_EQ(s.euler_characteristic, s0.euler_characteristic, what << ": Euler characteristic");
    QMP_EXPECT_EQ(s.connected_components, s0.connected_components, what << ": components");
    QMP_EXPECT(s.scaled_jacobian.min > 0., what << ": min scaled Jacobian " << s.scaled_jacobian.min);
    QMP_EXPECT(r[i].stop_reason == QMP::Simplification_report::target_reached, what << ": target reached");
    QMP_EXPECT_EQ(r[i].faces_after, count_faces(m[i]), what << ": report faces after");
    std::size_t n = 0;
    for(auto e : edges(m[i])) n += get(ecm[i], e) ? 1 : 0;
    // the feature edges are contracted with the mesh but never all of them
    QMP_EXPECT(features ? (n >= 24 && n <= features0) : n == 0, what << ": feature edges " << features0 << " -> " << n);
  }
  const Soup a = to_soup(m[0]), b = to_soup(m[1]);
  QMP_EXPECT(a.faces == b.faces && a.points == b.points, what << ": Sequential_tag and the default tag, the same mesh");
  std::cout << what << ": " << r[1].faces_before << " -> " << r[1].faces_after << " faces, seam " << r[1].partition_seam_edges
            << " edges" << std::endl;
}

int main()
{
  run_case<SM>("torus 32x20", false);
  run_case<SM>("split cube 6, features", true);
  QMP_ALSO_ON_POLYHEDRON(run_case<Polyhedron>("torus 32x20", false));
  QMP_ALSO_ON_POLYHEDRON(run_case<Polyhedron>("split cube 6, features", true));
  return report("test_operators_partition");
}
