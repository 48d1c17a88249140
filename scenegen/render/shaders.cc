#include "scenegen/render/shaders.h"

namespace lineseg::scenegen::shaders {

const char* const kSceneVertex = R"GLSL(#version 450 core
layout(location = 0) in vec3 in_point_in_cam;    // projection input (double-precision
                                                 // transform done on the CPU)
layout(location = 1) in vec3 in_point_in_world;  // shading input
layout(location = 2) in vec3 in_normal_in_world; // front-side normal of the face
layout(location = 3) in vec2 in_uv;              // texture coordinates, metres
layout(location = 4) in uint in_object_id;
layout(location = 5) in uint in_material;

uniform mat4 u_clip_from_cam;

out vec3 v_point_in_world;
out vec3 v_normal_in_world;
out vec2 v_uv;
flat out uint v_object_id;
flat out uint v_material;

void main() {
  gl_Position = u_clip_from_cam * vec4(in_point_in_cam, 1.0);
  v_point_in_world = in_point_in_world;
  v_normal_in_world = in_normal_in_world;
  v_uv = in_uv;
  v_object_id = in_object_id;
  v_material = in_material;
}
)GLSL";

// Compiled per SceneVariant (shaders.h): SUN 1 adds the sun and its shadow map, so the
// common sunless frame does not pay for the sun's code; KIND selects the texture and
// GLOSSY 0 drops the specular lobe (llvmpipe runs both sides of a branch over a SIMD batch
// more often than not).
const char* const kSceneFragment = R"GLSL(
struct Material {
  vec4 albedo_kind;          // rgb albedo, texture kind (0 flat, 1 tiles, 2 wood grain)
  vec4 grout_noise;          // rgb grout albedo, noise amplitude
  vec4 tile_grout_gloss_shin;// tile size m, grout width m, gloss, shininess
  vec4 emission;             // rgb emitted radiance, unused
};
layout(std430, binding = 0) readonly buffer Materials { Material materials[]; };
// Point lights as plain uniform arrays: the loop index is the same in every SIMD lane, so
// llvmpipe loads them once per batch (an SSBO would be gathered lane by lane).
uniform vec4 u_light_position_falloff[MAX_LIGHTS];  // xyz metres, w = 1 / falloff^2 (1/m^2)
uniform vec4 u_light_radiance[MAX_LIGHTS];          // rgb = colour * intensity

uniform int u_num_lights;
uniform vec3 u_camera_in_world;
uniform vec3 u_ambient;
uniform vec3 u_sun_direction;    // unit, the direction sunlight travels
uniform vec3 u_sun_radiance;     // colour * intensity
uniform float u_sun_texel_m;      // shadow-map texel size, metres
uniform float u_sun_depth_bias;  // in shadow-map depth units [0, 1]
layout(binding = 0) uniform sampler2DShadow u_shadow_map;

in vec3 v_point_in_world;
in vec3 v_normal_in_world;
in vec2 v_uv;
flat in uint v_object_id;
flat in uint v_material;

layout(location = 0) out vec4 out_radiance;
layout(location = 1) out uint out_object_id;

// Integer hash of a 2D lattice point to [0, 1): deterministic on every implementation
// (integer arithmetic only).
float Hash(ivec2 p, uint salt) {
  uint h = uint(p.x) * 0x8da6b343u ^ uint(p.y) * 0xd8163841u ^ salt * 0xcb1ab31fu;
  h ^= h >> 16; h *= 0x7feb352du;
  h ^= h >> 15; h *= 0x846ca68bu;
  h ^= h >> 16;
  return float(h >> 8) * (1.0 / 16777216.0);
}

// Value noise in [0, 1): bilinear interpolation of lattice hashes with a smoothstep fade.
float ValueNoise(vec2 x, uint salt) {
  vec2 c = floor(x);
  vec2 f = x - c;
  f = f * f * (3.0 - 2.0 * f);
  ivec2 i = ivec2(c);
  float a = Hash(i, salt), b = Hash(i + ivec2(1, 0), salt);
  float d = Hash(i + ivec2(0, 1), salt), e = Hash(i + ivec2(1, 1), salt);
  return mix(mix(a, b, f.x), mix(d, e, f.x), f.y);
}

