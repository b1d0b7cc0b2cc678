// A capture of a demonstration from the second, independent renderer (tests/support/zbuffer_renderer.hpp,
// a software z-buffer with its own camera placement, brightness model and hand), for the renderer sweep
// (bench/observation/renderer_sweep.sh runs it; not a unit test). It renders demonstrations whose tasks
// are parts that appear: each observation is the one before plus one part, the others where they were.
// A task that moves a part already on the table is refused (exit 2): the renderer has no such hand.
//
//   zbuffer_capture DEMONSTRATION OUT_DIR [--direction N|best] [--seed S] [--noise-mm X] [--dropout F]
//                   [--side] [--hand top|side] [--width W] [--height H] [--kb DIR] [ARTEFACTS]
//   ARTEFACTS: [--noise-at-1m MM] [--depth-step MM] [--projector-baseline MM] [--disparity-step PX]
//              [--grazing-dropout DEG] [--dark-dropout LEVEL] [--flying-pixels MM] [--intrinsics-error PCT]
//
// The camera looks at the centre of the placed parts from direction N of eight around it (45 degrees
// apart about W's z, 0 from +x; `best`: the direction whose worst-seen part shows most of itself in the
// world after its task), 0.2 m out and 0.24 m up, or with --side 0.3 m out and 0.12 m up, low, on one
// side, where walls can hide the part; both scaled up with the spread of the placed parts so that all
// are in view. --hand side: the part is carried in from the image's side by an arm lying on it (its
// side, right or left, from the seed's parity), which can hide it partly. --noise-mm is a Gaussian
// depth noise, --dropout the fraction of depth pixels with no return. The artefacts, named as `apo
// sense`'s (docs/capture.md) but the z-buffer renderer's own (CaptureOptions), each off unless given:
// --noise-at-1m a Gaussian noise of MM * z^2 (z in metres) besides --noise-mm; --depth-step depths
// rounded to multiples of MM; --disparity-step the disparity fx b / z rounded to multiples of PX (needs
// --projector-baseline, not with --depth-step); --projector-baseline a projector MM along the camera's x,
// no depth where it cannot see; --grazing-dropout no depth where the ray meets a face more than DEG (0 to
// 90) from its normal; --dark-dropout no depth where the noise-free grey level is below LEVEL (0 to 255);
// --flying-pixels a pixel beside a depth jump of more than MM mixes the two depths; --intrinsics-error
// fx, fy, cx, cy rendered each off by up to PCT percent (from the seed), the manifest keeping the nominal
// ones. Prints the camera's direction and, per task, the part and the percentage of its projected pixels
// that the world after the task shows.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "engine/core/input_error.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/planning/demonstration.hpp"
#include "tests/support/zbuffer_renderer_scenes.hpp"

