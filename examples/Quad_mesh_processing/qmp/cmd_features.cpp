// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// qmp features IN_POINTS OUT_PREFIX [--smax R] [--tau T|auto] [--radius R] [--seed S]
//              [--spline-tol T] [--seg-radius R] [--denoise N] [--stride K] [--fold-gain G]
//              [--fold-bend B] [--max-rounding M] [--sequential] [--json]
// --denoise N: N passes of the feature-preserving denoising of noisy input (default: automatic)
// --stride K: on noisy input, stages 1 and 2 visit every K-th point (candidate_stride; default: automatic)
// --fold-gain G: on noisy input, the shallow-edge test of single-surface neighbourhoods (fold_gain;
//                default 0.1, 0 turns it off)
// --fold-bend B: on noisy input, stage 1 also selects the points whose MLS quadric bends by more
//                than B / R (fold_bend; default 0.4, 0 turns it off)
// --max-rounding M: on noisy input, polylines along edges rounded by more than M noise units are
//                dropped (max_rounding; default 0, 'inf' turns the filter off)
// Feature curves of a point cloud (seed chapter 3). Writes
//   OUT_PREFIX.polylines.txt  sampled curves, CGAL polylines format (n x1 y1 z1 ... per line)
//   OUT_PREFIX.curves.json    degree, knots, control points of every B-spline, corners
//   OUT_PREFIX.segments.ply   the input points with a feature-aligned region id

#include "qmp_common.h"

#include <CGAL/Quad_mesh_processing/extract_feature_curves.h>
#include <CGAL/Quad_mesh_processing/feature_aligned_segmentation.h>
#include <CGAL/Quad_mesh_processing/internal/json.h>

#include <CGAL/IO/read_points.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;

