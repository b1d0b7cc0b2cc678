// Flying pixels: at a depth edge, a depth camera returns for some pixels a depth between the surface in
// front and the one behind (the two mixed in one pixel's footprint), a point of neither surface. On a
// part a few pixels across they are a large share of its points. Such a pixel lies, along its row or
// its column, between the two surfaces of a deep edge and off both, where each surface is locally smooth
// and begins one or two pixels away (an edge may be mixed over two pixels). A steep surface (depth
// growing by similar steps pixel after pixel) is not an edge and keeps its pixels.
#pragma once

#include <span>
#include <vector>

#include "engine/observation/point_cloud.hpp"

namespace apo::observation {

/// Whether pixel (u, v) of `image` is a flying pixel: along its row or its column, the surfaces on either
/// side differ in depth by more than `edge_m` and its depth lies between them, more than `off_m` from
/// each (metres); or one side's neighbour has no return (the background shadowed, or out of range) and
/// its depth is more than `off_m` from the other side's surface. A side's surface is the first of the next
/// two pixels out that the pixel after it continues within half the mean step per pixel from (u, v) to
/// it. Pixels with no return on both sides, and those on the image's border, are never flying.
bool is_flying_pixel(const RangeImage& image, int u, int v, double edge_m, double off_m);

/// The entries of `pixels` (v * width + u into `image`) that are not flying pixels, in their order.
std::vector<int> without_flying_pixels(const RangeImage& image, std::span<const int> pixels, double edge_m,
                                       double off_m);

}  // namespace apo::observation
