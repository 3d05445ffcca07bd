// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Randomized property test of the transactional operators: random operators
// on random elements of generated meshes (genus 0, 1, 2, with boundary, with
// and without feature edges), fixed seeds, on Surface_mesh and Polyhedron_3.
//
// After each applied operation: the mesh is a valid quad-only manifold
// (check_mesh_validity), Euler characteristic, boundary loops and components
// are unchanged, no quad has a corner triangle that is not positively oriented
// against its reference normal before the operation (the exact test of the
// operators), and the feature graph has the same topology (same degree
// histogram of its non-degree-2 vertices, same components and cycle rank, and
// the same curves between the same corners, corners identified by position,
// and the same number of loops: feature_curves_signature). A collapsed
// polychord may contract crossed feature edges (seed 4.2.4.6): those
// crossings are counted. After each refusal the mesh (vertices, positions,
// faces, feature flags) is identical to before.
//
// The meshes: 14 generated ones, plus the linear quad splits of CGAL's
// fandisk.off (sharp edges, 30 degrees, as features) and elephant.off when
// QMP_CGAL_DATA_DIR points to CGAL's data set (attempts / argv[2] each, per
// mesh type: every check is O(mesh) on these 40k-quad meshes, about 35 ms per
// attempt in Release).
//
// argv[1]: total number of attempts (default 20000); argv[2]: divisor of the
// share of each large mesh (default 200; the long run uses 100).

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
#include <functional>
#include <memory>
#include <iomanip>
#include <map>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
#include "operator_test_harness.h"

// Checks the invariants after an applied operation; refreshes the references.
template <class Mesh>
// `rebuilt`: the operation replaced its region by new faces (the local rebuild of
// a self-intersecting polychord collapse), whose descriptors may recycle those of
// deleted faces: only the test against their own normal applies to them.
void check_applied(World<Mesh>& w, const std::string& sig_before, const std::string& what, bool rebuilt = false)
{
  check_applied_invariants(w, sig_before, what, true);
  for(auto f : faces(w.m))
  {
    auto it = w.ref.find(f);
    QMP_CHECK(rebuilt || it != w.ref.end(), what << ": a face appeared that was not there before");
    if(rebuilt || it == w.ref.end()) continue;
    if(!QOP::quad_corners_positive(corners(f, w.m), it->second, Kernel()))
    {
      std::ostringstream os;
      for(const auto& p : corners(f, w.m)) os << "(" << p << ") ";
      std::array<double, 3> own{ 0, 0, 0 };
      QOP::quad_reference_normal(corners(f, w.m), own);
      os << " ref " << it->second[0] << " " << it->second[1] << " " << it->second[2] << " own " << own[0] << " " << own[1] << " " << own[2];
      QMP_CHECK(false, what << ": a quad is not positively oriented against its reference normal before the operation: " << os.str());
    }
  }
  refresh_reference(w);
}

template <class Mesh>
void attempt_collapse_diagonal(World<Mesh>& w, std::mt19937& rng)
{
  auto fl = w.face_list();
  auto f = fl[rng() % fl.size()];
  auto h = halfedge(f, w.m);
  for(unsigned k = rng() % 4; k > 0; --k) h = next(h, w.m);
  const auto before = full_state(w.m, w.ft);
  const std::string sig = feature_signature(w.m, w.ft) + " " + feature_curves_signature(w.m, w.ft);
  const QMP::Operation_result r = QMP::collapse_diagonal(h, w.m, CGAL::parameters::edge_is_constrained_map(w.ft));
  record<Mesh>("collapse_diagonal", r);
  const std::string what = w.name + " collapse_diagonal";
  if(r) check_applied(w, sig, what);
  else QMP_CHECK(same_state(full_state(w.m, w.ft), before), what << ": refused (" << r << ") but the mesh changed");
}

std::size_t& self_adjacent_collapsed() { static std::size_t n = 0; return n; }
std::size_t& self_intersecting_collapsed() { static std::size_t n = 0; return n; }
std::size_t& feature_crossing_attempts() { static std::size_t n = 0; return n; }
std::size_t& feature_crossings_applied() { static std::size_t n = 0; return n; }
std::size_t& feature_edges_contracted() { static std::size_t n = 0; return n; }
std::size_t& closed_collapsed() { static std::size_t n = 0; return n; }
std::size_t& open_collapsed() { static std::size_t n = 0; return n; }
std::size_t& doublets_removed_by_polychord()
{
  static std::size_t n = 0;
  return n;
}

