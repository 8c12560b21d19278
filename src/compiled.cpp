// src/compiled.cpp: libarges_compiled (target arges::compiled): the core's non-template
// functions compiled once, for programs whose translation units then only declare them
// (compiled.hpp). ARGES_COMPILED is defined for this file too, so the definitions below are
// ordinary (not inline) functions.
#include "arges/emd/assignment.ipp"
#include "arges/emd/lemon_network_simplex.ipp"
#include "arges/emd/transportation_simplex.ipp"
#include "arges/geodesic/iso_contour.ipp"
#include "arges/graph/part_geometry.ipp"
#include "arges/mesh/validate.ipp"
#include "arges/parameters.ipp"
#include "arges/retrieval/measures.ipp"
#include "arges/segmentation/boundary.ipp"
#include "arges/segmentation/core.ipp"
#include "arges/segmentation/core_neck.ipp"
#include "arges/segmentation/merge_tree.ipp"
#include "arges/segmentation/protrusion.ipp"
#include "arges/segmentation/refine.ipp"
#include "arges/segmentation/salient.ipp"
#include "arges/segmentation/scores.ipp"
#include "arges/segmentation/seg_file.ipp"
#include "arges/segmentation/segment.ipp"
#include "arges/segmentation/superlevel_branches.ipp"
#include "arges/segmentation/thin_wall.ipp"