// Two octaves (cells of 20 cm and 5 cm), centred on 0, in [-1, 1).
float PaintNoise(vec2 uv) {
  return 2.0 * (0.6 * ValueNoise(uv * 5.0, 1u) + 0.4 * ValueNoise(uv * 20.0, 2u)) - 1.0;
}

// Box-filtered coverage of grout lines of half width g (tile units) around the integer
// lattice lines of t, over the pixel footprint fwidth(t), so thin grout fades to its
// average instead of aliasing at a distance.
float GroutCoverage(vec2 t, float g) {
  vec2 fw = max(fwidth(t), vec2(1e-6));
  vec2 d = abs(t - round(t));               // distance to the nearest lattice line
  vec2 c = clamp((g - d) / fw + 0.5, 0.0, 1.0);
  // Average coverage of a grout line when the footprint spans many tiles.
  vec2 mean = vec2(min(2.0 * g, 1.0));
  vec2 far_blend = clamp(fw - 0.5, 0.0, 1.0);
  c = mix(c, mean, far_blend);
  return max(c.x, c.y);
}

vec3 Albedo(Material m, vec2 uv) {
  vec3 albedo = m.albedo_kind.rgb;
  float noise_amplitude = m.grout_noise.w;
#if KIND == 1  // tiles
  float tile = m.tile_grout_gloss_shin.x;
  float grout = m.tile_grout_gloss_shin.y;
  vec2 t = uv / tile;
  // Each tile gets its own slight shade; the noise amplitude scales it.
  float shade = 2.0 * Hash(ivec2(floor(t)), 7u) - 1.0;
  vec3 tile_albedo = albedo * (1.0 + noise_amplitude * (0.5 * shade + 0.5 * PaintNoise(uv)));
  albedo = mix(tile_albedo, m.grout_noise.rgb, GroutCoverage(t, 0.5 * grout / tile));
#elif KIND == 2  // wood grain: wavy streaks running along v
  float warp = 0.8 * sin(uv.y * 2.1 + uv.x * 3.0) + 2.5 * ValueNoise(vec2(uv.x * 6.0, uv.y * 0.7), 3u);
  float rings = 0.5 + 0.5 * sin(uv.x * 55.0 + warp * 3.0);
  float streak = pow(rings, 3.0);
  float fine = ValueNoise(vec2(uv.x * 160.0, uv.y * 2.0), 4u);
  albedo *= 0.78 + 0.22 * (1.0 - streak) + 0.08 * (fine - 0.5);
  albedo *= 1.0 + noise_amplitude * PaintNoise(uv);
#else  // flat paint
  albedo *= 1.0 + noise_amplitude * PaintNoise(uv);
#endif
  return clamp(albedo, 0.0, 1.0);
}

// Normalized Blinn-Phong lobe: gloss * (s + 8) / 8 * (n.h)^s * (n.l). The (s + 8) / 8 factor
// keeps the reflected energy about constant as the lobe tightens, so a tight highlight on a
// glossy floor is correspondingly brighter (the mirror image of the lamp).
// `lobe_scale` = gloss * (s + 8) / 8 (0 for matte: no branch, the product is 0), n_dot_l
// already clamped at 0.
float Specular(float lobe_scale, float s, vec3 n, vec3 l, vec3 to_eye, float n_dot_l) {
  vec3 h = normalize(l + to_eye);
  return lobe_scale * pow(max(dot(n, h), 0.0), s) * n_dot_l;
}

// Sun shadow lookup: hard shadows (no PCF blending), the point is lit only when it is
// nearer the sun than the stored depth at all four texels around it (textureGather of
// comparisons, then the minimum). The four-texel test closes the light leak that a
// single nearest-texel comparison has where a caster touches a receiver (the wall just
// under the ceiling): one of the four caster depths is always at least as near the sun
// as the caster at the point itself. Acne: the four stored depths of the receiver's own
// plane differ from the receiver's depth by up to sqrt(2) texel * tan(theta) (theta =
// angle between normal and sun); moving the lookup point off the surface along its normal
// by delta makes it delta / cos(theta) nearer the sun, which clears that when
// delta > 1.42 texel * sin(theta). We use delta = texel * (1.5 sin(theta) + 0.15) plus a
// tiny constant depth bias for float rounding; shadow edges move outwards by about one
// texel.
uniform mat4 u_sun_clip_from_world;

