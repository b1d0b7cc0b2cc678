// Pictures of what the observation of one task saw, for a person checking it: the changed-pixel mask of
// the range difference, the planar regions found among the changed pixels, and the fitted model's
// silhouette over the range image after the task. Each is drawn from what observe_task() and
// observe_capture() computed (TaskObservation, ObservedTask), nothing is recomputed; only the silhouette
// is rendered, by ray casting the model's mesh at its pose (render_view, sensor_simulator.hpp).
// Pixel (u, v) of a picture is pixel (u, v) of the camera's image.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "engine/observation/capture.hpp"
#include "engine/observation/observer.hpp"
#include "engine/observation/png_io.hpp"
#include "engine/observation/ray_caster.hpp"

namespace apo::observation {

/// The colours of the planar regions, in the order the segmentation reports them (largest first); a
/// segmentation of more regions than colours repeats them. None is grey or the silhouette's colour.
inline constexpr std::array<Rgb, 8> kRegionColours = {{{230, 25, 75},
                                                       {60, 180, 75},
                                                       {255, 225, 25},
                                                       {0, 130, 200},
                                                       {245, 130, 48},
                                                       {70, 240, 240},
                                                       {145, 30, 180},
                                                       {210, 245, 60}}};
/// Changed pixels that are no point of a planar region, in the regions picture.
inline constexpr Rgb kChangedGrey = {72, 72, 72};
/// The outline of the fitted model's silhouette; its inside is the depth's grey mixed half with it.
inline constexpr Rgb kSilhouetteColour = {255, 0, 255};

/// The changed-pixel mask: 255 where `difference.appeared` is set (a pixel of a kept changed region),
/// 0 elsewhere.
GreyImage mask_picture(const RangeDifference& difference);

/// The planar regions: black, the changed pixels kChangedGrey, and the pixel of each member point of
/// region i (`observation.regions[i].members`, indices into fit_points and fit_pixels) in
/// kRegionColours[i % 8]. The fit points are an even subsample of the changed pixels (at most
/// ObserverOptions::max_points), so a large region shows as a dotted patch.
RgbImage regions_picture(const TaskObservation& observation);

/// The range image as grey: the nearest return 230, the farthest 40, linear in depth between; no return
/// black.
RgbImage depth_picture(const RangeImage& depth);

/// The model `mesh_B` at pose X_WB as `camera` sees it, over depth_picture(depth): the pixels whose ray
/// meets the mesh are the silhouette; those of them with a 4-neighbour outside it (or on the image's
/// border) are kSilhouetteColour, the others mixed half with it. `depth` has the camera's size.
RgbImage silhouette_picture(const Camera& camera, const RangeImage& depth, const TriangleMesh& mesh_B,
                            const Eigen::Isometry3d& X_WB);

}  // namespace apo::observation
