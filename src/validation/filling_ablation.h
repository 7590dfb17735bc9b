// The filling_ablation validation case (the paper's Fig. 2): the same scene initialised four ways
// (no filling: the trained surface Gaussians as they are; paper: the paper's rule with its code's
// random 40 % surface subsampling; solid; solid + relaxation), compared by the initial SPH density
// and by the early-frame jitter of a free fall (gravity on, no boundary, dt = 1e-3 s). Runs on the
// sphere, torus and box test shapes and on the shipped donut scene; writes CSVs and a slice
// picture per variant.
#pragma once
#include <string>
#include <vector>

#include "core/particle_set.h"
#include "validation/case_result.h"
#include "validation/initial_density.h"

namespace gsph::validation {

struct AblationVariantResult {
  std::string scene;
  std::string variant;
  std::size_t particles = 0;
  std::size_t seeded = 0;
  DensityStatistics all;   // every particle
  DensityStatistics bulk;  // particles at least h from every input surface Gaussian
  std::vector<double> jitter_m_s;  // per frame: RMS |v_i - v_com| (empty if not simulated)
  double jitter_mean_m_s = 0;      // mean over the frames
};

struct AblationScene {
  std::string name;
  ParticleSet surface;      // prepared surface Gaussians
  double particle_radius_m = 0;
};

struct AblationOptions {
  int frames = 20;                        // the first 20 frames (docs/validation.md#filling_ablation)
  double frame_interval_s = 1.0 / 60.0;   // a 60 fps video frame (17 steps of the paper's dt)
  bool simulate = true;
};

// The four variants of one scene; writes CSV/PNG into report_dir when it is not empty.
std::vector<AblationVariantResult> run_ablation_scene(const AblationScene& scene,
                                                      const AblationOptions& options,
                                                      const std::string& report_dir);

CaseResult run_filling_ablation(const CaseOptions& options);
// The relaxed solid fill of the three test shapes against the rest density.
CaseResult run_filling_relaxation(const CaseOptions& options);

}  // namespace gsph::validation
