// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Test helpers: checks that say what failed, an independent (index-based,
// CGAL-free) computation of the measurements of DESIGN.md section 4 used to
// cross-check the package, a small JSON reader, and a command runner.

#ifndef QMP_TEST_UTIL_H
#define QMP_TEST_UTIL_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace qmp_test {

inline int& failures() { static int n = 0; return n; }

#define QMP_EXPECT(cond, msg)                                                              \
  do {                                                                                     \
    if(!(cond)) {                                                                          \
      ++::qmp_test::failures();                                                            \
      std::ostringstream qmp_os_; qmp_os_ << msg;                                          \
      std::cerr << __FILE__ << ":" << __LINE__ << ": FAILED " #cond ": " << qmp_os_.str() << std::endl; \
    }                                                                                      \
  } while(0)

#define QMP_EXPECT_EQ(a, b, msg)                                                           \
  do {                                                                                     \
    const auto qmp_a_ = (a); const auto qmp_b_ = (b);                                      \
    if(!(qmp_a_ == qmp_b_)) {                                                              \
      ++::qmp_test::failures();                                                            \
      std::ostringstream qmp_os_; qmp_os_ << msg;                                          \
      std::cerr << __FILE__ << ":" << __LINE__ << ": FAILED " #a " == " #b ": got " << qmp_a_ \
                << " vs " << qmp_b_ << " (" << qmp_os_.str() << ")" << std::endl;          \
    }                                                                                      \
  } while(0)

#define QMP_EXPECT_NEAR(a, b, tol, msg)                                                    \
  do {                                                                                     \
    const double qmp_a_ = double(a); const double qmp_b_ = double(b);                      \
    if(!(std::fabs(qmp_a_ - qmp_b_) <= (tol))) {                                           \
      ++::qmp_test::failures();                                                            \
      std::ostringstream qmp_os_; qmp_os_ << msg;                                          \
      std::cerr.precision(17);                                                             \
      std::cerr << __FILE__ << ":" << __LINE__ << ": FAILED |" #a " - " #b "| <= " #tol ": got " \
                << qmp_a_ << " vs " << qmp_b_ << " (" << qmp_os_.str() << ")" << std::endl; \
    }                                                                                      \
  } while(0)

/// Prints the summary and returns the exit status of the test.
inline int report(const char* name)
{
  if(failures() == 0) { std::cout << name << ": all checks passed" << std::endl; return EXIT_SUCCESS; }
  std::cout << name << ": " << failures() << " checks FAILED" << std::endl;
  return EXIT_FAILURE;
}

/// A polygon soup with double coordinates.
struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

/// Reads a plain ASCII OFF file (no colors, no comments inside the data).
inline bool read_off(const std::string& path, Soup& s)
{
  std::ifstream in(path);
  if(!in) return false;
  std::string head;
  in >> head;
  if(head != "OFF") return false;
  std::size_t nv, nf, ne;
  in >> nv >> nf >> ne;
  s.points.resize(nv);
  for(auto& p : s.points) in >> p[0] >> p[1] >> p[2];
  s.faces.resize(nf);
  for(auto& f : s.faces)
  {
    std::size_t d; in >> d;
    f.resize(d);
    for(auto& i : f) in >> i;
    std::string rest; std::getline(in, rest); // ignore colors
  }
  return bool(in) || in.eof();
}

/// The measurements of DESIGN.md section 4, computed from the soup only.
struct Independent_stats
{
  std::size_t vertices = 0, edges = 0, faces = 0, boundary_loops = 0;
  long euler = 0;
  bool quad_only = true;
  std::size_t interior = 0, ideal = 0, extraordinary = 0, worst = 4;
  std::size_t boundary_extraordinary = 0, boundary_worst = 3;
  double percent_ideal = 100.;
  double sj_min = 0., sj_median = 0., sj_mean = 0., inverted_fraction = 0.;
  double angle_mean = 0., angle_stddev = 0.;
  std::size_t polychords = 0, open = 0, closed = 0, self_intersecting = 0;
};

