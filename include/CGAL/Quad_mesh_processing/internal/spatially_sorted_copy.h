// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_SPATIALLY_SORTED_COPY_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_SPATIALLY_SORTED_COPY_H

#include <CGAL/Surface_mesh/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {

// The simplification algorithms walk the neighbourhood of every operation, so their speed
// depends on how close in memory the elements of a neighbourhood are. Meshes read from files
// and meshes made by refinement (the linear quad split appends the new vertices and faces at
// the end) scatter them: on the split of CGAL's bunny00.off (226k quads) simplified to 10k by
// qcoarsen(), a copy in the order below takes 14 % off the run, copies included (8.85-9.04 ->
// 7.67-7.76 s; simplification 7.1-7.4 -> 6.1-6.2 s, final smoothing 0.77-0.85 -> 0.51 s,
// attributes 0.83 -> 0.72 s).

// Reserves room in `pm` for `nv` vertices, `ne` edges and `nf` faces where the mesh type can.
template <typename PolygonMesh>
void reserve_elements(PolygonMesh&, std::size_t, std::size_t, std::size_t) {}
template <typename P>
void reserve_elements(CGAL::Surface_mesh<P>& pm, std::size_t nv, std::size_t ne, std::size_t nf)
{
  typedef typename CGAL::Surface_mesh<P>::size_type size_type;
  pm.reserve(size_type(nv), size_type(ne), size_type(nf));
}

// copy_halfedge_structure() copies the halfedge structure of `in` into the empty mesh `out`,
// exactly (any structure a halfedge graph can hold, with borders and isolated vertices), with
// the vertices created in the order of `vertex_order` and the faces in the order of
// `face_order` (each a permutation of all the elements); the edges are created in the order
// in which they are met around the faces of `face_order`, then the remaining ones. `vmap`,
// `hmap` and `fmap` (read-write property maps of `in`) receive the descriptor of `out` that
// each element became. (CGAL::copy_face_graph() cannot be used: it creates the vertices in the
// order of the edges, not in a given order, and shifts the halfedge of every face.)
// `face_start(f)` is the halfedge of `f` where the walk around `f` starts and that becomes the
// halfedge of its copy, and `vertex_halfedge(v)` the halfedge of `in` whose copy becomes the
// halfedge of the copy of `v` (each a halfedge that `in` could hold there; the overload below
// takes those of `in`).
template <typename PolygonMesh, typename VMap, typename HMap, typename FMap, typename FaceStart, typename VertexHalfedge>
void copy_halfedge_structure(PolygonMesh& in, PolygonMesh& out,
                             const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& vertex_order,
                             const std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor>& face_order,
                             VMap vmap, HMap hmap, FMap fmap, FaceStart face_start, VertexHalfedge vertex_halfedge)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  reserve_elements(out, vertex_order.size(), std::size_t(num_edges(in)), face_order.size());
  for(auto v : vertex_order) put(vmap, v, add_vertex(out));
  for(auto f : face_order) put(fmap, f, add_face(out));
  // every halfedge of `in` is mapped exactly once, with its opposite
  const halfedge_descriptor unset = GT::null_halfedge();
  for(auto h : halfedges(in)) put(hmap, h, unset);
  std::vector<halfedge_descriptor> order;
  order.reserve(num_halfedges(in));
  auto new_edge = [&](halfedge_descriptor h) {
    if(get(hmap, h) != unset) return;
    const halfedge_descriptor a = halfedge(add_edge(out), out);
    put(hmap, h, a);
    put(hmap, opposite(h, in), opposite(a, out));
    order.push_back(h);
    order.push_back(opposite(h, in));
  };
  for(auto f : face_order)
    for(halfedge_descriptor h : CGAL::halfedges_around_face(face_start(f), in)) new_edge(h);
  for(auto e : edges(in)) new_edge(halfedge(e, in));
  for(halfedge_descriptor h : order)
  {
    const halfedge_descriptor a = get(hmap, h);
    set_target(a, get(vmap, target(h, in)), out);
    set_next(a, get(hmap, next(h, in)), out);
    set_face(a, is_border(h, in) ? GT::null_face() : get(fmap, face(h, in)), out);
  }
  for(auto v : vertex_order)
  {
    const halfedge_descriptor h = vertex_halfedge(v);
    set_halfedge(get(vmap, v), h == GT::null_halfedge() ? GT::null_halfedge() : get(hmap, h), out);
  }
  for(auto f : face_order) set_halfedge(get(fmap, f), get(hmap, face_start(f)), out);
}
template <typename PolygonMesh, typename VMap, typename HMap, typename FMap>
void copy_halfedge_structure(PolygonMesh& in, PolygonMesh& out,
                             const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& vertex_order,
                             const std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor>& face_order,
                             VMap vmap, HMap hmap, FMap fmap)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  copy_halfedge_structure(
      in, out, vertex_order, face_order, vmap, hmap, fmap,
      [&in](typename GT::face_descriptor f) { return halfedge(f, in); },
      [&in](typename GT::vertex_descriptor v) { return halfedge(v, in); });
}

