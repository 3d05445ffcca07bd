// SPDX-License-Identifier: GPL-3.0-or-later
//
// Valence improvement by edge rotations (improve_valences_by_edge_rotations):
// exact cases on a grid and invariants on an irregular closed mesh.

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/improve_valences.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/rotate_quad_edge.h>
#include <CGAL/Quad_mesh_processing/statistics.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/quality_guard.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <random>
#include <vector>
#include <unordered_map>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

template <class Mesh>
std::map<std::size_t, std::size_t> valences(const Mesh& m)
{
  std::map<std::size_t, std::size_t> h;
  for(auto v : vertices(m)) ++h[QMP::internal::vertex_valence(v, m)];
  return h;
}

// the faces as cycles of their corner points, each starting at its smallest point, in the
// order of the face descriptors (the grid's points are distinct)
template <class Mesh>
std::vector<std::vector<std::array<double, 3>>> face_cycles(const Mesh& m)
{
  std::vector<std::vector<std::array<double, 3>>> out;
  for(auto f : faces(m))
  {
    std::vector<std::array<double, 3>> c;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
    {
      const auto p = get(CGAL::vertex_point, m, v);
      c.push_back({ { CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) } });
    }
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    out.push_back(c);
  }
  return out;
}

// a 16 x 16 grid after 10 to 39 random rotations of its interior edges
template <class Mesh>
void make_scrambled_grid(std::mt19937& rng, Mesh& m)
{
  QMP::make_quad_grid(16, 16, m);
  std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> hs;
  for(auto e : edges(m)) if(!is_border(e, m)) hs.push_back(halfedge(e, m));
  const std::size_t wanted = 10 + rng() % 30;
  std::size_t scrambled = 0;
  for(std::size_t t = 0; t < 4 * wanted && scrambled < wanted; ++t)
  {
    const auto h = hs[rng() % hs.size()];
    const auto dir = rng() % 2 ? QMP::Rotation_direction::clockwise : QMP::Rotation_direction::counterclockwise;
    if(QMP::rotate_quad_edge(h, dir, m)) ++scrambled;
  }
}

// the interior edge of the grid whose source is nearest to (x, y)
template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor interior_halfedge_near(const Mesh& m, double x, double y)
{
  typename boost::graph_traits<Mesh>::halfedge_descriptor best = boost::graph_traits<Mesh>::null_halfedge();
  double bd = 1e300;
  for(auto h : halfedges(m))
  {
    if(is_border_edge(h, m)) continue;
    const auto p = get(CGAL::vertex_point, m, source(h, m)), q = get(CGAL::vertex_point, m, target(h, m));
    const double d = CGAL::square(0.5 * (p.x() + q.x()) - x) + CGAL::square(0.5 * (p.y() + q.y()) - y);
    if(d < bd) { bd = d; best = h; }
  }
  return best;
}

