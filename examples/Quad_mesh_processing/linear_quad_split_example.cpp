// SPDX-License-Identifier: GPL-3.0-or-later
// Turns any polygon mesh into a quad-only mesh with one linear quad split.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <iostream>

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
    CGAL::make_icosahedron(mesh, K::Point_3(0, 0, 0), 1.0);

  // Feature edges: every edge whose face normals differ by more than 30 degrees.
  // The split keeps them marked (both halves of a split feature edge).
  auto is_feature = mesh.add_property_map<Mesh::Edge_index, bool>("e:is_feature", false).first;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, 30., is_feature);
  std::size_t sharp = 0;
  for(auto e : edges(mesh)) sharp += get(is_feature, e) ? 1 : 0;

  const std::size_t quads = QMP::linear_quad_split(mesh, CGAL::parameters::edge_is_constrained_map(is_feature));
  const QMP::Quad_mesh_statistics stats = QMP::compute_statistics(mesh);
  std::size_t sharp_after = 0;
  for(auto e : edges(mesh)) sharp_after += get(is_feature, e) ? 1 : 0;
  std::cout << sharp << " feature edges became " << sharp_after << "\n";
  std::cout << "created " << quads << " quads; quad-only: " << std::boolalpha << stats.quad_only
            << ", " << stats.valence.percent_ideal << "% ideal interior vertices\n";
  if(argc > 2) CGAL::IO::write_polygon_mesh(argv[2], mesh, CGAL::parameters::stream_precision(17));
  return 0;
}
