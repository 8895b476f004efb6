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

// The message of the error fromYaml throws for `body` (the lines under the top-level map).
std::string yamlError(const std::string& body) {
  try {
    DetectorOptions::fromYaml("%YAML:1.0\n---\nfingerjoint_detector_options:\n" + body, "o.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << body;
  return "";
}

TEST(DetectorOptions, ValuesAreCheckedAsWritten) {
  // A group written as a list is not an "unknown group".
  EXPECT_NE(yamlError("  segmentation: [1, 2]\n").find("must be a map"), std::string::npos);
  // An integer option given a huge or fractional value, a boolean any number but 0 and 1.
  EXPECT_NE(yamlError("  segmentation:\n    fill_median_ksize: 1e30\n")
                .find("whole number in [1, 15], is 1e+30"),
            std::string::npos);
  // OpenCV reads an integer beyond 32 bits wrapped round: it is refused before, with its line,
  // also where the wrapped value would be a valid one (2^32 + 5 reads as 5).
  EXPECT_NE(yamlError("  segmentation:\n    fill_median_ksize: 5000000000\n").find("32 bits"),
            std::string::npos);
  EXPECT_NE(yamlError("  segmentation:\n    fill_median_ksize: 4294967301\n").find("line 5"),
            std::string::npos);
  EXPECT_NE(yamlError("  segmentation:\n    fill_median_ksize: 2.5\n").find("whole number"),
            std::string::npos);
  EXPECT_NE(yamlError("  segmentation:\n    refine_boundary: 5\n").find("0 (off) or 1 (on)"),
            std::string::npos);
  // A tab in the indentation is named with its line (the file's header takes lines 1 to 3).
  EXPECT_NE(yamlError("  segmentation:\n\tratio_threshold: 1.3\n").find("line 5: a tab"),
            std::string::npos);
  // A byte-order mark (as some editors save) is no error.
  EXPECT_EQ(DetectorOptions::fromYaml("\xEF\xBB\xBF%YAML:1.0\n---\nfingerjoint_detector_options:\n"
                                      "  segmentation:\n    ratio_threshold: 1.3\n",
                                      "bom.yaml")
                .segmentation.ratio_threshold,
            1.3);
  // Given twice: the second would silently win.
  EXPECT_NE(yamlError("  segmentation:\n    ratio_threshold: 1.3\n    ratio_threshold: 1.4\n")
                .find("given twice"),
            std::string::npos);
}

}  // namespace
}  // namespace fj::core
