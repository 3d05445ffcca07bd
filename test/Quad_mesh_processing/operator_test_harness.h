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
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <cstdlib>
#include <fstream>
#include <iostream>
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

// with QMP_REFUSAL_MESSAGES set in the environment, the refusal messages are counted and printed
std::map<std::string, std::size_t>& refusal_messages()
{
  static std::map<std::string, std::size_t> m;
  return m;
}

template <class Mesh>
void record(const std::string& op, const QMP::Operation_result& r)
{
  Op_stats& s = stats()[op];
  ++s.attempts;
  if(r) ++s.applied;
  else ++s.refusals[QMP::to_string(r.status())];
  if(!r && std::getenv("QMP_REFUSAL_MESSAGES")) ++refusal_messages()[op + ": " + r.message()];
}

template <class Mesh>
typename boost::graph_traits<Mesh>::vertex_descriptor vertex_at(const Mesh& m, double x, double y, double z = 0.)
{
  for(auto v : vertices(m))
  {
    const auto p = get(CGAL::vertex_point, m, v);
    if(std::abs(p.x() - x) < 1e-9 && std::abs(p.y() - y) < 1e-9 && std::abs(p.z() - z) < 1e-9) return v;
  }
  QMP_EXPECT(false, "no vertex at " << x << " " << y << " " << z);
  return boost::graph_traits<Mesh>::null_vertex();
}

template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor he(const Mesh& m, double x0, double y0, double x1, double y1)
{
  auto r = halfedge(vertex_at(m, x0, y0), vertex_at(m, x1, y1), m);
  QMP_EXPECT(r.second, "no halfedge (" << x0 << "," << y0 << ")->(" << x1 << "," << y1 << ")");
  return r.first;
}

template <class Mesh>
std::map<std::size_t, std::size_t> valence_histogram(const Mesh& m)
{
  std::map<std::size_t, std::size_t> h;
  for(auto v : vertices(m)) ++h[QOP::valence(v, m)];
  return h;
}

template <class Mesh>
std::size_t valence_at(const Mesh& m, double x, double y) { return QOP::valence(vertex_at(m, x, y), m); }

template <class Mesh>
bool valid_quad(const Mesh& m) { return QMP::check_mesh_validity(m).is_valid_quad_mesh(); }

template <class Mesh>
typename boost::property_map<Mesh, CGAL::dynamic_edge_property_t<bool>>::type no_features(Mesh& m)
{
  auto ft = get(CGAL::dynamic_edge_property_t<bool>(), m);
  for(auto e : edges(m)) put(ft, e, false);
  return ft;
}
template <class Mesh>
struct Mesh_case
{
  std::string name;
  std::function<void(Mesh&)> make;
  bool features;
  bool large = false; // a real mesh of tens of thousands of quads: fewer attempts (each check is O(mesh))
};

inline std::string data_file(const char* name)
{
  const char* d = std::getenv("QMP_CGAL_DATA_DIR");
  if(!d || !*d) return std::string();
  const std::string f = std::string(d) + "/meshes/" + name;
  std::ifstream in(f);
  return in ? f : std::string();
}

template <class Mesh>
std::vector<Mesh_case<Mesh>> cases()
{
  auto L = [](std::size_t i, std::size_t j, std::size_t) { return !(i == 1 && j == 1); }; // L-shape in 2x2x1
  auto ring = [](std::size_t i, std::size_t j, std::size_t) { return !(i == 1 && j == 1); }; // 3x3x1 ring
  std::vector<Mesh_case<Mesh>> r = {
    { "cube3", [](Mesh& m) { QMP::make_quad_cube(3, m); }, false },
    { "cube4+features", [](Mesh& m) { QMP::make_quad_cube(4, m); }, true },
    { "torus10x6", [](Mesh& m) { QMP::make_quad_torus(10, 6, m); }, false },
    { "torus12x8+features", [](Mesh& m) { QMP::make_quad_torus(12, 8, m); }, true },
    { "genus2", [](Mesh& m) { QMP::make_quad_genus2(1, m); }, false },
    { "genus2x2+features", [](Mesh& m) { QMP::make_quad_genus2(2, m); }, true },
    { "grid7x6", [](Mesh& m) { QMP::make_quad_grid(7, 6, m); }, false },
    { "cylinder10x5", [](Mesh& m) { QMP::make_quad_open_cylinder(10, 5, m); }, false },
    { "cylinder8x3+features", [](Mesh& m) { QMP::make_quad_open_cylinder(8, 3, m); }, true },
    { "icosa1+features", [](Mesh& m) { QMP::make_split_icosahedron(1, m); }, true },
    { "icosa2", [](Mesh& m) { QMP::make_split_icosahedron(2, m); }, false },
    { "voxelL+features", [L](Mesh& m) { QMP::make_voxel_quad_surface(2, 2, 1, L, 2, m); }, true },
    { "voxelring+features", [ring](Mesh& m) { QMP::make_voxel_quad_surface(3, 3, 1, ring, 1, m); }, true },
    { "voxelring2", [ring](Mesh& m) { QMP::make_voxel_quad_surface(3, 3, 1, ring, 2, m); }, false },
  };
  // Linear quad splits of CGAL's fandisk (sharp edges as features) and elephant, when the data set is there.
  for(const char* f : { "fandisk.off", "elephant.off" })
  {
    const std::string file = data_file(f);
    if(file.empty()) { std::cout << "CGAL data set not found, skipping " << f << std::endl; continue; }
    const bool fandisk = std::string(f) == "fandisk.off";
    Mesh_case<Mesh> mc{ std::string(f) + " split" + (fandisk ? "+features" : ""), [file](Mesh& m) {
                          QMP_EXPECT(CGAL::IO::read_polygon_mesh(file, m), "cannot read " << file);
                          QMP::linear_quad_split(m);
                        }, fandisk };
    mc.large = true;
    r.push_back(mc);
  }
  return r;
}