template <class Mesh>
void attempt_collapse_polychord(World<Mesh>& w, std::mt19937& rng)
{
  auto fl = w.face_list();
  auto f = fl[rng() % fl.size()];
  auto h = halfedge(f, w.m);
  for(unsigned k = rng() % 4; k > 0; --k) h = next(h, w.m);
  const auto before = full_state(w.m, w.ft);
  const std::string sig = feature_signature(w.m, w.ft) + " " + feature_curves_signature(w.m, w.ft);
  const std::size_t faces_before = count_faces(w.m);
  const QMP::Polychord<Mesh> pc = QMP::polychord(h, w.m);
  // distinct quads (a quad where the polychord crosses itself appears twice)
  const std::size_t length = std::set<typename boost::graph_traits<Mesh>::face_descriptor>(pc.faces.begin(), pc.faces.end()).size();
  const std::size_t crossed_ft = crossed_feature_edges(pc, w.m, w.ft);
  // every other attempt relaxes the free groups when pinned ones invert a quad
  static std::size_t calls = 0;
  const bool relax = (calls++ % 2) == 1;
  const QMP::Operation_result r = QMP::collapse_polychord(
      h, w.m, CGAL::parameters::edge_is_constrained_map(w.ft).number_of_relaxation_steps(relax ? 3u : 0u));
  record<Mesh>(relax ? "collapse_polychord(relaxed)" : "collapse_polychord", r);
  const std::string what = w.name + " collapse_polychord";
  if(crossed_ft > 0) ++feature_crossing_attempts();
  if(r)
  {
    // the polychord's quads, plus one quad per doublet removed (at most one per crossed edge)
    const std::size_t removed = faces_before - count_faces(w.m);
    QMP_CHECK(removed >= length && removed <= 2 * length + 1, what << ": " << removed << " faces removed, polychord length " << length);
    if(removed > length) ++doublets_removed_by_polychord();
    if(pc.is_self_adjacent) ++self_adjacent_collapsed();
    if(pc.is_self_intersecting) ++self_intersecting_collapsed();
    if(pc.is_closed) ++closed_collapsed(); else ++open_collapsed();
    if(crossed_ft > 0) { ++feature_crossings_applied(); feature_edges_contracted() += crossed_ft; }
    check_applied(w, sig, what, pc.is_self_intersecting);
  }
  else QMP_CHECK(same_state(full_state(w.m, w.ft), before), what << ": refused (" << r << ") but the mesh changed");
}

// Canonical comparison (independent of descriptor order and face start).
template <class Mesh>
bool canonical_equal(const Mesh& m, const Soup& s0)
{
  return canonical_faces(m) == canonical_faces(s0);
}

// Inserts a doublet into a random quad (split along a diagonal, split the
// diagonal at a point pulled towards a third corner), optionally marks its two
// edges as features, then removes it with remove_doublet.
template <class Mesh>
void attempt_remove_doublet(World<Mesh>& w, std::mt19937& rng, bool feature_doublet)
{
  typedef boost::graph_traits<Mesh> GTr;
  auto fl = w.face_list();
  auto f = fl[rng() % fl.size()];
  auto h = halfedge(f, w.m);
  for(unsigned k = rng() % 4; k > 0; --k) h = next(h, w.m);
  auto vpm = get(CGAL::vertex_point, w.m);
  const Point_3 a = get(vpm, source(h, w.m)), b = get(vpm, target(h, w.m)), c = get(vpm, target(next(h, w.m), w.m)),
                d = get(vpm, target(next(next(h, w.m), w.m), w.m));
  std::uniform_real_distribution<double> U(0.05, 0.4);
  const Point_3 mid = CGAL::midpoint(a, c);
  const Point_3 p = mid + U(rng) * (b - mid);
  const std::string what = w.name + (feature_doublet ? " remove_doublet(feature)" : " remove_doublet");

  const auto state0 = full_state(w.m, w.ft);
  const std::string sig0 = feature_signature(w.m, w.ft) + " " + feature_curves_signature(w.m, w.ft);
  // insert
  auto hd = CGAL::Euler::split_face(prev(h, w.m), next(h, w.m), w.m);
  put(w.ft, edge(hd, w.m), false);
  auto hv = CGAL::Euler::split_edge(hd, w.m);
  const typename GTr::vertex_descriptor v = target(hv, w.m);
  put(vpm, v, p);
  for(auto g : CGAL::halfedges_around_target(v, w.m)) put(w.ft, edge(g, w.m), feature_doublet);
  // the two new faces get the reference normals of their own (positively oriented or not) geometry
  const std::string sig1 = feature_signature(w.m, w.ft) + " " + feature_curves_signature(w.m, w.ft);
  const auto state1 = full_state(w.m, w.ft);
  // references of the doublet faces: their own normals
  refresh_reference(w);

  const QMP::Operation_result r = QMP::remove_doublet(v, w.m, CGAL::parameters::edge_is_constrained_map(w.ft));
  record<Mesh>(feature_doublet ? "remove_doublet(feature)" : "remove_doublet", r);
  if(r)
  {
    check_applied(w, sig1, what);
    if(!feature_doublet)
    {
      // the merge restores the quad; the fallback (a diagonal collapse through the doublet
      // vertex) restores its connectivity with the corner b or d of the quad moved to the
      // midpoint of it and p, or to p
      bool restored = same_state(full_state(w.m, w.ft), state0) || canonical_equal(w.m, state0.first);
      const std::pair<Point_3, Point_3> moves[] = { { b, CGAL::midpoint(b, p) }, { b, p }, { d, CGAL::midpoint(d, p) }, { d, p } };
      for(const auto& mv : moves)
      {
        if(restored) break;
        Soup moved = state0.first;
        std::size_t hits = 0;
        for(auto& x : moved.points)
          if(x == std::array<double, 3>{ mv.first.x(), mv.first.y(), mv.first.z() })
          {
            x = { mv.second.x(), mv.second.y(), mv.second.z() };
            ++hits;
          }
        if(hits == 1 && canonical_equal(w.m, moved)) { restored = true; ++stats()["remove_doublet (fallback)"].applied; }
      }
      QMP_CHECK(restored, what << ": removing the inserted doublet restored neither the quad nor its connectivity "
                                  "with one corner moved");
    }
  }
  else
  {
    QMP_CHECK(same_state(full_state(w.m, w.ft), state1), what << ": refused (" << r << ") but the mesh changed");
    // undo the insertion (test side): join v back, then join the two triangles
    auto hj = halfedge(v, w.m); // some halfedge into v
    CGAL::Euler::join_vertex(opposite(hj, w.m), w.m); // removes v, keeps the other endpoint
    auto e = halfedge(source(h, w.m), target(next(h, w.m), w.m), w.m);
    QMP_EXPECT(e.second, what << ": undo failed");
    CGAL::Euler::join_face(e.first, w.m);
    QMP_CHECK(QMP::is_valid_quad_mesh(w.m), what << ": undo left an invalid mesh");
    QMP_CHECK(feature_signature(w.m, w.ft) + " " + feature_curves_signature(w.m, w.ft) == sig0, what << ": undo changed the features");
    refresh_reference(w);
  }
}

