// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// qmp: the command-line tool of Quad_mesh_processing. Each subcommand lives
// in its own cmd_*.cpp and registers itself; this file holds the dispatcher
// and the shared plumbing declared in qmp_common.h.

#include "qmp_common.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace qmp {

std::vector<Command>& registry()
{
  static std::vector<Command> commands;
  return commands;
}

Args::Args(int argc, char** argv, const std::set<std::string>& value_options, const std::set<std::string>& flags)
{
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a.size() > 2 && a.compare(0, 2, "--") == 0)
    {
      std::string key = a, value;
      const std::size_t eq = a.find('=');
      bool inline_value = false;
      if(eq != std::string::npos) { key = a.substr(0, eq); value = a.substr(eq + 1); inline_value = true; }
      if(flags.count(key)) { if(inline_value) throw Usage_error("option " + key + " takes no value"); flags_.insert(key); }
      else if(value_options.count(key))
      {
        if(!inline_value)
        {
          if(i + 1 >= argc) throw Usage_error("option " + key + " needs a value");
          value = argv[++i];
        }
        values_[key] = value;
      }
      else throw Usage_error("unknown option " + key);
    }
    else positional_.push_back(a);
  }
}

std::string Args::get(const std::string& o, const std::string& def) const
{
  auto it = values_.find(o);
  return it == values_.end() ? def : it->second;
}

double Args::get_double(const std::string& o, double def) const
{
  if(!has(o)) return def;
  const std::string s = get(o);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if(end == s.c_str() || *end != '\0' || !std::isfinite(v)) throw Usage_error("option " + o + " needs a number, got '" + s + "'");
  return v;
}

long Args::get_long(const std::string& o, long def) const
{
  if(!has(o)) return def;
  const std::string s = get(o);
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if(end == s.c_str() || *end != '\0') throw Usage_error("option " + o + " needs an integer, got '" + s + "'");
  return v;
}

void Args::require_positional(std::size_t min, std::size_t max, const std::string& synopsis) const
{
  if(positional_.size() < min || positional_.size() > max)
    throw Usage_error("expected: qmp " + synopsis);
}

void read_mesh(const std::string& path, Mesh& mesh)
{
  {
    std::ifstream probe(path);
    if(!probe) throw Bad_input(path + ": cannot open file");
  }
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try { ok = CGAL::IO::read_polygon_soup(path, points, polygons); }
  catch(const std::exception& e) { throw Bad_input(path + ": cannot read mesh (" + e.what() + ")"); }
  if(!ok)
  {
    // CGAL's readers stop at "nan" or "inf": name that case, it is a common one.
    std::ifstream in(path);
    std::string token;
    for(std::size_t n = 0; n < 50000000 && (in >> token); ++n)
    {
      std::string t;
      for(char c : token) t += char(std::tolower(static_cast<unsigned char>(c)));
      if(!t.empty() && (t[0] == '-' || t[0] == '+')) t = t.substr(1);
      if(t == "nan" || t == "inf" || t == "infinity")
        throw Bad_input(path + ": non-finite coordinate ('" + token + "') in the file");
    }
    throw Bad_input(path + ": cannot read mesh (unknown format or malformed file)");
  }
  if(points.empty() || polygons.empty())
    throw Bad_input(path + ": empty mesh (" + std::to_string(points.size()) + " vertices, " +
                    std::to_string(polygons.size()) + " faces)");
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()) || !std::isfinite(points[i].z()))
      throw Bad_input(path + ": non-finite coordinate at vertex " + std::to_string(i));
  std::map<std::pair<std::size_t, std::size_t>, int> edge_use; // undirected edge -> number of faces
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const auto& p = polygons[f];
    if(p.size() < 3) throw Bad_input(path + ": degenerate face " + std::to_string(f) + " (fewer than 3 vertices)");
    for(std::size_t i = 0; i < p.size(); ++i)
    {
      if(p[i] >= points.size()) throw Bad_input(path + ": face " + std::to_string(f) + " refers to a missing vertex");
      for(std::size_t j = i + 1; j < p.size(); ++j)
        if(p[i] == p[j]) throw Bad_input(path + ": degenerate face " + std::to_string(f) + " (repeated vertex)");
      const std::size_t a = p[i], b = p[(i + 1) % p.size()];
      ++edge_use[std::make_pair((std::min)(a, b), (std::max)(a, b))];
    }
  }
  for(const auto& eu : edge_use)
    if(eu.second > 2)
      throw Bad_input(path + ": non-manifold edge (" + std::to_string(eu.first.first) + ", " +
                      std::to_string(eu.first.second) + ") shared by " + std::to_string(eu.second) + " faces");
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    throw Bad_input(path + ": non-manifold vertex or inconsistently oriented faces");
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
}

