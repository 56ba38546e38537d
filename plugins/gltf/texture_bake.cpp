#include "plugins/gltf/texture_bake.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <stb_image.h>
#include <stb_image_write.h>

#include "plugins/gltf/srgb.h"
#include "runtime/model/avatar.h"
#include "runtime/model/colour_grade.h"

namespace avatara::gltf {

namespace {

std::string encodePng(const std::vector<unsigned char>& pixels, int width, int height, int channels) {
  std::string bytes;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
  };
  if (!stbi_write_png_to_func(append, &bytes, width, height, channels, pixels.data(), width * channels)) return {};
  return bytes;
}

struct Paint {
  const model::Region* region;
  glm::vec3 colour;  // linear
  bool perVertex;    // known at vertices only (listed or painted vertices, or no shapes kept)
};

// The mesh's painted regions, in the order the description lists them.
std::vector<Paint> paintsOf(const model::Avatar& avatar, const model::MeshInstance& mesh) {
  std::vector<Paint> paints;
  for (const model::Part& part : avatar.parts)
    for (const std::string& id : part.render.paintedRegions) {
      const model::Region* region = avatar.findRegion(id);
      const model::Material* material = region ? avatar.findMaterial(region->material) : nullptr;
      if (region && material && region->mesh == mesh.id)
        paints.push_back({region, linearFromSrgb(material->diffuse), region->definition.perVertex() || region->definition.include.empty()});
    }
  return paints;
}

// The mesh's own colour, linear.
glm::vec3 baseColourOf(const model::Avatar& avatar, const model::MeshInstance& mesh) {
  const model::Material* base = avatar.findMaterial(mesh.material);
  return linearFromSrgb(base ? base->diffuse : glm::vec3(0.8f));
}

// Whether a region defined by shapes can reach into a ball: some include group none of whose
// shapes is farther than the ball's radius plus its falloff. The shapes' distances grow at most
// as fast as the distance from the point (an ellipsoid's is scaled by its smallest radius for
// that), so this never misses a texel the region paints.
bool mayReach(const model::RegionDefinition& definition, const glm::vec3& centre, float radius) {
  for (const model::RegionGroup& group : definition.include) {
    bool reaches = !group.shapes.empty();
    for (const model::RegionShape& shape : group.shapes) {
      using Kind = model::RegionShape::Kind;
      if (shape.kind == Kind::Facing || shape.kind == Kind::Vertices || shape.kind == Kind::Painted) continue;
      if (shape.distance(centre) > radius + shape.falloff) {
        reaches = false;
        break;
      }
    }
    if (reaches) return true;
  }
  return false;
}

}  // namespace

