// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_FEATURE_CURVE_EXTRACTOR_H
#define CGAL_QUAD_MESH_PROCESSING_FEATURE_CURVE_EXTRACTOR_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/Bspline_curve_3.h>
#include <CGAL/Quad_mesh_processing/feature_curve_parameters.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Bspline_fitting.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Denoise.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Parallel.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Polylines.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Rmls.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The output of the feature curve extraction: one cubic B-spline per
 * feature curve, the completed polyline that guided it, the corners where
 * curves meet, and what each stage did.
 */
template <class GeomTraits>
struct Feature_curves_3
{
  typedef typename GeomTraits::Point_3 Point_3;
  typedef std::vector<Point_3> Polyline;

  /// the feature curves, cubic B-splines over `[0, 1]` (arc-length parameterized).
  std::vector<Bspline_curve_3<GeomTraits>> curves;
  /// `polylines[i]` is the completed feature polyline that guided `curves[i]` (seed 3.2.3-3.2.4).
  std::vector<Polyline> polylines;
  /// `curve_corners[i]` holds the corner indices at the start and end of curve `i`, -1 for a free end.
  std::vector<std::array<int, 2>> curve_corners;
  /// `true` for closed curves (first point = last point, no corner).
  std::vector<bool> closed;
  /// the corners (junctions of three or more curves, or of two at an angle).
  std::vector<Point_3> corners;

  /// \name Diagnostics
  /// @{
  double average_spacing = 0;   ///< mean distance to the 6 nearest neighbours
  double rmls_radius = 0;       ///< R
  double max_segment_length = 0;///< s_max
  double tau = 0;               ///< the residual threshold used
  double noise_scale = 0;       ///< the noise level estimated from the data (robust sigma of the surface residuals)
  /// the radius of the bilateral denoising run before stage 1, 0 when the input was not denoised
  double denoising_radius = 0;
  /// the noise estimated again on the denoised points (0 when the input was not denoised)
  double residual_noise_scale = 0;
  /// wall-clock seconds of the denoising
  double denoising_seconds = 0;
  /// the points found at a free border of the denoised cloud
  std::size_t border_points = 0;
  /// completed polylines dropped because most of their vertices lie within R of a border point
  std::size_t border_polylines = 0;
  std::size_t candidates = 0;   ///< |F|, the potential feature points
  /// stages 1 and 2 visited every `candidate_stride`-th point (see the named parameter)
  std::size_t candidate_stride = 1;
  std::size_t edge_points = 0;  ///< |E| after projection and culling
  std::size_t upsampled = 0;    ///< points added by upsampling
  std::size_t grown_polylines = 0;
  std::size_t unsupported = 0;  ///< grown polylines dropped on noisy input for a low support (see the manual)
  /// candidates of stage 1 selected for the bend of their quadric (named parameter `fold_bend`)
  std::size_t bend_candidates = 0;
  /// grown polylines dropped on noisy input for their rounding (named parameter `max_rounding`)
  std::size_t rounded = 0;
  std::size_t gaps_bridged = 0, corners_created = 0, edges_split = 0, darts = 0;
  /// wall-clock seconds of the stages: identification, projection (incl. upsampling),
  /// polyline growing, completion, spline fitting.
  std::array<double, 5> stage_seconds = {{0, 0, 0, 0, 0}};
  /// `true` when the callback asked to stop; the result is then incomplete.
  bool cancelled = false;
  /// @}

  /// samples every curve with points at most `step` apart (arc length).
  std::vector<Polyline> sampled_curves(double step) const
  {
    std::vector<Polyline> out;
    for(const auto& c : curves)
    {
      double l = c.approximate_length(100);
      std::size_t n = std::size_t(std::ceil(l / (step > 0 ? step : 1.))) + 1;
      out.push_back(c.sample((std::max)(std::size_t(2), (std::min)(n, std::size_t(100000)))));
    }
    return out;
  }
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * Runs the five stages of the feature curve extraction of seed chapter 3
 * one at a time on an unorganized point set (no normals, no connectivity).
 * `extract_feature_curves()` calls them all in order; use this class to
 * inspect or replace intermediate results.
 *
 * \tparam GeomTraits a model of `Kernel` with `FT` convertible to `double`.
 * \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
 *         `CGAL::Parallel_if_available_tag`: the per-point stages
 *         (residuals, RMLS projection, neighbourhood PCA, fitting) run with
 *         TBB in parallel. The results do not depend on the tag.
 */
template <class GeomTraits, class ConcurrencyTag = CGAL::Sequential_tag>
class Feature_curve_extractor
{
public:
  /// \name Types
  /// @{
  typedef typename GeomTraits::Point_3 Point_3;
  typedef Feature_curves_3<GeomTraits> Result;
  /// @}

