#include "engine/renderer.hpp"

#include "depth_darkening.hpp"
#include "engine/grid.hpp"
#include "engine/mesh.hpp"
#include "vk_check.hpp"

#include <shaders/depth_only_frag.h>
#include <shaders/depth_only_vert.h>
#include <shaders/flat_frag.h>
#include <shaders/line_vert.h>
#include <shaders/mesh_frag.h>
#include <shaders/mesh_vert.h>
#include <shaders/point_frag.h>
#include <shaders/wire_vert.h>

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace engine {
namespace {

/// std140 mirror of `Frame` in shaders/frame.glsl.
struct FrameUniforms {
  glm::mat4 view_proj;
  glm::vec4 eye;
  glm::vec4 forward;
  glm::vec4 light_dir;
  glm::vec4 light_colour;
  glm::vec4 sky_colour;
  glm::vec4 ground_colour;
  glm::vec4 params;
};

/// Mirror of `Object` in shaders/object.glsl: exactly the 128 bytes every device guarantees.
struct ObjectConstants {
  glm::mat4 model_view_proj;
  glm::vec4 colour;
  glm::vec4 normal[3];
};
static_assert(sizeof(ObjectConstants) == 128);

// Fraction of the eye distance that edges and lines are pulled forward (see pull_towards_eye).
constexpr float line_pull = 0.002f;

enum Kind { MeshFill, MeshTextured, WireEdges, WireTriangles, Lines, LinesOnTop, Points, PointsOnTop, DepthReset };

template <std::size_t N>
std::span<const uint32_t> spirv(const uint32_t (&code)[N]) {
  return {code, N};
}

}  // namespace

Renderer::Renderer(const Context& context, const RendererCreateInfo& info) : context_(context), info_(info) {
  if (info.frames_in_flight == 0) throw std::invalid_argument("engine::Renderer: frames_in_flight must be at least 1");
  VkDescriptorSetLayoutBinding bindings[2]{};
  bindings[0] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[1] = {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  // Push descriptors: no pools or per-frame set bookkeeping, textures switch per draw.
  li.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  li.bindingCount = 2;
  li.pBindings = bindings;
  VK_CHECK(vkCreateDescriptorSetLayout(context.device(), &li, nullptr, &set_layout_));
  try {
    VkPipelineCacheCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    VK_CHECK(vkCreatePipelineCache(context.device(), &ci, nullptr, &cache_));
    white_ = std::make_unique<Texture>(context, 1, 1, std::vector<uint8_t>{255, 255, 255, 255});
    for (uint32_t i = 0; i < info.frames_in_flight; ++i) {
      FrameData f;
      f.uniforms = Buffer(context, {.size = sizeof(FrameUniforms), .usage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, .host_visible = true});
      frames_.push_back(std::move(f));
    }
  } catch (...) {
    if (cache_) vkDestroyPipelineCache(context.device(), cache_, nullptr);
    vkDestroyDescriptorSetLayout(context.device(), set_layout_, nullptr);
    throw;
  }
}

Renderer::~Renderer() {
  darkening_.reset();
  vkDestroyPipelineCache(context_.device(), cache_, nullptr);
  vkDestroyDescriptorSetLayout(context_.device(), set_layout_, nullptr);
}

VkFormat Renderer::depth_format() const { return context_.depth_format(); }

const Pipeline& Renderer::pipeline(std::optional<Pipeline>& slot, int kind) {
  if (slot) return *slot;
  PipelineCreateInfo pi;
  pi.colour_format = info_.colour_format;
  pi.depth_format = context_.depth_format();
  pi.samples = info_.samples;
  pi.set_layouts = {set_layout_};

  const std::vector<VkVertexInputBindingDescription> mesh_binding{{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  const std::vector<VkVertexInputBindingDescription> line_binding{{0, sizeof(LineVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  const std::vector<VkVertexInputAttributeDescription> line_attributes{
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(LineVertex, position)},
      {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(LineVertex, colour)}};
  // Identical layouts everywhere keep the pushed descriptors valid across pipeline switches.
  pi.push_constants = {{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(ObjectConstants)}};

  switch (kind) {
    case MeshFill:
    case MeshTextured:
      pi.fragment_constants = {kind == MeshTextured ? 1u : 0u};
      pi.vertex_spirv = spirv(spirv_mesh_vert);
      pi.fragment_spirv = spirv(spirv_mesh_frag);
      pi.vertex_bindings = mesh_binding;
      pi.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                              {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                              {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, colour)},
                              {3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)}};
      break;
    case WireEdges:
    case WireTriangles:
      pi.vertex_spirv = spirv(spirv_wire_vert);
      pi.fragment_spirv = spirv(spirv_flat_frag);
      pi.vertex_bindings = mesh_binding;
      pi.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
      pi.depth_write = false;
      if (kind == WireEdges) pi.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
      else pi.polygon_mode = VK_POLYGON_MODE_LINE;
      break;
    case DepthReset:
      // Writes the far plane (the viewport's depth range is [1, 1] while it draws) under
      // every sample the element covers, whatever was there: see the back-to-front pass.
      pi.vertex_spirv = spirv(spirv_depth_only_vert);
      pi.fragment_spirv = spirv(spirv_depth_only_frag);
      pi.vertex_bindings = mesh_binding;
      pi.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
      pi.depth_compare = VK_COMPARE_OP_ALWAYS;
      pi.colour_write = false;
      break;
    case Lines:
    case LinesOnTop:
    case Points:
    case PointsOnTop:
      pi.vertex_spirv = spirv(spirv_line_vert);
      pi.fragment_spirv = (kind == Points || kind == PointsOnTop) ? spirv(spirv_point_frag) : spirv(spirv_flat_frag);
      pi.vertex_bindings = line_binding;
      pi.vertex_attributes = line_attributes;
      pi.topology = (kind == Lines || kind == LinesOnTop) ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST : VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
      pi.depth_write = false;
      pi.depth_test = (kind == Lines || kind == Points);
      pi.alpha_blend = true;
      break;
  }
  pi.dynamic_line_width = context_.device_info().wide_lines &&
                          (pi.topology == VK_PRIMITIVE_TOPOLOGY_LINE_LIST || pi.polygon_mode == VK_POLYGON_MODE_LINE);
  slot.emplace(context_, pi, cache_);
  return *slot;
}

// The draws of one pass, with what is bound: the pipeline, and the pushed
// descriptors (frame uniforms and a texture), rebound only when they change.
class Renderer::PassRecorder {
 public:
  PassRecorder(Renderer& renderer, VkCommandBuffer cmd, FrameData& frame, const Scene& scene, const Camera& camera,
               const glm::mat4& view_proj, VkExtent2D extent, uint32_t grid_vertices)
      : r_(renderer), device_(renderer.context_.device_info()), cmd_(cmd), frame_(frame), scene_(scene),
        camera_(camera), view_proj_(view_proj), extent_(extent),
        viewport_{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f},
        line_width_(device_.wide_lines ? std::clamp(scene.line_width, 1.0f, device_.max_line_width) : 1.0f),
        grid_count_(grid_vertices), line_count_(scene.lines.size() & ~std::size_t(1)) {}

  void set_viewport_and_scissor() {
    const VkRect2D scissor{{0, 0}, extent_};
    vkCmdSetViewport(cmd_, 0, 1, &viewport_);
    vkCmdSetScissor(cmd_, 0, 1, &scissor);
  }

  // Painter's order over whole elements. Before an element is drawn, the
  // depth under it is reset to the far plane by drawing the element itself at
  // depth 1 (viewport depth range [1, 1], compare ALWAYS, no colour): its own
  // triangles then depth-test only against each other, and win over
  // everything drawn before. It costs one depth-only draw per element (no
  // shading, no colour traffic), touches only the samples the element covers
  // (the same as its fill, bit-identical positions: depth_only.vert), and
  // keeps full depth precision (docs/performance.md has the alternatives
  // and why they lost). The ground is the farthest layer: grid first, under
  // everything.
  void draw_back_to_front() {
    draw_grid();
    const VkViewport far_plane_viewport{0.0f, 0.0f, float(extent_.width), float(extent_.height), 1.0f, 1.0f};
    bool first = true;
    for (const ElementDepth& element : elements_back_to_front(scene_, camera_)) {
      if (!first) {
        vkCmdSetViewport(cmd_, 0, 1, &far_plane_viewport);
        for (std::size_t i : element.items) draw_depth_reset(scene_.items[i]);
        vkCmdSetViewport(cmd_, 0, 1, &viewport_);
      }
      first = false;
      for (std::size_t i : element.items) draw_fill(scene_.items[i]);
      for (std::size_t i : element.items)
        if (scene_.items[i].wireframe) draw_wire(scene_.items[i]);
    }
    // No depth relates elements any more, so overlays go over all of them.
    draw_lines_and_points(true);
  }

  // Opaque fills, then their wireframes, then the blended grid (hidden
  // behind objects), lines and points.
  void draw_in_scene_order() {
    bool any_wire = false;
    for (const DrawItem& item : scene_.items) {
      if (!drawable(item)) continue;
      draw_fill(item);
      any_wire = any_wire || item.wireframe;
    }
    if (any_wire)
      for (const DrawItem& item : scene_.items)
        if (item.wireframe && drawable(item)) draw_wire(item);
    draw_grid();
    draw_lines_and_points(scene_.lines_on_top);
  }

 private:
  void push_descriptors(VkPipelineLayout layout, const Texture* texture) {
    const Texture* t = texture ? texture : r_.white_.get();
    VkDescriptorBufferInfo ub{frame_.uniforms.handle(), 0, sizeof(FrameUniforms)};
    VkDescriptorImageInfo img{t->sampler(), t->view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet writes[2]{};
    writes[0] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 0, 0, 1,
                 VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &ub, nullptr};
    writes[1] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 1, 0, 1,
                 VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &img, nullptr, nullptr};
    r_.context_.cmd_push_descriptor_set(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 2, writes);
    bound_texture_ = t;
  }

  void bind(const Pipeline& p) {
    if (bound_pipeline_ == &p) return;
    vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, p.handle());
    bound_pipeline_ = &p;
    // All pipeline layouts are identical, so the pushed set stays valid across binds.
    if (!bound_texture_) push_descriptors(p.layout(), nullptr);
  }

  // The item's transform, colour, and normal matrix with the eye in its own frame.
  void push_object_constants(const Pipeline& p, const DrawItem& item, const glm::vec4& colour) {
    ObjectConstants oc;
    oc.model_view_proj = view_proj_ * item.model;
    oc.colour = colour;
    const glm::mat4 inverse_model = glm::inverse(item.model);
    const glm::vec3 eye = camera_.orthographic ? glm::vec3(inverse_model * glm::vec4(-camera_.forward(), 0.0f))
                                               : glm::vec3(inverse_model * glm::vec4(camera_.eye(), 1.0f));
    const glm::mat3 n = glm::transpose(glm::mat3(inverse_model));
    for (int c = 0; c < 3; ++c) oc.normal[c] = glm::vec4(n[c], eye[c]);
    vkCmdPushConstants(cmd_, p.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(oc), &oc);
  }

  void draw_indexed(const DrawItem& item, VkBuffer indices, uint32_t index_count) {
    const VkBuffer vb = item.mesh->vertex_buffer();
    vkCmdBindVertexBuffers(cmd_, 0, 1, &vb, &kZeroOffset);
    vkCmdBindIndexBuffer(cmd_, indices, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd_, index_count, 1, 0, 0, 0);
  }

  void draw_fill(const DrawItem& item) {
    const Pipeline& p = item.texture ? r_.pipeline(r_.mesh_textured_, MeshTextured) : r_.pipeline(r_.mesh_, MeshFill);
    bind(p);
    const Texture* wanted = item.texture ? item.texture : r_.white_.get();
    if (wanted != bound_texture_) push_descriptors(p.layout(), item.texture);
    push_object_constants(p, item, item.colour);
    draw_indexed(item, item.mesh->index_buffer(), item.mesh->index_count());
  }

  // Wireframe overlay: the mesh's own edge list where it has one (no
  // triangulation diagonals), else its triangles in line polygon mode.
  void draw_wire(const DrawItem& item) {
    const bool edges = item.mesh->edge_index_count() > 0;
    if (!edges && !device_.fill_mode_non_solid) return;
    const Pipeline& p = edges ? r_.pipeline(r_.wire_edges_, WireEdges) : r_.pipeline(r_.wire_triangles_, WireTriangles);
    bind(p);
    if (device_.wide_lines) vkCmdSetLineWidth(cmd_, std::min(line_width_, 1.5f));
    push_object_constants(p, item, item.wireframe_colour);
    if (edges)
      draw_indexed(item, item.mesh->edge_buffer(), item.mesh->edge_index_count());
    else
      draw_indexed(item, item.mesh->index_buffer(), item.mesh->index_count());
  }

  void draw_depth_reset(const DrawItem& item) {
    const Pipeline& p = r_.pipeline(r_.depth_reset_, DepthReset);
    bind(p);
    push_object_constants(p, item, item.colour);
    draw_indexed(item, item.mesh->index_buffer(), item.mesh->index_count());
  }

  void bind_line_vertices() {
    const VkBuffer vb = frame_.lines.handle();
    vkCmdBindVertexBuffers(cmd_, 0, 1, &vb, &kZeroOffset);
  }

  void draw_grid() {
    if (grid_count_ == 0) return;
    bind_line_vertices();
    bind(r_.pipeline(r_.lines_, Lines));
    if (device_.wide_lines) vkCmdSetLineWidth(cmd_, 1.0f);
    vkCmdDraw(cmd_, grid_count_, 1, 0, 0);
  }

  void draw_lines_and_points(bool on_top) {
    if (line_count_ == 0 && scene_.points.empty()) return;
    bind_line_vertices();
    if (line_count_ > 0) {
      bind(on_top ? r_.pipeline(r_.lines_on_top_, LinesOnTop) : r_.pipeline(r_.lines_, Lines));
      if (device_.wide_lines) vkCmdSetLineWidth(cmd_, line_width_);
      vkCmdDraw(cmd_, uint32_t(line_count_), 1, grid_count_, 0);
    }
    if (!scene_.points.empty()) {
      bind(on_top ? r_.pipeline(r_.points_on_top_, PointsOnTop) : r_.pipeline(r_.points_, Points));
      vkCmdDraw(cmd_, uint32_t(scene_.points.size()), 1, uint32_t(grid_count_ + line_count_), 0);
    }
  }

  static constexpr VkDeviceSize kZeroOffset = 0;
  Renderer& r_;
  const DeviceInfo& device_;
  VkCommandBuffer cmd_;
  FrameData& frame_;
  const Scene& scene_;
  const Camera& camera_;
  const glm::mat4 view_proj_;
  const VkExtent2D extent_;
  const VkViewport viewport_;
  const float line_width_;
  const uint32_t grid_count_;  // line vertices: the grid's first, then the lines, then the points
  const std::size_t line_count_;
  const Texture* bound_texture_ = nullptr;
  const Pipeline* bound_pipeline_ = nullptr;
};

glm::mat4 Renderer::write_frame_uniforms(FrameData& frame, const Scene& scene, const Camera& camera, float aspect) {
  const DeviceInfo& device = context_.device_info();
  FrameUniforms u{};
  u.view_proj = camera.view_projection(aspect);
  u.eye = glm::vec4(camera.eye(), camera.orthographic ? 1.0f : 0.0f);
  u.forward = glm::vec4(camera.forward(), line_pull);
  u.light_dir = glm::vec4(glm::normalize(scene.lighting.direction_to_light), 0.0f);
  u.light_colour = glm::vec4(scene.lighting.light_colour, 1.0f);
  u.sky_colour = glm::vec4(scene.lighting.sky_colour, 1.0f);
  u.ground_colour = glm::vec4(scene.lighting.ground_colour, 1.0f);
  u.params = glm::vec4(camera.distance, std::clamp(scene.point_size, 1.0f, device.max_point_size), 0.0f, 0.0f);
  std::memcpy(frame.uniforms.mapped(), &u, sizeof(u));
  return u.view_proj;
}

uint32_t Renderer::write_line_vertices(FrameData& frame, const Scene& scene, const Camera& camera, uint32_t height) {
  const std::vector<LineVertex> grid =
      scene.grid.visible ? make_grid_lines(scene.grid, camera, float(height)) : std::vector<LineVertex>{};
  const std::size_t line_count = scene.lines.size() & ~std::size_t(1);
  const std::size_t vertex_count = grid.size() + line_count + scene.points.size();
  if (vertex_count > 0) {
    const VkDeviceSize bytes = vertex_count * sizeof(LineVertex);
    if (!frame.lines || frame.lines.size() < bytes)
      frame.lines = Buffer(context_, {.size = std::max<VkDeviceSize>(bytes * 3 / 2, 4096),
                                      .usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                      .host_visible = true});
    auto* dst = static_cast<LineVertex*>(frame.lines.mapped());
    dst = std::copy(grid.begin(), grid.end(), dst);
    dst = std::copy_n(scene.lines.data(), line_count, dst);
    std::copy(scene.points.begin(), scene.points.end(), dst);
  }
  return uint32_t(grid.size());
}

void Renderer::begin_rendering(VkCommandBuffer cmd, uint32_t frame_index, const FrameAttachments& target,
                               const Scene& scene, bool darken, bool multisampled) {
  VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colour.imageView = target.colour;
  colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colour.storeOp = target.resolve ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  colour.clearValue.color = {{scene.background.r, scene.background.g, scene.background.b, scene.background.a}};
  if (target.resolve) {
    colour.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    colour.resolveImageView = target.resolve;
    colour.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = target.depth;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  if (darken) {
    if (!darkening_)
      darkening_ = std::make_unique<DepthDarkeningPass>(context_, info_.colour_format, uint32_t(frames_.size()), cache_);
    // MSAA: sample 0 of each pixel, resolved in the pass (every device has that mode), is
    // as good as any for an effect that is blurred over many pixels anyway.
    if (const VkImageView resolve = darkening_->begin_frame(cmd, frame_index, target.extent, multisampled)) {
      depth.resolveMode = VK_RESOLVE_MODE_SAMPLE_ZERO_BIT;
      depth.resolveImageView = resolve;
      depth.resolveImageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    } else {
      depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    }
  }
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, target.extent};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &colour;
  ri.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &ri);
}

void Renderer::record(VkCommandBuffer cmd, uint32_t frame_index, const FrameAttachments& target, const Scene& scene,
                      const Camera& camera, const RenderOptions& options) {
  if (frame_index >= frames_.size()) throw std::out_of_range("engine::Renderer::record: frame slot out of range");
  const bool darken = options.style == RenderStyle::depth_darkening;
  const bool multisampled = info_.samples != VK_SAMPLE_COUNT_1_BIT;
  if (darken && !multisampled && !target.depth_image)
    throw std::invalid_argument("engine::Renderer::record: depth-darkening without MSAA needs FrameAttachments::depth_image");
  if (darken) check_depth_darkening_settings(options.depth_darkening);  // before anything is recorded
  FrameData& frame = frames_[frame_index];
  const float aspect = float(target.extent.width) / float(std::max(target.extent.height, 1u));

  const glm::mat4 view_proj = write_frame_uniforms(frame, scene, camera, aspect);
  const uint32_t grid_vertices = write_line_vertices(frame, scene, camera, target.extent.height);
  begin_rendering(cmd, frame_index, target, scene, darken, multisampled);
  PassRecorder pass(*this, cmd, frame, scene, camera, view_proj, target.extent, grid_vertices);
  pass.set_viewport_and_scissor();
  if (options.style == RenderStyle::back_to_front)
    pass.draw_back_to_front();
  else
    pass.draw_in_scene_order();
  vkCmdEndRendering(cmd);

  if (darken)
    darkening_->record(cmd, frame_index, multisampled ? VK_NULL_HANDLE : target.depth_image,
                       multisampled ? VK_NULL_HANDLE : target.depth, target.resolve ? target.resolve : target.colour,
                       camera, scene.bounds(), options.depth_darkening);
}

}  // namespace engine
