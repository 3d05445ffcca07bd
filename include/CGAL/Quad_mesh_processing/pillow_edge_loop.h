// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_PILLOW_EDGE_LOOP_H
#define CGAL_QUAD_MESH_PROCESSING_PILLOW_EDGE_LOOP_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/refinement_helpers.h>

#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * polychord pillowing (seed section 6.1.1): the mesh is cut along the edge
 * path `halfedges` and the gap is filled with one layer of quads, so that a
 * new polychord runs along the path.
 *
 * `halfedges` is `h_0, ..., h_{k-1}` with `target(h_i) == source(h_{i+1})`,
 * either a closed loop (`target(h_{k-1}) == source(h_0)`, `k >= 3`) of
 * interior edges, or an open path of interior edges from a border vertex to a
 * border vertex whose other vertices are interior. The path must be simple
 * (no vertex visited twice). The side of the faces `face(h_i)` is the
 * "inside": each vertex `v_i` of the path is duplicated into `w_i`, which
 * takes over the corners of the inside faces at `v_i`; the new quads are
 * `(v_i, v_{i+1}, w_{i+1}, w_i)`. A closed loop of length `k` adds `k`
 * vertices and `k` quads; an open path of `k` edges adds `k + 1` vertices and
 * `k` quads (its two end rungs are new border edges, the number of boundary
 * loops does not change). Old vertices keep their valence plus one (the
 * rung), minus the inside edges they hand over to their copy.
 *
 * Placement: an interior path vertex `v` is copied to
 * `w = v + (c - v) / 2`, where `c` is the mean of the vertex centroids of its
 * inside faces (about a quarter of the adjacent edge lengths into the inside
 * on a regular mesh); a border end slides a quarter of the way along its
 * inside border edge, so that the boundary keeps its shape.
 *
 * Constrained edges: a constrained path edge stays constrained on the
 * outside copy `(v_i, v_{i+1})`; constrained inside edges move with the
 * inside faces to the copies. Rungs and the inside copies of path edges are
 * not constrained. This keeps the topology of the feature graph unless a
 * path vertex has constrained edges both inside and elsewhere, which is refused.
 *
 * The operation is transactional. It is refused with
 * - `invalid_input`: the sequence is empty, contains a null halfedge, is not
 *   consecutive, not simple, a closed loop of fewer than 3 edges, or an open
 *   path whose ends are not border vertices;
 * - `boundary`: a path edge is a border edge, an interior path vertex of an open path
 *   is on the boundary, or the inside of a closed loop touches the boundary at a path vertex;
 * - `not_quad`: an inside face is not a quad;
 * - `feature_violation`: a path vertex has constrained edges both among its inside edges and
 *   among its other edges;
 * - `inversion`: a new or modified quad would fail the exact corner test of
 *   `collapse_diagonal()` against its own reference normal or the reference
 *   normal of the inside face it comes from;
 * - `topology_change` or `degenerate`: the local validation of the result failed
 *   (e.g. a quad would share two edges with another one).
 *
 * The cost is proportional to the sum of the valences of the path vertices.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \tparam HalfedgeRange a range of `boost::graph_traits<PolygonMesh>::halfedge_descriptor`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param halfedges the path, oriented so that the faces to pillow into are `face(h_i)`
 * \param pmesh the quad mesh
 * \param np optional named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class providing `Orientation_3`,
 *                           `Construct_translated_point_3` and `Vector_3`}
 *     \cgalParamDefault{a \cgal Kernel deduced from the point type}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{a read-write property map with `bool` values marking the feature edges}
 *     \cgalParamDefault{no edge is constrained}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns an `Operation_result` that converts to `true` iff the pillow was inserted.
 */