  /*!
   * copies the points and sets the parameters.
   *
   * \param points a range of points
   * \param np optional named parameters among the ones listed below
   *
   * \cgalNamedParamsBegin
   *   \cgalParamNBegin{point_map} \cgalParamDefault{`CGAL::Identity_property_map`} \cgalParamNEnd
   *   \cgalParamNBegin{rmls_radius} R \cgalParamDefault{`max(6 s, 8 sigma)`, s the average spacing, sigma the estimated noise;
   *                    `3 s` on samples too coarse for their geometry (see the manual, "Noisy Input")} \cgalParamNEnd
   *   \cgalParamNBegin{rmls_gaussian_scale} h \cgalParamDefault{R/2} \cgalParamNEnd
   *   \cgalParamNBegin{residual_threshold} tau \cgalParamDefault{automatic: mean residual} \cgalParamNEnd
   *   \cgalParamNBegin{max_segment_length} s_max \cgalParamDefault{R; `min(R, 3 s)` on noisy input (sigma > 0.1 s)} \cgalParamNEnd
   *   \cgalParamNBegin{upsampling_step} alpha \cgalParamDefault{0.75} \cgalParamNEnd
   *   \cgalParamNBegin{upsampling_correlation} beta \cgalParamDefault{0.7} \cgalParamNEnd
   *   \cgalParamNBegin{growth_angle} degrees \cgalParamDefault{30} \cgalParamNEnd
   *   \cgalParamNBegin{completion_aperture} degrees \cgalParamDefault{60} \cgalParamNEnd
   *   \cgalParamNBegin{completion_range} in units of s_max \cgalParamDefault{1.5; 3 on noisy input (sigma > 0.1 s)} \cgalParamNEnd
   *   \cgalParamNBegin{spline_tolerance} \cgalParamDefault{s_max / 10} \cgalParamNEnd
   *   \cgalParamNBegin{spline_falloff} \cgalParamDefault{s_max / 2} \cgalParamNEnd
   *   \cgalParamNBegin{minimal_polyline_vertices} \cgalParamDefault{3} \cgalParamNEnd
   *   \cgalParamNBegin{feature_angle} smallest normal angle (degrees) between two RMLS surfaces of a feature;
   *                    on noisy input, also no edge point where the two surfaces refit by side are less than
   *                    2/3 of it apart \cgalParamDefault{30} \cgalParamNEnd
   *   \cgalParamNBegin{fold_gain} on noisy input, a neighbourhood where the robust search finds a single
   *                    surface is tested for a shallow edge that this surface holds both sides of: the
   *                    two planes on either side of the fold of a quadric, refit by side, make an edge
   *                    when they are at least `feature_angle` apart and their residual sum of squares is
   *                    below that of the quadric by this share; 0 turns the test off
   *                    \cgalParamDefault{0.1} \cgalParamNEnd
   *   \cgalParamNBegin{fold_bend} on noisy input with the fold test on, stage 1 also selects the points below
   *                    `tau` whose MLS quadric has a principal curvature above this value divided by R;
   *                    they go to the fold test directly; 0 turns this off \cgalParamDefault{0.4} \cgalParamNEnd
   *   \cgalParamNBegin{max_rounding} on noisy input, grown polylines whose edge points have a mean rounding
   *                    above this value (noise units; see `parameters::max_rounding()`) are dropped;
   *                    `+infinity` turns the filter off \cgalParamDefault{0} \cgalParamNEnd
   *   \cgalParamNBegin{denoising_iterations} passes of the feature-preserving bilateral denoising run on noisy
   *                    input (estimated noise above 0.1 spacings) before stage 1; 0 turns it off
   *                    \cgalParamDefault{automatic: 1 when the filter's balls hold at least 100 points (median), else 0} \cgalParamNEnd
   *   \cgalParamNBegin{denoising_radius} its neighbourhood radius \cgalParamDefault{`3 sigma`} \cgalParamNEnd
   *   \cgalParamNBegin{candidate_stride} on noisy input, stages 1 and 2 visit every k-th point only (1: all; 0: automatic)
   *                    \cgalParamDefault{automatic: the sparse search's stride, and on clouds of at least
   *                    250000 points the larger of it and `round(sqrt(p / 150))`, p the median number of
   *                    points in an R-ball; 1 on noise-free input} \cgalParamNEnd
   *   \cgalParamNBegin{random_seed} seed of the random initial fits \cgalParamDefault{0} \cgalParamNEnd
   *   \cgalParamNBegin{callback} `bool(double)`, called with the progress in [0, 1];
   *                    returning `false` stops the extraction \cgalParamDefault{none} \cgalParamNEnd
   * \cgalNamedParamsEnd
   *
   * \throws Bad_input_error with reason `EMPTY` for fewer than 10 points,
   *         `NON_FINITE` for a NaN or infinite coordinate, `DEGENERATE` when
   *         all points coincide or a parameter is not positive.
   */
  template <class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Feature_curve_extractor(const PointRange& points,
                                   const NamedParameters& np = CGAL::parameters::default_values())
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
    typename NP_helper::Const_point_map pm = NP_helper::get_const_point_map(points, np);
    for(const auto& v : points)
    {
      const auto& p = get(pm, v);
      double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
      if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw Bad_input_error(Bad_input_error::NON_FINITE,
                              "feature curves: point " + std::to_string(points_.size()) + " has a non-finite coordinate");
      points_.emplace_back(x, y, z);
    }
    if(points_.size() < 10)
      throw Bad_input_error(Bad_input_error::EMPTY, "feature curves: need at least 10 points, got " +
                                                      std::to_string(points_.size()));
    sort_spatially();
    spacing_ = average_spacing(points_, *pos_);
    if(!(spacing_ > 0))
      throw Bad_input_error(Bad_input_error::DEGENERATE, "feature curves: all points coincide (average spacing 0)");

