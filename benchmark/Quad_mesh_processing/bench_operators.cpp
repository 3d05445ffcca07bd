// SPDX-License-Identifier: GPL-3.0-or-later
//
// Throughput of the transactional quad-mesh operators, side by side, in the
// same run, with CGAL's Euler::collapse_edge guarded by
// Euler::does_satisfy_link_condition on a triangle mesh with the same number
// of faces.
//
//  - quad mesh:     linear_quad_split() of the input (default: CGAL's
//                   fandisk_large.off, 31,682 triangles -> 95,046 quads);
//  - triangle mesh: one step of CGAL's Subdivision_method_3::Sqrt3 of the
//                   same input (every triangle becomes 3: 95,046 triangles).
//  - the last rows repeat three operators on the quad mesh with the sharp
//    edges of the input (PMP::detect_sharp_edges, 30 degrees, kept through the
//    split) as edge_is_constrained_map, and with QEM_placement (quadrics of
//    the 4-triangle centroid split, Quad_quadrics, built once per copy, untimed,
//    and kept up to date by the operators) instead of the midpoint / centroid.
//
// Each row works on fresh copies of its mesh (copy k seeded with seed + k,
// std::mt19937) and makes a fixed number of attempts per copy on elements
// drawn uniformly at random among the current ones: a face and one of its
// corners (our halfedge operators), a face and one of its edges (CGAL). The
// numbers are chosen so that a copy loses or gains at most about a quarter
// of its faces. Operators always validate (Link condition, exact inversion
// test, features, boundary; there is no switch to turn it off). Only the
// operator calls are timed (the CGAL row: the link-condition test, the
// collapse and the midpoint placement); drawing the element is not (the clock
// readings add about 30 ns to each timed call, 2-4 % of a CGAL collapse). Each row
// runs `runs` times (default 3) and reports the best time; the counts must
// be identical in every run (determinism). After each copy of the first run
// the final mesh is checked: is_valid_quad_mesh(), unchanged Euler characteristic, boundary
// loops, components and feature-graph topology, and every quad passes the operators' exact corner
// test against its own reference normal (no inverted quad); for CGAL,
// is_valid_polygon_mesh() and is_triangle_mesh(). The program returns 1 if a
// check fails.
//
// Usage: bench_operators [mesh.off [scale [runs [seed]]]]
//   scale multiplies the numbers of attempts (default 1), seed the RNG seed (default 42).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/collapse_polychord.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/merge_quad_edge.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/remove_doublets.h>
#include <CGAL/Quad_mesh_processing/split_polychord.h>
#include <CGAL/Quad_mesh_processing/vertex_placement.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> SM;
typedef CGAL::Polyhedron_3<K> Poly;
namespace QMP = CGAL::Quad_mesh_processing;
namespace QOP = CGAL::Quad_mesh_processing::internal::Operators;

// ------------------------------------------------------------ utilities

// Uniform integer in [0, n) from the 32-bit output of mt19937 (same on every platform).
static std::size_t draw(std::mt19937& rng, std::size_t n) { return std::size_t((std::uint64_t(rng()) * n) >> 32); }

template <class Mesh> std::size_t count_faces(const Mesh& m) { return std::size_t(std::distance(faces(m).begin(), faces(m).end())); }
// constant-time face counts
static std::size_t live_faces(const SM& m) { return std::size_t(m.number_of_faces()); }
static std::size_t live_faces(const Poly& m) { return std::size_t(m.size_of_facets()); }

static double peak_rss_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.; // kilobytes on Linux
}

// Uniform random face among the current ones.
//
// Surface_mesh: an index below num_faces(), redrawn while it names a removed face.
//
// Other meshes (Polyhedron_3, whose handles of deleted faces cannot be
// tested): a snapshot of the faces. Before each operation, the faces within
// two rings of the faces of the target edge are collected (every face that
// the operators run here on Polyhedron_3, collapse_diagonal(), merge_quad_edge()
// and CGAL's Euler::collapse_edge(), can delete is among them; not so for a
// polychord operation, which is not run on Polyhedron_3); after an applied
// operation they are marked as touched, and a touched face is never drawn
// again (redrawn instead). The snapshot is rebuilt, and the marks cleared,
// when a quarter of it is touched. Drawing a face of the snapshot that is
// not touched is therefore drawing a live face; the redraws make the choice
// uniform among the untouched faces of the snapshot.
template <class Mesh>
struct Face_sampler
{
  typedef boost::graph_traits<Mesh> GTr;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  std::vector<face_descriptor> snapshot, pending;
  std::unordered_set<face_descriptor> touched;

