// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_SIMPLIFY_QUAD_MESH_H
#define CGAL_QUAD_MESH_PROCESSING_SIMPLIFY_QUAD_MESH_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/Quad_quadrics.h>
#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/improve_valences.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/collapse_polychord.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/simplification_parameters.h>
#include <CGAL/Quad_mesh_processing/improve_quad_shapes.h>
#include <CGAL/Quad_mesh_processing/smooth_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>
#include <CGAL/Quad_mesh_processing/internal/spatially_sorted_copy.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/quality_guard.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <tuple>
#include <vector>
#ifdef CGAL_QMP_CHECK_QMS_CACHE
#include <iostream>
#endif

namespace CGAL {
namespace Quad_mesh_processing {

namespace internal_np {
using namespace CGAL::internal_np;
enum alpha_q_t { alpha_q };
enum alpha_d_t { alpha_d };
enum alpha_v_t { alpha_v };
enum feature_quality_guard_t { feature_quality_guard };
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;
#define CGAL_QMP_QMS_PARAM(NAME, TYPE) CGAL_QMP_NAMED_PARAMETER(NAME)

/// \ingroup PkgQuadMeshProcessingRef
/// weight `alpha_q` of the geometric (QEM) term of the QMS priority. Default 0.05.
CGAL_QMP_QMS_PARAM(alpha_q, double)
/// \ingroup PkgQuadMeshProcessingRef
/// weight `alpha_d` of the edge-length term of the QMS priority. Default 0.05.
CGAL_QMP_QMS_PARAM(alpha_d, double)
/// \ingroup PkgQuadMeshProcessingRef
/// weight `alpha_v` of the valence term of the QMS priority. Default 0.9.
CGAL_QMP_QMS_PARAM(alpha_v, double)
/// \ingroup PkgQuadMeshProcessingRef
/// whether QMS applies its quality guard to the deletions that touch a feature curve or the
/// border (`bool`, see `simplify_quad_mesh()`). Default `false`; `remesh_by_simplification()`
/// turns it on after its isotropic pre-remeshing.
CGAL_QMP_QMS_PARAM(feature_quality_guard, bool)
#undef CGAL_QMP_QMS_PARAM
} // namespace parameters

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * What `simplify_quad_mesh()` did.
 */
struct Quad_simplification_report
{
  std::size_t initial_faces = 0, final_faces = 0;
  std::size_t polychord_collapses = 0;   ///< applied polychord collapses
  std::size_t diagonal_collapses = 0;    ///< applied quad vertex merges
  std::size_t polychord_rounds = 0, quad_rounds = 0; ///< passes of the two states of figure 4.8
  std::map<Operation_status, std::size_t> refusals; ///< refused candidates by reason (the operators' validity tests)
  std::size_t quality_refusals = 0;      ///< valid candidates refused by the quality guard
  std::size_t error_bound_refusals = 0;  ///< valid candidates and rotations refused by the error bound (`max_relative_error`)
  bool quality_guard_released = false;   ///< the guard alone stopped the simplification above the target, and was switched off
  std::size_t smoothing_moves = 0;       ///< accepted vertex moves of the a-posteriori smoothing
  std::size_t shape_moves = 0;           ///< vertex moves of `improve_quad_shapes()` after the smoothing
  std::size_t edge_rotations = 0;        ///< rotations applied by `improve_valences_by_edge_rotations()` (named parameter `edge_rotations`)
  bool cancelled = false;                ///< the visitor stopped the simplification
  double seconds = 0.;                   ///< wall-clock time of the whole call
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The default visitor of `simplify_quad_mesh()`: every hook does nothing and
 * `on_progress()` returns `true`. Derive from it and pass an instance with
 * `CGAL::parameters::visitor()`; returning `false` from `on_progress()`
 * cancels the simplification, which stops after the current deletion and
 * leaves a valid mesh (smoothing is skipped).
 */
struct Quad_simplification_visitor_base
{
  /// called once, before the first deletion.
  void on_started(std::size_t /*faces*/) {}
  /// called after every applied deletion with the current number of faces; return `false` to cancel.
  bool on_progress(std::size_t /*faces*/, std::size_t /*target*/) { return true; }
  /// called once at the end.
  void on_finished(const Quad_simplification_report&) {}
};

namespace internal {
namespace QMS {

template <typename PolygonMesh>
std::size_t face_count(const PolygonMesh& pm) { return static_cast<std::size_t>(num_faces(pm)); }

// who refused a candidate deletion: the operator's validity tests (or nobody yet), the quality
// guard, or the error bound
enum class Refusal { by_operator, by_quality_guard, by_error_bound };
template <typename P>
std::size_t face_count(const CGAL::Surface_mesh<P>& sm) { return sm.number_of_faces(); }

inline double ideal_valence(bool boundary) { return boundary ? 3. : 4.; }

// sigma(x) = 1 - exp(-x) for x >= 0, -(1 - exp(x)) for x < 0: the seed's scaling, made odd
// so that deteriorations are penalized as much as improvements are rewarded.
inline double scaled(double x) { return x >= 0. ? 1. - std::exp(-x) : -(1. - std::exp(x)); }

template <typename PolygonMesh, typename VPM>
std::array<double, 3> point(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const VPM& vpm)
{
  const auto p = get(vpm, v);
  return { CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) };
}

inline std::array<double, 3> mid(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
}
inline double dist(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Distances to the ideal valence of two merging vertices (du, dw) and of the merged one (dm).
struct Merged_pair
{
  double du, dw, dm;
  // the merged vertex is farther from the ideal valence than both members
  bool deteriorates() const { return dm > (std::max)(du, dw); }
};

// Valence improvement of one merged vertex group: sum over its members of the change of
// the distance to the ideal valence (positive: better), with the seed's worst case.
struct Valence_term
{
  double worst = 0., sum = 0.;
  std::size_t groups = 0;
  void add_group(std::initializer_list<double> changes)
  {
    double s = 0.;
    for(double c : changes) { s += c; if(std::fabs(c) > std::fabs(worst) || (std::fabs(c) == std::fabs(worst) && c < worst)) worst = c; }
    if(changes.size() != 0) sum += s / double(changes.size());
    ++groups;
  }
  // max_i max_j beta (..) + 1/M sum_i 1/N_i sum_j beta (..), with signed changes
  double value() const { return worst + (groups ? sum / double(groups) : 0.); }
};

// The faces incident to the vertices of the given faces: every face that a polychord
// collapse or a quad vertex merge of these faces (with the doublet removals it
// triggers at their corners) can delete or modify.
// `out` is cleared first and may hold a face more than once.
template <typename PolygonMesh, typename FaceRange>
void faces_around(const FaceRange& fs, const PolygonMesh& pm,
                  std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor>& out)
{
  out.clear();
  for(auto f : fs)
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
      for(auto g : CGAL::halfedges_around_target(h, pm))
        if(!is_border(g, pm)) out.push_back(face(g, pm));
}

// What the priorities read of a vertex, cached between two operations: its valence and
// whether it is on the border (as 2 valence + border flag, -1 when unknown), and its
// memoryless quadric (local_vertex_quadric()).
struct Cached_quadric
{
  Quadric quadric;
  bool known = false;
};

// 2 valence(v) + (v is on the border), in one turn around `v` (the values of
// internal::vertex_valence() and internal::is_boundary_vertex()).
template <typename PolygonMesh>
std::int32_t valence_and_border(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pm)
{
  std::int32_t d = 0;
  bool boundary = false;
  if(halfedge(v, pm) != boost::graph_traits<PolygonMesh>::null_halfedge())
    for(auto hh : CGAL::halfedges_around_target(halfedge(v, pm), pm))
    {
      ++d;
      if(!boundary && (is_border(hh, pm) || is_border(opposite(hh, pm), pm))) boundary = true;
    }
  return 2 * d + (boundary ? 1 : 0);
}

// The queue of the quad state: a binary heap of (-score, face id, diagonal) with lazy
// deletion. An entry is live while it equals the queued score of its diagonal
// (`scores[id][k]`, NaN when none is queued); the live entries leave in increasing
// lexicographic order, the order of a std::set of them, ties included.
class Merge_queue
{
public:
  typedef std::tuple<double, std::size_t, int> Entry;
  explicit Merge_queue(const std::vector<std::array<double, 2>>& scores) : scores_(&scores) {}
  void push(const Entry& e)
  {
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
    ++live_;
  }
  // a queued entry was dropped (its score set to NaN or replaced)
  void dropped() { --live_; }
  bool empty() const { return live_ == 0; }
  // removes and returns the smallest live entry; the queue must not be empty
  Entry pop()
  {
    for(;;)
    {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
      const Entry e = heap_.back();
      heap_.pop_back();
      if(is_live(e)) { --live_; return e; }
    }
  }
  // drops the dead entries when they are the majority (the live ones keep their order)
  void compact()
  {
    if(heap_.size() < 1024 || heap_.size() < 4 * live_) return;
    heap_.erase(std::remove_if(heap_.begin(), heap_.end(), [this](const Entry& e) { return !is_live(e); }), heap_.end());
    std::make_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
  }
private:
  bool is_live(const Entry& e) const { return (*scores_)[std::get<1>(e)][std::get<2>(e)] == std::get<0>(e); }
  const std::vector<std::array<double, 2>>* scores_;
  std::vector<Entry> heap_;
  std::size_t live_ = 0;
};

// Operator visitor that records the changed vertices.
template <typename VertexDescriptor>
struct Changed_vertex_collector
{
  std::vector<VertexDescriptor>* out;
  void on_changed_vertex(VertexDescriptor v) const { out->push_back(v); }
};

} // namespace QMS
} // namespace internal

namespace internal {
namespace QMS {

// simplify_quad_mesh() in place
template <typename PolygonMesh, typename NamedParameters>
Quad_simplification_report simplify_in_place(PolygonMesh& pmesh, const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename GetGeomTraits<PolygonMesh, NamedParameters>::type Traits;
  typedef typename Traits::Point_3 Point_3;

  const auto t0 = std::chrono::steady_clock::now();

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(CGAL::vertex_point, pmesh));
  typedef CGAL::Static_boolean_property_map<typename GTr::edge_descriptor, false> No_ecm;
  auto ecm = choose_parameter<No_ecm>(get_parameter(np, internal_np::edge_is_constrained));
  const std::size_t target_faces = choose_parameter(get_parameter(np, internal_np::target_face_count), std::size_t(0));
  const double max_err = choose_parameter(get_parameter(np, internal_np::max_relative_error), std::numeric_limits<double>::infinity());
  if(!(max_err >= 0.))
    throw Bad_input_error(Bad_input_error::OTHER, "simplify_quad_mesh: max_relative_error must be a number >= 0");
  const double aq = choose_parameter(get_parameter(np, internal_np::alpha_q), 0.05);
  const double ad = choose_parameter(get_parameter(np, internal_np::alpha_d), 0.05);
  const double av = choose_parameter(get_parameter(np, internal_np::alpha_v), 0.9);
  const bool use_guard = choose_parameter(get_parameter(np, internal_np::feature_quality_guard), false);
  const unsigned int smoothing = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 5u);
  const bool rotations = choose_parameter(get_parameter(np, internal_np::edge_rotations), true);
  Quad_simplification_visitor_base default_visitor;
  auto visitor = choose_parameter(get_parameter(np, internal_np::visitor), default_visitor);

