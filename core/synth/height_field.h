// The hand as a height field over the table: for a hand lying palm-down and seen from above, the
// visible surface is a function z = h(x, y) of the table position, plus an underside z = b(x, y)
// where fingers and forearm curve back under themselves (so that their sides look round, not like
// walls, from an oblique camera); the hand fills b <= z <= h inside its outline. Sampling it on a
// grid finer than the image pixels gives smooth blends between the parts (smooth union of palm,
// fingers and webs), analytic normals and cheap exact-perspective ray casting (renderer.h).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "synth/hand_model.h"

namespace fj::core {

struct HeightField {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // local mm of the centre of cell (0, 0)
  double cell_mm = 0.35;                             // grid spacing, mm
  cv::Mat height;     // CV_32F, mm above the table; near the silhouette also a little outside it
                      // (the height of the steep side), so that bilinear lookups stay exact
  cv::Mat bottom;     // CV_32F, mm: the hand's underside; 0 where it rests on the table, above it
                      // beside a finger or forearm lying on the table (the part below the
                      // equator of a round cross-section, visible from an oblique camera)
  cv::Mat footprint;  // CV_32F, signed distance to the hand's outline on the table, mm
                      // (positive inside); the surface exists where it is >= 0
  cv::Mat packed;     // CV_32FC3 (height, bottom, footprint) interleaved, for the ray caster
  cv::Mat gradient;   // CV_32FC2, dh/dx and dh/dy (dimensionless)
  cv::Mat albedo;     // CV_32FC3, BGR grey levels under the nominal light
  cv::Mat gloss;      // CV_32F, strength of the specular highlight [0, 1]
  cv::Mat part;       // CV_8U, part id (hand_model.h) of the topmost part
  cv::Mat block_max;  // CV_32F, max height over each kBlock x kBlock block and its 8 neighbours
  static constexpr int kBlock = 8;
  float max_height = 0.0f;  // mm

  int cols() const { return height.cols; }
  int rows() const { return height.rows; }
  // Local mm of the grid's outer edges.
  Eigen::Vector2d minCorner() const { return origin - Eigen::Vector2d(0.5, 0.5) * cell_mm; }
  Eigen::Vector2d maxCorner() const {
    return origin + Eigen::Vector2d(cols() - 0.5, rows() - 0.5) * cell_mm;
  }
};

// Width of the band outside the outline where `height` is extended, in cells.
inline constexpr int kHeightFieldBand = 2;

// Builds the height field of `hand` over the local rectangle [lo, hi] (mm) with spacing `cell_mm`.
HeightField buildHeightField(const HandModel& hand, const Eigen::Vector2d& lo,
                             const Eigen::Vector2d& hi, double cell_mm);

// The soft shadow and ambient occlusion the hand casts on the table, on a coarse local grid.
struct ShadowMap {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // local mm of cell (0, 0)
  double cell_mm = 1.0;
  cv::Mat factor;  // CV_32F, light reaching the table [0, 1] (1 = unshadowed)
  // Bilinear lookup (1 outside the map).
  float at(double x, double y) const;
};

// `light_local` is the unit direction towards the light in the local frame (z > 0).
// `shadow_strength` darkens the cast shadow, `ao_strength` the contact darkening near the hand.
ShadowMap buildShadowMap(const HeightField& field, const Eigen::Vector3d& light_local,
                         double shadow_strength, double ao_strength, double penumbra_mm);

}  // namespace fj::core
