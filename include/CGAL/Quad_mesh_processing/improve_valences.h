// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_IMPROVE_VALENCES_H
#define CGAL_QUAD_MESH_PROCESSING_IMPROVE_VALENCES_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/rotate_quad_edge.h>
#include <CGAL/Quad_mesh_processing/simplification_parameters.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/quality_guard.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>
#include <cstdint>
#include <random>
#include <unordered_map>

namespace CGAL {
namespace Quad_mesh_processing {

namespace internal_np {
using namespace CGAL::internal_np;
enum max_neutral_chain_length_t { max_neutral_chain_length };
enum max_detour_chain_length_t { max_detour_chain_length };
enum max_wide_detour_chain_length_t { max_wide_detour_chain_length };
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;
/// the longest chain of rotations of `improve_valences_by_edge_rotations()` whose
/// intermediate states keep the number of irregular vertices (`unsigned int`).
CGAL_QMP_NAMED_PARAMETER(max_neutral_chain_length)
/// the longest chain of rotations of `improve_valences_by_edge_rotations()` whose
/// intermediate states have one irregular vertex more than before (`unsigned int`).
CGAL_QMP_NAMED_PARAMETER(max_detour_chain_length)
/// the longest chain of rotations of `improve_valences_by_edge_rotations()` whose
/// intermediate states have up to two irregular vertices more than before (`unsigned int`).
CGAL_QMP_NAMED_PARAMETER(max_wide_detour_chain_length)
} // namespace parameters

namespace internal {

// The moves of the depth-first chain search of improve_valences_by_edge_rotations_if(), one set
// for the guarded chains and one for the wide detours: depth() is the length of the chain so
// far, last(g, dir) tries the improving rotation that completes it, step(g, dir, left) an
// intermediate rotation after which `left` more may follow (false when refused, or skipped),
// unstep(g, dir) undoes that step.
template <typename Depth, typename Last, typename Step, typename Unstep>
struct Chain_moves
{
  Depth depth;
  Last last;
  Step step;
  Unstep unstep;
};

template <typename Depth, typename Last, typename Step, typename Unstep>
Chain_moves<Depth, Last, Step, Unstep> make_chain_moves(Depth depth, Last last, Step step, Unstep unstep)
{
  return Chain_moves<Depth, Last, Step, Unstep>{ depth, last, step, unstep };
}

// The chordal-error guard of the rotations that qcoarsen() and simplify_quad_mesh() apply
// with improve_valences_by_edge_rotations_if(), whose chains have no error bound of their
// own: the centroids of the two new quads of a rotation may not get farther from the input
// than a floor (default floor_fraction d_B), or than the farther of the two quads they
// replace. qCoarsen, without it, chains on knot2 at 1/4: Hausdorff 0.0074 -> 0.0199; with
// it 0.0072. On elephant at 1/4, a floor of 2e-3 lost 1.7 points of ideal vertices against
// no guard, 6e-3 0.5, 8e-3 0.1 (Hausdorff 0.0070 -> 0.0077); with qCoarsen's rounds of
// rotations and shape passes, 8e-3 gives 93.04 % at 0.0074 d_B and 6e-3 92.84 %.
// The quads around the moved ends are not checked: the smoothing pass after the rotations
// puts the ends back on the input. The old quads are only measured when a new one is above
// the floor, and the floor is tested with Reference_surface::is_within() (bunny00 to 10,000
// quads, qCoarsen's final phase: 1.1 s without a guard, 4.0 s with every changed quad
// checked by distance, 1.6 s with the old quads measured only above the floor; the whole run
// 9.2 -> 8.5 s with is_within()).
template <typename Kernel>
class Rotation_error_guard
{
public:
  static constexpr double floor_fraction = 8e-3;
  // no guard without a reference
  Rotation_error_guard(const Reference_surface<Kernel>* reference, double bbox_diagonal, double fraction = floor_fraction)
    : ref_(reference), floor_(fraction * bbox_diagonal)
  {}
  template <typename Plan>
  bool operator()(const Plan& plan) const
  {
    if(!ref_) return true;
    const Point_3 c0 = centroid(plan.new_quads[0]), c1 = centroid(plan.new_quads[1]);
    if(ref_->is_within(c0, floor_) && ref_->is_within(c1, floor_)) return true;
    const double after = (std::max)(ref_->squared_distance(c0), ref_->squared_distance(c1));
    return after <= (std::max)(ref_->squared_distance(centroid(plan.old_quads[0])),
                               ref_->squared_distance(centroid(plan.old_quads[1])));
  }

