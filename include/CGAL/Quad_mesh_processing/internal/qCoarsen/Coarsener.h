// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// The engine of qcoarsen(): candidate evaluation (seed 4.3.3), the priority
// queue with version stamps, application through the transactional
// operators, local updates, final smoothing.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_QCOARSEN_COARSENER_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_QCOARSEN_COARSENER_H

#include <CGAL/Quad_mesh_processing/Quad_coarsening_visitor_base.h>
#include <CGAL/Quad_mesh_processing/Quad_quadrics.h>
#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/curvature_attributes.h>
#include <CGAL/Quad_mesh_processing/merge_quad_edge.h>
#include <CGAL/Quad_mesh_processing/rotate_quad_edge.h>
#include <CGAL/Quad_mesh_processing/improve_quad_shapes.h>
#include <CGAL/Quad_mesh_processing/improve_valences.h>
#include <CGAL/Quad_mesh_processing/smooth_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/quality_guard.h>
#include <CGAL/Quad_mesh_processing/internal/erosion_guard.h>

#include <CGAL/Random.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <thread>
#include <type_traits>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_group.h>
#endif

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace qCoarsen {

template <typename T> T& unwrap(T& t) { return t; }
template <typename T> T& unwrap(std::reference_wrapper<T>& t) { return t.get(); }

struct Settings
{
  std::size_t target = 0;
  double max_error = std::numeric_limits<double>::infinity();
  double a = 0.01, beta = 100.;
  double irregular_factor = 8.;
  double error_scale = 2e-4; // 0: the cost without the geometric error factor
  unsigned int local_smoothing_iterations = 1;
  bool edge_rotations = true;
  unsigned int max_wide_detour_chain_length = 6;
  unsigned int smoothing_iterations = 5;
  unsigned int shape_iterations = 3; // sweeps of improve_quad_shapes() with the mean objective
  unsigned int seed = 0;
  bool parallel = false; // the reference of the final smoothing built on another thread (only with TBB)
  // meshes of at least this many faces are simplified in two parts first, on two threads with
  // `parallel` (see Coarsener::partitioned_queue()); 0: never
  std::size_t partition_face_count = 100000;
};

typedef std::array<double, 3> Vec;
inline Vec sub(const Vec& a, const Vec& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
inline Vec add(const Vec& a, const Vec& b) { return { a[0] + b[0], a[1] + b[1], a[2] + b[2] }; }
inline Vec mul(const Vec& a, double s) { return { a[0] * s, a[1] * s, a[2] * s }; }
inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
inline bool normalize(Vec& a)
{
  const double l = norm(a);
  if(!(l > 1e-300) || !std::isfinite(l)) return false;
  a = mul(a, 1. / l);
  return true;
}
// component of v orthogonal to the unit vector n, normalized; false if (almost) null
inline bool tangent_dir(const Vec& v, const Vec& n, Vec& t)
{
  t = sub(v, mul(n, dot(v, n)));
  const double l = norm(t);
  if(!(l > 1e-12 * (norm(v) + 1e-300))) return false;
  t = mul(t, 1. / l);
  return true;
}
// (2 <x, c>^2 - 1)^2 for unit vectors; 1 for a null x
inline double align_term(const Vec& x, bool has_x, const Vec& c)
{
  if(!has_x) return 1.;
  const double d = dot(x, c);
  const double t = 2. * d * d - 1.;
  return t * t;
}

template <typename PolygonMesh, typename VPM, typename GT, typename ECM, typename Visitor>
class Coarsener
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::edge_descriptor edge_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename boost::property_traits<VPM>::value_type Point;

  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_vertex_property_t<double>>::type VDouble;
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_vertex_property_t<Vec>>::type VVec;
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_vertex_property_t<std::uint64_t>>::type VStamp;
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_vertex_property_t<int>>::type VInt;
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_face_property_t<std::uint64_t>>::type FStamp;
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_edge_property_t<std::uint64_t>>::type EStamp;
  // the alignment metric of a face for its version (0: none yet)
  struct Alignment_cache
  {
    std::uint64_t version = 0;
    double value = 1.;
    Vec x{ { 0., 0., 0. } }, n{ { 0., 0., 1. } };
    bool has_x = false;
  };
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_face_property_t<Alignment_cache>>::type FAlign;

  struct Entry
  {
    double cost;
    std::uint64_t tie;
    std::uint64_t vf, vg;
    halfedge_descriptor h;
    face_descriptor f, g;
    bool qe;
    bool operator>(const Entry& o) const { return cost > o.cost || (cost == o.cost && tie > o.tie); }
  };

  // QEM placement for collapse_diagonal (the operator keeps constrained vertices in place itself)
  struct QEM_placement
  {
    const Coarsener* self;
    int mode = 0; // 0: QEM, 1: midpoint, 2: source(h), 3: target(next(h))
    Point operator()(halfedge_descriptor h, const PolygonMesh& pm, const VPM& vpm) const
    {
      (void)vpm;
      const vertex_descriptor a = source(h, pm), c = target(next(h, pm), pm);
      Vec p;
      if(mode == 0) p = self->qem_position(a, c);
      else if(mode == 1) p = mul(add(self->P(a), self->P(c)), 0.5);
      else if(mode == 2) p = self->P(a);
      else p = self->P(c);
      return Point(p[0], p[1], p[2]);
    }
  };

public:
  Coarsener(PolygonMesh& pm, VPM vpm, GT gt, ECM ecm, Visitor* vis, const Settings& s)
    : pm_(pm), vpm_(vpm), gt_(gt), ecm_(ecm), vis_(vis), s_(s), rng_(s.seed),
      imp_(get(CGAL::dynamic_vertex_property_t<double>(), pm)),
      align_(get(CGAL::dynamic_vertex_property_t<Vec>(), pm)),
      vstamp_(get(CGAL::dynamic_vertex_property_t<std::uint64_t>(), pm)),
      vinfo_(get(CGAL::dynamic_vertex_property_t<int>(), pm)),
      fver_(get(CGAL::dynamic_face_property_t<std::uint64_t>(), pm)),
      fstamp_(get(CGAL::dynamic_face_property_t<std::uint64_t>(), pm)),
      acache_(get(CGAL::dynamic_face_property_t<Alignment_cache>(), pm)),
      estamp_(get(CGAL::dynamic_edge_property_t<std::uint64_t>(), pm))
  {
    t0_ = std::chrono::steady_clock::now();
    parallel_ = s.parallel;
    bool first = true;
    Vec& lo = bbox_lo_;
    Vec& hi = bbox_hi_;
    for(vertex_descriptor v : vertices(pm_))
    {
      const Vec p = P(v);
      if(first) { lo = hi = p; first = false; }
      for(int k = 0; k < 3; ++k) { lo[k] = (std::min)(lo[k], p[k]); hi[k] = (std::max)(hi[k], p[k]); }
      put(vstamp_, v, 0);
      put(vinfo_, v, 0);
      refresh_info(v);
    }
    for(int k = -8; k <= 8; ++k) irregular_pow_[std::size_t(k + 8)] = std::pow(s_.irregular_factor, double(k));
    diag_ = norm(sub(hi, lo));
    if(!(diag_ > 0.)) diag_ = 1.;
    for(face_descriptor f : faces(pm_)) { put(fver_, f, 0); put(fstamp_, f, 0); put(acache_, f, Alignment_cache()); ++nfaces_; }
    for(edge_descriptor e : edges(pm_)) put(estamp_, e, 0);
    report_.faces_before = nfaces_;
    report_.bbox_diagonal = diag_;
  }

  template <typename ImpMap, typename AlignMap>
  void init_attributes(bool has_imp, bool has_align, const ImpMap& uimp, const AlignMap& ualign)
  {
    auto fimp = get(CGAL::dynamic_face_property_t<double>(), pm_);
    auto falign = get(CGAL::dynamic_face_property_t<Vec>(), pm_);
    bool computed = false;
    if(!has_imp || !has_align)
    {
      try
      {
        Curvature::fast_face_attributes(pm_, fimp, falign, 24, vpm_, gt_);
        computed = true;
      }
      catch(const Bad_input_error&) { computed = false; }
    }
    // importance: user map rescaled to [1, 3], or the default
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    if(has_imp)
      for(face_descriptor f : faces(pm_)) { const double x = double(get(uimp, f)); lo = (std::min)(lo, x); hi = (std::max)(hi, x); }
    auto face_imp = [&](face_descriptor f) {
      if(has_imp) return (hi > lo) ? 1. + 2. * (double(get(uimp, f)) - lo) / (hi - lo) : 1.;
      return computed ? double(get(fimp, f)) : 1.;
    };
    auto face_align = [&](face_descriptor f) -> Vec {
      if(has_align) { const auto& a = get(ualign, f); return Vec{ { double(a[0]), double(a[1]), double(a[2]) } }; }
      return computed ? Vec(get(falign, f)) : Vec{ { 0., 0., 0. } };
    };
    for(vertex_descriptor v : vertices(pm_))
    {
      double s = 0.;
      std::size_t n = 0;
      Vec al{ { 0., 0., 0. } };
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm_))
      {
        if(is_border(h, pm_)) continue;
        const face_descriptor f = face(h, pm_);
        s += face_imp(f);
        ++n;
        if(norm(al) == 0.) al = face_align(f);
      }
      put(imp_, v, n ? s / double(n) : 1.);
      normalize(al);
      put(align_, v, al);
    }
    quadrics_.reset(new Quad_quadrics<PolygonMesh>(pm_, 1., parameters::vertex_point_map(vpm_).edge_is_constrained_map(ecm_)));
    if(std::isfinite(s_.max_error) || s_.smoothing_iterations > 0)
    {
#ifdef CGAL_LINKED_WITH_TBB
      // Only the final smoothing needs the reference when there is no error bound: it is
      // built on another thread, from a copy of the input, while the simplification runs
      // (the same reference as below; bad input is detected here, before the simplification).
      if(parallel_ && !std::isfinite(s_.max_error) && has_finite_points())
      {
        // the copy here, the triangulation and the trees on the other thread: the same reference
        // as below (a copy of a copy could triangulate its quads along the other diagonals)
        std::shared_ptr<typename Reference_surface<GT>::Copy> copy(new typename Reference_surface<GT>::Copy(
            Reference_surface<GT>::copy_of(pm_, parameters::vertex_point_map(vpm_).edge_is_constrained_map(ecm_))));
        ref_task_.run([this, copy]() { ref_.reset(new Reference_surface<GT>(std::move(*copy))); });
        ref_pending_ = true;
      }
      else
#endif
        ref_.reset(new Reference_surface<GT>(pm_, parameters::vertex_point_map(vpm_).edge_is_constrained_map(ecm_)));
      // the error bound (built here, with the reference, when it is finite)
      if(std::isfinite(s_.max_error) && ref_)
        bound_.reset(new Erosion_guard<GT>(Erosion_guard<GT>::relative(ref_.get(), 0., s_.max_error)));
    }
    report_.time_attributes = seconds_since(t0_);
  }

  Simplification_report run()
  {
    const auto t1 = std::chrono::steady_clock::now();
    bool cancelled = !vis_->on_started(static_cast<const PolygonMesh&>(pm_), nfaces_);
    if(!cancelled && nfaces_ > s_.target)
    {
      // the heap stays below the compaction bound of push() (live entries: at most 4 per face)
      heap_.reserve(8 * nfaces_ + 1025);
      const double total = double(nfaces_ - s_.target);
      const Partition_result pr = partitioned_queue(total);
      cancelled = pr == Partition_result::cancelled;
      if(pr == Partition_result::not_partitioned)
      {
        // initial queue: every face
        std::vector<face_descriptor> all(faces(pm_).begin(), faces(pm_).end());
        push_candidates(all);
      }
      if(!cancelled) cancelled = !queue_loop(s_.target, total);
      if(!cancelled && nfaces_ <= s_.target) report_.stop_reason = Simplification_report::target_reached;
    }
    else if(!cancelled)
      report_.stop_reason = Simplification_report::target_reached;
    if(cancelled) report_.stop_reason = Simplification_report::cancelled;
    if(!cancelled && s_.edge_rotations)
    {
      rotate_all();
      // then the sweeps of improve_valences_by_edge_rotations(), whose chains of rotations
      // cancel the 3-5 pairs that no single rotation removes (the cached valences are not used
      // after this point). Its detours wait for the smoothed mesh below: here they cost 0.6 s
      // on bunny00 to 10,000 quads for no more ideal vertices in the end.
      // (the reference is built by now: the queue took longer)
      wait_for_reference();
      report_.edge_rotations += rotate_valences(parameters::max_detour_chain_length(
          0u, parameters::max_wide_detour_chain_length(
                  0u, parameters::vertex_point_map(vpm_).edge_is_constrained_map(ecm_).geom_traits(gt_))));
    }
    report_.time_simplification = seconds_since(t1);

    wait_for_reference();
    if(!cancelled && s_.smoothing_iterations > 0 && ref_)
    {
      const auto t2 = std::chrono::steady_clock::now();
      auto fw = get(CGAL::dynamic_face_property_t<double>(), pm_);
      for(face_descriptor f : faces(pm_))
      {
        double s = 0.;
        int n = 0;
        for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pm_), pm_)) { s += get(imp_, target(h, pm_)); ++n; }
        put(fw, f, n ? s / n : 1.);
      }
      // the vertices that the smoothing and shape passes do not move (none but in the local
      // passes after a round of rotations, see below)
      auto frozen = get(CGAL::dynamic_vertex_property_t<bool>(), pm_);
      for(vertex_descriptor v : vertices(pm_)) put(frozen, v, false);
      // (the smoothing and shape passes keep the error bound too)
      auto smooth = [&](unsigned int iterations) {
        return smooth_quad_mesh(
            pm_, ref_.get(),
            parameters::max_relative_error(
                s_.max_error,
                parameters::face_weight_map(fw).vertex_point_map(vpm_).geom_traits(gt_).edge_is_constrained_map(ecm_)
                    .vertex_is_constrained_map(frozen).number_of_iterations(iterations)));
      };
      report_.smoothing_moves = smooth(s_.smoothing_iterations);
      // Then rounds of the rotations, with detours, on the smoothed mesh, whose quads pass the
      // quality guard of more chains (issue 4's inputs at 1/4, all chains before the smoothing
      // and none after it, without error guard: elephant 92.70 % ideal; after it: 93.08 %),
      // each followed by smoothing and shape passes (see rotation_round()), whose better quads
      // let the next round's chains through, and the shape passes on the whole mesh once more at
      // the end. At most
      // four rounds (issue 4's inputs at 1/4 with the guard's floor at 0.008 d_B: one round and
      // the shape passes once at the end, elephant 92.94 %; four rounds, 93.04 %, SJ median
      // 0.957 -> 0.967; bunny00 to 10,000 quads: the final phase 1.1 -> 1.8 s).
      auto shapes = [&]() {
        report_.shape_moves += improve_quad_shapes(
            pm_, ref_.get(),
            parameters::max_relative_error(s_.max_error, parameters::vertex_point_map(vpm_).geom_traits(gt_)
                                                             .edge_is_constrained_map(ecm_).vertex_is_constrained_map(frozen)));
        if(s_.shape_iterations > 0)
          report_.shape_moves += improve_quad_shapes(
              pm_, ref_.get(),
              parameters::shape_objective(
                  Shape_objective::mean_quad,
                  parameters::max_relative_error(s_.max_error, parameters::vertex_point_map(vpm_).geom_traits(gt_)
                                                                   .edge_is_constrained_map(ecm_).vertex_is_constrained_map(frozen)
                                                                   .number_of_iterations(s_.shape_iterations))));
      };
      // A round of rotations, then, when it applied some, the passes: one more smoothing pass
      // and the shape passes on the whole mesh, or, with `local_passes` (every round but the
      // first), two smoothing passes of the ends that the rotations moved and of the corners of
      // every quad below the bound of the deletions (0.3), then the shape passes within
      // `local_rings` rings of quads of the vertices that the round moved or whose valence it
      // changed. (Whole-mesh passes after every round: bunny00 to 10,000 quads, the final phase
      // 3.3 s instead of 2.4 s; local passes after the first round too: 2.2 s, but the CAD
      // meshes lose quality, see qcoarsen().)
      const int local_rings = 3;
      auto before_valence = get(CGAL::dynamic_vertex_property_t<int>(), pm_);
      auto before_point = get(CGAL::dynamic_vertex_property_t<Point>(), pm_);
      std::vector<vertex_descriptor> front, next_front;
      // frees the vertices within `rings` rings of quads of those of `front`
      auto free_rings = [&](int rings) {
        for(int r = 0; r < rings && !front.empty(); ++r)
        {
          next_front.clear();
          for(vertex_descriptor v : front)
            for(halfedge_descriptor g : CGAL::halfedges_around_target(v, pm_))
            {
              if(is_border(g, pm_)) continue;
              for(vertex_descriptor w : CGAL::vertices_around_face(g, pm_))
                if(get(frozen, w)) { put(frozen, w, false); next_front.push_back(w); }
            }
          front.swap(next_front);
        }
      };
      auto rotation_round = [&](bool wide_round, bool wide_first, bool local_passes) {
        if(local_passes) // what the local passes compare against
          for(vertex_descriptor v : vertices(pm_))
          {
            put(before_valence, v, int(degree(v, pm_)));
            put(before_point, v, get(vpm_, v));
          }
        const auto rotation_np = parameters::vertex_point_map(vpm_).edge_is_constrained_map(ecm_).geom_traits(gt_);
        const std::size_t late_rotations =
            wide_round ? rotate_valences(parameters::max_detour_chain_length(
                                             0u, parameters::max_wide_detour_chain_length(s_.max_wide_detour_chain_length,
                                                                                          rotation_np)),
                                         wide_first)
                       : rotate_valences(parameters::max_wide_detour_chain_length(0u, rotation_np), wide_first);
        report_.edge_rotations += late_rotations;
        if(late_rotations == 0) return false;
        if(!local_passes)
        {
          report_.smoothing_moves += smooth(1u);
          shapes();
          return true;
        }
        // frozen: not moved; before_valence -1: the valence changed
        for(vertex_descriptor v : vertices(pm_))
        {
          put(frozen, v, get(vpm_, v) == get(before_point, v));
          if(int(degree(v, pm_)) != get(before_valence, v)) put(before_valence, v, -1);
        }
        // the corners of every quad below the bound, changed by the round or not: man at 1/16
        // kept a quad of 0.0006 from the queue through the whole-mesh passes, which these two
        // smoothing passes and the shape passes after them raise to 0.32
        for(face_descriptor f : faces(pm_))
          if(is_quad(f) && scaled_jacobian(Operators::quad_points(f, pm_, vpm_)) < Operators::default_quality_bound)
            for(vertex_descriptor w : CGAL::vertices_around_face(halfedge(f, pm_), pm_)) put(frozen, w, false);
        report_.smoothing_moves += smooth(2u);
        front.clear();
        for(vertex_descriptor v : vertices(pm_))
          if(!get(frozen, v) || get(before_valence, v) < 0)
          {
            put(frozen, v, false);
            front.push_back(v);
          }
        free_rings(local_rings);
        shapes();
        for(vertex_descriptor v : vertices(pm_)) put(frozen, v, false);
        return true;
      };
      bool settled = false; // the last round applied nothing
      for(int round = 0; round < 4 && s_.edge_rotations && !settled; ++round)
        settled = !rotation_round(false, false, round > 0);
      // The wide detours of improve_valences_by_edge_rotations(), when asked for, in a last
      // round only (issue 4's inputs at 1/4: in every round, 5.5 min for the four meshes; in the
      // last only, and with the search memo, 1.5 min for the same valences within 0.2 points).
      // After a round that applied nothing, it starts with the wide detours (the other sweeps
      // would find nothing again), and it has no narrow detours (issue 4's inputs at 1/4 and
      // 1/16: the same valences within 0.04 point without them; 0.16 s on bunny00). Its local
      // passes leave the other vertices in place: on the grid with a bump of the tests,
      // smoothing the vertices whose valence changed moved the lone irregular vertex that let
      // the coarse quads follow the bump (Hausdorff 0.015 -> 0.039 d_B; with the whole mesh
      // smoothed, the same), and the moved ends alone left a quad of 0.298 at a feature corner
      // of fandisk at 1/4 (which the shape passes, which move no feature vertex, cannot raise);
      // a quality bound of 0.3 on the round's rotations instead cost fandisk 0.24 point of
      // ideal vertices (92.94 %).
      if(s_.edge_rotations && s_.max_wide_detour_chain_length >= 2)
        rotation_round(true, settled, true);
      shapes();
      report_.time_smoothing = seconds_since(t2);
    }
    report_.faces_after = nfaces_;
    vis_->on_progress(1.);
    report_.time_total = seconds_since(t0_);
    vis_->on_finished(report_);
    return report_;
  }

  // Pops and applies candidates until at most `stop_at` faces are left or the queue is empty;
  // false when the visitor (or, for the second part of partitioned_queue(), the first part's
  // thread) cancelled. `total`: the number of faces to remove, for the progress.
  bool queue_loop(std::size_t stop_at, double total)
  {
    while(!heap_.empty())
    {
      if(nfaces_ <= stop_at) break;
      const Entry e = pop();
      ++report_.queue_pops;
      if((report_.queue_pops & 1023) == 0)
      {
        if(vis_ && !vis_->on_progress(double(progress_offset_ + report_.faces_before - nfaces_) / (total > 0. ? total : 1.)))
          return false;
        if(cancel_ && cancel_->load(std::memory_order_relaxed)) return false;
      }
      if(is_stale(e)) { ++report_.stale_pops; continue; }
      // the costs of candidates beyond the updated two-ring may have grown: re-evaluate before applying
      double E;
      ++report_.evaluations;
      if(!(e.qe ? cost_qe(e.h, E) : cost_qu(e.h, E))) continue;
      if(E > e.cost * (1. + 1e-12))
      {
        Entry r = e;
        r.cost = E;
        push(r);
        ++report_.requeued;
        continue;
      }
      const bool applied = e.qe ? apply_qe(e.h) : apply_qu(e.h);
      if(!applied) continue;
      if(vis_ && !progress_only_ && !vis_->on_operation(static_cast<const PolygonMesh&>(pm_),
                                     e.qe ? Coarsening_operation::qe_merge : Coarsening_operation::qu_merge, nfaces_))
        return false;
    }
    return true;
  }

  // ---------------------------------------------------------------- partitioned queue
  enum class Partition_result { not_partitioned, partitioned, cancelled };
  typedef typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type Internal_VPM;
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_edge_property_t<bool>>::type Dynamic_ECM;
  typedef Static_boolean_property_map<edge_descriptor, false> No_ECM;
  static constexpr bool can_partition = std::is_default_constructible<PolygonMesh>::value &&
                                        std::is_same<VPM, Internal_VPM>::value &&
                                        (std::is_same<ECM, Dynamic_ECM>::value || std::is_same<ECM, No_ECM>::value);

  // The faces of `fs` (side 0) and the others (side 1) make two parts whose meshes are
  // manifold: no vertex has two fans of faces of one side. Returns false if the repairs (all
  // faces around such a vertex go to the side of its first face) did not converge.
  template <typename Side>
  bool repair_sides(Side side) const
  {
    for(int pass = 0; pass < 16; ++pass)
    {
      bool changed = false;
      for(vertex_descriptor v : vertices(pm_))
      {
        int runs[2] = { 0, 0 }, first = -2, prev = -2;
        for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm_))
        {
          const int l = is_border(h, pm_) ? -1 : get(side, face(h, pm_));
          if(first == -2) first = l;
          if(l >= 0 && l != prev) ++runs[l];
          prev = l;
        }
        // the cyclic sequence: a run that wraps around was counted twice
        if(first >= 0 && first == prev && (runs[first] > 1)) --runs[first];
        if(runs[0] <= 1 && runs[1] <= 1) continue;
        int to = -1;
        for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm_))
          if(!is_border(h, pm_)) { if(to < 0) to = get(side, face(h, pm_)); put(side, face(h, pm_), to); }
        changed = true;
      }
      if(!changed) return true;
    }
    return false;
  }

  // Meshes of at least Settings::partition_face_count faces without an error bound (the second
  // part has no reference surface) are first simplified in two parts: the faces are split at the
  // median of their centroids along the longest side of the bounding box, the second part is
  // copied into its own mesh, and each part is simplified by the queue of the rules above to its
  // share of the target plus the number of edges between the parts and 8 (each part stops within
  // an operation of its target: the queue over the whole mesh reaches the target). The vertices of the other
  // part's faces are frozen (the first part simplifies `pm_` in place, the second its copy), so
  // the seam between them stays as it is. With `parallel_` the parts run on two threads, else
  // one after the other: the same result, which does not depend on the threads' timing. The
  // second part's result then replaces its faces in `pm_`, with its attributes, and the queue
  // goes on over the whole mesh (every face evaluated again) to the target: it starts with the
  // small quads along the seam.
  Partition_result partitioned_queue(double total)
  {
    if constexpr(!can_partition)
      return Partition_result::not_partitioned;
    else
    {
      if(s_.partition_face_count == 0 || nfaces_ < s_.partition_face_count ||
         std::isfinite(s_.max_error) || 2 * s_.target > nfaces_)
        return Partition_result::not_partitioned;
      const std::vector<face_descriptor> fs(faces(pm_).begin(), faces(pm_).end());
      // the longest axis of the input's bounding box (the points have not moved yet)
      int axis = 0;
      for(int k = 1; k < 3; ++k)
        if(bbox_hi_[k] - bbox_lo_[k] > bbox_hi_[axis] - bbox_lo_[axis]) axis = k;
      std::vector<std::pair<double, std::size_t>> key(fs.size());
      for(std::size_t i = 0; i < fs.size(); ++i)
      {
        double c = 0.;
        int n = 0;
        for(vertex_descriptor w : CGAL::vertices_around_face(halfedge(fs[i], pm_), pm_)) { c += P(w)[axis]; ++n; }
        key[i] = std::make_pair(c / double((std::max)(n, 1)), i);
      }
      const std::size_t half = fs.size() / 2;
      std::nth_element(key.begin(), key.begin() + std::ptrdiff_t(half), key.end());
      auto side = get(CGAL::dynamic_face_property_t<int>(), pm_);
      for(std::size_t r = 0; r < key.size(); ++r) put(side, fs[key[r].second], r < half ? 0 : 1);
      if(!repair_sides(side)) return Partition_result::not_partitioned;
      std::vector<face_descriptor> part_a, part_b;
      for(face_descriptor f : fs) (get(side, f) == 0 ? part_a : part_b).push_back(f);
      if(4 * part_a.size() < fs.size() || 4 * part_b.size() < fs.size()) return Partition_result::not_partitioned;

      // frozen in pm_: every vertex of a face of the second part; the seam: those of both parts
      auto seam = get(CGAL::dynamic_vertex_property_t<bool>(), pm_);
      std::size_t seam_edges = 0;
      for(vertex_descriptor v : vertices(pm_))
      {
        bool in_a = false, in_b = false;
        for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm_))
          if(!is_border(h, pm_)) (get(side, face(h, pm_)) == 0 ? in_a : in_b) = true;
        put(seam, v, in_a && in_b);
        set_frozen(v, in_b);
      }
      for(face_descriptor f : part_a)
        for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pm_), pm_))
          if(!is_border(opposite(h, pm_), pm_) && get(side, face(opposite(h, pm_), pm_)) == 1) ++seam_edges;
      has_frozen_ = true;
      report_.partition_seam_edges = seam_edges;

      // the second part's mesh, its maps and its engine (no visitor, no final phase)
      PolygonMesh bm;
      CGAL::Face_filtered_graph<PolygonMesh> ffg(pm_, part_b);
      std::vector<std::pair<vertex_descriptor, vertex_descriptor>> v2v;
      std::vector<std::pair<halfedge_descriptor, halfedge_descriptor>> h2h;
      CGAL::copy_face_graph(ffg, bm,
                            parameters::vertex_point_map(vpm_).vertex_to_vertex_output_iterator(std::back_inserter(v2v))
                                .halfedge_to_halfedge_output_iterator(std::back_inserter(h2h)));
      ECM becm = part_ecm(bm);
      if constexpr(std::is_same<ECM, Dynamic_ECM>::value)
      {
        for(edge_descriptor e : edges(bm)) put(becm, e, false);
        for(const auto& hh : h2h)
          if(get(ecm_, edge(hh.first, pm_))) put(becm, edge(hh.second, bm), true);
      }
      Settings sb = s_;
      const auto share = [&](std::size_t n) {
        return std::size_t(double(s_.target) * double(n) / double(fs.size()) + 0.5) + seam_edges + 8;
      };
      sb.target = share(part_b.size());
      sb.seed = s_.seed + 1;
      sb.parallel = false;
      sb.partition_face_count = 0;
      sb.smoothing_iterations = 0;
      Coarsener part(bm, get(CGAL::vertex_point, bm), gt_, becm, static_cast<Visitor*>(nullptr), sb);
      part.adopt(*this, v2v, seam);
      const std::size_t stop_a = part_b.size() + share(part_a.size());
      bool ok = true;
      auto run_part = [&part, &sb, total]() {
        std::vector<face_descriptor> all(faces(part.pm_).begin(), faces(part.pm_).end());
        part.heap_.reserve(8 * all.size() + 1025);
        part.push_candidates(all);
        return part.queue_loop(sb.target, total);
      };
      if(parallel_)
      {
        std::atomic<bool> cancel(false);
        part.cancel_ = &cancel;
        std::exception_ptr error;
        std::thread worker([&run_part, &error]() {
          try { run_part(); }
          catch(...) { error = std::current_exception(); }
        });
        try
        {
          push_candidates(part_a);
          ok = queue_loop(stop_a, total);
        }
        catch(...)
        {
          cancel = true;
          worker.join();
          throw;
        }
        if(!ok) cancel = true;
        worker.join();
        if(error) std::rethrow_exception(error);
      }
      else
      {
        // the same parts, one after the other: the same result
        push_candidates(part_a);
        ok = queue_loop(stop_a, total);
        if(ok)
        {
          part.vis_ = vis_;
          part.progress_only_ = true;
          part.progress_offset_ = report_.faces_before - nfaces_;
          ok = run_part();
        }
      }
      absorb(part, part_b, v2v, seam);
      return ok ? Partition_result::partitioned : Partition_result::cancelled;
    }
  }

  template <typename M = PolygonMesh>
  static ECM part_ecm(M& bm)
  {
    if constexpr(std::is_same<ECM, Dynamic_ECM>::value) return get(CGAL::dynamic_edge_property_t<bool>(), bm);
    else return ECM();
  }

  // the attributes of the vertices of the second part's mesh (v2v: vertex of `whole` -> vertex
  // of pm_), its frozen vertices, those of the seam, and the whole mesh's d_B
  template <typename SeamMap>
  void adopt(const Coarsener& whole, const std::vector<std::pair<vertex_descriptor, vertex_descriptor>>& v2v, SeamMap seam)
  {
    // the whole mesh's d_B, which scales the D term and the error factor of the costs
    diag_ = whole.diag_;
    quadrics_.reset(new Quad_quadrics<PolygonMesh>(pm_, 1., parameters::vertex_point_map(vpm_).edge_is_constrained_map(ecm_)));
    for(const auto& vv : v2v)
    {
      put(imp_, vv.second, get(whole.imp_, vv.first));
      put(align_, vv.second, get(whole.align_, vv.first));
      quadrics_->set(vv.second, (*whole.quadrics_)[vv.first]);
      set_frozen(vv.second, get(seam, vv.first));
    }
    has_frozen_ = true;
  }

  // Replaces the faces `part_b` of pm_ by the faces of the simplified second part (v2v: vertex
  // of pm_ -> vertex of the part's mesh as it was copied; seam: the vertices of pm_ on both
  // parts), with the part's attributes, points
  // and feature edges; unfreezes every vertex, adds the part's counts to the report and queues
  // every face again.
  template <typename SeamMap>
  void absorb(Coarsener& part, const std::vector<face_descriptor>& part_b,
              const std::vector<std::pair<vertex_descriptor, vertex_descriptor>>& v2v, SeamMap seam)
  {
    PolygonMesh& bm = part.pm_;
    // vertex of the part's mesh -> vertex of pm_ (the seam vertices, which the part kept)
    auto b2p = get(CGAL::dynamic_vertex_property_t<vertex_descriptor>(), bm);
    for(vertex_descriptor w : vertices(bm)) put(b2p, w, GTr::null_vertex());
    for(const auto& vv : v2v) // (the part's other vertices of v2v may be gone)
      if(get(seam, vv.first)) put(b2p, vv.second, vv.first);
    for(face_descriptor f : part_b) CGAL::Euler::remove_face(halfedge(f, pm_), pm_);
    for(vertex_descriptor w : vertices(bm))
    {
      if(get(b2p, w) != GTr::null_vertex()) continue;
      const vertex_descriptor v = add_vertex(pm_);
      put(b2p, w, v);
      put(vpm_, v, get(part.vpm_, w));
      put(imp_, v, get(part.imp_, w));
      put(align_, v, get(part.align_, w));
      quadrics_->set(v, (*part.quadrics_)[w]);
      put(vstamp_, v, 0);
      put(vinfo_, v, 0);
    }
    // the faces in the order of a search from the seam, so that each one is added next to
    // those already there
    auto added = get(CGAL::dynamic_face_property_t<bool>(), bm);
    for(face_descriptor f : faces(bm)) put(added, f, false);
    std::vector<face_descriptor> order;
    auto grow_from = [&](face_descriptor s) {
      if(get(added, s)) return;
      put(added, s, true);
      std::size_t i = order.size();
      order.push_back(s);
      for(; i < order.size(); ++i)
        for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(order[i], bm), bm))
        {
          const halfedge_descriptor o = opposite(h, bm);
          if(is_border(o, bm) || get(added, face(o, bm))) continue;
          put(added, face(o, bm), true);
          order.push_back(face(o, bm));
        }
    };
    // from the faces on a seam edge, then from any face left (the components without a seam)
    for(face_descriptor f : faces(bm))
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, bm), bm))
        if(is_border(opposite(h, bm), bm) && part.is_frozen_v(source(h, bm)) && part.is_frozen_v(target(h, bm)))
        { grow_from(f); break; }
    for(face_descriptor f : faces(bm)) grow_from(f);
    std::vector<vertex_descriptor> vs;
    for(face_descriptor f : order)
    {
      vs.clear();
      for(vertex_descriptor w : CGAL::vertices_around_face(halfedge(f, bm), bm)) vs.push_back(get(b2p, w));
      const face_descriptor g = CGAL::Euler::add_face(vs, pm_);
      if(g == GTr::null_face())
        throw std::logic_error("qcoarsen: the second part of the partitioned queue could not be put back");
      // every edge of the new face (a new edge can have the descriptor, hence the value, of a
      // removed one)
      if constexpr(std::is_same<ECM, Dynamic_ECM>::value)
        for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, bm), bm))
        {
          const auto ph = halfedge(get(b2p, source(h, bm)), get(b2p, target(h, bm)), pm_);
          if(ph.second) put(ecm_, edge(ph.first, pm_), bool(get(part.ecm_, edge(h, bm))));
        }
    }
    has_frozen_ = false;
    nfaces_ = 0;
    for(vertex_descriptor v : vertices(pm_)) { set_frozen(v, false); refresh_info(v); }
    for(face_descriptor f : faces(pm_)) { put(fstamp_, f, 0); put(acache_, f, Alignment_cache()); ++nfaces_; }
    for(edge_descriptor e : edges(pm_)) put(estamp_, e, 0);
    const Simplification_report& r = part.report_;
    report_.qe_merges += r.qe_merges;
    report_.qu_merges += r.qu_merges;
    for(std::size_t k = 0; k < report_.refusals.size(); ++k) report_.refusals[k] += r.refusals[k];
    report_.quality_refusals += r.quality_refusals;
    report_.edge_rotations += r.edge_rotations;
    report_.rotation_refusals += r.rotation_refusals;
    report_.rotation_quality_refusals += r.rotation_quality_refusals;
    report_.queue_pops += r.queue_pops;
    report_.stale_pops += r.stale_pops;
    report_.evaluations += r.evaluations;
    report_.requeued += r.requeued;
    heap_.clear();
    compacted_size_ = 0;
    std::vector<face_descriptor> all(faces(pm_).begin(), faces(pm_).end());
    push_candidates(all);
  }

  // the chordal-error guard of the rotations of improve_valences_by_edge_rotations_if(), its
  // floor no higher than max_relative_error
  Rotation_error_guard<GT> chordal_guard() const
  {
    return Rotation_error_guard<GT>(ref_.get(), diag_, (std::min)(Rotation_error_guard<GT>::floor_fraction, s_.max_error));
  }

  // the chordal-error guard and the error bound
  auto rotation_guard()
  {
    const Rotation_error_guard<GT> chordal = chordal_guard();
    return [this, chordal](const auto& plan) { return chordal(plan) && within_bound(plan); };
  }

  // improve_valences_by_edge_rotations_if() with rotation_guard() on its single rotations. With
  // the error bound, the rotations of its chains pass the chordal guard only and each completed
  // chain's net change passes the bound (a chain is refused as a whole): the bound is tested once
  // per chain instead of on every tentative rotation of the search (elephant split at 1/4 with
  // E = 0.01: see the manual, "The error bound of qCoarsen").
  template <typename NamedParameters>
  std::size_t rotate_valences(const NamedParameters& np, bool wide_first = false)
  {
    return improve_valences_by_edge_rotations_if(
        pm_, np, rotation_guard(), wide_first, chordal_guard(),
        [this](const auto& before, const auto& after) { return quads_within_bound(before, after); }, bool(bound_));
  }

  // the error bound on a change given by its quads before and after (see within_bound())
  template <typename QuadRange>
  bool quads_within_bound(const QuadRange& before, const QuadRange& after)
  {
    if(!bound_ || !bound_->active()) return true;
    bound_->set_before(before);
    if(bound_->keeps(after)) return true;
    ++report_.error_bound_refusals;
    return false;
  }

  // The error bound (max_relative_error E, see Erosion_guard): does the planned change keep the
  // input's vertices that were within E d_B of the quads it replaces within E d_B of the new ones,
  // and the samples of the new quads within E d_B of the input? Every change of the mesh passes
  // it, so that the mesh and the input stay within E d_B of each other.
  template <typename Plan>
  bool within_bound(const Plan& plan)
  {
    if(!bound_ || Operators::plan_keeps_bound(*bound_, plan, pm_, vpm_, quads_before_, quads_after_)) return true;
    ++report_.error_bound_refusals;
    return false;
  }

  // ---------------------------------------------------------------- geometry helpers
  bool is_quad(face_descriptor f) const { return Operators::is_quad_face(f, pm_); }
  static Vec to_vec(const Point& p) { return Vec{ { CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) } }; }
  Vec P(vertex_descriptor v) const { return to_vec(get(vpm_, v)); }

  // cached per vertex: valence * 8 + 4 * (frozen) + 2 * (feature vertex) + (border vertex);
  // refreshed for every vertex of the faces around the kept vertices after each operation,
  // which holds every vertex whose valence, border or feature status can have changed. A
  // frozen vertex (only in partitioned_queue()) is not moved, and no operation changes its
  // faces: every candidate with a frozen vertex among those it merges or whose faces it
  // changes is refused.
  void refresh_info(vertex_descriptor v)
  {
    int n = 0;
    bool border = false, feature = false;
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm_))
    {
      ++n;
      if(!border && (is_border(h, pm_) || is_border(opposite(h, pm_), pm_))) border = true;
      if(!feature && get(ecm_, edge(h, pm_))) feature = true;
    }
    put(vinfo_, v, 8 * n + (get(vinfo_, v) & 4) + (feature ? 2 : 0) + (border ? 1 : 0));
  }
  bool is_border_v(vertex_descriptor v) const { return (get(vinfo_, v) & 1) != 0; }
  bool is_feature_v(vertex_descriptor v) const { return (get(vinfo_, v) & 2) != 0; }
  bool is_constrained_v(vertex_descriptor v) const { return (get(vinfo_, v) & 7) != 0; }
  bool is_frozen_v(vertex_descriptor v) const { return (get(vinfo_, v) & 4) != 0; }
  void set_frozen(vertex_descriptor v, bool z) { put(vinfo_, v, (get(vinfo_, v) & ~4) | (z ? 4 : 0)); }

  // QEM position of the merge of u and w (the operators override it for constrained vertices)
  Vec qem_position(vertex_descriptor u, vertex_descriptor w) const
  {
    const Vec pu = P(u), pw = P(w);
    const Quadric q = (*quadrics_)[u] + (*quadrics_)[w];
    Vec x;
    const double len = norm(sub(pu, pw));
    if(q.minimizer(x))
    {
      const Vec m = mul(add(pu, pw), 0.5);
      if(norm(sub(x, m)) <= len) return x;
    }
    return q.best_on_segment(pu, pw);
  }

  // face frame: centroid, unit normal (reference normal of the quad)
  bool face_frame(halfedge_descriptor h, std::array<Vec, 4>& q, Vec& c, Vec& n) const
  {
    halfedge_descriptor k = h;
    for(int i = 0; i < 4; ++i) { q[std::size_t(i)] = P(source(k, pm_)); k = next(k, pm_); }
    c = mul(add(add(q[0], q[1]), add(q[2], q[3])), 0.25);
    n = cross(sub(q[2], q[0]), sub(q[3], q[1]));
    return normalize(n);
  }

  // 4-RoSy average of the corner alignment vectors of the quad in its tangent plane
  bool face_alignment(halfedge_descriptor h, const Vec& n, const Vec& u, Vec& x) const
  {
    const Vec w = cross(n, u);
    double C = 0., S = 0.;
    halfedge_descriptor k = h;
    for(int i = 0; i < 4; ++i, k = next(k, pm_))
    {
      const Vec a = get(align_, source(k, pm_));
      const double au = dot(a, u), aw = dot(a, w);
      const double r = std::sqrt(au * au + aw * aw);
      if(!(r > 1e-12)) continue;
      // r (cos 4t, sin 4t) = (au + i aw)^4 / r^3, without trigonometry
      const double zr = au * au - aw * aw, zi = 2. * au * aw;
      const double r3 = r * r * r;
      C += (zr * zr - zi * zi) / r3;
      S += 2. * zr * zi / r3;
    }
    const double l = std::sqrt(C * C + S * S);
    if(!(l > 1e-12)) return false;
    // a quarter of the angle of (C, S) in (-pi/4, pi/4], by two half-angle steps
    double c = C / l, sn = S / l;
    for(int i = 0; i < 2; ++i)
    {
      const double ch = std::sqrt((std::max)(0., 0.5 * (1. + c)));
      const double sh = std::sqrt((std::max)(0., 0.5 * (1. - c)));
      sn = (sn < 0.) ? -sh : sh;
      c = ch;
    }
    x = add(mul(u, c), mul(w, sn));
    return true;
  }

  // alignment metric of the quad of h (seed 4.3.3), its unit alignment vector and normal
  double quad_alignment(halfedge_descriptor h, Vec& x, bool& has_x, Vec& n) const
  {
    std::array<Vec, 4> q;
    Vec c;
    has_x = false;
    if(!face_frame(h, q, c, n)) return 1.;
    Vec chord[4];
    bool ok[4];
    for(int i = 0; i < 4; ++i)
      ok[i] = tangent_dir(sub(mul(add(q[std::size_t(i)], q[std::size_t((i + 1) % 4)]), 0.5), c), n, chord[i]);
    if(!ok[0]) return 1.;
    has_x = face_alignment(h, n, chord[0], x);
    if(!has_x) return 1.;
    double s = 0.;
    int m = 0;
    for(int i = 0; i < 4; ++i)
      if(ok[i]) { s += align_term(x, true, chord[i]); ++m; }
    return m ? s / m : 1.;
  }

  // quad_alignment() of face(h), cached per face version: a face's corners, and the alignment
  // vectors of its corners, change only in an update that gives it a new version. It is
  // always computed from halfedge(f), so that the cached value does not depend on which
  // candidate asked for it first (rounding would).
  double face_alignment_cached(halfedge_descriptor h, Vec& x, bool& has_x, Vec& n)
  {
    const face_descriptor f = face(h, pm_);
    const std::uint64_t v = get(fver_, f);
    {
      const Alignment_cache& c = get(acache_, f); // a reference for the property maps of Surface_mesh
      if(v != 0 && c.version == v)
      {
        x = c.x;
        has_x = c.has_x;
        n = c.n;
        return c.value;
      }
    }
    Alignment_cache c;
    c.version = v;
    c.value = quad_alignment(halfedge(f, pm_), c.x, c.has_x, c.n);
    put(acache_, f, c);
    x = c.x;
    has_x = c.has_x;
    n = c.n;
    return c.value;
  }

  // The valence counts of a set of (valence, border) pairs that combine() needs: the number of
  // pairs and of ideal ones, and the worst deviation from the ideal valence (the larger valence
  // on a tie). Accumulated pair by pair, so a candidate's cost needs no list.
  struct Valence_set
  {
    int n = 0, n_ideal = 0, worst_dev = -1, worst_val = 0;
    void clear() { n = 0; n_ideal = 0; worst_dev = -1; worst_val = 0; }
    void add(int val, bool border)
    {
      const int id = border ? 3 : 4;
      ++n;
      if(val == id) ++n_ideal;
      const int dev = val > id ? val - id : id - val;
      if(dev > worst_dev || (dev == worst_dev && val > worst_val)) { worst_dev = dev; worst_val = val; }
    }
    // V: the share of ideal valences (1 for an empty set)
    double ratio_ideal() const { return n == 0 ? 1. : double(n_ideal) / double(n); }
    int irregular() const { return n - n_ideal; }
  };

  double combine(const Valence_set& before, const Valence_set& after, double D, double A_before, double A_after) const
  {
    const double Vb = before.ratio_ideal(), Va = after.ratio_ideal();
    const double Va_c = (std::max)(Va, 0.5 / double((std::max)(1, after.n)));
    const double Aa_c = (std::max)(A_after, s_.a);
    const double a = s_.a;
    const double t1 = Vb / Va_c + a, t2 = D + a, t3 = A_before / Aa_c + a;
    double E = t1 * t1 * t2 * t2 * t3 * t3;
    if(s_.irregular_factor != 1.)
    {
      const int k = after.irregular() - before.irregular();
      E *= (k >= -8 && k <= 8) ? irregular_pow_[std::size_t(k + 8)] : std::pow(s_.irregular_factor, double(k));
    }
    if(after.worst_dev > before.worst_dev) E += s_.beta * double(after.worst_val);
    return E;
  }

  // the geometric error factor of the cost, (1 + e / (k d_B))^2, from the mean squared
  // distance e^2 of the merged position to the planes of the merged quadrics
  double error_factor(double mean_squared_distance) const
  {
    const double g = 1. + std::sqrt(mean_squared_distance) / (s_.error_scale * diag_);
    return g * g;
  }

  std::size_t val(vertex_descriptor v) const { return std::size_t(get(vinfo_, v) >> 3); }

  // ---------------------------------------------------------------- candidate costs
  // quMerge of source(h) and target(next(h)); false if obviously invalid
  bool cost_qu(halfedge_descriptor h, double& E)
  {
    Valence_set before_, after_;
    const vertex_descriptor a = source(h, pm_), b = target(h, pm_), c = target(next(h, pm_), pm_),
                            d = target(next(next(h, pm_), pm_), pm_);
    if(has_frozen_ && (is_frozen_v(a) || is_frozen_v(b) || is_frozen_v(c) || is_frozen_v(d))) return false;
    const bool ba = is_border_v(a), bc = is_border_v(c);
    if(ba && bc) return false;
    const bool ca = ba || is_feature_v(a), cc = bc || is_feature_v(c);
    if(ca && cc) return false;
    const int va = int(val(a)), vb = int(val(b)), vc = int(val(c)), vd = int(val(d));
    const bool bb = is_border_v(b), bd = is_border_v(d);
    before_.add(va, ba); before_.add(vb, bb); before_.add(vc, bc); before_.add(vd, bd);
    int ndbl = 0;
    // doublets: interior corner of valence 3; y = its third neighbour
    vertex_descriptor ys[2];
    int nys = 0;
    for(vertex_descriptor x : { b, d })
    {
      const bool bx = (x == b) ? bb : bd;
      const int vx = (x == b) ? vb : vd;
      if(!bx && vx == 3)
      {
        ++ndbl;
        for(halfedge_descriptor k : CGAL::halfedges_around_target(x, pm_))
        {
          const vertex_descriptor y = source(k, pm_);
          if(y != a && y != c) { ys[nys++] = y; break; }
        }
      }
      else
        after_.add(vx - 1, bx);
    }
    if(nys == 2 && ys[0] == ys[1])
    {
      before_.add(int(val(ys[0])), is_border_v(ys[0]));
      after_.add(int(val(ys[0])) - 2, is_border_v(ys[0]));
    }
    else
      for(int i = 0; i < nys; ++i)
      {
        before_.add(int(val(ys[i])), is_border_v(ys[i]));
        after_.add(int(val(ys[i])) - 1, is_border_v(ys[i]));
      }
    after_.add(va + vc - 2 - ndbl, ba || bc);

    // the alignment after the merge is measured from the midpoint (the QEM point is only
    // computed for the operation that is applied)
    Vec pm;
    if(ca) pm = P(a);
    else if(cc) pm = P(c);
    else pm = mul(add(P(a), P(c)), 0.5);
    const double imp = 0.25 * (get(imp_, a) + get(imp_, b) + get(imp_, c) + get(imp_, d));
    const double D = imp * norm(sub(P(a), P(c))) / diag_;
    Vec x, n;
    bool has_x;
    const double Ab = face_alignment_cached(h, x, has_x, n);
    double Aa = 1.;
    if(has_x)
    {
      Vec e1, e2;
      double s = 0.;
      int m = 0;
      if(tangent_dir(sub(P(b), pm), n, e1)) { s += align_term(x, true, e1); ++m; }
      if(tangent_dir(sub(P(d), pm), n, e2)) { s += align_term(x, true, e2); ++m; }
      Aa = m ? s / m : 1.;
    }
    E = combine(before_, after_, D, Ab, Aa);
    if(s_.error_scale > 0.)
    {
      Quadric q = (*quadrics_)[a];
      q += (*quadrics_)[c];
      E *= error_factor(q.mean_squared_distance(pm));
    }
    return std::isfinite(E);
  }

  // The fan of the end x = source(hs) of a qeMerge (the structure of Operators::qe_side(), read
  // without allocation from the cached flags): the one-ring vertices q_j lose their edge to x,
  // the s_j gain one (added to before_/after_). false when the operator refuses this end
  // for its boundary or fan structure.
  bool qe_fan(halfedge_descriptor hs, Valence_set& before_, Valence_set& after_) const
  {
    const vertex_descriptor x = source(hs, pm_);
    const halfedge_descriptor stop = next(opposite(hs, pm_), pm_);
    if(is_border_v(x))
      return val(x) == 3 && is_border(opposite(prev(hs, pm_), pm_), pm_) && is_border(opposite(stop, pm_), pm_);
    if(is_border_v(source(prev(hs, pm_), pm_)) || is_border_v(target(stop, pm_))) return false;
    halfedge_descriptor t = opposite(prev(hs, pm_), pm_); // x -> d, in the first fan face (x, d, p, q1)
    vertex_descriptor last_s = GTr::null_vertex();
    for(std::size_t i = 0;; ++i)
    {
      if(is_border(t, pm_) || i > 4096) return false;
      const halfedge_descriptor t1 = next(t, pm_), t3 = next(next(t1, pm_), pm_);
      if(i > 0)
      {
        // face i = (x, q_i, s_i, q_{i+1}); the last face's n2 is r, not an s
        const vertex_descriptor q = target(t, pm_);
        before_.add(int(val(q)), is_border_v(q));
        after_.add(int(val(q)) - 1, is_border_v(q));
        if(last_s != GTr::null_vertex())
        {
          before_.add(int(val(last_s)), is_border_v(last_s));
          after_.add(int(val(last_s)) + 1, is_border_v(last_s));
        }
        last_s = target(t1, pm_);
      }
      const halfedge_descriptor tn = opposite(t3, pm_);
      if(tn == stop) return i >= 1; // an end of valence 3 is refused by the operator
      t = tn;
    }
  }

  // The position the cost of a qeMerge gives the group {x, y, z} (y the end of the merged edge):
  // where merge_quad_edge() puts a contracted feature path (its middle vertex for three feature
  // vertices, the midpoint for two), otherwise the centroid. (Linear splits to 1/4 and 1/16 of
  // the 10 CAD meshes of bench_qcoarsen_quality with their sharp edges, mean % ideal: the
  // centroid for the contracted paths too 88.31 and 83.38, this 88.48 and 83.59, and also the
  // feature vertex of a group with one, where the operator puts it, 88.56 and 83.23.)
  Vec contracted_position(vertex_descriptor x, vertex_descriptor y, vertex_descriptor z, const Vec& px,
                          const Vec& py, const Vec& pz) const
  {
    Vec p;
    if(feature_path_position(is_feature_v(x), is_feature_v(y), is_feature_v(z), px, py, pz, p)) return p;
    return mul(add(add(py, px), pz), 1. / 3.);
  }

  // the position merge_quad_edge() gives a contracted feature path in the group {x, y, z} (fx, fy,
  // fz: which are feature vertices): the middle vertex y of three, the midpoint of y and the other
  // one of two; false when the feature vertices are no such path
  static bool feature_path_position(bool fx, bool fy, bool fz, const Vec& px, const Vec& py, const Vec& pz, Vec& p)
  {
    if(fx && fy && fz) { p = py; return true; }
    if(fy && (fx != fz)) { p = mul(add(fx ? px : pz, py), 0.5); return true; }
    return false;
  }

  // qeMerge onto edge(h)
  bool cost_qe(halfedge_descriptor h, double& E)
  {
    const halfedge_descriptor h2 = opposite(h, pm_);
    if(is_border(h, pm_) || is_border(h2, pm_)) return false;
    if(!is_quad(face(h2, pm_))) return false;
    // A collapsed edge ((d, a), (a, e), (b, c), (b, g)) may be a feature edge: the operator
    // contracts it when the feature graph stays homeomorphic (merge_quad_edge()), so that the
    // feature curves get coarser with the mesh (fandisk with its sharp edges: the curves of
    // the split kept their 1,444 edges, and at 1/16 the run stopped at 3,849 quads).
    const vertex_descriptor a = source(h, pm_), b = target(h, pm_), c = target(next(h, pm_), pm_),
                            d = target(next(next(h, pm_), pm_), pm_), e = target(next(h2, pm_), pm_),
                            g = target(next(next(h2, pm_), pm_), pm_);
    if(has_frozen_)
      for(vertex_descriptor v : { a, b, c, d, e, g })
        if(is_frozen_v(v)) return false;
    Valence_set before_, after_;
    for(vertex_descriptor v : { a, b, c, d, e, g }) before_.add(int(val(v)), is_border_v(v));
    after_.add(int(val(d)) + int(val(e)) - 3, is_border_v(a));
    after_.add(int(val(c)) + int(val(g)) - 3, is_border_v(b));
    if(!qe_fan(h, before_, after_) || !qe_fan(h2, before_, after_)) return false;
    const Vec pa = P(a), pb = P(b), pc = P(c), pd = P(d), pe = P(e), pg = P(g);
    const Vec ca = contracted_position(d, a, e, pd, pa, pe), cb = contracted_position(c, b, g, pc, pb, pg);
    const double spread_a = (norm(sub(pa, ca)) + norm(sub(pd, ca)) + norm(sub(pe, ca))) / 3.;
    const double spread_b = (norm(sub(pb, cb)) + norm(sub(pc, cb)) + norm(sub(pg, cb))) / 3.;
    double imp = 0.;
    for(vertex_descriptor v : { a, b, c, d, e, g }) imp += get(imp_, v);
    imp /= 6.;
    const double D = imp * 0.5 * (spread_a + spread_b) / diag_;
    double Ab = 0., Aa = 0.;
    for(halfedge_descriptor k : { h, h2 })
    {
      Vec x, n;
      bool has_x;
      Ab += 0.5 * face_alignment_cached(k, x, has_x, n);
      Vec t;
      Aa += 0.5 * ((has_x && tangent_dir(sub(cb, ca), n, t)) ? align_term(x, true, t) : 1.);
    }
    E = combine(before_, after_, D, Ab, Aa);
    if(s_.error_scale > 0.)
    {
      Quadric qa = (*quadrics_)[a], qb = (*quadrics_)[b];
      qa += (*quadrics_)[d];
      qa += (*quadrics_)[e];
      qb += (*quadrics_)[c];
      qb += (*quadrics_)[g];
      E *= error_factor((std::max)(qa.mean_squared_distance(ca), qb.mean_squared_distance(cb)));
    }
    return std::isfinite(E);
  }

  // ---------------------------------------------------------------- queue
  // An entry is stale when one of its faces got a new version after its evaluation.
  bool is_stale(const Entry& e) const { return get(fver_, e.f) != e.vf || (e.qe && get(fver_, e.g) != e.vg); }

  // Every update re-evaluates the candidates of its two-ring and leaves the old entries in the
  // heap, where most of them would stay until the end (bunny00 226k -> 10k: 10.9 million
  // entries pushed, 1.7 million popped). When the heap has grown to twice its size after the
  // last compaction and to more than 8 entries per face (a face has at most 2 quMerge and
  // 4 qeMerge entries, each qeMerge shared by 2 faces), the stale entries are removed and the
  // heap is rebuilt. The live entries are totally ordered (cost, then the unique tie), so they
  // are popped in the same order as without compaction.
  void push(const Entry& e)
  {
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
    if(heap_.size() > 2 * compacted_size_ && heap_.size() > 8 * nfaces_ + 1024)
    {
      heap_.erase(std::remove_if(heap_.begin(), heap_.end(), [this](const Entry& x) { return is_stale(x); }), heap_.end());
      std::make_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
      compacted_size_ = heap_.size();
    }
  }
  Entry pop()
  {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
    const Entry e = heap_.back();
    heap_.pop_back();
    return e;
  }

  std::uint64_t next_tie() { return (std::uint64_t(rng_.get_int(0, 1 << 30)) << 32) | std::uint64_t(++push_count_ & 0xffffffffu); }

  // The candidates of the quads fs: both quMerges of every quad and the qeMerge of every
  // edge shared with another face (each edge once). Evaluating them with tbb::parallel_for
  // (listed first, then queued in list order: the same decisions) gave no speed-up on 2
  // cores (bunny00 to 10k: simplification phase 19.9 s against 19.2 s sequentially, 37 s of
  // CPU): an update has about 140 candidates of about a microsecond each, and the worker
  // threads fall asleep between two updates.
  void push_candidates(const std::vector<face_descriptor>& fs)
  {
    ++update_;
    for(face_descriptor f : fs) put(fver_, f, ++version_);
    for(face_descriptor f : fs)
    {
      const halfedge_descriptor h0 = halfedge(f, pm_);
      if(!is_quad(f)) continue;
      double E;
      for(halfedge_descriptor h : { h0, next(h0, pm_) })
      {
        ++report_.evaluations;
        if(cost_qu(h, E)) push(Entry{ E, next_tie(), get(fver_, f), get(fver_, f), h, f, f, false });
      }
      for(halfedge_descriptor h : CGAL::halfedges_around_face(h0, pm_))
      {
        const edge_descriptor ed = edge(h, pm_);
        if(get(estamp_, ed) == update_) continue;
        put(estamp_, ed, update_);
        if(is_border(opposite(h, pm_), pm_)) continue;
        ++report_.evaluations;
        if(cost_qe(h, E))
        {
          const face_descriptor g = face(opposite(h, pm_), pm_);
          push(Entry{ E, next_tie(), get(fver_, f), get(fver_, g), h, f, g, true });
        }
      }
    }
  }

  // faces around the seeds (stamped, no duplicates), in traversal order
  void faces_around(const std::vector<vertex_descriptor>& seeds, std::vector<face_descriptor>& out)
  {
    ++stamp_;
    out.clear();
    for(vertex_descriptor v : seeds)
      for(halfedge_descriptor k : CGAL::halfedges_around_target(v, pm_))
      {
        if(is_border(k, pm_)) continue;
        const face_descriptor f = face(k, pm_);
        if(get(fstamp_, f) == stamp_) continue;
        put(fstamp_, f, stamp_);
        out.push_back(f);
      }
  }

  void invalidate(const std::vector<face_descriptor>& fs)
  {
    for(face_descriptor f : fs) put(fver_, f, ++version_);
  }

  // candidates of the two-ring of the kept vertices
  void one_ring_vertices(const std::vector<vertex_descriptor>& kept)
  {
    std::vector<face_descriptor>& f1 = buf_f1_;
    faces_around(kept, f1);
    ++vstamp_count_;
    std::vector<vertex_descriptor>& v1 = buf_v1_;
    v1.clear();
    for(face_descriptor f : f1)
      for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(f, pm_), pm_))
      {
        const vertex_descriptor v = target(k, pm_);
        if(get(vstamp_, v) == vstamp_count_) continue;
        put(vstamp_, v, vstamp_count_);
        refresh_info(v);
        v1.push_back(v);
      }
  }

  void update(const std::vector<vertex_descriptor>& kept_in)
  {
    one_ring_vertices(kept_in);
    if(s_.edge_rotations)
    {
      // valence-improving edge rotations on the edges of the one-ring quads (and of the quads
      // they create); the region of the update grows by the vertices they touch
      std::vector<halfedge_descriptor>& work = buf_h_;
      work.clear();
      for(face_descriptor f : buf_f1_)
        for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(f, pm_), pm_)) work.push_back(k);
      std::vector<vertex_descriptor>& kept = buf_kept_;
      kept.assign(kept_in.begin(), kept_in.end());
      const std::size_t n0 = kept.size();
      std::size_t rotations = 0;
      for(std::size_t i = 0; i < work.size() && rotations < 32; ++i)
      {
        const halfedge_descriptor k = work[i];
        if(!try_rotate(k, &kept)) continue;
        ++rotations;
        for(halfedge_descriptor g : { k, opposite(k, pm_) })
          for(halfedge_descriptor t : CGAL::halfedges_around_face(g, pm_))
            if(t != g) work.push_back(t);
      }
      if(kept.size() > n0) one_ring_vertices(kept);
    }
    std::vector<vertex_descriptor>& v1 = buf_v1_;
    for(unsigned int it = 0; it < s_.local_smoothing_iterations; ++it) smooth_local(v1);
    std::vector<face_descriptor>& f2 = buf_f2_;
    faces_around(v1, f2);
    push_candidates(f2);
  }

  // ---------------------------------------------------------------- edge rotations
  // Valence change of the rotation of edge(h) to the diagonal (hex[s], hex[s+3]) of
  // Operators::Edge_rotation_plan (s = 1: counterclockwise), from the cached valences, with
  // the Pareto rule of improve_valences_by_edge_rotations(); gain = 4 * (fewer non-ideal
  // vertices) + (smaller sum of squared deviations).
  bool rotation_gain(halfedge_descriptor h, int s, int& gain) const
  {
    int fewer = 0, closer = 0;
    Operators::rotation_valence_change(
        h, s == 1 ? Rotation_direction::counterclockwise : Rotation_direction::clockwise, pm_,
        [this](vertex_descriptor v) { return val(v); }, [this](vertex_descriptor v) { return is_border_v(v); }, fewer,
        closer);
    if(!Operators::is_valence_improvement(fewer, closer)) return false;
    gain = 4 * fewer + closer;
    return true;
  }

  // applies the better valence-improving rotation of edge(h) if the operator accepts it and
  // it passes the rotations' quality guard (Operators::rotation_quality_acceptable()); the
  // touched vertices are appended to touched
  bool try_rotate(halfedge_descriptor h, std::vector<vertex_descriptor>* touched)
  {
    if(is_border(h, pm_) || is_border(opposite(h, pm_), pm_) || get(ecm_, edge(h, pm_))) return false;
    if(has_frozen_)
      for(halfedge_descriptor g : { h, opposite(h, pm_) })
        for(halfedge_descriptor k : CGAL::halfedges_around_face(g, pm_))
          if(is_frozen_v(target(k, pm_))) return false;
    int g1 = 0, g2 = 0;
    const bool ok1 = rotation_gain(h, 1, g1), ok2 = rotation_gain(h, 2, g2);
    if(!ok1 && !ok2) return false;
    int order[2] = { 1, 2 };
    if(!ok1 || (ok2 && g2 > g1)) { order[0] = 2; order[1] = 1; }
    for(int s : order)
    {
      if(s == 1 ? !ok1 : !ok2) continue;
      Operators::Edge_rotation_plan<PolygonMesh, Point>& plan = rot_plan_;
      auto relax = [this](vertex_descriptor x, Point& c) {
        Vec n;
        if(!vertex_normal(x, n)) return;
        const Vec cv = relax_on_quadric(x, P(x), to_vec(c), n);
        c = Point(cv[0], cv[1], cv[2]);
      };
      const Operation_result r = Operators::check_rotate_quad_edge(
          h, s == 1 ? Rotation_direction::counterclockwise : Rotation_direction::clockwise, pm_, vpm_, ecm_, gt_, plan,
          relax);
      if(!r) { ++report_.rotation_refusals; continue; }
      if(!Operators::rotation_quality_acceptable(plan, pm_, vpm_, ecm_)) { ++report_.rotation_quality_refusals; continue; }
      if(!within_bound(plan)) continue;
      Operators::apply_rotate_quad_edge(plan, pm_, vpm_);
      for(std::size_t i : { std::size_t(0), std::size_t(3), std::size_t(s), std::size_t(s) + 3 }) refresh_info(plan.hex[i]);
      if(touched) touched->insert(touched->end(), plan.hex.begin(), plan.hex.end());
      ++report_.edge_rotations;
      return true;
    }
    return false;
  }

  // rotations over the whole mesh until none applies (at most 8 sweeps)
  void rotate_all()
  {
    std::vector<halfedge_descriptor> hs;
    for(edge_descriptor e : edges(pm_)) hs.push_back(halfedge(e, pm_));
    for(int pass = 0; pass < 8; ++pass)
    {
      std::size_t n = 0;
      for(halfedge_descriptor h : hs) n += try_rotate(h, nullptr) ? 1 : 0;
      if(n == 0) break;
    }
  }

  // The relaxed position of v (now at p, unit normal n) for a target c: c projected to the
  // tangent plane at p, then moved along n to the minimum of the quadric of v on that line,
  // by at most the length of the tangent move (the projection alone shrinks curved parts)
  Vec relax_on_quadric(vertex_descriptor v, const Vec& p, Vec c, const Vec& n) const
  {
    c = sub(c, mul(n, dot(sub(c, p), n)));
    const Quadric& Q = (*quadrics_)[v];
    const Eigen::Vector3d N(n[0], n[1], n[2]), C(c[0], c[1], c[2]);
    const double nAn = N.dot(Q.A() * N);
    if(!(nAn > 0.)) return c;
    double t = -(N.dot(Q.A() * C) + Q.b().dot(N)) / nAn;
    const double lim = norm(sub(c, p));
    t = (std::max)(-lim, (std::min)(lim, t));
    return std::isfinite(t) ? add(c, mul(n, t)) : c;
  }

  // the unit normal at v (the sum of the unit reference normals of its quads); false if none
  bool vertex_normal(vertex_descriptor v, Vec& n) const
  {
    n = Vec{ { 0., 0., 0. } };
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm_))
    {
      if(is_border(h, pm_)) continue;
      std::array<double, 3> rn;
      if(!Operators::quad_reference_normal(Operators::quad_points(face(h, pm_), pm_, vpm_), rn)) return false;
      Vec un{ { rn[0], rn[1], rn[2] } };
      normalize(un);
      n = add(n, un);
    }
    return normalize(n);
  }

  // one Gauss-Seidel pass of the importance-weighted centroidal smoothing of seed 4.3.3.1
  // on the vertices vs, projected to their tangent plane and corrected along the normal by
  // their quadric (relax_on_quadric()); a move is kept only if every incident quad
  // passes the exact corner test of the operators (halved twice otherwise)
  void smooth_local(const std::vector<vertex_descriptor>& vs)
  {
    for(vertex_descriptor v : vs)
    {
      if(is_constrained_v(v)) continue;
      ring_.clear();
      ring_n_.clear();
      Vec c{ { 0., 0., 0. } }, n{ { 0., 0., 0. } };
      double w = 0.;
      bool ok = true;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm_))
      {
        const face_descriptor f = face(h, pm_);
        if(!is_quad(f)) { ok = false; break; }
        const auto q = Operators::quad_points(f, pm_, vpm_);
        std::array<double, 3> rn;
        if(!Operators::quad_reference_normal(q, rn)) { ok = false; break; }
        ring_.push_back(f);
        ring_n_.push_back(rn);
        double a = 0.;
        Vec fc{ { 0., 0., 0. } };
        for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(f, pm_), pm_))
        {
          a += get(imp_, target(k, pm_));
          fc = add(fc, P(target(k, pm_)));
        }
        a *= 0.25;
        c = add(c, mul(fc, 0.25 * a));
        w += a;
        Vec un{ { rn[0], rn[1], rn[2] } };
        normalize(un);
        n = add(n, un);
      }
      if(!ok || !(w > 0.)) continue;
      c = mul(c, 1. / w);
      const Vec p = P(v);
      if(normalize(n)) c = relax_on_quadric(v, p, c, n);
      if(bound_) // the error bound, against the ring before the move
      {
        quads_before_.clear();
        for(face_descriptor f : ring_) quads_before_.push_back(Operators::quad_points(f, pm_, vpm_));
        bound_->set_before(quads_before_);
      }
      for(double step : { 1., 0.5, 0.25 })
      {
        const Vec q = add(p, mul(sub(c, p), step));
        if(q == p) break;
        const Point qp(q[0], q[1], q[2]);
        const Point old = get(vpm_, v);
        put(vpm_, v, qp);
        bool valid = true;
        for(std::size_t i = 0; i < ring_.size() && valid; ++i)
          valid = Operators::is_valid_new_quad(Operators::quad_points(ring_[i], pm_, vpm_), ring_n_[i], gt_);
        if(valid && bound_)
        {
          quads_after_.clear();
          for(face_descriptor f : ring_) quads_after_.push_back(Operators::quad_points(f, pm_, vpm_));
          valid = bound_->keeps(quads_after_);
        }
        if(valid) break;
        put(vpm_, v, old);
      }
    }
  }

  // Quality guard of the quMerge (not in the seed, Operators::diagonal_collapse_quality()):
  // the quads around the merged vertex, and the quad merged from a removed doublet (without
  // it, fandisk at 1/4 kept 374 merges that left a quad below 0.01).
  bool quality_ok(const Operators::Diagonal_collapse_plan<PolygonMesh, Point>& plan) const
  {
    return Operators::diagonal_collapse_quality(plan, pm_, vpm_, &ecm_).acceptable(quality_bound_);
  }

  // The same guard for the qeMerge (Operators::local_rebuild_quality()): the new quads and
  // the outside quads whose corners move. Without it, merges along feature curves leave quads
  // with two consecutive feature edges and a flat corner between them (fandisk at 1/4: 269
  // quads below 0.05).
  template <typename Plan>
  bool qe_quality_ok(const Plan& plan) const
  {
    return Operators::local_rebuild_quality(plan, pm_, vpm_, &ecm_).acceptable(quality_bound_);
  }

  bool check_error(const Vec& p)
  {
    if(!ref_) return true;
    const double d = std::sqrt(ref_->squared_distance(typename GT::Point_3(p[0], p[1], p[2]))) / diag_;
    if(d > s_.max_error) { ++report_.error_bound_refusals; return false; }
    report_.max_vertex_error = (std::max)(report_.max_vertex_error, d);
    return true;
  }

  void refused(bool qe, const Operation_result& r)
  {
    ++report_.refusals[std::size_t(r.status())];
    if(vis_ && !progress_only_) vis_->on_refused(qe ? Coarsening_operation::qe_merge : Coarsening_operation::qu_merge, r.status());
  }

  bool apply_qu(halfedge_descriptor h)
  {
    Operators::Diagonal_collapse_plan<PolygonMesh, Point> plan;
    // placements in this order: QEM, midpoint, either end; the first that the operator accepts
    // is applied if it passes the quality guard (otherwise the candidate is refused: the later
    // placements, tried only against inversions, approximate the surface worse)
    QEM_placement placement{ this, 0 };
    Operation_result r;
    bool accepted = false, quality_refused = false;
    for(int mode = 0; mode <= 3 && !accepted; ++mode)
    {
      placement.mode = mode;
      r = Operators::check_collapse_diagonal(h, pm_, vpm_, ecm_, gt_, placement, plan);
      if(r)
      {
        accepted = quality_ok(plan);
        quality_refused = !accepted;
        break;
      }
      if(r.status() != Operation_status::inversion)
        break;
    }
    if(!accepted)
    {
      if(quality_refused) ++report_.quality_refusals;
      else refused(false, r);
      return false;
    }
    const Vec pos{ { CGAL::to_double(plan.position.x()), CGAL::to_double(plan.position.y()),
                     CGAL::to_double(plan.position.z()) } };
    if(bound_ && (!check_error(pos) || !within_bound(plan))) return false;
    const Quadric q = (*quadrics_)[plan.a] + (*quadrics_)[plan.c];
    const double imp = 0.5 * (get(imp_, plan.a) + get(imp_, plan.c));
    Vec al = get(align_, plan.a);
    if(norm(al) == 0.) al = get(align_, plan.c);
    std::vector<face_descriptor> before;
    faces_around({ plan.a, plan.b, plan.c, plan.d }, before);
    invalidate(before);
    const vertex_descriptor v = Operators::apply_collapse_diagonal(plan, pm_, vpm_, ecm_);
    quadrics_->set(v, q);
    put(imp_, v, imp);
    put(align_, v, al);
    nfaces_ -= std::size_t(1 + (plan.doublet_b ? 1 : 0) + (plan.doublet_d ? 1 : 0));
    ++report_.qu_merges;
    update({ v });
    return true;
  }

  bool apply_qe(halfedge_descriptor h)
  {
    const halfedge_descriptor h2 = opposite(h, pm_);
    const vertex_descriptor a = source(h, pm_), b = target(h, pm_), c = target(next(h, pm_), pm_),
                            d = target(next(next(h, pm_), pm_), pm_), e = target(next(h2, pm_), pm_),
                            g = target(next(next(h2, pm_), pm_), pm_);
    // predicted positions (the operator's placement: a contracted feature path of three goes to
    // its middle vertex y, one of two to the midpoint of its contracted edge, a group with one
    // feature vertex to that vertex, the others to the centroid)
    auto group_pos = [&](vertex_descriptor x, vertex_descriptor y, vertex_descriptor z) {
      Vec p;
      if(feature_path_position(Operators::is_feature_vertex(x, pm_, ecm_), Operators::is_feature_vertex(y, pm_, ecm_),
                               Operators::is_feature_vertex(z, pm_, ecm_), P(x), P(y), P(z), p))
        return p;
      for(vertex_descriptor w : { x, y, z })
        if(Operators::is_feature_vertex(w, pm_, ecm_)) return P(w);
      return mul(add(add(P(x), P(y)), P(z)), 1. / 3.);
    };
    if(bound_ && (!check_error(group_pos(d, a, e)) || !check_error(group_pos(c, b, g))))
      return false;
    const Quadric qa = (*quadrics_)[a] + (*quadrics_)[d] + (*quadrics_)[e];
    const Quadric qb = (*quadrics_)[b] + (*quadrics_)[c] + (*quadrics_)[g];
    const double ia = (get(imp_, a) + get(imp_, d) + get(imp_, e)) / 3.;
    const double ib = (get(imp_, b) + get(imp_, c) + get(imp_, g)) / 3.;
    std::vector<face_descriptor> before;
    faces_around({ a, b, c, d, e, g }, before);
    bool quality_refused = false, bound_refused = false;
    std::size_t removed = 0; // faces removed by the committed plan
    const Operation_result r = Operators::merge_quad_edge_if(
        h, pm_, parameters::vertex_point_map(vpm_).geom_traits(gt_).edge_is_constrained_map(ecm_),
        [this, &removed, &quality_refused, &bound_refused](const auto& plan) {
          quality_refused = !qe_quality_ok(plan);
          bound_refused = !quality_refused && !within_bound(plan);
          removed = plan.region.size() - plan.quads.size();
          return !quality_refused && !bound_refused;
        });
    if(!r)
    {
      if(quality_refused) ++report_.quality_refusals;
      else if(!bound_refused) refused(true, r);
      return false;
    }
    invalidate(before); // the removed faces (their descriptors may be recycled: new faces get new versions below)
    quadrics_->set(a, qa);
    quadrics_->set(b, qb);
    put(imp_, a, ia);
    put(imp_, b, ib);
    // the face count from the plan: the remeshed one-rings can hold quads that touch neither
    // merged vertex (the variants whose triangle wanders), so counting the faces around a and b
    // after the merge is wrong
    nfaces_ -= removed;
    ++report_.qe_merges;
    update({ a, b });
    return true;
  }

  ~Coarsener()
  {
    try { wait_for_reference(); }
    catch(...) {}
  }

  // the reference built on another thread is ready (rethrows what its construction threw)
  void wait_for_reference()
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(ref_pending_)
    {
      ref_pending_ = false;
      ref_task_.wait();
    }
