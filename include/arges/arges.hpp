// arges/arges.hpp: one include for the core of arges (Eigen, oneTBB, LEMON; no CGAL).
// What needs CGAL (file input, repair, the MPEG-7 and CRSP attributes, creatures) is included
// on its own: arges/cgal/*.hpp, arges/graph/mpeg7.hpp, arges/graph/crsp.hpp.
#pragma once

#include "arges/emd/arg_ground_distance.hpp"
#include "arges/emd/emd.hpp"
#include "arges/emd/policy_ground_distance.hpp"
#include "arges/error.hpp"
#include "arges/geodesic/dijkstra.hpp"
#include "arges/geodesic/iso_contour.hpp"
#include "arges/graph/arg.hpp"
#include "arges/graph/build_arg.hpp"
#include "arges/mesh/eigen_mesh.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/mesh/triangle_mesh.hpp"
#include "arges/retrieval/measures.hpp"
#include "arges/segmentation/protrusion.hpp"
#include "arges/segmentation/merge_tree.hpp"
#include "arges/segmentation/scores.hpp"
#include "arges/segmentation/seg_file.hpp"
#include "arges/segmentation/segment.hpp"
#include "arges/segmentation/segmenter.hpp"
#include "arges/segmentation/whole_object.hpp"