void main() {
  Material m = materials[v_material];
  vec3 p = v_point_in_world;
  vec3 to_eye = normalize(u_camera_in_world - p);
  vec3 n = normalize(v_normal_in_world);
  // Back faces are culled, so n faces the camera; the flip only guards faces seen exactly
  // edge-on, whose rounding may put the eye a hair behind the plane.
  if (dot(n, to_eye) < 0.0) n = -n;
  vec3 albedo = Albedo(m, v_uv);

  float shininess = m.tile_grout_gloss_shin.w;
  float lobe_scale = m.tile_grout_gloss_shin.z * (shininess + 8.0) / 8.0;

  vec3 radiance = u_ambient * albedo + m.emission.rgb;
  for (int k = 0; k < u_num_lights; ++k) {
    // Attenuation 1 / (1 + d^2 / falloff^2), with 1 / falloff^2 precomputed (.w).
    vec3 d = u_light_position_falloff[k].xyz - p;
    float d2 = max(dot(d, d), 1e-12);
    vec3 l = d * inversesqrt(d2);
    float n_dot_l = max(dot(n, l), 0.0);
    vec3 incoming = u_light_radiance[k].rgb * (n_dot_l / (1.0 + d2 * u_light_position_falloff[k].w));
#if GLOSSY
    radiance += incoming * (albedo + Specular(lobe_scale, shininess, n, l, to_eye, 1.0));
#else
    radiance += incoming * albedo;
#endif
  }
#if SUN
  {
    vec3 l = -u_sun_direction;
    float n_dot_l = max(dot(n, l), 0.0);
    if (n_dot_l > 0.0) {
      float sin_theta = sqrt(max(0.0, 1.0 - n_dot_l * n_dot_l));
      float delta = u_sun_texel_m * (1.5 * sin_theta + 0.15);
      vec4 c = u_sun_clip_from_world * vec4(p + delta * n, 1.0);
      vec3 coord = 0.5 * (c.xyz / c.w) + 0.5;
      float visible = 1.0;
      if (all(greaterThanEqual(coord, vec3(0.0))) && all(lessThanEqual(coord, vec3(1.0)))) {
        vec4 lit = textureGather(u_shadow_map, coord.xy, coord.z - u_sun_depth_bias);
        visible = min(min(lit.x, lit.y), min(lit.z, lit.w));
      }
#if GLOSSY
      radiance += visible * u_sun_radiance *
                  (albedo * n_dot_l + Specular(lobe_scale, shininess, n, l, to_eye, n_dot_l));
#else
      radiance += visible * u_sun_radiance * (albedo * n_dot_l);
#endif
    }
  }
#endif
  out_radiance = vec4(radiance, 1.0);
  out_object_id = v_object_id;
}
)GLSL";

std::string SceneFragmentHeader(const SceneVariant& variant) {
  return "#version 450 core\n#define SUN " + std::to_string(variant.sun ? 1 : 0) +
         "\n#define KIND " + std::to_string(variant.kind) + "\n#define GLOSSY " +
         std::to_string(variant.glossy ? 1 : 0) + "\n#define MAX_LIGHTS " +
         std::to_string(kMaxLights) + "\n";
}

const char* const kShadowVertex = R"GLSL(#version 450 core
layout(location = 1) in vec3 in_point_in_world;
uniform mat4 u_sun_clip_from_world;
void main() { gl_Position = u_sun_clip_from_world * vec4(in_point_in_world, 1.0); }
)GLSL";

const char* const kShadowFragment = R"GLSL(#version 450 core
void main() {}
)GLSL";

}  // namespace lineseg::scenegen::shaders
