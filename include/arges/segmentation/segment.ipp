// arges/segmentation/segment.ipp: the definitions of segment.hpp. Included by segment.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include "arges/segmentation/segment.hpp"

namespace arges {

ARGES_INLINE segmentation segment_paper(const topology& t) { return segmenter<>{}(t); }

}  // namespace arges
