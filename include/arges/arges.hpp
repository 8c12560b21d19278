// arges/arges.hpp: one include for the core of arges (Eigen, oneTBB, LEMON; no CGAL).
// What needs CGAL (file input, repair, the MPEG-7 and CRSP attributes, creatures) is included
// on its own: the headers of arges/cgal/ (the attributes: arges/cgal/attributes/).
#pragma once

#include "arges/emd/emd.hpp"
#include "arges/error.hpp"
#include "arges/geodesic/dijkstra.hpp"
#include "arges/geodesic/iso_contour.hpp"
#include "arges/graph/arg.hpp"
#include "arges/graph/build_arg.hpp"
#include "arges/matching/arg_ground_distance.hpp"
#include "arges/matching/policy_ground_distance.hpp"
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