#endif
  }

  bool has_finite_points() const
  {
    std::size_t n = 0;
    for(vertex_descriptor v : vertices(pm_))
    {
      const Vec p = P(v);
      if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return false;
      ++n;
    }
    return n > 0;
  }

  static double seconds_since(std::chrono::steady_clock::time_point t)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }

private:
  PolygonMesh& pm_;
  VPM vpm_;
  GT gt_;
  ECM ecm_;
  Visitor* vis_; // null for the second part of partitioned_queue()
  Settings s_;
  CGAL::Random rng_;
  VDouble imp_;
  VVec align_;
  VStamp vstamp_;
  VInt vinfo_;
  FStamp fver_, fstamp_;
  FAlign acache_;
  EStamp estamp_;
  std::unique_ptr<Quad_quadrics<PolygonMesh>> quadrics_;
  std::unique_ptr<Reference_surface<GT>> ref_;
  std::unique_ptr<Erosion_guard<GT>> bound_;                   // the error bound (finite max_relative_error only)
  std::vector<std::array<Point, 4>> quads_before_, quads_after_; // within_bound()'s buffers
#ifdef CGAL_LINKED_WITH_TBB
  tbb::task_group ref_task_; // builds ref_ (see init_attributes())
#endif
  bool ref_pending_ = false;
  bool has_frozen_ = false; // some vertices are frozen (partitioned_queue())
  std::atomic<bool>* cancel_ = nullptr; // set by the first part's thread to cancel the second part
  bool progress_only_ = false; // the second part run after the first one: on_progress() only
  std::size_t progress_offset_ = 0; // faces removed before this engine's queue (by the first part)
  std::vector<Entry> heap_; // a binary min-heap (std::push_heap / std::pop_heap with std::greater)
  std::size_t compacted_size_ = 0; // heap size after the last compaction
  bool parallel_ = false; // build the reference of the final smoothing on another thread (TBB)
  std::vector<face_descriptor> ring_, buf_f1_, buf_f2_;
  std::vector<vertex_descriptor> buf_v1_, buf_kept_;
  std::vector<halfedge_descriptor> buf_h_;
  Operators::Edge_rotation_plan<PolygonMesh, Point> rot_plan_;
  std::vector<std::array<double, 3>> ring_n_;
  Vec bbox_lo_{ { 0., 0., 0. } }, bbox_hi_{ { 0., 0., 0. } }; // the input's bounding box
  double diag_ = 1.; // its diagonal
  static constexpr double quality_bound_ = Operators::default_quality_bound;
  std::array<double, 17> irregular_pow_; // irregular_factor^k for k = -8..8
  std::size_t nfaces_ = 0;
  std::uint64_t version_ = 0, stamp_ = 0, update_ = 0, vstamp_count_ = 0, push_count_ = 0;
  Simplification_report report_;
  std::chrono::steady_clock::time_point t0_;
};

} // namespace qCoarsen
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_QCOARSEN_COARSENER_H
