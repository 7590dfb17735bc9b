// The Gaussian front end of `gsph run`: a trained 3DGS scene becomes the fluid (particle i is
// Gaussian i): read the .ply, prepare (cull, turn, normalise), fill (solid by default), optionally
// relax, and give every particle the case's initial velocity.
#pragma once
#include <string>

#include "core/particle_set.h"
#include "core/settings_fields.h"
#include "gaussian/filling.h"
#include "gaussian/initial_relaxation.h"
#include "gaussian/prepare.h"

namespace gsph::sim {

struct SceneSettings {
  std::string ply;  // 3DGS .ply; relative paths are relative to the case file; "" = no scene
  gaussian::PrepareSettings prepare;
  gaussian::FillingSettings filling;
  gaussian::RelaxationSettings relaxation;
  Vec3 initial_velocity_m_s = Vec3::Zero();
};

template <class V>
void visit_fields(V& v, SceneSettings& s) {
  v.text("ply", s.ply, "3DGS .ply (relative to the case file); empty: fluid_blocks instead");
  v.section("prepare", s.prepare);
  v.section("filling", s.filling);
  v.section("relaxation", s.relaxation);
  v.vec3("initial_velocity_m_s", s.initial_velocity_m_s, Range::any(), "m/s");
}

struct SceneReport {
  std::string ply_path;
  std::size_t gaussians_in_file = 0;
  gaussian::PrepareReport prepared;
  gaussian::FillReport filled;
  gaussian::RelaxationReport relaxed;
};

struct FluidSettings;

// The fluid of a scene case. `case_file` resolves a relative scene.ply.
ParticleSet scene_fluid(const SceneSettings& scene, const FluidSettings& fluid,
                        const std::string& case_file, SceneReport* report = nullptr);

// "scene.ply" resolved against the case file's directory (absolute paths stay as they are).
std::string resolve_scene_path(const std::string& ply, const std::string& case_file);

}  // namespace gsph::sim
