// SPDX-License-Identifier: GPL-3.0-or-later
// varimp fit MESH -o MODEL.vif: a mesh to a variational implicit function (Yngve & Turk 2002).
#include "cli.h"
#include "command.h"
#include "fitting_report_json.h"
#include "mesh_output.h"
#include "oracle_flags.h"
#include "output_file.h"
#include "progress_bar.h"
#include "render_model.h"

#include <CGAL/Variational_implicit_3/IO.h>
#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>
#include <CGAL/make_variational_implicit.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <signal.h>
#include <sstream>
#include <time.h>
#include <unistd.h>

namespace {

namespace VI = CGAL::Variational_implicit_3;
typedef varimp::Kernel K;

// SIGINT and SIGTERM: the first raises the fit's cancel flag (the fit stops with its best function,
// written as usual); a second one ends the process at once. Installed whatever the signals' inherited
// disposition: a fit started in the background by a script inherits SIGINT ignored, and a user's
// `timeout -s INT` or job control must still reach it.
// One request can arrive twice: `timeout` signals the process and then its process group, and so
// does `kill -- -PGID` beside a direct kill, microseconds apart. Taken as a second request, the
// copy ended the fit without writing anything (a third to a half of the runs), so a signal within
// `same_request_ns` of the first counts as the first; a user's second Ctrl-C comes later.
std::atomic<bool> stop_requested{false};
volatile std::sig_atomic_t stop_signal = 0;
std::atomic<long long> first_stop_ns{0};
constexpr long long same_request_ns = 250000000;  // a quarter of a second
static_assert(std::atomic<long long>::is_always_lock_free, "the signal handler needs a lock-free clock reading");

long long monotonic_ns()  // clock_gettime is async-signal-safe
{
  timespec t;
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return (long long)(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

extern "C" void on_stop_signal(int sig)
{
  const long long now = monotonic_ns();
  if(stop_requested.load()) {
    if(now - first_stop_ns.load() >= same_request_ns) ::_exit(128 + sig);
    return;
  }
  first_stop_ns.store(now);
  stop_signal = sig;
  stop_requested.store(true);
}

void install_stop_handlers()
{
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

// The exit codes (see `varimp --help`).
constexpr int exit_not_converged = 3, exit_empty = 4;

// The largest extent of a part of the input (its bounding box's diagonal), a fraction of the input's
// diagonal: what the tolerance and the offset must stay well below for the fit to enclose it.
template <class Oracle>
double largest_part_extent(const Oracle& oracle)
{
  const auto& points = oracle.points();
  const auto& triangles = oracle.triangles();
  std::vector<CGAL::Bbox_3> boxes(oracle.parts().size());
  for(std::size_t t = 0; t < triangles.size(); ++t)
    for(std::size_t v : triangles[t]) boxes[oracle.part(t)] += points[v].bbox();
  double largest = 0;
  for(const CGAL::Bbox_3& b : boxes)
    if(b.xmax() >= b.xmin())
      largest = (std::max)(largest, std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                                              CGAL::square(b.zmax() - b.zmin())));
  return largest / CGAL::to_double(oracle.diagonal());
}

// What to tell a user whose fit encloses nothing.
template <class Oracle>
std::string why_empty(const Oracle& oracle, const VI::Fitting_options& o)
{
  std::ostringstream s;
  s.precision(2);
  const double part = largest_part_extent(oracle);
  s << "the fitted function encloses no volume (its zero set is empty or cannot be meshed): ";
  if(part < 10 * o.tolerance() || part < 4 * o.offset())
    s << "the input's largest part spans " << part << " of its diagonal, not far above the tolerance (" << o.tolerance()
      << ") or the offset (" << o.offset() << "); give both well below it (for instance --tolerance " << part / 20
      << " --offset " << part / 4 << ") or fit the parts apart";
  else
    s << "try a smaller --offset, or --orientation per-component if the input's shells are nested";
  return s.str();
}

using varimp::Written_mesh;

template <class Oracle>
double largest_distance_to(const Oracle& oracle, const varimp::Mesh& mesh)
{
  std::vector<K::Point_3> q;
  q.reserve(mesh.number_of_vertices());
  for(varimp::Mesh::Vertex_index v : mesh.vertices()) q.push_back(mesh.point(v));
  const auto closest = oracle.closest_points(q);
  double d2 = 0;
  for(std::size_t i = 0; i < q.size(); ++i) d2 = (std::max)(d2, CGAL::to_double(CGAL::squared_distance(q[i], closest[i].first)));
  return std::sqrt(d2);
}

// The Euler characteristic and components of `mesh`, into `written`.
void record_topology(const varimp::Mesh& mesh, Written_mesh& written)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  VI::internal::triangle_arrays(mesh, points, triangles);
  const auto t = VI::internal::analyze_soup(points.size(), [&](std::size_t i) { return points[i]; }, triangles);
  written.euler = t.euler_characteristic(triangles.size());
  written.components = t.number_of_components;
}

void write_report(const std::string& path, const VI::Fitting_report& r, const char* outcome, const Written_mesh* mesh,
                  double total_seconds)
{
  varimp::write_atomically(path, [&](const std::string& tmp) {
    std::ofstream os(tmp);
    os << varimp::json_text(varimp::report_json(r, outcome, mesh, total_seconds)) << "\n";
    if(!os) throw VI::IO_error("cannot write report '" + path + "'");
  });
}

int run(const std::vector<std::string>& args)
{
  std::map<std::string, int> valued{{"-o", 1},        {"--tolerance", 1}, {"--max-centers", 1}, {"--max-iterations", 1}, {"--dense-limit", 1},
                                    {"--time-budget", 1}, {"--offset", 1}, {"--seed", 1},       {"--threads", 1}, {"--thickening", 1},
                                    {"--report", 1},  {"--mesh", 1},      {"--montage", 1},
                                    {varimp::orientation_flag(), 1}};
  valued.insert(varimp::meshing_flags().begin(), varimp::meshing_flags().end());
  const varimp::Arguments a(args, valued, {"--require-convergence", "--quiet", "--no-mesh-check"});
  a.expect_positional(1, "one MESH file");
  if(!a.has("-o")) throw varimp::Usage_error("the output model needs -o MODEL.vif");
  const std::string montage = a.text("--montage");
  if(a.has("--montage") && (montage.size() < 4 || montage.substr(montage.size() - 4) != ".png"))
    throw varimp::Usage_error("--montage writes a PNG picture: give it a name ending in .png");
  const auto start = std::chrono::steady_clock::now();
  // Every output is checked before the work: a fit of minutes must not end in "cannot write".
  varimp::check_output_path(a.text("-o"), "the model");
  if(a.has("--report")) varimp::check_output_path(a.text("--report"), "the report");
  if(a.has("--mesh")) varimp::check_mesh_path(a.text("--mesh"), "the mesh");
  if(a.has("--montage")) varimp::check_output_path(montage, "the montage");

  VI::Fitting_options o;
  o.tolerance(a.real("--tolerance", 1e-3));
  const long max_centers = a.integer("--max-centers", long(o.max_centers())),
             max_iterations = a.integer("--max-iterations", long(o.max_iterations())),
             dense_limit = a.integer("--dense-limit", long(o.dense_limit()));
  if(max_centers <= 0 || max_iterations <= 0 || dense_limit < 0)
    throw varimp::Usage_error("--max-centers and --max-iterations must be positive, --dense-limit non-negative");
  o.max_centers(std::size_t(max_centers)).max_iterations(std::size_t(max_iterations)).dense_limit(std::size_t(dense_limit));
  o.time_budget(a.real("--time-budget", 0)).offset(a.real("--offset", 0.01)).thickening(a.real("--thickening", o.thickening()));
  const long seed = a.integer("--seed", 0), threads = a.integer("--threads", 0);
  if(seed < 0 || threads < 0) throw varimp::Usage_error("--seed and --threads must not be negative");
  o.seed(static_cast<unsigned long>(seed)).threads(int(threads)).mesh_check(!a.has("--no-mesh-check"));
  o.oracle_options(varimp::oracle_options(a));
  VI::internal::check_fitting_options(o);  // refuse bad options before reading a large mesh
  install_stop_handlers();
  o.cancel_flag(&stop_requested);

  const bool quiet = a.has("--quiet");
  varimp::Progress_bar progress(!quiet && ::isatty(2));
  o.phase_callback([&](const char* phase) { progress.phase(phase); });
  o.callback([&](const VI::Fitting_iteration& it) {
    char line[160];
    std::snprintf(line, sizeof line, "  iteration %3zu  centres %6zu  max error %.2e (target %.1e)  sign errors %zu  %.1f s",
                  it.iteration, it.centers, it.max_error, o.tolerance(), it.sign_errors, it.seconds);
    progress.iteration(line);  // the converging iteration is told too: no phase follows it
    return true;
  });

  std::vector<std::pair<VI::Fitting_iteration, VI::Cubic_rbf_model>> frames;  // for --montage
  if(a.has("--montage"))
    o.model_callback([&](const VI::Fitting_iteration& it, const VI::Cubic_rbf_model& m) { frames.emplace_back(it, m); });

  const VI::Triangle_soup<K> soup = VI::read_triangle_soup<K>(a.positional()[0]);
  VI::internal::check_fitting_options(o, soup.triangles.size());  // before the oracle takes the memory
  progress.phase("oracle");
  const auto t_oracle = std::chrono::steady_clock::now();
  const VI::Mesh_oracle_3<VI::Triangle_soup<K>, K> oracle(soup, o.oracle_options());
  const double oracle_build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_oracle).count();
  if(!quiet) {
    std::ostringstream facts;
    facts << a.positional()[0] << ": " << oracle.facts().summary() << "\n";
    varimp::print_orientation(facts, oracle.parts());
    progress.print(facts.str());
  }

  VI::Fitting_report report;
  std::unique_ptr<CGAL::Variational_implicit_function_3<K>> fitted;
  try {
    fitted = std::make_unique<CGAL::Variational_implicit_function_3<K>>(CGAL::make_variational_implicit(oracle, o, &report));
  } catch(const VI::Interrupted_error&) {  // no iteration finished: nothing but the report to write
    progress.finish();
    report.seconds_oracle += oracle_build;
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if(a.has("--report")) write_report(a.text("--report"), report, "interrupted", nullptr, total);
    std::cerr << "varimp fit: interrupted before the first iteration finished: no model written"
              << (a.has("--report") ? " (the report says so)" : "") << "\n";
    return 128 + int(stop_signal);
  }
  const CGAL::Variational_implicit_function_3<K>& f = *fitted;
  report.seconds_oracle += oracle_build;
  progress.finish();
  if(!quiet)
    for(const std::string& w : report.warnings) std::cerr << "warning: " << w << "\n";
  varimp::write_atomically(a.text("-o"), [&](const std::string& tmp) { VI::write_VIF(tmp, f); });
  // Interrupted during the fit, the best function so far is written with its mesh; interrupted
  // while meshing it, the mesh is left out (a second signal ends the process at once).
  const bool fit_interrupted = report.stop_reason == "interrupted";
  bool interrupted = fit_interrupted || stop_requested.load();

  Written_mesh written;
  bool mesh_written = false;
  if(a.has("--mesh") && report.encloses_volume) {
    const auto t_mesh = std::chrono::steady_clock::now();
    varimp::Mesh mesh;
    const bool default_criteria = !a.has("--facet-distance") && !a.has("--facet-size") && !a.has("--angle");
    written.checked = default_criteria && !report.surface_points.empty();
    try {
      if(written.checked) {  // the mesh check's mesh: no second meshing
        std::vector<varimp::Mesh::Vertex_index> v;
        for(const auto& p : report.surface_points) v.push_back(mesh.add_vertex(K::Point_3(p[0], p[1], p[2])));
        for(const auto& t : report.surface_triangles) mesh.add_face(v[t[0]], v[t[1]], v[t[2]]);
      } else {
        VI::Surface_meshing_options mo = varimp::meshing_options(a, report.diagonal);
        if(!interrupted) mo.cancel_flag(&stop_requested);
        VI::mesh_implicit_surface(f, mesh, mo);
      }
      varimp::write_mesh(a.text("--mesh"), mesh);
      mesh_written = true;
      written.vertices = mesh.number_of_vertices();
      written.faces = mesh.number_of_faces();
      written.max_distance = largest_distance_to(oracle, mesh) / report.diagonal;
      if(written.checked) {  // the mesh whose topology the fit reported
        written.euler = report.topology.result_euler;
        written.components = report.topology.result_components;
      } else {
        record_topology(mesh, written);
      }
    } catch(const VI::Interrupted_error&) {
      interrupted = true;
    } catch(const VI::Invalid_input_error&) {  // the mesher found nothing: the result encloses nothing it can mesh
      report.encloses_volume = false;
      report.max_error = std::numeric_limits<double>::infinity();
    }
    written.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_mesh).count();
  }
  interrupted = interrupted || stop_requested.load();
  if(a.has("--montage") && !interrupted) {  // up to 6 iterations, evenly spread, first and last included (Yngve & Turk's Fig. 1)
    std::vector<varimp::V3> input_points;
    for(const auto& p : soup.points) input_points.push_back({{p.x(), p.y(), p.z()}});
    const varimp::View view = varimp::view_of(input_points);
    const std::size_t n = frames.size(), shown = (std::min)(n, std::size_t(6));
    std::vector<varimp::Image> tiles;
    for(std::size_t k = 0; k < shown; ++k) {
      const auto& fr = frames[shown == 1 ? n - 1 : k * (n - 1) / (shown - 1)];
      varimp::Image tile(256, 256);
      try {
        const CGAL::Variational_implicit_function_3<K> g(fr.second);
        tile = varimp::render(varimp::render_mesh_of(g, 0.02), view, 256, 256);
      } catch(const VI::Error&) {  // an early iteration may have nothing to mesh: leave the tile blank
      }
      varimp::draw_label(tile, 6, 6, std::to_string(fr.first.iteration) + ":" + std::to_string(fr.first.centers));
      tiles.push_back(tile);
    }
    varimp::write_png(montage, varimp::montage(tiles, shown > 4 ? 3 : int(shown)));
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const char* outcome = varimp::outcome_of(report, interrupted);
  if(a.has("--report")) write_report(a.text("--report"), report, outcome, mesh_written ? &written : nullptr, total);
  if(!quiet && report.encloses_volume)
    std::cerr << (report.converged ? "converged" : "not converged (" + report.stop_reason + ")") << ": " << report.centers
              << " centres, max error " << report.max_error << " of the diagonal (target " << o.tolerance() << "), "
              << report.sign_errors << " sign errors, " << total << " s\n";
  if(!quiet && mesh_written) {
    std::cerr << "mesh: " << written.vertices << " vertices, " << written.faces << " faces, Euler characteristic "
              << written.euler << ", " << written.components << (written.components == 1 ? " component" : " components")
              << ", every vertex within " << written.max_distance << " of the diagonal of the input";
    if(written.checked && report.input_to_mesh > 0)  // the check's mesh: the fit measured the input against it
      std::cerr << ", the input's samples and vertices within " << report.input_to_mesh << " of it";
    std::cerr << "\n";
  }
  if(!quiet && report.thickened > 0)
    std::cerr << "thickened: walls thinner than the tolerance at " << report.thickened << " surface points, their sheets moved outward by up to "
              << report.max_thickening << " of the diagonal (in the error above) — see \"thickening\" in the report\n";
  // Where the input has a topology to keep: the checked mesh's against it (the fit judged that
  // mesh), and the written one's where it is another (other criteria, or a fit stopped before a
  // check meshed its function), which no check judged.
  const VI::Fitting_topology& topology = report.topology;
  auto tell_topology = [&](const char* mesh, long euler, std::size_t components) {
    std::cerr << "topology: " << mesh << " has Euler characteristic " << euler << ", components " << components
              << "; the input " << topology.input_euler << ", " << topology.input_components;
    if(topology.input_holes > 0)
      std::cerr << " (with a disc over each of its " << topology.input_holes << " holes: Euler characteristic "
                << topology.input_euler + long(topology.input_holes) << ")";
    if(topology.union_euler)
      std::cerr << " (its crossing sheets' union, the solid's surface: " << *topology.union_euler << ", " << *topology.union_components << ")";
  };
  if(!quiet && mesh_written && !written.checked && topology.to_keep && !topology.keeps(written.euler, written.components)) {
    tell_topology("the mesh written (not the mesh check's)", written.euler, written.components);
    std::cerr << " (walls or gaps thinner than the tolerance?)\n";
  }
  if(!quiet && topology.kept && !*topology.kept) {
    tell_topology("the checked mesh", topology.result_euler, topology.result_components);
    if(!topology.places.empty())
      std::cerr << "; it differs near (" << topology.places.front()[0] << ", " << topology.places.front()[1] << ", "
                << topology.places.front()[2] << ")";
    std::cerr << " (walls or gaps thinner than the tolerance?) — see \"topology\" in the report\n";
  }
  if(!quiet && report.encloses_volume && !report.converged && !fit_interrupted && !report.worst.empty())
    std::cerr << "largest error " << report.worst.front().error << " near (" << report.worst.front().point[0] << ", "
              << report.worst.front().point[1] << ", " << report.worst.front().point[2]
              << ") — see \"worst\" in the report (thin walls or sharp features need more centres)\n";
  if(interrupted) {
    std::cerr << "varimp fit: interrupted (" << (stop_signal == SIGTERM ? "SIGTERM" : "SIGINT") << "): "
              << (fit_interrupted ? "wrote the best function so far" : "wrote the fitted function")
              << (a.has("--mesh") ? (mesh_written ? " and its mesh" : ", not its mesh") : "")
              << (a.has("--report") ? ", and the report" : "") << "\n";
    return 128 + int(stop_signal);
  }
  if(!report.encloses_volume) {
    std::cerr << "varimp fit: " << why_empty(oracle, o) << " (model" << (a.has("--report") ? " and report" : "")
              << " written, no mesh)\n";
    return exit_empty;
  }
  return (a.has("--require-convergence") && !report.converged) ? exit_not_converged : 0;
}

const varimp::Register_command reg("fit",
  {"  varimp fit MESH -o MODEL.vif [--tolerance REL] [--max-centers N] [--max-iterations K] [--time-budget SEC]\n"
   "             [--offset REL] [--seed S] [--threads T] [--require-convergence] [--report REPORT.json]\n"
   "             [--mesh OUT_MESH [--facet-distance REL] [--facet-size REL] [--angle DEG]] [--montage PICTURE.png]\n"
   "             [--dense-limit N] [--no-mesh-check] [--thickening F] [--orientation MODE] [--quiet]\n"
   "      fit a variational implicit surface to a mesh (exit 3 with --require-convergence if not converged,\n"
   "      4 if the result encloses no volume, 130/143 after SIGINT/SIGTERM: the best function so far is\n"
   "      written, with its report and mesh; a second signal, a quarter second or more after the first,\n"
   "      ends it at once); every output is checked before the work starts;\n"
   "      defaults: tolerance 1e-3, max-centers 50000, max-iterations 60, offset 0.01; up to dense-limit\n"
   "      centres (by the machine's memory, 16000 to 32000: " + std::to_string(VI::Fitting_options().dense_limit()) +
   " here) the solve is dense, beyond it\n"
   "      iterative (O(centres) memory); convergence is confirmed on the meshed zero set, every vertex\n"
   "      measured (--no-mesh-check: on samples only);\n"
   "      --mesh writes that mesh (or meshes again with the given criteria) and reports how far its\n"
   "      farthest vertex lies from the input, caps over holes included, and its Euler characteristic and\n"
   "      components (report: \"mesh\": \"max_distance\", \"euler\", \"components\");\n"
   "      --time-budget bounds the fit; the meshing of --mesh comes after it where the fit stopped\n"
   "      before a mesh check had meshed its function;\n"
   "      walls too thin for an offset are made thicker by moving each sheet outward by up to F\n"
   "      tolerances (--thickening, default 0.4; 0: never; report: \"thickening\");\n"
   "      on a terminal a progress line shows the last iteration and the phase running, with its seconds\n"
   "      (--quiet: none, and no summary)\n" +
   std::string(varimp::orientation_help()),
   run});

} // namespace
