// The detection JSON written by `fingerjoint-cli detect` (schema version 1, documented in README).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "detector/detection_result.h"

namespace fj::core {

inline constexpr int kResultJsonVersion = 1;

// One entry of the "images" array: file, width, height, status, reasons, hand, finger_width_px,
// fingers {thumb..little: tip, pip, dip, mcp as [x, y] image px or null, confidence}, gaps
// (thumb-index, index-middle, middle-ring, ring-little), timing_ms, and diagnostics. Coordinates
// are rounded to 0.01 px.
nlohmann::ordered_json resultToJson(const DetectionResult& result, const std::string& file);

// An entry for a file that could not be processed at all (status "error").
nlohmann::ordered_json errorEntry(const std::string& file, const std::string& reason_code,
                                  const std::string& message);

// {"version": 1, "images": [...]}
nlohmann::ordered_json resultsDocument(const nlohmann::ordered_json& images);

}  // namespace fj::core
