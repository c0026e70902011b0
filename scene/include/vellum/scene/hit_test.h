#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "vellum/scene/scene.h"

namespace vellum {

/// Which area of a node a hit test found the point in.
enum class HitPart : std::uint8_t {
    kFill,    ///< The fill area, by the fill rule (a TextRun's glyph outlines, nonzero).
    kStroke,  ///< The stroke area, by the stroke outline (dashes, caps and joins included).
};

/// How hit_test() decides.
struct HitTestOptions {
    /// Stroke outlines flatten curves within this distance, in document user units (mapped
    /// into each node's coordinates by its transform's scale), so points nearer a stroke's
    /// edge than that may count either way; fills are tested on the exact curves. Default: 0.1
    /// (the renderers' 0.1 px at a view scale of 1).
    float tolerance = 0.1f;
};

/// The topmost node under a point.
struct HitResult {
    /// The Shape or TextRun node hit, inside the scene or group tested (valid while that lives
    /// unchanged). Never null in a result.
    const Node* node = nullptr;
    /// The child indices leading to it: root.children[path[0]].children[path[1]]…; its size is
    /// the node's depth below the root (1 for a child of the root).
    std::vector<std::size_t> path;
    /// Default: kFill.
    HitPart part = HitPart::kFill;
    /// Maps the node's coordinates to the document's (the groups' transforms above it).
    Transform to_document;
};

/// The topmost (last drawn) Shape or TextRun whose painted area holds `point`, given in the
/// scene's user units (document coordinates; a renderer's RenderOptions::view maps them to
/// pixels, so map a pixel back through view's inverse first). As SVG's pointer-events
/// visiblePainted: the fill area counts where the node has a fill, the stroke area where it
/// has a stroke, and neither counts when invisible — a fill or stroke of opacity 0 or of a
/// fully transparent solid colour, an image paint without pixels, a group of opacity 0 or with
/// a singular transform hides what it holds. A group's clip and mask must cover the point:
/// the topmost visible shape of the mask's content there decides (clip paths are shapes too,
/// and their own clips nest), and in a luminance mask a shape of a solid colour of luminance 0
/// masks the point out (gradients and patterns let it through: the test does not sample
/// paints). nullopt when nothing is hit. It only reads the scene: several threads may hit-test
/// one scene at once.
std::optional<HitResult> hit_test(const Scene& scene, Point point,
                                  const HitTestOptions& options = {});
/// hit_test() on a group (the scene's root or any subtree), `point` in the coordinates of the
/// group's parent (the group's own transform applies).
std::optional<HitResult> hit_test(const Group& group, Point point,
                                  const HitTestOptions& options = {});

}  // namespace vellum
