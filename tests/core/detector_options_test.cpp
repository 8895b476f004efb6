#include <gtest/gtest.h>

#include <filesystem>

#include "detector/detector_options.h"
#include "detector/errors.h"

namespace fj::core {
namespace {

TEST(DetectorOptions, DefaultsPassCheck) {
  EXPECT_NO_THROW(DetectorOptions{}.check());
}

TEST(DetectorOptions, OutOfRangeNamesTheParameter) {
  DetectorOptions o;
  o.segmentation.ratio_threshold = 0.5;
  try {
    o.check();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidOptions);
    EXPECT_EQ(e.subject(), "segmentation.ratio_threshold");
  }
}

TEST(DetectorOptions, YamlRoundTripKeepsEveryParameter) {
  DetectorOptions o;
  o.segmentation.ratio_threshold = 1.7;
  o.verification.enabled = false;
  o.joints.pip_ratio[2] = 0.7;
  o.segmentation.fill_median_ksize = 7;
  const DetectorOptions back = DetectorOptions::fromYaml(o.toYaml(), "memory");
  for (const auto& p : parameterTable()) EXPECT_DOUBLE_EQ(p.get(back), p.get(o)) << p.key;
}

TEST(DetectorOptions, UnknownKeyIsRefused) {
  const std::string yaml =
      "%YAML:1.0\n---\nfingerjoint_detector_options:\n  segmentation:\n    ratio_treshold: 1.3\n";
  EXPECT_THROW(DetectorOptions::fromYaml(yaml, "typo.yaml"), Error);
}

TEST(DetectorOptions, MalformedYamlIsRefused) {
  EXPECT_THROW(DetectorOptions::fromYaml("{{{{ not yaml", "bad.yaml"), Error);
  EXPECT_THROW(DetectorOptions::fromYaml("", "empty.yaml"), Error);
}

}  // namespace
}  // namespace fj::core
