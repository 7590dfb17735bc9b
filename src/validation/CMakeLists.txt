# The validation cases: setup + metrics + limits, shared by the GoogleTest suites and `gsph validate`.
add_library(gsph_validation
  case_result.cpp
  wall_rest_height.cpp
  thin_sheet.cpp
  known_failure_pins.cpp
  ensemble.cpp
  error_model.cpp
  baseline.cpp
  baseline_file.cpp
  case_ensemble.cpp
  comparison_statistics.cpp
  refinement.cpp
  refinement_covariance.cpp
  refinement_dam_break.cpp
  refinement_hydrostatic.cpp
  refinement_viscous.cpp
  registry.cpp
  kernel_moments.cpp
  small_dam_break.cpp
  case_files.cpp
  hydrostatic.cpp
  dam_break.cpp
  free_fall.cpp
  momentum.cpp
  convergence.cpp
  stopping_rule.cpp
  density_solve_capture.cpp
  implicit_pressure.cpp
  filling_shapes.cpp
  filling_solid.cpp
  initial_density.cpp
  density_slice_image.cpp
  filling_ablation.cpp
  covariance_lattice.cpp
  covariance_shear.cpp
  covariance_rotation.cpp
  covariance_stretch.cpp
  covariance_dynamic.cpp
  covariance_models.cpp
  fidelity_sphere.cpp
  shear_mode_lattice_rate.cpp
  viscous_shear_wave.cpp
)
target_link_libraries(gsph_validation
  PUBLIC gsph_sph gsph_io gsph_gaussian gsph_reference gsph_sim gsph_render gsph_output)
# The shipped scenes, for the cases that run on the real donut scene.
target_compile_definitions(gsph_validation PRIVATE GSPH_SCENES_DIR="${GSPH_SOURCE_DIR}/cases/scenes")
# The shipped case files (cases/*.json) that the fluid validation cases run.
target_compile_definitions(gsph_validation PRIVATE GSPH_CASES_DIR="${GSPH_SOURCE_DIR}/cases"
                           GSPH_VALIDATION_DATA_DIR="${GSPH_SOURCE_DIR}/validation/data")
