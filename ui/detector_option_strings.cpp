// The English descriptions and units of the detector parameters
// (core/detector/detector_options.cpp, Qt-free) listed for lupdate: parameterDescription() and
// parameterUnit() look them up under the contexts "DetectorOptions" and "DetectorUnits". A
// parameter added in core needs its line here; the settings dialog test fails on a description
// without a Danish translation.
#include <QtGlobal>

namespace fj::ui {
namespace {

[[maybe_unused]] const char* const kDescriptions[] = {
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Frames wider than about 1.5 times this are decimated by an integer factor"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Rate of change t: a colour channel changed when max(a,b)/min(a,b) > t"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Added to both values before the ratio, to ignore noise on dark tables"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Summed change of the changed channels that makes a pixel part of the hand"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "The change threshold is raised to this many noise sigmas of the frame"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Colour change that marks a pixel as hand even without a large intensity "
                      "change (0 switches it off)"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "A pixel darker than the stored empty table in every channel whose colour "
                      "differs from the table's by less than this is a cast shadow, not hand (0 "
                      "switches it off; not used when the table is estimated from the frame)"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "A shadow keeps at least this share of the table's brightness"),
    QT_TRANSLATE_NOOP(
        "DetectorOptions",
        "A channel ratio beyond this marks certain hand (seed of the boundary refinement)"),
    QT_TRANSLATE_NOOP(
        "DetectorOptions",
        "Move the hand boundary onto the strongest edge (removes soft shadows, keeps pale nails)"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Median filter size for filling dark gaps near the hand (odd; 1 = off)"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Pixels near the hand darker than this may be filled by the median"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Smallest hand area, as a fraction of the image area"),
    QT_TRANSLATE_NOOP(
        "DetectorOptions",
        "Width of the border band that estimates the table without a background frame"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "A narrowing below this fraction of the palm width is taken as the wrist"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Contact with the image edge longer than this fraction of the palm width "
                      "marks the forearm side"),
    QT_TRANSLATE_NOOP("DetectorOptions", "The palm faces the camera (flips left and right)"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Gaussian smoothing of the hand contour before the tip search"),
    QT_TRANSLATE_NOOP("DetectorOptions", "How far from the palm centre a fingertip must lie"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Gaps shallower than this are taken as touching fingers and extended"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "How far a gap between touching fingers may be extended along the valley"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Index: tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Middle: tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Ring: tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Little: tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Index: tip to PIP over the tip-to-gap length"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Middle: tip to PIP over the tip-to-gap length"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Ring: tip to PIP over the tip-to-gap length"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Little: tip to PIP over the tip-to-gap length"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Index: tip to DIP over tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Middle: tip to DIP over tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Ring: tip to DIP over tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Little: tip to DIP over tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Index: PIP to MCP over tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Middle: PIP to MCP over tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Ring: PIP to MCP over tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Little: PIP to MCP over tip to PIP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "MCP beyond the level of its open gaps"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Thumb: tip to IP along its centre line"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Thumb: tip to MCP along its centre line"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "How far the web between two long fingers is followed beyond the outline's "
                      "notch, along the dark slit or crease between them (0 = the web is the "
                      "notch)"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Reject implausible hands"),
    QT_TRANSLATE_NOOP("DetectorOptions", "How far outside the hand area a joint may lie"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Neighbouring MCP joints closer than this overlap"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Widest plausible angle between neighbouring long fingers"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Widest plausible angle between the thumb (MCP to tip) and the index finger"),
    QT_TRANSLATE_NOOP("DetectorOptions",
                      "Narrowest plausible finger, relative to the median width"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Widest plausible finger, relative to the median width"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Nearest plausible fingertip to the palm centre"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Farthest plausible fingertip from the palm centre"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Nearest plausible MCP joint to the palm centre"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Farthest plausible MCP joint from the palm centre"),
    QT_TRANSLATE_NOOP("DetectorOptions", "The colour change must also exceed this many noise sigmas of the chromaticity"),
    QT_TRANSLATE_NOOP("DetectorOptions", "How far a fingertip cap's apex must rise above the chord of its arc"),
    QT_TRANSLATE_NOOP("DetectorOptions", "How far the outline must turn around a fingertip cap"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Weight of the gap-based MCP against the PIP-based one where the gaps are open"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Spread of the PIP's expected place: it moves onto the knuckle's skin creases within about 3.5 times this (0 = off)"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Shortest plausible little/middle tip-to-MCP length ratio"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Longest plausible little/middle tip-to-MCP length ratio"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Shortest plausible index/middle tip-to-MCP length ratio"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Longest plausible index/middle tip-to-MCP length ratio"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Shortest plausible ring/middle tip-to-MCP length ratio"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Longest plausible ring/middle tip-to-MCP length ratio"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Longest plausible little/index tip-to-MCP length ratio"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Shortest plausible middle finger, tip to MCP"),
    QT_TRANSLATE_NOOP("DetectorOptions", "Longest plausible middle finger, tip to MCP"),
};

[[maybe_unused]] const char* const kUnits[] = {
    QT_TRANSLATE_NOOP("DetectorUnits", "weight"),
    QT_TRANSLATE_NOOP("DetectorUnits", "FW"),
    QT_TRANSLATE_NOOP("DetectorUnits", "chromaticity"),
    QT_TRANSLATE_NOOP("DetectorUnits", "deg"),
    QT_TRANSLATE_NOOP("DetectorUnits", "fraction"),
    QT_TRANSLATE_NOOP("DetectorUnits", "grey levels"),
    QT_TRANSLATE_NOOP("DetectorUnits", "of L"),
    QT_TRANSLATE_NOOP("DetectorUnits", "palm radii"),
    QT_TRANSLATE_NOOP("DetectorUnits", "proc px"),
    QT_TRANSLATE_NOOP("DetectorUnits", "px"),
    QT_TRANSLATE_NOOP("DetectorUnits", "ratio"),
    QT_TRANSLATE_NOOP("DetectorUnits", "sigma"),
};

}  // namespace
}  // namespace fj::ui