// A rotated edge in a regular grid makes two valence-3 and two valence-5 vertices;
// the valence improvement finds the rotation back and restores every valence.
template <class Mesh>
void test_grid_roundtrip()
{
  const std::string what = std::string("grid round trip on ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_grid(6, 6, m);
  const auto before = valences(m);
  const auto h = interior_halfedge_near(m, 0.5, 0.5 + 1. / 12.);
  QMP_EXPECT(bool(QMP::rotate_quad_edge(h, QMP::Rotation_direction::counterclockwise, m)), what << ": setup rotation refused");
  const auto rotated = valences(m);
  QMP_EXPECT(rotated != before, what << ": the rotation changed no valence");
  QMP_EXPECT_EQ(rotated.count(5) ? rotated.at(5) : 0u, std::size_t(2), what << ": valence-5 vertices after the setup rotation");
  const std::size_t n = QMP::improve_valences_by_edge_rotations(m);
  QMP_EXPECT_EQ(n, std::size_t(1), what << ": rotations applied");
  QMP_EXPECT(valences(m) == before, what << ": valences not restored");
  QMP_EXPECT(QMP::check_mesh_validity(m).is_valid_quad_mesh(), what << ": invalid mesh");
  QMP_EXPECT(QMP::compute_statistics(m).scaled_jacobian.min > 0., what << ": inverted quad");
  // nothing left to improve: a second call applies nothing and leaves the mesh as it is
  QMP_EXPECT_EQ(QMP::improve_valences_by_edge_rotations(m), std::size_t(0), what << ": second call");
}

// Feature edges are never rotated: with the rotated edge constrained, that edge stays.
template <class Mesh>
void test_feature_kept()
{
  const std::string what = std::string("grid with a feature edge on ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_grid(6, 6, m);
  const auto h = interior_halfedge_near(m, 0.5, 0.5 + 1. / 12.);
  QMP_EXPECT(bool(QMP::rotate_quad_edge(h, QMP::Rotation_direction::counterclockwise, m)), what << ": setup rotation refused");
  std::unordered_map<typename boost::graph_traits<Mesh>::edge_descriptor, bool> f;
  for(auto e : edges(m)) f[e] = false;
  const auto e0 = edge(h, m);
  f[e0] = true;
  const auto s0 = source(h, m), t0 = target(h, m);
  QMP::improve_valences_by_edge_rotations(m, CGAL::parameters::edge_is_constrained_map(boost::make_assoc_property_map(f)));
  QMP_EXPECT(source(halfedge(e0, m), m) == s0 && target(halfedge(e0, m), m) == t0, what << ": the feature edge was rotated");
  std::size_t nf = 0;
  for(auto e : edges(m)) nf += f[e] ? 1 : 0;
  QMP_EXPECT_EQ(nf, std::size_t(1), what << ": feature edges");
  QMP_EXPECT(QMP::check_mesh_validity(m).is_valid_quad_mesh(), what << ": invalid mesh");
}

// A grid made irregular by random rotations (fixed seed): counts, topology and validity
// kept, fewer irregular vertices.
template <class Mesh>
void test_scrambled_grid()
{
  const std::string what = std::string("scrambled grid on ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_grid(10, 10, m);
  std::mt19937 rng(7);
  std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> hs;
  for(auto e : edges(m)) if(!is_border(e, m)) hs.push_back(halfedge(e, m));
  std::size_t scrambled = 0;
  for(int k = 0; k < 40 && scrambled < 12; ++k)
  {
    const auto h = hs[rng() % hs.size()];
    const auto dir = rng() % 2 ? QMP::Rotation_direction::clockwise : QMP::Rotation_direction::counterclockwise;
    if(QMP::rotate_quad_edge(h, dir, m)) ++scrambled;
  }
  QMP_EXPECT(scrambled >= 6, what << ": only " << scrambled << " setup rotations");
  const QMP::Mesh_validity v0 = QMP::check_mesh_validity(m);
  const auto s0 = QMP::compute_statistics(m);
  const std::size_t n = QMP::improve_valences_by_edge_rotations(m);
  const QMP::Mesh_validity v1 = QMP::check_mesh_validity(m);
  const auto s1 = QMP::compute_statistics(m);
  QMP_EXPECT(v1.is_valid_quad_mesh(), what << ": " << v1.first_problem());
  QMP_EXPECT_EQ(v1.euler_characteristic, v0.euler_characteristic, what);
  QMP_EXPECT_EQ(count_faces(m), std::size_t(v0.number_of_faces), what);
  QMP_EXPECT_EQ(count_vertices(m), std::size_t(v0.number_of_vertices), what);
  QMP_EXPECT(n > 0, what << ": no rotation applied");
  QMP_EXPECT(s1.valence.extraordinary < s0.valence.extraordinary, what << ": " << s0.valence.extraordinary << " -> " << s1.valence.extraordinary);
  QMP_EXPECT(s1.scaled_jacobian.min > 0., what << ": inverted quad");
  QMP_EXPECT_EQ(s1.valence.extraordinary, std::size_t(0), what << ": irregular interior vertices left (seed 7)");
  std::cout << what << ": " << n << " rotations, " << s0.valence.percent_ideal << " -> " << s1.valence.percent_ideal
            << " % ideal" << std::endl;
}

// Two irregular pairs that no single rotation improves: a rotated edge of a regular grid,
// then a neutral rotation that moves one of its irregular vertices by one edge. The sweep of
// rotation pairs (a neutral rotation, then an improving one next to it) must restore the
// regular grid; the greedy sweep alone, by the precondition checked here, applies nothing.
template <class Mesh>
void test_rotation_pairs()
{
  typedef boost::graph_traits<Mesh> GTr;
  const std::string what = std::string("rotation pairs on ") + mesh_name<Mesh>();
  auto valence = [](const Mesh& m) { return [&m](typename GTr::vertex_descriptor v) { return QMP::internal::vertex_valence(v, m); }; };
  auto on_border = [](const Mesh& m) { return [&m](typename GTr::vertex_descriptor v) { return QMP::internal::is_boundary_vertex(v, m); }; };
  const QMP::Rotation_direction dirs[2] = { QMP::Rotation_direction::counterclockwise, QMP::Rotation_direction::clockwise };
  auto improving_rotation_exists = [&](const Mesh& m) {
    for(auto e : edges(m))
    {
      if(is_border(e, m)) continue;
      for(auto d : dirs)
      {
        int f, c;
        QMP::internal::Operators::rotation_valence_change(halfedge(e, m), d, m, valence(m), on_border(m), f, c);
        if(QMP::internal::Operators::is_valence_improvement(f, c)) return true;
      }
    }
    return false;
  };
  std::size_t cases = 0, restored = 0;
  // every neutral second rotation at the four irregular vertices of the first one
  for(std::size_t k = 0; k < 64 && cases < 8; ++k)
  {
    Mesh m;
    QMP::make_quad_grid(8, 8, m);
    const auto before = valences(m);
    const auto h = interior_halfedge_near(m, 0.5, 0.5);
    QMP_EXPECT(bool(QMP::rotate_quad_edge(h, QMP::Rotation_direction::counterclockwise, m)), what << ": setup rotation refused");
    std::vector<std::pair<typename GTr::halfedge_descriptor, QMP::Rotation_direction>> neutral;
    for(auto e : edges(m))
    {
      if(is_border(e, m) || e == edge(h, m)) continue;
      for(auto d : dirs)
      {
        int f, c;
        QMP::internal::Operators::rotation_valence_change(halfedge(e, m), d, m, valence(m), on_border(m), f, c);
        if(f == 0 && c == 0) neutral.emplace_back(halfedge(e, m), d);
      }
    }
    if(k >= neutral.size()) break;
    if(!QMP::rotate_quad_edge(neutral[k].first, neutral[k].second, m)) continue;
    if(improving_rotation_exists(m)) continue; // a single rotation suffices: not a pair case
    ++cases;
    const std::size_t n = QMP::improve_valences_by_edge_rotations(m);
    QMP_EXPECT(QMP::check_mesh_validity(m).is_valid_quad_mesh(), what << ": invalid mesh");
    QMP_EXPECT(QMP::compute_statistics(m).scaled_jacobian.min > 0., what << ": inverted quad");
    QMP_EXPECT(n >= 2, what << ": " << n << " rotations");
    if(valences(m) == before) ++restored;
  }
  QMP_EXPECT(cases >= 2, what << ": only " << cases << " configurations without an improving single rotation");
  QMP_EXPECT_EQ(restored, cases, what << ": configurations restored to the regular grid");
  std::cout << what << ": " << restored << " of " << cases << " restored" << std::endl;
}

// Chains: a rotated edge of a regular grid, then a walk of 3 to 8 random neutral rotations
// (fixed seed) that moves its irregular vertices apart. The cases that the pairs alone
// (max_neutral_chain_length(2), no detours) leave irregular must be restored to the regular
// grid by the default chains; the pairs alone, by the selection of the cases, do not.
template <class Mesh>
void test_rotation_chains()
{
  typedef boost::graph_traits<Mesh> GTr;
  const std::string what = std::string("rotation chains on ") + mesh_name<Mesh>();
  const QMP::Rotation_direction dirs[2] = { QMP::Rotation_direction::counterclockwise, QMP::Rotation_direction::clockwise };
  std::mt19937 rng(11);
  std::size_t cases = 0, restored = 0, walks = 0;
  for(std::size_t k = 0; k < 200 && cases < 12; ++k)
  {
    Mesh m;
    QMP::make_quad_grid(14, 14, m);
    const auto before = valences(m);
    QMP_EXPECT(bool(QMP::rotate_quad_edge(interior_halfedge_near(m, 0.5, 0.5), QMP::Rotation_direction::counterclockwise, m)),
               what << ": setup rotation refused");
    auto valence = [&m](typename GTr::vertex_descriptor v) { return QMP::internal::vertex_valence(v, m); };
    auto on_border = [&m](typename GTr::vertex_descriptor v) { return QMP::internal::is_boundary_vertex(v, m); };
    const std::size_t steps = 3 + rng() % 6;
    std::size_t done = 0;
    for(std::size_t t = 0; t < 4 * steps && done < steps; ++t)
    {
      std::vector<std::pair<typename GTr::halfedge_descriptor, QMP::Rotation_direction>> neutral;
      for(auto e : edges(m))
      {
        if(is_border(e, m)) continue;
        for(auto d : dirs)
        {
          int f, c;
          QMP::internal::Operators::rotation_valence_change(halfedge(e, m), d, m, valence, on_border, f, c);
          if(f == 0 && c == 0) neutral.emplace_back(halfedge(e, m), d);
        }
      }
      if(neutral.empty()) break;
      const auto& r = neutral[rng() % neutral.size()];
      if(QMP::rotate_quad_edge(r.first, r.second, m)) ++done;
    }
    if(done < 3 || valences(m) == before) continue;
    ++walks;
    Mesh pairs_only = m;
    QMP::improve_valences_by_edge_rotations(
        pairs_only, QMP::parameters::max_neutral_chain_length(
                        2u, QMP::parameters::max_detour_chain_length(0u, QMP::parameters::max_wide_detour_chain_length(0u))));
    if(valences(pairs_only) == before) continue; // the pairs suffice: not a chain case
    ++cases;
    const auto s0 = QMP::compute_statistics(m);
    const std::size_t n = QMP::improve_valences_by_edge_rotations(m);
    const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
    QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
    QMP_EXPECT_EQ(count_faces(m), std::size_t(14 * 14), what << ": faces");
    QMP_EXPECT(QMP::compute_statistics(m).scaled_jacobian.min > 0., what << ": inverted quad");
    QMP_EXPECT(n >= 3, what << ": " << n << " rotations");
    QMP_EXPECT(QMP::compute_statistics(m).valence.extraordinary <= s0.valence.extraordinary, what << ": more irregular vertices");
    if(valences(m) == before) ++restored;
  }
  QMP_EXPECT(cases >= 4, what << ": only " << cases << " of " << walks << " walks need chains");
  QMP_EXPECT_EQ(restored, cases, what << ": chain cases restored to the regular grid");
  std::cout << what << ": " << walks << " walks, " << cases << " need chains, " << restored << " restored" << std::endl;
}

// revert_rotate_quad_edge() after a rotation restores every face's corners (as cycles, by
// face descriptor) and, with the two old ends put back, every point; the rotated halfedge is
// as it was. (The faces are compared after the points are put back.)
template <class Mesh>
void test_revert_rotation()
{
  typedef boost::graph_traits<Mesh> GTr;
  const std::string what = std::string("revert rotation on ") + mesh_name<Mesh>();
  std::size_t checked = 0;
  for(const QMP::Rotation_direction d : { QMP::Rotation_direction::counterclockwise, QMP::Rotation_direction::clockwise })
  {
    Mesh m;
    QMP::make_quad_grid(5, 5, m);
    const auto c0 = face_cycles(m);
    const auto h = interior_halfedge_near(m, 0.5, 0.5 + 1. / 10.);
    const typename GTr::vertex_descriptor a = source(h, m), b = target(h, m);
    const auto pa = get(CGAL::vertex_point, m, a), pb = get(CGAL::vertex_point, m, b);
    QMP_EXPECT(bool(QMP::rotate_quad_edge(h, d, m)), what << ": rotation refused");
    QMP_EXPECT(face_cycles(m) != c0, what << ": the rotation changed nothing");
    QMP::internal::Operators::revert_rotate_quad_edge(h, d, m, get(CGAL::vertex_point, m));
    put(get(CGAL::vertex_point, m), a, pa);
    put(get(CGAL::vertex_point, m), b, pb);
    QMP_EXPECT(face_cycles(m) == c0, what << ": faces not restored");
    QMP_EXPECT(source(h, m) == a && target(h, m) == b, what << ": the halfedge is not restored");
    QMP_EXPECT(QMP::check_mesh_validity(m).is_valid_quad_mesh(), what << ": invalid mesh");
    QMP_EXPECT(QMP::compute_statistics(m).scaled_jacobian.min > 0.999, what << ": the grid's quads are not back");
    ++checked;
  }
  QMP_EXPECT_EQ(checked, std::size_t(2), what);
}

// Wide detours: scrambled grids (random rotations, fixed seed) that the rotations without wide
// detours (max_wide_detour_chain_length(0)) leave with irregular vertices. With the default
// wide detours, no case may end with more irregular vertices, every result stays a valid quad
// mesh without inverted quad, and some cases must end with fewer.
template <class Mesh>
void test_wide_detours()
{
  const std::string what = std::string("wide detours on ") + mesh_name<Mesh>();
  std::mt19937 rng(23);
  std::size_t cases = 0, better = 0, regular = 0, total_before = 0, total_after = 0;
  for(int k = 0; k < 120; ++k)
  {
    Mesh m;
    make_scrambled_grid(rng, m);
    Mesh narrow = m;
    QMP::improve_valences_by_edge_rotations(narrow, QMP::parameters::max_wide_detour_chain_length(0u));
    const std::size_t before = QMP::compute_statistics(narrow).valence.extraordinary;
    if(before == 0) continue;
    ++cases;
    const std::size_t n = QMP::improve_valences_by_edge_rotations(m);
    const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
    QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
    QMP_EXPECT_EQ(count_faces(m), std::size_t(16 * 16), what << ": faces");
    const auto s1 = QMP::compute_statistics(m);
    QMP_EXPECT(s1.scaled_jacobian.min > 0., what << ": inverted quad");
    QMP_EXPECT(n > 0 || s1.valence.extraordinary == before, what << ": no rotation, different result");
    QMP_EXPECT(s1.valence.extraordinary <= before, what << ": case " << k << ": " << before << " -> " << s1.valence.extraordinary);
    total_before += before;
    total_after += s1.valence.extraordinary;
    if(s1.valence.extraordinary < before) ++better;
    if(s1.valence.extraordinary == 0) ++regular;
  }
  // (seed 23: 25 cases, 17 improved, 15 of them to the regular grid, 124 -> 53 irregular vertices)
  QMP_EXPECT(cases >= 20, what << ": only " << cases << " cases that the other chains leave irregular");
  QMP_EXPECT(better >= 12, what << ": only " << better << " of " << cases << " cases improved");
  QMP_EXPECT(regular >= 10, what << ": only " << regular << " of " << cases << " cases made regular");
  QMP_EXPECT(2 * total_after < total_before, what << ": irregular vertices " << total_before << " -> " << total_after);
  std::cout << what << ": " << cases << " cases left irregular without them, " << better << " improved, " << regular
            << " regular; irregular vertices " << total_before << " -> " << total_after << std::endl;
}

// The deferred test of the chains (improve_valences_by_edge_rotations_if() with `defer`), on
// scrambled grids (fixed seed) where chains apply: with step and chain tests that accept
// everything, the result is the one of the plain call; with a chain test that refuses
// everything, the one of the single rotations alone (no chains, every refused chain undone
// exactly). The chain test sees the net change of each completed chain: as many quads before
// as after, some of them changed, and the quads after are faces of the mesh at that moment.
template <class Mesh>
void test_deferred_chains()
{
  const std::string what = std::string("deferred chain test on ") + mesh_name<Mesh>();
  std::mt19937 rng(31);
  auto accept_all = [](const auto&) { return true; };
  std::size_t cases = 0, with_chains = 0, offered = 0;
  for(int k = 0; k < 40; ++k)
  {
    Mesh m;
    make_scrambled_grid(rng, m);
    const auto np = CGAL::parameters::default_values();
    Mesh plain = m, deferred = m, refused = m, singles = m;
    const std::size_t n_plain = QMP::internal::improve_valences_by_edge_rotations_if(plain, np, accept_all);
    bool faces_seen = true;
    std::size_t seen_here = 0;
    auto chain_all = [&](const auto& before, const auto& after) {
      ++seen_here;
      QMP_EXPECT_EQ(before.size(), after.size(), what << ": case " << k << ": quads before and after");
      QMP_EXPECT(before != after, what << ": case " << k << ": a chain that changes nothing");
      const auto current = face_cycles(deferred);
      for(const auto& q : after)
      {
        std::vector<std::array<double, 3>> c;
        for(const auto& p : q) c.push_back({ { CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) } });
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        faces_seen = faces_seen && std::find(current.begin(), current.end(), c) != current.end();
      }
      return true;
    };
    const std::size_t n_deferred = QMP::internal::improve_valences_by_edge_rotations_if(
        deferred, np, accept_all, false, accept_all, chain_all, true);
    QMP_EXPECT(faces_seen, what << ": case " << k << ": a quad after a chain is not a face of the mesh");
    QMP_EXPECT_EQ(n_deferred, n_plain, what << ": case " << k << ": rotations with accepting tests");
    QMP_EXPECT(face_cycles(deferred) == face_cycles(plain), what << ": case " << k << ": result with accepting tests");
    const std::size_t n_refused = QMP::internal::improve_valences_by_edge_rotations_if(
        refused, np, accept_all, false, accept_all, [](const auto&, const auto&) { return false; }, true);
    const std::size_t n_singles = QMP::internal::improve_valences_by_edge_rotations_if(
        singles,
        QMP::parameters::max_neutral_chain_length(
            0u, QMP::parameters::max_detour_chain_length(0u, QMP::parameters::max_wide_detour_chain_length(0u, np))),
        accept_all);
    QMP_EXPECT_EQ(n_refused, n_singles, what << ": case " << k << ": rotations with every chain refused");
    QMP_EXPECT(face_cycles(refused) == face_cycles(singles), what << ": case " << k << ": result with every chain refused");
    const QMP::Mesh_validity v = QMP::check_mesh_validity(refused);
    QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
    ++cases;
    offered += seen_here;
    if(seen_here > 0 && n_plain > n_singles) ++with_chains;
  }
  QMP_EXPECT(with_chains >= 10, what << ": only " << with_chains << " of " << cases << " cases kept a chain");
  std::cout << what << ": " << cases << " cases, " << with_chains << " with chains, " << offered << " chains tested"
            << std::endl;
}

// Builds the two quads `quads` on the points `pts` (xy plane) into m and returns a halfedge of
// their shared edge.
template <class Mesh, class Point>
typename boost::graph_traits<Mesh>::halfedge_descriptor two_quads(const std::vector<Point>& pts,
                                                                  const std::vector<std::vector<std::size_t>>& quads,
                                                                  Mesh& m, const std::string& what)
{
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, quads, m);
  QMP_EXPECT(CGAL::is_valid_polygon_mesh(m) && count_faces(m) == 2, what << ": two quads");
  typename boost::graph_traits<Mesh>::halfedge_descriptor shared = boost::graph_traits<Mesh>::null_halfedge();
  for(auto hh : halfedges(m))
    if(!is_border_edge(hh, m)) shared = hh;
  QMP_EXPECT(shared != boost::graph_traits<Mesh>::null_halfedge(), what << ": the shared edge");
  return shared;
}

// The rotations' quality guard on corners between two constrained edges: two quads {0,1,4,5},
// {1,2,3,4} on a border bent by 14 degrees at both ends p1, p4 of their shared edge (each moved
// out by tan(7 deg)). Either rotation of the shared edge leaves p1 in one new quad and p4 in the
// other, each with a corner of 166 degrees between two border edges (sine 0.242), while the two
// quads before are near rectangles: the worst quad after is above min(0.2, before) = 0.2, so only
// the separate bound on such corners, min(0.3, 1) (none before), refuses it.
template <class Mesh>
void test_rotation_structural_corner()
{
  const std::string what = std::string("rotation onto a bent border, ") + mesh_name<Mesh>();
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  const double h = std::tan(7. * 3.14159265358979323846 / 180.);
  std::vector<Point> pts = { Point(-1, 0, 0), Point(0, -h, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1 + h, 0), Point(-1, 1, 0) };
  std::vector<std::vector<std::size_t>> quads = { { 0, 1, 4, 5 }, { 1, 2, 3, 4 } };
  Mesh m;
  const halfedge_descriptor shared = two_quads(pts, quads, m, what);
  const auto vpm = get(CGAL::vertex_point, m);
  const CGAL::Constant_property_map<typename boost::graph_traits<Mesh>::edge_descriptor, bool> no_features(false);
  for(const auto dir : { QMP::Rotation_direction::clockwise, QMP::Rotation_direction::counterclockwise })
  {
    bool planned = false, old_guard = false, guard = true;
    double worst_before = 0., worst_after = 0., structural = 0.;
    const QMP::Operation_result r = QMP::internal::Operators::rotate_quad_edge_if(shared, dir, m, CGAL::parameters::default_values(),
                                                                                  [&](const auto& plan) {
      planned = true;
      const auto q = QMP::internal::Operators::edge_rotation_quality(plan, m, vpm, no_features);
      worst_before = q.before;
      worst_after = q.after;
      structural = q.structural_after;
      old_guard = q.acceptable(QMP::internal::Operators::default_rotation_quality_bound);
      guard = QMP::internal::Operators::rotation_quality_acceptable(plan, m, vpm, no_features);
      return false;
    });
    QMP_EXPECT(planned && !r, what << ": the operator plans the rotation, the test refuses it (" << r << ")");
    QMP_EXPECT(worst_before > 0.9, what << ": near rectangles before (" << worst_before << ")");
    QMP_EXPECT_NEAR(structural, std::sin(166. * 3.14159265358979323846 / 180.), 1e-9, what << ": the corners at p1 and p4");
    QMP_EXPECT(worst_after >= 0.2, what << ": the worst quad after " << worst_after << " passes min(0.2, before)");
    QMP_EXPECT(old_guard, what << ": a single bound of 0.2 accepts it");
    QMP_EXPECT(!guard, what << ": the rotations' guard refuses the corner of 0.242 < min(0.3, 1)");
  }
  QMP_EXPECT_EQ(QMP::improve_valences_by_edge_rotations(m), std::size_t(0), what << ": nothing rotated");
  QMP_EXPECT(QMP::check_mesh_validity(m).is_valid_quad_mesh(), what << ": valid");
}

// The count of bad corners in the rotations' guard: two quads {0,1,2,3}, {3,4,5,0} on a border
// whose points 1, 2, 3, 4 are almost on a line, the old quad having one corner of about eps at 2.
// The rotation onto the diagonal 1-4 makes the quad (1, 2, 3, 4), whose four corners are all
// about eps (a quad of no width along the border: the fold of the anchor remesh), and whose worst
// corner is the old one at 2, so min(0.2, before) accepts it; the guard refuses it for its four
// corners below 0.2 where there was one. The other rotation (diagonal 2-5) leaves one bad corner
// (2 eps at 3) and passes.
template <class Mesh>
void test_rotation_degenerate_quad()
{
  const std::string what = std::string("rotation into a thin quad, ") + mesh_name<Mesh>();
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  const double eps = 1e-3;
  std::vector<Point> pts = { Point(1, 2, 0), Point(0, 0, 0), Point(1, -eps, 0), Point(2, -eps, 0), Point(3, eps, 0), Point(3, 2, 0) };
  std::vector<std::vector<std::size_t>> quads = { { 0, 1, 2, 3 }, { 3, 4, 5, 0 } };
  Mesh m;
  const halfedge_descriptor shared = two_quads(pts, quads, m, what);
  const auto vpm = get(CGAL::vertex_point, m);
  const CGAL::Constant_property_map<typename boost::graph_traits<Mesh>::edge_descriptor, bool> no_features(false);
  std::size_t thin = 0, other = 0;
  for(const auto dir : { QMP::Rotation_direction::clockwise, QMP::Rotation_direction::counterclockwise })
  {
    bool planned = false, old_guard = false, guard = false, is_thin = false;
    std::size_t low_before = 0, low_after = 0;
    QMP::internal::Operators::rotate_quad_edge_if(shared, dir, m, CGAL::parameters::default_values(), [&](const auto& plan) {
      planned = true;
      const auto q = QMP::internal::Operators::edge_rotation_quality(plan, m, vpm, no_features);
      old_guard = q.acceptable(QMP::internal::Operators::default_rotation_quality_bound, QMP::internal::Operators::default_quality_bound);
      guard = QMP::internal::Operators::rotation_quality_acceptable(plan, m, vpm, no_features);
      low_before = q.low_before;
      low_after = q.low_after;
      for(const auto& quad : plan.new_quads)
      {
        const std::array<double, 4> c = QMP::internal::corner_scaled_jacobians(quad);
        is_thin = is_thin || (c[0] < 0.01 && c[1] < 0.01 && c[2] < 0.01 && c[3] < 0.01);
      }
      return false;
    });
    QMP_EXPECT(planned, what << ": the operator plans both rotations");
    QMP_EXPECT(old_guard, what << ": min(bound, before) accepts both");
    if(is_thin)
    {
      ++thin;
      QMP_EXPECT_EQ(low_before, std::size_t(1), what << ": one bad corner before");
      QMP_EXPECT_EQ(low_after, std::size_t(4), what << ": four in the thin quad");
      QMP_EXPECT(!guard, what << ": the guard refuses the thin quad");
    }
    else
    {
      ++other;
      QMP_EXPECT_EQ(low_after, std::size_t(1), what << ": one bad corner after the other rotation");
      QMP_EXPECT(guard, what << ": the guard accepts the other rotation");
    }
  }
  QMP_EXPECT(thin == 1 && other == 1, what << ": one rotation of each kind (" << thin << ", " << other << ")");
}

int main()
{
  test_grid_roundtrip<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_grid_roundtrip<Polyhedron>());
  test_feature_kept<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_feature_kept<Polyhedron>());
  test_scrambled_grid<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_scrambled_grid<Polyhedron>());
  test_rotation_pairs<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_rotation_pairs<Polyhedron>());
  test_rotation_chains<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_rotation_chains<Polyhedron>());
  test_revert_rotation<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_revert_rotation<Polyhedron>());
  test_wide_detours<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_wide_detours<Polyhedron>());
  test_deferred_chains<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_deferred_chains<Polyhedron>());
  test_rotation_structural_corner<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_rotation_structural_corner<Polyhedron>());
  test_rotation_degenerate_quad<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_rotation_degenerate_quad<Polyhedron>());
  return report("test_improve_valences");
}
