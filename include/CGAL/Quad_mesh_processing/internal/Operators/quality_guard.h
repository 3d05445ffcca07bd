// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// The quality guard of the simplification algorithms (not in the seed): the
// worst scaled Jacobian of the quads that a planned deletion creates or
// changes, against the worst of the quads it replaces. QMS and qCoarsen
// refuse a planned collapse or merge when the first falls below
// min(bound, the second): an operation may keep a bad quad bad, but may not
// make a good region bad (a flat corner between two feature edges, a quad
// alone on one side of a straight line).
//
// Structural corners (structural_corners.h) are compared on their own.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_QUALITY_GUARD_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_QUALITY_GUARD_H

#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/collapse_polychord.h>
#include <CGAL/Quad_mesh_processing/rotate_quad_edge.h>
#include <CGAL/Quad_mesh_processing/statistics.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/refinement_helpers.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/structural_corners.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Operators {

// Worst scaled Jacobians of the quads an operation replaces (before) and of the quads it
// leaves in their place (after); 1 for an empty set.
struct Quality_change
{
  double before = 1.;
  double after = 1.;
  // the worst corner terms of scaled_jacobian() between two constrained edges (1: none, or not measured)
  double structural_before = 1.;
  double structural_after = 1.;
  // the corners below default_rotation_quality_bound (counted by edge_rotation_quality() only)
  std::size_t low_before = 0;
  std::size_t low_after = 0;
  bool acceptable(double bound = default_quality_bound) const { return acceptable(bound, bound); }
  // with a bound of its own for the structural corners
  bool acceptable(double bound, double structural_bound) const
  {
    return after >= (std::min)(bound, before) && structural_after >= (std::min)(structural_bound, structural_before);
  }
};

// A vertex on a feature edge or on the border.
template <typename PolygonMesh, typename ECM>
bool is_constrained_vertex(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pm, const ECM& ecm)
{
  return is_feature_vertex(v, pm, ecm) || internal::is_boundary_vertex(v, pm);
}

// Whether a planned deletion touches a feature curve or the border: a vertex of the quads
// around the merged pair (quad vertex merge), or any vertex the plan met (polychord collapse),
// is a constrained vertex.
template <typename PolygonMesh, typename ECM, typename Point>
bool touches_constraints(const Diagonal_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm, const ECM& ecm)
{
  for(auto x : { plan.a, plan.c })
    for(auto k : CGAL::halfedges_around_target(x, pm))
    {
      if(is_border(k, pm)) return true;
      for(auto w : CGAL::vertices_around_face(k, pm))
        if(is_constrained_vertex(w, pm, ecm)) return true;
    }
  return false;
}

template <typename PolygonMesh, typename ECM, typename Point>
bool touches_constraints(const Polychord_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm, const ECM& ecm)
{
  for(auto v : plan.local)
    if(is_constrained_vertex(v, pm, ecm)) return true;
  return false;
}

