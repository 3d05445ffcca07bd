// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_COLLAPSE_POLYCHORD_H
#define CGAL_QUAD_MESH_PROCESSING_COLLAPSE_POLYCHORD_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/refinement_helpers.h>
#include <CGAL/Quad_mesh_processing/vertex_placement.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Operators {

// The result of a simulated polychord collapse, in local vertex ids.
template <typename PolygonMesh, typename Point>
struct Polychord_collapse_plan
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;

  std::vector<halfedge_descriptor> crossed;          // all crossed halfedges, in order
  std::vector<halfedge_descriptor> strip;            // halfedges[i] with face(strip[i]) = faces[i]
  std::vector<vertex_descriptor> local;              // local id -> vertex
  std::vector<std::size_t> doublets;                 // class representatives removed as doublets
  std::unordered_map<vertex_descriptor, std::size_t> id; // vertex -> local id
  std::vector<std::size_t> rep;                      // local id -> representative (class) id
  std::map<std::size_t, Point> position;             // class representative -> new point
  std::map<std::pair<std::size_t, std::size_t>, bool> feature; // result edge (rep, rep) sorted -> flag
  std::size_t n_members = 0;                         // local ids [0, n_members) are the merged vertices
  bool self_intersecting = false;                    // committed by a local rebuild (Local_rebuild)
  std::vector<typename GTr::face_descriptor> strip_faces;  // distinct quads of the polychord
  std::vector<typename GTr::face_descriptor> region;       // the other faces around the merged vertices
  std::vector<std::array<std::size_t, 4>> final_faces;      // the faces replacing region (rep ids)
  std::vector<std::vector<std::size_t>> sources;            // final face -> indices in region it replaces
  std::vector<std::pair<std::size_t, std::vector<vertex_descriptor>>> groups; // class rep -> merged vertices
  std::size_t crossed_features = 0;                  // number of crossed feature edges (contracted)
  unsigned relaxation_steps = 0;                     // input: relax the free classes when the placement inverts a quad
};

// Position of the vertex replacing `group`: the placement's group shape, or the
// centroid when the placement has only a legacy shape of another operator.
template <typename Placement, typename PolygonMesh, typename VPM>
auto polychord_group_placement(const Placement& p, const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& g,
                               const PolygonMesh& pm, const VPM& vpm, int) -> decltype(p(g, pm, vpm))
{
  return p(g, pm, vpm);
}
template <typename Placement, typename PolygonMesh, typename VPM>
typename boost::property_traits<VPM>::value_type
polychord_group_placement(const Placement&, const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& g,
                          const PolygonMesh& pm, const VPM& vpm, long)
{
  return Centroid_placement()(g, pm, vpm);
}

// Number of feature edges incident to v (its valence in the feature graph).
template <typename PolygonMesh, typename ECM>
std::size_t feature_valence(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pm, const ECM& ecm)
{
  std::size_t n = 0;
  for(auto h : CGAL::halfedges_around_target(v, pm))
    if(get(ecm, edge(h, pm))) ++n;
  return n;
}

struct Small_union_find
{
  std::vector<std::size_t> p;
  std::size_t add() { p.push_back(p.size()); return p.size() - 1; }
  std::size_t find(std::size_t x) { while(p[x] != x) x = p[x] = p[p[x]]; return x; }
  void unite(std::size_t a, std::size_t b) { a = find(a); b = find(b); if(a != b) p[(std::max)(a, b)] = (std::min)(a, b); }
};