  Quad_simplification_report report;
  report.initial_faces = face_count(pmesh);

  // the input, for the error bound and the final smoothing
  const Reference_surface<Traits> reference(pmesh, parameters::vertex_point_map(vpm).edge_is_constrained_map(ecm));
  const double diag = reference.bbox_diagonal();
  double mean_edge = 0.;
  {
    std::size_t n = 0;
    for(auto e : edges(pmesh)) { mean_edge += dist(point<PolygonMesh>(source(e, pmesh), vpm), point<PolygonMesh>(target(e, pmesh), vpm)); ++n; }
    mean_edge = n ? mean_edge / double(n) : 1.;
    if(!(mean_edge > 0.)) mean_edge = 1.;
  }
  const double L2 = mean_edge * mean_edge;
  auto too_far = [&](const std::array<double, 3>& p) {
    if(!std::isfinite(max_err)) return false;
    return std::sqrt(reference.squared_distance(Point_3(p[0], p[1], p[2]))) > max_err * diag;
  };
  // Valences, border flags and memoryless quadrics are read many times between two
  // operations (by every polychord and quad through a vertex): they are cached, and the
  // entries of the vertices whose one-ring an applied operation may have changed are
  // invalidated (invalidate()), so that every read gives the value of the current mesh.
  internal::Descriptor_map<vertex_descriptor, std::int32_t> vvalence(-1);
  internal::Descriptor_map<vertex_descriptor, Cached_quadric> vquadric;
  auto cached_valence = [&](vertex_descriptor v) {
    std::int32_t& c = vvalence[v];
    if(c < 0) c = valence_and_border(v, pmesh);
#ifdef CGAL_QMP_CHECK_QMS_CACHE
    else if(c != 2 * std::int32_t(internal::vertex_valence(v, pmesh)) + (internal::is_boundary_vertex(v, pmesh) ? 1 : 0))
    {
      std::cerr << "simplify_quad_mesh: stale valence cache" << std::endl;
      std::abort();
    }
#endif
    return c;
  };
  auto is_boundary = [&](vertex_descriptor v) { return (cached_valence(v) & 1) != 0; };
  auto valence = [&](vertex_descriptor v) { return double(cached_valence(v) >> 1); };
  auto quadric = [&](vertex_descriptor v) -> const Quadric& {
    Cached_quadric& c = vquadric[v];
    if(!c.known)
    {
      c.quadric = local_vertex_quadric(v, pmesh, vpm);
      c.known = true;
    }
#ifdef CGAL_QMP_CHECK_QMS_CACHE
    else
    {
      const Quadric q = local_vertex_quadric(v, pmesh, vpm);
      if(q.A() != c.quadric.A() || q.b() != c.quadric.b() || q.c() != c.quadric.c())
      {
        std::cerr << "simplify_quad_mesh: stale quadric cache" << std::endl;
        std::abort();
      }
    }
#endif
    return c.quadric;
  };
  // The vertices whose cache entries an operation may invalidate are gathered before it is
  // applied (`stale`: the vertices of the faces it may delete or modify, see faces_around())
  // and after (`changed`: the vertices the operator reports, those of the faces around the
  // vertices it created or rewired).
  std::vector<vertex_descriptor> stale, changed;
  auto gather_stale = [&](const std::vector<face_descriptor>& region) {
    stale.clear();
    for(face_descriptor g : region)
      for(auto x : CGAL::halfedges_around_face(halfedge(g, pmesh), pmesh)) stale.push_back(target(x, pmesh));
  };
  auto invalidate = [&]() {
    for(const std::vector<vertex_descriptor>* vs : { &stale, &changed })
      for(vertex_descriptor v : *vs)
      {
        vvalence.set(v, -1);
        vquadric[v].known = false;
      }
  };
  auto qem = [&](vertex_descriptor u, vertex_descriptor w, const std::array<double, 3>& m) {
    Quadric q = quadric(u); // a copy: reading w's entry may move the cache
    q += quadric(w);
    return q.mean_squared_distance(m);
  };
  // Distances to the ideal valence of two vertices u, w and of the vertex they merge into,
  // which loses `lost` edges besides the one joining u and w.
  auto merged_pair = [&](vertex_descriptor u, vertex_descriptor w, double lost) {
    const double vu = valence(u), vw = valence(w);
    const bool bu = is_boundary(u), bw = is_boundary(w);
    return Merged_pair{ std::fabs(vu - ideal_valence(bu)), std::fabs(vw - ideal_valence(bw)),
                        std::fabs(vu + vw - 2. - lost - ideal_valence(bu || bw)) };
  };
  // The merge of the ends of an edge crossed by a polychord collapse: the merged vertex
  // also loses the edges of the two collapsed quads (one at the border).
  auto crossed_edge_merge = [&](halfedge_descriptor h) {
    return merged_pair(source(h, pmesh), target(h, pmesh), is_border(edge(h, pmesh), pmesh) ? 1. : 2.);
  };
  // polychord collapses pinned to feature vertices relax their free groups before refusing for inversion
  auto op_np = parameters::vertex_point_map(vpm).edge_is_constrained_map(ecm).geom_traits(
      choose_parameter<Traits>(get_parameter(np, internal_np::geom_traits))).number_of_relaxation_steps(3u);

