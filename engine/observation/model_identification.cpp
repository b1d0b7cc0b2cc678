#include "engine/observation/model_identification.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <future>
#include <limits>
#include <thread>

namespace apo::observation {

double free_space_violation(const ModelSurface& model, const Eigen::Isometry3d& X_WB, const Camera& camera,
                            const RangeImage& after, double tolerance_m) {
  const auto& samples = model.samples_B();
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / 1500);
  const Eigen::Vector3d p_WC = camera.X_WC.translation();
  int seen = 0, violated = 0;
  for (std::size_t s = 0; s < samples.size(); s += stride) {
    // Only samples facing the camera can be seen.
    const Eigen::Vector3d p_W = X_WB * samples[s];
    if ((X_WB.linear() * model.sample_normals_B()[s]).dot(p_WC - p_W) <= 0.0) continue;
    const Eigen::Vector3d uvz = project(camera, p_W);
    if (uvz.z() <= 0.0) continue;
    const int u = static_cast<int>(std::lround(uvz.x())), v = static_cast<int>(std::lround(uvz.y()));
    if (u < 0 || v < 0 || u >= after.width || v >= after.height) continue;
    // The nearest return around the pixel (a one-pixel margin absorbs the rounding at silhouettes).
    float nearest = std::numeric_limits<float>::infinity();
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int nu = u + du, nv = v + dv;
        if (nu < 0 || nv < 0 || nu >= after.width || nv >= after.height) continue;
        const float depth = after.at(nu, nv);
        if (depth > 0.0f && std::isfinite(depth)) nearest = std::min(nearest, depth);
      }
    }
    if (!std::isfinite(nearest)) continue;
    // The camera saw farther than the model's surface: it looked through where the model would be.
    ++seen;
    if (nearest > uvz.z() + tolerance_m) ++violated;
  }
  return seen > 0 ? static_cast<double>(violated) / seen : 1.0;
}

Identification identify(std::span<const ModelSurface> models, const std::vector<Eigen::Vector3d>& points_W,
                        const std::vector<PlanarRegion>& regions, const Camera& camera,
                        const RangeImage& after, const IdentificationOptions& options,
                        const Silhouette* silhouette) {
  Identification result;
  if (models.empty()) return result;
  const double tolerance = std::max(4.0 * options.fit.depth_noise_m, 0.005);
  double best_score = -1e18;
  PoseFitOptions without_nlopt = options.fit;
  without_nlopt.nlopt_refine = false;
  const auto score_of = [&](const CandidateScore& candidate) {
    return candidate.fit.inlier_fraction - options.violation_weight * candidate.violation -
           options.cost_weight * candidate.fit.cost;
  };
  // Fit each candidate, then score its fit: the candidates are independent, so the threads take them
  // one at a time and each fit lands in the candidate's own slot.
  const auto fit_candidate = [&](std::size_t i) {
    CandidateScore candidate;
    candidate.model = models[i].name();
    candidate.fit =
        fit_pose(models[i], points_W, regions, camera.X_WC.translation(), without_nlopt, silhouette);
    if (candidate.fit.hypotheses > 0) {
      candidate.violation = free_space_violation(models[i], candidate.fit.X_WB, camera, after, tolerance);
      candidate.score = score_of(candidate);
    } else {
      candidate.violation = 1.0;
    }
    return candidate;
  };
  result.candidates.resize(models.size());
  // The threads take the candidates with the most initial estimates first, so that the last ones
  // taken are short and the threads finish together.
  std::vector<std::size_t> order(models.size());
  std::vector<int> estimates(models.size());
  for (std::size_t i = 0; i < models.size(); ++i) {
    order[i] = i;
    estimates[i] = initial_pose_count(models[i], regions);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return estimates[a] > estimates[b]; });
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k = next++; k < models.size(); k = next++) {
      result.candidates[order[k]] = fit_candidate(order[k]);
    }
  };
  const int cores =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  const std::size_t helpers = std::min<std::size_t>(std::max(cores, 1) - 1, models.size() - 1);
  std::vector<std::future<void>> others;
  for (std::size_t t = 0; t < helpers; ++t) others.push_back(std::async(std::launch::async, work));
  work();
  for (std::future<void>& other : others) other.get();

  // The best in the order of the models given (the first of equal scores), whatever thread fitted it.
  for (std::size_t i = 0; i < models.size(); ++i) {
    const CandidateScore& candidate = result.candidates[i];
    if (candidate.fit.hypotheses > 0 && candidate.score > best_score) {
      best_score = candidate.score;
      result.best = static_cast<int>(i);
    }
  }
  // Only the best candidate's pose gets the NLopt refinement.
  if (result.best >= 0 && options.fit.nlopt_refine) {
    CandidateScore& best = result.candidates[result.best];
    CandidateScore refined = best;
    refined.fit = refine_pose(models[result.best], points_W, best.fit.X_WB, camera.X_WC.translation(),
                              options.fit, silhouette);
    refined.fit.hypotheses = best.fit.hypotheses;
    refined.fit.set_aside = best.fit.set_aside;
    if (options.fit.supported) {
      refined.fit.supported =
          options.fit.supported(models[result.best], refined.fit.X_WB, &refined.fit.support);
    }
    refined.violation = free_space_violation(models[result.best], refined.fit.X_WB, camera, after, tolerance);
    refined.score = score_of(refined);
    // A refinement that leaves the support it had is not kept: the part rests.
    if (refined.fit.cost <= best.fit.cost && (refined.fit.supported || !best.fit.supported)) best = refined;
  }
  // The best must also fit well enough on its own.
  if (result.best >= 0) {
    const CandidateScore& best = result.candidates[result.best];
    const bool good =
        best.fit.inlier_fraction >= options.min_inlier_fraction && best.violation <= options.max_violation;
    result.status = good ? Identification::Status::kIdentified : Identification::Status::kNoFit;
  } else {
    result.status = Identification::Status::kNoFit;
  }
  return result;
}

}  // namespace apo::observation