  face_descriptor operator()(const Mesh& m, std::mt19937& rng)
  {
    if(snapshot.empty() || 4 * touched.size() > snapshot.size())
    {
      snapshot.assign(faces(m).begin(), faces(m).end());
      touched.clear();
    }
    for(;;)
    {
      const face_descriptor f = snapshot[draw(rng, snapshot.size())];
      if(!touched.count(f)) return f;
    }
  }
  // the region an operation on edge(h) may delete faces from
  void before(halfedge_descriptor h, const Mesh& m)
  {
    pending.clear();
    std::vector<typename GTr::vertex_descriptor> ring;
    for(halfedge_descriptor s : { h, opposite(h, m) })
    {
      if(is_border(s, m)) continue;
      for(halfedge_descriptor g : CGAL::halfedges_around_face(s, m)) ring.push_back(target(g, m));
    }
    std::vector<typename GTr::vertex_descriptor> ring2;
    for(auto v : ring)
      for(halfedge_descriptor g : CGAL::halfedges_around_target(v, m))
        if(!is_border(g, m))
          for(halfedge_descriptor k : CGAL::halfedges_around_face(g, m)) ring2.push_back(target(k, m));
    for(auto v : ring2)
      for(halfedge_descriptor g : CGAL::halfedges_around_target(v, m))
        if(!is_border(g, m)) pending.push_back(face(g, m));
  }
  void applied() { touched.insert(pending.begin(), pending.end()); }
};
template <>
struct Face_sampler<SM>
{
  SM::Face_index operator()(const SM& m, std::mt19937& rng)
  {
    for(;;)
    {
      const SM::Face_index f(SM::size_type(draw(rng, m.num_faces())));
      if(!m.is_removed(f)) return f;
    }
  }
  void before(SM::Halfedge_index, const SM&) {}
  void applied() {}
};

// A face and one of its four corners, uniformly.
template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor
random_halfedge(const Mesh& m, Face_sampler<Mesh>& fs, std::mt19937& rng)
{
  auto h = halfedge(fs(m, rng), m);
  for(std::size_t k = draw(rng, 4); k > 0; --k) h = next(h, m);
  return h;
}

// Copies a mesh; a Surface_mesh with its property maps (the feature edges).
static void copy_mesh(const SM& a, SM& b) { b = a; }
static void copy_mesh(const Poly& a, Poly& b) { CGAL::copy_face_graph(a, b); }

