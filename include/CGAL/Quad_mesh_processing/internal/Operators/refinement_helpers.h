// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Implementation details of merge_quad_edge(), split_polychord() and
// pillow_edge_loop(): a transactional local rebuild. An operator describes
// the replacement of a set of faces (the region) by a set of new quads over
// local vertex ids (existing vertices, possibly moved, and new vertices); the
// plan is validated combinatorially (manifold vertices and edges, no
// multi-edge, four unique chords per quad, unchanged Euler characteristic)
// and geometrically (exact corner test of operator_helpers.h) without
// touching the mesh, then committed with the low-level halfedge API.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_REFINEMENT_HELPERS_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_REFINEMENT_HELPERS_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/Flat_hash_map.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Operators {

inline std::uint64_t directed_key(int u, int v) { return (std::uint64_t(std::uint32_t(u)) << 32) | std::uint32_t(v); }
inline std::uint64_t undirected_key(int u, int v) { return u < v ? directed_key(u, v) : directed_key(v, u); }

// The replacement of `region` by `quads`. Vertices are local ids: ids of
// existing vertices come from id(), new vertices from new_vertex().
template <typename PolygonMesh, typename Point>
struct Local_rebuild
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::edge_descriptor edge_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;

  std::vector<face_descriptor> region;                 // distinct faces to delete
  std::vector<std::array<int, 4>> quads;               // the new faces
  std::vector<std::vector<face_descriptor>> reference; // per new quad: old faces whose normal it must respect
  std::vector<vertex_descriptor> vd;                   // id -> descriptor (null for new vertices)
  std::vector<Point> pos;                              // id -> position after the operation
  std::vector<bool> moved;                             // id -> position changes (existing) / new
  std::vector<bool> removed;                           // id -> existing vertex removed by the operation
  Flat_hash_map<vertex_descriptor, int> ids;
  Flat_hash_map<std::uint64_t, bool> edge_flags;       // undirected id pair -> constrained flag of a new edge

  // filled by validate()
  Flat_hash_map<std::uint64_t, halfedge_descriptor> kept; // directed id pair -> kept halfedge
  std::vector<edge_descriptor> deleted_edges;

  template <typename VPM>
  int id(vertex_descriptor v, const VPM& vpm)
  {
    if(const int* it = ids.find(v)) return *it;
    const int i = int(vd.size());
    ids.emplace(v, i);
    vd.push_back(v);
    pos.push_back(get(vpm, v));
    moved.push_back(false);
    removed.push_back(false);
    return i;
  }
  int new_vertex(const Point& p)
  {
    const int i = int(vd.size());
    vd.push_back(GTr::null_vertex());
    pos.push_back(p);
    moved.push_back(true);
    removed.push_back(false);
    return i;
  }
  bool is_new(int i) const { return vd[std::size_t(i)] == GTr::null_vertex(); }
  void move(int i, const Point& p) { pos[std::size_t(i)] = p; moved[std::size_t(i)] = true; }
  void add_quad(int a, int b, int c, int d, std::vector<face_descriptor> ref)
  {
    quads.push_back({ a, b, c, d });
    reference.push_back(std::move(ref));
  }
  // flag of the new edge {u, v}; default false
  void set_flag(int u, int v, bool f)
  {
    if(f) edge_flags[undirected_key(u, v)] = true;
    else edge_flags.emplace(undirected_key(u, v), false);
  }

  // The corners of face g (outside the region) after the operation: moved ones at their
  // new positions.
  template <typename VPM>
  std::array<Point, 4> new_corners(face_descriptor g, const PolygonMesh& pm, const VPM& vpm) const
  {
    std::array<Point, 4> q = quad_points<VPM>(g, pm, vpm);
    int j = 0;
    for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(g, pm), pm))
    {
      if(const int* it = ids.find(source(k, pm))) q[std::size_t(j)] = pos[std::size_t(*it)];
      ++j;
    }
    return q;
  }

  // Combinatorial and geometric validation. Does not modify the mesh.
  template <typename VPM, typename GT>
  Operation_result validate(const PolygonMesh& pm, const VPM& vpm, const GT& gt, const char* op)
  {
    // the refusal message (built only when the plan is refused)
    auto msg = [op](const char* what) { return std::string(op) + what; };
    Flat_hash_map<face_descriptor, char> in_region;
    for(face_descriptor f : region) in_region.emplace(f, 1);
    kept.clear();
    deleted_edges.clear();
    Flat_hash_map<edge_descriptor, char> del;
    for(face_descriptor f : region)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
      {
        const halfedge_descriptor o = opposite(h, pm);
        if(!is_border(o, pm) && !in_region.contains(face(o, pm)))
        {
          const int* iu = ids.find(source(h, pm));
          const int* iv = ids.find(target(h, pm));
          if(!iu || !iv)
            return refuse(Operation_status::invalid_input, msg(": internal error (region vertex without id)"));
          const int u = *iu, v = *iv;
          if(removed[std::size_t(u)] || removed[std::size_t(v)])
            return refuse(Operation_status::topology_change, msg(": a removed vertex is on the border of the region"));
          kept.emplace(directed_key(u, v), h);
        }
        else if(del.emplace(edge(h, pm), 1).second)
          deleted_edges.push_back(edge(h, pm));
      }

    // New faces: four distinct vertices, unique directed edges.
    Flat_hash_map<std::uint64_t, int> dir; // directed pair -> new quad
    for(std::size_t q = 0; q < quads.size(); ++q)
    {
      const std::array<int, 4>& Q = quads[q];
      for(int i = 0; i < 4; ++i)
      {
        if(removed[std::size_t(Q[i])])
          return refuse(Operation_status::invalid_input, msg(": internal error (new face on a removed vertex)"));
        for(int j = i + 1; j < 4; ++j)
          if(Q[i] == Q[j]) return refuse(Operation_status::degenerate, msg(": a new quad would visit a vertex twice"));
      }
      for(int i = 0; i < 4; ++i)
        if(!dir.emplace(directed_key(Q[i], Q[(i + 1) % 4]), int(q)).second)
          return refuse(Operation_status::topology_change, msg(": two new quads would share an oriented edge (non-manifold)"));
    }
    if(!kept.all_of([&](std::uint64_t k, halfedge_descriptor) { return dir.contains(k); }))
      return refuse(Operation_status::topology_change, msg(": the new faces do not preserve the border of the region"));

    // New edges: no multi-edge with a surviving edge; count them.
    std::size_t new_edges = 0;
    if(!dir.all_of([&](std::uint64_t k, int) {
         if(kept.contains(k)) return true;
         const int u = int(k >> 32), v = int(k & 0xffffffffu);
         const bool paired = dir.contains(directed_key(v, u)) && !kept.contains(directed_key(v, u));
         if(paired && u > v) return true; // counted once
         ++new_edges;
         if(!is_new(u) && !is_new(v))
         {
           const std::pair<halfedge_descriptor, bool> e = halfedge(vd[std::size_t(u)], vd[std::size_t(v)], pm);
           if(e.second && !del.contains(edge(e.first, pm))) return false;
         }
         return true;
       }))
      return refuse(Operation_status::topology_change, msg(": the operation would create a multiple edge"));

    // Every vertex of the region is either removed or used by a new face.
    std::vector<bool> used(vd.size(), false);
    for(const auto& Q : quads) for(int x : Q) used[std::size_t(x)] = true;
    for(face_descriptor f : region)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
      {
        const int* iu = ids.find(target(h, pm));
        if(!iu) return refuse(Operation_status::invalid_input, msg(": internal error (region vertex without id)"));
        const int u = *iu;
        if(!used[std::size_t(u)] && !removed[std::size_t(u)])
          return refuse(Operation_status::topology_change, msg(": a vertex would become isolated"));
      }
    std::size_t nb_removed = 0, nb_new = 0;
    for(std::size_t i = 0; i < vd.size(); ++i)
    {
      if(removed[i])
      {
        ++nb_removed;
        for(halfedge_descriptor h : CGAL::halfedges_around_target(vd[i], pm))
          if(!is_border(h, pm) && !in_region.contains(face(h, pm)))
            return refuse(Operation_status::invalid_input, msg(": internal error (removed vertex outside the region)"));
      }
      if(is_new(int(i))) ++nb_new;
    }

    // Euler characteristic of the change.
    const long dchi = (long(nb_new) - long(nb_removed)) - (long(new_edges) - long(deleted_edges.size())) +
                      (long(quads.size()) - long(region.size()));
    if(dchi != 0) return refuse(Operation_status::topology_change, msg(": the operation would change the Euler characteristic"));

    // Vertex manifoldness: the corners around each used vertex form one fan. The corners
    // (vertex, prev, next) of the new quads, grouped by vertex; the corners of the outside
    // faces are added per vertex. A fan has at most a few dozen corners: linear searches.
    std::vector<std::array<int, 3>> corners;
    corners.reserve(4 * quads.size());
    for(const auto& Q : quads)
      for(int i = 0; i < 4; ++i) corners.push_back({ Q[i], Q[(i + 3) % 4], Q[(i + 1) % 4] });
    std::stable_sort(corners.begin(), corners.end(),
                     [](const std::array<int, 3>& x, const std::array<int, 3>& y) { return x[0] < y[0]; });
    std::vector<std::pair<int, int>> cs; // (prev, next) around one vertex
    for(std::size_t c0 = 0; c0 < corners.size();)
    {
      const int u = corners[c0][0];
      std::size_t c1 = c0;
      cs.clear();
      for(; c1 < corners.size() && corners[c1][0] == u; ++c1) cs.emplace_back(corners[c1][1], corners[c1][2]);
      c0 = c1;
      if(!is_new(u))
      {
        for(halfedge_descriptor h : CGAL::halfedges_around_target(vd[std::size_t(u)], pm))
        {
          if(is_border(h, pm) || in_region.contains(face(h, pm))) continue;
          // outside face: its corner vertices are not relabeled (they have ids or get them)
          const vertex_descriptor p = source(h, pm), n = target(next(h, pm), pm);
          cs.emplace_back(id(p, vpm), id(n, vpm));
        }
      }
      // prev -> next must be a function and injective
      for(std::size_t i = 0; i < cs.size(); ++i)
        for(std::size_t j = i + 1; j < cs.size(); ++j)
          if(cs[i].first == cs[j].first || cs[i].second == cs[j].second)
            return refuse(Operation_status::topology_change, msg(": a vertex would become non-manifold"));
      auto is_next = [&](int x) {
        for(const auto& pn : cs) if(pn.second == x) return true;
        return false;
      };
      int start = cs.front().first, nb_starts = 0;
      for(const auto& pn : cs)
        if(!is_next(pn.first)) { start = pn.first; ++nb_starts; }
      if(nb_starts > 1) return refuse(Operation_status::topology_change, msg(": a vertex would become non-manifold"));
      std::size_t steps = 0;
      int x = start;
      for(;;)
      {
        const std::pair<int, int>* succ = nullptr;
        for(const auto& pn : cs) if(pn.first == x) { succ = &pn; break; }
        if(!succ) break;
        ++steps;
        x = succ->second;
        if(x == start || steps > cs.size()) break;
      }
      if(steps != cs.size()) return refuse(Operation_status::topology_change, msg(": a vertex would become non-manifold"));
    }

    // Four unique chords: the neighbours of every new quad are distinct, and no
    // outside face becomes adjacent twice to the same new quad.
    for(std::size_t q = 0; q < quads.size(); ++q)
    {
      const std::array<int, 4>& Q = quads[q];
      std::array<long, 4> nb;
      std::array<face_descriptor, 4> outside;
      std::size_t n_nb = 0, n_out = 0;
      for(int i = 0; i < 4; ++i)
      {
        const std::uint64_t k = directed_key(Q[i], Q[(i + 1) % 4]);
        if(const halfedge_descriptor* kh = kept.find(k))
        {
          const face_descriptor g = face(opposite(*kh, pm), pm);
          for(std::size_t j = 0; j < n_out; ++j)
            if(outside[j] == g)
              return refuse(Operation_status::degenerate, msg(": a quad would be adjacent twice to the same quad (doublet)"));
          outside[n_out++] = g;
          continue;
        }
        if(const int* o = dir.find(directed_key(Q[(i + 1) % 4], Q[i])))
        {
          if(*o == int(q)) return refuse(Operation_status::degenerate, msg(": a quad would be adjacent to itself"));
          for(std::size_t j = 0; j < n_nb; ++j)
            if(nb[j] == *o) return refuse(Operation_status::degenerate, msg(": two quads would share two edges (doublet)"));
          nb[n_nb++] = *o;
        }
      }
    }

    // Geometry: finite points, exact corner test against the reference normals.
    for(std::size_t i = 0; i < vd.size(); ++i)
      if(moved[i] && !is_finite_point(pos[i]))
        return refuse(Operation_status::invalid_input, msg(": a new position is not finite"));
    for(std::size_t q = 0; q < quads.size(); ++q)
    {
      const std::array<Point, 4> P = { pos[std::size_t(quads[q][0])], pos[std::size_t(quads[q][1])],
                                       pos[std::size_t(quads[q][2])], pos[std::size_t(quads[q][3])] };
      std::array<double, 3> n_own;
      if(!quad_reference_normal(P, n_own) || !quad_corners_positive(P, n_own, gt))
        return refuse(Operation_status::inversion, msg(": a new quad would not have a positive scaled Jacobian"));
      for(face_descriptor g : reference[q])
      {
        std::array<double, 3> n;
        if(!quad_reference_normal(quad_points<VPM>(g, pm, vpm), n) || !quad_corners_positive(P, n, gt))
          return refuse(Operation_status::inversion,
                        msg(": a new quad would not be positively oriented against the reference normal of the quad it replaces"));
      }
    }
    // Outside faces whose corners move.
    for(std::size_t i = 0; i < vd.size(); ++i)
    {
      if(!moved[i] || is_new(int(i))) continue;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(vd[i], pm))
      {
        if(is_border(h, pm) || in_region.contains(face(h, pm))) continue;
        const face_descriptor g = face(h, pm);
        if(!is_quad_face(g, pm))
          return refuse(Operation_status::not_quad, msg(": a face around a moved vertex is not a quad"));
        const std::array<Point, 4> old_q = quad_points<VPM>(g, pm, vpm), new_q = new_corners(g, pm, vpm);
        std::array<double, 3> n;
        if(!quad_reference_normal(old_q, n) || !is_valid_new_quad(new_q, n, gt))
          return refuse(Operation_status::inversion, msg(": a moved vertex would invert a neighbouring quad"));
      }
    }
    return Operation_result();
  }

  // Commits a validated plan (vd then holds the descriptors of all ids, new ones created; kept is
  // completed with the halfedges of the new edges).
  template <typename VPM, typename ECM>
  void commit(PolygonMesh& pm, VPM vpm, ECM ecm)
  {
    // vertices
    for(std::size_t i = 0; i < vd.size(); ++i)
      if(is_new(int(i))) vd[i] = add_vertex(pm);
    for(std::size_t i = 0; i < vd.size(); ++i)
      if(moved[i] && !removed[i]) put(vpm, vd[i], pos[i]);
    // old faces, internal edges, removed vertices
    for(face_descriptor f : region) remove_face(f, pm);
    for(edge_descriptor e : deleted_edges) remove_edge(e, pm);
    for(std::size_t i = 0; i < vd.size(); ++i)
      if(removed[i]) remove_vertex(vd[i], pm);
    // halfedges of the new faces
    Flat_hash_map<std::uint64_t, halfedge_descriptor>& hmap = kept; // completed with the new halfedges
    std::vector<halfedge_descriptor> new_border;
    for(const auto& Q : quads)
      for(int i = 0; i < 4; ++i)
      {
        const int u = Q[i], v = Q[(i + 1) % 4];
        if(hmap.contains(directed_key(u, v))) continue;
        const edge_descriptor e = add_edge(pm);
        const halfedge_descriptor h = halfedge(e, pm), o = opposite(h, pm);
        set_target(h, vd[std::size_t(v)], pm);
        set_target(o, vd[std::size_t(u)], pm);
        set_face(o, GTr::null_face(), pm);
        hmap[directed_key(u, v)] = h;
        hmap[directed_key(v, u)] = o; // overwritten by nothing: (v,u) is either a new face halfedge or border
        const bool* fl = edge_flags.find(undirected_key(u, v));
        put(ecm, e, fl && *fl);
      }
    std::vector<int> touched;
    for(const auto& Q : quads)
    {
      const face_descriptor f = add_face(pm);
      std::array<halfedge_descriptor, 4> H;
      for(int i = 0; i < 4; ++i) H[i] = hmap[directed_key(Q[i], Q[(i + 1) % 4])];
      for(int i = 0; i < 4; ++i)
      {
        set_face(H[i], f, pm);
        set_next(H[i], H[(i + 1) % 4], pm);
        set_halfedge(vd[std::size_t(Q[(i + 1) % 4])], H[i], pm);
        touched.push_back(Q[i]);
      }
      set_halfedge(f, H[0], pm);
    }
    // border links around the touched vertices
    for(int u : touched)
    {
      const vertex_descriptor v = vd[std::size_t(u)];
      const halfedge_descriptor h0 = halfedge(v, pm); // enters v, in a face
      // border halfedge entering v: rotate over outgoing face halfedges
      halfedge_descriptor x = opposite(h0, pm); // leaves v
      halfedge_descriptor b_in = GTr::null_halfedge(), b_out = GTr::null_halfedge();
      for(std::size_t guard = 0; guard < 100000; ++guard)
      {
        if(is_border(x, pm)) { b_out = x; break; }
        const halfedge_descriptor y = prev(x, pm); // enters v in face(x)
        if(is_border(opposite(y, pm), pm)) { b_out = opposite(y, pm); break; }
        x = opposite(y, pm);
        if(x == opposite(h0, pm)) break;
      }
      if(b_out == GTr::null_halfedge()) continue; // interior vertex
      halfedge_descriptor z = h0; // enters v in a face
      for(std::size_t guard = 0; guard < 100000; ++guard)
      {
        z = opposite(next(z, pm), pm); // next(z) leaves v in face(z); its opposite enters v
        if(is_border(z, pm)) { b_in = z; break; }
        if(z == h0) break;
      }
      if(b_in == GTr::null_halfedge()) continue;
      set_next(b_in, b_out, pm);
      set_halfedge(v, b_in, pm);
    }
  }
};

} // namespace Operators
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_REFINEMENT_HELPERS_H