namespace {

namespace fs = std::filesystem;
namespace zb = apo::testing::zbuffer;

struct Arguments {
  fs::path demonstration, out, kb = fs::path(APO_SOURCE_DIR) / "kb";
  int direction = 0;  // -1: the best.
  bool side = false;
  zb::CaptureOptions capture;
  int width = 320, height = 240;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr
      << "zbuffer_capture: " << why
      << "\nusage: zbuffer_capture DEMONSTRATION OUT_DIR [--direction N|best] [--seed S] [--noise-mm X]"
         " [--dropout F] [--side] [--hand top|side] [--width W] [--height H] [--kb DIR]"
         " [--noise-at-1m MM] [--depth-step MM] [--projector-baseline MM] [--disparity-step PX]"
         " [--grazing-dropout DEG] [--dark-dropout LEVEL] [--flying-pixels MM] [--intrinsics-error PCT]\n";
  std::exit(2);
}

double number(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value) || value < 0) {
    usage(flag + " needs a number at least 0, not '" + text + "'");
  }
  return value;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--direction") {
      const std::string v = value();
      if (v == "best") {
        a.direction = -1;
      } else {
        a.direction = static_cast<int>(number(flag, v.c_str()));
        if (v.size() != 1 || a.direction > 7) usage("--direction needs 0..7 or best, not '" + v + "'");
      }
    } else if (flag == "--seed") {
      a.capture.seed = static_cast<std::uint64_t>(number(flag, value()));
    } else if (flag == "--noise-mm") {
      a.capture.depth_noise = 1e-3 * number(flag, value());
    } else if (flag == "--dropout") {
      a.capture.dropout = number(flag, value());
      if (a.capture.dropout >= 1) usage("--dropout needs a fraction below 1");
    } else if (flag == "--noise-at-1m") {
      a.capture.noise_at_1m = 1e-3 * number(flag, value());
    } else if (flag == "--depth-step") {
      a.capture.depth_step = 1e-3 * number(flag, value());
    } else if (flag == "--disparity-step") {
      a.capture.disparity_step = number(flag, value());
    } else if (flag == "--projector-baseline") {
      a.capture.projector_baseline = 1e-3 * number(flag, value());
    } else if (flag == "--grazing-dropout") {
      const double degrees = number(flag, value());
      if (degrees > 90) usage("--grazing-dropout needs 0 to 90 degrees");
      a.capture.grazing_dropout = apo::geometry::radians(degrees);
    } else if (flag == "--dark-dropout") {
      a.capture.dark_dropout = number(flag, value());
      if (a.capture.dark_dropout > 255) usage("--dark-dropout needs a grey level 0 to 255");
    } else if (flag == "--flying-pixels") {
      a.capture.flying_pixels = 1e-3 * number(flag, value());
    } else if (flag == "--intrinsics-error") {
      a.capture.intrinsics_error = 1e-2 * number(flag, value());
      if (a.capture.intrinsics_error >= 1) usage("--intrinsics-error needs a percentage below 100");
    } else if (flag == "--side") {
      a.side = true;
    } else if (flag == "--hand") {
      const std::string v = value();
      if (v != "top" && v != "side") usage("--hand needs top or side, not '" + v + "'");
      a.capture.side_hand = v == "side";
    } else if (flag == "--width") {
      a.width = static_cast<int>(number(flag, value()));
    } else if (flag == "--height") {
      a.height = static_cast<int>(number(flag, value()));
    } else if (flag == "--kb") {
      a.kb = value();
    } else if (!flag.empty() && flag[0] == '-') {
      usage("unknown flag " + flag);
    } else if (positional == 0) {
      a.demonstration = flag, ++positional;
    } else if (positional == 1) {
      a.out = flag, ++positional;
    } else {
      usage("one demonstration and one output folder");
    }
  }
  if (positional != 2) usage("one demonstration and one output folder");
  if (a.width < 16 || a.height < 12) usage("the image needs at least 16 x 12 pixels");
  if (a.capture.disparity_step > 0 && a.capture.projector_baseline <= 0)
    usage("--disparity-step needs --projector-baseline");
  if (a.capture.disparity_step > 0 && a.capture.depth_step > 0)
    usage("--disparity-step and --depth-step are two quantisations: give one");
  a.capture.hand_from_right = a.capture.seed % 2 == 1;
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const Arguments arguments = parse(argc, argv);
  try {
    const apo::pipeline::Model model = apo::pipeline::Model::load(arguments.kb);
    const apo::planning::Demonstration demonstration =
        apo::planning::load_demonstration(arguments.demonstration, model.kb(), model.cache());
    const std::vector<std::vector<zb::Object>> scenes = zb::scenes_of(demonstration);
    const zb::Placement placement = zb::placement_of(scenes, arguments.side);
    const double out = placement.out, up = placement.up;
    const auto camera_at = [&](int direction) {
      return zb::camera_around(placement.p_WG, direction, arguments.width, arguments.height, out, up);
    };
    // The worst-seen part's fraction from each direction.
    const auto worst_seen = [&](const zb::Camera& camera) {
      double worst = 1;
      for (std::size_t k = 1; k < scenes.size(); ++k)
        worst = std::min(worst, zb::visible_fraction(camera, scenes[k], scenes[k].size() - 1));
      return worst;
    };
    int direction = arguments.direction;
    if (direction < 0) {
      double best = -1;
      for (int d = 0; d < 8; ++d) {
        const double seen = worst_seen(camera_at(d));
        if (seen > best) best = seen, direction = d;
      }
    }
    const zb::Camera camera = camera_at(direction);
    fs::create_directories(arguments.out);
    zb::write_capture(arguments.out, demonstration.name, camera, scenes, arguments.capture,
                      demonstration.warehouse_file, demonstration.observation_files.front());
    std::printf("direction %d, %.3f m out, %.3f m up, hand from %s\n", direction, out, up,
                arguments.capture.side_hand ? (arguments.capture.hand_from_right ? "the right" : "the left")
                                            : "above");
    for (std::size_t k = 1; k < scenes.size(); ++k) {
      std::printf("task %zu: %s, %.0f%% of its projected pixels seen\n", k, scenes[k].back().name.c_str(),
                  100 * zb::visible_fraction(camera, scenes[k], scenes[k].size() - 1));
    }
  } catch (const apo::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