// The vertices of `pm` along a Hilbert curve of their points (`CGAL::hilbert_sort()`, median
// policy: deterministic), and the faces by the first of their vertices in that order, then by
// the vertex that follows it in the face. The points must be finite. `face_start` receives, for
// each face, its halfedge whose target is that first vertex, and `vertex_halfedge`, for each
// vertex, its incoming border halfedge if it has one, else its incoming halfedge, each from the
// first source in the order (null for an isolated vertex): with distinct points, the orders and
// the halfedges (so the copy that copy_halfedge_structure() makes with them) depend only on the
// points and the connectivity, not on how the elements of `pm` are laid out or on which
// halfedges `pm` holds.
template <typename PolygonMesh, typename VPM, typename GT, typename FaceStart, typename VertexHalfedge>
void spatial_orders(PolygonMesh& pm, VPM vpm, const GT& gt,
                    std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& vertex_order,
                    std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor>& face_order,
                    FaceStart face_start, VertexHalfedge vertex_halfedge)
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  typedef typename GT::Point_3 Point;
  typedef std::pair<Point, std::size_t> Item;
  std::vector<vertex_descriptor> vs(vertices(pm).begin(), vertices(pm).end());
  std::vector<Item> items;
  items.reserve(vs.size());
  for(std::size_t i = 0; i < vs.size(); ++i) items.emplace_back(Point(get(vpm, vs[i])), i);
  // in lexicographic order first: the median policy splits the runs of equal coordinates (the
  // planes of CAD models) by the order it is given, which is then that of the points only
  const auto less_xyz = gt.less_xyz_3_object();
  std::sort(items.begin(), items.end(), [&](const Item& a, const Item& b) {
    if(less_xyz(a.first, b.first)) return true;
    if(less_xyz(b.first, a.first)) return false;
    return a.second < b.second;
  });
  typedef CGAL::First_of_pair_property_map<Item> Item_point;
  CGAL::hilbert_sort(items.begin(), items.end(), CGAL::Spatial_sort_traits_adapter_3<GT, Item_point>(Item_point()));
  vertex_order.clear();
  vertex_order.reserve(vs.size());
  auto rank = get(CGAL::dynamic_vertex_property_t<std::size_t>(), pm);
  for(std::size_t r = 0; r < items.size(); ++r)
  {
    vertex_order.push_back(vs[items[r].second]);
    put(rank, vs[items[r].second], r);
  }
  // key: the first vertex of the face in the vertex order, then the vertex that follows it in
  // the face (distinct for the faces around a manifold vertex)
  typedef std::pair<std::size_t, std::size_t> Key;
  std::vector<std::pair<Key, face_descriptor>> fs;
  fs.reserve(num_faces(pm));
  for(face_descriptor f : faces(pm))
  {
    Key k((std::numeric_limits<std::size_t>::max)(), 0);
    halfedge_descriptor start = halfedge(f, pm);
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
    {
      const std::size_t r = get(rank, target(h, pm));
      if(r < k.first)
      {
        k = Key(r, get(rank, target(next(h, pm), pm)));
        start = h;
      }
    }
    put(face_start, f, start);
    fs.emplace_back(k, f);
  }
  for(vertex_descriptor v : vs)
  {
    const halfedge_descriptor first = halfedge(v, pm);
    halfedge_descriptor best = first;
    if(first != boost::graph_traits<PolygonMesh>::null_halfedge())
    {
      // the smallest (not a border halfedge, rank of the source)
      auto key = [&](halfedge_descriptor h) { return std::make_pair(!is_border(h, pm), get(rank, source(h, pm))); };
      auto best_key = key(first);
      for(halfedge_descriptor h : CGAL::halfedges_around_target(first, pm))
        if(key(h) < best_key)
        {
          best = h;
          best_key = key(h);
        }
    }
    put(vertex_halfedge, v, best);
  }
  std::stable_sort(fs.begin(), fs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  face_order.clear();
  face_order.reserve(fs.size());
  for(const auto& p : fs) face_order.push_back(p.second);
}

// Empties `pm`; a Surface_mesh keeps its property maps (the ones its user holds stay valid).
// Not with clear_without_removing_property_maps(): it restarts the numbering of the anonymous
// property maps (the dynamic ones), so that a dynamic map made afterwards could get the name,
// hence the storage, of one the caller holds, and remove it when it is destroyed. Removing
// every element and collecting the garbage keeps the numbering.
template <typename PolygonMesh>
void clear_keeping_property_maps(PolygonMesh& pm)
{
  CGAL::clear(pm);
}
template <typename P>
void clear_keeping_property_maps(CGAL::Surface_mesh<P>& pm)
{
  typedef CGAL::Surface_mesh<P> SM;
  const std::vector<typename SM::Face_index> fs(pm.faces().begin(), pm.faces().end());
  for(auto f : fs) pm.remove_face(f);
  const std::vector<typename SM::Edge_index> es(pm.edges().begin(), pm.edges().end());
  for(auto e : es) pm.remove_edge(e);
  const std::vector<typename SM::Vertex_index> vs(pm.vertices().begin(), pm.vertices().end());
  for(auto v : vs) pm.remove_vertex(v);
  pm.collect_garbage();
}

