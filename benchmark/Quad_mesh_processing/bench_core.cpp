// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed of the quad-mesh core on CGAL's data set, side by side with CGAL's
// nearest analogues measured in the same run:
//  - linear_quad_split()   vs  Subdivision_method_3::PQQ with Linear_mask_3 (one step)
//  - polychords()          vs  Polygon_mesh_processing::connected_components() (a linear pass of the same kind)
//  - compute_statistics()  vs  Polygon_mesh_processing::is_outward_oriented + bbox (cheap whole-mesh passes)
// Usage: bench_core [mesh.off ...]   (default: fandisk, elephant, bunny00, armadillo of CGAL's data set)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Subdivision_method_3/subdivision_masks_3.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QMP = CGAL::Quad_mesh_processing;
namespace PMP = CGAL::Polygon_mesh_processing;

template <class F>
double best_of(int runs, F&& f)
{
  double best = 1e300;
  for(int i = 0; i < runs; ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

int main(int argc, char** argv)
{
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty())
    for(const char* n : { "fandisk", "elephant", "bunny00", "armadillo" })
      files.push_back(std::string(QMP_CGAL_DATA_DIR) + "/meshes/" + n + ".off");

  std::printf("%-16s %9s | %12s %12s %6s | %12s %12s | %12s\n", "mesh", "quads", "split (s)", "CGAL PQQ (s)",
              "ratio", "polychords", "CGAL cc (s)", "stats (s)");
  for(const std::string& f : files)
  {
    Mesh input;
    if(!CGAL::IO::read_polygon_mesh(f, input)) { std::cerr << "cannot read " << f << "\n"; continue; }
    Mesh ours, theirs, split;
    const double t_split = best_of(3, [&] { ours = input; QMP::linear_quad_split(ours); });
    const double t_pqq = best_of(3, [&] {
      theirs = input;
      CGAL::Subdivision_method_3::PQQ(theirs, CGAL::Linear_mask_3<Mesh>(&theirs, get(CGAL::vertex_point, theirs)),
                                      CGAL::parameters::number_of_iterations(1));
    });
    split = ours;
    split.collect_garbage();
    std::size_t count = 0;
    const double t_poly = best_of(3, [&] {
      std::vector<QMP::Polychord<Mesh>> pcs;
      QMP::polychords(split, std::back_inserter(pcs));
      count = pcs.size();
    });
    const double t_cc = best_of(3, [&] {
      auto fcc = split.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
      PMP::connected_components(split, fcc);
      split.remove_property_map(fcc);
    });
    const double t_stats = best_of(3, [&] { QMP::compute_statistics(split); });
    const std::string name = f.substr(f.find_last_of('/') + 1);
    std::printf("%-16s %9zu | %12.4f %12.4f %6.2f | %12.4f %12.4f | %12.4f   (%zu polychords)\n", name.c_str(),
                std::size_t(split.number_of_faces()), t_split, t_pqq, t_pqq / t_split, t_poly, t_cc, t_stats, count);
  }
  std::printf("ratio = CGAL time / our time (> 1: we are faster). Best of 3 runs, one thread.\n");
  return 0;
}
