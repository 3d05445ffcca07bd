// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality, accuracy and speed of remesh_by_simplification() (seed 4.5 with the package's
// pre-remeshing, triangle pairing, rotation pairs and error-weighted smoothing) on CAD meshes
// with their sharp edges (30 degrees) as features, side by side, in the same run, with CGAL's
// nearest analogue: Polygon_mesh_processing::isotropic_remeshing() of the same input to about the
// same number of vertices, sharp edges constrained, which makes triangles. Its edge length is
// 1.19 sqrt(area / N): an equilateral triangulation with N vertices has edges of
// 1.07 sqrt(area / N), but isotropic_remeshing() ends below its target length (1.07 gave 6,173
// vertices on fandisk for N = 5,000; 1.19 gives 5,536 there, 4,827 on anchor, 4,832 on joint).
// Usage: bench_remesh [N [mesh.off ...]]   (default: N = 5000, CGAL's fandisk, anchor and joint)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/remesh_by_simplification.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QMP = CGAL::Quad_mesh_processing;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  const std::size_t target = argc > 1 ? std::size_t(std::atol(argv[1])) : 5000;
  std::vector<std::string> files;
  for(int i = 2; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty())
    for(const char* m : { "fandisk", "anchor", "joint" }) files.push_back(std::string(QMP_CGAL_DATA_DIR) + "/meshes/" + m + ".off");
  if(target < 4) { std::cerr << "N must be at least 4\n"; return EXIT_FAILURE; }

  std::printf("| model | method | faces | vertices | %% ideal | SJ median | inverted | Hausdorff / d_B | time s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for(const std::string& file : files)
  {
    Mesh input;
    if(!CGAL::IO::read_polygon_mesh(file, input)) { std::cerr << "cannot read " << file << "\n"; return EXIT_FAILURE; }
    const std::string name = file.substr(file.find_last_of("/\\") + 1);
    auto ecm = input.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
    PMP::detect_sharp_edges(input, 30., ecm);

    // ours
    Mesh quads;
    auto out_ecm = quads.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
    auto t0 = std::chrono::steady_clock::now();
    QMP::remesh_by_simplification(input, quads, target, out_ecm, CGAL::parameters::edge_is_constrained_map(ecm));
    const double t_ours = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    quads.remove_property_map(out_ecm);
    quads.collect_garbage();
    const auto s = QMP::compute_statistics(quads);
    const bool valid = QMP::check_mesh_validity(quads).is_valid_quad_mesh();
    const double h_ours = QMP::hausdorff_error(input, quads).relative;
    std::printf("| %s | remesh_by_simplification (QMS)%s | %zu | %zu | %.1f | %.3f | %zu | %.4f | %.2f |\n", name.c_str(),
                valid ? "" : " INVALID", s.faces, s.vertices, s.valence.percent_ideal,
                s.scaled_jacobian.median, std::size_t(s.scaled_jacobian.inverted_fraction * double(s.faces) + 0.5),
                h_ours, t_ours);

    // CGAL's isotropic remeshing to about as many vertices (the triangles are not quads: the
    // valence column counts ideal valence 6, the scaled-Jacobian columns do not apply)
    Mesh tris = input;
    auto tri_ecm = tris.property_map<Mesh::Edge_index, bool>("e:feature").first;
    const double length = 1.19 * std::sqrt(CGAL::to_double(PMP::area(tris)) / double(target));
    t0 = std::chrono::steady_clock::now();
    PMP::isotropic_remeshing(faces(tris), length, tris,
                             CGAL::parameters::edge_is_constrained_map(tri_ecm).protect_constraints(false).number_of_iterations(5));
    const double t_cgal = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    tris.remove_property_map(tri_ecm);
    tris.collect_garbage();
    std::size_t six = 0;
    for(auto v : vertices(tris)) six += degree(v, tris) == 6 ? 1 : 0;
    const double h_cgal = QMP::hausdorff_error(input, tris).relative;
    std::printf("| %s | PMP::isotropic_remeshing (triangles) | %zu | %zu | %.1f (valence 6) | - | - | %.4f | %.2f |\n",
                name.c_str(), std::size_t(num_faces(tris)), std::size_t(num_vertices(tris)),
                100. * double(six) / double(num_vertices(tris)), h_cgal, t_cgal);
    std::fflush(stdout);
  }
  return EXIT_SUCCESS;
}