  // The largest distance of a quad centroid of `pm` to the reference, relative to
  // `bbox_diagonal` (0 without a reference or a diagonal): simplify_quad_mesh() raises its floor
  // to it after the collapses.
  template <typename PolygonMesh, typename VPM>
  static double worst_centroid_fraction(const Reference_surface<Kernel>* reference, const PolygonMesh& pm, const VPM& vpm,
                                        double bbox_diagonal)
  {
    if(!reference || !(bbox_diagonal > 0.)) return 0.;
    double worst = 0.;
    for(const auto f : faces(pm))
    {
      std::array<typename boost::property_traits<VPM>::value_type, 4> q;
      std::size_t i = 0;
      for(const auto x : CGAL::vertices_around_face(halfedge(f, pm), pm))
        if(i < 4) q[i++] = get(vpm, x);
      worst = (std::max)(worst, reference->squared_distance(centroid(q)));
    }
    return std::sqrt(worst) / bbox_diagonal;
  }

private:
  typedef typename Kernel::Point_3 Point_3;
  template <typename Point>
  static Point_3 centroid(const std::array<Point, 4>& q)
  {
    double c[3] = { 0., 0., 0. };
    for(const Point& p : q)
      for(int i = 0; i < 3; ++i) c[i] += 0.25 * CGAL::to_double(p[i]);
    return Point_3(c[0], c[1], c[2]);
  }
  const Reference_surface<Kernel>* ref_;
  double floor_;
};

// improve_valences_by_edge_rotations() with a caller's test on every rotation: `accept(plan)`
// sees the validated plan of check_rotate_quad_edge() (old and new quads) after the quality
// guard, and a rotation it refuses is not applied (qcoarsen() bounds the chordal error there).
// With `wide_first`, the first sweep is a sweep of wide detours only: the caller knows that
// the single rotations and the other chains find nothing on the mesh as it is (a call that
// applied nothing just returned, and nothing moved since).
//
// With `defer` (the overload below), the rotations of a chain pass `step_accept(plan)` instead,
// and a completed chain is kept only when `chain_accept(before, after)` accepts its net change:
// the corners of every quad that one of its rotations changed (the two rotated quads and, when
// an end moves, the quads around it), as they were before the chain and as they are after it. A
// refused chain is undone and the search goes on, as when its last rotation is refused. The
// single rotations of the sweeps still pass `accept`. qcoarsen() tests its error bound this way
// (a chain's intermediate states may leave the bound; its result may not), instead of on every
// tentative rotation of the search.
template <typename PolygonMesh, typename NamedParameters, typename Accept, typename StepAccept, typename ChainAccept>
std::size_t improve_valences_by_edge_rotations_if(PolygonMesh& pmesh, const NamedParameters& np, const Accept& accept,
                                                  bool wide_first, const StepAccept& step_accept,
                                                  const ChainAccept& chain_accept, bool defer)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef CGAL::Static_boolean_property_map<typename GTr::edge_descriptor, false> No_ecm;
  typedef typename GetGeomTraits<PolygonMesh, NamedParameters>::type Traits;
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(CGAL::vertex_point, pmesh));
  auto ecm = choose_parameter<No_ecm>(get_parameter(np, internal_np::edge_is_constrained));
  const unsigned int sweeps = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 8u);
  const unsigned int neutral_length = choose_parameter(get_parameter(np, internal_np::max_neutral_chain_length), 25u);
  const unsigned int detour_length = choose_parameter(get_parameter(np, internal_np::max_detour_chain_length), 10u);
  const unsigned int wide_length = choose_parameter(get_parameter(np, internal_np::max_wide_detour_chain_length), 10u);
  auto op_np = parameters::vertex_point_map(vpm).edge_is_constrained_map(ecm).geom_traits(
      choose_parameter<Traits>(get_parameter(np, internal_np::geom_traits)));

  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;