// Checks the invariants every applied operation keeps: a valid quad mesh with the same
// Euler characteristic, boundary loops and components, the same feature graph up to the
// number of feature edges (with `curves`, also the corners by position and the curves by
// their end corners), and every quad positive in the exact corner test against its own normal.
template <class Mesh>
void check_applied_invariants(const World<Mesh>& w, const std::string& sig_before, const std::string& what, bool curves)
{
  const QMP::Mesh_validity mv = QMP::check_mesh_validity(w.m);
  QMP_CHECK(mv.is_valid_quad_mesh(), what << ": invalid mesh after the operation: " << mv.first_problem());
  QMP_CHECK(mv.euler_characteristic == w.euler, what << ": Euler characteristic " << mv.euler_characteristic << " vs " << w.euler);
  QMP_CHECK(mv.boundary_loops == w.loops, what << ": boundary loops " << mv.boundary_loops << " vs " << w.loops);
  QMP_CHECK(mv.connected_components == w.components, what << ": components " << mv.connected_components << " vs " << w.components);
  // a contraction (a split) removes (adds) feature edges and degree-2 vertices: compare without the edge count
  auto topo = [](const std::string& s) { return s.substr(s.find(' ') + 1); };
  const std::string sig = feature_signature(w.m, w.ft) + (curves ? " " + feature_curves_signature(w.m, w.ft) : std::string());
  QMP_CHECK(topo(sig) == topo(sig_before), what << ": feature graph " << sig << " vs " << sig_before);
  for(auto f : faces(w.m))
  {
    std::array<double, 3> n{ 0, 0, 0 };
    const bool ok = QOP::quad_reference_normal(corners(f, w.m), n) && QOP::quad_corners_positive(corners(f, w.m), n, Kernel());
    QMP_CHECK(ok, what << ": a quad has a non-positive scaled Jacobian (exact corner test against its own normal)");
  }
}

// Prints the table of attempts, applications and refusals by reason (and the refusal
// messages, with QMP_REFUSAL_MESSAGES), then `extra`, and checks that every attempt was
// counted, that no property was violated, and that every operator was applied at least once.
inline void print_operator_stats(std::size_t attempts, int width, const std::function<void()>& extra = {})
{
  std::size_t total = 0;
  std::cout << std::left << std::setw(width) << "operator" << std::setw(10) << "attempts" << std::setw(10) << "applied"
            << "refusals by reason" << std::endl;
  for(const auto& s : stats())
  {
    total += s.second.attempts;
    std::cout << std::left << std::setw(width) << s.first << std::setw(10) << s.second.attempts << std::setw(10) << s.second.applied;
    for(const auto& r : s.second.refusals) std::cout << r.first << "=" << r.second << " ";
    std::cout << std::endl;
  }
  for(const auto& m : refusal_messages()) std::cout << "  " << m.second << "  " << m.first << std::endl;
  if(extra) extra();
  std::cout << "total attempts " << total << ", violations " << violations() << std::endl;
  QMP_EXPECT_EQ(total, attempts, "every attempt is counted");
  QMP_EXPECT_EQ(violations(), 0u, "property violations");
  for(const auto& s : stats())
    QMP_EXPECT(s.second.applied > 0, s.first << " was never applied: the test would not exercise it");
}

#endif // QMP_TEST_OPERATOR_TEST_HARNESS_H
