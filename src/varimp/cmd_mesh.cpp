// SPDX-License-Identifier: GPL-3.0-or-later
// varimp mesh MODEL.vif -o OUT_MESH: the zero set of a model as a triangle mesh.
#include "cli.h"
#include "command.h"
#include "mesh_output.h"

#include <CGAL/Variational_implicit_3/IO.h>

namespace {

namespace VI = CGAL::Variational_implicit_3;

int run(const std::vector<std::string>& args)
{
  std::map<std::string, int> valued{{"-o", 1}, {"--mesher", 1}, {"--volume", 1}, {"--threads", 1}};
  valued.insert(varimp::meshing_flags().begin(), varimp::meshing_flags().end());
  const varimp::Arguments a(args, valued, {});
  a.expect_positional(1, "one MODEL.vif file");
  if(!a.has("-o")) throw varimp::Usage_error("the output mesh needs -o OUT_MESH");
  const std::string mesher = a.text("--mesher", "surface");
  if(mesher != "surface" && mesher != "mesh3") throw varimp::Usage_error("--mesher takes surface or mesh3");
  if(mesher == "mesh3" || a.has("--volume"))
    throw varimp::Usage_error("the Mesh_3 mesher (--mesher mesh3, --volume) is not available in this build yet");
  const VI::internal::Thread_limit limit(int(a.integer("--threads", 0)));
  const auto f = VI::read_VIF<varimp::Kernel>(a.positional()[0]);
  varimp::Mesh mesh;
  VI::mesh_implicit_surface(f, mesh, varimp::meshing_options(a, f.model().scale));
  varimp::write_mesh(a.text("-o"), mesh);
  return 0;
}

const varimp::Register_command reg("mesh",
  {"  varimp mesh MODEL.vif -o OUT_MESH [--mesher surface|mesh3] [--facet-distance REL] [--facet-size REL]\n"
   "              [--angle DEG] [--volume OUT.mesh] [--threads T]\n"
   "      mesh the zero set (default facet distance: a quarter of the fit's tolerance)",
   run});

} // namespace
