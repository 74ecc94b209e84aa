// SPDX-License-Identifier: GPL-3.0-or-later
// A fit's report as JSON: the one writer behind `varimp fit --report` and the Python module's report
// dict, so that both carry the same fields by construction.
#ifndef VARIMP_FITTING_REPORT_JSON_H
#define VARIMP_FITTING_REPORT_JSON_H

#include "json.h"

#include <CGAL/Variational_implicit_3/Fitting_options.h>

#include <cstddef>
#include <ostream>
#include <string>

namespace varimp {

/// How a fit ended, as the report's "outcome" says it.
inline const char* outcome_of(const CGAL::Variational_implicit_3::Fitting_report& r, bool interrupted)
{
  if(interrupted) return "interrupted";
  if(!r.encloses_volume) return "empty";
  return r.converged ? "converged" : "not_converged";
}

/// What a fit's caller meshed after it (`varimp fit --mesh`): its size, how far its farthest vertex
/// lies from the input (a fraction of the diagonal; caps over the input's holes included), and
/// whether it is the mesh check's own mesh.
struct Written_mesh
{
  std::size_t vertices = 0, faces = 0;
  double max_distance = 0, seconds = 0;
  bool checked = false;
};

/// One iteration's figures as a JSON object (the entries of the report's "iterations").
inline void write_iteration_json(std::ostream& os, const CGAL::Variational_implicit_3::Fitting_iteration& it)
{
  os << "{\"iteration\": " << it.iteration << ", \"centers\": " << it.centers << ", \"max_error\": " << json_number(it.max_error)
     << ", \"max_surface_error\": " << json_number(it.max_surface_error)
     << ", \"max_zero_set_error\": " << json_number(it.max_zero_set_error) << ", \"mean_error\": " << json_number(it.mean_error)
     << ", \"sign_errors\": " << it.sign_errors << ", \"solver_iterations\": " << it.solver_iterations
     << ", \"interpolation_residual\": " << json_number(it.interpolation_residual)
     << ", \"mesh_checked\": " << (it.mesh_checked ? "true" : "false")
     << ", \"topology_kept\": " << (it.topology_kept ? (*it.topology_kept ? "true" : "false") : "null")
     << ", \"seconds\": " << json_number(it.seconds) << "}";
}

/// Points as a JSON array of {"x", "y", "z"} objects.
inline void write_points_json(std::ostream& os, const std::vector<std::array<double, 3>>& points)
{
  os << "[";
  for(std::size_t i = 0; i < points.size(); ++i)
    os << (i ? ", " : "") << "{\"x\": " << json_number(points[i][0]) << ", \"y\": " << json_number(points[i][1])
       << ", \"z\": " << json_number(points[i][2]) << "}";
  os << "]";
}

/// The whole report: the input's facts, the oracle's orientation of each part, warnings, every
/// iteration, the outcome, the written mesh if any (`mesh` may be null), the worst places and the
/// seconds by phase (`total_seconds`: the caller's wall time, reading and writing included).
inline void write_report_json(std::ostream& os, const CGAL::Variational_implicit_3::Fitting_report& r, const char* outcome,
                              const Written_mesh* mesh, double total_seconds)
{
  namespace VI = CGAL::Variational_implicit_3;
  const auto& in = r.input;
  os << "{\n  \"input\": {\"vertices\": " << in.vertices << ", \"faces\": " << in.faces
     << ", \"closed\": " << (in.closed ? "true" : "false") << ", \"components\": " << in.components
     << ", \"boundary_loops\": " << in.boundary_loops << ", \"non_manifold_edges\": " << in.non_manifold_edges
     << ", \"orientation\": " << json_string(VI::to_string(in.orientation)) << ", \"cavities\": " << in.cavities
     << ", \"diagonal\": " << json_number(r.diagonal) << "},\n  \"orientation_handling\": "
     << json_string(VI::to_string(r.orientation)) << ",\n  \"parts\": [";
  for(std::size_t i = 0; i < r.parts.size(); ++i) {
    const auto& p = r.parts[i];
    os << (i ? ",\n    " : "\n    ") << "{\"part\": " << i << ", \"component\": " << p.component << ", \"faces\": " << p.faces
       << ", \"closed\": " << (p.closed ? "true" : "false") << ", \"depth\": " << p.depth << ", \"crossings\": " << p.crossings
       << ", \"turned\": " << (p.turned ? "true" : "false") << ", \"reason\": " << json_string(p.reason) << "}";
  }
  os << "\n  ],\n  \"warnings\": [";
  for(std::size_t i = 0; i < r.warnings.size(); ++i) os << (i ? ", " : "") << json_string(r.warnings[i]);
  os << "],\n  \"iterations\": [";
  for(std::size_t i = 0; i < r.iterations.size(); ++i) {
    os << (i ? ",\n    " : "\n    ");
    write_iteration_json(os, r.iterations[i]);
  }
  os << "\n  ],\n  \"centers\": " << r.centers << ",\n  \"max_error\": " << json_number(r.max_error)
     << ",\n  \"mean_error\": " << json_number(r.mean_error) << ",\n  \"sign_errors\": " << r.sign_errors
     << ",\n  \"converged\": " << (r.converged ? "true" : "false") << ",\n  \"stop_reason\": " << json_string(r.stop_reason)
     << ",\n  \"outcome\": " << json_string(outcome) << ",\n  \"encloses_volume\": " << (r.encloses_volume ? "true" : "false")
     << ",\n  \"mesh_checks\": " << r.mesh_checks;
  const auto& t = r.topology;
  os << ",\n  \"topology\": {\"input_euler\": " << t.input_euler << ", \"input_components\": " << t.input_components
     << ", \"result_euler\": " << (t.result_meshed ? std::to_string(t.result_euler) : "null")
     << ", \"result_components\": " << (t.result_meshed ? std::to_string(t.result_components) : "null")
     << ", \"kept\": " << (t.kept ? (*t.kept ? "true" : "false") : "null") << ", \"places\": ";
  write_points_json(os, t.places);
  os << "}";
  if(mesh)
    os << ",\n  \"mesh\": {\"vertices\": " << mesh->vertices << ", \"faces\": " << mesh->faces
       << ", \"max_distance\": " << json_number(mesh->max_distance)
       << ", \"checked_mesh\": " << (mesh->checked ? "true" : "false") << "}";
  os << ",\n  \"dropped_offsets\": " << r.dropped_offsets << ",\n  \"inner_triangles\": " << r.inner_triangles
     << ",\n  \"worst\": [";
  for(std::size_t i = 0; i < r.worst.size(); ++i)
    os << (i ? ", " : "") << "{\"x\": " << json_number(r.worst[i].point[0]) << ", \"y\": " << json_number(r.worst[i].point[1])
       << ", \"z\": " << json_number(r.worst[i].point[2]) << ", \"error\": " << json_number(r.worst[i].error) << "}";
  os << "]"
     << ",\n  \"seconds\": {\"oracle\": " << json_number(r.seconds_oracle) << ", \"solve\": " << json_number(r.seconds_solve)
     << ", \"evaluate\": " << json_number(r.seconds_evaluate) << ", \"mesh_check\": " << json_number(r.seconds_mesh_check)
     << ", \"mesh\": " << json_number(mesh ? mesh->seconds : 0.0) << ", \"total\": " << json_number(total_seconds) << "}\n}\n";
}

} // namespace varimp

#endif