std::optional<std::string> bakePaintTexture(const model::Avatar& avatar, const model::MeshInstance& instance, int size) {
  const geometry::Mesh& mesh = instance.mesh;
  if (!mesh.hasUvs()) return std::nullopt;
  const std::vector<Paint> paints = paintsOf(avatar, instance);
  if (paints.empty()) return std::nullopt;
  const glm::vec3 baseColour = baseColourOf(avatar, instance);

  std::vector<glm::vec3> texels(std::size_t(size) * std::size_t(size), baseColour);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    // Most of a body is unpainted, and already has the base colour.
    const glm::vec3 centre = (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) / 3.0f;
    const float radius = std::max({glm::distance(centre, mesh.positions[tri[0]]), glm::distance(centre, mesh.positions[tri[1]]),
                                   glm::distance(centre, mesh.positions[tri[2]])});
    const bool painted = std::any_of(paints.begin(), paints.end(), [&](const Paint& paint) {
      if (paint.perVertex) return paint.region->contains(tri[0]) || paint.region->contains(tri[1]) || paint.region->contains(tri[2]);
      return mayReach(paint.region->definition, centre, radius);
    });
    if (!painted) continue;
    glm::vec2 uv[3];
    for (int c = 0; c < 3; ++c) uv[c] = mesh.cornerUvs[3 * t + std::size_t(c)] * float(size);
    // Texel centres inside the triangle, in texel space (x = u·size, y = v·size from the bottom).
    const glm::vec2 lo = glm::floor(glm::min(uv[0], glm::min(uv[1], uv[2])));
    const glm::vec2 hi = glm::ceil(glm::max(uv[0], glm::max(uv[1], uv[2])));
    const float area = (uv[1].x - uv[0].x) * (uv[2].y - uv[0].y) - (uv[2].x - uv[0].x) * (uv[1].y - uv[0].y);
    if (std::fabs(area) < 1e-12f) continue;
    for (int y = std::max(0, int(lo.y)); y < std::min(size, int(hi.y) + 1); ++y)
      for (int x = std::max(0, int(lo.x)); x < std::min(size, int(hi.x) + 1); ++x) {
        const glm::vec2 q(float(x) + 0.5f, float(y) + 0.5f);
        const float b1 = ((q.x - uv[0].x) * (uv[2].y - uv[0].y) - (uv[2].x - uv[0].x) * (q.y - uv[0].y)) / area;
        const float b2 = ((uv[1].x - uv[0].x) * (q.y - uv[0].y) - (q.x - uv[0].x) * (uv[1].y - uv[0].y)) / area;
        const float b0 = 1.0f - b1 - b2;
        // A little past the edges, so that texels the rasteriser's rule would leave out between
        // two triangles are painted too.
        constexpr float kEdge = -0.02f;
        if (b0 < kEdge || b1 < kEdge || b2 < kEdge) continue;
        const glm::vec3 p = b0 * mesh.positions[tri[0]] + b1 * mesh.positions[tri[1]] + b2 * mesh.positions[tri[2]];
        const glm::vec3 n = glm::normalize(b0 * mesh.normals[tri[0]] + b1 * mesh.normals[tri[1]] + b2 * mesh.normals[tri[2]]);
        glm::vec3 colour = baseColour;
        for (const Paint& paint : paints) {
          const float w = paint.perVertex ? b0 * paint.region->weightOf(tri[0]) + b1 * paint.region->weightOf(tri[1]) +
                                                b2 * paint.region->weightOf(tri[2])
                                          : paint.region->definition.weight(p, n, tri[0]);
          colour = glm::mix(colour, paint.colour, std::clamp(w, 0.0f, 1.0f));
        }
        texels[std::size_t(size - 1 - y) * std::size_t(size) + std::size_t(x)] = colour;
      }
  }
  std::vector<unsigned char> pixels(texels.size() * 3);
  for (std::size_t i = 0; i < texels.size(); ++i)
    for (int c = 0; c < 3; ++c) pixels[3 * i + std::size_t(c)] = (unsigned char)std::lround(255.0f * srgbFromLinear(texels[i][c]));
  std::string png = encodePng(pixels, size, size, 3);
  if (png.empty()) return std::nullopt;
  return png;
}

std::vector<glm::vec3> paintVertexColours(const model::Avatar& avatar, const model::MeshInstance& mesh) {
  const std::vector<Paint> paints = paintsOf(avatar, mesh);
  if (paints.empty()) return {};
  std::vector<glm::vec3> colours(mesh.mesh.vertexCount(), baseColourOf(avatar, mesh));
  for (const Paint& paint : paints)
    for (std::size_t i = 0; i < paint.region->vertices.size(); ++i) {
      glm::vec3& c = colours[paint.region->vertices[i]];
      c = glm::mix(c, paint.colour, paint.region->weights[i]);
    }
  return colours;
}

Result<PreparedTexture> prepareTexture(std::string_view encoded, float hueDegrees, float saturation) {
  int width = 0, height = 0, channels = 0;
  unsigned char* decoded = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(encoded.data()), int(encoded.size()),
                                                 &width, &height, &channels, 4);
  if (!decoded) return Error{std::string("cannot decode the texture: ") + stbi_failure_reason()};
  std::vector<unsigned char> pixels(decoded, decoded + std::size_t(width) * std::size_t(height) * 4);
  stbi_image_free(decoded);
  const glm::mat3 grade = model::colourGrade(hueDegrees, saturation);
  PreparedTexture prepared;
  for (std::size_t i = 0; i < pixels.size(); i += 4) {
    // The renderer's cut-out test: alpha under one half.
    if (pixels[i + 3] < 128) prepared.cutout = true;
    const glm::vec3 rgb = grade * (glm::vec3(pixels[i], pixels[i + 1], pixels[i + 2]) / 255.0f);
    for (int c = 0; c < 3; ++c) pixels[i + std::size_t(c)] = (unsigned char)std::lround(255.0f * std::clamp(rgb[c], 0.0f, 1.0f));
  }
  prepared.png = encodePng(pixels, width, height, 4);
  if (prepared.png.empty()) return Error{"cannot encode the graded texture"};
  return prepared;
}

}  // namespace avatara::gltf
