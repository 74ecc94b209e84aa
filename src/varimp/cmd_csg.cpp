// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
// varimp csg union|intersection|difference|blend|morph A.vif B.vif -o OUT_MESH: two models combined
// (Implicit_csg.h) and meshed with Surface_mesher.
#include "cli.h"
#include "command.h"
#include "mesh_output.h"

#include <CGAL/Variational_implicit_3/IO.h>
#include <CGAL/Variational_implicit_3/Implicit_csg.h>

namespace {

namespace VI = CGAL::Variational_implicit_3;

int run(const std::vector<std::string>& args)
{
  std::map<std::string, int> valued{{"-o", 1}, {"--radius", 1}, {"-t", 1}, {"--threads", 1}};
  valued.insert(varimp::meshing_flags().begin(), varimp::meshing_flags().end());
  const varimp::Arguments a(args, valued, {});
  a.expect_positional(3, "an operation (union, intersection, difference, blend or morph) and two MODEL.vif files");
  if(!a.has("-o")) throw varimp::Usage_error("the output mesh needs -o OUT_MESH");
  varimp::check_mesh_path(a.text("-o"), "the mesh");
  const std::string op = a.positional()[0];
  VI::Csg_operation operation;
  if(op == "union") operation = VI::Csg_operation::union_;
  else if(op == "intersection") operation = VI::Csg_operation::intersection;
  else if(op == "difference") operation = VI::Csg_operation::difference;
  else if(op == "blend") operation = VI::Csg_operation::blend;
  else if(op == "morph") operation = VI::Csg_operation::morph;
  else throw varimp::Usage_error("unknown operation '" + op + "' (union, intersection, difference, blend, morph)");
  if(operation == VI::Csg_operation::blend && !a.has("--radius")) throw varimp::Usage_error("blend needs --radius REL");
  if(operation == VI::Csg_operation::morph && !a.has("-t")) throw varimp::Usage_error("morph needs -t T");
  const VI::internal::Thread_limit limit(int(a.integer("--threads", 0)));

  const auto fa = VI::read_VIF<varimp::Kernel>(a.positional()[1]);
  const auto fb = VI::read_VIF<varimp::Kernel>(a.positional()[2]);
  const double diagonal = (std::max)(fa.model().scale, fb.model().scale);
  double parameter = 0;
  if(operation == VI::Csg_operation::blend) {
    parameter = a.real("--radius", 0) * diagonal;
    if(!(parameter > 0)) throw varimp::Usage_error("--radius must be positive");
  } else if(operation == VI::Csg_operation::morph) {
    parameter = a.real("-t", 0);
  }
  VI::Surface_meshing_options o = varimp::meshing_options(a, diagonal);
  if(!a.has("--facet-distance")) {  // a quarter of the coarser fit's tolerance, as for one model
    const double ta = fa.model().tolerance * fa.model().scale, tb = fb.model().tolerance * fb.model().scale;
    if((std::max)(ta, tb) > 0) o.facet_distance(0.25 * (std::max)(ta, tb));
  }
  const VI::Implicit_csg_3<CGAL::Variational_implicit_function_3<varimp::Kernel>,
                           CGAL::Variational_implicit_function_3<varimp::Kernel>> f(operation, fa, fb, parameter);
  varimp::Mesh mesh;
  VI::mesh_implicit_surface(f, mesh, o);
  varimp::write_mesh(a.text("-o"), mesh);
  return 0;
}

const varimp::Register_command reg("csg",
  {"  varimp csg union|intersection|difference A.vif B.vif -o OUT_MESH [--facet-distance REL] [--facet-size REL]\n"
   "             [--angle DEG] [--threads T]\n"
   "  varimp csg blend A.vif B.vif -o OUT_MESH --radius REL      (smooth union)\n"
   "  varimp csg morph A.vif B.vif -o OUT_MESH -t T              ((1 - T) A + T B)\n"
   "      combine two models and mesh the result (Surface_mesher; relative lengths are fractions of the\n"
   "      larger model's diagonal; default facet distance: a quarter of the coarser fit's tolerance)",
   run});

} // namespace