  visitor.on_started(report.initial_faces);
  auto reached = [&]() { return target_faces > 0 && face_count(pmesh) <= target_faces; };
  bool stop = reached();

  // Score of a polychord collapse; false if it is not acceptable (a merged vertex
  // farther from its ideal valence than all of its members, or too far from the input).
  auto score_polychord = [&](const Polychord<PolygonMesh>& p, double& score) {
    if(p.is_self_intersecting) return false;
    if(target_faces > 0 && face_count(pmesh) < target_faces + p.faces.size()) return false;
    // valences first (cheap, and most polychords fail there), then the geometric terms
    Valence_term ev;
    for(const halfedge_descriptor h : p.halfedges)
    {
      const Merged_pair mp = crossed_edge_merge(h);
      if(mp.deteriorates()) return false;
      ev.add_group({ mp.du - mp.dm, mp.dw - mp.dm });
    }
    double eq = 0., ed = 0.;
    for(const halfedge_descriptor h : p.halfedges)
    {
      const vertex_descriptor u = source(h, pmesh), w = target(h, pmesh);
      const auto pu = point<PolygonMesh>(u, vpm), pw = point<PolygonMesh>(w, vpm);
      const auto m = mid(pu, pw);
      if(too_far(m)) return false;
      eq = (std::max)(eq, qem(u, w, m) / L2);
      ed = (std::max)(ed, dist(pu, pw) / mean_edge);
    }
    score = av * scaled(ev.value()) + aq * std::exp(-eq) + ad * std::exp(-ed);
    return true;
  };

  // Walks the polychord through edge(e) in both directions and returns true as soon as a
  // crossed edge would merge into a vertex farther from its ideal valence than both of its
  // ends (then score_polychord() would reject it too); the visited edges get the stamp
  // `walk` (see the gathering of the local polychords below). Most polychords of an irregular
  // mesh fail after a few steps, so this avoids tracing them in full. An edge stamped by an
  // earlier walk of the same gathering (a stamp in [first_walk, walk)) is on a polychord
  // already found to deteriorate (the walks that do not deteriorate stamp their whole
  // polychord, through which no later walk can pass), so the walk stops there.
  auto deteriorates_early = [&](halfedge_descriptor e, auto& stamps, std::size_t first_walk, std::size_t walk) {
    auto bad = [&](halfedge_descriptor h) { return crossed_edge_merge(h).deteriorates(); };
    const std::size_t limit = static_cast<std::size_t>(num_halfedges(pmesh));
    for(halfedge_descriptor start : { e, opposite(e, pmesh) })
    {
      halfedge_descriptor h = start;
      for(std::size_t step = 0; step < limit; ++step)
      {
        std::size_t& stamp = stamps[edge(h, pmesh)];
        if(stamp >= first_walk && stamp != walk) return true;
        stamp = walk;
        if(bad(h)) return true;
        if(is_border(h, pmesh)) break;
        h = opposite(next(next(h, pmesh), pmesh), pmesh);
        if(h == start || h == opposite(start, pmesh)) return false; // closed: all edges seen
      }
    }
    return false;
  };