// The quads around the merged pair of a planned quad vertex merge (without the merged quad):
// before with their corners, after with the merged vertex at the planned position; the two quads
// through a removed doublet count before, the quad merged from them counts after. With `ecm`,
// also the structural corners of the quads around the pair (the edges keep their flags; the two
// edges to b, resp. d, become one with the union of their flags) and of the quads merged from
// doublets.
template <typename PolygonMesh, typename VPM, typename Point, typename ECM>
Quality_change diagonal_collapse_quality(const Diagonal_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm,
                                         const VPM& vpm, const ECM* ecm)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  Quality_change q;
  const typename GTr::face_descriptor f0 = face(plan.h, pm);
  const bool flag_b = plan.feature_ab || plan.feature_cb, flag_d = plan.feature_ad || plan.feature_cd;
  for(vertex_descriptor x : { plan.a, plan.c })
    for(halfedge_descriptor k : CGAL::halfedges_around_target(x, pm))
    {
      if(is_border(k, pm) || face(k, pm) == f0) continue;
      std::array<Point, 4> p, pn;
      std::array<bool, 4> cb{ { false, false, false, false } }, ca = cb;
      bool through_doublet = false;
      halfedge_descriptor t = k;
      for(std::size_t i = 0; i < 4; ++i, t = next(t, pm))
      {
        const vertex_descriptor w = target(t, pm);
        if((plan.doublet_b && w == plan.b) || (plan.doublet_d && w == plan.d)) through_doublet = true;
        p[i] = get(vpm, w);
        pn[i] = (w == plan.a || w == plan.c) ? plan.position : p[i];
        if(ecm)
        {
          // the edge w -> target(next(t))
          const halfedge_descriptor g = next(t, pm);
          cb[i] = is_constrained_edge(g, pm, *ecm);
          const vertex_descriptor u = source(g, pm), v = target(g, pm);
          const bool merged_end = u == plan.a || u == plan.c || v == plan.a || v == plan.c;
          if(merged_end && (u == plan.b || v == plan.b)) ca[i] = cb[i] || flag_b;
          else if(merged_end && (u == plan.d || v == plan.d)) ca[i] = cb[i] || flag_d;
          else ca[i] = cb[i];
        }
      }
      q.before = (std::min)(q.before, scaled_jacobian(p));
      if(!through_doublet) q.after = (std::min)(q.after, scaled_jacobian(pn));
      if(ecm)
      {
        q.structural_before = (std::min)(q.structural_before, worst_structural_corner(p, cb));
        if(!through_doublet) q.structural_after = (std::min)(q.structural_after, worst_structural_corner(pn, ca));
      }
    }
  for(int i = 0; i < 2; ++i)
  {
    if(!(i == 0 ? plan.doublet_b : plan.doublet_d)) continue;
    const auto& m = i == 0 ? plan.merged_b : plan.merged_d;
    const std::array<Point, 4> p = { plan.position, get(vpm, m[1]), get(vpm, m[2]), get(vpm, m[3]) };
    q.after = (std::min)(q.after, scaled_jacobian(p));
    if(!ecm) continue;
    // its edges exist: m[1] and m[3] are joined to a or to c (the merged vertex m[0])
    auto flag = [&](vertex_descriptor u, vertex_descriptor v) {
      const std::pair<halfedge_descriptor, bool> e = halfedge(u, v, pm);
      return e.second && is_constrained_edge(e.first, pm, *ecm);
    };
    const std::array<bool, 4> c = { flag(plan.a, m[1]) || flag(plan.c, m[1]), flag(m[1], m[2]), flag(m[2], m[3]),
                                    flag(m[3], plan.a) || flag(m[3], plan.c) };
    q.structural_after = (std::min)(q.structural_after, worst_structural_corner(p, c));
  }
  return q;
}

template <typename PolygonMesh, typename VPM, typename Point>
Quality_change diagonal_collapse_quality(const Diagonal_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm,
                                         const VPM& vpm)
{
  return diagonal_collapse_quality(
      plan, pm, vpm,
      static_cast<const Static_boolean_property_map<typename boost::graph_traits<PolygonMesh>::edge_descriptor, false>*>(nullptr));
}

// The quads a planned deletion replaces (`before`, with their corners) and the quads it leaves
// in their place (`after`, at the planned positions), as corner arrays: the measure of the
// quality guard and of the error bound of the simplification algorithms (Erosion_guard). For a
// polychord collapse: before, the strip and the faces around the merged vertices (every quad with
// a moving corner); after, the faces that replace them.
template <typename PolygonMesh, typename VPM, typename Point>
void planned_quads(const Polychord_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm, const VPM& vpm,
                   std::vector<std::array<Point, 4>>& before, std::vector<std::array<Point, 4>>& after)
{
  before.clear();
  after.clear();
  for(const auto* faces : { &plan.strip_faces, &plan.region })
    for(auto f : *faces)
      if(is_quad_face(f, pm)) before.push_back(quad_points<VPM>(f, pm, vpm));
  auto position_of = [&](std::size_t r) -> Point {
    auto it = plan.position.find(r);
    return it != plan.position.end() ? it->second : Point(get(vpm, plan.local[r]));
  };
  for(const auto& F : plan.final_faces)
    after.push_back({ { position_of(F[0]), position_of(F[1]), position_of(F[2]), position_of(F[3]) } });
}

