// SPDX-License-Identifier: GPL-3.0-or-later
// A fit's report as JSON: the one writer behind `varimp fit --report` and the Python module's report
// dict, so that both carry the same fields by construction.
#ifndef VARIMP_FITTING_REPORT_JSON_H
#define VARIMP_FITTING_REPORT_JSON_H

#include "json.h"

#include <CGAL/Variational_implicit_3/Fitting_options.h>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace varimp {

/// How a fit ended, as the report's "outcome" says it.
inline const char* outcome_of(const CGAL::Variational_implicit_3::Fitting_report& r, bool interrupted)
{
  if(interrupted) return "interrupted";
  if(!r.encloses_volume) return "empty";
  return r.converged ? "converged" : "not_converged";
}

/// What a fit's caller meshed after it (`varimp fit --mesh`): its size and topology, how far its
/// farthest vertex lies from the input (a fraction of the diagonal; caps over the input's holes
/// included), and whether it is the mesh check's own mesh.
struct Written_mesh
{
  std::size_t vertices = 0, faces = 0, components = 0;
  long euler = 0;
  double max_distance = 0, seconds = 0;
  bool checked = false;
};

/// An optional value, null where it is empty.
template <class T>
Json optional_json(const std::optional<T>& v)
{
  return v ? Json(*v) : Json(nullptr);
}

/// One iteration's figures (the entries of the report's "iterations").
inline Json iteration_json(const CGAL::Variational_implicit_3::Fitting_iteration& it)
{
  return Json{{"iteration", it.iteration},
              {"centers", it.centers},
              {"max_error", it.max_error},
              {"max_surface_error", it.max_surface_error},
              {"max_zero_set_error", it.max_zero_set_error},
              {"mean_error", it.mean_error},
              {"sign_errors", it.sign_errors},
              {"farthest_sign_error", it.farthest_sign_error},
              {"solver_iterations", it.solver_iterations},
              {"interpolation_residual", it.interpolation_residual},
              {"mesh_checked", it.mesh_checked},
              {"topology_kept", optional_json(it.topology_kept)},
              {"seconds", it.seconds}};
}

/// A point as {"x", "y", "z"}.
inline Json point_json(const std::array<double, 3>& p) { return Json{{"x", p[0]}, {"y", p[1]}, {"z", p[2]}}; }

/// The whole report: the input's facts, the oracle's orientation of each part, warnings, every
/// iteration, the outcome, the written mesh if any (`mesh` may be null), the worst places and the
/// seconds by phase (`total_seconds`: the caller's wall time, reading and writing included).
inline Json report_json(const CGAL::Variational_implicit_3::Fitting_report& r, const char* outcome, const Written_mesh* mesh,
                        double total_seconds)
{
  namespace VI = CGAL::Variational_implicit_3;
  const auto& in = r.input;
  Json j;
  j["input"] = Json{{"vertices", in.vertices},
                    {"faces", in.faces},
                    {"closed", in.closed},
                    {"components", in.components},
                    {"boundary_loops", in.boundary_loops},
                    {"non_manifold_edges", in.non_manifold_edges},
                    {"orientation", VI::to_string(in.orientation)},
                    {"cavities", in.cavities},
                    {"diagonal", r.diagonal}};
  j["orientation_handling"] = VI::to_string(r.orientation);
  j["parts"] = Json::array();
  for(std::size_t i = 0; i < r.parts.size(); ++i) {
    const auto& p = r.parts[i];
    j["parts"].push_back(Json{{"part", i}, {"component", p.component}, {"faces", p.faces}, {"closed", p.closed},
                              {"depth", p.depth}, {"crossings", p.crossings}, {"turned", p.turned}, {"reason", p.reason}});
  }
  j["warnings"] = r.warnings;
  j["iterations"] = Json::array();
  for(const auto& it : r.iterations) j["iterations"].push_back(iteration_json(it));
  j["centers"] = r.centers;
  j["max_error"] = r.max_error;
  j["mean_error"] = r.mean_error;
  j["input_to_mesh"] = r.input_to_mesh;
  j["sign_errors"] = r.sign_errors;
  j["farthest_sign_error"] = r.farthest_sign_error;
  j["converged"] = r.converged;
  j["stop_reason"] = r.stop_reason;
  j["outcome"] = outcome;
  j["encloses_volume"] = r.encloses_volume;
  j["mesh_checks"] = r.mesh_checks;
  const auto& t = r.topology;
  Json places = Json::array();
  for(const auto& p : t.places) places.push_back(point_json(p));
  j["topology"] = Json{{"input_euler", t.input_euler},
                       {"input_components", t.input_components},
                       {"input_holes", t.input_holes},
                       {"union_euler", optional_json(t.union_euler)},
                       {"union_components", optional_json(t.union_components)},
                       {"result_euler", t.result_meshed ? Json(t.result_euler) : Json(nullptr)},
                       {"result_components", t.result_meshed ? Json(t.result_components) : Json(nullptr)},
                       {"kept", optional_json(t.kept)},
                       {"places", places}};
  if(mesh)
    j["mesh"] = Json{{"vertices", mesh->vertices}, {"faces", mesh->faces}, {"euler", mesh->euler},
                     {"components", mesh->components}, {"max_distance", mesh->max_distance}, {"checked_mesh", mesh->checked}};
  j["dropped_offsets"] = r.dropped_offsets;
  j["thin_pairs"] = r.thin_pairs;
  Json thickened = Json::array();
  for(const auto& p : r.thickened_places) thickened.push_back(point_json(p));
  j["thickening"] = Json{{"pairs", r.thickened}, {"max_shift", r.max_thickening}, {"places", thickened}};
  j["inner_triangles"] = r.inner_triangles;
  j["worst"] = Json::array();
  for(const auto& w : r.worst) {
    Json e = point_json(w.point);
    e["error"] = w.error;
    j["worst"].push_back(e);
  }
  j["seconds"] = Json{{"oracle", r.seconds_oracle},
                      {"solve", r.seconds_solve},
                      {"evaluate", r.seconds_evaluate},
                      {"mesh_check", r.seconds_mesh_check},
                      {"mesh", mesh ? mesh->seconds : 0.0},
                      {"total", total_seconds}};
  return j;
}

} // namespace varimp

#endif