  // valences and border flags, cached (rotations change four valences and no border flag)
  auto valence_map = get(CGAL::dynamic_vertex_property_t<int>(), pmesh);
  auto border_map = get(CGAL::dynamic_vertex_property_t<bool>(), pmesh);
  for(const vertex_descriptor v : vertices(pmesh))
  {
    put(valence_map, v, int(vertex_valence(v, pmesh)));
    put(border_map, v, is_boundary_vertex(v, pmesh));
  }
  auto valence = [&valence_map](vertex_descriptor v) { return std::size_t(get(valence_map, v)); };
  auto on_border = [&border_map](vertex_descriptor v) { return get(border_map, v); };
  // updates the cache for the rotation of edge(h) in direction dir, before it is applied
  std::array<vertex_descriptor, 2> lose, gain;
  auto shift_valences = [&](halfedge_descriptor h, Rotation_direction dir) {
    Operators::rotation_changed_vertices(h, dir, pmesh, lose, gain);
    for(const vertex_descriptor x : lose) put(valence_map, x, get(valence_map, x) - 1);
    for(const vertex_descriptor x : gain) put(valence_map, x, get(valence_map, x) + 1);
  };
  auto revert = [&](halfedge_descriptor h, Rotation_direction applied) {
    shift_valences(h, Operators::reversed(applied));
    Operators::revert_rotate_quad_edge(h, applied, pmesh, vpm);
  };
  // an intermediate state of a chain: no improvement yet, at most `slack` more irregular
  // vertices, and with as many, no larger sum of squared deviations
  auto is_intermediate = [](int F, int C, int slack) { return F <= 0 && F >= -slack && (F < 0 || C == 0); };
  const Rotation_direction directions[2] = { Rotation_direction::counterclockwise, Rotation_direction::clockwise };
  // the vertices of the hexagons of the kept rotations, in order (for the memos below)
  std::vector<vertex_descriptor> touched;
  // With `defer`: the quads that the rotations of the current chain changed, each with its
  // corners before the chain and the index of the chain step that first changed it
  typedef typename GTr::face_descriptor face_descriptor;
  struct Chain_quad
  {
    std::size_t step;
    face_descriptor f;
    std::array<Point, 4> before;
  };
  std::vector<Chain_quad> chain_quads;
  std::vector<std::array<Point, 4>> chain_before, chain_after;
  std::size_t chain_steps = 0; // the rotations of the chain applied so far (the entries of `chain` below)
  auto record_quad = [&](face_descriptor f) {
    for(const Chain_quad& q : chain_quads)
      if(q.f == f) return;
    chain_quads.push_back(Chain_quad{ chain_steps, f, Operators::quad_points(f, pmesh, vpm) });
  };
  // the quads that the planned rotation changes (see check_rotate_quad_edge())
  auto record_plan = [&](const auto& plan) {
    const halfedge_descriptor h = plan.h;
    record_quad(face(h, pmesh));
    record_quad(face(opposite(h, pmesh), pmesh));
    const vertex_descriptor ends[2] = { target(h, pmesh), source(h, pmesh) };
    for(int i = 0; i < 2; ++i)
      if(plan.end_moves[std::size_t(i)])
        for(const halfedge_descriptor k : CGAL::halfedges_around_target(ends[i], pmesh))
          if(!is_border(k, pmesh)) record_quad(face(k, pmesh));
  };
  // the net change of the chain passes chain_accept()
  auto chain_kept = [&]() {
    chain_before.clear();
    chain_after.clear();
    for(const Chain_quad& q : chain_quads)
    {
      chain_before.push_back(q.before);
      chain_after.push_back(Operators::quad_points(q.f, pmesh, vpm));
    }
    return bool(chain_accept(chain_before, chain_after));
  };
  // the guarded rotation (the operator applies it directly after an accepting test); in a
  // chain with `defer`, the test is step_accept() and the changed quads are recorded
  auto guarded = [&](halfedge_descriptor h, Rotation_direction dir, bool in_chain) {
    return Operators::rotate_quad_edge_if(h, dir, pmesh, op_np, [&](const auto& plan) {
      const bool ok = Operators::rotation_quality_acceptable(plan, pmesh, vpm, ecm) &&
                      ((defer && in_chain) ? bool(step_accept(plan)) : bool(accept(plan)));
      if(ok)
      {
        if(defer && in_chain) record_plan(plan);
        shift_valences(h, dir);
        if(detour_length >= 2 || wide_length >= 2) touched.insert(touched.end(), plan.hex.begin(), plan.hex.end());
      }
      return ok;
    });
  };
  auto rotate = [&](halfedge_descriptor h, Rotation_direction dir) { return guarded(h, dir, false); };
  auto rotatable = [&](typename GTr::edge_descriptor e) {
    const auto h = halfedge(e, pmesh);
    return !is_border(h, pmesh) && !is_border(opposite(h, pmesh), pmesh) && !get(ecm, e);
  };
  // Chains of rotations: each step is a guarded rotation, undone in reverse order (the
  // connectivity exactly, then the two ends it moved get their positions back). The quality
  // guard prunes the search: a chain only goes through states with acceptable quads. The
  // search from one edge applies at most `search_budget` rotations (qCoarsen on issue 4's
  // inputs at 1/4: no limit and 3000 gave the same valences within 0.15 points, 300 cost 0.1
  // point on elephant, and bunny00 to 10,000 quads spends 0.2 s in the detours at 300 and
  // 0.5 s at 3000). An edge may be rotated again later in a chain (forbidding it cost 0.4
  // points on elephant).
  struct Chain_step
  {
    halfedge_descriptor h;
    Rotation_direction dir;
    std::array<std::pair<vertex_descriptor, Point>, 2> ends;
  };
  std::vector<Chain_step> chain;
  const std::size_t search_budget = 1000;
  std::size_t budget = 0;
  auto apply_step = [&](halfedge_descriptor h, Rotation_direction dir) {
    const Chain_step st{ h, dir, { { std::make_pair(target(h, pmesh), get(vpm, target(h, pmesh))),
                                     std::make_pair(source(h, pmesh), get(vpm, source(h, pmesh))) } } };
    chain_steps = chain.size();
    if(!guarded(h, dir, true)) return false;
    chain.push_back(st);
    return true;
  };
  auto undo_step = [&]() {
    const Chain_step& st = chain.back();
    revert(st.h, st.dir);
    for(const auto& vp : st.ends) put(vpm, vp.first, vp.second);
    chain.pop_back();
    while(!chain_quads.empty() && chain_quads.back().step >= chain.size()) chain_quads.pop_back();
  };
  // the last rotation of a chain: with `defer`, applied as a step, then the whole chain is
  // tested, and undone when refused (the rotation only; the caller undoes the others)
  auto complete_chain = [&](halfedge_descriptor g, Rotation_direction dir) {
    if(!defer) return bool(rotate(g, dir));
    if(!apply_step(g, dir)) return false;
    if(!chain_kept())
    {
      undo_step();
      return false;
    }
    chain.pop_back(); // kept: the callers count the last rotation apart from `chain`
    return true;
  };
  // forgets the chain after it was kept
  auto keep_chain = [&]() {
    chain.clear();
    chain_quads.clear();
  };
  // A candidate of a chain step: a rotatable edge, other than edge(h), at a corner of the two
  // quads of h (each once), with the valence change of its rotation in both directions
  // (computed once: a refused rotation and an undone chain leave the state as it was).
  struct Candidate
  {
    typename GTr::edge_descriptor e;
    std::array<int, 2> fewer, closer;
  };
  auto candidates_near = [&](halfedge_descriptor h, std::vector<Candidate>& out) {
    out.clear();
    for(const halfedge_descriptor side : { h, opposite(h, pmesh) })
      for(const vertex_descriptor x : CGAL::vertices_around_face(side, pmesh))
        for(const halfedge_descriptor g : CGAL::halfedges_around_target(x, pmesh))
        {
          const auto e = edge(g, pmesh);
          if(e == edge(h, pmesh) || !rotatable(e) ||
             std::find_if(out.begin(), out.end(), [e](const Candidate& k) { return k.e == e; }) != out.end())
            continue;
          Candidate k;
          k.e = e;
          for(int d = 0; d < 2; ++d)
            Operators::rotation_valence_change(halfedge(e, pmesh), directions[d], pmesh, valence, on_border, k.fewer[d],
                                               k.closer[d]);
          out.push_back(k);
        }
  };
  // Extends the chain that ends with the rotation of edge(h), with `moves` (Chain_moves);
  // (F, C) is the change of the chain so far (fewer irregular vertices, smaller sum of squared
  // deviations), `left` the number of rotations it may still take, `slack` the number of
  // irregular vertices that an intermediate state may add. true when the chain was completed
  // by an improving rotation.
  std::vector<std::vector<Candidate>> near_lists;
  auto extend = [&](auto& self, auto& moves, halfedge_descriptor h, unsigned int left, int F, int C, int slack) -> bool {
    // one list per level, sized before the sweeps (a deeper level must not move this one)
    auto& near = near_lists[moves.depth()];
    candidates_near(h, near);
    for(const Candidate& k : near)
      for(int d = 0; d < 2; ++d)
        if(Operators::is_valence_improvement(F + k.fewer[d], C + k.closer[d]) && moves.last(halfedge(k.e, pmesh), directions[d]))
          return true;
    if(left <= 1) return false;
    for(const Candidate& k : near)
      for(int d = 0; d < 2; ++d)
      {
        const int f = F + k.fewer[d], c = C + k.closer[d];
        const halfedge_descriptor g = halfedge(k.e, pmesh);
        if(budget == 0 || !is_intermediate(f, c, slack) || !moves.step(g, directions[d], left - 1)) continue;
        --budget;
        if(self(self, moves, g, left - 1, f, c, slack)) return true;
        moves.unstep(g, directions[d]);
      }
    return false;
  };
  auto guarded_moves = make_chain_moves([&]() { return chain.size(); },
                                        [&](halfedge_descriptor g, Rotation_direction dir) { return complete_chain(g, dir); },
                                        [&](halfedge_descriptor g, Rotation_direction dir, unsigned int) { return apply_step(g, dir); },
                                        [&](halfedge_descriptor, Rotation_direction) { undo_step(); });
  // Memos of the sweeps of detours and of wide detours: the search from an edge that failed
  // in the previous sweep of its kind is not repeated unless a rotation was kept since then
  // within `memo_radius` edges of it (wide detours on armadillo, qCoarsen to 1/4: 14,200
  // searches in the first wide sweep, then 12,600, 1,700 and 160 instead of about 14,000 each;
  // detours on bunny00, qCoarsen to 10,000 quads: each sweep that found nothing took 0.18 s).
  typedef decltype(get(CGAL::dynamic_edge_property_t<bool>(), pmesh)) Edge_flags;
  typedef decltype(get(CGAL::dynamic_vertex_property_t<unsigned int>(), pmesh)) Vertex_stamps;
  struct Sweep_memo
  {
    Edge_flags failed;
    Vertex_stamps near;      // == sweeps: within memo_radius edges of a rotation kept since the last sweep
    unsigned int sweeps;
    std::size_t seen;        // the rotations of `touched` before it were seen by the last sweep
  };
  const unsigned int memo_radius = 8;
  std::vector<vertex_descriptor> front, next_front;
  auto begin_memo_sweep = [&](Sweep_memo& m, const std::vector<typename GTr::edge_descriptor>& edges_to_visit) {
    ++m.sweeps;
    if(m.sweeps == 1)
    {
      for(const auto e : edges_to_visit) put(m.failed, e, false);
      for(const vertex_descriptor v : vertices(pmesh)) put(m.near, v, 0u);
    }
    else
    {
      front.clear();
      for(std::size_t i = m.seen; i < touched.size(); ++i)
        if(get(m.near, touched[i]) != m.sweeps) { put(m.near, touched[i], m.sweeps); front.push_back(touched[i]); }
      for(unsigned int r = 0; r < memo_radius && !front.empty(); ++r)
      {
        next_front.clear();
        for(const vertex_descriptor v : front)
          for(const halfedge_descriptor g : CGAL::halfedges_around_target(v, pmesh))
          {
            const vertex_descriptor w = source(g, pmesh);
            if(get(m.near, w) != m.sweeps) { put(m.near, w, m.sweeps); next_front.push_back(w); }
          }
        front.swap(next_front);
      }
    }
    m.seen = touched.size();
  };
  // whether the memo skips the search from e (and forgets its failure when it does not)
  auto memo_skips = [&](Sweep_memo& m, typename GTr::edge_descriptor e) {
    if(!get(m.failed, e)) return false;
    const halfedge_descriptor h = halfedge(e, pmesh);
    if(get(m.near, source(h, pmesh)) != m.sweeps && get(m.near, target(h, pmesh)) != m.sweeps) return true;
    put(m.failed, e, false);
    return false;
  };
  Sweep_memo detour_memo{ get(CGAL::dynamic_edge_property_t<bool>(), pmesh),
                          get(CGAL::dynamic_vertex_property_t<unsigned int>(), pmesh), 0u, 0u };
  Sweep_memo wide_memo{ get(CGAL::dynamic_edge_property_t<bool>(), pmesh),
                        get(CGAL::dynamic_vertex_property_t<unsigned int>(), pmesh), 0u, 0u };

