#include "render/shaders.h"

namespace avatara::render::shaders {

const char* const kAvatarVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in float aExposure;
layout(location = 4) in vec4 aPaint;
layout(location = 5) in vec3 aRest;        // the rest position and normal: painted regions
layout(location = 6) in vec3 aRestNormal;  // are weighed on them, per pixel

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vViewPosition;
out vec3 vViewNormal;
out vec2 vUv;
centroid out float vExposure;
centroid out vec4 vPaint;
out vec3 vRest;
out vec3 vRestNormal;

void main() {
  vRest = aRest;
  vRestNormal = aRestNormal;
  vExposure = aExposure;
  // Paint is given in sRGB and blended in linear light; converted here, once per vertex.
  vPaint = vec4(pow(clamp(aPaint.rgb, 0.0, 1.0), vec3(2.2)), aPaint.a);
  vec4 viewPosition = uView * vec4(aPosition, 1.0);
  vViewPosition = viewPosition.xyz;
  vViewNormal = mat3(uView) * aNormal;   // the view has no scale: its rotation is its normal matrix
  vUv = aUv;
  gl_Position = uProjection * viewPosition;
}
)";

// Lights are given in view space, so the face is always lit the same way whichever preset
// frames it: key from the upper left in front, fill from the right, rim from behind above.
namespace {
const char* const kAvatarFragment = R"(
in vec3 vViewPosition;
in vec3 vViewNormal;
in vec2 vUv;
centroid in float vExposure;
in vec3 vRest;
in vec3 vRestNormal;
centroid in vec4 vPaint;

uniform vec3 uAlbedo;  // the material's diffuse colour in linear light
uniform vec3 uSpecular;
uniform float uShininess;
uniform float uWrap;
uniform float uOcclusion;
uniform sampler2D uTexture;
uniform mat3 uGrade;  // the material's colour grade of its texture, in sRGB (identity: none)
uniform vec4 uFlat;  // alpha > 0: one flat colour (wireframes), no lighting

// Helpers of the painted regions' code (render/region_paint.h, paintShader), which follows.
float boxDistance(vec3 p, vec3 a, vec3 b) {
  vec3 outside = max(max(a - p, p - b), vec3(0.0));
  vec3 lo = a - p, hi = p - b;
  return length(outside) + min(0.0, max(max(max(lo.x, hi.x), max(lo.y, hi.y)), max(lo.z, hi.z)));
}

// PAINT_REGIONS

out vec4 fragColor;

float wrapped(vec3 n, vec3 l) { return max((dot(n, l) + uWrap) / (1.0 + uWrap), 0.0); }

vec3 light(vec3 n, vec3 v, vec3 l, vec3 color, vec3 albedo) {
  vec3 h = normalize(l + v);
  float spec = pow(max(dot(n, h), 0.0), uShininess) * (uShininess + 8.0) / 25.0;
  spec *= step(0.0, dot(n, l));
  return color * (albedo * wrapped(n, l) + uSpecular * 0.25 * spec);
}

void main() {
  if (uFlat.a > 0.0) {
    fragColor = uFlat;
    return;
  }
  vec3 n = normalize(vViewNormal);
  // The mesh is seen from both sides (the inside of the lips); light the side facing us.
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(-vViewPosition);

  vec3 albedo = uAlbedo;
#ifdef TEXTURED
  {
    vec4 texel = texture(uTexture, vUv);
#ifdef CUTOUT
    // Transparent texels (the cornea over the iris) show only the key light's glint.
    if (texel.a < 0.5) {
      vec3 h = normalize(normalize(vec3(-0.45, 0.55, 0.70)) + v);
      float glint = pow(max(dot(n, h), 0.0), 400.0);
      if (glint < 0.25) discard;
      fragColor = vec4(vec3(1.0), 1.0);
      return;
    }
#endif
    albedo = texel.rgb;  // an sRGB texture: sampled in linear light
    albedo = pow(clamp(uGrade * pow(albedo, vec3(1.0 / 2.2)), 0.0, 1.0), vec3(2.2));
  }
#endif
  albedo = paintRegions(albedo);
  // Regions painted per vertex (vertex lists, painted weights) and the editor's overlays.
  // Clamped: at the silhouette of a triangle, multisampling evaluates attributes a little
  // outside it, where a steep paint gradient would overshoot.
#ifdef VERTEX_PAINT
  albedo = mix(albedo, clamp(vPaint.rgb, 0.0, 1.0), clamp(vPaint.a, 0.0, 1.0));
#endif

  vec3 color = vec3(0.0);
  color += light(n, v, normalize(vec3(-0.45, 0.55, 0.70)), vec3(1.00, 0.95, 0.88) * 1.05, albedo);
  color += light(n, v, normalize(vec3(0.70, 0.10, 0.55)), vec3(0.70, 0.78, 0.95) * 0.40, albedo);
  float grazing = 1.0 - max(dot(n, v), 0.0);
  float rim = grazing * grazing * grazing * max(dot(n, normalize(vec3(0.0, 0.6, -0.8))) + 0.6, 0.0);
  color += vec3(0.9, 0.9, 1.0) * 0.25 * rim * albedo;
  // Hemisphere ambient: sky above, warm ground bounce below.
  float up = 0.5 + 0.5 * n.y;
  color += albedo * mix(vec3(0.10, 0.08, 0.07), vec3(0.16, 0.17, 0.20), up);

  // Baked occlusion: open skin keeps its light, skin hidden at rest (inside the mouth) goes dark.
  color *= mix(1.0, mix(0.06, 1.0, smoothstep(0.02, 0.7, vExposure)), uOcclusion);

  fragColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
}
)";
}  // namespace

