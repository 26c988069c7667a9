// The complete criterion on a scene as written: decided in the scene's frame, reported in its coordinates.
#pragma once

#include "ics/io/scene_io.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/escape.hpp"
#include "ics/planner/frame.hpp"

namespace ics::planner {

/// A scene file's scene twice: as written (world doubles, for pictures) and in its PlanFrame (the
/// kernel's numbers: exact differences from the polygon's centre, then one rounding), with the
/// frame that maps one to the other (world = origin + scale * local, no rotation).
struct FramedScene {
  PlanFrame frame;
  kernel::Scene world;
  kernel::Scene local;
};

/// The scene and its frame; the polygon validated (throws io::InputError naming the field). The
/// discs are not checked here: the complete test reports an overlap itself.
FramedScene framed_scene(const io::SceneSpec& spec);

/// The complete test (kernel::caged) of the scene in its frame, lengths in the scene's units.
/// Deciding it in world doubles instead made the verdict depend on where the scene sits: a
/// scene 1e6 from the origin at scale 1e-3 carries a rounding of 1e-7 of its size in every
/// coordinate, and the test's tolerance (16 ulps of the largest coordinate) took a scene that
/// escapes, as written, for a caged one (`ics maxics --criterion complete`, in the frame, said
/// so for the same file).
kernel::CompleteCage caged(const FramedScene& scene, const kernel::CompleteOptions& options = {});

/// An escape path (kernel::escape_path) found in the frame; its poses, clearance and length in the
/// scene's coordinates (the poses the nearest doubles of the exact world poses).
kernel::EscapePath escape_path(const FramedScene& scene, const kernel::EscapeOptions& options = {});

}  // namespace ics::planner