template <class Mesh>
void run(std::size_t attempts, unsigned seed, std::size_t large_divisor)
{
  const auto cs = cases<Mesh>();
  // large (real) meshes get attempts / large_divisor each, the generated ones share the rest
  std::size_t nl = 0;
  for(const auto& c : cs) nl += c.large ? 1 : 0;
  const std::size_t large_share = attempts / large_divisor, rest = attempts - nl * large_share, ns = cs.size() - nl;
  std::size_t si = 0;

  for(std::size_t ci = 0; ci < cs.size(); ++ci)
  {
    std::mt19937 rng(seed + unsigned(ci) * 7919u);
    // A fresh World per mesh: the feature map is a dynamic property of its mesh.
    std::unique_ptr<World<Mesh>> wp(new World<Mesh>());
    const std::string name = std::string(mesh_name<Mesh>()) + " " + cs[ci].name;
    init_world(*wp, cs[ci].make, cs[ci].features, name);
    const std::size_t per_case = cs[ci].large ? large_share : rest / ns + (si < rest % ns ? 1 : 0);
    if(!cs[ci].large) ++si;
    const std::size_t crossings0 = feature_crossings_applied(), pc_attempts0 = stats()["collapse_polychord"].attempts,
                      pc_applied0 = stats()["collapse_polychord"].applied;
    for(std::size_t k = 0; k < per_case; ++k)
    {
      if(count_faces(wp->m) * 3 < wp->initial_faces || count_faces(wp->m) < 8)
      {
        wp.reset(new World<Mesh>());
        init_world(*wp, cs[ci].make, cs[ci].features, name);
      }
      World<Mesh>& w = *wp;
      const unsigned op = rng() % 20;
      if(op < 11) attempt_collapse_diagonal(w, rng);
      else if(op < 15) attempt_collapse_polychord(w, rng);
      else attempt_remove_doublet(w, rng, cs[ci].features && op >= 18);
    }
    if(cs[ci].large)
      std::cout << name << ": " << per_case << " attempts, collapse_polychord attempted "
                << stats()["collapse_polychord"].attempts - pc_attempts0 << ", applied "
                << stats()["collapse_polychord"].applied - pc_applied0 << ", of which crossing feature edges "
                << feature_crossings_applied() - crossings0 << std::endl;
  }
}

int main(int argc, char** argv)
{
  const std::size_t attempts = argc > 1 ? std::size_t(std::strtoul(argv[1], nullptr, 10)) : 20000;
  const std::size_t large_divisor = argc > 2 ? (std::max)(std::size_t(20), std::size_t(std::strtoul(argv[2], nullptr, 10))) : 200;
  run<SM>(surface_mesh_share(attempts), 12345u, large_divisor);
  QMP_ALSO_ON_POLYHEDRON(run<Polyhedron>(attempts - surface_mesh_share(attempts), 12345u, large_divisor));

  print_operator_stats(attempts, 26, [] {
    std::cout << "polychord collapses applied: closed " << closed_collapsed() << ", open " << open_collapsed()
              << ", self-adjacent " << self_adjacent_collapsed() << ", self-intersecting " << self_intersecting_collapsed()
              << ", with doublet removal " << doublets_removed_by_polychord() << std::endl;
    std::cout << "polychord collapses crossing feature edges: attempted " << feature_crossing_attempts() << ", applied "
              << feature_crossings_applied() << ", feature edges contracted " << feature_edges_contracted() << std::endl;
  });
  return report("test_operators_random");
}
