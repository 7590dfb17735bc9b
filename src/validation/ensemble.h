// Noise ensembles of the validation cases: member 0 is each case as written; member k > 0 starts
// every fluid particle moved by a uniform random 1e-9 of the spacing (seed k), a change no user
// could call a bug, so that the members' spread measures each metric's run-to-run noise
// (docs/validation.md#noise-bands).
#pragma once
#include <vector>

#include "core/particle_set.h"
#include "sim/case_settings.h"

namespace gsph::validation {

// The member the cases run now (0 unless `gsph validate --ensemble` set another).
unsigned ensemble_member();
// Sets it for the cases run after this call, on this process.
void set_ensemble_member(unsigned member);

// Runs the cases of its scope as another member, and restores the previous one.
class ScopedEnsembleMember {
 public:
  explicit ScopedEnsembleMember(unsigned member) : previous_(ensemble_member()) {
    set_ensemble_member(member);
  }
  ~ScopedEnsembleMember() { set_ensemble_member(previous_); }
  ScopedEnsembleMember(const ScopedEnsembleMember&) = delete;
  ScopedEnsembleMember& operator=(const ScopedEnsembleMember&) = delete;

 private:
  unsigned previous_;
};

// Moves each coordinate by a uniform random value in [-1e-9, 1e-9] spacing, seeded by the member;
// member 0 leaves the positions as they are.
void perturb_for_ensemble(std::vector<Vec3>& positions_m, double spacing_m, unsigned member);

// A metric's noise band from its values over the case and its members: 3 sample standard
// deviations (docs/validation.md#noise-bands); NaN for fewer than two finite values.
double noise_band_from_members(const std::vector<double>& values);

// sim::make_fluid_blocks(settings) perturbed for the current member: what the cases simulate.
ParticleSet ensemble_start(const sim::CaseSettings& settings);

}  // namespace gsph::validation
