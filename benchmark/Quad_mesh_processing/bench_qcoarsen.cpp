// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed and quality of qcoarsen() on the linear quad split of a triangle mesh
// (default: CGAL's bunny00.off, 226k quads) to N quads (default 10,000),
// side by side, in the same run, with CGAL's
// Surface_mesh_simplification::edge_collapse with the Garland-Heckbert
// policies on the triangulated split (2 triangles per quad) reduced to 2N
// triangles, i.e. the same surface reduced by the same share of its faces.
// QMS (simplify_quad_mesh()) on the same split to the same count is reported in
// the same table, and both with the other setting of max_wide_detour_chain_length (both
// without wide detours); with `in-place`, both are run again with spatial_sorting(false).
// Usage: bench_qcoarsen [mesh.off [N [in-place]]]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_policies.h>

#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/qcoarsen.h>
#include <CGAL/Quad_mesh_processing/simplify_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QMP = CGAL::Quad_mesh_processing;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;

static std::size_t nfaces(const Mesh& m) { return std::size_t(std::distance(faces(m).begin(), faces(m).end())); }

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(QMP_CGAL_DATA_DIR) + "/meshes/bunny00.off";
  const std::size_t target = argc > 2 ? std::size_t(std::atol(argv[2])) : 10000;
  Mesh input;
  if(!CGAL::IO::read_polygon_mesh(file, input)) { std::cerr << "cannot read " << file << "\n"; return EXIT_FAILURE; }
  Mesh split = input;
  QMP::linear_quad_split(split);
  const auto s0 = QMP::compute_statistics(split);
  const std::size_t q0 = nfaces(split);

  // One quad simplification of a copy of the split: time, statistics, validity, error.
  struct Quad_run
  {
    Mesh mesh;
    double seconds = 0.;
    QMP::Quad_mesh_statistics stats;
    bool valid = false;
    double hausdorff = 0.;
  };
  auto run_quads = [&](const auto& simplify) {
    Quad_run q;
    q.mesh = split;
    const auto start = std::chrono::steady_clock::now();
    simplify(q.mesh);
    q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    q.stats = QMP::compute_statistics(q.mesh);
    q.valid = QMP::check_mesh_validity(q.mesh).is_valid_quad_mesh();
    q.hausdorff = QMP::hausdorff_error(split, q.mesh, 100000).relative;
    return q;
  };
  QMP::Simplification_report r;
  const Quad_run qc = run_quads([&](Mesh& m) { r = QMP::qcoarsen(m, QMP::parameters::target_face_count(target)); });
  QMP::Quad_simplification_report rq;
  const Quad_run qms = run_quads([&](Mesh& m) { rq = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(target)); });
  // the wide detours of the rotations: off for qcoarsen() (6 by default), off for QMS (10 by default)
  QMP::Simplification_report r_w;
  const Quad_run qc_w = run_quads([&](Mesh& m) {
    r_w = QMP::qcoarsen(m, QMP::parameters::target_face_count(target, QMP::parameters::max_wide_detour_chain_length(0u)));
  });
  QMP::Quad_simplification_report rq_w;
  const Quad_run qms_w = run_quads([&](Mesh& m) {
    rq_w = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(target, QMP::parameters::max_wide_detour_chain_length(0u)));
  });
  // with a third argument `in-place`: both again without the spatially sorted copy
  const bool in_place = argc > 3 && std::string(argv[3]) == "in-place";
  QMP::Simplification_report r_ip;
  QMP::Quad_simplification_report rq_ip;
  Quad_run qc_ip, qms_ip;
  if(in_place)
  {
    qc_ip = run_quads([&](Mesh& m) {
      r_ip = QMP::qcoarsen(m, QMP::parameters::target_face_count(target, QMP::parameters::spatial_sorting(false)));
    });
    qms_ip = run_quads([&](Mesh& m) {
      rq_ip = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(target, QMP::parameters::spatial_sorting(false)));
    });
  }

  // CGAL Garland-Heckbert edge collapse on the triangulated split, to `left` triangles: time,
  // triangles left, the reduced mesh
  typedef SMS::GarlandHeckbert_plane_policies<Mesh, K> GH;
  auto run_gh = [&](std::size_t left, double& seconds, Mesh& tri) {
    tri = split;
    PMP::triangulate_faces(tri);
    const auto t1 = std::chrono::steady_clock::now();
    GH gh(tri);
    // CGAL 5.5 counts edges: 2N triangles of a closed mesh have 3N edges
    SMS::Count_stop_predicate<Mesh> stop(3 * left / 2);
    SMS::edge_collapse(tri, stop, CGAL::parameters::get_cost(gh.get_cost()).get_placement(gh.get_placement()));
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    tri.collect_garbage();
    return nfaces(tri);
  };
  const std::size_t t_faces0 = 2 * q0;
  // reduced to 2N triangles: the same share of the faces removed
  Mesh tri;
  double t_gh = 0.;
  const std::size_t t_faces1 = run_gh(2 * target, t_gh, tri);
  const double hd_gh = QMP::hausdorff_error(split, tri, 100000).relative;
  const double rate_gh = double(t_faces0 - t_faces1) / t_gh;
  // reduced by as many triangles as qcoarsen() removed quads (the literal "reduced by the same
  // number of faces" of issue 4; the fixed costs of CGAL's run, its quadrics and its queue of
  // every edge, are then spread over half as many collapses)
  Mesh tri_n;
  double t_gh_n = 0.;
  const std::size_t t_faces_n = run_gh(t_faces0 - (q0 - r.faces_after), t_gh_n, tri_n);
  const double rate_gh_n = double(t_faces0 - t_faces_n) / t_gh_n;
  const double rate_qc = double(q0 - r.faces_after) / qc.seconds, rate_qms = double(q0 - rq.final_faces) / qms.seconds;
  std::printf("input %s: %zu triangles, split %zu quads (%.1f %% ideal)\n", file.c_str(), nfaces(input), q0,
              s0.valence.percent_ideal);
  std::printf("%-28s %10s %10s %9s %12s %8s %8s %8s %10s\n", "method", "faces", "->", "time (s)", "faces/s",
              "ideal %", "SJ min", "SJ med", "Hausdorff");
  auto print_quads = [&](const char* name, const Quad_run& q, std::size_t faces_after, double rate) {
    std::printf("%-28s %10zu %10zu %9.3f %12.0f %8.2f %8.3f %8.3f %10.5f%s\n", name, q0, faces_after, q.seconds, rate,
                q.stats.valence.percent_ideal, q.stats.scaled_jacobian.min, q.stats.scaled_jacobian.median, q.hausdorff,
                q.valid ? "" : "  INVALID");
  };
  print_quads("qcoarsen (quads)", qc, r.faces_after, rate_qc);
  print_quads("QMS (quads)", qms, rq.final_faces, rate_qms);
  print_quads("qcoarsen, no wide detours", qc_w, r_w.faces_after, double(q0 - r_w.faces_after) / qc_w.seconds);
  print_quads("QMS, no wide detours", qms_w, rq_w.final_faces, double(q0 - rq_w.final_faces) / qms_w.seconds);
  if(in_place)
  {
    print_quads("qcoarsen in place (quads)", qc_ip, r_ip.faces_after, double(q0 - r_ip.faces_after) / qc_ip.seconds);
    print_quads("QMS in place (quads)", qms_ip, rq_ip.final_faces, double(q0 - rq_ip.final_faces) / qms_ip.seconds);
  }
  std::printf("%-28s %10zu %10zu %9.3f %12.0f %8s %8s %8s %10.5f\n", "CGAL GH edge_collapse (tris)", t_faces0, t_faces1,
              t_gh, rate_gh, "-", "-", "-", hd_gh);
  std::printf("%-28s %10zu %10zu %9.3f %12.0f %8s %8s %8s %10s\n", "CGAL GH, as many removed", t_faces0, t_faces_n,
              t_gh_n, rate_gh_n, "-", "-", "-", "-");
  std::printf("ratio of faces removed per second (qcoarsen / CGAL): %.3f, (QMS / CGAL): %.3f\n", rate_qc / rate_gh,
              rate_qms / rate_gh);
  std::printf("the same, CGAL removing as many faces as qcoarsen: (qcoarsen / CGAL): %.3f, (QMS / CGAL): %.3f\n",
              rate_qc / rate_gh_n, rate_qms / rate_gh_n);
  // the targets of the package (issue 4): under 10 s for bunny00 -> 10k quads, at least 1/3 of CGAL's rate
  std::printf("targets: time %.2f s %s 10 s, rate ratio %.3f %s 0.333, inverted quads %s\n", qc.seconds,
              qc.seconds < 10. ? "<" : ">=",
              rate_qc / rate_gh, rate_qc / rate_gh >= 1. / 3. ? ">=" : "<",
              qc.stats.scaled_jacobian.inverted_fraction > 0. ? "yes" : "none");
  std::printf("qcoarsen phases: attributes %.3f s, simplification %.3f s, smoothing %.3f s\n", r.time_attributes,
              r.time_simplification, r.time_smoothing);
  std::cout << r;
  std::printf("QMS: %zu polychord and %zu diagonal collapses, %zu quality refusals, %.3f s\n", rq.polychord_collapses,
              rq.diagonal_collapses, rq.quality_refusals, rq.seconds);
  return qc.valid && qms.valid && (!in_place || (qc_ip.valid && qms_ip.valid)) ? EXIT_SUCCESS : EXIT_FAILURE;
}
