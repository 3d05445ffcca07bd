// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// qmp remesh IN OUT --faces N [--method subdivide] [--simplifier qms|qcoarsen]
//                            [--features auto[:DEG]|none|FILE] [--smoothing K] [--preprocess F] [--error-weight G] [--json]
// qmp remesh            (no argument: the default model, fandisk, to about 5,000 quads)
// Quad-only remeshing of any polygon mesh by simplification and subdivision
// (seed section 4.5, remesh_by_simplification()).

#include "qmp_common.h"

#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/internal/json.h>
#include <CGAL/Quad_mesh_processing/remesh_by_simplification.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace QMP = CGAL::Quad_mesh_processing;

namespace qmp_cmd_remesh {

const char* const synopsis =
  "remesh    [IN OUT --faces N] [--method subdivide] [--simplifier qms|qcoarsen] [--features auto[:DEG]|none|FILE] [--smoothing K] [--preprocess F] [--error-weight G] [--json]";

#ifdef QMP_DEFAULT_DATA_DIR
const char* const default_model = QMP_DEFAULT_DATA_DIR "/meshes/fandisk.off";
#else
const char* const default_model = "";
#endif

int run(int argc, char** argv)
{
  qmp::Args args(argc, argv, { "--faces", "--method", "--simplifier", "--features", "--smoothing", "--preprocess", "--error-weight" }, { "--json" });
  args.require_positional(0, 2, synopsis);
  const bool default_run = args.positional().empty();
  if(!default_run && args.positional().size() != 2)
    throw qmp::Usage_error("expected IN and OUT (or no argument for the default model): qmp " + std::string(synopsis));
  if(default_run && *default_model == '\0')
    throw qmp::Usage_error("this qmp was built without CGAL's data set: give IN OUT --faces N");
  if(!default_run && !args.has("--faces"))
    throw qmp::Usage_error("--faces N is required; expected: qmp " + std::string(synopsis));
  const long faces = args.get_long("--faces", 5000);
  if(faces < 4) throw qmp::Usage_error("--faces must be at least 4");
  const std::string method = args.get("--method", "subdivide");
  if(method == "qmap")
    throw qmp::Usage_error("--method qmap (semi-regular remeshing, seed chapter 5) is not available yet; use --method subdivide");
  if(method != "subdivide") throw qmp::Usage_error("--method is subdivide");
  const std::string simplifier = args.get("--simplifier", "qms");
  if(simplifier != "qms" && simplifier != "qcoarsen") throw qmp::Usage_error("--simplifier is qms or qcoarsen");
  const long smoothing = args.get_long("--smoothing", 10);
  if(smoothing < 0) throw qmp::Usage_error("--smoothing must be non-negative");
  const std::string in = default_run ? std::string(default_model) : args.positional()[0];
  const std::string out = default_run ? std::string("fandisk-quad.off") : args.positional()[1];

  qmp::Mesh input;
  qmp::read_mesh(in, input);
  qmp::Feature_map ecm = input.add_property_map<qmp::Mesh::Edge_index, bool>("e:qmp_feature", false).first;
  const std::size_t nfeatures = qmp::mark_features(input, args.get("--features", "auto"), ecm);
  const QMP::Quad_mesh_statistics before = QMP::compute_statistics(input);
  // isotropic pre-remeshing at F times the final edge length; default: on when the feature
  // curves are too densely sampled for the base mesh
  const double preprocess = args.get_double(
      "--preprocess", QMP::default_isotropic_preprocessing(input, std::size_t(faces), ecm));
  if(!(preprocess >= 0.) || !std::isfinite(preprocess)) throw qmp::Usage_error("--preprocess must be a number >= 0");
  const double error_weight = args.get_double("--error-weight", QMP::default_smoothing_error_weight);
  if(!(error_weight >= 0.) || !std::isfinite(error_weight)) throw qmp::Usage_error("--error-weight must be a number >= 0");

  qmp::Mesh mesh;
  qmp::Feature_map out_ecm = mesh.add_property_map<qmp::Mesh::Edge_index, bool>("e:qmp_feature", false).first;
  qmp::Timer timer;
  const QMP::Remeshing_report r = QMP::remesh_by_simplification(
      input, mesh, std::size_t(faces), out_ecm,
      QMP::parameters::simplification_method(
          simplifier == "qms" ? QMP::Simplification_method::QMS : QMP::Simplification_method::QCOARSEN,
          QMP::parameters::isotropic_preprocessing_factor(
              preprocess, QMP::parameters::smoothing_error_weight(
                              error_weight, CGAL::parameters::edge_is_constrained_map(ecm).number_of_iterations(unsigned(smoothing))))));
  const double t_total = timer.seconds();
  std::size_t out_features = 0;
  for(auto e : edges(mesh)) out_features += get(out_ecm, e) ? 1 : 0;
  mesh.remove_property_map(out_ecm);
  mesh.collect_garbage();
  qmp::write_mesh(out, mesh);
  input.remove_property_map(ecm);
  const QMP::Quad_mesh_statistics after = QMP::compute_statistics(mesh);
  qmp::Timer th;
  const QMP::Hausdorff_error h = QMP::hausdorff_error(input, mesh);
  const double t_h = th.seconds();

  char line[512];
  std::snprintf(line, sizeof(line),
                "%s -> %s (subdivide, %s): %zu faces -> %zu quads (target %ld) in %.2f s, %.1f%% ideal, SJ min %.3f, "
                "%zu inverted, Hausdorff %.4g d_B",
                in.c_str(), out.c_str(), simplifier.c_str(), before.faces, after.faces, faces, t_total,
                after.valence.percent_ideal, after.scaled_jacobian.min,
                std::size_t(after.scaled_jacobian.inverted_fraction * double(after.faces) + 0.5), h.relative);
  std::cerr << line << "\n";

  std::ostringstream json;
  using QMP::internal::json_number;
  json << "{\n  \"command\": \"remesh\",\n  \"method\": \"subdivide\",\n  \"simplifier\": " << qmp::json_string(simplifier)
       << ",\n  \"input_file\": " << qmp::json_string(in) << ",\n  \"output_file\": " << qmp::json_string(out)
       << ",\n  \"target_faces\": " << faces << ",\n  \"feature_edges\": { \"input\": " << nfeatures
       << ", \"output\": " << out_features << " }"
       << ",\n  \"preprocessing\": { \"factor\": " << json_number(preprocess) << ", \"edge_length\": "
       << json_number(r.preprocessing_edge_length) << ", \"faces\": " << r.preprocessed_faces
       << ", \"paired_quads\": " << r.paired_quads << " }"
       << ",\n  \"smoothing\": { \"passes\": " << smoothing << ", \"error_weight\": " << json_number(error_weight) << " }"
       << ",\n  \"faces\": { \"split\": " << r.split_faces << ", \"simplified\": " << r.simplified_faces
       << ", \"final\": " << r.final_faces << " }"
       << ",\n  \"operations\": { \"polychord_collapses\": " << r.polychord_collapses
       << ", \"diagonal_collapses\": " << r.diagonal_collapses << ", \"quad_edge_merges\": " << r.quad_edge_merges
       << ", \"edge_rotations\": " << r.edge_rotations << ", \"valence_collapses\": " << r.valence_collapses << " }"
       << ",\n  \"time_seconds\": { \"preprocess\": " << json_number(r.time_preprocess) << ", \"split\": " << json_number(r.time_split) << ", \"simplify\": " << json_number(r.time_simplify)
       << ", \"subdivide\": " << json_number(r.time_subdivide) << ", \"smooth\": " << json_number(r.time_smooth)
       << ", \"total\": " << json_number(t_total) << ", \"hausdorff\": " << json_number(t_h) << " }"
       << ",\n  \"hausdorff\": { \"relative\": " << json_number(h.relative) << ", \"symmetric\": " << json_number(h.symmetric)
       << ", \"bbox_diagonal\": " << json_number(h.bbox_diagonal) << " },\n  \"input\": ";
  QMP::write_json(json, before, "  ");
  json << ",\n  \"output\": ";
  QMP::write_json(json, after, "  ");
  json << "\n}\n";
  if(args.flag("--json")) std::cout << json.str();
  if(default_run)
  {
    const std::string report = "fandisk-quad.json";
    std::ofstream f(report);
    if(!(f << json.str())) throw qmp::Bad_input(report + ": cannot write the report");
    std::cerr << "wrote " << out << " and " << report << "\n";
  }
  return 0;
}

qmp::Register_command reg{ { "remesh", synopsis, &run } };

} // namespace qmp_cmd_remesh
