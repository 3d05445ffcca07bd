// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Shared plumbing of the `qmp` command-line tool: subcommand registry,
// argument parsing, checked mesh input/output, JSON helpers.
// Exit codes: 0 success, 1 bad input (Bad_input), 2 usage error (Usage_error).

#ifndef QMP_COMMON_H
#define QMP_COMMON_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace qmp {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

/// Thrown for invalid input data: exit status 1.
struct Bad_input : std::runtime_error { using std::runtime_error::runtime_error; };
/// Thrown for a malformed command line: exit status 2.
struct Usage_error : std::runtime_error { using std::runtime_error::runtime_error; };

/// Parsed command line of one subcommand.
class Args
{
public:
  /// `value_options`: options followed by a value (e.g. "--faces"); `flags`: options without.
  Args(int argc, char** argv, const std::set<std::string>& value_options, const std::set<std::string>& flags);
  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& f) const { return flags_.count(f) > 0; }
  bool has(const std::string& o) const { return values_.count(o) > 0; }
  std::string get(const std::string& o, const std::string& def = "") const;
  double get_double(const std::string& o, double def) const;
  long get_long(const std::string& o, long def) const;
  /// throws Usage_error unless there are between `min` and `max` positional arguments.
  void require_positional(std::size_t min, std::size_t max, const std::string& synopsis) const;

private:
  std::vector<std::string> positional_;
  std::set<std::string> flags_;
  std::map<std::string, std::string> values_;
};

/// One subcommand.
struct Command
{
  std::string name;
  std::string synopsis;                 ///< one usage line
  std::function<int(int, char**)> run;  ///< argv[0] is the subcommand name
};

std::vector<Command>& registry();

/// Static registration: `static qmp::Register_command reg{{"stats", "...", &run}};`
struct Register_command
{
  explicit Register_command(Command c) { registry().push_back(std::move(c)); }
};

/// Reads a polygon mesh (any format of CGAL::IO::read_polygon_soup) and checks it:
/// throws Bad_input naming the problem for an unreadable file, an empty mesh,
/// a non-finite coordinate, a degenerate face, a non-manifold or
/// non-orientable configuration.
void read_mesh(const std::string& path, Mesh& mesh);

/// Writes the mesh (format by extension: .off, .obj, .ply, ...); throws Bad_input on failure.
void write_mesh(const std::string& path, const Mesh& mesh);

/// Feature-edge marks of a mesh.
typedef Mesh::Property_map<Mesh::Edge_index, bool> Feature_map;

/// Marks the feature edges of `mesh` in `ecm` as the `--features` option says:
/// `none`, `auto[:DEG]` (`PMP::detect_sharp_edges`, default 30 degrees) or a
/// file of 0-based vertex-index pairs; returns how many edges are marked.
/// Throws Usage_error / Bad_input.
std::size_t mark_features(Mesh& mesh, const std::string& spec, Feature_map ecm);

/// Quotes a string for JSON.
std::string json_string(const std::string& s);

/// Wall-clock stopwatch.
class Timer
{
public:
  Timer() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
private:
  std::chrono::steady_clock::time_point start_;
};

/// A progress bar on stderr (only when stderr is a terminal).
class Progress
{
public:
  explicit Progress(const std::string& label);
  void update(double fraction); ///< 0..1
  void done();
private:
  std::string label_;
  int last_ = -1;
  bool tty_;
};

} // namespace qmp

#endif // QMP_COMMON_H
