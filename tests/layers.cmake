# cmake -DROOT=<source dir> -P tests/layers.cmake: the layers of include/arges hold.
#
# Each header of include/arges/ (.hpp, .ipp, .inl) belongs to a unit: its folder
# (include/arges/mesh/topology.hpp: mesh; the subfolders of cgal/ are cgal), the files beside
# the folders but arges.hpp (error.hpp, parameters.hpp, ...: base), or arges.hpp, the one
# include of the core. A header may include a header of its own unit or of a lower layer,
# never one of a higher layer nor another unit of its own layer. The table, lowest first (one
# entry a layer, its units separated by spaces; docs/design.md, "The layers", says the same):
set(layers
  "base"                # error, compiled, parameters, atomic_file, json_string
  "math"                # the norms of attribute vectors
  "mesh"                # triangle_mesh, eigen_mesh, topology, validation
  "io"                  # arges's mesh readers (to points and polygons, eigen_mesh)
  "geodesic spectral"   # Dijkstra, iso-contours; the Laplace-Beltrami operator and its spectrum
  "segmentation graph"  # the segmentations; the ARG, its construction and attributes
  "emd"                 # signatures, the transport solvers, the plain ground distance
  "matching"            # EMD between ARGs: ground distances, node weights, part pairs
  "retrieval"           # the database, sketches and pruning, measures, fusion
  "draw generate"       # pictures; generated test data
  "arges.hpp"           # the core in one include
  "cgal"                # the cgal component (arges::cgal): everything that needs CGAL
)
# Besides: no header outside cgal/ includes a CGAL header (<CGAL/...>), every header of cgal/
# includes cgal/component.hpp (the #error of a core-only program), and every arges header
# included exists.

if(NOT ROOT)
  get_filename_component(ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
endif()
set(include_dir "${ROOT}/include")

set(rank 0)
foreach(layer IN LISTS layers)
  string(REPLACE " " ";" units "${layer}")
  foreach(unit IN LISTS units)
    set(rank_of_${unit} ${rank})
  endforeach()
  math(EXPR rank "${rank} + 1")
endforeach()

# unit_of(VAR path): the unit of a path relative to include/ ("arges/mesh/topology.hpp").
function(unit_of var path)
  if(path STREQUAL "arges/arges.hpp")
    set(${var} "arges.hpp" PARENT_SCOPE)
  elseif(path MATCHES "^arges/([^/]+)/")
    set(${var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  else()
    set(${var} "base" PARENT_SCOPE)
  endif()
endfunction()

file(GLOB_RECURSE headers RELATIVE "${include_dir}" "${include_dir}/arges/*.hpp"
     "${include_dir}/arges/*.ipp" "${include_dir}/arges/*.inl")
list(SORT headers)
set(errors "")
set(checked 0)
foreach(header IN LISTS headers)
  unit_of(unit "${header}")
  if(NOT DEFINED rank_of_${unit})
    string(APPEND errors "  ${header}: its unit `${unit}` is in no layer of tests/layers.cmake\n")
    continue()
  endif()
  set(rank ${rank_of_${unit}})
  file(STRINGS "${include_dir}/${header}" lines REGEX "^[ \t]*#[ \t]*include")
  set(guarded OFF)
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"](CGAL/[^>\"]*)[>\"]")
      if(NOT unit STREQUAL "cgal")
        string(APPEND errors "  ${header}: a core header includes <${CMAKE_MATCH_1}> "
                             "(CGAL belongs in include/arges/cgal/)\n")
      endif()
    elseif(line MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"](arges/[^>\"]*)[>\"]")
      set(target "${CMAKE_MATCH_1}")
      math(EXPR checked "${checked} + 1")
      if(target STREQUAL "arges/cgal/component.hpp")
        set(guarded ON)
      endif()
      if(NOT EXISTS "${include_dir}/${target}")
        string(APPEND errors "  ${header}: includes ${target}, which does not exist\n")
        continue()
      endif()
      unit_of(target_unit "${target}")
      if(target_unit STREQUAL unit)
        continue()
      endif()
      set(target_rank ${rank_of_${target_unit}})
      if(target_rank GREATER_EQUAL rank)
        if(target_rank EQUAL rank)
          set(why "the same layer")
        else()
          set(why "a higher layer")
        endif()
        string(APPEND errors "  ${header} (layer ${unit}) includes ${target}, "
                             "of ${why} (${target_unit})\n")
      endif()
    elseif(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\"")
      string(APPEND errors "  ${header}: includes \"${CMAKE_MATCH_1}\": name arges headers "
                           "from include/ (\"arges/...\")\n")
    endif()
  endforeach()
  if(unit STREQUAL "cgal" AND header MATCHES "\\.hpp$" AND NOT guarded
     AND NOT header STREQUAL "arges/cgal/component.hpp")
    string(APPEND errors "  ${header}: a header of the cgal component without "
                         "#include \"arges/cgal/component.hpp\"\n")
  endif()
endforeach()

list(LENGTH headers count)
if(errors)
  message(FATAL_ERROR "the layers of include/arges do not hold:\n${errors}")
endif()
message(STATUS "layers hold: ${count} headers, ${checked} arges includes")
