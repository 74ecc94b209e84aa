# Checks the package's layout: its headers include only what the manual's overview of the parts
# allows ("The Parts of the Package", doc/Variational_implicit_3/fig/package_parts.svg), and no
# header grows past 700 lines (the fitting loop's past 400). Run as
#   cmake -DROOT=<a tree with include/CGAL/...> -P check_layout.cmake
# It fails, naming every offence: a header that includes one of a part it may not use, or anything
# by quotes (nothing in include/ may reach into src/ or beside itself), or that is too long.
#
# A header's part is its folder: internal/<Part>/ for the internal parts, internal/ itself for what
# every part uses ("common"); the public headers are grouped by what they are for.

cmake_minimum_required(VERSION 3.16)

if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_layout.cmake")
endif()
set(base "${ROOT}/include/CGAL")

# The public headers by group.
set(public_function Variational_implicit_function_3.h Variational_implicit_3/Cubic_rbf_model.h
    Variational_implicit_3/Evaluation_options.h Variational_implicit_3/Interpolation_report.h
    Variational_implicit_3/exceptions.h)
set(public_io Variational_implicit_3/IO.h)
set(public_oracle Variational_implicit_3/Mesh_oracle_3.h Variational_implicit_3/Mesh_oracle_options.h
    Variational_implicit_3/read_triangle_soup.h)
set(public_fitting make_variational_implicit.h Variational_implicit_3/Fitting_options.h)
set(public_meshing Variational_implicit_3/mesh_implicit.h Variational_implicit_3/mesh_implicit_surface.h
    Variational_implicit_3/Implicit_csg.h)

# What each group may include (besides itself). Public option and data headers (exceptions, the
# model, the options) are plain types every part may name.
set(data Variational_implicit_3/exceptions.h Variational_implicit_3/Cubic_rbf_model.h
    Variational_implicit_3/Interpolation_report.h)
set(allowed_common common ${data})
set(allowed_Interpolant common ${data})
set(allowed_Oracle common ${data} Variational_implicit_3/Mesh_oracle_options.h Variational_implicit_3/read_triangle_soup.h)
set(allowed_Reading common ${data})
set(allowed_Meshing common ${data})
set(allowed_Fitting Interpolant common ${data} Variational_implicit_3/Fitting_options.h)
set(allowed_public_function Interpolant common ${public_function})
set(allowed_public_io Interpolant common ${public_function})
set(allowed_public_oracle Oracle Reading common ${data} ${public_oracle})
set(allowed_public_fitting Fitting Oracle common ${data} ${public_function} ${public_oracle} ${public_fitting}
    Variational_implicit_3/mesh_implicit_surface.h)  # the mesh check's mesher, passed to the loop as a callback
set(allowed_public_meshing Meshing common Variational_implicit_3/exceptions.h Variational_implicit_function_3.h ${public_meshing})

set(internal_parts Interpolant Oracle Fitting Meshing Reading)

# The group of a header, by its path below include/CGAL/.
function(group_of path out)
  foreach(part ${internal_parts})
    if(path MATCHES "^Variational_implicit_3/internal/${part}/")
      set(${out} ${part} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  if(path MATCHES "^Variational_implicit_3/internal/[^/]+$")
    set(${out} common PARENT_SCOPE)
    return()
  endif()
  foreach(g function io oracle fitting meshing)
    list(FIND public_${g} "${path}" i)
    if(NOT i EQUAL -1)
      set(${out} public_${g} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${out} unknown PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE headers RELATIVE "${base}" "${base}/*.h")
if(NOT headers)
  message(FATAL_ERROR "no headers below ${base}")
endif()
set(forbidden "")
foreach(h ${headers})
  group_of("${h}" from)
  if(from STREQUAL "unknown")
    string(APPEND forbidden "  ${h}: a header of no part (add it to a folder or to a public group here)\n")
    continue()
  endif()
  file(READ "${base}/${h}" text)
  string(REGEX MATCHALL "\n" newlines "${text}")
  list(LENGTH newlines length)
  set(limit 700)
  if(h STREQUAL "Variational_implicit_3/internal/Fitting/Fitting_loop.h")
    set(limit 400)  # the loop reads as the paper's; its stages live in headers of their own
  endif()
  if(length GREATER limit)
    string(APPEND forbidden "  ${h}: ${length} lines, over ${limit} (split it by purpose)\n")
  endif()
  file(STRINGS "${base}/${h}" lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line ${lines})
    if(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
      string(APPEND forbidden "  ${h} -> \"${CMAKE_MATCH_1}\" (a header of the package includes by <CGAL/...> only)\n")
      continue()
    endif()
    if(NOT line MATCHES "<CGAL/((Variational_implicit_3/[^>]+)|Variational_implicit_function_3\\.h|make_variational_implicit\\.h)>")
      continue()  # CGAL, Boost, Eigen, the standard library
    endif()
    set(to_path "${CMAKE_MATCH_1}")
    group_of("${to_path}" to)
    if(to STREQUAL from)
      continue()
    endif()
    list(FIND allowed_${from} "${to}" by_part)
    list(FIND allowed_${from} "${to_path}" by_header)
    if(by_part EQUAL -1 AND by_header EQUAL -1)
      string(APPEND forbidden "  ${h} (${from}) -> ${to_path} (${to})\n")
    endif()
  endforeach()
endforeach()

if(forbidden)
  message(FATAL_ERROR "the layout check failed:\n${forbidden}")
endif()
list(LENGTH headers n)
message(STATUS "layout: ${n} headers, every include allowed, none too long")
