// SPDX-License-Identifier: GPL-3.0-or-later
//
// qcoarsen() on the linear quad split of CGAL's elephant.off and fandisk.off
// (with its sharp edges as features) to 1/4 of the faces: valid quad-only
// manifold, same topology, no inverted quad, the target reached, quality bounds
// a little below the measured values (the split has about 50 % ideal vertices),
// the Hausdorff error bounded, the feature graph kept.
// Prints the statistics. Arguments: the divisor of the face count (default 4);
// `all` adds elephant on Polyhedron_3 and fandisk (default: elephant on Surface_mesh only);
// then optionally the smoothing iterations, `a` and `beta` (defaults 5, 0.01, 100).

#include "test_mesh_types.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/qcoarsen.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <limits>
#include <map>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

template <class Mesh, class ECM>
std::pair<std::size_t, std::size_t> corners_and_edges(const Mesh& m, const ECM& ecm)
{
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> deg;
  std::size_t n = 0;
  for(auto e : edges(m))
    if(get(ecm, e)) { ++n; ++deg[source(e, m)]; ++deg[target(e, m)]; }
  std::size_t c = 0;
  for(const auto& d : deg) if(d.second != 2) ++c;
  return { c, n };
}

unsigned int g_iterations = 5;
double g_a = 0.01, g_beta = 100.;

template <class Mesh>
void run(const std::string& file, bool features, std::size_t divisor, double min_ideal, double max_hausdorff)
{
  const std::string what = file + ", " + mesh_name<Mesh>();
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(file, m)) { QMP_EXPECT(false, "cannot read " << file); return; }
  auto ecm = get(CGAL::dynamic_edge_property_t<bool>(), m);
  for(auto e : edges(m)) put(ecm, e, false);
  if(features) CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 30., ecm);
  QMP::linear_quad_split(m, CGAL::parameters::edge_is_constrained_map(ecm));
  Mesh input = m;
  const auto s0 = QMP::compute_statistics(m);
  const auto fg0 = corners_and_edges(m, ecm);
  const std::size_t target = count_faces(m) / divisor;
  const QMP::Simplification_report r =
      QMP::qcoarsen(m, QMP::parameters::target_face_count(
                              target, QMP::parameters::cost_offset(g_a, QMP::parameters::valence_penalty(g_beta)))
                              .edge_is_constrained_map(ecm)
                              .number_of_iterations(g_iterations));
  const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  const auto s1 = QMP::compute_statistics(m);
  const auto fg1 = corners_and_edges(m, ecm);
  QMP_EXPECT_EQ(s1.euler_characteristic, s0.euler_characteristic, what << ": Euler characteristic");
  QMP_EXPECT_EQ(s1.boundary_loops, s0.boundary_loops, what << ": boundary loops");
  QMP_EXPECT_EQ(s1.connected_components, s0.connected_components, what << ": components");
  QMP_EXPECT(s1.scaled_jacobian.min > 0., what << ": min scaled Jacobian " << s1.scaled_jacobian.min);
  QMP_EXPECT(r.stop_reason == QMP::Simplification_report::target_reached, what << ": target " << target << " reached");
  QMP_EXPECT(s1.valence.percent_ideal >= min_ideal,
             what << ": ideal vertices " << s0.valence.percent_ideal << " -> " << s1.valence.percent_ideal
                  << " %, expected at least " << min_ideal);
  QMP_EXPECT_EQ(s1.scaled_jacobian.inverted_fraction, 0., what << ": inverted quads");
  QMP_EXPECT_EQ(fg1.first, fg0.first, what << ": feature corners");
  const double hd = QMP::hausdorff_error(input, m, 20000).relative;
  QMP_EXPECT(hd <= max_hausdorff, what << ": Hausdorff " << hd << " d_B, expected at most " << max_hausdorff);
  std::cout << what << "\n  faces " << r.faces_before << " -> " << r.faces_after << " (target " << target << ")"
            << "\n  ideal " << s0.valence.percent_ideal << " % -> " << s1.valence.percent_ideal << " %, extraordinary "
            << s1.valence.extraordinary << ", worst valence " << s1.valence.worst << "\n  scaled Jacobian min "
            << s1.scaled_jacobian.min << ", median " << s1.scaled_jacobian.median << ", mean " << s1.scaled_jacobian.mean
            << "\n  feature corners " << fg0.first << " -> " << fg1.first << ", feature edges " << fg0.second << " -> "
            << fg1.second << "\n  Hausdorff " << hd << " d_B\n" << r << std::endl;
}

int main(int argc, char** argv)
{
  const char* d = std::getenv("QMP_CGAL_DATA_DIR");
  if(!d) { std::cerr << "QMP_CGAL_DATA_DIR is not set" << std::endl; return EXIT_FAILURE; }
  const std::string dir = std::string(d) + "/meshes/";
  const std::size_t divisor = argc > 1 ? std::size_t(std::atoi(argv[1])) : 4;
  const bool all = argc > 2 && std::string(argv[2]) == "all";
  // optional knobs for experiments: smoothing iterations, a, beta
  if(argc > 3) g_iterations = unsigned(std::atoi(argv[3]));
  if(argc > 4) g_a = std::atof(argv[4]);
  if(argc > 5) g_beta = std::atof(argv[5]);
  // measured at 1/4 (both mesh types), default parameters: elephant 50.4 % -> 89.8 % ideal, Hausdorff
  // 0.0082 d_B (0.0202 before the geometric error factor and the quadric-corrected relaxation, see the
  // simplification manual); fandisk 50.1 % -> 86.2 %, 0.0022 d_B. Other divisors: only the invariants
  // (and +10 points).
  const bool quarter = divisor == 4;
  const double inf = std::numeric_limits<double>::infinity();
  run<SM>(dir + "elephant.off", false, divisor, quarter ? 86. : 60., quarter ? 0.012 : inf);
  if(all)
  {
    QMP_ALSO_ON_POLYHEDRON(run<Polyhedron>(dir + "elephant.off", false, divisor, quarter ? 86. : 60., quarter ? 0.012 : inf));
    run<SM>(dir + "fandisk.off", true, divisor, quarter ? 82. : 60., quarter ? 0.004 : inf);
  }
  return report("test_qcoarsen_data");
}