template <typename PolygonMesh, typename VPM, typename ECM, typename GT, typename Placement>
Operation_result check_collapse_polychord(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                          const PolygonMesh& pm, const VPM& vpm, const ECM& ecm, const GT& gt,
                                          const Placement& placement,
                                          Polychord_collapse_plan<PolygonMesh, typename boost::property_traits<VPM>::value_type>& plan)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename GTr::edge_descriptor edge_descriptor;
  typedef typename boost::property_traits<VPM>::value_type Point;
  typedef std::pair<std::size_t, std::size_t> Key;

  if(h == GTr::null_halfedge())
    return refuse(Operation_status::invalid_input, "collapse_polychord: null halfedge");
  if(is_border(h, pm) && is_border(opposite(h, pm), pm))
    return refuse(Operation_status::invalid_input, "collapse_polychord: the edge has no incident face");

  Polychord<PolygonMesh> pc;
  try { pc = polychord(h, pm); }
  catch(const Bad_input_error&) { return refuse(Operation_status::not_quad, "collapse_polychord: the polychord reaches a face that is not a quad"); }
  plan.self_intersecting = pc.is_self_intersecting;

  plan.crossed = pc.halfedges;
  plan.strip.assign(pc.halfedges.begin(), pc.halfedges.begin() + pc.faces.size());
  std::unordered_set<face_descriptor> strip_faces;
  for(face_descriptor f : pc.faces)
    if(strip_faces.insert(f).second) plan.strip_faces.push_back(f);
  // a quad where the polychord crosses itself is removed once (its four corners merge)
  const std::size_t n = plan.strip_faces.size();
  std::unordered_set<edge_descriptor> crossed_edges;
  for(halfedge_descriptor c : pc.halfedges) crossed_edges.insert(edge(c, pm));

  Small_union_find uf;
  std::set<std::size_t> free_classes; // classes placed by the placement policy
  auto lid = [&](vertex_descriptor v) {
    auto it = plan.id.find(v);
    if(it != plan.id.end()) return it->second;
    const std::size_t i = uf.add();
    plan.id.emplace(v, i);
    plan.local.push_back(v);
    return i;
  };

  // Classes of merged vertices. A crossed feature edge is contracted: its
  // curve loses that edge (seed 4.2.4.6, checked per class below).
  std::vector<std::pair<std::size_t, std::size_t>> crossed_feature; // local ids of crossed feature edges
  for(halfedge_descriptor c : pc.halfedges)
  {
    const std::size_t s = lid(source(c, pm)), t = lid(target(c, pm));
    if(get(ecm, edge(c, pm))) crossed_feature.emplace_back(s, t);
    uf.unite(s, t);
  }
  plan.crossed_features = crossed_feature.size();
  const std::size_t n_members = plan.local.size();
  plan.n_members = n_members;
  std::map<std::size_t, std::vector<std::size_t>> classes;
  for(std::size_t i = 0; i < n_members; ++i) classes[uf.find(i)].push_back(i);
  std::map<std::size_t, std::vector<std::pair<std::size_t, std::size_t>>> class_crossed_features;
  for(const auto& e : crossed_feature) class_crossed_features[uf.find(e.first)].push_back(e);
  std::unordered_set<edge_descriptor> border_crossed;
  for(halfedge_descriptor c : pc.halfedges)
    if(is_border_edge(c, pm)) border_crossed.insert(edge(c, pm));

  for(const auto& cl : classes)
  {
    std::vector<std::size_t> fpin, bpin;
    bool corner = false;
    for(std::size_t i : cl.second)
    {
      const std::size_t fval = feature_valence(plan.local[i], pm, ecm);
      if(fval > 0) fpin.push_back(i);
      if(fval > 0 && fval != 2) corner = true;
      if(is_border_vertex(plan.local[i], pm)) bpin.push_back(i);
    }
    // Feature rules (seed 4.2.4.6): the feature vertices of a class must be one
    // path of regular feature vertices (feature valence 2) joined by crossed
    // feature edges; the path is contracted to one vertex, so its curve loses
    // edges but keeps its end corners. A corner is never merged with another
    // feature vertex; a path that closes a cycle would make a feature loop vanish.
    std::vector<std::size_t> chain; // the path, in order, when fpin.size() > 1
    if(fpin.size() > 1)
    {
      if(corner)
        return refuse(Operation_status::feature_violation,
                      "collapse_polychord: a feature corner would be merged with another feature vertex");
      const auto& ce = class_crossed_features[cl.first];
      if(ce.size() >= fpin.size())
        return refuse(Operation_status::feature_violation, "collapse_polychord: a feature loop would collapse to a point");
      if(ce.size() + 1 != fpin.size())
        return refuse(Operation_status::feature_violation,
                      "collapse_polychord: two feature vertices not joined by a crossed feature edge would be merged");
      std::map<std::size_t, std::vector<std::size_t>> adj;
      for(const auto& e : ce) { adj[e.first].push_back(e.second); adj[e.second].push_back(e.first); }
      std::size_t start = fpin[0];
      for(std::size_t i : fpin)
        if(adj[i].size() == 1) { start = i; break; }
      std::size_t prev_v = start, cur = start;
      chain.push_back(start);
      while(chain.size() < fpin.size())
      {
        std::size_t nxt = cur;
        for(std::size_t w : adj[cur])
          if(w != prev_v || chain.size() == 1) { nxt = w; break; }
        if(nxt == cur || std::find(chain.begin(), chain.end(), nxt) != chain.end()) break;
        chain.push_back(nxt);
        prev_v = cur;
        cur = nxt;
      }
      if(chain.size() != fpin.size())
        return refuse(Operation_status::feature_violation,
                      "collapse_polychord: two feature vertices not joined by a crossed feature edge would be merged");
      if(!bpin.empty())
        return refuse(Operation_status::feature_violation,
                      "collapse_polychord: a contracted feature path would be merged with a boundary vertex");
    }
    if(bpin.size() > 1)
    {
      bool ok = false;
      if(cl.second.size() == 2 && bpin.size() == 2)
      {
        auto e = halfedge(plan.local[cl.second[0]], plan.local[cl.second[1]], pm);
        ok = e.second && border_crossed.count(edge(e.first, pm)) > 0;
      }
      if(!ok)
        return refuse(Operation_status::boundary, "collapse_polychord: two boundary vertices not joined by a border edge of the polychord would be merged");
    }
    // Placement: on the contracted feature path (its middle vertex, or the
    // midpoint of its middle edge), else at the feature vertex, else at the
    // boundary vertex, else from the placement policy.
    std::vector<vertex_descriptor> group;
    for(std::size_t i : cl.second) group.push_back(plan.local[i]);
    Point p;
    if(chain.size() > 1)
    {
      const std::size_t k = chain.size();
      if(k % 2 == 1) p = get(vpm, plan.local[chain[k / 2]]);
      else
      {
        const Point p0 = get(vpm, plan.local[chain[k / 2 - 1]]), p1 = get(vpm, plan.local[chain[k / 2]]);
        p = CGAL::midpoint(p0, p1);
      }
    }
    else if(!fpin.empty()) p = get(vpm, plan.local[fpin[0]]);
    else if(bpin.size() == 1) p = get(vpm, plan.local[bpin[0]]);
    else { p = polychord_group_placement(placement, group, pm, vpm, 0); free_classes.insert(cl.first); }
    if(!is_finite_point(p)) return refuse(Operation_status::invalid_input, "collapse_polychord: non-finite placement");
    plan.position[cl.first] = p;
    plan.groups.emplace_back(cl.first, std::move(group));
  }

  // Faces around merged vertices (the region R), their images, and the edges.
  std::vector<face_descriptor> region;
  std::unordered_set<face_descriptor> region_set;
  std::map<Key, std::vector<edge_descriptor>> edge_groups; // result key -> original non-crossed edges
  std::unordered_set<edge_descriptor> original_edges;       // edges incident to merged vertices
  for(std::size_t i = 0; i < n_members; ++i)
  {
    for(halfedge_descriptor g : CGAL::halfedges_around_target(plan.local[i], pm))
    {
      original_edges.insert(edge(g, pm));
      if(!is_border(g, pm) && !strip_faces.count(face(g, pm)) && region_set.insert(face(g, pm)).second)
        region.push_back(face(g, pm));
    }
  }
  for(face_descriptor f : region)
  {
    if(!is_quad_face(f, pm))
      return refuse(Operation_status::not_quad, "collapse_polychord: a face next to the polychord is not a quad");
    for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(f, pm), pm)) lid(source(g, pm));
  }
  plan.rep.resize(plan.local.size());
  for(std::size_t i = 0; i < plan.local.size(); ++i) plan.rep[i] = uf.find(i);
  auto R = [&](vertex_descriptor v) { return plan.rep[plan.id.at(v)]; };
  auto key = [](std::size_t a, std::size_t b) { return a < b ? Key(a, b) : Key(b, a); };

  for(edge_descriptor e : original_edges)
  {
    if(crossed_edges.count(e)) continue;
    const std::size_t a = R(source(e, pm)), b = R(target(e, pm));
    if(a == b) return refuse(Operation_status::topology_change, "collapse_polychord: an edge that is not crossed would collapse");
    edge_groups[key(a, b)].push_back(e);
  }
  // Allowed coincidences: edges that become one must be chained by "the two side
  // edges of one quad of the strip" (a self-adjacent strip chains more than two),
  // the merged edge must keep one or two faces, and at most one of them is a feature.
  for(const auto& grp : edge_groups)
  {
    const std::size_t m = grp.second.size();
    std::size_t outside = 0, features = 0;
    for(edge_descriptor e : grp.second)
    {
      for(halfedge_descriptor s : { halfedge(e, pm), opposite(halfedge(e, pm), pm) })
        if(!is_border(s, pm) && !strip_faces.count(face(s, pm))) ++outside;
      if(get(ecm, e)) ++features;
    }
    if(outside == 0)
      return refuse(Operation_status::topology_change, "collapse_polychord: the strip is a bridge (a merged edge would have no face)");
    if(features > 1)
      return refuse(Operation_status::feature_violation, "collapse_polychord: two feature edges would be merged");
    if(m == 1) continue;
    Small_union_find chain;
    for(std::size_t i = 0; i < m; ++i) chain.add();
    for(std::size_t i = 0; i < m; ++i)
      for(std::size_t j = i + 1; j < m; ++j)
      {
        const halfedge_descriptor e0 = halfedge(grp.second[i], pm), e1 = halfedge(grp.second[j], pm);
        for(halfedge_descriptor s : { e0, opposite(e0, pm) })
        {
          if(is_border(s, pm) || !strip_faces.count(face(s, pm))) continue;
          for(halfedge_descriptor t : { e1, opposite(e1, pm) })
            if(!is_border(t, pm) && face(t, pm) == face(s, pm)) chain.unite(i, j);
        }
      }
    for(std::size_t i = 1; i < m; ++i)
      if(chain.find(i) != chain.find(0))
        return refuse(Operation_status::topology_change,
                      "collapse_polychord: two edges that are not sides of one quad would become one (Link condition)");
  }
  for(const auto& grp : edge_groups)
  {
    bool f = false;
    for(edge_descriptor e : grp.second) f = f || get(ecm, e);
    plan.feature[grp.first] = f;
  }

  // Result faces of the region, directed edges.
  std::vector<std::array<std::size_t, 4>> result(region.size());
  std::map<Key, std::size_t> directed; // (a, b) -> face index in result
  for(std::size_t k = 0; k < region.size(); ++k)
  {
    int i = 0;
    for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(region[k], pm), pm)) result[k][i++] = R(source(g, pm));
    for(int a = 0; a < 4; ++a)
      for(int b = a + 1; b < 4; ++b)
        if(result[k][a] == result[k][b])
          return refuse(Operation_status::degenerate, "collapse_polychord: a quad next to the polychord would visit a vertex twice");
    for(int a = 0; a < 4; ++a)
      if(!directed.emplace(Key(result[k][a], result[k][(a + 1) % 4]), k).second)
        return refuse(Operation_status::topology_change, "collapse_polychord: the result would have a non-manifold edge");
  }

  // Doublets created at merged vertices (interior vertices left with two quads)
  // are removed as part of the operation: their two quads become one.
  std::vector<std::array<std::size_t, 4>> final_faces;
  std::vector<std::vector<std::size_t>> sources; // final face -> region faces it replaces
  {
    std::vector<bool> merged_away(region.size(), false);
    std::map<std::size_t, std::vector<std::size_t>> faces_of;
    for(std::size_t k = 0; k < region.size(); ++k)
      for(int c = 0; c < 4; ++c)
        if(classes.count(result[k][c])) faces_of[result[k][c]].push_back(k);
    for(const auto& fo : faces_of)
    {
      if(fo.second.size() != 2) continue;
      const std::size_t X = fo.first, k1 = fo.second[0], k2 = fo.second[1];
      const auto& F1 = result[k1];
      const auto& F2 = result[k2];
      const int p1 = int(std::find(F1.begin(), F1.end(), X) - F1.begin());
      const int p2 = int(std::find(F2.begin(), F2.end(), X) - F2.begin());
      const std::size_t a = F1[(p1 + 1) % 4], p = F1[(p1 + 2) % 4], b = F1[(p1 + 3) % 4];
      if(F2[(p2 + 1) % 4] != b || F2[(p2 + 3) % 4] != a) continue; // a boundary vertex with two quads
      const std::size_t q = F2[(p2 + 2) % 4];
      if(merged_away[k1] || merged_away[k2])
        return refuse(Operation_status::degenerate, "collapse_polychord: two created doublets would share a quad");
      if(p == q)
        return refuse(Operation_status::degenerate, "collapse_polychord: a created doublet would leave a degenerate quad");
      if(plan.feature[key(X, a)] || plan.feature[key(X, b)])
        return refuse(Operation_status::feature_violation, "collapse_polychord: a created doublet lies on a feature edge");
      merged_away[k1] = merged_away[k2] = true;
      final_faces.push_back({ a, p, b, q });
      sources.push_back({ k1, k2 });
      plan.doublets.push_back(X);
      plan.feature.erase(key(X, a));
      plan.feature.erase(key(X, b));
    }
    for(std::size_t k = 0; k < region.size(); ++k)
      if(!merged_away[k]) { final_faces.push_back(result[k]); sources.push_back({ k }); }
  }

  // Vertex links of every vertex of the region after the collapse: a single
  // cycle (interior, valence >= 3) or a single path (boundary, valence >= 2).
  std::unordered_set<std::size_t> checked;
  std::unordered_map<std::size_t, std::vector<std::size_t>> final_faces_of; // vertex -> final faces (linear total size)
  for(std::size_t k = 0; k < final_faces.size(); ++k)
    for(int c = 0; c < 4; ++c) final_faces_of[final_faces[k][c]].push_back(k);
  for(std::size_t k = 0; k < final_faces.size(); ++k)
  {
    for(int c = 0; c < 4; ++c)
    {
      const std::size_t x = final_faces[k][c];
      if(!checked.insert(x).second) continue;
      // all result faces around x: region faces, plus unchanged faces if x is not merged
      std::vector<std::array<std::size_t, 4>> around;
      for(std::size_t j : final_faces_of[x]) around.push_back(final_faces[j]);
      if(x >= n_members || classes.count(x) == 0)
      {
        // x is not a merged vertex: add its faces that are outside the region and the strip
        const vertex_descriptor xv = plan.local[x];
        for(halfedge_descriptor g : CGAL::halfedges_around_target(xv, pm))
        {
          if(is_border(g, pm) || strip_faces.count(face(g, pm)) || region_set.count(face(g, pm))) continue;
          std::array<std::size_t, 4> F;
          int i = 0;
          bool ok = true;
          for(halfedge_descriptor q : CGAL::halfedges_around_face(halfedge(face(g, pm), pm), pm))
          {
            if(i >= 4) { ok = false; break; }
            F[i++] = lid(source(q, pm));
          }
          if(!ok || i != 4) return refuse(Operation_status::not_quad, "collapse_polychord: a face next to the region is not a quad");
          around.push_back(F);
        }
      }
      std::map<std::size_t, std::size_t> nxt, indeg;
      for(const auto& F : around)
      {
        const int pos = int(std::find(F.begin(), F.end(), x) - F.begin());
        const std::size_t a = F[(pos + 1) % 4], b = F[(pos + 3) % 4];
        if(!nxt.emplace(a, b).second)
          return refuse(Operation_status::topology_change, "collapse_polychord: a vertex would become non-manifold");
        if(++indeg[b] > 1)
          return refuse(Operation_status::topology_change, "collapse_polychord: a vertex would become non-manifold");
      }
      std::size_t start = nxt.begin()->first;
      std::size_t starts = 0;
      for(const auto& e : nxt)
        if(!indeg.count(e.first)) { start = e.first; ++starts; }
      if(starts > 1) return refuse(Operation_status::topology_change, "collapse_polychord: a vertex would have two fans");
      std::size_t walked = 0, cur = start;
      while(nxt.count(cur) && walked <= nxt.size()) { cur = nxt[cur]; ++walked; if(cur == start) break; }
      if(walked != nxt.size()) return refuse(Operation_status::topology_change, "collapse_polychord: a vertex would have two fans");
      const bool interior = (starts == 0);
      const std::size_t valence_after = interior ? nxt.size() : nxt.size() + 1;
      if(valence_after < (interior ? 3u : 2u))
        return refuse(Operation_status::degenerate, "collapse_polychord: the collapse would create a doublet that cannot be removed locally, or a valence-1 vertex");
    }
  }

  // identity representatives for the vertices met only in unchanged faces
  while(plan.rep.size() < plan.local.size()) plan.rep.push_back(plan.rep.size());

  // Euler characteristic of the changed part: V, E, F before and after.
  {
    const long d = long(plan.doublets.size());
    const long dV = long(classes.size()) - long(n_members) - d;
    const long dF = -long(n) - d;
    const long dE = long(edge_groups.size()) - long(original_edges.size()) - 2 * d;
    if(dV - dE + dF != 0)
      return refuse(Operation_status::topology_change, "collapse_polychord: the Euler characteristic would change");
  }

  // Geometry: every quad of the result keeps positive corners against the old
  // reference normal of every quad it replaces and against its own (exact predicates).
  auto position_of = [&](std::size_t r) -> Point {
    auto it = plan.position.find(r);
    return it != plan.position.end() ? it->second : Point(get(vpm, plan.local[r]));
  };
  auto geometry = [&]() {
    for(std::size_t k = 0; k < final_faces.size(); ++k)
    {
      std::array<Point, 4> new_q;
      for(int i = 0; i < 4; ++i) new_q[i] = position_of(final_faces[k][i]);
      for(std::size_t src : sources[k])
      {
        std::array<double, 3> nrm;
        if(!quad_reference_normal(quad_points<VPM>(region[src], pm, vpm), nrm))
          return refuse(Operation_status::inversion, "collapse_polychord: a quad next to the polychord has no reference normal");
        if(!is_valid_new_quad(new_q, nrm, gt))
          return refuse(Operation_status::inversion, "collapse_polychord: a quad next to the polychord would not be positively oriented");
      }
    }
    return Operation_result();
  };
  Operation_result geo = geometry();
  if(!geo && plan.relaxation_steps > 0 && !free_classes.empty() && free_classes.size() < plan.position.size())
  {
    // Some classes are pinned (feature or boundary vertices): relax the free ones
    // (Jacobi steps of the umbrella average over the result faces), then test again.
    std::map<std::size_t, std::set<std::size_t>> ring;
    for(const auto& F : final_faces)
      for(int i = 0; i < 4; ++i)
        if(free_classes.count(F[i])) { ring[F[i]].insert(F[(i + 1) % 4]); ring[F[i]].insert(F[(i + 3) % 4]); }
    for(unsigned step = 0; step < plan.relaxation_steps; ++step)
    {
      std::map<std::size_t, Point> next_position;
      for(const auto& r : ring)
      {
        double c[3] = { 0., 0., 0. };
        for(std::size_t q : r.second)
        {
          const Point pq = position_of(q);
          for(int k = 0; k < 3; ++k) c[k] += CGAL::to_double(pq[k]);
        }
        const double w = double(r.second.size());
        next_position.emplace(r.first, Point(c[0] / w, c[1] / w, c[2] / w));
      }
      for(const auto& np : next_position) plan.position[np.first] = np.second;
    }
    geo = geometry();
  }
  if(!geo) return geo;
  plan.region = region;
  plan.final_faces = final_faces;
  plan.sources = sources;
  return Operation_result();
}