// Topology of the feature graph (edges of the Surface_mesh property "e:is_feature"):
// components, cycle rank and the number of feature vertices of each degree other
// than 2. Operators may shorten a feature curve, never change this.
static std::string feature_signature(const SM& m)
{
  const auto pm = m.property_map<SM::Edge_index, bool>("e:is_feature");
  if(!pm.second) return "";
  std::map<SM::Vertex_index, std::size_t> degree_of;
  std::size_t ne = 0;
  for(SM::Edge_index e : edges(m))
    if(pm.first[e]) { ++ne; ++degree_of[source(e, m)]; ++degree_of[target(e, m)]; }
  std::map<SM::Vertex_index, SM::Vertex_index> parent; // union-find over feature vertices
  std::function<SM::Vertex_index(SM::Vertex_index)> find = [&](SM::Vertex_index v) {
    while(parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for(const auto& d : degree_of) parent[d.first] = d.first;
  for(SM::Edge_index e : edges(m))
    if(pm.first[e]) parent[find(source(e, m))] = find(target(e, m));
  std::size_t components = 0;
  std::map<std::size_t, std::size_t> hist;
  for(const auto& d : degree_of)
  {
    if(find(d.first) == d.first) ++components;
    if(d.second != 2) ++hist[d.second];
  }
  std::ostringstream os;
  os << components << " components, cycle rank " << long(ne) - long(degree_of.size()) + long(components) << ", degrees {";
  for(const auto& x : hist) os << " " << x.first << ":" << x.second;
  os << " }";
  return os.str();
}
static std::string feature_signature(const Poly&) { return ""; }

// The operators as the runner calls them: prepare(m) once per mesh copy
// (untimed), then op(h, m) per attempt (timed). `f(h, m, np)` calls the operator.

// default named parameters
template <class F>
struct Plain
{
  F f;
  template <class Mesh> void prepare(Mesh&) {}
  template <class H, class Mesh> QMP::Operation_result operator()(H h, Mesh& m) { return f(h, m, CGAL::parameters::default_values()); }
};
// the feature edges of the mesh (Surface_mesh property "e:is_feature") as edge_is_constrained_map
template <class F>
struct With_features
{
  F f;
  SM::Property_map<SM::Edge_index, bool> ecm;
  void prepare(SM& m) { ecm = m.property_map<SM::Edge_index, bool>("e:is_feature").first; }
  QMP::Operation_result operator()(SM::Halfedge_index h, SM& m) { return f(h, m, CGAL::parameters::edge_is_constrained_map(ecm)); }
};
// QEM placement: quadrics of the copy built in prepare(), kept up to date by the operators
template <class F>
struct With_QEM
{
  F f;
  std::shared_ptr<QMP::Quad_quadrics<SM>> quadrics;
  std::shared_ptr<QMP::QEM_placement<SM>> placement;
  void prepare(SM& m)
  {
    quadrics = std::make_shared<QMP::Quad_quadrics<SM>>(m);
    placement = std::make_shared<QMP::QEM_placement<SM>>(*quadrics);
  }
  QMP::Operation_result operator()(SM::Halfedge_index h, SM& m) { return f(h, m, CGAL::parameters::get_placement(*placement)); }
};
template <class F> Plain<F> plain(F f) { return Plain<F>{ f }; }
template <class F> With_features<F> with_features(F f) { return With_features<F>{ f, {} }; }
template <class F> With_QEM<F> with_qem(F f) { return With_QEM<F>{ f, nullptr, nullptr }; }

// Checks of the final quad mesh against the initial one; empty string when valid.
template <class Mesh>
std::string check_quad_mesh(const Mesh& m, const QMP::Mesh_validity& before, const std::string& features_before)
{
  const QMP::Mesh_validity mv = QMP::check_mesh_validity(m);
  std::ostringstream os;
  if(!mv.is_valid_quad_mesh()) os << "invalid: " << mv.first_problem() << "; ";
  if(mv.euler_characteristic != before.euler_characteristic) os << "Euler characteristic " << before.euler_characteristic << " -> " << mv.euler_characteristic << "; ";
  if(mv.boundary_loops != before.boundary_loops) os << "boundary loops changed; ";
  if(mv.connected_components != before.connected_components) os << "components changed; ";
  if(feature_signature(m) != features_before) os << "feature graph " << features_before << " -> " << feature_signature(m) << "; ";
  if(mv.is_valid_quad_mesh())
  {
    std::size_t inverted = 0;
    auto vpm = get(CGAL::vertex_point, m);
    for(auto f : faces(m))
    {
      const std::array<Point, 4> q = QOP::quad_points<decltype(vpm)>(f, m, vpm);
      std::array<double, 3> n;
      if(!QOP::quad_reference_normal(q, n) || !QOP::quad_corners_positive(q, n, K())) ++inverted;
    }
    if(inverted > 0) os << inverted << " quads fail the exact corner test; ";
  }
  return os.str();
}

struct Row
{
  std::string name, mesh;
  std::size_t attempts = 0, applied = 0, faces_before = 0, faces_after = 0;
  std::map<std::string, std::size_t> refusals;
  double best = 1e300;
  bool deterministic = true;
  std::string problem; // empty when the final mesh passed every check
  bool check = true;    // check the final meshes (first run only: the other runs repeat it exactly)
  double rss = 0.;
  double attempted_rate() const { return double(attempts) / best; }
  double applied_rate() const { return double(applied) / best; }
};

// Runs `one_run(row)` `runs` times; keeps the best time, checks that the counts repeat.
static void repeat(Row& row, int runs, const std::function<void(Row&, double&)>& one_run)
{
  for(int r = 0; r < runs; ++r)
  {
    Row x;
    x.check = (r == 0);
    double t = 0.;
    one_run(x, t);
    if(r == 0)
    {
      row.attempts = x.attempts; row.applied = x.applied; row.refusals = x.refusals;
      row.faces_before = x.faces_before; row.faces_after = x.faces_after; row.problem = x.problem;
    }
    else if(x.applied != row.applied || x.attempts != row.attempts || x.faces_after != row.faces_after || x.refusals != row.refusals)
      row.deterministic = false;
    if(!x.problem.empty() && row.problem.empty()) row.problem = x.problem;
    row.best = std::min(row.best, t);
  }
  row.rss = peak_rss_mb();
}

typedef std::chrono::steady_clock Clock;
static double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

template <class Mesh> const char* mesh_name() { return std::is_same<Mesh, SM>::value ? "Surface_mesh" : "Polyhedron_3"; }

// An operator taking a halfedge, on random halfedges of `copies` fresh copies
// of `input` (copy k uses the seed `seed + k`), `n` attempts per copy; a copy
// stops early once its face count leaves [min_faces, max_faces].
template <class Mesh, class Op>
void run_halfedge_operator(const Mesh& input, const std::string& name, std::size_t n, std::size_t copies,
                           std::size_t min_faces, std::size_t max_faces, unsigned seed, int runs, Op op,
                           std::vector<Row>& rows)
{
  Row row;
  row.name = name;
  row.mesh = mesh_name<Mesh>();
  const QMP::Mesh_validity before = QMP::check_mesh_validity(input);
  const std::string features_before = feature_signature(input);
  if(!features_before.empty()) row.mesh += " + features";
  repeat(row, runs, [&](Row& x, double& t) {
    for(std::size_t k = 0; k < copies; ++k)
    {
      Mesh m;
      copy_mesh(input, m);
      Op op_k = op; // fresh per copy
      op_k.prepare(m);
      std::mt19937 rng(seed + unsigned(k));
      Face_sampler<Mesh> fs;
      x.faces_before = live_faces(m);
      std::size_t nf = x.faces_before;
      for(std::size_t i = 0; i < n && nf >= min_faces && nf <= max_faces; ++i)
      {
        const auto h = random_halfedge(m, fs, rng);
        fs.before(h, m);
        const auto t0 = Clock::now();
        const QMP::Operation_result r = op_k(h, m);
        t += seconds(t0, Clock::now());
        ++x.attempts;
        if(r) { ++x.applied; fs.applied(); nf = live_faces(m); }
        else ++x.refusals[QMP::to_string(r.status())];
      }
      x.faces_after = live_faces(m);
      const std::string problem = x.check ? check_quad_mesh(m, before, features_before) : std::string();
      if(!problem.empty() && x.problem.empty()) x.problem = problem;
    }
  });
  rows.push_back(row);
}

// CGAL: Euler::collapse_edge of random edges (a random face and one of its
// three edges: uniform on a closed mesh) that satisfy the link condition,
// midpoint placement; same copies and seeds as above.
template <class Mesh>
void run_cgal_collapse(const Mesh& input, std::size_t n, std::size_t copies, unsigned seed, int runs, std::vector<Row>& rows)
{
  Row row;
  row.name = "CGAL Euler::collapse_edge + link condition";
  row.mesh = mesh_name<Mesh>();
  repeat(row, runs, [&](Row& x, double& t) {
    for(std::size_t k = 0; k < copies; ++k)
    {
      Mesh m;
      copy_mesh(input, m);
      std::mt19937 rng(seed + unsigned(k));
      Face_sampler<Mesh> fs;
      auto vpm = get(CGAL::vertex_point, m);
      x.faces_before = live_faces(m);
      for(std::size_t i = 0; i < n; ++i)
      {
        auto h = halfedge(fs(m, rng), m);
        for(std::size_t j = draw(rng, 3); j > 0; --j) h = next(h, m);
        fs.before(h, m);
        const auto e = edge(h, m);
        const auto t0 = Clock::now();
        const bool ok = CGAL::Euler::does_satisfy_link_condition(e, m);
        if(ok)
        {
          const Point p = CGAL::midpoint(get(vpm, source(e, m)), get(vpm, target(e, m)));
          const auto v = CGAL::Euler::collapse_edge(e, m);
          put(vpm, v, p);
        }
        t += seconds(t0, Clock::now());
        ++x.attempts;
        if(ok) { ++x.applied; fs.applied(); }
        else ++x.refusals["link_condition"];
      }
      x.faces_after = live_faces(m);
      if(!x.check) {}
      else if(!CGAL::is_valid_polygon_mesh(m)) x.problem = "invalid triangle mesh";
      else if(!CGAL::is_triangle_mesh(m)) x.problem = "not a triangle mesh";
    }
  });
  rows.push_back(row);
}

// Doublet removal: `n` doublets are inserted (untimed) into distinct random
// faces (a quad (a, b, c, d) becomes (a, b, c, v), (c, d, a, v) with v at its
// centroid), then remove_doublet() is called on each (timed); a second row
// times remove_doublets() on the whole mesh with the same doublets.
template <class Mesh>
void run_doublets(const Mesh& input, std::size_t n, std::size_t copies, unsigned seed, int runs, std::vector<Row>& rows)
{
  typedef boost::graph_traits<Mesh> GTr;
  const QMP::Mesh_validity before = QMP::check_mesh_validity(input);
  const std::string features_before = feature_signature(input);
  auto prepare = [&](Mesh& m, std::vector<typename GTr::vertex_descriptor>& dv, unsigned sd) {
    copy_mesh(input, m);
    std::vector<typename GTr::face_descriptor> fl(faces(m).begin(), faces(m).end());
    std::mt19937 rng(sd);
    for(std::size_t i = fl.size(); i > 1; --i) std::swap(fl[i - 1], fl[draw(rng, i)]); // Fisher-Yates
    fl.resize(std::min(n, fl.size()));
    auto vpm = get(CGAL::vertex_point, m);
    for(auto f : fl)
    {
      const auto h = halfedge(f, m); // target(h) = a
      const std::array<Point, 4> q = QOP::quad_points<decltype(vpm)>(f, m, vpm);
      const Point c = CGAL::centroid(q[0], q[1], q[2], q[3]);
      const auto diag = CGAL::Euler::split_face(h, next(next(h, m), m), m); // a -> c
      const auto hv = CGAL::Euler::split_edge(diag, m); // new vertex on the diagonal
      put(vpm, target(hv, m), c);
      dv.push_back(target(hv, m));
    }
  };
  Row one, all;
  one.name = "remove_doublet (inserted doublets)";
  all.name = "remove_doublets (whole mesh pass)";
  one.mesh = all.mesh = mesh_name<Mesh>();
  repeat(one, runs, [&](Row& x, double& t) {
    for(std::size_t k = 0; k < copies; ++k)
    {
      Mesh m;
      std::vector<typename GTr::vertex_descriptor> dv;
      prepare(m, dv, seed + unsigned(k));
      x.faces_before = live_faces(m);
      for(auto v : dv)
      {
        const auto t0 = Clock::now();
        const QMP::Operation_result r = QMP::remove_doublet(v, m);
        t += seconds(t0, Clock::now());
        ++x.attempts;
        if(r) ++x.applied;
        else ++x.refusals[QMP::to_string(r.status())];
      }
      x.faces_after = live_faces(m);
      const std::string problem = x.check ? check_quad_mesh(m, before, features_before) : std::string();
      if(!problem.empty() && x.problem.empty()) x.problem = problem;
    }
  });
  repeat(all, runs, [&](Row& x, double& t) {
    for(std::size_t k = 0; k < copies; ++k)
    {
      Mesh m;
      std::vector<typename GTr::vertex_descriptor> dv;
      prepare(m, dv, seed + unsigned(k));
      x.faces_before = live_faces(m);
      const auto t0 = Clock::now();
      const std::size_t removed = QMP::remove_doublets(m);
      t += seconds(t0, Clock::now());
      x.applied += removed;
      x.attempts += dv.size();
      if(removed < dv.size()) x.refusals["left"] += dv.size() - removed;
      x.faces_after = live_faces(m);
      const std::string problem = x.check ? check_quad_mesh(m, before, features_before) : std::string();
      if(!problem.empty() && x.problem.empty()) x.problem = problem;
    }
  });
  rows.push_back(one);
  rows.push_back(all);
}

static std::string refusal_summary(const Row& r)
{
  std::vector<std::pair<std::size_t, std::string>> v;
  for(const auto& x : r.refusals) v.emplace_back(x.second, x.first);
  std::sort(v.rbegin(), v.rend());
  std::ostringstream os;
  for(std::size_t i = 0; i < v.size() && i < 3; ++i) os << (i ? ", " : "") << v[i].second << " " << v[i].first;
  return v.empty() ? std::string("-") : os.str();
}

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(QMP_CGAL_DATA_DIR) + "/meshes/fandisk_large.off";
  const double scale = argc > 2 ? std::atof(argv[2]) : 1.;
  const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  const unsigned seed = argc > 4 ? unsigned(std::strtoul(argv[4], nullptr, 10)) : 42u;
  if(!(scale > 0.)) { std::cerr << "usage: bench_operators [mesh.off [scale [runs [seed]]]]\n"; return 2; }
  auto N = [scale](std::size_t n) { return std::max<std::size_t>(1, std::size_t(double(n) * scale)); };

  SM input;
  if(!CGAL::IO::read_polygon_mesh(file, input) || !CGAL::is_triangle_mesh(input))
  {
    std::cerr << "cannot read " << file << " as a triangle mesh\n";
    return 1;
  }
  SM quads = input;
  QMP::linear_quad_split(quads);
  quads.collect_garbage();
  SM tris = input;
  CGAL::Subdivision_method_3::Sqrt3_subdivision(tris, CGAL::parameters::number_of_iterations(1));
  tris.collect_garbage();
  Poly quads_poly, tris_poly;
  CGAL::copy_face_graph(quads, quads_poly);
  // the same split with the sharp edges of the input (30 degrees, PMP::detect_sharp_edges) as features
  SM quads_f = input;
  auto is_feature = quads_f.add_property_map<SM::Edge_index, bool>("e:is_feature", false).first;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(quads_f, 30., is_feature);
  QMP::linear_quad_split(quads_f, CGAL::parameters::edge_is_constrained_map(is_feature));
  quads_f.collect_garbage();
  std::size_t n_features = 0;
  for(SM::Edge_index e : edges(quads_f)) n_features += is_feature[e] ? 1 : 0;
  CGAL::copy_face_graph(tris, tris_poly);
  const QMP::Mesh_validity mv = QMP::check_mesh_validity(quads);
  if(!mv.is_valid_quad_mesh()) { std::cerr << "the split is not a valid quad mesh: " << mv.first_problem() << "\n"; return 1; }

  std::printf("input %s: %zu triangles; quad mesh: linear_quad_split, %zu quads; triangle mesh: Sqrt3, %zu triangles\n",
              file.c_str(), std::size_t(input.number_of_faces()), std::size_t(quads.number_of_faces()),
              std::size_t(tris.number_of_faces()));
  std::printf("features (last rows): %zu sharp edges of the split (30 degrees), feature graph: %s\n", n_features,
              feature_signature(quads_f).c_str());
  std::printf("seed %u, best of %d runs, scale %.3g, one thread; only the operator calls are timed\n", seed, runs, scale);

  const std::size_t F = quads.number_of_faces();
  std::vector<Row> rows;
  auto f_diag = [](auto h, auto& m, const auto& np) { return QMP::collapse_diagonal(h, m, np); };
  auto f_qem = [](auto h, auto& m, const auto& np) { return QMP::merge_quad_edge(h, m, np); };
  auto f_poly = [](auto h, auto& m, const auto& np) { return QMP::collapse_polychord(h, m, np); };
  auto f_split = [](auto h, auto& m, const auto& np) { return QMP::split_polychord(h, m, np); };
  auto diag = plain(f_diag);
  auto qem = plain(f_qem);
  auto poly = plain(f_poly);
  auto split = plain(f_split);
  const std::size_t no_min = 0, no_max = std::size_t(-1);

  // attempts per copy x copies: each copy loses or gains at most about a quarter of its faces
  run_halfedge_operator(quads, "collapse_diagonal", N(20000), 2, no_min, no_max, seed, runs, diag, rows);
  run_halfedge_operator(quads, "merge_quad_edge", N(5000), 2, no_min, no_max, seed, runs, qem, rows);
  run_halfedge_operator(quads, "collapse_polychord", N(1000), 2, F / 2, no_max, seed, runs, poly, rows);
  run_halfedge_operator(quads, "split_polychord", N(1000), 2, no_min, 2 * F, seed, runs, split, rows);
  run_doublets(quads, N(20000), 3, seed, runs, rows);
  run_cgal_collapse(tris, N(10000), 20, seed, runs, rows);
  run_halfedge_operator(quads_poly, "collapse_diagonal", N(20000), 2, no_min, no_max, seed, runs, diag, rows);
  run_halfedge_operator(quads_poly, "merge_quad_edge", N(5000), 1, no_min, no_max, seed, runs, qem, rows);
  run_cgal_collapse(tris_poly, N(10000), 20, seed, runs, rows);
  run_halfedge_operator(quads_f, "collapse_diagonal", N(20000), 2, no_min, no_max, seed, runs, with_features(f_diag), rows);
  run_halfedge_operator(quads_f, "merge_quad_edge", N(5000), 2, no_min, no_max, seed, runs, with_features(f_qem), rows);
  run_halfedge_operator(quads_f, "collapse_polychord", N(1000), 2, F / 2, no_max, seed, runs, with_features(f_poly), rows);
  run_halfedge_operator(quads, "collapse_diagonal, QEM placement", N(20000), 2, no_min, no_max, seed, runs, with_qem(f_diag), rows);
  run_halfedge_operator(quads, "merge_quad_edge, QEM placement", N(5000), 2, no_min, no_max, seed, runs, with_qem(f_qem), rows);
  run_halfedge_operator(quads, "collapse_polychord, QEM placement", N(1000), 2, F / 2, no_max, seed, runs, with_qem(f_poly), rows);

  const Row* cgal[2] = { nullptr, nullptr };
  for(const Row& r : rows)
    if(r.name.compare(0, 4, "CGAL") == 0) cgal[r.mesh.compare(0, 12, "Surface_mesh") == 0 ? 0 : 1] = &r;

  bool ok = true;
  std::printf("\n%-44s %-23s %8s %8s %8s %8s %9s %11s %11s %7s %7s %8s  %s\n", "operator", "mesh", "attempts", "applied",
              "faces0", "faces1*", "time (s)", "attempted/s", "applied/s", "ratio A", "ratio a", "RSS (MB)",
              "refusals (top 3)");
  for(const Row& r : rows)
  {
    const Row* c = cgal[r.mesh.compare(0, 12, "Surface_mesh") == 0 ? 0 : 1];
    char ra[16] = "-", rp[16] = "-";
    if(c && c != &r)
    {
      std::snprintf(ra, sizeof ra, "%.3f", r.attempted_rate() / c->attempted_rate());
      std::snprintf(rp, sizeof rp, "%.3f", r.applied_rate() / c->applied_rate());
    }
    std::printf("%-44s %-23s %8zu %8zu %8zu %8zu %9.4f %11.0f %11.0f %7s %7s %8.0f  %s%s%s\n", r.name.c_str(), r.mesh.c_str(),
                r.attempts, r.applied, r.faces_before, r.faces_after, r.best, r.attempted_rate(), r.applied_rate(), ra, rp,
                r.rss, refusal_summary(r).c_str(), r.problem.empty() ? "" : "  FAILED: ", r.problem.c_str());
    if(!r.problem.empty() || !r.deterministic) ok = false;
    if(!r.deterministic) std::printf("  ^ NOT DETERMINISTIC: the counts differ between runs\n");
  }
  std::printf("ratio A = attempted/s ours / CGAL, ratio a = applied/s ours / CGAL (same mesh type); RSS = peak resident "
              "set size of the process so far; faces0 -> faces1*: face count of a fresh copy -> of the last copy.\n");
  std::printf("final meshes: %s\n", ok ? "all valid (quad-only, manifold, same topology and feature graph, no quad failing the exact corner test), "
                                          "counts identical in every run" : "SOME CHECK FAILED");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