template <typename PolygonMesh, typename HalfedgeRange, typename CGAL_NP_TEMPLATE_PARAMETERS>
Operation_result pillow_edge_loop(const HalfedgeRange& halfedges, PolygonMesh& pmesh,
                                  const CGAL_NP_CLASS& np = parameters::default_values())
{
  using namespace internal::Operators;
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::edge_descriptor edge_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef Operator_parameters<PolygonMesh, CGAL_NP_CLASS> P;
  typedef typename boost::property_traits<typename P::VPM>::value_type Point;
  P prm(pmesh, np);
  const PolygonMesh& pm = pmesh;

  std::vector<halfedge_descriptor> H(std::begin(halfedges), std::end(halfedges));
  const std::size_t k = H.size();
  if(k == 0) return refuse(Operation_status::invalid_input, "pillow_edge_loop: the path is empty");
  for(halfedge_descriptor x : H)
    if(x == GTr::null_halfedge()) return refuse(Operation_status::invalid_input, "pillow_edge_loop: null halfedge");
  for(std::size_t i = 0; i + 1 < k; ++i)
    if(target(H[i], pm) != source(H[i + 1], pm))
      return refuse(Operation_status::invalid_input, "pillow_edge_loop: the halfedges are not consecutive");
  const bool closed = target(H[k - 1], pm) == source(H[0], pm);
  if(closed && k < 3) return refuse(Operation_status::invalid_input, "pillow_edge_loop: a closed loop needs at least 3 edges");
  std::vector<vertex_descriptor> V; // v_0 .. v_{k-1} (closed) or v_0 .. v_k (open)
  for(halfedge_descriptor x : H) V.push_back(source(x, pm));
  if(!closed) V.push_back(target(H[k - 1], pm));
  {
    std::unordered_set<vertex_descriptor> vs(V.begin(), V.end());
    if(vs.size() != V.size()) return refuse(Operation_status::invalid_input, "pillow_edge_loop: the path is not simple");
  }
  for(halfedge_descriptor x : H)
    if(is_border(x, pm) || is_border(opposite(x, pm), pm))
      return refuse(Operation_status::boundary, "pillow_edge_loop: a path edge is a border edge");
  if(!closed)
  {
    if(!is_border_vertex(V.front(), pm) || !is_border_vertex(V.back(), pm))
      return refuse(Operation_status::invalid_input, "pillow_edge_loop: an open path must go from border vertex to border vertex");
    for(std::size_t i = 1; i + 1 < V.size(); ++i)
      if(is_border_vertex(V[i], pm))
        return refuse(Operation_status::boundary, "pillow_edge_loop: an inner vertex of the open path is on the boundary");
  }
  std::unordered_set<edge_descriptor> path_edges;
  for(halfedge_descriptor x : H) path_edges.insert(edge(x, pm));

  // Inside fans: halfedges entering v_i whose face corner at v_i is inside.
  const std::size_t nv = V.size();
  std::vector<std::vector<halfedge_descriptor>> fan(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    std::vector<halfedge_descriptor>& F = fan[i];
    const bool has_in = closed || i > 0, has_out = closed || i + 1 < nv;
    if(has_in)
    {
      const halfedge_descriptor hin = H[(i + k - 1) % k];
      halfedge_descriptor g = hin;
      for(std::size_t guard = 0;; ++guard)
      {
        F.push_back(g);
        if(has_out && next(g, pm) == H[i]) break;
        const halfedge_descriptor o = opposite(next(g, pm), pm);
        if(is_border(o, pm))
        {
          if(has_out) return refuse(Operation_status::boundary, "pillow_edge_loop: the inside touches the boundary at a path vertex");
          break;
        }
        g = o;
        if(guard > 100000 || g == hin) return refuse(Operation_status::invalid_input, "pillow_edge_loop: inconsistent orientation");
      }
    }
    else
    {
      halfedge_descriptor g = prev(H[0], pm);
      for(std::size_t guard = 0;; ++guard)
      {
        F.push_back(g);
        if(is_border(opposite(g, pm), pm)) break;
        g = prev(opposite(g, pm), pm);
        if(guard > 100000) return refuse(Operation_status::invalid_input, "pillow_edge_loop: inconsistent orientation");
      }
    }
  }

  Local_rebuild<PolygonMesh, Point> plan;
  std::unordered_map<halfedge_descriptor, int> corner_to_w; // entering halfedge (inside corner) -> w id
  std::unordered_set<face_descriptor> region_set;
  std::vector<int> vid(nv), wid(nv);
  for(std::size_t i = 0; i < nv; ++i) vid[i] = plan.id(V[i], prm.vpm);
  for(std::size_t i = 0; i < nv; ++i)
  {
    // features: inside edges vs the others
    std::unordered_set<edge_descriptor> inside;
    for(halfedge_descriptor g : fan[i])
      if(!path_edges.count(edge(g, pm))) inside.insert(edge(g, pm));
    if(!closed && i + 1 == nv) inside.insert(edge(next(fan[i].back(), pm), pm)); // inside border edge at the last end
    bool fin = false, fout = false;
    for(halfedge_descriptor g : CGAL::halfedges_around_target(V[i], pm))
    {
      if(!get(prm.ecm, edge(g, pm))) continue;
      (inside.count(edge(g, pm)) ? fin : fout) = true;
    }
    if(fin && fout)
      return refuse(Operation_status::feature_violation, "pillow_edge_loop: a path vertex has constrained edges inside and outside");
    // placement
    const Point pv = get(prm.vpm, V[i]);
    Point pw;
    if(!closed && (i == 0 || i + 1 == nv))
    {
      // the inside border edge at the end
      const halfedge_descriptor gb = fan[i].back();
      const vertex_descriptor u = (i == 0) ? source(gb, pm) : target(next(gb, pm), pm);
      const Point pu = get(prm.vpm, u);
      pw = CGAL::barycenter(pv, 0.75, pu, 0.25);
    }
    else
    {
      double c[3] = { 0., 0., 0. };
      std::size_t n = 0;
      for(halfedge_descriptor g : fan[i])
        for(halfedge_descriptor kk : CGAL::halfedges_around_face(g, pm))
        {
          const Point p = get(prm.vpm, target(kk, pm));
          for(int j = 0; j < 3; ++j) c[j] += CGAL::to_double(p[j]);
          ++n;
        }
      const double pvd[3] = { CGAL::to_double(pv[0]), CGAL::to_double(pv[1]), CGAL::to_double(pv[2]) };
      pw = Point(0.5 * (pvd[0] + c[0] / double(n)), 0.5 * (pvd[1] + c[1] / double(n)), 0.5 * (pvd[2] + c[2] / double(n)));
    }
    wid[i] = plan.new_vertex(pw);
    for(halfedge_descriptor g : fan[i])
    {
      if(!corner_to_w.emplace(g, wid[i]).second)
        return refuse(Operation_status::topology_change, "pillow_edge_loop: a face corner is inside at two path vertices");
      const face_descriptor f = face(g, pm);
      if(!is_quad_face(f, pm)) return refuse(Operation_status::not_quad, "pillow_edge_loop: an inside face is not a quad");
      if(region_set.insert(f).second) plan.region.push_back(f);
    }
  }

  // Relabeled inside faces.
  auto tid = [&](halfedge_descriptor g) -> int { // id of the corner at target(g) in face(g)
    auto it = corner_to_w.find(g);
    return it != corner_to_w.end() ? it->second : plan.id(target(g, pm), prm.vpm);
  };
  std::unordered_map<edge_descriptor, std::size_t> path_index;
  for(std::size_t i = 0; i < k; ++i) path_index.emplace(edge(H[i], pm), i);
  for(face_descriptor f : plan.region)
  {
    std::vector<int> cyc;
    for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(f, pm), pm)) cyc.push_back(tid(prev(g, pm)));
    for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(f, pm), pm))
    {
      const bool fl = get(prm.ecm, edge(g, pm));
      auto pi = path_index.find(edge(g, pm));
      if(pi != path_index.end())
      {
        const std::size_t i = pi->second;
        plan.set_flag(vid[i], vid[(i + 1) % nv], fl); // outside copy keeps the flag
        if(g != H[i]) plan.set_flag(tid(prev(g, pm)), tid(g), fl); // the path edge seen from its outside face
      }
      else
        plan.set_flag(tid(prev(g, pm)), tid(g), fl);
    }
    plan.add_quad(cyc[0], cyc[1], cyc[2], cyc[3], { f });
  }
  // The pillow quads.
  for(std::size_t i = 0; i < k; ++i)
  {
    const std::size_t j = (i + 1) % nv;
    plan.add_quad(vid[i], vid[j], wid[j], wid[i], { face(H[i], pm) });
    plan.set_flag(vid[i], wid[i], false);
    plan.set_flag(wid[i], wid[j], false);
  }
  Operation_result r = plan.validate(pm, prm.vpm, prm.gt, "pillow_edge_loop");
  if(!r) return r;
  plan.commit(pmesh, prm.vpm, prm.ecm);
  return r;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_PILLOW_EDGE_LOOP_H