template <typename PolygonMesh, typename VPM, typename ECM, typename GT>
Operation_result check_collapse_polychord(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                          const PolygonMesh& pm, const VPM& vpm, const ECM& ecm, const GT& gt,
                                          Polychord_collapse_plan<PolygonMesh, typename boost::property_traits<VPM>::value_type>& plan)
{
  return check_collapse_polychord(h, pm, vpm, ecm, gt, Centroid_placement(), plan);
}

// The commit of a self-intersecting polychord (and a second, independent
// validation): the strip and the faces around the merged vertices are replaced
// by the planned faces with the generic local rebuild. The representative of
// each class survives (moved to its placement), the other members and the
// vertices removed as doublets are deleted. Returns the refusal of the local
// rebuild's own validation, if any (then the mesh is unchanged).
template <typename PolygonMesh, typename VPM, typename ECM, typename GT, typename Point>
Operation_result rebuild_collapse_polychord(Polychord_collapse_plan<PolygonMesh, Point>& plan, PolygonMesh& pm, VPM vpm, ECM ecm,
                                            const GT& gt,
                                            std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& cores,
                                            bool commit)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  Local_rebuild<PolygonMesh, Point> lr;
  lr.region = plan.strip_faces;
  lr.region.insert(lr.region.end(), plan.region.begin(), plan.region.end());
  std::vector<int> lrid(plan.local.size(), -1);
  for(std::size_t i = 0; i < plan.local.size(); ++i) lrid[i] = lr.id(plan.local[i], vpm);
  std::unordered_set<std::size_t> doublet_set(plan.doublets.begin(), plan.doublets.end());
  for(std::size_t i = 0; i < plan.n_members; ++i)
    if(plan.rep[i] != i || doublet_set.count(i)) lr.removed[std::size_t(lrid[i])] = true;
  for(const auto& pp : plan.position)
    if(!doublet_set.count(pp.first)) lr.move(lrid[pp.first], pp.second);
  for(std::size_t k = 0; k < plan.final_faces.size(); ++k)
  {
    const auto& F = plan.final_faces[k];
    std::vector<typename GTr::face_descriptor> ref;
    for(std::size_t src : plan.sources[k]) ref.push_back(plan.region[src]);
    lr.add_quad(lrid[F[0]], lrid[F[1]], lrid[F[2]], lrid[F[3]], ref);
    for(int i = 0; i < 4; ++i)
    {
      const std::size_t a = F[i], b = F[(i + 1) % 4];
      const std::pair<std::size_t, std::size_t> key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
      auto f = plan.feature.find(key);
      bool flag = false;
      if(f != plan.feature.end()) flag = f->second;
      else
      {
        const std::pair<halfedge_descriptor, bool> e = halfedge(plan.local[a], plan.local[b], pm);
        flag = e.second && get(ecm, edge(e.first, pm));
      }
      lr.set_flag(lrid[a], lrid[b], flag);
    }
  }
  Operation_result r = lr.validate(pm, vpm, gt, "collapse_polychord");
  if(!r || !commit) return r;
  lr.commit(pm, vpm, ecm);
  for(const auto& pp : plan.position)
    if(!doublet_set.count(pp.first)) cores.push_back(plan.local[pp.first]);
  return r;
}

