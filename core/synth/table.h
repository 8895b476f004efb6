// The table under the hand and the light over it: a texture in table coordinates (dark cloth or
// light paper / laminate), the direction of the light, a lighting gradient across the table and the
// camera's vignetting. The same scene seen without the hand is the empty-table frame.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string_view>

#include "synth/renderer.h"
#include "synth/rng.h"

namespace fj::core {

enum class TableKind { Dark, Light };
std::string_view toString(TableKind kind);

struct TableScene {
  TableKind kind = TableKind::Dark;
  double base_grey = 40.0;                           // mean table grey level under the light
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // table mm of texel (0, 0)
  double texel_mm = 0.35;
  cv::Mat texture;  // CV_32FC3, BGR albedo, grey levels under the nominal light
  // Illumination: exposure * (1 + gradient * ((p - centre) . dir) / 100 mm) * (1 - vignetting r^2)
  // with p the table point of a pixel and r its distance from the image centre over the half
  // diagonal.
  double exposure = 1.0;
  double gradient = 0.0;
  Eigen::Vector2d gradient_dir = Eigen::Vector2d::UnitX();
  Eigen::Vector2d gradient_centre = Eigen::Vector2d::Zero();
  double vignetting = 0.15;
  ShadingOptions shading;  // light direction etc. for the hand
  double shadow_strength = 0.35, ao_strength = 0.15, penumbra_mm = 2.5;
};

// A random table of `kind` covering the table rectangle [lo, hi] (mm) at `texel_mm`.
TableScene makeTableScene(Rng& rng, TableKind kind, const Eigen::Vector2d& lo,
                          const Eigen::Vector2d& hi, double texel_mm);

// The table's albedo seen through a camera (CV_32FC3, grey levels) and the illumination per pixel
// (CV_32F, multiplies everything the camera sees).
cv::Mat tableAlbedo(const TableScene& table, const CameraRays& rays);
cv::Mat lightField(const TableScene& table, const CameraRays& rays);

// The table rectangle (table mm) the camera sees, from the corners and edge midpoints of its image.
void viewFootprint(const CameraRays& rays, Eigen::Vector2d& lo, Eigen::Vector2d& hi);

}  // namespace fj::core