    result_.average_spacing = spacing_;
    // noise: robust sigma of the offsets from the MLS quadrics of 6-spacing
    // neighbourhoods; the default radius grows with it
    internal::Feature_curves::Rmls_options o;
    o.gaussian_scale = 0.5;
    double full = 0;
    const bool geometry = measure_noise(o, full);
    // a sample too coarse for its geometry at 6 spacings gets a 3 s radius:
    // a median offset of half a spacing and more at 6 s that vanishes at 3 s
    // is two sheets of a thin part in most neighbourhoods (blade: 1.17 s; a
    // clean coarse cube, 0.12 s, keeps 6 s)
    coarse_ = geometry && full > 0.5 * spacing_;
    result_.noise_scale = noise_;
    // Noisy input (the threshold of noisy mode below) dense enough for it is first denoised by a
    // feature-preserving bilateral filter (denoising_iterations; by default one pass when the
    // filter's balls hold enough points, see below); the extraction then runs on the denoised
    // points, with the spacing and the noise estimated again on them
    const unsigned int automatic = (std::numeric_limits<unsigned int>::max)();
    unsigned int passes = choose_parameter(get_parameter(np, internal_np::denoising_iterations), automatic);
    const double r_denoise = choose_parameter(get_parameter(np, internal_np::denoising_radius), 3. * noise_);
    if(passes > 0 && noise_ > 0.1 * spacing_ && !coarse_)
    {
      if(!(r_denoise > 0) || !std::isfinite(r_denoise))
        throw Bad_input_error(Bad_input_error::DEGENERATE, "feature curves: denoising_radius must be positive and finite");
      // automatic: one pass when the filter's balls hold at least 100 input points (median over
      // 1000 points). Measured at 100000 points (F1@0.01 without -> with one pass): fandisk 0.02
      // d_B 251 points, 0.62 -> 0.93; anchor 0.02 d_B 226, 0.53 -> 0.91; joint 0.02 d_B 126, 0.59
      // -> 0.90; fandisk 0.01 d_B 68, 0.969 -> 0.977; anchor 0.01 d_B 59, 0.950 -> 0.977; two
      // squares at 135 degrees, 16000 points, 0.02 d_B: 56, less accurate denoised (mean distance
      // 0.0076 against 0.0045 d_B). See the manual, "Feature-Preserving Denoising"
      const bool dense = median_ball_size(r_denoise) >= 100;
      if(passes == automatic) passes = dense ? 1u : 0u;
      // denoised although its balls are sparse (asked for): no bending candidates and no
      // rounding filter (see below)
      sparse_denoised_ = passes > 0 && !dense;
    }
    else
      passes = 0;
    if(passes > 0)
    {
      Timer timer(result_.denoising_seconds);
      internal::Feature_curves::Denoise_options d;
      d.radius = r_denoise;
      d.iterations = passes;
      const std::size_t cap = o.max_neighbors;
      // the filter's balls through the engine's sparse search where they hold many times `cap`
      // points (a median of at least 8 cap: every m-th point, m = median / (4 cap)), as the RMLS
      // balls of stage 2. Fandisk, 500000 points, 0.04 d_B: 4328 points, m = 4; the filter took
      // 41 s with the full ball and 17 s with the sparse search (F1@0.01 0.553 and 0.530: the
      // variation of the other strides, 0.535 with m = 2, 0.556 with m = 3). The filter's
      // balls of the other clouds of the benchmark hold fewer points (no sparse search).
      {
        internal::Feature_curves::Rmls_options filter = o;
        filter.radius = d.radius;
        rmls_->set_options(filter);
      }
      std::vector<Vec3> P = rmls_->points();
      const Engine& engine = *rmls_;
      internal::Feature_curves::bilateral_denoise<ConcurrencyTag>(
          P, [&](std::size_t i, std::vector<std::size_t>& out) { engine.neighbors(engine.points()[i], d.radius, cap, out); }, d);
      for(std::size_t i = 0; i < P.size(); ++i) points_[i] = Point_3(P[i].x(), P[i].y(), P[i].z());
      result_.denoising_radius = d.radius;
      spacing_ = average_spacing(points_, *pos_);
      result_.average_spacing = spacing_;
      measure_noise(o, full);
      result_.residual_noise_scale = noise_;
      // the free borders of the cloud (see complete_polylines())
      const internal::Feature_curves::Point_search<GeomTraits>& search = rmls_->search();
      const std::vector<unsigned char> border = internal::Feature_curves::border_points<ConcurrencyTag>(
          rmls_->points(), [&](std::size_t i, std::vector<std::size_t>& out) { search.k_nearest(points_[i], 48, out); });
      std::vector<Point_3> bp;
      for(std::size_t i = 0; i < border.size(); ++i)
        if(border[i]) bp.push_back(points_[i]);
      result_.border_points = bp.size();
      if(!bp.empty()) border_search_.reset(new internal::Feature_curves::Point_search<GeomTraits>(bp));
    }
    R_ = choose_parameter(get_parameter(np, internal_np::rmls_radius),
                          coarse_ ? 3. * spacing_ : default_rmls_radius(spacing_, noise_));
    double h = choose_parameter(get_parameter(np, internal_np::rmls_gaussian_scale), 0.5 * R_);
    tau_ = choose_parameter(get_parameter(np, internal_np::residual_threshold), 0.);
    noisy_ = noise_ > 0.1 * spacing_;
    // on noisy input the radius grows with the noise, but the edge cloud is
    // as dense as without noise: the polyline step is 3 spacings (fandisk at
    // 0.01 d_B, 100000 points: F1@0.01 0.919 at 6 s, 0.951 at 3 s; see the manual)
    smax_ = choose_parameter(get_parameter(np, internal_np::max_segment_length), noisy_ ? (std::min)(R_, 3. * spacing_) : R_);
    alpha_ = choose_parameter(get_parameter(np, internal_np::upsampling_step), 0.75);
    beta_ = choose_parameter(get_parameter(np, internal_np::upsampling_correlation), 0.7);
    growth_angle_ = choose_parameter(get_parameter(np, internal_np::growth_angle), 30.);
    aperture_ = choose_parameter(get_parameter(np, internal_np::completion_aperture), 60.);
    // on noisy input the filtered polylines leave longer gaps: search twice as far
    range_ = choose_parameter(get_parameter(np, internal_np::completion_range), noisy_ ? 3. : 1.5);
    tolerance_ = choose_parameter(get_parameter(np, internal_np::spline_tolerance), 0.1 * smax_);
    falloff_ = choose_parameter(get_parameter(np, internal_np::spline_falloff), 0.5 * smax_);
    min_vertices_ = choose_parameter(get_parameter(np, internal_np::minimal_polyline_vertices), std::size_t(3));
    seed_ = std::uint64_t(choose_parameter(get_parameter(np, internal_np::random_seed), 0u));
    callback_ = choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>());
    for(double v : {R_, h, smax_, alpha_, tolerance_, falloff_, growth_angle_, aperture_, range_})
      if(!(v > 0) || !std::isfinite(v))
        throw Bad_input_error(Bad_input_error::DEGENERATE, "feature curves: parameters must be positive and finite");
    if(!(beta_ > 0 && beta_ < 1))
      throw Bad_input_error(Bad_input_error::DEGENERATE, "feature curves: upsampling_correlation must be in (0, 1)");
    result_.rmls_radius = R_;
    result_.max_segment_length = smax_;
    o.radius = R_;
    o.gaussian_scale = h / R_;
    o.noise = noise_;
    if(noisy_)
    {
      // planes instead of quadrics (a quadric follows the noise and bends
      // around the edge) and a narrower band (2 sigma instead of 3)
      o.degree = 1;
      o.kappa = 2.;
      o.refine = true;
      // the refit by side: twice, with quadrics where they are significant (planes over
      // R = 8 sigma miss the curvature of the sides), on four times the points of the
      // search, and without the points within one sigma of the line, which the noise
      // carries past the edge (see the manual, "Noisy Input")
      o.refine_iterations = 2;
      o.refine_degree = 2;
      o.refine_f_test = 4.;
      o.refine_neighbors = 4 * o.max_neighbors;
      o.refine_gap = 1.;
      o.skip_parallel = true;
      // tilted noise sheets pass the wedge test: acute wedges only without noise
      o.wedges = false;
    }
    o.min_angle_deg = choose_parameter(get_parameter(np, internal_np::feature_angle), 30.);
    if(!(o.min_angle_deg > 0 && o.min_angle_deg < 90))
      throw Bad_input_error(Bad_input_error::DEGENERATE, "feature curves: feature_angle must be in (0, 90) degrees");
    // two surfaces of the noise of one sheet (a tilted fit through the noise beyond the band
    // of the first) come out of the refit almost parallel: no edge there. Two thirds of the
    // feature angle keep the shallow edges whose first fits are more than it apart (two planes
    // at 90 degrees, 80000 points, noise 0.02 d_B: 10 spurious curves without this test)
    if(noisy_) o.min_refit_angle_deg = 2. * o.min_angle_deg / 3.;
    // on noisy input, a ball where the robust search finds one surface is tested for a shallow
    // edge that this surface holds both sides of (Rmls_engine::fold(); fandisk, 100000 points,
    // F1@0.01 and coverage@0.01 at 0.02 d_B over three samples: 0.944 / 0.945 / 0.943 ->
    // 0.947 / 0.951 / 0.947, 0.910 / 0.925 / 0.913 -> 0.922 / 0.938 / 0.936; see the manual,
    // "Shallow Edges")
    const double fold_gain = choose_parameter(get_parameter(np, internal_np::fold_gain), default_fold_gain);
    if(!(fold_gain >= 0. && fold_gain < 1.))
      throw Bad_input_error(Bad_input_error::DEGENERATE, "feature curves: fold_gain must be in [0, 1)");
    if(noisy_) o.fold_gain = fold_gain;
    // stage 1's bending candidates and the rounding filter of the grown polylines (noisy input;
    // see the manual, "Bending Candidates")
    bend_ = choose_parameter(get_parameter(np, internal_np::fold_bend), default_fold_bend);
    if(!(bend_ >= 0. && std::isfinite(bend_)))
      throw Bad_input_error(Bad_input_error::DEGENERATE, "feature curves: fold_bend must be finite and non-negative");
    max_rounding_ = choose_parameter(get_parameter(np, internal_np::max_rounding), default_max_rounding);
    if(std::isnan(max_rounding_))
      throw Bad_input_error(Bad_input_error::DEGENERATE, "feature curves: max_rounding must not be NaN");
    // neither on a cloud denoised with sparse filter balls (fewer than 100 points, median; only
    // when denoising_iterations asks for it): the filter rounds its edges and leaves waves of
    // correlated noise (two squares at 135 degrees, 16000 points, 0.02 d_B, one pass: coverage@0.01
    // 0.95 -> 0.61 and 0.70 -> 0.35 on two of six seeds, a spurious curve 0.39 d_B off on another)
    if(!(noisy_ && fold_gain > 0.) || sparse_denoised_) bend_ = 0.;
    // The rounding is measured in units of the noise: where the noise is small against the
    // spacing (below s / 2), the error of the fits dominates it and the filter is off (a cube of
    // 15000 points, noise 0.15 s: 2 of its 12 edges dropped; the fillet of test_feature_noise,
    // 0.61 s, is dropped as it should)
    if(sparse_denoised_ || noise_ < 0.5 * spacing_) max_rounding_ = std::numeric_limits<double>::infinity();
    o.seed = seed_;
    rmls_->set_options(o);
    // the stride of stages 1 and 2 (candidate_stride): every k-th point. The sparse search
    // already makes the projections of the points between two of its points nearly the same
    // (its stride m); on clouds of at least 250000 points, a ball of radius R holding p points
    // (median) gets a stride of round(sqrt(p / 150)) when that is larger. Fandisk, F1@0.01, 500000
    // points: 0.01 d_B (p = 622), stride 1 / 2: 0.980 / 0.981, 51 -> 34 s; 0.02 d_B (p = 2936),
    // 2 / 4 / 6: 0.923 / 0.921 / 0.915, max 0.062 / 0.015 / 0.045 d_B, 49 -> 38 -> 33 s. At 100000
    // points stride 2 cost up to 0.13 (anchor at 0.01 d_B: 0.950 -> 0.822), whose features hold
    // five times fewer candidates. See the manual, "The Stride of Stages 1 and 2".
    const unsigned int automatic_stride = 0;
    const unsigned int stride_np = choose_parameter(get_parameter(np, internal_np::candidate_stride), automatic_stride);
    if(!noisy_)
      stride_ = 1;
    else if(stride_np != automatic_stride)
      stride_ = stride_np;
    else if(points_.size() >= 250000)
      stride_ = (std::max)(rmls_->sparse_stride(),
                           std::size_t(std::lround(std::sqrt(double(median_ball_size(R_)) / 150.))));
    else
      stride_ = rmls_->sparse_stride();   // 1 when there is no sparse search
    result_.candidate_stride = stride_;
  }

  /// the default RMLS radius for a point set of average spacing `spacing`
  /// and noise scale `noise`: `max(6 spacing, 8 noise)`.
  static double default_rmls_radius(double spacing, double noise)
  {
    return (std::max)(6. * spacing, 8. * noise);
  }

  /// the noise scale estimated from the data (see `Feature_curves_3::noise_scale`).
  double noise_scale() const { return noise_; }

  /// the average spacing of the input (mean distance to the 6 nearest neighbours).
  double average_spacing() const { return spacing_; }

  /// Stage 1 (seed 3.2.1): computes the residual r(p) of every point (on noisy input of
  /// every `candidate_stride`-th point) and returns the indices (into the input range,
  /// increasing) of the potential feature points F = {p | r(p) > tau}, tau the mean of the
  /// computed residuals by default.
  const std::vector<std::size_t>& select_candidates()
  {
    Timer t(result_.stage_seconds[0]);
    // on noisy input every stride_-th point only (candidate_stride, by input index); the others
    // keep residual 0. They are computed in the order of points_ (neighbourhoods close in
    // memory), everything else in the input order.
    residuals_.assign(points_.size(), 0.);
    const std::size_t visited = (points_.size() + stride_ - 1) / stride_;
    std::vector<std::size_t> visit;
    visit.reserve(visited);
    for(std::size_t i = 0; i < points_.size(); ++i)
      if((*order_)[i] % stride_ == 0) visit.push_back(i);
    std::vector<double> bend(bend_ > 0. ? points_.size() : 0, 0.);
    internal::Feature_curves::parallel_for_index<ConcurrencyTag>(visit.size(), [&](std::size_t k) {
      const std::size_t i = visit[k];
      residuals_[i] = rmls_->residual(i, bend.empty() ? nullptr : &bend[i]);
    });
    double tau = tau_;
    if(!(tau > 0))
    {
      double s = 0;
      for(std::size_t k = 0; k < visited; ++k) s += residuals_[(*pos_)[k * stride_]];
      tau = s / double(visited);
    }
    result_.tau = tau;
    candidates_.clear();
    bending_.assign(bend.empty() ? 0 : points_.size(), 0);
    result_.bend_candidates = 0;
    // a residual at rounding level is no feature (flat or empty input)
    const double floor = 1e-9 * R_;
    for(std::size_t k = 0; k < visited; ++k)
    {
      const std::size_t i = (*pos_)[k * stride_];
      if(residuals_[i] > tau && residuals_[i] > floor) candidates_.push_back(i);
      else if(!bend.empty() && bend[i] > bend_ && residuals_[i] > floor)
      {
        candidates_.push_back(i);
        bending_[i] = 1;
        ++result_.bend_candidates;
      }
    }
    result_.candidates = candidates_.size();
    input_candidates_.clear();
    for(std::size_t i : candidates_) input_candidates_.push_back((*order_)[i]);   // increasing
    input_residuals_.assign(points_.size(), 0.);
    for(std::size_t i = 0; i < points_.size(); ++i) input_residuals_[(*order_)[i]] = residuals_[i];
    return input_candidates_;
  }

  /// the default of the named parameter `fold_gain`
  static constexpr double default_fold_gain = 0.1;
  /// the default of the named parameter `fold_bend`
  static constexpr double default_fold_bend = 0.4;
  /// the default of the named parameter `max_rounding`
  static constexpr double default_max_rounding = 0.;

  /// the residuals r(p) in the order of the input range, after `select_candidates()` (0 for
  /// the points that the stride skipped).
  const std::vector<double>& residuals() const { return input_residuals_; }

  /// Stage 2 (seed 3.2.2): projects every candidate onto the intersection of
  /// the two RMLS surfaces closest to it and keeps the projection e when
  /// |p - e| < R; then upsamples the edge cloud along its major eigenvector.
  /// Returns the edge cloud E.
  std::vector<Point_3> project_candidates()
  {
    Timer t(result_.stage_seconds[1]);
    const std::vector<Vec3>& P = rmls_->points();
    std::vector<Vec3> e(candidates_.size());
    std::vector<unsigned char> ok(candidates_.size(), 0);
    // the rounding of each projection, for the rounding filter of grow_polylines() (when it is on)
    std::vector<double> rounding(rounding_filter() ? candidates_.size() : 0);
    // the candidates are the points of stage 1's stride (see the constructor); a bending
    // candidate goes to the fold test with its MLS quadric as its single surface
    // in the order of points_ (neighbourhoods close in memory), each result in its place
    std::vector<std::size_t> visit(candidates_.size());
    std::iota(visit.begin(), visit.end(), std::size_t(0));
    std::sort(visit.begin(), visit.end(), [&](std::size_t a, std::size_t b) { return candidates_[a] < candidates_[b]; });
    internal::Feature_curves::parallel_for_index<ConcurrencyTag>(visit.size(), [&](std::size_t v) {
      const std::size_t k = visit[v];
      const std::size_t i = candidates_[k];
      std::vector<std::size_t> ball;
      std::vector<internal::Feature_curves::Local_surface> sf;
      if(!bending_.empty() && bending_[i])
      {
        sf.resize(1);
        if(!rmls_->smooth_fit(i, sf[0])) return;
      }
      else
        sf = rmls_->surfaces(P[i], (*order_)[i], 1., &ball);
      Vec3 x;
      if(rmls_->project_to_edge(P[i], sf, x, ball.empty() ? nullptr : &ball, rounding.empty() ? nullptr : &rounding[k]) &&
         (x - P[i]).norm() < R_)
      {
        e[k] = x;
        ok[k] = 1;
      }
    });
    E_.clear();
    rounding_.clear();
    for(std::size_t k = 0; k < e.size(); ++k)
      if(ok[k])
      {
        E_.push_back(e[k]);
        if(!rounding.empty()) rounding_.push_back(rounding[k]);
      }
    result_.edge_points = E_.size();
    postprocess_edge_cloud();
    return internal::Feature_curves::to_points<GeomTraits>(E_);
  }

  /// Stage 3 (seed 3.2.3): grows polylines through the edge cloud, seeded in
  /// decreasing order of neighbourhood correlation. Without noise, a step that fails the
  /// growth test is retried at half length before the polyline ends (tight circular edges).
  std::size_t grow_polylines()
  {
    Timer t(result_.stage_seconds[2]);
    polys_.clear();
    std::vector<std::vector<Vec3>> grown =
      internal::Feature_curves::grow_polylines<ConcurrencyTag, GeomTraits>(E_, smax_, growth_angle_, min_vertices_,
                                                                           noisy_ ? 0. : 0.5);
    result_.unsupported = result_.rounded = 0;
    if(noisy_)
    {
      const internal::Feature_curves::Point_search<GeomTraits> search(internal::Feature_curves::to_points<GeomTraits>(E_));
      // polylines grown through the scattered noise of the edge cloud gather few of its
      // points: trim and drop them
      result_.unsupported = internal::Feature_curves::filter_by_support(grown, search, smax_, 0.25, min_vertices_);
      // polylines along rounded edges (the projections' rounding; E_ starts with the projected
      // points, in the order of rounding_)
      if(rounding_filter())
        result_.rounded = internal::Feature_curves::filter_rounded(grown, search, rounding_, smax_, max_rounding_);
    }
    for(auto& pl : grown)
    {
      internal::Feature_curves::Feature_polyline f;
      f.pts = pl;
      polys_.push_back(f);
    }
    result_.grown_polylines = polys_.size();
    return polys_.size();
  }

  /// Stage 4 (seed 3.2.4): bridges gaps, creates corners (Newton projection
  /// onto three RMLS surfaces) and splits polylines, with a search cone
  /// that widens up to `completion_range * s_max`.
  void complete_polylines()
  {
    Timer t(result_.stage_seconds[3]);
    corners_.clear();
    std::uint64_t stream = points_.size();
    auto corner_of = [&](const Vec3& x, Vec3& c) {
      std::vector<internal::Feature_curves::Local_surface> sf = rmls_->surfaces(x, ++stream, 1.5);
      return rmls_->project_to_corner(x, sf, c);
    };
    internal::Feature_curves::Completion_stats st =
      internal::Feature_curves::complete_polylines(polys_, corners_, smax_, aperture_, range_, growth_angle_, corner_of);
    // on noisy input, short polylines with two free ends are noise, and so are short spurs
    // from a corner (fandisk, 100000 points, 0.01 d_B: a spur of 0.054 d_B, 62 % of it beyond
    // 0.01 d_B of the truth, was the max of one sample). Without noise, a spur shorter than
    // s_max is the piece of a grown polyline beyond a corner where a split cut it (fandisk,
    // 100000 points: its spline, fitted to the edge points of the curve beside it, was 0.012
    // d_B off the truth). A spur comes from the corner's neighbourhoods, whose size is R, not
    // s_max: on noisy input the bound is also 1.5 R (fandisk, 500000 points, 0.02 d_B, where
    // 6 s_max is 0.6 R: a spur of 1.45 R on the top fillet, 84 % of it beyond 0.01 d_B, was
    // the max of one sample)
    internal::Feature_curves::drop_short_polylines(polys_, corners_, noisy_ ? 3. * smax_ : 0.,
                                                   noisy_ ? (std::max)(6. * smax_, 1.5 * R_) : smax_, smax_,
                                                   growth_angle_, st);
    if(border_search_)
    {
      std::vector<internal::Feature_curves::Feature_polyline> kept;
      for(const auto& f : polys_)
      {
        std::size_t near = 0;
        for(const Vec3& x : f.pts) near += near_border(x) ? 1 : 0;
        if(2 * near > f.pts.size()) ++result_.border_polylines;
        else kept.push_back(f);
      }
      if(kept.size() < polys_.size())
      {
        polys_.swap(kept);
        internal::Feature_curves::finish_corners(polys_, corners_, smax_, growth_angle_, st);
      }
    }
    // on noisy input, every corner moves to where the lines fitted to its polylines from 1.5 to
    // 5.5 s_max away from it meet, within the completion range (refine_corners()): the last
    // s_max of the ends bend away (fandisk, 100000 points: F1@0.01 at 0.01 d_B 0.969 -> 0.974;
    // at 0.02 d_B 0.928 -> 0.944, coverage@0.01 within R/2 of a true corner 0.67 -> 0.80)
    if(noisy_)
    {
      internal::Feature_curves::refine_corners(polys_, corners_, 1.5 * smax_, 4. * smax_, range_ * smax_);
      // the refinement can bring two corners of one junction together, joined by a tiny
      // polyline, or make two polylines between the same corners duplicates (noisy cube with
      // the fold test of fold_gain: corners 0.016 d_B apart, 13 curves)
      if(internal::Feature_curves::merge_tiny_and_duplicate_polylines(polys_, corners_, smax_, st, 2. * smax_) > 0)
        internal::Feature_curves::finish_corners(polys_, corners_, smax_, growth_angle_, st);
    }
    result_.gaps_bridged = st.gaps;
    result_.corners_created = st.corners;
    result_.edges_split = st.splits;
    result_.darts = st.darts;
  }

  /// Stage 5 (seed 3.2.5): assigns every edge point to its nearest polyline
  /// (within s_max), parameterizes it by relative arc length and fits a cubic
  /// B-spline with knot insertion. Returns the result.
  const Result& fit_curves()
  {
    Timer t(result_.stage_seconds[4]);
    using namespace internal::Feature_curves;
    result_.curves.clear();
    result_.polylines.clear();
    result_.curve_corners.clear();
    result_.closed.clear();
    result_.corners = to_points<GeomTraits>(corners_);
    // drop degenerate polylines
    std::vector<Feature_polyline> polys;
    for(const Feature_polyline& f : polys_)
      if(f.pts.size() >= 2 && f.length() > 0) polys.push_back(f);
    // vertices of all polylines, with (polyline, vertex) ids
    std::vector<Vec3> V;
    std::vector<std::pair<std::size_t, std::size_t>> id;
    std::vector<std::vector<double>> arc(polys.size());
    for(std::size_t i = 0; i < polys.size(); ++i)
    {
      arc[i].assign(polys[i].pts.size(), 0.);
      for(std::size_t k = 0; k < polys[i].pts.size(); ++k)
      {
        if(k > 0) arc[i][k] = arc[i][k - 1] + (polys[i].pts[k] - polys[i].pts[k - 1]).norm();
        V.push_back(polys[i].pts[k]);
        id.push_back(std::make_pair(i, k));
      }
    }
    std::vector<std::size_t> owner(E_.size(), std::size_t(-1));
    std::vector<double> param(E_.size(), 0.);
    if(!V.empty())
    {
      Point_search<GeomTraits> search(to_points<GeomTraits>(V));
      parallel_for_index<ConcurrencyTag>(E_.size(), [&](std::size_t j) {
        std::vector<std::size_t> nb;
        search.k_nearest(Point_3(E_[j].x(), E_[j].y(), E_[j].z()), 6, nb);
        double best = smax_;
        for(std::size_t v : nb)
        {
          const std::size_t i = id[v].first, k = id[v].second;
          const std::vector<Vec3>& pts = polys[i].pts;
          for(std::size_t s = (k > 0 ? k - 1 : 0); s < k + 1 && s + 1 < pts.size(); ++s)
          {
            const Vec3 d = pts[s + 1] - pts[s];
            double t;
            const double dist = segment_distance(E_[j], pts[s], d, t);
            if(dist < best || (dist == best && i < owner[j]))
            {
              best = dist;
              owner[j] = i;
              param[j] = (arc[i][s] + t * d.norm()) / arc[i].back();
            }
          }
        }
      });
    }
    std::vector<std::vector<Vec3>> data(polys.size());
    std::vector<std::vector<double>> u(polys.size());
    for(std::size_t j = 0; j < E_.size(); ++j)
      if(owner[j] != std::size_t(-1)) { data[owner[j]].push_back(E_[j]); u[owner[j]].push_back(param[j]); }
    std::vector<Bspline_fit> fits(polys.size());
    std::vector<unsigned char> ok(polys.size(), 0);
    parallel_for_index<ConcurrencyTag>(polys.size(), [&](std::size_t i) {
      const double L = arc[i].back();
      ok[i] = fit_cubic_bspline(data[i], u[i], polys[i].pts.front(), polys[i].pts.back(), tolerance_,
                                falloff_ / L, 30, fits[i]) ? 1 : 0;
    });
    for(std::size_t i = 0; i < polys.size(); ++i)
    {
      if(!ok[i]) continue;
      result_.curves.emplace_back(3, fits[i].knots, to_points<GeomTraits>(fits[i].control_points));
      result_.polylines.push_back(to_points<GeomTraits>(polys[i].pts));
      result_.curve_corners.push_back({{polys[i].node[0], polys[i].node[1]}});
      result_.closed.push_back(polys[i].closed);
    }
    return result_;
  }

  /// runs the five stages in order (reporting progress to the callback) and returns the result.
  const Result& run()
  {
    result_.cancelled = false;
    const double share[5] = {0.3, 0.55, 0.8, 0.9, 1.0};
    select_candidates();
    if(!progress(share[0])) return cancel();
    project_candidates();
    if(!progress(share[1])) return cancel();
    grow_polylines();
    if(!progress(share[2])) return cancel();
    complete_polylines();
    if(!progress(share[3])) return cancel();
    fit_curves();
    progress(share[4]);
    return result_;
  }

  /// the result of the last stage run.
  const Result& result() const { return result_; }

  /// the current feature polylines (after stage 3 or 4).
  std::vector<std::vector<Point_3>> polylines() const
  {
    std::vector<std::vector<Point_3>> out;
    for(const auto& f : polys_) out.push_back(internal::Feature_curves::to_points<GeomTraits>(f.pts));
    return out;
  }