// Returns the surviving vertices whose incident faces changed (for the visitor).
template <typename PolygonMesh, typename VPM, typename ECM, typename Point>
std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>
apply_collapse_polychord(Polychord_collapse_plan<PolygonMesh, Point>& plan, PolygonMesh& pm, VPM vpm, ECM ecm)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;

  // 1. Split every quad of the strip into two triangles, along the diagonal
  //    joining target(crossed[i]) and target(next(next(crossed[i]))).
  std::vector<std::pair<halfedge_descriptor, halfedge_descriptor>> splits;
  for(halfedge_descriptor s : plan.strip) splits.emplace_back(s, next(next(s, pm), pm));
  for(const auto& s : splits) CGAL::Euler::split_face(s.first, s.second, pm);

  // 2. Collapse every crossed edge (now between triangles, or a triangle and the border).
  std::unordered_map<vertex_descriptor, vertex_descriptor> alias;
  auto resolve = [&](vertex_descriptor v) {
    for(auto it = alias.find(v); it != alias.end(); it = alias.find(v)) v = it->second;
    return v;
  };
  for(halfedge_descriptor c : plan.crossed)
  {
    const vertex_descriptor p = source(c, pm), q = target(c, pm);
    CGAL_assertion(CGAL::Euler::does_satisfy_link_condition(edge(c, pm), pm));
    const vertex_descriptor k = CGAL::Euler::collapse_edge(edge(c, pm), pm);
    alias[k == p ? q : p] = k;
  }

  // 3. Positions and feature flags around the merged vertices.
  std::map<std::size_t, vertex_descriptor> final_vertex;
  std::unordered_map<vertex_descriptor, std::size_t> final_rep;
  for(std::size_t i = 0; i < plan.local.size(); ++i)
  {
    if(plan.position.count(plan.rep[i]) == 0) continue;
    const vertex_descriptor v = resolve(plan.local[i]);
    final_vertex[plan.rep[i]] = v;
    final_rep[v] = plan.rep[i];
  }
  std::vector<vertex_descriptor> cores;
  // 3a. The doublets created at merged vertices: merge their two quads.
  for(std::size_t X : plan.doublets)
  {
    const vertex_descriptor v = final_vertex.at(X);
    CGAL_assertion(valence(v, pm) == 2 && !is_border_vertex(v, pm));
    const halfedge_descriptor hf = CGAL::Euler::remove_center_vertex(halfedge(v, pm), pm);
    for(halfedge_descriptor g : CGAL::halfedges_around_face(hf, pm)) cores.push_back(target(g, pm));
    final_rep.erase(v);
    final_vertex.erase(X);
  }
  for(const auto& fv : final_vertex)
  {
    put(vpm, fv.second, plan.position[fv.first]);
    for(halfedge_descriptor g : CGAL::halfedges_around_target(fv.second, pm))
    {
      const vertex_descriptor y = source(g, pm);
      auto it = final_rep.find(y);
      const std::size_t ry = (it != final_rep.end()) ? it->second : plan.rep[plan.id.at(y)];
      const std::pair<std::size_t, std::size_t> k = fv.first < ry ? std::make_pair(fv.first, ry) : std::make_pair(ry, fv.first);
      auto f = plan.feature.find(k);
      CGAL_assertion(f != plan.feature.end());
      if(f != plan.feature.end()) put(ecm, edge(g, pm), f->second);
    }
    cores.push_back(fv.second);
  }
  // doublet corners may have been removed by nothing else; keep the surviving ones only
  return cores;
}

} // namespace Operators
} // namespace internal