// The fragment shader has variants, so that each mesh pays only for what it shows: under
// llvmpipe every interpolated attribute costs each triangle its setup (and each pixel its
// interpolation), whether a pixel uses it or not, and the linker drops those a variant never
// reads. A shader that may discard cannot have its depth tested before it runs, and under
// llvmpipe that early test is most of what keeps hidden surfaces cheap; so only materials
// whose texture has transparent texels get the CUTOUT variant, drawn after everything opaque.
std::string avatarFragment(const FragmentVariant& variant, const std::string& paintRegions) {
  std::string source = kAvatarFragment;
  const std::string mark = "// PAINT_REGIONS\n";
  source.replace(source.find(mark), mark.size(), paintRegions);
  std::string defines;
  if (variant.cutout) defines += "#define CUTOUT\n";
  if (variant.textured) defines += "#define TEXTURED\n";
  if (variant.vertexPaint) defines += "#define VERTEX_PAINT\n";
  return "#version 330 core\n" + defines + source;
}

const char* const kFullScreenVertex = R"(#version 330 core
out vec2 vUv;
void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1));  // (0,0) (4,0) (0,4)
  vUv = corner * 0.5;
  gl_Position = vec4(corner - 1.0, 0.0, 1.0);
}
)";

// Written for llvmpipe as much as for a GPU: llvmpipe shades blocks of pixels in SIMD lanes and
// runs every branch and loop under a mask, so work cannot be skipped where there is no edge
// (and a discard makes a pass cost twice over). So this is the short form of the method, the
// same few taps for every pixel and no search along the edge: the luma gradient from four
// bilinear taps between the pixel and its diagonal neighbours gives the edge's direction, the
// picture is averaged along it, and the wider average is kept only where it stays within the
// neighbourhood's luma (else it crossed onto another surface and the narrow one is used).
const char* const kPostAntialiasFragment = R"(#version 330 core
in vec2 vUv;
out vec4 fragColor;
uniform sampler2D uPicture;  // bilinear, clamped to its edge
uniform vec2 uTexel;         // 1 / size

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
vec3 at(vec2 uv) { return textureLod(uPicture, uv, 0.0).rgb; }

void main() {
  vec3 centre = texelFetch(uPicture, ivec2(gl_FragCoord.xy), 0).rgb;
  // Each tap averages the pixel with three neighbours toward one corner.
  float nw = luma(at(vUv + vec2(-0.5, 0.5) * uTexel)), ne = luma(at(vUv + vec2(0.5, 0.5) * uTexel));
  float sw = luma(at(vUv + vec2(-0.5, -0.5) * uTexel)), se = luma(at(vUv + vec2(0.5, -0.5) * uTexel));
  float m = luma(centre);
  float lo = min(m, min(min(nw, ne), min(sw, se))), hi = max(m, max(max(nw, ne), max(sw, se)));

  // Along the edge: perpendicular to the luma gradient, scaled so its shorter component is one
  // pixel (a gently sloped edge is averaged far along itself), at most 8 pixels.
  vec2 along = vec2((sw + se) - (nw + ne), (nw + sw) - (ne + se));
  float reduce = max(0.25 * (nw + ne + sw + se) * 0.125, 1.0 / 128.0);
  along = clamp(along / (min(abs(along.x), abs(along.y)) + reduce), vec2(-8.0), vec2(8.0)) * uTexel;

  vec3 narrow = 0.5 * (at(vUv - along / 6.0) + at(vUv + along / 6.0));
  vec3 wide = 0.5 * narrow + 0.25 * (at(vUv - along * 0.5) + at(vUv + along * 0.5));
  float w = luma(wide);
  fragColor = vec4(w < lo || w > hi ? narrow : wide, 1.0);
}
)";

}  // namespace avatara::render::shaders