  // a sweep of chains from every edge, with a memo or none; returns the number of rotations kept
  auto chain_sweep = [&](const std::vector<typename GTr::edge_descriptor>& edges_to_visit, unsigned int length, int slack,
                         Sweep_memo* memo) {
    std::size_t applied = 0;
    if(length < 2) return applied;
    if(memo) begin_memo_sweep(*memo, edges_to_visit);
    for(const auto e : edges_to_visit)
    {
      if(!rotatable(e) || (memo && memo_skips(*memo, e))) continue;
      const halfedge_descriptor h = halfedge(e, pmesh);
      bool searched = false;
      for(const Rotation_direction dir : directions)
      {
        int f, c;
        Operators::rotation_valence_change(h, dir, pmesh, valence, on_border, f, c);
        const std::size_t mark = touched.size();
        if(!is_intermediate(f, c, slack) || !apply_step(h, dir)) continue;
        searched = true;
        budget = search_budget;
        if(extend(extend, guarded_moves, h, length - 1, f, c, slack))
        {
          applied += chain.size() + 1;
          keep_chain();
          searched = false;
          break;
        }
        undo_step();
        touched.resize(mark);
      }
      if(memo && searched) put(memo->failed, e, true);
    }
    return applied;
  };

  // Wide detours: chains whose intermediate states may have two irregular vertices more than
  // before, which can move a lone irregular vertex (any rotation next to a lone valence-3 or
  // valence-5 vertex in a regular neighbourhood adds two) to one of the opposite sign. Their
  // search space is much larger, so it is searched on the connectivity alone: the rotations of
  // the search only pass check_rotation_combinatorics(), move no vertex and are reverted
  // exactly. When a chain is completed by an improving rotation, it is undone and replayed with
  // the guarded rotations (geometry, quality guard, accept()); a chain that they refuse is
  // undone, the search state restored, and the search goes on.
  // Measured (qcoarsen() to 1/4 of the linear splits of elephant, fandisk with features,
  // armadillo and bunny00, with max_wide_detour_chain_length(10): in a last round only): ideal
  // vertices 92.71 % on average without them, 94.71 % with them (fandisk 91.31 -> 92.87 %); the
  // search from one edge expands at most `wide_budget` states: 300 gave 94.42 %, 1000 94.71 %,
  // 5000 94.89 % (bunny00 to 10,000 quads: qCoarsen in 9.8 s without wide chains, 13.4 s with a
  // budget of 1000, 17.5 s with 5000).
  typedef std::pair<halfedge_descriptor, Rotation_direction> Comb_step;
  std::vector<Comb_step> cchain;
  Operators::Edge_rotation_plan<PolygonMesh, Point> cplan;
  const std::size_t wide_budget = 1000;
  auto comb_rotate = [&](halfedge_descriptor h, Rotation_direction dir) {
    if(!Operators::check_rotation_combinatorics(h, dir, pmesh, ecm, cplan)) return false;
    shift_valences(h, dir);
    Operators::apply_rotate_quad_edge(cplan, pmesh, vpm);
    return true;
  };
  auto comb_undo_all = [&]() {
    for(std::size_t i = cchain.size(); i-- > 0;) revert(cchain[i].first, cchain[i].second);
  };
  auto comb_redo_all = [&]() {
    for(const Comb_step& st : cchain) comb_rotate(st.first, st.second);
  };
  // the chain cchain, completed by the rotation `last`, applied with the guarded rotations
  auto replay = [&](const Comb_step& last) {
    const std::size_t mark = touched.size();
    comb_undo_all();
    chain.clear();
    chain_quads.clear();
    bool ok = true;
    for(const Comb_step& st : cchain)
      if(!apply_step(st.first, st.second)) { ok = false; break; }
    if(ok && complete_chain(last.first, last.second)) return true;
    while(!chain.empty()) undo_step();
    touched.resize(mark);
    comb_redo_all();
    return false;
  };
  // Transposition table of the search from one edge, which reaches the same connectivity in
  // many orders: a state is keyed by the XOR of a hash of each edge that its rotations removed
  // and added (an edge hashes the random keys of its two vertices), and a state already
  // expanded with at least as many rotations left is not expanded again (without it, 35 %
  // more expanded states on the four meshes above for the same results).
  auto vertex_key = get(CGAL::dynamic_vertex_property_t<std::uint64_t>(), pmesh);
  if(wide_length >= 2)
  {
    std::mt19937_64 keys(0x9e3779b97f4a7c15ull);
    for(const vertex_descriptor v : vertices(pmesh)) put(vertex_key, v, keys());
  }
  auto edge_key = [&](vertex_descriptor a, vertex_descriptor b) {
    std::uint64_t z = get(vertex_key, a) ^ get(vertex_key, b);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  // the change of the key by the rotation of cplan (the old diagonal hex[0]-hex[3], the new one)
  auto rotation_key = [&]() {
    const std::size_t s = std::size_t(cplan.s);
    return edge_key(cplan.hex[0], cplan.hex[3]) ^ edge_key(cplan.hex[s], cplan.hex[s + 3]);
  };
  std::unordered_map<std::uint64_t, unsigned int> expanded;
  std::vector<std::uint64_t> state_keys; // the key after each rotation of cchain
  auto wide_moves = make_chain_moves(
      [&]() { return cchain.size(); },
      [&](halfedge_descriptor g, Rotation_direction dir) {
        return Operators::check_rotation_combinatorics(g, dir, pmesh, ecm, cplan) && replay(Comb_step(g, dir));
      },
      [&](halfedge_descriptor g, Rotation_direction dir, unsigned int left) {
        if(!comb_rotate(g, dir)) return false;
        const std::uint64_t key = state_keys.back() ^ rotation_key();
        const auto seen = expanded.emplace(key, left);
        if(!seen.second)
        {
          if(seen.first->second >= left) { revert(g, dir); return false; }
          seen.first->second = left;
        }
        state_keys.push_back(key);
        cchain.push_back(Comb_step(g, dir));
        return true;
      },
      [&](halfedge_descriptor g, Rotation_direction dir) {
        cchain.pop_back();
        state_keys.pop_back();
        revert(g, dir);
      });
  auto wide_sweep = [&](const std::vector<typename GTr::edge_descriptor>& edges_to_visit, unsigned int length) {
    std::size_t applied = 0;
    if(length < 2) return applied;
    begin_memo_sweep(wide_memo, edges_to_visit);
    for(const auto e : edges_to_visit)
    {
      if(!rotatable(e) || memo_skips(wide_memo, e)) continue;
      const halfedge_descriptor h = halfedge(e, pmesh);
      bool searched = false;
      for(const Rotation_direction dir : directions)
      {
        int f, c;
        Operators::rotation_valence_change(h, dir, pmesh, valence, on_border, f, c);
        if(!is_intermediate(f, c, 2) || !comb_rotate(h, dir)) continue;
        searched = true;
        state_keys.assign(1, rotation_key());
        expanded.clear();
        cchain.assign(1, Comb_step(h, dir));
        budget = wide_budget;
        if(extend(extend, wide_moves, h, length - 1, f, c, 2))
        {
          applied += chain.size() + 1;
          keep_chain();
          cchain.clear();
          searched = false;
          break;
        }
        revert(h, dir);
        cchain.clear();
      }
      if(searched) put(wide_memo.failed, e, true);
    }
    return applied;
  };

  near_lists.resize(std::size_t((std::max)((std::max)(neutral_length, detour_length), wide_length)) + 1);
  // rotations keep the edge descriptors, so one list serves every sweep
  std::vector<typename GTr::edge_descriptor> es(edges(pmesh).begin(), edges(pmesh).end());
  std::size_t total = 0;
  for(unsigned int sweep = 0; sweep < sweeps; ++sweep)
  {
    std::size_t applied = 0;
    if(sweep == 0 && wide_first)
    {
      applied = wide_sweep(es, wide_length);
      total += applied;
      if(applied == 0) break;
      continue;
    }
    for(const auto e : es)
    {
      if(!rotatable(e)) continue;
      const auto h = halfedge(e, pmesh);
      int f1, c1, f2, c2;
      Operators::rotation_valence_change(h, Rotation_direction::counterclockwise, pmesh, valence, on_border, f1, c1);
      Operators::rotation_valence_change(h, Rotation_direction::clockwise, pmesh, valence, on_border, f2, c2);
      const bool ok1 = Operators::is_valence_improvement(f1, c1),
                 ok2 = Operators::is_valence_improvement(f2, c2);
      if(!ok1 && !ok2) continue;
      const bool second_first = !ok1 || (ok2 && 4 * f2 + c2 > 4 * f1 + c1);
      const Rotation_direction order[2] = { second_first ? Rotation_direction::clockwise : Rotation_direction::counterclockwise,
                                            second_first ? Rotation_direction::counterclockwise : Rotation_direction::clockwise };
      for(int k = 0; k < 2; ++k)
      {
        const bool ok = order[k] == Rotation_direction::counterclockwise ? ok1 : ok2;
        if(!ok) continue;
        if(rotate(h, order[k])) { ++applied; break; }
      }
    }
    if(applied == 0) applied = chain_sweep(es, neutral_length, 0, nullptr);
    if(applied == 0) applied = chain_sweep(es, detour_length, 1, &detour_memo);
    if(applied == 0) applied = wide_sweep(es, wide_length);
    total += applied;
    if(applied == 0) break;
  }
  return total;
}

// every rotation of a chain passes `accept` (no deferred test)
template <typename PolygonMesh, typename NamedParameters, typename Accept>
std::size_t improve_valences_by_edge_rotations_if(PolygonMesh& pmesh, const NamedParameters& np, const Accept& accept,
                                                  bool wide_first = false)
{
  return improve_valences_by_edge_rotations_if(pmesh, np, accept, wide_first, accept,
                                               [](const auto&, const auto&) { return true; }, false);
}

} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * improves the vertex valences of the quad mesh `pmesh` by edge rotations
 * (`rotate_quad_edge()`), without changing its numbers of vertices, edges and
 * faces, its topology or its feature graph. Each sweep visits every edge that
 * is neither a border nor a feature edge and applies the rotation (of the two
 * directions, the better one first) when it is a strict Pareto improvement on
 * the four vertices it changes: no more vertices off their ideal valence (4
 * inside, 3 on the boundary) and no larger sum of squared deviations from it,
 * one of them strictly smaller. The rotation itself is the transactional
 * operator: a refused rotation (inversion, degenerate result, existing
 * diagonal) leaves the mesh unchanged, and the next candidate is tried.
 *
 * When a sweep applies nothing, a sweep of rotation chains follows. A single
 * irregular vertex cannot be moved by a rotation, but a pair of valence-3 and
 * valence-5 vertices one edge apart can: a rotation that changes neither figure
 * (a neutral rotation) moves it by one edge. From every edge, a depth-first
 * search applies a neutral rotation, then another one at a corner of its two
 * new quads, and so on, up to `max_neutral_chain_length` rotations in all; the
 * chain is kept as soon as an edge at a corner of the last rotation's quads has
 * a rotation that makes the whole chain a strict Pareto improvement, which is
 * applied too. Otherwise the rotations are undone in reverse order (the
 * connectivity exactly, and the moved vertices get their positions back). When
 * no such chain is found from any edge, a sweep of detours follows: the same
 * search, up to `max_detour_chain_length` rotations, where the intermediate
 * states may have one irregular vertex more than before the chain. Chains
 * cancel pairs that the moving pair meets several edges away (not in the seed;
 * with the pairs of two rotations only, issue 4's organic inputs simplified to
 * 1/4 by `qcoarsen()` kept about 90.6 % ideal vertices, and 92.7-93.2 % with the
 * default chains). The search from one edge applies at most 1,000 rotations.
 *
 * When no detour is found either, a sweep of wide detours follows (not in the
 * seed): chains of up to `max_wide_detour_chain_length` rotations whose
 * intermediate states may have two irregular vertices more than before. They
 * move a lone irregular vertex (one whose neighbours are all regular), which
 * every single rotation next to it makes two irregular vertices worse, to an
 * irregular vertex of the opposite sign. This search runs on the connectivity
 * alone (its rotations pass the combinatorial checks of `rotate_quad_edge()`,
 * move no vertex and are undone exactly), with a table of the states already
 * expanded, at most 1,000 of them from one edge; a chain it completes is undone
 * and applied again with the checked rotations, and is undone for good when one
 * of them is refused. A search that failed is repeated in the next sweep only
 * when a rotation was kept within 8 edges of it. On issue 4's inputs simplified
 * to 1/4 by `qcoarsen()` with `max_wide_detour_chain_length(10)`, which adds them
 * in a last round (they are off there by default), the ideal vertices went from
 * 92.7 % to 94.7 % on average (fandisk with features 91.3 -> 92.9 %); QMS, which
 * uses them by default, to 1/4 of the semi-regular spot: 90.9 -> 92.6 %.
 * The chains bound no chordal error: `qcoarsen()` adds its own guard.
 *
 * The sweeps stop when no kind applies anything or after
 * `number_of_iterations` sweeps. Every kept rotation or chain decreases the
 * sum, over the mesh, of the number of irregular vertices and of the squared
 * deviations (two non-negative integers, neither grows and one shrinks), so
 * the process terminates.
 * The rotation moves the free ends of the rotated edge to the centroid of
 * their neighbours (see `rotate_quad_edge()`); no other vertex moves.
 *
 * <b>Quality guard</b> (not in the seed): a rotation that the operator accepts
 * is still refused when the worst scaled Jacobian of its two new quads and of
 * the quads around its moved ends would fall below `min(0.2, the worst of
 * them before)`: near a straight feature line, the valence rule alone rotates
 * edges into quads with a flat corner (fandisk remeshed to 5,000 quads: the
 * base mesh went from no quad below 0.1 to 7, each split into children with a
 * corner of almost 180 degrees). The corners between two feature or border
 * edges of the two quads are compared on their own (as in `qcoarsen()`: a bad
 * quad must not excuse a flat corner that no smoothing can move), against
 * `min(0.3, the worst of them before)`, the bound of the deletions: with 0.2,
 * the rotations left corners of 0.23 between two feature edges on the fandisk
 * split (see the manual). When the worst corner after is below 0.2, the
 * number of corners below 0.2 may not grow either: a worst corner kept as bad
 * as before does not excuse more bad corners (on the QMS base of `anchor.off`
 * remeshed to 5,000 quads, a rotation next to a flat corner on a straight
 * feature line made a quad of four nearly collinear vertices, whose children
 * were folded onto their neighbours). Every rotation of a chain is guarded,
 * and undoing one restores the previous quads.
 * Deterministic: edges are visited in the order of `edges(pmesh)`.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph` (tested with `Surface_mesh` and `Polyhedron_3`)
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{number_of_iterations} \cgalParamDescription{the maximum number of sweeps} \cgalParamDefault{8} \cgalParamNEnd
 *   \cgalParamNBegin{max_neutral_chain_length} \cgalParamDescription{the longest chain of neutral rotations and its
 *     improving last rotation (2: the pairs of a neutral and an improving rotation only; 0 or 1: no chains)}
 *     \cgalParamDefault{25} \cgalParamNEnd
 *   \cgalParamNBegin{max_detour_chain_length} \cgalParamDescription{the longest chain whose intermediate states
 *     have one more irregular vertex (0 or 1: no detours)} \cgalParamDefault{10} \cgalParamNEnd
 *   \cgalParamNBegin{max_wide_detour_chain_length} \cgalParamDescription{the longest chain whose intermediate states
 *     have up to two more irregular vertices (0 or 1: no wide detours)} \cgalParamDefault{10} \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map} \cgalParamDescription{feature edges, never rotated} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`} \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns the number of applied rotations (every rotation of a kept chain; the
 *          rotations of a chain that was undone are not counted).
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::size_t improve_valences_by_edge_rotations(PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  return internal::improve_valences_by_edge_rotations_if(pmesh, np, [](const auto&) { return true; });
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_IMPROVE_VALENCES_H
