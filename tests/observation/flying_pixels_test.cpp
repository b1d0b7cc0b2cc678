// Tests of engine/observation/flying_pixels: seeded random depth edges (a near surface in front of a
// far one, each with its own gentle slope and noise) whose edge pixels are mixed with a known weight,
// against the list of the pixels that were mixed far from both surfaces; steep surfaces, noise spikes
// and plain edges keep every pixel.
//
//   depth along a row:   near near near [mix] far far far      mix = (1 - w) near + w far
//                        ---------------   ^   -------------
#include "engine/observation/flying_pixels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>

namespace apo::observation {
namespace {

// An image of `width` x `height` whose columns left of `edge` lie at `near` and the others at `far`,
// each sloping by `slope` metres a column, with Gaussian noise `sigma`.
RangeImage edge_image(int width, int height, int edge, double near, double far, double slope, double sigma,
                      std::mt19937& random) {
  std::normal_distribution<double> noise(0.0, sigma);
  RangeImage image(width, height, 0.0f);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      image.at(u, v) = static_cast<float>((u < edge ? near : far) + slope * u + noise(random));
    }
  }
  return image;
}

TEST(FlyingPixels, MixedEdgePixelsFarFromBothSurfacesAreFoundAndNoOthers) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double near = 0.4 + 0.3 * uniform(random), jump = 0.02 + 0.1 * uniform(random);
    // The edge threshold below or above the jump, so that some trials' edges are too shallow to count.
    const double sigma = 0.0002, off = 0.003, edge = 0.01 + 0.08 * uniform(random);
    RangeImage image = edge_image(24, 16, 12, near, near + jump, 0.0005 * uniform(random), sigma, random);
    // The edge column mixed row by row with a random weight; the expected verdict from the weight.
    std::vector<int> mixed;
    for (int v = 1; v + 1 < image.height; ++v) {
      const double w = uniform(random);
      image.at(12, v) = static_cast<float>((1.0 - w) * image.at(11, v) + w * image.at(13, v));
      const double gap = image.at(13, v) - image.at(11, v);
      if (gap > edge && w * gap > off && (1.0 - w) * gap > off) mixed.push_back(v * image.width + 12);
    }
    std::vector<int> all;
    for (int i = 0; i < image.width * image.height; ++i) all.push_back(i);
    const std::vector<int> kept = without_flying_pixels(image, all, edge, off);
    std::vector<int> removed;
    std::set_difference(all.begin(), all.end(), kept.begin(), kept.end(), std::back_inserter(removed));
    EXPECT_EQ(removed, mixed) << "trial " << trial;
  }
}

// The same edges with the far surface in the projector's shadow (no return from column 13 on): a mixed
// pixel is flying when it lies off the near surface by more than the distance, whatever the edge.
TEST(FlyingPixels, MixedPixelsBesideAShadowAreFoundFromTheirOneSurface) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double near = 0.4 + 0.3 * uniform(random), jump = 0.02 + 0.1 * uniform(random);
    const double sigma = 0.0002, off = 0.003;
    RangeImage image = edge_image(24, 16, 12, near, near + jump, 0.0005 * uniform(random), sigma, random);
    std::vector<int> mixed;
    for (int v = 1; v + 1 < image.height; ++v) {
      const double w = uniform(random);
      image.at(12, v) = static_cast<float>((1.0 - w) * image.at(11, v) + w * image.at(13, v));
      if (std::abs(image.at(12, v) - image.at(11, v)) > off) mixed.push_back(v * image.width + 12);
    }
    for (int v = 0; v < image.height; ++v)
      for (int u = 13; u < image.width; ++u) image.at(u, v) = 0.0f;
    std::vector<int> all;
    for (int i = 0; i < image.width * image.height; ++i) all.push_back(i);
    const std::vector<int> kept = without_flying_pixels(image, all, 0.01, off);
    std::vector<int> removed;
    std::set_difference(all.begin(), all.end(), kept.begin(), kept.end(), std::back_inserter(removed));
    EXPECT_EQ(removed, mixed) << "trial " << trial;
  }
}

TEST(FlyingPixels, ASteepSurfaceANoiseSpikeAndAPlainEdgeKeepEveryPixel) {
  std::mt19937 random(11);
  // A surface seen nearly edge-on: 30 mm deeper each column, smooth.
  const RangeImage steep = edge_image(20, 10, 0, 0.5, 0.5, 0.03, 0.0005, random);
  // A plain edge, no mixed pixel: 50 mm from column 10 on.
  const RangeImage plain = edge_image(20, 10, 10, 0.5, 0.55, 0.0, 0.0005, random);
  // A spike 40 mm behind a flat surface: beyond both neighbours, not between them.
  RangeImage spike = edge_image(20, 10, 0, 0.5, 0.5, 0.0, 0.0005, random);
  spike.at(10, 5) = 0.54f;
  for (const RangeImage* image : {&steep, &plain, static_cast<const RangeImage*>(&spike)}) {
    for (int v = 0; v < image->height; ++v) {
      for (int u = 0; u < image->width; ++u)
        EXPECT_FALSE(is_flying_pixel(*image, u, v, 0.004, 0.002)) << u << " " << v;
    }
  }
}

TEST(FlyingPixels, APixelBesideANoReturnIsJudgedByItsOneSurfaceAndOnTheBorderIsNeverFlying) {
  std::mt19937 random(13);
  RangeImage image = edge_image(20, 10, 10, 0.5, 0.6, 0.0, 0.0, random);
  image.at(10, 4) = 0.55f;  // Mixed, between 0.5 and 0.6.
  EXPECT_TRUE(is_flying_pixel(image, 10, 4, 0.004, 0.002));
  EXPECT_FALSE(is_flying_pixel(image, 10, 4, 0.11, 0.002));  // The edge, 0.1 m, is not deep enough.
  // Its far neighbour has no return (the background in the projector's shadow): still off the near
  // surface, so flying; a pixel of the near surface itself, beside the same no-return, is not.
  image.at(11, 4) = 0.0f;
  EXPECT_TRUE(is_flying_pixel(image, 10, 4, 0.004, 0.002));
  image.at(10, 4) = 0.5005f;
  EXPECT_FALSE(is_flying_pixel(image, 10, 4, 0.004, 0.002));
  // No return on both sides, along its row and its column: nothing to compare with.
  image.at(10, 4) = 0.55f;
  image.at(9, 4) = 0.0f;
  image.at(10, 3) = image.at(10, 5) = 0.0f;
  EXPECT_FALSE(is_flying_pixel(image, 10, 4, 0.004, 0.002));
  image.at(10, 0) = 0.55f;  // On the top border (the row test still sees both sides; the border rule wins).
  EXPECT_FALSE(is_flying_pixel(image, 10, 0, 0.004, 0.002));
}

}  // namespace
}  // namespace apo::observation