// A copy of a mesh in spatial order for an algorithm that simplifies it, and the copy back.
// The constructor makes `work()`, a copy of `pm` of the same type with the orders of
// spatial_orders(), with the points of `vpm` in its internal
// vertex_point map; work_edge() and work_face() give the element of the copy that an element
// of `pm` became, and work_edge_map() carries an edge map of `pm` (the feature edges) over to
// the copy. copy_back() empties `pm` (a Surface_mesh keeps its property maps) and copies
// `work()` into it in the order of `work()`, the points into its internal vertex_point map and,
// given an edge map of `pm` and the carried map, the values of the carried map back into it.
template <typename PolygonMesh>
class Spatially_sorted_copy
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::edge_descriptor edge_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_halfedge_property_t<halfedge_descriptor>>::type HMap;
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_face_property_t<face_descriptor>>::type FMap;

public:
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_edge_property_t<bool>>::type Work_edge_map;

  template <typename VPM, typename GT>
  Spatially_sorted_copy(PolygonMesh& pm, VPM vpm, const GT& gt)
    : pm_(pm), hmap_(get(CGAL::dynamic_halfedge_property_t<halfedge_descriptor>(), pm)),
      fmap_(get(CGAL::dynamic_face_property_t<face_descriptor>(), pm))
  {
    std::vector<vertex_descriptor> vorder;
    std::vector<face_descriptor> forder;
    auto fstart = get(CGAL::dynamic_face_property_t<halfedge_descriptor>(), pm);
    auto vhalfedge = get(CGAL::dynamic_vertex_property_t<halfedge_descriptor>(), pm);
    spatial_orders(pm, vpm, gt, vorder, forder, fstart, vhalfedge);
    auto vmap = get(CGAL::dynamic_vertex_property_t<vertex_descriptor>(), pm);
    copy_halfedge_structure(
        pm, work_, vorder, forder, vmap, hmap_, fmap_, [&](face_descriptor f) { return get(fstart, f); },
        [&](vertex_descriptor v) { return get(vhalfedge, v); });
    auto wvpm = get(CGAL::vertex_point, work_);
    for(vertex_descriptor v : vorder) put(wvpm, get(vmap, v), get(vpm, v));
  }

  PolygonMesh& work() { return work_; }
  edge_descriptor work_edge(edge_descriptor e) const { return edge(get(hmap_, halfedge(e, pm_)), work_); }
  face_descriptor work_face(face_descriptor f) const { return get(fmap_, f); }

  template <typename EdgeMap>
  Work_edge_map work_edge_map(EdgeMap em)
  {
    Work_edge_map w = get(CGAL::dynamic_edge_property_t<bool>(), work_);
    for(edge_descriptor e : edges(pm_)) put(w, work_edge(e), bool(get(em, e)));
    return w;
  }

  void copy_back()
  {
    copy_back_impl([](edge_descriptor, edge_descriptor) {});
  }
  template <typename EdgeMap>
  void copy_back(EdgeMap em, const Work_edge_map& carried)
  {
    copy_back_impl([&](edge_descriptor ew, edge_descriptor ep) { put(em, ep, bool(get(carried, ew))); });
  }

private:
  template <typename EdgeFunction>
  void copy_back_impl(EdgeFunction on_edge)
  {
    clear_keeping_property_maps(pm_);
    std::vector<vertex_descriptor> vorder(vertices(work_).begin(), vertices(work_).end());
    std::vector<face_descriptor> forder(faces(work_).begin(), faces(work_).end());
    auto vmap = get(CGAL::dynamic_vertex_property_t<vertex_descriptor>(), work_);
    auto hmap = get(CGAL::dynamic_halfedge_property_t<halfedge_descriptor>(), work_);
    auto fmap = get(CGAL::dynamic_face_property_t<face_descriptor>(), work_);
    copy_halfedge_structure(work_, pm_, vorder, forder, vmap, hmap, fmap);
    auto wvpm = get(CGAL::vertex_point, work_);
    auto pvpm = get(CGAL::vertex_point, pm_);
    for(vertex_descriptor v : vorder) put(pvpm, get(vmap, v), get(wvpm, v));
    for(edge_descriptor e : edges(work_)) on_edge(e, edge(get(hmap, halfedge(e, work_)), pm_));
  }

  PolygonMesh& pm_;
  PolygonMesh work_;
  HMap hmap_;
  FMap fmap_;
};

} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_SPATIALLY_SORTED_COPY_H
