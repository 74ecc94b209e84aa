// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
// varimp mesh MODEL.vif -o OUT_MESH: the zero set of a model as a triangle mesh (Surface_mesher or
// Mesh_3), and optionally the inside as a tetrahedral Medit .mesh (Mesh_3).
#include "cli.h"
#include "command.h"
#include "mesh_output.h"

#include <CGAL/IO/File_medit.h>
#include <CGAL/Variational_implicit_3/mesh_implicit.h>
#include <CGAL/Variational_implicit_3/IO.h>

#include <fstream>

namespace {

namespace VI = CGAL::Variational_implicit_3;

int run(const std::vector<std::string>& args)
{
  std::map<std::string, int> valued{{"-o", 1}, {"--mesher", 1}, {"--volume", 1}, {"--threads", 1}, {"--cell-size", 1}};
  valued.insert(varimp::meshing_flags().begin(), varimp::meshing_flags().end());
  const varimp::Arguments a(args, valued, {});
  a.expect_positional(1, "one MODEL.vif file");
  if(!a.has("-o")) throw varimp::Usage_error("the output mesh needs -o OUT_MESH");
  const std::string mesher =
      a.text("--mesher", VI::default_implicit_mesher == VI::Implicit_mesher::mesh_3 ? "mesh3" : "surface");
  if(mesher != "surface" && mesher != "mesh3") throw varimp::Usage_error("--mesher takes surface or mesh3");
  const std::string volume = a.text("--volume");
  if(a.has("--volume") && (volume.size() < 5 || volume.substr(volume.size() - 5) != ".mesh"))
    throw varimp::Usage_error("--volume writes a Medit file: give it a name ending in .mesh");
  varimp::check_mesh_path(a.text("-o"), "the mesh");
  if(a.has("--volume")) varimp::check_output_path(volume, "the volume mesh");
  const VI::internal::Thread_limit limit(int(a.integer("--threads", 0)));
  VI::Cubic_rbf_model model = VI::read_VIF<varimp::Kernel>(a.positional()[0]).model();
  VI::Surface_meshing_options o = varimp::meshing_options(a, model.scale);
  const CGAL::Variational_implicit_function_3<varimp::Kernel> f = VI::internal::meshing_function<varimp::Kernel>(std::move(model), o);
  if(a.has("--cell-size")) {
    o.cell_size(a.real("--cell-size", 0) * f.model().scale);
    if(!(o.cell_size() > 0)) throw varimp::Usage_error("--cell-size must be positive");
  }
  varimp::Mesh mesh;
  if(a.has("--volume")) {
    const VI::Implicit_c3t3 c3t3 = VI::make_implicit_mesh_3(f, o);
    if(mesher == "mesh3") VI::boundary_of_mesh_3(c3t3, mesh);
    else VI::mesh_implicit_surface(f, mesh, o);
    varimp::write_atomically(volume, [&](const std::string& tmp) {
      std::ofstream os(tmp);
      os.precision(17);
      CGAL::IO::output_to_medit(os, c3t3, false, true);  // each boundary facet once
      if(!os) throw VI::IO_error("cannot write volume mesh '" + volume + "'");
    });
  } else if(mesher == "mesh3") {
    VI::mesh_implicit_surface_with_mesh_3(f, mesh, o);
  } else {
    VI::mesh_implicit_surface(f, mesh, o);
  }
  varimp::write_mesh(a.text("-o"), mesh);
  return 0;
}

const varimp::Register_command reg("mesh",
  {"  varimp mesh MODEL.vif -o OUT_MESH [--mesher surface|mesh3] [--facet-distance REL] [--facet-size REL]\n"
   "              [--angle DEG] [--volume OUT.mesh [--cell-size REL]] [--threads T]\n"
   "      mesh the zero set (default facet distance: a quarter of the fit's tolerance; default mesher:\n"
   "      surface with CGAL 5.x, mesh3 from CGAL 6); --volume also writes Mesh_3 tetrahedra of the inside\n"
   "      (Medit; cell size default: the facet size)",
   run});

} // namespace
