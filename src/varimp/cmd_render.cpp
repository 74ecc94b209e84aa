// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
// varimp render MODEL.vif|MESH -o PICTURE.png [--size W H]: a shaded picture of a model's zero set
// or of a mesh.
#include "cli.h"
#include "command.h"
#include "output_file.h"
#include "render_model.h"

#include <CGAL/Variational_implicit_3/IO.h>

namespace {

namespace VI = CGAL::Variational_implicit_3;

bool ends_with(const std::string& s, const std::string& end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

int run(const std::vector<std::string>& args)
{
  const varimp::Arguments a(args, {{"-o", 1}, {"--size", 2}, {"--facet-size", 1}, {"--threads", 1}}, {"--flat"});
  a.expect_positional(1, "one MODEL.vif or MESH file");
  if(!a.has("-o")) throw varimp::Usage_error("the picture needs -o PICTURE.png");
  if(!ends_with(a.text("-o"), ".png")) throw varimp::Usage_error("the picture is written as PNG: give -o a name ending in .png");
  varimp::check_output_path(a.text("-o"), "the picture");
  const long w = a.integer("--size", 512, 0), h = a.integer("--size", 512, 1);
  if(w < 8 || h < 8 || w > 8192 || h > 8192) throw varimp::Usage_error("--size takes a width and a height in [8, 8192]");
  const double facet = a.real("--facet-size", 0.012);
  if(!(facet >= 1e-3 && facet <= 0.2)) throw varimp::Usage_error("--facet-size must lie in [0.001, 0.2]");
  const VI::internal::Thread_limit limit(int(a.integer("--threads", 0)));
  const std::string input = a.positional()[0];
  varimp::Render_mesh m;
  varimp::View view;
  if(ends_with(input, ".vif")) {
    const auto f = VI::read_VIF<varimp::Kernel>(input);
    m = varimp::render_mesh_of(f, facet);
    view = varimp::view_of(m.points);
  } else {
    m = varimp::render_mesh_of_file(input, a.has("--flat"));
    view = varimp::view_of(m.points);
  }
  varimp::write_png(a.text("-o"), varimp::render(m, view, int(w), int(h)));
  return 0;
}

const varimp::Register_command reg("render",
  {"  varimp render MODEL.vif|MESH -o PICTURE.png [--size W H] [--facet-size REL] [--flat] [--threads T]\n"
   "      a shaded picture (default 512 x 512): a model's zero set is meshed (facet size REL of the diagonal,\n"
   "      default 0.012) and shaded with f's gradient; a mesh is drawn as it is (--flat: face normals)",
   run});

} // namespace
