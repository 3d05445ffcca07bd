// SPDX-License-Identifier: GPL-3.0-or-later
// Uses the installed headers: a 3x3-per-side cube has 54 quads, 8 extraordinary vertices and 9 polychords.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/statistics.h>
#include <cstdlib>
#include <iostream>

int main()
{
  typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;
  namespace QMP = CGAL::Quad_mesh_processing;
  Mesh m;
  QMP::make_quad_cube(3, m);
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  const bool ok = s.faces == 54 && s.valence.extraordinary == 8 && s.polychords.count == 9 && s.quad_only;
  std::cout << (ok ? "downstream: ok" : "downstream: WRONG") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
