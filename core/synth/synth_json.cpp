#include "synth/synth_json.h"

#include <cmath>

namespace fj::core {
namespace {

using nlohmann::ordered_json;

// Rounds to `decimals` decimal places (dividing by a power of ten that double holds exactly, so the
// JSON shows the short decimal form).
double round_to(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}
double px3(double v) {
  return round_to(v, 3);
}
double px4(double v) {
  return round_to(v, 4);
}

ordered_json vec3(const Eigen::Vector3d& p, double (*r)(double)) {
  return ordered_json::array({r(p.x()), r(p.y()), r(p.z())});
}

ordered_json matrix4(const Eigen::Matrix4d& m) {
  ordered_json rows = ordered_json::array();
  for (int r = 0; r < 4; ++r) {
    ordered_json row = ordered_json::array();
    for (int c = 0; c < 4; ++c) row.push_back(round_to(m(r, c), 9));
    rows.push_back(row);
  }
  return rows;
}

ordered_json infoOf(const SynthRunInfo& run) {
  ordered_json info;
  info["description"] = "FingerJoint synthetic hands (fingerjoint-cli synth), exact ground truth";
  info["version"] = 1;
  info["generator"] = "fingerjoint synth";
  info["seed"] = run.seed;
  info["mode"] = run.mode;
  info["image_size"] = {run.image_size.width, run.image_size.height};
  info["table"] = run.table;
  info["motion_blur_probability"] = run.motion_blur_probability;
  info["noise_sigma"] = run.noise_sigma;
  info["units"] = {{"keypoints", "image px, origin at the centre of the top-left pixel"},
                   {"keypoints_3d_mm", "table frame, mm, z up, table plane z = 0"}};
  return info;
}

}  // namespace

CocoDataset cocoLabels(const std::vector<SynthLabelEntry>& entries, const SynthRunInfo& run) {
  CocoDataset ds;
  ds.extra_top["info"] = infoOf(run);
  for (const SynthLabelEntry& e : entries) {
    const SynthTruth& t = e.truth;
    ImageLabels im;
    im.id = e.id;
    im.file_name = e.file_name;
    im.width = e.size.width;
    im.height = e.size.height;
    im.subject_id = e.subject_id;
    im.hand = std::string(toString(t.side));
    im.table = std::string(toString(t.table));
    im.background = e.background;
    im.finger_width_px = px3(t.view.finger_width_px);
    for (int g = 0; g < kGapCount; ++g)
      im.gaps[g] = {{px3(t.view.gaps[g].px.x()), px3(t.view.gaps[g].px.y())}, t.view.gaps[g].visibility};
    for (int k = 0; k < kHandKeypointCount; ++k) {
      const SynthKeypoint& kp = t.view.keypoints[k];
      im.keypoints[k] = {{px3(kp.px.x()), px3(kp.px.y())}, kp.visibility};
    }
    im.has_annotation = true;
    ordered_json& x = im.extra_image;
    x["view"] = "dorsal";
    x["fully_inside"] = t.view.fully_inside;
    x["motion_blur"] = t.motion_blur;
    x["motion_blur_px"] = px3(t.motion_blur_px);
    x["motion_blur_angle_deg"] = round_to(t.motion_blur_angle_deg, 2);
    x["hand_length_mm"] = px3(t.hand_length_mm);
    x["finger_width_mm"] = px3(t.finger_width_mm);
    ordered_json touching;
    for (int g = 1; g < kGapCount; ++g) touching[std::string(toString(static_cast<Gap>(g)))] = t.touching[g];
    x["touching"] = touching;
    ordered_json gaps3d;
    for (int g = 0; g < kGapCount; ++g)
      gaps3d[std::string(toString(static_cast<Gap>(g)))] = vec3(t.view.gaps[g].table_mm, px3);
    x["gaps_3d_mm"] = gaps3d;
    x["frame_index"] = e.frame_index;
    ordered_json kps3 = ordered_json::array();
    for (const SynthKeypoint& k : t.view.keypoints)
      for (const auto& v : vec3(k.table_mm, px3)) kps3.push_back(v);
    im.extra_annotation["keypoints_3d_mm"] = kps3;
    ds.images.push_back(std::move(im));
  }
  return ds;
}

ordered_json stereoTruth(const std::vector<StereoPairEntry>& pairs,
                         const std::vector<BoardEntry>& boards, const SynthRunInfo& run,
                         const std::string& calibration_file, const std::string& background_left,
                         const std::string& background_right) {
  ordered_json doc;
  doc["info"] = infoOf(run);
  doc["calibration"] = calibration_file;
  doc["backgrounds"] = {{"left", background_left}, {"right", background_right}};
  ordered_json names = ordered_json::array(), gap_names = ordered_json::array();
  for (int k = 0; k < kHandKeypointCount; ++k) names.push_back(std::string(keypointName(k)));
  for (int g = 0; g < kGapCount; ++g) gap_names.push_back(std::string(toString(static_cast<Gap>(g))));
  doc["keypoint_names"] = names;
  doc["gap_names"] = gap_names;
  ordered_json jp = ordered_json::array();
  for (const StereoPairEntry& p : pairs) {
    const StereoFrame& f = p.frame;
    ordered_json e;
    e["id"] = p.id;
    e["left"] = p.left;
    e["right"] = p.right;
    e["hand"] = std::string(toString(f.truth.side));
    e["table"] = std::string(toString(f.truth.table));
    e["finger_width_px"] = {{"left", px4(f.left_view.finger_width_px)},
                            {"right", px4(f.right_view.finger_width_px)}};
    e["fully_inside"] = {{"left", f.left_view.fully_inside}, {"right", f.right_view.fully_inside}};
    ordered_json kps = ordered_json::array();
    for (int k = 0; k < kHandKeypointCount; ++k) {
      const SynthKeypoint& l = f.left_view.keypoints[k];
      const SynthKeypoint& r = f.right_view.keypoints[k];
      ordered_json kp;
      kp["name"] = std::string(keypointName(k));
      kp["table_mm"] = vec3(l.table_mm, px4);
      kp["left"] = ordered_json::array({px4(l.px.x()), px4(l.px.y()), l.visibility});
      kp["right"] = ordered_json::array({px4(r.px.x()), px4(r.px.y()), r.visibility});
      kps.push_back(kp);
    }
    e["keypoints"] = kps;
    ordered_json gaps = ordered_json::array();
    for (int g = 0; g < kGapCount; ++g) {
      ordered_json gp;
      gp["name"] = std::string(toString(static_cast<Gap>(g)));
      for (const auto& [side, view] :
           {std::pair{"left", &f.left_view}, std::pair{"right", &f.right_view}}) {
        const SynthGap& gap = view->gaps[g];
        gp[side] = {
            {"table_mm", vec3(gap.table_mm, px4)},
            {"px", ordered_json::array({px4(gap.px.x()), px4(gap.px.y()), gap.visibility})}};
      }
      gaps.push_back(gp);
    }
    e["gaps"] = gaps;
    jp.push_back(e);
  }
  doc["pairs"] = jp;
  ordered_json jb = ordered_json::array();
  for (const BoardEntry& b : boards) {
    const BoardView& v = b.view;
    ordered_json e;
    e["left"] = b.left;
    e["right"] = b.right;
    e["kind"] = v.kind == BoardKind::Chessboard ? "chessboard" : "charuco";
    e["inner_corners"] = {v.inner_corners.width, v.inner_corners.height};
    e["square_mm"] = v.square_mm;
    e["board_to_table"] = matrix4(v.board_to_table);
    ordered_json corners = ordered_json::array();
    for (std::size_t i = 0; i < v.corners_table.size(); ++i)
      corners.push_back({{"table_mm", vec3(v.corners_table[i], px4)},
                         {"left", {px4(v.corners_left[i].x()), px4(v.corners_left[i].y())}},
                         {"right", {px4(v.corners_right[i].x()), px4(v.corners_right[i].y())}}});
    e["corners"] = corners;
    jb.push_back(e);
  }
  doc["boards"] = jb;
  return doc;
}

}  // namespace fj::core