  // Score of the quad vertex merge of the diagonal from source(h) in face(h): the seed's
  // E_v(q) (the merged pair and the two other corners, which lose an edge), E_q, E_d.
  auto score_merge = [&](halfedge_descriptor h, double& score, double& valence_term) {
    const vertex_descriptor a = source(h, pmesh), b = target(h, pmesh), c = target(next(h, pmesh), pmesh),
                            d = target(next(next(h, pmesh), pmesh), pmesh);
    const Merged_pair ac = merged_pair(a, c, 0.);
    // the two other corners lose one edge each
    auto loss = [&](vertex_descriptor x) {
      const double vx = valence(x), ix = ideal_valence(is_boundary(x));
      return std::fabs(vx - ix) - std::fabs(vx - 1. - ix);
    };
    Valence_term ev;
    ev.add_group({ ac.du - ac.dm, ac.dw - ac.dm });
    ev.add_group({ loss(b) });
    ev.add_group({ loss(d) });
    const auto pa = point<PolygonMesh>(a, vpm), pc = point<PolygonMesh>(c, vpm);
    const auto m = mid(pa, pc);
    if(too_far(m)) return false;
    const double eq = qem(a, c, m) / L2, ed = dist(pa, pc) / mean_edge;
    valence_term = ev.value();
    score = av * scaled(valence_term) + aq * std::exp(-eq) + ad * std::exp(-ed);
    return true;
  };

  // The quality guard, as acceptance tests of the operators' validated plans, for the deletions
  // that touch a feature curve or the border (the flag tells a refusal by the guard from one by
  // the operator's own tests); switched off if it alone stops the simplification above the target.
  bool guard_on = use_guard;
  // The error bound (max_relative_error E): every change of the mesh keeps the input's vertices
  // that were within E d_B of the changed quads within E d_B of the new ones, and the samples of
  // the new quads within E d_B of the input (see Erosion_guard), so that the whole run keeps the
  // two within E d_B of each other. The flag tells a refusal by the bound from one by the guard.
  typedef typename boost::property_traits<decltype(vpm)>::value_type Mesh_point;
  auto error_bound = internal::Erosion_guard<Traits>::relative(&reference, 0., max_err);
  std::vector<std::array<Mesh_point, 4>> quads_before, quads_after;
  auto within_bound = [&](const auto& plan) {
    return internal::Operators::plan_keeps_bound(error_bound, plan, pmesh, vpm, quads_before, quads_after);
  };
  auto guard = [&](Refusal& refused) {
    return [&, why = &refused](const auto& plan) {
      if(guard_on && internal::Operators::touches_constraints(plan, pmesh, ecm) &&
         !internal::Operators::plan_quality(plan, pmesh, vpm).acceptable())
        *why = Refusal::by_quality_guard;
      else if(!within_bound(plan))
        *why = Refusal::by_error_bound;
      return *why == Refusal::by_operator;
    };
  };
  auto count_refusal = [&](const Operation_result& r, Refusal why) {
    if(why == Refusal::by_quality_guard) ++report.quality_refusals;
    else if(why == Refusal::by_error_bound) ++report.error_bound_refusals;
    else ++report.refusals[r.status()];
  };

  // Collects the vertices of the region an operator changed.
  Changed_vertex_collector<vertex_descriptor> collector{ &changed };
  auto op_cnp = op_np.visitor(collector);

  // Stamps instead of sets of descriptors: a face is in the set `touched` of the current pass
  // of the polychord state iff its stamp is the pass number; an edge was walked or traced in
  // the current gathering of local polychords iff its stamp is at least the number of the
  // gathering's first walk.
  internal::Descriptor_map<face_descriptor, std::size_t> touched_stamp(0);
  internal::Descriptor_map<typename GTr::edge_descriptor, std::size_t> crossed_stamp(0);
  std::size_t pass = 0, walk = 0;
  std::vector<face_descriptor> region;

