#include <ostream>

#include "commands.h"
#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "io/label_compare.h"
#include "io/json_text.h"

namespace fj::cli {

int runCompareLabels(const CompareLabelsArgs& args, std::ostream& out, std::ostream& err) {
  core::CocoDataset a, b;
  try {
    a = core::loadLabelsOrDetections(args.a.string());
    b = core::loadLabelsOrDetections(args.b.string());
  } catch (const core::Error& e) {
    err << "fingerjoint-cli compare-labels: " << e.what() << "\n";
    return 2;
  }
  const core::LabelComparison c = core::compareLabels(a, b);
  out << "A: " << args.a.string() << " (" << a.images.size() << " images)\n"
      << "B: " << args.b.string() << " (" << b.images.size() << " images)\n"
      << c.images.size() << " images in both";
  if (!c.only_in_a.empty()) out << ", " << c.only_in_a.size() << " only in A";
  if (!c.only_in_b.empty()) out << ", " << c.only_in_b.size() << " only in B";
  out << "; distances in image px and in finger widths (FW, A's finger_width_px)\n\n"
      << core::comparisonTable(c);
  if (c.overall.n > 0 && c.overall.max_px > 0)
    out << "\nlargest disagreement: " << c.overall.worst_image << "\n";
  if (args.json_out) {
    try {
      core::writeFileAtomically(
          *args.json_out,
          core::jsonText(core::comparisonToJson(c, args.a.string(), args.b.string()), 2) + "\n");
    } catch (const core::Error& e) {
      err << "fingerjoint-cli compare-labels: " << e.what() << "\n";
      return 2;
    }
  }
  if (c.images.empty()) {
    err << "fingerjoint-cli compare-labels: the two files have no image in common\n";
    return 1;
  }
  return 0;
}

}  // namespace fj::cli