template <typename PolygonMesh, typename VPM, typename Point>
Quality_change polychord_collapse_quality(const Polychord_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm,
                                          const VPM& vpm)
{
  std::vector<std::array<Point, 4>> before, after;
  planned_quads(plan, pm, vpm, before, after);
  Quality_change q;
  for(const auto& p : before) q.before = (std::min)(q.before, scaled_jacobian(p));
  for(const auto& p : after) q.after = (std::min)(q.after, scaled_jacobian(p));
  return q;
}

// The quads of a planned local rebuild (the quad edge merge): before, the replaced region
// and the outside quads with a moving corner; after, the new quads and those outside quads
// with their corners at the planned positions. With `ecm` (not null), also their structural corners (the
// flags of the new quads' edges: a kept edge keeps its own, a new one takes the plan's flag, or
// is a border edge when no new quad is on its other side). Call after plan.validate().
template <typename PolygonMesh, typename VPM, typename Point, typename ECM>
Quality_change local_rebuild_quality(const Local_rebuild<PolygonMesh, Point>& plan, const PolygonMesh& pm, const VPM& vpm,
                                     const ECM* ecm)
{
  Quality_change q;
  for(auto f : plan.region)
  {
    const std::array<Point, 4> p = quad_points<VPM>(f, pm, vpm);
    q.before = (std::min)(q.before, scaled_jacobian(p));
    if(ecm) q.structural_before = (std::min)(q.structural_before, worst_structural_corner(p, constrained_edges(f, pm, *ecm)));
  }
  for(const auto& Q : plan.quads)
  {
    const std::array<Point, 4> p = { plan.pos[std::size_t(Q[0])], plan.pos[std::size_t(Q[1])], plan.pos[std::size_t(Q[2])],
                                     plan.pos[std::size_t(Q[3])] };
    q.after = (std::min)(q.after, scaled_jacobian(p));
    if(!ecm) continue;
    std::array<bool, 4> c{ { false, false, false, false } };
    for(std::size_t i = 0; i < 4; ++i)
    {
      const int u = Q[i], v = Q[(i + 1) % 4];
      if(const auto* kh = plan.kept.find(directed_key(u, v))) { c[i] = is_constrained_edge(*kh, pm, *ecm); continue; }
      const bool* fl = plan.edge_flags.find(undirected_key(u, v));
      bool twin = false; // a new quad on the other side
      for(const auto& R : plan.quads)
        for(std::size_t j = 0; j < 4 && !twin; ++j) twin = R[j] == v && R[(j + 1) % 4] == u;
      c[i] = (fl && *fl) || !twin;
    }
    q.structural_after = (std::min)(q.structural_after, worst_structural_corner(p, c));
  }
  for(std::size_t i = 0; i < plan.vd.size(); ++i)
  {
    if(!plan.moved[i] || plan.is_new(int(i)) || plan.removed[i]) continue;
    for(auto h : CGAL::halfedges_around_target(plan.vd[i], pm))
    {
      if(is_border(h, pm)) continue;
      const auto g = face(h, pm);
      if(std::find(plan.region.begin(), plan.region.end(), g) != plan.region.end()) continue;
      const std::array<Point, 4> p = quad_points<VPM>(g, pm, vpm), pn = plan.new_corners(g, pm, vpm);
      q.before = (std::min)(q.before, scaled_jacobian(p));
      q.after = (std::min)(q.after, scaled_jacobian(pn));
      if(ecm)
      {
        const std::array<bool, 4> c = constrained_edges(g, pm, *ecm);
        q.structural_before = (std::min)(q.structural_before, worst_structural_corner(p, c));
        q.structural_after = (std::min)(q.structural_after, worst_structural_corner(pn, c));
      }
    }
  }
  return q;
}