inline Independent_stats independent_stats(const Soup& s)
{
  typedef std::pair<std::size_t, std::size_t> E;
  Independent_stats r;
  std::map<E, std::vector<std::size_t>> edge_faces; // undirected edge -> faces
  std::set<std::size_t> used;
  for(std::size_t f = 0; f < s.faces.size(); ++f)
  {
    const auto& F = s.faces[f];
    if(F.size() != 4) r.quad_only = false;
    for(std::size_t i = 0; i < F.size(); ++i)
    {
      const std::size_t a = F[i], b = F[(i + 1) % F.size()];
      edge_faces[E(std::min(a, b), std::max(a, b))].push_back(f);
      used.insert(a);
    }
  }
  r.vertices = used.size();
  r.edges = edge_faces.size();
  r.faces = s.faces.size();
  r.euler = long(r.vertices) - long(r.edges) + long(r.faces);
  std::map<std::size_t, std::size_t> valence;
  std::set<std::size_t> on_boundary;
  std::map<std::size_t, std::vector<std::size_t>> boundary_adj;
  for(const auto& ef : edge_faces)
  {
    ++valence[ef.first.first];
    ++valence[ef.first.second];
    if(ef.second.size() == 1)
    {
      on_boundary.insert(ef.first.first); on_boundary.insert(ef.first.second);
      boundary_adj[ef.first.first].push_back(ef.first.second);
      boundary_adj[ef.first.second].push_back(ef.first.first);
    }
  }
  // boundary loops = connected components of the boundary edge graph (manifold boundary)
  {
    std::set<std::size_t> seen;
    for(const auto& b : boundary_adj)
    {
      if(seen.count(b.first)) continue;
      ++r.boundary_loops;
      std::vector<std::size_t> stack{ b.first };
      while(!stack.empty())
      {
        const std::size_t v = stack.back(); stack.pop_back();
        if(!seen.insert(v).second) continue;
        for(std::size_t w : boundary_adj[v]) stack.push_back(w);
      }
    }
  }
  auto worse = [](std::size_t a, std::size_t b, long ideal) {
    const long da = std::labs(long(a) - ideal), db = std::labs(long(b) - ideal);
    return da > db || (da == db && a > b);
  };
  for(const auto& vv : valence)
  {
    if(on_boundary.count(vv.first))
    {
      if(vv.second != 3) ++r.boundary_extraordinary;
      if(worse(vv.second, r.boundary_worst, 3)) r.boundary_worst = vv.second;
    }
    else
    {
      ++r.interior;
      if(vv.second == 4) ++r.ideal; else ++r.extraordinary;
      if(worse(vv.second, r.worst, 4)) r.worst = vv.second;
    }
  }
  if(r.interior) r.percent_ideal = 100. * double(r.ideal) / double(r.interior);

  auto sub = [&](std::size_t a, std::size_t b) {
    return std::array<double, 3>{ s.points[a][0] - s.points[b][0], s.points[a][1] - s.points[b][1], s.points[a][2] - s.points[b][2] };
  };
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{ a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  std::vector<double> sj, angles;
  for(const auto& F : s.faces)
  {
    const std::size_t d = F.size();
    for(std::size_t i = 0; i < d; ++i)
    {
      const auto e1 = sub(F[(i + 1) % d], F[i]), e2 = sub(F[(i + d - 1) % d], F[i]);
      const double l = std::sqrt(dot(e1, e1) * dot(e2, e2));
      if(l > 0.) angles.push_back(std::acos(std::max(-1., std::min(1., dot(e1, e2) / l))) * 180. / M_PI);
    }
    if(d != 4) continue;
    auto n = cross(sub(F[2], F[0]), sub(F[3], F[1]));
    const double nl = std::sqrt(dot(n, n));
    double q = 0.;
    if(nl > 0.)
    {
      for(auto& c : n) c /= nl;
      q = 1.;
      for(std::size_t i = 0; i < 4; ++i)
      {
        const auto e1 = sub(F[(i + 1) % 4], F[i]), e2 = sub(F[(i + 3) % 4], F[i]);
        const double l = std::sqrt(dot(e1, e1)) * std::sqrt(dot(e2, e2));
        q = std::min(q, l > 0. ? dot(n, cross(e1, e2)) / l : 0.);
      }
    }
    sj.push_back(q);
  }
  if(!sj.empty())
  {
    double sum = 0.; std::size_t inv = 0;
    for(double x : sj) { sum += x; inv += x < 0. ? 1 : 0; }
    r.sj_mean = sum / double(sj.size());
    r.inverted_fraction = double(inv) / double(sj.size());
    std::sort(sj.begin(), sj.end());
    r.sj_min = sj.front();
    r.sj_median = sj[(sj.size() - 1) / 2];
  }
  if(!angles.empty())
  {
    double sum = 0.;
    for(double a : angles) sum += a;
    r.angle_mean = sum / double(angles.size());
    double v = 0.;
    for(double a : angles) v += (a - r.angle_mean) * (a - r.angle_mean);
    r.angle_stddev = std::sqrt(v / double(angles.size()));
  }
  if(r.quad_only)
  {
    // polychords: union-find over edge ids with "opposite edges of one quad"
    std::map<E, std::size_t> eid;
    for(const auto& ef : edge_faces) eid.emplace(ef.first, eid.size());
    std::vector<std::size_t> parent(eid.size());
    for(std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
    auto find = [&](std::size_t x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
    auto id = [&](const std::vector<std::size_t>& F, std::size_t i) {
      const std::size_t a = F[i % 4], b = F[(i + 1) % 4];
      return eid[E(std::min(a, b), std::max(a, b))];
    };
    for(const auto& F : s.faces)
    {
      parent[find(id(F, 0))] = find(id(F, 2));
      parent[find(id(F, 1))] = find(id(F, 3));
    }
    std::map<std::size_t, bool> is_open, self_int;
    for(const auto& ef : edge_faces)
    {
      const std::size_t c = find(eid[ef.first]);
      is_open[c] = is_open[c] || ef.second.size() == 1;
    }
    for(const auto& F : s.faces)
      if(find(id(F, 0)) == find(id(F, 1))) self_int[find(id(F, 0))] = true;
    r.polychords = is_open.size();
    for(const auto& o : is_open) { if(o.second) ++r.open; else ++r.closed; }
    r.self_intersecting = self_int.size();
  }
  return r;
}

/// Runs a shell command, captures stdout and stderr, returns the exit status (-1 if it died).
inline int run_command(const std::string& cmd, std::string& out, std::string& err, const std::string& tmp_prefix)
{
  const std::string fo = tmp_prefix + ".stdout", fe = tmp_prefix + ".stderr";
  const int rc = std::system((cmd + " >" + fo + " 2>" + fe).c_str());
  auto slurp = [](const std::string& f) { std::ifstream in(f); std::stringstream ss; ss << in.rdbuf(); return ss.str(); };
  out = slurp(fo); err = slurp(fe);
  std::remove(fo.c_str()); std::remove(fe.c_str());
  if(rc == -1 || !WIFEXITED(rc)) return -1;
  return WEXITSTATUS(rc);
}

/// A minimal JSON reader: flattens an object into "a.b.c" -> literal text (strings unquoted).
class Flat_json
{
public:
  explicit Flat_json(const std::string& text) : s_(text) { skip(); if(i_ < s_.size()) value(""); }
  bool has(const std::string& k) const { return m_.count(k) > 0; }
  std::string str(const std::string& k) const { auto it = m_.find(k); return it == m_.end() ? std::string("<missing>") : it->second; }
  double num(const std::string& k) const { return has(k) ? std::strtod(str(k).c_str(), nullptr) : std::nan(""); }
  bool ok() const { return ok_; }
private:
  void skip() { while(i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_; }
  std::string string_lit()
  {
    std::string r; ++i_;
    while(i_ < s_.size() && s_[i_] != '"') { if(s_[i_] == '\\') ++i_; if(i_ < s_.size()) r += s_[i_++]; }
    ++i_;
    return r;
  }
  void value(const std::string& key)
  {
    skip();
    if(i_ >= s_.size()) { ok_ = false; return; }
    const char c = s_[i_];
    if(c == '{')
    {
      ++i_; skip();
      if(s_[i_] == '}') { ++i_; return; }
      for(;;)
      {
        skip();
        if(i_ >= s_.size() || s_[i_] != '"') { ok_ = false; return; }
        const std::string k = string_lit();
        skip();
        if(s_[i_] != ':') { ok_ = false; return; }
        ++i_;
        value(key.empty() ? k : key + "." + k);
        skip();
        if(i_ < s_.size() && s_[i_] == ',') { ++i_; continue; }
        if(i_ < s_.size() && s_[i_] == '}') { ++i_; return; }
        ok_ = false; return;
      }
    }
    if(c == '[')
    {
      ++i_; std::size_t n = 0; skip();
      if(s_[i_] == ']') { ++i_; m_[key] = "[]"; return; }
      for(;;)
      {
        value(key + "." + std::to_string(n++));
        skip();
        if(i_ < s_.size() && s_[i_] == ',') { ++i_; continue; }
        if(i_ < s_.size() && s_[i_] == ']') { ++i_; return; }
        ok_ = false; return;
      }
    }
    if(c == '"') { m_[key] = string_lit(); return; }
    const std::size_t b = i_;
    while(i_ < s_.size() && s_[i_] != ',' && s_[i_] != '}' && s_[i_] != ']' && !std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    m_[key] = s_.substr(b, i_ - b);
  }
  std::string s_;
  std::size_t i_ = 0;
  bool ok_ = true;
  std::map<std::string, std::string> m_;
};

} // namespace qmp_test

#endif // QMP_TEST_UTIL_H
