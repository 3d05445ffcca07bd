// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Shared harness of the randomized operator tests: per-operator statistics,
// violation counting, the test meshes ("worlds") with their invariants.

#ifndef QMP_TEST_OPERATOR_TEST_HARNESS_H
#define QMP_TEST_OPERATOR_TEST_HARNESS_H

#include "test_mesh_types.h"
#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/remove_doublets.h>
#include <CGAL/Quad_mesh_processing/collapse_polychord.h>
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <functional>
#include <memory>
#include <iomanip>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <unordered_set>
#include <string>
#include <unordered_map>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
namespace QOP = CGAL::Quad_mesh_processing::internal::Operators;
using namespace qmp_test;
typedef QMP::Operation_status Status;

struct Op_stats
{
  std::size_t attempts = 0, applied = 0;
  std::map<std::string, std::size_t> refusals;
};
std::map<std::string, Op_stats>& stats()
{
  static std::map<std::string, Op_stats> s;
  return s;
}
std::size_t& violations()
{
  static std::size_t n = 0;
  return n;
}

#define QMP_CHECK(cond, msg)                                                                                      \
  do {                                                                                                            \
    if(!(cond)) { ++violations(); if(violations() <= 20) { QMP_EXPECT(cond, msg); } else { ++::qmp_test::failures(); } } \
  } while(0)

template <class Mesh>
struct World
{
  typedef boost::graph_traits<Mesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename boost::property_map<Mesh, CGAL::dynamic_edge_property_t<bool>>::type Feature_map;

  Mesh m;
  Feature_map ft;
  long euler = 0;
  std::size_t loops = 0, components = 0, initial_faces = 0;
  std::unordered_map<face_descriptor, std::array<double, 3>> ref;
  std::string name;

  std::vector<face_descriptor> face_list() const { return std::vector<face_descriptor>(faces(m).begin(), faces(m).end()); }
};

// Full state: ordered vertices with positions, faces with their corner order, constrained edges.
template <class Mesh, class ECM>
std::pair<Soup, std::vector<std::pair<std::size_t, std::size_t>>> full_state(const Mesh& m, const ECM& ecm)
{
  std::pair<Soup, std::vector<std::pair<std::size_t, std::size_t>>> s;
  s.first = to_soup(m);
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> id;
  for(auto v : vertices(m)) id.emplace(v, id.size());
  for(auto e : edges(m))
    if(get(ecm, e)) s.second.emplace_back(id[source(e, m)], id[target(e, m)]);
  return s;
}
template <class S> bool same_state(const S& a, const S& b)
{
  return a.first.points == b.first.points && a.first.faces == b.first.faces && a.second == b.second;
}

// Topology of the feature graph: number of edges, degree histogram of the
// vertices of degree != 2, number of components, cycle rank.
template <class Mesh, class ECM>
std::string feature_signature(const Mesh& m, const ECM& ecm)
{
  std::unordered_map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> deg, comp_id;
  std::size_t ne = 0;
  for(auto e : edges(m))
    if(get(ecm, e)) { ++ne; ++deg[source(e, m)]; ++deg[target(e, m)]; }
  std::map<std::size_t, std::size_t> hist;
  for(const auto& d : deg) if(d.second != 2) ++hist[d.second];
  // components by flood fill over feature edges
  std::size_t comps = 0;
  for(const auto& d : deg)
  {
    if(comp_id.count(d.first)) continue;
    ++comps;
    std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> st{ d.first };
    comp_id[d.first] = comps;
    while(!st.empty())
    {
      auto v = st.back(); st.pop_back();
      for(auto h : CGAL::halfedges_around_target(v, m))
        if(get(ecm, edge(h, m)) && !comp_id.count(source(h, m))) { comp_id[source(h, m)] = comps; st.push_back(source(h, m)); }
    }
  }
  std::ostringstream os;
  os << "E" << ne << " C" << comps << " rank" << (long(ne) - long(deg.size()) + long(comps)) << " deg{";
  for(const auto& x : hist) os << x.first << ":" << x.second << ",";
  os << "}";
  return os.str();
}