private:
  typedef internal::Feature_curves::Vec3 Vec3;
  typedef internal::Feature_curves::Rmls_engine<GeomTraits> Engine;

  struct Timer
  {
    double& out;
    std::chrono::steady_clock::time_point start;
    explicit Timer(double& o) : out(o), start(std::chrono::steady_clock::now()) {}
    ~Timer() { out = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
  };

  // the rounding filter of the grown polylines is on (noisy input, max_rounding finite; see the constructor)
  bool rounding_filter() const { return noisy_ && max_rounding_ < std::numeric_limits<double>::infinity(); }

  // the end of stage 2 on the projected points E_: noise reduction (noisy
  // input only) and upsampling
  void postprocess_edge_cloud()
  {
    if(noisy_ && !E_.empty())
      internal::Feature_curves::smooth_edge_cloud<ConcurrencyTag, GeomTraits>(E_, 0.5 * R_, beta_, 2);
    result_.upsampled = E_.empty() ? 0 :
      internal::Feature_curves::upsample_edge_cloud<ConcurrencyTag, GeomTraits>(E_, smax_, alpha_, beta_);
  }

  // On denoised input, a polyline with most of its vertices within R of a free border of the
  // cloud is dropped after completion: the filter leaves the residual noise correlated over its
  // ball, more so at a border, where its one-sided balls see fewer points, and the noisy path
  // takes such waves for two surfaces (two squares at 135 degrees, 16000 points, noise 0.02 d_B:
  // curves along the borders on 4 of 6 clouds; see the manual, "Feature-Preserving Denoising").
  bool near_border(const Vec3& x) const
  {
    if(!border_search_) return false;
    const Point_3 q(x.x(), x.y(), x.z());
    return CGAL::squared_distance(q, border_search_->point(border_search_->nearest(q))) < R_ * R_;
  }

  // Builds the RMLS engine of points_ for balls of 6 spacings and sets noise_ from the residuals
  // (estimate_noise()): residuals that shrink quickly with the radius are geometry, not noise, and
  // then the estimate at half the radius is used. Returns whether they did; `full` is the 6 s one.
  //
  // A ball much smaller than the noise holds only the points of a thin slice of the noisy sheet:
  // the estimate saturates at about a third of the radius. Fandisk, uniform noise in a ball of
  // 0.04 d_B (robust sigma of its normal component 0.0206 d_B): 0.0175 d_B at 100000 points
  // (ratio to the radius of 6 s 0.37), 0.0119 at 500000 points (0.43); noise 0.02 d_B (0.0103):
  // 0.0102 at 100000 points (0.27), 0.0082 at 500000 points (0.37). Above a ratio of 0.35 the
  // radius is therefore raised to 1 / 0.35 times the estimate, and the estimate taken again there,
  // until it stops growing (at most six times, up to 18 s): 0.0190 / 0.0186 d_B at 0.04 d_B, 0.0087 d_B at
  // 500000 points and 0.02 d_B; the other clouds of the benchmark are below the ratio. See the
  // manual, "The Noisy Path Without Denoising" (raised radius).
  bool measure_noise(internal::Feature_curves::Rmls_options& o, double& full)
  {
    o.radius = 6. * spacing_;
    rmls_.reset(new Engine(points_, o, order_, pos_));
    double half = 0;
    estimate_noise(*rmls_, o.radius, full, &half);
    const bool geometry = half >= 0 && half < 0.25 * full;
    noise_ = geometry ? half : full;
    // at most three times the first radius (the benchmark's clouds stop below twice it), so that
    // residuals of the geometry, which grow with the radius too, cannot take it much further
    const double ratio = 0.35, largest = 3. * o.radius;
    if(!geometry)
    {
      double r = o.radius;
      for(int step = 0; step < 6 && noise_ > ratio * r && r < largest; ++step)
      {
        r = (std::min)(noise_ / ratio, largest);
        double larger = 0;
        estimate_noise(*rmls_, r, larger, nullptr);
        if(!(larger > noise_)) break;
        noise_ = larger;
      }
    }
    return geometry;
  }

  // the median number of input points within r of a point, over at most 1000 evenly strided points
  std::size_t median_ball_size(double r) const
  {
    const std::size_t n = points_.size();
    const std::size_t stride = (std::max)(std::size_t(1), n / 1000);
    const std::size_t m = (n + stride - 1) / stride;
    std::vector<std::size_t> count(m, 0);
    const internal::Feature_curves::Point_search<GeomTraits>& search = rmls_->search();
    internal::Feature_curves::parallel_for_index<ConcurrencyTag>(m, [&](std::size_t k) {
      std::vector<std::size_t> nb;
      search.in_ball(points_[(*pos_)[k * stride]], r, nb);
      count[k] = nb.size();
    });
    std::nth_element(count.begin(), count.begin() + std::ptrdiff_t(m / 2), count.end());
    return count[m / 2];
  }

  bool progress(double f) { return !callback_ || callback_(f); }
  const Result& cancel() { result_.cancelled = true; return result_; }

  // Puts points_ in the order of a Hilbert curve (order_[k]: the input index of its k-th point;
  // pos_ the inverse). Every stage queries the neighbourhoods of all (or every stride-th)
  // points; in the input order of a sampling or of merged scans, the points of a
  // neighbourhood are scattered over the whole array, and much of the time went to cache
  // misses. The input indices stay the identifiers of the points: neighbourhoods are listed
  // and thinned in their order, the strides and the random streams use them, so the results
  // are those of the input order. See the manual, "Memory Order of the Points".
  void sort_spatially()
  {
    typedef std::pair<Point_3, std::size_t> Item;
    typedef CGAL::First_of_pair_property_map<Item> Item_point;
    std::vector<Item> items;
    items.reserve(points_.size());
    for(std::size_t i = 0; i < points_.size(); ++i) items.emplace_back(points_[i], i);
    CGAL::hilbert_sort(items.begin(), items.end(), CGAL::Spatial_sort_traits_adapter_3<GeomTraits, Item_point>(Item_point()));
    std::shared_ptr<std::vector<std::size_t>> order(new std::vector<std::size_t>(items.size())),
                                              pos(new std::vector<std::size_t>(items.size()));
    for(std::size_t k = 0; k < items.size(); ++k)
    {
      points_[k] = items[k].first;
      (*order)[k] = items[k].second;
      (*pos)[items[k].second] = k;
    }
    order_ = order;
    pos_ = pos;
  }

public:
  /// the average spacing as used for the defaults: the mean distance to the
  /// 6 nearest neighbours, averaged over at most 20000 points (every
  /// `n / 20000`-th point).
  static double estimate_average_spacing(const std::vector<Point_3>& pts)
  {
    return average_spacing(pts, std::vector<std::size_t>());
  }

private:
  // estimate_average_spacing() with the points given by their identifiers: point k of the
  // stride is pts[position[k]] (pts[k] when `position` is empty)
  static double average_spacing(const std::vector<Point_3>& pts, const std::vector<std::size_t>& position)
  {
    internal::Feature_curves::Point_search<GeomTraits> search(pts);
    const std::size_t stride = (std::max)(std::size_t(1), pts.size() / 20000);
    double sum = 0;
    std::size_t count = 0;
    std::vector<std::size_t> nb;
    std::vector<typename GeomTraits::FT> d2;
    for(std::size_t k = 0; k < pts.size(); k += stride)
    {
      const std::size_t i = position.empty() ? k : position[k];
      search.k_nearest(pts[i], 7, nb, &d2);
      double s = 0;
      std::size_t c = 0;
      for(std::size_t k = 0; k < nb.size(); ++k)
        if(nb[k] != i) { s += std::sqrt(CGAL::to_double(d2[k])); ++c; }
      if(c > 0) { sum += s / double(c); ++count; }
    }
    return count > 0 ? sum / double(count) : 0.;
  }
  // robust sigma of the noise along the normal: 1.4826 x the median over
  // (at most 4000, evenly strided) points of the median offset of their
  // neighbourhood from its weighted MLS quadric, at the radius `radius`
  // (`full`) and at half of it (`*half`, -1 when no neighbourhood is large
  // enough; not measured when `half` is null). Noise does not depend on the
  // scale: `half` is then close to `full` (0.8 of it at 3 spacings of noise,
  // 0.55 at 12). Offsets from the
  // geometry do: a thin part, a feature or a strong curvature within the
  // neighbourhood give residuals that shrink quickly with the radius (a clean
  // turbine blade, thinner than 6 spacings, gives 1.17 s at 6 s but 0.007 s
  // at 3 s).
  void estimate_noise(const Engine& engine, double radius, double& full, double* half) const
  {
    const std::size_t n = points_.size();
    const std::size_t stride = (std::max)(std::size_t(1), n / 4000);
    const std::size_t m = (n + stride - 1) / stride;
    std::vector<double> med(m, -1.), small(half ? m : 0, -1.);
    internal::Feature_curves::parallel_for_index<ConcurrencyTag>(m, [&](std::size_t k) {
      med[k] = engine.residual_median((*pos_)[k * stride], radius);
      if(half) small[k] = engine.residual_median((*pos_)[k * stride], 0.5 * radius);
    });
    // for a normal distribution, sigma = 1.4826 x median absolute deviation
    auto robust_sigma = [](const std::vector<double>& x) {
      std::vector<double> v;
      for(double a : x) if(a >= 0) v.push_back(a);
      if(v.empty()) return -1.;
      std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
      return 1.4826 * v[v.size() / 2];
    };
    full = (std::max)(0., robust_sigma(med));
    if(half) *half = robust_sigma(small);
  }

  std::vector<Point_3> points_;          // in the spatial order
  // (*order_)[k]: the input index of points_[k]; (*pos_)[i]: the index in points_ of input
  // point i (shared with the engine)
  std::shared_ptr<const std::vector<std::size_t>> order_, pos_;
  double noise_ = 0;
  bool noisy_ = false, coarse_ = false;
  double spacing_ = 0, R_ = 0, tau_ = 0, smax_ = 0, alpha_ = 0, beta_ = 0, growth_angle_ = 0, aperture_ = 0,
         range_ = 0, tolerance_ = 0, falloff_ = 0;
  std::size_t min_vertices_ = 3;
  std::uint64_t seed_ = 0;
  std::function<bool(double)> callback_;
  double bend_ = 0., max_rounding_ = 0.;
  bool sparse_denoised_ = false;         // denoised (asked for) with fewer than 100 points per filter ball
  std::vector<unsigned char> bending_;   // per point: a bending candidate of stage 1
  std::vector<double> rounding_;         // per projected edge point: Rmls_engine::rounding()
  std::unique_ptr<Engine> rmls_;
  std::unique_ptr<internal::Feature_curves::Point_search<GeomTraits>> border_search_;
  std::vector<double> residuals_;            // per point of points_
  std::vector<std::size_t> candidates_;      // indices into points_
  std::vector<double> input_residuals_;      // residuals_ in the input order
  std::vector<std::size_t> input_candidates_;// candidates_ as input indices, increasing
  std::size_t stride_ = 1; // stages 1 and 2 visit every stride_-th point
  std::vector<Vec3> E_;
  std::vector<internal::Feature_curves::Feature_polyline> polys_;
  std::vector<Vec3> corners_;
  Result result_;
};

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_FEATURE_CURVE_EXTRACTOR_H
