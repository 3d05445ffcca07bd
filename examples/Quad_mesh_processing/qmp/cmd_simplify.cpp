// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// qmp simplify IN OUT --faces N [--method qms|qcoarsen] [--features auto[:DEG]|none|FILE]
//                              [--max-error E] [--smoothing K] [--wide L] [--json]
// Quad-only simplification of a quad mesh (seed chapter 4). FILE lists feature
// edges as pairs of 0-based vertex indices of IN, one pair per line. --wide L is
// max_wide_detour_chain_length(L) of the rotations (default: the method's, 10 for QMS, 6 for
// qCoarsen).

#include "qmp_common.h"

#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/internal/json.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/qcoarsen.h>
#include <CGAL/Quad_mesh_processing/remove_doublets.h>
#include <CGAL/Quad_mesh_processing/simplify_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace QMP = CGAL::Quad_mesh_processing;

namespace qmp_cmd_simplify {

const char* const synopsis =
  "simplify  IN OUT --faces N [--method qms|qcoarsen] [--features auto[:DEG]|none|FILE] [--max-error E] [--smoothing K] [--wide L] [--json]";

typedef qmp::Feature_map Feature_map;

struct Qms_progress : QMP::Quad_simplification_visitor_base
{
  qmp::Progress* bar;
  std::size_t start = 0;
  explicit Qms_progress(qmp::Progress* b) : bar(b) {}
  void on_started(std::size_t f) { start = f; }
  bool on_progress(std::size_t f, std::size_t target)
  {
    if(start > target) bar->update(double(start - f) / double(start - target));
    return true;
  }
};

struct Qcoarsen_progress : QMP::Quad_coarsening_visitor_base
{
  qmp::Progress* bar;
  explicit Qcoarsen_progress(qmp::Progress* b) : bar(b) {}
  bool on_progress(double fraction) { bar->update(fraction); return true; }
};

int run(int argc, char** argv)
{
  qmp::Args args(argc, argv, { "--faces", "--method", "--features", "--max-error", "--smoothing", "--wide" }, { "--json" });
  args.require_positional(2, 2, synopsis);
  if(!args.has("--faces")) throw qmp::Usage_error("--faces N is required; expected: qmp " + std::string(synopsis));
  const long faces = args.get_long("--faces", 0);
  if(faces < 1) throw qmp::Usage_error("--faces must be positive");
  const std::string method = args.get("--method", "qcoarsen");
  if(method != "qms" && method != "qcoarsen") throw qmp::Usage_error("--method is qms or qcoarsen");
  const double max_error = args.get_double("--max-error", std::numeric_limits<double>::infinity());
  const long smoothing = args.get_long("--smoothing", 5);
  if(smoothing < 0) throw qmp::Usage_error("--smoothing must be non-negative");
  // the longest wide detour of the rotations: QMS's default 10, qCoarsen's 6
  const long wide = args.get_long("--wide", method == "qms" ? 10 : 6);
  if(wide < 0) throw qmp::Usage_error("--wide must be non-negative");
  const std::string in = args.positional()[0], out = args.positional()[1];

  qmp::Mesh mesh;
  qmp::read_mesh(in, mesh);
  const qmp::Mesh input = mesh; // the Hausdorff error is measured against the file as read
  QMP::Mesh_validity v = QMP::check_mesh_validity(mesh);
  // Doublets (two quads sharing two edges at a valence-2 vertex) are the only defect a
  // simplification repairs itself: they have the highest priority in QMS (seed 4.2.2).
  std::size_t input_doublets = 0;
  if(!v.is_valid_quad_mesh() && v.is_quad_only() && v.is_manifold() && v.is_finite() && v.combinatorially_valid &&
     v.faces_with_repeated_vertices == 0 && v.quads_without_four_unique_chords > 0)
  {
    input_doublets = QMP::remove_doublets(mesh);
    v = QMP::check_mesh_validity(mesh);
    if(input_doublets > 0) std::cerr << in << ": removed " << input_doublets << " doublets first\n";
  }
  if(!v.is_valid_quad_mesh())
    throw qmp::Bad_input(in + ": not a valid quad mesh (" + v.first_problem() + "); `qmp split` makes any polygon mesh quad-only");
  mesh.collect_garbage();
  Feature_map ecm = mesh.add_property_map<qmp::Mesh::Edge_index, bool>("e:qmp_feature", false).first;
  const std::size_t nfeatures = qmp::mark_features(mesh, args.get("--features", "auto"), ecm);
  const QMP::Quad_mesh_statistics before = QMP::compute_statistics(mesh);

  qmp::Progress bar("simplify");
  qmp::Timer timer;
  std::string counts;
  if(method == "qms")
  {
    const QMP::Quad_simplification_report r = QMP::simplify_quad_mesh(mesh,
        QMP::parameters::target_face_count(std::size_t(faces),
                                           QMP::parameters::max_relative_error(
                                               max_error, QMP::parameters::max_wide_detour_chain_length(unsigned(wide))))
            .edge_is_constrained_map(ecm).number_of_iterations(unsigned(smoothing)).visitor(Qms_progress(&bar)));
    counts = "\"polychord_collapses\": " + std::to_string(r.polychord_collapses) + ", \"diagonal_collapses\": " +
             std::to_string(r.diagonal_collapses) + ", \"edge_rotations\": " + std::to_string(r.edge_rotations) +
             ", \"error_bound_refusals\": " + std::to_string(r.error_bound_refusals);
  }
  else
  {
    const QMP::Simplification_report r = QMP::qcoarsen(mesh,
        QMP::parameters::target_face_count(std::size_t(faces),
                                           QMP::parameters::max_relative_error(
                                               max_error, QMP::parameters::max_wide_detour_chain_length(unsigned(wide))))
            .edge_is_constrained_map(ecm).number_of_iterations(unsigned(smoothing)).visitor(Qcoarsen_progress(&bar)));
    counts = "\"quad_edge_merges\": " + std::to_string(r.qe_merges) + ", \"diagonal_collapses\": " + std::to_string(r.qu_merges) +
             ", \"edge_rotations\": " + std::to_string(r.edge_rotations) +
             ", \"partition_seam_edges\": " + std::to_string(r.partition_seam_edges) +
             ", \"error_bound_refusals\": " + std::to_string(r.error_bound_refusals);
  }
  bar.done();
  const double t_simplify = timer.seconds();
  mesh.remove_property_map(ecm);
  mesh.collect_garbage();
  qmp::write_mesh(out, mesh);
  const QMP::Quad_mesh_statistics after = QMP::compute_statistics(mesh);
  qmp::Timer th;
  const QMP::Hausdorff_error h = QMP::hausdorff_error(input, mesh);
  const double t_h = th.seconds();

  char line[512];
  std::snprintf(line, sizeof(line), "%s -> %s (%s): %zu -> %zu quads in %.2f s, %.1f%% -> %.1f%% ideal, SJ min %.3f, Hausdorff %.4g d_B",
                in.c_str(), out.c_str(), method.c_str(), before.faces, after.faces, t_simplify, before.valence.percent_ideal,
                after.valence.percent_ideal, after.scaled_jacobian.min, h.relative);
  std::cerr << line << "\n";
  if(args.flag("--json"))
  {
    using QMP::internal::json_number;
    std::cout << "{\n  \"command\": \"simplify\",\n  \"method\": " << qmp::json_string(method)
              << ",\n  \"input_file\": " << qmp::json_string(in) << ",\n  \"output_file\": " << qmp::json_string(out)
              << ",\n  \"target_faces\": " << faces << ",\n  \"input_doublets_removed\": " << input_doublets
              << ",\n  \"feature_edges\": " << nfeatures << ",\n  \"max_wide_detour_chain_length\": " << wide
              << ",\n  \"operations\": { " << counts << " }"
              << ",\n  \"time_seconds\": { \"simplify\": " << json_number(t_simplify) << ", \"hausdorff\": " << json_number(t_h) << " }"
              << ",\n  \"hausdorff\": { \"relative\": " << json_number(h.relative) << ", \"symmetric\": " << json_number(h.symmetric)
              << ", \"bbox_diagonal\": " << json_number(h.bbox_diagonal) << " },\n  \"input\": ";
    QMP::write_json(std::cout, before, "  ");
    std::cout << ",\n  \"output\": ";
    QMP::write_json(std::cout, after, "  ");
    std::cout << "\n}\n";
  }
  return 0;
}

qmp::Register_command reg{ { "simplify", synopsis, &run } };

} // namespace qmp_cmd_simplify