// For a local rebuild (the quad edge merge): before, the replaced region and the outside quads
// with a moving corner (each once); after, the new quads and those outside quads with their
// corners at the planned positions. Call after plan.validate().
template <typename PolygonMesh, typename VPM, typename Point>
void planned_quads(const Local_rebuild<PolygonMesh, Point>& plan, const PolygonMesh& pm, const VPM& vpm,
                   std::vector<std::array<Point, 4>>& before, std::vector<std::array<Point, 4>>& after)
{
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  before.clear();
  after.clear();
  for(face_descriptor f : plan.region) before.push_back(quad_points<VPM>(f, pm, vpm));
  for(const auto& Q : plan.quads)
    after.push_back({ { plan.pos[std::size_t(Q[0])], plan.pos[std::size_t(Q[1])], plan.pos[std::size_t(Q[2])],
                        plan.pos[std::size_t(Q[3])] } });
  std::vector<face_descriptor> outside;
  for(std::size_t i = 0; i < plan.vd.size(); ++i)
  {
    if(!plan.moved[i] || plan.is_new(int(i)) || plan.removed[i]) continue;
    for(auto h : CGAL::halfedges_around_target(plan.vd[i], pm))
    {
      if(is_border(h, pm)) continue;
      const face_descriptor g = face(h, pm);
      if(std::find(plan.region.begin(), plan.region.end(), g) != plan.region.end() ||
         std::find(outside.begin(), outside.end(), g) != outside.end())
        continue;
      outside.push_back(g);
      before.push_back(quad_points<VPM>(g, pm, vpm));
      after.push_back(plan.new_corners(g, pm, vpm));
    }
  }
}

// The two quads of a planned edge rotation and the outside quads whose corners move, and the
// structural corners of the two old and the two new quads (the moved
// ends are neither feature nor border vertices, so the outside quads have none that moves).
template <typename PolygonMesh, typename Point, typename VPM, typename ECM>
Quality_change edge_rotation_quality(const Edge_rotation_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm,
                                     const VPM& vpm, const ECM& ecm)
{
  Quality_change q;
  auto measure = [](const std::array<Point, 4>& p, double& worst, std::size_t& low) {
    for(double x : internal::corner_scaled_jacobians(p))
    {
      worst = (std::min)(worst, x);
      if(x < default_rotation_quality_bound) ++low;
    }
  };
  for(const auto& p : plan.old_quads) measure(p, q.before, q.low_before);
  for(const auto& p : plan.new_quads) measure(p, q.after, q.low_after);
  std::array<bool, 6> c;
  for(std::size_t i = 0; i < 6; ++i) c[i] = is_constrained_edge(plan.H[i], pm, ecm);
  // old quads (hex0..hex3) and (hex3..hex0), new ones from hex[s] and hex[s+3]; the rotated
  // edge and the new diagonal are neither feature nor border edges
  for(std::size_t k = 0; k < 2; ++k)
  {
    const std::size_t o = 3 * k, n = std::size_t(plan.s) + 3 * k;
    std::array<bool, 4> co{ { c[o], c[o + 1], c[o + 2], false } }, cn{ { c[n % 6], c[(n + 1) % 6], c[(n + 2) % 6], false } };
    std::array<Point, 4> po;
    for(std::size_t i = 0; i < 4; ++i) po[i] = get(vpm, plan.hex[(o + i) % 6]);
    q.structural_before = (std::min)(q.structural_before, worst_structural_corner(po, co));
    q.structural_after = (std::min)(q.structural_after, worst_structural_corner(plan.new_quads[k], cn));
  }
  return q;
}

// The quality guard of the edge rotations (improve_valences_by_edge_rotations() and qCoarsen's
// own rotations): the two new quads and the outside quads whose corners move at least
// min(0.2, the worst before), and the structural corners of the new quads at least min(0.3, the
// worst of the old ones), the bound of the deletions and of the smoothing. A rotation's new
// structural corner is as permanent as a deletion's (no smoothing moves its three vertices off
// their curves), and 0.2 let corners of 0.245 and 0.229 through on fandisk (split, shuffled and
// simplified by qcoarsen() to 1/4 with its sharp edges: the worst quads of the results, against
// 0.300 with the bound of 0.3; see the manual). Below 0.2, the number of corners below 0.2 may
// not grow: next to a flat structural corner (worst before about 0), min(0.2, before) accepted a
// new quad of four nearly collinear vertices along a straight feature line of anchor.off's remesh
// base, whose split children were folded onto their neighbours (dihedral angles of 180 degrees).
template <typename PolygonMesh, typename Point, typename VPM, typename ECM>
bool rotation_quality_acceptable(const Edge_rotation_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm, const VPM& vpm,
                                 const ECM& ecm)
{
  const Quality_change q = edge_rotation_quality(plan, pm, vpm, ecm);
  return q.acceptable(default_rotation_quality_bound, default_quality_bound) &&
         (q.after >= default_rotation_quality_bound || q.low_after <= q.low_before);
}

