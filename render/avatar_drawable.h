// The GPU side of an avatar: per mesh, vertex buffers of its "wedges" (a vertex paired with
// one of its texture coordinates; a vertex on a UV seam has several), its material, the paint
// of its painted regions and its baked occlusion. Positions and normals stream in each frame from an evaluated AvatarFrame.
// Works in any current OpenGL 3.3 core context: offscreen or an editor viewport.
#pragma once

#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render/region_paint.h"
#include "runtime/geometry/aabb.h"
#include "render/shaders.h"
#include "runtime/core/result.h"

class QOpenGLFunctions_3_3_Core;
class QOpenGLShaderProgram;
class QOpenGLTexture;

namespace avatara::model {
struct Avatar;
struct AvatarFrame;
struct Material;
struct MeshInstance;
}  // namespace avatara::model

namespace avatara::render {

struct Camera;

class AvatarDrawable {
 public:
  AvatarDrawable();
  ~AvatarDrawable();
  AvatarDrawable(const AvatarDrawable&) = delete;
  AvatarDrawable& operator=(const AvatarDrawable&) = delete;

  // The context must be current; resources belong to it until release().
  Status create(QOpenGLFunctions_3_3_Core& gl, const model::Avatar& avatar);
  bool created() const { return gl_ != nullptr; }
  // Nothing happens before create().
  void update(const model::AvatarFrame& frame);
  // The box around the positions last given to update(); empty before the first.
  const geometry::Aabb& bounds() const { return bounds_; }
  Status draw(const Camera& camera, float aspect);
  // The mesh's edges in one flat colour, over what draw() left (the editor's wireframe).
  Status drawWireframe(const Camera& camera, float aspect, const glm::vec4& colour);
  // Colours laid over a mesh's vertices (one per vertex; alpha 0 leaves a vertex alone), e.g.
  // a muscle's influence or a region's weights; an empty span takes the overlay off.
  void setOverlay(std::size_t mesh, std::span<const glm::vec4> colours);
  void release();

 private:
  struct MaterialGroup {
    const model::Material* material = nullptr;
    std::uint32_t firstIndex = 0;
    std::uint32_t indexCount = 0;
    QOpenGLTexture* texture = nullptr;
    bool cutout = false;  // the texture has transparent texels: drawn with the discarding shader
    // Its shaders once made, without and with per-vertex paint (programs_ owns them): a draw
    // looks nothing up.
    QOpenGLShaderProgram* programs[2] = {nullptr, nullptr};
  };
  struct GpuMesh {
    std::vector<std::uint32_t> wedgeVertex;  // vertex of each wedge
    std::vector<glm::vec3> staging;          // positions then normals, gathered per wedge
    std::vector<glm::vec4> regionPaint;      // per vertex: the painted regions, under any overlay
    FragmentPaint pixelPaint;                // the painted regions weighed per pixel instead
    std::string paintCode;                   // paintShader's GLSL of them
    bool vertexPaint = false;                // some vertex is painted (a region's or an overlay's)
    unsigned vao = 0, positionBuffer = 0, normalBuffer = 0, uvBuffer = 0, exposureBuffer = 0, paintBuffer = 0, indexBuffer = 0;
    unsigned restBuffer = 0, restNormalBuffer = 0;
    std::vector<MaterialGroup> groups;
  };

  Status drawWith(const Camera& camera, float aspect, const glm::vec4& flat);
  Status createMesh(const model::Avatar& avatar, const model::MeshInstance& instance, GpuMesh& gpu);
  void bakeOcclusion(const model::Avatar& avatar);
  struct Texture {
    const model::Material* material = nullptr;
    std::unique_ptr<QOpenGLTexture> texture;
    bool cutout = false;
  };
  const Texture* textureFor(const model::Material& material, std::string& problem);
  void setCamera(QOpenGLShaderProgram& program, const Camera& camera, float aspect, const glm::vec4& flat);
  // The shader for a group of a mesh, made on first use.
  Result<QOpenGLShaderProgram*> programFor(const GpuMesh& mesh, MaterialGroup& group);

  QOpenGLFunctions_3_3_Core* gl_ = nullptr;
  // By variant and paint code: meshes alike (no painted regions, no texture) share one.
  std::map<std::pair<shaders::FragmentVariant, std::string>, std::unique_ptr<QOpenGLShaderProgram>> programs_;
  std::vector<GpuMesh> meshes_;
  geometry::Aabb bounds_;
  std::vector<Texture> textures_;
};

}  // namespace avatara::render
