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

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_QUALITY_GUARD_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_QUALITY_GUARD_H

#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/collapse_polychord.h>
#include <CGAL/Quad_mesh_processing/rotate_quad_edge.h>
#include <CGAL/Quad_mesh_processing/statistics.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/refinement_helpers.h>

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
  bool acceptable(double bound = default_quality_bound) const { return after >= (std::min)(bound, before); }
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
// through a removed doublet count before, the quad merged from them counts after.
template <typename PolygonMesh, typename VPM, typename Point>
Quality_change diagonal_collapse_quality(const Diagonal_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm,
                                         const VPM& vpm)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  Quality_change q;
  const typename GTr::face_descriptor f0 = face(plan.h, pm);
  for(vertex_descriptor x : { plan.a, plan.c })
    for(halfedge_descriptor k : CGAL::halfedges_around_target(x, pm))
    {
      if(is_border(k, pm) || face(k, pm) == f0) continue;
      std::array<Point, 4> p, pn;
      bool through_doublet = false;
      halfedge_descriptor t = k;
      for(std::size_t i = 0; i < 4; ++i, t = next(t, pm))
      {
        const vertex_descriptor w = target(t, pm);
        if((plan.doublet_b && w == plan.b) || (plan.doublet_d && w == plan.d)) through_doublet = true;
        p[i] = get(vpm, w);
        pn[i] = (w == plan.a || w == plan.c) ? plan.position : p[i];
      }
      q.before = (std::min)(q.before, scaled_jacobian(p));
      if(!through_doublet) q.after = (std::min)(q.after, scaled_jacobian(pn));
    }
  for(int i = 0; i < 2; ++i)
  {
    if(!(i == 0 ? plan.doublet_b : plan.doublet_d)) continue;
    const auto& m = i == 0 ? plan.merged_b : plan.merged_d;
    const std::array<Point, 4> p = { plan.position, get(vpm, m[1]), get(vpm, m[2]), get(vpm, m[3]) };
    q.after = (std::min)(q.after, scaled_jacobian(p));
  }
  return q;
}

// The quads of a planned polychord collapse: before, the strip and the faces around the merged
// vertices (every quad with a moving corner); after, the faces that replace them, at the
// planned positions.
template <typename PolygonMesh, typename VPM, typename Point>
Quality_change polychord_collapse_quality(const Polychord_collapse_plan<PolygonMesh, Point>& plan, const PolygonMesh& pm,
                                          const VPM& vpm)
{
  Quality_change q;
  for(const auto* faces : { &plan.strip_faces, &plan.region })
    for(auto f : *faces)
      if(is_quad_face(f, pm)) q.before = (std::min)(q.before, scaled_jacobian(quad_points<VPM>(f, pm, vpm)));
  auto position_of = [&](std::size_t r) -> Point {
    auto it = plan.position.find(r);
    return it != plan.position.end() ? it->second : Point(get(vpm, plan.local[r]));
  };
  for(const auto& F : plan.final_faces)
  {
    const std::array<Point, 4> p = { position_of(F[0]), position_of(F[1]), position_of(F[2]), position_of(F[3]) };
    q.after = (std::min)(q.after, scaled_jacobian(p));
  }
  return q;
}

// The quads of a planned local rebuild (the quad edge merge): before, the replaced region
// and the outside quads with a moving corner; after, the new quads and those outside quads
// with their corners at the planned positions.
template <typename PolygonMesh, typename VPM, typename Point>
Quality_change local_rebuild_quality(const Local_rebuild<PolygonMesh, Point>& plan, const PolygonMesh& pm, const VPM& vpm)
{
  Quality_change q;
  for(auto f : plan.region) q.before = (std::min)(q.before, scaled_jacobian(quad_points<VPM>(f, pm, vpm)));
  for(const auto& Q : plan.quads)
  {
    const std::array<Point, 4> p = { plan.pos[std::size_t(Q[0])], plan.pos[std::size_t(Q[1])], plan.pos[std::size_t(Q[2])],
                                     plan.pos[std::size_t(Q[3])] };
    q.after = (std::min)(q.after, scaled_jacobian(p));
  }
  for(std::size_t i = 0; i < plan.vd.size(); ++i)
  {
    if(!plan.moved[i] || plan.is_new(int(i)) || plan.removed[i]) continue;
    for(auto h : CGAL::halfedges_around_target(plan.vd[i], pm))
    {
      if(is_border(h, pm)) continue;
      const auto g = face(h, pm);
      if(std::find(plan.region.begin(), plan.region.end(), g) != plan.region.end()) continue;
      q.before = (std::min)(q.before, scaled_jacobian(quad_points<VPM>(g, pm, vpm)));
      q.after = (std::min)(q.after, scaled_jacobian(plan.new_corners(g, pm, vpm)));
    }
  }
  return q;
}

// The two quads of a planned edge rotation and the outside quads whose corners move.
template <typename PolygonMesh, typename Point>
Quality_change edge_rotation_quality(const Edge_rotation_plan<PolygonMesh, Point>& plan)
{
  Quality_change q;
  for(const auto& p : plan.old_quads) q.before = (std::min)(q.before, scaled_jacobian(p));
  for(const auto& p : plan.new_quads) q.after = (std::min)(q.after, scaled_jacobian(p));
  return q;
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

} // namespace Operators
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_QUALITY_GUARD_H