namespace qmp_cmd_features {

const char* const synopsis =
  "features IN_POINTS OUT_PREFIX [--smax R] [--tau T|auto] [--radius R] [--seed S] [--spline-tol T] "
  "[--seg-radius R] [--denoise N] [--stride K] [--fold-gain G] [--fold-bend B] [--max-rounding M] [--sequential] "
  "[--json]";

void read_points(const std::string& path, std::vector<qmp::Point_3>& points)
{
  {
    std::ifstream probe(path);
    if(!probe) throw qmp::Bad_input(path + ": cannot open file");
  }
  bool ok = false;
  try { ok = CGAL::IO::read_points(path, std::back_inserter(points)); }
  catch(const std::exception& e) { throw qmp::Bad_input(path + ": cannot read points (" + e.what() + ")"); }
  if(!ok) throw qmp::Bad_input(path + ": cannot read points (unknown format or malformed file; a 'nan' stops CGAL's readers)");
  if(points.empty()) throw qmp::Bad_input(path + ": no point");
}

std::ofstream open_out(const std::string& path)
{
  std::ofstream out(path);
  if(!out) throw qmp::Bad_input(path + ": cannot write");
  out.precision(17);
  return out;
}

template <class Tag>
QMP::Feature_curves_3<qmp::Kernel> run_extraction(const std::vector<qmp::Point_3>& points, double R, double smax,
                                                  double tau, unsigned seed, double tol, int denoise,
                                                  unsigned stride, double fold_gain, double bend, double rounding,
                                                  qmp::Progress& bar)
{
  auto cb = [&bar](double f) { bar.update(f); return true; };
  // The options the user did not give are left to the library, whose
  // defaults derive from the average spacing and the estimated noise.
  typedef QMP::Feature_curve_extractor<qmp::Kernel, Tag> Extractor;
  if(points.size() < 10) throw qmp::Bad_input("need at least 10 points, got " + std::to_string(points.size()));
  auto go = [&](const auto& np) { Extractor fx(points, np); return fx.run(); };
  auto with_tol = [&](const auto& np) { return tol > 0 ? go(QMP::parameters::spline_tolerance(tol, np)) : go(np); };
  auto with_smax = [&](const auto& np) {
    return smax > 0 ? with_tol(QMP::parameters::max_segment_length(smax, np)) : with_tol(np);
  };
  auto with_radius = [&](const auto& np) { return R > 0 ? with_smax(QMP::parameters::rmls_radius(R, np)) : with_smax(np); };
  auto with_denoise = [&](const auto& np) {
    return denoise >= 0 ? with_radius(QMP::parameters::denoising_iterations(unsigned(denoise), np)) : with_radius(np);
  };
  // stride 0: the library's automatic choice; a negative fold gain or bend, a NaN rounding: the
  // library's default
  return with_denoise(QMP::parameters::candidate_stride(
      stride, QMP::parameters::fold_gain(fold_gain >= 0 ? fold_gain : Extractor::default_fold_gain,
      QMP::parameters::fold_bend(bend >= 0 ? bend : Extractor::default_fold_bend,
      QMP::parameters::max_rounding(std::isnan(rounding) ? Extractor::default_max_rounding : rounding,
                                    QMP::parameters::residual_threshold(tau).random_seed(seed).callback(cb))))));
}

int run(int argc, char** argv)
{
  qmp::Args args(argc, argv, {"--smax", "--tau", "--radius", "--seed", "--spline-tol", "--seg-radius", "--denoise", "--stride",
                                "--fold-gain", "--fold-bend", "--max-rounding"},
                 {"--json", "--sequential"});
  args.require_positional(2, 2, synopsis);
  const std::string in = args.positional()[0], prefix = args.positional()[1];
  double tau = 0;   // automatic
  if(args.has("--tau") && args.get("--tau") != "auto")
  {
    tau = args.get_double("--tau", 0);
    if(!(tau > 0)) throw qmp::Usage_error("--tau must be positive or 'auto'");
  }
  const double smax = args.get_double("--smax", 0), R = args.get_double("--radius", 0),
               tol = args.get_double("--spline-tol", 0), seg_r = args.get_double("--seg-radius", 0);
  for(const char* o : {"--smax", "--radius", "--spline-tol", "--seg-radius"})
    if(args.has(o) && !(args.get_double(o, 0) > 0)) throw qmp::Usage_error(std::string(o) + " must be positive");
  const long seed = args.get_long("--seed", 0);
  if(seed < 0) throw qmp::Usage_error("--seed must be non-negative");
  const long denoise = args.get_long("--denoise", -1);   // -1: the library's automatic choice
  if(args.has("--denoise") && (denoise < 0 || denoise > 16)) throw qmp::Usage_error("--denoise must be between 0 and 16");
  const long stride = args.get_long("--stride", 0);   // 0: the library's automatic choice
  if(args.has("--stride") && (stride < 1 || stride > 1000)) throw qmp::Usage_error("--stride must be between 1 and 1000");
  const double fold_gain = args.get_double("--fold-gain", -1.);   // negative: the library's default
  if(args.has("--fold-gain") && !(fold_gain >= 0. && fold_gain < 1.))
    throw qmp::Usage_error("--fold-gain must be in [0, 1)");
  const double bend = args.get_double("--fold-bend", -1.);   // negative: the library's default
  if(args.has("--fold-bend") && !(bend >= 0. && std::isfinite(bend)))
    throw qmp::Usage_error("--fold-bend must be finite and non-negative");
  // NaN: the library's default; 'inf' turns the filter off
  const double rounding = args.has("--max-rounding") && args.get("--max-rounding") == "inf"
                            ? std::numeric_limits<double>::infinity()
                            : args.get_double("--max-rounding", std::numeric_limits<double>::quiet_NaN());

  std::vector<qmp::Point_3> points;
  read_points(in, points);
  qmp::Timer timer;
  qmp::Progress bar("features");
  QMP::Feature_curves_3<qmp::Kernel> r =
    args.flag("--sequential")
      ? run_extraction<CGAL::Sequential_tag>(points, R, smax, tau, unsigned(seed), tol, int(denoise), unsigned(stride),
                                               fold_gain, bend, rounding, bar)
      : run_extraction<CGAL::Parallel_if_available_tag>(points, R, smax, tau, unsigned(seed), tol, int(denoise),
                                                        unsigned(stride), fold_gain, bend, rounding, bar);
  bar.done();
  const double t_extract = timer.seconds();

  // segmentation
  qmp::Timer tseg;
  const std::vector<std::vector<qmp::Point_3>> sampled = r.sampled_curves(0.25 * r.max_segment_length);
  std::vector<std::size_t> region;
  std::size_t nregions = seg_r > 0
    ? QMP::segment_along_feature_curves<CGAL::Parallel_if_available_tag>(points, sampled, region,
                                                                         QMP::parameters::segmentation_radius(seg_r))
    : QMP::segment_along_feature_curves<CGAL::Parallel_if_available_tag>(points, sampled, region);
  const double t_seg = tseg.seconds();

  // outputs
  {
    std::ofstream out = open_out(prefix + ".polylines.txt");
    for(const auto& pl : sampled)
    {
      out << pl.size();
      for(const auto& p : pl) out << " " << p.x() << " " << p.y() << " " << p.z();
      out << "\n";
    }
  }
  {
    using QMP::internal::json_number;
    std::ofstream out = open_out(prefix + ".curves.json");
    out << "{\n  \"curves\": [";
    for(std::size_t i = 0; i < r.curves.size(); ++i)
    {
      const auto& c = r.curves[i];
      out << (i ? "," : "") << "\n    {\"degree\": " << c.degree() << ", \"closed\": " << (r.closed[i] ? "true" : "false")
          << ", \"corners\": [" << r.curve_corners[i][0] << ", " << r.curve_corners[i][1] << "],\n     \"knots\": [";
      for(std::size_t k = 0; k < c.knots().size(); ++k) out << (k ? ", " : "") << json_number(c.knots()[k]);
      out << "],\n     \"control_points\": [";
      for(std::size_t k = 0; k < c.control_points().size(); ++k)
      {
        const auto& p = c.control_points()[k];
        out << (k ? ", " : "") << "[" << json_number(p.x()) << ", " << json_number(p.y()) << ", " << json_number(p.z()) << "]";
      }
      out << "]}";
    }
    out << "\n  ],\n  \"corners\": [";
    for(std::size_t k = 0; k < r.corners.size(); ++k)
    {
      const auto& p = r.corners[k];
      out << (k ? ", " : "") << "[" << json_number(p.x()) << ", " << json_number(p.y()) << ", " << json_number(p.z()) << "]";
    }
    out << "]\n}\n";
  }
  {
    std::ofstream out = open_out(prefix + ".segments.ply");
    out << "ply\nformat ascii 1.0\nelement vertex " << points.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nproperty int region\nend_header\n";
    for(std::size_t i = 0; i < points.size(); ++i)
      out << points[i].x() << " " << points[i].y() << " " << points[i].z() << " " << region[i] << "\n";
  }

  char line[512];
  std::snprintf(line, sizeof(line),
                "features(%s): %zu points, tau %.4g, %zu candidates, %zu edge points, %zu curves, %zu corners, "
                "%zu regions in %.2f s",
                in.c_str(), points.size(), r.tau, r.candidates, r.edge_points, r.curves.size(), r.corners.size(),
                nregions, t_extract + t_seg);
  std::cerr << line << "\n";
  if(args.flag("--json"))
  {
    using QMP::internal::json_number;
    const char* stage[5] = {"identification", "projection", "growing", "completion", "fitting"};
    std::cout << "{\n  \"input\": " << qmp::json_string(in) << ",\n  \"points\": " << points.size()
              << ",\n  \"average_spacing\": " << json_number(r.average_spacing)
              << ",\n  \"noise_scale\": " << json_number(r.noise_scale)
              << ",\n  \"denoising_radius\": " << json_number(r.denoising_radius)
              << ",\n  \"residual_noise_scale\": " << json_number(r.residual_noise_scale)
              << ",\n  \"rmls_radius\": " << json_number(r.rmls_radius)
              << ",\n  \"max_segment_length\": " << json_number(r.max_segment_length)
              << ",\n  \"tau\": " << json_number(r.tau) << ",\n  \"candidates\": " << r.candidates
              << ",\n  \"bend_candidates\": " << r.bend_candidates
              << ",\n  \"candidate_stride\": " << r.candidate_stride
              << ",\n  \"edge_points\": " << r.edge_points << ",\n  \"upsampled\": " << r.upsampled
              << ",\n  \"grown_polylines\": " << r.grown_polylines << ",\n  \"unsupported_polylines\": " << r.unsupported
              << ",\n  \"rounded_polylines\": " << r.rounded << ",\n  \"gaps_bridged\": " << r.gaps_bridged
              << ",\n  \"corners_created\": " << r.corners_created << ",\n  \"edges_split\": " << r.edges_split
              << ",\n  \"darts\": " << r.darts << ",\n  \"curves\": " << r.curves.size()
              << ",\n  \"corners\": " << r.corners.size() << ",\n  \"regions\": " << nregions
              << ",\n  \"stage_seconds\": {";
    for(int s = 0; s < 5; ++s) std::cout << (s ? ", " : "") << "\"" << stage[s] << "\": " << json_number(r.stage_seconds[std::size_t(s)]);
    std::cout << ", \"denoising\": " << json_number(r.denoising_seconds) << ", \"segmentation\": " << json_number(t_seg) << "},\n  \"time_seconds\": " << json_number(t_extract + t_seg)
              << ",\n  \"outputs\": {\"polylines\": " << qmp::json_string(prefix + ".polylines.txt")
              << ", \"curves\": " << qmp::json_string(prefix + ".curves.json")
              << ", \"segments\": " << qmp::json_string(prefix + ".segments.ply") << "}\n}\n";
  }
  return 0;
}

qmp::Register_command reg{{"features", synopsis, &run}};

} // namespace qmp_cmd_features
