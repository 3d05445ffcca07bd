// SPDX-License-Identifier: GPL-3.0-or-later
// Measures a quad mesh: validity, valences, scaled Jacobians, polychords.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <iostream>
#include <iterator>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QMP = CGAL::Quad_mesh_processing;

int main(int argc, char* argv[])
{
  Mesh mesh;
  if(argc > 1)
  {
    if(!CGAL::IO::read_polygon_mesh(argv[1], mesh)) { std::cerr << "cannot read " << argv[1] << "\n"; return 1; }
  }
  else
    QMP::make_quad_torus(12, 8, mesh); // a 12 x 8 torus when no file is given

  const QMP::Mesh_validity validity = QMP::check_mesh_validity(mesh);
  if(!validity.is_valid_quad_mesh())
    std::cout << "not a valid quad mesh: " << validity.first_problem() << "\n";

  const QMP::Quad_mesh_statistics stats = QMP::compute_statistics(mesh);
  std::cout << stats.faces << " faces, " << stats.valence.percent_ideal << "% ideal interior vertices, "
            << "median scaled Jacobian " << stats.scaled_jacobian.median << "\n";

  if(stats.quad_only)
  {
    std::vector<QMP::Polychord<Mesh>> chords;
    QMP::polychords(mesh, std::back_inserter(chords));
    std::size_t longest = 0;
    for(const auto& p : chords) longest = (std::max)(longest, p.number_of_faces());
    std::cout << chords.size() << " polychords, the longest crosses " << longest << " quads\n";
  }
  QMP::write_json(std::cout, stats);
  std::cout << "\n";
  return 0;
}
