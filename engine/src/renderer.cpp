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

void Renderer::record(VkCommandBuffer cmd, uint32_t frame_index, const FrameAttachments& target, const Scene& scene,
                      const Camera& camera, const RenderOptions& options) {
  if (frame_index >= frames_.size()) throw std::out_of_range("engine::Renderer::record: frame slot out of range");
  const bool darken = options.style == RenderStyle::depth_darkening;
  const bool back_to_front = options.style == RenderStyle::back_to_front;
  const bool multisampled = info_.samples != VK_SAMPLE_COUNT_1_BIT;
  if (darken && !multisampled && !target.depth_image)
    throw std::invalid_argument("engine::Renderer::record: depth-darkening without MSAA needs FrameAttachments::depth_image");
  if (darken) check_depth_darkening_settings(options.depth_darkening);  // before anything is recorded
  FrameData& frame = frames_[frame_index];
  const float aspect = float(target.extent.width) / float(std::max(target.extent.height, 1u));
  const DeviceInfo& device = context_.device_info();

  // --- per-frame uniforms ---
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

  // --- grid, line and point vertices, in that order in one buffer ---
  const std::vector<LineVertex> grid =
      scene.grid.visible ? make_grid_lines(scene.grid, camera, float(target.extent.height)) : std::vector<LineVertex>{};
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

  // --- the pass ---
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

  const VkViewport viewport{0.0f, 0.0f, float(target.extent.width), float(target.extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, target.extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);

  const Texture* bound_texture = nullptr;
  auto push_descriptors = [&](VkPipelineLayout layout, const Texture* texture) {
    const Texture* t = texture ? texture : white_.get();
    VkDescriptorBufferInfo ub{frame.uniforms.handle(), 0, sizeof(FrameUniforms)};
    VkDescriptorImageInfo img{t->sampler(), t->view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet writes[2]{};
    writes[0] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 0, 0, 1,
                 VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &ub, nullptr};
    writes[1] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 1, 0, 1,
                 VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &img, nullptr, nullptr};
    context_.cmd_push_descriptor_set(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 2, writes);
    bound_texture = t;
  };
  const Pipeline* bound_pipeline = nullptr;
  auto bind = [&](const Pipeline& p) {
    if (bound_pipeline == &p) return;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.handle());
    bound_pipeline = &p;
    // All pipeline layouts are identical, so the pushed set stays valid across binds.
    if (!bound_texture) push_descriptors(p.layout(), nullptr);
  };
  const glm::mat4 view_proj = u.view_proj;
  auto object_constants = [&](const DrawItem& item, const glm::vec4& colour) {
    ObjectConstants oc;
    oc.model_view_proj = view_proj * item.model;
    oc.colour = colour;
    const glm::mat4 inverse_model = glm::inverse(item.model);
    const glm::vec3 eye = camera.orthographic ? glm::vec3(inverse_model * glm::vec4(-camera.forward(), 0.0f))
                                              : glm::vec3(inverse_model * glm::vec4(camera.eye(), 1.0f));
    const glm::mat3 n = glm::transpose(glm::mat3(inverse_model));
    for (int c = 0; c < 3; ++c) oc.normal[c] = glm::vec4(n[c], eye[c]);
    return oc;
  };

  const float line_width = device.wide_lines ? std::clamp(scene.line_width, 1.0f, device.max_line_width) : 1.0f;
  const VkDeviceSize zero_offset = 0;

  auto draw_fill = [&](const DrawItem& item) {
    const Pipeline& p = item.texture ? pipeline(mesh_textured_, MeshTextured) : pipeline(mesh_, MeshFill);
    bind(p);
    const Texture* wanted = item.texture ? item.texture : white_.get();
    if (wanted != bound_texture) push_descriptors(p.layout(), item.texture);
    const ObjectConstants oc = object_constants(item, item.colour);
    vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(oc), &oc);
    const VkBuffer vb = item.mesh->vertex_buffer();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero_offset);
    vkCmdBindIndexBuffer(cmd, item.mesh->index_buffer(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, item.mesh->index_count(), 1, 0, 0, 0);
  };
  // Wireframe overlay: the mesh's own edge list where it has one (no triangulation
  // diagonals), else its triangles in line polygon mode.
  auto draw_wire = [&](const DrawItem& item) {
    const bool edges = item.mesh->edge_index_count() > 0;
    if (!edges && !device.fill_mode_non_solid) return;
    const Pipeline& p = edges ? pipeline(wire_edges_, WireEdges) : pipeline(wire_triangles_, WireTriangles);
    bind(p);
    if (device.wide_lines) vkCmdSetLineWidth(cmd, std::min(line_width, 1.5f));
    const ObjectConstants oc = object_constants(item, item.wireframe_colour);
    vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(oc), &oc);
    const VkBuffer vb = item.mesh->vertex_buffer();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero_offset);
    if (edges) {
      vkCmdBindIndexBuffer(cmd, item.mesh->edge_buffer(), 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cmd, item.mesh->edge_index_count(), 1, 0, 0, 0);
    } else {
      vkCmdBindIndexBuffer(cmd, item.mesh->index_buffer(), 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cmd, item.mesh->index_count(), 1, 0, 0, 0);
    }
  };
  auto draw_depth_reset = [&](const DrawItem& item) {
    const Pipeline& p = pipeline(depth_reset_, DepthReset);
    bind(p);
    const ObjectConstants oc = object_constants(item, item.colour);
    vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(oc), &oc);
    const VkBuffer vb = item.mesh->vertex_buffer();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero_offset);
    vkCmdBindIndexBuffer(cmd, item.mesh->index_buffer(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, item.mesh->index_count(), 1, 0, 0, 0);
  };

  const uint32_t grid_count = uint32_t(grid.size());
  auto bind_line_vertices = [&] {
    const VkBuffer vb = frame.lines.handle();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero_offset);
  };
  auto draw_grid = [&] {
    if (grid.empty()) return;
    bind_line_vertices();
    bind(pipeline(lines_, Lines));
    if (device.wide_lines) vkCmdSetLineWidth(cmd, 1.0f);
    vkCmdDraw(cmd, grid_count, 1, 0, 0);
  };
  auto draw_lines_and_points = [&](bool on_top) {
    if (line_count == 0 && scene.points.empty()) return;
    bind_line_vertices();
    if (line_count > 0) {
      bind(on_top ? pipeline(lines_on_top_, LinesOnTop) : pipeline(lines_, Lines));
      if (device.wide_lines) vkCmdSetLineWidth(cmd, line_width);
      vkCmdDraw(cmd, uint32_t(line_count), 1, grid_count, 0);
    }
    if (!scene.points.empty()) {
      bind(on_top ? pipeline(points_on_top_, PointsOnTop) : pipeline(points_, Points));
      vkCmdDraw(cmd, uint32_t(scene.points.size()), 1, uint32_t(grid_count + line_count), 0);
    }
  };

  if (back_to_front) {
    // Painter's order over whole elements. Before an element is drawn, the depth under it is
    // reset to the far plane by drawing the element itself at depth 1 (viewport depth range
    // [1, 1], compare ALWAYS, no colour): its own triangles then depth-test only against each
    // other, and win over everything drawn before. Chosen over
    //  - clearing depth between elements: a full clear per element costs a whole-frame
    //    memory pass each on a CPU device, and a rectangle clear needs a conservative
    //    screen box (unbounded for parts crossing the eye plane) and clears more than needed;
    //  - a depth-range slice per element: free, but divides depth precision by the element
    //    count, which brings back z-fighting inside detailed parts.
    // It costs one depth-only draw per element (no shading, no colour traffic), touches only
    // the samples the element covers (the same as its fill, bit-identical positions: depth_only.vert), and keeps
    // full precision. The ground is the farthest layer: grid first, under everything.
    draw_grid();
    const VkViewport far_plane_viewport{0.0f, 0.0f, float(target.extent.width), float(target.extent.height), 1.0f, 1.0f};
    bool first = true;
    for (const ElementDepth& element : elements_back_to_front(scene, camera)) {
      if (!first) {
        vkCmdSetViewport(cmd, 0, 1, &far_plane_viewport);
        for (std::size_t i : element.items) draw_depth_reset(scene.items[i]);
        vkCmdSetViewport(cmd, 0, 1, &viewport);
      }
      first = false;
      for (std::size_t i : element.items) draw_fill(scene.items[i]);
      for (std::size_t i : element.items)
        if (scene.items[i].wireframe) draw_wire(scene.items[i]);
    }
    // No depth relates elements any more, so overlays go over all of them.
    draw_lines_and_points(true);
  } else {
    bool any_wire = false;
    for (const DrawItem& item : scene.items) {
      if (!drawable(item)) continue;
      draw_fill(item);
      any_wire = any_wire || item.wireframe;
    }
    if (any_wire)
      for (const DrawItem& item : scene.items)
        if (item.wireframe && drawable(item)) draw_wire(item);
    // Ground grid after the opaque geometry: blended, hidden behind objects.
    draw_grid();
    draw_lines_and_points(scene.lines_on_top);
  }

  vkCmdEndRendering(cmd);

  if (darken)
    darkening_->record(cmd, frame_index, multisampled ? VK_NULL_HANDLE : target.depth_image,
                       multisampled ? VK_NULL_HANDLE : target.depth, target.resolve ? target.resolve : target.colour,
                       camera, scene.bounds(), options.depth_darkening);
}

}  // namespace engine
