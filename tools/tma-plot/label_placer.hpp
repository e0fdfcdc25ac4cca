#pragma once
/// @file label_placer.hpp
/// @brief Places text labels near their anchors without overlapping each other, keeping off
/// the lines of the picture where it can (a greedy search over positions around the anchor).
#include <vector>

#include "plot_geometry.hpp"

namespace tma::plot {

class LabelPlacer {
 public:
  /// Labels stay inside `area` (pixels).
  explicit LabelPlacer(Box area) : area_(area) {}

  /// Points of lines that labels should not cover (sampled densely along each line).
  void avoid_points(const std::vector<Point>& points);
  /// A region no label may overlap (a legend, another label).
  void forbid(const Box& box) { taken_.push_back(box); }

  /// The box for a w x h label near `anchor`, preferring the direction `towards` (a unit
  /// vector, or zero for none), and reserves it. The label may sit up to `max_offset` px
  /// away; past that it overlaps rather than drifts.
  Box place(Point anchor, double w, double h, Point towards, double max_offset);

  /// Of `candidates` (in order of preference), the first of those inside the area and clear
  /// of every reserved box that covers the fewest points; reserves it. The first candidate
  /// when none is clear.
  Box place_best(const std::vector<Box>& candidates);

 private:
  int covered_points(const Box& b) const;

  Box area_;
  std::vector<Point> points_;
  std::vector<Box> taken_;
};

} // namespace tma::plot
