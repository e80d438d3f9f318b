// Frame time of the offscreen renderer (1280x720) against a bare baseline in the same run:
// one pipeline, one draw of the same vertex/index buffers into the same kind of attachments,
// nothing else. Both include submission and the wait for the GPU, so they measure real time.
// Arguments: triangle count, MSAA samples. BM_StyleOverStandard: the collage styles' cost.
#include <benchmark/benchmark.h>

#include <engine/engine.hpp>
#include <shaders/baseline_frag.h>
#include <shaders/baseline_vert.h>

#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

namespace {

constexpr uint32_t width = 1280, height = 720;

engine::Context& bench_context() {
  static engine::Context context({.enable_validation = false});  // measure what users get
  return context;
}

/// A UV sphere with about `triangles` triangles (2 * rings * segments).
const engine::GpuMesh& sphere_mesh(int64_t triangles) {
  static std::map<int64_t, std::unique_ptr<engine::GpuMesh>> cache;
  auto& slot = cache[triangles];
  if (!slot) {
    const auto rings = uint32_t(std::lround(std::sqrt(double(triangles) / 4.0)));
    const auto segments = uint32_t(std::lround(double(triangles) / (2.0 * rings)));
    slot = std::make_unique<engine::GpuMesh>(bench_context(), engine::make_sphere(glm::vec3(0, 1, 0), 1.0f, rings, segments));
  }
  return *slot;
}

engine::Camera framed_camera(const engine::Scene& scene) {
  engine::Camera camera;
  camera.set_preset(engine::ViewPreset::Iso);
  camera.frame(scene.bounds(), float(width) / float(height));
  return camera;
}

void BM_Renderer(benchmark::State& state) {
  engine::Context& ctx = bench_context();
  const engine::GpuMesh& mesh = sphere_mesh(state.range(0));
  engine::Scene scene;  // the default look: grid on, lit
  scene.items.push_back({.mesh = &mesh, .colour = {0.8f, 0.5f, 0.3f, 1.0f}});
  const engine::Camera camera = framed_camera(scene);
  engine::OffscreenTarget target(ctx, {.width = width, .height = height,
                                       .max_samples = VkSampleCountFlagBits(state.range(1))});
  target.render(scene, camera);  // builds pipelines
  for (auto _ : state) target.render(scene, camera);
  state.counters["triangles"] = double(mesh.triangle_count());
  state.counters["samples"] = double(target.samples());
}

/// The bare minimum: same attachments and buffers, one pipeline, one draw, submit, wait.
class Baseline {
 public:
  Baseline(engine::Context& ctx, VkSampleCountFlagBits samples) : ctx_(ctx), samples_(samples) {
    const VkExtent2D extent{width, height};
    colour_ = engine::GpuImage(ctx, {.extent = extent, .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    if (samples != VK_SAMPLE_COUNT_1_BIT)
      msaa_ = engine::GpuImage(ctx, {.extent = extent, .samples = samples, .transient = true});
    depth_ = engine::GpuImage(ctx, {.extent = extent, .format = ctx.depth_format(),
                                    .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, .samples = samples,
                                    .aspect = VK_IMAGE_ASPECT_DEPTH_BIT, .transient = true});
    engine::PipelineCreateInfo pi;
    pi.vertex_spirv = {spirv_baseline_vert, std::size(spirv_baseline_vert)};
    pi.fragment_spirv = {spirv_baseline_frag, std::size(spirv_baseline_frag)};
    pi.vertex_bindings = {{0, sizeof(engine::Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    pi.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(engine::Vertex, position)},
                            {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(engine::Vertex, normal)}};
    pi.depth_format = ctx.depth_format();
    pi.samples = samples;
    pi.push_constants = {{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)}};
    pipeline_ = engine::Pipeline(ctx, pi);
  }

  void draw(const engine::GpuMesh& mesh, const glm::mat4& mvp) {
    ctx_.immediate_submit([&](VkCommandBuffer cmd) {
      const VkPipelineStageFlags2 frag_tests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
      const engine::ImageTransition colour{.image = colour_.handle(),
                                           .new_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                           .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                           .src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                           .dst_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                           .dst_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
      engine::ImageTransition ms = colour;
      ms.image = msaa_ ? msaa_.handle() : colour_.handle();
      const engine::ImageTransition depth{.image = depth_.handle(), .aspect = VK_IMAGE_ASPECT_DEPTH_BIT,
                                          .new_layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                          .src_stage = frag_tests, .src_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                                          .dst_stage = frag_tests, .dst_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
      if (msaa_) engine::transition_images(cmd, {colour, ms, depth});
      else engine::transition_images(cmd, {colour, depth});

      VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      ca.imageView = msaa_ ? msaa_.view() : colour_.view();
      ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      ca.storeOp = msaa_ ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
      if (msaa_) {
        ca.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        ca.resolveImageView = colour_.view();
        ca.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      }
      VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      da.imageView = depth_.view();
      da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
      da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      da.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      da.clearValue.depthStencil = {1.0f, 0};
      VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
      ri.renderArea = {{0, 0}, {width, height}};
      ri.layerCount = 1;
      ri.colorAttachmentCount = 1;
      ri.pColorAttachments = &ca;
      ri.pDepthAttachment = &da;
      vkCmdBeginRendering(cmd, &ri);
      const VkViewport vp{0, 0, float(width), float(height), 0, 1};
      const VkRect2D sc{{0, 0}, {width, height}};
      vkCmdSetViewport(cmd, 0, 1, &vp);
      vkCmdSetScissor(cmd, 0, 1, &sc);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
      vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(mvp), &mvp);
      const VkDeviceSize offset = 0;
      const VkBuffer vb = mesh.vertex_buffer();
      vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
      vkCmdBindIndexBuffer(cmd, mesh.index_buffer(), 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cmd, mesh.index_count(), 1, 0, 0, 0);
      vkCmdEndRendering(cmd);
    });
  }

 private:
  engine::Context& ctx_;
  VkSampleCountFlagBits samples_;
  engine::GpuImage colour_, msaa_, depth_;
  engine::Pipeline pipeline_;
};

void BM_Baseline(benchmark::State& state) {
  engine::Context& ctx = bench_context();
  const engine::GpuMesh& mesh = sphere_mesh(state.range(0));
  engine::Scene scene;
  scene.items.push_back({.mesh = &mesh});
  const glm::mat4 mvp = framed_camera(scene).view_projection(float(width) / float(height));
  const auto samples = VkSampleCountFlagBits(std::min<int64_t>(state.range(1), ctx.device_info().max_msaa_samples));
  Baseline baseline(ctx, samples);
  baseline.draw(mesh, mvp);
  for (auto _ : state) baseline.draw(mesh, mvp);
  state.counters["triangles"] = double(mesh.triangle_count());
  state.counters["samples"] = double(samples);
}

/// Baseline and renderer frames alternate in one loop, so both see the same machine load
/// (CI machines are shared); the counters give each one's mean frame time and their ratio.
void BM_RendererOverBaseline(benchmark::State& state) {
  engine::Context& ctx = bench_context();
  const engine::GpuMesh& mesh = sphere_mesh(state.range(0));
  engine::Scene scene;
  scene.items.push_back({.mesh = &mesh, .colour = {0.8f, 0.5f, 0.3f, 1.0f}});
  const engine::Camera camera = framed_camera(scene);
  const glm::mat4 mvp = camera.view_projection(float(width) / float(height));
  engine::OffscreenTarget target(ctx, {.width = width, .height = height,
                                       .max_samples = VkSampleCountFlagBits(state.range(1))});
  Baseline baseline(ctx, target.samples());
  target.render(scene, camera);
  baseline.draw(mesh, mvp);
  using clock = std::chrono::steady_clock;
  clock::duration renderer_time{}, baseline_time{};
  for (auto _ : state) {
    const auto t0 = clock::now();
    baseline.draw(mesh, mvp);
    const auto t1 = clock::now();
    target.render(scene, camera);
    const auto t2 = clock::now();
    baseline_time += t1 - t0;
    renderer_time += t2 - t1;
  }
  const double n = double(state.iterations());
  const double b = std::chrono::duration<double, std::milli>(baseline_time).count() / n;
  const double r = std::chrono::duration<double, std::milli>(renderer_time).count() / n;
  state.counters["baseline_ms"] = b;
  state.counters["renderer_ms"] = r;
  state.counters["ratio"] = r / b;
}

/// Everything a headless `render to PNG` does after the process has started: context
/// (no validation), mesh upload, target, pipelines, one frame, readback, PNG.
void BM_HeadlessRenderToPng(benchmark::State& state) {
  const engine::MeshData data = engine::make_sphere(glm::vec3(0, 1, 0), 1.0f, 158, 316);  // ~100k triangles
  const auto path = std::filesystem::temp_directory_path() / "archcollage_bench_headless.png";
  for (auto _ : state) {
    engine::Context ctx({.enable_validation = false});
    engine::GpuMesh mesh(ctx, data);
    engine::Scene scene;
    scene.items.push_back({.mesh = &mesh, .colour = {0.8f, 0.5f, 0.3f, 1.0f}});
    engine::OffscreenTarget target(ctx, {.width = width, .height = height});
    target.render(scene, framed_camera(scene));
    target.save_png(path);
  }
  std::filesystem::remove(path);
}

/// Each collage style beside standard on the same scene, frames alternating in one loop (same
/// machine load): eight intersecting spheres of ~12k triangles each (one element each),
/// 1280x720, grid on. Argument: the style (0 standard, 1 back-to-front, 2 depth-darkening),
/// MSAA samples.
void BM_StyleOverStandard(benchmark::State& state) {
  engine::Context& ctx = bench_context();
  const engine::GpuMesh& mesh = sphere_mesh(12'500);
  engine::Scene scene;
  for (int i = 0; i < 8; ++i) {
    const float a = float(i) * 0.785398f;
    scene.items.push_back({.mesh = &mesh,
                           .model = glm::translate(glm::mat4(1.0f), {1.2f * std::cos(a), 0.3f * float(i % 3), 1.2f * std::sin(a)}),
                           .colour = {0.4f + 0.07f * float(i), 0.5f, 0.8f - 0.07f * float(i), 1.0f},
                           .element = uint32_t(i)});
  }
  const engine::Camera camera = framed_camera(scene);
  engine::OffscreenTarget target(ctx, {.width = width, .height = height,
                                       .max_samples = VkSampleCountFlagBits(state.range(1))});
  const engine::RenderOptions styled{.style = engine::RenderStyle(state.range(0))};
  target.render(scene, camera);  // builds pipelines
  target.render(scene, camera, styled);
  using clock = std::chrono::steady_clock;
  clock::duration standard_time{}, style_time{};
  for (auto _ : state) {
    const auto t0 = clock::now();
    target.render(scene, camera);
    const auto t1 = clock::now();
    target.render(scene, camera, styled);
    const auto t2 = clock::now();
    standard_time += t1 - t0;
    style_time += t2 - t1;
  }
  const double n = double(state.iterations());
  const double b = std::chrono::duration<double, std::milli>(standard_time).count() / n;
  const double r = std::chrono::duration<double, std::milli>(style_time).count() / n;
  state.counters["standard_ms"] = b;
  state.counters["style_ms"] = r;
  state.counters["ratio"] = r / b;
  state.counters["samples"] = double(target.samples());
  state.SetLabel(std::string(engine::to_string(styled.style)));
}

void frame_args(benchmark::internal::Benchmark* b) {
  for (int64_t samples : {4, 1})
    for (int64_t tris : {10'000, 100'000, 1'000'000}) b->Args({tris, samples});
  b->ArgNames({"tris", "samples"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_Baseline)->Apply(frame_args);
BENCHMARK(BM_Renderer)->Apply(frame_args);
BENCHMARK(BM_RendererOverBaseline)->Apply(frame_args)->MinTime(2.0);
BENCHMARK(BM_StyleOverStandard)
    ->ArgsProduct({{0, 1, 2}, {4, 1}})
    ->ArgNames({"style", "samples"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(BM_HeadlessRenderToPng)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
