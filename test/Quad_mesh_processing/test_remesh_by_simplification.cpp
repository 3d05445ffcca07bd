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
  test_bad_input();
  return qmp_test::report("test_remesh_by_simplification");
}
