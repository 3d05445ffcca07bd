// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality of qcoarsen() over two sets of CGAL's meshes: the linear quad split of
// each mesh simplified to 1/D of its faces (default D = 4) with the default
// parameters, one row per mesh (share of ideal vertices, scaled Jacobian min and
// median, Hausdorff error of the result to the split relative to d_B, 20,000
// samples) and the means of each set. The organic set has no features; the CAD set
// keeps its sharp edges (PMP::detect_sharp_edges(), 30 degrees) as constraints.
// The figures of the simplification chapter of the manual ("Geometric error in the
// cost") come from this program.
// Usage: bench_qcoarsen_quality [--in-place] [--wide N] [D [geometric_error_scale|default [mesh[:f] ...]]]
// (the scale defaults to qcoarsen()'s; listed meshes, by their name in CGAL's data/meshes, replace
// the two sets, `:f` keeping the sharp edges: e.g. `4 default elephant armadillo bunny00 fandisk:f`;
// `--in-place` runs qcoarsen() with spatial_sorting(false), `--wide N` with
// max_wide_detour_chain_length(N)).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/qcoarsen.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QMP = CGAL::Quad_mesh_processing;

struct Row
{
  double ideal = 0., sj_min = 0., sj_median = 0., hausdorff = 0.;
};

// one mesh: false if it cannot be read or simplified
static bool run(const std::string& name, bool features, std::size_t divisor, double scale, bool sort, int wide,
                Row& row)
{
  Mesh m;
  const std::string file = std::string(QMP_CGAL_DATA_DIR) + "/meshes/" + name + ".off";
  if(!CGAL::IO::read_polygon_mesh(file, m)) return false;
  auto ecm = m.add_property_map<Mesh::Edge_index, bool>("e:qmp_features", false).first;
  if(features) CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 30., ecm);
  try
  {
    QMP::linear_quad_split(m, CGAL::parameters::edge_is_constrained_map(ecm));
    const Mesh split = m;
    const std::size_t target = m.number_of_faces() / divisor;
    // the run with max_wide_detour_chain_length(wide), or qcoarsen()'s default when wide < 0
    auto coarsen = [&](const auto& np) {
      if(wide < 0)
        QMP::qcoarsen(m, np.edge_is_constrained_map(ecm));
      else
        QMP::qcoarsen(m, QMP::parameters::max_wide_detour_chain_length(unsigned(wide), np).edge_is_constrained_map(ecm));
    };
    if(scale < 0.)
      coarsen(QMP::parameters::target_face_count(target, QMP::parameters::spatial_sorting(sort)));
    else
      coarsen(QMP::parameters::target_face_count(
          target, QMP::parameters::geometric_error_scale(scale, QMP::parameters::spatial_sorting(sort))));
    const auto s = QMP::compute_statistics(m);
    row.ideal = s.valence.percent_ideal;
    row.sj_min = s.scaled_jacobian.min;
    row.sj_median = s.scaled_jacobian.median;
    row.hausdorff = QMP::hausdorff_error(split, m, 20000).relative;
    std::printf("%-26s %8zu -> %6zu %8.2f %8.3f %8.3f %10.4f\n", name.c_str(), std::size_t(split.number_of_faces()),
                std::size_t(m.number_of_faces()), row.ideal, row.sj_min, row.sj_median, row.hausdorff);
    return true;
  }
  catch(const std::exception& e)
  {
    std::printf("%-26s skipped: %s\n", name.c_str(), e.what());
    return false;
  }
}

int main(int argc_in, char** argv_in)
{
  // --in-place anywhere: qcoarsen() without the spatially sorted copy
  // --wide N anywhere: qcoarsen() with max_wide_detour_chain_length(N)
  bool sort = true;
  int wide = -1; // qcoarsen()'s default
  std::vector<char*> args;
  for(int i = 0; i < argc_in; ++i)
  {
    if(std::string(argv_in[i]) == "--in-place") sort = false;
    else if(std::string(argv_in[i]) == "--wide" && i + 1 < argc_in) wide = std::atoi(argv_in[++i]);
    else args.push_back(argv_in[i]);
  }
  const int argc = int(args.size());
  char** argv = args.data();
  const std::size_t divisor = argc > 1 ? std::size_t(std::atol(argv[1])) : 4;
  const double scale = (argc > 2 && std::string(argv[2]) != "default") ? std::atof(argv[2]) : -1.;
  if(divisor < 1) { std::fprintf(stderr, "the divisor must be at least 1\n"); return EXIT_FAILURE; }
  const std::vector<std::string> organic = { "elephant", "cow", "dino", "bull", "camel", "homer", "triceratops",
                                             "knot2", "femur", "mushroom", "lion-head", "bear_bis", "man" };
  const std::vector<std::string> cad = { "fandisk", "blade", "anchor_dense", "cheese", "mech-holes-shark",
                                         "rotor_small", "couplingdown", "cylinder_locally_refined", "turbine",
                                         "fandisk_large" };
  // the sets: (title, names, features)
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, bool>>>> sets;
  auto add_set = [&](const std::string& title, const std::vector<std::string>& names, bool features) {
    sets.push_back({ title, {} });
    for(const std::string& n : names) sets.back().second.push_back({ n, features });
  };
  if(argc > 3)
  {
    sets.push_back({ "listed meshes", {} });
    for(int i = 3; i < argc; ++i)
    {
      const std::string a = argv[i];
      const bool f = a.size() > 2 && a.compare(a.size() - 2, 2, ":f") == 0;
      sets.back().second.push_back({ f ? a.substr(0, a.size() - 2) : a, f });
    }
  }
  else
  {
    add_set("organic, no features", organic, false);
    add_set("CAD, sharp edges (30 deg) kept", cad, true);
  }
  std::printf("# qcoarsen() on linear splits to 1/%zu, geometric_error_scale %s, %s, max_wide_detour_chain_length %s\n",
              divisor, scale < 0. ? "default" : std::to_string(scale).c_str(), sort ? "spatially sorted copy" : "in place",
              wide < 0 ? "default" : std::to_string(wide).c_str());
  std::printf("%-26s %18s %8s %8s %8s %10s\n", "mesh", "quads", "ideal %", "SJ min", "SJ med", "Hausdorff");
  for(const auto& set : sets)
  {
    std::printf("# %s\n", set.first.c_str());
    Row mean;
    double worst = 0.;
    std::size_t n = 0;
    for(const auto& mesh : set.second)
    {
      Row r;
      if(!run(mesh.first, mesh.second, divisor, scale, sort, wide, r)) continue;
      ++n;
      mean.ideal += r.ideal;
      mean.sj_min += r.sj_min;
      mean.sj_median += r.sj_median;
      mean.hausdorff += r.hausdorff;
      worst = (std::max)(worst, r.hausdorff);
    }
    if(n == 0) continue;
    const double k = 1. / double(n);
    std::printf("%-26s %18zu %8.2f %8.3f %8.4f %10.4f (worst %.4f)\n", "mean", n, k * mean.ideal, k * mean.sj_min,
                k * mean.sj_median, k * mean.hausdorff, worst);
  }
  return EXIT_SUCCESS;
}