void write_mesh(const std::string& path, const Mesh& mesh)
{
  if(!CGAL::IO::write_polygon_mesh(path, mesh, CGAL::parameters::stream_precision(17)))
    throw Bad_input(path + ": cannot write mesh");
}

std::string json_string(const std::string& s)
{
  std::string r = "\"";
  for(char c : s)
  {
    if(c == '"' || c == '\\') { r += '\\'; r += c; }
    else if(static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof(b), "\\u%04x", c); r += b; }
    else r += c;
  }
  return r + "\"";
}

Progress::Progress(const std::string& label) : label_(label), tty_(isatty(2) != 0) {}

void Progress::update(double fraction)
{
  if(!tty_) return;
  const int pct = static_cast<int>(100. * (std::max)(0., (std::min)(1., fraction)));
  if(pct == last_) return;
  last_ = pct;
  const int width = 30, full = pct * width / 100;
  std::cerr << "\r" << label_ << " [" << std::string(full, '#') << std::string(width - full, ' ') << "] " << pct << "%" << std::flush;
}

void Progress::done()
{
  if(tty_ && last_ >= 0) std::cerr << "\r" << std::string(label_.size() + 40, ' ') << "\r" << std::flush;
}

} // namespace qmp

namespace qmp_main {

void print_usage(std::ostream& os)
{
  os << "usage: qmp <command> [arguments]\n\ncommands:\n";
  std::vector<qmp::Command> cs = qmp::registry();
  std::sort(cs.begin(), cs.end(), [](const qmp::Command& a, const qmp::Command& b) { return a.name < b.name; });
  for(const auto& c : cs) os << "  qmp " << c.synopsis << "\n";
  os << "\nExit status: 0 success, 1 bad input, 2 usage error. --json prints a report on stdout.\n";
}

} // namespace qmp_main

int main(int argc, char** argv)
{
  if(argc < 2) { qmp_main::print_usage(std::cerr); return 2; }
  const std::string name = argv[1];
  if(name == "--help" || name == "-h" || name == "help") { qmp_main::print_usage(std::cout); return 0; }
  for(const auto& c : qmp::registry())
  {
    if(c.name != name) continue;
    try { return c.run(argc - 1, argv + 1); }
    catch(const qmp::Usage_error& e) { std::cerr << "qmp " << name << ": " << e.what() << "\n"; return 2; }
    catch(const qmp::Bad_input& e) { std::cerr << "qmp " << name << ": " << e.what() << "\n"; return 1; }
    catch(const std::invalid_argument& e) { std::cerr << "qmp " << name << ": bad input: " << e.what() << "\n"; return 1; }
    catch(const std::bad_alloc&) { std::cerr << "qmp " << name << ": out of memory\n"; return 1; }
    catch(const std::exception& e) { std::cerr << "qmp " << name << ": error: " << e.what() << "\n"; return 1; }
  }
  std::cerr << "qmp: unknown command '" << name << "'\n";
  qmp_main::print_usage(std::cerr);
  return 2;
}