// The guard's measure of a planned deletion, by the type of its plan (QMS's acceptance test).
template <typename PolygonMesh, typename VPM, typename Point>
Quality_change plan_quality(const Diagonal_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm, const VPM& vpm)
{
  return diagonal_collapse_quality(plan, pm, vpm);
}

template <typename PolygonMesh, typename VPM, typename Point>
Quality_change plan_quality(const Polychord_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm, const VPM& vpm)
{
  return polychord_collapse_quality(plan, pm, vpm);
}

// The quads of a planned quad vertex merge (see the polychord collapse's planned_quads(); the
// quality guard measures diagonal_collapse_quality() instead, without the merged quad): the
// quads around the merged pair, the merged quad and the quads through removed doublets before;
// the quads around the merged vertex and the quads merged from the doublets after.
template <typename PolygonMesh, typename VPM, typename Point>
void planned_quads(const Diagonal_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm, const VPM& vpm,
                   std::vector<std::array<Point, 4>>& before, std::vector<std::array<Point, 4>>& after)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  before.clear();
  after.clear();
  const typename GTr::face_descriptor f0 = face(plan.h, pm);
  std::vector<typename GTr::face_descriptor> seen;
  for(auto x : { plan.a, plan.c })
    for(auto k : CGAL::halfedges_around_target(x, pm))
    {
      if(is_border(k, pm)) continue;
      const typename GTr::face_descriptor g = face(k, pm);
      if(std::find(seen.begin(), seen.end(), g) != seen.end()) continue;
      seen.push_back(g);
      std::array<Point, 4> p, pn;
      bool through_doublet = false;
      auto t = halfedge(g, pm);
      for(std::size_t i = 0; i < 4; ++i, t = next(t, pm))
      {
        const auto w = target(t, pm);
        if((plan.doublet_b && w == plan.b) || (plan.doublet_d && w == plan.d)) through_doublet = true;
        p[i] = get(vpm, w);
        pn[i] = (w == plan.a || w == plan.c) ? plan.position : p[i];
      }
      before.push_back(p);
      if(g != f0 && !through_doublet) after.push_back(pn);
    }
  for(int i = 0; i < 2; ++i)
  {
    if(!(i == 0 ? plan.doublet_b : plan.doublet_d)) continue;
    const auto& m = i == 0 ? plan.merged_b : plan.merged_d;
    after.push_back({ { plan.position, Point(get(vpm, m[1])), Point(get(vpm, m[2])), Point(get(vpm, m[3])) } });
  }
}

// For an edge rotation: the plan's old and new quads (the rotated pair and the outside quads
// whose corners move).
template <typename PolygonMesh, typename VPM, typename Point>
void planned_quads(const Edge_rotation_plan<PolygonMesh, Point>& plan, const PolygonMesh&, const VPM&,
                   std::vector<std::array<Point, 4>>& before, std::vector<std::array<Point, 4>>& after)
{
  before = plan.old_quads;
  after = plan.new_quads;
}

// Does a planned change keep the error bound `bound` (an Erosion_guard; true when it is not
// active)? Its quads before and after come from planned_quads(), into the buffers `before` and
// `after`. The acceptance test of QMS and qCoarsen for their deletions and rotations.
template <typename Guard, typename Plan, typename PolygonMesh, typename VPM, typename Point>
bool plan_keeps_bound(Guard& bound, const Plan& plan, const PolygonMesh& pm, const VPM& vpm,
                      std::vector<std::array<Point, 4>>& before, std::vector<std::array<Point, 4>>& after)
{
  if(!bound.active()) return true;
  planned_quads(plan, pm, vpm, before, after);
  bound.set_before(before);
  return bound.keeps(after);
}

} // namespace Operators
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_QUALITY_GUARD_H