  while(!stop)
  {
    // ---------------------------------------------------------------- polychord state
    ++report.polychord_rounds;
    std::vector<Polychord<PolygonMesh>> pcs;
    polychords(pmesh, std::back_inserter(pcs));
    std::vector<std::pair<double, std::size_t>> order;
    for(std::size_t i = 0; i < pcs.size(); ++i)
    {
      double score;
      if(score_polychord(pcs[i], score)) order.emplace_back(-score, i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const std::pair<double, std::size_t>& a, const std::pair<double, std::size_t>& b) { return a.first < b.first; });
    ++pass;
    std::size_t applied = 0;
    for(const auto& o : order)
    {
      const Polychord<PolygonMesh>& p = pcs[o.second];
      bool clean = true;
      for(face_descriptor f : p.faces) if(touched_stamp.get(f) == pass) { clean = false; break; }
      if(!clean) continue;
      if(target_faces > 0 && face_count(pmesh) < target_faces + p.faces.size()) continue;
      faces_around(p.faces, pmesh, region);
      gather_stale(region);
      changed.clear();
      Refusal why = Refusal::by_operator;
      const Operation_result r = internal::Operators::collapse_polychord_if(p.halfedges.front(), pmesh, op_cnp, guard(why));
      if(!r) { count_refusal(r, why); continue; }
      invalidate();
      for(face_descriptor g : region) touched_stamp.set(g, pass);
      ++applied;
      ++report.polychord_collapses;
      if(!visitor.on_progress(face_count(pmesh), target_faces)) { report.cancelled = true; stop = true; break; }
      if(reached()) { stop = true; break; }
    }
    if(stop) break;
    if(applied > 0) continue;

    // --------------------------------------------------------------------- quad state
    // One mutable queue of quad vertex merges (both diagonals of every quad). After each
    // merge, the candidates of the changed region are scored again, and when the merge
    // did not improve the valences, the polychords through the changed region are
    // inspected (figure 4.8, transitions c, d and b): the best acceptable one is
    // collapsed and the algorithm goes back to the polychord state.
    ++report.quad_rounds;
    typedef Merge_queue::Entry Entry; // (-score, face id, diagonal)
    // face id + 1 of the faces with queued candidates (0: none); ids are given in the order
    // in which the faces are first queued, and a face gets a new one when it is queued again
    // after an operation that may have modified it
    internal::Descriptor_map<face_descriptor, std::size_t> face_id(0);
    std::vector<face_descriptor> id_face;
    std::vector<std::array<double, 2>> id_score; // queued -score per diagonal (NaN: none)
    std::vector<std::array<double, 2>> id_valence;
    Merge_queue queue(id_score);
    const double none = std::numeric_limits<double>::quiet_NaN();
    auto unqueue = [&](std::size_t id) {
      for(int k = 0; k < 2; ++k)
        if(!std::isnan(id_score[id][k])) { queue.dropped(); id_score[id][k] = none; }
    };
    auto enqueue = [&](face_descriptor f) {
      std::size_t id = face_id.get(f);
      if(id == 0)
      {
        id = id_face.size();
        face_id.set(f, id + 1);
        id_face.push_back(f);
        id_score.push_back({ { none, none } });
        id_valence.push_back({ { 0., 0. } });
      }
      else { --id; unqueue(id); }
      const halfedge_descriptor h0 = halfedge(f, pmesh);
      int k = 0;
      for(halfedge_descriptor h : { h0, next(h0, pmesh) })
      {
        double sc, vt;
        // (a NaN score, which no order can rank, is not queued)
        if(score_merge(h, sc, vt) && !std::isnan(sc))
        {
          id_score[id][k] = -sc;
          id_valence[id][k] = vt;
          queue.push(Entry(-sc, id, k));
        }
        ++k;
      }
    };
    // drops the candidates of faces that an operation may delete or modify
    auto forget = [&](const std::vector<face_descriptor>& faces_of_region) {
      for(face_descriptor g : faces_of_region)
      {
        const std::size_t id = face_id.get(g);
        if(id == 0) continue;
        unqueue(id - 1);
        face_id.set(g, 0);
      }
    };
    // the faces around the vertices the last operation changed; they are scored in this
    // set's order, which gives the queue ids of new faces (ties) and the order of the local
    // polychords, so it must not depend on addresses
    auto around_changed = [&](internal::Descriptor_set<face_descriptor>& out) {
      for(vertex_descriptor v : changed)
        for(auto g : CGAL::halfedges_around_target(v, pmesh))
          if(!is_border(g, pmesh)) out.insert(face(g, pmesh));
    };
    for(face_descriptor f : faces(pmesh)) enqueue(f);

    std::size_t merged = 0;
    while(!queue.empty() && !stop)
    {
      const Entry top = queue.pop();
      const std::size_t id = std::get<1>(top);
      const int k = std::get<2>(top);
      id_score[id][k] = none;
      const face_descriptor f = id_face[id];
      const halfedge_descriptor h = k == 0 ? halfedge(f, pmesh) : next(halfedge(f, pmesh), pmesh);
      const bool improving = id_valence[id][k] > 0.;
      // every face a merge (with its doublet removals) can delete or modify; their
      // descriptors leave the queue before the mesh changes, dead ones are never used again
      faces_around(std::array<face_descriptor, 1>{ { f } }, pmesh, region);
      gather_stale(region);
      changed.clear();
      Refusal why = Refusal::by_operator;
      const Operation_result r = internal::Operators::collapse_diagonal_if(h, pmesh, op_cnp, guard(why));
      if(!r) { count_refusal(r, why); continue; }
      invalidate();
      ++merged;
      ++report.diagonal_collapses;
      forget(region);
      if(!visitor.on_progress(face_count(pmesh), target_faces)) { report.cancelled = true; stop = true; break; }
      if(reached()) { stop = true; break; }
      internal::Descriptor_set<face_descriptor> rescore;
      around_changed(rescore);
      for(face_descriptor g : rescore) enqueue(g);
      queue.compact();
      if(improving) continue;
      // The polychords through the changed region are the only ones whose acceptance the
      // merge can have changed: collapse the best acceptable one, and repeat around it.
      while(!stop)
      {
        std::vector<std::pair<double, Polychord<PolygonMesh>>> local;
        // the edges walked or traced in this gathering are those with a stamp >= first_walk
        const std::size_t first_walk = walk + 1;
        auto seen = [&](halfedge_descriptor x) { return crossed_stamp.get(edge(x, pmesh)) >= first_walk; };
        for(face_descriptor g : rescore)
        {
          const halfedge_descriptor g0 = halfedge(g, pmesh);
          for(halfedge_descriptor e : { g0, next(g0, pmesh) })
          {
            if(seen(e)) continue;
            if(deteriorates_early(e, crossed_stamp, first_walk, ++walk)) continue;
            Polychord<PolygonMesh> p = polychord(e, pmesh);
            for(halfedge_descriptor x : p.halfedges) crossed_stamp.set(edge(x, pmesh), walk);
            double sc;
            if(score_polychord(p, sc)) local.emplace_back(-sc, std::move(p));
          }
        }
        std::stable_sort(local.begin(), local.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        bool collapsed = false;
        for(const auto& lp : local)
        {
          faces_around(lp.second.faces, pmesh, region);
          gather_stale(region);
          changed.clear();
          Refusal why = Refusal::by_operator;
          const Operation_result pr = internal::Operators::collapse_polychord_if(lp.second.halfedges.front(), pmesh, op_cnp,
                                                                                 guard(why));
          if(!pr) { count_refusal(pr, why); continue; }
          invalidate();
          ++report.polychord_collapses;
          forget(region);
          collapsed = true;
          if(!visitor.on_progress(face_count(pmesh), target_faces)) { report.cancelled = true; stop = true; }
          if(reached()) stop = true;
          break;
        }
        if(!collapsed || stop) break;
        rescore.clear();
        around_changed(rescore);
        for(face_descriptor g : rescore) enqueue(g);
        queue.compact();
      }
    }
    if(stop) break;
    if(merged == 0)
    {
      // nothing applicable is left: go on without the guard if it refused something and the
      // mesh is more than 5 % above the target
      if(guard_on && report.quality_refusals > 0 && target_faces > 0 && double(face_count(pmesh)) > 1.05 * double(target_faces))
      {
        guard_on = false;
        report.quality_guard_released = true;
        continue;
      }
      break;
    }
  }

  // Valence-improving rotations (not in the seed), with the chordal-error guard of qCoarsen,
  // before the smoothing and again on the smoothed mesh, whose quads pass the quality guard of
  // more chains; one more smoothing pass then puts the moved ends back on the input.
  // The floor of the guard is 0.01 d_B (the Hausdorff bound of issue 4), or the largest
  // distance of a quad centroid to the input after the collapses if larger: the rotations may
  // then bring a quad's centroid as far from the input as the farthest one already is. (Spot at
  // 1/4 kept 84 extraordinary vertices after the collapses, 74 after the rotations with a
  // floor of 0.006, 67 with 0.01, 51 without a guard but with a Hausdorff error of 0.067 d_B
  // instead of 0.039; this worst-centroid floor then gave the same as no guard. Since the
  // erosion test of the smoothing, no guard gives spot 40 irregular vertices at 0.040 d_B
  // instead of 50 at 0.037 with the 0.01 floor, but a fixed floor of 0.02 doubled bob's error
  // (0.0061 -> 0.0116 d_B, the same 16 irregular vertices); the worst centroid of bob after
  // its collapses is below 0.01 d_B, and bob does not change.)
  // With feature_quality_guard, a rotation may not change a quad at a feature or border vertex:
  // no constrained vertex on the quads around the six corners of the rotated pair (the moved
  // ends are two of them).
  // (no higher than max_relative_error)
  const double rotation_floor =
      (std::max)(1e-2, Rotation_error_guard<Traits>::worst_centroid_fraction(&reference, pmesh, vpm, diag));
  const Rotation_error_guard<Traits> error_guard(&reference, diag, (std::min)(rotation_floor, max_err));
  // (the feature and chordal tests; then, for a single rotation, the error bound)
  auto rotation_step_guard = [&](const auto& plan) {
    if(use_guard)
      for(const vertex_descriptor x : plan.hex)
        for(halfedge_descriptor h : CGAL::halfedges_around_target(x, pmesh))
        {
          if(is_border(h, pmesh)) return false;
          for(const vertex_descriptor y : CGAL::vertices_around_face(h, pmesh))
            if(Operators::is_constrained_vertex(y, pmesh, ecm)) return false;
        }
    return error_guard(plan);
  };
  auto rotation_guard = [&](const auto& plan) {
    if(!rotation_step_guard(plan)) return false;
    if(within_bound(plan)) return true;
    ++report.error_bound_refusals;
    return false;
  };
  // with the error bound, the rotations of a chain pass the step tests only, and the chain's
  // net change the bound (see improve_valences_by_edge_rotations_if())
  auto chain_bound = [&](const auto& before, const auto& after) {
    error_bound.set_before(before);
    if(error_bound.keeps(after)) return true;
    ++report.error_bound_refusals;
    return false;
  };
  // the runs of rotations, each with its longest wide detour (named parameter of the first two)
  const unsigned int wide = choose_parameter(get_parameter(np, internal_np::max_wide_detour_chain_length), 10u);
  const Traits traits = choose_parameter<Traits>(get_parameter(np, internal_np::geom_traits));
  auto rotate = [&](unsigned int wide_length) {
    return improve_valences_by_edge_rotations_if(
        pmesh, parameters::max_wide_detour_chain_length(
                   wide_length, parameters::vertex_point_map(vpm).edge_is_constrained_map(ecm).geom_traits(traits)),
        rotation_guard, false, rotation_step_guard, chain_bound, error_bound.active());
  };
  if(!report.cancelled && rotations)
    report.edge_rotations += rotate(wide);
  if(!report.cancelled && smoothing > 0)
  {
    // the erosion test of the smoothing (see smooth_quad_mesh()), at most max_relative_error
    const double erosion = (std::min)(
        choose_parameter(get_parameter(np, internal_np::max_relative_erosion), default_max_relative_erosion), max_err);
    // the smoothing and the shape passes keep the error bound too
    auto smooth = [&](unsigned int iterations) {
      return smooth_quad_mesh(pmesh, &reference,
                              parameters::max_relative_erosion(
                                  erosion, parameters::max_relative_error(max_err, parameters::vertex_point_map(vpm)
                                                                                       .edge_is_constrained_map(ecm)
                                                                                       .number_of_iterations(iterations))));
    };
    auto shape = [&]() {
      return improve_quad_shapes(pmesh, &reference,
                                 parameters::max_relative_error(max_err, parameters::vertex_point_map(vpm).edge_is_constrained_map(ecm)));
    };
    report.smoothing_moves = smooth(smoothing);
    const std::size_t late_rotations = rotations ? rotate(wide) : 0;
    report.edge_rotations += late_rotations;
    if(late_rotations > 0) report.smoothing_moves += smooth(1u);
    report.shape_moves = shape();
    // One more run on the shaped mesh, whose quads let more chains pass the guard, with wide
    // detours of at most 6 rotations (gargoyle at 1/4: 56 -> 54 extraordinary vertices, 10
    // gave 52 but took 6 s instead of 1.6 s more on the split of fandisk at 1/4), then one
    // smoothing pass and the shape passes again if it rotated anything.
    if(rotations && !report.cancelled)
    {
      const std::size_t last_rotations = rotate((std::min)(6u, wide));
      report.edge_rotations += last_rotations;
      if(last_rotations > 0)
      {
        report.smoothing_moves += smooth(1u);
        report.shape_moves += shape();
      }
    }
  }
  report.final_faces = face_count(pmesh);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  visitor.on_finished(report);
  return report;
}

} // namespace QMS
} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * simplifies the quad mesh `pmesh` with QMS, the global quad-only
 * simplification of seed section 4.2: polychord collapses are preferred
 * (state "polychord" of figure 4.8); when no acceptable polychord collapse
 * is left, quad vertex merges (`collapse_diagonal()`) unwind the knots (state
 * "quad"), after which the polychords are inspected again. Doublets are
 * removed by the operators in the same transaction as the collapse that
 * creates them. All validity decisions (topology, features, inversions) are
 * the operators'; a refused candidate is skipped. Polychord collapses are
 * called with `number_of_relaxation_steps(3)`: when the groups pinned to
 * feature vertices would fold a quad, the free groups are relaxed before the
 * collapse is refused (see `collapse_polychord()`).
 *
 * <b>Priority.</b> A candidate deletion gets the score
 * `S = alpha_v s(E_v) + alpha_q exp(-E_q) + alpha_d exp(-E_d)` and the
 * highest score goes first, where
 * - `E_v` is the seed's valence term: for every group of merging vertices the
 *   change of `|valence - ideal|` from each member to the merged vertex
 *   (positive when the merged vertex is closer to the ideal valence, 4
 *   inside, 3 on the boundary), worst case plus average over the groups; for a
 *   quad vertex merge the two other corners, which lose an edge, are counted
 *   too; `s(x) = 1 - exp(-x)` for `x >= 0` and `-(1 - exp(x))` otherwise, so a
 *   deterioration is penalized as much as an improvement is rewarded;
 * - `E_q` is the worst QEM error of the merged groups at their new position
 *   (the midpoint), with memoryless quadrics on the 4-triangle centroid split
 *   of the current one-rings (`local_vertex_quadric()`), divided by the area
 *   of the quadrics and by the squared mean edge length of the input;
 * - `E_d` is the longest collapsed edge (the diagonal for a quad) divided by
 *   the mean edge length of the input.
 * The seed writes the geometric terms as `1 - exp(-E)` and prefers the
 * maximum, which taken literally would favour the largest error; we use
 * `exp(-E)` so that all three terms favour the same deletions (small error,
 * short edges, better valences).
 *
 * A polychord collapse is acceptable only if no merged vertex gets farther
 * from its ideal valence than all of its members were ("threshold tolerance"
 * of the seed: no valence deterioration). Self-intersecting polychords are
 * never collapsed (the operator refuses them); quad vertex merges unwind them.
 *
 * <b>Quality guard</b> (not in the seed, off by default, named parameter
 * `feature_quality_guard`): a valid collapse that touches a
 * feature curve or the border (a vertex of the quads it changes is on a
 * feature or border edge) is also refused when the worst scaled Jacobian of
 * the quads it leaves (the quads that replace the polychord's neighbours, or
 * the quads around the merged vertex) would fall below `min(0.3, the worst of
 * the quads they replace)`. An operation may keep a bad quad bad, but may not
 * make a good region bad: there, where the operators pin vertices to the
 * curves, the valence terms alone prefer merges that leave a quad with a flat
 * corner (one quad alone on one side of a straight feature line). Away from
 * the constraints the guard is off: at coarse levels on curved surfaces the
 * scaled Jacobian of good quads falls with their non-planarity, and the guard
 * then refused the collapses that keep the shape (a torus remeshed to 576
 * quads: Hausdorff 0.16 `d_B` with the guard everywhere, 0.0097 without). If
 * the guard alone stops the simplification more than 5 % above
 * `target_face_count`, it is switched off for the rest of the run (`Quad_simplification_report::quality_guard_released`).
 * It is off by default because on the seed's inputs (linear splits of CAD tessellations, whose
 * feature curves keep every vertex) it leads QMS into states where the operators refuse every
 * collapse left: the split of a triangulated cube with 12 x 12 quads per side and sharp edges,
 * simplified to 150 quads, stops at 478 with it and at 159 without. On the isotropic,
 * paired mesh of `remesh_by_simplification()`'s pre-remeshing it removes the flat corners
 * (fandisk remeshed to 5,000 quads: worst scaled Jacobian 0 -> 0.300, Hausdorff 0.0060 -> 0.0040
 * `d_B`).
 *
 * <b>Stop.</b> When the face count reaches `target_face_count` (a deletion
 * that would go below it is skipped, so the result is at or just above the
 * target), when no candidate is applicable, or when the visitor cancels.
 * With `max_relative_error` E (relative to the input's bounding-box diagonal
 * `d_B`, and below 1), every change of the mesh keeps it within `E d_B` of the
 * input both ways, in the sense of the Hausdorff error the package measures
 * (`hausdorff_error()`, each quad as the two triangles that it
 * makes of it): a deletion, a rotation, a smoothing or shape
 * move is refused when a vertex of the input within `E d_B` of the quads it
 * replaces would be farther than that from the quads that replace them, or when
 * one of 25 sample points of a new quad (on its two triangles, at the
 * barycentric coordinates (i/4, j/4, k/4)) would be farther than `E d_B` from
 * the input; a deletion whose merged vertices would be farther than that from
 * the input is not even planned. Since the input itself is within 0 of itself,
 * the result keeps every input vertex within `E d_B` of it and its samples
 * within `E d_B` of the input. Between the samples, the distance can be larger:
 * at E = 0.01 the measured Hausdorff error is 0.0088 on blub and 0.0061 on bob
 * at 1/4, but 0.0104 on spot, 0.0100 on libhedra's dragon and 0.0104 on
 * gargoyle (which ends at 84.6 % ideal vertices instead of 95.5 %, since the
 * bound refuses most of its polychord collapses); without it, 0.0395, 0.0138,
 * 0.0061, 0.039 and 0.030. It costs time: the dragon to 1/4 takes 18 s with
 * E = 0.01 instead of 6 s.
 *
 * <b>Smoothing.</b> At the end, `smooth_quad_mesh()` relaxes the vertices
 * (`number_of_iterations` passes, default 5; 0 disables it) on the input
 * surface and its feature curves (seed section 4.2.4.3), with the erosion test of
 * `smooth_quad_mesh()` at `max_relative_erosion` (default
 * `default_max_relative_erosion`, 0.005, and at most `max_relative_error`): a vertex of
 * the input within that distance of the quads around a moving vertex must stay within it.
 * Not in the seed; at 1/4 of the faces it lowers the Hausdorff error on blub from 0.0235
 * to 0.0138 `d_B`, bob 0.0104 -> 0.0061, spot 0.0437 -> 0.0375 and libhedra's dragon
 * 0.067 -> 0.039, where the relaxation slid the vertices of spine tips down their sides.
 *
 * <b>Rotations</b> (not in the seed; named parameter `edge_rotations`, default `true`).
 * Collapses keep the extraordinary vertices of a semi-regular mesh, and their share grows as
 * the mesh gets coarser. After the collapses, and again after the smoothing,
 * `improve_valences_by_edge_rotations()` cancels pairs of extraordinary vertices of opposite
 * signs with its chains of rotations; a rotation is refused when the centroid of one of its
 * new quads is farther from the input than the quads it replaces and than a floor: 0.01
 * `d_B`, or the largest distance of a quad centroid to the input after the collapses if that
 * is larger (at most `max_relative_error`). One
 * more smoothing pass follows the second run, then the shape passes of
 * `improve_quad_shapes()`, and a third run, whose wide detours are at most 6 rotations long,
 * on the shaped mesh; if it rotates anything, one smoothing pass and the shape passes follow
 * it. With `feature_quality_guard`, a rotation that changes a quad at a feature or border
 * vertex is refused.
 *
 * <b>Quad state.</b> The quad vertex merges (both diagonals of every quad)
 * form one mutable priority queue; after each merge the candidates of the
 * faces around the changed vertices are scored again. After a merge that does
 * not improve the valences (valence term <= 0), the polychords through the
 * changed region are scored, and the best acceptable one is collapsed, which
 * returns the algorithm to the polychord state (figure 4.8: c, d, b).
 *
 * <b>Cost.</b> A pass of the polychord state scores all polychords
 * (`O(n log n)`); within a pass, polychords with a face that an applied
 * collapse deleted or modified are skipped until the next pass. The quad state
 * costs `O(n log n)` to build its queue and `O(log n)` plus the size of the
 * changed region (and of the polychords through it) per merge.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph` (tested with `Surface_mesh` and `Polyhedron_3`)
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{target_face_count} \cgalParamDescription{`Quad_mesh_processing::parameters::target_face_count()`} \cgalParamDefault{0} \cgalParamNEnd
 *   \cgalParamNBegin{max_relative_error} \cgalParamDescription{`Quad_mesh_processing::parameters::max_relative_error()`} \cgalParamDefault{infinite} \cgalParamNEnd
 *   \cgalParamNBegin{alpha_q, alpha_d, alpha_v} \cgalParamDescription{the weights of the priority} \cgalParamDefault{0.05, 0.05, 0.9} \cgalParamNEnd
 *   \cgalParamNBegin{feature_quality_guard} \cgalParamDescription{`Quad_mesh_processing::parameters::feature_quality_guard()`} \cgalParamDefault{`false`} \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations} \cgalParamDescription{smoothing passes at the end} \cgalParamDefault{5} \cgalParamNEnd
 *   \cgalParamNBegin{max_relative_erosion} \cgalParamDescription{`Quad_mesh_processing::parameters::max_relative_erosion()`: the erosion bound of the smoothing, relative to `d_B` (0: no test)} \cgalParamDefault{`default_max_relative_erosion` (0.005)} \cgalParamNEnd
 *   \cgalParamNBegin{edge_rotations} \cgalParamDescription{`Quad_mesh_processing::parameters::edge_rotations()`: valence-improving rotations after the collapses (see "Rotations" above)} \cgalParamDefault{`true`} \cgalParamNEnd
 *   \cgalParamNBegin{max_wide_detour_chain_length} \cgalParamDescription{`Quad_mesh_processing::parameters::max_wide_detour_chain_length()` of those rotations (0 or 1: no wide detours)} \cgalParamDefault{10} \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map} \cgalParamDescription{feature edges, kept by the operators} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{visitor} \cgalParamDescription{a model of the hooks of `Quad_simplification_visitor_base`} \cgalParamDefault{`Quad_simplification_visitor_base()`} \cgalParamNEnd
 *   \cgalParamNBegin{spatial_sorting} \cgalParamDescription{`Quad_mesh_processing::parameters::spatial_sorting()`: simplify a copy laid out along a Hilbert curve of the points, copied back at the end (all descriptors of `pmesh` are new afterwards, the values of its other property maps are lost); the copy, hence the result, depends only on the points and the connectivity, not on the layout of `pmesh` (as in `qcoarsen()`); ignored with a user `vertex_point_map`} \cgalParamDefault{`true`} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`} \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * The result is deterministic, also with descriptors that compare and hash
 * by address (`Polyhedron_3`): candidates are ordered by score, ties by
 * their position in the iteration order of the mesh (with spatial sorting, of
 * the copy) or, for faces created during the run, by the order in which they
 * are reached from the changed vertices.
 *
 * \throws Bad_input_error if `pmesh` is not a valid quad mesh (`require_valid_quad_mesh()`), or
 * if `max_relative_error` is negative or NaN (`pmesh` is then unchanged).
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Quad_simplification_report simplify_quad_mesh(PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef CGAL::Static_boolean_property_map<typename GTr::edge_descriptor, false> No_ecm;
  typedef typename internal_np::Lookup_named_param_def<internal_np::edge_is_constrained_t, CGAL_NP_CLASS, No_ecm>::type ECM;
  typedef typename GetGeomTraits<PolygonMesh, CGAL_NP_CLASS>::type Traits;

  require_valid_quad_mesh(pmesh, np);
  // spatial sorting, as in qcoarsen()
  constexpr bool can_sort = is_default_parameter<CGAL_NP_CLASS, internal_np::vertex_point_t>::value &&
                            std::is_default_constructible<PolygonMesh>::value;
  if constexpr(can_sort)
  {
    if(choose_parameter(get_parameter(np, internal_np::spatial_sorting), true))
    {
      internal::Spatially_sorted_copy<PolygonMesh> sorted(pmesh, get(CGAL::vertex_point, pmesh),
                                                          choose_parameter<Traits>(get_parameter(np, internal_np::geom_traits)));
      PolygonMesh& work = sorted.work();
      if constexpr(!std::is_same<ECM, No_ecm>::value)
      {
        ECM ecm = get_parameter(np, internal_np::edge_is_constrained);
        auto wecm = sorted.work_edge_map(ecm);
        const Quad_simplification_report r = internal::QMS::simplify_in_place(work, np.edge_is_constrained_map(wecm));
        sorted.copy_back(ecm, wecm);
        return r;
      }
      else
      {
        const Quad_simplification_report r = internal::QMS::simplify_in_place(work, np);
        sorted.copy_back();
        return r;
      }
    }
  }
  return internal::QMS::simplify_in_place(pmesh, np);
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_SIMPLIFY_QUAD_MESH_H