namespace internal {
namespace Operators {

// collapse_polychord() with a caller's acceptance test: `accept(plan)` is called on the
// validated plan before the mesh changes; when it returns false, the collapse is refused
// (status degenerate) and the mesh is untouched.
template <typename PolygonMesh, typename NamedParameters, typename Accept>
Operation_result collapse_polychord_if(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                       PolygonMesh& pmesh, const NamedParameters& np, const Accept& accept)
{
  typedef Operator_parameters<PolygonMesh, NamedParameters> P;
  typedef boost::graph_traits<PolygonMesh> GTr;
  P prm(pmesh, np);
  Polychord_collapse_plan<PolygonMesh, typename boost::property_traits<typename P::VPM>::value_type> plan;
  plan.relaxation_steps = parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_relaxation_steps), 0u);
  Operation_result r = check_collapse_polychord(h, pmesh, prm.vpm, prm.ecm, prm.gt, prm.placement, plan);
  if(!r) return r;
  std::vector<typename GTr::vertex_descriptor> cores;
  if(plan.self_intersecting)
  {
    // validate the local rebuild first (the mesh is untouched on refusal)
    r = rebuild_collapse_polychord(plan, pmesh, prm.vpm, prm.ecm, prm.gt, cores, false);
    if(!r) return r;
  }
  if(!accept(static_cast<const decltype(plan)&>(plan)))
    return refuse(Operation_status::degenerate, "collapse_polychord: the caller's acceptance test refused the result");
  Merge_hooks<typename P::Placement, PolygonMesh> hooks(prm.placement, pmesh);
  for(std::size_t i = 0; i < plan.groups.size(); ++i) hooks.before(i, plan.groups[i].second);
  if(plan.self_intersecting)
    rebuild_collapse_polychord(plan, pmesh, prm.vpm, prm.ecm, prm.gt, cores, true);
  else
    cores = apply_collapse_polychord(plan, pmesh, prm.vpm, prm.ecm);
  if(Merge_hooks<typename P::Placement, PolygonMesh>::active)
  {
    // match the surviving vertices with their groups (a class keeps one of its members)
    std::unordered_set<typename GTr::vertex_descriptor> alive(cores.begin(), cores.end());
    for(std::size_t i = 0; i < plan.groups.size(); ++i)
      for(auto v : plan.groups[i].second)
        if(alive.count(v)) { hooks.after(i, v); break; }
  }
  notify_changed(cores, pmesh, prm.visitor);
  return r;
}

} // namespace Operators
} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * polychord collapse (seed sections 4.2.1.1 and 4.2.4.4): removes every quad
 * of the polychord crossing `edge(h)` by collapsing all its crossed edges
 * simultaneously. Each pair of side edges of a removed quad becomes one edge.
 * Closed polychords, open (boundary-to-boundary) polychords, self-adjacent
 * polychords (whose two sides touch, so that more than two vertices, and more than two
 * side edges, merge into one) and self-intersecting polychords are handled;
 * at an open end the border edge is collapsed and the boundary loop becomes
 * one edge shorter.
 *
 * Self-intersecting polychords (seed 4.2.4.4): a quad that the polychord
 * crosses twice has its four edges crossed, so it collapses both ways and its
 * four corners merge into one vertex; it is removed once. As for every
 * polychord, the Link condition is decided for the simultaneous collapse: the
 * merged vertex classes are the connected components of the crossed edges,
 * and the result (every face around a merged vertex, relabelled) is checked to
 * be a manifold quad mesh around each vertex, with no collapsed uncrossed
 * edge, no merged edges other than the sides of one removed quad, and an
 * unchanged Euler characteristic. Example: on the 2 x 2 x 2 cube after one
 * quad vertex merge at a cube corner, the polychord of 14 crossings (13 quads)
 * joins two former rings; its collapse gives the 2 x 1 x 1 box (23 -> 10
 * quads, 25 -> 12 vertices). Such a collapse is committed by replacing the
 * affected faces with new ones (the faces around the merged vertices get new
 * descriptors), after a second, independent validation of the local rebuild.
 *
 * Feature edges (seed 4.2.4.6, `edge_is_constrained_map`): the polychord may
 * cross feature edges. A crossed feature edge is contracted: its curve loses
 * that edge. This is allowed when the feature graph stays homeomorphic, which
 * is decided on the merged classes only (cost proportional to the affected region):
 * - in each class, the feature vertices are either at most one vertex, or a
 *   path of regular feature vertices (feature valence 2) joined by crossed
 *   feature edges (the path is contracted to one vertex, its curve keeps its
 *   end corners); refused (`feature_violation`) when a corner (feature valence
 *   1 or at least 3) would merge with another feature vertex, when two feature
 *   vertices not joined by crossed feature edges would merge (two curves, or
 *   two parts of one curve, would be joined), when the crossed feature edges
 *   of a class close a cycle (a feature loop would vanish), or when a
 *   contracted path would merge with a boundary vertex;
 * - two side edges that become one must not both be feature edges (two curves
 *   would merge, `feature_violation`); a feature edge merged with a non-feature
 *   edge stays a feature edge;
 * - a created doublet must not lie on a feature edge (`feature_violation`).
 *
 * Then every curve keeps its end corners (a curve may lose edges but neither
 * vanishes nor merges with another, since its last edge would join two
 * corners, and no two feature edges become one), corners keep their feature
 * valence, loops stay loops (of at least 3 edges: a loop of 2 or 1 edges would
 * need two feature edges to become one or an uncrossed edge to collapse, both
 * refused), and all surviving feature edges stay marked.
 *
 * Doublets (seed section 4.2.1.3): a merged interior vertex that is left with
 * only two quads (e.g. two merged vertices of valence 3) is removed in the same
 * transaction, its two quads being merged into one, as `remove_doublet()` does.
 * The whole result, doublet removals included, is validated before the mesh is
 * modified, so the mesh never holds a doublet after a successful call.
 *
 * The operation is transactional: it simulates the simultaneous collapse on
 * the quads around the merged vertices and commits only if the result is
 * valid; otherwise it leaves the mesh unchanged. It is refused when
 * - `h` is null or its edge has no face (`invalid_input`);
 * - the polychord or a quad next to it is not made of quads (`not_quad`);
 * - the simultaneous collapse violates the Link condition: an uncrossed edge
 *   would collapse, edges that are not chained by "the two sides of one strip quad"
 *   would become one, a vertex would become non-manifold (its faces would not form a
 *   single fan), the merged side edges of a quad would have no face left, or the
 *   Euler characteristic of the changed part would change (`topology_change`);
 * - a quad next to the polychord would visit a vertex twice, a doublet created at a
 *   merged vertex cannot be removed locally (two such doublets share a quad, or removing
 *   it would leave a degenerate quad or another doublet), or a vertex would become a
 *   boundary vertex of valence 1 (`degenerate`);
 * - a created doublet lies on a feature edge (`feature_violation`);
 * - the feature rules above fail (`feature_violation`);
 * - two boundary vertices would be merged other than through a crossed border
 *   edge (`boundary`);
 * - a quad next to the polychord would not be positively oriented against its
 *   reference normal before the collapse or against its own (`inversion`, the exact test of
 *   `collapse_diagonal()`).
 *
 * Placement of each merged class (the group of vertices that become one):
 * - a contracted feature path `v0, ..., v(k-1)` goes to its middle vertex
 *   `v(k/2)` when `k` is odd, to the midpoint of its middle edge
 *   `(v(k/2-1), v(k/2))` when `k` is even: the merged vertex stays on its curve;
 * - else a group with one feature vertex goes to that vertex (a corner never moves);
 * - else a group with one boundary vertex goes to that vertex;
 * - else the placement policy `get_placement` decides (by default the midpoint of the
 *   crossed edge, the centroid when more than two vertices merge).
 *
 * The cost is proportional to the length of the polychord times the size of
 * the one-rings involved.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param h a halfedge of an edge crossed by the polychord to collapse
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
 *     \cgalParamDescription{a read-write property map with `bool` values marking the feature edges; crossed
 *                           feature edges are contracted under the feature rules above, the flags of the
 *                           merged edges are updated (a merged edge is a feature edge if one of its edges was)}
 *     \cgalParamDefault{no edge is constrained}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{get_placement}
 *     \cgalParamDescription{the placement of each merged group without feature or boundary vertex: a model of
 *                           the `VertexPlacement` concept (see `Centroid_placement`) called with the group of
 *                           merged vertices, e.g. `QEM_placement` (which also sums the quadrics of every merged
 *                           group, constrained groups included, into the surviving vertex) or a user functor.
 *                           A functor that only has a legacy shape of another operator is not used (the centroid is)}
 *     \cgalParamType{a model of `VertexPlacement`}
 *     \cgalParamDefault{`Centroid_placement()`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{number_of_relaxation_steps}
 *     \cgalParamDescription{when some merged groups are pinned (to a feature or boundary vertex, or to a
 *                           contracted feature path) and the positions of the other groups make a quad next to
 *                           the polychord fail the inversion test, these other groups are relaxed by this many
 *                           Jacobi steps of the umbrella operator (each goes to the average of its neighbours in
 *                           the result) and the test is run again; the collapse is committed with the relaxed
 *                           positions if it passes. 0 disables it (the policy's positions are final)}
 *     \cgalParamType{unsigned int}
 *     \cgalParamDefault{0}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{visitor}
 *     \cgalParamDescription{a visitor with the interface of `Default_operator_visitor`, told the vertices of the changed region after a committed operation}
 *     \cgalParamDefault{`Default_operator_visitor()`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns an `Operation_result` that converts to `true` iff the polychord was collapsed.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Operation_result collapse_polychord(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                    PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  return internal::Operators::collapse_polychord_if(h, pmesh, np, [](const auto&) { return true; });
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_COLLAPSE_POLYCHORD_H
