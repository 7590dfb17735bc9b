// The 3DGS point-cloud layout held as stored in the file: pre-activation values (opacity logit,
// log scales, raw w-first quaternions) and SH in the file's channel-major order. The activated
// view (covariance, opacity in [0, 1], SH coefficient-major) is the ParticleSet (ply_convert.h).
#pragma once
#include <cstddef>
#include <vector>

namespace gsph::io {

// One field per property group of the standard layout
// `x y z [nx ny nz] f_dc_0..2 f_rest_0..M-1 opacity scale_0..2 rot_0..3`, M = 3((D+1)^2 - 1).
struct GaussianCloud {
  int sh_degree = 0;  // 0..3, from M
  bool has_normals = false;
  std::vector<float> position;       // [n][3] x, y, z (scene units)
  std::vector<float> normal;         // [n][3] nx, ny, nz; empty unless has_normals (3DGS writes zeros)
  std::vector<float> sh_dc;          // [n][3] f_dc_0..2: degree-0 coefficient of R, G, B
  // [n][M] f_rest_0..M-1, channel-major: R of coefficients 1..K-1, then G, then B (K = (D+1)^2).
  std::vector<float> sh_rest;
  std::vector<float> opacity_logit;  // [n] opacity before the sigmoid
  std::vector<float> log_scale;      // [n][3] natural log of the standard deviation along each axis
  std::vector<float> rotation_wxyz;  // [n][4] rot_0..3 = w, x, y, z, not normalised

  std::size_t size() const { return opacity_logit.size(); }
  int rest_per_gaussian() const { return 3 * ((sh_degree + 1) * (sh_degree + 1) - 1); }
  // Resizes every field for n Gaussians (values unspecified where new).
  void resize(std::size_t n);
};

enum class PlyFormat { binary_little_endian, binary_big_endian, ascii };

}  // namespace gsph::io
