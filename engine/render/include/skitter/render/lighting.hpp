#pragma once
// The light types of the thesis's model (section 1.3): ambient (a scene colour), directional,
// point and spot, with attenuation 1 / (kc + kl*d + kq*d^2) and the spot factor max(-R.L, 0)^p.
// A point or spot light may have a finite range r: its attenuation is then windowed by
// clamp(1 - (d/r)^4, 0, 1)^2 (the window glTF's KHR_lights_punctual recommends), which reaches 0 at
// d = r smoothly, and the renderer leaves the light out of every instance its range cannot reach
// (on a CPU device each light costs every pixel it is evaluated for).
// The shaders compute, per pixel (Phong) or per vertex (Gouraud, MaterialDesc::shading), with
// diffuse colour D and ambient A:
//   K = D*A + D * sum_i C_i * max(N.L_i, 0) + Ks * sum_i C_i * max(N.H_i, 0)^shininess  (N.L_i > 0)
// where the sun's C_0 (the first directional light) is scaled per pixel by the fraction of it that
// the shadow map lets through.

#include <limits>

#include <glm/vec3.hpp>

namespace skitter::render {

struct Attenuation {
  float constant = 1.0f;   // kc
  float linear = 0.0f;     // kl, per metre
  float quadratic = 0.0f;  // kq, per square metre
};

struct DirectionalLight {
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // the way the light travels; normalised when added
  glm::vec3 color{1.0f};                   // C0
};

// Metres past which a light adds nothing (> 0); infinite: no window, the attenuation alone.
constexpr float kUnlimitedRange = std::numeric_limits<float>::infinity();

struct PointLight {
  glm::vec3 position{0.0f};
  glm::vec3 color{1.0f};
  Attenuation attenuation{};
  float range = kUnlimitedRange;
};

struct SpotLight {
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // R, the spot's axis; normalised when added
  glm::vec3 color{1.0f};
  float exponent = 8.0f;  // p >= 0; larger is tighter
  Attenuation attenuation{};
  float range = kUnlimitedRange;
};

// Linear distance fog on the distance d from the eye: the colour is kept fully up to `start`,
// mixed towards `color` and fully fog colour from `end` on: f = clamp((end - d)/(end - start)).
struct Fog {
  bool enabled = false;
  glm::vec3 color{0.7f};
  float start = 10.0f;
  float end = 50.0f;  // > start
};

// The sun's shadow: the scene's first directional light casts shadows of the instances whose
// material casts (MaterialDesc::casts_shadows) onto everything. The shadow map (1024 x 1024) covers
// the casters' bounds that lie in view, up to `distance` from the eye, snapped to whole texels so
// that edges stay put as the camera moves; edges are filtered (PCF over 3 x 3 texels).
struct Shadows {
  bool enabled = true;
  float distance = 60.0f;  // metres from the eye past which nothing receives a shadow; > 0
};

}  // namespace skitter::render