// Topology of the feature graph up to homeomorphism, with its corners
// identified by position (the operators never move a corner, seed 4.2.4.6):
// the corners (feature valence != 2) with their valence, the curves as the
// sorted pairs of their end corners, and the number of feature loops (closed
// curves without corner). Invariant under the contraction of feature edges
// between regular feature vertices, which the deleting operators may do;
// changed by a vanished or merged curve, a merged or moved corner, a new
// junction or a split loop.
template <class Mesh, class ECM>
std::string feature_curves_signature(const Mesh& m, const ECM& ecm)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  auto pos = [&](vertex_descriptor v) {
    std::ostringstream os;
    os << std::setprecision(17) << get(CGAL::vertex_point, m, v);
    return os.str();
  };
  std::unordered_map<vertex_descriptor, std::size_t> deg;
  for(auto e : edges(m))
    if(get(ecm, e)) { ++deg[source(e, m)]; ++deg[target(e, m)]; }
  std::multiset<std::string> corner_set, curves;
  std::unordered_set<halfedge_descriptor> used; // halfedges walked (both directions marked)
  for(const auto& d : deg)
  {
    if(d.second == 2) continue;
    corner_set.insert(pos(d.first) + "#" + std::to_string(d.second));
    for(halfedge_descriptor h : CGAL::halfedges_around_source(d.first, m))
    {
      if(!get(ecm, edge(h, m)) || used.count(h)) continue;
      halfedge_descriptor c = h;
      for(;;)
      {
        used.insert(c);
        used.insert(opposite(c, m));
        const vertex_descriptor t = target(c, m);
        if(deg[t] != 2) break;
        halfedge_descriptor nx = c;
        for(halfedge_descriptor g : CGAL::halfedges_around_source(t, m))
          if(get(ecm, edge(g, m)) && g != opposite(c, m)) { nx = g; break; }
        c = nx;
      }
      std::string a = pos(d.first), b = pos(target(c, m));
      if(b < a) std::swap(a, b);
      curves.insert(a + "|" + b);
    }
  }
  std::size_t loops = 0;
  for(const auto& d : deg)
  {
    if(d.second != 2) continue;
    for(halfedge_descriptor h : CGAL::halfedges_around_source(d.first, m))
    {
      if(!get(ecm, edge(h, m)) || used.count(h)) continue;
      ++loops;
      halfedge_descriptor c = h;
      for(std::size_t guard = 0; guard < 10000000 && !used.count(c); ++guard)
      {
        used.insert(c);
        used.insert(opposite(c, m));
        halfedge_descriptor nx = c;
        for(halfedge_descriptor g : CGAL::halfedges_around_source(target(c, m), m))
          if(get(ecm, edge(g, m)) && g != opposite(c, m)) { nx = g; break; }
        c = nx;
      }
    }
  }
  std::ostringstream os;
  os << "corners{";
  for(const auto& c : corner_set) os << c << ";";
  os << "} curves{";
  for(const auto& c : curves) os << c << ";";
  os << "} loops " << loops;
  return os.str();
}

// Number of feature edges crossed by the polychord of edge(h) (contracted if it is collapsed).
template <class Mesh, class ECM>
std::size_t crossed_feature_edges(const QMP::Polychord<Mesh>& pc, const Mesh& m, const ECM& ecm)
{
  std::size_t n = 0;
  for(auto c : pc.halfedges) n += get(ecm, edge(c, m)) ? 1 : 0;
  return n;
}

template <class Mesh>
std::array<Point_3, 4> corners(typename boost::graph_traits<Mesh>::face_descriptor f, const Mesh& m)
{
  return QOP::quad_points<typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>(f, m, get(CGAL::vertex_point, m));
}

template <class Mesh>
void refresh_reference(World<Mesh>& w)
{
  w.ref.clear();
  for(auto f : faces(w.m))
  {
    std::array<double, 3> n{ 0., 0., 0. };
    QOP::quad_reference_normal(corners(f, w.m), n);
    w.ref[f] = n;
  }
}

// Marks the edges whose two quads' normals differ by more than 30 degrees.
template <class Mesh>
void detect_features(World<Mesh>& w)
{
  for(auto e : edges(w.m))
  {
    auto h = halfedge(e, w.m);
    if(is_border_edge(h, w.m)) continue;
    std::array<double, 3> a, b;
    if(!QOP::quad_reference_normal(corners(face(h, w.m), w.m), a) ||
       !QOP::quad_reference_normal(corners(face(opposite(h, w.m), w.m), w.m), b))
      continue;
    const double d = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) /
                     std::sqrt((a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) * (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]));
    if(d < std::cos(30. * CGAL_PI / 180.)) put(w.ft, e, true);
  }
}

template <class Mesh>
void init_world(World<Mesh>& w, const std::function<void(Mesh&)>& make, bool features, const std::string& name)
{
  make(w.m);
  w.name = name;
  w.ft = get(CGAL::dynamic_edge_property_t<bool>(), w.m);
  for(auto e : edges(w.m)) put(w.ft, e, false);
  if(features) detect_features(w);
  const QMP::Mesh_validity mv = QMP::check_mesh_validity(w.m);
  QMP_EXPECT(mv.is_valid_quad_mesh(), name << ": generated mesh invalid: " << mv.first_problem());
  w.euler = mv.euler_characteristic;
  w.loops = mv.boundary_loops;
  w.components = mv.connected_components;
  w.initial_faces = mv.number_of_faces;
  refresh_reference(w);
  for(auto f : faces(w.m))
    QMP_EXPECT(QOP::quad_corners_positive(corners(f, w.m), w.ref[f], Kernel()), name << ": a generated quad fails the corner test");
}

#endif // QMP_TEST_OPERATOR_TEST_HARNESS_H
